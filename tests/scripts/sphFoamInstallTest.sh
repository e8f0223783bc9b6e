#!/bin/sh
# bin/sphFoamInstall, on a copied root (bin/ only) with stand-ins on PATH for dpkg-query, apt-get,
# sudo and cmake that record how they were called: which packages it checks and installs, how it
# configures and what it builds, for each option; its package list covers every Python module
# the repository's scripts import; -help; an unknown option is one line and exit 1 doing nothing.
# (The real build is what every other test runs on.)
#   sh tests/scripts/sphFoamInstallTest.sh SOURCE_DIR BINARY_DIR
. "$(dirname "$0")/testLib.sh"
testSetup sphFoamInstall "$@"

root=$work/root
mkdir -p "$root/bin" "$work/tools"
cp "$src/bin/sphFoamInstall" "$root/bin/"
calls=$work/calls
# dpkg-query reports the packages listed in $work/installed as installed, the rest as missing.
cat > "$work/tools/dpkg-query" <<'TOOL'
#!/bin/sh
for last; do :; done
grep -qx "$last" "$SPH_TEST_INSTALLED" && printf 'install ok installed' || exit 1
TOOL
for tool in apt-get sudo cmake; do
    printf '#!/bin/sh\necho "%s $*" >> "$SPH_TEST_CALLS"\n' "$tool" > "$work/tools/$tool"
done
chmod +x "$work/tools/"*
export SPH_TEST_CALLS="$calls" SPH_TEST_INSTALLED="$work/installed"
PATH=$work/tools:$PATH
export PATH

base="build-essential cmake ninja-build pkg-config libyaml-cpp-dev libvtk9-dev libeigen3-dev libfmt-dev libexpat1-dev gnuplot-nox xvfb xauth python3-vtk9 python3-numpy libopenmpi-dev openmpi-bin libtrilinos-zoltan-dev"

section "-help"
runCmd "$root/bin/sphFoamInstall" -help
assertRc 0
grep -q -- "--no-apt" "$work/out" || fail "-help does not list --no-apt"

section "an unknown option"
rm -f "$calls"
runCmd "$root/bin/sphFoamInstall" --test
assertRc 1
assertErr "sphFoamInstall: error: unknown option '--test' (try -help)"
assertMissing "$calls"

section "--no-apt: configures without the tests and builds the applications only"
rm -f "$calls"
runCmd "$root/bin/sphFoamInstall" --no-apt
assertRc 0
assertFileText "$calls" "cmake -S $root -B $root/build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF
cmake --build $root/build -j 2 --target applications"

section "nothing missing: no apt-get"
printf '%s\n' $base libgtest-dev > "$work/installed"
rm -f "$calls"
runCmd "$root/bin/sphFoamInstall" --no-build
assertRc 0
assertMissing "$calls"

section "a missing package is installed (python3-numpy: sphRender's script imports numpy)"
printf '%s\n' $base | grep -vx python3-numpy > "$work/installed"
rm -f "$calls"
runCmd "$root/bin/sphFoamInstall" --no-build
assertRc 0
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo "
assertFileText "$calls" "${sudo}apt-get update -qq
${sudo}apt-get install -y -qq python3-numpy"

section "--tests: GoogleTest too, configured with the tests, everything built"
printf '%s\n' $base > "$work/installed"
mkdir -p "$root/build" && touch "$root/build/CMakeCache.txt"
rm -f "$calls"
runCmd "$root/bin/sphFoamInstall" --tests
assertRc 0
assertFileText "$calls" "${sudo}apt-get update -qq
${sudo}apt-get install -y -qq libgtest-dev
cmake -S $root -B $root/build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON
cmake --build $root/build -j 2"

section "an existing build keeps its tests configured"
rm -f "$calls"
runCmd "$root/bin/sphFoamInstall" --no-apt
assertRc 0
assertFileText "$calls" "cmake -S $root -B $root/build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build $root/build -j 2 --target applications"

section "--fuzz: the clang toolchain"
printf '%s\n' $base > "$work/installed"
rm -f "$calls"
runCmd "$root/bin/sphFoamInstall" --fuzz --no-build
assertRc 0
assertFileText "$calls" "${sudo}apt-get update -qq
${sudo}apt-get install -y -qq clang-14 libclang-rt-14-dev libomp-14-dev"

section "every Python module the repository's scripts import is in the package list"
for module in $(cd "$src" && git ls-files '*.py' 2> /dev/null | xargs -r grep -hoE '^\s*(import|from)\s+[A-Za-z_]+' |
        awk '{print $2}' | sort -u); do
    case $module in
        os | sys | pathlib | re | subprocess | math) ;;  # the standard library
        vtk) grep -q python3-vtk9 "$root/bin/sphFoamInstall" || fail "vtk: python3-vtk9 not installed" ;;
        numpy) grep -q python3-numpy "$root/bin/sphFoamInstall" || fail "numpy: python3-numpy not installed" ;;
        paraview) ;;  # optional: sphFoamView.py runs in ParaView's own Python (scripts.sphFoamView)
        *) fail "the scripts import '$module', which this test does not map to a Debian package" ;;
    esac
    checks=$((checks + 1))
done
testDone
