"""Gait validation (VALIDATION.md, "Gait"): GaitScope beside baselines and peers, same data.

Run from the project root (the peers need their own environment, see VALIDATION.md):

    GAITSCOPE_DATA=../shared/data .venv/bin/python benchmarks/gait_validation.py
    GAITSCOPE_DATA=../shared/data .venv-peers/bin/python benchmarks/gait_validation.py

``--section`` runs one part: ``uniss-shank`` (shank units vs the GAITRite walkway, tuned
leave-one-subject-out; ``uniss-shank-nested`` also chooses the contact filter bands in the
folds; ``uniss-shank-group`` chooses them among the held-out subject's own group, from a grid
that reaches the impact's peak; ``uniss-shank-refine`` refines each contact per stride,
benchmarks/gait_shank_refine.py), ``uniss-back`` (the lower-back unit's steps and cadence, with
and without its gyroscope, with mobgap's default pipeline when it is installed),
``simulator`` (5 seeds against the simulator's truth), and the foot sections of
``benchmarks/gait_feet_validation.py`` (``gaitmap-foot``, ``gaitpdb-pressure``, ``daphnet-fog``,
``simulator-fog``, ``ecnsole``) and ``daphnet-steps``, ``simulator-steps``
(benchmarks/gait_steps_validation.py: the steps of unknown side).
Prints the Markdown tables of VALIDATION.md. Each of this script's own sections is a module of
``gait_sections/``.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from gait_sections.simulator import SIM_LEG_MODEL, section_simulator  # noqa: E402
from gait_sections.uniss_back import section_uniss_back  # noqa: E402
from gait_sections.uniss_shank import (  # noqa: E402
    GROUP_EVENT_GRID,
    NESTED_EVENT_GRID,
    section_uniss_shank,
)

SECTIONS: dict[str, Callable[[], None]] = {
    "simulator": section_simulator,
    "uniss-shank": section_uniss_shank,
    "uniss-shank-nested": lambda: section_uniss_shank(NESTED_EVENT_GRID),
    "uniss-shank-group": lambda: section_uniss_shank(GROUP_EVENT_GRID, same_group=True),
    "uniss-back": section_uniss_back,
}


def _refine_section() -> None:
    """``--section uniss-shank-refine`` (benchmarks/gait_shank_refine.py)."""
    from gait_shank_refine import section_uniss_shank_refine

    section_uniss_shank_refine()


SECTIONS["uniss-shank-refine"] = _refine_section


def _feet_sections() -> dict[str, Callable[[], None]]:
    """The foot-IMU, pressure, freezing and ECnsole sections (gait_feet_validation.py)."""
    from gait_feet_validation import FEET_SECTIONS

    return FEET_SECTIONS


SECTIONS.update(_feet_sections())


def _step_sections() -> dict[str, Callable[[], None]]:
    """Steps whose sides are unknown on Daphnet (gait_steps_validation.py)."""
    from gait_steps_validation import STEP_SECTIONS

    return STEP_SECTIONS


SECTIONS.update(_step_sections())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--section", choices=list(SECTIONS), action="append")
    parser.add_argument(
        "--leg-model", choices=("planted", "hanging"), default="planted",
        help="the simulator's leg model for --section simulator (default planted)",
    )  # fmt: skip
    args = parser.parse_args()
    SIM_LEG_MODEL["leg_model"] = args.leg_model
    for name in args.section or list(SECTIONS):
        SECTIONS[name]()


if __name__ == "__main__":
    main()
