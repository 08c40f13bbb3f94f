"""Builds the extension laneplan._laneplan with CMake (target laneplan_python).

With LANEPLAN_CMAKE_BUILD_DIR naming a configured CMake build directory that has
LANEPLAN_PYTHON=ON, only the target laneplan_python is built there; otherwise a
build directory of its own (build/python/cmake: Release, Ninja, tests and
benchmarks off) is configured. Metadata: pyproject.toml.
"""

import glob
import os
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
TARGET = "laneplan_python"


def cache_value(build_dir, key):
    """The value of KEY in build_dir/CMakeCache.txt, or None."""
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt"), encoding="utf-8") as f:
            for line in f:
                name, sep, value = line.strip().partition("=")
                if sep and name.split(":")[0] == key:
                    return value
    except OSError:
        return None
    return None


def is_on(value):
    return value is not None and value.upper() in ("ON", "1", "TRUE", "YES", "Y")


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("LANEPLAN_CMAKE_BUILD_DIR", "")
        if build_dir and is_on(cache_value(build_dir, "LANEPLAN_PYTHON")):
            build_dir = os.path.abspath(build_dir)
            print(f"laneplan: reusing the CMake build {build_dir}", flush=True)
        else:
            if build_dir:
                print(f"laneplan: {build_dir} is not a configured build with "
                      "LANEPLAN_PYTHON=ON; configuring one of its own", flush=True)
            build_dir = os.path.join(ROOT, "build", "python", "cmake")
            generator = ["-G", "Ninja"] if shutil.which("ninja") else []
            subprocess.check_call(
                ["cmake", "-S", ROOT, "-B", build_dir, *generator,
                 "-DCMAKE_BUILD_TYPE=Release", "-DLANEPLAN_PYTHON=ON",
                 "-DLANEPLAN_BUILD_TESTS=OFF", "-DLANEPLAN_BUILD_BENCH=OFF",
                 f"-DPython_EXECUTABLE={sys.executable}"])
        command = ["cmake", "--build", build_dir, "--target", TARGET]
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL")
        if jobs:
            command += ["-j", jobs]
        subprocess.check_call(command)

        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = glob.glob(os.path.join(build_dir, "python", "_laneplan" + suffix))
        if not built:
            found = glob.glob(os.path.join(build_dir, "python", "_laneplan*.so"))
            raise RuntimeError(
                f"laneplan: no _laneplan{suffix} in {build_dir}/python (found {found}): "
                "the build is for another Python")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)

os.makedirs(os.path.join(ROOT, "build", "python"), exist_ok=True)

setup(
    ext_modules=[Extension("laneplan._laneplan", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own files under build/python, not in the source tree.
    options={"build": {"build_base": os.path.join("build", "python", "setuptools")},
             "egg_info": {"egg_base": os.path.join("build", "python")}},
)
