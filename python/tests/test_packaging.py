"""`pip install --no-build-isolation .` from the source tree gives a working
package: installed into a scratch --target from a copy of the files setup.py
reads, reusing this build's CMake tree (OPTBENCH_BUILD_DIR), then imported
and used by a fresh interpreter from elsewhere."""
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import optbench

SOURCE = os.environ.get("OPTBENCH_SOURCE_DIR")


def _build_dir():
    # BUILD/python/optbench/_optbench*.so -> BUILD
    build = Path(optbench._optbench.__file__).resolve().parents[2]
    return build if (build / "CMakeCache.txt").exists() else None


@pytest.mark.skipif(not SOURCE, reason="OPTBENCH_SOURCE_DIR not set (ctest sets it)")
def test_pip_install_from_the_source_tree(tmp_path):
    build = _build_dir()
    if build is None:
        pytest.skip("optbench is not imported from a CMake build tree")
    src = tmp_path / "src"
    for name in ("setup.py", "pyproject.toml", "CMakeLists.txt"):
        (src / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(Path(SOURCE) / name, src / name)
    for tree in ("python/optbench", "scripts", "suites", "models"):
        shutil.copytree(Path(SOURCE) / tree, src / tree,
                        ignore=shutil.ignore_patterns("__pycache__"))
    target = tmp_path / "site"
    env = dict(os.environ, OPTBENCH_BUILD_DIR=str(build), PIP_NO_INDEX="1")
    done = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-deps", "--quiet",
         "--target", str(target), str(src)], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    check = (
        "import numpy as np, optbench\n"
        "p = optbench.problem('sphere', {'dimension': 3})\n"
        "assert p(np.ones(3)) == 3.0\n"
        "r = optbench.optimize('de', 'sphere', budget=300, seed=2, problem_options={'dimension': 2})\n"
        "assert r.evaluations == 300\n"
        "import os\n"
        "d = optbench._data_directory()\n"
        "assert d and os.path.isfile(os.path.join(d, 'models', 'plants', 'dc-motor-position.json')), d\n"
        "print(optbench.__file__)\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "OPTBENCH_DATA_DIR")}
    env["PYTHONPATH"] = str(target)
    run = subprocess.run([sys.executable, "-c", check], capture_output=True, text=True, env=env,
                         cwd=str(tmp_path))
    assert run.returncode == 0, run.stderr[-2000:]
    assert run.stdout.strip().startswith(str(target))
