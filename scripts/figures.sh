#!/usr/bin/env bash
# figures.sh [BUILD]: makes the paper's figures again from this package's output, into
# doc/figures/: Fig. 1 (the cube: mean, median, feature-preserving), Fig. 4 (the
# histogram of s with the automatic sigma, and s as face colours), Fig. 5 (fandisk at
# 0.2 noise), Figs. 6 and 7 (joint and turbine), the README's before/after pair, and the
# clean meshes of CGAL's data folder the default call still changes (doc/results.md).
# Needs a build with its data meshes (scripts/setup.sh demo) and, for the pictures,
# python3-vtk9 and xvfb (installed here if missing); MeshLab's panel is drawn only when
# meshlabserver is installed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
bash "$root/scripts/install_missing.sh" python3-vtk9 xvfb xauth
tool="$build/fpsmooth"
perf="$build/fpsmooth_perf"
meshes="$build/data/data/meshes"
out="$root/doc/figures"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
render() { xvfb-run -a /usr/bin/python3 "$root/bench/render.py" "$@"; }
smooth() { "$tool" smooth "$@" --quiet --threads 1; }

# the noisy model and its smoothings by the package's methods and CGAL's smooth_shape
variants() { # NAME NOISY.ply
  local name=$1 noisy=$2
  smooth "$noisy" "$work/${name}_default.ply"
  smooth "$noisy" "$work/${name}_paper.ply" --normal-passes 1 --tangential 0 --untangle 0 --unbounded --nearest-normal --vertex-area-exponent 1
  smooth "$noisy" "$work/${name}_mean.ply" --filter mean
  smooth "$noisy" "$work/${name}_median.ply" --filter median
  smooth "$noisy" "$work/${name}_bilateral.ply" --filter bilateral
  if [ -x "$perf" ]; then "$perf" smooth "$noisy" "$work/${name}_smooth_shape.ply" smooth_shape 10 1e-5; fi
}

# Fig. 1: the paper's cube (16 x 16 x 16, 0.3 median edge lengths of noise)
"$tool" demo "$work/demo" > /dev/null
"$tool" noise "$work/demo/cube_noisy.off" "$work/cube_noisy.ply" --level 0 # OFF to PLY
variants cube "$work/cube_noisy.ply"
render "$out/fig1_cube.png" --azimuth 35 --elevation 30 --zoom 1.2 "noisy=$work/cube_noisy.ply" \
  "mean (eqs. 2-3)=$work/cube_mean.ply" "angle median (eq. 1)=$work/cube_median.ply" \
  "paper (eqs. 7-11)=$work/cube_paper.ply" "default=$work/cube_default.ply"

# Fig. 4 and Fig. 5: fandisk with 0.2 mean edge lengths of noise along the normals
"$tool" noise "$meshes/fandisk.off" "$work/fandisk_noisy.ply" --level 0.2 --seed 1
"$tool" histogram "$work/fandisk_noisy.ply" "$out/fig4_histogram_fandisk.svg"
variants fandisk "$work/fandisk_noisy.ply"
smooth "$work/fandisk_noisy.ply" "$work/fandisk_x.ply" --normal-passes 1 --tangential 0 --untangle 0 --iterations 1 \
  --feature-out "$work/fandisk_s_noisy.ply"
smooth "$work/fandisk_noisy.ply" "$work/fandisk_y.ply" --feature-out "$work/fandisk_s_default.ply"
render "$out/fig4_feature_measure_fandisk.png" --azimuth -120 --elevation 20 --zoom 1.1 \
  "s after 1 iteration=$work/fandisk_s_noisy.ply" "s after the default call=$work/fandisk_s_default.ply"
panels=("noisy (0.2)=$work/fandisk_noisy.ply" "mean=$work/fandisk_mean.ply" "angle median=$work/fandisk_median.ply"
        "paper=$work/fandisk_paper.ply" "default=$work/fandisk_default.ply")
if command -v meshlabserver > /dev/null; then
  /usr/bin/python3 "$root/bench/fpsmooth_runs.py" twostep 30 1 1 > "$work/twostep.mlx"
  xvfb-run -a meshlabserver -i "$work/fandisk_noisy.ply" -o "$work/fandisk_twostep.ply" -s "$work/twostep.mlx" \
    > /dev/null 2>&1
  panels+=("MeshLab TwoStep 30x1x1=$work/fandisk_twostep.ply")
fi
render "$out/fig5_fandisk.png" --azimuth -120 --elevation 20 --zoom 1.1 "${panels[@]}"
render "$out/readme_fandisk.png" --azimuth -120 --elevation 20 --zoom 1.1 "noisy=$work/fandisk_noisy.ply" \
  "fpsmooth smooth=$work/fandisk_default.ply"

# Figs. 6 and 7: joint and turbine, 0.1 mean edge lengths of noise along the normals
for model in joint turbine; do
  "$tool" noise "$meshes/$model.off" "$work/${model}_clean.ply" --level 0
  "$tool" noise "$meshes/$model.off" "$work/${model}_noisy.ply" --level 0.1 --seed 1
  variants "$model" "$work/${model}_noisy.ply"
  figure=$([ "$model" = joint ] && echo fig6 || echo fig7)
  render "$out/${figure}_${model}.png" --azimuth 40 --elevation 25 "clean=$work/${model}_clean.ply" \
    "noisy (0.1)=$work/${model}_noisy.ply" "CGAL smooth_shape=$work/${model}_smooth_shape.ply" \
    "paper=$work/${model}_paper.ply" "default=$work/${model}_default.ply" "bilateral=$work/${model}_bilateral.ply"
done
# The four clean meshes of CGAL's data folder (libcgal-dev's data.tar.gz) that the default
# call changes by more than half of MeshLab's Taubin: scans and reconstructions
archive=/usr/share/doc/libcgal-dev/data.tar.gz
panels=()
for model in femur b9_mesh polygon_mesh armadillo; do
  tar -xzf "$archive" -C "$work" "data/meshes/$model.off"
  "$tool" noise "$work/data/meshes/$model.off" "$work/${model}_input.ply" --level 0 > /dev/null # OFF to PLY
  smooth "$work/data/meshes/$model.off" "$work/${model}_default.ply"
  panels+=("$model, input=$work/${model}_input.ply" "$model, default call=$work/${model}_default.ply")
done
render "$out/clean_scans.png" --columns 2 --zoom 1.2 --grey "${panels[@]}"

echo "== figures in $out"
