// Every tutorial's own Allrun and Allclean (and Allstudy), unchanged, as a user runs them, on a
// copy shortened through its dictionaries to just past the last time its pictures need: the
// files its README promises exist and are sound (each .pvd lists the written times, each table
// has the columns its header names, each picture matches a small reference image), and Allclean
// leaves the tutorial as it was shipped. Label "tutorial" (in the default run and in CI).
#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include "caseRunner.h"
#include "damBreak3D.h"
#include "imageComparison.h"

namespace sph::test {

namespace {

// Runs one of the case's own scripts (Allrun, Allclean, Allstudy) as a user does after sourcing
// etc/bashrc: the applications of this build and the repository's bin/ on PATH. Its output goes
// beside the case, so that Allclean's removal of log.* does not take it.
RunResult runScript(const Case& c, const std::string& script) {
  return runShell(
      fmt::format("cd '{}' && SPHFOAM_DIR='{}' PATH='{}/bin:{}/bin':\"$PATH\" OMP_NUM_THREADS={} ./{}",
                  c.dir().string(), SPH_SOURCE_DIR, SPH_BINARY_DIR, SPH_SOURCE_DIR,
                  Case::defaultThreads(), script),
      c.dir().string() + "." + script + ".out", c.dir().string() + "." + script + ".err");
}

// Every file under a directory, as paths relative to it.
std::set<std::string> filesUnder(const fs::path& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (!e.is_directory()) files.insert(fs::relative(e.path(), dir).string());
  return files;
}

// The (timestep, file) entries of a ParaView collection.
std::vector<std::pair<double, std::string>> collectionEntries(const fs::path& pvd) {
  std::vector<std::pair<double, std::string>> entries;
  std::istringstream in(readText(pvd));
  for (std::string line; std::getline(in, line);) {
    const auto t = line.find("timestep=\""), f = line.find("file=\"");
    if (line.find("<DataSet") == std::string::npos || t == std::string::npos ||
        f == std::string::npos)
      continue;
    const auto tEnd = line.find('"', t + 10), fEnd = line.find('"', f + 6);
    entries.emplace_back(std::stod(line.substr(t + 10, tEnd - t - 10)),
                         line.substr(f + 6, fEnd - f - 6));
  }
  return entries;
}

// A collection lists exactly the case's written times, in order, each with a file that exists
// (`file` of an entry is relative to the .pvd's folder, as ParaView reads it).
void expectCollectionOfTimes(const Case& c, const fs::path& pvd, const std::string& fileName) {
  SCOPED_TRACE(pvd.string());
  ASSERT_TRUE(fs::exists(pvd));
  const auto entries = collectionEntries(pvd);
  const auto times = c.times();
  ASSERT_EQ(entries.size(), times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    EXPECT_NEAR(entries[k].first, times[k].value, 1e-12);
    EXPECT_EQ(fs::path(entries[k].second).filename().string(), fileName);
    EXPECT_TRUE(fs::exists(pvd.parent_path() / entries[k].second)) << entries[k].second;
  }
}

// The fields of a table's line: words, with an OpenFOAM vector "(x y z)" as one field.
std::vector<std::string> tableFields(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream words(line);
  for (std::string w; words >> w;) {
    if (!fields.empty() && fields.back().front() == '(' && fields.back().back() != ')')
      fields.back() += " " + w;
    else
      fields.push_back(w);
  }
  return fields;
}

bool isNumber(const std::string& text) {
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0';
}

// A field of numbers: a number, or a vector of them.
bool isNumeric(const std::string& field) {
  if (field.size() < 2 || field.front() != '(' || field.back() != ')') return isNumber(field);
  std::istringstream parts(field.substr(1, field.size() - 2));
  std::size_t n = 0;
  for (std::string p; parts >> p; ++n)
    if (!isNumber(p)) return false;
  return n > 0;
}

// A table of numbers: its last comment line before the data names one column per field (after
// the "#"; OpenFOAM's probes files name them on two: "# Probe 0 1 2" (or "# Gauge ...") and "# Time"), every row
// has that many fields, each a number (or a vector of numbers; the columns
// "name" and "model" hold a row's name), and there are at least `minRows` rows.
void expectTable(const fs::path& file, std::size_t minRows = 1) {
  SCOPED_TRACE(file.string());
  ASSERT_TRUE(fs::exists(file));
  std::istringstream in(readText(file));
  std::vector<std::string> header;
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields = tableFields(line);
    if (fields.empty()) continue;
    if (fields[0] == "#") {
      const bool probeIndices = header.size() > 1 && (header[0] == "Probe" || header[0] == "Gauge");
      if (rows == 0 && probeIndices && fields.size() == 2 && fields[1] == "Time")
        header[0] = "Time";
      else if (rows == 0)
        header.assign(fields.begin() + 1, fields.end());
      continue;
    }
    ASSERT_FALSE(header.empty()) << "no header line naming the columns before: " << line;
    EXPECT_EQ(fields.size(), header.size()) << "row " << rows + 1 << ": " << line;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const bool named = k < header.size() && (header[k] == "name" || header[k] == "model");
      EXPECT_TRUE(named || isNumeric(fields[k])) << "'" << fields[k] << "' in: " << line;
    }
    ++rows;
  }
  EXPECT_GE(rows, minRows);
}

// A picture is a real PNG of some size whose pixels are not all one colour.
void expectPicture(const fs::path& file) {
  SCOPED_TRACE(file.string());
  vtkSmartPointer<vtkImageData> image = readRgb(file);
  ASSERT_TRUE(image) << "missing or not an RGB PNG";
  EXPECT_GE(image->GetDimensions()[0], 64);
  double range[2];
  image->GetPointData()->GetScalars()->GetRange(range, -1);
  EXPECT_GT(range[1] - range[0], 50.0) << "a blank picture";
}

// Runs Allrun, then the checks, then Allclean, which must leave the shipped files only.
class TutorialRun {
 public:
  // `textEdits` run first, on the dictionaries as shipped (Case::set rewrites a dictionary in
  // its own layout).
  TutorialRun(const std::string& tutorial, double endTime,
              const std::function<void(const Case&)>& textEdits = {}, const std::string& copy = "")
      : tutorial_(tutorial), case_(tutorial, "tutorials/" + (copy.empty() ? tutorial : copy)) {
    if (textEdits) textEdits(case_);
    case_.set("system/controlDict", "endTime", fmt::format("{}", endTime));
  }
  const Case& c() const { return case_; }
  fs::path operator/(const std::string& path) const { return case_.dir() / path; }

  void allrun() const {
    const RunResult r = runScript(case_, "Allrun");
    ASSERT_EQ(r.exitCode, 0) << r.output << r.errors;
    // Allrun says where the results are: each file it names exists.
    EXPECT_NE(r.output.find("particles.pvd"), std::string::npos) << r.output;
  }

  void allcleanRestoresTheTutorial() const {
    const RunResult r = runScript(case_, "Allclean");
    ASSERT_EQ(r.exitCode, 0) << r.output << r.errors;
    EXPECT_EQ(filesUnder(case_.dir()), filesUnder(tutorialDir(tutorial_)));
  }

 private:
  std::string tutorial_;
  Case case_;
};

}  // namespace

TEST(Tutorials, WetDamBreak) {
  TutorialRun t("wetDamBreak", 0.3);
  t.allrun();
  expectCollectionOfTimes(t.c(), t / "particles.pvd", "particles.vtp");
  expectCollectionOfTimes(t.c(), t / "postProcessing/surfaceExtract/surface.pvd", "surface.vtp");
  for (const char* table :
       {"postProcessing/waveFront/0/waveFront.dat", "postProcessing/waveFront/0/error.dat",
        "postProcessing/waveFront/0/reference.dat", "postProcessing/energy/0/energy.dat",
        "postProcessing/probes/0/p", "postProcessing/probes/0/U"})
    expectTable(t / table);
  expectMatchesBaseline(t / "postProcessing/render/0.3.png", "wetDamBreak_render_0.3");
  expectMatchesBaseline(t / "postProcessing/waveFront/0/waveFront.png", "wetDamBreak_waveFront");
  // The comparison can tell times apart: the picture of t = 0.2 s (the bore 0.1 m behind) does
  // not pass for the reference of t = 0.3 s.
  const fs::path earlier = t.c().dir().string() + ".render_0.2.png";
  ASSERT_EQ(std::system(fmt::format("'{}/bin/sphRender' -case '{}' -time 0.2 -output '{}'",
                                    SPH_SOURCE_DIR, t.c().dir().string(), earlier.string())
                            .c_str()),
            0);
  const double wrongTime = imageError(readRgb(earlier),
                                      readRgb(baselineDir() / "wetDamBreak_render_0.3.png"));
  std::printf("BOUND imageError.wetDamBreak_render_0.2_against_0.3 measured %.4g > %.4g\n",
              wrongTime, imageTolerance);
  EXPECT_GT(wrongTime, imageTolerance);
  t.allcleanRestoresTheTutorial();
}

#ifdef SPH_MPI
// A tutorial's Allrun runs in parallel with one edit (tutorials/wetDamBreak/README.md): its
// sphFoam line made decomposePar, runParallel sphFoam and reconstructPar, with the tutorial's
// own system/decomposeParDict (2 ranks, RCB, rebalanced). To 0.3 s: every written time the
// serial Allrun's bytes, the function objects' tables the same but for their headers (which
// name the case), the picture the serial one's reference; Allclean removes the processor
// directories too.
TEST(Tutorials, WetDamBreakAllrunInParallel) {
  TutorialRun serial("wetDamBreak", 0.3, {}, "wetDamBreak_serialBesideParallel");
  TutorialRun parallel("wetDamBreak", 0.3, {}, "wetDamBreak_parallel");
  parallel.c().replace("Allrun", "runApplication sphFoam\n",
                       "runApplication decomposePar && runParallel sphFoam && runApplication reconstructPar\n");
  serial.allrun();
  parallel.allrun();
  EXPECT_NE(readText(parallel / "log.sphFoam").find("Parallel: 2 ranks"), std::string::npos);
  const auto times = serial.c().times();
  ASSERT_EQ(times.size(), 31u);
  for (const auto& t : times)
    EXPECT_TRUE(readText(parallel / (t.name + "/particles.vtp")) == readText(serial / (t.name + "/particles.vtp")))
        << t.name << ": not the serial Allrun's particles";
  const auto withoutComments = [](const std::string& text) {
    std::string data;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (line.rfind('#', 0) != 0) data += line + "\n";
    return data;
  };
  for (const char* table : {"postProcessing/waveFront/0/waveFront.dat", "postProcessing/probes/0/p",
                            "postProcessing/energy/0/energy.dat"})
    EXPECT_EQ(withoutComments(readText(parallel / table)), withoutComments(readText(serial / table))) << table;
  expectMatchesBaseline(parallel / "postProcessing/render/0.3.png", "wetDamBreak_render_0.3");
  parallel.allcleanRestoresTheTutorial();
}
#endif

TEST(Tutorials, DryDamBreak) {
  TutorialRun t("dryDamBreak", 0.2);
  t.allrun();
  expectCollectionOfTimes(t.c(), t / "particles.pvd", "particles.vtp");
  for (const char* table :
       {"postProcessing/waveFront/0/waveFront.dat", "postProcessing/waveFront/0/error.dat",
        "postProcessing/waveFront/0/reference.dat", "postProcessing/energy/0/energy.dat"})
    expectTable(t / table);
  expectMatchesBaseline(t / "postProcessing/render/0.2.png", "dryDamBreak_render_0.2");
  expectMatchesBaseline(t / "postProcessing/waveFront/0/waveFront.png", "dryDamBreak_waveFront");
  t.allcleanRestoresTheTutorial();
}

TEST(Tutorials, StillWater) {
  TutorialRun t("stillWater", 0.1);
  t.allrun();
  expectCollectionOfTimes(t.c(), t / "particles.pvd", "particles.vtp");
  expectTable(t / "postProcessing/hydrostaticError/0/hydrostaticError.dat", 2);
  expectTable(t / "postProcessing/energy/0/energy.dat", 2);
  expectMatchesBaseline(t / "postProcessing/hydrostaticError/0/hydrostaticError.png",
                        "stillWater_hydrostaticError");
  t.allcleanRestoresTheTutorial();
}

TEST(Tutorials, Poiseuille2D) {
  TutorialRun t("poiseuille2D", 0.05);
  t.allrun();
  expectCollectionOfTimes(t.c(), t / "particles.pvd", "particles.vtp");
  for (const char* table : {"postProcessing/velocityProfile/0/velocityProfile.dat",
                            "postProcessing/velocityProfile/0/reference.dat",
                            "postProcessing/energy/0/energy.dat"})
    expectTable(t / table, 2);
  ASSERT_TRUE(fs::exists(t / "postProcessing/velocityProfile/0/profile.dat"));
  expectMatchesBaseline(t / "postProcessing/velocityProfile/0/velocityProfile.png",
                        "poiseuille2D_velocityProfile");
  t.allcleanRestoresTheTutorial();
}

TEST(Tutorials, Spillway2D) {
  TutorialRun t("spillway2D", 0.5);
  t.allrun();
  expectCollectionOfTimes(t.c(), t / "particles.pvd", "particles.vtp");
  expectTable(t / "postProcessing/probes/0/height", 2);
  expectTable(t / "postProcessing/energy/0/energy.dat", 2);
  ASSERT_TRUE(fs::exists(t / "constant/geometry/weir.vtp"));
  expectMatchesBaseline(t / "postProcessing/render/0.5.png", "spillway2D_render_0.5");
  t.allcleanRestoresTheTutorial();
}

// At the case test's coarse spacing (dx = 0.05 m) for 0.01 s: the 0.02 m tutorial takes 20
// minutes; the probes' files and the comparison are written all the same.
TEST(Tutorials, DamBreak3D) {
  TutorialRun t("damBreak3D", 0.01, [](const Case& c) { setDamBreak3DSpacing(c, 0.05); });
  t.allrun();
  expectCollectionOfTimes(t.c(), t / "particles.pvd", "particles.vtp");
  for (const char* table : {"postProcessing/probes/0/p", "postProcessing/probes/0/height",
                            "postProcessing/energy/0/energy.dat",
                            "postProcessing/probeComparison/0/probeComparison.dat"})
    expectTable(t / table);
  ASSERT_TRUE(fs::exists(t / "constant/geometry/obstacle.vtp"));
  expectPicture(t / "postProcessing/probeComparison/0/probeComparison.png");
  t.allcleanRestoresTheTutorial();
}

// At twice the tutorial's spacing (dx = 0.02 m, the second probe moved to that water face, 3.21 m) to
// 0.8 s, the jet up the wall after the first impact (the 0.01 m tutorial takes over a minute
// to get there):
// the sensor's file, the two comparisons with the experiment and the picture of the jet up the
// wall.
TEST(Tutorials, WallImpact2D) {
  TutorialRun t("wallImpact2D", 0.8, [](const Case& c) {
    c.replace("system/preProcessDict", "dx: 0.01 ", "dx: 0.02 ");
    c.replace("system/controlDict", "[3.215, 0, 0.12]", "[3.21, 0, 0.12]");
  });
  t.allrun();
  expectCollectionOfTimes(t.c(), t / "particles.pvd", "particles.vtp");
  for (const char* table : {"postProcessing/probes/0/p", "postProcessing/energy/0/energy.dat",
                            "postProcessing/firstImpact/0/probeComparison.dat",
                            "postProcessing/firstImpact/0/sensor.dat",
                            "postProcessing/secondImpact/0/probeComparison.dat"})
    expectTable(t / table);
  expectPicture(t / "postProcessing/firstImpact/0/probeComparison.png");
  expectMatchesBaseline(t / "postProcessing/render/0.8.png", "wallImpact2D_render_0.8");
  t.allcleanRestoresTheTutorial();
}

// Pixels below the top fifth of a picture (where sphRender -xRange puts its colour legend) whose
// colour is mostly blue (the reservoir's water in sphRender -colour body) or mostly green (the
// channel's).
std::array<std::size_t, 2> bluesAndGreensBelowTheLegend(const fs::path& file) {
  vtkSmartPointer<vtkImageData> image = readRgb(file);
  if (!image) return {0, 0};
  const int* d = image->GetDimensions();
  const auto* pixel = static_cast<const unsigned char*>(image->GetScalarPointer());
  std::array<std::size_t, 2> counts{0, 0};
  for (int row = 0; row < d[1] * 4 / 5; ++row) {  // VTK's rows count from the bottom
    for (int column = 0; column < d[0]; ++column) {
      const unsigned char* p = pixel + 3 * (std::size_t(row) * d[0] + column);
      const int r = p[0], g = p[1], b = p[2];
      if (b > 120 && b > r + 60 && b > g + 40) ++counts[0];
      if (g > 100 && g > r + 50 && g > b + 50) ++counts[1];
    }
  }
  return counts;
}

// The wet-bed jet at dx = 0.005 m over its whole run (0.6 s): the table of the bore and the
// surface profile at its eight times, and for each time a picture of both waters.
TEST(Tutorials, WetBedJet) {
  TutorialRun t("wetBedJet", 0.6,
                [](const Case& c) { c.replace("system/preProcessDict", "dx: 0.0025 ", "dx: 0.005 "); });
  t.allrun();
  expectCollectionOfTimes(t.c(), t / "particles.pvd", "particles.vtp");
  expectTable(t / "postProcessing/waveFront/0/waveFront.dat", 49);  // 0 to 0.6 s every 1/80 s
  std::istringstream table(readText(t / "postProcessing/jet/jet.md"));
  std::vector<double> times, bores;
  for (std::string line; std::getline(table, line);) {
    if (line.rfind("| 0.", 0) != 0) continue;
    std::vector<std::string> fields;
    for (std::size_t at = 1, bar; (bar = line.find('|', at)) != std::string::npos; at = bar + 1)
      fields.push_back(line.substr(at, bar - at));
    ASSERT_EQ(fields.size(), 15u) << line;  // time, bore, 13 depths
    times.push_back(std::stod(fields[0]));
    bores.push_back(std::stod(fields[1]));
  }
  ASSERT_EQ(times.size(), 8u);
  // Every 1/16 s the bore moves on by Stoker's 1.186 m/s x 0.0625 s = 0.074 m: at least half
  // and at most 1.6 times that (an SPH bore that stalls or races, not one that lags a little).
  for (std::size_t k = 1; k < bores.size(); ++k) {
    EXPECT_NEAR(times[k] - times[k - 1], 0.0625, 1e-9);
    EXPECT_GT(bores[k] - bores[k - 1], 0.037) << "t = " << times[k];
    EXPECT_LT(bores[k] - bores[k - 1], 0.12) << "t = " << times[k];
  }
  for (const char* time : {"0.15", "0.2125", "0.275", "0.3375", "0.4", "0.4625", "0.525", "0.5875"}) {
    const fs::path picture = t / fmt::format("postProcessing/jet/{}.png", time);
    expectPicture(picture);
    const auto [blue, green] = bluesAndGreensBelowTheLegend(picture);
    EXPECT_GT(blue, 1000u) << picture << ": no reservoir water";
    EXPECT_GT(green, 1000u) << picture << ": no channel water";
  }
  t.allcleanRestoresTheTutorial();
}

// The still layer's depth is one entry, system/caseParameters' channelDepth: preProcess makes
// the layer it gives (0.0375 m, h1/h0 = 0.25: 15 rows of 0.0025 m).
TEST(Tutorials, WetBedJetChannelDepthIsOneEntry) {
  Case c("wetBedJet", "tutorials/wetBedJet_deepLayer");
  c.set("system/caseParameters", "channelDepth", "0.0375");
  const RunResult r = c.run("preProcess");
  ASSERT_EQ(r.exitCode, 0) << r.output << r.errors;
  const io::ParticleFileData p = c.particles("0");
  const auto channel = std::find(p.bodyNames.begin(), p.bodyNames.end(), "channel");
  ASSERT_NE(channel, p.bodyNames.end());
  std::set<long> rows;  // the lattice rows of the layer, each dx deep
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] == channel - p.bodyNames.begin()) rows.insert(std::lround(p.position[i][2] / p.dx));
  EXPECT_NEAR(rows.size() * p.dx, 0.0375, 0.5 * p.dx);
}

// The comparison has power: a blank picture and one of random pixels, of the size of each
// reference, fail against every reference.
TEST(ImageComparison, BlankAndNoisePicturesFail) {
  std::size_t references = 0;
  for (const auto& e : fs::directory_iterator(baselineDir())) {
    vtkSmartPointer<vtkImageData> reference = readRgb(e.path());
    ASSERT_TRUE(reference) << e.path();
    ++references;
    const int* d = reference->GetDimensions();
    std::uint32_t state = 12345u;  // a fixed linear congruential sequence: the same noise always
    for (const bool noise : {false, true}) {
      vtkNew<vtkImageData> picture;
      picture->SetDimensions(d[0], d[1], 1);
      picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
      auto* pixel = static_cast<unsigned char*>(picture->GetScalarPointer());
      for (vtkIdType k = 0; k < vtkIdType(d[0]) * d[1] * 3; ++k) {
        state = state * 1664525u + 1013904223u;
        pixel[k] = noise ? static_cast<unsigned char>(state >> 24) : 255;
      }
      const double error = imageError(picture, reference);
      std::printf("BOUND imageError.%s_%s measured %.4g > %.4g\n",
                  e.path().stem().string().c_str(), noise ? "noise" : "blank", error,
                  imageTolerance);
      EXPECT_GT(error, imageTolerance) << e.path() << (noise ? " noise" : " blank");
    }
  }
  EXPECT_GE(references, 8u);
}

// Allstudy with a short study: the coarsest resolution, each of the study's models (damBreak3D's
// at dx = 0.08 m to 0.55 s, past its first impact at 0.5 s: its 0.04 m take minutes a run;
// wallImpact2D's to 0.8 s, past its first impact at 0.64 s: the later windows' measures are
// then nan, the first peak, the study's point, is not).
class TutorialStudy : public ::testing::TestWithParam<std::string> {};

TEST_P(TutorialStudy, AllstudyWritesTheTableAndThePlot) {
  const std::string tutorial = GetParam();
  Case c(tutorial, "tutorials/" + tutorial + "_study");
  const YAML::Node study = YAML::LoadFile((c.dir() / "system/studyDict").string());
  const bool impact = tutorial == "damBreak3D";
  c.set("system/studyDict", "resolutions",
        impact ? "[0.08]" : fmt::format("[{}]", study["resolutions"][0].as<std::string>()));
  c.set("system/studyDict", "threads", fmt::format("{}", Case::defaultThreads()));
  const std::map<std::string, double> shortened{{"damBreak3D", 0.55}, {"wallImpact2D", 0.8}};
  if (const auto end = shortened.find(tutorial); end != shortened.end()) {
    YAML::Node edits = study["edits"]["system/controlDict"];  // the study's own, and the end
    edits["endTime"] = end->second;
    YAML::Emitter flow;
    flow << YAML::Flow << edits;
    c.set("system/studyDict", "edits.system/controlDict", flow.c_str());
  }
  const std::size_t models = study["models"].size();
  const RunResult r = runScript(c, "Allstudy");
  ASSERT_EQ(r.exitCode, 0) << r.output << r.errors;
  const fs::path out = c.dir() / "postProcessing" / "sphStudy";
  std::istringstream in(readText(out / "study.dat"));
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    ++rows;
    // The study's point, its seventh column: the error of the run (measures may follow).
    std::istringstream fields(line);
    std::string error;
    for (int k = 0; k < 7; ++k) fields >> error;
    EXPECT_TRUE(std::isfinite(std::strtod(error.c_str(), nullptr))) << line;
  }
  EXPECT_EQ(rows, models);
  expectTable(out / "study.dat", models);
  EXPECT_TRUE(fs::exists(out / "study.md"));
  // Its axis is wall time: no fixed reference; a sound picture.
  expectPicture(out / "study.png");
}

INSTANTIATE_TEST_SUITE_P(Tutorials, TutorialStudy,
                         ::testing::Values("stillWater", "dryDamBreak", "wetDamBreak",
                                           "poiseuille2D", "damBreak3D", "wallImpact2D",
                                           "wetBedJet"));

}  // namespace sph::test
