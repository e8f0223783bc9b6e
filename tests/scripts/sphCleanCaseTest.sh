#!/bin/sh
# bin/sphCleanCase: keeps system/, constant/, 0/ and what is not a result (README.md, Allrun,
# notes/, mine.old/, processorA/); removes the other time directories, <time>.tmp/.failed/.old,
# postProcessing/, log.*, particles.pvd.tmp, processor<N>/ and processors/, and rewrites particles.pvd to list 0/ alone (removed without
# 0/particles.vtp); the same by -case DIR, a positional CASE and the current directory; -help
# (in a case: nothing removed); refuses a non-case, an unknown option and two cases with one
# line and exit 1, removing nothing.
#   sh tests/scripts/sphCleanCaseTest.sh SOURCE_DIR BINARY_DIR
. "$(dirname "$0")/testLib.sh"
testSetup sphCleanCase "$@"
script=$src/bin/sphCleanCase

# makeCase DIR: a case after a run.
makeCase() {
    rm -rf "$1"
    mkdir -p "$1/system" "$1/constant" "$1/0" "$1/notes" "$1/mine.old" "$1/processor0/0" \
        "$1/processor12/0.1" "$1/processors/0.1" "$1/processorA"
    for t in 0.05 0.1 1e-3 0.15.tmp 0.2.failed 0.3.old; do mkdir -p "$1/$t/uniform"; touch "$1/$t/particles.vtp"; done
    mkdir -p "$1/postProcessing/energy/0"
    echo "endTime: 1" > "$1/system/controlDict"
    echo "rho0: 1000" > "$1/constant/fluidProperties"
    echo "particles" > "$1/0/particles.vtp"
    touch "$1/README.md" "$1/Allrun" "$1/notes/a" "$1/postProcessing/energy/0/energy.dat" \
        "$1/log.preProcess" "$1/log.sphFoam" "$1/particles.pvd" "$1/particles.pvd.tmp"
}
kept() {
    assertExists "$1/system/controlDict" "$1/constant/fluidProperties" "$1/0/particles.vtp" \
        "$1/README.md" "$1/Allrun" "$1/notes/a" "$1/mine.old" "$1/processorA"
}
allThere() {
    kept "$1"
    assertExists "$1/0.05" "$1/0.1" "$1/1e-3" "$1/0.15.tmp" "$1/0.2.failed" "$1/0.3.old" \
        "$1/postProcessing" "$1/log.preProcess" "$1/log.sphFoam" "$1/particles.pvd.tmp" \
        "$1/processor0" "$1/processor12" "$1/processors"
}
cleaned() {
    kept "$1"
    assertMissing "$1/0.05" "$1/0.1" "$1/1e-3" "$1/0.15.tmp" "$1/0.2.failed" "$1/0.3.old" \
        "$1/postProcessing" "$1/log.preProcess" "$1/log.sphFoam" "$1/particles.pvd.tmp" \
        "$1/processor0" "$1/processor12" "$1/processors"
    assertFileText "$1/0/particles.vtp" "particles"
    assertFileText "$1/particles.pvd" '<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
  <Collection>
    <DataSet timestep="0" group="" part="0" file="0/particles.vtp"/>
  </Collection>
</VTKFile>'
}
c=$work/case

section "-case DIR"
makeCase "$c"
runCmd "$script" -case "$c"
assertRc 0; assertOut ""; assertErr ""
cleaned "$c"

section "positional CASE"
makeCase "$c"
runCmd "$script" "$c"
assertRc 0; assertOut ""; assertErr ""
cleaned "$c"

section "the current directory"
makeCase "$c"
cd "$c" || exit 2
runCmd "$script"
assertRc 0; assertOut ""; assertErr ""
cd "$work" || exit 2
cleaned "$c"

section "again on a clean case"
runCmd "$script" -case "$c"
assertRc 0; assertErr ""
cleaned "$c"

section "no 0/particles.vtp: particles.pvd removed"
makeCase "$c"
rm "$c/0/particles.vtp"
runCmd "$script" -case "$c"
assertRc 0; assertErr ""
assertMissing "$c/particles.pvd" "$c/0.1"
assertExists "$c/0" "$c/system/controlDict"

section "-help in a case (once: \"'-help' is not a case\"): usage, nothing removed"
makeCase "$c"
cd "$c" || exit 2
runCmd "$script" -help
cd "$work" || exit 2
assertRc 0; assertErr ""
assertOutLine "  sphCleanCase [-case DIR] [CASE]     (default: the current directory)"
allThere "$c"

section "a directory that is not a case: refused, nothing removed"
mkdir -p "$work/notACase/0.1"
touch "$work/notACase/log.x"
runCmd "$script" -case "$work/notACase"
assertRc 1; assertOut ""
assertErr "sphCleanCase: error: '$work/notACase' is not a case (no system/ directory): nothing removed"
assertExists "$work/notACase/0.1" "$work/notACase/log.x"
cd "$work/notACase" || exit 2
runCmd "$script"
cd "$work" || exit 2
assertRc 1
assertErr "sphCleanCase: error: '.' is not a case (no system/ directory): nothing removed"
assertExists "$work/notACase/0.1" "$work/notACase/log.x"

section "bad arguments: refused, nothing removed"
makeCase "$c"
runCmd "$script" -cas "$c"
assertRc 1; assertOut ""
assertErr "sphCleanCase: error: unknown option '-cas' (expected -case DIR or -help)"
runCmd "$script" "$c" "$work/notACase"
assertRc 1
assertErr "sphCleanCase: error: expected one case directory, got '$c' and '$work/notACase' (try -help)"
runCmd "$script" -case "$work/noSuchCase"
assertRc 1
assertErr "sphCleanCase: error: -case: case directory '$work/noSuchCase' does not exist"
runCmd "$script" -case
assertRc 1
assertErr "sphCleanCase: error: option -case needs an argument DIR"
allThere "$c"

testDone
