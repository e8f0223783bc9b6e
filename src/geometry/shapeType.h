#pragma once
// A type of shape of preProcessDict's `shapes` list (shapesDict.h) as its own file reads it: the
// keys of its entry, the key that places it, the dimension it exists in, and the reading of the
// shape itself. shapesDict.cpp chooses the type by name from one selection table
// (core/selectionTable.h) that names each type's function; the files do not register
// themselves, since the linker leaves out an object file of a static library that nothing
// refers to.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/dictionary.h"
#include "geometry/shape.h"

namespace sph::geometry {

// What reading an entry needs besides its dictionary.
struct ShapeEntry {
  int dimension = 2;
  std::filesystem::path caseDir;  // mesh files are read from caseDir/constant/geometry
  bool mustBeClosed = true;       // a mesh must enclose an inside (all but a two-sided wall)
};

struct ShapeType {
  std::vector<std::string> keys{};      // the type's own keys, after name, role and type
  std::vector<std::string> wallKeys{};  // its keys as a wall, after fluidSide and layers
  std::string placingKey{};             // named when the shape reaches outside the domain
  int onlyDimension = 0;                // 2 or 3 for a type of one dimension; 0 for both
  std::shared_ptr<const Shape> (*read)(const Dictionary&, const ShapeEntry&) = nullptr;
  // The entry for the log ("mesh obstacle.stl"); null: the type's name.
  std::string (*describe)(const Dictionary&) = nullptr;
};

}  // namespace sph::geometry
