#!/usr/bin/env bash
# quality.sh [quality.py options]: the quality benchmark in one command, from a fresh
# Debian 12 machine: installs what is missing (the build's packages, CGAL's data meshes,
# Google Benchmark for the CGAL peer program, and the peers: MeshLab, xvfb, Open3D,
# matplotlib, VTK), builds into build/, runs bench/quality.py over CGAL's models (and the
# published inputs, given as --literature DIR; MeshSDFilter as a peer, given as
# --meshsdfilter SNAPSHOT, a snapshot of github bldeng/MeshSDFilter built here by
# scripts/build_meshsdfilter.sh) and bench/clean_meshes.py over every clean mesh of CGAL's
# data folder, and remakes the figures.
# A whole run (no options but --literature and --meshsdfilter) writes doc/results/benchmark.{json,md},
# doc/results/clean_meshes.{json,md}, doc/figures/error_vs_noise.svg and the figures of
# scripts/figures.sh; a partial run (any other option, e.g. `--seeds 1 --models fandisk`,
# a quick look) writes its tables into build/quality/ and leaves doc/ alone, unless
# --update-doc is given. The whole run (9 models, 5 noise cases, 5 seeds, 23 methods)
# took 56 minutes on 2 cores (MeshSDFilter included; its runs are the slowest).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build"
source "$root/scripts/packages.sh"
bash "$root/scripts/install_missing.sh" "${test_packages[@]}" meshlab xvfb xauth python3-open3d python3-matplotlib \
  python3-vtk9
partial=false update_doc=false args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --update-doc) update_doc=true ;;
    --literature) args+=("$1" "$2"); shift ;;
    --meshsdfilter) args+=("$1" "$(bash "$root/scripts/build_meshsdfilter.sh" "$2")"); shift ;;
    *) partial=true; args+=("$1") ;;
  esac
  shift
done
if $partial && ! $update_doc; then
  results="$build/quality" figures="$build/quality"
else
  results="$root/doc/results" figures="$root/doc/figures"
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"${JOBS:-2}" --target fpsmooth fpsmooth_perf
mkdir -p "$results" "$figures"
/usr/bin/python3 "$root/bench/quality.py" "$build" --json "$results/benchmark.json" \
  --markdown "$results/benchmark.md" --plots "$figures" "${args[@]}"
if $partial && ! $update_doc; then
  echo "partial run: tables in $results (doc/ unchanged; --update-doc writes there)"
  exit 0
fi
/usr/bin/python3 "$root/bench/clean_meshes.py" "$build" --json "$results/clean_meshes.json" \
  --markdown "$results/clean_meshes.md"
bash "$root/scripts/figures.sh" "$build"
