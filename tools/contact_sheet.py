#!/usr/bin/env python3
"""Contact sheet and MP4 preview of a folder of rendered frames (docs/preview.md).

    tools/contact_sheet.py FRAMES_DIR OUT.png [--columns N] [--width W] [--labels]
    tools/contact_sheet.py FRAMES_DIR --mp4 OUT.mp4 [--fps 24]

The contact sheet tiles the PNG frames in frame order (the number in the file name, so
shot.2.png comes before shot.10.png), row by row, with OpenImageIO's `oiiotool --mosaic`;
the MP4 (H.264, BT.709) is made by `ffmpeg` (`apt-get install ffmpeg`; tools/install-deps.sh
installs it, and the DejaVu font --labels uses).

Exit codes as ryanrender's: 0 done, 2 bad input (no frames, a missing tool, bad options),
1 a tool failed.
"""

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile


class InputError(Exception):
    pass


def frame_number(name):
    """The last run of digits in the file name: shot.0012.png -> 12."""
    digits = re.findall(r"\d+", os.path.splitext(name)[0])
    return int(digits[-1]) if digits else None


def find_frames(folder, prefix):
    if not os.path.isdir(folder):
        raise InputError(f"{folder}: not a folder")
    frames = []
    for name in os.listdir(folder):
        # Hidden names are ryanrender's temporaries (.NAME.tmp-PID-RANDOM), never frames.
        if name.startswith(".") or not name.lower().endswith(".png"):
            continue
        if prefix and not name.startswith(prefix):
            continue
        n = frame_number(name)
        if n is not None:
            frames.append((n, name))
    if not frames:
        starting = f" starting '{prefix}'" if prefix else ""
        raise InputError(f"{folder}: no numbered PNG frames{starting}")
    frames.sort()
    return [os.path.join(folder, name) for _, name in frames]


def need_tool(name, hint):
    path = shutil.which(name)
    if not path:
        raise InputError(f"{name} not found: {hint}")
    return path


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{os.path.basename(cmd[0])} failed ({done.returncode}):\n"
                           f"{done.stdout.strip()}")
    return done.stdout


def image_info(oiiotool, paths):
    """(width, height, channels) of each image, from one `oiiotool --info` call."""
    # "f.png :   64 x   36, 4 channel, uint8 png", one line per file
    found = re.findall(r":\s*(\d+)\s*x\s*(\d+),\s*(\d+) channel", run([oiiotool, "--info", *paths]))
    if len(found) != len(paths):
        raise RuntimeError(f"cannot read the size of every frame in {os.path.dirname(paths[0])}")
    return [tuple(int(v) for v in f) for f in found]


# OpenImageIO's default font (Droid Sans) is not packaged by Debian: name DejaVu Sans, from
# fonts-dejavu-core (tools/install-deps.sh installs it); OpenImageIO finds it under
# /usr/share/fonts by name.
LABEL_FONT = "DejaVuSans"


def contact_sheet(frames, out, columns, width, labels):
    oiiotool = need_tool("oiiotool", "install openimageio-tools (tools/install-deps.sh)")
    info = image_info(oiiotool, frames)
    w, h, _ = info[0]
    tile_w = width or w
    tile_h = max(1, round(tile_w * h / w))
    columns = min(columns, len(frames))
    rows = math.ceil(len(frames) / columns)
    cmd = [oiiotool]
    for path, (_, _, channels) in zip(frames, info):
        # --mosaic needs one channel count: opaque RGB frames (ryanrender's default PNG) get an
        # alpha of 1 beside the RGBA ones and the transparent filler tiles.
        cmd += [path] + (["--ch", "R,G,B,A=1.0"] if channels == 3 else [])
    # --mosaic wants exactly columns x rows images: fill the last row with transparent tiles.
    for _ in range(columns * rows - len(frames)):
        cmd += ["--pattern", "constant:color=0,0,0,0", f"{tile_w}x{tile_h}", "4"]
    cmd += [f"--mosaic:fit={tile_w}x{tile_h}", f"{columns}x{rows}"]
    if labels:
        size = max(8, tile_h // 8)
        for i, path in enumerate(frames):
            x = (i % columns) * tile_w + 2
            y = (i // columns) * tile_h + size + 1
            cmd += [f"--text:x={x}:y={y}:size={size}:font={LABEL_FONT}:color=1,1,1,1",
                    str(frame_number(os.path.basename(path)))]
    # Written to a temporary and renamed, as ryanrender writes frames.
    tmp = os.path.join(os.path.dirname(os.path.abspath(out)),
                       f".{os.path.basename(out)}.tmp-{os.getpid()}.png")
    try:
        run(cmd + ["-d", "uint8", "-o", tmp])
        os.replace(tmp, out)
    except RuntimeError as e:
        if labels and "font" in str(e):
            raise InputError(f"--labels needs the font {LABEL_FONT} (apt-get install "
                             "fonts-dejavu-core; tools/install-deps.sh installs it)")
        raise
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return columns * tile_w, rows * tile_h


# The PNG frames are sRGB (BT.709 primaries). Converted to video with the BT.709 matrix in
# limited ("tv") range and tagged so: untagged, players guess BT.709 for HD while ffmpeg's
# default matrix is BT.601, which shifts colours ((204, 51, 26) played back as (217, 64, 22)).
# yuv420p plays everywhere but needs an even width and height; accurate rounding keeps a flat
# colour within a code of itself.
MP4_FILTER = ("scale=trunc(iw/2)*2:trunc(ih/2)*2:out_color_matrix=bt709:out_range=tv"
              ":flags=accurate_rnd+full_chroma_int,format=yuv420p")
MP4_COLOUR_TAGS = ["-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "bt709",
                   "-color_range", "tv"]


def mp4(frames, out, fps):
    ffmpeg = need_tool("ffmpeg", "the MP4 preview is optional; apt-get install ffmpeg")
    # ffmpeg's image2 reader wants consecutive numbers: link the frames as 000000.png, ...
    # so a stepped or partial sequence works too.
    with tempfile.TemporaryDirectory(prefix="ryan-mp4-") as tmp:
        for i, path in enumerate(frames):
            os.symlink(os.path.abspath(path), os.path.join(tmp, f"{i:06d}.png"))
        run([ffmpeg, "-y", "-loglevel", "error", "-framerate", str(fps), "-i",
             os.path.join(tmp, "%06d.png"),
             "-vf", MP4_FILTER, *MP4_COLOUR_TAGS, "-c:v", "libx264", out])


def main(argv):
    p = argparse.ArgumentParser(
        description="Contact sheet (oiiotool) and MP4 preview (ffmpeg) of a frames folder")
    p.add_argument("frames_dir", help="folder of PNG frames (ryanrender -o DIR)")
    p.add_argument("out", nargs="?", help="contact sheet to write (PNG)")
    p.add_argument("--columns", type=int, default=6, help="tiles per row (default 6)")
    p.add_argument("--width", type=int, default=0,
                   help="tile width in pixels (default: the frames' width)")
    p.add_argument("--labels", action="store_true",
                   help="print the frame number on each tile (needs a font)")
    p.add_argument("--prefix", default="",
                   help="only frames whose name starts so, e.g. the shot name")
    p.add_argument("--mp4", help="also write an MP4 preview with ffmpeg")
    p.add_argument("--fps", type=float, default=24, help="MP4 frame rate (default 24)")
    try:
        a = p.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    try:
        if not a.out and not a.mp4:
            raise InputError("nothing to do: give OUT.png, --mp4 OUT.mp4 or both")
        if a.columns < 1 or a.width < 0 or a.fps <= 0:
            raise InputError("--columns and --fps must be positive, --width not negative")
        frames = find_frames(a.frames_dir, a.prefix)
        if a.out:
            w, h = contact_sheet(frames, a.out, a.columns, a.width, a.labels)
            print(f"{a.out}: {len(frames)} frames, {w}x{h}")
        if a.mp4:
            mp4(frames, a.mp4, a.fps)
            print(f"{a.mp4}: {len(frames)} frames at {a.fps:g} fps")
        return 0
    except InputError as e:
        print(f"contact_sheet: error: {e}", file=sys.stderr)
        return 2
    except (RuntimeError, OSError) as e:
        print(f"contact_sheet: error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
