#include "geometry/shapeSurfaces.h"

#include <map>
#include <string>

#include <fmt/format.h>
#include <vtkAppendPolyData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include "core/errors.h"
#include "geometry/shape.h"
#include "io/polyDataWriter.h"
#include "io/vtkMessages.h"

namespace fs = std::filesystem;

namespace sph::geometry {

std::vector<fs::path> writeShapeSurfaces(const fs::path& caseDir, const Geometry& g) {
  std::vector<fs::path> written;
  if (g.shapes.empty()) return written;
  io::captureVtkErrors();
  const fs::path dir = caseDir / "constant" / "geometry";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    throw InputError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
  }
  // Names in order of first appearance, each with all its shapes.
  std::vector<std::string> names;
  std::map<std::string, std::vector<const ShapeSpec*>> byName;
  for (const ShapeSpec& s : g.shapes) {
    if (byName[s.name].empty()) names.push_back(s.name);
    byName[s.name].push_back(&s);
  }
  for (const std::string& name : names) {
    vtkNew<vtkAppendPolyData> append;
    for (const ShapeSpec* s : byName[name]) append->AddInputData(s->shape->surface());
    append->Update();
    const fs::path file = dir / (name + ".vtp");
    // VTK's own defaults: base64 inside the XML, zlib at its default level, 32-bit headers.
    io::writePolyData(file, append->GetOutput(),
                      {.encoding = io::PolyDataEncoding::inlineBinary,
                       .compressed = true,
                       .compressionLevel = 6,
                       .wideHeaders = false});
    written.push_back(file);
  }
  return written;
}

}  // namespace sph::geometry
