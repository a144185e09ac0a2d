"""The on-policy adversarial loop shared by the GAIL, AIRL (and InfoGAIL) recipes: collect with the
discriminator reward, train the discriminator on expert vs. the fresh policy batch, rewrite the
batch's rewards with the updated discriminator, then one PPO update."""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs import EnvBase

from ilrl.builders import (
    action_bounds,
    build_actor,
    build_collector,
    build_demonstrations,
    build_env,
    build_normalizer,
    build_value,
    eval_episodes,
    register_env_state,
)
from ilrl.collectors.backends import batches, collector_options, restart_episodes_at_checkpoints, sync_weights
from ilrl.data import ObservationNormalizer, keys
from ilrl.data.rows import gather_rows
from ilrl.envs.transforms import LatentCodeTransform
from ilrl.evaluation import evaluate_with_modes
from ilrl.experts import reference_returns
from ilrl.objectives.bc import pretrain_bc
from ilrl.objectives.discriminator import DiscriminatorLoss
from ilrl.objectives.training import adam, optimizer_step
from ilrl.rewards import DiscriminatorReward, MutualInformationBonus
from ilrl.rl.averaging import PolicyAverage
from ilrl.rl.ppo import PPOUpdater, update_metrics
from ilrl.run import GeneratorState, Run, episode_returns


def policy_log_prob(actor, batch: TensorDictBase) -> torch.Tensor:
    """log π(a | s) of the batch's stored actions under the actor's current weights, no gradient
    (AIRL's discriminator needs the current policy's density on expert and policy data alike)."""
    with torch.no_grad():
        inputs = batch.select(*actor.in_keys, strict=True)
        return actor.get_dist(inputs).log_prob(batch["action"])


class DiscriminatorTrainer:
    """Discriminator steps on ``batch_size`` expert and ``batch_size`` policy transitions (uniform
    samples), with an optional ``prepare`` hook that fills extra keys in both groups (AIRL's
    current log π).

    ``observe(batch)`` hands it each new policy batch. By default the policy samples come from
    that latest batch; with ``policy_buffer_size`` > 0 they come from a replay buffer of the last
    ``policy_buffer_size`` policy transitions (InfoGAIL's "replay buffer of past policy samples",
    Li et al. 2017 Sec. 5: the discriminator does not forget earlier policies' mistakes)."""

    def __init__(self, loss, optimizer: torch.optim.Optimizer, expert: TensorDictBase, *, batch_size: int,
                 prepare: Callable[[TensorDictBase], TensorDictBase] | None = None, policy_buffer_size: int = 0,
                 policy_keys: list | None = None):
        self.loss = loss
        self.optimizer = optimizer
        self.expert = expert
        self.batch_size = batch_size
        self.prepare = prepare
        self.history = None
        # What the buffer keeps of each transition: the keys the discriminator reads.
        self.policy_keys = list(policy_keys if policy_keys is not None else loss.discriminator.in_keys)
        if policy_buffer_size:
            self.history = TensorDictReplayBuffer(storage=LazyTensorStorage(policy_buffer_size),
                                                  batch_size=batch_size)
        self._latest: TensorDictBase | None = None

    def observe(self, policy_batch: TensorDictBase) -> None:
        flat = policy_batch.reshape(-1)
        if self.history is not None:
            self.history.extend(flat.select(*self.policy_keys, strict=False))
        self._latest = flat

    def step(self, policy_batch: TensorDictBase | None = None, *, diagnostics: bool = True) -> dict[str, float]:
        """One update; ``policy_batch`` (when given) is observed first. ``diagnostics=False``: a
        :class:`~ilrl.objectives.DiscriminatorLoss` leaves its detached diagnostics out of this
        step (its ``loss_*`` terms only; other losses report what they always do)."""
        if policy_batch is not None:
            self.observe(policy_batch)
        if self.history is not None:
            policy = self.history.sample()
        else:
            policy = gather_rows(self._latest, torch.randint(self._latest.shape[0], (self.batch_size,)))
        pair = TensorDict({
            "expert": gather_rows(self.expert, torch.randint(self.expert.shape[0], (self.batch_size,))),
            "policy": policy,
        }, [])
        if self.prepare is not None:
            pair = self.prepare(pair)
        loss = self.loss
        if diagnostics or not isinstance(loss, DiscriminatorLoss):
            return optimizer_step(loss(pair), self.optimizer)
        kept, loss.diagnostics = loss.diagnostics, False
        try:
            return optimizer_step(loss(pair), self.optimizer)
        finally:
            loss.diagnostics = kept


# Evaluation entries logged as learning curves (the rest of the dict is constant or a list).
EVAL_CURVES = ("return_mean", "return_std", "normalized_return", "mode_accuracy", "modes_recovered",
               "demo_expert_auc", "demo_pick_precision")


def adversarial_ppo_loop(
    run: Run,
    *,
    collector,
    ppo: PPOUpdater,
    reward: Callable[[TensorDictBase], TensorDictBase] | None,
    discriminator: DiscriminatorTrainer,
    discriminator_updates: int,
    iterations: int,
    evaluation: Callable[[object], dict],
    eval_every: int,
    auxiliary: Callable[[TensorDictBase], dict] | None = None,
    average: PolicyAverage | None = None,
    seed: int | None = None,
    critic_warmup: int = 0,
    monitor: Callable[[], dict] | None = None,
) -> None:
    """``reward(batch)`` rewrites a batch's rewards with the networks just updated (a
    ``DiscriminatorReward``, or it followed by a bonus); ``reward=None`` keeps the rewards the
    collector's env wrote (rewards computed on the workers); ``auxiliary(batch)`` trains any other
    network on the fresh batch before that (InfoGAIL's posterior) and returns its metrics.
    ``evaluation(policy)`` evaluates the policy; with ``average`` (updated after every PPO update)
    the averaged policy is evaluated too, its curves logged as ``eval/averaged_*``. ``monitor()``
    measures what does not depend on the policy (the reward network's view of the demonstrations)
    once per evaluation, logged under ``eval/``. The first
    ``critic_warmup`` iterations train PPO's critic alone (:meth:`PPOUpdater.update`'s
    ``critic_only``; the discriminator trains as usual). Exact resume
    with ``seed`` given: :func:`~ilrl.collectors.backends.restart_episodes_at_checkpoints`."""
    restart_episodes_at_checkpoints(run, collector, seed)
    collected = batches(collector)
    for iteration in run.steps(iterations):
        batch = next(collected)
        run.counters["env_steps"] += batch.numel()
        discriminator.observe(batch)
        for update in range(discriminator_updates):  # the last step's diagnostics are logged
            disc_stats = discriminator.step(diagnostics=update == discriminator_updates - 1)
        extra = auxiliary(batch) if auxiliary is not None else {}
        if reward is not None:
            reward(batch)  # this batch's rewards from the networks just updated
        stats = ppo.update(batch, critic_only=iteration < critic_warmup)
        run.counters["updates"] += 1
        if average is not None:
            average.update(ppo.actor)
        sync_weights(collector)
        finished = episode_returns(batch, reward_key=("next", "env_reward"))
        metrics = update_metrics(stats, batch)
        for name, value in {**disc_stats, **extra}.items():
            metrics[f"loss/{name}" if name.startswith("loss") else f"train/{name}"] = value
        if finished.numel():
            metrics["train/env_return_mean"] = finished.mean().item()
        run.log(metrics, iteration + 1)
        if (iteration + 1) % eval_every == 0:
            evaluated = {"": ppo.actor} if average is None else {"": ppo.actor, "averaged_": average.policy}
            for prefix, policy in evaluated.items():
                results = evaluation(policy)
                run.log({f"eval/{prefix}{k}": v for k, v in results.items() if k in EVAL_CURVES and v is not None},
                        iteration + 1)
            if monitor is not None:
                run.log({f"eval/{k}": v for k, v in monitor().items() if k in EVAL_CURVES and v is not None},
                        iteration + 1)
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
    latent: LatentCodeTransform | None = None

    def add_latent(self, dim: int, kind: str = "categorical", *, seed: int) -> LatentCodeTransform:
        """InfoGAIL: a per-episode code c on the training and the eval env (each its own stream);
        returns the training env's transform."""
        self.latent = LatentCodeTransform(dim, kind, seed=seed)
        self.env.append_transform(self.latent)
        self.eval_env.append_transform(LatentCodeTransform(dim, kind, seed=seed + 1))
        return self.latent

    def bc_demonstrations(self) -> TensorDictReplayBuffer:
        """The demonstrations a BC warm start samples: with a latent code, each trajectory gets
        one code drawn from the prior (the demonstrations carry none), so π(a | s, c) starts as the
        demonstrations' mixture for every code and InfoGAIL separates the modes from there."""
        if self.latent is None:
            return self.demos
        data = self.demos[:].clone()  # the storage's view is locked
        episode = data[keys.EPISODE].reshape(-1)
        _, index = torch.unique(episode, return_inverse=True)
        codes = self.latent.sample(int(index.max()) + 1)
        data.set(keys.LATENT_CODE, codes[index])
        buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(len(data)))
        buffer.extend(data)
        return buffer

    @classmethod
    def from_config(cls, cfg) -> ImitationSetup:
        demos = build_demonstrations(cfg.env, cfg.demos)
        normalizer = build_normalizer(demos, cfg.normalize)
        # Expert data normalised once, as the env normalises the learner's observations (one normalizer).
        expert = normalizer.apply_to(demos[:]) if normalizer is not None else demos[:]
        env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, normalizer=normalizer)
        eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1, normalizer=normalizer)
        return cls(demos, normalizer, expert, env, eval_env)

    def evaluate(self, actor, cfg, *, keep_rollouts: bool = False) -> dict:
        """Returns (and, on a multi-modal env, mode recovery: ``cfg.mode_threshold``, default 0.9;
        with ``keep_rollouts`` its per-code rollouts too)."""
        # The zoo's expert and random returns (normalized_return) when the demonstrations are the zoo's.
        reference = {} if cfg.demos.get("path") else reference_returns(cfg.env)
        return evaluate_with_modes(actor, self.eval_env, cfg.env, eval_episodes(cfg),
                                   threshold=cfg.get("mode_threshold", 0.9), keep_rollouts=keep_rollouts, **reference)


class PosteriorTrainer:
    """InfoGAIL's posterior updates on each fresh policy batch: ``updates`` steps of
    :class:`~ilrl.objectives.InfoGAILPosteriorLoss` on ``batch_size`` uniform samples."""

    def __init__(self, loss, optimizer: torch.optim.Optimizer, *, batch_size: int, updates: int):
        self.loss, self.optimizer = loss, optimizer
        self.batch_size, self.updates = batch_size, updates

    def step(self, policy_batch: TensorDictBase) -> dict[str, float]:
        flat = policy_batch.reshape(-1)
        stats: dict[str, float] = {}
        for _ in range(self.updates):
            stats = optimizer_step(self.loss(gather_rows(flat, torch.randint(flat.shape[0], (self.batch_size,)))), self.optimizer)
        return stats


def train_adversarial_ppo(
    cfg,
    run: Run,
    setup: ImitationSetup,
    *,
    loss,
    reward_network,
    prepare: Callable[[object, TensorDictBase], TensorDictBase] | None = None,
    posterior=None,
    evaluation: Callable[[object], dict] | None = None,
    monitor: Callable[[], dict] | None = None,
):
    """Wire and run adversarial imitation on PPO from a recipe config (``policy``, ``critic``,
    ``ppo``, ``discriminator_optim``, ``reward``, ``bc_warm_start``, ``frames_per_batch``,
    ``total_frames``, ``eval_every``): ``loss`` trains ``reward_network``'s parameters, and
    ``DiscriminatorReward(reward_network)`` writes the policy's reward after the env's normalizer
    (plus ``reward.env_coef`` times the env's reward: InfoGAIL's reward augmentation).
    ``prepare(actor, pair)`` fills extra keys of each discriminator batch;
    ``discriminator_optim.policy_buffer_size`` > 0 trains the discriminator on a replay buffer of
    past policy samples. InfoGAIL: with ``setup.add_latent(...)`` called, actor and critic read the
    code, and ``posterior`` (an :class:`~ilrl.objectives.InfoGAILPosteriorLoss`, trained by the
    ``posterior_optim`` sub-config) adds ``MutualInformationBonus(coef=cfg.infogail.mi_coef)``.
    ``evaluation(actor)`` (default ``setup.evaluate``) runs every ``eval_every`` iterations, and
    ``monitor()`` with it, once (:func:`adversarial_ppo_loop`).
    ``policy_average_decay`` (optional, e.g. 0.98): keep an exponential moving average of the
    policy's weights (:class:`~ilrl.rl.averaging.PolicyAverage`), evaluate it beside the policy,
    and return it, so the recipe's final evaluation is the averaged policy's.

    Where rewards are computed (``collector.rewards_on``): ``learner`` (the default) rewrites each
    batch's rewards after the discriminator update, so PPO trains on the current reward and only
    the policy's weights travel to collector workers; ``workers`` puts the reward transforms on
    the collector's env (each worker's copy), syncs their networks with the policy's on every
    update, and trains on the rewards as collected (the discriminator of the previous iteration,
    as in Ho & Ermon's GAIL). Returns the actor (the averaged one with ``policy_average_decay``)."""
    reward = DiscriminatorReward(reward_network, reward=cfg.reward.form, clip=cfg.reward.clip,
                                 env_reward_coef=cfg.reward.get("env_coef", 0.0))
    on_workers = collector_options(cfg.get("collector")).get("rewards_on") == "workers"
    if on_workers:
        setup.env.append_transform(reward)  # after the normalizer: it sees what the loss sees
    latent_dim = setup.latent.dim if setup.latent is not None else 0
    actor = build_actor(cfg.policy, setup.env, latent_dim=latent_dim)
    critic = build_value(cfg.critic, setup.env, latent_dim=latent_dim)
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo, total_updates=cfg.total_frames // cfg.frames_per_batch)
    optimizer = adam(loss.parameters(), lr=cfg.discriminator_optim.lr)
    trainer = DiscriminatorTrainer(loss, optimizer, setup.expert, batch_size=cfg.discriminator_optim.batch_size,
                                   prepare=None if prepare is None else functools.partial(prepare, actor),
                                   policy_buffer_size=cfg.discriminator_optim.get("policy_buffer_size", 0),
                                   policy_keys=list(reward_network.in_keys))
    components = dict(actor=actor, critic=critic, ppo=ppo, discriminator=loss, disc_optimizer=optimizer,
                      **register_env_state(setup.env, setup.normalizer))
    rewrite, auxiliary = reward, None
    if posterior is not None:
        if setup.latent is None:
            raise ValueError("a posterior needs a latent code: call setup.add_latent(...) first")
        bonus = MutualInformationBonus(posterior.posterior, coef=cfg.infogail.mi_coef,
                                       centered=cfg.infogail.get("centered", False))
        if on_workers:
            setup.env.append_transform(bonus)
        posterior_optimizer = adam(posterior.parameters(), lr=cfg.posterior_optim.lr)
        auxiliary = PosteriorTrainer(posterior, posterior_optimizer, batch_size=cfg.posterior_optim.batch_size,
                                     updates=cfg.posterior_optim.updates_per_iteration).step

        def rewrite(batch):
            return bonus(reward(batch))

        components.update(posterior=posterior, posterior_optimizer=posterior_optimizer)
    if setup.latent is not None:
        components["latent_rng"] = GeneratorState(setup.latent.generator)
    if trainer.history is not None:
        components["policy_history"] = trainer.history
    decay = cfg.get("policy_average_decay")
    average = PolicyAverage(actor, decay) if decay is not None else None
    if average is not None:
        components["policy_average"] = average.averaged
    run.register(**components)
    if cfg.bc_warm_start.updates and not run.will_resume():
        pretrain_bc(actor, setup.bc_demonstrations(), updates=cfg.bc_warm_start.updates, lr=cfg.bc_warm_start.lr,
                    batch_size=int(cfg.bc_warm_start.get("batch_size", 64)), **action_bounds(actor, setup.env),
                    normalizer=setup.normalizer)
    collector = build_collector(setup.env, actor, frames_per_batch=cfg.frames_per_batch,
                                options=cfg.get("collector"), seed=cfg.seed)
    evaluation = evaluation or (lambda policy: setup.evaluate(policy, cfg))
    adversarial_ppo_loop(run, collector=collector, ppo=ppo, reward=None if on_workers else rewrite,
                         discriminator=trainer,
                         discriminator_updates=cfg.discriminator_optim.updates_per_iteration,
                         iterations=cfg.total_frames // cfg.frames_per_batch,
                         evaluation=evaluation, eval_every=cfg.eval_every, auxiliary=auxiliary, average=average,
                         seed=cfg.seed, critic_warmup=int(cfg.bc_warm_start.get("critic_iterations", 0)),
                         monitor=monitor)
    return actor if average is None else average.policy
