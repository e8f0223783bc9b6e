// The mDBC boundary model (src/models/mdbc.h):
// - the ghost node's first-order interpolation is exact for a density linear in space, in 2D
//   and 3D, for both kernels: the extrapolated boundary density equals the field at the
//   boundary particle to rounding (1e-9 of rho0), where a Shepard average would be off by the
//   field's change across the offset;
// - with too few water particles for the first-order system (one) it falls back to the
//   Shepard value; with none the particle is at rho0; it never goes below rho0;
// - free slip mirrors the water's velocity in the wall (in a corner in both faces), relative to
//   a moving wall and in a turned body's frame;
// - on a box tank laid on the lattice, every boundary particle's ghost node lies in the water,
//   dx/2 or more in front of the faces: the floor's layers mirror in the floor, the corner
//   blocks on the diagonal;
// - a shape laid on the lattice (a circle obstacle in 2D, a box container given as a shape):
//   its particles are lattice points on the surface or up to two spacings behind it, each
//   mirrored in the face dx/2 in front of the surface, so its ghost node stands dx/2 beyond
//   the face by as much as the particle stands behind it;
// - a particle deeper than a support behind the face stays at rest at rho0;
// - boundary.noPenetration puts a fluid particle found behind the face back on it, without
//   its velocity into the wall, and leaves the water in front of the face alone.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "geometry/initialParticles.h"
#include "kernels/kernels.h"
#include "models/mdbc.h"
#include "models/pairState.h"
#include "neighbours/neighbourList.h"
#include "testSupport.h"

namespace {

using namespace sph;
namespace fs = std::filesystem;

constexpr double rho0 = 1000.0;

// Water on the lattice around a ghost node at the origin (full support), density
// rho0 (1 + slope . x), each particle's volume dx^Dim; the boundary particle at offset.
template <int Dim, typename Kernel>
double extrapolated(const Vec<Dim>& slope, const Vec<Dim>& offset, double dx, double hdx,
                    const Vec<Dim>& shift = Vec<Dim>::Zero()) {
  const Kernel kernel(hdx * dx);
  GhostInterpolation<Dim, Kernel> at;
  const int reach = static_cast<int>(std::ceil(kernel.support / dx)) + 1;
  const double volume = std::pow(dx, Dim);
  const auto addAt = [&](const Vec<Dim>& r) {
    if (r.squaredNorm() >= kernel.support2) return;
    const double rho = rho0 * (1.0 + slope.dot(r));
    at.add(kernel, r, rho * volume, rho, Vec<Dim>::Zero());
  };
  for (int i = -reach; i <= reach; ++i) {
    for (int k = -reach; k <= reach; ++k) {
      if constexpr (Dim == 2) {
        addAt(Vec<Dim>(i * dx, k * dx) + shift);
      } else {
        for (int j = -reach; j <= reach; ++j) addAt(Vec<Dim>(i * dx, j * dx, k * dx) + shift);
      }
    }
  }
  return at.density(offset, 0.0);
}

fs::path writeCase(const std::string& name, const std::string& preProcessDict) {
  const fs::path dir = fs::path(SPH_BINARY_DIR) / "testRuns" / "mdbcTest" / name;
  fs::remove_all(dir);
  fs::create_directories(dir / "system");
  fs::create_directories(dir / "constant");
  std::ofstream(dir / "system" / "preProcessDict") << preProcessDict;
  std::ofstream(dir / "constant" / "fluidProperties") << "rho0: 1000\nc0: 20\ng: [0, 0, -9.81]\n";
  return dir;
}

template <typename Kernel, int Dim>
void expectLinearFieldExact() {
  const double dx = 0.01;
  Vec<Dim> slope = Vec<Dim>::Constant(0.3);
  slope[Dim - 1] = -2.0;  // denser downwards, as under gravity (per metre)
  Vec<Dim> offset = Vec<Dim>::Zero();
  offset[Dim - 1] = -5.0 * dx;  // the third layer below the floor
  offset[0] = -0.5 * dx;
  const Vec<Dim> shift = Vec<Dim>::Constant(0.37 * dx);  // the ghost off the lattice
  const double exact = rho0 * (1.0 + slope.dot(offset));
  const double got = extrapolated<Dim, Kernel>(slope, offset, dx, 1.3, shift);
  EXPECT_NEAR(got, exact, 1e-9 * rho0) << Kernel::name << " " << Dim << "D";
  // A Shepard value would miss by the field's change over the offset: the test can tell.
  EXPECT_GT(std::abs(exact - rho0), 1e-3 * rho0);
}

TEST(Mdbc, FirstOrderGhostInterpolationIsExactForALinearDensity) {
  expectLinearFieldExact<CubicSpline<2>, 2>();
  expectLinearFieldExact<WendlandC2<2>, 2>();
  expectLinearFieldExact<CubicSpline<3>, 3>();
  expectLinearFieldExact<WendlandC2<3>, 3>();
}

// Free slip: the water's velocity at the ghost node (Shepard: a uniform velocity exactly), its
// tangential part kept and its normal part reversed relative to the wall; in a corner both.
TEST(Mdbc, FreeSlipMirrorsTheWatersVelocityInTheWall) {
  const CubicSpline<2> kernel(0.013);
  GhostInterpolation<2, CubicSpline<2>> at;
  const Vec<2> water(0.8, -0.3);
  for (const Vec<2>& r : {Vec<2>(0.004, 0.002), Vec<2>(-0.006, 0.001), Vec<2>(0.0, -0.009)})
    at.add(kernel, r, 1000.0 * 1e-4, 1000.0, water);
  EXPECT_NEAR((at.velocity() - water).norm(), 0.0, 1e-15);

  const Mat<2> identity = Mat<2>::Identity();
  const Vec<2> floor = freeSlipVelocity<2>(Vec<2>::Zero(), water, Vec<2>(0.0, 0.03), identity);
  EXPECT_EQ(floor, Vec<2>(0.8, 0.3)) << "along the floor kept, into it reversed";
  const Vec<2> corner = freeSlipVelocity<2>(Vec<2>::Zero(), water, Vec<2>(0.02, 0.03), identity);
  EXPECT_EQ(corner, Vec<2>(-0.8, 0.3));
  // A wall moving at (0.1, 0.2): relative to it the water moves at (0.7, -0.5).
  const Vec<2> moving = freeSlipVelocity<2>(Vec<2>(0.1, 0.2), water, Vec<2>(0.0, 0.03), identity);
  EXPECT_NEAR((moving - Vec<2>(0.8, 0.7)).norm(), 0.0, 1e-15);
  // A body turned by 90 degrees: its reference z axis (the floor's normal) now points along +x.
  Mat<2> turned;
  turned << 0.0, 1.0, -1.0, 0.0;
  const Vec<2> rotated = freeSlipVelocity<2>(Vec<2>::Zero(), water, Vec<2>(0.0, 0.03), turned);
  EXPECT_NEAR((rotated - Vec<2>(-0.8, -0.3)).norm(), 0.0, 1e-15);
}

TEST(Mdbc, FewWaterParticlesGiveShepardNoneGiveRho0AndNeverBelowRho0) {
  const CubicSpline<2> kernel(0.013);
  GhostInterpolation<2, CubicSpline<2>> none;
  EXPECT_EQ(none.density(Vec<2>(0.0, -0.01), rho0), rho0);

  GhostInterpolation<2, CubicSpline<2>> one;  // one particle: the first-order system is singular
  one.add(kernel, Vec<2>(0.004, 0.002), 1010.0 * 1e-4, 1010.0, Vec<2>::Zero());
  EXPECT_NEAR(one.density(Vec<2>(0.0, -0.01), rho0), 1010.0, 1e-9);

  GhostInterpolation<2, CubicSpline<2>> thin;
  thin.add(kernel, Vec<2>(0.004, 0.002), 990.0 * 1e-4, 990.0, Vec<2>::Zero());
  EXPECT_EQ(thin.density(Vec<2>(0.0, -0.01), rho0), rho0) << "a wall never pulls the water";
}

// Inside a filled solid (layers: fill): a boundary particle whose ghost node lies more than two
// supports away, deeper than a support behind the face, stays at rho0 and at the wall's
// velocity, though its ghost stands in denser moving water; one on the surface takes the
// water's density and (free slip) its mirrored velocity. Water with h = 1.3 dx above a floor.
// Appends a particle to p: at x, of kind (fluid: body 1, else 0), with its ghost offset,
// velocity, density and mass; ids in order.
void addParticle(ParticleSet<2>& p, const Vec<2>& x, Kind kind, const Vec<2>& ghost,
                 const Vec<2>& v, double density, double mass) {
  p.position.push_back(x);
  p.ghostOffset.push_back(ghost);
  p.velocity.push_back(v);
  p.density.push_back(density);
  p.mass.push_back(mass);
  p.kind.push_back(kind);
  p.body.push_back(kind == Kind::fluid ? 1 : 0);
  p.id.push_back(static_cast<std::int64_t>(p.id.size()));
}

TEST(Mdbc, ParticlesDeeperThanASupportStayAtRestAtRho0) {
  const double dx = 0.01, h = 1.3 * dx;
  ParticleSet<2> p;
  const auto add = [&](const Vec<2>& x, Kind kind, const Vec<2>& ghost, const Vec<2>& v) {
    addParticle(p, x, kind, ghost, v, kind == Kind::fluid ? 1010.0 : rho0, 1010.0 * dx * dx);
  };
  // On the floor's surface (ghost dx above it) and 5 dx under it (ghost 11 dx above: beyond
  // the two supports of 5.2 dx).
  add(Vec<2>(0.0, 0.0), Kind::fixedBoundary, Vec<2>(0.0, dx), Vec<2>::Zero());
  add(Vec<2>(0.0, -5.0 * dx), Kind::fixedBoundary, Vec<2>(0.0, 11.0 * dx), Vec<2>::Zero());
  for (int i = -10; i <= 10; ++i)
    for (int k = 1; k <= 15; ++k)
      add(Vec<2>(i * dx, k * dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(0.5, -0.2));
  Domain<2> domain;
  domain.min = Vec<2>(-0.2, -0.2);
  domain.max = Vec<2>(0.2, 0.3);
  NeighbourList<2> list{domain, 2.0 * h, 0.2 * 2.0 * h};
  list.build(p.position, p.id, p.kind);
  const Tait eos(rho0, 7.0, 20.0);
  std::vector<PairState<2>> state;
  packState(p.position, p.velocity, p.density, p, eos, state);
  ModelSettings settings;
  settings.boundary = BoundaryModel::mDBC;
  settings.boundarySlip = BoundarySlip::free;
  MdbcBoundary<2>(settings, h, p)(state, p, BodyPoses<2>{}, list, domain, eos);
  EXPECT_NEAR(state[0].density, 1010.0, 1e-9);
  EXPECT_NEAR((state[0].velocity - Vec<2>(0.5, 0.2)).norm(), 0.0, 1e-12);
  EXPECT_EQ(state[1].density, rho0);
  EXPECT_EQ(state[1].pressureOverRho2, 0.0);
  EXPECT_EQ(state[1].velocity, Vec<2>::Zero());
}

// The 2D particles of a noPenetration test, all at rho0 on a lattice of dx = 0.01 m, and one
// keepFluidInFrontOfWalls on them.
struct NoPenetrationCase {
  static constexpr double dx = 0.01;
  ParticleSet<2> p;

  std::size_t add(const Vec<2>& x, Kind kind, const Vec<2>& ghost, const Vec<2>& v) {
    addParticle(p, x, kind, ghost, v, rho0, rho0 * dx * dx);
    return p.size() - 1;
  }

  long keepFluidInFront() {
    Domain<2> domain;
    domain.min = Vec<2>(-0.2, -0.2);
    domain.max = Vec<2>(0.2, 0.3);
    const double h = 1.3 * dx;
    NeighbourList<2> list{domain, 2.0 * h, 0.2 * 2.0 * h};
    list.build(p.position, p.id, p.kind);
    return keepFluidInFrontOfWalls(p, list, BodyPoses<2>{}, dx);
  }
};

// A floor of three lattice layers (z = 0, -dx, -2dx; the face at z = dx/2) under four fluid
// particles: one a spacing above the floor (in front of the face: left alone), one between the
// face and the first layer (the wall's pressure acts on it: left alone), one that got 0.2 dx
// below the first layer moving down and along (put back on the face, its downward velocity
// removed, the along kept), one that got between the second and third layers rising (put
// back, its velocity kept: it is leaving the wall).
TEST(Mdbc, NoPenetrationPutsFluidBehindTheFaceBackOnIt) {
  NoPenetrationCase c;
  const double dx = c.dx;
  for (int i = -10; i <= 10; ++i)
    for (int layer = 0; layer < 3; ++layer)
      c.add(Vec<2>(i * dx, -layer * dx), Kind::fixedBoundary,
            Vec<2>(0.0, (2 * layer + 1) * dx), Vec<2>::Zero());
  const std::size_t inFront = c.add(Vec<2>(0.001, dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(0.5, -1.0));
  const std::size_t inTheFace =
      c.add(Vec<2>(-0.031, 0.2 * dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(0.5, -1.0));
  const std::size_t through =
      c.add(Vec<2>(0.031, -0.2 * dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(0.5, -1.0));
  const std::size_t leaving =
      c.add(Vec<2>(-0.052, -1.6 * dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(0.3, 2.0));
  EXPECT_EQ(c.keepFluidInFront(), 2);
  const ParticleSet<2>& p = c.p;
  EXPECT_EQ(p.position[inFront], Vec<2>(0.001, dx));
  EXPECT_EQ(p.velocity[inFront], Vec<2>(0.5, -1.0));
  EXPECT_EQ(p.position[inTheFace], Vec<2>(-0.031, 0.2 * dx));
  EXPECT_EQ(p.velocity[inTheFace], Vec<2>(0.5, -1.0));
  EXPECT_NEAR((p.position[through] - Vec<2>(0.031, 0.5 * dx)).norm(), 0.0, 1e-15);
  EXPECT_EQ(p.velocity[through], Vec<2>(0.5, 0.0));
  EXPECT_NEAR((p.position[leaving] - Vec<2>(-0.052, 0.5 * dx)).norm(), 0.0, 1e-15);
  EXPECT_EQ(p.velocity[leaving], Vec<2>(0.3, 2.0));
}

// Beside a convex edge (a solid in x <= 0, z <= 0, its edge particle mirrored in both faces):
// water behind the top face's first layer but in front of the side face is where it may be;
// water behind both first layers, less behind the top face (0.6 dx) than the side (0.7 dx), is
// put back on the top face only, keeping its velocity along it (into the side face too).
TEST(Mdbc, NoPenetrationLeavesWaterBesideAConvexEdge) {
  NoPenetrationCase c;
  const double dx = c.dx;
  c.add(Vec<2>(0.0, 0.0), Kind::fixedBoundary, Vec<2>(dx, dx), Vec<2>::Zero());
  c.add(Vec<2>(0.0, -dx), Kind::fixedBoundary, Vec<2>(dx, 0.0), Vec<2>::Zero());
  c.add(Vec<2>(-dx, 0.0), Kind::fixedBoundary, Vec<2>(0.0, dx), Vec<2>::Zero());
  const std::size_t beside =
      c.add(Vec<2>(0.8 * dx, -0.3 * dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(-1.0, -1.0));
  const std::size_t inside =
      c.add(Vec<2>(-0.2 * dx, -0.1 * dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(-1.0, -0.5));
  EXPECT_EQ(c.keepFluidInFront(), 1);
  const ParticleSet<2>& p = c.p;
  EXPECT_EQ(p.position[beside], Vec<2>(0.8 * dx, -0.3 * dx));
  EXPECT_EQ(p.velocity[beside], Vec<2>(-1.0, -1.0));
  EXPECT_NEAR((p.position[inside] - Vec<2>(-0.2 * dx, 0.5 * dx)).norm(), 0.0, 1e-15);
  EXPECT_EQ(p.velocity[inside], Vec<2>(-1.0, 0.0));
}

// In a tank's concave corner (floor z <= 0 and wall x <= 0, three layers each; the corner
// particles mirrored in both faces): water that got behind both first layers goes back on both
// faces, into the tank, its velocity into either wall removed; one face would leave it inside
// the other wall.
TEST(Mdbc, NoPenetrationPutsWaterInAConcaveCornerBackOnBothFaces) {
  NoPenetrationCase c;
  const double dx = c.dx;
  for (int i = -2; i <= 8; ++i)
    for (int k = -2; k <= 8; ++k) {
      if (i > 0 && k > 0) continue;  // the tank's inside
      const Vec<2> ghost((i <= 0 ? 1 - 2 * i : 0) * dx, (k <= 0 ? 1 - 2 * k : 0) * dx);
      c.add(Vec<2>(i * dx, k * dx), Kind::fixedBoundary, ghost, Vec<2>::Zero());
    }
  const std::size_t inside =
      c.add(Vec<2>(-0.15 * dx, -0.1 * dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(-1.0, -0.5));
  const std::size_t inTheTank =
      c.add(Vec<2>(2.0 * dx, 2.0 * dx), Kind::fluid, Vec<2>::Zero(), Vec<2>(-1.0, -0.5));
  EXPECT_EQ(c.keepFluidInFront(), 1);
  const ParticleSet<2>& p = c.p;
  EXPECT_NEAR((p.position[inside] - Vec<2>(0.5 * dx, 0.5 * dx)).norm(), 0.0, 1e-15);
  EXPECT_EQ(p.velocity[inside], Vec<2>(0.0, 0.0));
  EXPECT_EQ(p.position[inTheTank], Vec<2>(2.0 * dx, 2.0 * dx));
}

// The box tank of the lattice tests: 0.3 m x 0.2 m, water 0.1 m deep, at dx = 0.01 m.
const std::string boxCase =
    "dimension: 2\ndx: 0.01\ndomain: {min: [-0.1, 0, -0.1], max: [0.4, 0, 0.3]}\n"
    "fluidBlocks:\n  water: {min: [0, 0, 0], max: [0.3, 0, 0.1]}\n";

// The ghost node of a particle at x of that tank: mirrored in every face (dx/2 in front of the
// wall lines x = 0, x = 0.3 and z = 0) that it lies behind.
void expectBoxMirror(const io::Vec3& x, const io::Vec3& offset) {
  const double dx = 0.01;
  const double ex = x[0] < 0.5 * dx ? dx - x[0] : x[0] > 0.3 - 0.5 * dx ? 0.59 - x[0] : x[0];
  const double ez = x[2] < 0.5 * dx ? dx - x[2] : x[2];
  EXPECT_NEAR(x[0] + offset[0], ex, 1e-9 * dx) << "particle at (" << x[0] << ", " << x[2] << ")";
  EXPECT_NEAR(x[2] + offset[2], ez, 1e-9 * dx) << "particle at (" << x[0] << ", " << x[2] << ")";
}

TEST(Mdbc, LatticeWallsOfABoxMirrorInItsFaces) {
  const io::ParticleFileData p = geometry::initialParticles(writeCase(
      "box", boxCase + "walls:\n  tank: {type: box, min: [0, 0, 0], max: [0.3, 0, 0.2], open: "
                       "[zMax], layout: lattice, layers: 3}\n")).particles;
  ASSERT_EQ(p.ghostOffset.size(), p.size());
  const double dx = 0.01;
  std::size_t boundary = 0, corners = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& x = p.position[i];
    const auto& o = p.ghostOffset[i];
    if (p.kind[i] == 0) {
      EXPECT_EQ(o[0], 0.0);
      EXPECT_EQ(o[2], 0.0);
      continue;
    }
    ++boundary;
    // On the lattice, within the three layers.
    EXPECT_NEAR(x[0] / dx, std::round(x[0] / dx), 1e-9);
    EXPECT_NEAR(x[2] / dx, std::round(x[2] / dx), 1e-9);
    expectBoxMirror(x, o);
    if (o[0] != 0.0 && o[2] != 0.0) ++corners;
  }
  // The floor's layers 31, 33 and 35 long (each one spacing longer at both ends than the one in
  // front), the side walls' 21, 23 and 25 high, less the point each shares with the floor.
  EXPECT_EQ(boundary, (31u + 33u + 35u) + 2u * (20u + 22u + 24u));
  EXPECT_EQ(corners, 2u * 9u) << "two corner blocks of 3 x 3";
}

TEST(Mdbc, LatticeShapeWallsMirrorInTheFaceHalfASpacingOut) {
  const double dx = 0.01, radius = 0.0713, cx = 0.2031, cz = 0.2017;
  const io::ParticleFileData p = geometry::initialParticles(writeCase(
      "circle", "dimension: 2\ndx: 0.01\ndomain: {min: [-0.1, 0, -0.1], max: [0.5, 0, 0.5]}\n"
                "shapes:\n"
                "  - {name: water, role: fluid, type: box, min: [0, 0, 0.35], max: [0.1, 0, 0.45]}\n"
                "  - {name: post, role: fixedWall, type: sphere, centre: [0.2031, 0, 0.2017], "
                "radius: 0.0713, fluidSide: outside, layout: lattice}\n")).particles;
  ASSERT_EQ(p.ghostOffset.size(), p.size());
  std::size_t onSurface = 0, behind = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] == 0) continue;
    const double x = p.position[i][0], z = p.position[i][2];
    EXPECT_NEAR(x / dx, std::round(x / dx), 1e-9) << "on the lattice";
    EXPECT_NEAR(z / dx, std::round(z / dx), 1e-9) << "on the lattice";
    const double r = std::hypot(x - cx, z - cz);
    const double gx = x + p.ghostOffset[i][0], gz = z + p.ghostOffset[i][2];
    const double rg = std::hypot(gx - cx, gz - cz);
    EXPECT_LE(r, radius + 1e-9) << "inside the circle (its solid side)";
    EXPECT_GE(r, radius - 2 * dx - 1e-9) << "within three layers";
    EXPECT_NEAR(rg - (radius + 0.5 * dx), (radius + 0.5 * dx) - r, 1e-9)
        << "particle at (" << x << ", " << z << ")";
    ++(radius - r < 1e-9 ? onSurface : behind);
  }
  // The band of depth 2 dx of the disc, about 2 pi r (2 dx) / dx^2 lattice points.
  const double band = std::numbers::pi * (radius * radius - (radius - 2 * dx) * (radius - 2 * dx)) / (dx * dx);
  EXPECT_GT(static_cast<double>(behind), 0.8 * band);
  EXPECT_LT(static_cast<double>(behind), 1.2 * band + 2 * std::numbers::pi * radius / dx);
}

TEST(Mdbc, LatticeBoxShapeMirrorsItsFacesAsTheNamedWall) {
  const io::ParticleFileData p = geometry::initialParticles(writeCase(
      "boxShape", boxCase + "shapes:\n  - {name: tank, role: fixedWall, type: box, min: [0, 0, "
                            "0], max: [0.3, 0, 0.2], fluidSide: inside, layout: lattice}\n"))
                                   .particles;
  ASSERT_EQ(p.ghostOffset.size(), p.size());
  const double dx = 0.01;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& x = p.position[i];
    if (p.kind[i] == 0) continue;
    // Away from the corners (within 3 dx of two faces) the named wall's mirror exactly.
    const bool nearSide = x[0] < 0.03 || x[0] > 0.27, nearFloor = x[2] < 0.03;
    if ((nearSide && nearFloor) || x[2] > 0.2 - 0.5 * dx) continue;
    expectBoxMirror(x, p.ghostOffset[i]);
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

}  // namespace
