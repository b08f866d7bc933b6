"""Writing ryanrender shot files (docs/shot-format.md) from plain Python values.

No bpy here: the add-on gathers a Blender scene into dicts, lists, numbers, strings and
:class:`Keys`, and this module turns them into the YAML text of a shot file. Being plain
Python it is unit-tested outside Blender (tests/blender/test_shot.py).
"""

from __future__ import annotations

import json
import math
import os
import re
import struct
import tempfile
from dataclasses import dataclass
from typing import Any, Optional, Sequence, Union

Number = Union[int, float]
Value = Union[Number, tuple]

# YAML 1.1 words that a plain scalar would turn into booleans or null.
_YAML_WORDS = {"y", "n", "yes", "no", "true", "false", "on", "off", "null", "~"}
_PLAIN = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")
_FLOW_WIDTH = 96


@dataclass(frozen=True)
class Keys:
    """A keyed value (shot-format.md "Keyframes"): ``[frame, value]`` pairs, frames
    strictly increasing, and the interpolation (``step`` or ``linear`` here)."""

    keys: tuple
    interp: str = "linear"


def same(a: Value, b: Value, tolerance: float = 1e-6) -> bool:
    """Whether two numbers (or vectors of the same length) are equal within ``tolerance``,
    relative to their size where they are larger than 1."""
    if isinstance(a, tuple) or isinstance(b, tuple):
        return len(a) == len(b) and all(same(x, y, tolerance) for x, y in zip(a, b))
    return abs(a - b) <= tolerance * max(1.0, abs(a), abs(b))


def _lerp(a: Value, b: Value, u: float) -> Value:
    if isinstance(a, tuple):
        return tuple(_lerp(x, y, u) for x, y in zip(a, b))
    return a + (b - a) * u


def curve(samples: Sequence[tuple], step: bool = False,
          tolerance: float = 1e-6) -> Union[Value, Keys]:
    """The value of ``samples`` (``(frame, value)`` pairs, one per frame, frames
    increasing) as the shot writes it: a constant when every sample is the same, else the
    fewest keys that give every sample back at its frame.

    ``step``: a key where the value changes, interpolated ``step`` (a Blender F-Curve of
    constant keyframes). Otherwise ``linear`` keys, dropping every sample that lies on the
    line between the keys around it, so a linear F-Curve gives back its own keyframes and
    any other curve one key per frame where it bends.
    """
    if not samples:
        raise ValueError("curve: no samples")
    first = samples[0][1]
    if all(same(v, first, tolerance) for _, v in samples):
        return first
    if step:
        keys = [samples[0]]
        for frame, value in samples[1:]:
            if not same(value, keys[-1][1], tolerance):
                keys.append((frame, value))
        return Keys(tuple(keys), "step")
    keys = [samples[0]]
    start = 0
    for end in range(2, len(samples)):
        f0, v0 = samples[start]
        f1, v1 = samples[end]
        on_line = all(
            same(samples[i][1], _lerp(v0, v1, (samples[i][0] - f0) / (f1 - f0)), tolerance)
            for i in range(start + 1, end))
        if not on_line:
            start = end - 1
            keys.append(samples[start])
    keys.append(samples[-1])
    return Keys(tuple(keys), "linear")


def shot_name(text: str, fallback: str = "shot") -> str:
    """A name the shot format takes for ``shot:`` and ``lackeys[i].name``: letters, digits,
    ``_`` and ``-``, anything else as ``_`` (``Camera.001`` becomes ``Camera_001``)."""
    name = re.sub(r"[^A-Za-z0-9_\-]", "_", text)
    return name or fallback


def unique_names(texts: Sequence[str], reserved: Sequence[str] = ("boss",)) -> list:
    """:func:`shot_name` of each text, made unique (``_2``, ``_3``, ...) and never one of
    ``reserved`` (a lackey may not be called ``boss``)."""
    taken = {r.lower() for r in reserved}
    names = []
    for text in texts:
        base = shot_name(text, "lackey")
        name, n = base, 1
        while name.lower() in taken:
            n += 1
            name = f"{base}_{n}"
        taken.add(name.lower())
        names.append(name)
    return names


def weight_attribute(lackey: str) -> str:
    """The glTF attribute that carries a lackey's painted weights: ``_WEIGHT_`` and the
    name upper-cased, any character but A-Z, 0-9 and ``_`` as ``_``, the spelling
    ``--export-deformed`` uses for the same lackey (docs/views.md)."""
    return "_WEIGHT_" + re.sub(r"[^A-Z0-9_]", "_", lackey.upper())


def _float_text(x: float) -> str:
    """The shortest text that reads back as the same 32-bit float (Blender's values are
    floats; 0.1 stays ``0.1``, not ``0.10000000149011612``), without a needless ``.0``."""
    if x == 0:
        return "0"
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    if abs(x) < 3.4e38:
        single = struct.unpack("f", struct.pack("f", x))[0]
        for digits in range(1, 10):
            shortest = float(f"{x:.{digits}g}")
            if struct.unpack("f", struct.pack("f", shortest))[0] == single:
                x = shortest
                break
    text = repr(x)  # positional notation, except below 1e-4 and from 1e16
    return text[:-2] if text.endswith(".0") else text


def scalar(value: Any) -> str:
    """One YAML scalar: a number, ``true``/``false``, or a string (plain where YAML reads it
    back as the same string, else double-quoted)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"not a finite number: {value}")
        return _float_text(value)
    if isinstance(value, str):
        if _PLAIN.match(value) and value.lower() not in _YAML_WORDS:
            return value
        return json.dumps(value, ensure_ascii=False)
    raise TypeError(f"cannot write {type(value).__name__} {value!r} in a shot")


def _is_scalar(value: Any) -> bool:
    return isinstance(value, (bool, int, float, str))


def _flow(value: Any) -> Optional[str]:
    """``value`` on one line (``[1, 2]``, ``{a: 1}``), or None where it needs blocks."""
    if _is_scalar(value):
        return scalar(value)
    if isinstance(value, Keys):
        keys = ", ".join(f"[{scalar(f)}, {_flow(v)}]" for f, v in value.keys)
        return f"{{keys: [{keys}], interp: {value.interp}}}"
    if isinstance(value, (list, tuple)):
        parts = [_flow(v) for v in value]
        if any(p is None for p in parts) or any(isinstance(v, dict) for v in value):
            return None
        return "[" + ", ".join(parts) + "]"
    if isinstance(value, dict):
        if any(isinstance(v, (dict, Keys)) for v in value.values()):
            return None
        parts = [_flow(v) for v in value.values()]
        if any(p is None for p in parts):
            return None
        return "{" + ", ".join(f"{scalar(k)}: {p}" for k, p in zip(value, parts)) + "}"
    raise TypeError(f"cannot write {type(value).__name__} {value!r} in a shot")


def _block(value: Any, indent: int) -> list:
    """The lines of a map or list in block style, each indented by ``indent`` spaces."""
    pad = " " * indent
    lines = []
    if isinstance(value, Keys):  # too long for one line: a key per line
        lines.append(f"{pad}keys:")
        lines.extend(f"{pad}  - [{scalar(f)}, {_flow(v)}]" for f, v in value.keys)
        lines.append(f"{pad}interp: {value.interp}")
        return lines
    if isinstance(value, dict):
        for key, item in value.items():
            flow = _flow(item)
            if flow is not None and len(pad) + len(str(key)) + len(flow) + 2 <= _FLOW_WIDTH:
                lines.append(f"{pad}{scalar(key)}: {flow}")
            else:
                lines.append(f"{pad}{scalar(key)}:")
                lines.extend(_block(item, indent + 2))
        return lines
    for item in value:
        flow = _flow(item)
        if flow is not None and len(pad) + len(flow) + 2 <= _FLOW_WIDTH:
            lines.append(f"{pad}- {flow}")
            continue
        inner = _block(item, indent + 2)
        inner[0] = pad + "- " + inner[0][indent + 2:]
        lines.extend(inner)
    return lines


def dump(shot: dict, comment: str = "") -> str:
    """The YAML text of a shot: ``shot`` is a dict in the order the keys are to be written;
    values are numbers, booleans, strings, lists, dicts and :class:`Keys`. ``comment``
    lines go on top, each as ``# ...``."""
    header = "".join(f"# {line}\n" if line else "#\n" for line in comment.splitlines())
    return header + "\n".join(_block(shot, 0)) + "\n"


def write(path: str, text: str) -> None:
    """Writes ``text`` to ``path`` through a temporary in the same folder and a rename, as
    the renderer writes its frames: a reader never sees half a shot."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.tmp-", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
