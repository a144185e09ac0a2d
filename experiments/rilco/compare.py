"""The comparison of "Robust Imitation Learning from Noisy Demonstrations" (Tangkaratt et al.): final return against the noise rate, one line per method, one panel
per env. Sweeps method x noise rate x seed, every method on the same noisy set (built once per
env, noise rate and seed, saved under ``<out>/data``), through ``ilrl.recipes.run_recipe``; the
adversarial methods are ``rilco_ppo`` configs, BC is the ``bc`` recipe on the same set.

    python experiments/rilco/compare.py --quick                          # smoke: tiny budgets
    python experiments/rilco/compare.py --envs gym:Hopper-v5 --seeds 0 1 2 -- normalize=true total_frames=2000000
    python experiments/rilco/compare.py --gather-only                    # CSV and figure from the runs so far

Resumable: a run with ``metrics.json`` is skipped, a run folder without one resumes from its last
checkpoint (``resume=true``). Writes ``<out>/results.csv``, ``<out>/noise_rate.png`` and a table of
normalised returns (mean ± std over seeds per method and noise rate, ``<out>/summary.md``). ``--record FILE``
merges the rows into a CSV kept in the repository (``experiments/rilco/results/``), so that a later
sweep whose run folders are gone still draws every cell: a run in ``<out>`` replaces the record's row of the
same env, method, noise rate and seed.
Overrides after ``--`` go to every rilco_ppo run (and choose the data: ``demos.*``); BC's go with
``--bc-overrides``.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import statistics
from pathlib import Path

# name -> (label, recipe, overrides)
METHODS = {
    "rilco_ap": ("RIL-Co (AP)", "rilco_ppo", ["method=rilco", "loss=ap"]),
    "rilco_logistic": ("RIL-Co (logistic)", "rilco_ppo", ["method=rilco", "loss=logistic"]),
    # RIL-Co's code rewards ℓ(-g) with the classifier's loss: bounded for AP; for logistic it is gail's
    "rilco_ap_bounded": ("RIL-Co (AP, ℓ(-g) reward)", "rilco_ppo", ["method=rilco", "loss=ap", "reward.form=ap"]),
    "gail_logistic": ("GAIL (logistic)", "rilco_ppo", ["method=gail", "loss=logistic"]),
    "gail_unhinged": ("GAIL (unhinged)", "rilco_ppo", ["method=gail", "loss=unhinged", "reward.form=airl"]),
    "gail_ap": ("GAIL (AP)", "rilco_ppo", ["method=gail", "loss=ap"]),
    "gail_ap_bounded": ("GAIL (AP, ℓ(-g) reward)", "rilco_ppo", ["method=gail", "loss=ap", "reward.form=ap"]),
    "fairl": ("FAIRL", "rilco_ppo", ["method=gail", "loss=logistic", "reward.form=fairl"]),
    "bc": ("BC", "bc", ["demos.n_transitions=null"]),
}
DEFAULT_METHODS = ["rilco_ap", "gail_logistic", "gail_unhinged", "gail_ap", "fairl", "bc"]
QUICK_RILCO = ["total_frames=4096", "eval_every=1", "eval_episodes=2", "eval_num_envs=2", "demos.n_expert_samples=2000"]
QUICK_BC = ["updates=20", "eval_every=10", "eval_episodes=2", "eval_num_envs=2"]
FIELDS = ["env", "method", "label", "noise_rate", "seed", "return_mean", "return_std", "normalized_return",
          "expert_return", "random_return", "demo_expert_auc", "env_steps", "updates", "wall_time_s", "run_dir",
          "last5_return", "last5_normalized", "lowest_normalized", "recovered_env_steps", "source"]
TEXT_FIELDS = {"env", "method", "label", "run_dir", "source"}
# counts, read back as int so that merging a record rewrites its old rows byte for byte ("304", not "304.0")
INT_FIELDS = {"seed", "env_steps", "updates", "recovered_env_steps"}
# single 10-episode evaluations swing by a tenth of the expert's return; the last five (50 episodes) less
LAST_N = 5
# after a warm start's fall, the normalised return that counts as having climbed back
RECOVERED = 0.8


def slug(env: str) -> str:
    return env.replace(":", "_")


def build_data(env: str, noise_rate: float, seed: int, overrides: list[str], out: Path) -> Path:
    """The noisy set of (env, noise rate, seed), from rilco_ppo's ``demos`` config, built once."""
    from ilrl.data import save_demonstrations
    from ilrl.experts import build_noisy_demonstrations
    from ilrl.recipes import compose_config

    path = out / "data" / slug(env) / f"noise{noise_rate:g}" / f"seed{seed}"
    if not (path / "metadata.json").exists():
        cfg = compose_config("rilco_ppo", [*overrides, f"env={env}", f"demos.noise_rate={noise_rate}", "demos.path=null"])
        save_demonstrations(build_noisy_demonstrations(env, cfg.demos, seed=seed), path)
    return path


def sweep(envs, methods, noise_rates, seeds, out: Path, rilco_overrides, bc_overrides) -> None:
    from ilrl.recipes import run_recipe

    for env in envs:
        for noise_rate in noise_rates:
            for seed in seeds:
                data = build_data(env, noise_rate, seed, rilco_overrides, out)
                for name in methods:
                    label, recipe, overrides = METHODS[name]
                    run_dir = out / "runs" / slug(env) / name / f"noise{noise_rate:g}" / f"seed{seed}"
                    if (run_dir / "metrics.json").exists():
                        continue
                    extra = bc_overrides if recipe == "bc" else rilco_overrides
                    resume = ["resume=true"] if (run_dir / "checkpoints").exists() else []
                    metrics = run_recipe(recipe, [*overrides, *extra, f"env={env}", f"seed={seed}",
                                                  f"demos.path={data.resolve()}", f"run_dir={run_dir}",
                                                  "progress=false", *resume])
                    print(f"{env} {label:18s} noise {noise_rate:g} seed {seed}: return {metrics['return_mean']:.1f}",
                          flush=True)


def evaluation_log(run_dir: Path, name: str) -> list[tuple[int, float]]:
    """A run's periodic evaluations of ``eval/<name>``: (env steps, value); empty without the log."""
    path = run_dir / "logs" / "scalars" / "eval" / f"{name}.csv"
    if not path.exists():
        return []
    return [(int(float(step)), float(value))
            for step, value in (line.split(",")[:2] for line in path.read_text().splitlines() if line.strip())]


def last_evaluations(run_dir: Path, n: int = LAST_N) -> float | None:
    """Mean of a run's last ``n`` periodic evaluations (its ``eval/return_mean`` log)."""
    values = [value for _, value in evaluation_log(run_dir, "return_mean")]
    return sum(values[-n:]) / len(values[-n:]) if values else None


def fall_and_recovery(run_dir: Path) -> tuple[float | None, int | None]:
    """The lowest normalised evaluation of a run, and the env steps at which it first got back to
    ``RECOVERED`` after it (0 if it never fell below; None if it never got back, or has no log)."""
    from omegaconf import OmegaConf

    from ilrl.evaluation import dip_and_recovery

    log = evaluation_log(run_dir, "normalized_return")
    if not log:
        return None, None
    lowest, back = dip_and_recovery([value for _, value in log], recovered=RECOVERED)
    if log[lowest][1] >= RECOVERED:
        return log[lowest][1], 0
    frames_per_batch = OmegaConf.load(run_dir / "config.yaml").frames_per_batch
    return log[lowest][1], None if back is None else log[back][0] * frames_per_batch


def gather(out: Path) -> list[dict]:
    """One row per finished run under ``<out>/runs`` (its metrics.json), written to results.csv;
    the normalised return is filled in from the zoo where a recipe did not write it, and the
    adversarial methods get the mean of their last five evaluations."""
    from ilrl.experts import reference_returns

    rows = []
    for path in sorted((out / "runs").glob("*/*/noise*/seed*/metrics.json")):
        metrics = json.loads(path.read_text())
        env_slug, name, noise, seed = path.parts[-5:-1]
        rows.append({
            **{k: metrics.get(k) for k in FIELDS},
            "env": env_slug.replace("_", ":", 1), "method": name, "label": METHODS.get(name, (name,))[0],
            "noise_rate": float(noise.removeprefix("noise")), "seed": int(seed.removeprefix("seed")),
            "run_dir": str(path.parent), "source": "run",
        })
        row = rows[-1]
        if row["normalized_return"] is None:
            reference = reference_returns(row["env"])
            if reference:
                row.update(reference)
        if name in METHODS and METHODS[name][1] == "rilco_ppo":
            row["last5_return"] = last_evaluations(path.parent)
            row["lowest_normalized"], row["recovered_env_steps"] = fall_and_recovery(path.parent)
        fill_normalized(row)
    write_csv(rows, out / "results.csv")
    return rows


def fill_normalized(row: dict) -> None:
    span = None if row.get("expert_return") is None else row["expert_return"] - row["random_return"]
    for raw, normalized in (("return_mean", "normalized_return"), ("last5_return", "last5_normalized")):
        if row.get(normalized) is None and row.get(raw) is not None and span:
            row[normalized] = (row[raw] - row["random_return"]) / span


def write_csv(rows: list[dict], path: Path) -> None:
    from ilrl.io import atomic_write_text

    handle = io.StringIO()
    writer = csv.DictWriter(handle, fieldnames=FIELDS)
    writer.writeheader()
    writer.writerows(rows)
    atomic_write_text(path, handle.getvalue())


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    for row in rows:
        for key in FIELDS:
            value = row.get(key, "")
            if key in TEXT_FIELDS:
                row[key] = value
            else:
                row[key] = None if value in ("", None) else (int if key in INT_FIELDS else float)(float(value))
    return rows


def cell(row: dict) -> tuple:
    return row["env"], row["method"], float(row["noise_rate"]), int(row["seed"])


def merge_record(rows: list[dict], record: Path) -> list[dict]:
    """The record's rows that no run of ``rows`` replaces, then ``rows``; written back to the record."""
    merged = {cell(r): r for r in (read_csv(record) if record.exists() else [])}
    merged.update({cell(r): r for r in rows})
    rows = sorted(merged.values(), key=cell)
    record.parent.mkdir(parents=True, exist_ok=True)
    write_csv(rows, record)
    return rows


def summary(rows: list[dict]) -> str:
    """Markdown: per env, a row per method and a column per noise rate, the normalised final return
    averaged over seeds ± their sample std (the last five evaluations' mean in brackets) and the
    number of seeds."""
    lines = []
    for env in sorted({r["env"] for r in rows}):
        mine = [r for r in rows if r["env"] == env and r.get("normalized_return") is not None]
        rates = sorted({r["noise_rate"] for r in mine})
        lines += [f"{env} (normalised final return, mean ± std over seeds [last {LAST_N} evaluations]; seeds)", "",
                  "| method | " + " | ".join(f"{x:g}" for x in rates) + " |", "|---|" + "---:|" * len(rates)]
        for name in [m for m in METHODS if any(r["method"] == m for r in mine)]:
            cells = []
            for x in rates:
                runs = [r for r in mine if r["method"] == name and r["noise_rate"] == x]
                if not runs:
                    cells.append("-")
                    continue
                finals = [r["normalized_return"] for r in runs]
                text = f"{statistics.mean(finals):.3f}" + (f" ± {statistics.stdev(finals):.3f}" if len(finals) > 1 else "")
                last = [r["last5_normalized"] for r in runs if r.get("last5_normalized") is not None]
                if len(last) == len(runs):
                    text += f" [{sum(last) / len(last):.3f}]"
                cells.append(f"{text}; {len(runs)}")
            lines.append(f"| {METHODS[name][0]} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def plot(rows: list[dict], path: Path) -> Path | None:
    """Final return (mean ± std over seeds) against the noise rate, a line per method, a panel per
    env; a second row of panels shows the mean of the last five evaluations (the adversarial
    methods), which single evaluations' swings move less."""
    if not rows:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    envs = sorted({r["env"] for r in rows})
    measures = [("return_mean", "final return")]
    if any(r.get("last5_return") is not None for r in rows):
        measures.append(("last5_return", f"mean of the last {LAST_N} evaluations"))
    fig, axes = plt.subplots(len(measures), len(envs), figsize=(5 * len(envs), 3.8 * len(measures)), squeeze=False)
    for column, env in enumerate(envs):
        mine = [r for r in rows if r["env"] == env]
        names = [m for m in METHODS if any(r["method"] == m for r in mine)]
        for row_index, (field, title) in enumerate(measures):
            ax = axes[row_index][column]
            for offset, name in enumerate(names):
                cells = {}
                for r in mine:
                    if r["method"] == name and r.get(field) is not None:
                        cells.setdefault(r["noise_rate"], []).append(r[field])
                if not cells:
                    continue
                rates = sorted(cells)
                means = [sum(cells[x]) / len(cells[x]) for x in rates]
                stds = [math.sqrt(sum((v - m) ** 2 for v in cells[x]) / len(cells[x])) for x, m in zip(rates, means)]
                shift = 0.004 * (offset - (len(names) - 1) / 2)  # keeps overlapping error bars apart
                ax.errorbar([x + shift for x in rates], means, yerr=stds, marker="o", capsize=3, label=METHODS[name][0])
            expert = next((r["expert_return"] for r in mine if r.get("expert_return") is not None), None)
            if expert is not None:
                ax.axhline(expert, color="grey", linestyle="--", linewidth=1, label="expert demos")
            ax.set_title(f"{env}: {title}", fontsize=9)
            ax.set_xlabel("noise rate")
            ax.set_ylabel("return (mean ± std over seeds)")
            ax.grid(alpha=0.3)
    axes[0][-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--envs", nargs="+", default=["gym:InvertedPendulum-v5"])
    parser.add_argument("--methods", nargs="+", default=None, choices=sorted(METHODS))
    parser.add_argument("--noise-rates", nargs="+", type=float, default=[0.0, 0.1, 0.2, 0.3, 0.4])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--out", default=None, help="sweep folder (default runs/rilco_compare, or ..._quick)")
    parser.add_argument("--bc-overrides", nargs="*", default=[])
    parser.add_argument("--quick", action="store_true", help="smoke: 2 noise rates, 1 seed, tiny budgets")
    parser.add_argument("--gather-only", action="store_true")
    parser.add_argument("--record", default=None,
                        help="CSV kept in the repository (experiments/rilco/results/<env>.csv): merged with this folder's runs")
    parser.add_argument("overrides", nargs="*", help="rilco_ppo overrides (after --)")
    args = parser.parse_args(argv)
    methods, rates, seeds = args.methods or DEFAULT_METHODS, args.noise_rates, args.seeds
    rilco_overrides, bc_overrides = list(args.overrides), list(args.bc_overrides)
    if args.quick:
        methods = args.methods or ["rilco_ap", "gail_logistic", "bc"]
        rates, seeds = [0.0, 0.4], [0]
        rilco_overrides, bc_overrides = QUICK_RILCO + rilco_overrides, QUICK_BC + bc_overrides
    out = Path(args.out or ("runs/rilco_compare_quick" if args.quick else "runs/rilco_compare"))
    out.mkdir(parents=True, exist_ok=True)
    if not args.gather_only:
        sweep(args.envs, methods, rates, seeds, out, rilco_overrides, bc_overrides)
    rows = gather(out)
    if args.record:
        rows = merge_record(rows, Path(args.record))
    figure = plot(rows, out / "noise_rate.png")
    table = summary(rows)
    (out / "summary.md").write_text(table)
    print(table)
    print(f"{len(rows)} runs -> {out / 'results.csv'}" + (f", {args.record}" if args.record else "")
          + (f", {figure}" if figure else ""))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
