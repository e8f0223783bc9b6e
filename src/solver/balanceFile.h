#pragma once
// postProcessing/balance/<start time>/balance.dat of sphFoam -parallel (doc/parallel.md 2.5):
// the load balance at every repartition, so that a user sees how the partition follows the
// flow and how often it is rebalanced. Written by rank 0. One row a repartition:
//
//   Time step imbalance rebalanced imbalanceAfter
//
// imbalance: the most loaded rank's load over the mean (1 is perfect), the load being the
// balance's particles (fluid or all) that each rank owns after migration; rebalanced 1 where it
// passed the threshold and Zoltan's RCB drew new boxes, imbalanceAfter then the new partition's.
#include <filesystem>
#include <fstream>

namespace sph {

class BalanceFile {
 public:
  // Creates postProcessing/balance/<startName>/balance.dat (replacing one of an earlier run
  // from the same time) with its header.
  BalanceFile(const std::filesystem::path& caseDir, const std::string& startName, double threshold);

  // Appends and flushes a row; a failed write is an InputError naming the file.
  void append(double time, long step, double imbalance, bool rebalanced, double imbalanceAfter);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
};

}  // namespace sph
