#!/usr/bin/env python3
"""`cmake --install` into a temporary prefix and check what lands there (README "Install").

    install_test.py --build BUILD_DIR --source SOURCE_DIR --work WORK_DIR --man yes|no

Exit 0 pass, 1 fail, 77 skip (ctest's SKIP_RETURN_CODE): without help2man the build has no
man page, so the install is not the documented one.
"""

import argparse
import glob
import os
import shutil
import subprocess
import sys

SKIP = 77


def check(cond, what):
    if not cond:
        raise AssertionError(what)


def run(cmd):
    print("+", " ".join(cmd), flush=True)
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=120)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    p.add_argument("--man", choices=["yes", "no"], required=True)
    a = p.parse_args()
    if a.man == "no":
        print("SKIP: help2man was not found when the build was configured, so there is no man page "
              "(tools/install-deps.sh installs help2man)")
        return SKIP
    prefix = os.path.join(a.work, "prefix")
    shutil.rmtree(prefix, ignore_errors=True)
    try:
        r = run(["cmake", "--install", a.build, "--prefix", prefix])
        check(r.returncode == 0, f"cmake --install failed:\n{r.stdout}")

        binary = os.path.join(prefix, "bin", "ryanrender")
        check(os.access(binary, os.X_OK), f"{binary}: not an executable")
        r = run([binary, "--version"])
        check(r.returncode == 0 and r.stdout.startswith("ryanrender "), f"--version:\n{r.stdout}")

        # The OpenImageIO module the binary loads for a PNG (src/io/oiio_module.h), in
        # LIBDIR/ryanrender/ (lib, lib64 or lib/<multiarch> by GNUInstallDirs).
        modules = glob.glob(os.path.join(prefix, "lib*", "**", "ryanrender", "libryan_oiio.so"),
                            recursive=True)
        check(len(modules) == 1, f"expected one libryan_oiio.so under {prefix}, found {modules}")

        man = os.path.join(prefix, "share", "man", "man1", "ryanrender.1")
        check(os.path.isfile(man), f"no man page {man}")
        with open(man) as f:
            page = f.read()
        # help2man's page of this binary: every option of --help, and our extra sections.
        check(page.startswith(".\\\" DO NOT MODIFY THIS FILE!") and ".TH RYANRENDER \"1\"" in page,
              "not a help2man man page")
        help_text = run([binary, "--help"]).stdout
        for option in ("--output", "--frames", "--skip-existing", "--stats", "--view"):
            check(option in help_text, f"--help lacks {option}")
            check(option.replace("-", "\\-") in page, f"the man page lacks {option}")
        for section in ("EXIT STATUS", "FILES", "SEE ALSO"):
            check(f".SH \"{section}\"" in page or f".SH {section}" in page,
                  f"the man page lacks {section}")
        # FILES names the configured prefix's folders (CMAKE_INSTALL_PREFIX, not --prefix).
        check("/share/doc/ryanrender/docs" in page and "/share/ryanrender/farm" in page,
              "the man page's FILES should name the installed docs and farm templates")
        if shutil.which("man"):
            r = run(["man", "-l", "-P", "cat", man])
            check(r.returncode == 0 and "RYANRENDER(1)" in r.stdout,
                  f"man cannot show it:\n{r.stdout[-2000:]}")

        doc = os.path.join(prefix, "share", "doc", "ryanrender")
        for name in ("README.md", "LICENSE"):
            check(os.path.isfile(os.path.join(doc, name)), f"no {name} in {doc}")
        with open(os.path.join(doc, "LICENSE")) as f:
            check("Apache License" in f.read(), "LICENSE is not the Apache License")
        docs = sorted(n for n in os.listdir(os.path.join(a.source, "docs")) if n.endswith(".md"))
        installed = sorted(os.listdir(os.path.join(doc, "docs")))
        check(installed == docs, f"docs installed {installed}, the source has {docs}")

        farm = os.path.join(prefix, "share", "ryanrender", "farm")
        check(os.path.isfile(os.path.join(farm, "ryanrender.openjd.yaml")), "no OpenJD template")
        check(os.access(os.path.join(farm, "ryanrender.slurm.sh"), os.X_OK),
              "the Slurm script is not executable")
        for name in ("ryanrender.openjd.yaml", "ryanrender.slurm.sh"):
            source = os.path.join(a.source, "tools", "farm", name)
            with open(os.path.join(farm, name)) as f, open(source) as g:
                check(f.read() == g.read(), f"{name} differs from tools/farm/{name}")
    except AssertionError as e:
        print(f"FAIL: {e}")
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
