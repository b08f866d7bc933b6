#!/usr/bin/env python3
"""Unit tests of the benchmark scripts' parsing and tables (bench/*.py), no timing: the
issue's table, Blender's progress lines, oiiotool's statistics, Google Benchmark's JSON and
the sequence's row. Run by ctest as bench.scripts, or directly:
python3 tests/bench/test_bench_scripts.py
"""
from __future__ import annotations

import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
import run_bench  # noqa: E402
import run_blender  # noqa: E402
import run_sequence  # noqa: E402

# Blender 3.4's stdout for `blender -b bench.blend -o OUT -f 1`, cut to its phase changes.
CYCLES_LOG = """Blender 3.4.1
Read blend: /tmp/benchx/bench.blend
Fra:1 Mem:32.81M (Peak 35.64M) | Time:00:00.53 | Mem:0.00M, Peak:0.00M | Scene, ViewLayer \
| Synchronizing object | Sphere.3
Fra:1 Mem:34.39M (Peak 40.20M) | Time:00:00.79 | Mem:0.00M, Peak:0.00M | Scene, ViewLayer \
| Initializing
Fra:1 Mem:24.63M (Peak 40.20M) | Time:00:00.80 | Mem:0.00M, Peak:0.00M | Scene, ViewLayer \
| Updating Scene
Fra:1 Mem:24.63M (Peak 40.20M) | Time:00:00.80 | Mem:0.00M, Peak:0.00M | Scene, ViewLayer \
| Updating Shaders
Fra:1 Mem:25.13M (Peak 40.20M) | Time:00:01.59 | Mem:0.00M, Peak:0.00M | Scene, ViewLayer \
| Updating Procedurals
Fra:1 Mem:26.01M (Peak 40.20M) | Time:00:01.60 | Mem:0.28M, Peak:0.28M | Scene, ViewLayer \
| Updating Geometry BVH Sphere3 4/4 | Building BVH
Fra:1 Mem:26.01M (Peak 40.20M) | Time:00:01.65 | Mem:3.63M, Peak:4.10M | Scene, ViewLayer \
| Updating Scene BVH | Copying BVH to device
Fra:1 Mem:26.01M (Peak 40.20M) | Time:00:01.66 | Mem:3.63M, Peak:4.10M | Scene, ViewLayer \
| Updating Mesh | Computing normals
Fra:1 Mem:29.15M (Peak 40.20M) | Time:00:01.68 | Mem:7.02M, Peak:7.02M | Sample 0/4
Fra:1 Mem:57.29M (Peak 85.41M) | Time:00:04.89 | Mem:21.08M, Peak:21.08M | Scene, ViewLayer \
| Sample 1/4
Fra:1 Mem:57.29M (Peak 85.41M) | Time:00:20.65 | Mem:21.08M, Peak:21.08M | Scene, ViewLayer \
| Finished
Saved: '/tmp/benchx/cycles_1.exr'
 Time: 00:22.04 (Saving: 00:01.37)

Blender quit
"""

OIIO_STATS = """Reading cycles_1.exr
cycles_1.exr         : 1280 x  720, 4 channel, float openexr
    channel list: R, G, B, A
    Stats Min: 0.000000 0.000000 0.000000 1.000000 (float)
    Stats Avg: 0.209513 0.202269 0.190827 1.000000 (float)
    Stats StdDev: 0.299841 0.277880 0.276894 0.000000 (float)
"""


class IssueTable(unittest.TestCase):
    def test_columns_are_as_wide_as_their_widest_cell(self):
        lines = run_bench.format_table([("a long figure name", "0.78", ">= 0.85"),
                                        ("short", "116 M", ">= 150 M")])
        self.assertEqual(len(lines), 3)
        self.assertEqual(len({len(line) for line in lines}), 1)  # one width for every line
        self.assertTrue(lines[0].startswith("figure "))
        self.assertTrue(lines[1].startswith("a long figure name  "))
        self.assertTrue(lines[2].endswith("116 M  >= 150 M"))  # right-aligned values

    def test_rows_follow_the_issue_and_say_what_was_not_measured(self):
        rows = run_bench.issue_table({"ratio": "0.78", "bvh": "267 vs 209 ms"},
                                     ("48-frame sequence", "0.64 vs 0.78 s/frame", "x"))
        self.assertEqual([r[0] for r in rows[:5]],
                         [name for name, _ in run_bench.FIGURES.values()])
        self.assertEqual(rows[0][1], "0.78")
        self.assertEqual(rows[1][1], "not measured")  # Cycles missing from the figures
        self.assertEqual(rows[4][1], "267 vs 209 ms")
        self.assertEqual(rows[5], ("48-frame sequence", "0.64 vs 0.78 s/frame", "x"))
        self.assertEqual(len(run_bench.issue_table({}, None)), 5)

    def test_machine_names_cores_and_load(self):
        self.assertIn(f"{os.cpu_count()} cores, load average ", run_bench.machine())


class CyclesLog(unittest.TestCase):
    def test_clock(self):
        self.assertAlmostEqual(run_blender.clock_seconds("00:20.65"), 20.65)
        self.assertAlmostEqual(run_blender.clock_seconds("01:02:03.5"), 3723.5)

    def test_phases_from_the_progress_lines(self):
        p = run_blender.parse_cycles_log(CYCLES_LOG)
        self.assertAlmostEqual(p.sync, 0.79)
        self.assertAlmostEqual(p.scene_update, 1.68 - 0.80)
        self.assertAlmostEqual(p.shaders, 1.59 - 0.80)
        self.assertAlmostEqual(p.bvh, 1.66 - 1.60)
        self.assertAlmostEqual(p.render, 20.65 - 1.68)
        self.assertAlmostEqual(p.save, 1.37)
        self.assertAlmostEqual(p.total, 22.04)

    def test_a_log_without_progress_lines_gives_zeros(self):
        p = run_blender.parse_cycles_log("Blender 3.4.1\nBlender quit\n")
        self.assertEqual((p.sync, p.render, p.total), (0.0, 0.0, 0.0))


class Picture(unittest.TestCase):
    def test_channel_means_from_oiiotool(self):
        self.assertEqual(run_blender.parse_oiio_stats(OIIO_STATS),
                         [0.209513, 0.202269, 0.190827, 1.0])
        with self.assertRaises(ValueError):
            run_blender.parse_oiio_stats("Reading x.exr\n")

    def test_luminance_weighs_rgb_and_ignores_alpha(self):
        self.assertAlmostEqual(run_blender.mean_luminance([1.0, 1.0, 1.0, 0.0]), 1.0)
        self.assertAlmostEqual(run_blender.mean_luminance([0.0, 1.0, 0.0]), 0.7152)
        with self.assertRaises(ValueError):
            run_blender.mean_luminance([0.5])

    def test_description_flags_a_different_picture(self):
        def lines(lum):
            c = run_blender.Comparison(1.0, 5.0, 5.0, lum,
                                       {"load": 0.1, "bvh": 0.2, "render": 0.4},
                                       run_blender.CyclesPhases(total=4.5), "201 objects")
            return run_blender.describe(c)
        self.assertIn("0.960 (within 10 %)", lines(0.96)[0])
        self.assertIn("OUTSIDE 10 %", lines(0.85)[0])
        self.assertIn("not checked", lines(None)[0])
        self.assertIn("load 0.10, bvh 0.20, render 0.40", lines(0.96)[1])
        self.assertIn("start-up + exit 0.30 s", lines(0.96)[1])
        self.assertIn("exit 0.50 s", lines(0.96)[2])
        self.assertIn("instanced BVH", lines(0.96)[3])


class Pairs(unittest.TestCase):
    def test_the_median_run_is_one_of_the_runs(self):
        self.assertEqual(run_blender.median_run([3.0, 1.0, 2.0]), 2)
        self.assertEqual(run_blender.median_run([5.0]), 0)
        self.assertEqual(run_blender.median_run([4.0, 1.0, 3.0, 2.0]), 3)  # the lower middle


class Sequence(unittest.TestCase):
    def test_row(self):
        r = run_sequence.SequenceResult(48, True, 1001088, 520000, {1: 0.777, 2: 0.644})
        self.assertEqual(run_sequence.sequence_row(r),
                         ("48-frame sequence, 2 threads vs 1, one core busy",
                          "0.64 vs 0.78 s/frame (0.83)", "never slower"))
        r = run_sequence.SequenceResult(12, False, 1, None, {2: 0.6})
        self.assertEqual(run_sequence.sequence_row(r)[1], "needs --threads 1,2")
        self.assertIn("machine as it is", run_sequence.sequence_row(r)[0])

    def test_google_benchmark_keeps_the_best_repetition_in_ms(self):
        report = {"benchmarks": [
            {"name": "BM_Weights/2/real_time", "run_type": "iteration", "real_time": 12.0e6,
             "time_unit": "ns"},
            {"name": "BM_Weights/2/real_time", "run_type": "iteration", "real_time": 10.0e6,
             "time_unit": "ns"},
            {"name": "BM_Weights/2/real_time_mean", "run_type": "aggregate", "real_time": 1.0,
             "time_unit": "ns"},
            {"name": "BM_DeformScene/1", "run_type": "iteration", "real_time": 54.1,
             "time_unit": "ms", "vertices": 520000.0},
            {"name": "BM_Broken", "error_occurred": True, "real_time": 0.0},
        ]}
        ms, counters = run_sequence.parse_google_benchmark(report)
        self.assertEqual(ms, {"BM_Weights/2": 10.0, "BM_DeformScene/1": 54.1})
        self.assertEqual(counters, {"vertices": 520000.0})

    def test_median_frame_leaves_the_first_frame_out(self):
        def frame(render):
            return {"stages": {"render": render, "bvh": 0.1}}
        stats = {"frames": [frame(5.0), frame(0.5), frame(0.7), frame(0.6)]}
        self.assertAlmostEqual(run_sequence.median_frame_seconds(stats), 0.7)
        self.assertAlmostEqual(run_sequence.median_frame_seconds({"frames": [frame(1.0)]}),
                               1.1)


if __name__ == "__main__":
    unittest.main()
