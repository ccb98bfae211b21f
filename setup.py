"""`pip install .` (Debian's setuptools: `pip install --no-build-isolation .`)
from the source tree: CMake builds the `_optbench` extension and pip installs
the `optbench` package with it, and the report script, suites and models as
PREFIX/share/optbench (where `optbench._data_directory` looks).

The build directory is build/pip (a full Release build of the library; set
OPTBENCH_BUILD_DIR to reuse a configured build tree instead, and
OPTBENCH_BUILD_JOBS for the parallel jobs, default 2). The extension is built
for the interpreter that runs pip (python/README.md: the interpreter must
have numpy; pybind11 and the Python headers must be installed).
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
VERSION = re.search(r"project\(optbench VERSION ([0-9.]+)",
                    (ROOT / "CMakeLists.txt").read_text()).group(1)


class CMakeBuild(build_ext):
    """Builds the CMake target `_optbench` and copies the module where
    setuptools expects the extension."""

    def build_extension(self, ext):
        build_dir = Path(os.environ.get("OPTBENCH_BUILD_DIR") or ROOT / "build" / "pip").resolve()
        if not (build_dir / "CMakeCache.txt").exists():
            subprocess.check_call([
                "cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                "-DOPTBENCH_PYTHON=ON", f"-DPython_EXECUTABLE={sys.executable}",
                "-DOPTBENCH_BUILD_TESTS=OFF", "-DOPTBENCH_BUILD_BENCH=OFF"])
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", "_optbench",
                               "-j", os.environ.get("OPTBENCH_BUILD_JOBS", "2")])
        built = sorted((build_dir / "python" / "optbench").glob("_optbench*.so"))
        if not built:
            raise RuntimeError(f"no _optbench module under {build_dir}/python/optbench: "
                               "is OPTBENCH_PYTHON on there (pybind11, Python headers)?")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], target)


def data_files():
    """share/optbench/{scripts,suites,models}/..., as `cmake --install` lays them out."""
    out = {}
    for top in ("scripts", "suites", "models"):
        for path in sorted((ROOT / top).rglob("*")):
            if path.is_file() and "__pycache__" not in path.parts:
                rel = path.relative_to(ROOT)
                out.setdefault(str(Path("share", "optbench", rel.parent)), []).append(str(rel))
    return sorted(out.items())


setup(
    name="optbench",
    version=VERSION,
    description="Benchmarking optimisers (C++ library with Python bindings)",
    packages=["optbench"],
    package_dir={"optbench": "python/optbench"},
    ext_modules=[Extension("optbench._optbench", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    data_files=data_files(),
    python_requires=">=3.8",
    install_requires=["numpy"],
    zip_safe=False,
)
