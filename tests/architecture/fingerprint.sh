#!/bin/sh
# Fingerprints of what the solver writes and of the work it does, to show that a change of
# structure changes no result (doc/architecture.md, "Changing the structure"):
#   - the md5 of every particles.vtp and every postProcessing table (.dat) written by the
#     tutorials' own Allruns (shortened) and the moving-body, outflow and periodic case tests,
#     which are the same at any thread count (Determinism asserts it);
#   - the instructions that sphBench's quick wet-bed and 3D rows execute on 1 thread, counted
#     by valgrind (callgrind), both processes of each row added up.
# Run it at two commits and compare the files with diff:
#   tests/architecture/fingerprint.sh BUILD_DIR OUTPUT_DIR
set -eu
build=$(cd "$1" && pwd)
out=$2
mkdir -p "$out"
out=$(cd "$out" && pwd)
# The tests the issue names (doc/architecture.md): every tutorial's own Allrun, shortened
# (Tutorials), the moving bodies (MovingBodies, Motions, MeshBody), outflow, periodic and
# shaped-bed cases. The tables leave out sphStudy's, which hold wall times.
rm -rf "$build/testRuns"
(cd "$build" && ctest -R '^(Tutorials|MovingBodies|Motions|MeshBody|Outflow|Periodic|ShapesCase)[./]' \
    -LE 'validation|stability|evidence' -j 1 --output-on-failure > "$out/ctest.log" 2>&1) ||
    { echo "fingerprint: ctest failed, see $out/ctest.log" >&2; exit 1; }
(cd "$build/testRuns" && find . -name particles.vtp | LC_ALL=C sort | xargs md5sum) > "$out/particles.md5"
(cd "$build/testRuns" && find . -path '*postProcessing*' -name '*.dat' ! -path '*sphStudy*' |
    LC_ALL=C sort | xargs md5sum) > "$out/tables.md5"
echo "$(wc -l < "$out/particles.md5") particles.vtp files and $(wc -l < "$out/tables.md5") tables fingerprinted"

: > "$out/instructions.csv"
for row in "wetBed dx=0.005" "block3D dx=0.02"; do
    rm -rf "$out/callgrind"
    mkdir -p "$out/callgrind"
    OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out/callgrind/out.%p" \
        "$build/bin/sphBench" --quick -only "$row" -output "$out/callgrind/bench" > /dev/null 2>&1
    cat "$out"/callgrind/out.* | awk -v r="$row" '/^summary:/ { n += $2 } END { print r "," n }' \
        >> "$out/instructions.csv"
done
rm -rf "$out/callgrind"
cat "$out/instructions.csv"
