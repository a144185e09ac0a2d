"""HumanCompatibleAI/imitation's GAIL throughput (env steps/s per round), for benchmarks/gail_throughput.py.

Runs inside ``benchmarks/.venv-imitation`` (built by ``benchmarks/setup_imitation_venv.sh``), never in
ilrl's venv: it imports only imitation, stable-baselines3, gymnasium, numpy and torch. The problem
is the ilrl rows': HalfCheetah with ``--num-envs`` simulators in an SB3 ``DummyVecEnv``, SB3 ``PPO``
(``MlpPolicy``: 64x64 tanh policy and value MLPs, ``n_steps`` 1024 per env, ``batch_size`` 64,
``n_epochs`` 5, lr 3e-4, gamma 0.99, GAE lambda 0.95, clip 0.2, entropy 0.01, value 0.5, gradient
norm 0.5), ``imitation.algorithms.adversarial.gail.GAIL`` with its default reward net
(``BasicRewardNet``: state and action, 32x32 ReLU), ``demo_batch_size`` 1024 (the default of
imitation's ``train_adversarial`` script and of its GAIL documentation example) and
``n_disc_updates_per_round`` 8, one torch thread. The expert transitions come from ``--demos`` (an
``.npz`` with ``obs``, ``acts``, ``next_obs``, ``dones``, written by gail_throughput.py from ilrl's
expert demonstrations), or are random ones of HalfCheetah's shapes without it.

imitation 1.0.1 pins gymnasium 0.29, which registers ``HalfCheetah-v4`` and not ``v5``: the worker
takes the first of ``--env`` (default ``HalfCheetah-v5 HalfCheetah-v4``) that gymnasium can make
(v4 needs the ``mujoco`` package in this venv; the two versions simulate the same MJCF model with
the same 17-d observation and 6-d action) and reports which one it ran, with the CPU time of a raw
``env.step`` for comparison with the ilrl side's.

A round is ``GAIL.train``'s loop body: ``train_gen(gen_train_timesteps)`` (SB3's rollout of
``num_envs x n_steps`` steps through imitation's reward and buffering wrappers, then
``PPO.train``), ``n_disc_updates_per_round`` x ``train_disc()`` under ``networks.training``, the
logger's dump; without the progress bar ``GAIL.train`` draws. Logging goes to a logger with no
output formats. ``PPO.train`` is wrapped to time it apart, so that a round splits into collection
(``train_gen`` less ``PPO.train``), PPO update and discriminator updates.

Two modes:

    python benchmarks/imitation_gail.py               # standalone: prints one JSON object
    python benchmarks/imitation_gail.py --serve       # worker: one JSON line per request on stdin

In ``--serve`` mode the script prints ``{"ready": ...}`` once set up (or ``{"ready": false,
"error": ...}``), then answers each stdin line ``run K`` (K rounds) with ``{"seconds": s,
"cpu_seconds": c, "env_steps": n, "parts": {name: [wall, cpu]}}`` (measured inside this process)
and exits on ``quit`` or end of input.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
import warnings

os.environ.setdefault("OMP_NUM_THREADS", "1")

import gymnasium as gym  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402
from gym_worker_common import raw_step_cpu_us, serve, versions  # noqa: E402
from imitation.algorithms.adversarial.gail import GAIL  # noqa: E402
from imitation.data import types  # noqa: E402
from imitation.rewards.reward_nets import BasicRewardNet  # noqa: E402
from imitation.util import logger as imit_logger  # noqa: E402
from imitation.util import networks  # noqa: E402
from stable_baselines3 import PPO  # noqa: E402
from stable_baselines3.common.vec_env import DummyVecEnv  # noqa: E402

OBS_DIM, ACT_DIM = 17, 6


def pick_env(candidates: list[str]) -> tuple[str, list[str]]:
    """The first env id gymnasium can make, and why each earlier one could not be made."""
    failures = []
    for env_id in candidates:
        try:
            gym.make(env_id).close()
            return env_id, failures
        except Exception as err:  # noqa: BLE001 (any failure: unregistered, mujoco missing, ...)
            failures.append(f"{env_id}: {type(err).__name__}: {str(err).splitlines()[0][:200]}")
    raise RuntimeError("no HalfCheetah gymnasium could make: " + "; ".join(failures))


def load_transitions(path: str | None, n_random: int, seed: int) -> types.Transitions:
    if path:
        data = np.load(path)
        obs, acts = data["obs"].astype(np.float32), data["acts"].astype(np.float32)
        next_obs, dones = data["next_obs"].astype(np.float32), data["dones"].astype(bool)
    else:
        rng = np.random.default_rng(seed)
        obs = rng.standard_normal((n_random, OBS_DIM)).astype(np.float32)
        next_obs = rng.standard_normal((n_random, OBS_DIM)).astype(np.float32)
        acts = rng.uniform(-1, 1, (n_random, ACT_DIM)).astype(np.float32)
        dones = np.zeros(n_random, dtype=bool)
    return types.Transitions(obs=obs, acts=acts, infos=np.array([{}] * len(obs)), next_obs=next_obs, dones=dones)


class TimedPPOTrain:
    """Wraps ``PPO.train`` (called by ``learn`` once per rollout) to accumulate its wall and CPU time."""

    def __init__(self, train):
        self.train, self.wall, self.cpu = train, 0.0, 0.0

    def __call__(self, *args, **kwargs):
        cpu, wall = time.process_time(), time.perf_counter()
        try:
            return self.train(*args, **kwargs)
        finally:
            self.wall += time.perf_counter() - wall
            self.cpu += time.process_time() - cpu


def make_trainer(args, env_id: str) -> tuple[GAIL, TimedPPOTrain]:
    torch.manual_seed(args.seed)
    venv = DummyVecEnv([lambda: gym.make(env_id) for _ in range(args.num_envs)])
    venv.seed(args.seed)
    learner = PPO(
        "MlpPolicy",
        venv,
        n_steps=args.n_steps,
        batch_size=args.batch_size,
        n_epochs=args.n_epochs,
        learning_rate=3e-4,
        gamma=0.99,
        gae_lambda=0.95,
        clip_range=0.2,
        ent_coef=0.01,
        vf_coef=0.5,
        max_grad_norm=0.5,
        policy_kwargs={"net_arch": {"pi": [64, 64], "vf": [64, 64]}, "activation_fn": torch.nn.Tanh},
        seed=args.seed,
        device="cpu",
        verbose=0,
    )
    timer = TimedPPOTrain(learner.train)
    learner.train = timer
    reward_net = BasicRewardNet(venv.observation_space, venv.action_space)
    quiet_logger = imit_logger.configure(tempfile.mkdtemp(prefix="imitation_gail_"), format_strs=[])
    trainer = GAIL(
        demonstrations=load_transitions(args.demos, args.n_random_demos, args.seed),
        demo_batch_size=args.demo_batch_size,
        n_disc_updates_per_round=args.disc_updates,
        venv=venv,
        gen_algo=learner,
        reward_net=reward_net,
        custom_logger=quiet_logger,
        allow_variable_horizon=True,  # --quick rounds end mid-episode; HalfCheetah's horizon is fixed anyway
    )
    return trainer, timer


def timed_rounds(trainer: GAIL, timer: TimedPPOTrain, rounds: int) -> dict:
    """K rounds of ``GAIL.train``'s loop body; wall and CPU time of each part, summed over the rounds."""
    parts = {"collection": [0.0, 0.0], "ppo_update": [0.0, 0.0], "discriminator": [0.0, 0.0]}
    cpu0, wall0 = time.process_time(), time.perf_counter()
    for _ in range(rounds):
        timer.wall = timer.cpu = 0.0
        cpu, wall = time.process_time(), time.perf_counter()
        trainer.train_gen(trainer.gen_train_timesteps)
        gen_wall, gen_cpu = time.perf_counter() - wall, time.process_time() - cpu
        parts["collection"][0] += gen_wall - timer.wall
        parts["collection"][1] += gen_cpu - timer.cpu
        parts["ppo_update"][0] += timer.wall
        parts["ppo_update"][1] += timer.cpu
        cpu, wall = time.process_time(), time.perf_counter()
        for _ in range(trainer.n_disc_updates_per_round):
            with networks.training(trainer.reward_train):
                trainer.train_disc()
        trainer.logger.dump(trainer._global_step)
        parts["discriminator"][0] += time.perf_counter() - wall
        parts["discriminator"][1] += time.process_time() - cpu
    return {
        "seconds": time.perf_counter() - wall0,
        "cpu_seconds": time.process_time() - cpu0,
        "env_steps": rounds * trainer.gen_train_timesteps,
        "parts": parts,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--serve", action="store_true", help="answer 'run K' lines on stdin")
    parser.add_argument("--quick", action="store_true", help="tiny sizes for a smoke test")
    parser.add_argument("--env", nargs="+", default=["HalfCheetah-v5", "HalfCheetah-v4"])
    parser.add_argument("--demos", default=None, help=".npz of expert transitions (default: random ones)")
    parser.add_argument("--n-random-demos", type=int, default=10_000)
    parser.add_argument("--num-envs", type=int, default=4)
    parser.add_argument("--n-steps", type=int, default=1024, help="SB3 PPO n_steps (per env, per round)")
    parser.add_argument("--batch-size", type=int, default=64, help="SB3 PPO minibatch size")
    parser.add_argument("--n-epochs", type=int, default=5)
    parser.add_argument("--disc-updates", type=int, default=8, help="n_disc_updates_per_round")
    parser.add_argument("--demo-batch-size", type=int, default=1024)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--repeats", type=int, default=5, help="standalone mode: timed rounds")
    args = parser.parse_args()
    # SB3 warns that a small PPO batch is not a multiple of n_steps * n_envs only when it is not.
    warnings.filterwarnings("ignore", category=UserWarning, module="stable_baselines3")
    if args.quick:
        args.n_steps, args.n_epochs, args.disc_updates, args.demo_batch_size = 64, 1, 2, 64
        args.repeats = 2
    torch.set_num_threads(1)
    try:
        env_id, failures = pick_env(args.env)
        trainer, timer = make_trainer(args, env_id)
    except Exception as err:  # noqa: BLE001 (reported to the caller, which skips the row)
        print(json.dumps({"ready": False, "error": f"{type(err).__name__}: {err}", "versions": versions()}),
              flush=True)
        sys.exit(1)
    info = {
        "versions": versions(),
        "threads": torch.get_num_threads(),
        "env_id": env_id,
        "env_unavailable": failures,
        "raw_step_cpu_us": raw_step_cpu_us(env_id),
        "num_envs": args.num_envs,
        "n_steps": args.n_steps,
        "gen_train_timesteps": trainer.gen_train_timesteps,
        "batch_size": args.batch_size,
        "n_epochs": args.n_epochs,
        "n_disc_updates_per_round": trainer.n_disc_updates_per_round,
        "demo_batch_size": trainer.demo_batch_size,
        "n_demo_transitions": len(trainer._demo_data_loader.dataset),
        "reward_net": repr(trainer._reward_net.mlp).replace("\n", " "),
    }
    if args.serve:
        serve(info, lambda n_rounds: timed_rounds(trainer, timer, n_rounds))
        return
    timed_rounds(trainer, timer, 1)  # warm-up
    rates = []
    for _ in range(args.repeats):
        reply = timed_rounds(trainer, timer, 1)
        rates.append(reply["env_steps"] / reply["seconds"])
    print(json.dumps({**info, "env_steps_per_s": statistics.median(rates), "env_steps_per_s_all": rates}))


if __name__ == "__main__":
    main()
