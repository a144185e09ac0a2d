"""The network calls of :class:`~ilrl.objectives.ContinuousIQLearnLoss` on the networks' tensors,
what the loss runs by default. The stock path is ``ContinuousIQLearnLoss(direct=False)``: every
network called as its ``TensorDictModule``, the actor's draws through its TorchRL ``TanhNormal``,
and the actor's term read through critics whose parameters are swapped for detached copies
(``to_module``). ``tests/fast/test_iq_direct.py`` checks losses, gradients and updates against it.

One IQ-Learn update calls the actor five times and each critic eight times (V(s) and V(s') of
both groups, Q(s, a) of both, the actor's term), so each call's ``TensorDict`` round trip, the
distribution objects and the parameter swaps are a sizeable share of the update. The direct
calls run the same ops in the same order and draw the same random numbers, so the results are
bitwise equal."""

from __future__ import annotations

import torch
from tensordict.nn import TensorDictModuleBase
from torchrl.modules import ValueOperator

from ilrl.fast.direct import (
    direct_network,
    is_unit_tanh_normal,
    layer_calls,
    parameter_module,
    run_layer_calls,
    unit_tanh_normal_rsample,
)
from ilrl.modules.critics import _StateActionMLP, ignore_action_when_absorbing


class DirectStateActionValue:
    """Q(s, a) of a :func:`~ilrl.modules.make_state_action_value` critic called on tensors: its
    ``cat(s, a)`` (with the absorbing state's action zeroed where it has one), then its MLP's
    layers one by one, on the parameters themselves or on detached views of them (``detach=True``:
    the same values, no gradient to the parameters, what a ``to_module`` swap for detached copies
    gives). The layers are read when it is built."""

    def __init__(self, absorbing: bool, calls: list):
        self.absorbing, self.calls = absorbing, calls

    @classmethod
    def build(cls, critic: TensorDictModuleBase, observation_key, action_key, out_key) -> DirectStateActionValue | None:
        """The direct call of ``critic``, or ``None`` for any other layout (another network, other
        keys, hooks)."""
        mlp = direct_network(critic, out_key, subclasses=(ValueOperator,))
        if type(mlp) is not _StateActionMLP or list(critic.in_keys) != [observation_key, action_key]:
            return None
        if mlp._forward_hooks or mlp._forward_pre_hooks:
            return None
        calls = layer_calls(mlp.net)
        return cls(mlp.absorbing, calls) if calls is not None else None

    def __call__(self, observation: torch.Tensor, action: torch.Tensor, detach: bool = False) -> torch.Tensor:
        if self.absorbing:
            action = ignore_action_when_absorbing(observation, action)
        return run_layer_calls(self.calls, torch.cat([observation, action], -1), detach=detach)


class DirectTanhNormalActor:
    """Draws of a :func:`~ilrl.modules.make_actor` tanh-Gaussian actor on the box [-1, 1] from
    tensors: its parameter network's layers one by one, then :func:`~ilrl.fast.direct.unit_tanh_normal_rsample`
    (``TanhNormal``'s ``rsample`` and the draw's log-density, op for op, the same random numbers)."""

    def __init__(self, calls: list, order: list[int]):
        self.calls, self.order = calls, order

    @classmethod
    def build(cls, actor: TensorDictModuleBase) -> DirectTanhNormalActor | None:
        """The direct draws of ``actor``, or ``None`` for any other layout."""
        params = parameter_module(actor)
        network = direct_network(params) if params is not None else None
        if network is None or len(params.in_keys) != 1 or list(actor.in_keys) != list(params.in_keys):
            return None
        dist_module = actor.module[1]
        if (not is_unit_tanh_normal(dist_module) or list(dist_module.in_keys) != list(params.out_keys)
                or actor._forward_hooks or actor._forward_pre_hooks):
            return None
        calls = layer_calls(network)
        if calls is None:
            return None
        # where loc and scale are among the network's outputs
        names = [key[-1] if isinstance(key, tuple) else key for key in dist_module.dist_keys]
        return cls(calls, [names.index("loc"), names.index("scale")])

    def __call__(self, observation: torch.Tensor, reparameterise: bool) -> tuple[torch.Tensor, torch.Tensor]:
        """ã ~ π(· | s) and log π(ã | s), [N, A] and [N]; without ``reparameterise`` computed
        without gradient."""
        with torch.set_grad_enabled(reparameterise and torch.is_grad_enabled()):
            outputs = run_layer_calls(self.calls, observation)
            action, log_prob = unit_tanh_normal_rsample(outputs[self.order[0]], outputs[self.order[1]])
        return action, log_prob.reshape(-1)


class PolyakPairs:
    """The target critics' Polyak step, θ' ← θ' + τ (θ − θ'), as one ``torch._foreach_lerp_`` over
    the (target, source) parameter pairs (the same lerp on each, bitwise). The pairs are collected
    on the first step and again whenever the first parameter of either side is another tensor
    (a network or its parameters replaced)."""

    def __init__(self):
        self._pairs: tuple[list[torch.Tensor], list[torch.Tensor]] | None = None

    @torch.no_grad()
    def step(self, targets: list[torch.nn.Module], sources: list[torch.nn.Module], tau: float) -> None:
        pairs = self._pairs
        if pairs is None or pairs[0][0] is not next(targets[0].parameters()) \
                or pairs[1][0] is not next(sources[0].parameters()):
            pairs = self._pairs = ([p for net in targets for p in net.parameters()],
                                   [p for net in sources for p in net.parameters()])
            if len(pairs[0]) != len(pairs[1]):
                raise RuntimeError(f"{len(pairs[0])} target parameters for {len(pairs[1])} critic parameters")
        torch._foreach_lerp_(*pairs, tau)
