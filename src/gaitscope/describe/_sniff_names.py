"""What a column's name says it holds: time, a sensor axis, a reference, on which unit.

Names are split into words at ``_ - . / space`` and lower-to-upper case changes
(``RS_GyrY`` → ``RS``, ``Gyr``, ``Y``; ``left_sensor/acc_x`` → ``left``, ``sensor``,
``acc``, ``x``). A sensor axis is a sensor word followed by ``x``/``y``/``z``, apart or
joined (``acc_x``, ``GyrX``, ``Ax``, ``Hz``), with at most a range word between them
(Shimmer's ``Accel_LN_X``, ``Accel_WR_X``: low-noise, wide-range) and calibration words
after them (``Gyro_X_CAL``); a pressure word with a barometer word (``Pressure_BMP280``) is
air pressure, an auxiliary channel, not a foot's cell; the remaining words name the unit: a
side (``left``, ``R``), a segment (``shank``, ``thigh``, ``foot``, ``arm``, ``trunk`` …) or a
GaitWatch code (``RS`` right shank … ``TR`` trunk). The tables of words are all here.

The unit the values are in, where the header states it (:data:`STATED_UNITS`), is read
from one of three places, the first found:

1. a row of units under the names (``ms``, ``m/(s^2)``, ``deg/s``, ``local_flux*``: Shimmer's
   Consensys export; :mod:`gaitscope.describe._sniff_header` finds such rows);
2. brackets or parentheses at the name's end (``acc_x [m/s^2]``, ``Gyroscope X (deg/s)``,
   ``Time (ms)``);
3. the name's last word, or last two or three words (:data:`LAST_WORD_UNITS`:
   ``acc_x_g``, ``AccX_mg``, ``gyro_x_dps``, ``gyr_y_rad_s``, ``mag_x_uT``, ``accel_x_ms2``,
   ``time_ms``, ``t_s``).

The last word is ambiguous: ``g`` is a gyroscope word and gravity, ``m``/``h``/``b``
magnetometer words, ``s``/``t`` time words, ``ms`` milliseconds (``ms2`` m/s²). So a
last word counts as a unit only where **the rest of the name already names a sensor axis
(accelerometer, gyroscope or magnetometer, sensor and axis both) or a time column**:
``acc_x_g`` is an accelerometer's x in g, but ``g_x`` is the gyroscope's x (its last word is
the axis), ``acc_g`` names no axis (no unit is read; the column stays unknown) and ``x_g`` no
sensor. ``t_s`` is time in seconds (``t`` alone names time); ``gyro_x_s`` is a gyroscope axis
whose last word is no gyroscope unit (left out, as a bracketed ``(s)`` would be), and so is
``acc_x_ms`` (milliseconds, not m/s). ``m``,
``h`` and ``b`` are no units, so ``acc_x_m`` stays unknown as before and ``m_x`` is the
magnetometer's x. Case decides where it matters and only there: ``g`` gravity, ``G`` gauss
(read as gravity on an accelerometer, as in brackets), ``mg`` milli-g; ``MG`` or ``mG``
(milli-g or milligauss?) is a unit word GaitScope does not know (the axis is still read,
the unit not); every other unit word is read in any case (``DPS``, ``UT``, ``MS``).
``raw``/``counts``/``lsb``/``adc`` say counts; ``cal`` says calibrated, no unit.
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
#: Words that make a pressure column a barometer's (an auxiliary channel, not a foot's cell:
#: Shimmer's ``Pressure_BMP280_CAL``). Not ``air``: pneumatic insoles measure the air pressure
#: in bladders under the foot (``air_bladder_pressure_L`` is a foot's cell).
BAROMETER_WORDS = frozenset(
    ("baro", "barometer", "barometric", "atmospheric", "bmp085", "bmp180",
     "bmp280", "bmp388", "bmp390", "bme280", "lps22", "lps22hb", "ms5611", "dps310")
)  # fmt: skip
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
#: Arbitrary units: values with a scale nobody states (Shimmer's magnetometer ``local_flux``
#: is neither µT nor gauss). Never guessed from the values' size: the proposal asks for it.
ARBITRARY_UNIT = "arbitrary"
#: Units a row under the names may state beyond :data:`STATED_UNITS` (a trailing ``*``,
#: Consensys's mark of default calibration parameters, is dropped first).
ROW_UNITS: dict[str, str] = {
    **dict.fromkeys(("m/(s^2)", "m/(s²)", "m/(s*s)", "(m/s^2)"), "m/s^2"),
    **dict.fromkeys(("deg/(s)", "degrees/sec", "°/sec"), "deg/s"),
    "raw": "counts",
    **dict.fromkeys(("local_flux", "local flux", "a.u.", "au", "arb. units", "arbitrary"),
                    ARBITRARY_UNIT),
}  # fmt: skip
#: Words a row under the names may hold that say whether values are calibrated, not their
#: unit (``RAW`` does say counts: :data:`STATED_UNITS`).
CALIBRATION_WORDS = frozenset(("cal", "calibrated", "uncal", "uncalibrated", "raw"))
#: Cells of a unit row that state no unit.
NO_UNIT_WORDS = frozenset(("no_units", "no units", "none", "n/a", "na", "-", "unitless"))
#: Units GaitScope reads nothing from, which still mark a row of units (a Shimmer's GSR,
#: PPG, pressure, temperature and battery columns).
OTHER_UNIT_WORDS = frozenset(
    ("mv", "v", "ma", "kohms", "kohm", "ohms", "ohm", "us", "µs", "ks", "ms", "kpa", "pa",
     "hpa", "mbar", "bar", "%", "c", "°c", "degc", "degrees celsius", "celsius", "k", "bpm",
     "hz", "rpm", "mmhg", "m", "mm", "cm", "lux")
)  # fmt: skip
#: Units of forces, moments and lengths: a column stating one is no IMU axis, whatever its
#: name (a force plate's moment ``Mx`` in ``N.mm`` is not a magnetometer's x).
NON_IMU_UNIT_WORDS = frozenset(
    ("n", "kn", "n.mm", "n.m", "nm", "nmm", "n*m", "n·m", "n mm", "n m", "kg", "lbf", "lb",
     "mm", "cm", "m", "kpa", "pa", "hpa", "mbar", "mv", "v", "ma", "%", "c", "°c", "degc",
     "bpm", "lux")
)  # fmt: skip
#: Units a name's last word (or last two or three, joined by ``_``) states, written exactly
#: so where case matters (``g`` gravity, ``G`` gauss, ``mg`` milli-g).
LAST_WORD_UNITS_EXACT: dict[str, str] = {
    "g": "g", "G": "G", "mg": "mg", "uT": "uT", "µT": "uT", "μT": "uT",
}  # fmt: skip
#: Those whose meaning depends on case: written otherwise (``MG``, ``mG``: milli-g or
#: milligauss?) they are read as a unit word GaitScope does not know.
CASE_DEPENDENT_UNITS = frozenset(("mg",))
#: The same, in any case (looked up in lower case).
LAST_WORD_UNITS: dict[str, str] = {
    **dict.fromkeys(("ms2", "mps2", "m_s2", "m_s_2", "m_s^2", "mss", "m_s_s", "ms_2"), "m/s^2"),
    **dict.fromkeys(("dps", "degps", "deg_s", "deg_per_s", "degpersec"), "deg/s"),
    **dict.fromkeys(("rads", "radps", "rad_s", "rad_per_s", "radpersec"), "rad/s"),
    **dict.fromkeys(("ut", "microtesla"), "uT"),
    "gauss": "G",
    **dict.fromkeys(("s", "sec", "secs", "seconds"), "s"),
    **dict.fromkeys(("ms", "msec", "millis", "milliseconds"), "ms"),
    **dict.fromkeys(("us", "usec", "micros", "microseconds"), "us"),
    **dict.fromkeys(("counts", "lsb", "adc"), "counts"),
}  # fmt: skip
#: Words after a sensor axis that say how the values were processed, not their unit
#: (Shimmer's ``_CAL``; ``acc_x_raw`` is as often unfiltered g as converter counts, so the
#: values decide).
TRAILING_CALIBRATION_WORDS = frozenset(("cal", "calibrated", "raw", "uncal", "uncalibrated"))
#: Words between a sensor word and its axis (Shimmer's ``Accel_LN_X``, ``Accel_WR_X``).
RANGE_WORDS = frozenset(("ln", "wr"))

#: Side letters of three-character codes (``GDX``: gyroscope, right, X; ``PI1``: pressure,
#: left, cell 1): L/R, and D/I (Spanish derecho/izquierdo, as the ECnsole insoles write).
CODE_SIDES: dict[str, Side] = {"l": "left", "i": "left", "r": "right", "d": "right"}
_CODE_AXIS = re.compile(r"^(?P<sensor>[aghm])(?P<side>[lrdi])(?P<axis>[xyz])$")
_CODE_CELL = re.compile(r"^p(?P<side>[lrdi])(?P<cell>\d{1,2})$")

_UNIT_SUFFIX = re.compile(r"\s*[\[(]\s*(?P<unit>[^\[\]()]*?)\s*[\])]\s*$")
_SPLIT = re.compile(r"[_\-./\s]+")
_WORD = re.compile(r"[^_\-./\s]+")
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
    ranged = len(ws) >= 3 and ws[-2] in RANGE_WORDS and ws[-3] in SENSOR_WORDS
    if ranged and ws[-1] in ("x", "y", "z"):
        return SENSOR_WORDS[ws[-3]], ws[-1], 3
    m = _JOINED_AXIS.match(ws[-1]) if ws else None
    if m and m["sensor"] in SENSOR_WORDS:
        return SENSOR_WORDS[m["sensor"]], m["axis"], 1
    return None


#: :data:`STATED_UNITS` in lower case, for cells written in another case (``Seconds``,
#: ``DEG/S``, ``UT``), without the units whose case is their meaning (``g``/``G``, ``mg``).
_STATED_ANY_CASE = {
    k.lower(): v for k, v in STATED_UNITS.items() if k.lower() not in ("g", "mg", "gs")
}


def clean_cell(cell: str) -> str:
    """A header cell without the spaces and quotes around it and Consensys's trailing ``*``."""
    return cell.strip().strip('"').strip().rstrip("*").strip()


def unit_in_cell(cell: str) -> str | None:
    """The unit a header cell (a bracketed unit, a unit row's cell) writes, in GaitScope's
    spelling (None when GaitScope does not know it). Case matters only where it is the
    meaning: ``g`` gravity, ``G`` gauss, ``mg`` milli-g."""
    text = clean_cell(cell)
    lower = text.lower()
    return (
        STATED_UNITS.get(text)
        or ROW_UNITS.get(text)
        or ROW_UNITS.get(lower)
        or _STATED_ANY_CASE.get(lower)
    )


def _last_word_unit(bare: str) -> tuple[str, str, str | None] | None:
    """(the name before it, the unit as written, GaitScope's spelling) when the name's last
    one to three words are a unit of :data:`LAST_WORD_UNITS` (the longest first); the
    spelling is None for a case-dependent unit written in another case (``MG``)."""
    parts = list(_WORD.finditer(bare))
    for k in (3, 2, 1):
        if len(parts) <= k:  # the unit cannot be all of the name
            continue
        joined = "_".join(p[0] for p in parts[-k:])
        stated = LAST_WORD_UNITS_EXACT.get(joined) or LAST_WORD_UNITS.get(joined.lower())
        if stated is not None or joined.lower() in CASE_DEPENDENT_UNITS:
            start = parts[-k].start()
            return bare[:start].rstrip("_-./ \t"), bare[start : parts[-1].end()], stated
    return None


def _names_an_axis_or_time(guess: NameGuess) -> bool:
    return guess.role == "time" or (
        guess.role == "sensor"
        and guess.sensor in ("acc", "gyr", "mag")
        and guess.axis in ("x", "y", "z")
    )


def _unit_as_last_word(name: str, bare: str) -> tuple[str, str, str | None] | None:
    """:func:`_last_word_unit` where it counts: the rest of the name names a sensor axis or
    time (the module's rule for ambiguous last words)."""
    found = _last_word_unit(bare)
    if found is None or not _names_an_axis_or_time(_guess_from_words(name, words(found[0]))):
        return None
    return found


def name_without_unit(name: str) -> str:
    """``name`` without the unit it states in brackets or as its last word(s), as
    :func:`guess_from_name` reads it (``acc_x [g]`` and ``acc_x_g`` → ``acc_x``)."""
    bare, written = split_unit(name)
    found = _unit_as_last_word(name, bare) if written is None else None
    return found[0] if found is not None else bare


def guess_from_name(name: str, unit_cell: str | None = None) -> NameGuess:
    """What the column name ``name`` says about its content (and the unit it states).

    ``unit_cell`` is what the header's rows of units under the names say for the column
    (:func:`gaitscope.describe._sniff_header.column_unit`), when it has such rows: it states
    the unit, before brackets or a last word in the name.
    """
    bare, written = split_unit(name)
    stated = unit_in_cell(written) if written is not None else None
    if written is None and (found := _unit_as_last_word(name, bare)) is not None:
        bare, written, stated = found
    if unit_cell is not None:
        written, stated = unit_cell, unit_in_cell(unit_cell)
    guess = _guess_from_words(name, words(bare))
    if written is None:
        return guess
    if _names_an_axis_or_time(guess) and guess.role == "sensor" and _non_imu(written, stated):
        return NameGuess(
            "sensor", "aux", None, None, guess.side, guess.segment, guess.unit_words,
            f"name {name!r} in {written!r}: a force, moment or length, not an IMU axis",
        )  # fmt: skip
    if guess.role == "time" and stated in ("s", "ms", "us"):
        guess = replace(guess, time_unit=stated)
    row = " (the unit row)" if unit_cell is not None else ""
    if stated == ARBITRARY_UNIT:
        said = f", in {written!r}{row}: arbitrary units, no scale stated"
    elif stated:
        said = f", in {stated}{row}"
    else:
        said = f", in {written!r}{row} (a unit GaitScope does not know)"
    reason = guess.reason + said if guess.reason else ""
    return replace(guess, stated_unit=stated, written_unit=written, reason=reason)


def _non_imu(written: str, stated: str | None) -> bool:
    """Whether a stated unit is one no accelerometer, gyroscope or magnetometer reads in."""
    return stated == "N" or clean_cell(written).lower() in NON_IMU_UNIT_WORDS


def _guess_from_words(name: str, ws: list[str]) -> NameGuess:
    while len(ws) > 1 and ws[-1] in TRAILING_CALIBRATION_WORDS:
        ws = ws[:-1]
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
        if w in PRESSURE_WORDS and any(r in BAROMETER_WORDS for r in rest):
            side, segment, other = _unit_of(rest)
            return NameGuess("sensor", "aux", "air_pressure", None, side, segment, (),
                             f"name {name!r}: air pressure (a barometer)")  # fmt: skip
        if w in PRESSURE_WORDS:
            side, segment, other = _unit_of(rest)
            cell = "_".join(other) or "cell"
            return NameGuess("sensor", "pressure", cell, None, side, segment or "foot", (),
                             f"name {name!r}: a pressure cell")  # fmt: skip
    return NameGuess()
