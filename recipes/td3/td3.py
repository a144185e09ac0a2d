"""TD3 (TorchRL's TD3Loss: clipped double Q, target smoothing, delayed actor) with the env's reward.

    python recipes/td3/td3.py                                          # Pendulum-v1, 20k steps
    python recipes/td3/td3.py env=gym:HalfCheetah-v5 total_frames=1000000 init_random_frames=10000
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig
from tensordict.nn import TensorDictSequential
from torchrl.modules import AdditiveGaussianModule

from ilrl.builders import build_deterministic_actor, build_env, build_state_action_value
from ilrl.recipes import print_result
from ilrl.rl import TD3Updater
from ilrl.rl.offpolicy import train_off_policy
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="td3")
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, max_episode_steps=cfg.max_episode_steps)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1000,
                         max_episode_steps=cfg.max_episode_steps)
    actor, qvalue = build_deterministic_actor(cfg.policy, env), build_state_action_value(cfg.critic, env)
    td3 = TD3Updater.from_config(actor, qvalue, cfg.td3, action_spec=env.action_spec_unbatched)
    noise = AdditiveGaussianModule(env.action_spec_unbatched, sigma_init=cfg.exploration_noise,
                                   sigma_end=cfg.exploration_noise, annealing_num_steps=1)
    return train_off_policy(cfg, run, env=env, eval_env=eval_env, actor=actor,
                            behaviour=TensorDictSequential(actor, noise), updater=td3)


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
