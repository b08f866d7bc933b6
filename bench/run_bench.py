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
    CPU-second), and Blender Cycles rendering the same picture when `blender` is on PATH
    (bench/run_blender.py: the mean luminance of both frames, and where each spends its time);
  * the animated 48-frame sequence, 1 and 2 threads with one core busy (bench/run_sequence.py);
and last the issue's table: every figure of this run against its goal, with the machine and
its load average. --quick: a 12-frame sequence, one Blender pair, no bench_sequence.
Speed is measured here, never asserted in a test.
Usage: bench/run_bench.py --build build/release [--quick]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_blender  # noqa: E402
import run_sequence  # noqa: E402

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
Row = tuple[str, str, str]
# The issue's rows, in its order; a row this run could not measure says why.
FIGURES = {
    "ratio": ("primary + shadow rays/s vs raw Embree (2 threads, MEDIUM)", ">= 0.85"),
    "cycles": ("whole-process wall per frame vs Blender Cycles 3.4", ">= 8x"),
    "deform": ("deformation, vertex x lackey per CPU-second", ">= 150 M"),
    "rss": ("peak RSS per triangle vs one MEDIUM BVH + mesh buffers", "<= 2.0x / 2.8x"),
    "bvh": ("second (deformed) BVH, single-frame non-linear shot", "<= undeformed"),
}


def run(cmd: list[str], env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"run_bench: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
    return r


def cli_frame(cli: str, input_file: str, tmp: str, threads: int,
              name: str) -> tuple[dict, dict, float]:
    """One frame with --stats: (the job's stats, the frame's, whole-process wall seconds)."""
    stats = os.path.join(tmp, f"{name}.json")
    t0 = time.monotonic()
    run([cli, input_file, "-o", tmp, "--resolution", f"{WIDTH}x{HEIGHT}", "--spp", str(SPP),
         "--threads", str(threads), "--format", "exr", "--stats", stats, "--quiet"])
    wall = time.monotonic() - t0
    with open(stats) as f:
        s = json.load(f)
    return s, s["frames"][0], wall


def google_json(exe: str, args: list[str], env: dict[str, str] | None = None) -> list[dict]:
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        run([exe] + args + [f"--benchmark_out={out.name}", "--benchmark_out_format=json"], env=env)
        with open(out.name) as f:
            return json.load(f)["benchmarks"]


def format_table(rows: list[Row]) -> list[str]:
    """The table's lines: figure, now, goal; the columns as wide as their widest cell."""
    header = ("figure", "now", "goal")
    widths = [max(len(r[i]) for r in [header] + rows) for i in range(3)]
    return [f"{r[0]:<{widths[0]}}  {r[1]:>{widths[1]}}  {r[2]:>{widths[2]}}"
            for r in [header] + rows]


def machine() -> str:
    """Where and under what load: "AMD EPYC, 2 cores, load average 1.2 1.1 0.9"."""
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            model = next((ln.split(":", 1)[1].strip() for ln in f
                          if ln.startswith("model name")), model)
    except OSError:
        pass
    load = " ".join(f"{x:.1f}" for x in os.getloadavg())
    return f"{model}, {os.cpu_count()} cores, load average {load}"


def issue_table(figures: dict[str, str], sequence: Row | None) -> list[Row]:
    """The issue's rows in its order, "not measured" where this run has no figure."""
    rows = [(name, figures.get(key, "not measured"), goal)
            for key, (name, goal) in FIGURES.items()]
    if sequence:
        rows.append(sequence)
    return rows


def cli_figures(cli: str, scene: str) -> tuple[list, dict, dict, float]:
    """The CLI at 1 and 2 threads on the linear scene and at 2 on the two-lackey shot."""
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
    return rows, ls, lfr, lwall


def trace_ratio(bench: str, scene: str) -> float | None:
    """bench_trace's renderer / bare-Embree ratio at 2 threads (prints both thread counts)."""
    env = dict(os.environ, RYAN_BENCH_SCENE=os.path.abspath(scene))
    out = os.path.join(os.path.dirname(scene), "bench_trace.json")
    run([bench, "--benchmark_filter=BM_BaselineSplit|BM_Ratio", f"--benchmark_out={out}",
         "--benchmark_out_format=json"], env=env)
    with open(out) as f:
        report = json.load(f)
    print("\nbench_trace (same scene, same camera rays and shadow rays):")
    print(f"{'threads':>8} {'baseline primary Mrays/s':>25} {'baseline shadow Mrays/s':>24} "
          f"{'renderer s':>11} {'baseline s':>11} {'ratio':>6}")
    split, ratio = {}, {}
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
    return ratio[2]["ratio"] if 2 in ratio else None


def scene_figures(build: str, scene: str, quick: bool) -> tuple[dict[str, str], list[str]]:
    """Every bench-scene row of the issue's table, and the Cycles lines printed under it."""
    cli = os.path.join(build, "ryanrender")
    figures: dict[str, str] = {}
    rows, ls, lfr, _ = cli_figures(cli, scene)
    memory = os.path.join(build, "bench", "bench_memory")
    if os.path.exists(memory):
        ref = json.loads(run([memory, scene]).stdout)
        ref_bytes = ref["mesh_bytes"] + ref["bvh_bytes"]
        print(f"\nmemory reference (bench_memory): mesh buffers "
              f"{ref['mesh_bytes'] / 2**20:.0f} MiB "
              f"+ one MEDIUM BVH {ref['bvh_bytes'] / 2**20:.0f} MiB")
        figures["rss"] = (f"{rows[1][2]['peak_rss_bytes'] / ref_bytes:.2f}x / "
                          f"{lfr['peak_rss_bytes'] / ref_bytes:.2f}x")
    figures["bvh"] = f"{lfr['deformed_bvh_ms']:.0f} vs {ls['bvh_build_ms']:.0f} ms"
    deform = os.path.join(build, "bench", "bench_deform")
    if os.path.exists(deform):
        for b in google_json(deform, ["--benchmark_filter=BM_DeformLinear/1$"]):
            figures["deform"] = f"{b['evals'] * 1e-6:.0f} M"
    cycles = run_blender.compare(build, SPP, 2, 1 if quick else 3)
    notes = run_blender.describe(cycles) if cycles else ["Cycles: no `blender` on PATH"]
    if cycles:
        lum = ("" if cycles.luminance_ratio is None
               else f", luminance {cycles.luminance_ratio:.2f}")
        figures["cycles"] = f"{cycles.ratio:.1f}x faster{lum}"
    else:
        figures["cycles"] = "no blender on PATH"
    print("\n" + "\n".join(notes))
    bench = os.path.join(build, "bench", "bench_trace")
    if os.path.exists(bench):
        ratio = trace_ratio(bench, scene)
        if ratio is not None:
            figures["ratio"] = f"{ratio:.2f}"
    return figures, notes


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--build", default="build/release", help="CMake build folder (release)")
    ap.add_argument("--quick", action="store_true",
                    help="a 12-frame sequence, one Blender pair, no bench_sequence")
    ap.add_argument("--skip-sequence", action="store_true",
                    help="the bench scene's rows only (no animated sequence)")
    args = ap.parse_args()
    build = args.build
    cli = os.path.join(build, "ryanrender")
    gen = os.path.join(build, "tools", "make_bench_scene")
    scene = os.path.join(build, "bench", "bench_scene.glb")
    for exe in (cli, gen):
        if not os.path.exists(exe):
            sys.exit(f"run_bench: {exe} not found; build the release preset first")
    # Regenerated whenever the generator is newer (its lights' units, say, changed).
    if not os.path.exists(scene) or os.path.getmtime(gen) > os.path.getmtime(scene):
        os.makedirs(os.path.dirname(scene), exist_ok=True)
        run([gen, scene])
    t0 = time.monotonic()
    start = machine()
    print(f"ryanrender benchmark: {scene}, {WIDTH}x{HEIGHT}, {SPP} spp, {start}")
    figures, notes = scene_figures(build, scene, args.quick)
    sequence = None
    if not args.skip_sequence:
        print()
        result = run_sequence.measure(build, 12 if args.quick else 48, (1, 2), busy=True,
                                      google=not args.quick)
        sequence = run_sequence.sequence_row(result)
        size = (f"{result.vertices / 1e6:.2f} M vertices" if result.vertices
                else f"{result.triangles / 1e6:.2f} M triangles")
        notes.append(f"sequence: tools/make_sequence_scene, 3 lackeys, {size} after "
                     "subdivision, 640x360, 4 spp; median s/frame of frames 2-N")
    print(f"\nthe issue's table (this run, {time.monotonic() - t0:.0f} s):")
    print("\n".join(format_table(issue_table(figures, sequence))))
    print("\n".join(notes))
    print(f"machine: {start} (start); load average {os.getloadavg()[0]:.1f} (end)")


if __name__ == "__main__":
    main()
