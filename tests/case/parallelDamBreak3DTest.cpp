// sphFoam -parallel on the 3D dam break against the obstacle (label "parallel"; about two
// minutes): the tutorial at dx = 0.04 m (41,548 particles) to 0.1 s without its probes, on 2 and
// 4 ranks, reconstructed, is the serial run byte for byte (doc/parallel.md section 2.4).
#include <string>

#include <fmt/format.h>

#include "caseRunner.h"
#include "parallelCase.h"

namespace sph::test {

TEST(ParallelDamBreak3D, EqualsTheSerialRunBitForBitOnTwoAndFourRanks) {
  const Prepared p = prepare("damBreak3D", 0.1, "parallel_damBreak3D", [](const Case& c) {
    c.set("system/preProcessDict", "dx", "0.04");
    c.set("system/controlDict", "functions", "{}");
  });
  for (const std::array<int, 3> n : {std::array{2, 1, 1}, {2, 2, 1}})
    expectParallelRunIsSerial(p.start, p.serial, n, "parallel_damBreak3D");
}

}  // namespace sph::test
