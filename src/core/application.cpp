#include "core/application.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/log.h"

namespace sph {

int runApplication(int argc, char** argv, const std::string& name, const std::string& purpose,
                   const std::function<int(const Arguments&, const std::filesystem::path&)>& body,
                   std::vector<OptionSpec> extraOptions) {
  try {
    const Arguments args(argc, argv, name, purpose, std::move(extraOptions));
    if (args.helpRequested()) {
      fmt::print("{}", args.usage());
      return exitCode::ok;
    }
    const std::filesystem::path caseDir = args.caseDir();
    log::banner(name, args.commandLine(),
                std::filesystem::absolute(caseDir).lexically_normal().string());
    return body(args, caseDir);
  } catch (const std::exception& e) {
    // InputError and the few library exceptions that escape (e.g. a filesystem error) alike:
    // one line, exit code 1.
    std::fflush(stdout);
    fmt::print(stderr, "{}: error: {}\n", name, e.what());
    return exitCode::badInput;
  }
}

}  // namespace sph
