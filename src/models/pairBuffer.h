#pragma once
// The buffer of the pair loop's three stages (models/interaction.h, doc/design.md section 7.6)
// and the processors its vectorised stages are compiled for.
#include <cstddef>
#include <vector>

// The processors a vectorised loop is compiled for (x86-64 with g++: chosen at run time).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SPH_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SPH_VECTOR_CLONES
#endif

namespace sph {

// The list entries of a group of 8 fluid particles (models/pairGather.h's LaneGroup), their
// pair values gathered (stage 1) and their pair terms (stage 2); grown to the longest list and
// reused. Block k holds entry k of each of the 8 lists, one particle per lane, every field's 8
// values in a row: stage 1 (models/pairGather.h) writes a block's fields as whole vectors (one
// array per field had run out of registers: their pointers were reloaded at every store),
// stages 2 and 3 work on whole vectors of a field, and stage 3's sums of 8 particles are vector
// additions (each lane adds its own particle's terms in its list's order). A lane whose list is
// shorter than the group's longest has terms of exactly 0 past its end. (A new buffer starts as
// a neighbour at rest beyond the support.)
template <int Dim>
struct PairBuffer {
  static constexpr std::size_t lanes = 8;  // AVX-512's doubles
  // The fields of a pair: its values (x_ij, v_ij, ...), then its terms (continuity, ...).
  enum Field : std::size_t {
    x = 0,
    v = Dim,
    mass = 2 * Dim,
    density,
    pOverRho2,
    soundSpeed,
    fluid,
    hydrostatic,
    continuity,
    mu,
    pressure,
    laminar = pressure + Dim,
    diffusion = laminar + Dim,
    xsph,
    fields = xsph + Dim
  };
  static constexpr std::size_t blockSize = fields * lanes;

  std::vector<double> values;

  void reserve(std::size_t blocks) {
    const std::size_t size = blocks * blockSize;
    if (values.size() >= size) return;
    const std::size_t from = values.size() / blockSize;
    values.resize(size, 0.0);
    // New lanes as a neighbour at rest beyond the support: finite terms, all zero.
    for (std::size_t block = from; block < size / blockSize; ++block)
      for (std::size_t f : {std::size_t{x}, std::size_t{density}, std::size_t{mass}})
        for (std::size_t l = 0; l < lanes; ++l) values[block * blockSize + f * lanes + l] = 1.0;
  }
};

}  // namespace sph
