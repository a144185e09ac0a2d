"""Collection throughput on gym:HalfCheetah-v5 (simulator steps/s): raw gymnasium, gymnasium's
``SyncVectorEnv``, ilrl's ``make_env`` + ``build_collector`` with an MLP policy, and TorchRL's plain
``GymEnv`` + ``Collector``, measured side by side in one run.

"Env steps" always counts simulator steps (TorchRL steps x ``num_envs``). Rows:

- gymnasium ``env.step``, 1 env: ``gym.make("HalfCheetah-v5")``, random actions from
  ``action_space.sample()``, ``reset()`` at the end of an episode. **The baseline** of every ratio.
- gymnasium ``SyncVectorEnv``, N envs: random actions from the vector action space, gymnasium's
  ``SAME_STEP`` autoreset (so every call steps every simulator).
- ilrl, MLP policy, N envs: ``make_env("gym:HalfCheetah-v5", num_envs=N)`` (N simulators in one
  ``SyncVectorEnv`` behind one ``ilrl.envs.vector.VectorGymEnv``, no declared device) and
  ``ilrl.builders.build_collector`` (TorchRL's ``Collector``, the recipes' direct backend) with
  ``build_actor``'s 64x64 tanh tanh-Gaussian policy (``recipes/ppo/config.yaml``'s ``policy``),
  sampling actions; one chunk is one collector batch of ``--frames`` frames (2048 in the recipe).
- ilrl over TorchRL's wrapper, N envs: the same collector and policy over ``GymWrapper`` +
  ``DoubleToFloat`` + ``StepCounter`` (``ilrl.envs.vector.torchrl_vector_env``: TorchRL's own wrapper
  in place of ``VectorGymEnv``; the same TensorDicts, ``tests/envs/test_vector.py``).
- ilrl through ``SyncVectorEnv.step``, N envs (``--vector-step-rows``): make_env's env with
  ``VectorGymEnv(step_sub_envs=False)``, which steps through gymnasium's vector step (it also merges
  the sub-envs' info dicts) instead of each sub-env's own ``step``; the same TensorDicts.
- ilrl in TorchRL's ``TransformedEnv``, N envs (``--transformed-env-rows``): make_env's ``VectorGymEnv`` in a
  plain ``TransformedEnv`` with an empty ``Compose``, so every step goes through ``EnvBase.step`` and
  ``step_mdp`` rather than ``LeanTransformedEnv``'s written-out path; the same TensorDicts.
- ilrl, random policy, N envs: the same collector with ``policy=None`` (TorchRL's random policy): the
  env path without the network, so that the MLP rows split into simulators + TorchRL plumbing + policy.
- TorchRL ``GymEnv`` + ``Collector``, 1 env: ``TransformedEnv(GymEnv("HalfCheetah-v5"), DoubleToFloat())``
  and a plain ``Collector`` with the same policy: TorchRL's own path, the reference for ilrl's.

Every row is timed in chunks of about ``--frames`` simulator steps; the repeats interleave the rows
(the order rotates each repeat) and the table reports medians. Ratios divide by the single-env
gymnasium loop's median from the same run; each chunk also records this process's CPU time
(``time.process_time``; everything runs in this one process, one torch thread), whose ratio moves
less when other jobs preempt the benchmark. The figure to read: the ilrl MLP-policy collector's
ratio to raw single-env gymnasium (ilrl aims at >= 0.5x).

    python benchmarks/collection_throughput.py            # a few minutes; markdown table + JSON
    python benchmarks/collection_throughput.py --quick    # smoke test, a few seconds
    python benchmarks/collection_throughput.py --profile 8   # also cProfile the ilrl MLP collector at 8 envs
"""

from __future__ import annotations

import argparse
import functools
import os
import statistics
from collections.abc import Callable
from pathlib import Path

import gymnasium as gym
import torch
from reporting import command_line, cprofile, machine_note, write_report
from reporting import timed as timed_calls
from torchrl.collectors import Collector
from torchrl.envs import Compose, DoubleToFloat, GymEnv, TransformedEnv

from ilrl.builders import build_actor, build_collector
from ilrl.envs import make_env
from ilrl.envs.vector import VectorGymEnv, sync_vector_env, torchrl_vector_env

ENV = "HalfCheetah-v5"
POLICY = {"hidden_sizes": [64, 64], "activation": "tanh", "distribution": None}  # recipes/ppo/config.yaml
REPO = Path(__file__).resolve().parents[1]
TARGET = 0.5


def timed(run: Callable[[], None]) -> Callable[[], tuple[float, float]]:
    """A chunk function: run once, return (wall seconds, this process's CPU seconds)."""
    return functools.partial(timed_calls(run), 1)


def raw_gym_chunk(steps: int, seed: int) -> Callable[[], tuple[float, float]]:
    env = gym.make(ENV)
    env.reset(seed=seed)
    env.action_space.seed(seed)

    def run() -> None:
        for _ in range(steps):
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            if terminated or truncated:
                env.reset()

    return timed(run)


def sync_vector_chunk(num_envs: int, steps: int, seed: int) -> Callable[[], tuple[float, float]]:
    vec = gym.vector.SyncVectorEnv(
        [lambda: gym.make(ENV)] * num_envs, autoreset_mode=gym.vector.AutoresetMode.SAME_STEP
    )
    vec.reset(seed=seed)
    vec.action_space.seed(seed)

    def run() -> None:
        for _ in range(steps // num_envs):
            vec.step(vec.action_space.sample())

    return timed(run)


def collector_chunk(collector) -> Callable[[], tuple[float, float]]:
    iterator = iter(collector)
    return timed(lambda: next(iterator))


def make_policy(env):
    torch.manual_seed(0)
    return build_actor(POLICY, env)


def ilrl_collector(num_envs: int, frames: int, seed: int, mlp: bool, direct_sampler: bool = True,
                   torchrl_wrapper: bool = False, vector_step: bool = False, transformed_env: bool = False):
    if torchrl_wrapper:  # TorchRL's wrapper, not VectorGymEnv: GymWrapper + DoubleToFloat + StepCounter
        env = torchrl_vector_env(sync_vector_env(functools.partial(gym.make, ENV), num_envs))
        env.set_seed(seed)
    elif vector_step:  # VectorGymEnv through SyncVectorEnv.step instead of each sub-env's step
        env = TransformedEnv(VectorGymEnv(sync_vector_env(functools.partial(gym.make, ENV), num_envs),
                                          step_sub_envs=False))
        env.set_seed(seed)
    else:
        env = make_env(f"gym:{ENV}", num_envs=num_envs, seed=seed)
        if transformed_env:  # TorchRL's TransformedEnv step and step_mdp instead of LeanTransformedEnv's
            env = TransformedEnv(env.base_env, Compose())
    return build_collector(env, make_policy(env) if mlp else None, frames_per_batch=frames, seed=seed,
                           direct_sampler=direct_sampler)


def torchrl_collector(frames: int, seed: int):
    env = TransformedEnv(GymEnv(ENV), DoubleToFloat())
    env.set_seed(seed)
    return Collector(env, make_policy(env), frames_per_batch=frames, total_frames=-1,
                     auto_register_policy_transforms=False)


def profile_collector(num_envs: int, frames: int, batches: int, top: int) -> str:
    collector = ilrl_collector(num_envs, frames, seed=0, mlp=True)
    iterator = iter(collector)
    next(iterator)

    def collect() -> None:
        for _ in range(batches):
            next(iterator)

    try:
        return cprofile(collect, top)
    finally:
        collector.shutdown()


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--quick", action="store_true", help="1 and 8 envs, tiny chunks (smoke test)")
    parser.add_argument("--num-envs", type=int, nargs="+", default=[1, 8, 16, 32, 64],
                        help="N of the vector and ilrl rows (default 1 8 16 32 64; 64 is recipes/ppo's num_envs)")
    parser.add_argument("--frames", type=int, default=2048,
                        help="simulator steps per chunk = frames per collector batch (a multiple of every N)")
    parser.add_argument("--repeats", type=int, default=7, help="chunks per row, interleaved across rows")
    parser.add_argument("--no-random-policy", action="store_true", help="skip the ilrl random-policy rows")
    parser.add_argument("--no-torchrl", action="store_true", help="skip the TorchRL GymEnv + Collector row")
    parser.add_argument("--no-actor-rows", action="store_true",
                        help="skip the ilrl MLP rows that sample through the ProbabilisticActor (direct_sampler=False)")
    parser.add_argument("--no-wrapper-rows", action="store_true",
                        help="skip the ilrl MLP rows over TorchRL's GymWrapper + DoubleToFloat + StepCounter "
                             "(TorchRL's wrapper in place of VectorGymEnv)")
    parser.add_argument("--vector-step-rows", action="store_true",
                        help="add ilrl MLP rows whose VectorGymEnv steps through SyncVectorEnv.step "
                             "(step_sub_envs=False, gymnasium's vector step)")
    parser.add_argument("--transformed-env-rows", action="store_true",
                        help="add ilrl MLP rows whose VectorGymEnv sits in TorchRL's TransformedEnv, not make_env's "
                             "LeanTransformedEnv (TorchRL's step and step_mdp)")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--profile", type=int, default=0, metavar="N",
                        help="after the table, cProfile the ilrl MLP collector at N envs (0: no profile)")
    parser.add_argument("--out", default=str(REPO / "runs" / "benchmarks" / "collection_throughput.json"))
    args = parser.parse_args(argv)
    if args.quick:
        args.num_envs = [n for n in args.num_envs if n <= 8] or [1]
        args.frames, args.repeats = 128, 2
    for n in args.num_envs:
        if args.frames % n:
            parser.error(f"--frames {args.frames} is not a multiple of num_envs {n}")
    torch.set_num_threads(args.threads)
    machine = machine_note()
    frames = args.frames

    # (row, kind, num_envs, chunk function); kind names the method for the JSON and the summary
    rows: list[tuple[str, str, int, Callable[[], tuple[float, float]]]] = [
        ("gymnasium env.step, 1 env (baseline)", "raw", 1, raw_gym_chunk(frames, seed=0))
    ]
    collectors = []
    for n in args.num_envs:
        rows.append(("gymnasium SyncVectorEnv, random actions", "vector", n, sync_vector_chunk(n, frames, seed=0)))
    for n in args.num_envs:
        collector = ilrl_collector(n, frames, seed=0, mlp=True)
        collectors.append(collector)
        rows.append(("ilrl make_env + build_collector, MLP policy", "ilrl_mlp", n, collector_chunk(collector)))
    if not args.no_actor_rows:
        for n in args.num_envs:
            collector = ilrl_collector(n, frames, seed=0, mlp=True, direct_sampler=False)
            collectors.append(collector)
            rows.append(("ilrl make_env + build_collector, MLP policy through ProbabilisticActor", "ilrl_mlp_actor", n,
                         collector_chunk(collector)))
    if not args.no_wrapper_rows:
        for n in args.num_envs:
            collector = ilrl_collector(n, frames, seed=0, mlp=True, torchrl_wrapper=True)
            collectors.append(collector)
            rows.append(("ilrl collector, MLP policy, over TorchRL's GymWrapper + DoubleToFloat + StepCounter",
                         "ilrl_mlp_gymwrapper", n, collector_chunk(collector)))
    if args.vector_step_rows:
        for n in args.num_envs:
            collector = ilrl_collector(n, frames, seed=0, mlp=True, vector_step=True)
            collectors.append(collector)
            rows.append(("ilrl collector, MLP policy, VectorGymEnv through SyncVectorEnv.step", "ilrl_mlp_vectorstep", n,
                         collector_chunk(collector)))
    if args.transformed_env_rows:
        for n in args.num_envs:
            collector = ilrl_collector(n, frames, seed=0, mlp=True, transformed_env=True)
            collectors.append(collector)
            rows.append(("ilrl collector, MLP policy, VectorGymEnv in TorchRL's TransformedEnv", "ilrl_mlp_transformed",
                         n, collector_chunk(collector)))
    if not args.no_random_policy:
        for n in args.num_envs:
            collector = ilrl_collector(n, frames, seed=0, mlp=False)
            collectors.append(collector)
            rows.append(("ilrl make_env + build_collector, random policy", "ilrl_random", n,
                         collector_chunk(collector)))
    if not args.no_torchrl:
        collector = torchrl_collector(frames, seed=0)
        collectors.append(collector)
        rows.append(("TorchRL GymEnv + Collector, MLP policy", "torchrl_gymenv", 1, collector_chunk(collector)))

    times: list[list[tuple[float, float]]] = [[] for _ in rows]
    try:
        for *_, chunk in rows:  # warm-up: first batches build caches, first episodes start
            chunk()
        for repeat in range(args.repeats):
            shift = repeat % len(rows)
            for i in list(range(shift, len(rows))) + list(range(shift)):
                times[i].append(rows[i][3]())
    finally:
        for collector in collectors:
            collector.shutdown()
    machine["loadavg_end"] = os.getloadavg()

    results = []
    for (name, kind, n, _), ts in zip(rows, times):
        steps = frames if kind != "vector" else (frames // n) * n
        rates = [steps / wall for wall, _ in ts]
        results.append({
            "row": name, "kind": kind, "num_envs": n, "env_steps_per_chunk": steps,
            "env_steps_per_s": steps / statistics.median(wall for wall, _ in ts),
            "env_steps_per_s_min": min(rates), "env_steps_per_s_max": max(rates),
            "env_steps_per_cpu_s": steps / statistics.median(cpu for _, cpu in ts),
        })
    base = results[0]
    by_key = {(r["kind"], r["num_envs"]): r for r in results}
    for r in results:
        r["ratio"] = r["env_steps_per_s"] / base["env_steps_per_s"]
        r["ratio_cpu"] = r["env_steps_per_cpu_s"] / base["env_steps_per_cpu_s"]
        vector = by_key.get(("vector", r["num_envs"]))
        r["ratio_vs_vector_same_n"] = (
            r["env_steps_per_s"] / vector["env_steps_per_s"] if vector and r["kind"] != "raw" else None
        )
        r["us_per_env_step"] = 1e6 / r["env_steps_per_s"]
        r["us_per_env_step_cpu"] = 1e6 / r["env_steps_per_cpu_s"]

    # Where an ilrl MLP step's CPU time goes: simulators (the SyncVectorEnv row), TorchRL's env and
    # collector plumbing (random-policy row minus it), the policy (MLP row minus the random one).
    breakdown = []
    for n in args.num_envs:
        vector, mlp, rand = (by_key.get((k, n)) for k in ("vector", "ilrl_mlp", "ilrl_random"))
        if rand is None:
            continue
        sim, env_path, total = vector["us_per_env_step_cpu"], rand["us_per_env_step_cpu"], mlp["us_per_env_step_cpu"]
        breakdown.append({"num_envs": n, "simulators_us": sim, "torchrl_env_collector_us": env_path - sim,
                          "policy_us": total - env_path, "total_us": total})
    met_wall = [r["num_envs"] for r in results if r["kind"] == "ilrl_mlp" and r["ratio"] >= TARGET]
    met_cpu = [r["num_envs"] for r in results if r["kind"] == "ilrl_mlp" and r["ratio_cpu"] >= TARGET]
    def speedup_over(kind: str) -> dict:
        """make_env's default collector against the ``kind`` rows, per num_envs, same run."""
        out = {}
        for n in args.num_envs:
            fast, other = by_key.get(("ilrl_mlp", n)), by_key.get((kind, n))
            if other is not None:
                out[n] = {"wall": fast["env_steps_per_s"] / other["env_steps_per_s"],
                          "cpu": fast["env_steps_per_cpu_s"] / other["env_steps_per_cpu_s"]}
        return out

    # DirectSampler against the ProbabilisticActor; VectorGymEnv against TorchRL's wrapper path
    sampler_speedup, env_speedup = speedup_over("ilrl_mlp_actor"), speedup_over("ilrl_mlp_gymwrapper")
    # VectorGymEnv stepping the sub-envs itself against SyncVectorEnv.step; LeanTransformedEnv against
    # TorchRL's TransformedEnv
    sub_env_speedup, lean_env_speedup = speedup_over("ilrl_mlp_vectorstep"), speedup_over("ilrl_mlp_transformed")
    summary = {
        "target": TARGET,
        "sub_env_step_speedup": sub_env_speedup,
        "lean_transformed_env_speedup": lean_env_speedup,
        "direct_sampler_speedup": sampler_speedup,
        "vector_gym_env_speedup": env_speedup,
        "smallest_num_envs_meeting_target_wall": min(met_wall) if met_wall else None,
        "smallest_num_envs_meeting_target_cpu": min(met_cpu) if met_cpu else None,
    }

    print(f"\n## Collection throughput, gym:{ENV} (env steps = simulator steps)\n")
    print(
        f"machine: {machine['cpu_count']} cores ({machine['processor']}), torch {machine['torch']}, torchrl "
        f"{machine['torchrl']}, tensordict {machine['tensordict']}, gymnasium {gym.__version__}, {args.threads} "
        f"torch thread(s); load average {machine['loadavg_start'][0]:.2f} at start, "
        f"{machine['loadavg_end'][0]:.2f} at end; {args.repeats} interleaved chunks of {frames} env steps per "
        "row, medians\n"
    )
    print("| row | num_envs | env steps/s (median) | min-max | ratio vs raw 1 env | ratio, CPU time "
          "| vs SyncVectorEnv, same N | us per env step (CPU) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in results:
        same = r["ratio_vs_vector_same_n"]
        print(
            f"| {r['row']} | {r['num_envs']} | {r['env_steps_per_s']:,.0f} | {r['env_steps_per_s_min']:,.0f}-"
            f"{r['env_steps_per_s_max']:,.0f} | {r['ratio']:.2f}x | {r['ratio_cpu']:.2f}x | "
            f"{'-' if same is None else f'{same:.2f}x'} | {r['us_per_env_step_cpu']:.0f} |"
        )
    if sampler_speedup:
        print("\nilrl MLP collector, DirectSampler / ProbabilisticActor (wall / CPU time): " + ", ".join(
            f"{n} envs {v['wall']:.2f}x / {v['cpu']:.2f}x" for n, v in sampler_speedup.items()))
    if env_speedup:
        print("\nilrl MLP collector, make_env's VectorGymEnv / TorchRL's GymWrapper path (wall / CPU time): "
              + ", ".join(f"{n} envs {v['wall']:.2f}x / {v['cpu']:.2f}x" for n, v in env_speedup.items()))
    if sub_env_speedup:
        print("\nilrl MLP collector, sub-env steps / SyncVectorEnv.step (wall / CPU time): " + ", ".join(
            f"{n} envs {v['wall']:.2f}x / {v['cpu']:.2f}x" for n, v in sub_env_speedup.items()))
    if lean_env_speedup:
        print("\nilrl MLP collector, LeanTransformedEnv / TorchRL's TransformedEnv (wall / CPU time): " + ", ".join(
            f"{n} envs {v['wall']:.2f}x / {v['cpu']:.2f}x" for n, v in lean_env_speedup.items()))
    if breakdown:
        print("\nCPU time per env step of the ilrl MLP collector, split by the rows above (us):\n")
        print("| num_envs | simulators (SyncVectorEnv) | TorchRL env + collector | policy (64x64 MLP) | total |")
        print("|---:|---:|---:|---:|---:|")
        for b in breakdown:
            print(f"| {b['num_envs']} | {b['simulators_us']:.0f} | {b['torchrl_env_collector_us']:.0f} | "
                  f"{b['policy_us']:.0f} | {b['total_us']:.0f} |")
    print(
        f"\ntarget ilrl MLP collector >= {TARGET}x raw gymnasium: smallest num_envs meeting it "
        f"{summary['smallest_num_envs_meeting_target_wall']} (wall), "
        f"{summary['smallest_num_envs_meeting_target_cpu']} (CPU time)"
    )

    profile = None
    if args.profile:
        profile = profile_collector(args.profile, frames, batches=max(1, 8192 // frames), top=35)
        print(f"\ncProfile of the ilrl MLP collector at {args.profile} envs:\n{profile}")

    report = {
        "benchmark": "collection_throughput",
        "command": command_line(argv),
        "config": vars(args),
        "machine": {**machine, "gymnasium": gym.__version__},
        "rows": results,
        "breakdown_cpu_us_per_env_step": breakdown,
        "summary": summary,
        "profile": profile,
    }
    write_report(args.out, report)
    return report


if __name__ == "__main__":
    main()
