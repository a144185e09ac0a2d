"""torchrl 0.14.1's ``SACLoss.forward`` on the networks' tensors (:class:`DirectSACLoss`), what
``SACUpdater`` runs by default. The stock path is ``SACUpdater(direct=False)``: ``SACLoss`` itself.
``tests/fast/test_sac_direct.py`` checks losses, gradients, priorities and updates against
``SACLoss.forward``.

SACLoss swaps parameters into modules (``to_module``) around every network call, routes each call
through TensorDict dispatch (whose ``TensorDict.from_any`` looks pandas up on ``sys.path`` for
every output) and vmaps the twin critic, which on a CPU cost more than 2x256 networks themselves
(``benchmarks/dac_throughput.py``, BENCHMARKS.md). The direct path evaluates the same formulas,
draws the same random numbers in the same order and leaves parameters, targets and ``state_dict``
in the SACLoss. It reads private names of torchrl's ``SACLoss`` (``_version``, ``_alpha``,
``_alpha_loss``, ``_loss_mask_keys``, ``_modules``), which is why it lives here.
"""

from __future__ import annotations

import torch
from tensordict import TensorDict, TensorDictBase
from torch import nn
from torch.nn import functional as F
from torchrl.objectives import SACLoss
from torchrl.objectives.sac import compute_rsample_log_prob
from torchrl.objectives.value import TD0Estimator

from ilrl.fast.direct import (
    direct_network,
    is_unit_tanh_normal,
    module_outputs,
    parameter_module,
    unit_tanh_normal_rsample,
)
from ilrl.modules.actors import ACTIVATIONS
from ilrl.modules.critics import _StateActionMLP, ignore_action_when_absorbing

_ELEMENTWISE = tuple(ACTIVATIONS.values())  # parameter-free layers the stacked critic applies as they are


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
    multi-step ``steps_to_next_obs``): :class:`~ilrl.rl.sac.SACUpdater` then runs SACLoss itself."""

    def __init__(self, loss: SACLoss, critic_layers: list[nn.Module], no_entropy_key=None):
        self.loss = loss
        self.no_entropy_key = no_entropy_key
        actor = loss.actor_network
        self.params_module = parameter_module(actor)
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
        return cls(loss, layers, no_entropy_key=no_entropy_key)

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
        layer for all nets was slower over a SAC update: its bias gradient is a strided sum over the
        batch, BENCHMARKS.md, DAC.)"""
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
        by_key = module_outputs(self.params_module, tensordict)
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
            terminated = tensordict.get(self.terminated_key)  # SACUpdater checks it is there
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
