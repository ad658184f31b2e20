"""Builds the package `guardspeed` (src/python/guardspeed) with its compiled core, the CMake target
guardspeed_python, for `pip install --no-build-isolation .` (pyproject.toml). The version is the
CMake project's. GUARDSPEED_CMAKE_ARGS adds CMake options; CMAKE_BUILD_PARALLEL_LEVEL sets the jobs."""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
VERSION = re.search(r"project\(guardspeed VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        build.mkdir(parents=True, exist_ok=True)
        subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        "-DGUARDSPEED_BUILD_TESTS=OFF", "-DGUARDSPEED_BUILD_BENCHMARKS=OFF",
                        "-DGUARDSPEED_BUILD_FUZZ=OFF", "-DPython3_EXECUTABLE=" + sys.executable]
                       + os.environ.get("GUARDSPEED_CMAKE_ARGS", "").split(), check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build), "--target", "guardspeed_python", "-j", jobs], check=True)
        # The GDAL plugin (GIS formats), copied beside the module by the build where GDAL was found.
        built = sorted((build / "python" / "guardspeed").glob("_guardspeed*.so"))
        if not built:
            raise RuntimeError("the CMake build made no _guardspeed module")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)
        for plugin in (build / "python" / "guardspeed").glob("libguardspeed_gdal.so"):
            shutil.copyfile(plugin, target.parent / plugin.name)


setup(
    version=VERSION,
    packages=["guardspeed"],
    package_dir={"": "src/python"},
    package_data={"guardspeed": ["py.typed"]},
    ext_modules=[Extension("guardspeed._guardspeed", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build-pip"}},
    zip_safe=False,
)
