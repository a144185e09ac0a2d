"""The BC-vs-DAgger table of "Comparison of Control Methods Based on Imitation Learning for Autonomous
Driving" on highway-env's racetrack (``highway:racetrack-v0``, :mod:`ilrl.envs.highway`; the
``highway`` extra): lane keeping with continuous steering, scored by the paper's metric.

    python recipes/dagger/highway_table.py                   # seeds 0 1 2, the paper's CARLA setting
    python recipes/dagger/highway_table.py --seeds 0 --iterations 2 --per-iteration 5

As in the paper's CARLA experiment: the demonstrations are ``--per-start`` (3) expert trajectories
from each of ``--train-starts`` (6) start positions; BC fits them; DAgger starts from that fit and,
in each of ``--iterations`` (4) iterations, drives ``--per-iteration`` (20) trajectories from the
demonstration starts with the β-mixture of expert and learner (β0·0.5ⁱ, ``--beta0``), labels every
visited state with the expert's action, aggregates and trains ``--updates`` more BC updates on the
whole set. ``--bc-sizes 38 58`` adds BC on that many expert trajectories (the control: more
expert data instead of relabelled learner states). Every policy is evaluated (deterministically) on ``--eval-episodes`` episodes from
``--test-starts`` (4) start positions held out from the demonstrations (:func:`held_out_starts`, by
the seed). Prints the table (mean ± std over seeds of the mean score) and writes it as CSV.
(It defines no ``train``, so ``ilrl.recipes.available_recipes`` does not list it: a study built
from library parts, not a recipe.)
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import time
from pathlib import Path

import torch
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs.utils import ExplorationType

from ilrl.builders import build_actor, build_bc_loss, build_optimizer
from ilrl.collectors import BetaMixturePolicy, ExpertRelabel, RawObservationExpert, beta_schedule
from ilrl.data import ObservationNormalizer, collect_demonstrations, keys
from ilrl.envs import make_env
from ilrl.envs.highway import HORIZON, PurePursuitExpert, held_out_starts
from ilrl.evaluation import evaluate
from ilrl.objectives.training import optimizer_step

ENV_ID = "highway:racetrack-v0"
PAPER_CARLA = {"BC": (237.4, 18), "DAgger 1": (465.82, 38), "DAgger 2": (427.52, 58)}  # score (of 660), trajectories


def per_start(n: int, n_starts: int) -> list[int]:
    """Trajectories from each start for ``n`` in all: ``n // n_starts``, one more for the first ``n % n_starts``."""
    return [n // n_starts + int(index < n % n_starts) for index in range(n_starts)]


def expert_trajectories(expert, seed: int, starts: list[float], n: int, horizon: int) -> list[list]:
    """``n`` expert trajectories spread over ``starts`` (:func:`per_start`), one list of episodes
    (TensorDicts of (observation, action) rows) per start. Start ``i``'s ``j``-th episode is
    sub-env ``j`` of an env seeded by (seed, i), so a larger ``n`` keeps a smaller one's episodes:
    :func:`first_trajectories` takes those."""
    episodes = []
    for index, (start, count) in enumerate(zip(starts, per_start(n, len(starts)))):
        if not count:
            episodes.append([])
            continue
        env = make_env(ENV_ID, num_envs=count, seed=10_000 * seed + 100 * index, starts=[start],
                       max_episode_steps=horizon)
        demos = collect_demonstrations(env, expert, count, max_steps=horizon)[:]
        env.close()
        episodes.append([demos[demos[keys.EPISODE] == j].select(keys.OBSERVATION, keys.ACTION) for j in range(count)])
    return episodes


def first_trajectories(episodes: list[list], n: int):
    """The (observation, action) rows of the first ``n`` of :func:`expert_trajectories`' episodes."""
    counts = per_start(n, len(episodes))
    return torch.cat([episode for start, count in zip(episodes, counts) for episode in start[:count]])


def learner(args, env):
    """A fresh policy, its BC loss and optimiser."""
    actor = build_actor({"hidden_sizes": args.hidden_sizes, "activation": "relu"}, env)
    loss = build_bc_loss({}, actor, env)
    return actor, loss, build_optimizer(loss.parameters(), {"name": "adam", "lr": args.lr})


def one_seed(seed: int, args) -> list[dict]:
    """BC, the DAgger iterations and the BC controls on one seed: one row per policy."""
    torch.manual_seed(seed)
    train_starts, test_starts = held_out_starts(seed, args.train_starts, args.test_starts)
    expert = PurePursuitExpert()
    initial = args.train_starts * args.per_start  # --per-start trajectories from each demonstration start
    episodes = expert_trajectories(expert, seed, train_starts, max([initial, *args.bc_sizes]), args.horizon)
    demos = first_trajectories(episodes, initial)
    normalizer = ObservationNormalizer.fit(demos)
    eval_env = make_env(ENV_ID, num_envs=args.eval_episodes, seed=10_000 * seed + 5000, starts=test_starts,
                        max_episode_steps=args.horizon, normalizer=normalizer)
    collect_env = make_env(ENV_ID, num_envs=args.per_iteration, seed=10_000 * seed + 7000, starts=train_starts,
                           max_episode_steps=args.horizon, normalizer=normalizer)
    actor, loss, optimizer = learner(args, eval_env)
    raw_expert = RawObservationExpert(expert, normalizer)  # the learner sees normalised observations
    capacity = len(demos) + args.iterations * args.per_iteration * args.horizon
    aggregate = TensorDictReplayBuffer(storage=LazyTensorStorage(capacity), batch_size=args.batch_size)
    aggregate.extend(normalizer.apply_to(demos))
    rows, trajectories = [], initial

    def record(method: str, policy, trajectories: int, transitions: int, updates: int) -> None:
        metrics = evaluate(policy, eval_env, args.eval_episodes, seed=10_000 * seed + 5000)
        rows.append({"seed": seed, "method": method, "trajectories": trajectories, "transitions": transitions,
                     "updates": updates, "score_mean": metrics["return_mean"], "score_std": metrics["return_std"],
                     "length_mean": metrics["episode_length_mean"]})
        print(f"seed {seed} {method:>9}: {metrics['return_mean']:7.1f} ± {metrics['return_std']:5.1f} "
              f"({trajectories} trajectories, episode length {metrics['episode_length_mean']:.0f})", flush=True)

    for iteration in range(args.iterations + 1):
        if iteration > 0:
            beta = beta_schedule("exponential", iteration - 1, beta0=args.beta0, decay=0.5)
            visited = collect_demonstrations(collect_env, BetaMixturePolicy(actor, raw_expert, beta), args.per_iteration,
                                             max_steps=args.horizon, exploration_type=ExplorationType.RANDOM)[:].clone()
            aggregate.extend(ExpertRelabel(raw_expert)(visited).select(keys.OBSERVATION, keys.ACTION))
            trajectories += args.per_iteration
        for _ in range(args.updates):
            optimizer_step(loss(aggregate.sample()), optimizer)
        record("BC" if iteration == 0 else f"DAgger {iteration}", actor, trajectories, len(aggregate),
               args.updates * (iteration + 1))
    for size in args.bc_sizes:  # BC on as many expert trajectories as a DAgger iteration has, all from the expert
        expert_demos = normalizer.apply_to(first_trajectories(episodes, size))
        buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(len(expert_demos)), batch_size=args.batch_size)
        buffer.extend(expert_demos)
        bc_actor, bc_loss, bc_optimizer = learner(args, eval_env)
        bc_updates = args.bc_updates or args.updates * (args.iterations + 1)
        for _ in range(bc_updates):
            optimizer_step(bc_loss(buffer.sample()), bc_optimizer)
        record(f"BC {size}", bc_actor, size, len(buffer), bc_updates)
    collect_env.close()
    eval_env.close()
    expert_env = make_env(ENV_ID, num_envs=args.eval_episodes, seed=10_000 * seed + 5000, starts=test_starts,
                          max_episode_steps=args.horizon)
    expert_score = evaluate(expert, expert_env, args.eval_episodes, seed=10_000 * seed + 5000)["return_mean"]
    rows.append({"seed": seed, "method": "expert", "trajectories": 0, "transitions": 0, "score_mean": expert_score,
                 "updates": 0, "score_std": 0.0, "length_mean": float(args.horizon)})
    return rows


def table(rows: list[dict], horizon: int) -> str:
    """The table in the paper's shape: one column per policy, mean ± std over seeds."""
    methods = list(dict.fromkeys(row["method"] for row in rows))
    cells, counts = [], []
    for method in methods:
        values = [row["score_mean"] for row in rows if row["method"] == method]
        spread = statistics.pstdev(values) if len(values) > 1 else 0.0
        cells.append(f"{statistics.mean(values):.1f} ± {spread:.1f}")
        first = next(row for row in rows if row["method"] == method)
        counts.append(f"{first['trajectories']}, {first['updates']} updates" if method.startswith("BC ")
                      else first["trajectories"])
    header = [f"{m.split(' ')[0] if m.startswith('BC ') else m} ({n})" if m != "expert" else m
              for m, n in zip(methods, counts)]
    seeds = sorted({row["seed"] for row in rows})
    return "\n".join([f"| {' | '.join(header)} |", f"|{'---:|' * len(header)}", f"| {' | '.join(cells)} |", "",
                      f"score per {horizon}-step episode (at most {1.5 * horizon:.0f}) on held-out starts; "
                      f"mean ± std over seeds {seeds}; (n): trajectories trained on"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--train-starts", type=int, default=6)
    parser.add_argument("--per-start", type=int, default=3)
    parser.add_argument("--test-starts", type=int, default=4)
    parser.add_argument("--iterations", type=int, default=4)
    parser.add_argument("--per-iteration", type=int, default=20)
    parser.add_argument("--beta0", type=float, default=0.5, help="β of the first DAgger iteration, halved after each")
    parser.add_argument("--updates", type=int, default=2000, help="BC updates per iteration (BC's fit included)")
    parser.add_argument("--batch-size", type=int, default=256)
    parser.add_argument("--lr", type=float, default=1e-3)
    parser.add_argument("--hidden-sizes", type=int, nargs="+", default=[256, 256])
    parser.add_argument("--bc-sizes", type=int, nargs="*", default=[],
                        help="also BC on this many expert trajectories each (from the demonstration starts), "
                             "trained --bc-updates updates")
    parser.add_argument("--bc-updates", type=int, default=None,
                        help="updates of those BC controls (default: as many as DAgger's last iteration has had)")
    parser.add_argument("--eval-episodes", type=int, default=20)
    parser.add_argument("--horizon", type=int, default=HORIZON)
    parser.add_argument("--out", type=Path, default=Path("experiments/highway/racetrack_dagger.csv"))
    args = parser.parse_args()
    torch.set_num_threads(1)
    start = time.perf_counter()
    rows = [row for seed in args.seeds for row in one_seed(seed, args)]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with open(args.out, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    # The same scores by method, each a list over the seeds (what the results registry reads).
    seeds = list(dict.fromkeys(row["seed"] for row in rows))
    per_seed = {method: [next(r["score_mean"] for r in rows if r["seed"] == seed and r["method"] == method)
                         for seed in seeds] for method in dict.fromkeys(row["method"] for row in rows)}
    args.out.with_suffix(".json").write_text(json.dumps({"seeds": seeds, "per_seed": per_seed}, indent=2))
    print(table(rows, args.horizon))
    print("\nthe paper (CARLA, 440 steps, at most 660): "
          + ", ".join(f"{m} ({n}) {s}" for m, (s, n) in PAPER_CARLA.items()))
    print(f"wrote {args.out} and {args.out.with_suffix('.json').name} in {time.perf_counter() - start:.0f} s")


if __name__ == "__main__":
    main()
