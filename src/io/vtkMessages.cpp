// VTK's error output captured per thread (see vtkMessages.h).
#include "io/vtkMessages.h"

#include <fmt/format.h>
#include <vtkErrorCode.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <algorithm>
#include <mutex>
#include <string_view>
#include <vector>

namespace sph::io {

namespace {

struct VtkMessages {
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  std::vector<std::string> pipeline;  // "algorithm failed" notes from the executive
};

// Per thread, so that two threads reading files do not see each other's errors.
thread_local VtkMessages vtkMessages;

// VTK formats a message as "ERROR: In <source file>, line N\n<class> (0x...): <text>\n\n".
// Only <text> means anything to a user; keep it on one line.
std::string cleanVtkText(std::string_view text) {
  std::string result;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    if (line.starts_with("ERROR: In ") || line.starts_with("Warning: In ") ||
        line.starts_with("Generic Warning: In "))
      continue;
    if (auto pointer = line.find(" (0x"); pointer != std::string_view::npos) {
      if (auto close = line.find("): ", pointer); close != std::string_view::npos)
        line.remove_prefix(close + 3);
    }
    for (char c : line) {
      bool space = c == ' ' || c == '\t' || c == '\r';
      if (space && (result.empty() || result.back() == ' ')) continue;
      result += space ? ' ' : c;
    }
    if (!result.empty() && result.back() != ' ') result += ' ';
  }
  while (!result.empty() && result.back() == ' ') result.pop_back();
  return result;
}

class CapturingOutputWindow : public vtkOutputWindow {
 public:
  static CapturingOutputWindow* New();
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override {
    // The executive adds "Algorithm X(0x..) returned failure for request: <dump of a
    // vtkInformation>" after the algorithm's own error; only the request name is worth keeping.
    std::string clean = text ? cleanVtkText(text) : std::string();
    if (clean.starts_with("Algorithm ") && clean.find("returned failure") != std::string::npos) {
      std::string algorithm = clean.substr(10, clean.find('(') - 10);
      std::string request = "request";
      if (auto at = clean.find("Request: "); at != std::string::npos)
        request = clean.substr(at + 9, clean.find(' ', at + 9) - (at + 9));
      record(vtkMessages.pipeline, fmt::format("{} failed in {}", algorithm, request).c_str());
      return;
    }
    record(vtkMessages.errors, text);
  }
  void DisplayWarningText(const char* text) override { record(vtkMessages.warnings, text); }
  void DisplayGenericWarningText(const char* text) override { record(vtkMessages.warnings, text); }
  void DisplayText(const char* text) override { record(vtkMessages.warnings, text); }
  void DisplayDebugText(const char*) override {}

 private:
  static void record(std::vector<std::string>& into, const char* text) {
    // Bounded: a corrupt file can make VTK complain once per array or per piece.
    if (text == nullptr || into.size() >= 50) return;
    std::string clean = cleanVtkText(text);
    if (!clean.empty() && std::find(into.begin(), into.end(), clean) == into.end())
      into.push_back(std::move(clean));
  }
};
vtkStandardNewMacro(CapturingOutputWindow);

}  // namespace

void captureVtkErrors() {
  static std::once_flag once;
  std::call_once(once, [] {
    vtkNew<CapturingOutputWindow> window;
    vtkOutputWindow::SetInstance(window);  // the output window keeps a reference
    // VTK's error macros also go to vtkLogger, which prints to stderr on its own; the window
    // above already has the text.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  });
}

VtkMessageScope::VtkMessageScope() {
  captureVtkErrors();
  vtkMessages = {};
}

VtkMessageScope::~VtkMessageScope() {
  vtkMessages = {};
}

bool VtkMessageScope::hasErrors() const {
  return !vtkMessages.errors.empty() || !vtkMessages.pipeline.empty();
}

std::string VtkMessageScope::reason(const std::string& fallback) const {
  const auto& list = !vtkMessages.errors.empty()     ? vtkMessages.errors
                     : !vtkMessages.warnings.empty() ? vtkMessages.warnings
                     : !fallback.empty()             ? std::vector<std::string>{fallback}
                                                     : vtkMessages.pipeline;
  if (list.empty()) return "VTK failed without saying why";
  std::string text = list[0];
  if (list.size() > 1) text += "; " + list[1];
  if (list.size() > 2) text += fmt::format(" (and {} more)", list.size() - 2);
  return text;
}

std::string vtkErrorCodeText(unsigned long code) {
  switch (code) {
    case vtkErrorCode::FileNotFoundError: return "file not found";
    case vtkErrorCode::CannotOpenFileError: return "cannot open file";
    case vtkErrorCode::UnrecognizedFileTypeError: return "unrecognized file type";
    case vtkErrorCode::PrematureEndOfFileError: return "premature end of file";
    case vtkErrorCode::FileFormatError: return "file format error";
    case vtkErrorCode::NoFileNameError: return "no file name";
    case vtkErrorCode::OutOfDiskSpaceError: return "out of disk space";
    default: return fmt::format("VTK error code {}", code);
  }
}

}  // namespace sph::io
