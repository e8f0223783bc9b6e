#pragma once
// The one writer of VTK XML PolyData files (particles.vtp, surface.vtp, constant/geometry/*.vtp):
// built in memory, then written through a temporary file and a rename, so that a crash or a
// full disk never leaves half a file (doc/design.md section 8.4).
#include <filesystem>

class vtkPolyData;

namespace sph::io {

enum class PolyDataEncoding {
  appended,      // raw binary after the XML (no base64): what ParaView reads fastest
  ascii,         // text, for people and diff
  inlineBinary,  // base64 inside each DataArray (VTK's own default)
};

struct PolyDataFormat {
  PolyDataEncoding encoding = PolyDataEncoding::appended;
  bool compressed = false;   // zlib; otherwise no compressor at all
  int compressionLevel = 5;  // zlib's, 1 (fast) to 9 (small); 5 is what VTK's writer sets
  bool wideHeaders = true;   // UInt64 block headers and Int64 ids (blocks over 4 GiB stay
                             // addressable); otherwise VTK's defaults
};

// Writes data to file (replacing it) in the given format through "<file>.tmp" and a rename
// (writeFileAtomically). What VTK complains about becomes one InputError "cannot write
// '<file>': <what VTK said>".
void writePolyData(const std::filesystem::path& file, vtkPolyData* data,
                   const PolyDataFormat& format = {});

}  // namespace sph::io
