"""GAIL on PPO: discriminator reward on every collected step, TorchRL's ClipPPOLoss for the policy.

    python recipes/gail/gail_ppo.py                                  # Doors, source 001's 240 pairs
    python recipes/gail/gail_ppo.py discriminator_loss.loss=unhinged reward.form=airl
    python recipes/gail/gail_ppo.py env=gym:Hopper-v5 demos.n_transitions=null demos.n_trajectories=10 \
        normalize=true num_envs=8 frames_per_batch=2048 policy.activation=tanh
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig
from tensordict import TensorDict

from ilrl.builders import (
    build_actor, build_collector, build_demonstrations, build_discriminator, build_env, build_normalizer, build_value,
)
from ilrl.evaluation import evaluate
from ilrl.objectives import DiscriminatorLoss
from ilrl.objectives.bc import pretrain_bc
from ilrl.objectives.training import optimizer_step
from ilrl.rewards import DiscriminatorReward
from ilrl.rl import PPOUpdater
from ilrl.run import GeneratorState, Run, episode_returns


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
    disc_loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    disc_optimizer = torch.optim.Adam(discriminator.parameters(), lr=cfg.discriminator_optim.lr)
    run.register(actor=actor, critic=critic, ppo=ppo, discriminator=discriminator, disc_optimizer=disc_optimizer)
    if getattr(env.base_env, "_generator", None) is not None:
        run.register(env_rng=GeneratorState(env.base_env._generator))
    if normalizer is not None:
        run.register(normalizer=normalizer)
    if cfg.bc_warm_start.updates and not cfg.resume:
        pretrain_bc(actor, demos, updates=cfg.bc_warm_start.updates, lr=cfg.bc_warm_start.lr, normalizer=normalizer)

    def evaluation() -> dict:
        return evaluate(actor, eval_env, None if cfg.env.startswith("doors") else cfg.eval_episodes)

    collector = build_collector(env, actor, frames_per_batch=cfg.frames_per_batch, total_frames=-1)
    batches = iter(collector)
    n = cfg.discriminator_optim.batch_size
    for iteration in run.steps(cfg.total_frames // cfg.frames_per_batch):
        batch = next(batches)
        run.counters["env_steps"] += batch.numel()
        flat = batch.reshape(-1)
        for _ in range(cfg.discriminator_optim.updates_per_iteration):
            pair = TensorDict({"expert": expert[torch.randint(expert.shape[0], (n,))],
                               "policy": flat[torch.randint(flat.shape[0], (n,))]}, [])
            disc_stats = optimizer_step(disc_loss(pair), disc_optimizer)
        reward(batch)  # the rewards of this batch from the discriminator just updated
        stats = ppo.update(batch)
        run.counters["updates"] += 1
        collector.update_policy_weights_()
        finished = episode_returns(batch, reward_key=("next", "env_reward"))
        run.log({**{f"loss/{k}": v for k, v in {**stats, **disc_stats}.items() if k.startswith("loss")},
                 "train/expert_accuracy": disc_stats["expert_accuracy"],
                 "train/policy_accuracy": disc_stats["policy_accuracy"],
                 **({"train/env_return_mean": finished.mean().item()} if finished.numel() else {})}, iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log({"eval/return_mean": evaluation()["return_mean"]}, iteration + 1)
    collector.shutdown()
    return run.finish(evaluation(), n_demo_transitions=len(demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    metrics = train(cfg)
    print(f"return {metrics['return_mean']:.2f} ± {metrics['return_std']:.2f}  ->  {metrics['run_dir']}")


if __name__ == "__main__":
    main()
