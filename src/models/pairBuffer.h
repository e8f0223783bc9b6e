#pragma once
// The buffer of the pair loop's three stages (models/interaction.h, doc/design.md section 7.6)
// and the processors its vectorised stages are compiled for.
#include <cstddef>

// The processors a vectorised loop is compiled for (x86-64 with g++: chosen at run time).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SPH_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SPH_VECTOR_CLONES
#endif
// A stage of a vectorised loop: compiled into its caller, and so for each of the caller's
// processors.
#define SPH_VECTOR_STAGE [[gnu::always_inline]] inline

namespace sph {

// Up to `chunk` blocks of the list entries of a group of 8 fluid particles (models/pairGather.h's
// LaneGroup), their pair values gathered (stage 1) and their pair terms (stage 2). Block k
// holds entry k of each of the 8 lists, one particle per lane, every field's 8
// values in a row: stage 1 (models/pairGather.h) writes a block's fields as whole vectors (one
// array per field had run out of registers: their pointers were reloaded at every store),
// stages 2 and 3 work on whole vectors of a field, and stage 3's sums of 8 particles are vector
// additions (each lane adds its own particle's terms in its list's order). A lane whose list is
// shorter than the group's longest has terms of exactly 0 past its end. Stage 1 writes every
// value that stages 2 and 3 read.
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
  // The blocks that go through the three stages at a time: 4 blocks of 19 (2D) or 24 (3D)
  // fields, 5-6 KiB, stay in the first-level cache between the stages (a group's whole lists,
  // 30-40 KiB in 2D and 100 KiB in 3D, did not: the 3D loop was 10% slower that way).
  static constexpr std::size_t chunk = 4;

  alignas(64) double values[chunk * blockSize];

  double* block(std::size_t k) { return values + k * blockSize; }
  const double* block(std::size_t k) const { return values + k * blockSize; }
};

}  // namespace sph
