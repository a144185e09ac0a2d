"""Critic factories: state-value and Q-value networks as TorchRL modules."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn
from torchrl.modules import ValueOperator

from ilrl.data import keys
from ilrl.modules.actors import make_mlp


def make_value(
    observation_dim: int,
    *,
    hidden_sizes: Sequence[int] = (64, 64),
    activation: str = "tanh",
    encoder: nn.Module | None = None,
    in_key: str = keys.OBSERVATION,
) -> ValueOperator:
    """V(s) as a ``ValueOperator`` writing ``state_value`` (PPO's critic).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> value = make_value(3)
        >>> value(TensorDict({"observation": torch.zeros(2, 3)}, [2]))["state_value"].shape
        torch.Size([2, 1])
    """
    if encoder is None:
        net = make_mlp(observation_dim, 1, hidden_sizes, activation)
    else:
        net = nn.Sequential(encoder, make_mlp(encoder.out_features, 1, hidden_sizes, activation))
    return ValueOperator(net, in_keys=[in_key])


def make_q_values(
    observation_dim: int,
    n_actions: int,
    *,
    hidden_sizes: Sequence[int] = (64, 64),
    activation: str = "relu",
    encoder: nn.Module | None = None,
) -> nn.Module:
    """Q(s, ·) for discrete actions, an ``nn.Module`` mapping observations to ``n_actions`` values
    (wrap it in ``torchrl.modules.QValueActor`` for DQN)."""
    if encoder is None:
        return make_mlp(observation_dim, n_actions, hidden_sizes, activation)
    return nn.Sequential(encoder, make_mlp(encoder.out_features, n_actions, hidden_sizes, activation))


class _StateActionMLP(nn.Module):
    def __init__(self, net: nn.Module):
        super().__init__()
        self.net = net

    def forward(self, observation, action):
        return self.net(torch.cat([observation, action], -1))


def make_state_action_value(
    observation_dim: int,
    action_dim: int,
    *,
    hidden_sizes: Sequence[int] = (256, 256),
    activation: str = "relu",
) -> ValueOperator:
    """Q(s, a) for continuous actions as a ``ValueOperator`` writing ``state_action_value``
    (SAC's and TD3's critic).

    Example:
        >>> from tensordict import TensorDict
        >>> q = make_state_action_value(3, 2)
        >>> q(TensorDict({"observation": torch.zeros(4, 3), "action": torch.zeros(4, 2)}, [4]))["state_action_value"].shape
        torch.Size([4, 1])
    """
    net = _StateActionMLP(make_mlp(observation_dim + action_dim, 1, hidden_sizes, activation))
    return ValueOperator(net, in_keys=[in_key for in_key in (keys.OBSERVATION, keys.ACTION)],
                         out_keys=["state_action_value"])
