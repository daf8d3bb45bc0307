#!/usr/bin/env bash
# docs.sh: builds the API reference and the user manual with Doxygen (doc/Doxyfile) into
# build-doc/html; any Doxygen warning (an undocumented public name, a broken reference,
# a parameter without its description) fails the build. Also generates the fpsmooth man page
# check: the build installs it (help2man, see CMakeLists.txt).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/install_missing.sh" doxygen
cd "$root"
version=$(sed -n 's/^project([^ ]* VERSION \([0-9.]*\).*/\1/p' CMakeLists.txt)
rm -rf build-doc
{ cat doc/Doxyfile; echo "PROJECT_NUMBER = $version"; } | doxygen -
echo "== documentation built without warnings: build-doc/html/index.html"
