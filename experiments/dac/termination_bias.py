"""The termination-bias table: DAC-SAC on the goal chain (``env=goal-chain``,
:class:`ilrl.envs.GoalChainEnv`) for each reward form, absorbing states on and off, over seeds.

The goal chain's expert ends every episode early, by termination, at the goal; the pit terminates
too. Without absorbing states a positive per-step reward (gail: −log(1 − D)) pays the learner to
survive until the time limit (survival bias), a negative one (log D) to terminate as soon as it
can (termination bias); with absorbing states the discriminator also prices the state after
termination (Kostrikov et al. 2019, DAC).

    python experiments/dac/termination_bias.py                             # 3 forms x absorbing on/off x 3 seeds
    python experiments/dac/termination_bias.py --seeds 0 --forms gail      # a subset
    python experiments/dac/termination_bias.py --gather-only               # table and figure from the runs so far
    python experiments/dac/termination_bias.py -- total_frames=6000        # dac_sac overrides after --

Each run is ``recipes/dac/dac_sac.py``'s ``train`` through ``ilrl.recipes.run_recipe("dac_sac", ...)``
with the budget of ``BUDGET`` (small networks, 3000 env steps; about a minute on one core).
Resumable: a run with ``metrics.json`` is skipped. Outcomes come from the final evaluation's
per-episode returns (the env pays +1 at the goal, −1 in the pit, 0 on a time-out, and nothing
else): success, pit and time-out rates, return and episode length, each a mean over seeds. Writes
each run's rates to ``outcomes.json`` in its folder (what the results registry reads),
``<out>/runs.csv`` (one row per run), ``<out>/table.csv``, ``<out>/table.md`` and ``<out>/table.png``.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from ilrl.io import atomic_write_csv, atomic_write_json, atomic_write_text

FORMS = ("gail", "log_d", "airl")
LABELS = {"gail": "gail −log(1−D)", "log_d": "log_d log D", "airl": "airl logit"}
BUDGET = [
    "env=goal-chain", "demos.n_trajectories=10", "total_frames=3000", "init_random_frames=504", "eval_every=1000",
    "eval_episodes=20", "eval_num_envs=20", "policy.hidden_sizes=[64,64]", "critic.hidden_sizes=[64,64]",
    "buffer_size=20000", "checkpoint_every=0", "progress=false",
]
QUICK = ["total_frames=96", "init_random_frames=48", "eval_every=48", "eval_episodes=2", "eval_num_envs=2",
         "batch_size=16", "discriminator_optim.batch_size=16", "demos.n_trajectories=2"]
RUN_FIELDS = ["form", "absorbing", "seed", "success_rate", "pit_rate", "timeout_rate", "return_mean",
              "episode_length_mean", "n_episodes", "env_steps", "updates", "wall_time_s", "run_dir"]
TABLE_FIELDS = ["form", "absorbing", "seeds", "success_rate", "success_rate_std", "pit_rate", "timeout_rate",
                "return_mean", "episode_length_mean", "success_per_seed"]


def run_dir(out: Path, form: str, absorbing: bool, seed: int) -> Path:
    return out / "runs" / f"{form}-absorbing_{str(absorbing).lower()}" / f"seed{seed}"


def outcomes(returns: list[float]) -> dict:
    """Success / pit / time-out rates from the goal chain's per-episode returns (+1, −1, 0)."""
    n = len(returns)
    return {"success_rate": sum(r > 0.5 for r in returns) / n, "pit_rate": sum(r < -0.5 for r in returns) / n,
            "timeout_rate": sum(abs(r) <= 0.5 for r in returns) / n}


def sweep(forms, absorbing_values, seeds, out: Path, overrides: list[str]) -> None:
    from ilrl.recipes import run_recipe

    for form in forms:
        for absorbing in absorbing_values:
            for seed in seeds:
                folder = run_dir(out, form, absorbing, seed)
                if (folder / "metrics.json").exists():
                    continue
                metrics = run_recipe("dac_sac", [*BUDGET, *overrides, f"reward.form={form}",
                                                 f"absorbing={str(absorbing).lower()}", f"seed={seed}",
                                                 f"run_dir={folder}"])
                rates = outcomes(metrics["returns"])
                print(f"{form:6s} absorbing={str(absorbing).lower():5s} seed {seed}: success {rates['success_rate']:.2f}"
                      f"  pit {rates['pit_rate']:.2f}  length {metrics['episode_length_mean']:.1f}"
                      f"  ({metrics['wall_time_s']:.0f} s)", flush=True)


def gather(out: Path) -> list[dict]:
    """One row per finished run (``runs.csv``)."""
    rows = []
    for path in sorted(out.glob("runs/*-absorbing_*/seed*/metrics.json")):
        metrics = json.loads(path.read_text())
        form, absorbing = path.parent.parent.name.split("-absorbing_")
        rates = outcomes(metrics["returns"])
        atomic_write_json(path.parent / "outcomes.json", rates)  # what the results registry's rows read
        rows.append({
            "form": form, "absorbing": absorbing == "true", "seed": int(path.parent.name.removeprefix("seed")),
            **rates, "return_mean": metrics["return_mean"],
            "episode_length_mean": metrics["episode_length_mean"], "n_episodes": metrics["n_episodes"],
            "env_steps": metrics["env_steps"], "updates": metrics["updates"], "wall_time_s": metrics["wall_time_s"],
            "run_dir": str(path.parent),
        })
    atomic_write_csv(out / "runs.csv", RUN_FIELDS, rows)
    return rows


def _mean(values) -> float:
    return sum(values) / len(values)


def _std(values) -> float:
    mean = _mean(values)
    return math.sqrt(sum((v - mean) ** 2 for v in values) / len(values))


def table(rows: list[dict], out: Path) -> list[dict]:
    """Means over seeds per (form, absorbing): ``table.csv`` and ``table.md``."""
    cells = []
    for form in [f for f in FORMS if any(r["form"] == f for r in rows)]:
        for absorbing in (True, False):
            mine = sorted((r for r in rows if r["form"] == form and r["absorbing"] == absorbing), key=lambda r: r["seed"])
            if not mine:
                continue
            cells.append({
                "form": form, "absorbing": absorbing, "seeds": len(mine),
                **{k: _mean([r[k] for r in mine]) for k in ("success_rate", "pit_rate", "timeout_rate", "return_mean",
                                                            "episode_length_mean")},
                "success_rate_std": _std([r["success_rate"] for r in mine]),
                "success_per_seed": " ".join(f"{r['success_rate']:.2f}" for r in mine),
            })
    atomic_write_csv(out / "table.csv", TABLE_FIELDS, cells)
    lines = ["| reward form | absorbing | success rate | pit rate | time-out rate | return | episode length "
             "| success per seed |", "|---|---|---:|---:|---:|---:|---:|---|"]
    for c in cells:
        lines.append(f"| {LABELS[c['form']]} | {'on' if c['absorbing'] else 'off'} | {c['success_rate']:.2f} "
                     f"| {c['pit_rate']:.2f} | {c['timeout_rate']:.2f} | {c['return_mean']:.2f} "
                     f"| {c['episode_length_mean']:.1f} | {c['success_per_seed']} |")
    atomic_write_text(out / "table.md", "\n".join(lines) + "\n")
    return cells


def plot(cells: list[dict], path: Path) -> Path | None:
    """Bars per reward form, absorbing on vs off: success rate, pit rate and episode length."""
    if not cells:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    forms = [f for f in FORMS if any(c["form"] == f for c in cells)]
    panels = [("success_rate", "success rate"), ("pit_rate", "pit rate"), ("episode_length_mean", "episode length")]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.4))
    width = 0.38
    for ax, (key, title) in zip(axes, panels):
        for offset, absorbing, color in ((-width / 2, True, "tab:blue"), (width / 2, False, "tab:orange")):
            values = [next((c[key] for c in cells if c["form"] == f and c["absorbing"] == absorbing), float("nan"))
                      for f in forms]
            errors = None
            if key == "success_rate":
                errors = [next((c["success_rate_std"] for c in cells if c["form"] == f and c["absorbing"] == absorbing),
                               0.0) for f in forms]
            bars = ax.bar([i + offset for i in range(len(forms))], values, width, yerr=errors, capsize=3, color=color,
                          label=f"absorbing {'on' if absorbing else 'off'}")
            ax.bar_label(bars, fmt="%.2f" if key != "episode_length_mean" else "%.0f", fontsize=7, padding=1)
        ax.set_xticks(range(len(forms)), [LABELS[f] for f in forms], fontsize=8)
        ax.set_title(title)
        ax.grid(axis="y", alpha=0.3)
        ax.set_ylim(0, 1.15 if key != "episode_length_mean" else None)
    axes[1].legend(fontsize=8, loc="upper center")
    fig.suptitle("DAC-SAC on the goal chain (mean over seeds)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--forms", nargs="+", default=list(FORMS), choices=FORMS)
    parser.add_argument("--absorbing", nargs="+", default=["true", "false"], choices=["true", "false"])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--out", default=None, help="sweep folder (default runs/termination_bias, or ..._quick)")
    parser.add_argument("--quick", action="store_true", help="smoke: tiny budgets, one seed")
    parser.add_argument("--gather-only", action="store_true")
    parser.add_argument("overrides", nargs="*", help="dac_sac overrides (after --), applied to every run")
    args = parser.parse_args(argv)
    overrides, seeds = list(args.overrides), args.seeds
    if args.quick:
        overrides, seeds = QUICK + overrides, args.seeds[:1]
    out = Path(args.out or ("runs/termination_bias_quick" if args.quick else "runs/termination_bias"))
    out.mkdir(parents=True, exist_ok=True)
    if not args.gather_only:
        sweep(args.forms, [a == "true" for a in args.absorbing], seeds, out, overrides)
    cells = table(gather(out), out)
    figure = plot(cells, out / "table.png")
    print((out / "table.md").read_text() + f"-> {out / 'table.md'}" + (f", {figure}" if figure else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
