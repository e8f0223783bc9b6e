#!/bin/sh
# checkEvidence.py can fail: on a crafted case tree and records it must pass the figures that
# are the tests' and report, one line each, a bound that is not the asserted one, a measured
# figure that is not the test's, a tag without a record, a test ctest does not know, a claim
# of testing that names no test, a row of a table of bounds that names none, a figure (or a
# table's number, under any of its header's tags) that is not one of the numbers of the result
# file it names, and a tag that does not parse.
#   checkEvidenceTest.sh SOURCE_DIR BINARY_DIR
set -u
source_dir=$1
work=$2/testRuns/checkEvidence
rm -rf "$work" && mkdir -p "$work/case/doc" "$work/case/results" "$work/build/evidence"
printf '# t bore p\n0.3 0.67012 11240\n0.5 0.93171 2491000\n' > "$work/case/results/run.dat"
printf '0.0022 < 0.005\n' > "$work/build/evidence/energy"
printf '12 >= 5\n' > "$work/build/evidence/kills"
printf '0.27 measured nan\n' > "$work/build/evidence/peakTime"
check() { /usr/bin/python3 "$source_dir/tests/evidence/checkEvidence.py" "$work/case" "$work/build"; }
fail() { echo "FAIL: checkEvidence: $*"; exit 1; }

cat > "$work/case/README.md" <<'DOC'
Energy within 0.5% <!-- bound energy --> (asserted; measured 0.22% <!-- measured energy -->),
at least 5 <!-- bound kills --> kills, the peak at 0.27 <!-- measured peakTime --> s.

| case | bound |
|---|---|
| energy | 0.005 <!-- bound energy --> |

The bore is 0.670 m <!-- from results/run.dat --> at 0.3 s, the peak 11.2 kPa <!-- from results/run.dat scale=1e-3 -->.

| t (s) <!-- from results/run.dat --> | bore (m) | rate | note |
|---|---|---|---|
| 0.5 | 0.9317 | 2.49 M | `dx: 0.0025` P1 |

| sensor (z in m) | t (s) <!-- from results/run.dat scale=1,1e-3 columns=2,3 --> | peak (kPa) |
|---|---|---|
| P1 (z = 0.021) | 0.3 | 11.24 |

| t (s) <!-- from results/run.dat columns=1 --> | p (kPa) <!-- from results/run.dat scale=1e-3 columns=2 --> |
|---|---|
| 0.5 | 2491 |
DOC
out=$(check) || fail "figures that are the tests' were refused: $out"
echo "$out" | grep -q "14 tagged figures and tests, 3 records, 0 problems" || fail "summary: $out"

cat > "$work/case/doc/notes.md" <<'DOC'
Energy within 0.2% <!-- bound energy -->, measured 0.3% <!-- measured energy -->.
Pressure below 3 <!-- bound pressure --> rho0 g H, peak at 0.27 <!-- bound peakTime --> s.
Restarts are exact (tested <!-- test No.SuchTest -->).

The wet bed is stable (tested).

| case | bound | measured |
|---|---|---|
| still water | kinetic below 5e-5 | 8.8e-6 |

The bore is 0.68 m <!-- from results/run.dat --> at 0.3 s <!-- from results/none.dat -->.

| t (s) <!-- from results/run.dat --> | bore (m) |
|---|---|
| 0.5 | 0.935 |

| t (s) <!-- from results/run.dat columns=1 --> | p (kPa) <!-- from results/run.dat scale=1e-3 columns=2 --> |
|---|---|
| 0.5 | 2490 |

The peak <!-- from results/run.dat columns=2 scale=1e-3 -->.
DOC
out=$(check) && fail "a wrong document passed: $out"
for expected in \
    "doc/notes.md:1: bound 0.2% of 'energy' is not the test's 0.005" \
    "doc/notes.md:1: measured 0.3% of 'energy' is not the test's 0.0022" \
    "doc/notes.md:1: 3 names 'pressure', which no test recorded" \
    "doc/notes.md:1: 0.27 is tagged as the bound of 'peakTime', which the test only measures" \
    "doc/notes.md:1: names the test 'No.SuchTest', which ctest does not know" \
    "doc/notes.md:5: says 'tested' without naming its test" \
    "doc/notes.md:9: a row of a table of bounds names no test" \
    "doc/notes.md:11: 0.68 is none of the numbers of 'results/run.dat'" \
    "doc/notes.md:11: 0.3 names 'results/none.dat', which the repository does not hold" \
    "doc/notes.md:15: 0.935 is none of the numbers of 'results/run.dat'" \
    "doc/notes.md:19: 2490 is none of the numbers of 'results/run.dat' (scale 1e-3)" \
    "doc/notes.md: unreadable tag '<!-- from results/run.dat columns=2 scale=1e-3 -->'" \
    "12 problems"; do
    echo "$out" | grep -qF "$expected" || fail "expected '$expected' in: $out"
done
echo "checkEvidence: 2 cases passed"
