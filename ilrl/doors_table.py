"""The main job: the Doors table of "Hands-On Imitation Learning: From Behaviour Cloning to
Multi-Modal Imitation Learning" (a blog post), reproduced and extended.

Runs, on the Doors grid with no download, the scripted expert, BC and BC with entropy (the blog's
flat-grid encoding and the egocentric encoding) and DAgger (``--all``: also forward RL, SQIL, IQ-Learn
and the adversarial methods) on the blog's low-data protocol (the
first 240 expert state-action pairs of the 15 trajectories ordered by start column; evaluation on
all 15 start columns), each over several seeds; prints a table beside the blog's figures, and
writes ``table.md``, ``table.json`` and ``table.png`` to the output folder. A row is a
:class:`Row` in ``ROWS``; ``SOURCE_001`` (and each result's ``"source_001"`` entry) holds the
blog's figure for the row, or ``None``.
"""

from __future__ import annotations

import math
import shutil
import statistics
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from tqdm.auto import tqdm

from ilrl.io import atomic_write_json, atomic_write_text


def maxent_doors(**kwargs) -> dict:
    from ilrl.tabular import maxent_doors as solve

    return solve(**kwargs)

# The "Hands-On Imitation Learning" blog's results table (episodic return, std over evaluation episodes).
SOURCE_001 = {
    "Expert": (16.33, 1.97),
    "DQN (forward RL)": (15.15, 4.42),
    "PPO (forward RL)": (15.26, 3.03),
    "BC": (11.49, 5.34),
    "BC with entropy (MaxEnt)": (11.56, 5.32),
    "GAIL": (12.07, 3.42),
    "AIRL": (10.74, 4.27),
    "InfoGAIL": (10.27, 4.30),
}


@dataclass
class Row:
    """One table row: a recipe and its overrides; ``recipe=None``: the scripted expert, or
    ``solver(seed)`` when given (an exact tabular method returning evaluate()'s keys)."""

    label: str
    recipe: str | None
    overrides: list[str] = field(default_factory=list)
    source_label: str | None = None
    default: bool = True  # False: only with `ilrl main --all` (minutes per seed)
    solver: Callable[[int], dict] | None = None


# The adversarial rows' best settings on the 240 pairs (recipes/gail, recipes/airl READMEs).
EGOCENTRIC_WARM = ["policy.encoding=egocentric", "critic.encoding=egocentric", "bc_warm_start.updates=2000"]

ROWS = [
    Row("Expert (scripted)", None, source_label="Expert"),
    Row("BC, grid encoding", "bc", ["policy.encoding=grid"], "BC"),
    Row("BC with entropy 0.5, grid", "bc", ["policy.encoding=grid", "loss.entropy_coef=0.5"], "BC with entropy (MaxEnt)"),
    Row("BC, egocentric encoding", "bc", ["policy.encoding=egocentric"], "BC"),
    Row("BC with entropy 0.5, egocentric", "bc", ["policy.encoding=egocentric", "loss.entropy_coef=0.5"],
        "BC with entropy (MaxEnt)"),
    Row("DAgger (6 rounds x 480 steps), grid", "dagger", ["policy.encoding=grid"]),
    Row("DAgger (6 rounds x 480 steps), egocentric", "dagger", ["policy.encoding=egocentric"]),
    Row("MaxEnt IRL (tabular, exact; cell + goal-offset features)", None,
        solver=lambda seed: maxent_doors(seed=seed)),
    Row("MaxEnt IRL (tabular, exact; cell features)", None, solver=lambda seed: maxent_doors(seed=seed, features="cells")),
    Row("PPO, env reward (800k steps)", "ppo", [], "PPO (forward RL)", default=False),
    Row("DQN, env reward (300k steps)", "dqn", [], "DQN (forward RL)", default=False),
    Row("SQIL-DQN, grid (100k steps)", "sqil_dqn", [], default=False),
    Row("SQIL-DQN, egocentric (100k steps)", "sqil_dqn", ["critic.encoding=egocentric"], default=False),
    Row("IQ-Learn (discrete), egocentric (100k steps)", "iq_learn", ["critic.encoding=egocentric"], default=False),
    Row("GAIL-PPO, grid", "gail_ppo", [], "GAIL", default=False),
    Row("AIRL-PPO, grid", "airl_ppo", [], "AIRL", default=False),
    Row("GAIL-PPO, egocentric + BC warm start", "gail_ppo", EGOCENTRIC_WARM + ["discriminator.encoding=egocentric"],
        "GAIL", default=False),
    Row("AIRL-PPO, egocentric + BC warm start", "airl_ppo", EGOCENTRIC_WARM + ["airl.encoding=egocentric"], "AIRL",
        default=False),
    # Multi-modal Doors (45 unlabelled trajectories, each start through each door): the return and
    # how many of the 3 door modes the codes recover (BC and GAIL ignore the code: mode collapse).
    Row("BC, multi-modal demos, egocentric+position", "bc",
        ["env=doors-multimodal", "demos.n_transitions=null", "policy.encoding=egocentric_position"], default=False),
    Row("InfoGAIL-PPO, multi-modal demos (1.6M steps, averaged policy)", "infogail_ppo",
        [], "InfoGAIL", default=False),
]


def run_dir_of(row: Row, seed: int, out_dir: Path) -> Path:
    name = row.label.replace(",", "").replace(" ", "_").replace("(", "").replace(")", "")
    return out_dir / "runs" / name / f"seed{seed}"


def overrides_of(row: Row, seed: int, out_dir: Path, extra: list[str]) -> list[str]:
    return [*row.overrides, f"seed={seed}", f"run_dir={run_dir_of(row, seed, out_dir)}", "progress=false", *extra]


def planned_steps(row: Row, seeds: list[int], out_dir: Path, extra: list[str]) -> int:
    """The loop steps (:meth:`ilrl.run.Run.steps`) of the row's recipe runs, for the job's bar."""
    from ilrl.recipes import compose_config

    if row.recipe is None:
        return 0
    total = 0
    for seed in seeds:
        cfg = compose_config(row.recipe, overrides_of(row, seed, out_dir, extra))
        if row.recipe == "bc":
            total += cfg.updates
        elif row.recipe == "dagger":
            total += (cfg.dagger.rounds + 1) * cfg.dagger.updates_per_round
        else:  # the env-stepping recipes: one step per collected batch
            total += math.ceil(cfg.total_frames / cfg.frames_per_batch)
    return total


def run_row(row: Row, seeds: list[int], out_dir: Path, extra: list[str], *, keep_checkpoints: bool = False) -> dict:
    """The row's runs over ``seeds``; each run's ``checkpoints/`` is removed after it ends
    unless ``keep_checkpoints`` (the table needs only the final metrics)."""
    from ilrl.envs import DoorsEnv
    from ilrl.evaluation import evaluate
    from ilrl.experts import DoorsExpert
    from ilrl.recipes import run_recipe

    runs = []
    for seed in seeds:
        if row.solver is not None:
            runs.append(row.solver(seed))
            continue
        if row.recipe is None:
            runs.append(evaluate(DoorsExpert(), DoorsEnv()))
            continue
        runs.append(run_recipe(row.recipe, overrides_of(row, seed, out_dir, extra)))
        if not keep_checkpoints:
            shutil.rmtree(run_dir_of(row, seed, out_dir) / "checkpoints", ignore_errors=True)
    means = [r["return_mean"] for r in runs]
    return {
        "label": row.label,
        "return_mean": statistics.fmean(means),
        "return_std_over_seeds": statistics.pstdev(means) if len(means) > 1 else 0.0,
        "episode_std": statistics.fmean(r["return_std"] for r in runs),
        "normalized_return": statistics.fmean(r["normalized_return"] for r in runs),
        "per_seed": means,
        "n_seeds": len(runs),
        "source_001": SOURCE_001.get(row.source_label) if row.source_label else None,
        "overrides": row.overrides,
        # multi-modal rows: how many of the 3 door modes each seed's codes recovered
        "modes_recovered": [r["modes_recovered"] for r in runs] if all("modes_recovered" in r for r in runs) else None,
    }


def markdown_table(results: list[dict]) -> str:
    lines = [
        "| method | return (mean over seeds) | std over seeds | episode std | normalised | seeds "
        "| Hands-On IL (blog) | modes recovered per seed |",
        "|---|---:|---:|---:|---:|---:|---:|---|",
    ]
    for r in results:
        source = f"{r['source_001'][0]:.2f} ± {r['source_001'][1]:.2f}" if r["source_001"] else "—"
        modes = ", ".join(str(m) for m in r["modes_recovered"]) if r.get("modes_recovered") else "—"
        lines.append(
            f"| {r['label']} | {r['return_mean']:.2f} | {r['return_std_over_seeds']:.2f} | {r['episode_std']:.2f} "
            f"| {r['normalized_return']:.3f} | {r['n_seeds']} | {source} | {modes} |"
        )
    return "\n".join(lines) + "\n"


def plot_table(results: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 0.55 * len(results) + 1.8))
    y = list(range(len(results)))[::-1]
    ax.barh(y, [r["return_mean"] for r in results], xerr=[r["return_std_over_seeds"] for r in results],
            color="tab:blue", alpha=0.8, label="ilrl (mean ± std over seeds)")
    sources = [(yi, r["source_001"][0]) for yi, r in zip(y, results) if r["source_001"]]
    if sources:
        ax.scatter([s for _, s in sources], [yi for yi, _ in sources], color="tab:red", marker="D", zorder=3,
                   label="Hands-On Imitation Learning (blog)")
    ax.set_yticks(y, [r["label"] for r in results])
    ax.set_xlabel("episodic return over the 15 start columns")
    ax.set_title("Doors grid, 240 expert state-action pairs")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=2, frameon=False)
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(seeds: int = 5, out_dir: str | Path = "runs/main", rows: list[str] | None = None, extra: list[str] = (),
         everything: bool = False, keep_checkpoints: bool = False) -> list[dict]:
    """Run the table (``rows``: labels to keep; ``everything``: also the forward-RL and adversarial
    rows, minutes per seed each; ``extra``: overrides for every recipe run), with one progress bar
    over the training steps of all its runs. The runs' checkpoints are removed as each run ends
    unless ``keep_checkpoints``."""
    import torch

    from ilrl.run import shared_progress

    torch.set_num_threads(1)
    out_dir = Path(out_dir)
    selected = [r for r in ROWS if (r.label in rows if rows is not None else r.default or everything)]
    seed_list = list(range(seeds))
    total = sum(planned_steps(row, seed_list, out_dir, list(extra)) for row in selected)
    results = []
    with (tqdm(total=total, desc=f"doors table ({len(selected)} rows)", unit="step", dynamic_ncols=True) as bar,
          shared_progress(bar)):
        for row in selected:
            results.append(run_row(row, seed_list, out_dir, list(extra), keep_checkpoints=keep_checkpoints))
            tqdm.write(f"{row.label:45s} {results[-1]['return_mean']:6.2f} ± {results[-1]['return_std_over_seeds']:.2f}")
    table = markdown_table(results)
    atomic_write_text(out_dir / "table.md", table)
    atomic_write_json(out_dir / "table.json", results)
    plot_table(results, out_dir / "table.png")
    print("\n" + table)
    print(f"wrote {out_dir / 'table.md'}, {out_dir / 'table.json'} and {out_dir / 'table.png'}")
    return results
