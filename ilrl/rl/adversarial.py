"""The on-policy adversarial loop shared by the GAIL, AIRL (and InfoGAIL) recipes: collect with the
discriminator reward, train the discriminator on expert vs. the fresh policy batch, rewrite the
batch's rewards with the updated discriminator, then one PPO update."""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import TensorDictReplayBuffer
from torchrl.envs import EnvBase

from ilrl.builders import (
    build_actor,
    build_collector,
    build_demonstrations,
    build_env,
    build_normalizer,
    build_value,
    eval_episodes,
    register_env_state,
)
from ilrl.data import ObservationNormalizer
from ilrl.evaluation import evaluate
from ilrl.objectives.bc import pretrain_bc
from ilrl.objectives.training import optimizer_step
from ilrl.rewards import DiscriminatorReward
from ilrl.rl.ppo import PPOUpdater
from ilrl.run import Run, episode_returns


def policy_log_prob(actor, batch: TensorDictBase) -> torch.Tensor:
    """log π(a | s) of the batch's stored actions under the actor's current weights, no gradient
    (AIRL's discriminator needs the current policy's density on expert and policy data alike)."""
    with torch.no_grad():
        inputs = batch.select(*actor.in_keys, strict=True)
        return actor.get_dist(inputs).log_prob(batch["action"])


class DiscriminatorTrainer:
    """One discriminator step on ``batch_size`` expert and ``batch_size`` policy transitions
    (uniform samples), with an optional ``prepare`` hook that fills extra keys in both groups
    (AIRL's current log π)."""

    def __init__(self, loss, optimizer: torch.optim.Optimizer, expert: TensorDictBase, *, batch_size: int,
                 prepare: Callable[[TensorDictBase], TensorDictBase] | None = None):
        self.loss = loss
        self.optimizer = optimizer
        self.expert = expert
        self.batch_size = batch_size
        self.prepare = prepare

    def step(self, policy_batch: TensorDictBase) -> dict[str, float]:
        flat = policy_batch.reshape(-1)
        pair = TensorDict({
            "expert": self.expert[torch.randint(self.expert.shape[0], (self.batch_size,))],
            "policy": flat[torch.randint(flat.shape[0], (self.batch_size,))],
        }, [])
        if self.prepare is not None:
            pair = self.prepare(pair)
        return optimizer_step(self.loss(pair), self.optimizer)


def adversarial_ppo_loop(
    run: Run,
    *,
    collector,
    ppo: PPOUpdater,
    reward: DiscriminatorReward,
    discriminator: DiscriminatorTrainer,
    discriminator_updates: int,
    iterations: int,
    evaluation: Callable[[], dict],
    eval_every: int,
) -> None:
    batches = iter(collector)
    for iteration in run.steps(iterations):
        batch = next(batches)
        run.counters["env_steps"] += batch.numel()
        for _ in range(discriminator_updates):
            disc_stats = discriminator.step(batch)
        reward(batch)  # this batch's rewards from the discriminator just updated
        stats = ppo.update(batch)
        run.counters["updates"] += 1
        collector.update_policy_weights_()
        finished = episode_returns(batch, reward_key=("next", "env_reward"))
        metrics = {f"loss/{k}": v for k, v in {**stats, **disc_stats}.items() if k.startswith("loss")}
        metrics.update({f"train/{k}": disc_stats[k] for k in ("expert_accuracy", "policy_accuracy")})
        if finished.numel():
            metrics["train/env_return_mean"] = finished.mean().item()
        run.log(metrics, iteration + 1)
        if (iteration + 1) % eval_every == 0:
            run.log({"eval/return_mean": evaluation()["return_mean"]}, iteration + 1)
    collector.shutdown()


@dataclass
class ImitationSetup:
    """What every imitation recipe starts from: the demonstrations, the one normalizer fitted on
    them, the expert transitions normalised once, the training env (normalised) and the eval env."""

    demos: TensorDictReplayBuffer
    normalizer: ObservationNormalizer | None
    expert: TensorDictBase
    env: EnvBase
    eval_env: EnvBase

    @classmethod
    def from_config(cls, cfg) -> ImitationSetup:
        demos = build_demonstrations(cfg.env, cfg.demos)
        normalizer = build_normalizer(demos, cfg.normalize)
        # Expert data normalised once, as the env normalises the learner's observations (one normalizer).
        expert = normalizer.apply_to(demos[:]) if normalizer is not None else demos[:]
        env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, normalizer=normalizer)
        eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1, normalizer=normalizer)
        return cls(demos, normalizer, expert, env, eval_env)

    def evaluate(self, actor, cfg) -> dict:
        return evaluate(actor, self.eval_env, eval_episodes(cfg))


def train_adversarial_ppo(
    cfg,
    run: Run,
    setup: ImitationSetup,
    *,
    loss,
    reward_network,
    prepare: Callable[[object, TensorDictBase], TensorDictBase] | None = None,
):
    """Wire and run adversarial imitation on PPO from a recipe config (``policy``, ``critic``,
    ``ppo``, ``discriminator_optim``, ``reward``, ``bc_warm_start``, ``frames_per_batch``,
    ``total_frames``, ``eval_every``): ``loss`` trains ``reward_network``'s parameters, and
    ``DiscriminatorReward(reward_network)`` writes the policy's reward after the env's normalizer.
    ``prepare(actor, pair)`` fills extra keys of each discriminator batch. Returns the actor."""
    reward = DiscriminatorReward(reward_network, reward=cfg.reward.form, clip=cfg.reward.clip)
    setup.env.append_transform(reward)  # after the normalizer: it sees what the loss sees
    actor, critic = build_actor(cfg.policy, setup.env), build_value(cfg.critic, setup.env)
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo)
    optimizer = torch.optim.Adam(loss.parameters(), lr=cfg.discriminator_optim.lr)
    trainer = DiscriminatorTrainer(loss, optimizer, setup.expert, batch_size=cfg.discriminator_optim.batch_size,
                                   prepare=None if prepare is None else functools.partial(prepare, actor))
    run.register(actor=actor, critic=critic, ppo=ppo, discriminator=loss, disc_optimizer=optimizer,
                 **register_env_state(setup.env, setup.normalizer))
    if cfg.bc_warm_start.updates and not cfg.resume:
        pretrain_bc(actor, setup.demos, updates=cfg.bc_warm_start.updates, lr=cfg.bc_warm_start.lr,
                    normalizer=setup.normalizer)
    collector = build_collector(setup.env, actor, frames_per_batch=cfg.frames_per_batch, total_frames=-1)
    adversarial_ppo_loop(run, collector=collector, ppo=ppo, reward=reward, discriminator=trainer,
                         discriminator_updates=cfg.discriminator_optim.updates_per_iteration,
                         iterations=cfg.total_frames // cfg.frames_per_batch,
                         evaluation=lambda: setup.evaluate(actor, cfg), eval_every=cfg.eval_every)
    return actor
