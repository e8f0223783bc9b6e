#!/bin/sh
# Draws doc/architecture/libraries.svg, the libraries of src/ and who links whom, from CMake's own
# dependency graph (cmake --graphviz; needs graphviz's dot). Run it after changing a
# target_link_libraries in src/:
#   tests/architecture/libraryGraph.sh
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
command -v dot > /dev/null || { echo "libraryGraph: error: needs dot (Debian package graphviz)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# sphFoam's own libraries and applications (no tests, no external libraries).
cat > "$work/CMakeGraphVizOptions.cmake" <<'OPTIONS'
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
OPTIONS
cmake -S "$root" -B "$work" -G Ninja -DBUILD_TESTING=OFF --graphviz="$work/libraries.dot" > /dev/null
# Without CMake's legend; transitive edges dropped (tred) so that the layers show: an arrow is
# "links", and a library reaches everything below it.
awk '/^subgraph clusterLegend/ { skip = 1 } !skip { print } skip && /^}/ { skip = 0 }' \
    "$work/libraries.dot" | tred |
    sed 's/^digraph "sphFoam" {/digraph "sphFoam" {\n  node [fontname = "Helvetica"];/' |
    dot -Tsvg > "$root/doc/architecture/libraries.svg"
echo "Wrote doc/architecture/libraries.svg"
