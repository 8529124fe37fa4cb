"""Builds the module `apart` with CMake for `pip install .` (pyproject.toml says how to call it).

The extension is the CMake target apart_python (python/CMakeLists.txt); this only drives CMake and
copies the built module and its stubs (python/apart.pyi) into the wheel. APART_BUILD_DIR reuses a
configured build (CMake brings the target up to date); without it a Release build is configured
in build/pip/ of the source tree. Paths go to CMake as arguments, never through a shell.
"""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("APART_BUILD_DIR", ROOT / "build" / "pip")).resolve()
        if not (build / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                            "-DPYTHON_EXECUTABLE=" + sys.executable], check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "apart_python", "-j", os.environ.get("APART_JOBS", "2")],
                       check=True)
        built = sorted((build / "python").glob("apart.cpython-*.so")) or sorted((build / "python").glob("apart*.so"))
        if not built:
            raise RuntimeError(f"apart: CMake built no module in {build / 'python'}")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[-1], target)
        shutil.copyfile(ROOT / "python" / "apart.pyi", target.parent / "apart.pyi")


setup(ext_modules=[Extension("apart", sources=[])], cmdclass={"build_ext": CMakeBuild})
