import numpy as np
import pytest

from ilrl.tabular.experiments import (
    ALGORITHMS,
    SolverSettings,
    bootstrap_mean_interval,
    fit_power_law,
    gap_samples,
    make_instance,
)


def test_gap_samples_are_deterministic_and_cover_all_labels():
    settings = SolverSettings(fem_iterations=5, gtal_iterations=5, tail_iterations=5)
    points = [(4, 8), (4, 16)]
    first = gap_samples("reset_cliff", "lower_bound", 6, points, list(ALGORITHMS), n_draws=2, settings=settings)
    second = gap_samples("reset_cliff", "lower_bound", 6, points, list(ALGORITHMS), n_draws=2, settings=settings)
    assert set(first) == {"bc", "vail", "vail_best", "vail_worst", "fem", "gtal", "mimic_md", "mimic_md_best",
                          "mimic_md_worst", "tail"}
    for label, gaps in first.items():
        assert gaps.shape == (2, 2)
        np.testing.assert_array_equal(gaps, second[label])
        assert (gaps >= -1e-6).all()  # the expert is optimal on both instances


def test_fit_power_law_recovers_a_noisy_slope():
    rng = np.random.default_rng(0)
    x = np.array([16.0, 32.0, 64.0, 128.0, 256.0])
    samples = np.stack([3.0 / n * rng.exponential(size=1000) for n in x])
    fit = fit_power_law(x, samples, 300, rng)
    assert fit.low <= -1.0 <= fit.high and abs(fit.slope + 1.0) < 0.05 and fit.n_points == 5


def test_fit_power_law_of_zero_gaps_is_nan():
    fit = fit_power_law(np.array([1.0, 2.0, 4.0]), np.zeros((3, 5)), 50, np.random.default_rng(0))
    assert np.isnan(fit.slope) and fit.n_points == 0 and fit.as_dict()["slope"] is None


def test_bootstrap_mean_interval_contains_the_mean():
    samples = np.random.default_rng(1).normal(size=100)
    low, high = bootstrap_mean_interval(samples, 500, np.random.default_rng(2))
    assert low < samples.mean() < high


def test_make_instance_rejects_unknown_names():
    with pytest.raises(ValueError, match="instance"):
        make_instance("cliff", 5, 4, "uniform", 10)
    with pytest.raises(ValueError, match="rho_kind"):
        make_instance("reset_cliff", 5, 4, "zipf", 10)
    with pytest.raises(ValueError, match="estimators"):
        gap_samples("reset_cliff", "uniform", 5, [(4, 4)], ["bc"], n_draws=1, estimators=("bc",))
    with pytest.raises(ValueError, match="algorithms"):
        gap_samples("reset_cliff", "uniform", 5, [(4, 4)], ["gail"], n_draws=1)


def test_estimation_errors_use_the_same_datasets_and_mimic_md_is_never_worse_with_full_coverage():
    points = [(4, 64)]
    with_errors = gap_samples("standard_imitation", "uniform", 4, points, ["bc"], 3, estimators=("vail", "mimic_md"))
    plain = gap_samples("standard_imitation", "uniform", 4, points, ["bc"], 3)
    np.testing.assert_array_equal(with_errors["bc"], plain["bc"])
    assert (with_errors["error_vail"] > 0).all()
    np.testing.assert_allclose(with_errors["error_mimic_md"], 0.0, atol=1e-12)  # every state seen: red part only
