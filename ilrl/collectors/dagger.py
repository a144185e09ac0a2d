"""DAgger (Ross, Gordon and Bagnell 2011): run a β-mixture of expert and learner, label every
visited state with the expert's action, aggregate, retrain.

TorchRL has no DAgger; these pieces plug into its ``Collector`` and replay buffers:
:class:`BetaMixturePolicy` is the behaviour policy, :class:`ExpertRelabel` writes the labels,
:func:`beta_schedule` gives β per round and :func:`dagger_round` collects and aggregates one round.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import torch
from tensordict import TensorDictBase
from tensordict.nn import TensorDictModuleBase
from torchrl.data import ReplayBuffer
from torchrl.envs import EnvBase
from torchrl.envs.utils import ExplorationType, set_exploration_type

from ilrl.data import keys

SCHEDULES = ("constant", "linear", "exponential")
EXPERT_ACTION = "expert_action"
EXECUTED_ACTION = "executed_action"
FROM_EXPERT = "from_expert"


def beta_schedule(kind: str, round_index: int, *, beta0: float = 1.0, n_rounds: int = 10, decay: float = 0.5) -> float:
    """β for DAgger round ``round_index`` (0-based).

    ``constant``: β0; ``linear``: β0·max(0, 1 − i / (n_rounds − 1)); ``exponential``: β0·decayⁱ
    (Ross et al.'s β_i = p^{i-1}). Round 0 with β0 = 1 is plain expert data (BC).

    Example:
        >>> [beta_schedule("exponential", i, decay=0.5) for i in range(3)]
        [1.0, 0.5, 0.25]
    """
    if kind not in SCHEDULES:
        raise ValueError(f"beta schedule must be one of {SCHEDULES}, got {kind!r}")
    if not 0.0 <= beta0 <= 1.0:
        raise ValueError(f"beta0 must be in [0, 1], got {beta0}")
    if kind == "constant":
        return beta0
    if kind == "linear":
        return beta0 * max(0.0, 1.0 - round_index / max(1, n_rounds - 1))
    if not 0.0 <= decay <= 1.0:
        raise ValueError(f"decay must be in [0, 1], got {decay}")
    return beta0 * math.pow(decay, round_index)


class BetaMixturePolicy(TensorDictModuleBase):
    """π = β π_expert + (1 − β) π_learner, mixed per step and per env: each env's action comes
    from the expert with probability β. Writes ``action`` and ``from_expert`` (bool).

    Example:
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> env = DoorsEnv(8)
        >>> mixture = BetaMixturePolicy(DoorsExpert(), DoorsExpert(), beta=0.5)
        >>> mixture(env.reset())["action"].shape
        torch.Size([8])
    """

    def __init__(self, learner: TensorDictModuleBase, expert: TensorDictModuleBase, beta: float = 1.0,
                 generator: torch.Generator | None = None):
        super().__init__()
        self.learner = learner
        self.expert = expert
        self.beta = beta
        self.generator = generator
        self.in_keys = sorted(set(learner.in_keys) | set(expert.in_keys), key=str)
        self.out_keys = [keys.ACTION, FROM_EXPERT]

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        if not 0.0 <= self.beta <= 1.0:
            raise ValueError(f"beta must be in [0, 1], got {self.beta}")
        expert_action = self.expert(tensordict.select(*self.expert.in_keys).clone(False))[keys.ACTION]
        if self.beta >= 1.0:
            use_expert = torch.ones(tensordict.batch_size, dtype=torch.bool, device=expert_action.device)
            action = expert_action
        else:
            learner_action = self.learner(tensordict.select(*self.learner.in_keys).clone(False))[keys.ACTION]
            draw = torch.rand(tensordict.batch_size, generator=self.generator, device=expert_action.device)
            use_expert = draw < self.beta
            mask = use_expert.reshape(use_expert.shape + (1,) * (expert_action.dim() - use_expert.dim()))
            action = torch.where(mask, expert_action, learner_action)
        tensordict.set(keys.ACTION, action)
        tensordict.set(FROM_EXPERT, use_expert)
        return tensordict


class RawObservationExpert(TensorDictModuleBase):
    """An expert trained on raw observations, acting in an env that normalises them for the
    learner: it un-normalises ``observation`` with ``normalizer`` before the expert reads it.
    ``normalizer`` is the env's own (one set of statistics, so the expert sees exactly the raw
    observation the env normalised)."""

    def __init__(self, expert: TensorDictModuleBase, normalizer):
        super().__init__()
        self.expert = expert
        self.normalizer = normalizer
        self.in_keys = list(expert.in_keys)
        self.out_keys = [keys.ACTION]

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        raw = tensordict.select(*self.in_keys).clone(False)
        raw.set(keys.OBSERVATION, self.normalizer.denormalize(raw.get(keys.OBSERVATION)))
        tensordict.set(keys.ACTION, self.expert(raw).get(keys.ACTION))
        return tensordict


class ExpertRelabel:
    """Label visited states with the expert's action: keeps the executed action under
    ``executed_action`` and writes the expert's under ``action`` (the BC target), so a relabelled
    batch drops straight into a demonstration buffer. Works with any expert TensorDictModule."""

    def __init__(self, expert: TensorDictModuleBase):
        self.expert = expert

    @torch.no_grad()
    def __call__(self, batch: TensorDictBase) -> TensorDictBase:
        with set_exploration_type(ExplorationType.DETERMINISTIC):
            labels = self.expert(batch.select(*self.expert.in_keys).clone(False))[keys.ACTION]
        batch.set(EXECUTED_ACTION, batch.get(keys.ACTION))
        batch.set(keys.ACTION, labels)
        return batch


@torch.no_grad()
def dagger_round(
    env: EnvBase,
    mixture: BetaMixturePolicy,
    relabel: ExpertRelabel,
    buffer: ReplayBuffer,
    frames: int,
    *,
    keep_keys: tuple = (keys.OBSERVATION, keys.ACTION),
    collector_options: Mapping | None = None,
    seed: int | None = None,
) -> TensorDictBase:
    """Collect ``frames`` env steps with the mixture (a TorchRL collector built by
    :func:`ilrl.collectors.backends.build_collector` from ``collector_options``: one process by
    default, or worker processes / Ray actors; the learner acts by sampling), relabel them with the
    expert and add the (``keep_keys``) rows to ``buffer``. Returns the relabelled batch (with
    ``executed_action`` and ``from_expert``)."""
    from ilrl.collectors.backends import batches, build_collector

    collector = build_collector(env, mixture, frames_per_batch=frames, total_frames=frames,
                                options=collector_options, seed=seed, exploration_type=ExplorationType.RANDOM)
    try:
        batch = next(batches(collector)).reshape(-1)
    finally:
        collector.shutdown()
    batch = relabel(batch)
    buffer.extend(batch.select(*keep_keys, EXECUTED_ACTION, FROM_EXPERT).clone())
    return batch
