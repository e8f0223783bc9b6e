#include "solver/timeWriter.h"

#include <algorithm>

#include "io/timeDirectories.h"

namespace fs = std::filesystem;

namespace sph {

void TimeWriter::write(io::ParticleFileData data, const TimeState& time, std::string name,
                       const WriteSettings& settings, int purgeWrite) {
  finish();
  pending_ = std::async(std::launch::async, [this, data = std::move(data), time,
                                             name = std::move(name), settings, purgeWrite] {
    writeTimeDirectory(caseDir_, data, time, settings);
    purge(name, purgeWrite);
  });
}

void TimeWriter::finish() {
  if (pending_.valid()) pending_.get();
}

// Runs on the writer thread (one write at a time), so written_ is its own.
void TimeWriter::purge(const std::string& name, int keep) {
  if (keep <= 0) return;
  std::erase(written_, name);  // rewritten: it is the newest again, not a second entry
  written_.push_back(name);
  bool removed = false;
  while (static_cast<int>(written_.size()) > keep) {
    // Renamed first, so that a crash never leaves a half-removed time directory behind.
    const fs::path dir = caseDir_ / written_.front(), doomed = dir.string() + ".purge";
    fs::remove_all(doomed);
    fs::rename(dir, doomed);
    fs::remove_all(doomed);
    written_.erase(written_.begin());
    removed = true;
  }
  if (removed) io::writePvd(caseDir_);
}

}  // namespace sph
