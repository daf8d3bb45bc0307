#!/usr/bin/env bash
# build_meshsdfilter.sh SNAPSHOT [BUILD]: builds MeshSDFilter's MeshDenoiser (Zhang et al.,
# "Static/dynamic filtering for mesh geometry", 2019; github bldeng/MeshSDFilter, BSD-3),
# a peer of the quality benchmark, from a snapshot of its repository: either its source
# folder or a bare git directory (its HEAD is checked out). It bundles OpenMesh and needs
# Eigen (libeigen3-dev). BUILD defaults to build/meshsdfilter; prints the program's path.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
snapshot=${1:?usage: build_meshsdfilter.sh SNAPSHOT [BUILD]}
build=$(realpath -m "${2:-$root/build/meshsdfilter}")
bash "$root/scripts/install_missing.sh" cmake g++ make git libeigen3-dev >&2
source_dir=$snapshot
if [ ! -f "$snapshot/CMakeLists.txt" ]; then
  git --git-dir="$snapshot" rev-parse --verify HEAD >/dev/null 2>&1 ||
    { echo "error: $snapshot is neither MeshSDFilter's source folder nor a git directory" >&2; exit 2; }
  source_dir="$build/source"
  rm -rf "$source_dir" && mkdir -p "$source_dir"
  git --git-dir="$snapshot" archive HEAD | tar -x -C "$source_dir"
fi
[ -f "$source_dir/MeshDenoiser.cpp" ] || { echo "error: no MeshDenoiser.cpp in $source_dir" >&2; exit 2; }
cmake -S "$source_dir" -B "$build/out" -DCMAKE_BUILD_TYPE=Release >&2
cmake --build "$build/out" -j"${JOBS:-2}" --target MeshDenoiser >&2
echo "$build/out/MeshDenoiser"
