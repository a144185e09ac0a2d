"""TorchRL's ``SACLoss`` without the entropy bonus at absorbing states (DAC)."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDictBase
from tensordict.utils import NestedKey
from torchrl.envs.utils import ExplorationType, set_exploration_type
from torchrl.objectives import SACLoss
from torchrl.objectives.sac import compute_rsample_log_prob

from ilrl.data import keys


class AbsorbingSACLoss(SACLoss):
    """torchrl's ``SACLoss`` (version 2: Q-networks, no value network) that pays no entropy bonus
    at absorbing states (Kostrikov et al. 2019, "Discriminator-Actor-Critic"). A drop-in
    ``SACLoss``: the same constructor, ``loss_*`` outputs, ``make_value_estimator``, ``SoftUpdate``
    and ``set_keys``.

    Why: actions do not matter in DAC's absorbing state (it loops on itself with zero action), so a
    max-entropy policy can be maximally random there, and SAC's soft value would credit
    α · H / (1 − γ) to every episode that ends in it: the learner is paid for falling over. With
    the flags :meth:`ilrl.envs.AbsorbingStateTransform.absorb` writes, this loss computes, for a
    batch of transitions (s, a, r, s'):

    * critic target: y = r + γ (1 − terminated) min_k [Q̄_k(s', a') − α log π(a' | s') · (1 − b')],
      a' ~ π(· | s'), with b' = ``("next", "absorbing")`` (the next state is absorbing);
    * actor loss: mean [α log π(ã | s) · (1 − b) − min_k Q_k(s, ã)], ã ~ π(· | s) reparameterised,
      with b = ``"absorbing"`` (the state itself is absorbing: the self-loops);
    * temperature loss: torchrl's −log α (log π + H̄), with log π replaced by −H̄ at absorbing states,
      so they neither raise nor lower α (the ``entropy`` diagnostic reads H̄ there).

    Where no flag is set every output equals ``SACLoss``'s exactly (same random draws in the same
    order). Pair it with a critic that ignores the action in the absorbing state
    (``make_state_action_value(..., absorbing=True)``), as the value there does not depend on it.

    Keys (``set_keys``): SACLoss's, plus ``absorbing`` (default ``"absorbing"``) and
    ``next_absorbing`` (default ``("next", "absorbing")``): bool [..., 1], one flag per transition.
    A batch without them raises a ``KeyError`` naming the key.

    Args:
        actor_network (TensorDictModule): the policy, as in ``torchrl.objectives.SACLoss``.
        qvalue_network (TensorDictModule): the Q-network, as in ``torchrl.objectives.SACLoss``.
        value_network (None): not supported (SAC version 1's value network): anything but
            ``None`` raises ``ValueError``.
        **kwargs (Any): the other options of ``torchrl.objectives.SACLoss``, except
            ``skip_done_states=True`` (not supported).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import Bounded
        >>> from torchrl.objectives import SoftUpdate
        >>> from ilrl.modules import make_actor, make_state_action_value
        >>> spec = Bounded(-1.0, 1.0, shape=(2,))
        >>> loss = AbsorbingSACLoss(make_actor(4, spec), make_state_action_value(4, 2, absorbing=True),
        ...                         action_spec=spec, alpha_init=0.1)
        >>> loss.make_value_estimator(gamma=0.99)
        >>> target = SoftUpdate(loss, tau=0.005)
        >>> flags = torch.tensor([[False], [True], [True]])
        >>> batch = TensorDict({"observation": torch.randn(3, 4), "action": torch.rand(3, 2) * 2 - 1,
        ...     "absorbing": torch.tensor([[False], [False], [True]]),
        ...     "next": {"observation": torch.randn(3, 4), "reward": torch.randn(3, 1), "absorbing": flags,
        ...              "done": torch.zeros(3, 1, dtype=torch.bool), "terminated": torch.zeros(3, 1, dtype=torch.bool)}}, [3])
        >>> sorted(k for k in loss(batch).keys() if k.startswith("loss_"))
        ['loss_actor', 'loss_alpha', 'loss_qvalue']
    """

    @dataclass
    class _AcceptedKeys(SACLoss._AcceptedKeys):
        """SACLoss's keys, plus where the absorbing flags are.

        Attributes:
            absorbing: bool [..., 1], true where the state is DAC's absorbing state.
            next_absorbing: bool [..., 1], true where the next state is.
        """

        absorbing: NestedKey = keys.ABSORBING
        next_absorbing: NestedKey = keys.NEXT_ABSORBING

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(self, actor_network, qvalue_network, value_network=None, **kwargs):
        if value_network is not None:
            raise ValueError("AbsorbingSACLoss is SAC version 2 (twin Q-networks, no value network): "
                             "pass value_network=None")
        if kwargs.get("skip_done_states", False):
            raise ValueError("AbsorbingSACLoss does not support skip_done_states=True")
        super().__init__(actor_network, qvalue_network, None, **kwargs)

    def _set_in_keys(self):
        super()._set_in_keys()
        self._in_keys = sorted({*self._in_keys, self.tensor_keys.absorbing, self.tensor_keys.next_absorbing}, key=str)

    def _flag(self, tensordict: TensorDictBase, key: NestedKey, shape: torch.Size) -> torch.Tensor:
        """The bool flag ``key`` of the batch, shaped like ``shape`` (one per transition)."""
        flag = tensordict.get(key, None)
        if flag is None:
            raise KeyError(f"AbsorbingSACLoss reads {key!r} (bool, true at absorbing states), which the batch "
                           f"lacks: AbsorbingStateTransform.absorb writes it, or point set_keys at your flag")
        if flag.dtype != torch.bool:
            raise TypeError(f"{key!r} must be a bool flag, got {flag.dtype}")
        if flag.numel() != shape.numel():
            raise ValueError(f"{key!r} must hold one flag per transition: shape {tuple(flag.shape)} "
                             f"against the log-probabilities' {tuple(shape)}")
        return flag.reshape(shape)

    def _compute_target_v2(self, tensordict: TensorDictBase) -> torch.Tensor:
        """``SACLoss._compute_target_v2`` with the bonus −α log π(a' | s') dropped where s' is absorbing."""
        tensordict = tensordict.clone(False)
        with torch.no_grad():
            with set_exploration_type(ExplorationType.RANDOM), self.actor_network_params.to_module(
                self.actor_network, preserve_module_state=False
            ):
                next_tensordict = tensordict.get("next").copy()
                next_dist = self.actor_network.get_dist(next_tensordict)
                next_action, next_log_prob = compute_rsample_log_prob(next_dist)
                next_tensordict.set(self.tensor_keys.action, next_action)
            next_q = self._vmap_qnetworkN0(next_tensordict, self.target_qvalue_network_params).get(
                self.tensor_keys.state_action_value)
            if next_q.shape[-len(next_log_prob.shape):] != next_log_prob.shape:
                next_log_prob = next_log_prob.unsqueeze(-1)
            absorbing = self._flag(tensordict, self.tensor_keys.next_absorbing, next_log_prob.shape)
            bonus = torch.where(absorbing, torch.zeros_like(next_log_prob), self._alpha * next_log_prob)
            next_value = (next_q - bonus).min(0)[0]
            tensordict.set(("next", self.value_estimator.tensor_keys.value), next_value)
            return self.value_estimator.value_estimate(tensordict).squeeze(-1)

    def actor_loss(self, tensordict: TensorDictBase) -> tuple[torch.Tensor, dict[str, torch.Tensor]]:
        """``SACLoss.actor_loss`` without α log π(ã | s) where s is absorbing."""
        weights = self._maybe_get_priority_weight(tensordict)
        with set_exploration_type(ExplorationType.RANDOM), self.actor_network_params.to_module(
            self.actor_network, preserve_module_state=False
        ):
            dist = self.actor_network.get_dist(tensordict)
            action, log_prob = compute_rsample_log_prob(dist)
        td_q = tensordict.select(*self.qvalue_network.in_keys, strict=False)
        td_q.set(self.tensor_keys.action, action)
        td_q = self._vmap_qnetworkN0(td_q, self._cached_detached_qvalue_params)
        min_q = td_q.get(self.tensor_keys.state_action_value).min(0)[0].squeeze(-1)
        if log_prob.shape != min_q.shape:
            raise RuntimeError(f"Losses shape mismatch: {log_prob.shape} and {min_q.shape}")
        absorbing = self._flag(tensordict, self.tensor_keys.absorbing, log_prob.shape)
        entropy_term = torch.where(absorbing, torch.zeros_like(log_prob), self._alpha * log_prob)
        loss_actor = self._reduce_loss(entropy_term - min_q, tensordict=tensordict, weights=weights)
        log_prob = log_prob.detach()
        if self.target_entropy is not None:  # the temperature loss is 0 at absorbing states
            log_prob = torch.where(absorbing, -self.target_entropy.to(log_prob), log_prob)
        return loss_actor, {"log_prob": log_prob}
