"""The offline table: ValueDICE, BC and BC with weight decay on the zoo's MuJoCo demonstrations, over
seeds, with the learning curves of each method against updates.

The lecture "Imitation Learning: An Introduction" notes that offline ValueDICE (Kostrikov, Nachum &
Tompson 2020) reports results better than BC, while in the tabular case it reduces to BC and, with a
simple regularisation, BC is comparable (Li et al. 2022, "Rethinking ValueDICE"). This sweep puts the
three side by side on the same demonstrations and the same actor network (2 x 256 ReLU, tanh-Gaussian):

- ``valuedice``: ``recipes/valuedice/valuedice.py`` with its defaults (100,000 update pairs);
- ``bc``: ``recipes/bc/bc.py`` with :data:`BC` (100,000 updates, batch 256, Adam 1e-3);
- ``bc_wd``: the same with AdamW's decoupled weight decay 0.01 (:data:`WEIGHT_DECAY`).

    python experiments/valuedice/offline_table.py                                   # Hopper-v5, 10 trajectories, 3 seeds
    python experiments/valuedice/offline_table.py --envs gym:HalfCheetah-v5 gym:Walker2d-v5 --trajectories 1 10
    python experiments/valuedice/offline_table.py --methods bc bc_wd --seeds 0     # a subset
    python experiments/valuedice/offline_table.py --gather-only                    # table and figure from the runs so far

Each run is the recipe's own ``train`` through ``ilrl.recipes.run_recipe`` with the overrides the
recipe README gives (the same run as its command line), in ``<out>/runs/<method>/<env>/n<N>/seed<k>``.
Resumable: a run with ``metrics.json`` is skipped, and an interrupted one continues from its last
checkpoint (``resume=true``). Writes ``<out>/runs.csv`` (one row per run:
the final deterministic evaluation's normalised return, 0 = random and 1 = the zoo's
demonstrations; the mean of the last :data:`LAST_K` evaluations; the updates at the first evaluation
at or above :data:`LEVEL`), ``<out>/table.csv`` and ``<out>/table.md`` (means and sample standard
deviations over seeds) and ``<out>/curves.png`` (normalised return against updates, mean over seeds with the seeds'
range shaded, one panel per environment and demonstration count).
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

from ilrl.io import atomic_write_csv, atomic_write_text

METHODS = ("valuedice", "bc", "bc_wd")
LABELS = {"valuedice": "offline ValueDICE", "bc": "BC", "bc_wd": "BC + weight decay"}
RECIPE = {"valuedice": "valuedice", "bc": "bc", "bc_wd": "bc"}
BC = ["demos.n_transitions=null", "normalize=true", "policy.hidden_sizes=[256,256]", "policy.activation=relu",
      "policy.distribution=tanh_normal", "batch_size=256", "updates=100000", "eval_every=5000"]
WEIGHT_DECAY = ["optim.name=adamw", "optim.weight_decay=0.01"]
OVERRIDES = {"valuedice": [], "bc": BC, "bc_wd": BC + WEIGHT_DECAY}
QUICK = ["updates=40", "eval_every=20", "batch_size=16", "eval_episodes=1", "eval_num_envs=1"]
LAST_K = 3  # the last evaluations averaged for the robust final score
LEVEL = 0.9  # the normalised return whose first crossing the table reports
RUN_FIELDS = ["method", "env", "n_trajectories", "seed", "normalized_return", "last_k", "updates_to_level",
              "return_mean", "updates", "wall_time_s", "run_dir"]
TABLE_FIELDS = ["env", "n_trajectories", "method", "seeds", "normalized_return", "normalized_return_std", "per_seed",
                "last_k", "updates_to_level"]


def run_dir(out: Path, method: str, env: str, n: int, seed: int) -> Path:
    return out / "runs" / method / env.replace(":", "_") / f"n{n}" / f"seed{seed}"


def overrides(method: str, env: str, n: int, seed: int, folder: Path, extra: list[str]) -> list[str]:
    """The recipe overrides of one run: the README's command for ``method``, then ``extra``."""
    return [f"env={env}", f"demos.n_trajectories={n}", *OVERRIDES[method], *extra, f"seed={seed}",
            f"run_dir={folder}", "resume=true", "progress=false"]


def sweep(methods, envs, trajectories, seeds, out: Path, extra: list[str]) -> None:
    from ilrl.recipes import run_recipe

    for env in envs:
        for n in trajectories:
            for method in methods:
                for seed in seeds:
                    folder = run_dir(out, method, env, n, seed)
                    if (folder / "metrics.json").exists():
                        continue
                    metrics = run_recipe(RECIPE[method], overrides(method, env, n, seed, folder, extra))
                    print(f"{LABELS[method]:18s} {env} N={n} seed {seed}: normalised "
                          f"{metrics['normalized_return']:.3f} ({metrics['wall_time_s']:.0f} s)", flush=True)


def gather(out: Path) -> list[dict]:
    """One row per finished run (``runs.csv``)."""
    rows = []
    for path in sorted(out.glob("runs/*/*/n*/seed*/metrics.json")):
        metrics = json.loads(path.read_text())
        seed_dir, n_dir, env_dir, method_dir = path.parent, path.parent.parent, path.parents[2], path.parents[3]
        updates, values = curve(seed_dir)
        rows.append({
            "method": method_dir.name, "env": env_dir.name.replace("_", ":", 1),
            "n_trajectories": int(n_dir.name.removeprefix("n")), "seed": int(seed_dir.name.removeprefix("seed")),
            "normalized_return": metrics["normalized_return"], "last_k": statistics.fmean(values[-LAST_K:]),
            "updates_to_level": next((int(u) for u, v in zip(updates, values) if v >= LEVEL), None),
            "return_mean": metrics["return_mean"],
            "updates": metrics["updates"], "wall_time_s": metrics["wall_time_s"], "run_dir": str(seed_dir),
        })
    atomic_write_csv(out / "runs.csv", RUN_FIELDS, rows)
    return rows


def table(rows: list[dict], out: Path) -> list[dict]:
    """Means over seeds per (env, N, method): ``table.csv`` and ``table.md``."""
    cells = []
    for env in sorted({r["env"] for r in rows}):
        for n in sorted({r["n_trajectories"] for r in rows if r["env"] == env}):
            for method in METHODS:
                mine = sorted((r for r in rows if (r["env"], r["n_trajectories"], r["method"]) == (env, n, method)),
                              key=lambda r: r["seed"])
                if not mine:
                    continue
                values = [r["normalized_return"] for r in mine]
                cells.append({"env": env, "n_trajectories": n, "method": method, "seeds": len(mine),
                              "normalized_return": statistics.fmean(values),
                              "normalized_return_std": statistics.stdev(values) if len(values) > 1 else 0.0,
                              "per_seed": " ".join(f"{v:.3f}" for v in values),
                              "last_k": statistics.fmean(r["last_k"] for r in mine),
                              "updates_to_level": ", ".join(_thousands(r["updates_to_level"]) for r in mine)})
    atomic_write_csv(out / "table.csv", TABLE_FIELDS, cells)
    lines = [f"| env | N | method | seeds | normalised return | per seed | mean of the last {LAST_K} evaluations "
             f"| first evaluation ≥ {LEVEL} (updates) |", "|---|---:|---|---:|---:|---|---:|---|"]
    for c in cells:
        lines.append(f"| {c['env']} | {c['n_trajectories']} | {LABELS[c['method']]} | {c['seeds']} "
                     f"| {c['normalized_return']:.3f} ± {c['normalized_return_std']:.3f} | {c['per_seed']} "
                     f"| {c['last_k']:.3f} | {c['updates_to_level']} |")
    atomic_write_text(out / "table.md", "\n".join(lines) + "\n")
    return cells


def _thousands(updates: int | None) -> str:
    return "never" if updates is None else f"{updates / 1000:g}k"


def curve(folder: Path) -> tuple[list[float], list[float]]:
    """A run's evaluations as (updates, normalised return): the CSV logs count samples read, which
    ``metrics.json``'s ``samples_seen / updates`` turns into updates (ValueDICE reads an expert and a
    replay batch per update, BC one batch)."""
    from ilrl.evaluation import normalized_return
    from ilrl.sweep import read_curve

    metrics = json.loads((folder / "metrics.json").read_text())
    samples, returns = read_curve(folder, "eval/return_mean")
    per_update = metrics["samples_seen"] / metrics["updates"]
    return ([float(s / per_update) for s in samples],
            [normalized_return(float(r), metrics["expert_return"], metrics["random_return"]) for r in returns])


def plot(rows: list[dict], path: Path) -> Path | None:
    """Normalised return against updates, one panel per (env, N): the mean over seeds, the seeds' range shaded."""
    if not rows:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    panels = sorted({(r["env"], r["n_trajectories"]) for r in rows})
    fig, axes = plt.subplots(1, len(panels), figsize=(4.6 * len(panels), 3.4), squeeze=False)
    for ax, (env, n) in zip(axes[0], panels):
        for method, color in zip(METHODS, ("tab:red", "tab:blue", "tab:green")):
            runs = [curve(Path(r["run_dir"])) for r in rows if (r["env"], r["n_trajectories"], r["method"]) == (env, n, method)]
            if not runs:
                continue
            length = min(len(x) for x, _ in runs)  # a run still going has fewer evaluations
            x = np.array(runs[0][0][:length])
            ys = np.array([y[:length] for _, y in runs])
            ax.plot(x, ys.mean(0), color=color, label=f"{LABELS[method]} ({len(runs)} seed{'' if len(runs) == 1 else 's'})")
            ax.fill_between(x, ys.min(0), ys.max(0), color=color, alpha=0.2, linewidth=0)
        ax.axhline(1.0, color="grey", linestyle=":", linewidth=1)
        ax.set_title(f"{env.removeprefix('gym:')}, {n} expert trajector{'y' if n == 1 else 'ies'}", fontsize=10)
        ax.set_xlabel("updates")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
    axes[0][0].set_ylabel("normalised return")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--methods", nargs="+", default=list(METHODS), choices=METHODS)
    parser.add_argument("--envs", nargs="+", default=["gym:Hopper-v5"])
    parser.add_argument("--trajectories", nargs="+", type=int, default=[10])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--out", default=None, help="sweep folder (default runs/valuedice_offline, or ..._quick)")
    parser.add_argument("--quick", action="store_true", help="smoke: tiny budgets, one seed")
    parser.add_argument("--gather-only", action="store_true")
    parser.add_argument("overrides", nargs="*", help="overrides (after --) applied to every run")
    args = parser.parse_args(argv)
    extra, seeds = list(args.overrides), args.seeds
    if args.quick:
        extra, seeds = QUICK + extra, args.seeds[:1]
    out = Path(args.out or ("runs/valuedice_offline_quick" if args.quick else "runs/valuedice_offline"))
    out.mkdir(parents=True, exist_ok=True)
    if not args.gather_only:
        sweep(args.methods, args.envs, args.trajectories, seeds, out, extra)
    rows = gather(out)
    table(rows, out)
    figure = plot(rows, out / "curves.png")
    print((out / "table.md").read_text() + f"-> {out / 'table.md'}" + (f", {figure}" if figure else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
