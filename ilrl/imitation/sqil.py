"""SQIL's batches (Reddy, Dragan & Levine 2020, "SQIL: Imitation Learning via Reinforcement Learning
with Sparse Rewards"): the expert/agent mixed batch of :class:`~ilrl.data.replay.MixedBatchSampler`
with :class:`~ilrl.rewards.SQILReward`'s constants per half. The rest of SQIL is an off-policy
learner (SAC or DQN, :mod:`ilrl.rl`, TorchRL's losses) fed these batches, and for terminating
tasks DAC's absorbing states (:func:`~ilrl.imitation.build_dac_env`,
:func:`~ilrl.imitation.expert_transitions`)."""

from __future__ import annotations

from torchrl.data import TensorDictReplayBuffer

from ilrl.data.replay import MixedBatchSampler
from ilrl.rewards.sqil import SQILReward


def sqil_sampler(agent: TensorDictReplayBuffer, expert: TensorDictReplayBuffer, *, batch_size: int,
                 expert_fraction: float = 0.5) -> MixedBatchSampler:
    """Balanced SQIL batches of ``batch_size`` rows: ``round(expert_fraction · batch_size)`` drawn
    from ``expert`` (the demonstrations) with reward 1, the rest from ``agent`` (the replay buffer)
    with reward 0, agent rows first (Reddy et al. 2020, Algorithm 1, λ_samp = 1: half and half).
    Whatever reward either buffer stored is replaced (and kept under ``("next", "env_reward")``).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import LazyTensorStorage
        >>> def rows(n):
        ...     return TensorDict({"observation": torch.zeros(n, 2), "action": torch.zeros(n, 1),
        ...         "next": {"observation": torch.zeros(n, 2), "reward": torch.full((n, 1), 7.0),
        ...                  "done": torch.zeros(n, 1, dtype=torch.bool),
        ...                  "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])
        >>> agent, expert = (TensorDictReplayBuffer(storage=LazyTensorStorage(10)) for _ in "ae")
        >>> _ = agent.extend(rows(10)); _ = expert.extend(rows(10))
        >>> sqil_sampler(agent, expert, batch_size=6).sample()["next", "reward"].flatten().tolist()
        [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]
    """
    return MixedBatchSampler(agent, expert, batch_size=batch_size, expert_fraction=expert_fraction,
                             agent_reward=SQILReward.agent(), expert_reward=SQILReward.expert())
