#!/usr/bin/env python3
"""The Blender add-on's tests (docs/blender.md), run by ctest (tests/blender/).

    blender_test.py CASE --cli RYANRENDER --source SOURCE_DIR --work WORK_DIR

CASE ``shot-writer`` runs the plain-Python unit tests (test_shot.py) with pytest. Every
other case (export, render, lackey-view, roundtrip, zip-install, light-units) runs
cases.py inside a headless Blender (``blender -b --factory-startup``) with the add-on
installed the way docs/blender.md says: the checkout's tools/blender/ryanrender_blender
linked into the add-ons folder of a scripts path (BLENDER_USER_SCRIPTS), or, for
zip-install, the zip of make_zip.py installed by Blender into an empty one. Exit 0 pass,
1 fail, 77 skip (ctest's SKIP_RETURN_CODE): pytest or blender is not installed.
"""

import argparse
import importlib.util
import os
import shutil
import subprocess
import sys

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))


def fresh(path: str) -> str:
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def run_pytest(args: argparse.Namespace) -> int:
    if importlib.util.find_spec("pytest") is None:
        print("SKIPPED: pytest is not installed (Debian: apt-get install python3-pytest; "
              "tools/install-deps.sh installs it)")
        return SKIP
    env = dict(os.environ, RYAN_CLI=args.cli,
               PYTHONPATH=os.path.join(args.source, "tools", "blender"))
    cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
           "--basetemp", fresh(os.path.join(args.work, "shot-writer")),
           os.path.join(HERE, "test_shot.py")]
    print("+", " ".join(cmd), flush=True)
    return subprocess.call(cmd, env=env)


def blender_path() -> str:
    """PATH for Blender. Its embedded Python takes its prefix from the first python3 on
    PATH; a pyenv or venv interpreter running this script puts its own folder first, and
    Blender would then lose the system's site-packages (numpy, which its glTF exporter
    needs). So that folder is left out unless it is the system's."""
    own = os.path.dirname(sys.executable)
    keep = [p for p in os.environ.get("PATH", "").split(os.pathsep)
            if p and (os.path.realpath(p) != os.path.realpath(own) or own in ("/usr/bin", "/bin"))]
    return os.pathsep.join(keep)


def run_blender(args: argparse.Namespace) -> int:
    blender = os.environ.get("RYAN_BLENDER") or shutil.which("blender")
    if not blender:
        print("SKIPPED: blender is not installed (Debian: apt-get install blender "
              "python3-numpy; tools/install-deps.sh installs them)")
        return SKIP
    work = fresh(os.path.join(args.work, args.case))
    addons = os.path.join(work, "scripts", "addons")
    os.makedirs(addons)
    if args.case == "zip-install":  # the zip of ./dev blender-addon, installed by Blender
        r = subprocess.call([sys.executable, os.path.join(args.source, "tools", "blender",
                                                          "make_zip.py"),
                             os.path.join(work, "ryanrender_blender.zip")])
        if r != 0:
            return 1
    else:
        os.symlink(os.path.join(args.source, "tools", "blender", "ryanrender_blender"),
                   os.path.join(addons, "ryanrender_blender"))
    env = dict(os.environ, BLENDER_USER_SCRIPTS=os.path.join(work, "scripts"),
               PATH=blender_path())
    cmd = [blender, "-b", "--factory-startup", "-noaudio", "--python-exit-code", "1",
           "--python", os.path.join(HERE, "cases.py"), "--",
           args.case, "--cli", args.cli, "--source", args.source, "--work", work]
    print("+", " ".join(cmd), flush=True)
    try:
        return subprocess.call(cmd, env=env, timeout=600)
    except subprocess.TimeoutExpired:
        print("FAILED: blender did not finish in 600 s")
        return 1


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("case")
    p.add_argument("--cli", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    args = p.parse_args()
    args.cli = os.path.abspath(args.cli)
    os.makedirs(args.work, exist_ok=True)
    return run_pytest(args) if args.case == "shot-writer" else run_blender(args)


if __name__ == "__main__":
    sys.exit(main())
