#pragma once
// Console output in the OpenFOAM manner: a banner, the effective settings, progress lines and a
// closing summary. Everything goes to stdout (Allrun redirects it to log.<application>);
// errors go to stderr as one line.
#include <string>
#include <vector>

#include <fmt/format.h>

namespace sph::log {

void banner(const std::string& application, const std::string& commandLine,
            const std::string& caseDir);
// Prints a titled block of "key: value" lines (the effective settings of a dictionary).
void settings(const std::string& title, const std::vector<std::string>& lines);

template <typename... Args>
void info(fmt::format_string<Args...> format, Args&&... args) {
  fmt::print("{}\n", fmt::format(format, std::forward<Args>(args)...));
}

template <typename... Args>
void warning(fmt::format_string<Args...> format, Args&&... args) {
  fmt::print("--> Warning: {}\n", fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace sph::log
