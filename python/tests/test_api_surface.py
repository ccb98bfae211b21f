"""The extension's API surface: every public name of optbench._optbench (and
its submodules and classes) with its kind and docstring, which for pybind11
functions holds the signature. Compared with api_surface.txt so that a
reorganisation of the C++ bindings cannot rename, drop or re-document
anything by accident. After an intended API change, rewrite the file with
OPTBENCH_UPDATE_API_SURFACE=1 /usr/bin/python3 -m pytest python/tests/test_api_surface.py
and review its diff."""
import inspect
import os

import optbench._optbench as extension

SNAPSHOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "api_surface.txt")
DUNDERS = ("__init__", "__call__", "__repr__")


def surface():
    seen, lines = set(), []

    def walk(obj, path):
        if id(obj) in seen:
            return
        seen.add(id(obj))
        for name in sorted(dir(obj)):
            if name.startswith("__") and name not in DUNDERS:
                continue
            value = getattr(obj, name)
            lines.append(f"{path}.{name} :: {type(value).__name__} :: {getattr(value, '__doc__', None)!r}")
            if inspect.isclass(value) or (inspect.ismodule(value) and value.__name__.startswith("optbench")):
                walk(value, f"{path}.{name}")

    walk(extension, "_optbench")
    return lines


def test_api_surface_matches_the_snapshot():
    lines = surface()
    if os.environ.get("OPTBENCH_UPDATE_API_SURFACE"):
        with open(SNAPSHOT, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
    with open(SNAPSHOT, encoding="utf-8") as f:
        expected = f.read().splitlines()
    assert len(lines) > 100
    missing = sorted(set(expected) - set(lines))
    added = sorted(set(lines) - set(expected))
    assert not missing and not added, f"changed API: missing {missing[:5]}, added {added[:5]}"
    assert lines == expected
