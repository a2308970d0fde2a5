"""Simulated GaitWatch recordings vs the simulator's truth, 5 seeds per walker
(``--section simulator``)."""

from __future__ import annotations

from gait_sections.common import table

SIM_SEEDS = range(1, 6)
SIM_WALKERS = {"default walker": {}, "Parkinsonian preset": {"preset": "parkinson"}}


#: The simulator's leg model for the simulator section (``--leg-model``).
SIM_LEG_MODEL = {"leg_model": "planted"}


def section_simulator() -> None:
    """GaitWatch recordings simulated over 5 seeds per walker, against the simulator's truth."""
    from tests.gait.simulated import score_simulation

    print("### Simulated GaitWatch recordings vs the simulator's truth\n")
    print(f"leg model: {SIM_LEG_MODEL['leg_model']}\n")
    header = ["walker", "seed", "IC mean abs ms", "FC mean abs ms", "stride length MAE %",
              "cadence error steps/min", "arm swing SI: truth / GaitScope %",
              "knee flexion at IC error deg", "freezes in truth", "strides while standing",
              "strides measured / steady in truth"]  # fmt: skip
    rows = []
    for walker, params in SIM_WALKERS.items():
        for seed in SIM_SEEDS:
            sc = score_simulation(seed, duration_s=120.0, **{**params, **SIM_LEG_MODEL})
            rows.append([walker, seed, sc.ic_mae_ms, sc.fc_mae_ms, sc.length_mae_pct,
                         sc.cadence_error_spm, f"{sc.arm_si_truth:.1f} / {sc.arm_si:.1f}",
                         sc.knee_ic_error_deg, sc.freezes, sc.strides_standing,
                         f"{sc.n_measured} / {sc.n_steady}"])  # fmt: skip
    table(header, rows)
