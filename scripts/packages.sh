# Sourced by the scripts: the Debian 12 packages the build and the tests need.
build_packages=(g++ make cmake libcgal-dev libboost-dev libgmp-dev libmpfr-dev libeigen3-dev libtbb-dev
                libcli11-dev help2man)
# the Python module: pybind11, numpy and pytest from Debian (no package index needed)
python_packages=(python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-venv
                 python3-setuptools)
# libcgal-demo holds CGAL's data meshes; OpenMesh is a test dependency only
test_packages=("${build_packages[@]}" libcgal-demo libgtest-dev libopenmesh-dev libbenchmark-dev
               "${python_packages[@]}")
