#pragma once
// Exact summation of doubles (Shewchuk 1997, "Adaptive precision floating-point arithmetic";
// the algorithm of Python's math.fsum): the running sum is kept as a short list of
// non-overlapping partials whose exact sum is the exact sum of everything added, and value()
// rounds it once, correctly. So the result depends only on the set of numbers added: not on
// their order, the thread count, the block split or the memory order of the particles, and two
// partial sums merge exactly (a reduction that a parallel run can combine across ranks).
//
// The partials stay few (two or three for sums of like-signed numbers of similar size), so an
// add costs a few additions. Needs IEEE double arithmetic without extended precision or
// reassociation (x86-64 SSE, no -ffast-math); no multiply is involved, so FMA contraction
// cannot change it either.
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace sph {

class ExactSum {
 public:
  void add(double x) {
    if (x == 0.0) return;
    if (!std::isfinite(x)) {
      special_ += x;  // inf or nan: the sum is that (inf - inf is nan)
      return;
    }
    std::size_t kept = 0;
    for (double y : partials_) {
      if (std::abs(x) < std::abs(y)) std::swap(x, y);
      const double hi = x + y;
      const double lo = y - (hi - x);  // exact: hi + lo == x + y
      if (lo != 0.0) partials_[kept++] = lo;
      x = hi;
    }
    partials_.resize(kept);
    if (x != 0.0) partials_.push_back(x);
  }

  // Adds everything other holds (exactly).
  void merge(const ExactSum& other) {
    for (double p : other.partials_) add(p);
    special_ += other.special_;
  }

  // Numbers whose exact sum is what this holds (its partials, and an inf or nan it met): for
  // another rank to add() and so merge it.
  std::vector<double> terms() const {
    std::vector<double> t = partials_;
    if (special_ != 0.0) t.push_back(special_);  // also when nan
    return t;
  }

  // The exact sum rounded to nearest (ties to even).
  double value() const {
    if (special_ != 0.0) return special_;  // also when nan
    std::size_t n = partials_.size();
    if (n == 0) return 0.0;
    double hi = partials_[--n], lo = 0.0;
    while (n > 0) {
      const double x = hi, y = partials_[--n];
      hi = x + y;
      lo = y - (hi - x);
      if (lo != 0.0) break;
    }
    // Half-way cases: the partials below lo decide the rounding of hi + lo.
    if (n > 0 && ((lo < 0.0 && partials_[n - 1] < 0.0) || (lo > 0.0 && partials_[n - 1] > 0.0))) {
      const double y = lo * 2.0, x = hi + y;
      if (y == x - hi) hi = x;
    }
    return hi;
  }

 private:
  std::vector<double> partials_;  // increasing magnitude, non-overlapping
  double special_ = 0.0;
};

}  // namespace sph
