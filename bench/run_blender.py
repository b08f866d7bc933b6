#!/usr/bin/env python3
"""The bench table's Blender row: whole-process wall time of one frame of the bench scene,
ryanrender against Blender Cycles rendering the same picture from a .blend (1280x720, same
spp, direct light only, same thread count, no denoising), median of interleaved pairs.

The .blend is made once from the glTF by bench/blender_scene.py (inside Blender): the glTF's
camera, its lights converted as Blender's glTF importer does (the units ryanrender reads them
in), a black world. ryanrender renders the glTF through a shot with `render.ambient: 0`
(CYCLES_SHOT), so neither adds light the other has not. The timed runs are
`blender -b SCENE.blend -o OUT -f 1` and the CLI with --stats, both writing a linear EXR; the
mean luminance of the two EXRs (oiiotool --stats) checks that the picture is the same, and
each program's own account of its time (ryanrender's --stats stages, the time stamps of
Cycles' progress lines) says where the wall time goes.

Blender imports the bench glTF's 200 spheres as instances of its four meshes (Cycles builds a
BVH per mesh and one over the instances); ryanrender flattens them into one BVH of 1.96 M
triangles. Without `blender` on PATH it says so and exits 0.
Usage: bench/run_blender.py --build build/release [--spp 4] [--threads 2] [--pairs 3]
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field

WIDTH, HEIGHT = 1280, 720
CYCLES_SHOT = """scene: bench_scene.glb
shot: cycles
camera: {node: BenchCam}
render:
  ambient: 0
"""
# Rec. 709 / sRGB primaries: the luminance of linear RGB.
LUMINANCE_WEIGHTS = (0.2126, 0.7152, 0.0722)


@dataclass
class CyclesPhases:
    """Where `blender -b SCENE.blend -f 1` spends a frame, from its progress lines (seconds
    since the render job started; `total` is Blender's closing `Time:` line)."""

    sync: float = 0.0          # depsgraph and object sync, up to "Initializing"
    scene_update: float = 0.0  # "Updating Scene" ... the first sample: shaders, BVH, device
    shaders: float = 0.0       # of which the shader compile ("Updating Shaders")
    bvh: float = 0.0           # of which the mesh and scene BVH builds
    render: float = 0.0        # the first "Sample" line to "Finished"
    save: float = 0.0          # the closing line's "(Saving: ...)"
    total: float = 0.0


@dataclass
class Comparison:
    """One bench-scene frame, ryanrender against Cycles over interleaved pairs."""

    ours_wall: float                   # the median run's wall seconds
    cycles_wall: float
    ratio: float                       # median over pairs of Cycles wall / ryanrender wall
    luminance_ratio: float | None      # ryanrender / Cycles mean luminance; None: no oiiotool
    ours_stages: dict[str, float] = field(default_factory=dict)
    cycles: CyclesPhases = field(default_factory=CyclesPhases)
    import_note: str = ""


def blender_env(blender: str) -> dict[str, str]:
    """The environment for Blender: its own directory first on PATH. Debian's Blender embeds
    the system's Python and takes its home from the first `python3` on PATH, so under a
    pyenv or venv interpreter (whose bin directory comes first) it would miss the system's
    numpy, which its glTF importer needs."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([os.path.dirname(os.path.realpath(blender)), env.get("PATH", "")])
    env.pop("PYTHONHOME", None)
    return env


def clock_seconds(text: str) -> float:
    """Blender's clock, "MM:SS.ss" or "HH:MM:SS.ss", in seconds."""
    seconds = 0.0
    for part in text.strip().split(":"):
        seconds = seconds * 60 + float(part)
    return seconds


_PROGRESS = re.compile(r"^Fra:\d+ .*?\| Time:([\d:.]+) \|(.*)$")
_CLOSING = re.compile(r"^\s*Time: ([\d:.]+)(?: \(Saving: ([\d:.]+)\))?")


def parse_cycles_log(stdout: str) -> CyclesPhases:
    """The phases of one frame from Blender's stdout (its progress lines, "Fra:1 Mem:... |
    Time:00:01.59 | ... | Scene, ViewLayer | Updating Shaders")."""
    stamps: list[tuple[float, str]] = []
    phases = CyclesPhases()
    for line in stdout.splitlines():
        m = _PROGRESS.match(line)
        if m:
            stamps.append((clock_seconds(m.group(1)), m.group(2)))
            continue
        m = _CLOSING.match(line)
        if m:
            phases.total = clock_seconds(m.group(1))
            phases.save = clock_seconds(m.group(2)) if m.group(2) else 0.0

    def first(pred, start: int = 0) -> int | None:
        return next((i for i in range(start, len(stamps)) if pred(stamps[i][1])), None)

    init = first(lambda s: "Initializing" in s)
    update = first(lambda s: "Updating Scene" in s)
    sample = first(lambda s: re.search(r"\bSample \d+/", s) is not None)
    finished = first(lambda s: "Finished" in s)
    shaders = first(lambda s: "Updating Shaders" in s)
    bvh = first(lambda s: "BVH" in s)
    if init is not None:
        phases.sync = stamps[init][0]
    if update is not None and sample is not None:
        phases.scene_update = stamps[sample][0] - stamps[update][0]
    if sample is not None and finished is not None:
        phases.render = stamps[finished][0] - stamps[sample][0]
    if shaders is not None and shaders + 1 < len(stamps):
        phases.shaders = stamps[shaders + 1][0] - stamps[shaders][0]
    if bvh is not None:
        after = first(lambda s: "BVH" not in s, bvh)
        if after is not None:
            phases.bvh = stamps[after][0] - stamps[bvh][0]
    return phases


def parse_oiio_stats(text: str) -> list[float]:
    """The per-channel means in `oiiotool --stats` output ("Stats Avg: 0.2 0.19 0.18 1.0")."""
    for line in text.splitlines():
        if line.strip().startswith("Stats Avg:"):
            values = line.split(":", 1)[1].split("(")[0].split()
            return [float(v) for v in values]
    raise ValueError("no 'Stats Avg' line in oiiotool's output")


def mean_luminance(channel_means: list[float]) -> float:
    """Mean luminance of a linear RGB(A) image from its channel means (luminance is linear)."""
    if len(channel_means) < 3:
        raise ValueError(f"need R, G, B means, got {len(channel_means)} channels")
    return sum(w * c for w, c in zip(LUMINANCE_WEIGHTS, channel_means))


def exr_luminance(oiiotool: str, path: str) -> float:
    r = subprocess.run([oiiotool, "-v", "--stats", path], capture_output=True, text=True,
                       check=True)
    return mean_luminance(parse_oiio_stats(r.stdout))


def timed(cmd: list[str], env: dict[str, str] | None = None) -> tuple[float, str]:
    """(wall seconds, stdout) of one run; exits with its output when it fails."""
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        out = (r.stderr or r.stdout)[-2000:]
        sys.exit(f"run_blender: {' '.join(cmd)} failed ({r.returncode}):\n{out}")
    return time.monotonic() - t0, r.stdout


def find_exr(folder: str) -> str:
    found = [os.path.join(root, f) for root, _, files in os.walk(folder)
             for f in files if f.endswith(".exr")]
    if len(found) != 1:
        sys.exit(f"run_blender: expected one EXR under {folder}, found {len(found)}")
    return found[0]


def ours_stages(stats: str) -> dict[str, float]:
    """ryanrender's --stats of one frame: the load and each stage, in seconds."""
    with open(stats) as f:
        job = json.load(f)
    return {"load": job.get("load_seconds", 0.0), **job["frames"][0].get("stages", {})}


def median_run(walls: list[float]) -> int:
    """The index of the median (the lower one of an even count) of `walls`."""
    return sorted(range(len(walls)), key=lambda i: walls[i])[(len(walls) - 1) // 2]


def make_blend(blender: str, env: dict[str, str], scene: str, blend: str, spp: int,
               threads: int) -> str:
    """The .blend of bench/blender_scene.py; returns what it says of the import."""
    here = os.path.dirname(os.path.abspath(__file__))
    _, made = timed([blender, "-b", "--factory-startup", "--python-exit-code", "1",
                     "--python", os.path.join(here, "blender_scene.py"), "--",
                     os.path.abspath(scene), blend, str(spp), str(threads)], env)
    return next((ln.split(": ", 1)[1] for ln in made.splitlines()
                 if ln.startswith("blender_scene: ")), "")


def compare(build: str, spp: int = 4, threads: int = 2, pairs: int = 3) -> Comparison | None:
    """ryanrender against Cycles on the bench scene, or None without `blender` on PATH. The
    walls are the median runs' (each program's breakdown is that run's), the ratio the
    median of the pairs' ratios."""
    blender = shutil.which("blender")
    if not blender:
        return None
    cli = os.path.join(build, "ryanrender")
    scene = os.path.join(build, "bench", "bench_scene.glb")
    if not os.path.exists(scene):
        sys.exit(f"run_blender: {scene} not found; run bench/run_bench.py first")
    shot = os.path.join(os.path.dirname(scene), "cycles.yaml")
    with open(shot, "w") as f:
        f.write(CYCLES_SHOT)
    env = blender_env(blender)
    with tempfile.TemporaryDirectory() as tmp:
        blend = os.path.join(tmp, "bench.blend")
        note = make_blend(blender, env, scene, blend, spp, threads)
        ours_out, cycles_out = os.path.join(tmp, "ours"), os.path.join(tmp, "cycles")
        stats = os.path.join(tmp, "stats.json")
        ours = [cli, shot, "-o", ours_out, "--resolution", f"{WIDTH}x{HEIGHT}", "--spp",
                str(spp), "--threads", str(threads), "--format", "exr", "--stats", stats,
                "--quiet"]
        cycles = [blender, "-b", blend, "-o", os.path.join(cycles_out, "cycles_#"), "-f", "1"]
        ours_walls, cycles_walls, stages, logs = [], [], [], []
        for _ in range(pairs):
            ours_walls.append(timed(ours)[0])
            stages.append(ours_stages(stats))
            wall, log = timed(cycles, env)
            cycles_walls.append(wall)
            logs.append(parse_cycles_log(log))
        oiiotool = shutil.which("oiiotool")
        lum = None
        if oiiotool:
            lum = (exr_luminance(oiiotool, find_exr(ours_out))
                   / exr_luminance(oiiotool, find_exr(cycles_out)))
    o, c = median_run(ours_walls), median_run(cycles_walls)
    return Comparison(ours_walls[o], cycles_walls[c],
                      statistics.median(b / a for a, b in zip(ours_walls, cycles_walls)), lum,
                      stages[o], logs[c], note)


def describe(c: Comparison) -> list[str]:
    """The lines printed under the table: the picture check and where each spends its time."""
    s = c.ours_stages
    rest = c.ours_wall - sum(s.values())
    lum = ("no oiiotool: picture not checked" if c.luminance_ratio is None else
           f"mean luminance ryanrender / Cycles {c.luminance_ratio:.3f} "
           f"({'within' if abs(c.luminance_ratio - 1) <= 0.1 else 'OUTSIDE'} 10 %)")
    p = c.cycles
    return [
        f"Cycles comparison (same picture): {lum}",
        f"  ryanrender {c.ours_wall:.2f} s wall: load {s.get('load', 0):.2f}, "
        f"bvh {s.get('bvh', 0):.2f}, render {s.get('render', 0):.2f}, "
        f"write {s.get('write', 0):.2f}, start-up + exit {rest:.2f} s (--stats)",
        f"  Cycles {c.cycles_wall:.2f} s wall: sync {p.sync:.2f}, scene update "
        f"{p.scene_update:.2f} (shaders {p.shaders:.2f}, BVH {p.bvh:.2f}), render "
        f"{p.render:.2f}, save {p.save:.2f}, Blender start-up + file read + exit "
        f"{c.cycles_wall - p.total:.2f} s (its progress lines)",
        f"  Blender: {c.import_note or 'glTF import'}: Cycles traces an instanced BVH "
        "(four sphere meshes), ryanrender one flattened BVH",
    ]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--spp", type=int, default=4)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--pairs", type=int, default=3)
    args = ap.parse_args()
    r = compare(args.build, args.spp, args.threads, args.pairs)
    if r is None:
        print("Blender Cycles comparison: skipped (no `blender` on PATH)")
        return
    print(f"one frame, whole process, {args.threads} threads, {args.spp} spp, "
          f"{args.pairs} pairs: ryanrender {r.ours_wall:.2f} s, Cycles {r.cycles_wall:.2f} s "
          f"(medians); ryanrender {r.ratio:.1f}x faster (goal >= 8x)")
    print("\n".join(describe(r)))


if __name__ == "__main__":
    main()
