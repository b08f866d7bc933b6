#!/usr/bin/env python3
"""The bench table's Blender row: whole-process wall time of one frame of the bench scene,
ryanrender against Blender Cycles rendering the same scene from a .blend (1280x720, same
spp, direct light only, same thread count), median of interleaved pairs.

The .blend is made once from the glTF by bench/blender_scene.py (inside Blender); the timed
Blender run is `blender -b SCENE.blend -o OUT -f 1`, the timed ryanrender run the CLI on the
glTF with EXR output. Without `blender` on PATH it says so and exits 0.
Usage: bench/run_blender.py --build build/release [--spp 4] [--threads 2] [--pairs 3]
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def blender_env(blender):
    """The environment for Blender: its own directory first on PATH. Debian's Blender embeds
    the system's Python and takes its home from the first `python3` on PATH, so under a
    pyenv or venv interpreter (whose bin directory comes first) it would miss the system's
    numpy, which its glTF importer needs."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([os.path.dirname(os.path.realpath(blender)), env.get("PATH", "")])
    env.pop("PYTHONHOME", None)
    return env


def timed(cmd, env=None):
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        out = (r.stderr or r.stdout)[-2000:]
        sys.exit(f"run_blender: {' '.join(cmd)} failed ({r.returncode}):\n{out}")
    return time.monotonic() - t0


def compare(build, spp=4, threads=2, pairs=3):
    """(ryanrender median wall s, Cycles median wall s, median ratio Cycles / ryanrender), or
    None without `blender` on PATH."""
    blender = shutil.which("blender")
    if not blender:
        return None
    cli = os.path.join(build, "ryanrender")
    scene = os.path.join(build, "bench", "bench_scene.glb")
    if not os.path.exists(scene):
        sys.exit(f"run_blender: {scene} not found; run bench/run_bench.py first")
    here = os.path.dirname(os.path.abspath(__file__))
    with tempfile.TemporaryDirectory() as tmp:
        blend = os.path.join(tmp, "bench.blend")
        env = blender_env(blender)
        timed([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
               os.path.join(here, "blender_scene.py"), "--", os.path.abspath(scene), blend,
               str(spp), str(threads)], env)
        ours = [cli, scene, "-o", tmp, "--resolution", "1280x720", "--spp", str(spp),
                "--threads", str(threads), "--format", "exr", "--quiet"]
        cycles = [blender, "-b", blend, "-o", os.path.join(tmp, "cycles_#"), "-f", "1"]
        walls = [(timed(ours), timed(cycles, env)) for _ in range(pairs)]
    return (statistics.median(a for a, _ in walls), statistics.median(b for _, b in walls),
            statistics.median(b / a for a, b in walls))


def main():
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
          f"{args.pairs} pairs: ryanrender {r[0]:.2f} s, Cycles {r[1]:.2f} s (medians); "
          f"ryanrender {r[2]:.1f}x faster (goal >= 8x)")


if __name__ == "__main__":
    main()
