"""Number formatting of the report's normative bands (their limits come from the literature
in its own precision: 3 significant digits). Gait values are written by the gait layer's
rule (:mod:`gaitscope.gait._display`), as in the CLI and the app."""

from __future__ import annotations


def sig(x: float, digits: int = 3) -> str:
    """``x`` to ``digits`` significant digits, whole numbers from 10**digits on (never an
    exponent there: "381 ± 122", not "381 ± 1.2e+02")."""
    if abs(x) >= 10**digits:
        return f"{x:.0f}"
    return f"{x:.{digits}g}"
