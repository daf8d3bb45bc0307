#!/usr/bin/env bash
# quality.sh [quality.py options]: the quality benchmark in one command, from a fresh
# Debian 12 machine: installs what is missing (the build's packages, CGAL's data meshes,
# Google Benchmark for the CGAL peer program, and the peers: MeshLab, xvfb, Open3D,
# matplotlib, VTK), builds into build/, runs bench/quality.py over CGAL's models and the
# published inputs in ../shared/data/literature, and remakes the figures.
# Writes doc/results/benchmark.{json,md}, doc/figures/error_vs_noise.svg and the figures
# of scripts/figures.sh. The default run (9 models, 5 noise cases, 5 seeds, 15 methods)
# took 40 minutes on 2 cores; `--seeds 1 --models fandisk` is a quick look.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build"
source "$root/scripts/packages.sh"
bash "$root/scripts/install_missing.sh" "${test_packages[@]}" meshlab xvfb xauth python3-open3d python3-matplotlib \
  python3-vtk9
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"${JOBS:-2}" --target fpsmooth fpsmooth_perf
mkdir -p "$root/doc/results" "$root/doc/figures"
/usr/bin/python3 "$root/bench/quality.py" "$build" --json "$root/doc/results/benchmark.json" \
  --markdown "$root/doc/results/benchmark.md" --plots "$root/doc/figures" "$@"
bash "$root/scripts/figures.sh" "$build"
