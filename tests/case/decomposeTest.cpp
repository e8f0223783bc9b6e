// decomposePar and reconstructPar (doc/parallel.md section 1): a case split into 1 to 4
// subdomains and joined again is the same case byte for byte (2D wet bed with its gate, and a
// 3D block); every subdomain holds exactly the particles its box owns, as many fluid particles
// as the others (balance: fluid) or as many particles (balance: particles); bad input is one
// line, a non-zero exit and no file changed.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <fmt/format.h>

#include "caseRunner.h"
#include "parallel/subdomainBoxes.h"

namespace sph::test {

namespace {

// Every file under dir with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file())
      files[fs::relative(entry.path(), dir).string()] = readText(entry.path());
  return files;
}

// The most particles (fluid ones only, or all) that share one coordinate along an axis with
// more than one: a lattice plane.
double largestPlane(const io::ParticleFileData& p, bool fluidOnly) {
  std::size_t most = 0;
  for (int a = 0; a < 3; ++a) {
    std::map<double, std::size_t> plane;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!fluidOnly || p.kind[i] == 0) ++plane[p.position[i][a]];
    if (plane.size() < 2) continue;  // 2D: y, the one value of the x-z plane
    for (const auto& [x, n] : plane) most = std::max(most, n);
  }
  return static_cast<double>(most);
}

// method simple: n_x x n_y x n_z; rcb: n's product subdomains.
void writeDecomposeParDict(const Case& c, const std::array<int, 3>& n,
                           const std::string& balance = "fluid", const std::string& method = "simple") {
  const int subdomains = n[0] * n[1] * n[2];
  writeText(c.dir() / "system" / "decomposeParDict",
            method == "simple"
                ? fmt::format("numberOfSubdomains: {}\nmethod: simple\nsimpleCoeffs:\n  n: [{}, {}, {}]\n"
                              "  balance: {}\n",
                              subdomains, n[0], n[1], n[2], balance)
                : fmt::format("numberOfSubdomains: {}\nmethod: rcb\nrcbCoeffs:\n  balance: {}\n",
                              subdomains, balance));
}

// Decomposes every time of c into n subdomains, checks that each holds what its box owns, joins
// them in a copy without the case's own time directories and compares the two byte for byte.
void expectRoundTripIsBitwise(const Case& c, const std::array<int, 3>& n, const std::string& copyName,
                              const std::string& balance = "fluid", const std::string& method = "simple") {
  const std::string layout = fmt::format("{} x {} x {} (method: {}, balance: {})", n[0], n[1], n[2], method, balance);
  writeDecomposeParDict(c, n, balance, method);
  const RunResult d = c.run("decomposePar", 1, "-force -time 0:100");
  ASSERT_EQ(d.exitCode, 0) << layout << ": " << d.errors;
  const int subdomains = n[0] * n[1] * n[2];
  EXPECT_FALSE(fs::exists(c.dir() / fmt::format("processor{}", subdomains))) << layout;
  for (const auto& t : c.times()) {
    const io::ParticleFileData whole = c.particles(t.name);
    std::size_t total = 0;
    for (int s = 0; s < subdomains; ++s) {
      const io::ParticleFileData part =
          io::readParticles(c.dir() / fmt::format("processor{}", s) / t.name / "particles.vtp");
      ASSERT_EQ(part.subdomain, s);
      ASSERT_EQ(part.subdomainBoxes.size(), static_cast<std::size_t>(subdomains));
      const parallel::SubdomainBoxes boxes(part.subdomainBoxes);
      for (const auto& x : part.position) ASSERT_EQ(boxes.owner(x), s) << layout << " at " << t.name;
      total += part.size();
      // Equal counts (of the fluid, or of all) to within a lattice plane's worth of particles.
      const auto fluid = [](const io::ParticleFileData& p) {
        return static_cast<double>(std::count(p.kind.begin(), p.kind.end(), std::uint8_t{0}));
      };
      const double counted = balance == "fluid" ? fluid(part) : static_cast<double>(part.size());
      const double all = balance == "fluid" ? fluid(whole) : static_cast<double>(whole.size());
      EXPECT_LT(std::abs(counted - all / subdomains), 0.1 * all)
          << layout << ": subdomain " << s << " holds " << counted << " of " << all;
      // RCB: no part above the mean by more than Zoltan's tolerance (1.05 with the default
      // rebalancing threshold 1.1, doc/parallel.md 1.4) and a lattice plane for each level of
      // cuts (they fall between planes: a plane is not split).
      if (method == "rcb") {
        const double levels = std::ceil(std::log2(static_cast<double>(subdomains)));
        EXPECT_LE(counted, 1.05 * all / subdomains + levels * largestPlane(whole, balance == "fluid"))
            << layout << ": subdomain " << s << " holds " << counted << " of " << all;
      }
    }
    EXPECT_EQ(total, whole.size()) << layout << " at " << t.name;
  }
  Case joined(c, copyName);
  for (const auto& t : joined.times()) fs::remove_all(joined.dir() / t.name);
  fs::remove(joined.dir() / "particles.pvd");
  const RunResult r = joined.run("reconstructPar", 1);
  ASSERT_EQ(r.exitCode, 0) << layout << ": " << r.errors;
  for (const auto& t : c.times()) {
    EXPECT_TRUE(readText(joined.dir() / t.name / "particles.vtp") == readText(c.dir() / t.name / "particles.vtp"))
        << layout << ": particles.vtp of " << t.name << " differs after the round trip";
    EXPECT_TRUE(readText(joined.dir() / t.name / "uniform" / "time") == readText(c.dir() / t.name / "uniform" / "time"))
        << layout << " at " << t.name;
  }
  EXPECT_TRUE(readText(joined.dir() / "particles.pvd") == readText(c.dir() / "particles.pvd")) << layout;
}

}  // namespace

TEST(DecomposePar, WetBedRoundTripIsBitwiseForOneToFourSubdomains) {
  Case c("wetDamBreak", "decompose_wetBed");
  c.runUntil(0.02, 0.01);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  ASSERT_EQ(c.run("sphFoam").exitCode, 0);
  ASSERT_EQ(c.times().size(), 3u);
  ASSERT_FALSE(c.particles("0.02").referencePosition.empty());  // the gate moves
  for (const std::array<int, 3> n : {std::array{1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {2, 1, 2}})
    expectRoundTripIsBitwise(c, n, fmt::format("decompose_wetBed_{}x{}", n[0], n[2]));
  expectRoundTripIsBitwise(c, {3, 1, 1}, "decompose_wetBed_3x1_particles", "particles");
}

// method rcb (Zoltan's recursive coordinate bisection): the same round trip, parts within
// Zoltan's tolerance of the mean.
TEST(DecomposePar, RcbRoundTripIsBitwiseWithPartsWithinItsTolerance) {
  Case c("wetDamBreak", "decompose_rcb_wetBed");
  c.runUntil(0.02, 0.01);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  ASSERT_EQ(c.run("sphFoam").exitCode, 0);
  for (const std::array<int, 3> n : {std::array{2, 1, 1}, {3, 1, 1}, {4, 1, 1}})
    expectRoundTripIsBitwise(c, n, fmt::format("decompose_rcb_wetBed_{}", n[0]), "fluid", "rcb");
  expectRoundTripIsBitwise(c, {3, 1, 1}, "decompose_rcb_wetBed_3_particles", "particles", "rcb");
  Case block("", "stillWater3D", "decompose_rcb_block3D");
  ASSERT_EQ(block.run("preProcess").exitCode, 0);
  expectRoundTripIsBitwise(block, {4, 1, 1}, "decompose_rcb_block3D_4", "fluid", "rcb");
}

TEST(DecomposePar, BlockRoundTripIsBitwiseIn3D) {
  Case c("", "stillWater3D", "decompose_block3D");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  expectRoundTripIsBitwise(c, {2, 2, 1}, "decompose_block3D_2x2x1");
  expectRoundTripIsBitwise(c, {1, 2, 2}, "decompose_block3D_1x2x2");
}

// Every refusal: one line on stderr naming the file or directory and what is wrong, exit code
// 1, and not one file of the case changed.
TEST(DecomposePar, BadInputIsOneLineAndChangesNoFile) {
  Case c("wetDamBreak", "decompose_badInput");
  fs::remove(c.dir() / "system" / "decomposeParDict");  // the tutorial ships one: a case without
  c.runUntil(0.02, 0.01);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  ASSERT_EQ(c.run("sphFoam").exitCode, 0);
  const auto refused = [&](const std::string& app, const std::string& options,
                           const std::vector<std::string>& words) {
    const auto before = snapshot(c.dir());
    const RunResult r = c.run(app, 1, options);
    EXPECT_EQ(r.exitCode, 1) << app << " " << options;
    EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 1) << r.errors;
    for (const std::string& w : words)
      EXPECT_NE(r.errors.find(w), std::string::npos) << "'" << w << "' missing from: " << r.errors;
    auto after = snapshot(c.dir());
    after.erase("log." + app);
    after.erase("err." + app);
    auto expected = before;
    expected.erase("log." + app);
    expected.erase("err." + app);
    EXPECT_TRUE(after == expected) << app << " " << options << " changed a file";
  };
  refused("decomposePar", "", {"system/decomposeParDict"});
  refused("reconstructPar", "", {"no processor directories"});
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomains: 2\nmethod: simple\nsimpleCoeffs:\n  n: [1, 2, 1]\n");
  refused("decomposePar", "", {"decomposeParDict:4: simpleCoeffs.n:", "2D", "y count must be 1"});
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomains: 3\nmethod: simple\nsimpleCoeffs:\n  n: [2, 1, 2]\n");
  refused("decomposePar", "", {"2 x 1 x 2 = 4 subdomains, but numberOfSubdomains is 3"});
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomains: 2\nmethod: scotch\nsimpleCoeffs:\n  n: [2, 1, 1]\n");
  refused("decomposePar", "", {"method", "scotch", "simple"});
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomains: 2\nmethod: simple\nsimpleCoeffs:\n  n: [2.5, 1, 1]\n");
  refused("decomposePar", "", {"simpleCoeffs.n", "2.5 subdomains along x", "whole number"});
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomain: 2\nmethod: simple\nsimpleCoeffs:\n  n: [2, 1, 1]\n");
  refused("decomposePar", "", {"numberOfSubdomain", "did you mean 'numberOfSubdomains'"});
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomains: 2\nmethod: rcb\nrcbCoeffs:\n  n: [2, 1, 1]\n");
  refused("decomposePar", "", {"decomposeParDict:4: rcbCoeffs: unknown key 'n'", "balance"});
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomains: 2\nmethod: rcb\nrebalance:\n  imbalance: 1\n");
  refused("decomposePar", "", {"rebalance.imbalance", "1"});
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomains: 2\nmethod: rcb\nrebalance:\n  method: zoltan\n");
  refused("decomposePar", "", {"rebalance.method", "zoltan", "rcb", "none"});
  writeDecomposeParDict(c, {2, 1, 1}, "water");
  refused("decomposePar", "", {"simpleCoeffs.balance", "water", "fluid", "particles"});
  writeDecomposeParDict(c, {2, 1, 1});
  refused("decomposePar", "-time 5", {"-time '5'", "no time directory"});

  ASSERT_EQ(c.run("decomposePar", 1, "-time 0:1").exitCode, 0);
  refused("decomposePar", "", {"already decomposed into 2 subdomains", "-force"});
  // The latest time held by one processor directory only: a write cut short, left alone.
  fs::remove_all(c.dir() / "processor1" / "0.02");
  fs::remove_all(c.dir() / "0.02");
  RunResult r = c.run("reconstructPar", 1);
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find("time 0.02 is not in every processor directory"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(c.dir() / "0.02"));
  // A time missing in the middle: mixed times.
  fs::remove_all(c.dir() / "processor0" / "0.01");
  refused("reconstructPar", "", {"processor0 has no time 0.01 that processor1 has"});
  fs::rename(c.dir() / "processor1", c.dir() / "processor2");
  refused("reconstructPar", "", {"processor1 is missing"});
  refused("decomposePar", "-force", {"processor1 is missing"});
}

// -latestTime and -newTimes choose what reconstructPar writes; it rewrites nothing else.
TEST(DecomposePar, ReconstructParWritesTheChosenTimesOnly) {
  Case c("wetDamBreak", "decompose_times");
  c.runUntil(0.02, 0.01);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  ASSERT_EQ(c.run("sphFoam").exitCode, 0);
  writeDecomposeParDict(c, {2, 1, 1});
  ASSERT_EQ(c.run("decomposePar", 1, "-time 0:1").exitCode, 0);
  const std::string whole = readText(c.dir() / "0.01" / "particles.vtp");
  fs::remove_all(c.dir() / "0.01");
  fs::remove_all(c.dir() / "0.02");
  ASSERT_EQ(c.run("reconstructPar", 1, "-latestTime").exitCode, 0);
  EXPECT_TRUE(fs::exists(c.dir() / "0.02" / "particles.vtp"));
  EXPECT_FALSE(fs::exists(c.dir() / "0.01"));
  const auto before = fs::last_write_time(c.dir() / "0.02" / "particles.vtp");
  const auto start = fs::last_write_time(c.dir() / "0" / "particles.vtp");
  const RunResult r = c.run("reconstructPar", 1, "-newTimes");
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_TRUE(readText(c.dir() / "0.01" / "particles.vtp") == whole);
  EXPECT_EQ(fs::last_write_time(c.dir() / "0.02" / "particles.vtp"), before);
  EXPECT_EQ(fs::last_write_time(c.dir() / "0" / "particles.vtp"), start);
}

}  // namespace sph::test
