"""SQIL's reward (Reddy, Dragan & Levine 2020, "SQIL: Imitation Learning via Reinforcement Learning
with Sparse Rewards"): a constant per source of the transition, 1 for the expert's, 0 for the
agent's, written into the rows of an off-policy batch whatever reward they hold."""

from __future__ import annotations

import torch
from tensordict import TensorDictBase
from tensordict.utils import NestedKey
from torchrl.envs import Transform

from ilrl.data import keys

NEXT_REWARD = (keys.NEXT, keys.REWARD)
NEXT_ENV_REWARD = (keys.NEXT, "env_reward")
EXPERT_REWARD, AGENT_REWARD = 1.0, 0.0


class SQILReward(Transform):
    """Writes SQIL's constant reward ``value`` into ``("next", "reward")`` of every row of a batch
    (Reddy, Dragan & Levine 2020, "SQIL: Imitation Learning via Reinforcement Learning with Sparse
    Rewards", Algorithm 1): ``SQILReward.expert()`` (1) on the demonstrations' rows,
    ``SQILReward.agent()`` (0) on the replay buffer's. Soft Q-learning on balanced batches of the two
    then pays the policy for reaching, and staying in, the states the expert visits; the absorbing
    state after an expert's termination (DAC's, :class:`~ilrl.envs.transforms.AbsorbingStateTransform`)
    is an expert row too, and so rewarded 1.

    Sign convention: high = expert (1 > 0), as the discriminator rewards of :mod:`ilrl.rewards`.
    It is a batch transform: give one to each half of a
    :class:`~ilrl.data.replay.MixedBatchSampler` (``agent_reward=`` / ``expert_reward=``, what
    :func:`ilrl.imitation.sqil_sampler` wires), or to a replay buffer (``transform=``). The stored
    reward is kept under ``("next", "env_reward")`` (``env_reward_key``; ``None`` drops it), for
    logging, where that key is absent.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> rows = TensorDict({"next": {"reward": torch.tensor([[3.0], [-1.0]])}}, [2])
        >>> SQILReward.expert()(rows.clone())["next", "reward"].flatten().tolist()
        [1.0, 1.0]
        >>> agent = SQILReward.agent()(rows.clone())
        >>> agent["next", "reward"].flatten().tolist(), agent["next", "env_reward"].flatten().tolist()
        ([0.0, 0.0], [3.0, -1.0])
    """

    def __init__(self, value: float, *, out_key: NestedKey = NEXT_REWARD,
                 env_reward_key: NestedKey | None = NEXT_ENV_REWARD):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise TypeError(f"value must be a number (SQIL: 1 for expert rows, 0 for agent rows), got {value!r}")
        super().__init__(in_keys=[], out_keys=[out_key])
        self.value = float(value)
        self.out_key = keys.as_tuple(out_key)
        self.env_reward_key = None if env_reward_key is None else keys.as_tuple(env_reward_key)

    @classmethod
    def expert(cls, **kwargs) -> SQILReward:
        """The demonstrations' reward, 1."""
        return cls(EXPERT_REWARD, **kwargs)

    @classmethod
    def agent(cls, **kwargs) -> SQILReward:
        """The agent's (replay buffer's) reward, 0."""
        return cls(AGENT_REWARD, **kwargs)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        """On a batch of rows: writes ``value`` in place (same dtype as the stored reward)."""
        existing = tensordict.get(self.out_key, None)
        if self.env_reward_key is not None and existing is not None and tensordict.get(self.env_reward_key, None) is None:
            tensordict.set(self.env_reward_key, existing)
        dtype = existing.dtype if existing is not None else torch.float32
        tensordict.set(self.out_key, torch.full((*tensordict.batch_size, 1), self.value, dtype=dtype,
                                                device=tensordict.device))
        return tensordict

    def __repr__(self) -> str:
        return f"{type(self).__name__}(value={self.value})"
