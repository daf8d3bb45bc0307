#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a result:
#   bash scripts/setup.sh demo   install what is missing, build (Release), run `fpsmooth demo`
#   bash scripts/setup.sh test   install what is missing, build (Release), run the tests and
#                                build a consumer project against an installed copy
set -euo pipefail

mode=${1:-demo}
case "$mode" in demo|test) ;; *) echo "usage: $0 demo|test" >&2; exit 1 ;; esac
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build"
jobs=${JOBS:-2}

source "$root/scripts/packages.sh"
if [ "$mode" = test ]; then
  bash "$root/scripts/install_missing.sh" "${test_packages[@]}"
else
  bash "$root/scripts/install_missing.sh" "${build_packages[@]}"
fi

echo "== configuring and building (Release) in $build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=$([ "$mode" = test ] && echo ON || echo OFF)
cmake --build "$build" -j"$jobs"

if [ "$mode" = demo ]; then
  "$build/fpsmooth" demo "$build/fpsmooth-demo"
  exit 0
fi

echo "== running the tests"
ctest --test-dir "$build" --output-on-failure --timeout 600 -j"$jobs"

echo "== installing the Python module with pip into a virtual environment, offline"
venv="$build/venv"
rm -rf "$venv"
/usr/bin/python3 -m venv --system-site-packages "$venv"
# the README's pip command; FPSMOOTH_CMAKE_BUILD_DIR lets it reuse this build's objects
(cd "$root" && FPSMOOTH_CMAKE_BUILD_DIR="$build" "$venv/bin/pip" install --no-build-isolation --no-index --quiet .)
(cd / && "$venv/bin/python" -c "import fpsmooth, numpy; print('imported', fpsmooth.__name__, 'from', fpsmooth.__file__)")

echo "== installing into a prefix and building a consumer project with find_package"
prefix="$build/install"
rm -rf "$prefix" "$build/consumer" "$build/consumer-wrong-version"
cmake --install "$build" --prefix "$prefix"
cmake -S "$root/test/consumer" -B "$build/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
cmake --build "$build/consumer" -j"$jobs"
"$build/consumer/consumer"
# the version file must refuse a version the package is not compatible with
if cmake -S "$root/test/consumer" -B "$build/consumer-wrong-version" -DCMAKE_PREFIX_PATH="$prefix" \
     -DFPS_REQUIRED_VERSION=9.0 >/dev/null 2>&1; then
  echo "error: find_package accepted version 9.0 of the installed package" >&2
  exit 1
fi
"$prefix/bin/fpsmooth" --version
test -s "$prefix/share/man/man1/fpsmooth.1" || { echo "error: the man page was not installed" >&2; exit 1; }
echo "installed: $(cd "$prefix" && find . -type f | grep -v '^./include' | sort | tr '\n' ' ')"
echo "== all tests passed"
