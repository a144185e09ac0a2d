"""The BC-vs-DAgger table of "Comparison of Control Methods Based on Imitation Learning for Autonomous
Driving" on ``lane`` (keep the right lane): mean score against the number of
trajectories, expert demonstrations for BC, one expert demonstration plus relabelled ones for DAgger.

    python recipes/dagger/lane_table.py                      # seeds 0 1 2, k = 1 2 3 5 10 20
    python recipes/dagger/lane_table.py --methods bc --bc-updates 2000

Every number comes from the DAgger recipe's ``train``: BC from k trajectories is its round 0
(``dagger.rounds=0``: ``--bc-updates`` updates of BC on the first k expert trajectories); DAgger is
one run of ``max(k) - 1`` rounds of 150 relabelled env steps (one trajectory's worth, ``--updates``
more updates each) from BC on one trajectory, read after each round from the run's own
``eval/return_mean`` log. (It defines no ``train``, so
``ilrl.recipes.available_recipes`` does not list it: a sweep over the recipe, not a recipe.)
"""

from __future__ import annotations

import argparse
import csv
import statistics
from pathlib import Path

from ilrl.envs.lane import HORIZON, STEP_REWARD
from ilrl.io import atomic_write_json
from ilrl.recipes import run_recipe

COMMON = ["env=lane", "demos.n_transitions=null", "progress=false", "dagger.num_envs=1",
          f"dagger.frames_per_round={HORIZON}"]


def eval_curve(run_dir: Path) -> list[float]:
    """``eval/return_mean`` after each round (round 0 = the BC fit), from the run's CSV log."""
    with open(run_dir / "logs" / "scalars" / "eval" / "return_mean.csv") as handle:
        rows = sorted((int(step), float(value)) for step, value in csv.reader(handle))
    return [value for _, value in rows]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--ks", type=int, nargs="+", default=[1, 2, 3, 5, 10, 20])
    parser.add_argument("--methods", nargs="+", choices=["bc", "dagger"], default=["bc", "dagger"])
    parser.add_argument("--updates", type=int, default=2000, help="DAgger: BC updates per round (round 0 included)")
    parser.add_argument("--bc-updates", type=int, default=8000, help="BC: updates on the k trajectories")
    parser.add_argument("--eval-episodes", type=int, default=100)
    parser.add_argument("--out", type=Path, default=Path("runs/dagger_lane_table"))
    parser.add_argument("overrides", nargs="*", help="extra recipe overrides, e.g. dagger.beta.beta0=0")
    args = parser.parse_args()
    common = COMMON + [f"eval_episodes={args.eval_episodes}", f"eval_num_envs={args.eval_episodes}", *args.overrides]
    scores = {method: {k: [] for k in args.ks} for method in args.methods}
    for seed in args.seeds:
        if "bc" in args.methods:
            for k in args.ks:
                run_dir = args.out / f"bc{args.bc_updates}-k{k}-seed{seed}"
                metrics = run_recipe("dagger", [*common, f"dagger.updates_per_round={args.bc_updates}", f"seed={seed}",
                                                f"demos.n_trajectories={k}", "dagger.rounds=0", f"run_dir={run_dir}"])
                scores["bc"][k].append(metrics["return_mean"])
        if "dagger" in args.methods:
            run_dir = args.out / f"dagger{args.updates}-seed{seed}"
            run_recipe("dagger", [*common, f"dagger.updates_per_round={args.updates}", f"seed={seed}",
                                  "demos.n_trajectories=1", f"dagger.rounds={max(args.ks) - 1}", f"run_dir={run_dir}"])
            curve = eval_curve(run_dir)  # curve[r]: after r relabelled trajectories, r + 1 in all
            for k in args.ks:
                scores["dagger"][k].append(curve[k - 1])
    args.out.mkdir(parents=True, exist_ok=True)
    for method, values in scores.items():
        updates = args.bc_updates if method == "bc" else args.updates
        atomic_write_json(args.out / f"{method}{updates}.json", {"seeds": args.seeds, "scores": values})

    def cell(values: list[float]) -> str:
        spread = statistics.pstdev(values) if len(values) > 1 else 0.0
        return f"{statistics.mean(values):.1f} ± {spread:.1f}"

    print(f"| method | {' | '.join(f'{k} traj.' for k in args.ks)} |")
    print(f"|---|{'---:|' * len(args.ks)}")
    names = {"bc": f"BC, k expert trajectories ({args.bc_updates} updates)",
             "dagger": f"DAgger, 1 expert + k - 1 relabelled ({args.updates} updates per round)"}
    for method, values in scores.items():
        print(f"| {names[method]} | {' | '.join(cell(values[k]) for k in args.ks)} |")
    print(f"\nmax {STEP_REWARD * HORIZON:.0f} per {HORIZON}-step episode; mean ± std over seeds {args.seeds} "
          f"of the mean over {args.eval_episodes} episodes")


if __name__ == "__main__":
    main()
