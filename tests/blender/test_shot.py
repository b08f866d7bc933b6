"""Unit tests of the add-on's plain-Python parts (no Blender): the shot writer
(ryanrender_blender.shot) and the renderer's output parsing (ryanrender_blender.job).

Run by ctest as blender.shot-writer (tests/blender/blender_test.py shot-writer), or
directly: PYTHONPATH=tools/blender python3 -m pytest tests/blender/test_shot.py
"""

import os
import subprocess

import pytest

from ryanrender_blender import job
from ryanrender_blender import shot
from ryanrender_blender.shot import Keys

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def frames(values, start=1):
    return [(start + i, v) for i, v in enumerate(values)]


# --- curve: samples to keys -------------------------------------------------------------

def test_constant_samples_are_one_value():
    assert shot.curve(frames([0.5] * 10)) == 0.5
    assert shot.curve(frames([(1.0, 2.0)] * 3)) == (1.0, 2.0)


def test_linear_samples_give_back_their_keyframes():
    # 0 at frame 1 rising to 1 at frame 5, then flat until frame 9: a linear F-Curve.
    values = [0, 0.25, 0.5, 0.75, 1, 1, 1, 1, 1]
    assert shot.curve(frames(values)) == Keys(((1, 0), (5, 1), (9, 1)), "linear")


def test_curved_samples_keep_every_bend():
    values = [0, 1, 4, 9, 16]
    keys = shot.curve(frames(values))
    assert keys.interp == "linear"
    assert [f for f, _ in keys.keys] == [1, 2, 3, 4, 5]


def test_vector_samples_are_keyed_as_vectors():
    values = [(0, 0, 1, 1), (0.1, 0, 1, 1), (0.2, 0, 1, 1), (0.2, 0, 1, 1)]
    assert shot.curve(frames(values)) == Keys(((1, values[0]), (3, values[2]), (4, values[3])))


def test_step_samples_key_where_the_value_changes():
    values = [0, 0, 0, 1, 1, 0]
    assert shot.curve(frames(values), step=True) == Keys(((1, 0), (4, 1), (6, 0)), "step")


def test_keys_reproduce_every_sample():
    values = [0.0, 0.3, 0.35, 0.9, 0.91, 0.92, 0.93, 0.2, 0.2, 0.2]
    keys = shot.curve(frames(values))
    for f, v in frames(values):
        # Linear interpolation of the keys, as ryanrender evaluates `interp: linear`.
        k = keys.keys
        i = max(j for j in range(len(k)) if k[j][0] <= f)
        if k[i][0] == f:
            got = k[i][1]
        else:
            (f0, v0), (f1, v1) = k[i], k[i + 1]
            got = v0 + (v1 - v0) * (f - f0) / (f1 - f0)
        assert got == pytest.approx(v, abs=1e-6), f"frame {f}"


def test_curve_needs_samples():
    with pytest.raises(ValueError):
        shot.curve([])


# --- names ------------------------------------------------------------------------------

def test_shot_names_replace_what_the_format_refuses():
    assert shot.shot_name("Camera.001") == "Camera_001"
    assert shot.shot_name("Top Cam") == "Top_Cam"
    assert shot.shot_name("a-b_c9") == "a-b_c9"
    assert shot.shot_name("") == "shot"


def test_unique_names_never_collide_nor_take_boss():
    assert shot.unique_names(["Cam.1", "Cam 1", "boss", "Boss"]) == \
        ["Cam_1", "Cam_1_2", "boss_2", "Boss_3"]


def test_weight_attribute_is_the_export_deformed_spelling():
    assert shot.weight_attribute("side") == "_WEIGHT_SIDE"
    assert shot.weight_attribute("Top_Cam-2") == "_WEIGHT_TOP_CAM_2"


# --- YAML text --------------------------------------------------------------------------

def test_scalars():
    assert shot.scalar(True) == "true"
    assert shot.scalar(3) == "3"
    assert shot.scalar(2.0) == "2"
    assert shot.scalar(-0.0) == "0"
    # The shortest text of the 32-bit float Blender holds, not the double's digits.
    assert shot.scalar(0.10000000149011612) == "0.1"
    assert shot.scalar(1 / 3) == "0.33333333"
    assert shot.scalar(1e-7) == "1e-07"
    assert shot.scalar(10.000000245) == "10"
    assert shot.scalar(123456.7) == "123456.7"
    assert shot.scalar(1 / 24) == "0.041666667"
    assert shot.scalar("Camera.001") == "Camera.001"
    # YAML would read these back as booleans, numbers or flow syntax: quoted.
    for text in ("off", "Yes", "1Cube", "Top Cam", "a: b", "#x", "{x}", ""):
        assert shot.scalar(text).startswith('"'), text
    with pytest.raises(ValueError):
        shot.scalar(float("nan"))
    with pytest.raises(TypeError):
        shot.scalar(None)


def test_dump_layout():
    doc = {
        "scene": "model.glb",
        "frames": {"start": 1, "end": 24, "fps": 24},
        "camera": {"node": "Boss"},
        "lackeys": [{
            "name": "side",
            "node": "Side Cam",
            "filmbox": [0, 0, 0.5, 1],
            "weights": {"gain": Keys(((1, 0.0), (12, 1.0)), "step"), "painted": "_WEIGHT_SIDE"},
        }],
    }
    assert shot.dump(doc, "first\nsecond") == """\
# first
# second
scene: model.glb
frames: {start: 1, end: 24, fps: 24}
camera: {node: Boss}
lackeys:
  - name: side
    node: "Side Cam"
    filmbox: [0, 0, 0.5, 1]
    weights:
      gain: {keys: [[1, 0], [12, 1]], interp: step}
      painted: _WEIGHT_SIDE
"""


def test_long_keys_are_written_a_key_per_line():
    keys = Keys(tuple((f, (f * 0.1, 0.0, 1.0, 1.0)) for f in range(1, 8)))
    text = shot.dump({"filmbox": keys})
    lines = text.splitlines()
    assert lines[0] == "filmbox:"
    assert lines[1] == "  keys:"
    assert lines[2] == "    - [1, [0.1, 0, 1, 1]]"
    assert lines[-1] == "  interp: linear"
    assert len(lines) == 3 + 7


def test_dump_reads_back_as_the_same_values():
    yaml = pytest.importorskip("yaml")
    doc = {
        "shot": "t", "default_lights": "off", "normalize": True,
        "render": {"resolution": [64, 36], "background": [0.05, 0.05, 0.05]},
        "lackeys": [{"name": "a", "node": "No", "weights": {
            "centre_of_interest": {"point": Keys(((1, (0.5, 1.0, 0.0)), (9, (0.25, 1.0, 0.0)))),
                                   "inner": 0.3}}}],
    }
    back = yaml.safe_load(shot.dump(doc))
    assert back["default_lights"] == "off" and back["normalize"] is True
    assert back["lackeys"][0]["node"] == "No"
    assert back["lackeys"][0]["weights"]["centre_of_interest"]["point"] == \
        {"keys": [[1, [0.5, 1, 0]], [9, [0.25, 1, 0]]], "interp": "linear"}
    assert back["render"]["background"] == [0.05, 0.05, 0.05]


def test_written_shot_renders(tmp_path):
    """A shot written by dump() is one ryanrender takes: the demo scene with a keyed lackey."""
    cli = os.environ.get("RYAN_CLI")
    if not cli:
        pytest.skip("RYAN_CLI (the ryanrender binary) not set")
    doc = {
        "scene": os.path.join(SOURCE, "scenes", "demo", "demo.glb"),
        "shot": "written",
        "frames": {"start": 1, "end": 3, "fps": 24},
        "render": {"resolution": [32, 18], "samples": 1, "formats": ["png"]},
        "camera": {"node": "BossCam"},
        "default_lights": "off",
        "lackeys": [{"name": "side", "eye": [3, 1.5, 3], "target": [0, 0.5, 0],
                     "weights": {"gain": shot.curve(frames([1.0, 1.0, 0.0]), step=True)}}],
    }
    path = tmp_path / "written.yaml"
    shot.write(str(path), shot.dump(doc))
    r = subprocess.run([cli, str(path), "-o", str(tmp_path), "-q"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert sorted(os.listdir(tmp_path)) == ["written.0001.png", "written.0002.png",
                                            "written.0003.png", "written.yaml"]


def test_write_replaces_atomically(tmp_path):
    path = tmp_path / "s.yaml"
    shot.write(str(path), "scene: a.glb\n")
    shot.write(str(path), "scene: b.glb\n")
    assert path.read_text() == "scene: b.glb\n"
    assert os.listdir(tmp_path) == ["s.yaml"]


# --- the renderer's output --------------------------------------------------------------

def test_progress_lines():
    p = job.Progress()
    assert not job.parse_progress("ryanrender: warning: something", p)
    assert job.parse_progress("frame 12 (3/24): 0.42 s, 18.3 Mrays/s, BVH refit -> a.exr", p)
    assert (p.frame, p.done, p.total) == (12, 3, 24)


def test_shot_errors_name_the_lackey_camera():
    stderr = ("frame 1 (1/1): ...\n"
              "ryanrender: error: /tmp/Scene.yaml:31:16: key "
              "'lackeys[1].weights.centre_of_interest.inner': expected a number <= 1.5 "
              "('lackeys[1].weights.centre_of_interest.outer'), got 2\n")
    message = job.explain_error(stderr, ["Side", "Top Cam"])
    assert message.startswith("/tmp/Scene.yaml:31:16: key 'lackeys[1].weights.")
    assert message.endswith("(camera 'Top Cam')")
    assert job.shot_error_location(message) == \
        ("/tmp/Scene.yaml", 31, "lackeys[1].weights.centre_of_interest.inner")


def test_other_errors_are_kept_as_they_are():
    assert job.explain_error("ryanrender: error: model.glb: cannot read it\n") == \
        "model.glb: cannot read it"
    assert job.shot_error_location("model.glb: cannot read it") is None
    assert job.explain_error("Segmentation fault\n") == "Segmentation fault"


def test_frame_arguments():
    assert job.frame_arguments(None) == []
    assert job.frame_arguments(7) == ["--frame", "7"]
    assert job.frame_arguments(range(1, 11, 3)) == ["--frames", "1-10:3"]
    assert job.frame_arguments([3, 1, 2]) == ["--frames", "1-3"]
    with pytest.raises(ValueError):
        job.frame_arguments([1, 3])
    with pytest.raises(ValueError):
        job.frame_arguments(range(3, 1))


def test_missing_executable_is_a_clear_error(tmp_path):
    with pytest.raises(job.RenderError, match="not an executable"):
        job.find_executable(str(tmp_path / "nope"))
