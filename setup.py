"""pip install --no-build-isolation .  (inside `/usr/bin/python3 -m venv --system-site-packages`)

Builds the Python module fpsmooth with the project's CMake (python/CMakeLists.txt), from
Debian's packages only: setuptools, pybind11 (pybind11-dev, python3-pybind11), numpy and
the C++ build dependencies of the README. FPSMOOTH_CMAKE_BUILD_DIR names an already
configured build folder to reuse (the README's test command does); otherwise the module
is configured and built in build/python-pip.
"""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        for line in f:
            if line.startswith("project(") and " VERSION " in line:
                return line.split(" VERSION ")[1].split()[0]
    raise RuntimeError("no project version in CMakeLists.txt")


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("FPSMOOTH_CMAKE_BUILD_DIR")
        if not build:
            import pybind11
            build = os.path.join(ROOT, "build", "python-pip")
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                                   "-DBUILD_TESTING=OFF", "-DFPSMOOTH_PYTHON=ON",
                                   f"-DPython_EXECUTABLE={sys.executable}",
                                   f"-Dpybind11_DIR={pybind11.get_cmake_dir()}"])
        jobs = os.environ.get("JOBS", "2")
        subprocess.check_call(["cmake", "--build", build, "--target", "_fpsmooth", f"-j{jobs}"])
        built = glob.glob(os.path.join(build, "python", "fpsmooth", "_fpsmooth*.so"))
        if len(built) != 1:
            raise RuntimeError(f"expected one built module in {build}/python/fpsmooth, found {built}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    name="fpsmooth",
    version=project_version(),
    description="Feature-preserving smoothing (denoising) of triangle meshes on numpy arrays",
    license="GPL-3.0-or-later",
    packages=["fpsmooth"],
    package_dir={"": "python"},
    ext_modules=[Extension("fpsmooth._fpsmooth", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    install_requires=["numpy"],
    python_requires=">=3.9",
    zip_safe=False,
    # setuptools' own staging stays out of the CMake build folders
    options={"build": {"build_base": os.path.join("build", "python-setuptools")}},
)
