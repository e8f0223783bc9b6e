#!/bin/sh
# sphBench --quick's strong-scaling rows (scaling.csv): the wet bed on 1 and 2 threads and on 1
# and 2 ranks, every run the same particles and steps, each one's result the 1-thread run's
# bytes, each with a wall time and a rate.
#   sh tests/bench/scalingRowsTest.sh BENCH_OUTPUT_DIR
csv=$1/scaling.csv
[ -f "$csv" ] || { echo "FAIL: no $csv"; exit 1; }
awk -F, '
  NR == 1 { for (k = 1; k <= NF; ++k) col[$k] = k; next }
  {
    runs = runs " " $col["ranks"] "x" $col["threads"]
    if (NR == 2) { particles = $col["particles"]; steps = $col["steps"] }
    if ($col["particles"] != particles || $col["steps"] != steps) { print "FAIL: " $0 ": not the first run'"'"'s particles and steps"; fail = 1 }
    if ($col["same_bits"] != "yes") { print "FAIL: " $0 ": not the 1-thread run'"'"'s result"; fail = 1 }
    if (!($col["wall_s"] > 0 && $col["particle_steps_per_s"] > 0)) { print "FAIL: " $0 ": no timing"; fail = 1 }
  }
  END {
    if (runs != " 0x1 0x2 1x1 2x1") { print "FAIL: runs (ranks x threads)" runs; exit 1 }
    if (particles < 1000 || steps < 50) { print "FAIL: particles/steps " particles " " steps; exit 1 }
    print "scaling: runs" runs ", " particles " particles, " steps " steps, each the same bits"
    exit fail
  }' "$csv"
