#!/usr/bin/env bash
# Sourced by cgal6.sh and sanitize.sh: fetch_cgal SUITE DIR puts the libcgal-dev of the
# Debian suite SUITE (trixie has CGAL 6.0.1, unstable the newest release) into DIR/cgal
# and sets cgal_cmake_dir to its CMake package. The .deb comes from the same Debian
# archive the machine uses, with a private sources list and private apt state (nothing of
# the machine's apt setup changes), and is unpacked with dpkg -x; it is never installed.
# CGAL 6 is header-only and needs nothing newer than bookworm's Boost.
fetch_cgal() {
  local suite=$1 dir=$2
  case "$suite" in trixie|unstable|sid|forky|testing) ;; *) echo "unknown Debian suite: $suite (trixie or unstable)" >&2; return 1 ;; esac
  local apt_dir="$dir/apt" cgal_dir="$dir/cgal"
  if [ ! -f "$cgal_dir/usr/include/CGAL/version.h" ]; then
    mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/debs"
    # the machine's own Debian mirror (deb822 sources), else Debian's default one
    local mirror
    mirror=$(awk '/^URIs:/ && !/security/ {print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
    echo "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] ${mirror:-http://deb.debian.org/debian} $suite main" \
      > "$apt_dir/sources.list"
    local apt_options=(-o Dir::Etc::SourceList="$apt_dir/sources.list" -o Dir::Etc::SourceParts=/dev/null
                       -o Dir::State::Lists="$apt_dir/lists" -o Dir::Cache="$apt_dir/cache"
                       -o Dir::State::status=/var/lib/dpkg/status -o APT::Get::List-Cleanup=0)
    apt-get "${apt_options[@]}" update -qq
    (cd "$apt_dir/debs" && apt-get "${apt_options[@]}" download libcgal-dev)
    dpkg -x "$apt_dir"/debs/libcgal-dev_*.deb "$cgal_dir"
  fi
  grep -m1 'define CGAL_VERSION ' "$cgal_dir/usr/include/CGAL/version.h"
  cgal_cmake_dir="$cgal_dir/usr/lib/x86_64-linux-gnu/cmake/CGAL"
}
