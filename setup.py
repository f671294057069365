"""The build of the Python package (pyproject.toml): the extension edmc._edmc comes from the
project's CMake build (python/CMakeLists.txt), the package files from python/edmc.

Without EDMC_BUILD_DIR the library and module are configured and built under build/setuptools
(Release, module only: no studio, tests, benchmarks or shared library; ccache when present).
With EDMC_BUILD_DIR=DIR an existing build tree is reused: only its edmc_python target is
brought up to date (ctest's Python.Install does that, so the installed test costs no rebuild).
"""
import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
WORK = ROOT / "build" / "setuptools"  # setuptools' own files too, out of the source folders


def version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(edmc VERSION ([0-9.]+)", text).group(1)


def configure(build_dir):
    args = ["cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
            "-DEDMC_BUILD_STUDIO=OFF", "-DEDMC_BUILD_TESTS=OFF", "-DEDMC_BUILD_BENCH=OFF",
            "-DEDMC_BUILD_SHARED=OFF", "-DEDMC_BUILD_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}"]
    if shutil.which("ccache"):
        args += ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
    subprocess.run(args, check=True)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("EDMC_BUILD_DIR")
        if build_dir:
            build_dir = Path(build_dir).resolve()
        else:
            build_dir = WORK / "cmake"
            configure(build_dir)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "edmc_python", "-j", jobs], check=True)
        # The module CMake built for this interpreter (a reused tree may be another's: then none).
        built = build_dir / "python" / "edmc" / ("_edmc" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.exists():
            sys.exit(f"edmc: {built} was not built (pybind11-dev and python3-dev installed? "
                     f"EDMC_BUILD_DIR configured for {sys.executable}?)")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


WORK.mkdir(parents=True, exist_ok=True)
setup(
    version=version(),
    packages=["edmc"],
    package_dir={"": "python"},
    ext_modules=[Extension("edmc._edmc", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(WORK)}, "egg_info": {"egg_base": str(WORK)}},
    zip_safe=False,
)
