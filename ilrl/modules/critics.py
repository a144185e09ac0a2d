"""Critic factories: state-value and Q-value networks as TorchRL modules."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn
from torchrl.modules import ValueOperator

from ilrl.data import keys
from ilrl.modules.actors import make_mlp, network_body


def make_value(
    observation_dim: int,
    *,
    hidden_sizes: Sequence[int] = (64, 64),
    activation: str = "tanh",
    encoder: nn.Module | None = None,
    in_key: str = keys.OBSERVATION,
    latent_dim: int = 0,
    latent_key: str = keys.LATENT_CODE,
) -> ValueOperator:
    """V(s) as a ``ValueOperator`` writing ``state_value`` (PPO's critic); V(s, c) with
    ``latent_dim`` > 0 (InfoGAIL: the mutual-information bonus depends on the code).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> value = make_value(3)
        >>> value(TensorDict({"observation": torch.zeros(2, 3)}, [2]))["state_value"].shape
        torch.Size([2, 1])
    """
    net = network_body(observation_dim, 1, hidden_sizes, activation, encoder, latent_dim)
    return ValueOperator(net, in_keys=[in_key, latent_key] if latent_dim else [in_key])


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
    return network_body(observation_dim, n_actions, hidden_sizes, activation, encoder)


class _StateActionMLP(nn.Module):
    def __init__(self, net: nn.Module, absorbing: bool = False):
        super().__init__()
        self.net = net
        self.absorbing = absorbing

    def forward(self, observation, action):
        if self.absorbing:
            action = ignore_action_when_absorbing(observation, action)
        return self.net(torch.cat([observation, action], -1))


def ignore_action_when_absorbing(observation: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
    """``action`` zeroed where the observation's last feature (DAC's absorbing indicator) is set."""
    return action * (observation[..., -1:] == 0)


def make_state_action_value(
    observation_dim: int,
    action_dim: int,
    *,
    hidden_sizes: Sequence[int] = (256, 256),
    activation: str = "relu",
    absorbing: bool = False,
) -> ValueOperator:
    """Q(s, a) for continuous actions as a ``ValueOperator`` writing ``state_action_value``
    (SAC's and TD3's critic).

    ``absorbing``: the observation's last feature is DAC's absorbing indicator
    (:class:`~ilrl.envs.transforms.AbsorbingStateTransform`), and in the absorbing state the
    action is zeroed before the MLP, so Q(absorbing, ·) is one value. Actions do not matter there,
    and the stored absorbing loops carry the zero action only: without this, a TD target's next
    action drawn by the actor at the absorbing state reads the critic where it was never trained
    (on Hopper-v5 it rated the absorbing state above the agent's states, and the policy fell).

    Example:
        >>> from tensordict import TensorDict
        >>> q = make_state_action_value(3, 2)
        >>> q(TensorDict({"observation": torch.zeros(4, 3), "action": torch.zeros(4, 2)}, [4]))["state_action_value"].shape
        torch.Size([4, 1])
    """
    net = _StateActionMLP(make_mlp(observation_dim + action_dim, 1, hidden_sizes, activation), absorbing=absorbing)
    return ValueOperator(net, in_keys=[in_key for in_key in (keys.OBSERVATION, keys.ACTION)],
                         out_keys=["state_action_value"])
