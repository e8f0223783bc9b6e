#pragma once
// What every application does around its own work: parse the common options, answer -help,
// print the banner, and turn an error into one line on stderr with its exit code.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/arguments.h"

namespace sph {

// Runs body(arguments, caseDir) and returns its exit code; an InputError (or any other
// exception) becomes "<application>: error: <message>" and exit code 1.
int runApplication(int argc, char** argv, const std::string& name, const std::string& purpose,
                   const std::function<int(const Arguments&, const std::filesystem::path&)>& body,
                   std::vector<OptionSpec> extraOptions = {});

}  // namespace sph
