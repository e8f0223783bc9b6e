// The atomic VTK XML PolyData writer (see polyDataWriter.h).
#include "io/polyDataWriter.h"

#include <fmt/format.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <string>
#include <string_view>

#include "core/errors.h"
#include "io/timeDirectories.h"
#include "io/vtkMessages.h"

namespace sph::io {

namespace {

// VTK's ascii writer adds the range of each vector's length as an InformationKey, and its reader
// cannot read that back once it overflowed to inf (a vector longer than about 1e154): the file
// would be unreadable, in ParaView too. Nothing needs the key, and binary files go without it.
std::string withoutInformationKeys(const std::string& text) {
  constexpr std::string_view open = "<InformationKey", close = "</InformationKey>";
  std::string result;
  result.reserve(text.size());
  std::size_t from = 0;
  for (std::size_t at; (at = text.find(open, from)) != std::string::npos;) {
    const std::size_t end = text.find(close, at);
    if (end == std::string::npos) break;
    // The key's own line goes too: back over its indentation to the line break.
    std::size_t begin = at;
    while (begin > from && (text[begin - 1] == ' ' || text[begin - 1] == '\t')) --begin;
    if (begin > from && text[begin - 1] == '\n') --begin;
    result.append(text, from, begin - from);
    from = end + close.size();
  }
  result.append(text, from);
  return result;
}

}  // namespace

void writePolyData(const std::filesystem::path& file, vtkPolyData* data,
                   const PolyDataFormat& format) {
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  // In memory: VTK 9.1 crashes (double free) when an ascii write to a file fails part way,
  // e.g. on a full disk, and deletes the file of any failed write (a device too).
  writer->WriteToOutputStringOn();
  if (format.wideHeaders) {
    writer->SetHeaderTypeToUInt64();
    writer->SetIdTypeToInt64();
  }
  switch (format.encoding) {
    case PolyDataEncoding::appended:
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();  // raw bytes, no base64
      break;
    case PolyDataEncoding::ascii: writer->SetDataModeToAscii(); break;
    case PolyDataEncoding::inlineBinary: writer->SetDataModeToBinary(); break;
  }
  if (format.compressed) {
    writer->SetCompressorTypeToZLib();
    writer->SetCompressionLevel(format.compressionLevel);
  } else {
    writer->SetCompressorTypeToNone();
  }

  VtkMessageScope messages;
  const int ok = writer->Write();
  const unsigned long code = writer->GetErrorCode();
  if (!ok || code != vtkErrorCode::NoError || messages.hasErrors())
    throw InputError(
        fmt::format("cannot write '{}': {}", file.string(),
                    messages.reason(code != vtkErrorCode::NoError ? vtkErrorCodeText(code) : "")));
  if (format.encoding == PolyDataEncoding::ascii)
    writeFileAtomically(file, withoutInformationKeys(writer->GetOutputString()));
  else
    writeFileAtomically(file, writer->GetOutputString());
}

}  // namespace sph::io
