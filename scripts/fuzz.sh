#!/usr/bin/env bash
# fuzz.sh [SECONDS]: builds the libFuzzer target (clang 14, with ASan and UBSan) over
# reading plus smoothing and runs it for SECONDS (default 60) from the seed corpus in
# fuzz/corpus. Crashes, leaks, hangs (10 s) and sanitizer findings fail the run and
# leave the input in build-fuzz/artifacts/.
set -euo pipefail
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-fuzz"
jobs=${JOBS:-2}
source "$root/scripts/packages.sh"
bash "$root/scripts/install_missing.sh" clang-14 libclang-rt-14-dev "${build_packages[@]}"
# CGAL 5.5's OFF scanner casts a negative face index (a double) to std::size_t, which
# clang's float-cast-overflow check reports; the huge value it yields is then refused by
# our index range check, so that one check is off (found by this fuzzer).
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize=float-cast-overflow"
flags+=" -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFPSMOOTH_PYTHON=OFF \
  -DBUILD_TESTING=OFF -DFPSMOOTH_FUZZ=ON -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" -j"$jobs" --target fuzz_read_smooth
mkdir -p "$build/corpus" "$build/artifacts"
# FUZZ_SEED makes a run repeatable (CI uses a fixed one, so that its minute is the same
# minute every time and a new find is made here, not at random in CI)
# a sanitizer finding prints its stack, so that a CI log names the code at fault
export UBSAN_OPTIONS=print_stacktrace=1
"$build/fuzz_read_smooth" -max_total_time="$seconds" -seed="${FUZZ_SEED:-0}" -timeout=10 -rss_limit_mb=2560 -max_len=65536 \
  -artifact_prefix="$build/artifacts/" -print_final_stats=1 "$build/corpus" "$root/fuzz/corpus"
echo "== fuzzing for ${seconds} s found nothing"
