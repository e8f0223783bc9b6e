// sphStudy: speed against error. Runs a case over the resolutions and model settings of its
// system/studyDict, each combination in its own copy (study/<model>/dx<dx>/), and writes
// postProcessing/sphStudy/study.{dat,md,gp,png} (see sph::study).
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/application.h"
#include "core/dictionary.h"
#include "core/errors.h"
#include "core/log.h"
#include "core/process.h"
#include "study/studyReport.h"
#include "study/studyRun.h"
#include "study/studySettings.h"

namespace fs = std::filesystem;
using namespace sph;
using namespace sph::study;

int main(int argc, char** argv) {
  const fs::path binDir = executableDirectory(argv[0]);
  return runApplication(
      argc, argv, "sphStudy",
      "Speed against error: runs the case over the resolutions and models of system/studyDict, "
      "each in its own copy under study/<model>/dx<dx>/, and writes the table (wall time, "
      "particle-steps per second, particles, steps, error) and a log-log plot of error against "
      "wall time with the observed order of convergence to postProcessing/sphStudy/.",
      [&](const Arguments& args, const fs::path& caseDir) {
        const Dictionary dict = Dictionary::read(caseDir / "system" / "studyDict");
        const StudySettings settings = readStudySettings(dict, caseDir);
        log::settings(dict.fileName(), dict.settings());
        const bool reuse = args.found("reuse");
        const StudyRunner runner(fs::absolute(caseDir), settings, binDir);

        StudyReport report;
        report.caseName = fs::absolute(caseDir).lexically_normal().filename().string();
        if (report.caseName.empty())
          report.caseName = fs::absolute(caseDir).parent_path().filename().string();
        report.settings = settings;
        const fs::path out = caseDir / "postProcessing" / "sphStudy";
        fs::create_directories(out);
        int failed = 0;
        for (const StudyModel& model : settings.models) {
          report.results.emplace_back();
          for (const double dx : settings.resolutions) {
            log::info(
                "{} dx = {}: {} {}", model.name, dx,
                reuse && runner.finished(model, dx) ? "kept (same settings) in" : "running in",
                runner.copyDirectory(model, dx).lexically_relative(fs::absolute(caseDir)).string());
            std::fflush(stdout);
            const RunResult r = runner.run(model, dx, reuse);
            if (r.failure.empty()) {
              log::info("  {} particles, {} steps, {:.2f} s, {:.3g} particle-steps/s; {} = {:.6g}",
                        r.particles, r.steps, r.wallTime, r.particleStepsPerSecond,
                        settings.error.column, r.error);
            } else {
              log::warning("{} dx = {} failed: {}", model.name, dx, r.failure);
              ++failed;
            }
            report.results.back().push_back(r);
            // The tables so far, so that a long study shows its results as they come.
            writeTable(report, out / "study.dat");
            writeMarkdown(report, out / "study.md");
            std::fflush(stdout);  // progress shows in a log file too
          }
        }
        writeTable(report, out / "study.dat");
        writeMarkdown(report, out / "study.md");
        writePlot(report, out);
        for (const auto& model : report.results) {
          log::info("{}: observed order {:.3g}", model.front().model, observedOrder(model));
        }
        log::info("Results: {}/study.dat, study.md, study.png", out.string());
        if (failed > 0) {
          log::warning("{} of the runs failed (their rows say why)", failed);
          return exitCode::breakdown;
        }
        return exitCode::ok;
      },
      {{"reuse", "",
        "keep the copies that finished with the same settings (dictionaries, "
        "commands, threads) instead of running them again"}});
}
