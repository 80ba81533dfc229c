"""How pip builds erl2d's Python package (pyproject.toml names setuptools as the backend): the
native module erl2d._erl2d is CMake's target erl2d_python, built for the python3 running pip (a
venv's), then copied into the package with the data erl2d.data_dir() finds: morphologies/,
configs/, seeds/, the layer and smoke goldens and golden/course/, and the course's rules. The
published trials (golden/thesis*, robots, future-work: tens of MB) stay in the checkout.

    python3 -m venv --system-site-packages ~/erl2d-venv && . ~/erl2d-venv/bin/activate
    pip install --no-build-isolation .

ERL2D_PIP_BUILD_DIR: the CMake build folder to use (default build-pip/ in the checkout; an existing
one is reused, so a second install rebuilds only what changed).
"""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
DATA = ["morphologies", "configs", "seeds", "golden/course", "docs/course/rules"]
GOLDEN_FILES = "golden/*.csv"


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.environ.get("ERL2D_PIP_BUILD_DIR") or os.path.join(ROOT, "build-pip")
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                                   "-DERL2D_BUILD_TESTS=OFF", "-DERL2D_PYTHON=ON",
                                   f"-DPython_EXECUTABLE={sys.executable}"])
        subprocess.check_call(["cmake", "--build", build, "--target", "erl2d_python", "-j",
                               str(max(1, os.cpu_count() or 1))])
        target = os.path.dirname(os.path.abspath(self.get_ext_fullpath(ext.name)))  # .../erl2d
        os.makedirs(target, exist_ok=True)
        built = glob.glob(os.path.join(build, "python", "erl2d", "_erl2d*.so"))
        if len(built) != 1:
            sys.exit(f"erl2d setup.py: expected one _erl2d*.so in {build}/python/erl2d, found {built}")
        shutil.copy2(built[0], os.path.join(target, os.path.basename(self.get_ext_fullpath(ext.name))))
        data = os.path.join(target, "data")
        shutil.rmtree(data, ignore_errors=True)
        for d in DATA:
            shutil.copytree(os.path.join(ROOT, d), os.path.join(data, d))
        for f in glob.glob(os.path.join(ROOT, GOLDEN_FILES)):
            shutil.copy2(f, os.path.join(data, "golden", os.path.basename(f)))


setup(ext_modules=[Extension("erl2d._erl2d", sources=[])], cmdclass={"build_ext": CMakeBuild})
