"""Simulator steps per second of ``make_env`` against raw gymnasium / dm-control, in one run.

Random actions, no policy, one torch thread (ilrl's collection runs single-threaded). Each
TorchRL row is ``env.rollout`` over ``num_envs`` simulators; "steps" always counts simulator steps
(TorchRL steps x num_envs). The ratio column divides by the raw single-env loop measured in the same
run, so the table stays comparable across machines.

    python benchmarks/env_throughput.py            # prints a markdown table
    python benchmarks/env_throughput.py --steps 20000
"""

from __future__ import annotations

import argparse
import time

import gymnasium as gym
import numpy as np
import torch
from torchrl.envs import DMControlEnv, SerialEnv

from ilrl.envs.make import make_env


def raw_gym_steps_per_s(name: str, total_steps: int) -> float:
    env = gym.make(name)
    env.reset(seed=0)
    env.action_space.seed(0)
    start = time.perf_counter()
    for _ in range(total_steps):
        _, _, terminated, truncated, _ = env.step(env.action_space.sample())
        if terminated or truncated:
            env.reset()
    return total_steps / (time.perf_counter() - start)


def raw_dmc_steps_per_s(domain: str, task: str, total_steps: int) -> float:
    from dm_control import suite

    env = suite.load(domain, task, task_kwargs={"random": 0})
    spec = env.action_spec()
    rng = np.random.default_rng(0)
    env.reset()
    start = time.perf_counter()
    for _ in range(total_steps):
        if env.step(rng.uniform(spec.minimum, spec.maximum)).last():
            env.reset()
    return total_steps / (time.perf_counter() - start)


def torchrl_steps_per_s(env, total_steps: int) -> float:
    num_envs = env.batch_size.numel()
    torchrl_steps = max(total_steps // num_envs, 50)
    env.rollout(10, break_when_any_done=False)  # warm-up: first calls build caches
    start = time.perf_counter()
    env.rollout(torchrl_steps, break_when_any_done=False)
    return torchrl_steps * num_envs / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=8000, help="simulator steps per row")
    args = parser.parse_args()
    torch.set_num_threads(1)
    torch.manual_seed(0)

    rows = []  # (what, num_envs, steps/s, baseline steps/s)
    cheetah_raw = raw_gym_steps_per_s("HalfCheetah-v5", args.steps)
    rows.append(("gymnasium HalfCheetah-v5, raw loop", 1, cheetah_raw, cheetah_raw))
    for num_envs in (1, 8, 32):
        env = make_env("gym:HalfCheetah-v5", num_envs=num_envs, seed=0)
        rows.append(
            ('make_env("gym:HalfCheetah-v5")', num_envs, torchrl_steps_per_s(env, args.steps), cheetah_raw)
        )
        env.close()

    dmc_raw = raw_dmc_steps_per_s("cheetah", "run", args.steps)
    rows.append(("dm-control cheetah-run, raw loop", 1, dmc_raw, dmc_raw))
    for num_envs in (1, 4):
        env = SerialEnv(num_envs, lambda: DMControlEnv("cheetah", "run"))
        rows.append(
            ("SerialEnv(DMControlEnv cheetah-run)", num_envs, torchrl_steps_per_s(env, args.steps), dmc_raw)
        )
        env.close()
    for num_envs in (1, 8, 32):
        env = make_env("dmc:cheetah-run", num_envs=num_envs, seed=0)
        rows.append(('make_env("dmc:cheetah-run")', num_envs, torchrl_steps_per_s(env, args.steps), dmc_raw))
        env.close()

    print("| env | num_envs | simulator steps/s | ratio to raw loop |")
    print("|---|---:|---:|---:|")
    for what, num_envs, speed, baseline in rows:
        print(f"| {what} | {num_envs} | {speed:,.0f} | {speed / baseline:.2f} |")


if __name__ == "__main__":
    main()
