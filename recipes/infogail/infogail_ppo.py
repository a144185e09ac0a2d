"""InfoGAIL on PPO: a latent code c per episode, π(a | s, c), GAIL's discriminator, and the
posterior Q(c | s, a) whose log-likelihood λ log Q(c | s, a) is added to the policy's reward.

    python recipes/infogail/infogail_ppo.py                             # multi-modal Doors, 3 codes
    python recipes/infogail/infogail_ppo.py env=lane-multimodal latent.dim=2 policy.encoding=grid \
        critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid num_envs=16 ...
    python recipes/infogail/infogail_ppo.py discriminator_loss.loss=wasserstein \\
        discriminator_loss.gradient_penalty=10 discriminator_optim.policy_buffer_size=20000
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import build_discriminator, build_posterior
from ilrl.envs.render import render_code_rollouts
from ilrl.objectives import DiscriminatorLoss, InfoGAILPosteriorLoss
from ilrl.recipes import print_result
from ilrl.rl.adversarial import ImitationSetup, train_adversarial_ppo
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="infogail")
    setup = ImitationSetup.from_config(cfg)
    setup.add_latent(cfg.latent.dim, cfg.latent.kind, seed=cfg.seed + 20_000)
    discriminator = build_discriminator(cfg.discriminator, setup.env)
    loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    posterior = InfoGAILPosteriorLoss(build_posterior(cfg.posterior, setup.env, cfg.latent.dim, kind=cfg.latent.kind))
    # setup.evaluate measures the modes per code on multi-modal envs (ilrl.evaluation.MODES).
    actor = train_adversarial_ppo(cfg, run, setup, loss=loss, reward_network=discriminator, posterior=posterior)
    final = setup.evaluate(actor, cfg, keep_rollouts=True)
    rollouts = final.pop("rollouts", None)  # present on multi-modal envs: a picture of each code's rollouts
    if rollouts is not None:
        render_code_rollouts(rollouts, run.dir / "modes")
    return run.finish(final, n_demo_transitions=len(setup.demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
