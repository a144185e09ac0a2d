"""Off-policy actor-critic updates on replay-buffer batches: TorchRL's ``SACLoss`` and ``TD3Loss``
with Polyak target networks. The DAC recipes reuse them with a discriminator reward written into
the sampled batch.

``direct=True`` (the default) takes ilrl's fast paths where they reproduce TorchRL's: SACLoss's
terms computed on the networks' tensors (:class:`~ilrl.fast.sac.DirectSACLoss`, for the layouts
ilrl's factories build) and the Polyak update as one foreach lerp
(:class:`~ilrl.fast.targets.ForeachSoftUpdate`). ``direct=False`` runs ``SACLoss`` / ``TD3Loss``
and ``SoftUpdate.step()`` themselves.
"""

from __future__ import annotations

from collections.abc import Mapping

from tensordict import TensorDictBase
from torchrl.objectives import SACLoss, SoftUpdate, TD3Loss

from ilrl.fast.sac import DirectSACLoss
from ilrl.fast.targets import ForeachSoftUpdate
from ilrl.objectives.training import adam, optimizer_step


class _OffPolicyUpdater:
    """Shared bookkeeping: one optimizer per loss group, target update after each step."""

    groups: dict[str, tuple[str, ...]]

    def __init__(self, loss, *, gamma: float, tau: float, lr: float, max_grad_norm: float | None,
                 direct: bool = True):
        self.loss = loss
        self.loss.make_value_estimator(gamma=gamma)
        self.target = SoftUpdate(self.loss, tau=tau)
        # SoftUpdate.step() as one foreach lerp (ilrl.fast.targets); None: SoftUpdate.step() itself.
        self.foreach_target = ForeachSoftUpdate(self.loss, self.target) if direct else None
        self.optimizers = {
            name: adam([p for attr in attrs for p in getattr(self.loss, attr).parameters()], lr=lr)
            for name, attrs in self.groups.items()
        }
        self.max_grad_norm = max_grad_norm

    @classmethod
    def from_config(cls, actor, qvalue, config: Mapping, **kwargs):
        return cls(actor, qvalue, **{**dict(config), **kwargs})

    def state_dict(self) -> dict:
        return {"loss": self.loss.state_dict(), **{f"optim_{k}": o.state_dict() for k, o in self.optimizers.items()}}

    def load_state_dict(self, state: Mapping) -> None:
        self.loss.load_state_dict(state["loss"])
        for name, optimizer in self.optimizers.items():
            optimizer.load_state_dict(state[f"optim_{name}"])

    def _step(self, losses: TensorDictBase, groups: tuple[str, ...]) -> dict[str, float]:
        """One backward pass over the groups' terms, then each group's optimizer steps (TorchRL's
        actor losses read detached critic parameters, so summing the terms mixes no gradients)."""
        terms = losses.select(*[name for group in groups for name in self.loss_terms[group]])
        stats = optimizer_step(terms, [self.optimizers[group] for group in groups], max_grad_norm=self.max_grad_norm)
        self._target_step()
        return stats

    def _check_batch(self, batch: TensorDictBase) -> None:
        """A batch without ``("next", "terminated")`` is an error: the target would otherwise read
        ``done``, and a time limit would then cut the bootstrap."""
        key = ("next", self.loss.tensor_keys.terminated)
        if batch.get(key, None) is None:
            raise KeyError(f"the batch has no {key!r}: the critic's target bootstraps unless the episode "
                           f"terminated, which a time limit ('truncated') does not; the batch holds "
                           f"{sorted(map(str, batch.keys(True, True)))}")

    def _target_step(self) -> None:
        """``SoftUpdate.step()``'s Polyak update, target ← target + (1 - eps)(source - target)."""
        if self.foreach_target is None:
            self.target.step()
        else:
            self.foreach_target.step()


class SACUpdater(_OffPolicyUpdater):
    """Soft actor-critic (Haarnoja et al. 2018) with a learned temperature, on TorchRL's SACLoss.

    ``direct`` (default): the loss through :class:`~ilrl.fast.sac.DirectSACLoss` wherever it
    reproduces SACLoss, and the target update through
    :class:`~ilrl.fast.targets.ForeachSoftUpdate`; ``False`` always runs SACLoss and
    ``SoftUpdate.step()``. Both train the same parameters, held by ``self.loss``.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import Bounded
        >>> from ilrl.modules import make_actor, make_state_action_value
        >>> spec = Bounded(-1.0, 1.0, shape=(2,))
        >>> sac = SACUpdater(make_actor(3, spec, activation="relu"), make_state_action_value(3, 2), action_spec=spec)
        >>> batch = TensorDict({"observation": torch.randn(8, 3), "action": torch.rand(8, 2) * 2 - 1,
        ...     "next": {"observation": torch.randn(8, 3), "reward": torch.randn(8, 1),
        ...              "done": torch.zeros(8, 1, dtype=torch.bool), "terminated": torch.zeros(8, 1, dtype=torch.bool)}}, [8])
        >>> sorted(k for k in sac.update(batch) if k.startswith("loss"))
        ['loss_actor', 'loss_alpha', 'loss_qvalue']
    """

    groups = {"actor": ("actor_network_params",), "critic": ("qvalue_network_params",)}
    loss_terms = {"actor": ("loss_actor",), "critic": ("loss_qvalue",), "alpha": ("loss_alpha",)}

    def __init__(self, actor, qvalue, *, action_spec=None, gamma: float = 0.99, tau: float = 0.005, lr: float = 3e-4,
                 alpha_init: float = 1.0, target_entropy: str | float = "auto", max_grad_norm: float | None = None,
                 direct: bool = True, no_entropy_key=None):
        loss = SACLoss(actor, qvalue, num_qvalue_nets=2, alpha_init=alpha_init, target_entropy=target_entropy,
                       action_spec=action_spec, loss_function="l2")
        super().__init__(loss, gamma=gamma, tau=tau, lr=lr, max_grad_norm=max_grad_norm, direct=direct)
        self.optimizers["alpha"] = adam([loss.log_alpha], lr=lr)  # the temperature's own
        # SACLoss's forward on the networks directly (ilrl.fast.sac); None: SACLoss itself runs.
        self.direct = DirectSACLoss.build(loss, no_entropy_key=no_entropy_key) if direct else None
        # no_entropy_key: a bool [..., 1] entry true where the next state earns no entropy bonus in
        # the critic's target (DAC's absorbing state: ilrl.envs.transforms). SACLoss has no such option.
        self.no_entropy_key = no_entropy_key
        if no_entropy_key is not None and self.direct is None:
            raise ValueError("no_entropy_key needs SACUpdater's direct path (direct=True, make_actor / "
                             "make_state_action_value networks): torchrl's SACLoss cannot mask the entropy bonus")

    def losses(self, batch: TensorDictBase) -> TensorDictBase:
        """SACLoss's output on ``batch`` (``loss_actor``, ``loss_qvalue``, ``loss_alpha``, ``alpha``,
        ``entropy``), through the direct path when it applies to the batch."""
        self._check_batch(batch)
        if self.direct is not None and self.direct.applies_to(batch):
            return self.direct(batch)
        if self.no_entropy_key is not None:
            raise ValueError("no_entropy_key is set but this batch needs torchrl's SACLoss (priority weights, "
                             "loss masks or multi-step keys), which cannot mask the entropy bonus")
        return self.loss(batch)

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        losses = self.losses(batch)
        return {**self._step(losses, ("critic", "actor", "alpha")), "alpha": losses["alpha"].item()}


class TD3Updater(_OffPolicyUpdater):
    """TD3 (Fujimoto et al. 2018): clipped double-Q, target policy smoothing, delayed actor updates,
    on TorchRL's TD3Loss. The actor is deterministic (exploration noise is added by the collector).
    ``direct`` (default): the target update through :class:`~ilrl.fast.targets.ForeachSoftUpdate`;
    ``False``: ``SoftUpdate.step()`` itself (the same targets, bitwise)."""

    groups = {"actor": ("actor_network_params",), "critic": ("qvalue_network_params",)}
    loss_terms = {"actor": ("loss_actor",), "critic": ("loss_qvalue",)}

    def __init__(self, actor, qvalue, *, action_spec=None, gamma: float = 0.99, tau: float = 0.005, lr: float = 3e-4,
                 policy_noise: float = 0.2, noise_clip: float = 0.5, policy_delay: int = 2,
                 max_grad_norm: float | None = None, direct: bool = True):
        loss = TD3Loss(actor, qvalue, action_spec=action_spec, num_qvalue_nets=2, policy_noise=policy_noise,
                       noise_clip=noise_clip, loss_function="l2")
        super().__init__(loss, gamma=gamma, tau=tau, lr=lr, max_grad_norm=max_grad_norm, direct=direct)
        self.policy_delay = policy_delay
        self.updates = 0

    def state_dict(self) -> dict:
        return {**super().state_dict(), "updates": self.updates}

    def load_state_dict(self, state: Mapping) -> None:
        super().load_state_dict(state)
        self.updates = int(state["updates"])

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        self.updates += 1
        groups = ("critic", "actor") if self.updates % self.policy_delay == 0 else ("critic",)
        self._check_batch(batch)
        losses = self.loss(batch)
        return self._step(losses, groups)
