#pragma once
// Command-line options shared by every application, OpenFOAM style: -case DIR, -help, and for
// post-processing -time RANGE / -latestTime.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sph {

struct OptionSpec {
  std::string name;      // without the dash, e.g. "case"
  std::string argument;  // "" for a flag, else the placeholder shown in -help, e.g. "DIR"
  std::string description;
};

class Arguments {
 public:
  // Parses argv against the common options plus `extra`. Throws InputError for an unknown
  // option or a missing argument. -help is recorded, not acted on (see helpRequested()).
  Arguments(int argc, char** argv, std::string application, std::string purpose,
            std::vector<OptionSpec> extra = {});

  const std::string& application() const { return application_; }
  // -case, default the current directory; InputError if it is not a directory.
  std::filesystem::path caseDir() const;
  bool helpRequested() const { return found("help"); }
  bool found(const std::string& option) const { return values_.count(option) != 0; }
  std::string value(const std::string& option) const;
  std::string usage() const;
  std::string commandLine() const { return commandLine_; }

 private:
  std::string application_, purpose_, commandLine_;
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::string> values_;
};

}  // namespace sph
