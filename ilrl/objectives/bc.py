"""Behavioural cloning as a TorchRL loss module."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModule
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule

from ilrl.data import keys
from ilrl.fast.direct import module_outputs, parameter_module
from ilrl.objectives import functional as Fn

DISTRIBUTIONS = ("categorical", "normal", "tanh_normal")


class BCLoss(LossModule):
    """Maximum-likelihood behavioural cloning (Pomerleau 1991; eq. (1) of the lecture "Imitation
    Learning: An Introduction" in the tabular case), with an optional entropy bonus ("BC with
    entropy", the "MaxEnt" row of the blog "Hands-On Imitation Learning: From Behaviour Cloning to
    Multi-Modal Imitation Learning"):

        loss_bc = -mean log π(a_E | s_E),    loss_entropy = -entropy_coef * mean H(π(· | s_E)).

    The policy network is any TensorDictModule writing its distribution's parameters: ``logits``
    (categorical) or ``loc`` and ``scale`` (normal, tanh_normal); the log-likelihood is computed by
    :mod:`ilrl.objectives.functional` on plain tensors rather than through a distribution object,
    and the parameter network is called directly on tensors, as a hand-written PyTorch loop would
    (the update's speed against such a loop and against TorchRL's own ``BCLoss``: BENCHMARKS.md).
    For ``tanh_normal``, expert actions are mapped from ``[action_low, action_high]`` to (-1, 1)
    and kept inside the bounds.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from tensordict.nn import TensorDictModule
        >>> net = TensorDictModule(torch.nn.Linear(4, 3), ["observation"], ["logits"])
        >>> loss = BCLoss(net, distribution="categorical", entropy_coef=0.5)
        >>> batch = TensorDict({"observation": torch.randn(8, 4), "action": torch.randint(3, (8,))}, [8])
        >>> out = loss(batch)
        >>> sorted(out.keys())
        ['accuracy', 'entropy', 'log_prob', 'loss_bc', 'loss_entropy']

    Diagnostics: ``log_prob``, ``accuracy`` (categorical), ``entropy`` (exact for categorical and
    normal; for tanh_normal only with an entropy bonus, as its estimate costs a sample).
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads; change them with ``set_keys``.

        Attributes:
            action: expert action. logits: categorical logits written by the network.
            loc, scale: Gaussian parameters written by the network.
        """

        action: NestedKey = keys.ACTION
        logits: NestedKey = keys.LOGITS
        loc: NestedKey = keys.LOC
        scale: NestedKey = keys.SCALE

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(
        self,
        actor_network: TensorDictModule,
        *,
        distribution: str = "categorical",
        entropy_coef: float = 0.0,
        action_low: float | torch.Tensor = -1.0,
        action_high: float | torch.Tensor = 1.0,
        reduction: str = "mean",
    ):
        if distribution not in DISTRIBUTIONS:
            raise ValueError(f"distribution must be one of {DISTRIBUTIONS}, got {distribution!r}")
        if reduction not in ("mean", "sum", "none"):
            raise ValueError(f"reduction must be 'mean', 'sum' or 'none', got {reduction!r}")
        if entropy_coef < 0:
            raise ValueError(f"entropy_coef must be >= 0, got {entropy_coef}")
        super().__init__()
        self._set_deprecated_ctor_keys()
        self.actor_network = actor_network
        self.distribution = distribution
        self.entropy_coef = entropy_coef
        self.reduction = reduction
        # Buffers, not attributes, so the bounds follow the module's device (no stored device).
        self.register_buffer("action_low", torch.as_tensor(action_low, dtype=torch.float32))
        self.register_buffer("action_high", torch.as_tensor(action_high, dtype=torch.float32))
        # The unit box needs no rescaling of the expert actions: skip those ops on the hot path.
        self.unit_bounds = bool((self.action_low == -1).all() and (self.action_high == 1).all())

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        pass

    @property
    def in_keys(self) -> list:
        """The keys the loss reads: the policy's inputs and the expert action (a batch may hold
        only these: the BC recipe gathers no other field of its demonstration rows)."""
        return [*self.actor_network.in_keys, self.tensor_keys.action]

    def _reduce(self, value: torch.Tensor) -> torch.Tensor:
        if self.reduction == "mean":
            return value.mean()
        if self.reduction == "sum":
            return value.sum()
        return value

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        # The parameter network only (sampling an action would be wasted work), called directly on
        # tensors where that is exact (ilrl.fast.direct: TensorDictModule's per-call overhead).
        params_module = parameter_module(self.actor_network) or self.actor_network
        params = module_outputs(params_module, tensordict)
        action = tensordict.get(self.tensor_keys.action)
        diagnostics = {}
        if self.distribution == "categorical":
            logits = params[self.tensor_keys.logits]
            log_prob = Fn.categorical_log_prob(logits, action)
            entropy = Fn.categorical_entropy(logits)
            diagnostics["accuracy"] = (logits.argmax(-1) == action).float().mean().detach()
        else:
            loc, scale = params[self.tensor_keys.loc], params[self.tensor_keys.scale]
            if self.distribution == "normal":
                log_prob = Fn.normal_log_prob(loc, scale, action)
                entropy = Fn.normal_entropy(scale)
            else:
                bounds = (None, None) if self.unit_bounds else (self.action_low, self.action_high)
                log_prob = Fn.tanh_normal_log_prob(loc, scale, action, *bounds)
                # No closed form: the sampled estimate is computed only when the bonus needs it.
                entropy = Fn.tanh_normal_entropy_estimate(loc, scale) if self.entropy_coef else None
        mean_log_prob = log_prob.mean()
        # The mean of -log π is minus the mean of log π bit for bit (negation rounds exactly): one
        # reduction serves the loss and its diagnostic, the negation on a scalar.
        loss_bc = -mean_log_prob if self.reduction == "mean" else self._reduce(-log_prob)
        out = {"loss_bc": loss_bc, "log_prob": mean_log_prob.detach(), **diagnostics}
        if entropy is not None:
            out["entropy"] = entropy.mean().detach()
        if self.entropy_coef:
            out["loss_entropy"] = self._reduce(-self.entropy_coef * entropy)
        else:
            out["loss_entropy"] = torch.zeros((), device=log_prob.device)
        return TensorDict(out, batch_size=[])


def pretrain_bc(actor, demonstrations, *, updates: int, batch_size: int = 64, lr: float = 1e-3,
                entropy_coef: float = 0.0, normalizer=None, action_low=-1.0, action_high=1.0) -> dict[str, float]:
    """BC warm start of ``actor`` on a demonstration buffer (the adversarial recipes' option);
    ``action_low``/``action_high``: the env's action box, for a tanh-Gaussian actor. Returns the
    last update's statistics."""
    from ilrl.objectives.training import adam, optimizer_step

    loss = BCLoss(actor, distribution=actor.distribution_name, entropy_coef=entropy_coef,
                  action_low=action_low, action_high=action_high)
    optimizer = adam(loss.parameters(), lr=lr)
    stats: dict[str, float] = {}
    for step in range(updates):
        batch = demonstrations.sample(batch_size)
        stats = optimizer_step(loss(normalizer.apply_to(batch) if normalizer is not None else batch), optimizer,
                               step=step)
    return stats
