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

from ilrl.builders import (
    build_actor,
    build_collector,
    build_demonstrations,
    build_discriminator,
    build_env,
    build_normalizer,
    build_value,
    register_env_state,
)
from ilrl.evaluation import evaluate
from ilrl.objectives import DiscriminatorLoss
from ilrl.objectives.bc import pretrain_bc
from ilrl.rewards import DiscriminatorReward
from ilrl.rl import PPOUpdater
from ilrl.rl.adversarial import DiscriminatorTrainer, adversarial_ppo_loop
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="gail")
    demos = build_demonstrations(cfg.env, cfg.demos)
    normalizer = build_normalizer(demos, cfg.normalize)
    # Expert data normalised once, as the env normalises the learner's observations (one normalizer).
    expert = normalizer.apply_to(demos[:]) if normalizer is not None else demos[:]
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, normalizer=normalizer)
    discriminator = build_discriminator(cfg.discriminator, env)
    reward = DiscriminatorReward(discriminator, reward=cfg.reward.form, clip=cfg.reward.clip)
    env.append_transform(reward)  # after the normalizer: it sees what the loss sees
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1, normalizer=normalizer)
    actor, critic = build_actor(cfg.policy, env), build_value(cfg.critic, env)
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo)
    disc_optimizer = torch.optim.Adam(discriminator.parameters(), lr=cfg.discriminator_optim.lr)
    trainer = DiscriminatorTrainer(DiscriminatorLoss(discriminator, **cfg.discriminator_loss), disc_optimizer,
                                   expert, batch_size=cfg.discriminator_optim.batch_size)
    run.register(actor=actor, critic=critic, ppo=ppo, discriminator=discriminator, disc_optimizer=disc_optimizer,
                 **register_env_state(env, normalizer))
    if cfg.bc_warm_start.updates and not cfg.resume:
        pretrain_bc(actor, demos, updates=cfg.bc_warm_start.updates, lr=cfg.bc_warm_start.lr, normalizer=normalizer)

    def evaluation() -> dict:
        return evaluate(actor, eval_env, None if cfg.env.startswith("doors") else cfg.eval_episodes)

    adversarial_ppo_loop(run, collector=build_collector(env, actor, frames_per_batch=cfg.frames_per_batch,
                                                        total_frames=-1),
                         ppo=ppo, reward=reward, discriminator=trainer,
                         discriminator_updates=cfg.discriminator_optim.updates_per_iteration,
                         iterations=cfg.total_frames // cfg.frames_per_batch, evaluation=evaluation,
                         eval_every=cfg.eval_every)
    return run.finish(evaluation(), n_demo_transitions=len(demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    metrics = train(cfg)
    print(f"return {metrics['return_mean']:.2f} ± {metrics['return_std']:.2f}  ->  {metrics['run_dir']}")


if __name__ == "__main__":
    main()
