"""InfoGAIL on PPO: a latent code c per episode, π(a | s, c), GAIL's discriminator, and the
posterior Q(c | s, a) whose log-likelihood λ log Q(c | s, a) is added to the policy's reward.

    python recipes/infogail/infogail_ppo.py                             # multi-modal Doors, 3 codes
    python recipes/infogail/infogail_ppo.py discriminator_loss.loss=wasserstein \\
        discriminator_loss.gradient_penalty=10 discriminator_optim.policy_buffer_size=20000
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import build_discriminator, build_posterior
from ilrl.evaluation import doors_door_modes, evaluate_modes
from ilrl.objectives import DiscriminatorLoss, InfoGAILPosteriorLoss
from ilrl.recipes import print_result
from ilrl.rl.adversarial import ImitationSetup, train_adversarial_ppo
from ilrl.run import Run

# How a rollout's mode is read on each env: (mode function, number of modes).
MODES = {"doors-multimodal": (doors_door_modes, 3)}


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    if cfg.env not in MODES:
        raise ValueError(f"infogail runs on {sorted(MODES)} (envs whose modes it can measure), got {cfg.env!r}")
    run = Run(cfg, algo="infogail")
    setup = ImitationSetup.from_config(cfg)
    setup.add_latent(cfg.latent.dim, cfg.latent.kind, seed=cfg.seed + 20_000)
    discriminator = build_discriminator(cfg.discriminator, setup.env)
    loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    posterior = InfoGAILPosteriorLoss(build_posterior(cfg.posterior, setup.env, cfg.latent.dim, kind=cfg.latent.kind))
    mode_fn, n_modes = MODES[cfg.env]

    def evaluation(actor) -> dict:
        modes = evaluate_modes(actor, setup.eval_env, mode_fn, n_modes, threshold=cfg.mode_threshold)
        return {**setup.evaluate(actor, cfg), **modes}

    actor = train_adversarial_ppo(cfg, run, setup, loss=loss, reward_network=discriminator, posterior=posterior,
                                  evaluation=evaluation)
    return run.finish(evaluation(actor), n_demo_transitions=len(setup.demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
