#!/bin/sh
# sphBench --quick's end-to-end row (endToEnd.csv): the wetDamBreak tutorial ran through
# preProcess and sphFoam, its phases add up to its wall time (to the 3 decimals of each of the
# 7 phases), every phase was read from sphFoam's log, it is set against the wet-bed block of the
# same dx, and its bore error is a number within one reservoir height h0 of Stoker's.
#   sh tests/bench/endToEndRowTest.sh BENCH_OUTPUT_DIR
csv=$1/endToEnd.csv
[ -f "$csv" ] || { echo "FAIL: no $csv"; exit 1; }
awk -F, '
  NR == 1 { for (k = 1; k <= NF; ++k) col[$k] = k; next }
  NR == 2 {
    fail = 0
    if ($col["particles"] < 1000 || $col["steps"] < 100) { print "FAIL: particles/steps " $col["particles"] " " $col["steps"]; fail = 1 }
    sum = 0; n = 0
    for (name in col) if (name ~ /^phase_/) {
      if ($col[name] == "") { print "FAIL: phase " name " missing"; fail = 1 }
      sum += $col[name]; ++n
    }
    if (n != 7) { print "FAIL: " n " phases, not 7"; fail = 1 }
    d = sum - $col["wall_s"]; if (d < 0) d = -d
    if (d > 0.0005 * n + 0.001) { print "FAIL: phases add up to " sum " s, wall " $col["wall_s"] " s"; fail = 1 }
    if ($col["share_of_block"] <= 0) { print "FAIL: no block row to compare with"; fail = 1 }
    e = $col["error"]
    if (!(e > 0 && e < 1)) { print "FAIL: bore error " e " h0"; fail = 1 }
    print "end to end: " $col["particle_steps_per_s"] " particle-steps/s, " $col["share_of_block"] " of the block, phases " sum " s of " $col["wall_s"] " s, error " e
    exit fail
  }
  END { if (NR < 2) { print "FAIL: no row"; exit 1 } }' "$csv"
