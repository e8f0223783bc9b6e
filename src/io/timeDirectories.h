#pragma once
// The time-directory layout of a case (doc/design.md sections 3.3, 3.5 and 8.4): numeric
// directory names, crash-safe writing under a temporary name, the .pvd collections.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph::io {

struct TimeDirectory {
  double value;      // the time the name stands for
  std::string name;  // directory name, e.g. "0.05"
};

// Directory name of a time value in OpenFOAM's "general" format with `precision` significant
// digits (0 -> "0", 0.05 -> "0.05", 1.5 -> "1.5", 1e-05 -> "1e-05").
std::string timeName(double time, int precision = 6);

// All time directories of a case, sorted by value. A time directory is a directory whose whole
// name parses as a finite number; "0.1.tmp", "0.1.failed", "system" are not.
std::vector<TimeDirectory> listTimeDirectories(const std::filesystem::path& caseDir);

// Rewrites dir/<collectionName> (a ParaView .pvd) to list <time>/<fileName> of every time
// directory under dir that holds one, sorted by time, with its time value to 17 digits;
// written to a temporary file and renamed. A run over part of the times keeps the others.
void writeCollection(const std::filesystem::path& dir, const std::string& fileName,
                     const std::string& collectionName);

// The case's particles.pvd: every <time>/particles.vtp, and for a decomposed case's times not
// reconstructed, processors/<time>/particles.pvtp (particleSummary.h), so that ParaView opens
// the case as one over all its times.
void writePvd(const std::filesystem::path& caseDir);

// Crash-safe creation of a directory: files are written into "<final>.tmp/", commit() renames
// it onto <final> (replacing an older directory of that name only at that moment).
// If the object is destroyed without commit() the temporary directory is removed.
class StagedDirectory {
 public:
  explicit StagedDirectory(std::filesystem::path finalPath);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return temporary_; }  // write files here
  void commit();  // fsyncs the files and renames; throws InputError on failure

 private:
  std::filesystem::path final_, temporary_;
  bool committed_ = false;
};

// Writes text to file via "<file>.tmp" + rename (fsynced).
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

}  // namespace sph::io
