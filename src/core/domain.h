#pragma once
// The box a case lives in. Fluid particles must stay inside it; prescribed-motion particles are
// exempt. An axis may be periodic (leaving on one side re-enters on the other).
#include <array>

#include "core/vector.h"

namespace sph {

template <int Dim>
struct Domain {
  Vec<Dim> min = Vec<Dim>::Zero();
  Vec<Dim> max = Vec<Dim>::Zero();
  std::array<bool, Dim> periodic{};

  Vec<Dim> length() const { return max - min; }

  bool contains(const Vec<Dim>& p) const {
    for (int a = 0; a < Dim; ++a) {
      if (!periodic[a] && (p[a] < min[a] || p[a] > max[a])) return false;
    }
    return true;
  }

  // Maps a position on a periodic axis back into [min, max).
  void wrap(Vec<Dim>& p) const {
    for (int a = 0; a < Dim; ++a) {
      if (!periodic[a]) continue;
      const double L = max[a] - min[a];
      while (p[a] >= max[a]) p[a] -= L;
      while (p[a] < min[a]) p[a] += L;
      if (p[a] >= max[a]) p[a] = min[a];  // -tiny + L rounds to max: that is min
    }
  }
};

}  // namespace sph
