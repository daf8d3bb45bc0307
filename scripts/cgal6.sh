#!/usr/bin/env bash
# cgal6.sh [SUITE]: builds the package and runs its whole test suite against the CGAL 6
# of a newer Debian suite as well: trixie (the default) has CGAL 6.0.1, unstable the
# newest release (6.2.1 when this was written). The suite's libcgal-dev is fetched as a
# .deb from the same Debian archive the machine uses, with a private sources list and
# private apt state (nothing of the machine's apt setup changes), and unpacked with
# dpkg -x into build-cgal6/ (build-cgal6-SUITE/ for another suite); it is never
# installed. CGAL 6 is header-only and needs nothing newer than bookworm's Boost.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
suite=${1:-trixie}
case "$suite" in trixie|unstable|sid|forky|testing) ;; *) echo "usage: $0 [trixie|unstable]" >&2; exit 1 ;; esac
build="$root/build-cgal6"
[ "$suite" = trixie ] || build="$root/build-cgal6-$suite"
jobs=${JOBS:-2}
source "$root/scripts/packages.sh"
bash "$root/scripts/install_missing.sh" "${test_packages[@]}"
apt_dir="$build/apt"
cgal_dir="$build/cgal"
if [ ! -f "$cgal_dir/usr/include/CGAL/version.h" ]; then
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/debs"
  # the machine's own Debian mirror (deb822 sources), else Debian's default one
  mirror=$(awk '/^URIs:/ && !/security/ {print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
  echo "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] ${mirror:-http://deb.debian.org/debian} $suite main" \
    > "$apt_dir/sources.list"
  apt_options=(-o Dir::Etc::SourceList="$apt_dir/sources.list" -o Dir::Etc::SourceParts=/dev/null
               -o Dir::State::Lists="$apt_dir/lists" -o Dir::Cache="$apt_dir/cache"
               -o Dir::State::status=/var/lib/dpkg/status -o APT::Get::List-Cleanup=0)
  apt-get "${apt_options[@]}" update -qq
  (cd "$apt_dir/debs" && apt-get "${apt_options[@]}" download libcgal-dev)
  dpkg -x "$apt_dir"/debs/libcgal-dev_*.deb "$cgal_dir"
fi
grep -m1 'define CGAL_VERSION ' "$cgal_dir/usr/include/CGAL/version.h"
# the tests' data meshes still come from bookworm's libcgal-demo; the examples and the
# benchmarks are built against CGAL 5.5 only, to keep CI short
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DFPSMOOTH_EXAMPLES=OFF -DFPSMOOTH_BENCHMARKS=OFF -DFPSMOOTH_PYTHON=OFF \
  -DCGAL_DIR="$cgal_dir/usr/lib/x86_64-linux-gnu/cmake/CGAL"
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" -j"$jobs" --output-on-failure --timeout 600
echo "== CGAL 6 ($suite): all tests passed"
