#!/usr/bin/env bash
# sanitize.sh [SUITE]: builds the tool and the whole test suite with AddressSanitizer and
# UndefinedBehaviorSanitizer (any finding fails) and runs the tests (the examples, thin
# callers of what the tests cover, are left to the other builds to save CI time). With a
# Debian suite (trixie: CGAL 6.0.1; unstable: the newest release) it builds against that
# suite's CGAL, fetched by fetch_cgal.sh and never installed, into build-sanitize-SUITE/;
# without, against the machine's CGAL 5.5 into build-sanitize/. CI runs it with trixie,
# so that one build tests both CGAL 6 and the sanitizers.
# It builds at -O1 with line tables only (-g1), which compiles much faster than -O2 -g
# (doc/robustness.md, "Sanitizers"), the stack traces still naming file and line.
# It builds for the generic x86-64 processor (FPSMOOTH_NATIVE=OFF), so that the code a
# target without AVX runs, one face at a time, is tested too; the other builds test the
# SIMD lanes where the machine has them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
suite=${1:-}
build="$root/build-sanitize${suite:+-$suite}"
jobs=${JOBS:-2}
source "$root/scripts/packages.sh"
source "$root/scripts/fetch_cgal.sh"
bash "$root/scripts/install_missing.sh" "${test_packages[@]}"
cgal_option=()
if [ -n "$suite" ]; then
  fetch_cgal "$suite" "$build"
  cgal_option=(-DCGAL_DIR="$cgal_cmake_dir")
fi
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DBUILD_TESTING=ON -DFPSMOOTH_EXAMPLES=OFF -DFPSMOOTH_BENCHMARKS=OFF -DFPSMOOTH_PYTHON=OFF "${cgal_option[@]}" \
  -DFPSMOOTH_NATIVE=OFF -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$build" --output-on-failure --timeout 600 -j"$jobs"
echo "== sanitizer run passed${suite:+ (CGAL of Debian $suite)}"
