#!/usr/bin/env python3
"""Packs the Blender add-on (tools/blender/ryanrender_blender) into a zip that Blender's
Preferences > Add-ons > Install... takes (docs/blender.md):

    python3 tools/blender/make_zip.py [OUT.zip]      (default: build/ryanrender_blender.zip)

The zip holds the package folder ryanrender_blender/ with its .py files only.
"""

import os
import sys
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
PACKAGE = "ryanrender_blender"


def main() -> int:
    source = os.path.dirname(os.path.dirname(HERE))
    out = os.path.abspath(sys.argv[1] if len(sys.argv) > 1
                          else os.path.join(source, "build", PACKAGE + ".zip"))
    os.makedirs(os.path.dirname(out), exist_ok=True)
    folder = os.path.join(HERE, PACKAGE)
    names = sorted(n for n in os.listdir(folder) if n.endswith(".py"))
    tmp = out + ".tmp"
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for name in names:
            z.write(os.path.join(folder, name), f"{PACKAGE}/{name}")
    os.replace(tmp, out)
    print(f"{out}: {len(names)} files ({', '.join(names)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
