// decomposePar: splits a case into the subdomains of system/decomposeParDict, one
// processor<N> directory each (see sph::parallel::decomposePar).
#include "core/application.h"
#include "core/log.h"
#include "parallel/decomposePar.h"

int main(int argc, char** argv) {
  return sph::runApplication(
      argc, argv, "decomposePar",
      "Splits the particles of the latest time (or of -time RANGE) into the subdomains of "
      "system/decomposeParDict: processor<N>/<time>/particles.vtp, for sphFoam -parallel.",
      [](const sph::Arguments& args, const std::filesystem::path& caseDir) {
        sph::parallel::DecomposeOptions options;
        options.force = args.found("force");
        if (args.found("time")) options.time = args.value("time");
        options.latestTime = args.found("latestTime");
        sph::parallel::decomposePar(caseDir, options);
        sph::log::info("End");
        return 0;
      },
      {{"force", "", "replace an existing decomposition (the processor directories)"},
       {"time", "RANGE", "times to decompose, e.g. 0.5 or 0.1:0.5 (default the latest)"},
       {"latestTime", "", "only the latest time (the default)"}});
}
