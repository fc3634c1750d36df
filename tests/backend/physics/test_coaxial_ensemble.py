"""The compiled ensemble integrator against the SciPy reference of the full equations."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from spinlab.physics.coaxial_ensemble import integrate_ensemble
from spinlab.physics.coaxial_equations import simulate_coaxial
from spinlab.physics.coaxial_params import ParameterValueError
from spinlab.physics.coaxial_presets import paper_example


@pytest.mark.parametrize(
    "changes",
    [{}, {"r0_rad_s": 0.6, "s0_rad": 1.2, "phi0_rad": -0.4}, {"m_delta_n_m": 0.03}],
)
def test_ensemble_matches_solve_ivp_cell_by_cell(changes: dict[str, float]) -> None:
    base = replace(paper_example(), **changes)
    da = np.array([0.0, 0.5, 1.0, 0.2, 0.9, 1e-3])
    dc = np.array([0.0, 0.05, 0.3, 0.25, 0.01, 0.0])
    ens = integrate_ensemble(base, da, dc, n_samples=251, keep_states=True)
    assert ens.success and ens.message == "ok"
    assert ens.states is not None
    for i in range(da.size):
        ref = simulate_coaxial(
            replace(base, delta_a=da[i], delta_c=dc[i]),
            n_samples=251,
            rtol=1e-12,
            atol=1e-14,
        )
        np.testing.assert_allclose(ens.theta[i], ref.theta, atol=5e-9)
        np.testing.assert_allclose(ens.states[i, :, 4], ref.gamma, atol=5e-9)
        np.testing.assert_allclose(ens.states[i, :, 0], ref.p2, atol=5e-9)
        np.testing.assert_allclose(ens.states[i, :, 3], ref.sigma, rtol=1e-9)
        assert ens.mean_theta2[i] == pytest.approx(ref.mean_theta2, abs=1e-10)
        assert ens.mean_theta2_small_angle[i] == pytest.approx(
            ref.mean_theta2_small_angle, abs=1e-10
        )
        assert ens.final_theta[i] == pytest.approx(ref.final_theta, abs=5e-9)
        assert ens.max_theta[i] == pytest.approx(ref.max_theta, abs=5e-9)
        # Equal peaks recur every nutation period, so only the peak value is compared.
        assert 0.0 <= ens.t_max_theta[i] <= base.burn_time_s


def test_metrics_only_run_equals_sampled_run() -> None:
    base = paper_example()
    da, dc = [0.3, 0.8], [0.1, 0.05]
    a = integrate_ensemble(base, da, dc)
    b = integrate_ensemble(base, da, dc, n_samples=101)
    assert a.theta.shape == (2, 0) and a.states is None
    np.testing.assert_allclose(a.final_state, b.final_state, rtol=0, atol=1e-14)
    np.testing.assert_allclose(a.max_theta, b.max_theta, atol=1e-14)
    np.testing.assert_allclose(b.theta[:, -1], b.final_theta, atol=1e-14)


def test_tighter_tolerance_converges() -> None:
    base = paper_example()
    loose = integrate_ensemble(base, [0.5], [0.05], n_samples=101, rtol=1e-8, atol=1e-10)
    tight = integrate_ensemble(base, [0.5], [0.05], n_samples=101, rtol=1e-12, atol=1e-14)
    default = integrate_ensemble(base, [0.5], [0.05], n_samples=101)
    e_loose = np.max(np.abs(loose.theta - tight.theta))
    e_default = np.max(np.abs(default.theta - tight.theta))
    assert e_default < 5e-9
    assert e_default < e_loose / 10
    assert int(tight.nfev[0]) > int(default.nfev[0]) > int(loose.nfev[0])


@pytest.mark.parametrize(
    ("da", "dc", "field"),
    [
        ([2.5], [0.0], "delta_a"),
        ([0.0], [0.9], "delta_c"),
        ([np.nan], [0.0], "delta_a"),
        ([0.1, 0.2], [0.0], "delta_c"),
    ],
)
def test_bad_design_points_name_the_field(da: list[float], dc: list[float], field: str) -> None:
    with pytest.raises(ParameterValueError) as info:
        integrate_ensemble(paper_example(), da, dc)
    assert info.value.field == field


def test_n_samples_of_one_is_rejected() -> None:
    with pytest.raises(ParameterValueError) as info:
        integrate_ensemble(paper_example(), [0.0], [0.0], n_samples=1)
    assert info.value.field == "n_samples"
