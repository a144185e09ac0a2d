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

``--infogail 0 1 2`` adds the paper's InfoGAIL rows: BC's set (0) and the sets after DAgger
iterations 1 and 2, each saved as a demonstration set (whole raw transitions, the relabelled
learner states with the expert's actions) under ``--work-dir``'s ``datasets/``, and
``recipes/infogail/infogail_ppo.py`` trained on each (``INFOGAIL``'s settings, ``--infogail-frames``
env steps, episodes from the demonstration starts) and evaluated on the same held-out starts. The
InfoGAIL runs come after every seed's table, so the BC and DAgger rows are those of a run without them.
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
from tensordict import TensorDict
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs.utils import ExplorationType

from ilrl.builders import build_actor, build_bc_loss, build_optimizer
from ilrl.collectors import BetaMixturePolicy, ExpertRelabel, RawObservationExpert, beta_schedule
from ilrl.data import ObservationNormalizer, collect_demonstrations, keys, save_demonstrations
from ilrl.data.validate import BUFFER_INDEX
from ilrl.envs import make_env
from ilrl.envs.highway import HORIZON, PurePursuitExpert, held_out_starts
from ilrl.evaluation import evaluate
from ilrl.objectives.training import optimizer_step

ENV_ID = "highway:racetrack-v0"
# InfoGAIL's settings, the racetrack's two-style run's (recipes/infogail/README.md) with Q on the whole observation
INFOGAIL = [
    f"env={ENV_ID}", "demos.n_transitions=null", "demos.n_trajectories=null", "normalize=true", "latent.dim=2",
    "policy.encoding=grid", "critic.encoding=grid", "discriminator.encoding=grid", "posterior.encoding=grid",
    "posterior.input=state", "num_envs=16", "frames_per_batch=3200", "eval_every=10", "bc_warm_start.updates=0",
    "infogail.mi_coef=0.6", "infogail.centered=true", "posterior_optim.updates_per_iteration=20",
    "policy_average_decay=null", "checkpoint_every=0", "progress=false",
]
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
        episodes.append([demos[demos[keys.EPISODE] == j].exclude(BUFFER_INDEX) for j in range(count)])
    return episodes


def first_episodes(episodes: list[list], n: int) -> list:
    """The first ``n`` of :func:`expert_trajectories`' episodes (whole transitions)."""
    counts = per_start(n, len(episodes))
    return [episode for start, count in zip(episodes, counts) for episode in start[:count]]


def first_trajectories(episodes: list[list], n: int):
    """The (observation, action) rows of the first ``n`` of :func:`expert_trajectories`' episodes."""
    return torch.cat([episode.select(keys.OBSERVATION, keys.ACTION) for episode in first_episodes(episodes, n)])


def dataset(pieces: list) -> TensorDict:
    """Whole-transition pieces (expert episodes, relabelled DAgger rollouts) as one demonstration
    set: the fields they share, episodes renumbered 0, 1, ... in order."""
    shared = set.intersection(*(set(piece.keys(True, True)) for piece in pieces))
    parts, offset = [], 0
    for piece in pieces:
        piece = piece.select(*[key for key in piece.keys(True, True) if key in shared]).clone()
        _, local = torch.unique_consecutive(piece[keys.EPISODE].reshape(-1), return_inverse=True)
        piece[keys.EPISODE] = (local + offset).reshape(piece[keys.EPISODE].shape)
        offset += int(local.max()) + 1
        parts.append(piece)
    return torch.cat(parts)


def learner(args, env):
    """A fresh policy, its BC loss and optimiser."""
    actor = build_actor({"hidden_sizes": args.hidden_sizes, "activation": "relu"}, env)
    loss = build_bc_loss({}, actor, env)
    return actor, loss, build_optimizer(loss.parameters(), {"name": "adam", "lr": args.lr})


def one_seed(seed: int, args, datasets: list) -> list[dict]:
    """BC, the DAgger iterations and the BC controls on one seed: one row per policy. The
    datasets of the iterations in ``args.infogail`` are saved, and ``(iteration, trajectories,
    path)`` of each appended to ``datasets``."""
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
    pieces = first_episodes(episodes, initial)  # the aggregate as whole raw transitions (InfoGAIL's datasets)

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
            relabelled = ExpertRelabel(raw_expert)(visited)
            aggregate.extend(relabelled.select(keys.OBSERVATION, keys.ACTION))
            trajectories += args.per_iteration
            if args.infogail:  # InfoGAIL's datasets: raw observations (the env normalised what it gave the learner)
                raw = relabelled.exclude(BUFFER_INDEX)
                for key in (keys.OBSERVATION, (keys.NEXT, keys.OBSERVATION)):
                    raw.set(key, normalizer.denormalize(raw.get(key)))
                pieces.append(raw)
        for _ in range(args.updates):
            optimizer_step(loss(aggregate.sample()), optimizer)
        record("BC" if iteration == 0 else f"DAgger {iteration}", actor, trajectories, len(aggregate),
               args.updates * (iteration + 1))
        if iteration in args.infogail:  # InfoGAIL trains on this set after the table's runs
            saved = save_demonstrations(dataset(pieces), args.work_dir / "datasets" / f"seed{seed}-dagger{iteration}",
                                        metadata={"env_name": ENV_ID, "dagger_iteration": iteration,
                                                  "trajectories": trajectories})
            datasets.append((iteration, trajectories, saved))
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


def infogail_rows(seed: int, args, datasets: list) -> list[dict]:
    """InfoGAIL (``recipes/infogail/infogail_ppo.py``) trained on each saved DAgger dataset of
    ``seed``, evaluated on the seed's held-out starts: one row per dataset."""
    from ilrl.recipes import run_recipe  # hydra's composition, only where InfoGAIL runs

    train_starts, test_starts = held_out_starts(seed, args.train_starts, args.test_starts)
    rows = []
    for iteration, trajectories, path in datasets:
        name = "InfoGAIL (BC's data)" if iteration == 0 else f"InfoGAIL (DAgger {iteration}'s data)"
        metrics = run_recipe("infogail_ppo", [
            *INFOGAIL, f"total_frames={args.infogail_frames}", f"demos.path={path}", f"seed={seed}",
            f"env_options.starts={list(train_starts)}", f"eval_env_options.starts={list(test_starts)}",
            f"env_options.max_episode_steps={args.horizon}", f"eval_num_envs={args.eval_episodes}",
            f"eval_episodes={args.eval_episodes}",
            f"run_dir={args.work_dir / 'runs' / f'seed{seed}-infogail-dagger{iteration}'}"])
        rows.append({"seed": seed, "method": name, "trajectories": trajectories,
                     "transitions": metrics["n_demo_transitions"], "updates": metrics["updates"],
                     "score_mean": metrics["return_mean"], "score_std": metrics["return_std"],
                     "length_mean": metrics["episode_length_mean"]})
        print(f"seed {seed} {name}: {metrics['return_mean']:7.1f} ± {metrics['return_std']:5.1f} "
              f"({trajectories} trajectories, episode length {metrics['episode_length_mean']:.0f})", flush=True)
    return rows


def table(rows: list[dict], horizon: int) -> str:
    """The table in the paper's shape: one column per policy, mean ± std over seeds."""
    methods = sorted(dict.fromkeys(row["method"] for row in rows), key=lambda method: method == "expert")  # expert last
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
    parser.add_argument("--infogail", type=int, nargs="*", default=[],
                        help="also InfoGAIL on these datasets (0: BC's, i: DAgger iteration i's), saved in --work-dir")
    parser.add_argument("--infogail-frames", type=int, default=360_000, help="env steps of each InfoGAIL run")
    parser.add_argument("--out", type=Path, default=Path("experiments/highway/racetrack_dagger.csv"))
    parser.add_argument("--work-dir", type=Path, default=Path("runs/highway_table"),
                        help="where --infogail's datasets (datasets/) and InfoGAIL's run folders (runs/) go")
    args = parser.parse_args()
    torch.set_num_threads(1)
    start = time.perf_counter()
    datasets = {seed: [] for seed in args.seeds}
    rows = [row for seed in args.seeds for row in one_seed(seed, args, datasets[seed])]
    # InfoGAIL after every seed's table: its runs seed every generator, the table's runs stay as without it
    rows += [row for seed in args.seeds for row in infogail_rows(seed, args, datasets[seed])]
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
