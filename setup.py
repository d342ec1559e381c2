"""Builds the compiled part of the Python module, fascia._fascia, with this repository's CMake
project (target fascia_python) and puts it in the package python/fascia. Used by
`pip install --no-build-isolation .` (docs/python.md)."""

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
        build = pathlib.Path(self.build_temp).resolve() / "cmake"
        configure = ["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                     "-DFASCIA_BUILD_TESTS=OFF", "-DFASCIA_PYTHON=ON", "-DFASCIA_CUDA=OFF",
                     f"-DPython3_EXECUTABLE={sys.executable}"]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.check_call(configure)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        targets = ["fascia_python"] + (["fascia_viewer_page"] if shutil.which("npm") else [])
        subprocess.check_call(["cmake", "--build", str(build), "--target", *targets, "-j", jobs])
        package = build / "python" / "fascia"
        built = next(package.glob("_fascia*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, target)
        # The viewer's page (three.js bundled by npm at build time), which fascia.viewer serves.
        if (package / "viewer_page").is_dir():
            shutil.copytree(package / "viewer_page", target.parent / "viewer_page", dirs_exist_ok=True)


setup(
    packages=["fascia"],
    package_dir={"": "python"},
    ext_modules=[Extension("fascia._fascia", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)
