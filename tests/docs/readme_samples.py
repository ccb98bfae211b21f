#!/usr/bin/env python3
"""Keeps the README's code samples true: every fenced sample is compiled,
run or checked against the program it names.

- ```cpp``` samples are compiled (-fsyntax-only) against the source tree's
  headers, with the declarations the surrounding text says the reader has
  written (`myopt_optimizer_entry`, `my_problem_entry`).
- ```sh``` samples: every `optbench` command line is checked against the
  sub-command's own `--help` (the sub-command exists and takes each option
  given); the cheap ones (`list`, `optimize`) are run to completion.
- ```cmake``` samples: every `optbench::` target they link exists in the
  installed package's export file (`optbenchTargets.cmake`).

usage: readme_samples.py OPTBENCH CXX SOURCE_DIR BUILD_DIR
"""
import os
import re
import shlex
import subprocess
import sys
import tempfile

optbench, cxx, source_dir, build_dir = sys.argv[1:5]
optbench, source_dir, build_dir = (os.path.abspath(p) for p in (optbench, source_dir, build_dir))
failures = []


def fail(message):
    failures.append(message)
    print("FAIL:", message)


def samples(path):
    """(language, first line number, text) of every fenced block."""
    blocks, language, start, lines = [], None, 0, []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            fence = re.match(r"^```(\w*)\s*$", line)
            if fence and language is None:
                language, start, lines = fence.group(1) or "text", number + 1, []
            elif fence:
                blocks.append((language, start, "".join(lines)))
                language = None
            elif language is not None:
                lines.append(line)
    if language is not None:
        fail(f"{path}:{start}: unterminated code block")
    return blocks


# Declarations a reader of the README has made before the sample: the sample
# shows a step, not a whole program.
CPP_PREAMBLE = """
#include <optbench/core/optimizer.hpp>
#include <optbench/core/problem.hpp>
#include <optbench/core/registry.hpp>
namespace optbench {
RegistryEntry<Optimizer> myopt_optimizer_entry();
RegistryEntry<Problem> my_problem_entry();
}
using optbench::myopt_optimizer_entry;
using optbench::my_problem_entry;
"""


def check_cpp(where, text, include_dir):
    # A sample with a namespace-less definition of an optbench entry is code
    # written inside the library's namespace, as the README's in-tree text says.
    body = text if "#include" in text else "namespace optbench {\n" + text + "\n}\n"
    with tempfile.NamedTemporaryFile("w", suffix=".cpp", delete=False) as f:
        f.write(CPP_PREAMBLE + body)
        name = f.name
    try:
        result = subprocess.run(
            [cxx, "-std=c++20", "-fsyntax-only", "-Wall", "-Wno-unused-function",
             "-I", include_dir, "-I", "/usr/include/eigen3", name],
            capture_output=True, text=True)
        if result.returncode != 0:
            fail(f"{where}: C++ sample does not compile:\n{result.stderr[:3000]}")
    finally:
        os.unlink(name)


def command_lines(text):
    """Shell sample -> logical command lines (continuations joined, comments cut)."""
    joined = text.replace("\\\n", " ")
    for line in joined.splitlines():
        try:
            words = shlex.split(line, comments=True)
        except ValueError as error:
            fail(f"shell sample line {line!r}: {error}")
            continue
        if words:
            yield words


def subcommand_path(words):
    """The sub-command words after the program (and its global options)."""
    path, i = [], 1
    while i < len(words):
        w = words[i]
        if w == "--plugin":
            i += 2
            continue
        if w.startswith("-"):
            break
        path.append(w)
        i += 1
    return path


def help_of(path):
    result = subprocess.run([optbench, *path, "--help"], capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def known_subcommands(path):
    """The longest prefix of `path` that is a sub-command (positional args follow)."""
    for n in range(len(path), 0, -1):
        code, text = help_of(path[:n])
        if code == 0 and "Usage:" in text and (n == 1 or path[n - 1] in text):
            return path[:n], text
    return [], ""


RUNNABLE = {"list", "optimize"}


def check_shell(where, text, workdir):
    for words in command_lines(text):
        program = os.path.basename(words[0])
        if program != "optbench":
            continue
        path = subcommand_path(words)
        if not path:
            fail(f"{where}: `{' '.join(words)}` names no sub-command")
            continue
        subs, help_text = known_subcommands(path)
        if not subs:
            fail(f"{where}: `optbench {path[0]}` is not a sub-command")
            continue
        for w in words:
            if w.startswith("--"):
                option = w.split("=", 1)[0]
                if not re.search(re.escape(option) + r"\b", help_text):
                    fail(f"{where}: `optbench {' '.join(subs)}` has no option {option}")
        if subs[0] in RUNNABLE:
            result = subprocess.run([optbench, *words[1:]], capture_output=True, text=True,
                                    cwd=workdir)
            if result.returncode != 0:
                fail(f"{where}: `{' '.join(words)}` exited {result.returncode}:\n"
                     f"{result.stderr[:2000]}")


def check_cmake(where, text):
    targets_file = None
    for root, _, files in os.walk(build_dir):
        if "optbenchTargets.cmake" in files:
            targets_file = os.path.join(root, "optbenchTargets.cmake")
            break
    exported = open(targets_file, encoding="utf-8").read() if targets_file else ""
    for target in re.findall(r"optbench::\w+", text):
        if not targets_file:
            print(f"{where}: no optbenchTargets.cmake in the build folder; {target} not checked")
        elif f"add_library({target} " not in exported:
            fail(f"{where}: {target} is not an exported target")


def main():
    readme = os.path.join(source_dir, "README.md")
    include_dir = os.path.join(build_dir, "include")
    checked = 0
    with tempfile.TemporaryDirectory() as workdir:
        # Samples name paths relative to the repository root (suites/...).
        os.symlink(os.path.join(source_dir, "suites"), os.path.join(workdir, "suites"))
        for language, line, text in samples(readme):
            where = f"README.md:{line}"
            if language == "cpp":
                check_cpp(where, text, include_dir)
            elif language == "sh":
                check_shell(where, text, workdir)
            elif language == "cmake":
                check_cmake(where, text)
            else:
                continue
            checked += 1
    # Prose that names code is checked where it names a call: the registry's
    # way of adding an entry.
    with open(readme, encoding="utf-8") as f:
        prose = f.read()
    registry = open(os.path.join(source_dir, "optimizers", "registry.cpp"), encoding="utf-8").read()
    for call in re.findall(r"`(built_in\.\w+)\(", prose):
        if call not in registry:
            fail(f"README.md names `{call}(...)`, which optimizers/registry.cpp does not use")
    print(f"readme_samples: {checked} samples checked, {len(failures)} failures")
    return 1 if failures else 0


sys.exit(main())
