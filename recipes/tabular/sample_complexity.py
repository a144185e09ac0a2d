"""Imitation gap against N and H for BC, VAIL, FEM, GTAL, MIMIC-MD and TAIL on source 000's instances.

    python recipes/tabular/sample_complexity.py                  # the README's table (a few minutes)
    python recipes/tabular/sample_complexity.py quick=true       # smoke test (seconds)
    python recipes/tabular/sample_complexity.py n_draws=64 instances=[reset_cliff] rho_kinds=[lower_bound]

Every gap is exact (``ilrl.envs.tabular.FiniteMDP.imitation_gap``); the randomness is only in the
expert datasets. The run folder gets ``config.yaml``, one PNG per instance and rho
(``gaps_<instance>_<rho>.png``: gap against N and against H, log-log, 95 % bootstrap bands),
``figures.json`` (every plotted number and fit) and ``metrics.json`` (the fitted slopes).
"""

from __future__ import annotations

import hydra
import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from tqdm.auto import tqdm

from ilrl.io import atomic_write_json
from ilrl.run import Run
from ilrl.tabular.experiments import (
    MIN_GAP,
    SolverSettings,
    bootstrap_mean_interval,
    fit_power_law,
    gap_samples,
)

QUICK = {
    "n_states": 6,
    "n_draws": 2,
    "n_bootstrap": 50,
    "n_sweep": {"horizon": 6, "n_trajectories": [8, 16, 32], "fit_min": 8},
    "h_sweep": {"n_trajectories": {"uniform": 8, "lower_bound": 16}, "horizons": [3, 6], "fit_min": 3},
    "solver": {"fem_iterations": 10, "gtal_iterations": 10, "tail_iterations": 20},
}
VARIANT_STYLES = {"": "-", "best": "--", "worst": ":"}


def split_label(label: str) -> tuple[str, str]:
    """``"vail_worst"`` -> ``("vail", "worst")``; ``"bc"`` -> ``("bc", "")``."""
    for variant in ("best", "worst"):
        if label.endswith(f"_{variant}"):
            return label[: -len(variant) - 1], variant
    return label, ""


def summarise(x: list[int], gaps: dict[str, np.ndarray], fit_min: int, n_bootstrap: int, rng) -> dict:
    """Per label: mean gap, its bootstrap interval per point, and the power-law fit over ``x >= fit_min``."""
    x = np.asarray(x, dtype=float)
    fitted = x >= fit_min
    summary = {}
    for label, samples in gaps.items():
        intervals = [bootstrap_mean_interval(row, n_bootstrap, rng) for row in samples]
        fit = fit_power_law(x[fitted], samples[fitted], n_bootstrap, rng)
        summary[label] = {
            "mean": samples.mean(-1).tolist(),
            "low": [low for low, _ in intervals],
            "high": [high for _, high in intervals],
            "fit": fit.as_dict(),
            "samples": samples.tolist(),  # [point][draw], so fits can be redone without rerunning
        }
    return summary


def plot(path, title: str, panels: list[tuple[str, list[int], dict]]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(panels), figsize=(6.5 * len(panels), 4.5), squeeze=False)
    colors = {}
    for ax, (xlabel, x, summary) in zip(axes[0], panels):
        positive_means = [m for line in summary.values() for m in line["mean"] if m > MIN_GAP]
        floor = min(positive_means, default=1.0) / 3  # lower band edge where the interval reaches 0
        always_zero = []
        for label, line in summary.items():
            algorithm, variant = split_label(label)
            color = colors.setdefault(algorithm, f"C{len(colors)}")
            mean = np.asarray(line["mean"])
            shown = mean > MIN_GAP  # zero gaps (up to LP round-off) have no place on a log axis
            if not shown.any():
                always_zero.append(label)
                continue
            slope = line["fit"]["slope"]
            name = label if slope is None else f"{label} ({slope:+.2f})"
            x_shown = np.asarray(x)[shown]
            ax.plot(x_shown, mean[shown], VARIANT_STYLES[variant], color=color, marker="o", ms=3, label=name)
            if variant == "":
                low = np.maximum(np.asarray(line["low"])[shown], floor)
                ax.fill_between(x_shown, low, np.asarray(line["high"])[shown], color=color, alpha=0.15)
        if always_zero:
            ax.set_title("gap 0 at every point: " + ", ".join(always_zero), fontsize=8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("imitation gap V(pi_E) - V(pi)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7, ncol=2)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    if cfg.quick:
        cfg = OmegaConf.merge(cfg, QUICK)
    run = Run(cfg, algo="tabular", env_name="sample_complexity")
    rng = np.random.default_rng(cfg.seed)
    settings = SolverSettings(**cfg.solver)
    n_sweep, h_sweep = cfg.n_sweep, cfg.h_sweep
    sweeps = [(instance, rho) for instance in cfg.instances for rho in cfg.rho_kinds]
    figures, fits = {}, {}
    for instance, rho in tqdm(sweeps, desc="tabular", disable=not cfg.progress):
        algorithms = list(cfg.algorithms)
        n_points = [(n_sweep.horizon, n) for n in n_sweep.n_trajectories]
        h_sweep_n = h_sweep.n_trajectories[rho]
        h_points = [(h, h_sweep_n) for h in h_sweep.horizons]
        n_gaps = gap_samples(instance, rho, cfg.n_states, n_points, algorithms, cfg.n_draws, cfg.seed, settings)
        h_gaps = gap_samples(instance, rho, cfg.n_states, h_points, algorithms, cfg.n_draws, cfg.seed + 1, settings)
        by_n = summarise(list(n_sweep.n_trajectories), n_gaps, n_sweep.fit_min, cfg.n_bootstrap, rng)
        by_h = summarise(list(h_sweep.horizons), h_gaps, h_sweep.fit_min, cfg.n_bootstrap, rng)
        key = f"{instance}/{rho}"
        figures[key] = {
            "n_sweep": {"horizon": n_sweep.horizon, "n_trajectories": list(n_sweep.n_trajectories), "gaps": by_n},
            "h_sweep": {"n_trajectories": h_sweep_n, "horizons": list(h_sweep.horizons), "gaps": by_h},
        }
        fits[key] = {
            label: {
                "n_slope": by_n[label]["fit"]["slope"],
                "n_slope_interval": [by_n[label]["fit"]["low"], by_n[label]["fit"]["high"]],
                "h_exponent": by_h[label]["fit"]["slope"],
                "h_exponent_interval": [by_h[label]["fit"]["low"], by_h[label]["fit"]["high"]],
            }
            for label in by_n
        }
        title = f"{instance}, rho={rho}, |S|={cfg.n_states}, {cfg.n_draws} draws"
        panels = [
            (f"N (expert trajectories), H = {n_sweep.horizon}", list(n_sweep.n_trajectories), by_n),
            (f"H (horizon), N = {h_sweep_n}", list(h_sweep.horizons), by_h),
        ]
        plot(run.dir / f"gaps_{instance}_{rho}.png", title, panels)
    atomic_write_json(run.dir / "figures.json", figures)
    return run.finish({"fits": fits, "n_draws": cfg.n_draws, "n_states": cfg.n_states})


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    metrics = train(cfg)
    print(f"run folder: {metrics['run_dir']}")
    for key, labels in metrics["fits"].items():
        for label, fit in labels.items():
            slopes = [" none" if fit[name] is None else f"{fit[name]:+.2f}" for name in ("n_slope", "h_exponent")]
            print(f"{key:32s} {label:16s} N-slope {slopes[0]}  H-exponent {slopes[1]}")


if __name__ == "__main__":
    main()
