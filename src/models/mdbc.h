#pragma once
// Modified dynamic boundary conditions (mDBC; English, Dominguez, Vacondio, Crespo, Stansby,
// Lind, Chiapponi & Gomez-Gesteira 2021, "Modified dynamic boundary conditions (mDBC) for
// general-purpose SPH", Comp. Part. Mech. 9, 1-15): a boundary particle takes
// the density of the water at its ghost node (its mirror image in the wall's face, inside the
// water), extrapolated back to the particle, instead of integrating its own continuity equation.
// The wall then pushes on the water with the water's own pressure, the gap that dynamic
// boundary particles open in front of a wall closes, and the pressure a wall sensor reads is
// the water's (doc/design.md section 4.5).
//
// At the ghost node g, over the fluid particles j within the support, the first-order
// (linearly consistent) interpolation of Liu & Liu (2006, "Restoring particle consistency in
// smoothed particle hydrodynamics", Appl. Numer. Math. 56, 19-36) solves
//   [ sum V_j W_gj        sum V_j r_j^T W_gj    ] [ rho_g      ]   [ sum m_j W_gj    ]
//   [ sum V_j grad W_gj   sum V_j grad W_gj r_j^T] [ grad rho_g ] = [ sum m_j grad W_gj ]
// (r_j = x_j - x_g, V_j = m_j / rho_j, grad W_gj its gradient at g), exact for a density
// linear in space; then rho_b = rho_g + (x_b - x_g) . grad rho_g. Where the system is
// ill-conditioned (|det| below 1e-3: few water particles near the ghost, or all on one
// side of it) the Shepard value sum m_j W_gj / sum V_j W_gj stands for rho_b; with no water there
// the particle is at rho0. As for dynamic boundary particles, the density is never below rho0,
// so that a wall never pulls water towards it (section 4.5).
//
// Sums run in neighbour-id order, so that the result does not depend on memory order, threads
// or when the cells were last built (section 7).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "core/domain.h"
#include "core/errors.h"
#include "core/vector.h"
#include "kernels/withKernel.h"
#include "models/modelSettings.h"
#include "models/pairState.h"
#include "models/tait.h"
#include "motion/rigidPose.h"
#include "neighbours/neighbourList.h"
#include "particles/particleSet.h"

namespace sph {

// The determinant of the ghost node's system below which it counts as ill-conditioned. The
// system is dimensionless (row and column scales cancel) and its determinant is about 1 where the
// water fills the ghost's support, so 1e-3 leaves the first order to a support at least partly
// filled around the ghost.
inline constexpr double mdbcDeterminantLimit = 1e-3;

// The density of a boundary particle at offset from its ghost node g (x_b - x_g), and the
// water's velocity there, from the water around g: each neighbour (its position relative to g,
// mass, density, velocity) in a fixed order.
template <int Dim, typename Kernel>
struct GhostInterpolation {
  using Matrix = Eigen::Matrix<double, Dim + 1, Dim + 1>;
  using Vector = Eigen::Matrix<double, Dim + 1, 1>;
  Matrix a = Matrix::Zero();
  Vector b = Vector::Zero();
  Vec<Dim> momentum = Vec<Dim>::Zero();  // sum V_j v_j W_gj: the Shepard velocity's numerator

  void add(const Kernel& kernel, const Vec<Dim>& r, double mass, double density,
           const Vec<Dim>& velocity) {
    const double distance = r.norm();
    const double w = kernel.W(distance);
    const Vec<Dim> grad = -kernel.gradFactor(distance) * r;  // grad W at g: (x_g - x_j) F
    const double volume = mass / density;
    a(0, 0) += volume * w;
    a.template block<1, Dim>(0, 1) += volume * w * r.transpose();
    a.template block<Dim, 1>(1, 0) += volume * grad;
    a.template block<Dim, Dim>(1, 1) += volume * grad * r.transpose();
    b(0) += mass * w;
    b.template tail<Dim>() += mass * grad;
    momentum += volume * w * velocity;
  }

  // The water's velocity at the ghost node (Shepard), zero with no water there.
  Vec<Dim> velocity() const { return a(0, 0) > 0.0 ? Vec<Dim>(momentum / a(0, 0)) : Vec<Dim>::Zero(); }

  double density(const Vec<Dim>& offset, double rho0) const {
    if (!(a(0, 0) > 0.0)) return rho0;  // no water near the ghost
    double rho;
    if (std::abs(a.determinant()) >= mdbcDeterminantLimit) {
      const Vector x = a.partialPivLu().solve(b);
      rho = x(0) + offset.dot(x.template tail<Dim>());
    } else {
      rho = b(0) / a(0, 0);
    }
    return std::max(rho, rho0);
  }
};

// Free slip: the water's velocity at the ghost node relative to the wall's, mirrored in the faces
// the ghost was mirrored in (the axes of the body's reference pose where its offset is not zero),
// the wall's added back: the tangential part kept, the normal part reversed.
template <int Dim>
Vec<Dim> freeSlipVelocity(const Vec<Dim>& wall, const Vec<Dim>& water, const Vec<Dim>& offset,
                          const Mat<Dim>& rotation) {
  Vec<Dim> relative = rotation.transpose() * (water - wall);
  for (int a = 0; a < Dim; ++a)
    if (offset[a] != 0.0) relative[a] = -relative[a];
  return wall + rotation * relative;
}

// boundary.noPenetration: a fluid particle found behind the wall's first layer of particles
// (more than dx/2 behind the faces of its nearest boundary particle) is put back on a face, its
// velocity's part into that face (relative to the wall's) removed: a kinematic wall, the last
// line behind the pressure that mDBC gives the wall, for a thin fast jet whose ghost nodes see
// too little water to push it back (doc/design.md section 4.5). Between the face and the first
// layer the wall's own pressure acts on it still, and water pressed against a wall dips there in
// an ordinary flow (on damBreak3D at dx = 0.04 m, putting such water back on the face too moved
// it 20 times a step; from behind the first layer, 0.3 times). The faces are those the
// particle's ghost node was mirrored in (as free slip mirrors the velocity: the axes of the
// body's reference pose where the ghost offset is not zero, each face halfway to the ghost);
// behind means behind every one of them, so that water beside a convex edge, behind one face's
// plane but in front of the other, is not moved. Behind a convex edge (an obstacle's: no wall
// particle in front of either face) it goes back on the face it is least behind,
// the shortest way out, keeping its velocity along that face: put on the edge itself with no
// velocity into either face, water running over an obstacle's top edge stopped there and
// doubled damBreak3D's P3 and P4 peaks (design 4.5). In a concave corner (a tank's: the walls
// go on in front of the faces) it goes back on every face, as one face would leave it inside
// the other wall, where the corner particle, still the nearest, no longer counts it behind (on
// damBreak3D water went through the end wall under the roof so). Returns how many it put back.
// Between steps, at the step's end; the lists valid for it (not stale).
template <int Dim>
long keepFluidInFrontOfWalls(ParticleSet<Dim>& p, const NeighbourList<Dim>& list,
                             const BodyPoses<Dim>& poses, double dx) {
  const long n = static_cast<long>(p.size());
  long putBack = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : putBack)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (p.kind[i] != Kind::fluid) continue;
    // The nearest boundary neighbour (the first in list order among equals).
    double nearest2 = std::numeric_limits<double>::infinity();
    std::uint32_t b = 0;
    Vec<Dim> shift = Vec<Dim>::Zero();
    for (const std::uint32_t* e = list.begin(i); e != list.end(i); ++e) {
      if (!NeighbourList<Dim>::isBoundary(*e)) continue;
      const std::uint32_t j = NeighbourList<Dim>::index(*e);
      const double r2 = (p.position[i] - (p.position[j] + list.shift(*e))).squaredNorm();
      if (r2 < nearest2) {
        nearest2 = r2;
        b = j;
        shift = list.shift(*e);
      }
    }
    if (nearest2 == std::numeric_limits<double>::infinity()) continue;
    // In the body's reference frame: the offset's axes are the faces'.
    const Mat<Dim>& rotation = poses.of(p.body[b]).rotation;
    const Vec<Dim>& offset = p.ghostOffset[b];
    Vec<Dim> x = rotation.transpose() * (p.position[i] - (p.position[b] + shift));
    // How far behind each face, and the face it is least behind.
    int face = -1;
    double leastDepth = std::numeric_limits<double>::infinity();
    bool behind = true;
    for (int a = 0; a < Dim; ++a) {
      if (offset[a] == 0.0) continue;
      const double depth = (0.5 * offset[a] - x[a]) * (offset[a] > 0.0 ? 1.0 : -1.0);
      behind = behind && depth > 0.5 * dx;
      if (depth < leastDepth) {
        leastDepth = depth;
        face = a;
      }
    }
    if (!behind || face < 0) continue;
    // A concave corner: a wall particle (of any body: an obstacle on a floor makes one too) in
    // front of one of b's faces.
    bool concave = false;
    for (const std::uint32_t* e = list.begin(i); e != list.end(i) && !concave; ++e) {
      const std::uint32_t j = NeighbourList<Dim>::index(*e);
      if (!NeighbourList<Dim>::isBoundary(*e)) continue;
      const Vec<Dim> y =
          rotation.transpose() * (p.position[j] + list.shift(*e) - (p.position[b] + shift));
      for (int a = 0; a < Dim; ++a)
        if (offset[a] != 0.0 && y[a] * (offset[a] > 0.0 ? 1.0 : -1.0) > 0.5 * dx) concave = true;
    }
    Vec<Dim> v = rotation.transpose() * (p.velocity[i] - p.velocity[b]);
    for (int a = 0; a < Dim; ++a) {
      if (offset[a] == 0.0 || (!concave && a != face)) continue;
      x[a] = 0.5 * offset[a];
      if (v[a] * offset[a] < 0.0) v[a] = 0.0;  // into the wall
    }
    p.position[i] = p.position[b] + shift + rotation * x;
    p.velocity[i] = p.velocity[b] + rotation * v;
    ++putBack;
  }
  return putBack;
}

template <int Dim>
class MdbcBoundary {
 public:
  // Every boundary particle of p needs a ghost offset (walls with `layout: lattice`);
  // otherwise InputError naming where they come from.
  MdbcBoundary(const ModelSettings& settings, double h, const ParticleSet<Dim>& p)
      : apply_(withKernelType<Dim>(settings.kernel,
                                   []<typename Kernel>() -> Apply { return &update<Kernel>; })),
        h_(h),
        freeSlip_(settings.boundarySlip == BoundarySlip::free) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      // Free slip changes the velocity the pair terms see, which the moving bodies' power
      // (models/boundaryPower.h) reads as the body's own: not yet for moving bodies.
      if (freeSlip_ && p.kind[i] == Kind::movingBoundary) {
        throw InputError(
            "system/sphSchemes: boundary.slip: free is for fixed walls only (the case has a "
            "moving body); use slip: none");
      }
      if (isBoundary(p.kind[i]) && (p.ghostOffset.size() != p.size() || p.ghostOffset[i].isZero())) {
        throw InputError(fmt::format(
            "boundary particle id {} has no ghostOffset: the mDBC boundary model of "
            "system/sphSchemes needs walls laid on the lattice (layout: lattice in "
            "system/preProcessDict; rerun preProcess)",
            p.id[i]));
      }
    }
  }

  // Sets the density, P/rho^2 and sound speed of every boundary particle in state (positions
  // x of the evaluated state, the bodies at poses) from the water at its ghost node. The
  // cells of list must be valid for x (list not stale).
  void operator()(std::vector<PairState<Dim>>& state, const ParticleSet<Dim>& p,
                  const BodyPoses<Dim>& poses, const NeighbourList<Dim>& list,
                  const Domain<Dim>& domain, const Tait& eos) const {
    apply_(state, p, poses, list, domain, eos, h_, freeSlip_);
  }

 private:
  using Apply = void (*)(std::vector<PairState<Dim>>&, const ParticleSet<Dim>&,
                         const BodyPoses<Dim>&, const NeighbourList<Dim>&, const Domain<Dim>&,
                         const Tait&, double, bool);

  struct Neighbour {
    std::int64_t id;
    std::uint32_t index;
    Vec<Dim> r;  // x_j (its image across a periodic side) - x_g
  };

  template <typename Kernel>
  static void update(std::vector<PairState<Dim>>& state, const ParticleSet<Dim>& p,
                     const BodyPoses<Dim>& poses, const NeighbourList<Dim>& list,
                     const Domain<Dim>& domain, const Tait& eos, double h, bool freeSlip) {
    const Kernel kernel(h);
    const long n = static_cast<long>(p.size());
#pragma omp parallel
    {
      std::vector<Neighbour> near;
#pragma omp for schedule(dynamic, 64)
      for (long ii = 0; ii < n; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (!isBoundary(p.kind[i])) continue;
        PairState<Dim>& s = state[i];
        // Deeper than a support behind the wall's face (its ghost more than two supports
        // away: the inside of a filled solid, layers: fill), no water on the water side
        // reaches it. It stays at rest at rho0: its ghost's water, far out, says nothing about
        // the wall, and water that got into the solid would be compressed by the ghosts'
        // velocities (free slip) until it broke the run (damBreak3D at dx = 0.02 m: 1.3 rho0
        // at 0.463 s; doc/design.md 4.5).
        if (p.ghostOffset[i].squaredNorm() > 4.0 * kernel.support2) {
          s.density = eos.rho0;
          s.pressureOverRho2 = eos.pressure(eos.rho0) / (eos.rho0 * eos.rho0);
          s.soundSpeed = eos.soundSpeed(eos.rho0);
          continue;
        }
        const Vec<Dim> offset = poses.of(p.body[i]).rotation * p.ghostOffset[i];
        Vec<Dim> ghost = state[i].position + offset;
        domain.wrap(ghost);  // the cells hold positions in [min, max) of a periodic axis
        near.clear();
        list.cells().forEachCandidate(ghost, [&](std::uint32_t j, const Vec<Dim>& shift) {
          if (p.kind[j] != Kind::fluid) return;
          const Vec<Dim> r = state[j].position + shift - ghost;
          if (r.squaredNorm() < kernel.support2) near.push_back({p.id[j], j, r});
        });
        std::sort(near.begin(), near.end(),
                  [](const Neighbour& a, const Neighbour& b) { return a.id < b.id; });
        GhostInterpolation<Dim, Kernel> at;
        for (const Neighbour& q : near)
          at.add(kernel, q.r, state[q.index].mass, state[q.index].density, state[q.index].velocity);
        const double rho = at.density(-offset, eos.rho0);
        s.density = rho;
        s.pressureOverRho2 = eos.pressure(rho) / (rho * rho);
        s.soundSpeed = eos.soundSpeed(rho);
        if (freeSlip) {
          s.velocity = freeSlipVelocity<Dim>(s.velocity, at.velocity(), p.ghostOffset[i],
                                             poses.of(p.body[i]).rotation);
        }
      }
    }
  }

  Apply apply_;
  double h_;
  bool freeSlip_;
};

}  // namespace sph
