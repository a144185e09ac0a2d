"""Replay-buffer sampling for off-policy imitation: rows drawn without the buffer's transform, and
batches mixing expert and agent transitions with a reward per half (SQIL, DAC's expert mix)."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import torch
from tensordict import NestedKey, TensorDictBase
from torchrl.data import TensorDictReplayBuffer

from ilrl.data import keys as K
from ilrl.fast.replay import stored_index, stored_rows

NEXT_REWARD = (K.NEXT, K.REWARD)
# What an actor-critic update reads from a transition; a mixed batch must keep each of them.
TRANSITION_KEYS = (K.OBSERVATION, K.ACTION, (K.NEXT, K.OBSERVATION), NEXT_REWARD, (K.NEXT, K.DONE),
                   (K.NEXT, K.TERMINATED))

Reward = float | Callable[[TensorDictBase], TensorDictBase] | None


def stored_sample(buffer: TensorDictReplayBuffer, batch_size: int | None = None,
                  keys: Sequence[NestedKey] | None = None, direct: bool = True) -> TensorDictBase:
    """``batch_size`` rows (default: the buffer's) drawn by the buffer's own sampler and read from
    its storage, **without its transform**: for a batch that needs no sample-time reward (a
    discriminator's batch read from a buffer whose transform is a
    :class:`~ilrl.rewards.DiscriminatorReward`) or a buffer with none. It draws the indices
    ``buffer.sample()`` would. ``keys``: only these entries of the rows (cheaper reads of a large
    buffer, :func:`~ilrl.data.rows.gather_rows`). ``direct`` (default): a random sampler's indices drawn
    directly (:func:`~ilrl.fast.replay.stored_index`) and the rows read from the storage's
    TensorDict (:func:`~ilrl.fast.replay.stored_rows`); ``False``: by TorchRL's
    ``buffer.sampler.sample`` and ``buffer.storage[index]`` (the same indices and rows). Returns a TensorDict [batch_size].

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
        >>> buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(4), batch_size=3)
        >>> _ = buffer.extend(TensorDict({"x": torch.arange(4.0)}, [4]))
        >>> stored_sample(buffer).shape
        torch.Size([3])
    """
    size = buffer.batch_size if batch_size is None else batch_size
    if size is None or size < 1:
        raise ValueError(f"batch_size must be >= 1 (or the buffer's own batch_size), got {size}")
    if direct:
        index = stored_index(buffer, size)
        rows = stored_rows(buffer.storage, index, keys)
        if rows is not None:
            return rows
    else:
        index, _ = buffer.sampler.sample(buffer.storage, size)
    rows = buffer.storage[index]
    return rows if keys is None else rows.select(*keys)


def _rewarded(rows: TensorDictBase, reward: Reward, reward_key: NestedKey, name: str) -> TensorDictBase:
    if reward is None:
        return rows
    if callable(reward):
        return reward(rows)
    if not isinstance(reward, (int, float)):
        raise TypeError(f"{name} must be None, a number or a callable batch -> batch, got {type(reward).__name__}")
    existing = rows.get(reward_key, None)
    dtype = existing.dtype if existing is not None else torch.float32
    rows.set(reward_key, torch.full((*rows.batch_size, 1), float(reward), dtype=dtype, device=rows.device))
    return rows


def mixed_batch(agent: TensorDictBase, expert: TensorDictBase, *, agent_reward: Reward = None,
                expert_reward: Reward = None, reward_key: NestedKey = NEXT_REWARD,
                required: Sequence[NestedKey] = TRANSITION_KEYS) -> TensorDictBase:
    """Agent rows [m] and expert rows [n] as one batch [m + n] (agent first), on the entries both
    hold (an expert set's episode ids or a collector's log-probabilities are dropped).

    Each half's reward (written to ``reward_key``) is: ``None``, the reward it holds; a number, that
    constant (SQIL, Reddy et al. 2020: expert 1, agent 0); a callable, applied to the half (a
    :class:`~ilrl.rewards.DiscriminatorReward`, so both halves see the discriminator as it is now).
    Raises a ``KeyError`` naming the ``required`` entries either half lacks.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> def rows(n):
        ...     return TensorDict({"observation": torch.zeros(n, 2), "action": torch.zeros(n, 1),
        ...         "next": {"observation": torch.zeros(n, 2), "reward": torch.full((n, 1), 5.0),
        ...                  "done": torch.zeros(n, 1, dtype=torch.bool),
        ...                  "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])
        >>> batch = mixed_batch(rows(3), rows(2), agent_reward=0.0, expert_reward=1.0)
        >>> batch["next", "reward"].flatten().tolist()
        [0.0, 0.0, 0.0, 1.0, 1.0]
    """
    if agent.batch_dims != 1 or expert.batch_dims != 1:
        raise ValueError(f"mixed_batch takes flat batches of rows, got agent {tuple(agent.batch_size)} "
                         f"and expert {tuple(expert.batch_size)} (reshape(-1) them first)")
    agent = _rewarded(agent, agent_reward, reward_key, "agent_reward")
    expert = _rewarded(expert, expert_reward, reward_key, "expert_reward")
    agent_keys, expert_keys = set(agent.keys(True, True)), set(expert.keys(True, True))
    for name, present in (("agent", agent_keys), ("expert", expert_keys)):
        missing = [key for key in required if key not in present]
        if missing:
            raise KeyError(f"the {name} rows lack {missing}, which a mixed batch needs "
                           f"(its entries: {sorted(map(str, present))})")
    common = [key for key in agent.keys(True, True) if key in expert_keys]
    return torch.cat([agent.select(*common), expert.select(*common)])


class MixedBatchSampler:
    """Off-policy imitation batches of ``batch_size`` rows: ``n_expert = round(expert_fraction ·
    batch_size)`` drawn from ``expert`` (a buffer of demonstrations) and the rest from ``agent``
    (the replay buffer), each by :func:`stored_sample` (no buffer transform; the agent rows are
    drawn first), joined by :func:`mixed_batch` with a reward per half (see there). SQIL:
    ``expert_fraction=0.5, expert_reward=1.0, agent_reward=0.0``; DAC's expert mix: both rewards
    the discriminator's :class:`~ilrl.rewards.DiscriminatorReward`, so every batch is rewarded by
    the discriminator as it is at that update, never by a stored, stale reward.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
        >>> def rows(n):
        ...     return TensorDict({"observation": torch.zeros(n, 2), "action": torch.zeros(n, 1),
        ...         "next": {"observation": torch.zeros(n, 2), "reward": torch.zeros(n, 1),
        ...                  "done": torch.zeros(n, 1, dtype=torch.bool),
        ...                  "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])
        >>> agent, expert = (TensorDictReplayBuffer(storage=LazyTensorStorage(10)) for _ in "ae")
        >>> _ = agent.extend(rows(10)); _ = expert.extend(rows(10))
        >>> sqil = MixedBatchSampler(agent, expert, batch_size=8, expert_fraction=0.5, agent_reward=0.0, expert_reward=1.0)
        >>> sqil.sample()["next", "reward"].flatten().tolist()
        [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]
    """

    def __init__(self, agent: TensorDictReplayBuffer, expert: TensorDictReplayBuffer, *, batch_size: int,
                 expert_fraction: float = 0.5, agent_reward: Reward = None, expert_reward: Reward = None,
                 reward_key: NestedKey = NEXT_REWARD, required: Sequence[NestedKey] = TRANSITION_KEYS):
        if batch_size < 1:
            raise ValueError(f"batch_size must be >= 1, got {batch_size}")
        if not 0.0 <= expert_fraction <= 1.0:
            raise ValueError(f"expert_fraction must be in [0, 1], got {expert_fraction}")
        for name, reward in (("agent_reward", agent_reward), ("expert_reward", expert_reward)):
            if reward is not None and not callable(reward) and not isinstance(reward, (int, float)):
                raise TypeError(f"{name} must be None, a number or a callable batch -> batch, "
                                f"got {type(reward).__name__}")
        self.agent, self.expert = agent, expert
        self.batch_size = int(batch_size)
        self.n_expert = round(expert_fraction * self.batch_size)
        self.agent_reward, self.expert_reward = agent_reward, expert_reward
        self.reward_key, self.required = reward_key, tuple(required)

    def sample(self) -> TensorDictBase:
        """A fresh batch [batch_size]: the agent rows first."""
        n_agent = self.batch_size - self.n_expert
        if self.n_expert == 0:
            return _rewarded(stored_sample(self.agent, n_agent), self.agent_reward, self.reward_key, "agent_reward")
        if n_agent == 0:
            return _rewarded(stored_sample(self.expert, self.n_expert), self.expert_reward, self.reward_key,
                             "expert_reward")
        agent = stored_sample(self.agent, n_agent)
        return mixed_batch(agent, stored_sample(self.expert, self.n_expert),
                           agent_reward=self.agent_reward, expert_reward=self.expert_reward,
                           reward_key=self.reward_key, required=self.required)
