// Time directories, ParaView collections (particles.pvd) and crash-safe writing (doc/design.md
// sections 3.3, 3.5 and 8.4).
#include "io/timeDirectories.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "core/errors.h"

namespace sph::io {

namespace fs = std::filesystem;

namespace {

std::string writeError(const fs::path& path, const std::string& reason) {
  return fmt::format("cannot write '{}': {}", path.string(), reason);
}

std::string writeError(const fs::path& path, int error) {
  return writeError(path, std::generic_category().message(error));
}

fs::path withSuffix(const fs::path& path, const char* suffix) {
  fs::path result = path;
  result += suffix;
  return result;
}

// The directory that holds `path` (for fsyncing the directory entry of a rename).
fs::path parentOf(const fs::path& path) {
  fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// fsync of a file or directory; what is durable after a crash is only what was fsynced.
void syncPath(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw InputError(writeError(path, errno));
  int result;
  do result = ::fsync(fd);
  while (result != 0 && errno == EINTR);
  const int error = errno;
  ::close(fd);
  // Some file systems cannot fsync a directory (EINVAL); nothing more can be done there.
  if (result != 0 && !(directory && error == EINVAL)) throw InputError(writeError(path, error));
}

void writeAll(int fd, const fs::path& file, const std::string& text) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      throw InputError(writeError(file, errno));
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

// A whole directory name that is a finite number ("0.05", "1e-05"); std::from_chars accepts no
// leading whitespace or '+', and a partial parse ("0.1.tmp") is rejected by the end check.
bool parseTimeName(const std::string& name, double& value) {
  if (name.empty()) return false;
  const char* end = name.data() + name.size();
  auto [stop, error] = std::from_chars(name.data(), end, value);
  return error == std::errc() && stop == end && std::isfinite(value);
}

}  // namespace

std::string timeName(double time, int precision) {
  if (!std::isfinite(time))
    throw std::invalid_argument(fmt::format("time {} has no directory name", time));
  if (time == 0) time = 0;  // -0 would give "-0"
  return fmt::format("{:.{}g}", time, std::clamp(precision, 1, 17));
}

std::vector<TimeDirectory> listTimeDirectories(const fs::path& caseDir) {
  std::vector<TimeDirectory> result;
  std::error_code ec;
  fs::directory_iterator it(caseDir, ec);
  if (ec)
    throw InputError(
        fmt::format("cannot list time directories of '{}': {}", caseDir.string(), ec.message()));
  for (fs::directory_iterator end; !ec && it != end; it.increment(ec)) {
    std::string name = it->path().filename().string();
    double value;
    std::error_code typeError;  // a dangling symlink is simply not a time directory
    if (parseTimeName(name, value) && it->is_directory(typeError))
      result.push_back({value, std::move(name)});
  }
  if (ec)
    throw InputError(
        fmt::format("cannot list time directories of '{}': {}", caseDir.string(), ec.message()));
  // Ties ("0.1" and "0.10") ordered by name so that the listing is reproducible.
  std::sort(result.begin(), result.end(), [](const TimeDirectory& a, const TimeDirectory& b) {
    return a.value != b.value ? a.value < b.value : a.name < b.name;
  });
  return result;
}

namespace {

// A .pvd of the files (relative to dir) at their times, in time order.
void writeCollectionOf(const fs::path& dir, std::vector<std::pair<TimeDirectory, std::string>> files,
                       const std::string& collectionName) {
  std::stable_sort(files.begin(), files.end(),
                   [](const auto& a, const auto& b) { return a.first.value < b.first.value; });
  std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const auto& [time, file] : files) {
    // 17 digits: ParaView's time is then exactly the solver's time.
    text += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                        time.value, file);
  }
  text +=
      "  </Collection>\n"
      "</VTKFile>\n";
  writeFileAtomically(dir / collectionName, text);
}

// <time>/<fileName> of every time under dir that holds one.
std::vector<std::pair<TimeDirectory, std::string>> filesOfTimes(const fs::path& dir, const std::string& fileName,
                                                                const std::string& prefix = "") {
  std::vector<std::pair<TimeDirectory, std::string>> files;
  std::error_code ec;
  if (!prefix.empty() && !fs::is_directory(dir / prefix, ec)) return files;
  for (const TimeDirectory& time : listTimeDirectories(prefix.empty() ? dir : dir / prefix)) {
    const std::string file = (prefix.empty() ? "" : prefix + "/") + time.name + "/" + fileName;
    if (fs::is_regular_file(dir / file, ec)) files.emplace_back(time, file);
  }
  return files;
}

}  // namespace

void writeCollection(const fs::path& dir, const std::string& fileName,
                     const std::string& collectionName) {
  writeCollectionOf(dir, filesOfTimes(dir, fileName), collectionName);
}

void writePvd(const fs::path& caseDir) {
  auto files = filesOfTimes(caseDir, "particles.vtp");
  for (auto& summary : filesOfTimes(caseDir, "particles.pvtp", "processors")) {
    const bool reconstructed = std::any_of(files.begin(), files.end(), [&](const auto& f) {
      return f.first.value == summary.first.value;
    });
    if (!reconstructed) files.push_back(std::move(summary));
  }
  writeCollectionOf(caseDir, std::move(files), "particles.pvd");
}

void writeFileAtomically(const fs::path& file, const std::string& text) {
  // rename() would replace whatever is there; a directory or a device is never meant.
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(writeError(file, "not a regular file"));
  const fs::path temporary = withSuffix(file, ".tmp");
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(writeError(file, errno));
  try {
    writeAll(fd, file, text);
    int result;
    do result = ::fsync(fd);
    while (result != 0 && errno == EINTR);
    if (result != 0) throw InputError(writeError(file, errno));
  } catch (...) {
    ::close(fd);
    ::unlink(temporary.c_str());
    throw;
  }
  // close() can report a delayed write error (NFS), so it counts too.
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw InputError(writeError(file, error));
  }
  if (::rename(temporary.c_str(), file.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw InputError(writeError(file, error));
  }
  syncPath(parentOf(file), true);
}

// ---------------------------------------------------------------------------------------------

StagedDirectory::StagedDirectory(fs::path finalPath) : final_(std::move(finalPath)) {
  if (!final_.has_filename()) final_ = final_.parent_path();  // "0.1/" -> "0.1"
  temporary_ = withSuffix(final_, ".tmp");
  std::error_code ec;
  // A stale "<final>.tmp" is what a crash leaves behind; it is never worth keeping.
  fs::remove_all(temporary_, ec);
  if (ec) throw InputError(writeError(temporary_, ec.message()));
  fs::create_directories(temporary_, ec);
  if (ec) throw InputError(writeError(temporary_, ec.message()));
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temporary_, ec);  // best effort: a destructor must not throw
}

void StagedDirectory::commit() {
  if (committed_) return;
  std::error_code ec;

  // Make the contents durable before the rename publishes them.
  for (fs::recursive_directory_iterator it(temporary_, ec), end; !ec && it != end;
       it.increment(ec)) {
    const fs::file_status status = it->symlink_status(ec);
    if (ec) break;
    if (fs::is_regular_file(status))
      syncPath(it->path(), false);
    else if (fs::is_directory(status))
      syncPath(it->path(), true);
  }
  if (ec) throw InputError(writeError(temporary_, ec.message()));
  syncPath(temporary_, true);

  // Replace an existing directory by swapping the two atomically (renameat2 RENAME_EXCHANGE),
  // so that at every instant <final> is either the old or the new complete directory; the old
  // one, now under the temporary name, is then removed.
  const bool replacing = fs::exists(fs::symlink_status(final_, ec));
  if (replacing) {
    if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) != 0) {
      throw InputError(writeError(final_, std::strerror(errno)));
    }
  } else {
    fs::rename(temporary_, final_, ec);
    if (ec) throw InputError(writeError(final_, ec.message()));
  }
  committed_ = true;
  // The new directory is in place; a leftover "<final>.tmp" is not a time directory and the
  // next staging of this name removes it, so a failure here is not worth failing the run for.
  if (replacing) fs::remove_all(temporary_, ec);
  syncPath(parentOf(final_), true);
}

}  // namespace sph::io
