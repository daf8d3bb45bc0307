#!/bin/sh
# make_manpage.sh FPSMOOTH OUT: writes the man page of the tool FPSMOOTH to OUT with
# help2man, from `FPSMOOTH --help` and `--version`, plus a section per subcommand made
# from `FPSMOOTH SUBCOMMAND --help`, so the page never drifts from the tool.
set -eu
tool=$1
out=$2
sections="$out.sections"
{
  echo "[DESCRIPTION]"
  echo "fpsmooth smooths (denoises) triangle meshes while keeping their sharp edges and corners,"
  echo "with the feature-preserving weighted face-normal filters of the CGAL package"
  echo "Feature-Preserving Smoothing. Meshes are read and written as OFF, OBJ, PLY or STL."
  echo "Errors in files exit with status 2, errors in options with status 1."
  echo "[SUBCOMMANDS]"
  for subcommand in smooth noise compare demo; do
    echo ".SS $subcommand"
    echo ".nf"
    "$tool" "$subcommand" --help | sed 's/\\/\\e/g; s/^\./\\\&./'
    echo ".fi"
  done
} > "$sections"
help2man --no-info --no-discard-stderr --name "feature-preserving smoothing of triangle meshes" \
  --include "$sections" --output "$out.tmp" "$tool"
rm -f "$sections"
mv "$out.tmp" "$out"
