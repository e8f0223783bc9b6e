#pragma once
// The structure check of a particles.vtp before VTK reads it (doc/design.md sections 3.4 and
// 8.2), and the wording of read errors. Internal to sph::io (readParticles runs it).
#include <filesystem>
#include <string>

namespace sph::io {

// "'<file>': <what>": every read error names the file.
std::string readError(const std::filesystem::path& file, const std::string& what);
// "'<file>': corrupt or truncated VTK file (<reason>)".
std::string corruptError(const std::filesystem::path& file, const std::string& reason);

// vtkXMLPolyDataReader trusts what it reads: a DataArray without a "type" attribute is a null
// dereference, a huge count an allocation failure, a block size past the end a read out of
// bounds, one NUL too many in a string array a write past its end. So the XML header (read by
// expat, particleFileXml.h) and the headers of the appended blocks are checked here first, and
// VTK only sees files whose layout is sound. Throws InputError: "cannot read particle file
// '<file>': ..." when the file cannot be opened, corruptError otherwise.
void checkParticleFile(const std::filesystem::path& file);

}  // namespace sph::io
