#pragma once
// Vectors in dictionaries are always written with three components (x, y, z), as in OpenFOAM;
// a 2D case lives in the x-z plane, so its y components must be 0.
#include <cmath>
#include <string>

#include "core/dictionary.h"
#include "core/vector.h"

namespace sph {

template <int Dim>
Vec<Dim> vectorFromList(const Dictionary& dict, const std::string& key,
                        const std::vector<double>& xyz) {
  if constexpr (Dim == 2) {
    if (xyz[1] != 0.0) {
      dict.fail(key, "a 2D case lives in the x-z plane, so the y component must be 0, got " +
                         std::to_string(xyz[1]));
    }
  }
  return fromXyz<Dim>({xyz[0], xyz[1], xyz[2]});
}

template <int Dim>
Vec<Dim> readVector(const Dictionary& dict, const std::string& key) {
  return vectorFromList<Dim>(dict, key, dict.scalarList(key, {3}));
}

template <int Dim>
Vec<Dim> readVector(const Dictionary& dict, const std::string& key, const Vec<Dim>& def) {
  const auto d = toXyz<Dim>(def);
  return vectorFromList<Dim>(dict, key,
                             dict.scalarList(key, std::vector<double>{d[0], d[1], d[2]}, {3}));
}

}  // namespace sph
