#pragma once
// VTK's error output, captured and turned into one line (doc/design.md section 8.2). VTK prints
// its complaints to stderr and carries on; sphFoam reports them as one InputError instead.
#include <string>

namespace sph::io {

// Installs (once per process) a vtkOutputWindow that turns VTK error messages into collected
// text instead of printing to stderr, so that they can be reported as one-line errors.
void captureVtkErrors();

// What VTK said on this thread while the scope lived: constructing one installs the capture
// and clears this thread's messages (threads reading files do not see each other's errors);
// the destructor clears them too. Scopes do not nest.
class VtkMessageScope {
 public:
  VtkMessageScope();
  ~VtkMessageScope();
  VtkMessageScope(const VtkMessageScope&) = delete;
  VtkMessageScope& operator=(const VtkMessageScope&) = delete;

  // An error, or a pipeline note that an algorithm failed.
  bool hasErrors() const;

  // The first two errors (else warnings, else `fallback`, else the executive's note), on one
  // line; the rest repeats the cause.
  std::string reason(const std::string& fallback) const;
};

// Our own wording of a vtkErrorCode: vtkErrorCode::GetStringFromErrorCode lives in CommonMisc,
// a VTK module the project does not otherwise need.
std::string vtkErrorCodeText(unsigned long code);

}  // namespace sph::io
