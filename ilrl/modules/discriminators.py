"""Discriminators and AIRL reward networks as TensorDictModules.

Convention: a discriminator writes one **logit** per transition, shape [..., 1], high
meaning "expert"; D = σ(logit). Losses (:mod:`ilrl.objectives.discriminator`) and rewards
(:mod:`ilrl.rewards`) all work on the logit, never on D.

Inputs, by name (``input=``), and the TensorDict keys each reads:

========================  ==========================================================
``"state"``               ``observation``                                   D(s)
``"state_action"``        ``observation``, ``action``                       D(s, a)
``"state_next"``          ``observation``, ``("next", "observation")``      D(s, s')
``"state_action_next"``   ``observation``, ``action``, ``("next", "observation")``  D(s, a, s')
========================  ==========================================================

Discrete actions (an int64 index, TorchRL's ``Categorical``) are one-hot encoded inside the
network; a float one-hot (or any probability vector) of the same width is accepted as it is, which
is how the gradient penalty of :class:`~ilrl.objectives.DiscriminatorLoss` interpolates discrete
actions. The module advertises the one-hot widths in ``module.one_hot_sizes`` ({key: n}).

AIRL (Fu et al. 2018) splits its discriminator into a reward g(s, a) (or g(s), state-only) and a
shaping potential h(s): :func:`make_airl_reward_net` and :func:`make_airl_shaping_net` build them,
:class:`AIRLDiscriminator` combines them into f(s, a, s') = g + γ h(s')(1 - terminated) - h(s) and
the AIRL logit f - log π(a|s).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModule, TensorDictModuleBase
from tensordict.utils import NestedKey
from torch import nn
from torch.nn import functional as F
from torchrl.data import Categorical, OneHot, TensorSpec

from ilrl.data import keys
from ilrl.fast.direct import module_output
from ilrl.modules.actors import make_mlp

NEXT_OBSERVATION = (keys.NEXT, keys.OBSERVATION)
# The roles each input name reads, in the order the network concatenates them.
INPUTS = {
    "state": ("observation",),
    "state_action": ("observation", "action"),
    "state_next": ("observation", "next_observation"),
    "state_action_next": ("observation", "action", "next_observation"),
}
# Output keys of the AIRL nets (written into scratch TensorDicts, read by AIRLDiscriminator).
AIRL_REWARD = "g"  # float32 [1]: AIRL's reward term g(s, a) or g(s)
AIRL_SHAPING = "h"  # float32 [1]: AIRL's shaping potential h(s)
AIRL_OUTPUTS = ("logits", "f", "g")


def input_keys(
    input: str,
    *,
    observation_key: NestedKey = keys.OBSERVATION,
    action_key: NestedKey = keys.ACTION,
    next_observation_key: NestedKey = NEXT_OBSERVATION,
) -> list[NestedKey]:
    """The TensorDict keys an ``input`` name reads, in order.

    Example:
        >>> input_keys("state_action_next")
        ['observation', 'action', ('next', 'observation')]
    """
    if input not in INPUTS:
        raise ValueError(f"input must be one of {sorted(INPUTS)}, got {input!r}")
    by_role = {"observation": observation_key, "action": action_key, "next_observation": next_observation_key}
    return [by_role[role] for role in INPUTS[input]]


def action_size(action_spec_or_dim: TensorSpec | int | None) -> tuple[int, int | None]:
    """(width of the action input, number of discrete actions or None) for a spec or a dimension.

    Example:
        >>> from torchrl.data import Bounded, Categorical
        >>> action_size(Categorical(5)), action_size(Bounded(-1.0, 1.0, shape=(3,))), action_size(2)
        ((5, 5), (3, None), (2, None))
    """
    if action_spec_or_dim is None:
        return 0, None
    if isinstance(action_spec_or_dim, int):
        return action_spec_or_dim, None
    if isinstance(action_spec_or_dim, Categorical):
        n = action_spec_or_dim.space.n
        return n, n
    if isinstance(action_spec_or_dim, OneHot):  # already one-hot floats/bools: no encoding needed
        return action_spec_or_dim.shape[-1], None
    return action_spec_or_dim.shape[-1], None


def one_hot_action(action: torch.Tensor, n: int, reference: torch.Tensor | None = None) -> torch.Tensor:
    """A float one-hot [..., n] of integer actions [...] (or [..., 1]); float inputs pass unchanged.

    ``reference`` (the observation batch) tells a trailing singleton action dimension apart from a
    batch dimension.

    Example:
        >>> one_hot_action(torch.tensor([2, 0]), 3)
        tensor([[0., 0., 1.],
                [1., 0., 0.]])
    """
    if action.is_floating_point():
        return action
    if reference is not None and action.dim() == reference.dim() and action.shape[-1] == 1:
        action = action.squeeze(-1)
    return F.one_hot(action.long(), n).float()


class DiscriminatorNet(nn.Module):
    """An MLP on the concatenated inputs of one ``input`` kind, returning a logit [..., 1] (or
    ``out_features`` outputs: InfoGAIL's posterior shares the discriminator's structure).

    Observations (s and s') go through the optional ``encoder`` first (shared by s and s');
    discrete actions are one-hot encoded. Called positionally with the tensors of
    :func:`input_keys` order, as a :class:`~tensordict.nn.TensorDictModule` does.
    """

    def __init__(
        self,
        input: str,
        observation_dim: int,
        action_dim: int = 0,
        n_actions: int | None = None,
        *,
        hidden_sizes: Sequence[int] = (64, 64),
        activation: str = "tanh",
        encoder: nn.Module | None = None,
        out_features: int = 1,
    ):
        super().__init__()
        if input not in INPUTS:
            raise ValueError(f"input must be one of {sorted(INPUTS)}, got {input!r}")
        self.roles = INPUTS[input]
        if "action" in self.roles and action_dim <= 0:
            raise ValueError(f"input={input!r} reads the action: give action_spec_or_dim")
        self.n_actions = n_actions
        self.encoder = encoder
        obs_features = observation_dim if encoder is None else encoder.out_features
        in_features = sum(action_dim if role == "action" else obs_features for role in self.roles)
        self.mlp = make_mlp(in_features, out_features, hidden_sizes, activation)

    def forward(self, *inputs: torch.Tensor) -> torch.Tensor:
        if len(inputs) != len(self.roles):
            raise ValueError(f"expected {len(self.roles)} inputs {self.roles}, got {len(inputs)}")
        reference = inputs[0]
        parts = []
        for role, x in zip(self.roles, inputs):
            if role == "action":
                if self.n_actions is not None:
                    x = one_hot_action(x, self.n_actions, reference)
                parts.append(x.to(reference.dtype))
            else:
                parts.append(x if self.encoder is None else self.encoder(x))
        return self.mlp(torch.cat(parts, -1))


def make_discriminator(
    observation_dim: int,
    action_spec_or_dim: TensorSpec | int | None = None,
    *,
    input: str = "state_action",
    hidden_sizes: Sequence[int] = (64, 64),
    activation: str = "tanh",
    encoder: nn.Module | None = None,
    observation_key: NestedKey = keys.OBSERVATION,
    action_key: NestedKey = keys.ACTION,
    next_observation_key: NestedKey = NEXT_OBSERVATION,
    out_key: NestedKey = keys.LOGITS,
) -> TensorDictModule:
    """A GAIL discriminator (Ho & Ermon 2016) as a TensorDictModule writing ``logits`` [..., 1],
    high = expert (D = σ(logits)); read by :class:`~ilrl.objectives.DiscriminatorLoss` to train it
    and by :class:`~ilrl.rewards.DiscriminatorReward` to write rewards from the same object.

    Args:
        observation_dim: width of the (flat) observation.
        action_spec_or_dim: the env's unbatched action spec (``Categorical`` actions are one-hot
            encoded inside) or a continuous action width; unused for ``"state"``/``"state_next"``.
        input: ``"state"``, ``"state_action"``, ``"state_next"`` or ``"state_action_next"``.
        hidden_sizes: the MLP's hidden widths (2 x 64 by default, as in "Robust Imitation
            Learning from Noisy Demonstrations" (Tangkaratt et al.)).
        activation: the MLP's activation (tanh by default).
        encoder: optional ``nn.Module`` with ``out_features`` applied to s (and s').

    Example:
        >>> from torchrl.data import Categorical
        >>> disc = make_discriminator(4, Categorical(3), input="state_action_next")
        >>> disc.in_keys, disc.out_keys, disc.one_hot_sizes
        (['observation', 'action', ('next', 'observation')], ['logits'], {'action': 3})
        >>> td = TensorDict({"observation": torch.zeros(5, 4), "action": torch.randint(3, (5,)),
        ...                  "next": {"observation": torch.zeros(5, 4)}}, [5])
        >>> disc(td)["logits"].shape
        torch.Size([5, 1])
    """
    action_dim, n_actions = (
        action_size(action_spec_or_dim) if "action" in INPUTS.get(input, ()) else (0, None)
    )
    net = DiscriminatorNet(
        input,
        observation_dim,
        action_dim,
        n_actions,
        hidden_sizes=hidden_sizes,
        activation=activation,
        encoder=encoder,
    )
    in_keys = input_keys(
        input,
        observation_key=observation_key,
        action_key=action_key,
        next_observation_key=next_observation_key,
    )
    module = TensorDictModule(net, in_keys=in_keys, out_keys=[out_key])
    module.one_hot_sizes = {action_key: n_actions} if n_actions is not None and action_key in in_keys else {}
    return module


def make_airl_reward_net(
    observation_dim: int,
    action_spec_or_dim: TensorSpec | int | None = None,
    *,
    state_only: bool = False,
    hidden_sizes: Sequence[int] = (32, 32),
    activation: str = "relu",
    encoder: nn.Module | None = None,
    observation_key: NestedKey = keys.OBSERVATION,
    action_key: NestedKey = keys.ACTION,
    out_key: NestedKey = AIRL_REWARD,
) -> TensorDictModule:
    """AIRL's reward term g(s, a), or g(s) with ``state_only`` (the disentangled reward of Fu et al.
    2018, Sec. 5), writing ``"g"`` [..., 1]; high = expert-like. The 2 x 32 ReLU default follows
    the paper's appendix. It is what reward recovery saves and transfers.

    Example:
        >>> g = make_airl_reward_net(4, state_only=True)
        >>> g.in_keys, g.out_keys
        (['observation'], ['g'])
    """
    return make_discriminator(
        observation_dim,
        None if state_only else action_spec_or_dim,
        input="state" if state_only else "state_action",
        hidden_sizes=hidden_sizes,
        activation=activation,
        encoder=encoder,
        observation_key=observation_key,
        action_key=action_key,
        out_key=out_key,
    )


def make_airl_shaping_net(
    observation_dim: int,
    *,
    hidden_sizes: Sequence[int] = (32, 32),
    activation: str = "relu",
    encoder: nn.Module | None = None,
    observation_key: NestedKey = keys.OBSERVATION,
    out_key: NestedKey = AIRL_SHAPING,
) -> TensorDictModule:
    """AIRL's shaping potential h(s) (Fu et al. 2018), writing ``"h"`` [..., 1]. At the optimum it
    recovers the expert's soft value up to a constant. :class:`AIRLDiscriminator` evaluates it on s
    and on s' (fed under the same ``observation_key``).

    Example:
        >>> make_airl_shaping_net(4).in_keys
        ['observation']
    """
    return make_discriminator(
        observation_dim,
        input="state",
        hidden_sizes=hidden_sizes,
        activation=activation,
        encoder=encoder,
        observation_key=observation_key,
        out_key=out_key,
    )


class AIRLDiscriminator(TensorDictModuleBase):
    """AIRL's discriminator (Fu et al. 2018, eq. (2) and Sec. 5) from a reward net g and a shaping
    net h, as one TensorDict module:

        f(s, a, s') = g(s, a) + γ·(1 - terminated)·h(s') - h(s)        (g(s) when state-only)
        logit       = f(s, a, s') - log π(a | s),   so  D = σ(logit) = exp f / (exp f + π(a | s)).

    h(s') is masked on **termination** only: after a time-limit truncation s' is a real state and
    its potential counts (terminated ≠ truncated). log π(a | s) is read from the input
    (``action_log_prob``), detached: the current policy's log-probability of the stored action,
    which the recipe fills by re-evaluating the policy on both expert and policy batches.

    Args:
        reward_net: writes ``"g"`` (:func:`make_airl_reward_net`); its own in_keys are read as is.
        shaping_net: writes ``"h"`` from one observation key (:func:`make_airl_shaping_net`).
        gamma: the discount of the shaping term (the RL algorithm's γ).
        output: ``"logits"`` (f - log π, the AIRL logit and the policy's ``airl_reward``),
            ``"f"`` (the shaped reward f) or ``"g"`` (the disentangled reward alone), written under
            ``out_key`` so :class:`~ilrl.rewards.DiscriminatorReward` can read any of them.

    Example:
        >>> g, h = make_airl_reward_net(2, 1), make_airl_shaping_net(2)
        >>> disc = AIRLDiscriminator(g, h, gamma=0.9)
        >>> disc.in_keys
        ['observation', 'action', ('next', 'observation'), ('next', 'terminated'), 'action_log_prob']
        >>> td = TensorDict({"observation": torch.zeros(3, 2), "action": torch.zeros(3, 1),
        ...                  "action_log_prob": torch.zeros(3),
        ...                  "next": {"observation": torch.ones(3, 2), "terminated": torch.zeros(3, 1, dtype=torch.bool)}}, [3])
        >>> disc(td)["logits"].shape
        torch.Size([3, 1])
    """

    def __init__(
        self,
        reward_net: TensorDictModuleBase,
        shaping_net: TensorDictModuleBase,
        gamma: float,
        *,
        output: str = "logits",
        observation_key: NestedKey = keys.OBSERVATION,
        next_observation_key: NestedKey = NEXT_OBSERVATION,
        terminated_key: NestedKey = (keys.NEXT, keys.TERMINATED),
        log_prob_key: NestedKey = keys.SAMPLE_LOG_PROB,
        out_key: NestedKey = keys.LOGITS,
    ):
        super().__init__()
        if output not in AIRL_OUTPUTS:
            raise ValueError(f"output must be one of {AIRL_OUTPUTS}, got {output!r}")
        if not 0.0 <= gamma <= 1.0:
            raise ValueError(f"gamma must be in [0, 1], got {gamma}")
        if len(shaping_net.in_keys) != 1:
            raise ValueError(f"the shaping net must read one observation key, it reads {shaping_net.in_keys}")
        self.reward_net = reward_net
        self.shaping_net = shaping_net
        self.gamma = float(gamma)
        self.output = output
        self.out_keys = [out_key]
        self.one_hot_sizes = dict(getattr(reward_net, "one_hot_sizes", {}))
        self.set_keys(
            observation=observation_key,
            next_observation=next_observation_key,
            terminated=terminated_key,
            log_prob=log_prob_key,
        )

    def set_keys(self, *, observation=None, next_observation=None, terminated=None, log_prob=None) -> None:
        """Where s (for h(s)), s', the termination flag and log π are read; updates ``in_keys``."""
        self.observation_key = observation if observation is not None else self.observation_key
        self.next_observation_key = (
            next_observation if next_observation is not None else self.next_observation_key
        )
        self.terminated_key = terminated if terminated is not None else self.terminated_key
        self.log_prob_key = log_prob if log_prob is not None else self.log_prob_key
        in_keys = list(self.reward_net.in_keys)
        if self.output != "g":
            in_keys += [self.observation_key, self.next_observation_key, self.terminated_key]
        if self.output == "logits":
            in_keys.append(self.log_prob_key)
        unique = []
        for key in in_keys:
            if key not in unique:
                unique.append(key)
        self.in_keys = unique

    def reward(self, tensordict: TensorDictBase) -> torch.Tensor:
        """g [..., 1] on ``tensordict``."""
        return module_output(self.reward_net, tensordict.select(*self.reward_net.in_keys))

    def potential(self, observation: torch.Tensor) -> torch.Tensor:
        """h(observation) [..., 1]."""
        td = TensorDict({self.shaping_net.in_keys[0]: observation}, batch_size=observation.shape[:1])
        return module_output(self.shaping_net, td)

    def shaped_reward(self, tensordict: TensorDictBase) -> torch.Tensor:
        """f(s, a, s') [..., 1] on ``tensordict``."""
        g = self.reward(tensordict)
        s, s_next = tensordict.get(self.observation_key), tensordict.get(self.next_observation_key)
        h_s, h_next = self.potential(torch.cat([s, s_next], 0)).split([s.shape[0], s_next.shape[0]], 0)
        terminated = tensordict.get(self.terminated_key)
        if terminated.shape != g.shape:
            terminated = terminated.reshape(g.shape)
        return g + self.gamma * (~terminated.bool()).to(g.dtype) * h_next - h_s

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        if self.output == "g":
            value = self.reward(tensordict)
        else:
            value = self.shaped_reward(tensordict)
            if self.output == "logits":
                log_prob = tensordict.get(self.log_prob_key).detach()
                if log_prob.dim() == value.dim() - 1:
                    log_prob = log_prob.unsqueeze(-1)
                value = value - log_prob.to(value.dtype)
        tensordict.set(self.out_keys[0], value)
        return tensordict
