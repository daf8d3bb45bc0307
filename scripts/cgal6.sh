#!/usr/bin/env bash
# cgal6.sh [SUITE]: builds the package (Release) and runs its whole test suite against the
# CGAL 6 of a newer Debian suite: trixie (the default) has CGAL 6.0.1, unstable the newest
# release (6.2.1 when this was written), fetched by fetch_cgal.sh into build-cgal6/
# (build-cgal6-SUITE/ for another suite), never installed. CI runs the suite against
# trixie's CGAL under the sanitizers instead (sanitize.sh trixie); this script is the
# plain build, run by hand.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
suite=${1:-trixie}
build="$root/build-cgal6"
[ "$suite" = trixie ] || build="$root/build-cgal6-$suite"
jobs=${JOBS:-2}
source "$root/scripts/packages.sh"
source "$root/scripts/fetch_cgal.sh"
bash "$root/scripts/install_missing.sh" "${test_packages[@]}"
fetch_cgal "$suite" "$build"
# the tests' data meshes still come from bookworm's libcgal-demo; the examples and the
# benchmarks are built against CGAL 5.5 only
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFPSMOOTH_EXAMPLES=OFF -DFPSMOOTH_BENCHMARKS=OFF -DFPSMOOTH_PYTHON=OFF \
  -DCGAL_DIR="$cgal_cmake_dir"
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" -j"$jobs" --output-on-failure --timeout 600
echo "== CGAL 6 ($suite): all tests passed"
