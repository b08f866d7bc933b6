#!/usr/bin/env python3
"""Prints ryanrender's speed figures on the procedural benchmark scene.

Generates the scene with tools/make_bench_scene (200 spheres of 100x50 quads on a plane,
about 2 M triangles, two lights) and two shots of it (linear; two centre-of-interest
lackeys), then in one run:
  * the CLI at 1280x720, 4 spp, with 1 and 2 threads: BVH build ms, trace+shade seconds per
    frame, Mrays/s, whole-frame wall time and peak RSS (from --stats);
  * bench_trace (Google Benchmark) on the same scene: bare-Embree primary and shadow Mrays/s
    (the baseline: the very same rays, no shading) and the renderer / baseline ratio, best of
    interleaved rounds;
  * the CLI on the two-lackey shot (the deformed BVH of a single frame), bench_memory (one
    MEDIUM BVH + the mesh buffers: the memory reference), bench_deform (vertex x lackey per
    CPU-second), and Blender Cycles on the same scene when `blender` is on PATH
    (bench/run_blender.py);
and last the issue's table of figures against their goals.
Speed is measured here, never asserted in a test. Usage: bench/run_bench.py --build build/release
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_blender  # noqa: E402

WIDTH, HEIGHT, SPP = 1280, 720, 4
LACKEYS_SHOT = """scene: bench_scene.glb
shot: lackeys2
camera: {node: BenchCam}
lackeys:
  - name: left
    eye: [-6, 6, 12]
    target: [-5, 0, 0]
    weights:
      centre_of_interest: {point: [-5, 0.4, 0], inner: 2, outer: 6, falloff: smooth}
  - name: right
    eye: [6, 9, 10]
    target: [5, 0, 0]
    weights:
      centre_of_interest: {point: [5, 0.4, 0], inner: 2, outer: 6, falloff: smooth}
"""


def run(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"run_bench: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
    return r


def cli_frame(cli, input_file, tmp, threads, name):
    """One frame with --stats: (the job's stats, the frame's, whole-process wall seconds)."""
    stats = os.path.join(tmp, f"{name}.json")
    t0 = time.monotonic()
    run([cli, input_file, "-o", tmp, "--resolution", f"{WIDTH}x{HEIGHT}", "--spp", str(SPP),
         "--threads", str(threads), "--format", "exr", "--stats", stats, "--quiet"])
    wall = time.monotonic() - t0
    with open(stats) as f:
        s = json.load(f)
    return s, s["frames"][0], wall


def google_json(exe, args, env=None):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        run([exe] + args + [f"--benchmark_out={out.name}", "--benchmark_out_format=json"], env=env)
        with open(out.name) as f:
            return json.load(f)["benchmarks"]


def print_table(rows):
    print("\nthe issue's table (this run):")
    print(f"{'figure':<58} {'now':>22} {'goal':>16}")
    for figure, now, goal in rows:
        print(f"{figure:<58} {now:>22} {goal:>16}")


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
            s, fr, wall = cli_frame(cli, scene, tmp, threads, f"linear{threads}")
            rows.append((threads, s, fr, wall))
        shot = os.path.join(os.path.dirname(scene), "lackeys2.yaml")
        with open(shot, "w") as f:
            f.write(LACKEYS_SHOT)
        ls, lfr, lwall = cli_frame(cli, shot, tmp, 2, "lackeys2")
    tri = rows[0][1]["triangles"]
    print(f"\nCLI (whole job: load, BVH, trace+shade, write):  {tri} triangles")
    print(f"{'threads':>8} {'BVH ms':>8} {'trace+shade s':>14} {'Mrays/s':>8} "
          f"{'primary':>10} {'shadow':>10} {'job wall s':>10} {'peak RSS MiB':>12}")
    for threads, s, fr, wall in rows:
        print(f"{threads:>8} {s['bvh_build_ms']:>8.0f} {fr['render_seconds']:>14.3f} "
              f"{fr['mrays_per_second']:>8.1f} {fr['primary_rays']:>10} {fr['shadow_rays']:>10} "
              f"{wall:>10.2f} {fr['peak_rss_bytes'] / 2**20:>12.0f}")
    print(f"two lackeys, 2 threads: undeformed BVH {ls['bvh_build_ms']:.0f} ms, deformed BVH "
          f"{lfr['deformed_bvh_ms']:.0f} ms, trace+shade {lfr['render_seconds']:.3f} s, job wall "
          f"{lwall:.2f} s, peak RSS {lfr['peak_rss_bytes'] / 2**20:.0f} MiB")

    table = []
    memory = os.path.join(build, "bench", "bench_memory")
    if os.path.exists(memory):
        ref = json.loads(run([memory, scene]).stdout)
        ref_bytes = ref["mesh_bytes"] + ref["bvh_bytes"]
        print(f"\nmemory reference (bench_memory): mesh buffers "
              f"{ref['mesh_bytes'] / 2**20:.0f} MiB "
              f"+ one MEDIUM BVH {ref['bvh_bytes'] / 2**20:.0f} MiB")
        table.append(("peak RSS per triangle vs one MEDIUM BVH + mesh buffers",
                      f"{rows[1][2]['peak_rss_bytes'] / ref_bytes:.2f}x / "
                      f"{lfr['peak_rss_bytes'] / ref_bytes:.2f}x", "<= 2.0x / 2.8x"))
    table.append(("second (deformed) BVH, single-frame non-linear shot",
                  f"{lfr['deformed_bvh_ms']:.0f} vs {ls['bvh_build_ms']:.0f} ms",
                  "<= undeformed"))
    deform = os.path.join(build, "bench", "bench_deform")
    if os.path.exists(deform):
        for b in google_json(deform, ["--benchmark_filter=BM_DeformLinear/1$"]):
            table.append(("deformation, vertex x lackey per CPU-second",
                          f"{b['evals'] * 1e-6:.0f} M", ">= 150 M"))
    blender = run_blender.compare(build, SPP, 2)
    table.append(("whole-process wall per frame vs Blender Cycles 3.4",
                  f"{blender[2]:.1f}x faster" if blender else "no blender on PATH", ">= 8x"))
    table.append(("48-frame sequence, 2 threads vs 1, one core busy",
                  "bench/run_sequence.py --busy", "never slower"))

    if args.skip_google_benchmark or not os.path.exists(bench):
        print_table(table)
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
    if 2 in ratio:
        table.insert(0, ("primary + shadow rays/s vs raw Embree (2 threads, MEDIUM)",
                         f"{ratio[2]['ratio']:.2f}", ">= 0.85"))
    print_table(table)


if __name__ == "__main__":
    main()
