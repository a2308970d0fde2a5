"""The note a parameter adds when it drops values that walking cannot produce."""

from __future__ import annotations


def implausible_note(
    unit_label: str, count: int, what: str, lo: float, hi: float, unit: str
) -> str:
    """``Right Shank: 2 strides with a stride length outside 0.05–3 m (not possible in
    walking) are not reported`` — ``what`` in lower case, the range in ``unit``."""
    strides = "1 stride" if count == 1 else f"{count} strides"
    verb = "is" if count == 1 else "are"
    span = f"{lo:g} to {hi:g}" if lo < 0 else f"{lo:g}–{hi:g}"  # "-30–120" would read badly
    return (f"{unit_label}: {strides} with a {what} outside {span} {unit} (not possible "
            f"in walking) {verb} not reported")  # fmt: skip
