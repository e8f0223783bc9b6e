#!/bin/sh
# bin/tools/RunFunctions, sourced by an Allrun script as the tutorials do, in a root made of a
# copy of it and fake applications in build/bin: runApplication writes log.APP (stdout and
# stderr), -suffix and -append; a failing application's exit code ends the script, with the
# log's last 5 lines on stderr; an application not found (127), an unknown option and no
# application are one line; sourced with sphFoam neither on PATH nor built (SPHFOAM_DIR, or
# the root above the sourcing script) it is one line and exit 1, not the script's next
# commands; runParallel runs APP -parallel under mpirun with numberOfSubdomains ranks to
# log.APP, and refuses a case without decomposeParDict; cleanCase removes every time directory,
# the processor directories, logs and outputs (preProcess's
# constant/geometry/*.vtp, and the directory once empty) and keeps system/, constant/ (the .stl)
# and the rest (a file named 0.1 too), refuses a non-case; -help. Run under sh (dash) and bash.
#   sh tests/scripts/RunFunctionsTest.sh SOURCE_DIR BINARY_DIR
. "$(dirname "$0")/testLib.sh"
testSetup RunFunctions "$@"

root=$work/root
mkdir -p "$root/bin/tools" "$root/build/bin" "$root/tutorials/t/system"
cp "$src/bin/tools/RunFunctions" "$root/bin/tools/"
printf '#!/bin/sh\necho "fake sphFoam"\n' > "$root/build/bin/sphFoam"
printf '#!/bin/sh\necho "okApp $*"\necho "okApp on stderr" >&2\n' > "$root/build/bin/okApp"
printf '#!/bin/sh\nfor i in 1 2 3 4 5 6 7 8; do echo "line $i"; done\nexit 3\n' > "$root/build/bin/failApp"
chmod +x "$root/build/bin/"*
c=$root/tutorials/t
basePath=/usr/local/bin:/usr/bin:/bin

# allrun BODY: an Allrun in the case that sources RunFunctions as the tutorials do, then BODY.
allrun() {
    printf '#!/bin/sh\ncd "${0%%/*}" || exit 1\n. "${SPHFOAM_DIR:-../..}/bin/tools/RunFunctions"\n%s\n' \
        "$1" > "$c/Allrun"
    chmod +x "$c/Allrun"
}

for shell in sh bash; do
    command -v $shell > /dev/null || { echo "-- no $shell: its part skipped"; continue; }
    rm -f "$c"/log.*

    section "$shell: runApplication writes log.APP, the script goes on"
    allrun 'runApplication okApp -time 0.1
echo after'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 0; assertErr ""
    assertOut "Running okApp on $c
after"
    assertFileText "$c/log.okApp" "okApp -time 0.1
okApp on stderr"

    section "$shell: the root from the sourcing script's place (no SPHFOAM_DIR)"
    rm -f "$c/log.okApp"
    runCmd env -u SPHFOAM_DIR PATH=$basePath $shell "$c/Allrun"
    assertRc 0; assertErr ""
    assertExists "$c/log.okApp"

    section "$shell: -suffix and -append"
    allrun 'runApplication -suffix second okApp a
runApplication -append okApp b
runApplication -append okApp c'
    rm -f "$c/log.okApp"
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 0; assertErr ""
    assertFileText "$c/log.okApp.second" "okApp a
okApp on stderr"
    assertFileText "$c/log.okApp" "okApp b
okApp on stderr
okApp c
okApp on stderr"

    section "$shell: a failing application: its exit code, the log's tail, no further commands"
    allrun 'runApplication okApp
runApplication failApp
echo after'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 3
    assertOut "Running okApp on $c
Running failApp on $c"
    assertErr "failApp failed (exit code 3); end of log.failApp:
line 4
line 5
line 6
line 7
line 8"

    section "$shell: an application that is not found"
    rm -f "$c"/log.*
    allrun 'runApplication noSuchApp -case .
echo after'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 127; assertOut ""
    assertErr "runApplication: error: application 'noSuchApp' not found on PATH (source etc/bashrc, or build sphFoam: bin/sphFoamInstall)"
    assertMissing "$c/log.noSuchApp"

    section "$shell: bad arguments"
    allrun 'runApplication -overwrite okApp
echo after'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 1; assertOut ""
    assertErr "runApplication: error: unknown option '-overwrite' (expected -suffix NAME, -append, -help or an application)"
    allrun 'runApplication
echo after'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 1; assertOut ""
    assertErr "runApplication: error: expected an application to run (try runApplication -help)"
    allrun 'runApplication -suffix
echo after'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 1; assertOut ""
    assertErr "runApplication: error: option -suffix needs an argument NAME"
    assertMissing "$c/log.okApp"

    section "$shell: -help"
    allrun 'runApplication -help
cleanCase -help'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 0; assertErr ""
    assertOutLine "  runApplication [-suffix NAME] [-append] APP [ARGS...]"
    assertOutLine "  cleanCase [-case DIR]"
    checks=$((checks + 1))
    [ "$(grep -c 'cleanCase \[-case DIR\]' "$work/out")" -eq 2 ] || fail "-help: the usage twice expected"

    section "$shell: sourced without sphFoam on PATH and no build under SPHFOAM_DIR"
    mkdir -p "$work/bare/bin/tools" "$work/bare/tutorials/t/system"
    cp "$src/bin/tools/RunFunctions" "$work/bare/bin/tools/"
    allrun 'echo after'
    runCmd env PATH=$basePath SPHFOAM_DIR="$work/bare" $shell "$c/Allrun"
    assertRc 1; assertOut ""
    assertErr "RunFunctions: error: sphFoam is not on PATH nor built in $work/bare/build/bin: source <sphFoam>/etc/bashrc, or build it (bin/sphFoamInstall)"
    cp "$c/Allrun" "$work/bare/tutorials/t/Allrun"
    runCmd env -u SPHFOAM_DIR PATH=$basePath $shell "$work/bare/tutorials/t/Allrun"
    assertRc 1; assertOut ""
    assertErr "RunFunctions: error: sphFoam is not on PATH nor built in $work/bare/build/bin: source <sphFoam>/etc/bashrc, or build it (bin/sphFoamInstall)"

    section "$shell: runParallel: APP -parallel under mpirun, numberOfSubdomains ranks, to log.APP"
    printf '#!/bin/sh\necho "mpirun $*"\n' > "$root/build/bin/mpirun"
    chmod +x "$root/build/bin/mpirun"
    printf 'numberOfSubdomains: 3   # ranks\nmethod: simple\n' > "$c/system/decomposeParDict"
    over=; [ 3 -le "$(nproc)" ] || over=" --oversubscribe"
    allrun 'runParallel okApp -x
echo after'
    rm -f "$c"/log.*
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 0; assertErr ""
    assertOut "Running okApp in parallel on $c
after"
    assertFileText "$c/log.okApp" "mpirun -q -np 3$over $root/build/bin/okApp -parallel -x"
    rm -f "$c/system/decomposeParDict"
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 1; assertOut ""
    assertErr "runParallel: error: no system/decomposeParDict in $c: it says how many ranks (doc/parallel.md)"
    rm -f "$root/build/bin/mpirun" "$c"/log.*

    section "$shell: cleanCase"
    # makeRun: what a run leaves in the case.
    makeRun() {
        mkdir -p "$1/system" "$1/constant/geometry" "$1/0" "$1/0.05" "$1/1e-3" "$1/0.1.tmp" \
            "$1/0.2.failed" "$1/postProcessing/probes/0" "$1/notes" "$1/mine.old" "$1/processor0/0" \
            "$1/processor12/0.05" "$1/processors/0.05"
        touch "$1/system/controlDict" "$1/constant/fluidProperties" "$1/constant/geometry/a.stl" \
            "$1/0/particles.vtp" "$1/0.05/particles.vtp" "$1/log.sphFoam" "$1/log.preProcess" \
            "$1/particles.pvd" "$1/particles.pvd.tmp" "$1/README.md" "$1/notes/n" \
            "$1/constant/geometry/a.vtp" "$1/constant/geometry/b.vtp.tmp"
    }
    cleaned() {
        assertExists "$1/system/controlDict" "$1/constant/fluidProperties" \
            "$1/constant/geometry/a.stl" "$1/README.md" "$1/notes/n" "$1/mine.old" "$1/Allrun"
        assertMissing "$1/0" "$1/0.05" "$1/1e-3" "$1/0.1.tmp" "$1/0.2.failed" "$1/postProcessing" \
            "$1/processor0" "$1/processor12" "$1/processors" \
            "$1/log.sphFoam" "$1/log.preProcess" "$1/particles.pvd" "$1/particles.pvd.tmp" \
            "$1/constant/geometry/a.vtp" "$1/constant/geometry/b.vtp.tmp"
    }
    makeRun "$c"
    allrun 'cleanCase'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 0; assertOut ""; assertErr ""
    cleaned "$c"
    makeRun "$work/other"
    cp "$c/Allrun" "$work/other/Allrun"
    allrun "cleanCase -case '$work/other'"
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 0; assertOut ""; assertErr ""
    cleaned "$work/other"
    rm -f "$work/other/constant/geometry/a.stl"
    touch "$work/other/constant/geometry/a.vtp" "$work/other/0.1"
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 0; assertErr ""
    assertMissing "$work/other/constant/geometry"
    assertExists "$work/other/constant/fluidProperties" "$work/other/0.1"

    section "$shell: cleanCase refuses a non-case and bad arguments, removing nothing"
    rm -rf "$work/notACase" && mkdir -p "$work/notACase/0.1" && touch "$work/notACase/log.x"
    allrun "cleanCase -case '$work/notACase'"
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 1; assertOut ""
    assertErr "cleanCase: error: '$work/notACase' is not a case (no system/ directory): nothing removed"
    assertExists "$work/notACase/0.1" "$work/notACase/log.x"
    makeRun "$c"
    allrun 'cleanCase now'
    runCmd env PATH=$basePath SPHFOAM_DIR="$root" $shell "$c/Allrun"
    assertRc 1; assertOut ""
    assertErr "cleanCase: error: unexpected argument 'now' (expected -case DIR or -help)"
    assertExists "$c/0.05" "$c/log.sphFoam" "$c/postProcessing"
done

testDone
