#!/usr/bin/env bash
# cgal6.sh: builds the package and runs its whole test suite against CGAL 6.0.1 as well.
# Debian trixie's libcgal-dev is fetched as a .deb from the same Debian archive the
# machine uses, with a private sources list and private apt state (nothing of the
# machine's apt setup changes), and unpacked with dpkg -x into build-cgal6/; it is never
# installed. CGAL 6 is header-only and needs nothing newer than bookworm's Boost.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-cgal6"
jobs=${JOBS:-2}
source "$root/scripts/packages.sh"
bash "$root/scripts/install_missing.sh" "${test_packages[@]}"
apt_dir="$build/apt"
cgal_dir="$build/cgal"
if [ ! -f "$cgal_dir/usr/include/CGAL/version.h" ]; then
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/debs"
  # the machine's own Debian mirror (deb822 sources), else Debian's default one
  mirror=$(awk '/^URIs:/ && !/security/ {print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
  echo "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] ${mirror:-http://deb.debian.org/debian} trixie main" \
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
echo "== CGAL 6: all tests passed"
