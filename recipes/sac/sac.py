"""SAC (TorchRL's SACLoss, learned temperature) with the environment's reward.

    python recipes/sac/sac.py                                          # Pendulum-v1, 20k steps
    python recipes/sac/sac.py env=gym:HalfCheetah-v5 total_frames=1000000 init_random_frames=10000
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import build_actor, build_env, build_state_action_value
from ilrl.recipes import print_result
from ilrl.rl import SACUpdater
from ilrl.rl.offpolicy import train_off_policy
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="sac")
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, max_episode_steps=cfg.max_episode_steps)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1000,
                         max_episode_steps=cfg.max_episode_steps)
    actor, qvalue = build_actor(cfg.policy, env), build_state_action_value(cfg.critic, env)
    sac = SACUpdater.from_config(actor, qvalue, cfg.sac, action_spec=env.action_spec_unbatched)
    return train_off_policy(cfg, run, env=env, eval_env=eval_env, actor=actor, behaviour=actor, updater=sac)


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
