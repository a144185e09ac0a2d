"""Actor factories: policies as TorchRL ``ProbabilisticActor``s built from an env's specs."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict.nn import NormalParamExtractor, TensorDictModule
from torch import nn
from torchrl.data import Bounded, Categorical, OneHot, TensorSpec
from torchrl.modules import MLP, ProbabilisticActor, TanhNormal

from ilrl.data import keys

ACTIVATIONS = {"tanh": nn.Tanh, "relu": nn.ReLU, "elu": nn.ELU}


def actor_distribution(action_spec: TensorSpec, distribution: str | None = None) -> str:
    """The BC/PPO distribution name for an action spec: categorical for discrete actions,
    tanh_normal for bounded continuous ones, normal otherwise."""
    if isinstance(action_spec, (Categorical, OneHot)):
        if distribution not in (None, "categorical"):
            raise ValueError(f"a discrete action spec takes the categorical distribution, got {distribution!r}")
        return "categorical"
    if distribution is None:
        return "tanh_normal" if isinstance(action_spec, Bounded) else "normal"
    if distribution not in ("normal", "tanh_normal"):
        raise ValueError(f"continuous actions take 'normal' or 'tanh_normal', got {distribution!r}")
    return distribution


def make_mlp(in_features: int, out_features: int, hidden_sizes: Sequence[int], activation: str) -> nn.Module:
    if activation not in ACTIVATIONS:
        raise ValueError(f"activation must be one of {sorted(ACTIVATIONS)}, got {activation!r}")
    return MLP(
        in_features=in_features,
        out_features=out_features,
        num_cells=list(hidden_sizes),
        activation_class=ACTIVATIONS[activation],
    )


def make_actor(
    observation_dim: int,
    action_spec: TensorSpec,
    *,
    hidden_sizes: Sequence[int] = (64, 64),
    activation: str = "tanh",
    distribution: str | None = None,
    in_key: str = keys.OBSERVATION,
    encoder: nn.Module | None = None,
) -> ProbabilisticActor:
    """An MLP policy for ``action_spec``: categorical logits for discrete actions, a (tanh-)Gaussian
    with state-dependent scale for continuous ones. ``actor.distribution_name`` tells which, for
    :class:`ilrl.objectives.BCLoss`. An ``encoder`` (an ``nn.Module`` with ``out_features``) is
    applied to the observation before the MLP.

    Example:
        >>> from torchrl.data import Categorical
        >>> actor = make_actor(225, Categorical(5))
        >>> actor.distribution_name
        'categorical'
    """
    name = actor_distribution(action_spec, distribution)

    def body(out_features: int) -> nn.Module:
        if encoder is None:
            return make_mlp(observation_dim, out_features, hidden_sizes, activation)
        return nn.Sequential(encoder, make_mlp(encoder.out_features, out_features, hidden_sizes, activation))

    if name == "categorical":
        net = TensorDictModule(body(action_spec.space.n), [in_key], [keys.LOGITS])
        actor = ProbabilisticActor(
            net,
            in_keys=[keys.LOGITS],
            spec=action_spec,
            distribution_class=torch.distributions.Categorical,
            return_log_prob=True,
        )
    else:
        action_dim = action_spec.shape[-1]
        net = TensorDictModule(
            nn.Sequential(body(2 * action_dim), NormalParamExtractor()), [in_key], [keys.LOC, keys.SCALE]
        )
        if name == "tanh_normal":
            distribution_class = TanhNormal
            kwargs = {"low": action_spec.space.low, "high": action_spec.space.high}
        else:
            distribution_class, kwargs = torch.distributions.Normal, {}
        actor = ProbabilisticActor(
            net,
            in_keys=[keys.LOC, keys.SCALE],
            spec=action_spec,
            distribution_class=distribution_class,
            distribution_kwargs=kwargs,
            return_log_prob=True,
        )
    actor.distribution_name = name
    return actor


class _ScaledTanh(nn.Module):
    """Maps a pre-activation to the action box [low, high] through tanh."""

    def __init__(self, low: torch.Tensor, high: torch.Tensor):
        super().__init__()
        self.register_buffer("center", (high + low) / 2)
        self.register_buffer("half_range", (high - low) / 2)

    def forward(self, x):
        return self.center + self.half_range * torch.tanh(x)


def make_deterministic_actor(
    observation_dim: int,
    action_spec: TensorSpec,
    *,
    hidden_sizes: Sequence[int] = (256, 256),
    activation: str = "relu",
    in_key: str = keys.OBSERVATION,
) -> TensorDictModule:
    """A deterministic policy a = low + (high - low)(tanh(MLP(s)) + 1)/2 writing ``action`` (TD3).

    Example:
        >>> from torchrl.data import Bounded
        >>> actor = make_deterministic_actor(3, Bounded(-2.0, 2.0, shape=(1,)))
        >>> actor.out_keys
        ['action']
    """
    if not isinstance(action_spec, Bounded):
        raise ValueError(f"a deterministic actor needs a bounded action spec, got {type(action_spec).__name__}")
    action_dim = action_spec.shape[-1]
    net = nn.Sequential(make_mlp(observation_dim, action_dim, hidden_sizes, activation),
                        _ScaledTanh(action_spec.space.low.float(), action_spec.space.high.float()))
    return TensorDictModule(net, [in_key], [keys.ACTION])
