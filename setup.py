"""Builds the Python package eldyn with the project's CMake (pyproject.toml; docs/python.md).

    pip install --no-build-isolation .          # into a venv (--system-site-packages), or
    pip install --no-build-isolation --break-system-packages .   # Debian's system Python

CMake configures build-pip/cmake/ (library and module only: no tests, no command-line tool),
builds the target eldyn_python and installs its component `python` (the package, the
extension, libeldyn and libeldyn_symbolic beside it) into setuptools' build directory, from
which pip makes the wheel. ELDYN_CMAKE_ARGS adds options ("-DELDYN_BUILD_SYMBOLIC=OFF").
"""
import os
import shlex
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuild(build_ext):
    """build_ext by CMake: configure, build eldyn_python, install component python."""

    def build_extension(self, ext):
        package_root = os.path.dirname(os.path.dirname(os.path.abspath(self.get_ext_fullpath(ext.name))))
        build = os.path.join(ROOT, "build-pip", "cmake")
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        configure = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                     "-DELDYN_BUILD_TESTS=OFF", "-DELDYN_BUILD_APPS=OFF",
                     "-DPython_EXECUTABLE=" + sys.executable,
                     "-DELDYN_PYTHON_INSTALL_DIR=" + package_root]
        configure += shlex.split(os.environ.get("ELDYN_CMAKE_ARGS", ""))
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", build, "--target", "eldyn_python",
                               "--parallel", jobs])
        subprocess.check_call(["cmake", "--install", build, "--component", "python"])


setup(ext_modules=[Extension("eldyn._eldyn", sources=[])],
      cmdclass={"build_ext": CMakeBuild},
      packages=[],
      options={"build": {"build_base": "build-pip"}},
      zip_safe=False)
