#pragma once
// Reading constant/motionProperties: one entry per moving body (its name as in the movingWalls
// of system/preProcessDict), of one of three types. Every motion ends (a time, a displacement,
// an angle or the table's last row); after that the body stays where it is.
//
//   gate:                      # translation at constant velocity
//     type: linear
//     velocity: [0, 0, 1.5]    # m/s
//     startTime: 0             # s (default 0)
//     endDisplacement: 0.25    # m (or endTime: s)
//   flap:                      # rigid rotation about an axis through a point
//     type: rotation
//     centre: [0.5, 0, 0.02]   # m: a point on the axis
//     axis: [0, 1, 0]          # its direction (any length); in 2D (x-z plane) along y: [0, +-1, 0]
//     angularVelocity: 2.0     # rad/s, right-handed about axis (about +y: +z turns to +x)
//     startTime: 0             # s (default 0)
//     endAngle: 0.5            # rad: the angle turned, then it stops (or endTime: s)
//   paddle:                    # displacement against time, interpolated linearly
//     type: table
//     file: paddle.dat         # in constant/ (or an absolute path): lines 't dx dy dz'
//                              #   (s, m from the start position; '#' starts a comment)
//     # positions: [[0, 0, 0, 0], [0.5, 0.1, 0, 0], [1.0, 0, 0, 0]]   # or inline rows
//
// A table needs at least two rows with increasing times; before its first time the body stays at
// the first row, after its last at the last row (so a first row of non-zero displacement moves
// the body there at the start). Velocities are exact: u, omega x (x - c), the slope of the
// table's interval (at a table time, of the interval starting there).
#include <string>
#include <vector>

#include "core/dictionary.h"
#include "motion/motion.h"

namespace sph {

// The motions of dict by body id, for the bodies bodyNames of which bodyMoves says which move;
// a moving body without an entry stays put (a warning). Defined for Dim 2 and 3 (readMotions.cpp).
template <int Dim>
BodyMotions<Dim> readMotions(const Dictionary& dict, const std::vector<std::string>& bodyNames,
                             const std::vector<bool>& bodyMoves);

extern template BodyMotions<2> readMotions<2>(const Dictionary&, const std::vector<std::string>&,
                                              const std::vector<bool>&);
extern template BodyMotions<3> readMotions<3>(const Dictionary&, const std::vector<std::string>&,
                                              const std::vector<bool>&);

}  // namespace sph
