// particles.vtp reading/writing and the time-directory layout (doc/design.md sections 3.3-3.5,
// 8.2 and 8.4).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "io/particleFile.h"
#include "io/timeDirectories.h"

namespace fs = std::filesystem;
using sph::InputError;
using namespace sph::io;

namespace {

// A deterministic particle set whose values exercise the full double range (no two equal, all
// bits significant), so that a lossy conversion anywhere shows in a bitwise comparison.
ParticleFileData sampleParticles(std::size_t n, std::uint64_t seed = 1) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ParticleFileData data;
  data.dimension = 2;
  data.dx = 0.005;
  data.domainMin = {-0.1, 0.0, -0.05};
  data.domainMax = {2.1, 0.0, 0.66};
  data.referenceDepth = 0.15;
  data.bedLevel = 0.0;
  data.time = 0.1 + 0.2;  // not representable as a short decimal
  data.bodyNames = {"fluid", "walls", "gate"};
  for (std::size_t i = 0; i < n; ++i) {
    data.position.push_back({2.0 * std::abs(unit(random)), 0.0, 0.6 * std::abs(unit(random))});
    data.velocity.push_back({unit(random), 0.0, 3.0 * unit(random)});
    data.density.push_back(1000.0 + 30.0 * unit(random));
    data.pressure.push_back(1.0e4 * unit(random));
    data.mass.push_back(0.025 * (1.0 + 1e-12 * unit(random)));
    data.kind.push_back(static_cast<std::uint8_t>(i % 3));
    data.body.push_back(static_cast<std::int32_t>(i % 3));
    data.id.push_back(static_cast<std::int64_t>(i));
  }
  return data;
}

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameBits(const ParticleFileData& expected, const ParticleFileData& actual) {
  EXPECT_EQ(actual.dimension, expected.dimension);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(actual.dx), std::bit_cast<std::uint64_t>(expected.dx));
  EXPECT_TRUE(sameBits(std::vector<Vec3>{actual.domainMin, actual.domainMax},
                       std::vector<Vec3>{expected.domainMin, expected.domainMax}));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(actual.referenceDepth),
            std::bit_cast<std::uint64_t>(expected.referenceDepth));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(actual.bedLevel),
            std::bit_cast<std::uint64_t>(expected.bedLevel));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(actual.time), std::bit_cast<std::uint64_t>(expected.time));
  EXPECT_EQ(actual.bodyNames, expected.bodyNames);
  ASSERT_EQ(actual.size(), expected.size());
  EXPECT_TRUE(sameBits(actual.position, expected.position));
  EXPECT_TRUE(sameBits(actual.velocity, expected.velocity));
  EXPECT_TRUE(sameBits(actual.density, expected.density));
  EXPECT_TRUE(sameBits(actual.pressure, expected.pressure));
  EXPECT_TRUE(sameBits(actual.mass, expected.mass));
  EXPECT_EQ(actual.kind, expected.kind);
  EXPECT_EQ(actual.body, expected.body);
  EXPECT_EQ(actual.id, expected.id);
  EXPECT_TRUE(sameBits(actual.referencePosition, expected.referencePosition));
}

std::string readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void writeBytes(const fs::path& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << bytes;
  ASSERT_TRUE(out.good());
}

// Replaces the one occurrence of `from`; the test's premise fails loudly if it is not there.
std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the file";
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' is not unique";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// The message of the InputError that `action` throws ("" and a test failure if none).
template <class Action>
std::string inputErrorOf(Action&& action) {
  try {
    action();
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected InputError, got: " << error.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing thrown";
  return "";
}

#define EXPECT_INPUT_ERROR(action, ...)                         \
  do {                                                          \
    const std::string message_ = inputErrorOf([&] { action; }); \
    for (const char* word_ : {__VA_ARGS__})                     \
      EXPECT_NE(message_.find(word_), std::string::npos)        \
          << "'" << word_ << "' missing from: " << message_;    \
  } while (false)

class ParticleFileTest : public testing::Test {
 protected:
  void SetUp() override {
    const auto* test = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("particleFileTest-") + std::to_string(::getpid()) + "-" + test->name());
    // A death-test child re-runs the test in a new process and never reaches TearDown: it
    // works in its parent's directory, which the parent removes.
    if (const char* parentDir = std::getenv(parentDirVariable)) dir_ = parentDir;
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_ / "locked", fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }

  // Writes `data`, returns the file's bytes.
  std::string written(const ParticleFileData& data, WriteOptions options = {}) {
    const fs::path file = dir_ / "source.vtp";
    writeParticles(file, data, options);
    return readBytes(file);
  }

  // Reads `bytes` as a particle file.
  ParticleFileData readAsFile(const std::string& bytes) {
    const fs::path file = dir_ / "particles.vtp";
    writeBytes(file, bytes);
    return readParticles(file);
  }

  // Runs the death-test statement in a fresh process ("threadsafe": VTK may have started
  // threads here) that shares this test's directory.
  template <class Statement>
  void expectChildSucceeds(Statement&& statement) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    ::setenv(parentDirVariable, dir_.c_str(), 1);
    EXPECT_EXIT(std::_Exit(statement()), testing::ExitedWithCode(0), "");
    ::unsetenv(parentDirVariable);
  }

  static constexpr const char* parentDirVariable = "SPH_PARTICLE_FILE_TEST_DIR";
  fs::path dir_;
};

// ------------------------------------------------------------------------------------------
// Round trips

TEST_F(ParticleFileTest, BinaryRoundTripIsBitwise) {
  const ParticleFileData data = sampleParticles(1000);
  writeParticles(dir_ / "p.vtp", data);
  expectSameBits(data, readParticles(dir_ / "p.vtp"));
}

TEST_F(ParticleFileTest, BinaryRoundTripKeepsExtremeDoubles) {
  // Negative zero, subnormals, extremes: raw float64 keeps every bit pattern.
  ParticleFileData data = sampleParticles(6);
  data.velocity[0] = {-0.0, std::numeric_limits<double>::denorm_min(), -1e-310};
  data.velocity[1] = {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                      1e-300};
  data.pressure[2] = -0.0;
  data.density[3] = std::numeric_limits<double>::min();
  data.id = {0, 1, 2, 3, std::int64_t{1} << 40, std::numeric_limits<std::int64_t>::max()};
  data.body = {std::numeric_limits<std::int32_t>::min(), -1, 0, 1, 7,
               std::numeric_limits<std::int32_t>::max()};
  data.time = 1e-300;
  data.dimension = 3;
  writeParticles(dir_ / "p.vtp", data);
  expectSameBits(data, readParticles(dir_ / "p.vtp"));
}

TEST_F(ParticleFileTest, CompressedRoundTripIsBitwise) {
  const ParticleFileData data = sampleParticles(5000, 2);
  writeParticles(dir_ / "p.vtp", data, {.binary = true, .compressed = true});
  expectSameBits(data, readParticles(dir_ / "p.vtp"));
  // The lattice-like arrays (kind, body, id, verts) compress well.
  writeParticles(dir_ / "raw.vtp", data);
  EXPECT_LT(fs::file_size(dir_ / "p.vtp"), fs::file_size(dir_ / "raw.vtp"));
}

TEST_F(ParticleFileTest, AsciiRoundTripIsExact) {
  // VTK writes ascii doubles in shortest round-trip form, so ascii is exact too (except that
  // -0 comes back as +0, which the sample does not contain).
  const ParticleFileData data = sampleParticles(300, 3);
  writeParticles(dir_ / "p.vtp", data, {.binary = false});
  expectSameBits(data, readParticles(dir_ / "p.vtp"));
}

TEST_F(ParticleFileTest, AsciiRoundTripKeepsVectorsWhoseLengthOverflows) {
  // Found by particleFileFuzz: VTK wrote the length range of such a vector as "inf" in an
  // InformationKey that its reader then refused, so the written file could not be read.
  ParticleFileData data = sampleParticles(3);
  data.velocity[1] = {0.0, 0.0, 2.8e161};
  data.domainMax = {std::numeric_limits<double>::max(), 0.0, 1e200};
  writeParticles(dir_ / "p.vtp", data, {.binary = false});
  EXPECT_EQ(readBytes(dir_ / "p.vtp").find("InformationKey"), std::string::npos);
  expectSameBits(data, readParticles(dir_ / "p.vtp"));
}

TEST_F(ParticleFileTest, EmptyParticleSetRoundTrips) {
  ParticleFileData data = sampleParticles(0);
  data.bodyNames.clear();
  for (WriteOptions options : {WriteOptions{}, WriteOptions{.binary = false},
                               WriteOptions{.binary = true, .compressed = true}}) {
    writeParticles(dir_ / "p.vtp", data, options);
    expectSameBits(data, readParticles(dir_ / "p.vtp"));
  }
}

TEST_F(ParticleFileTest, ReadReturnsParticlesSortedById) {
  // A user tool may write particles in any order; every array must follow its particle.
  const ParticleFileData data = sampleParticles(200, 4);
  std::vector<std::size_t> order(data.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(9));
  ParticleFileData shuffled = data;
  for (std::size_t i = 0; i < order.size(); ++i) {
    shuffled.position[i] = data.position[order[i]];
    shuffled.velocity[i] = data.velocity[order[i]];
    shuffled.density[i] = data.density[order[i]];
    shuffled.pressure[i] = data.pressure[order[i]];
    shuffled.mass[i] = data.mass[order[i]];
    shuffled.kind[i] = data.kind[order[i]];
    shuffled.body[i] = data.body[order[i]];
    shuffled.id[i] = data.id[order[i]];
  }
  writeParticles(dir_ / "p.vtp", shuffled);
  expectSameBits(data, readParticles(dir_ / "p.vtp"));
}

TEST_F(ParticleFileTest, FileLayoutIsWhatParaViewExpects) {
  const ParticleFileData data = sampleParticles(10);
  const std::string binary = written(data);
  EXPECT_NE(binary.find(R"(type="PolyData")"), std::string::npos);
  EXPECT_NE(binary.find(R"(<AppendedData encoding="raw">)"), std::string::npos);
  EXPECT_EQ(binary.find("compressor="), std::string::npos);
  EXPECT_NE(binary.find(R"(NumberOfPoints="10")"), std::string::npos);
  EXPECT_NE(binary.find(R"(NumberOfVerts="10")"), std::string::npos);
  EXPECT_NE(binary.find(R"(type="Float64" Name="TimeValue" NumberOfTuples="1")"),
            std::string::npos);
  EXPECT_NE(binary.find(R"(type="Float64" Name="velocity" NumberOfComponents="3")"),
            std::string::npos);
  EXPECT_NE(binary.find(R"(type="UInt8" Name="kind")"), std::string::npos);
  EXPECT_NE(binary.find(R"(type="Int32" Name="body")"), std::string::npos);
  EXPECT_NE(binary.find(R"(type="Int64" Name="id")"), std::string::npos);
  EXPECT_NE(binary.find(R"(type="String" Name="bodyNames")"), std::string::npos);

  const std::string compressed = written(data, {.binary = true, .compressed = true});
  EXPECT_NE(compressed.find(R"(compressor="vtkZLibDataCompressor")"), std::string::npos);

  const std::string ascii = written(data, {.binary = false});
  EXPECT_NE(ascii.find(R"(format="ascii")"), std::string::npos);
  EXPECT_EQ(ascii.find("AppendedData"), std::string::npos);
}

TEST_F(ParticleFileTest, OtherNumericTypesAreConverted) {
  // An ascii file retyped by hand (ids as Float64, kinds as Int32, density as Float32).
  std::string ascii = written(sampleParticles(20, 5), {.binary = false});
  ascii = replaceOnce(ascii, R"(type="Int64" Name="id")", R"(type="Float64" Name="id")");
  ascii = replaceOnce(ascii, R"(type="UInt8" Name="kind")", R"(type="Int32" Name="kind")");
  ascii =
      replaceOnce(ascii, R"(type="Float64" Name="density")", R"(type="Float32" Name="density")");
  const ParticleFileData expected = sampleParticles(20, 5);
  const ParticleFileData read = readAsFile(ascii);
  EXPECT_EQ(read.id, expected.id);
  EXPECT_EQ(read.kind, expected.kind);
  for (std::size_t i = 0; i < read.size(); ++i)
    EXPECT_EQ(read.density[i], static_cast<double>(static_cast<float>(expected.density[i])));
}

TEST_F(ParticleFileTest, MissingTimeValueMeansZero) {
  std::string ascii = written(sampleParticles(5), {.binary = false});
  ascii = replaceOnce(ascii, R"(Name="TimeValue")", R"(Name="SomethingElse")");
  EXPECT_EQ(readAsFile(ascii).time, 0.0);
}

// ------------------------------------------------------------------------------------------
// Files that must be refused

TEST_F(ParticleFileTest, MissingFileAndDirectoryAreRefused) {
  EXPECT_INPUT_ERROR(readParticles(dir_ / "nothing.vtp"), "cannot read particle file",
                     "nothing.vtp", "no such file");
  EXPECT_INPUT_ERROR(readParticles(dir_), "not a regular file");
}

TEST_F(ParticleFileTest, GarbageIsRefused) {
  std::mt19937 random(7);
  std::string noise(5000, '\0');
  for (char& c : noise) c = static_cast<char>(random());
  for (const std::string& bytes :
       {std::string(), std::string("hello\n"), noise, std::string("<VTKFile>") + noise,
        std::string("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"></VTKFile>\n"),
        std::string("<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid/></VTKFile>")}) {
    EXPECT_INPUT_ERROR(readAsFile(bytes), "particles.vtp", "corrupt or truncated VTK file");
  }
}

TEST_F(ParticleFileTest, TruncatedFilesAreRefused) {
  for (WriteOptions options : {WriteOptions{}, WriteOptions{.binary = true, .compressed = true},
                               WriteOptions{.binary = false}}) {
    const std::string bytes = written(sampleParticles(400, 6), options);
    const std::size_t n = bytes.size();
    // n - 2 cuts into "</VTKFile>"; n - 1 only drops the final newline (still a valid file).
    for (std::size_t keep : {std::size_t{1}, n / 10, n / 2, 9 * n / 10, n - 2}) {
      SCOPED_TRACE(testing::Message() << "binary " << options.binary << " compressed "
                                      << options.compressed << " keep " << keep << "/" << n);
      EXPECT_INPUT_ERROR(readAsFile(bytes.substr(0, keep)), "corrupt or truncated VTK file");
    }
    EXPECT_EQ(readAsFile(bytes.substr(0, n - 1)).size(), 400u);
  }
}

TEST_F(ParticleFileTest, ShortDataWithIntactEndIsRefused) {
  // Data cut in the middle but the closing tags put back: the block sizes no longer fit.
  for (WriteOptions options : {WriteOptions{}, WriteOptions{.binary = true, .compressed = true}}) {
    const std::string bytes = written(sampleParticles(400, 6), options);
    const std::size_t dataStart = bytes.find("<AppendedData");
    const std::size_t dataEnd = bytes.rfind("\n  </AppendedData>");
    ASSERT_NE(dataStart, std::string::npos);
    ASSERT_NE(dataEnd, std::string::npos);
    // The last cut drops one 8-byte value. (A cut of up to 3 bytes is absorbed by the
    // whitespace before </AppendedData> and cannot be told from a sound file.)
    for (std::size_t keep : {dataStart + (dataEnd - dataStart) / 10, (dataStart + dataEnd) / 2,
                             dataEnd - (dataEnd - dataStart) / 10, dataEnd - 8}) {
      SCOPED_TRACE(testing::Message() << "compressed " << options.compressed << " keep " << keep);
      EXPECT_INPUT_ERROR(readAsFile(bytes.substr(0, keep) + "\n  </AppendedData>\n</VTKFile>\n"),
                         "corrupt or truncated VTK file");
    }
  }
}

TEST_F(ParticleFileTest, DamagedHeaderIsRefusedBeforeVtkSeesIt) {
  // Each of these crashes (or exhausts memory in) vtkXMLPolyDataReader when unchecked.
  const std::string bytes = written(sampleParticles(50));
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(type="Float64" Name="TimeValue")",
                                            R"(typ="Float64" Name="TimeValue")")),
                     "corrupt or truncated VTK file", "'TimeValue' has no type");
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(NumberOfPoints="50")",
                                            R"(NumberOfPoints="99999999999999")")),
                     "corrupt or truncated VTK file", "NumberOfPoints");
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(Name="body")", R"(Nome="body")")),
                     "corrupt or truncated VTK file", "without a Name");
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, "</PointData>", "</PointDat>")),
                     "corrupt or truncated VTK file");
  // One NUL too many in the body names makes VTK write past its string array.
  EXPECT_INPUT_ERROR(
      readAsFile(replaceOnce(bytes, std::string("walls\0", 6), std::string("wa\0ls\0", 6))),
      "corrupt or truncated VTK file", "bodyNames");
  const std::string ascii = written(sampleParticles(50), {.binary = false});
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(ascii, "119 97 108 108 115 0", "119 97 00 108 115 0")),
                     "corrupt or truncated VTK file", "bodyNames");
}

TEST_F(ParticleFileTest, ErrorsQuotingTheFileStayOneLine) {
  // Found by tests/fuzz/particleFileFuzz: an attribute value with a line break went into the
  // message as it was. Control characters are escaped, and a long quote is cut. (XML turns a
  // line break typed in an attribute into a space; a character reference keeps it.)
  const std::string bytes = written(sampleParticles(3));
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(
                         bytes, R"(Name="velocity" NumberOfComponents="3" format="appended")",
                         "Name=\"velocity\" NumberOfComponents=\"3\" format=\"appen&#10;ded\"")),
                     "corrupt or truncated VTK file",
                     "point array 'velocity' has unknown format 'appen\\x0aded'");
  const std::string message = inputErrorOf([&] {
    readAsFile(replaceOnce(
        bytes, R"(Name="velocity" NumberOfComponents="3" format="appended")",
        R"(Name="velocity" NumberOfComponents="3" format=")" + std::string(5000, 'x') + "\""));
  });
  EXPECT_NE(message.find("has unknown format 'xxx"), std::string::npos) << message;
  EXPECT_LT(message.size(), 400u) << message;
}

TEST_F(ParticleFileTest, RandomDamageNeverCrashes) {
  // A small fixed-seed fuzz: every damaged file is either refused with an InputError or read.
  // (Longer runs of the same mutations found the crashes the structure check now prevents.)
  std::mt19937 random(2024);
  for (WriteOptions options : {WriteOptions{}, WriteOptions{.binary = true, .compressed = true},
                               WriteOptions{.binary = false}}) {
    const std::string bytes = written(sampleParticles(30, 8), options);
    const std::size_t header = std::min(bytes.find("<AppendedData"), bytes.size());
    for (int trial = 0; trial < 300; ++trial) {
      std::string damaged = bytes;
      for (int edit = 0, edits = 1 + static_cast<int>(random() % 3); edit < edits; ++edit) {
        // Mostly in the header, where VTK trusts what it reads.
        const std::size_t at = random() % (random() % 4 ? header : damaged.size());
        switch (random() % 4) {
          case 0: damaged[at] = static_cast<char>(random()); break;
          case 1: damaged.erase(at, 1 + random() % 8); break;
          case 2: damaged.insert(at, 1, static_cast<char>(random())); break;
          default: damaged.insert(at, std::to_string(random())); break;
        }
      }
      try {
        readAsFile(damaged);
      } catch (const InputError&) {
      }
    }
  }
}

// The reference positions of moving bodies (written by sphFoam, not by preProcess) travel with
// their particles: bitwise, in id order whatever the written order, checked like the others, and
// absent when not written.
TEST_F(ParticleFileTest, ReferencePositionsAreOptionalAndRoundTrip) {
  ParticleFileData data = sampleParticles(100, 5);
  writeParticles(dir_ / "none.vtp", data);
  EXPECT_TRUE(readParticles(dir_ / "none.vtp").referencePosition.empty());
  std::mt19937_64 random(6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t i = 0; i < data.size(); ++i)
    data.referencePosition.push_back({unit(random), 0.0, unit(random)});
  writeParticles(dir_ / "p.vtp", data);
  expectSameBits(data, readParticles(dir_ / "p.vtp"));
  writeParticles(dir_ / "c.vtp", data, {.binary = true, .compressed = true});
  expectSameBits(data, readParticles(dir_ / "c.vtp"));

  ParticleFileData reversed = data;
  std::reverse(reversed.position.begin(), reversed.position.end());
  std::reverse(reversed.velocity.begin(), reversed.velocity.end());
  std::reverse(reversed.density.begin(), reversed.density.end());
  std::reverse(reversed.pressure.begin(), reversed.pressure.end());
  std::reverse(reversed.mass.begin(), reversed.mass.end());
  std::reverse(reversed.kind.begin(), reversed.kind.end());
  std::reverse(reversed.body.begin(), reversed.body.end());
  std::reverse(reversed.id.begin(), reversed.id.end());
  std::reverse(reversed.referencePosition.begin(), reversed.referencePosition.end());
  writeParticles(dir_ / "r.vtp", reversed);
  expectSameBits(data, readParticles(dir_ / "r.vtp"));

  data.referencePosition[42][2] = std::numeric_limits<double>::quiet_NaN();
  writeParticles(dir_ / "nan.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "nan.vtp"),
                     "NaN in 'referencePosition' of particle id 42");
  data.referencePosition.pop_back();
  EXPECT_INPUT_ERROR(writeParticles(dir_ / "short.vtp", data),
                     "'referencePosition' has 99 values for 100 particles");
}

TEST_F(ParticleFileTest, MissingOrMisshapenArraysAreRefused) {
  const std::string bytes = written(sampleParticles(30));
  // Same length, so the appended offsets stay valid.
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(Name="density")", R"(Name="densitx")")),
                     "particles.vtp", "point array 'density' missing");
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(Name="id")", R"(Name="ix")")),
                     "point array 'id' missing");
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(Name="dx")", R"(Name="dy")")),
                     "field data 'dx' missing");

  // In ascii nothing depends on byte offsets, so arrays can be renamed freely.
  std::string ascii = written(sampleParticles(30), {.binary = false});
  ascii = replaceOnce(ascii, R"(Name="velocity")", R"(Name="oldVelocity")");
  ascii = replaceOnce(ascii, R"(Name="density")", R"(Name="velocity")");
  EXPECT_INPUT_ERROR(readAsFile(ascii), "point array 'velocity' has 1 components, expected 3");
}

TEST_F(ParticleFileTest, NonFiniteValuesAreRefusedWithTheParticleId) {
  ParticleFileData data = sampleParticles(40);
  data.velocity[17][2] = std::numeric_limits<double>::quiet_NaN();
  writeParticles(dir_ / "p.vtp", data);  // a broken state must still be writable (.failed/)
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "NaN in 'velocity' of particle id 17");

  data = sampleParticles(40);
  data.density[5] = std::numeric_limits<double>::infinity();
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "infinity in 'density' of particle id 5");

  data = sampleParticles(40);
  data.position[33][0] = -std::numeric_limits<double>::infinity();
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'points' of particle id 33");
}

TEST_F(ParticleFileTest, BadIdsAndKindsAreRefused) {
  ParticleFileData data = sampleParticles(10);
  data.id[7] = 3;
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "duplicate particle id 3");

  data = sampleParticles(10);
  data.id[4] = -4;
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'id'", "-4", ">= 0");

  data = sampleParticles(10);
  data.kind[6] = 3;
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'kind' of particle id 6 is 3");

  std::string ascii = written(sampleParticles(10), {.binary = false});
  ascii = replaceOnce(ascii, R"(type="Int64" Name="id")", R"(type="Float64" Name="id")");
  const std::size_t ids = ascii.find("0 1 2 3 4 5", ascii.find(R"(Name="id")"));
  ASSERT_NE(ids, std::string::npos);
  ascii.replace(ids, 11, "0 1 2.5 3 4 5");
  EXPECT_INPUT_ERROR(readAsFile(ascii), "'id'", "2.5", "expected an integer");
}

TEST_F(ParticleFileTest, BadFieldDataIsRefused) {
  ParticleFileData data = sampleParticles(10);
  data.dimension = 4;
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'dimension' is 4, expected 2 or 3");

  data = sampleParticles(10);
  data.dx = 0;
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'dx' is 0, expected > 0");

  data = sampleParticles(10);
  data.domainMin[2] = 1.0;
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'domainMin'", "'domainMax'", "along z");

  data = sampleParticles(10);
  data.bedLevel = std::numeric_limits<double>::quiet_NaN();
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'bedLevel' is not finite");
}

// The subdomain of a processor<N> file (decomposePar) and the boxes of all: absent in a whole
// case's file, kept exactly, checked when read.
TEST_F(ParticleFileTest, SubdomainOfADecomposedCaseRoundTripsAndIsChecked) {
  ParticleFileData data = sampleParticles(10);
  writeParticles(dir_ / "whole.vtp", data);
  EXPECT_EQ(readParticles(dir_ / "whole.vtp").subdomain, -1);
  EXPECT_TRUE(readParticles(dir_ / "whole.vtp").subdomainBoxes.empty());
  data.subdomain = 1;
  data.subdomainBoxes = {{-1.0, 0.0, -1.0, 0.1 + 0.2, 0.0, 2.0}, {0.1 + 0.2, 0.0, -1.0, 4.0, 0.0, 2.0}};
  for (const WriteOptions options : {WriteOptions{}, WriteOptions{.binary = false}}) {
    writeParticles(dir_ / "part.vtp", data, options);
    const ParticleFileData read = readParticles(dir_ / "part.vtp");
    EXPECT_EQ(read.subdomain, 1);
    EXPECT_EQ(read.subdomainBoxes, data.subdomainBoxes);
    expectSameBits(data, read);
  }

  data.subdomain = 2;
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'subdomain' is 2, expected 0 to 1");
  data.subdomain = 0;
  data.subdomainBoxes[1][2] = 3.0;
  writeParticles(dir_ / "p.vtp", data);
  EXPECT_INPUT_ERROR(readParticles(dir_ / "p.vtp"), "'subdomainBoxes' box 1 is not a box", "along z");
  data.subdomainBoxes[1][2] = -1.0;
  writeParticles(dir_ / "p.vtp", data, {.binary = false});
  const std::string bytes = replaceOnce(readBytes(dir_ / "p.vtp"), "Name=\"subdomain\"", "Name=\"other\"");
  EXPECT_INPUT_ERROR(readAsFile(bytes), "'subdomain' and 'subdomainBoxes'", "must come together");
}

TEST_F(ParticleFileTest, VtkErrorsDoNotReachStderr) {
  // A value VTK's ascii reader cannot parse (the structure check only counts the values).
  const std::string ascii = written(sampleParticles(20), {.binary = false});
  const std::size_t mass = ascii.find('>', ascii.find(R"(Name="mass")")) + 1;
  const std::size_t value = ascii.find_first_not_of(" \n", mass);
  const std::string damaged =
      ascii.substr(0, value) + "x" + ascii.substr(ascii.find_first_of(" \n", value));
  testing::internal::CaptureStderr();
  const std::string message = inputErrorOf([&] { readAsFile(damaged); });
  const std::string stderrText = testing::internal::GetCapturedStderr();
  EXPECT_NE(message.find("corrupt or truncated VTK file (Cannot read point data array \"mass\""),
            std::string::npos)
      << message;
  EXPECT_EQ(stderrText, "");
}

TEST_F(ParticleFileTest, MalformedXmlIsRefusedByTheXmlParser) {
  // expat reads the header: what is not well-formed XML never reaches VTK's reader.
  const std::string bytes = written(sampleParticles(20));
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(Name="mass")", R"(Name="m&ss")")),
                     "particles.vtp", "corrupt or truncated VTK file (malformed XML at line",
                     "not well-formed (invalid token)");
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(Name="mass")", R"(Name="mass" Name="m")")),
                     "corrupt or truncated VTK file (malformed XML", "duplicate attribute");
  const std::string ascii = written(sampleParticles(20), {.binary = false});
  EXPECT_INPUT_ERROR(readAsFile(ascii + "<VTKFile></VTKFile>\n"), "corrupt or truncated VTK file",
                     "junk after document element");
}

TEST_F(ParticleFileTest, DoctypeEntitiesAndCdataAreRefused) {
  // Entity expansion is how XML parsers get hurt ("billion laughs"); VTK never writes any.
  const std::string bytes = written(sampleParticles(10));
  const std::string declaration = "<?xml version=\"1.0\"?>\n";
  EXPECT_INPUT_ERROR(
      readAsFile(declaration +
                 "<!DOCTYPE VTKFile [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;\">]>\n" +
                 bytes),
      "particles.vtp", "corrupt or truncated VTK file", "DOCTYPE declarations are not allowed");
  EXPECT_INPUT_ERROR(
      readAsFile(declaration + "<!DOCTYPE VTKFile SYSTEM \"/etc/passwd\">\n" + bytes),
      "DOCTYPE declarations are not allowed");
  EXPECT_INPUT_ERROR(readAsFile(replaceOnce(bytes, R"(Name="mass")", R"(Name="&a;")")),
                     "corrupt or truncated VTK file", "undefined entity");
  const std::string ascii = written(sampleParticles(10), {.binary = false});
  const std::size_t mass = ascii.find('>', ascii.find(R"(Name="mass")")) + 1;
  EXPECT_INPUT_ERROR(readAsFile(ascii.substr(0, mass) + "<![CDATA[ ]]>" + ascii.substr(mass)),
                     "corrupt or truncated VTK file", "CDATA sections are not allowed");
}

// ------------------------------------------------------------------------------------------
// Write failures

TEST_F(ParticleFileTest, WriteIntoMissingDirectoryThrows) {
  const fs::path file = dir_ / "no" / "such" / "particles.vtp";
  const std::string name = file.string();
  EXPECT_INPUT_ERROR(writeParticles(file, sampleParticles(5)), "cannot write", name.c_str(),
                     "No such file or directory");
  EXPECT_INPUT_ERROR(writeParticles(dir_, sampleParticles(5)), "cannot write",
                     "not a regular file");
}

TEST_F(ParticleFileTest, InconsistentDataIsNotWritten) {
  ParticleFileData data = sampleParticles(5);
  data.mass.pop_back();
  EXPECT_INPUT_ERROR(writeParticles(dir_ / "p.vtp", data), "cannot write",
                     "'mass' has 4 values for 5 particles");
  data = sampleParticles(5);
  data.bodyNames[1] = std::string("wa\0lls", 6);
  EXPECT_INPUT_ERROR(writeParticles(dir_ / "p.vtp", data), "cannot write", "NUL");
}

TEST_F(ParticleFileTest, WriteToFullDeviceThrowsAndLeavesItAlone) {
  // A private twin of /dev/full (VTK deletes the file of a failed write, so the real one is
  // not used here).
  const fs::path device = dir_ / "full";
  if (::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
    GTEST_SKIP() << "cannot create a device node here";
  EXPECT_INPUT_ERROR(writeParticles(device, sampleParticles(5)), "cannot write");
  EXPECT_INPUT_ERROR(writeFileAtomically(device, "text"), "cannot write");
  EXPECT_TRUE(fs::is_character_file(device));
}

// Child-process bodies of the death tests below: the exit code says how many expected errors
// came (macros cannot take braced initialisers).
int writeUnderFileSizeLimit(const fs::path& file, const fs::path& text) {
  std::signal(SIGXFSZ, SIG_IGN);
  const rlimit limit{64 * 1024, 64 * 1024};
  if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return 10;
  int failures = 0;
  // Ascii included: VTK 9.1 itself crashes when an ascii write fails part way.
  for (WriteOptions options : {WriteOptions{}, WriteOptions{.binary = true, .compressed = true},
                               WriteOptions{.binary = false}}) {
    try {
      writeParticles(file, sampleParticles(20000), options);
    } catch (const InputError& error) {
      failures += std::string(error.what()).starts_with("cannot write '" + file.string() + "'");
    }
  }
  try {
    writeFileAtomically(text, std::string(1 << 20, 'x'));
  } catch (const InputError& error) {
    failures += std::string(error.what()).find("File too large") != std::string::npos;
  }
  return failures == 4 ? 0 : 1;
}

int writeAsNobody(const fs::path& locked) {
  // Root ignores permissions: drop to "nobody" in this child first.
  if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) return 10;
  int failures = 0;
  try {
    writeParticles(locked / "particles.vtp", sampleParticles(5));
  } catch (const InputError& error) {
    failures += std::string(error.what()).starts_with("cannot write");
  }
  try {
    writeFileAtomically(locked / "particles.pvd", "x");
  } catch (const InputError& error) {
    failures += std::string(error.what()).find("Permission denied") != std::string::npos;
  }
  try {
    StagedDirectory staged(locked / "0.1");
  } catch (const InputError& error) {
    failures += std::string(error.what()).starts_with("cannot write");
  }
  return failures == 3 ? 0 : 1;
}

TEST_F(ParticleFileTest, DiskFullDuringWriteThrows) {
  // RLIMIT_FSIZE makes write() fail part way (EFBIG) as a full disk would, in a child process.
  const fs::path file = dir_ / "big.vtp";
  const fs::path text = dir_ / "big.txt";
  writeFileAtomically(text, "old content");
  expectChildSucceeds([&] { return writeUnderFileSizeLimit(file, text); });
  EXPECT_EQ(readBytes(text), "old content");  // the old file survives a failed write
  EXPECT_FALSE(fs::exists(dir_ / "big.txt.tmp"));
}

TEST_F(ParticleFileTest, UnwritableDirectoryThrows) {
  const fs::path locked = dir_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
  expectChildSucceeds([&] { return writeAsNobody(locked); });
}

// ------------------------------------------------------------------------------------------
// Time directories

TEST(TimeName, UsesTheGeneralFormat) {
  EXPECT_EQ(timeName(0.0), "0");
  EXPECT_EQ(timeName(-0.0), "0");
  EXPECT_EQ(timeName(0.05), "0.05");
  EXPECT_EQ(timeName(1.5), "1.5");
  EXPECT_EQ(timeName(2.0), "2");
  EXPECT_EQ(timeName(100.0), "100");
  EXPECT_EQ(timeName(0.1 + 0.2), "0.3");
  EXPECT_EQ(timeName(3 * 0.1), "0.3");
  EXPECT_EQ(timeName(1e-05), "1e-05");
  EXPECT_EQ(timeName(1234567.0), "1.23457e+06");
  EXPECT_EQ(timeName(0.123456789, 3), "0.123");
  EXPECT_EQ(timeName(0.1 + 0.2, 17), "0.30000000000000004");
  EXPECT_THROW(timeName(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST_F(ParticleFileTest, ListTimeDirectoriesKeepsOnlyNumericDirectories) {
  for (const char* name :
       {"10", "0.1", "0", "2", "0.05", "1e-05", "0.1.tmp", "0.1.failed", "0.1.old", "constant",
        "system", "postProcessing", "1.5x", "inf", "nan", " 1", "+1", ""})
    if (*name) fs::create_directory(dir_ / name);
  writeBytes(dir_ / "0.2", "a file, not a time directory");
  std::vector<std::string> names;
  std::vector<double> values;
  for (const TimeDirectory& time : listTimeDirectories(dir_)) {
    names.push_back(time.name);
    values.push_back(time.value);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"0", "1e-05", "0.05", "0.1", "2", "10"}));
  EXPECT_EQ(values, (std::vector<double>{0, 1e-05, 0.05, 0.1, 2, 10}));
  EXPECT_INPUT_ERROR(listTimeDirectories(dir_ / "missing"), "missing");
}

TEST_F(ParticleFileTest, PvdListsTimeDirectoriesWithParticlesInOrder) {
  for (const char* name : {"0.1", "0", "0.05", "0.15", "0.15.tmp", "constant"})
    fs::create_directory(dir_ / name);
  for (const char* name : {"0.1", "0", "0.15", "0.15.tmp"})
    writeBytes(dir_ / name / "particles.vtp", "x");
  writePvd(dir_);
  EXPECT_EQ(readBytes(dir_ / "particles.pvd"),
            "<?xml version=\"1.0\"?>\n"
            "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            "  <Collection>\n"
            "    <DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"0/particles.vtp\"/>\n"
            "    <DataSet timestep=\"0.10000000000000001\" group=\"\" part=\"0\" "
            "file=\"0.1/particles.vtp\"/>\n"
            "    <DataSet timestep=\"0.14999999999999999\" group=\"\" part=\"0\" "
            "file=\"0.15/particles.vtp\"/>\n"
            "  </Collection>\n"
            "</VTKFile>\n");
  EXPECT_FALSE(fs::exists(dir_ / "particles.pvd.tmp"));

  // Rewritten when a time is added.
  writeBytes(dir_ / "0.05" / "particles.vtp", "x");
  writePvd(dir_);
  EXPECT_NE(
      readBytes(dir_ / "particles.pvd")
          .find("timestep=\"0.050000000000000003\" group=\"\" part=\"0\" "
                "file=\"0.05/particles.vtp\"/>\n    <DataSet timestep=\"0.10000000000000001\""),
      std::string::npos);
}

TEST_F(ParticleFileTest, WriteFileAtomicallyReplacesContent) {
  const fs::path file = dir_ / "controlDict";
  writeFileAtomically(file, "first\n");
  EXPECT_EQ(readBytes(file), "first\n");
  writeFileAtomically(file, "second, longer\n");
  EXPECT_EQ(readBytes(file), "second, longer\n");
  EXPECT_FALSE(fs::exists(dir_ / "controlDict.tmp"));
  EXPECT_INPUT_ERROR(writeFileAtomically(dir_ / "missing" / "file", "x"), "cannot write",
                     "No such file or directory");
  EXPECT_INPUT_ERROR(writeFileAtomically(dir_, "x"), "cannot write", "not a regular file");
}

// ------------------------------------------------------------------------------------------
// StagedDirectory

TEST_F(ParticleFileTest, StagedDirectoryCommitPublishesEverything) {
  const fs::path final = dir_ / "0.05";
  {
    StagedDirectory staged(final);
    EXPECT_EQ(staged.path(), dir_ / "0.05.tmp");
    EXPECT_TRUE(fs::is_directory(staged.path()));
    EXPECT_FALSE(fs::exists(final));  // nothing visible before commit
    writeParticles(staged.path() / "particles.vtp", sampleParticles(10));
    fs::create_directory(staged.path() / "uniform");
    writeBytes(staged.path() / "uniform" / "time", "value 0.050000000000000003;\n");
    staged.commit();
    EXPECT_TRUE(fs::is_directory(final));
  }
  EXPECT_FALSE(fs::exists(dir_ / "0.05.tmp"));
  EXPECT_EQ(readParticles(final / "particles.vtp").size(), 10u);
  EXPECT_EQ(readBytes(final / "uniform" / "time"), "value 0.050000000000000003;\n");
  // Listed as a time directory only once it is committed.
  ASSERT_EQ(listTimeDirectories(dir_).size(), 1u);
  EXPECT_EQ(listTimeDirectories(dir_)[0].name, "0.05");
}

TEST_F(ParticleFileTest, StagedDirectoryCommitReplacesAnExistingDirectory) {
  const fs::path final = dir_ / "0.1";
  fs::create_directories(final / "uniform");
  writeBytes(final / "stale.txt", "old");
  writeBytes(final / "uniform" / "time", "old");
  StagedDirectory staged(final);
  writeBytes(staged.path() / "new.txt", "new");
  staged.commit();
  EXPECT_EQ(readBytes(final / "new.txt"), "new");
  EXPECT_FALSE(fs::exists(final / "stale.txt"));
  EXPECT_FALSE(fs::exists(final / "uniform"));
  EXPECT_FALSE(fs::exists(dir_ / "0.1.old"));
  EXPECT_FALSE(fs::exists(dir_ / "0.1.tmp"));
}

TEST_F(ParticleFileTest, StagedDirectoryWithoutCommitLeavesNoTrace) {
  const fs::path final = dir_ / "0.2";
  fs::create_directory(final);
  writeBytes(final / "keep.txt", "previous result");
  {
    StagedDirectory staged(final);
    writeParticles(staged.path() / "particles.vtp", sampleParticles(3));
    fs::create_directory(staged.path() / "uniform");
    writeBytes(staged.path() / "uniform" / "time", "x");
  }  // e.g. an exception while writing
  EXPECT_FALSE(fs::exists(dir_ / "0.2.tmp"));
  EXPECT_EQ(readBytes(final / "keep.txt"), "previous result");
}

TEST_F(ParticleFileTest, StagedDirectoryRemovesAStaleTemporary) {
  // What a crash during an earlier write leaves behind.
  fs::create_directories(dir_ / "0.3.tmp" / "uniform");
  writeBytes(dir_ / "0.3.tmp" / "half-written.vtp", "<VTKFile");
  StagedDirectory staged(dir_ / "0.3/");  // trailing separator names the same directory
  EXPECT_EQ(staged.path(), dir_ / "0.3.tmp");
  EXPECT_TRUE(fs::is_empty(staged.path()));
  staged.commit();
  EXPECT_TRUE(fs::is_directory(dir_ / "0.3"));
}

TEST_F(ParticleFileTest, StagedDirectoryFailuresAreInputErrors) {
  writeBytes(dir_ / "aFile", "x");
  EXPECT_INPUT_ERROR(StagedDirectory(dir_ / "aFile" / "0.1"), "cannot write", "aFile");
}

}  // namespace
