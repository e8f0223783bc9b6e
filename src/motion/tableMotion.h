#pragma once
// A body that follows a table of displacements against time (a wavemaker's paddle signal),
// interpolated linearly: at a table time it is exactly at that row, in between on the straight
// line, before the first time at the first row and after the last time at the last row. Its
// velocity is the slope of the interval it is in (at a table time, of the interval starting
// there); zero outside the table.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/vector.h"
#include "motion/rigidPose.h"

namespace sph {

template <int Dim>
class TableMotion {
 public:
  TableMotion() = default;
  // times strictly increasing, at least two rows (the reader checks both).
  TableMotion(std::vector<double> times, std::vector<Vec<Dim>> displacements)
      : times_(std::move(times)), displacements_(std::move(displacements)) {
    for (std::size_t k = 0; k + 1 < times_.size(); ++k)
      slopes_.push_back((displacements_[k + 1] - displacements_[k]) / (times_[k + 1] - times_[k]));
  }

  const std::vector<double>& times() const { return times_; }
  const std::vector<Vec<Dim>>& displacements() const { return displacements_; }

  Vec<Dim> displacement(double t) const {
    if (!(t > times_.front())) return displacements_.front();
    if (t >= times_.back()) return displacements_.back();
    const std::size_t k = interval(t);
    return displacements_[k] + (t - times_[k]) * slopes_[k];  // exactly row k at t = times_[k]
  }
  Vec<Dim> velocityAt(double t) const {
    if (t < times_.front() || t >= times_.back()) return Vec<Dim>::Zero();
    return slopes_[interval(t)];
  }
  RigidPose<Dim> pose(double t) const {
    return RigidPose<Dim>::translation(displacement(t), velocityAt(t));
  }

 private:
  // k with times_[k] <= t < times_[k + 1], for t inside the table.
  std::size_t interval(double t) const {
    const auto after = std::upper_bound(times_.begin(), times_.end(), t);
    return static_cast<std::size_t>(after - times_.begin()) - 1;
  }

  std::vector<double> times_;
  std::vector<Vec<Dim>> displacements_;
  std::vector<Vec<Dim>> slopes_;  // per interval (m/s)
};

}  // namespace sph
