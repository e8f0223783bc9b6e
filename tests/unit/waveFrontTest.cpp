// Unit tests of the wave front (src/postProcess/frontTracking.h, waveFront.h) on synthetic
// particle sets with known answers, and of Stoker's and Ritter's dam-break solutions
// (src/postProcess/damBreakSolutions.h) against the shallow-water balances they solve.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "postProcess/damBreakSolutions.h"
#include "postProcess/frontTracking.h"
#include "postProcess/waveFront.h"

namespace {

namespace fs = std::filesystem;
using namespace sph::postProcess;
using sph::io::ParticleFileData;

constexpr double dx = 0.01, rho0 = 1000.0;

// Fluid particles on the lattice (i + 1/2) dx filling [x0, x1] x [z0, z1] in the x-z plane.
void addBlock(ParticleFileData& p, double x0, double x1, double z0, double z1) {
  for (double x = x0 + 0.5 * dx; x < x1; x += dx) {
    for (double z = z0 + 0.5 * dx; z < z1; z += dx) {
      p.position.push_back({x, 0.0, z});
      p.velocity.push_back({0.0, 0.0, 0.0});
      p.density.push_back(rho0);
      p.pressure.push_back(0.0);
      p.mass.push_back(rho0 * dx * dx);
      p.kind.push_back(0);
      p.body.push_back(0);
      p.id.push_back(static_cast<std::int64_t>(p.id.size()));
    }
  }
}

ParticleFileData emptyCase() {
  ParticleFileData p;
  p.dimension = 2;
  p.dx = dx;
  p.domainMin = {-0.1, 0.0, -0.1};
  p.domainMax = {2.1, 0.0, 1.0};
  p.bodyNames = {"water"};
  p.bedLevel = -0.5 * dx;  // the wall line half a row below the water, as preProcess makes it
  return p;
}

TEST(FrontTracking, RectangleFrontIsItsRightEdge) {
  ParticleFileData p = emptyCase();
  addBlock(p, 0.0, 0.4, 0.0, 0.2);
  const FrontResult r = trackFront(p, {});
  EXPECT_NEAR(r.front, 0.4, 0.5 * dx);
  EXPECT_EQ(r.mainBody, p.size());
  EXPECT_EQ(r.fluid, p.size());
}

TEST(FrontTracking, DetachedDropletIsIgnoredALargeBodyCounts) {
  ParticleFileData p = emptyCase();
  addBlock(p, 0.0, 0.4, 0.0, 0.2);    // 800 particles
  addBlock(p, 0.6, 0.62, 0.0, 0.02);  // a droplet of 4 particles, 0.5% of the fluid
  FrontResult r = trackFront(p, {});
  EXPECT_NEAR(r.front, 0.4, 0.5 * dx) << "the droplet must not count";
  EXPECT_EQ(r.mainBody, 800u);
  EXPECT_EQ(r.fluid, 804u);

  addBlock(p, 0.8, 0.9, 0.0, 0.1);  // 100 particles, 11% of the fluid: a body, not spray
  r = trackFront(p, {});
  EXPECT_NEAR(r.front, 0.9, 0.5 * dx);
  FrontSettings strict;
  strict.minBodyFraction = 1.0;  // the main body only
  EXPECT_NEAR(trackFront(p, strict).front, 0.4, 0.5 * dx);
}

TEST(FrontTracking, NegativeDirectionFromAnOrigin) {
  ParticleFileData p = emptyCase();
  addBlock(p, 0.5, 1.0, 0.0, 0.2);
  FrontSettings s;
  s.sign = -1.0;
  s.origin = 1.0;  // water advancing towards -x from x = 1
  EXPECT_NEAR(trackFront(p, s).front, 0.5, 0.5 * dx);
}

TEST(FrontTracking, BoreOnAWetBed) {
  ParticleFileData p = emptyCase();
  addBlock(p, 0.0, 0.3, 0.0, 0.15);  // reservoir
  addBlock(p, 0.3, 1.0, 0.0, 0.02);  // still layer
  FrontSettings s;
  s.threshold = 0.04;
  const FrontResult r = trackFront(p, s);
  // The last column (2 dx wide) whose top is above 0.04 m ends at the reservoir's edge.
  EXPECT_NEAR(r.bore, 0.3, 2.0 * dx);
  EXPECT_NEAR(r.front, 1.0, 0.5 * dx);
  s.threshold = 0.2;  // nothing that high
  EXPECT_TRUE(std::isnan(trackFront(p, s).bore));
}

TEST(DamBreakSolutions, StokerSatisfiesTheShallowWaterBalances) {
  const double g = 9.81, h0 = 0.15, h1 = 0.018;
  const StokerState s = stoker(h0, h1, g);
  // The wet-bed tutorial's figures (README): h2 = 0.0634 m, bore at 1.186 m/s.
  EXPECT_NEAR(s.h2, 0.063388, 1e-6);
  EXPECT_NEAR(s.boreSpeed, 1.185673, 1e-6);
  // Riemann invariant through the rarefaction.
  EXPECT_NEAR(s.u2 + 2.0 * std::sqrt(g * s.h2), 2.0 * std::sqrt(g * h0), 1e-12);
  // Mass and momentum across the bore, in its frame.
  const double S = s.boreSpeed;
  EXPECT_NEAR(h1 * S, s.h2 * (S - s.u2), 1e-12);
  EXPECT_NEAR(h1 * S * S + 0.5 * g * h1 * h1, s.h2 * (S - s.u2) * (S - s.u2) + 0.5 * g * s.h2 * s.h2,
              1e-12);
}

TEST(DamBreakSolutions, StokerTendsToRitterOnAVanishingLayer) {
  const double g = 9.81, h0 = 0.15;
  const double ritter = ritterFrontSpeed(h0, g);
  EXPECT_NEAR(ritter, 2.0 * std::sqrt(g * h0), 1e-15);
  // The bore speeds up towards Ritter's front as the layer thins (slowly: 97% at 1e-8 m).
  double previous = 0.0;
  for (double h1 : {1e-2, 1e-3, 1e-5, 1e-8}) {
    const double speed = stoker(h0, h1, g).boreSpeed;
    EXPECT_GT(speed, previous);
    EXPECT_LT(speed, ritter);
    previous = speed;
  }
  EXPECT_GT(previous / ritter, 0.97);
  EXPECT_THROW(stoker(h0, h0, g), sph::InputError);
}

struct ScratchCase {
  fs::path dir = fs::temp_directory_path() / ("sphWaveFront" + std::to_string(::getpid()));
  ScratchCase() {
    fs::remove_all(dir);
    fs::create_directories(dir / "system");
  }
  ~ScratchCase() { fs::remove_all(dir); }
};

TEST(WaveFront, WritesOneRowPerTimeWithBoreAndGauges) {
  ScratchCase c;
  const sph::Dictionary dict = sph::Dictionary::parse(R"(
boreHeight: 0.04
gauges: [[0.1, 0], [0.8, 0]]
reference: {type: stoker, x0: 0.3, h0: 0.15, h1: 0.02}
plot: false
)", "waveFrontDict");
  auto object = makeFunctionObject("waveFront", dict, {c.dir, "waveFront", 6});
  ParticleFileData p = emptyCase();
  addBlock(p, 0.0, 0.3, 0.0, 0.15);
  addBlock(p, 0.3, 1.0, 0.0, 0.02);
  for (double t : {0.0, 0.05}) {
    p.time = t;
    object->execute(p);
  }
  object->end();
  std::ifstream in(c.dir / "postProcessing" / "waveFront" / "0" / "waveFront.dat");
  ASSERT_TRUE(in) << "no waveFront.dat";
  std::vector<std::vector<double>> rows;
  std::string header;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind('#', 0) == 0) {
      header += line + "\n";
      continue;
    }
    std::istringstream values(line);
    rows.emplace_back();
    for (double v; values >> v;) rows.back().push_back(v);
  }
  EXPECT_NE(header.find("# Time front bore h0 h1 mainBodyParticles fluidParticles"),
            std::string::npos)
      << header;
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[1].size(), 7u);
  EXPECT_EQ(rows[1][0], 0.05);
  EXPECT_NEAR(rows[1][1], 1.0, 0.5 * dx);   // front
  EXPECT_NEAR(rows[1][2], 0.3, 2.0 * dx);   // bore
  EXPECT_NEAR(rows[1][3], 0.15, 0.1 * dx);  // gauge depths: n rows read n dx
  EXPECT_NEAR(rows[1][4], 0.02, 0.1 * dx);
  EXPECT_EQ(rows[1][6], static_cast<double>(p.size()));
  EXPECT_TRUE(fs::exists(c.dir / "postProcessing" / "waveFront" / "0" / "reference.dat"));
}

TEST(WaveFront, BadSettingsNameTheKey) {
  ScratchCase c;
  const auto fails = [&](const std::string& text, const std::string& expected) {
    try {
      makeFunctionObject("waveFront", sph::Dictionary::parse(text, "waveFrontDict"),
                         {c.dir, "waveFront", 6});
      ADD_FAILURE() << "no error for " << text;
    } catch (const sph::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  fails("direction: z\n", "direction");
  fails("boreHeigth: 0.04\n", "did you mean 'boreHeight'");
  fails("boreHeight: -1\n", "boreHeight");
  fails("reference: {type: stoker, x0: 0.38, h0: 0.15, h1: 0.3}\n", "h1");
  fails("reference: {type: wave}\n", "type");
  fails("gauges: [[0.8]]\n", "gauges[0]: expected a list of 2 or 3 numbers");
  // Checked against the case before anything is written.
  const auto checkFails = [&](const std::string& text, const std::string& expected) {
    auto object = makeFunctionObject("waveFront", sph::Dictionary::parse(text, "waveFrontDict"),
                                     {c.dir, "waveFront", 6});
    try {
      object->check(emptyCase());
      ADD_FAILURE() << "no error for " << text;
    } catch (const sph::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  checkFails("direction: +y\n", "direction: a 2D case lives in the x-z plane");
  checkFails("gauges: [[3.5, 0]]\n", "gauges[0]: station (3.5, 0) is outside the domain");
  EXPECT_FALSE(fs::exists(c.dir / "postProcessing"));
  try {
    makeFunctionObject("waveFrnt", sph::Dictionary::parse("{}", "controlDict"), {c.dir, "f", 6});
    ADD_FAILURE() << "no error for an unknown type";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'waveFront'"), std::string::npos) << e.what();
  }
}

}  // namespace
