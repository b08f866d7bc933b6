#!/usr/bin/env python3
"""Prints ryanrender's speed figures on the procedural benchmark scene.

Generates the scene with tools/make_bench_scene (200 spheres of 100x50 quads on a plane,
about 2 M triangles, two lights), then in one run:
  * the CLI at 1280x720, 4 spp, with 1 and 2 threads: BVH build ms, trace+shade seconds per
    frame, Mrays/s, whole-frame wall time and peak RSS (from --stats);
  * bench_trace (Google Benchmark) on the same scene: bare-Embree primary and shadow Mrays/s
    (the baseline: the very same rays, no shading) and the renderer / baseline ratio, best of
    interleaved rounds.
Speed is measured here, never asserted in a test. Usage: bench/run_bench.py --build build/release
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

WIDTH, HEIGHT, SPP = 1280, 720, 4


def run(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"run_bench: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--build", default="build/release", help="CMake build folder (release)")
    ap.add_argument("--skip-google-benchmark", action="store_true",
                    help="only the CLI figures (faster)")
    args = ap.parse_args()
    build = args.build
    cli = os.path.join(build, "ryanrender")
    gen = os.path.join(build, "tools", "make_bench_scene")
    bench = os.path.join(build, "bench", "bench_trace")
    scene = os.path.join(build, "bench", "bench_scene.glb")
    for exe in (cli, gen):
        if not os.path.exists(exe):
            sys.exit(f"run_bench: {exe} not found; build the release preset first")
    if not os.path.exists(scene):
        os.makedirs(os.path.dirname(scene), exist_ok=True)
        run([gen, scene])

    print(f"ryanrender benchmark: {scene}, {WIDTH}x{HEIGHT}, {SPP} spp, {os.cpu_count()} cores")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for threads in (1, 2):
            stats = os.path.join(tmp, f"stats{threads}.json")
            t0 = time.monotonic()
            run([cli, scene, "-o", tmp, "--resolution", f"{WIDTH}x{HEIGHT}", "--spp", str(SPP),
                 "--threads", str(threads), "--format", "exr", "--stats", stats, "--quiet"])
            wall = time.monotonic() - t0
            with open(stats) as f:
                s = json.load(f)
            fr = s["frames"][0]
            rows.append((threads, s, fr, wall))
    tri = rows[0][1]["triangles"]
    print(f"\nCLI (whole job: load, BVH, trace+shade, write):  {tri} triangles")
    print(f"{'threads':>8} {'BVH ms':>8} {'trace+shade s':>14} {'Mrays/s':>8} "
          f"{'primary':>10} {'shadow':>10} {'job wall s':>10} {'peak RSS MiB':>12}")
    for threads, s, fr, wall in rows:
        print(f"{threads:>8} {s['bvh_build_ms']:>8.0f} {fr['render_seconds']:>14.3f} "
              f"{fr['mrays_per_second']:>8.1f} {fr['primary_rays']:>10} {fr['shadow_rays']:>10} "
              f"{wall:>10.2f} {fr['peak_rss_bytes'] / 2**20:>12.0f}")

    if args.skip_google_benchmark or not os.path.exists(bench):
        return
    env = dict(os.environ, RYAN_BENCH_SCENE=os.path.abspath(scene))
    out = os.path.join(os.path.dirname(scene), "bench_trace.json")
    run([bench, "--benchmark_filter=BM_BaselineSplit|BM_Ratio", f"--benchmark_out={out}",
         "--benchmark_out_format=json"], env=env)
    with open(out) as f:
        report = json.load(f)
    print("\nbench_trace (same scene, same camera rays and shadow rays):")
    print(f"{'threads':>8} {'baseline primary Mrays/s':>25} {'baseline shadow Mrays/s':>24} "
          f"{'renderer s':>11} {'baseline s':>11} {'ratio':>6}")
    split = {}
    ratio = {}
    for b in report["benchmarks"]:
        threads = int(b["name"].split("/")[1])
        if b["name"].startswith("BM_BaselineSplit"):
            split[threads] = b
        elif b["name"].startswith("BM_Ratio"):
            ratio[threads] = b
    for threads in sorted(ratio):
        sp = split.get(threads, {})
        rb = ratio[threads]
        print(f"{threads:>8} {sp.get('primary_Mrays/s', 0):>25.1f} "
              f"{sp.get('shadow_Mrays/s', 0):>24.1f} "
              f"{rb['render_s']:>11.3f} {rb['baseline_s']:>11.3f} {rb['ratio']:>6.2f}")
    print("\ntargets: ratio >= 0.8; trace+shade <= 0.5 s with 2 threads")


if __name__ == "__main__":
    main()
