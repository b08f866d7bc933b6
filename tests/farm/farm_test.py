#!/usr/bin/env python3
"""Farm and preview tests (docs/farm.md, docs/preview.md), run by ctest (tests/farm/).

    farm_test.py CASE --cli RYANRENDER --source SOURCE_DIR --work WORK_DIR

CASE is one of: openjd, slurm, contact-sheet, mp4. Exit 0 pass, 1 fail, 77 skip (ctest's
SKIP_RETURN_CODE): openjd skips when openjd-cli cannot be installed (an offline machine),
mp4 where ffmpeg is absent (tools/install-deps.sh installs it).
"""

import argparse
import filecmp
import json
import os
import re
import shutil
import subprocess
import sys

SKIP = 77
OPENJD_CLI = "openjd-cli==0.8.0"


class Skip(Exception):
    pass


def check(cond, what):
    if not cond:
        raise AssertionError(what)


def run(cmd, env=None, timeout=300):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    full_env = dict(os.environ, **(env or {}))
    return subprocess.run([str(c) for c in cmd], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True,
                          env=full_env, timeout=timeout)


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def pngs(folder):
    return sorted(n for n in os.listdir(folder) if n.endswith(".png"))


def image_size(path):
    out = run(["oiiotool", "--info", path]).stdout
    m = re.search(r":\s*(\d+)\s*x\s*(\d+)", out)
    check(m, f"oiiotool --info {path}: {out}")
    return int(m.group(1)), int(m.group(2))


def write_shot(work):
    """A 3-frame shot of the demo scene. Its own size (96x54, 2 spp) differs from what the
    runs ask for (--resolution 64x36 --spp 1) so the test sees the extra options arrive."""
    path = os.path.join(work, "farm.yaml")
    scene = os.path.join(A.source, "scenes", "demo", "demo.glb")
    with open(path, "w") as f:
        f.write(f"""scene: {scene}
shot: farm
frames: {{start: 1, end: 3, fps: 24}}
render:
  resolution: [96, 54]
  samples: 2
  formats: [png]
camera: {{node: BossCam}}
default_lights: auto
""")
    return path


EXTRA = ["--resolution", "64x36", "--spp", "1"]
FRAMES = ["farm.0001.png", "farm.0002.png", "farm.0003.png"]


def direct_render(work, shot):
    out = fresh(os.path.join(work, "direct"))
    r = run([A.cli, shot, "-o", out, "--frames", "1-3", *EXTRA])
    check(r.returncode == 0, f"direct render failed:\n{r.stdout}")
    check(pngs(out) == FRAMES, f"direct render wrote {pngs(out)}")
    return out


def same_frames(a, b):
    check(pngs(a) == pngs(b), f"{a} has {pngs(a)}, {b} has {pngs(b)}")
    for name in pngs(a):
        # Rendering is deterministic: the farm's frame is the direct frame, byte for byte.
        check(filecmp.cmp(os.path.join(a, name), os.path.join(b, name), shallow=False),
              f"{name} differs between {a} and {b}")
        check(image_size(os.path.join(b, name)) == (64, 36),
              f"{b}/{name}: --resolution did not reach ryanrender")


def mtimes(folder):
    return {n: os.stat(os.path.join(folder, n)).st_mtime_ns for n in pngs(folder)}


def openjd_exe(work):
    """openjd-cli in a venv under the build folder, installed on first use."""
    venv = os.path.join(work, "openjd-venv")
    exe = os.path.join(venv, "bin", "openjd")
    if os.path.exists(exe) and run([exe, "--version"]).returncode == 0:
        return exe
    shutil.rmtree(venv, ignore_errors=True)
    r = run([sys.executable, "-m", "venv", venv])
    if r.returncode != 0:
        raise Skip(f"cannot make a venv for {OPENJD_CLI} "
                   f"(Debian: apt-get install python3-venv):\n{r.stdout}")
    r = run([os.path.join(venv, "bin", "pip"), "install", "--disable-pip-version-check", "-q",
             OPENJD_CLI],
            timeout=600)
    if r.returncode != 0:
        shutil.rmtree(venv, ignore_errors=True)
        raise Skip(f"cannot install {OPENJD_CLI} from PyPI (offline?):\n{r.stdout[-2000:]}")
    return exe


def check_openjd_progress(log, frames_per_task):
    """Each task's output (openjd run's log) has `openjd_status: frame N (i/n)` per frame and
    `openjd_progress: P` lines rising from 0 to 100, the messages Open Job Description reads
    on a task's stdout (a value outside 0-100 or not a number fails the task)."""
    tasks = log.split("--------- Running Task")[1:]
    check(len(tasks) == len(frames_per_task), f"expected {len(frames_per_task)} tasks:\n{log}")
    for task, frames in zip(tasks, frames_per_task):
        values = [float(v) for v in re.findall(r"\topenjd_progress: (\S+)$", task, re.M)]
        check(values and values[0] == 0 and values[-1] == 100 and values == sorted(set(values)),
              f"progress should rise from 0 to 100, got {values}")
        statuses = re.findall(r"\topenjd_status: frame (.+)$", task, re.M)
        check(statuses == frames, f"status lines {statuses}, expected frames {frames}")


def check_openjd_ui(openjd):
    """Every job parameter carries the userInterface hints Deadline Cloud's submitter shows."""
    python = os.path.join(os.path.dirname(openjd), "python")
    script = ("import json, sys, yaml; t = yaml.safe_load(open(sys.argv[1])); "
              "print(json.dumps({p['name']: p.get('userInterface', {}) "
              "for p in t['parameterDefinitions']}))")
    template = os.path.join(A.source, "tools", "farm", "ryanrender.openjd.yaml")
    r = run([python, "-c", script, template])
    check(r.returncode == 0, f"cannot read the template with the venv's PyYAML:\n{r.stdout}")
    ui = json.loads(r.stdout)
    want = {"ShotFile": "CHOOSE_INPUT_FILE", "OutputDir": "CHOOSE_DIRECTORY", "Frames": "LINE_EDIT",
            "ChunkSize": "SPIN_BOX", "ExtraArgs": "LINE_EDIT", "Executable": "LINE_EDIT"}
    check({name: u.get("control") for name, u in ui.items()} == want, f"controls: {ui}")
    check(all(u.get("label") and u.get("groupLabel") for u in ui.values()), f"labels: {ui}")
    patterns = [p for f in ui["ShotFile"].get("fileFilters", []) for p in f["patterns"]]
    check({"*.yaml", "*.gltf", "*.glb"} <= set(patterns), f"ShotFile's file filters: {patterns}")


def case_openjd(work):
    template = os.path.join(A.source, "tools", "farm", "ryanrender.openjd.yaml")
    openjd = openjd_exe(work)
    r = run([openjd, "check", template])
    check(r.returncode == 0 and "passes validation" in r.stdout,
          f"openjd check failed:\n{r.stdout}")
    check_openjd_ui(openjd)

    shot = write_shot(work)
    direct = direct_render(work, shot)
    farm = os.path.join(work, "openjd-out")
    shutil.rmtree(farm, ignore_errors=True)  # ryanrender creates it
    job = [openjd, "run", template, "-p", f"ShotFile={shot}", "-p", f"OutputDir={farm}", "-p",
           "Frames=1-3",
           "-p", "ChunkSize=2", "-p", f"Executable={A.cli}", "-p", "ExtraArgs=" + " ".join(EXTRA)]
    r = run(job)
    print(r.stdout)
    check(r.returncode == 0, "openjd run failed")
    # ChunkSize 2 over 3 frames: two tasks, frames 1-2 and 3-3.
    check(re.findall(r"Frame\(CHUNK\[INT\]\) = (\S+)", r.stdout) == ["1-2", "3-3"],
          "expected chunks 1-2 and 3-3")
    check("Chunks run: 2" in r.stdout, "expected two chunks run")
    same_frames(direct, farm)
    check_openjd_progress(r.stdout, [["1 (1/2)", "2 (2/2)"], ["3 (1/1)"]])

    # A retried job skips the frames it already wrote: none is rendered again.
    before = mtimes(farm)
    r = run(job)
    check(r.returncode == 0, f"openjd run (retry) failed:\n{r.stdout}")
    check(r.stdout.count("0 frame(s) rendered, 2 skipped") == 1
          and r.stdout.count("0 frame(s) rendered, 1 skipped") == 1,
          f"the retry should skip every frame:\n{r.stdout}")
    check(mtimes(farm) == before, "the retry rewrote frames")
    # Skipped frames count as done: the retry's tasks report 0 to 100 too.
    check_openjd_progress(r.stdout, [["1 (1/2)", "2 (2/2)"], ["3 (1/1)"]])

    # Bad input fails the task with ryanrender's exit code 2 and writes nothing.
    bad = os.path.join(work, "openjd-bad")
    r = run([openjd, "run", template, "-p", f"ShotFile={os.path.join(work, 'missing.yaml')}", "-p",
             f"OutputDir={bad}", "-p", "Frames=1-3", "-p", "ChunkSize=3", "-p",
             f"Executable={A.cli}"])
    check(r.returncode != 0, "a job on a missing shot must fail")
    check("exited with code: 2 " in r.stdout and "missing.yaml" in r.stdout,
          f"expected exit code 2:\n{r.stdout}")
    check(not os.path.exists(bad) or not pngs(bad), "a failed job wrote frames")


def case_slurm(work):
    script = os.path.join(A.source, "tools", "farm", "ryanrender.slurm.sh")
    r = run(["bash", "-n", script])
    check(r.returncode == 0, f"bash -n {script}:\n{r.stdout}")
    with open(script) as f:
        text = f.read()
    check(re.search(r"^#SBATCH --array=\d+-\d+:\d+$", text, re.M),
          "no #SBATCH --array=A-B:CHUNK line")

    # No Slurm here: run the array's tasks as sbatch would, with its variables set.
    # --array=1-3:2 gives tasks 1 (frames 1-2) and 3 (frame 3, clipped by LAST_FRAME).
    shot = write_shot(work)
    direct = direct_render(work, shot)
    farm = os.path.join(work, "slurm-out")
    shutil.rmtree(farm, ignore_errors=True)
    for task in (1, 3):
        env = {"SLURM_ARRAY_TASK_ID": str(task), "SLURM_ARRAY_TASK_STEP": "2", "LAST_FRAME": "3",
               "SLURM_CPUS_PER_TASK": "2", "RYANRENDER": A.cli}
        r = run(["bash", script, shot, farm, *EXTRA], env=env)
        print(r.stdout)
        check(r.returncode == 0, f"array task {task} failed")
        want = "2 frame(s) rendered" if task == 1 else "1 frame(s) rendered"
        check(want in r.stdout, f"array task {task}: expected '{want}'")
    same_frames(direct, farm)

    # Usage error and bad input exit 2; without sbatch's variables the script refuses to run.
    r = run(["bash", script, shot], env={"SLURM_ARRAY_TASK_ID": "1"})
    check(r.returncode == 2 and "usage" in r.stdout, f"expected usage and exit 2:\n{r.stdout}")
    env = {"SLURM_ARRAY_TASK_ID": "1", "SLURM_ARRAY_TASK_STEP": "2", "RYANRENDER": A.cli}
    r = run(["bash", script, os.path.join(work, "missing.yaml"), farm], env=env)
    check(r.returncode == 2, f"a missing shot must exit 2:\n{r.stdout}")
    r = run(["bash", script, shot, farm], env={"SLURM_ARRAY_TASK_ID": ""})
    check(r.returncode != 0 and "sbatch --array" in r.stdout,
          f"expected a complaint about sbatch:\n{r.stdout}")


def image_channels(path):
    out = run(["oiiotool", "--info", path]).stdout
    m = re.search(r",\s*(\d+) channel", out)
    check(m, f"oiiotool --info {path}: {out}")
    return int(m.group(1))


def tile_stat(image, x, y, w, h, stat):
    out = run(["oiiotool", image, "--cut", f"{w}x{h}+{x}+{y}", "--printstats"]).stdout
    m = re.search(rf"Stats {stat}: ([-\d. ]+)", out)
    check(m, f"{image} cell at {x},{y}: no {stat}:\n{out}")
    return tuple(float(v) for v in m.group(1).split())


def tile_mean(image, x, y, w, h):
    return tile_stat(image, x, y, w, h, "Avg")


def tile_max(image, x, y, w, h):
    return tile_stat(image, x, y, w, h, "Max")


def stats_colour(image, x, y, w, h):
    out = run(["oiiotool", image, "--cut", f"{w}x{h}+{x}+{y}", "--printstats"]).stdout
    m = re.search(r"Constant Color: ([-\d. ]+)", out)
    check(m, f"{image} cell at {x},{y} is not one colour:\n{out}")
    return tuple(round(float(v) * 255) for v in m.group(1).split())


def case_contact_sheet(work):
    tool = os.path.join(A.source, "tools", "contact_sheet.py")
    frames = fresh(os.path.join(work, "sheet-frames"))
    # Frames 1, 2, 3, 10, unpadded so name order differs from frame order, each its own red.
    numbers = [10, 2, 1, 3]
    for n in numbers:
        r = run(["oiiotool", "--pattern", f"constant:color={n * 20 / 255:.6f},0,0,1", "8x4", "4",
                 "-d", "uint8", "-o",
                 os.path.join(frames, f"s.{n}.png")])
        check(r.returncode == 0, r.stdout)
    # Neither a temporary of a killed render nor a non-PNG is a frame.
    open(os.path.join(frames, ".s.5.png.tmp-42-abcd"), "w").close()
    open(os.path.join(frames, "s.6.exr"), "w").close()

    sheet = os.path.join(work, "sheet.png")
    r = run([sys.executable, tool, frames, sheet, "--columns", "3"])
    check(r.returncode == 0, f"contact_sheet failed:\n{r.stdout}")
    check(image_size(sheet) == (24, 8), f"3 columns x 2 rows of 8x4 tiles, got {image_size(sheet)}")
    for i, n in enumerate([1, 2, 3, 10]):
        x, y = (i % 3) * 8, (i // 3) * 4
        check(stats_colour(sheet, x, y, 8, 4) == (n * 20, 0, 0, 255),
              f"tile {i} should be frame {n}")
    for x in (8, 16):
        check(stats_colour(sheet, x, 4, 8, 4) == (0, 0, 0, 0),
              "the empty tiles should be transparent")
    check(not [n for n in os.listdir(work) if n.startswith(".sheet")], "temporary left behind")

    # --width scales the tiles, keeping the aspect: 4x2 tiles, same colours.
    r = run([sys.executable, tool, frames, sheet, "--columns", "2", "--width", "4"])
    check(r.returncode == 0, r.stdout)
    check(image_size(sheet) == (8, 4), f"2 columns x 2 rows of 4x2 tiles, got {image_size(sheet)}")
    check(stats_colour(sheet, 4, 2, 4, 2) == (200, 0, 0, 255), "the last tile should be frame 10")

    # On real frames: 3 renders of 64x36 at width 32, 2 columns: 2x2 tiles of 32x18. The
    # renders are opaque RGB, the filler tile transparent RGBA: the frames keep their pixels
    # (alpha 1), the filler stays empty.
    shot = write_shot(work)
    direct = direct_render(work, shot)
    check(image_channels(os.path.join(direct, FRAMES[0])) == 3,
          "the rendered PNGs should be opaque RGB")
    r = run([sys.executable, tool, direct, sheet, "--columns", "2", "--width", "32"])
    check(r.returncode == 0, r.stdout)
    check(image_size(sheet) == (64, 36), f"expected 64x36, got {image_size(sheet)}")
    for x, y in ((0, 0), (32, 0), (0, 18)):
        mean = tile_mean(sheet, x, y, 32, 18)
        check(mean[3] == 1.0 and sum(mean[:3]) > 0.05,
              f"tile at {x},{y} should hold a frame, mean {mean}")
    check(stats_colour(sheet, 32, 18, 32, 18) == (0, 0, 0, 0),
          "the filler tile should be transparent")

    # --labels: the frame number in white in each tile's top-left corner, with the font
    # tools/install-deps.sh installs; the rest of the tile untouched.
    labelled = fresh(os.path.join(work, "sheet-labels"))
    for n in (7, 12):
        r = run(["oiiotool", "--pattern", "constant:color=0.2,0,0", "64x36", "3", "-d", "uint8",
                 "-o", os.path.join(labelled, f"s.{n}.png")])
        check(r.returncode == 0, r.stdout)
    r = run([sys.executable, tool, labelled, sheet, "--labels"])
    check(r.returncode == 0, f"--labels failed:\n{r.stdout}")
    check(image_size(sheet) == (128, 36), f"2 tiles of 64x36, got {image_size(sheet)}")
    for x in (0, 64):
        corner = tile_max(sheet, x, 0, 24, 12)
        check(min(corner[:3]) > 0.9, f"tile at {x}: no white label in the corner (max {corner})")
        check(stats_colour(sheet, x, 14, 64, 22) == (51, 0, 0, 255),
              f"tile at {x}: the label spilled")

    # Bad input exits 2 with a message.
    empty = fresh(os.path.join(work, "sheet-empty"))
    r = run([sys.executable, tool, empty, sheet])
    check(r.returncode == 2 and "no numbered PNG frames" in r.stdout,
          f"expected exit 2:\n{r.stdout}")
    r = run([sys.executable, tool, frames])
    check(r.returncode == 2 and "nothing to do" in r.stdout, f"expected exit 2:\n{r.stdout}")
    if not shutil.which("ffmpeg"):
        r = run([sys.executable, tool, frames, "--mp4", os.path.join(work, "x.mp4")])
        check(r.returncode == 2 and "apt-get install ffmpeg" in r.stdout,
              f"expected exit 2:\n{r.stdout}")


def decoded_colour(movie, width, height, matrix):
    """The RGB of the first frame's centre pixel, decoded with `matrix` (accurate rounding)."""
    scale = f"scale=in_color_matrix={matrix}:in_range=tv:flags=accurate_rnd+full_chroma_int"
    r = subprocess.run(["ffmpeg", "-loglevel", "error", "-i", movie, "-frames:v", "1", "-vf",
                        scale + ",format=rgb24", "-f", "rawvideo", "-"],
                       stdout=subprocess.PIPE, timeout=60)
    check(r.returncode == 0 and len(r.stdout) == width * height * 3, f"cannot decode {movie}")
    i = ((height // 2) * width + width // 2) * 3
    return tuple(r.stdout[i:i + 3])


def case_mp4(work):
    if not shutil.which("ffmpeg") or not shutil.which("ffprobe"):
        raise Skip("ffmpeg is not installed "
                   "(tools/install-deps.sh installs it; apt-get install ffmpeg)")
    tool = os.path.join(A.source, "tools", "contact_sheet.py")
    shot = write_shot(work)
    direct = direct_render(work, shot)
    movie = os.path.join(work, "preview.mp4")
    r = run([sys.executable, tool, direct, "--mp4", movie, "--fps", "12"])
    check(r.returncode == 0, f"--mp4 failed:\n{r.stdout}")
    r = run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
             "stream=width,height,nb_read_frames,r_frame_rate", "-of",
             "default=noprint_wrappers=1", movie])
    info = dict(line.split("=", 1) for line in r.stdout.split())
    check(info.get("width") == "64" and info.get("height") == "36", f"size: {info}")
    check(info.get("nb_read_frames") == "3", f"frames: {info}")
    check(info.get("r_frame_rate") == "12/1", f"rate: {info}")

    # BT.709, tagged and encoded so: a player that decodes HD with the BT.709 matrix (as the
    # tags say) gets the PNG's colour back. Encoded with BT.601 and untagged, (204, 51, 26)
    # came back as (217, 64, 22).
    flat = fresh(os.path.join(work, "mp4-flat"))
    for n in (1, 2):
        colour = f"constant:color={204 / 255},{51 / 255},{26 / 255}"
        r = run(["oiiotool", "--pattern", colour, "64x36", "3", "-d", "uint8", "-o",
                 os.path.join(flat, f"f.{n}.png")])
        check(r.returncode == 0, r.stdout)
    r = run([sys.executable, tool, flat, "--mp4", movie])
    check(r.returncode == 0, f"--mp4 failed:\n{r.stdout}")
    r = run(["ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
             "stream=pix_fmt,color_space,color_primaries,color_transfer,color_range", "-of",
             "default=noprint_wrappers=1", movie])
    tags = dict(line.split("=", 1) for line in r.stdout.split())
    want = {"pix_fmt": "yuv420p", "color_space": "bt709", "color_primaries": "bt709",
            "color_transfer": "bt709", "color_range": "tv"}
    check(tags == want, f"colour tags: {tags}")
    got = decoded_colour(movie, 64, 36, "bt709")
    check(all(abs(g - w) <= 2 for g, w in zip(got, (204, 51, 26))), f"decoded as BT.709: {got}")


CASES = {"openjd": case_openjd, "slurm": case_slurm, "contact-sheet": case_contact_sheet,
         "mp4": case_mp4}


def main():
    global A
    p = argparse.ArgumentParser()
    p.add_argument("case", choices=sorted(CASES))
    p.add_argument("--cli", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    A = p.parse_args()
    work = os.path.join(A.work, A.case)
    os.makedirs(work, exist_ok=True)
    try:
        CASES[A.case](work)
    except Skip as e:
        print(f"SKIP: {e}")
        return SKIP
    except AssertionError as e:
        print(f"FAIL: {e}")
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
