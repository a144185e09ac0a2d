"""Env steps per second of ``ilrl.envs.DoorsEnv`` at batch 1, 64 and 4096, in one run.

"Env steps" always counts grid steps: TorchRL steps x batch size. Rows, at each batch size:

- random, ``env.rollout(T)``: random actions from the action spec (no policy);
- random, ``step + step_mdp`` loop: ``env.rand_action``, ``env.step``, ``step_mdp``, a full reset
  every 32 steps (the horizon) so every step is inside an episode;
- random, ``step_and_maybe_reset`` loop: the collectors' own stepping, partial resets;
- expert, ``env.rollout(T, policy=DoorsExpert())``;
- expert, ``step_and_maybe_reset`` loop with the expert computing each action;

plus a TorchRL ``Collector`` over ``DoorsEnv(batch_size=4096)`` (random and expert policy; one
collector batch = 4096 x 32 frames, one full episode of every grid), the random loop and Collector
at the largest batch again with the compact ``observation_dtype=torch.int8`` option (context rows:
the default env is float32), and the baseline: the same rules
written as a plain per-env numpy loop (:class:`NumpyDoors`, one grid stepped at a time, the way a
gymnasium env is written; checked step by step against ``DoorsEnv`` before timing).

Each row is timed in chunks; repeats interleave the rows (the order rotates) and the table gives the
median chunk. Three ratio columns, all from the same run: against the per-env numpy loop (the
baseline), against the batch-1 random rollout (TorchRL's per-step overhead: what batching buys) and
against ``env.rollout`` of the same policy at the same batch size (what the hand-written loop saves
or costs). One torch thread (ilrl's collection runs single-threaded).

    python benchmarks/doors_throughput.py            # a minute or two; markdown table + JSON
    python benchmarks/doors_throughput.py --quick    # smoke test, a few seconds
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import torch
from reporting import command_line, machine_note, write_report
from torchrl.collectors import Collector
from torchrl.envs.utils import step_mdp

from ilrl.envs import DoorsEnv
from ilrl.envs.doors import AGENT, DOOR_COLUMNS, EMPTY, HORIZON, SIZE, START, START_ROW, WALL, WALL_ROW
from ilrl.experts import DoorsExpert

REPO = Path(__file__).resolve().parents[1]
# TorchRL steps per timed chunk at each batch size: chunks of similar length at every batch size.
DEFAULT_STEPS = {1: 512, 64: 256, 4096: 32}
QUICK_STEPS = {1: 32, 64: 32}
NUMPY_STEPS = 4096  # per-env steps per chunk of the numpy baseline
NUMPY_DELTAS = np.array([[0, 0], [0, 1], [1, 0], [0, -1], [-1, 0]])


class NumpyDoors:
    """One Doors grid with the same rules as ``DoorsEnv``, in plain numpy: the per-env baseline."""

    def __init__(self):
        self.wall = np.zeros((SIZE, SIZE), dtype=bool)
        self.wall[WALL_ROW] = True
        self.wall[WALL_ROW, list(DOOR_COLUMNS)] = False
        self.background = np.where(self.wall, WALL, EMPTY).astype(np.float32).ravel()

    def reset(self, start_column: int) -> np.ndarray:
        self.start, self.row, self.col, self.t = start_column, START_ROW, start_column, 0
        self.goal = np.array([0.0, SIZE - 1 - start_column])
        return self.observe()

    def observe(self) -> np.ndarray:
        obs = self.background.copy()
        obs[self.row * SIZE + self.col] = AGENT
        obs[START_ROW * SIZE + self.start] = START
        return obs

    def step(self, action: int) -> tuple[np.ndarray, float, bool]:
        before = np.hypot(self.row - self.goal[0], self.col - self.goal[1])
        row, col = self.row + NUMPY_DELTAS[action, 0], self.col + NUMPY_DELTAS[action, 1]
        if 0 <= row < SIZE and 0 <= col < SIZE and not self.wall[row, col]:
            self.row, self.col = row, col
        self.t += 1
        reward = before - np.hypot(self.row - self.goal[0], self.col - self.goal[1])
        return self.observe(), float(reward), self.t >= HORIZON


def check_numpy_matches(episodes: int = 15) -> None:
    """The baseline computes DoorsEnv's observations and rewards (random actions, every start)."""
    from tensordict import TensorDict

    env, plain = DoorsEnv(batch_size=1, seed=0), NumpyDoors()
    gen = np.random.default_rng(0)
    for start in range(episodes):
        td = env.reset(TensorDict({"start_column": torch.tensor([start])}, [1]))
        obs = plain.reset(start)
        for _ in range(HORIZON):
            assert np.array_equal(td["observation"][0].numpy(), obs), "observations differ"
            action = int(gen.integers(5))
            td["action"] = torch.tensor([action])
            td = env.step(td)
            obs, reward, truncated = plain.step(action)
            assert abs(td["next", "reward"].item() - reward) < 1e-5, "rewards differ"
            assert td["next", "truncated"].item() == truncated, "truncation differs"
            td = step_mdp(td)


def numpy_chunk(steps: int) -> Callable[[], float]:
    env, gen = NumpyDoors(), np.random.default_rng(0)

    def chunk() -> float:
        actions = gen.integers(5, size=steps)
        start = time.perf_counter()
        env.reset(int(actions[0]) % SIZE)
        for a in actions:
            _, _, truncated = env.step(a)
            if truncated:
                env.reset(int(a) % SIZE)
        return time.perf_counter() - start

    return chunk


def rollout_chunk(env: DoorsEnv, steps: int, policy=None) -> Callable[[], float]:
    def chunk() -> float:
        start = time.perf_counter()
        env.rollout(steps, policy=policy, break_when_any_done=False)
        return time.perf_counter() - start

    return chunk


def step_mdp_chunk(env: DoorsEnv, steps: int) -> Callable[[], float]:
    def chunk() -> float:
        start = time.perf_counter()
        td = env.reset()
        for t in range(steps):
            if t and t % HORIZON == 0:
                td = env.reset()
            td = step_mdp(env.step(env.rand_action(td)))
        return time.perf_counter() - start

    return chunk


def maybe_reset_chunk(env: DoorsEnv, steps: int, policy=None) -> Callable[[], float]:
    def chunk() -> float:
        start = time.perf_counter()
        td = env.reset()
        for _ in range(steps):
            td = policy(td) if policy is not None else env.rand_action(td)
            _, td = env.step_and_maybe_reset(td)
        return time.perf_counter() - start

    return chunk


def collector_chunk(env: DoorsEnv, policy, batches: int) -> Callable[[], float]:
    frames = env.batch_size.numel() * HORIZON
    collector = Collector(
        env, policy, frames_per_batch=frames, total_frames=-1, auto_register_policy_transforms=False
    )
    iterator = iter(collector)

    def chunk() -> float:
        start = time.perf_counter()
        for _ in range(batches):
            next(iterator)
        return time.perf_counter() - start

    chunk.collector = collector
    return chunk


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--quick", action="store_true", help="batch 1 and 64 only, tiny chunks (smoke test)")
    parser.add_argument("--batch-sizes", type=int, nargs="+", default=None, help="default: 1 64 4096")
    parser.add_argument("--repeats", type=int, default=7, help="chunks per row, interleaved across rows")
    parser.add_argument(
        "--steps", type=int, default=None, help="TorchRL steps per chunk (default: per batch size)"
    )
    parser.add_argument(
        "--collector-batch", type=int, default=4096, help="env batch of the Collector rows (0: none)"
    )
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--out", default=str(REPO / "runs" / "benchmarks" / "doors_throughput.json"))
    args = parser.parse_args(argv)
    steps_for = dict(QUICK_STEPS if args.quick else DEFAULT_STEPS)
    if args.batch_sizes is None:
        args.batch_sizes = list(steps_for)
    if args.quick:
        args.repeats, args.collector_batch = min(args.repeats, 2), min(args.collector_batch, 64)
    torch.set_num_threads(args.threads)
    load_start = os.getloadavg()

    check_numpy_matches()
    numpy_steps = 256 if args.quick else NUMPY_STEPS
    rows = [  # dicts: batch, policy, method, steps_per_chunk (TorchRL steps), chunk
        {"batch": 1, "policy": "random", "method": "per-env numpy loop (baseline)", "steps": numpy_steps,
         "chunk": numpy_chunk(numpy_steps)}
    ]
    for batch in args.batch_sizes:
        steps = args.steps or steps_for.get(batch, 32)
        env = DoorsEnv(batch_size=batch, seed=0)
        expert = DoorsExpert()
        rows += [
            {
                "batch": batch,
                "policy": "random",
                "method": "env.rollout",
                "steps": steps,
                "chunk": rollout_chunk(env, steps),
            },
            {
                "batch": batch,
                "policy": "random",
                "method": "step + step_mdp loop",
                "steps": steps,
                "chunk": step_mdp_chunk(env, steps),
            },
            {
                "batch": batch,
                "policy": "random",
                "method": "step_and_maybe_reset loop",
                "steps": steps,
                "chunk": maybe_reset_chunk(env, steps),
            },
            {
                "batch": batch,
                "policy": "expert",
                "method": "env.rollout",
                "steps": steps,
                "chunk": rollout_chunk(env, steps, expert),
            },
            {
                "batch": batch,
                "policy": "expert",
                "method": "step_and_maybe_reset loop",
                "steps": steps,
                "chunk": maybe_reset_chunk(env, steps, expert),
            },
        ]
    if args.batch_sizes:
        batch = max(args.batch_sizes)
        steps = args.steps or steps_for.get(batch, 32)
        rows.append({"batch": batch, "policy": "random", "method": "step_and_maybe_reset loop, int8 observation",
                     "steps": steps,
                     "chunk": maybe_reset_chunk(DoorsEnv(batch_size=batch, seed=0, observation_dtype=torch.int8), steps)})
    collectors = []
    if args.collector_batch:
        batch = args.collector_batch
        for policy_name, policy in (("random", None), ("expert", DoorsExpert())):
            chunk = collector_chunk(DoorsEnv(batch_size=batch, seed=1), policy, batches=1)
            collectors.append(chunk.collector)
            rows.append(
                {
                    "batch": batch,
                    "policy": policy_name,
                    "method": f"Collector ({batch * HORIZON} frames/batch)",
                    "steps": HORIZON,
                    "chunk": chunk,
                }
            )
        chunk = collector_chunk(DoorsEnv(batch_size=batch, seed=1, observation_dtype=torch.int8), None, batches=1)
        collectors.append(chunk.collector)
        rows.append({"batch": batch, "policy": "random", "method": f"Collector ({batch * HORIZON} frames/batch), int8 observation",
                     "steps": HORIZON, "chunk": chunk})

    times: list[list[float]] = [[] for _ in rows]
    try:
        for row in rows:  # warm-up
            row["chunk"]()
        for repeat in range(args.repeats):
            shift = repeat % len(rows)
            order = list(range(shift, len(rows))) + list(range(shift))
            for i in order:
                times[i].append(rows[i]["chunk"]())
    finally:
        for collector in collectors:
            collector.shutdown()

    results = []
    for row, ts in zip(rows, times):
        env_steps = row["steps"] * row["batch"]
        rates = [env_steps / t for t in ts]
        results.append(
            {
                "batch": row["batch"],
                "policy": row["policy"],
                "method": row["method"],
                "torchrl_steps_per_chunk": row["steps"],
                "env_steps_per_s": env_steps / statistics.median(ts),
                "env_steps_per_s_min": min(rates),
                "env_steps_per_s_max": max(rates),
            }
        )
    by_key = {(r["batch"], r["policy"], r["method"]): r["env_steps_per_s"] for r in results}
    base_batch = min(args.batch_sizes)
    base = by_key[(base_batch, "random", "env.rollout")]
    numpy_base = by_key[(1, "random", "per-env numpy loop (baseline)")]
    for r in results:
        r["ratio_vs_numpy_loop"] = r["env_steps_per_s"] / numpy_base
        r["ratio_vs_batch1_random_rollout"] = r["env_steps_per_s"] / base
        same = by_key.get((r["batch"], r["policy"], "env.rollout"))
        r["ratio_vs_rollout_same_batch"] = r["env_steps_per_s"] / same if same else None
    load_end = os.getloadavg()
    machine = {**machine_note(loadavg_end=load_end), "loadavg_start": load_start}

    print("\n## DoorsEnv throughput (env steps/s = TorchRL steps x batch)\n")
    print(
        f"machine: {machine['cpu_count']} cores ({machine['processor']}), torch {machine['torch']}, torchrl "
        f"{machine['torchrl']}, tensordict {machine['tensordict']}, {args.threads} torch thread(s); load average "
        f"{load_start[0]:.2f} at start, {load_end[0]:.2f} at end; {args.repeats} interleaved chunks per row, medians\n"
    )
    print(
        f"| batch | policy | method | env steps/s (median) | min-max | vs per-env numpy loop "
        f"| vs batch-{base_batch} random rollout | vs rollout, same batch |"
    )
    print("|---:|---|---|---:|---:|---:|---:|---:|")
    for r in results:
        same = r["ratio_vs_rollout_same_batch"]
        print(
            f"| {r['batch']} | {r['policy']} | {r['method']} | {r['env_steps_per_s']:,.0f} | "
            f"{r['env_steps_per_s_min']:,.0f}-{r['env_steps_per_s_max']:,.0f} | {r['ratio_vs_numpy_loop']:.2f}x | "
            f"{r['ratio_vs_batch1_random_rollout']:.1f}x | "
            f"{'-' if same is None else f'{same:.2f}x'} |"
        )

    report = {
        "benchmark": "doors_throughput",
        "command": command_line(argv),
        "config": vars(args),
        "machine": machine,
        "rows": results,
    }
    write_report(args.out, report)
    return report


if __name__ == "__main__":
    main()
