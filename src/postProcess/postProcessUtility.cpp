#include "postProcess/postProcessUtility.h"

#include <optional>

#include <fmt/format.h>

#include "core/application.h"
#include "core/errors.h"
#include "core/log.h"
#include "postProcess/functionObject.h"
#include "postProcess/timeSelection.h"

namespace fs = std::filesystem;

namespace sph::postProcess {

int postProcessUtilityMain(int argc, char** argv, const std::string& type, const std::string& purpose) {
  return runApplication(
      argc, argv, type, purpose,
      [&](const Arguments& args, const fs::path& caseDir) {
        const fs::path dictFile =
            args.found("dict") ? fs::path(args.value("dict")) : caseDir / "system" / (type + "Dict");
        // A missing dictionary means all defaults (a type with required keys then names them).
        const Dictionary dict = fs::exists(dictFile) || args.found("dict")
                                    ? Dictionary::read(dictFile)
                                    : Dictionary::parse("{}", dictFile.string());
        const auto times = selectTimes(
            caseDir, args.found("time") ? std::optional<std::string>(args.value("time")) : std::nullopt,
            args.found("latestTime"));
        // Output folders are named like the time directories (controlDict timePrecision).
        int timePrecision = 6;
        if (fs::exists(caseDir / "system" / "controlDict")) {
          timePrecision = static_cast<int>(
              Dictionary::read(caseDir / "system" / "controlDict").integer("timePrecision", 6, 1, 17));
        }
        FunctionObjectContext context{caseDir, type, timePrecision};
        const auto object = makeFunctionObject(type, dict, context);
        for (const auto& line : dict.settings()) log::info("  {}", line);
        for (const auto& t : times) {
          log::info("Time = {}", t.name);
          const io::ParticleFileData particles = io::readParticles(caseDir / t.name / "particles.vtp");
          object->execute(particles);
        }
        object->end();
        log::info("End: {} time{} processed; output in {}", times.size(), times.size() == 1 ? "" : "s",
                  (caseDir / "postProcessing" / type).string());
        return exitCode::ok;
      },
      {{"time", "RANGE", "times to process: 0.3 | 0.1:0.5 | :0.2 | 1: | a comma-separated list"},
       {"latestTime", "", "only the latest time"},
       {"dict", "FILE", fmt::format("the dictionary (default: system/{}Dict)", type)}});
}

}  // namespace sph::postProcess
