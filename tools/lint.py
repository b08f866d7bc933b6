#!/usr/bin/env python3
"""The project's code bars (CONTRIBUTING.md "Lint"), checked and printed.

- every function in src/ at most 100 lines long and of cyclomatic complexity at most 30
  (lizard's figures), every file in src/ at most 600 lines;
- every tracked C++ file formatted by the root .clang-format (clang-format --dry-run);
- every tracked Python file PEP 8 clean (pycodestyle, 100 columns as the C++).

Prints the figures (the largest functions first) and exits 1 when a bar is broken, 2 when a
tool is missing. `./dev lint` runs it with lizard and pycodestyle from a venv.
"""
from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

MAX_FUNCTION_LINES = 100
MAX_COMPLEXITY = 30
MAX_FILE_LINES = 600
PYTHON_COLUMNS = 100


@dataclass
class Function:
    """One function as lizard measures it."""

    where: str
    name: str
    length: int
    complexity: int

    def over(self) -> bool:
        return self.length > MAX_FUNCTION_LINES or self.complexity > MAX_COMPLEXITY


def tracked(root: Path, *patterns: str) -> list[Path]:
    out = subprocess.run(["git", "ls-files", *patterns], cwd=root, check=True,
                         capture_output=True, text=True).stdout
    return [root / line for line in out.splitlines() if line and (root / line).is_file()]


def measure_functions(files: list[Path], root: Path) -> list[Function]:
    import lizard  # from the venv ./dev lint makes

    functions = []
    for path in files:
        info = lizard.analyze_file(str(path))
        rel = path.relative_to(root)
        for f in info.function_list:
            functions.append(Function(f"{rel}:{f.start_line}", f.name, f.length,
                                      f.cyclomatic_complexity))
    return functions


def check_sizes(root: Path) -> int:
    sources = tracked(root, "src/*.cpp", "src/*.h")
    functions = measure_functions(sources, root)
    worst = sorted(functions, key=lambda f: (f.over(), f.complexity, f.length), reverse=True)
    print(f"src/: {len(sources)} files, {len(functions)} functions "
          f"(bars: {MAX_FUNCTION_LINES} lines, complexity {MAX_COMPLEXITY}, "
          f"files {MAX_FILE_LINES} lines)")
    print(f"  {'lines':>5} {'CCN':>4}  function")
    for f in worst[:10]:
        mark = "  OVER" if f.over() else ""
        print(f"  {f.length:5d} {f.complexity:4d}  {f.name} ({f.where}){mark}")
    broken = sum(f.over() for f in functions)
    long_files = []
    for path in sources:
        with path.open(encoding="utf-8") as handle:
            lines = sum(1 for _ in handle)
        if lines > MAX_FILE_LINES:
            long_files.append((lines, path.relative_to(root)))
    for lines, rel in sorted(long_files, reverse=True):
        print(f"  file {rel}: {lines} lines  OVER")
    largest = max(functions, key=lambda f: f.length, default=None)
    if largest:
        print(f"  longest function {largest.length} lines; highest complexity "
              f"{max(f.complexity for f in functions)}")
    return broken + len(long_files)


def check_format(root: Path, clang_format: str) -> int:
    files = [str(f.relative_to(root)) for f in tracked(root, "*.cpp", "*.h")]
    result = subprocess.run([clang_format, "--dry-run", *files], cwd=root,
                            capture_output=True, text=True)
    bad = sorted({line.split(":")[0] for line in result.stderr.splitlines()
                  if "-Wclang-format-violations" in line})
    print(f"clang-format: {len(files)} files, {len(bad)} not formatted")
    for rel in bad:
        print(f"  {rel}")
    return len(bad)


def check_python(root: Path) -> int:
    files = [str(f.relative_to(root)) for f in tracked(root, "*.py")]
    result = subprocess.run([sys.executable, "-m", "pycodestyle",
                             f"--max-line-length={PYTHON_COLUMNS}", *files],
                            cwd=root, capture_output=True, text=True)
    problems = [line for line in result.stdout.splitlines() if line.strip()]
    print(f"pycodestyle: {len(files)} files, {len(problems)} problems")
    for line in problems[:20]:
        print(f"  {line}")
    return len(problems)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent)
    parser.add_argument("--clang-format", default="clang-format")
    args = parser.parse_args()
    root = args.root.resolve()
    clang_format = shutil.which(args.clang_format)
    try:
        import lizard  # noqa: F401
        import pycodestyle  # noqa: F401
    except ImportError as e:
        print(f"lint: {e.name} is missing (./dev lint installs it in a venv)", file=sys.stderr)
        return 2
    if not clang_format:
        print(f"lint: {args.clang_format} not found (Debian: clang-format)", file=sys.stderr)
        return 2
    failures = check_sizes(root) + check_format(root, clang_format) + check_python(root)
    print("lint: ok" if failures == 0 else f"lint: {failures} problems")
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
