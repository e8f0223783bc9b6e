#include "core/log.h"

#include <unistd.h>
#include <cstdio>
#include <ctime>

namespace sph::log {

void banner(const std::string& application, const std::string& commandLine,
            const std::string& caseDir) {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  fmt::print(
      "/*---------------------------------------------------------------------------*\\\n"
      "  sphFoam {:<10}  weakly-compressible SPH for free-surface flows\n"
      "\\*---------------------------------------------------------------------------*/\n"
      "Application : {}\nExec        : {}\nDate        : {}\nHost        : {}\nCase        : "
      "{}\n\n",
      SPH_VERSION, application, commandLine, date, host, caseDir);
}

void settings(const std::string& title, const std::vector<std::string>& lines) {
  fmt::print("{}\n", title);
  for (const auto& line : lines) fmt::print("    {}\n", line);
  fmt::print("\n");
  std::fflush(stdout);
}

}  // namespace sph::log
