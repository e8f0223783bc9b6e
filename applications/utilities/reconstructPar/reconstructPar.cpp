// reconstructPar: joins the processor<N> directories of a decomposed case into its own time
// directories (see sph::parallel::reconstructPar).
#include "core/application.h"
#include "core/log.h"
#include "parallel/reconstructPar.h"

int main(int argc, char** argv) {
  return sph::runApplication(
      argc, argv, "reconstructPar",
      "Joins the subdomains of processor<N>/<time>/ into <time>/particles.vtp of the case, for "
      "every time they all hold (or -time RANGE, -latestTime, -newTimes), and particles.pvd.",
      [](const sph::Arguments& args, const std::filesystem::path& caseDir) {
        sph::parallel::ReconstructOptions options;
        if (args.found("time")) options.time = args.value("time");
        options.latestTime = args.found("latestTime");
        options.newTimes = args.found("newTimes");
        sph::parallel::reconstructPar(caseDir, options);
        sph::log::info("End");
        return 0;
      },
      {{"time", "RANGE", "times to reconstruct, e.g. 0.5 or 0.1:0.5 (default all)"},
       {"latestTime", "", "only the latest time"},
       {"newTimes", "", "only the times the case does not have yet"}});
}
