#pragma once
// Stage 1 of the pair loop (models/interaction.h, doc/design.md section 7.6): the list entries
// of a group of 8 fluid particles gathered into the pair buffer, block k holding entry k of
// each particle's list, one particle per lane. The first 8 doubles of a neighbour's PairState
// (in 2D all of it: position, velocity, density, mass, P/rho^2, sound speed; in 3D position,
// velocity, density, mass) load as one vector per neighbour, and an 8 x 8 transposition (24
// two-vector shuffles in the vector extension that g++ and clang share: no instruction set
// named) turns the block's 8 neighbours into its fields, instead of a scalar load and store per
// field and entry; in 3D P/rho^2 and the sound speed follow lane by lane.
// The same IEEE operations as a scalar gather, x_ij = x_i - (x_j + shift) and v_ij = v_i - v_j,
// so the same bits. A lane whose list is shorter than the group's longest gets, past its last
// entry, its own state with x_ij far beyond the support: finite terms of exactly 0.
#include <algorithm>
#include <cstdint>
#include <cstring>

#include "models/pairBuffer.h"
#include "models/pairState.h"
#include "neighbours/neighbourList.h"

namespace sph {

namespace gather {

typedef double Doubles __attribute__((vector_size(64)));
typedef long long Indices __attribute__((vector_size(64)));  // flags or masks, one per lane

// A neighbour's first 8 doubles in PairState order, and the buffer fields they go to.
static_assert(sizeof(PairState<2>) == 8 * sizeof(double), "PairState<2> is 8 doubles");
static_assert(sizeof(PairState<3>) == 10 * sizeof(double), "PairState<3> is 10 doubles");

// rows[k] holds neighbour k's 8 doubles; on return fields[f] holds field f of the 8 neighbours.
SPH_VECTOR_STAGE void transpose(const Doubles (&rows)[8], Doubles (&fields)[8]) {
  // (__builtin_shufflevector: g++ 12 and clang both have it; its indices must be constants.)
#define SPH_EVEN(a, b) __builtin_shufflevector(a, b, 0, 8, 2, 10, 4, 12, 6, 14)
#define SPH_ODD(a, b) __builtin_shufflevector(a, b, 1, 9, 3, 11, 5, 13, 7, 15)
#define SPH_LOW(a, b) __builtin_shufflevector(a, b, 0, 1, 8, 9, 4, 5, 12, 13)
#define SPH_HIGH(a, b) __builtin_shufflevector(a, b, 2, 3, 10, 11, 6, 7, 14, 15)
#define SPH_FRONT(a, b) __builtin_shufflevector(a, b, 0, 1, 2, 3, 8, 9, 10, 11)
#define SPH_BACK(a, b) __builtin_shufflevector(a, b, 4, 5, 6, 7, 12, 13, 14, 15)
  // a[2 q + parity][2 m + s] = row 2 q + s, field 2 m + parity.
  Doubles a[8], b[8];
  for (int q = 0; q < 4; ++q) {
    a[2 * q] = SPH_EVEN(rows[2 * q], rows[2 * q + 1]);
    a[2 * q + 1] = SPH_ODD(rows[2 * q], rows[2 * q + 1]);
  }
  // b[4 u + 2 h + parity][4 w + j] = row 4 u + j, field 4 w + 2 h + parity.
  for (int u = 0; u < 2; ++u) {
    for (int parity = 0; parity < 2; ++parity) {
      const Doubles& lo = a[4 * u + parity];
      const Doubles& hi = a[4 * u + 2 + parity];
      b[4 * u + parity] = SPH_LOW(lo, hi);
      b[4 * u + 2 + parity] = SPH_HIGH(lo, hi);
    }
  }
  // Field 4 w + 2 h + parity: rows 0-3 from b[2 h + parity], rows 4-7 from b[4 + 2 h + parity].
  for (int f = 0; f < 4; ++f) {
    fields[f] = SPH_FRONT(b[f], b[4 + f]);
    fields[4 + f] = SPH_BACK(b[f], b[4 + f]);
  }
#undef SPH_EVEN
#undef SPH_ODD
#undef SPH_LOW
#undef SPH_HIGH
#undef SPH_FRONT
#undef SPH_BACK
}

}  // namespace gather

// A group of the pair loop: 8 fluid particles, one per lane, and their lists. A group of fewer
// particles repeats its last one in the lanes left (computed, never written).
struct LaneGroup {
  static constexpr std::size_t lanes = 8;
  std::uint32_t particle[lanes];
  const std::uint32_t* first[lanes];  // the lane's list entries
  std::size_t entries[lanes];
  std::size_t blocks;  // the longest of the lists: block k holds entry k of every lane

  template <int Dim>
  LaneGroup(const NeighbourList<Dim>& list, const std::uint32_t* particles, std::size_t count)
      : blocks(0) {
    for (std::size_t l = 0; l < lanes; ++l) {
      particle[l] = particles[std::min(l, count - 1)];
      first[l] = list.begin(particle[l]);
      entries[l] = static_cast<std::size_t>(list.end(particle[l]) - first[l]);
      blocks = std::max(blocks, entries[l]);
    }
  }
};

// What stage 1 reads of a group's own particles, once per group: their positions and
// velocities, one lane each, and their lists' lengths.
template <int Dim>
struct GatherOwn {
  gather::Doubles position[Dim], velocity[Dim];
  gather::Indices entries;

  SPH_VECTOR_STAGE GatherOwn(const PairState<Dim>* state, const LaneGroup& group) {
    for (std::size_t l = 0; l < LaneGroup::lanes; ++l) {
      const PairState<Dim>& own = state[group.particle[l]];
      for (int a = 0; a < Dim; ++a) {
        position[a][l] = own.position[a];
        velocity[a][l] = own.velocity[a];
      }
      entries[l] = static_cast<long long>(group.entries[l]);
    }
  }
};

// Blocks [from, from + count) of the group into the buffer's first `count` blocks. far: a
// distance beyond the support on every axis (the x_ij of a lane past its list's end).
template <int Dim>
SPH_VECTOR_STAGE void gatherBlocks(const PairState<Dim>* state, const LaneGroup& group,
                                   const GatherOwn<Dim>& own, const NeighbourList<Dim>& list,
                                   double far, std::size_t from, std::size_t count,
                                   PairBuffer<Dim>& buffer) {
  using B = PairBuffer<Dim>;
  using gather::Doubles;
  using gather::Indices;
  static_assert(
      B::lanes == 8 && LaneGroup::lanes == 8 && B::x == 0 && B::v == Dim && B::mass == 2 * Dim &&
          B::density == B::mass + 1 && B::pOverRho2 == B::mass + 2 &&
          B::soundSpeed == B::mass + 3 && B::fluid == B::mass + 4,
      "the buffer's first fields: x_ij, v_ij, mass, density, P/rho^2, sound speed, fluid");
  const Doubles zero = {}, one = zero + 1.0, beyond = zero + far;
  for (std::size_t block = from; block < from + count; ++block) {
    std::uint32_t e[8];
    std::uint32_t shifted = 0;
    Doubles rows[8];
    const PairState<Dim>* neighbour[8];
    for (std::size_t l = 0; l < 8; ++l) {
      e[l] = block < group.entries[l] ? group.first[l][block]
                                      : NeighbourList<Dim>::selfEntry(group.particle[l]);
      shifted |= (e[l] & NeighbourList<Dim>::shiftMask) ^ NeighbourList<Dim>::noShiftCode;
      neighbour[l] = &state[NeighbourList<Dim>::index(e[l])];
      std::memcpy(&rows[l], neighbour[l], sizeof rows[l]);
    }
    Doubles c[8];
    gather::transpose(rows, c);
    Doubles shift[Dim];
    for (int a = 0; a < Dim; ++a) shift[a] = zero;
    if (shifted != 0) {  // an entry across a periodic axis (none in a case without one)
      for (std::size_t l = 0; l < 8; ++l)
        for (int a = 0; a < Dim; ++a) shift[a][l] = list.shift(e[l])[a];
    }
    Indices boundary;
    for (std::size_t l = 0; l < 8; ++l) boundary[l] = e[l] & NeighbourList<Dim>::boundaryFlag;
    // All bits set in a lane past its list's end (a vector comparison's true).
    const Indices past = static_cast<long long>(block) >= own.entries;
    // Each field straight into the block (through a temporary array, g++ stored them twice).
    double* const p = buffer.block(block - from);
    const auto store = [p](std::size_t field, const Doubles& values) {
      std::memcpy(p + field * B::lanes, &values, sizeof values);
    };
    for (int a = 0; a < Dim; ++a) {
      const Doubles x = own.position[a] - (c[a] + shift[a]);
      // A bitwise select, which leaves a lane in its list with x's bits.
      store(B::x + a, (Doubles)(((Indices)x & ~past) | ((Indices)beyond & past)));
      store(B::v + a, own.velocity[a] - c[Dim + a]);
    }
    store(B::density, c[2 * Dim]);
    store(B::mass, c[2 * Dim + 1]);
    if constexpr (Dim == 2) {
      store(B::pOverRho2, c[6]);
      store(B::soundSpeed, c[7]);
    } else {
      Doubles pOverRho2, soundSpeed;
      for (std::size_t l = 0; l < 8; ++l) {
        pOverRho2[l] = neighbour[l]->pressureOverRho2;
        soundSpeed[l] = neighbour[l]->soundSpeed;
      }
      store(B::pOverRho2, pOverRho2);
      store(B::soundSpeed, soundSpeed);
    }
    // A 0/1 weight from the list entry: fluid-only models skip boundary neighbours.
    store(B::fluid, boundary == 0 ? one : zero);
  }
}

}  // namespace sph
