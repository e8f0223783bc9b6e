// Unit tests of -time / -latestTime selection (src/postProcess/timeSelection.h) on a scratch
// case with a few time directories.
#include <gtest/gtest.h>

#include <fstream>

#include "core/errors.h"
#include "postProcess/timeSelection.h"

namespace {

namespace fs = std::filesystem;
using sph::postProcess::selectTimes;

struct ScratchCase {
  fs::path dir = fs::temp_directory_path() / ("sphTimeSelection" + std::to_string(::getpid()));
  ScratchCase() {
    fs::remove_all(dir);
    for (const char* t : {"0", "0.1", "0.2", "0.30000000000000004", "1.5", "0.4.tmp"}) {
      fs::create_directories(dir / t);
      std::ofstream(dir / t / "particles.vtp") << "x";
    }
    fs::create_directories(dir / "0.7");  // no particles.vtp: not a time to process
  }
  ~ScratchCase() { fs::remove_all(dir); }
};

std::vector<std::string> names(const std::vector<sph::io::TimeDirectory>& times) {
  std::vector<std::string> out;
  for (const auto& t : times) out.push_back(t.name);
  return out;
}

TEST(TimeSelection, AllByDefaultInTimeOrder) {
  ScratchCase c;
  EXPECT_EQ(names(selectTimes(c.dir, std::nullopt, false)),
            (std::vector<std::string>{"0", "0.1", "0.2", "0.30000000000000004", "1.5"}));
}

TEST(TimeSelection, ValuesRangesAndOpenEnds) {
  ScratchCase c;
  EXPECT_EQ(names(selectTimes(c.dir, "0.1", false)), (std::vector<std::string>{"0.1"}));
  // A bound matches the directory despite round-off in its name.
  EXPECT_EQ(names(selectTimes(c.dir, "0.2:0.3", false)),
            (std::vector<std::string>{"0.2", "0.30000000000000004"}));
  EXPECT_EQ(names(selectTimes(c.dir, ":0.1", false)), (std::vector<std::string>{"0", "0.1"}));
  EXPECT_EQ(names(selectTimes(c.dir, "1:", false)), (std::vector<std::string>{"1.5"}));
  EXPECT_EQ(names(selectTimes(c.dir, "0,1.5", false)), (std::vector<std::string>{"0", "1.5"}));
}

TEST(TimeSelection, LatestTime) {
  ScratchCase c;
  EXPECT_EQ(names(selectTimes(c.dir, std::nullopt, true)), (std::vector<std::string>{"1.5"}));
  EXPECT_EQ(names(selectTimes(c.dir, ":0.2", true)), (std::vector<std::string>{"0.2"}));
}

TEST(TimeSelection, ClearErrors) {
  ScratchCase c;
  try {
    selectTimes(c.dir, "0.25", false);
    FAIL() << "no error";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("times 0 to 1.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(selectTimes(c.dir, "abc", false), sph::InputError);
  EXPECT_THROW(selectTimes(c.dir, "0.1,", false), sph::InputError);
  const fs::path empty = c.dir / "empty";
  fs::create_directories(empty);
  try {
    selectTimes(empty, std::nullopt, false);
    FAIL() << "no error";
  } catch (const sph::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no time directories"), std::string::npos) << e.what();
  }
}

}  // namespace
