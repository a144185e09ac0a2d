"""Sample-complexity experiments: exact imitation gaps over many dataset draws, and power-law fits.

The recipe ``recipes/tabular/sample_complexity.py`` drives these functions; they live here so
that tests and other scripts can run the same experiment at a small scale.

A *point* is one ``(horizon, n_trajectories)`` pair. For each point and draw, N expert
trajectories are sampled, every algorithm is run, and the exact gap ``V(pi_E) - V(pi)`` of each
returned policy is recorded. Slopes are least-squares fits of ``log mean gap`` against
``log N`` (or ``log H``), with percentile bootstrap intervals from resampling the draws.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from ilrl.envs.tabular import FiniteMDP, ResetCliff, StandardImitation, Trajectories, lower_bound_rho
from ilrl.tabular.bc import behavioral_cloning
from ilrl.tabular.counts import empirical_occupancy
from ilrl.tabular.fem import feature_expectation_matching
from ilrl.tabular.gtal import gtal
from ilrl.tabular.mimic_md import mimic_md, mimic_md_estimator
from ilrl.tabular.tail import tail
from ilrl.tabular.vail import vail

INSTANCES = ("reset_cliff", "standard_imitation")
RHO_KINDS = ("uniform", "lower_bound")
MIN_GAP = 1e-6  # mean gaps below this are LP round-off (tolerances ~1e-9 per entry): zero, left out of fits


def make_instance(instance: str, n_states: int, horizon: int, rho_kind: str, n_trajectories: int) -> FiniteMDP:
    """Reset Cliff or Standard Imitation with a uniform rho or :func:`~ilrl.envs.tabular.lower_bound_rho`.

    The lower-bound rho depends on N: on Reset Cliff it spreads over the ``S - 1`` good states.
    """
    if rho_kind not in RHO_KINDS:
        raise ValueError(f"rho_kind must be one of {RHO_KINDS}, got {rho_kind!r}")
    if instance == "reset_cliff":
        rho = lower_bound_rho(n_states - 1, n_trajectories) if rho_kind == "lower_bound" else None
        return ResetCliff(n_states, 2, horizon, rho)
    if instance == "standard_imitation":
        rho = lower_bound_rho(n_states, n_trajectories) if rho_kind == "lower_bound" else None
        return StandardImitation(n_states, 2, horizon, rho)
    raise ValueError(f"instance must be one of {INSTANCES}, got {instance!r}")


@dataclass
class SolverSettings:
    """Iteration budgets of the iterative solvers (the LPs and BC are exact)."""

    fem_iterations: int = 100
    gtal_iterations: int = 100
    tail_iterations: int = 300


Algorithm = Callable[[FiniteMDP, Trajectories, SolverSettings], dict[str, torch.Tensor]]


def _bc(mdp: FiniteMDP, data: Trajectories, settings: SolverSettings) -> dict[str, torch.Tensor]:
    return {"bc": behavioral_cloning(data, mdp.n_states, mdp.n_actions)}


def _vail(mdp: FiniteMDP, data: Trajectories, settings: SolverSettings) -> dict[str, torch.Tensor]:
    result = vail(mdp, data)
    return {"vail": result.policy, "vail_best": result.best_policy, "vail_worst": result.worst_policy}


def _fem(mdp: FiniteMDP, data: Trajectories, settings: SolverSettings) -> dict[str, torch.Tensor]:
    return {"fem": feature_expectation_matching(mdp, data, n_iterations=settings.fem_iterations).policy}


def _gtal(mdp: FiniteMDP, data: Trajectories, settings: SolverSettings) -> dict[str, torch.Tensor]:
    return {"gtal": gtal(mdp, data, method="mw", n_iterations=settings.gtal_iterations).policy}


def _mimic_md(mdp: FiniteMDP, data: Trajectories, settings: SolverSettings) -> dict[str, torch.Tensor]:
    result = mimic_md(mdp, data)
    return {"mimic_md": result.policy, "mimic_md_best": result.best_policy, "mimic_md_worst": result.worst_policy}


def _tail(mdp: FiniteMDP, data: Trajectories, settings: SolverSettings) -> dict[str, torch.Tensor]:
    return {"tail": tail(mdp, data, n_iterations=settings.tail_iterations).policy}


ESTIMATORS: dict[str, Callable[[FiniteMDP, Trajectories], torch.Tensor]] = {
    # the occupancy estimate each method matches: eq. (2) (VAIL, FEM, GTAL) and eq. (5) (MIMIC-MD, TAIL)
    "vail": lambda mdp, data: empirical_occupancy(data, mdp.n_states, mdp.n_actions),
    "mimic_md": lambda mdp, data: mimic_md_estimator(mdp, data).target,
}

ALGORITHMS: dict[str, Algorithm] = {
    "bc": _bc,
    "vail": _vail,
    "fem": _fem,
    "gtal": _gtal,
    "mimic_md": _mimic_md,
    "tail": _tail,
}


def gap_samples(
    instance: str,
    rho_kind: str,
    n_states: int,
    points: list[tuple[int, int]],
    algorithms: list[str],
    n_draws: int,
    seed: int = 0,
    settings: SolverSettings | None = None,
    estimators: tuple[str, ...] = (),
) -> dict[str, np.ndarray]:
    """Exact imitation gaps, ``{label: array [n_points, n_draws]}``, for ``points`` = ``[(H, N), ...]``.

    Labels are the algorithms' outputs (``"vail"``, ``"vail_best"``, ``"vail_worst"``, ...). Draw
    ``j`` of point ``i`` uses a generator seeded by ``(seed, i, j)``, so a run is reproducible and
    adding algorithms does not change the datasets. ``estimators`` (names in :data:`ESTIMATORS`)
    adds, under ``"error_<name>"``, the exact estimation error ``sum_h ||d_est_h - d_h^E||_1`` of the
    occupancy estimate that algorithm matches, on the same datasets.

    Example:
        >>> gaps = gap_samples("reset_cliff", "uniform", 4, [(5, 2), (5, 8)], ["bc"], n_draws=3, estimators=("vail",))
        >>> gaps["bc"].shape, sorted(gaps)
        ((2, 3), ['bc', 'error_vail'])
    """
    unknown = [name for name in algorithms if name not in ALGORITHMS]
    unknown += [name for name in estimators if name not in ESTIMATORS]
    if unknown:
        raise ValueError(f"unknown algorithms or estimators {unknown}; choose from {list(ALGORITHMS)}, "
                         f"{list(ESTIMATORS)}")
    settings = settings or SolverSettings()
    gaps: dict[str, np.ndarray] = {}
    for i, (horizon, n_trajectories) in enumerate(points):
        mdp = make_instance(instance, n_states, horizon, rho_kind, n_trajectories)
        for j in range(n_draws):
            generator = torch.Generator().manual_seed(seed * 1_000_003 + i * 10_007 + j)
            data = mdp.sample(mdp.expert_policy, n_trajectories, generator)
            for name in algorithms:
                for label, policy in ALGORITHMS[name](mdp, data, settings).items():
                    gaps.setdefault(label, np.zeros((len(points), n_draws)))[i, j] = mdp.imitation_gap(policy)
            if estimators:
                expert_occupancy = mdp.occupancy(mdp.expert_policy)
            for name in estimators:
                error = float((ESTIMATORS[name](mdp, data) - expert_occupancy).abs().sum())
                gaps.setdefault(f"error_{name}", np.zeros((len(points), n_draws)))[i, j] = error
    return gaps


def bootstrap_mean_interval(
    samples: np.ndarray, n_bootstrap: int, rng: np.random.Generator, level: float = 0.95
) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean of ``samples`` (1-d)."""
    resampled = rng.choice(samples, size=(n_bootstrap, samples.size), replace=True).mean(-1)
    tail_mass = (1.0 - level) / 2.0
    return float(np.quantile(resampled, tail_mass)), float(np.quantile(resampled, 1.0 - tail_mass))


def _slope(log_x: np.ndarray, means: np.ndarray) -> float:
    positive = means > MIN_GAP
    if positive.sum() < 2:
        return float("nan")
    return float(np.polyfit(log_x[positive], np.log(means[positive]), 1)[0])


@dataclass
class PowerLawFit:
    """``mean gap ~ x^slope``: the slope, its bootstrap interval, and the points the fit used."""

    slope: float
    low: float
    high: float
    n_points: int

    def as_dict(self) -> dict[str, float | None]:
        """The fit for JSON: NaN (no fit) becomes ``None``, since NaN is not valid JSON."""
        return {
            "slope": None if np.isnan(self.slope) else self.slope,
            "low": None if np.isnan(self.low) else self.low,
            "high": None if np.isnan(self.high) else self.high,
            "n_points": self.n_points,
        }


def fit_power_law(
    x: np.ndarray, samples: np.ndarray, n_bootstrap: int, rng: np.random.Generator, level: float = 0.95
) -> PowerLawFit:
    """Fit ``log mean(samples[i]) = slope * log x[i] + c``; bootstrap by resampling the draws of each point.

    Points whose mean gap is (numerically) zero are left out; with fewer than two left the
    slope is NaN. ``samples`` is ``[n_points, n_draws]``.

    Example:
        >>> x = np.array([10.0, 100.0, 1000.0])
        >>> samples = np.stack([np.full(4, 5.0 / n) for n in x])
        >>> round(fit_power_law(x, samples, 200, np.random.default_rng(0)).slope, 6)
        -1.0
    """
    log_x = np.log(np.asarray(x, dtype=float))
    means = samples.mean(-1)
    slope = _slope(log_x, means)
    n_points, n_draws = samples.shape
    replicates = []
    for _ in range(n_bootstrap):
        picks = rng.integers(0, n_draws, size=(n_points, n_draws))
        replicate = _slope(log_x, np.take_along_axis(samples, picks, axis=1).mean(-1))
        if not np.isnan(replicate):
            replicates.append(replicate)
    tail_mass = (1.0 - level) / 2.0
    if replicates:
        low, high = np.quantile(replicates, [tail_mass, 1.0 - tail_mass])
    else:
        low = high = float("nan")
    return PowerLawFit(slope, float(low), float(high), int((means > MIN_GAP).sum()))
