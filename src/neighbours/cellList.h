#pragma once
// Cell-linked list: the domain is cut into cells no smaller than the search radius (the
// solver's: the kernel support plus the skin), particles are bucketed by cell once, and the
// neighbours of a particle or of a point are searched in its own and the adjacent cells only
// (3^Dim cells), so the search costs O(N). The one neighbour search of sphFoam: the solver's
// Verlet lists (neighbourList.h) and post-processing (probes, gauges, the free surface, wall
// proximity, fluid bodies) all query it.
//
// Determinism: within a cell particles are ordered by id (by index where no ids are given),
// and cells are visited in a fixed order, so every neighbour sum is evaluated in an order that
// depends only on positions and ids, never on memory order or thread count.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <fmt/format.h>

#include "core/domain.h"
#include "core/errors.h"
#include "core/vector.h"

namespace sph {

template <int Dim>
class CellList {
 public:
  CellList(const Domain<Dim>& domain, double minCellSize) : domain_(domain) {
    nCells_ = 1;
    for (int a = 0; a < Dim; ++a) {
      const double L = domain.max[a] - domain.min[a];
      int n = std::max(1, static_cast<int>(std::floor(L / minCellSize)));
      // A periodic axis needs three cells of at least the support, so that every neighbour is
      // reached through its nearest image and no cell is visited twice.
      if (domain.periodic[a] && n < 3) {
        const char* name = a == 0 ? "x" : (a == 1 && Dim == 3) ? "y" : "z";  // 2D: the x-z plane
        throw InputError(
            fmt::format("the periodic axis {} is {} m long: it must be at least three cells of "
                        "the kernel support and the neighbour skin ({} m): lengthen the period "
                        "(domain.periodic in system/preProcessDict) or lower hdx "
                        "(system/sphSchemes)",
                        name, L, 3 * minCellSize));
      }
      counts_[a] = n;
      size_[a] = domain.periodic[a] ? L / n : std::max(L / n, minCellSize);
      stride_[a] = static_cast<std::uint32_t>(nCells_);
      length_[a] = L;
      nCells_ *= static_cast<std::size_t>(n);
      // Cell keys are 32-bit and the cell array is dense: refuse what would not fit.
      if (nCells_ > maxCells) {
        throw InputError(
            fmt::format("the domain needs more than {} cells of {} m: make it "
                        "smaller or the particle spacing larger",
                        maxCells, minCellSize));
      }
    }
  }

  static constexpr std::size_t maxCells = std::size_t{1} << 28;  // 1 GiB of cell starts

  // The box around the points, no axis periodic: the domain of a list over points that need
  // not lie in a case's domain (post-processing). No point: the box at the origin.
  static Domain<Dim> boxAround(const std::vector<Vec<Dim>>& position) {
    Domain<Dim> box;
    if (position.empty()) return box;
    box.min = Vec<Dim>::Constant(std::numeric_limits<double>::infinity());
    box.max = -box.min;
    for (const Vec<Dim>& p : position) {
      box.min = box.min.cwiseMin(p);
      box.max = box.max.cwiseMax(p);
    }
    return box;
  }

  // The points binned in the box around them (ties in index order), in cells of at least
  // minCellSize, doubled while the box would hold more than 4 cells a point (and 64): a splash
  // far from the water must not make a grid of empty cells.
  static CellList around(const std::vector<Vec<Dim>>& position, double minCellSize) {
    const Domain<Dim> box = boxAround(position);
    const double maxCount = 4.0 * static_cast<double>(position.size()) + 64.0;
    double size = minCellSize;
    for (;;) {
      double count = 1;
      for (int a = 0; a < Dim; ++a) count *= std::max(1.0, std::floor(box.length()[a] / size));
      if (count <= maxCount) break;
      size *= 2;
    }
    CellList cells(box, size);
    cells.build(position);
    return cells;
  }

  std::size_t cellCount() const { return nCells_; }

  // Cell of a position; positions outside a non-periodic domain fall into the nearest border
  // cell, which keeps the search exact (clamping never separates two particles by more than
  // one cell) and lets prescribed-motion particles leave the domain.
  std::uint32_t cellOf(const Vec<Dim>& p) const {
    std::uint32_t key = 0;
    for (int a = 0; a < Dim; ++a) key += static_cast<std::uint32_t>(axisCell(p[a], a)) * stride_[a];
    return key;
  }

  // Buckets the particles by cell (counting sort), ties ordered by id.
  void build(const std::vector<Vec<Dim>>& position, const std::vector<std::int64_t>& id) {
    bin(position);
    for (std::size_t c = 0; c < nCells_; ++c) {
      auto first = sorted_.begin() + cellStart_[c], last = sorted_.begin() + cellStart_[c + 1];
      if (last - first > 1) {
        std::sort(first, last, [&](std::uint32_t a, std::uint32_t b) { return id[a] < id[b]; });
      }
    }
  }

  // Buckets the points by cell, ties in index order (post-processing, where sums do not depend
  // on the order within a cell or follow the points' order).
  void build(const std::vector<Vec<Dim>>& position) { bin(position); }

  // Particle indices sorted by (cell, id): reordering memory by this keeps neighbours close.
  const std::vector<std::uint32_t>& sortedParticles() const { return sorted_; }
  std::uint32_t cellOfParticle(std::size_t i) const { return cellOfParticle_[i]; }

  // Calls f(j, shift) for every particle j in the cells around particle i's cell, in a fixed
  // order (offsets with the last axis most significant); the caller tests the distance. The
  // shift, non-zero only across a periodic boundary, is added to x_j to get its image.
  template <typename F>
  void forEachCandidate(std::size_t i, F&& f) const {
    forEachInStencil(cellOfParticle_[i], f);
  }

  // The same around the cell of a point x: on a periodic axis x lies in [min, max) (as the
  // particles do); beyond a non-periodic side the nearest border cell stands for it, which is
  // exact for neighbours within a cell size.
  template <typename F>
  void forEachCandidate(const Vec<Dim>& x, F&& f) const {
    forEachInStencil(cellOf(x), f);
  }

  // Calls f(j, r2) for every particle j closer than radius (at most the cell size) to the
  // point x, r2 = |x - (x_j + shift)|^2, in the candidates' order; position: as binned.
  template <typename F>
  void forEachNeighbour(const std::vector<Vec<Dim>>& position, const Vec<Dim>& x, double radius,
                        F&& f) const {
    const double radius2 = radius * radius;
    forEachCandidate(x, [&](std::uint32_t j, const Vec<Dim>& shift) {
      const double r2 = (x - (position[j] + shift)).squaredNorm();
      if (r2 < radius2) f(j, r2);
    });
  }

  // The same for the neighbours of particle i (itself left out).
  template <typename F>
  void forEachNeighbour(const std::vector<Vec<Dim>>& position, std::size_t i, double radius,
                        F&& f) const {
    const double radius2 = radius * radius;
    forEachCandidate(i, [&](std::uint32_t j, const Vec<Dim>& shift) {
      if (j == i) return;
      const double r2 = (position[i] - (position[j] + shift)).squaredNorm();
      if (r2 < radius2) f(j, r2);
    });
  }

  // Calls f(j) for every particle j in the cells that the box [lo, hi] overlaps (clamped to the
  // domain; no periodic images), cell by cell with the first axis fastest.
  template <typename F>
  void forEachInBox(const Vec<Dim>& lo, const Vec<Dim>& hi, F&& f) const {
    std::array<int, Dim> first, last, c;
    for (int a = 0; a < Dim; ++a) {
      first[a] = axisCell(lo[a], a);
      last[a] = axisCell(hi[a], a);
      if (first[a] > last[a]) return;
    }
    c = first;
    for (;;) {
      std::uint32_t cell = 0;
      for (int a = 0; a < Dim; ++a) cell += static_cast<std::uint32_t>(c[a]) * stride_[a];
      for (std::uint32_t k = cellStart_[cell], end = cellStart_[cell + 1]; k < end; ++k) {
        f(sorted_[k]);
      }
      int a = 0;
      while (a < Dim && ++c[a] > last[a]) {
        c[a] = first[a];
        ++a;
      }
      if (a == Dim) return;
    }
  }

 private:
  // The cell along axis a of coordinate p, clamped in floating point first: far-away (or
  // non-finite) positions must not overflow. On a periodic axis positions are wrapped into
  // [min, max); rounding may still give -1 or n, and predicted half-step positions may
  // overshoot slightly: the border cell and the periodic shift of its stencil keep those exact
  // too.
  int axisCell(double p, int a) const {
    const double cell = std::floor((p - domain_.min[a]) / size_[a]);
    return cell >= 0.0 ? static_cast<int>(std::min(cell, static_cast<double>(counts_[a] - 1))) : 0;
  }

  // Counting sort of the particles by cell; within a cell in index order.
  void bin(const std::vector<Vec<Dim>>& position) {
    const std::size_t n = position.size();
    cellOfParticle_.resize(n);
    cellStart_.assign(nCells_ + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      cellOfParticle_[i] = cellOf(position[i]);
      ++cellStart_[cellOfParticle_[i] + 1];
    }
    for (std::size_t c = 0; c < nCells_; ++c) cellStart_[c + 1] += cellStart_[c];
    sorted_.resize(n);
    fill_.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted_[fill_[cellOfParticle_[i]]++] = static_cast<std::uint32_t>(i);
  }

  // Calls f(j, shift) for every particle j in the 3^Dim cells around the cell key.
  template <typename F>
  void forEachInStencil(std::uint32_t key, F& f) const {
    std::array<int, Dim> c;
    std::uint32_t rest = key;
    for (int a = Dim - 1; a >= 0; --a) {
      c[a] = static_cast<int>(rest / stride_[a]);
      rest %= stride_[a];
    }
    constexpr int offsets = Dim == 2 ? 9 : 27;
    for (int o = 0; o < offsets; ++o) {
      int digits = o;
      std::uint32_t cell = 0;
      Vec<Dim> shift = Vec<Dim>::Zero();
      bool valid = true;
      for (int a = 0; a < Dim; ++a) {
        int nb = c[a] + digits % 3 - 1;
        digits /= 3;
        if (nb < 0 || nb >= counts_[a]) {
          if (!domain_.periodic[a]) {
            valid = false;
            break;
          }
          shift[a] = nb < 0 ? -length_[a] : length_[a];
          nb = (nb + counts_[a]) % counts_[a];
        }
        cell += static_cast<std::uint32_t>(nb) * stride_[a];
      }
      if (!valid) continue;
      for (std::uint32_t k = cellStart_[cell], end = cellStart_[cell + 1]; k < end; ++k) {
        f(sorted_[k], shift);
      }
    }
  }

  Domain<Dim> domain_;
  std::array<int, Dim> counts_{};
  std::array<double, Dim> size_{};
  std::array<std::uint32_t, Dim> stride_{};
  std::array<double, Dim> length_{};
  std::size_t nCells_ = 0;
  std::vector<std::uint32_t> cellStart_, fill_, sorted_, cellOfParticle_;
};

}  // namespace sph
