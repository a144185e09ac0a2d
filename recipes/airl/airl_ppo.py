"""AIRL on PPO: the AIRL f-function discriminator, its logit f - log π as the policy's reward,
and the disentangled reward g saved for recovery and transfer.

    python recipes/airl/airl_ppo.py                                  # Doors, source 001's 240 pairs
    python recipes/airl/airl_ppo.py airl.state_only=true             # g(s): the disentangled reward
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig
from torchrl.envs.utils import ExplorationType, set_exploration_type

from ilrl.builders import (
    build_actor,
    build_airl_loss,
    build_collector,
    build_demonstrations,
    build_env,
    build_normalizer,
    build_value,
    register_env_state,
)
from ilrl.data import keys
from ilrl.evaluation import evaluate, reward_correlation
from ilrl.objectives.bc import pretrain_bc
from ilrl.rewards import DiscriminatorReward
from ilrl.rl import PPOUpdater
from ilrl.rl.adversarial import DiscriminatorTrainer, adversarial_ppo_loop, policy_log_prob
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="airl")
    demos = build_demonstrations(cfg.env, cfg.demos)
    normalizer = build_normalizer(demos, cfg.normalize)
    expert = normalizer.apply_to(demos[:]) if normalizer is not None else demos[:]
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, normalizer=normalizer)
    airl = build_airl_loss(cfg.airl, cfg.discriminator_loss, env, gamma=cfg.ppo.gamma)
    # The collector's actor writes the current log π(a|s) beside each action, which the logit reads.
    reward = DiscriminatorReward(airl.reward_module("logits"), reward=cfg.reward.form, clip=cfg.reward.clip)
    env.append_transform(reward)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1, normalizer=normalizer)
    actor, critic = build_actor(cfg.policy, env), build_value(cfg.critic, env)
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo)
    disc_optimizer = torch.optim.Adam(airl.parameters(), lr=cfg.discriminator_optim.lr)

    def with_current_log_prob(pair):
        for group in (keys.EXPERT, keys.POLICY):
            pair[group, keys.SAMPLE_LOG_PROB] = policy_log_prob(actor, pair[group])
        return pair

    trainer = DiscriminatorTrainer(airl, disc_optimizer, expert, batch_size=cfg.discriminator_optim.batch_size,
                                   prepare=with_current_log_prob)
    run.register(actor=actor, critic=critic, ppo=ppo, airl=airl, disc_optimizer=disc_optimizer,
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
    # Reward recovery: the learned g (the disentangled reward with state_only) and the shaped f,
    # saved, and correlated with the true reward on the expert's transitions and the policy's own.
    torch.save({"g": airl.reward_module("g").state_dict(), "f": airl.reward_module("f").state_dict()},
               run.dir / "airl_reward.pt")
    with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
        rollout = eval_env.rollout(cfg.recovery_steps, actor, break_when_any_done=False).reshape(-1)
    rollout.set(keys.SAMPLE_LOG_PROB, policy_log_prob(actor, rollout))
    expert_now = expert.clone().set(keys.SAMPLE_LOG_PROB, policy_log_prob(actor, expert))
    recovery = {f"reward_correlation_{part}_{data}": reward_correlation(airl.reward_module(part), batch)
                for part in ("g", "f") for data, batch in (("expert", expert_now), ("policy", rollout))}
    return run.finish(evaluation(), n_demo_transitions=len(demos), **recovery)


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    metrics = train(cfg)
    print(f"return {metrics['return_mean']:.2f} ± {metrics['return_std']:.2f}  ->  {metrics['run_dir']}")


if __name__ == "__main__":
    main()
