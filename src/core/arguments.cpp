#include "core/arguments.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/errors.h"

namespace sph {

Arguments::Arguments(int argc, char** argv, std::string application, std::string purpose,
                     std::vector<OptionSpec> extra)
    : application_(std::move(application)), purpose_(std::move(purpose)) {
  specs_ = {{"case", "DIR", "case directory (default: the current directory)"},
            {"help", "", "print this usage and exit"}};
  specs_.insert(specs_.end(), extra.begin(), extra.end());
  for (int i = 0; i < argc; ++i) commandLine_ += (i ? " " : "") + std::string(argv[i]);

  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    const std::string name = arg.rfind("--", 0) == 0  ? arg.substr(2)
                             : arg.rfind('-', 0) == 0 ? arg.substr(1)
                                                      : "";
    auto spec = std::find_if(specs_.begin(), specs_.end(),
                             [&](const OptionSpec& s) { return s.name == name; });
    if (name.empty() || spec == specs_.end()) {
      throw InputError(fmt::format("unknown option '{}' (try -help)", arg));
    }
    if (spec->argument.empty()) {
      values_[name] = "";
    } else {
      if (i + 1 >= argc) {
        throw InputError(fmt::format("option -{} needs an argument {}", name, spec->argument));
      }
      values_[name] = argv[++i];
    }
  }
}

std::filesystem::path Arguments::caseDir() const {
  const std::filesystem::path dir =
      found("case") ? std::filesystem::path(value("case")) : std::filesystem::current_path();
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(fmt::format("-case: case directory '{}' does not exist", dir.string()));
  }
  return dir;
}

std::string Arguments::value(const std::string& option) const {
  auto it = values_.find(option);
  return it == values_.end() ? std::string() : it->second;
}

std::string Arguments::usage() const {
  std::string text = fmt::format("Usage: {} [OPTIONS]\n\n{}\n\nOptions:\n", application_, purpose_);
  for (const auto& s : specs_) {
    std::string left = "-" + s.name + (s.argument.empty() ? "" : " " + s.argument);
    text += fmt::format("  {:<22} {}\n", left, s.description);
  }
  return text;
}

}  // namespace sph
