"""The on-policy adversarial loop shared by the GAIL, AIRL (and InfoGAIL) recipes: collect with the
discriminator reward, train the discriminator on expert vs. the fresh policy batch, rewrite the
batch's rewards with the updated discriminator, then one PPO update."""

from __future__ import annotations

from collections.abc import Callable

import torch
from tensordict import TensorDict, TensorDictBase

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
