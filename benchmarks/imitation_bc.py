"""HumanCompatibleAI/imitation's BC update throughput (samples/s), for benchmarks/bc_throughput.py.

Runs inside ``benchmarks/.venv-imitation`` (built by ``benchmarks/setup_imitation_venv.sh``), never in
ilrl's venv: it imports only imitation, stable-baselines3, gymnasium, numpy and torch. Same problem as
the ilrl rows: HalfCheetah-sized random data (obs dim 17, action dim 6, ``--n-data`` transitions),
batch 256, a 2x256 ReLU policy (SB3 ``ActorCriticPolicy``, ``net_arch=[256, 256]``), Adam, one torch
thread. A timed chunk is one ``BC.train(n_batches=K)`` call, i.e. imitation's whole update: its
DataLoader sampling and collation, ``evaluate_actions``, the loss with its entropy and L2 terms, Adam.
Logging goes to a logger with no output formats, the progress bar is off.

Two modes:

    python benchmarks/imitation_bc.py                 # standalone: prints one JSON object
    python benchmarks/imitation_bc.py --serve         # worker: one JSON line per request on stdin

In ``--serve`` mode the script prints ``{"ready": ...}`` once set up, then answers each stdin line
``run K`` with ``{"seconds": s, "cpu_seconds": c, "samples": K * batch}`` (wall and CPU time
measured inside this process) and exits
on ``quit`` or end of input. bc_throughput.py uses it to interleave imitation's chunks with ilrl's.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import tempfile
import time
import warnings

os.environ.setdefault("OMP_NUM_THREADS", "1")

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402
from gym_worker_common import serve, versions  # noqa: E402
from imitation.algorithms import bc  # noqa: E402
from imitation.data import types  # noqa: E402
from imitation.util import logger as imit_logger  # noqa: E402
from stable_baselines3.common.policies import ActorCriticPolicy  # noqa: E402

OBS_DIM, ACT_DIM = 17, 6


def make_trainer(n_data: int, batch_size: int, value_net: bool, seed: int = 0) -> bc.BC:
    rng = np.random.default_rng(seed)
    torch.manual_seed(seed)
    obs = rng.standard_normal((n_data + 1, OBS_DIM)).astype(np.float32)
    acts = rng.uniform(-1, 1, (n_data, ACT_DIM)).astype(np.float32)
    dones = np.zeros(n_data, dtype=bool)
    transitions = types.Transitions(
        obs=obs[:-1], acts=acts, infos=np.array([{}] * n_data), next_obs=obs[1:], dones=dones
    )
    observation_space = gym.spaces.Box(-np.inf, np.inf, (OBS_DIM,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (ACT_DIM,), np.float32)
    net_arch = [256, 256] if value_net else {"pi": [256, 256], "vf": []}
    policy = ActorCriticPolicy(
        observation_space,
        action_space,
        lr_schedule=lambda _: 3e-4,
        net_arch=net_arch,
        activation_fn=torch.nn.ReLU,
    )
    log_dir = tempfile.mkdtemp(prefix="imitation_bc_")
    quiet_logger = imit_logger.configure(log_dir, format_strs=[])
    return bc.BC(
        observation_space=observation_space,
        action_space=action_space,
        rng=rng,
        policy=policy,
        demonstrations=transitions,
        batch_size=batch_size,
        optimizer_kwargs={"lr": 3e-4},
        device="cpu",
        custom_logger=quiet_logger,
    )


def timed_chunk(trainer: bc.BC, n_batches: int) -> tuple[float, float]:
    """(wall seconds, this process's CPU seconds) of one ``BC.train(n_batches=...)`` call."""
    cpu, wall = time.process_time(), time.perf_counter()
    trainer.train(n_batches=n_batches, progress_bar=False, log_interval=10**9)
    return time.perf_counter() - wall, time.process_time() - cpu


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--serve", action="store_true", help="answer 'run K' lines on stdin")
    parser.add_argument("--quick", action="store_true", help="tiny run for a smoke test")
    parser.add_argument("--n-data", type=int, default=100_000)
    parser.add_argument("--batch-size", type=int, default=256)
    parser.add_argument("--repeats", type=int, default=7, help="standalone mode: timed chunks")
    parser.add_argument("--updates", type=int, default=100, help="standalone mode: updates per chunk")
    parser.add_argument(
        "--no-value-net",
        action="store_true",
        help="net_arch=dict(pi=[256, 256], vf=[]): drop the value MLP that evaluate_actions also runs",
    )
    args = parser.parse_args()
    # imitation's BCLogger calls float() on a tensor that requires grad once per train() call.
    warnings.filterwarnings("ignore", message="Converting a tensor with requires_grad=True")
    if args.quick:
        args.n_data, args.repeats, args.updates = min(args.n_data, 5_000), 2, 5
    torch.set_num_threads(1)
    trainer = make_trainer(args.n_data, args.batch_size, value_net=not args.no_value_net)
    timed_chunk(trainer, 5)  # warm-up
    info = {
        "versions": versions(),
        "threads": torch.get_num_threads(),
        "value_net": not args.no_value_net,
        "n_data": args.n_data,
        "batch_size": args.batch_size,
    }
    if args.serve:

        def run(n_batches: int) -> dict:
            seconds, cpu_seconds = timed_chunk(trainer, n_batches)
            return {"seconds": seconds, "cpu_seconds": cpu_seconds, "samples": n_batches * args.batch_size}

        serve(info, run)
        return
    rates = [
        args.updates * args.batch_size / timed_chunk(trainer, args.updates)[0] for _ in range(args.repeats)
    ]
    print(json.dumps({**info, "samples_per_s": statistics.median(rates), "samples_per_s_all": rates}))


if __name__ == "__main__":
    main()
