"""GAIL on PPO: discriminator reward on every collected step, TorchRL's ClipPPOLoss for the policy.

    python recipes/gail/gail_ppo.py                                  # Doors, source 001's 240 pairs
    python recipes/gail/gail_ppo.py discriminator_loss.loss=unhinged reward.form=airl
    python recipes/gail/gail_ppo.py env=gym:Pendulum-v1 demos.n_transitions=null demos.n_trajectories=10 \
        normalize=true num_envs=8 frames_per_batch=2048
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import build_discriminator
from ilrl.objectives import DiscriminatorLoss
from ilrl.recipes import print_result
from ilrl.rl.adversarial import ImitationSetup, train_adversarial_ppo
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="gail")
    setup = ImitationSetup.from_config(cfg)
    discriminator = build_discriminator(cfg.discriminator, setup.env)
    loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    actor = train_adversarial_ppo(cfg, run, setup, loss=loss, reward_network=discriminator)
    return run.finish(setup.evaluate(actor, cfg), n_demo_transitions=len(setup.demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
