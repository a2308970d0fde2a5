"""What a column's name says it holds: time, a sensor axis, a reference, on which unit.

Names are split into words at ``_ - . / space`` and lower-to-upper case changes
(``RS_GyrY`` → ``RS``, ``Gyr``, ``Y``; ``left_sensor/acc_x`` → ``left``, ``sensor``,
``acc``, ``x``). A sensor axis is a sensor word followed by ``x``/``y``/``z``, apart or
joined (``acc_x``, ``GyrX``, ``Ax``, ``Hz``); the remaining words name the unit: a side
(``left``, ``R``), a segment (``shank``, ``thigh``, ``foot``, ``arm``, ``trunk`` …) or a
GaitWatch code (``RS`` right shank … ``TR`` trunk). A unit in brackets or parentheses at
the end (``acc_x [m/s^2]``, ``Gyroscope X (deg/s)``, ``Time (ms)``) is split off first and
read as the unit the values are in (:data:`STATED_UNITS`). Every table of words is here, once.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

Side = str  # "left" | "right" | "center"

SENSOR_WORDS: dict[str, str] = {
    **dict.fromkeys(("acc", "accel", "acceleration", "accelerometer", "a"), "acc"),
    **dict.fromkeys(("gyr", "gyro", "gyroscope", "g", "angvel", "omega", "w"), "gyr"),
    **dict.fromkeys(("mag", "magn", "magnetometer", "compass", "h", "m", "b"), "mag"),
}
#: Words of a time column and the unit they imply (None: decided from the values).
TIME_WORDS: dict[str, str | None] = {
    **dict.fromkeys(("time", "t", "timestamp", "ts", "elapsed"), None),
    **dict.fromkeys(("s", "sec", "secs", "seconds"), "s"),
    **dict.fromkeys(("ms", "millis", "msec", "milliseconds"), "ms"),
    **dict.fromkeys(("us", "micros", "usec", "microseconds"), "us"),
    **dict.fromkeys(
        ("counter", "count", "cnt", "sample", "samples", "nsamples", "idx", "index", "seq"),
        "samples",
    ),
}
REFERENCE_WORDS = frozenset(
    ("angle", "pot", "potentiometer", "ref", "reference", "truth", "label", "annotation",
     "event", "marker", "trigger")
)  # fmt: skip
AUX_WORDS: dict[str, str] = {
    **dict.fromkeys(("temp", "temperature"), "temperature"),
    **dict.fromkeys(("bat", "battery", "vbat", "anbat", "voltage"), "battery"),
}
PRESSURE_WORDS = frozenset(("pressure", "press", "fsr", "force", "grf", "load"))
SIDE_WORDS: dict[str, Side] = {
    **dict.fromkeys(("left", "l", "lt", "lft"), "left"),
    **dict.fromkeys(("right", "r", "rt", "rgt"), "right"),
}
SEGMENT_WORDS: dict[str, str] = {
    **dict.fromkeys(("shank", "shin", "tibia", "calf", "ankle"), "shank"),
    **dict.fromkeys(("thigh", "femur"), "thigh"),
    **dict.fromkeys(("foot", "feet", "shoe", "insole"), "foot"),
    **dict.fromkeys(("arm", "wrist", "forearm", "hand"), "arm"),
    **dict.fromkeys(
        ("trunk", "back", "lowerback", "lumbar", "pelvis", "sacrum", "chest", "sternum",
         "torso", "waist", "hip"),
        "trunk",
    ),
    "head": "head",
}  # fmt: skip
#: GaitWatch-style two-letter unit codes (side, segment).
UNIT_CODES: dict[str, tuple[Side, str]] = {
    "rs": ("right", "shank"),
    "ls": ("left", "shank"),
    "rt": ("right", "thigh"),
    "lt": ("left", "thigh"),
    "ra": ("right", "arm"),
    "la": ("left", "arm"),
    "rf": ("right", "foot"),
    "lf": ("left", "foot"),
    "tr": ("center", "trunk"),
}
#: Units a name states, as written (case kept: ``g`` is gravity, ``G`` gauss), and how
#: GaitScope writes them (:data:`gaitscope.constants.UNIT_TO_SI`; ``s``/``ms``/``us`` for time).
STATED_UNITS: dict[str, str] = {
    "g": "g", "G": "G", "mg": "mg", "N": "N",
    **dict.fromkeys(("m/s^2", "m/s2", "m/s²", "m s^-2", "m*s^-2", "ms^-2", "m s-2", "m/s/s",
                     "m/sec^2", "m/sec2", "mps2"), "m/s^2"),
    **dict.fromkeys(("deg/s", "°/s", "º/s", "dps", "deg s^-1", "deg s-1", "deg/sec",
                     "degree/s", "degrees/s", "°s^-1"), "deg/s"),
    **dict.fromkeys(("rad/s", "rad s^-1", "rad s-1", "rad/sec", "rads^-1"), "rad/s"),
    **dict.fromkeys(("uT", "µT", "μT", "microtesla"), "uT"),
    **dict.fromkeys(("gauss", "Gauss", "Gs"), "G"),
    **dict.fromkeys(("deg", "°", "degrees"), "deg"),
    "rad": "rad",
    **dict.fromkeys(("counts", "count", "LSB", "lsb", "raw", "adc", "ADC", "digits"), "counts"),
    **dict.fromkeys(("s", "sec", "secs", "seconds"), "s"),
    **dict.fromkeys(("ms", "msec", "millis", "milliseconds"), "ms"),
    **dict.fromkeys(("us", "µs", "μs", "usec", "microseconds"), "us"),
}  # fmt: skip
#: Words that say nothing about the unit.
FILLER_WORDS = frozenset(("sensor", "imu", "raw", "data", "unit", "node", "device", "value"))

#: Side letters of three-character codes (``GDX``: gyroscope, right, X; ``PI1``: pressure,
#: left, cell 1): L/R, and D/I (Spanish derecho/izquierdo, as the ECnsole insoles write).
CODE_SIDES: dict[str, Side] = {"l": "left", "i": "left", "r": "right", "d": "right"}
_CODE_AXIS = re.compile(r"^(?P<sensor>[aghm])(?P<side>[lrdi])(?P<axis>[xyz])$")
_CODE_CELL = re.compile(r"^p(?P<side>[lrdi])(?P<cell>\d{1,2})$")

_UNIT_SUFFIX = re.compile(r"\s*[\[(]\s*(?P<unit>[^\[\]()]*?)\s*[\])]\s*$")
_SPLIT = re.compile(r"[_\-./\s]+")
_CAMEL = re.compile(r"(?<=[a-z0-9])(?=[A-Z])")
_JOINED_AXIS = re.compile(r"^(?P<sensor>[a-z]+?)(?P<axis>[xyz])$")


def split_unit(name: str) -> tuple[str, str | None]:
    """``name`` without a unit in brackets or parentheses at its end, and that unit as written
    (``"acc_x [m/s^2]"`` → ``("acc_x", "m/s^2")``; None when the name ends in none)."""
    m = _UNIT_SUFFIX.search(name)
    if m is None or not m["unit"] or not name[: m.start()].strip():
        return name, None
    return name[: m.start()].rstrip(), m["unit"]


def words(name: str) -> list[str]:
    """The lower-case words of a column name."""
    out: list[str] = []
    for part in _SPLIT.split(name.strip()):
        out += [w.lower() for w in _CAMEL.split(part) if w]
    return out


@dataclass(frozen=True)
class NameGuess:
    """What a name says (None: it does not say)."""

    role: str | None = None  # "time", "sensor"
    sensor: str | None = None  # acc, gyr, mag, pressure, reference, aux
    axis: str | None = None
    time_unit: str | None = None
    side: Side | None = None
    segment: str | None = None
    unit_words: tuple[str, ...] = ()
    reason: str = ""
    #: The unit the name states (GaitScope's spelling, :data:`STATED_UNITS`), or None.
    stated_unit: str | None = None
    #: That unit as the name writes it, also when GaitScope does not know it (``[LSB/g]``).
    written_unit: str | None = None


def _unit_of(rest: list[str]) -> tuple[Side | None, str | None, tuple[str, ...]]:
    side: Side | None = None
    segment: str | None = None
    other: list[str] = []
    for w in rest:
        if w in UNIT_CODES and side is None and segment is None:
            side, segment = UNIT_CODES[w]
        elif w in SIDE_WORDS and side is None:
            side = SIDE_WORDS[w]
        elif w in SEGMENT_WORDS and segment is None:
            segment = SEGMENT_WORDS[w]
        elif w not in FILLER_WORDS:
            other.append(w)
    return side, segment, tuple(other)


def _sensor_axis(ws: list[str]) -> tuple[str, str, int] | None:
    """(sensor, axis, words used) from the end of ``ws``."""
    if len(ws) >= 2 and ws[-1] in ("x", "y", "z") and ws[-2] in SENSOR_WORDS:
        return SENSOR_WORDS[ws[-2]], ws[-1], 2
    m = _JOINED_AXIS.match(ws[-1]) if ws else None
    if m and m["sensor"] in SENSOR_WORDS:
        return SENSOR_WORDS[m["sensor"]], m["axis"], 1
    return None


def guess_from_name(name: str) -> NameGuess:
    """What the column name ``name`` says about its content (and the unit it states)."""
    bare, written = split_unit(name)
    guess = _guess_from_words(name, words(bare))
    if written is None:
        return guess
    stated = STATED_UNITS.get(written)
    if guess.role == "time" and stated in ("s", "ms", "us"):
        guess = replace(guess, time_unit=stated)
    said = f", in {stated}" if stated else f", in {written!r} (a unit GaitScope does not know)"
    reason = guess.reason + said if guess.reason else ""
    return replace(guess, stated_unit=stated, written_unit=written, reason=reason)


def _guess_from_words(name: str, ws: list[str]) -> NameGuess:
    if not ws:
        return NameGuess()
    if len(ws) == 1 and (m := _CODE_AXIS.match(ws[0])):
        code_sensor, code_side = SENSOR_WORDS[m["sensor"]], CODE_SIDES[m["side"]]
        why = f"name {name!r}: {code_sensor} {m['axis']}, {code_side} (sensor-side-axis code)"
        return NameGuess("sensor", code_sensor, m["axis"], None, code_side, None, (), why)
    if len(ws) == 1 and (m := _CODE_CELL.match(ws[0])):
        code_side = CODE_SIDES[m["side"]]
        why = f"name {name!r}: pressure cell {m['cell']}, {code_side} foot"
        return NameGuess("sensor", "pressure", f"p{m['cell']}", None, code_side, "foot", (), why)
    found = _sensor_axis(ws)
    if found is not None:
        sensor, axis, used = found
        side, segment, other = _unit_of(ws[:-used])
        return NameGuess(
            "sensor", sensor, axis, None, side, segment, other, f"name {name!r}: {sensor} {axis}"
        )
    for i, w in enumerate(ws):
        rest = ws[:i] + ws[i + 1 :]
        if w in TIME_WORDS and (w not in ("s", "t") or len(ws) == 1):
            unit = TIME_WORDS[w] or next((TIME_WORDS[r] for r in rest if TIME_WORDS.get(r)), None)
            return NameGuess("time", time_unit=unit, reason=f"name {name!r}: time")
        if w in REFERENCE_WORDS:
            side, segment, other = _unit_of(rest)
            return NameGuess("sensor", "reference", w, None, side, segment, (),
                             f"name {name!r}: a reference ({w})")  # fmt: skip
        if w in AUX_WORDS:
            side, segment, other = _unit_of(rest)
            return NameGuess("sensor", "aux", AUX_WORDS[w], None, side, segment, (),
                             f"name {name!r}: {AUX_WORDS[w]}")  # fmt: skip
        if w in PRESSURE_WORDS:
            side, segment, other = _unit_of(rest)
            cell = "_".join(other) or "cell"
            return NameGuess("sensor", "pressure", cell, None, side, segment or "foot", (),
                             f"name {name!r}: a pressure cell")  # fmt: skip
    return NameGuess()
