"""The coaxial workspace's starting point: the §4 example of the paper and its candidates."""

from __future__ import annotations

from spinlab.physics.coaxial_presets import (
    PAPER_DELTA_A_RANGE,
    PAPER_DELTA_C_RANGE,
    PAPER_EXAMPLE_INPUTS,
    PAPER_L0_READING,
    illustrative_candidates,
)
from spinlab.schemas.coaxial import CandidateIn, CoaxialInputs, PresetOut


def preset() -> PresetOut:
    """The §4 example with its map ranges and seven illustrative candidates."""
    return PresetOut(
        inputs=CoaxialInputs.model_validate(dict(PAPER_EXAMPLE_INPUTS)),
        delta_a_range=PAPER_DELTA_A_RANGE,
        delta_c_range=PAPER_DELTA_C_RANGE,
        n_a=64,
        n_c=64,
        metric="mean_theta2",
        candidates=[
            CandidateIn(label=c.label, delta_a=c.delta_a, delta_c=c.delta_c)
            for c in illustrative_candidates()
        ],
        notes=[
            "A₁ = A₂ = 2.5 kg·m², C₁ = 0.9 kg·m², C₂ = 0.3 kg·m², γ₀ = ψ₀ = 0.1 rad, r₀ = 0, "
            "σ₀ = 20 rad/s, s₀ = 0, T = 25 s (§4 of the coaxial paper).",
            PAPER_L0_READING,
            "The candidates are illustrative: the coordinates of the points of Fig. 3 are not "
            "in the text. They are ranked by Δ_A/A − Δ_C/C₁ (4.9), not by their order here.",
        ],
    )
