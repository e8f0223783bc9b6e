#include "io/particleSummary.h"

#include <fmt/format.h>
#include <vtkErrorCode.h>
#include <vtkObjectFactory.h>
#include <vtkXMLPPolyDataWriter.h>

#include <system_error>

#include "core/errors.h"
#include "io/particlePolyData.h"
#include "io/vtkMessages.h"

namespace sph::io {

namespace fs = std::filesystem;

namespace {

// VTK's parallel PolyData writer for the summary alone: the pieces are the processors' own
// files, already written (or being written) by their ranks, so it writes none and names them.
class SummaryWriter : public vtkXMLPPolyDataWriter {
 public:
  static SummaryWriter* New();
  vtkTypeMacro(SummaryWriter, vtkXMLPPolyDataWriter);
  std::vector<std::string> sources;

 protected:
  int WritePiece(int) override { return 1; }
  void WritePPieceAttributes(int index) override {
    this->WriteStringAttribute("Source", sources[static_cast<std::size_t>(index)].c_str());
  }
};
vtkStandardNewMacro(SummaryWriter);

}  // namespace

fs::path particleSummaryPath(const fs::path& caseDir, const std::string& timeName) {
  return caseDir / "processors" / timeName / "particles.pvtp";
}

void writeParticleSummary(const fs::path& caseDir, const std::string& timeName, int subdomains,
                          const ParticleFileData& prototype) {
  const fs::path file = particleSummaryPath(caseDir, timeName);
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) throw InputError(fmt::format("cannot write '{}': {}", file.string(), ec.message()));
  vtkNew<SummaryWriter> writer;
  for (int s = 0; s < subdomains; ++s)
    writer->sources.push_back(fmt::format("../../processor{}/{}/particles.vtp", s, timeName));
  ParticleFileData whole = prototype;  // the case's field data, not one subdomain's
  whole.subdomain = -1;
  whole.subdomainBoxes.clear();
  const vtkSmartPointer<vtkPolyData> data = particlePolyData(file, whole);
  writer->SetInputData(data);
  writer->SetNumberOfPieces(subdomains);
  writer->SetStartPiece(0);
  writer->SetEndPiece(subdomains - 1);
  writer->SetWriteSummaryFile(1);
  writer->SetHeaderTypeToUInt64();  // as the pieces (polyDataWriter.cpp)
  writer->SetIdTypeToInt64();
  writer->SetCompressorTypeToNone();
  const fs::path temporary = file.string() + ".tmp";
  writer->SetFileName(temporary.c_str());
  VtkMessageScope messages;
  const int ok = writer->Write();
  const unsigned long code = writer->GetErrorCode();
  if (!ok || code != vtkErrorCode::NoError || messages.hasErrors()) {
    fs::remove(temporary, ec);
    throw InputError(fmt::format("cannot write '{}': {}", file.string(),
                                 messages.reason(code != vtkErrorCode::NoError ? vtkErrorCodeText(code) : "")));
  }
  fs::rename(temporary, file, ec);
  if (ec) throw InputError(fmt::format("cannot write '{}': {}", file.string(), ec.message()));
}

}  // namespace sph::io
