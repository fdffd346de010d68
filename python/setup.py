"""`pip install ./python`: builds the extension with the project's CMake.

The module needs the whole source tree (renderer/, validation/), one level
up from this file; CMake configures it for the interpreter running pip
(-DPython3_EXECUTABLE) without the GUI and the tests, builds the target
_warpbench, and the .so is copied into the package. Needs the Debian
packages of scripts/setup (pybind11-dev, python3-dev, the libraries).
"""
import os
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE = Path(__file__).resolve().parent.parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = Path(self.build_temp).resolve() / "cmake"
        subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                        f"-DPython3_EXECUTABLE={sys.executable}", "-DWARPBENCH_GUI=OFF", "-DBUILD_TESTING=OFF"],
                       check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")
        subprocess.run(["cmake", "--build", str(build), "--target", "_warpbench", "-j", jobs], check=True)
        built = next((build / "python" / "warpbench").glob("_warpbench*.so"))
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, target)


setup(ext_modules=[CMakeExtension("warpbench._warpbench")], cmdclass={"build_ext": CMakeBuild})
