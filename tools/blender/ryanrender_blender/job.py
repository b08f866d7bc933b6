"""Running the ``ryanrender`` command (docs/cli.md) and reading what it prints.

No bpy here: the operators poll a :class:`RenderJob` from a timer so Blender stays
responsive, scripts wait on it, and the parsing of progress and error lines is unit-tested
outside Blender (tests/blender/test_shot.py).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import threading
from dataclasses import dataclass
from typing import Iterable, Optional, Sequence, Union

# "frame 3 (3/24): 0.42 s, ..." : one line per frame when stderr is not a terminal.
_PROGRESS = re.compile(r"^frame (-?\d+) \((\d+)/(\d+)\)")
# "ryanrender: error: shot.yaml:6:12: key 'lackeys[1].fov': expected ..."
_ERROR = re.compile(r"^ryanrender: error: (.*)$")
_SHOT_ERROR = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<column>\d+): key '(?P<key>[^']*)': "
                         r"(?P<message>.*)$")
_LACKEY_KEY = re.compile(r"^lackeys\[(\d+)\]")

Frames = Union[None, int, range, Sequence[int]]


class RenderError(Exception):
    """ryanrender failed: the message is its error line, explained for a Blender user."""


@dataclass
class Progress:
    frame: Optional[int] = None  # the last frame written
    done: int = 0                # frames written (or skipped) so far
    total: int = 0               # frames in the job; 0 until the first frame is written


def find_executable(preferred: str = "") -> str:
    """``preferred`` (the add-on preferences' path) when set, else ``ryanrender`` on PATH."""
    if preferred:
        path = os.path.abspath(os.path.expanduser(preferred))
        if not os.access(path, os.X_OK) or os.path.isdir(path):
            raise RenderError(f"ryanrender executable '{preferred}' (add-on preferences) "
                              "is not an executable file")
        return path
    found = shutil.which("ryanrender")
    if not found:
        raise RenderError("no 'ryanrender' on PATH: build it (./dev build) and put "
                          "build/release on PATH, or set its path in the add-on preferences")
    return found


def frame_arguments(frames: Frames) -> list:
    """``--frame``/``--frames`` for ``frames``: None (the shot's own range), one frame, a
    ``range`` (its step too) or a contiguous list of frames."""
    if frames is None:
        return []
    if isinstance(frames, int):
        return ["--frame", str(frames)]
    if isinstance(frames, range):
        if len(frames) == 0 or frames.step < 1:
            raise ValueError(f"frames: {frames} holds no frame")
        last = frames[-1]
        step = f":{frames.step}" if frames.step != 1 else ""
        return ["--frames", f"{frames.start}-{last}{step}"]
    frames = sorted(set(int(f) for f in frames))
    if not frames:
        raise ValueError("frames: an empty list")
    if frames != list(range(frames[0], frames[-1] + 1)):
        raise ValueError(f"frames: {frames} is not a contiguous range (ryanrender takes A-B:STEP)")
    return ["--frames", f"{frames[0]}-{frames[-1]}"]


def parse_progress(line: str, progress: Progress) -> bool:
    """Updates ``progress`` from one stderr line; True when the line was a frame line."""
    m = _PROGRESS.match(line)
    if not m:
        return False
    progress.frame = int(m.group(1))
    progress.done = int(m.group(2))
    progress.total = int(m.group(3))
    return True


def explain_error(stderr: str, lackey_objects: Sequence[str] = ()) -> str:
    """The renderer's error line (``ryanrender: error: ...``) from ``stderr``, with the
    Blender camera named where the key is a lackey's (``lackeys[1]`` is the second lackey
    the add-on wrote, ``lackey_objects[1]``). Without an error line, the last lines."""
    errors = [m.group(1) for m in map(_ERROR.match, stderr.splitlines()) if m]
    if not errors:
        tail = [line for line in stderr.strip().splitlines() if line][-5:]
        return "\n".join(tail) or "ryanrender failed without a message"
    message = errors[-1]
    m = _SHOT_ERROR.match(message)
    if m:
        lackey = _LACKEY_KEY.match(m.group("key"))
        if lackey and int(lackey.group(1)) < len(lackey_objects):
            message += f" (camera '{lackey_objects[int(lackey.group(1))]}')"
    return message


def shot_error_location(message: str) -> Optional[tuple]:
    """``(file, line, key)`` of a shot error message, or None for other errors."""
    m = _SHOT_ERROR.match(message)
    return (m.group("file"), int(m.group("line")), m.group("key")) if m else None


class RenderJob:
    """One ``ryanrender`` run in a child process. ``poll()`` says whether it is still
    running (without blocking); ``wait()`` blocks; ``files()`` is the list of frame files
    written, read from the ``--stats`` file; a failure raises :class:`RenderError`."""

    def __init__(self, executable: str, shot_path: str, output: str, frames: Frames = None,
                 extra: Iterable[str] = (), lackey_objects: Sequence[str] = ()) -> None:
        self.output = os.path.abspath(output)
        self.stats = os.path.join(self.output, ".ryanrender-stats.json")
        self.command = [executable, os.path.abspath(shot_path), "-o", self.output,
                        "--stats", self.stats, *frame_arguments(frames), *extra]
        self.lackey_objects = list(lackey_objects)
        self.progress = Progress()
        self._stderr: list = []
        self._process: Optional[subprocess.Popen] = None
        self._reader: Optional[threading.Thread] = None

    def start(self) -> "RenderJob":
        os.makedirs(self.output, exist_ok=True)
        if os.path.exists(self.stats):
            os.unlink(self.stats)
        try:
            self._process = subprocess.Popen(self.command, stdout=subprocess.DEVNULL,
                                             stderr=subprocess.PIPE, text=True)
        except OSError as e:
            raise RenderError(f"cannot run {self.command[0]}: {e}") from e
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()
        return self

    def _read(self) -> None:
        assert self._process is not None and self._process.stderr is not None
        for line in self._process.stderr:
            self._stderr.append(line)
            parse_progress(line, self.progress)

    def poll(self) -> bool:
        """True while the renderer runs."""
        return self._process is not None and self._process.poll() is None

    def cancel(self) -> None:
        if self.poll():
            self._process.terminate()
            self._process.wait()

    def wait(self) -> list:
        if self._process is None:
            self.start()
        self._process.wait()
        return self.files()

    @property
    def stderr(self) -> str:
        return "".join(self._stderr)

    def _frames(self) -> list:
        """The ``frames`` of the statistics file; raises :class:`RenderError` on a failure."""
        assert self._process is not None
        if self._process.poll() is None:
            raise RenderError("ryanrender is still running")
        if self._reader is not None:
            self._reader.join()
        if self._process.returncode != 0:
            raise RenderError(explain_error(self.stderr, self.lackey_objects))
        with open(self.stats, encoding="utf-8") as f:
            return json.load(f)["frames"]

    def _path(self, path: str) -> str:
        return path if os.path.isabs(path) else os.path.join(self.output, path)

    def files(self) -> list:
        """The files written, frame by frame; raises :class:`RenderError` on a failure."""
        return [self._path(p) for frame in self._frames() for p in frame.get("files", [])]

    def exported(self) -> list:
        """The deformed scenes written (``--export-deformed``), frame by frame."""
        return [self._path(frame["exported"]) for frame in self._frames()
                if frame.get("exported")]
