#pragma once
// Verlet neighbour list: for every particle, the particles within the support plus a skin,
// found through the cell list and kept until some particle has moved half the skin, so the
// cell search is paid once every several steps instead of at every force evaluation.
//
// Determinism: each particle's list is sorted by neighbour id, so every neighbour sum runs in
// an order fixed by ids alone: the same whatever the memory order, the thread count, or when
// the list was last built (a restart rebuilds it at once and sums identically).
//
// Boundary particles list only fluid neighbours (boundary-boundary pairs do not interact), so
// the interaction loop needs no kind test for them. The build also keeps the indices of the
// fluid and of the boundary particles, in memory order: the interaction loop takes the fluid
// particles 8 at a time (doc/design.md section 7.6).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/domain.h"
#include "core/errors.h"
#include "core/vector.h"
#include "neighbours/cellList.h"
#include "particles/particleSet.h"

namespace sph {

template <int Dim>
class NeighbourList {
 public:
  // An entry packs the neighbour index, a flag set when the neighbour is a boundary particle
  // (so that a fluid-only model can skip it without looking up its kind), and the code of its
  // periodic image shift.
  static constexpr int shiftBits = 5;
  static constexpr std::uint32_t shiftMask = (1u << shiftBits) - 1u;
  static constexpr std::uint32_t boundaryFlag = 1u << shiftBits;
  static constexpr int indexShift = shiftBits + 1;
  static constexpr std::uint32_t maxParticles = 1u << (32 - indexShift);
  // The shift code of no image shift: base-3 digit 1 on every axis.
  static constexpr std::uint32_t noShiftCode = Dim == 2 ? 4u : 13u;

  NeighbourList(const Domain<Dim>& domain, double support, double skin)
      : domain_(domain), support_(support), skin_(skin), cells_(domain, support + skin) {
    // Shift codes: base-3 digits of the image offset per axis, digit 1 meaning no shift.
    int codes = Dim == 2 ? 9 : 27;
    shifts_.resize(static_cast<std::size_t>(codes));
    for (int code = 0; code < codes; ++code) {
      int digits = code;
      for (int a = 0; a < Dim; ++a) {
        shifts_[code][a] = static_cast<double>(digits % 3 - 1) * domain.length()[a];
        digits /= 3;
      }
    }
  }

  double skin() const { return skin_; }
  const CellList<Dim>& cells() const { return cells_; }

  // True when positions x have moved so far from those of the last build that a pair within
  // the support might be missing (some particle moved more than half the skin).
  bool stale(const std::vector<Vec<Dim>>& x) const {
    if (x.size() != built_.size()) return true;
    const double limit2 = 0.25 * skin_ * skin_;
    const long n = static_cast<long>(x.size());
    bool moved = false;
#pragma omp parallel for reduction(|| : moved) schedule(static)
    for (long i = 0; i < n; ++i) {
      moved = moved || (x[i] - built_[i]).squaredNorm() > limit2;
    }
    return moved;
  }

  // The memory order that puts neighbours close together: by cell, ties by id.
  const std::vector<std::uint32_t>& cellOrder(const std::vector<Vec<Dim>>& x,
                                              const std::vector<std::int64_t>& id) {
    cells_.build(x, id);
    return cells_.sortedParticles();
  }

  // Rebuilds the lists at positions x.
  void build(const std::vector<Vec<Dim>>& x, const std::vector<std::int64_t>& id,
             const std::vector<Kind>& kind) {
    const std::size_t n = x.size();
    if (n >= maxParticles) throw InputError("too many particles for the neighbour list");
    cells_.build(x, id);
    built_ = x;
    fluid_.clear();
    boundary_.clear();
    for (std::size_t i = 0; i < n; ++i)
      (kind[i] == Kind::fluid ? fluid_ : boundary_).push_back(static_cast<std::uint32_t>(i));
    const double reach2 = (support_ + skin_) * (support_ + skin_);
    count_.assign(n + 1, 0);
    // Two passes keep the lists in one array without per-particle allocations: count, then fill.
    const long count = static_cast<long>(n);
#pragma omp parallel for schedule(dynamic, 256)
    for (long ii = 0; ii < count; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const bool iFluid = kind[i] == Kind::fluid;
      std::uint32_t c = 0;
      cells_.forEachCandidate(i, [&](std::uint32_t j, const Vec<Dim>& shift) {
        if (j == i || (!iFluid && kind[j] != Kind::fluid)) return;
        if ((x[i] - (x[j] + shift)).squaredNorm() < reach2) ++c;
      });
      count_[i + 1] = c;
    }
    for (std::size_t i = 0; i < n; ++i) count_[i + 1] += count_[i];
    // Room for an eighth more entries than this build's, allocated after the old array is
    // freed: the lists grow a little as the water spreads, and a vector that resize() grows
    // doubles its capacity (and holds the old array while it copies it over).
    const std::size_t total = count_[n];
    if (total > entries_.capacity()) {
      std::vector<std::uint32_t>().swap(entries_);
      entries_.reserve(total + total / 8);
    }
    entries_.resize(total);
#pragma omp parallel for schedule(dynamic, 256)
    for (long ii = 0; ii < count; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const bool iFluid = kind[i] == Kind::fluid;
      std::uint32_t* out = entries_.data() + count_[i];
      std::uint32_t* const first = out;
      cells_.forEachCandidate(i, [&](std::uint32_t j, const Vec<Dim>& shift) {
        if (j == i || (!iFluid && kind[j] != Kind::fluid)) return;
        if ((x[i] - (x[j] + shift)).squaredNorm() < reach2)
          *out++ =
              (j << indexShift) | (kind[j] == Kind::fluid ? 0u : boundaryFlag) | shiftCode(shift);
      });
      // Sum order by neighbour id (insertion sort: the lists are short and nearly sorted).
      for (std::uint32_t* a = first + 1; a < out; ++a) {
        const std::uint32_t e = *a;
        const std::int64_t key = id[index(e)];
        std::uint32_t* b = a;
        while (b > first && id[index(*(b - 1))] > key) {
          *b = *(b - 1);
          --b;
        }
        *b = e;
      }
    }
    ++builds_;
  }

  // The list of particle i: entries in [begin, end); decode with index(), isBoundary() and
  // shift().
  const std::uint32_t* begin(std::size_t i) const {
    return entries_.data() + count_[i];
  }
  const std::uint32_t* end(std::size_t i) const {
    return entries_.data() + count_[i + 1];
  }
  static std::uint32_t index(std::uint32_t entry) {
    return entry >> indexShift;
  }
  static bool isBoundary(std::uint32_t entry) {
    return (entry & boundaryFlag) != 0;
  }
  const Vec<Dim>& shift(std::uint32_t entry) const {
    return shifts_[entry & shiftMask];
  }

  // The particles of the last build, fluid and boundary, each in memory order.
  const std::vector<std::uint32_t>& fluidParticles() const {
    return fluid_;
  }
  const std::vector<std::uint32_t>& boundaryParticles() const {
    return boundary_;
  }

  // The entry of particle i as its own neighbour (no image shift): never in a list, it stands
  // for a missing entry where a loop needs a finite one.
  static std::uint32_t selfEntry(std::uint32_t i) {
    return (i << indexShift) | noShiftCode;
  }

  std::size_t entries() const {
    return entries_.size();
  }
  long builds() const {
    return builds_;
  }

 private:
  std::uint32_t shiftCode(const Vec<Dim>& shift) const {
    std::uint32_t code = 0, weight = 1;
    for (int a = 0; a < Dim; ++a) {
      const int digit = shift[a] < 0.0 ? 0 : shift[a] > 0.0 ? 2 : 1;
      code += static_cast<std::uint32_t>(digit) * weight;
      weight *= 3;
    }
    return code;
  }

  Domain<Dim> domain_;
  double support_, skin_;
  CellList<Dim> cells_;
  std::vector<Vec<Dim>> shifts_;
  std::vector<Vec<Dim>> built_;  // positions at the last build
  std::vector<std::uint32_t> count_, entries_;
  std::vector<std::uint32_t> fluid_, boundary_;  // of the last build, in memory order
  long builds_ = 0;
};

}  // namespace sph
