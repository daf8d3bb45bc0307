#!/usr/bin/env bash
# Builds the tool and the whole test suite with AddressSanitizer and
# UndefinedBehaviorSanitizer (any finding fails) and runs the tests (the examples, thin
# callers of what the tests cover, are left to the other builds to save CI time). It
# builds for the generic x86-64 processor (FPSMOOTH_NATIVE=OFF), so that the code a
# target without AVX runs, one face at a time, is tested too; the other builds test the
# SIMD lanes where the machine has them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-sanitize"
jobs=${JOBS:-2}
source "$root/scripts/packages.sh"
bash "$root/scripts/install_missing.sh" "${test_packages[@]}"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON -DFPSMOOTH_EXAMPLES=OFF -DFPSMOOTH_BENCHMARKS=OFF -DFPSMOOTH_PYTHON=OFF \
  -DFPSMOOTH_NATIVE=OFF -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$build" --output-on-failure --timeout 600 -j"$jobs"
echo "== sanitizer run passed"
