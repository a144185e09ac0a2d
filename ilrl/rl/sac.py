"""Off-policy actor-critic updates on replay-buffer batches: TorchRL's ``SACLoss`` and ``TD3Loss``
with Polyak target networks. The DAC recipes reuse them with a discriminator reward written into
the sampled batch.

``SACUpdater`` computes SACLoss's terms on the networks' tensors directly where the actor and critic
have the layouts ilrl's factories build (``direct=True``, the default): torchrl 0.14.1's SACLoss
swaps parameters into modules (``to_module``) around every network call, routes each call through
TensorDict dispatch (whose ``TensorDict.from_any`` looks pandas up on ``sys.path`` for every output)
and vmaps the twin critic, which on CPU cost more than the 2x256 networks themselves
(``benchmarks/dac_throughput.py``, BENCHMARKS.md). The direct path evaluates the same formulas, draws
the same random numbers in the same order and leaves parameters, targets and ``state_dict`` in the
SACLoss (tests/rl/test_sac.py checks losses, gradients and updates against ``SACLoss.forward``).
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
from tensordict import TensorDict, TensorDictBase
from torch import nn
from torch.nn import functional as F
from torchrl.objectives import SACLoss, SoftUpdate, TD3Loss
from torchrl.objectives.sac import compute_rsample_log_prob
from torchrl.objectives.value import TD0Estimator

from ilrl.modules.actors import ACTIVATIONS
from ilrl.modules.critics import _StateActionMLP, ignore_action_when_absorbing
from ilrl.modules.direct import (
    direct_network,
    is_unit_tanh_normal,
    parameter_module,
    unit_tanh_normal_rsample,
)
from ilrl.objectives.training import adam, optimizer_step

_ELEMENTWISE = tuple(ACTIVATIONS.values())  # parameter-free layers the stacked critic applies as they are


class _OffPolicyUpdater:
    """Shared bookkeeping: one optimizer per loss group, target update after each step."""

    groups: dict[str, tuple[str, ...]]

    def __init__(self, loss, *, gamma: float, tau: float, lr: float, max_grad_norm: float | None):
        self.loss = loss
        self.loss.make_value_estimator(gamma=gamma)
        self.target = SoftUpdate(self.loss, tau=tau)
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

    def _target_step(self) -> None:
        """``SoftUpdate.step()``'s Polyak update, target ← target + (1 - eps)(source - target), as one
        ``torch._foreach_lerp_`` over cached leaves (SoftUpdate walks TensorDicts for the same lerp)."""
        pairs = self.__dict__.get("_target_pairs")
        if pairs is None or pairs[0][0] is not self._first_target():
            pairs = self.__dict__["_target_pairs"] = self._collect_target_pairs()
        if pairs is None:  # lazy parameters still uninitialised, or an unexpected layout
            self.target.step()
            return
        with torch.no_grad():
            torch._foreach_lerp_(pairs[0], pairs[1], 1 - self.target.eps)

    def _first_target(self) -> torch.Tensor | None:
        params = self.loss._modules.get(self.target._target_names[0])
        if params is None:
            return None
        return params.get(next(iter(params.keys(True, True))))

    def _collect_target_pairs(self) -> tuple[list[torch.Tensor], list[torch.Tensor]] | None:
        targets, sources = [], []
        for target_name, source_name in zip(self.target._target_names, self.target._source_names):
            target_params = self.loss._modules.get(target_name)
            if target_params is None or getattr(target_params, "uninitialized_keys", None):
                return None
            source_params = getattr(self.loss, source_name)
            for key in target_params.keys(True, True):
                target, source = target_params.get(key), source_params.get(key)
                if target.requires_grad or target.shape != source.shape:
                    return None
                targets.append(target)
                sources.append(source)
        return (targets, sources) if targets else None


class SACUpdater(_OffPolicyUpdater):
    """Soft actor-critic (Haarnoja et al. 2018) with a learned temperature, on TorchRL's SACLoss.

    Example:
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
        super().__init__(loss, gamma=gamma, tau=tau, lr=lr, max_grad_norm=max_grad_norm)
        self.optimizers["alpha"] = adam([loss.log_alpha], lr=lr)  # the temperature's own
        # SACLoss's forward on the networks directly (module notes); None: SACLoss itself runs.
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
        if self.direct is not None and self.direct.applies_to(batch):
            return self.direct(batch)
        if self.no_entropy_key is not None:
            raise ValueError("no_entropy_key is set but this batch needs torchrl's SACLoss (priority weights, "
                             "loss masks or multi-step keys), which cannot mask the entropy bonus")
        return self.loss(batch)

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        losses = self.losses(batch)
        return {**self._step(losses, ("critic", "actor", "alpha")), "alpha": losses["alpha"].item()}


class DirectSACLoss:
    """torchrl 0.14.1 ``SACLoss.forward`` (version 2: twin Q, no value network; TD(0) targets, l2
    critic loss, mean reduction) computed on the networks' tensors, for the layouts ilrl's factories
    build: a ``make_actor`` actor (a plain parameter ``TensorDictModule`` + its distribution) and a
    ``make_state_action_value`` critic (``cat(s, a)`` into an MLP of ``Linear`` and activation
    layers), each of whose stacked parameter sets is applied by ``F.linear``.

    Same terms as SACLoss, in the same order (the target's next action is drawn before the actor's),
    so equal losses and gradients up to float rounding; it also writes SACLoss's ``td_error``
    priority into the batch. ``build`` returns ``None`` for any other configuration, and
    ``applies_to`` is false for batches SACLoss would treat specially (priority weights, loss masks,
    multi-step ``steps_to_next_obs``): :class:`SACUpdater` then runs SACLoss itself."""

    def __init__(self, loss: SACLoss, params_network: nn.Module, critic_layers: list[nn.Module],
                 no_entropy_key=None):
        self.loss = loss
        self.no_entropy_key = no_entropy_key
        actor = loss.actor_network
        self.params_module = parameter_module(actor)
        self.params_network = params_network
        self.dist_module = actor.module[1]
        self.critic_layers = critic_layers
        self.absorbing_critic = loss.qvalue_network.module.absorbing
        self.unit_tanh_normal = is_unit_tanh_normal(self.dist_module)
        self.critic_in_keys = list(loss.qvalue_network.in_keys)
        keys = loss.tensor_keys
        estimator_keys = loss.value_estimator.tensor_keys
        self.reward_key = ("next", estimator_keys.reward)
        self.done_key = ("next", estimator_keys.done)
        self.terminated_key = ("next", estimator_keys.terminated)
        self.priority_key = keys.priority
        self.special_keys = [estimator_keys.steps_to_next_obs, *loss._loss_mask_keys()]
        if loss.use_prioritized_weights in (True, "auto"):
            self.special_keys.append(keys.priority_weight)
        self._leaves: dict[str, tuple] = {}

    @classmethod
    def build(cls, loss: SACLoss, no_entropy_key=None) -> DirectSACLoss | None:
        """The direct path for ``loss``, or ``None`` where it does not reproduce SACLoss exactly."""
        estimator = loss.value_estimator
        if (
            type(loss) is not SACLoss
            or loss._version != 2
            or loss.reduction != "mean"
            or loss.loss_function != "l2"
            or loss.skip_done_states
            or loss.target_entropy is None
            or type(estimator) is not TD0Estimator
            or estimator.average_rewards
            or getattr(loss.target_qvalue_network_params, "uninitialized_keys", None)
        ):
            return None
        actor = loss.actor_network
        params_module = parameter_module(actor)
        params_network = direct_network(params_module) if params_module is not None else None
        if params_network is None:
            return None
        dist_module = actor.module[1]
        if list(getattr(dist_module, "in_keys", [])) != list(params_module.out_keys) or not hasattr(
            dist_module, "dist_keys"
        ):
            return None
        # The actor must compute with SACLoss's own actor parameters (no target or copied actor).
        functional = list(loss.actor_network_params.values(True, True))
        own = list(params_module.parameters())
        if len(functional) != len(own) or any(a is not b for a, b in zip(functional, own)):
            return None
        critic = loss.qvalue_network
        keys = loss.tensor_keys
        if (
            not isinstance(critic.module, _StateActionMLP)
            or list(critic.out_keys) != [keys.state_action_value]
            or len(critic.in_keys) != 2
            or critic.in_keys[1] != keys.action
            or critic._forward_hooks
            or critic._forward_pre_hooks
            or critic.module._forward_hooks
            or critic.module._forward_pre_hooks
        ):
            return None
        layers = list(critic.module.net.children()) if isinstance(critic.module.net, nn.Sequential) else None
        if not layers or not all(type(layer) is nn.Linear or type(layer) in _ELEMENTWISE for layer in layers):
            return None
        expected = {("module", "net", str(i), name) for i, layer in enumerate(layers) if type(layer) is nn.Linear
                    for name in ("weight", "bias")}
        for params in (loss.qvalue_network_params, loss.target_qvalue_network_params):
            if set(params.keys(True, True)) != expected:  # Linear layers without bias, buffers, ...
                return None
        return cls(loss, params_network, layers, no_entropy_key=no_entropy_key)

    def applies_to(self, batch: TensorDictBase) -> bool:
        estimator = self.loss.value_estimator  # (a value estimator set after build: SACLoss's own path)
        if type(estimator) is not TD0Estimator or estimator.average_rewards:
            return False
        return all(batch.get(key, None) is None for key in self.special_keys)

    # -- networks ---------------------------------------------------------------------------------

    def _critic_leaves(self, name: str) -> list[tuple[torch.Tensor, torch.Tensor] | None]:
        """Per layer, the stacked (weight, bias) of the critic parameters ``name`` (None for an activation)."""
        params = getattr(self.loss, name) if name == "qvalue_network_params" else self.loss._modules[name]
        cached = self._leaves.get(name)
        first = ("module", "net", "0", "weight")
        if cached is None or cached[0] is not params.get(first):
            layers = [
                (params.get(("module", "net", str(i), "weight")), params.get(("module", "net", str(i), "bias")))
                if type(layer) is nn.Linear else None
                for i, layer in enumerate(self.critic_layers)
            ]
            cached = self._leaves[name] = (params.get(first), layers)
        return cached[1]

    def _critic(self, name: str, observation: torch.Tensor, action: torch.Tensor, detach: bool = False):
        """Q-values [n_nets, B, 1] of the stacked critics (SACLoss's vmapped output), each net's
        layers applied by ``F.linear`` on its slice of the stacked parameters. (One ``baddbmm`` per
        layer for all nets was 3% slower over a SAC update on this CPU: its bias gradient is a
        strided sum over the batch, BENCHMARKS.md, DAC.)"""
        if self.absorbing_critic:
            action = ignore_action_when_absorbing(observation, action)
        x0 = torch.cat([observation, action], -1)
        per_net = []
        for leaf in self._critic_leaves(name):
            if leaf is not None:
                weight, bias = (t.detach() for t in leaf) if detach else leaf
                leaf = list(zip(weight.unbind(0), bias.unbind(0)))
            per_net.append(leaf)
        n = len(next(leaf for leaf in per_net if leaf is not None))
        outputs = []
        for k in range(n):
            x = x0
            for layer, leaf in zip(self.critic_layers, per_net):
                x = layer(x) if leaf is None else F.linear(x, *leaf[k])
            outputs.append(x)
        return torch.stack(outputs)

    def _sample(self, tensordict: TensorDictBase) -> tuple[torch.Tensor, torch.Tensor]:
        """A reparameterised action and its log-probability from the actor's distribution."""
        outputs = self.params_network(*(tensordict.get(key) for key in self.params_module.in_keys))
        if not isinstance(outputs, tuple):
            outputs = (outputs,)
        by_key = dict(zip(self.params_module.out_keys, outputs))
        dist_module = self.dist_module
        kwargs = {}
        for dist_key, key in zip(dist_module.dist_keys, dist_module.in_keys):
            kwargs[dist_key[-1] if isinstance(dist_key, tuple) else dist_key] = by_key[key]
        if self.unit_tanh_normal:
            return unit_tanh_normal_rsample(kwargs["loc"], kwargs["scale"])
        dist = dist_module.distribution_class(**kwargs, **dict(dist_module.distribution_kwargs))
        return compute_rsample_log_prob(dist)

    # -- the loss ---------------------------------------------------------------------------------

    def __call__(self, tensordict: TensorDictBase) -> TensorDictBase:
        loss = self.loss
        observation_key, action_key = self.critic_in_keys
        alpha = loss._alpha
        # Critic target (SACLoss._compute_target_v2 with TD0Estimator.value_estimate).
        with torch.no_grad():
            next_td = tensordict.get("next")
            next_action, next_log_prob = self._sample(next_td)
            next_q = self._critic("target_qvalue_network_params", next_td.get(observation_key), next_action)
            if next_q.shape[-len(next_log_prob.shape):] != next_log_prob.shape:
                next_log_prob = next_log_prob.unsqueeze(-1)
            entropy_bonus = -alpha * next_log_prob
            if self.no_entropy_key is not None:
                no_bonus = tensordict.get(self.no_entropy_key, None)
                if no_bonus is None:
                    raise KeyError(f"no_entropy_key {self.no_entropy_key!r} is missing from the batch "
                                   f"(AbsorbingStateTransform.absorb writes it)")
                entropy_bonus = entropy_bonus.masked_fill(no_bonus.reshape(entropy_bonus.shape), 0.0)
            next_value = (next_q + entropy_bonus).min(0)[0]
            reward = tensordict.get(self.reward_key)
            done = tensordict.get(self.done_key)
            terminated = tensordict.get(self.terminated_key, default=done)
            if not (next_value.shape == reward.shape == terminated.shape):
                return loss(tensordict)  # SACLoss raises its own shape error
            estimator = loss.value_estimator
            if estimator.gamma.device != reward.device:
                estimator.gamma = estimator.gamma.to(reward.device)
            target = (reward + estimator.gamma * (~terminated).int() * next_value).squeeze(-1)
        observation = tensordict.get(observation_key)
        predicted = self._critic("qvalue_network_params", observation, tensordict.get(action_key)).squeeze(-1)
        td_error = (predicted - target).abs()
        loss_qvalue = F.mse_loss(predicted, target.expand_as(predicted), reduction="none").sum(0).mean()
        # Actor: the critics read detached parameters, so this term trains the actor only.
        action, log_prob = self._sample(tensordict)
        q_new = self._critic("qvalue_network_params", observation, action, detach=True).min(0)[0].squeeze(-1)
        if log_prob.shape != q_new.shape:
            raise RuntimeError(f"Losses shape mismatch: {log_prob.shape} and {q_new.shape}")
        loss_actor = (alpha * log_prob - q_new).mean()
        log_prob = log_prob.detach()
        loss_alpha = loss._alpha_loss(log_prob=log_prob).mean()
        tensordict.set(self.priority_key, td_error.detach().max(0)[0])
        return TensorDict(
            {"loss_actor": loss_actor, "loss_qvalue": loss_qvalue, "loss_alpha": loss_alpha, "alpha": alpha,
             "entropy": -log_prob.mean()},
            batch_size=[],
        )


class TD3Updater(_OffPolicyUpdater):
    """TD3 (Fujimoto et al. 2018): clipped double-Q, target policy smoothing, delayed actor updates,
    on TorchRL's TD3Loss. The actor is deterministic (exploration noise is added by the collector)."""

    groups = {"actor": ("actor_network_params",), "critic": ("qvalue_network_params",)}
    loss_terms = {"actor": ("loss_actor",), "critic": ("loss_qvalue",)}

    def __init__(self, actor, qvalue, *, action_spec=None, gamma: float = 0.99, tau: float = 0.005, lr: float = 3e-4,
                 policy_noise: float = 0.2, noise_clip: float = 0.5, policy_delay: int = 2,
                 max_grad_norm: float | None = None):
        loss = TD3Loss(actor, qvalue, action_spec=action_spec, num_qvalue_nets=2, policy_noise=policy_noise,
                       noise_clip=noise_clip, loss_function="l2")
        super().__init__(loss, gamma=gamma, tau=tau, lr=lr, max_grad_norm=max_grad_norm)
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
        losses = self.loss(batch)
        return self._step(losses, groups)
