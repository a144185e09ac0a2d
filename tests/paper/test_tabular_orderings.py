"""Small-scale reproductions of source 000's tabular claims (exact gaps, averaged over dataset draws)."""

import numpy as np
import pytest

from ilrl.envs.tabular import lower_bound_rho
from ilrl.tabular.experiments import fit_power_law, gap_samples

N_STATES = 10


def mean_gaps(instance, points, algorithms, n_draws, seed=0):
    gaps = gap_samples(instance, "lower_bound", N_STATES, points, algorithms, n_draws, seed=seed)
    return {label: values.mean(-1) for label, values in gaps.items()}


def test_vail_and_mimic_md_beat_bc_on_long_reset_cliff():
    # Theorem 4: AIL is horizon-free on Reset Cliff, while BC pays |S| H^2 / N
    gaps = mean_gaps("reset_cliff", [(30, 16)], ["bc", "vail", "mimic_md"], n_draws=10)
    assert gaps["bc"][0] > 10.0
    for label in ("vail", "vail_worst", "mimic_md", "mimic_md_worst"):
        assert gaps[label][0] < gaps["bc"][0] / 20


def test_vail_is_horizon_free_on_reset_cliff_while_bc_grows():
    gaps = mean_gaps("reset_cliff", [(10, 16), (40, 16)], ["bc", "vail"], n_draws=10)
    assert gaps["bc"][1] / gaps["bc"][0] > 5.0
    assert gaps["vail_worst"][1] < 1.5 * gaps["vail_worst"][0] + 1e-3


def test_vail_can_be_worse_than_bc_on_standard_imitation():
    # Theorem 3 and Figure 6: on Standard Imitation the optimal set of VAIL holds policies worse than BC;
    # MIMIC-MD's better estimator shrinks that worst case
    gaps = mean_gaps("standard_imitation", [(10, 64)], ["bc", "vail", "mimic_md"], n_draws=30)
    assert gaps["vail_worst"][0] > 1.5 * gaps["bc"][0]
    assert gaps["mimic_md_worst"][0] < gaps["vail_worst"][0]


@pytest.mark.parametrize("instance", ["reset_cliff", "standard_imitation"])
def test_bc_gap_slope_in_n_is_minus_one(instance):
    n_trajectories = np.array([64, 128, 256, 512, 1024])
    gaps = gap_samples(instance, "lower_bound", N_STATES, [(10, int(n)) for n in n_trajectories], ["bc"], 200)
    fit = fit_power_law(n_trajectories, gaps["bc"], 200, np.random.default_rng(0))
    assert -1.1 < fit.slope < -0.9


@pytest.mark.parametrize("instance, low, high", [("reset_cliff", 1.8, 2.1), ("standard_imitation", 0.85, 1.15)])
def test_bc_horizon_exponent(instance, low, high):
    # |S| H^2 / N on Reset Cliff, |S| H / N on Standard Imitation (in the regime m_h H << 1)
    horizons = np.array([4, 8, 16, 32])
    gaps = gap_samples(instance, "lower_bound", N_STATES, [(int(h), 1000) for h in horizons], ["bc"], 60)
    fit = fit_power_law(horizons, gaps["bc"], 200, np.random.default_rng(0))
    assert low < fit.slope < high


def test_mean_bc_gap_on_reset_cliff_matches_its_expectation():
    # steps are independent under the resetting expert: E[gap] = H - sum_{h=1}^H (1 - E[m] / 2)^h,
    # E[m] = sum_s rho_s (1 - rho_s)^N the expected unseen mass of one step (|A| = 2)
    horizon, n_trajectories = 12, 16
    rho = lower_bound_rho(N_STATES - 1, n_trajectories)
    unseen = float((rho * (1 - rho) ** n_trajectories).sum())
    expected = horizon - sum((1 - unseen / 2) ** h for h in range(1, horizon + 1))
    gaps = gap_samples("reset_cliff", "lower_bound", N_STATES, [(horizon, n_trajectories)], ["bc"], 2000)["bc"][0]
    assert abs(gaps.mean() - expected) < 4 * gaps.std() / np.sqrt(gaps.size)


def test_theorem_3_sample_barrier_on_standard_imitation_and_mimic_md_estimator_breaks_it():
    # Theorem 3: VAIL's (worst optimal) gap and its estimator's error fall like sqrt(|S| / N) under a
    # uniform rho; MIMIC-MD's split estimator is exact once its first half covers every state
    n_trajectories = np.array([128, 256, 512, 1024])
    points = [(10, int(n)) for n in n_trajectories]
    gaps = gap_samples("standard_imitation", "uniform", N_STATES, points, ["vail"], 16, estimators=("vail", "mimic_md"))
    for label in ("vail_worst", "error_vail"):
        fit = fit_power_law(n_trajectories, gaps[label], 200, np.random.default_rng(0))
        assert -0.7 < fit.slope < -0.3, label
    assert gaps["error_mimic_md"][-2:].max() == 0.0
    assert gaps["error_mimic_md"].mean() < 0.05 * gaps["error_vail"].mean()
