"""Pieces the benchmark scripts share across both venvs (ilrl's and benchmarks/.venv-imitation):
only gymnasium, numpy and torch are imported here, which both have."""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Callable

import gymnasium as gym
import numpy as np
import torch


def versions() -> dict:
    """Versions of the imitation worker's stack (imitation and SB3 are imported only here, in its venv)."""
    import imitation
    import stable_baselines3

    return {
        "imitation": imitation.__version__,
        "stable_baselines3": stable_baselines3.__version__,
        "gymnasium": gym.__version__,
        "torch": torch.__version__,
        "numpy": np.__version__,
        "python": sys.version.split()[0],
    }


def raw_step_cpu_us(env_id: str, steps: int = 1000) -> float:
    """CPU time per raw ``env.step`` in units of 1e-6 s, the name's ``us`` (one fixed random action;
    the resets included)."""
    env = gym.make(env_id)
    env.reset(seed=0)
    action = env.action_space.sample()
    cpu = time.process_time()
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    env.close()
    return 1e6 * (time.process_time() - cpu) / steps


def serve(info: dict, run: Callable[[int], dict]) -> None:
    """A worker's request loop (``--serve``): print ``info`` as the ready line, then answer each
    ``run N`` line on stdin with ``run(N)`` as one JSON line, until ``quit`` or end of input."""
    print(json.dumps({"ready": True, **info}), flush=True)
    for line in sys.stdin:
        words = line.split()
        if not words or words[0] == "quit":
            break
        if words[0] != "run" or len(words) != 2:
            print(json.dumps({"error": f"unknown request {line.strip()!r}"}), flush=True)
            continue
        print(json.dumps(run(int(words[1]))), flush=True)
