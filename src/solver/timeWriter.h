#pragma once
// Writes the time directories of a run (doc/design.md section 8.4) in the background while the
// solver goes on: most of a write is waiting for fsync. One write at a time, so directories
// appear in time order; purgeWrite N keeps only the N latest written by this run.
#include <filesystem>
#include <future>
#include <string>
#include <vector>

#include "io/particleFile.h"
#include "solver/caseState.h"

namespace sph {

class TimeWriter {
 public:
  explicit TimeWriter(std::filesystem::path caseDir) : caseDir_(std::move(caseDir)) {}

  // Starts writing <case>/<name>/ (after the write in flight has finished), then purges the
  // oldest time directories of this run beyond purgeWrite (0: none).
  void write(io::ParticleFileData data, const TimeState& time, std::string name,
             const WriteSettings& settings, int purgeWrite);
  // Waits for the write in flight; its error, if any, surfaces here.
  void finish();

 private:
  void purge(const std::string& name, int keep);

  std::filesystem::path caseDir_;
  std::vector<std::string> written_;  // by this run, oldest first (for purgeWrite)
  std::future<void> pending_;         // the time directory being written
};

}  // namespace sph
