#!/usr/bin/env python3
"""Prints ryanrender's per-frame figures on an animated sequence (issue 5).

Generates the scene with tools/make_sequence_scene (about 0.35 M base triangles: a grid of
spheres on animated nodes, four skinned worms, a morph-target blob, a boss camera on an
animated path; the shot refines the worms and the blob to about 1 M triangles and has three
lackeys with centre-of-interest and direction weights), then:
  * the CLI renders the 48 frames at 640x360, 4 spp, with 2 threads (and 1 with
    --threads 1,2; OMP_NUM_THREADS follows, so weights and deformation use as many):
    seconds per frame (the first, and the median of the rest), the undeformed and the
    deformed BVH built on frame 1 against refitted on the others, and each stage's share
    (the --stats "stages": shot, animate, subdivide, deform, ghosts, bvh, render, write);
  * bench_sequence (Google Benchmark) on one posed frame of the same shot: poseScene, the
    subdivision pass, the weights alone, deformScene, and the BVH builds against refits (best
    of 3 repetitions). The
    CLI's `deform` stage is one fused pass (weights and deformation); its share is split into
    `weights` and `deform` by the measured BM_Weights / BM_DeformScene ratio with one thread
    (the work itself; with two threads on a shared machine the ratio measures OpenMP waits).
Speed is measured here, never asserted in a test.
With --busy a competing process spins on one core during the renders (the issue's "another
process holding one core"), and the 2-thread / 1-thread seconds per frame are printed.
Usage: bench/run_sequence.py --build build/release [--threads 1,2] [--busy]
                             [--skip-google-benchmark]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

WIDTH, HEIGHT, SPP = 640, 360, 4
STAGES = ("shot", "animate", "subdivide", "deform", "ghosts", "bvh", "render", "write")


def run(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.exit(f"run_sequence: {' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}")
    return r


def frame_stages(fr):
    """Seconds per stage of one frame: --stats "stages" when the build has them, else what
    the older per-frame fields say (animate_seconds holds posing and subdivision; deform and
    the shot's cameras are then not measured and show as "unmeasured")."""
    if "stages" in fr:
        return {k: float(fr["stages"].get(k, 0.0)) for k in STAGES}
    s = dict.fromkeys(STAGES, 0.0)
    s["animate"] = fr.get("animate_seconds", 0.0)
    s["bvh"] = (fr.get("bvh_refit_ms", 0.0) + fr.get("deformed_bvh_ms", 0.0) +
                fr.get("bvh_build_ms", 0.0)) * 1e-3
    s["render"] = fr.get("render_seconds", 0.0)
    s["write"] = fr.get("write_seconds", 0.0)
    return s


def render_sequence(cli, shot, frames, threads, tmp):
    stats = os.path.join(tmp, f"stats{threads}.json")
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    t0 = time.monotonic()
    run([cli, shot, "-o", os.path.join(tmp, f"frames{threads}"), "--frames", f"1-{frames}",
         "--resolution", f"{WIDTH}x{HEIGHT}", "--spp", str(SPP), "--threads", str(threads),
         "--stats", stats, "--quiet"], env=env)
    wall = time.monotonic() - t0
    with open(stats) as f:
        return json.load(f), wall


def google_benchmark(bench, shot, out):
    env = dict(os.environ, RYAN_BENCH_SEQUENCE_SCENE=os.path.abspath(shot))
    run([bench, f"--benchmark_out={out}", "--benchmark_out_format=json",
         "--benchmark_min_time=0.2", "--benchmark_repetitions=3"], env=env)
    with open(out) as f:
        report = json.load(f)
    ms = {}
    for b in report["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration" or "error_occurred" in b:
            continue
        unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        # "BM_Weights/2/real_time" -> "BM_Weights/2"
        name = b["name"].replace("/real_time", "").replace("/manual_time", "")
        # The best of the repetitions: the machine is shared, the noise only adds time.
        ms[name] = min(ms.get(name, float("inf")), b["real_time"] * unit)
    return ms


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--build", default="build/release", help="CMake build folder (release)")
    ap.add_argument("--threads", default="2", help="comma-separated thread counts (default 2)")
    ap.add_argument("--frames", type=int, default=48, help="frames of the sequence (default 48)")
    ap.add_argument("--busy", action="store_true",
                    help="a competing process spins on one core during the renders")
    ap.add_argument("--skip-google-benchmark", action="store_true",
                    help="only the CLI figures (no weights/deform split)")
    args = ap.parse_args()
    build = args.build
    cli = os.path.join(build, "ryanrender")
    gen = os.path.join(build, "tools", "make_sequence_scene")
    bench = os.path.join(build, "bench", "bench_sequence")
    folder = os.path.join(build, "bench", "sequence")
    shot = os.path.join(folder, "sequence.yaml")
    for exe in (cli, gen):
        if not os.path.exists(exe):
            sys.exit(f"run_sequence: {exe} not found; build the release preset first")
    thread_counts = [int(t) for t in args.threads.split(",") if t.strip()]
    # Regenerated whenever the generator is newer than the scene or the frame count changed.
    marker = os.path.join(folder, f"frames{args.frames}")
    if (not os.path.exists(shot) or not os.path.exists(marker)
            or os.path.getmtime(gen) > os.path.getmtime(shot)):
        os.makedirs(folder, exist_ok=True)
        for f in os.listdir(folder):
            if f.startswith("frames"):
                os.remove(os.path.join(folder, f))
        print(run([gen, folder, "--frames", str(args.frames)]).stdout.strip())
        open(marker, "w").close()

    ms = {}
    if not args.skip_google_benchmark and os.path.exists(bench):
        ms = google_benchmark(bench, shot, os.path.join(folder, "bench_sequence.json"))

    print(f"ryanrender sequence benchmark: {shot}, {args.frames} frames, {WIDTH}x{HEIGHT}, "
          f"{SPP} spp, {os.cpu_count()} cores, load average "
          f"{' '.join(f'{x:.1f}' for x in os.getloadavg())}")
    runs = []
    busy = subprocess.Popen([sys.executable, "-c", "while True: pass"]) if args.busy else None
    try:
        with tempfile.TemporaryDirectory() as tmp:
            for threads in thread_counts:
                runs.append((threads,) + render_sequence(cli, shot, args.frames, threads, tmp))
    finally:
        if busy:
            busy.kill()
            busy.wait()

    s0 = runs[0][1]
    print(f"\nCLI (--frames 1-{args.frames}): {s0['triangles']} triangles after subdivision, "
          f"load {s0['load_seconds']:.2f} s")
    have_stages = all("stages" in fr for fr in s0["frames"])
    if not have_stages:
        print("  (this build's --stats has no \"stages\": deform and the shot's cameras are not"
              " measured per frame; they show as 'unmeasured')")
    print(f"{'threads':>8} {'job wall s':>10} {'frame 1 s':>10} {'median s/frame':>15} "
          f"{'BVH build ms':>13} {'BVH refit ms':>13} {'deformed build ms':>18} "
          f"{'deformed refit ms':>18}")
    shares = []
    for threads, s, wall in runs:
        frames = [fr for fr in s["frames"] if not fr.get("skipped")]
        per = [frame_stages(fr) for fr in frames]
        totals = [sum(p.values()) for p in per]
        if not have_stages:
            # Whatever the fields do not cover, spread evenly: the job wall minus the load.
            unmeasured = max(0.0, wall - s["load_seconds"] - sum(totals)) / len(frames)
            for p in per:
                p["unmeasured"] = unmeasured
            totals = [t + unmeasured for t in totals]
        rest = totals[1:] or totals
        refits = [fr["bvh_refit_ms"] for fr in frames[1:]] or [0.0]
        drefits = [fr["deformed_bvh_ms"] for fr in frames[1:]] or [0.0]
        print(f"{threads:>8} {wall:>10.1f} {totals[0]:>10.2f} {statistics.median(rest):>15.2f} "
              f"{s['bvh_build_ms']:>13.0f} {statistics.median(refits):>13.1f} "
              f"{frames[0]['deformed_bvh_ms']:>18.0f} {statistics.median(drefits):>18.1f}")
        shares.append((threads, per))

    per_frame = {threads: statistics.median(
        sum(frame_stages(fr).values()) for fr in s["frames"][1:] or s["frames"])
        for threads, s, _ in runs}
    if 1 in per_frame and 2 in per_frame:
        print(f"2 threads / 1 thread, median s/frame{' (one core busy)' if args.busy else ''}: "
              f"{per_frame[2]:.3f} / {per_frame[1]:.3f} = {per_frame[2] / per_frame[1]:.2f} "
              "(goal: never above 1)")

    # The deform stage split by the Google Benchmark ratio of the work itself: one thread,
    # since with 2 threads on a shared machine deformScene's per-mesh parallel regions mostly
    # measure waits for a descheduled thread (printed below for comparison).
    def split(threads):
        w, d = ms.get(f"BM_Weights/{threads}"), ms.get(f"BM_DeformScene/{threads}")
        return min(1.0, w / d) if w and d else None
    ratio = split(1)

    print("\nshare of each stage, frames 2-{0} (frame 1 builds both BVHs){1}:".format(
        args.frames, "; deform = weights + deformation" if not ms else ""))
    names = [k for k in STAGES if k != "deform"]
    cols = ["shot", "animate", "subdivide", "weights", "deform"] + names[3:]
    if not have_stages:
        cols.append("unmeasured")
    print(f"{'threads':>8} " + " ".join(f"{c:>10}" for c in cols))
    for threads, per in shares:
        steady = per[1:] or per
        total = sum(sum(p.values()) for p in steady)
        sums = {k: sum(p.get(k, 0.0) for p in steady) for k in list(STAGES) + ["unmeasured"]}
        sums["weights"] = sums["deform"] * ratio if ratio is not None else 0.0
        sums["deform"] -= sums["weights"]
        print(f"{threads:>8} " + " ".join(f"{100 * sums[c] / total:>9.1f}%" for c in cols))
        print(f"{'ms/frame':>8} " + " ".join(f"{1e3 * sums[c] / len(steady):>10.1f}" for c in cols))

    if ms:
        print("\nbench_sequence (one posed frame, Google Benchmark, ms):")
        for name in ("BM_PoseScene/2", "BM_Subdivide/2", "BM_Weights/1", "BM_Weights/2",
                     "BM_DeformScene/1", "BM_DeformScene/2", "BM_BuildUndeformed",
                     "BM_RefitUndeformed", "BM_BuildDeformed", "BM_RefitDeformed"):
            if name in ms:
                print(f"  {name:<30} {ms[name]:>10.1f}")
        for threads in (1, 2):
            r = split(threads)
            if r is not None:
                print(f"  weights / deformScene, {threads} thread(s): {r:.2f}"
                      + ("  (splits the deform share)" if threads == 1 else ""))


if __name__ == "__main__":
    main()
