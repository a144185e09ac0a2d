"""Imitation gap against N and H for BC, VAIL, FEM, GTAL, MIMIC-MD and TAIL on the instances of
"Imitation Learning: An Introduction" (lecture).

Also the exact estimation error ``sum_h ||d_est_h - d_h^E||_1`` of the two occupancy estimates
the AIL methods match: the empirical one (eq. (2): VAIL, FEM, GTAL) and MIMIC-MD's split
estimator (eq. (5): MIMIC-MD, TAIL), labelled ``error_vail`` and ``error_mimic_md``.

    python recipes/tabular/sample_complexity.py                  # the README's table (a few minutes)
    python recipes/tabular/sample_complexity.py quick=true       # smoke test (seconds)
    python recipes/tabular/sample_complexity.py n_draws=64 instances=[reset_cliff] rho_kinds=[lower_bound]

Every gap is exact (``ilrl.envs.tabular.FiniteMDP.imitation_gap``); the randomness is only in the
expert datasets. The run folder gets ``config.yaml``, one PNG per instance and rho
(``gaps_<instance>_<rho>.png``: gap and estimation error against N and against H, log-log, 95 %
bootstrap bands),
``figures.json`` (every plotted number and fit) and ``metrics.json`` (the fitted slopes).
"""

from __future__ import annotations

import hydra
import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from tqdm.auto import tqdm

from ilrl.config import user_errors
from ilrl.io import atomic_write_json, atomic_write_text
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


def plot(path, title: str, panels: list[tuple[str, str, list[int], dict]], n_columns: int = 2) -> None:
    """Log-log panels ``(xlabel, ylabel, x, summary)``, ``n_columns`` per row; an algorithm keeps its colour."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n_rows = -(-len(panels) // n_columns)
    fig, axes = plt.subplots(n_rows, n_columns, figsize=(6.5 * n_columns, 4.5 * n_rows), squeeze=False)
    colors = {}
    for ax, (xlabel, ylabel, x, summary) in zip(axes.ravel(), panels):
        positive_means = [m for line in summary.values() for m in line["mean"] if m > MIN_GAP]
        floor = min(positive_means, default=1.0) / 3  # lower band edge where the interval reaches 0
        always_zero = []
        for label, line in summary.items():
            algorithm, variant = split_label(label)
            color = colors.setdefault(algorithm.removeprefix("error_"), f"C{len(colors)}")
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
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7, ncol=2)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def fit_cell(x: list[int], line: dict, fit_min: int) -> str:
    """``"-0.97 [-1.01, -0.94]"``; ``"0 everywhere"``; ``"-> 0 (0 from N = 128 on)"`` when the gap vanishes."""
    fit, mean = line["fit"], np.asarray(line["mean"])
    fitted = np.asarray(x) >= fit_min
    if not (mean > MIN_GAP).any():
        return "0 everywhere"
    if fit["slope"] is None:
        zero = (mean <= MIN_GAP) & fitted
        first = int(np.argmax(zero))
        if zero[first:].all():
            return f"-> 0 (0 from {x[first]} on)"
        return f"no fit ({fit['n_points']} non-zero point)"
    cell = f"{fit['slope']:+.2f} [{fit['low']:+.2f}, {fit['high']:+.2f}]"
    if fit["n_points"] < fitted.sum():
        cell += f" ({fit['n_points']} of {int(fitted.sum())} points non-zero)"
    return cell


def markdown_tables(figures: dict) -> str:
    """The README's tables: N-slopes and H-exponents with their intervals, and the mean gaps at the ends of the N sweep."""
    keys = list(figures)
    header = "| " + " | ".join(["label"] + [key.replace("/", ", ") + " rho" for key in keys]) + " |"
    rule = "|---" * (len(keys) + 1) + "|"
    first = figures[keys[0]]
    labels = list(first["n_sweep"]["gaps"])
    n_x = first["n_sweep"]["n_trajectories"]
    out = []
    for title, sweep, x_key in (("N-slope (gap ~ N^slope)", "n_sweep", "n_trajectories"),
                                ("H-exponent (gap ~ H^exponent)", "h_sweep", "horizons")):
        out += [f"{title}, fitted on {x_key} >= fit_min; 95 % bootstrap intervals", "", header, rule]
        for label in labels:
            cells = [fit_cell(figures[k][sweep][x_key], figures[k][sweep]["gaps"][label], figures[k][sweep]["fit_min"])
                     for k in keys]
            out.append("| " + " | ".join([label, *cells]) + " |")
        out.append("")
    out += [f"Mean at the ends of the N sweep, N = {n_x[0]} -> {n_x[-1]}", "",
            header, rule]
    for label in labels:
        cells = []
        for k in keys:
            mean = figures[k]["n_sweep"]["gaps"][label]["mean"]
            cells.append(" -> ".join("0" if m <= MIN_GAP else f"{m:.3g}" for m in (mean[0], mean[-1])))
        out.append("| " + " | ".join([label, *cells]) + " |")
    return "\n".join(out) + "\n"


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
        estimators = tuple(cfg.estimators)
        n_gaps = gap_samples(instance, rho, cfg.n_states, n_points, algorithms, cfg.n_draws, cfg.seed, settings,
                             estimators)
        h_gaps = gap_samples(instance, rho, cfg.n_states, h_points, algorithms, cfg.n_draws, cfg.seed + 1, settings,
                             estimators)
        by_n = summarise(list(n_sweep.n_trajectories), n_gaps, n_sweep.fit_min, cfg.n_bootstrap, rng)
        by_h = summarise(list(h_sweep.horizons), h_gaps, h_sweep.fit_min, cfg.n_bootstrap, rng)
        key = f"{instance}/{rho}"
        figures[key] = {
            "n_sweep": {"horizon": n_sweep.horizon, "n_trajectories": list(n_sweep.n_trajectories),
                        "fit_min": n_sweep.fit_min, "gaps": by_n},
            "h_sweep": {"n_trajectories": h_sweep_n, "horizons": list(h_sweep.horizons), "fit_min": h_sweep.fit_min,
                        "gaps": by_h},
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
        gap_label, error_label = "imitation gap V(pi_E) - V(pi)", "estimation error sum_h ||d_est_h - d_h^E||_1"
        n_label, h_label = f"N (expert trajectories), H = {n_sweep.horizon}", f"H (horizon), N = {h_sweep_n}"
        is_error = {label: label.startswith("error_") for label in by_n}
        panels = [
            (n_label, gap_label, list(n_sweep.n_trajectories), {k: v for k, v in by_n.items() if not is_error[k]}),
            (h_label, gap_label, list(h_sweep.horizons), {k: v for k, v in by_h.items() if not is_error[k]}),
        ]
        if any(is_error.values()):
            panels += [
                (n_label, error_label, list(n_sweep.n_trajectories), {k: v for k, v in by_n.items() if is_error[k]}),
                (h_label, error_label, list(h_sweep.horizons), {k: v for k, v in by_h.items() if is_error[k]}),
            ]
        plot(run.dir / f"gaps_{instance}_{rho}.png", title, panels)
    atomic_write_json(run.dir / "figures.json", figures)
    atomic_write_text(run.dir / "tables.md", markdown_tables(figures))
    return run.finish({"fits": fits, "n_draws": cfg.n_draws, "n_states": cfg.n_states})


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    metrics = train(cfg)
    print(f"run folder: {metrics['run_dir']}")
    for key, labels in metrics["fits"].items():
        for label, fit in labels.items():
            slopes = [" none" if fit[name] is None else f"{fit[name]:+.2f}" for name in ("n_slope", "h_exponent")]
            print(f"{key:32s} {label:16s} N-slope {slopes[0]}  H-exponent {slopes[1]}")


if __name__ == "__main__":
    main()
