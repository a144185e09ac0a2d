"""HumanCompatibleAI/imitation's GAIL trained on Hopper with its benchmark settings, for a budget of
CPU seconds, evaluated as it goes: the imitation rows of ``benchmarks/time_to_result.py``.

Runs inside ``benchmarks/.venv-imitation`` (``benchmarks/setup_imitation_venv.sh``), never in ilrl's
venv. The settings are imitation's tuned GAIL hyperparameters for ``seals/Hopper-v0`` (its
``benchmarking/example_gail_seals_hopper_best_hp_eval.json``): 8 environments, 4096 env steps per
round, SB3 ``PPO`` (``MlpPolicy`` 64x64 ReLU policy and value nets over a ``RunningNorm`` feature
normaliser, minibatch 512, 20 epochs, learning rate 4.4e-5, gamma 0.995, GAE lambda 0.98, clip 0.1,
entropy 0.00126, value 0.203, gradient norm 0.9), ``BasicRewardNet`` with a ``RunningNorm`` input
layer wrapped in ``NormalizedRewardNet``, ``demo_batch_size`` 128, a generator replay buffer of
4096 and 8 discriminator updates per round. imitation 1.0.1 pins gymnasium 0.29, which has
``Hopper-v4`` (not ``v5``; the same MJCF model, 11-d observation, 3-d action), and seals' fixed-
horizon Hopper is not installed, so the env is ``Hopper-v4`` with its own terminations.

Every ``--eval-every`` env steps the deterministic policy runs ``--eval-episodes`` episodes on a
separately seeded ``Hopper-v4``; each evaluation is one JSON line on stdout: ``env_steps``,
``wall_s`` and ``cpu_s`` since the start (set-up, training and evaluations, as ilrl's
``time/wall_s`` and ``time/cpu_s`` count them), ``eval_cpu_s`` (the evaluations' share),
``return_mean`` and ``normalized_return`` (with ``--expert-return`` and ``--random-return``: ilrl's
zoo references, so that both sides are normalised alike). The run stops at the first round that
ends past ``--budget-cpu-s``.

    benchmarks/.venv-imitation/bin/python benchmarks/imitation_gail_train.py --demos D.npz \\
        --budget-cpu-s 900 --expert-return 3314 --random-return 11.4
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
import warnings

os.environ.setdefault("OMP_NUM_THREADS", "1")

import gymnasium as gym  # noqa: E402
import torch  # noqa: E402
from imitation.algorithms.adversarial.gail import GAIL  # noqa: E402
from imitation.policies.base import NormalizeFeaturesExtractor  # noqa: E402
from imitation.rewards.reward_nets import BasicRewardNet, NormalizedRewardNet  # noqa: E402
from imitation.util import logger as imit_logger  # noqa: E402
from imitation.util import networks  # noqa: E402
from imitation_gail import TimedPPOTrain, load_transitions, timed_rounds  # noqa: E402
from stable_baselines3 import PPO  # noqa: E402
from stable_baselines3.common.evaluation import evaluate_policy  # noqa: E402
from stable_baselines3.common.vec_env import DummyVecEnv  # noqa: E402

# imitation's benchmarking/example_gail_seals_hopper_best_hp_eval.json
NUM_ENVS, ROUND_STEPS = 8, 4096
PPO_KWARGS = {"batch_size": 512, "clip_range": 0.1, "ent_coef": 0.001255299425412744, "gae_lambda": 0.98,
              "gamma": 0.995, "learning_rate": 4.3984856156897565e-5, "max_grad_norm": 0.9, "n_epochs": 20,
              "vf_coef": 0.20315938606555833}
GAIL_KWARGS = {"demo_batch_size": 128, "gen_replay_buffer_capacity": 4096, "n_disc_updates_per_round": 8}


def make_gail(env_id: str, demos: str, seed: int) -> tuple[GAIL, TimedPPOTrain]:
    torch.manual_seed(seed)
    venv = DummyVecEnv([lambda: gym.make(env_id) for _ in range(NUM_ENVS)])
    venv.seed(seed)
    learner = PPO(
        "MlpPolicy", venv, n_steps=ROUND_STEPS // NUM_ENVS, seed=seed, device="cpu", verbose=0,
        policy_kwargs={"activation_fn": torch.nn.ReLU, "net_arch": {"pi": [64, 64], "vf": [64, 64]},
                       "features_extractor_class": NormalizeFeaturesExtractor,
                       "features_extractor_kwargs": {"normalize_class": networks.RunningNorm}},
        **PPO_KWARGS,
    )
    timer = TimedPPOTrain(learner.train)  # what imitation_gail.timed_rounds reads
    learner.train = timer
    reward_net = NormalizedRewardNet(
        BasicRewardNet(venv.observation_space, venv.action_space, normalize_input_layer=networks.RunningNorm),
        normalize_output_layer=networks.RunningNorm,
    )
    trainer = GAIL(
        demonstrations=load_transitions(demos, 0, seed), venv=venv, gen_algo=learner, reward_net=reward_net,
        custom_logger=imit_logger.configure(tempfile.mkdtemp(prefix="imitation_gail_"), format_strs=[]),
        allow_variable_horizon=True,  # Hopper-v4 terminates when it falls (seals' Hopper has a fixed horizon)
        **GAIL_KWARGS,
    )
    return trainer, timer


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--demos", required=True, help=".npz of expert transitions (obs, acts, next_obs, dones)")
    parser.add_argument("--env", default="Hopper-v4")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--budget-cpu-s", type=float, required=True, help="stop after the round that passes it")
    parser.add_argument("--eval-every", type=int, default=49152, help="env steps (a multiple of 4096)")
    parser.add_argument("--eval-episodes", type=int, default=10)
    parser.add_argument("--expert-return", type=float, default=None)
    parser.add_argument("--random-return", type=float, default=None)
    args = parser.parse_args()
    warnings.filterwarnings("ignore", category=UserWarning, module="stable_baselines3")
    torch.set_num_threads(1)
    cpu0, wall0 = time.process_time(), time.perf_counter()
    trainer, timer = make_gail(args.env, args.demos, args.seed)
    eval_env = DummyVecEnv([lambda: gym.make(args.env)])
    eval_env.seed(args.seed + 1000)
    env_steps, eval_cpu = 0, 0.0
    while True:
        env_steps += timed_rounds(trainer, timer, 1)["env_steps"]  # GAIL.train's loop body, one round
        spent = time.process_time() - cpu0
        if env_steps % args.eval_every == 0 or spent >= args.budget_cpu_s:
            start = time.process_time()
            eval_env.seed(args.seed + 1000)  # every evaluation starts from the same states
            returns, _ = evaluate_policy(trainer.policy, eval_env, n_eval_episodes=args.eval_episodes,
                                         deterministic=True, return_episode_rewards=True)
            eval_cpu += time.process_time() - start
            mean = float(sum(returns) / len(returns))
            normalized = None
            if args.expert_return is not None and args.random_return is not None:
                normalized = (mean - args.random_return) / (args.expert_return - args.random_return)
            print(json.dumps({"env_steps": env_steps, "wall_s": time.perf_counter() - wall0,
                              "cpu_s": time.process_time() - cpu0, "eval_cpu_s": eval_cpu,
                              "return_mean": mean, "normalized_return": normalized}), flush=True)
        if spent >= args.budget_cpu_s:
            break


if __name__ == "__main__":
    main()
