"""Parts of on-policy adversarial imitation (GAIL, AIRL, InfoGAIL, RIL-Co on PPO), which
``recipes/gail/gail_ppo.py`` composes in its loop: :class:`ImitationSetup` (demonstrations, the one
normalizer, the envs, the evaluation), :class:`DiscriminatorTrainer` (discriminator steps on expert
against policy transitions), :class:`PosteriorTrainer` (InfoGAIL's posterior),
:func:`policy_log_prob` (AIRL's current log π), :func:`iteration_metrics` and :func:`eval_curves`
(what an iteration logs). The AIRL, InfoGAIL and RIL-Co recipes write the same loop with them:
collect with the policy, train the discriminator on expert against the fresh batch, rewrite the
batch's rewards with the updated discriminator, one PPO update."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import torch
from omegaconf import OmegaConf
from tensordict import TensorDict, TensorDictBase
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs import EnvBase

from ilrl.builders import (
    build_demonstrations,
    build_env,
    build_normalizer,
    eval_episodes,
)
from ilrl.data import ObservationNormalizer, keys
from ilrl.data.rows import gather_rows
from ilrl.envs.transforms import LatentCodeTransform
from ilrl.evaluation import evaluate_with_modes
from ilrl.experts import reference_returns
from ilrl.objectives.discriminator import DiscriminatorLoss
from ilrl.objectives.training import optimizer_step
from ilrl.rewards.transforms import NEXT_ENV_REWARD
from ilrl.rl.ppo import update_metrics
from ilrl.run import episode_returns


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
    Li et al. 2017 Sec. 5: the discriminator does not forget earlier policies' mistakes).
    ``policy_keys``: what that buffer keeps of each transition (default: the discriminator's in_keys).

    Example:
        >>> from ilrl.modules import make_discriminator
        >>> from ilrl.objectives import DiscriminatorLoss
        >>> loss = DiscriminatorLoss(make_discriminator(2, 1))
        >>> def rows(n, value):
        ...     return TensorDict({"observation": torch.full((n, 2), value), "action": torch.zeros(n, 1)}, [n])
        >>> trainer = DiscriminatorTrainer(loss, torch.optim.Adam(loss.parameters()), rows(16, 1.0), batch_size=8)
        >>> sorted(k for k in trainer.step(rows(32, -1.0)) if k.startswith("loss"))
        ['loss_discriminator']
    """

    def __init__(self, loss, optimizer: torch.optim.Optimizer, expert: TensorDictBase, *, batch_size: int,
                 prepare: Callable[[TensorDictBase], TensorDictBase] | None = None, policy_buffer_size: int = 0,
                 policy_keys: list | None = None):
        if not isinstance(expert, TensorDictBase) or expert.batch_dims != 1 or not expert.numel():
            raise TypeError("expert must be a non-empty TensorDict of [N] expert transitions")
        if batch_size <= 0:
            raise ValueError(f"batch_size must be > 0, got {batch_size}")
        if policy_buffer_size < 0:
            raise ValueError(f"policy_buffer_size must be >= 0, got {policy_buffer_size}")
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
        if self._latest is None:
            raise RuntimeError("no policy batch yet: call observe(batch) or step(batch) first")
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


# Evaluation entries logged as learning curves (the rest of an evaluation's dict is constant or a list).
EVAL_CURVES = ("return_mean", "return_std", "normalized_return", "mode_accuracy", "modes_recovered",
               "demo_expert_auc", "demo_pick_precision")


def eval_curves(results: Mapping, prefix: str = "") -> dict[str, float]:
    """The entries of an evaluation's ``results`` (:meth:`ImitationSetup.evaluate`,
    :func:`~ilrl.evaluation.evaluate`) that a recipe logs as learning curves, named
    ``eval/<prefix><name>``: those of :data:`EVAL_CURVES` that are present and not ``None``.

    Example:
        >>> eval_curves({"return_mean": 3.0, "returns": [2.0, 4.0], "normalized_return": None}, prefix="averaged_")
        {'eval/averaged_return_mean': 3.0}
    """
    if not isinstance(results, Mapping):
        raise TypeError(f"results must be a mapping of evaluation entries, got {type(results).__name__}")
    return {f"eval/{prefix}{name}": value for name, value in results.items()
            if name in EVAL_CURVES and value is not None}


def iteration_metrics(ppo_stats: Mapping[str, float], batch: TensorDictBase,
                      *trainer_stats: Mapping[str, float]) -> dict[str, float]:
    """What one adversarial PPO iteration logs: PPO's statistics (:func:`~ilrl.rl.ppo.update_metrics`
    of ``ppo_stats`` and the collected ``batch``), each of ``trainer_stats`` (a discriminator's, a
    posterior's: ``loss*`` terms under ``loss/``, the rest under ``train/``), and
    ``train/env_return_mean``: the mean true return of the episodes that end in ``batch`` (its
    ``("next", "env_reward")``, which :class:`~ilrl.rewards.DiscriminatorReward` keeps), when any does.

    Example:
        >>> batch = TensorDict({"next": {"done": torch.tensor([[[False], [True]]]),
        ...                              "env_reward": torch.ones(1, 2, 1)}}, [1, 2])
        >>> iteration_metrics({"loss_objective": 0.5}, batch, {"loss_discriminator": 0.7, "expert_accuracy": 0.9})
        {'loss/loss_objective': 0.5, 'loss/loss_discriminator': 0.7, 'train/expert_accuracy': 0.9, 'train/env_return_mean': 2.0}
    """
    if NEXT_ENV_REWARD not in batch.keys(True):
        raise KeyError(f"batch has no {NEXT_ENV_REWARD!r}: reward it with a DiscriminatorReward (which "
                       f"keeps the env's reward there) before iteration_metrics")
    metrics = update_metrics(ppo_stats, batch)
    for stats in trainer_stats:
        for name, value in stats.items():
            metrics[f"loss/{name}" if name.startswith("loss") else f"train/{name}"] = value
    finished = episode_returns(batch, reward_key=NEXT_ENV_REWARD)
    if finished.numel():
        metrics["train/env_return_mean"] = finished.mean().item()
    return metrics


def env_keywords(options) -> dict:
    """A config's ``env_options`` group as keyword arguments of :func:`~ilrl.builders.build_env`:
    its keys whose value is not ``null`` (so one config serves envs that do not take them)."""
    if not options:
        return {}
    if OmegaConf.is_config(options):
        options = OmegaConf.to_container(options, resolve=True)
    return {key: value for key, value in options.items() if value is not None}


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
        # env_options: the env's keyword arguments; eval_env_options override them for evaluation
        # (e.g. the racetrack's held-out start positions).
        env_options = env_keywords(cfg.get("env_options"))
        eval_options = {**env_options, **env_keywords(cfg.get("eval_env_options"))}
        env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, normalizer=normalizer, **env_options)
        eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1, normalizer=normalizer,
                             **eval_options)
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
