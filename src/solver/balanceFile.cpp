#include "solver/balanceFile.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "postProcess/functionObject.h"

namespace sph {

namespace fs = std::filesystem;

BalanceFile::BalanceFile(const fs::path& caseDir, const std::string& startName, double threshold)
    : file_(caseDir / "postProcessing" / "balance" / startName / "balance.dat") {
  std::error_code ec;
  fs::create_directories(file_.parent_path(), ec);
  out_.open(file_, std::ios::trunc);
  out_ << "# Load balance of sphFoam -parallel at each repartition: the most loaded rank's "
          "particles (of the balance) over the mean\n"
       << fmt::format("# rebalanced: 1 where the imbalance passed {} and Zoltan's RCB drew new "
                      "boxes; imbalanceAfter: then the new boxes'\n",
                      threshold > 0 ? postProcess::formatValue(threshold) : std::string("(never: rebalance method none)"))
       << "# Time step imbalance rebalanced imbalanceAfter\n";
  out_.flush();
  if (!out_) throw InputError(fmt::format("{}: cannot write the load balance", file_.string()));
}

void BalanceFile::append(double time, long step, double imbalance, bool rebalanced, double imbalanceAfter) {
  out_ << postProcess::formatValue(time) << ' ' << step << ' ' << postProcess::formatValue(imbalance)
       << ' ' << (rebalanced ? 1 : 0) << ' ' << postProcess::formatValue(imbalanceAfter) << '\n';
  out_.flush();
  if (!out_) throw InputError(fmt::format("{}: cannot write the load balance", file_.string()));
}

}  // namespace sph
