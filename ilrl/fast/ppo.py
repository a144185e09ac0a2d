"""torchrl 0.14.1's ``ClipPPOLoss.forward`` on the networks' tensors (:class:`DirectPPOLoss`), what
``PPOUpdater`` runs per minibatch by default. The stock path is ``PPOUpdater(direct=False)``:
``ClipPPOLoss`` itself on every minibatch. ``tests/fast/test_ppo_direct.py`` checks losses,
gradients and updates against ``ClipPPOLoss.forward``.

Per minibatch, ClipPPOLoss swaps parameters into the modules (``to_module``), routes each network
call through TensorDict dispatch (whose ``TensorDict.from_any`` looks pandas up on ``sys.path`` for
every output), builds distribution objects (validating their arguments) and output TensorDicts,
which on a CPU cost more than small networks such as 64x64 MLPs (``benchmarks/ppo_throughput.py``,
BENCHMARKS.md). The direct path evaluates the same formulas with the same ops, draws the same
random numbers and leaves parameters, optimizer and ``state_dict`` in the ClipPPOLoss. It reads
private names of torchrl's ``ClipPPOLoss`` (``_clip_bounds``, ``_has_critic``,
``_entropy_coeff_map``, ``_loss_mask_keys``) and torchrl's ``_standardize``, which is why it lives here.
"""

from __future__ import annotations

from collections.abc import Mapping

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import ProbabilisticTensorDictModule, TensorDictModuleBase
from torch import nn
from torch.nn import functional as F
from torchrl._utils import _standardize
from torchrl.modules import ValueOperator
from torchrl.objectives import ClipPPOLoss
from torchrl.objectives.utils import distance_loss

from ilrl.distributions import tanh_log_abs_det_jacobian
from ilrl.fast.direct import (
    _LOG_SQRT_2PI,
    direct_network,
    is_unit_tanh_normal,
    parameter_module,
    safe_atanh_forward,
    unit_tanh_normal_rsample_log_prob,
)


def _unit_tanh_normal_log_prob(action: torch.Tensor, loc: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    """``TanhNormal(loc, scale).log_prob(action)`` (torchrl 0.14.1, box [-1, 1]) written out as torch
    2.13's ``TransformedDistribution.log_prob`` evaluates it through TorchRL's ``SafeTanhTransform``,
    op for op: the pre-image is the safe atanh of the stored action (clamped to ±(1 - float
    resolution) first; the collector's pre-tanh draw is not kept), then the Jacobian term, then
    ``Normal.log_prob`` of the pre-image, each summed over the action dimension."""
    preimage = safe_atanh_forward(action)  # stored actions: DirectPPOLoss hands grad-carrying ones to ClipPPOLoss
    log_prob = 0.0 - tanh_log_abs_det_jacobian(preimage).sum(-1)
    var = scale**2
    log_scale = scale.log()
    return log_prob + (-((preimage - loc) ** 2) / (2 * var) - log_scale - _LOG_SQRT_2PI).sum(-1)


def _critic_network(critic: TensorDictModuleBase, out_key) -> nn.Module | None:
    """The ``nn.Module`` inside a critic that, called on its in_keys' tensors, computes what the
    critic writes under ``out_key``: a plain ``TensorDictModule``
    (:func:`~ilrl.fast.direct.direct_network`) or a ``ValueOperator`` (``make_value``'s; in
    torchrl 0.14.1 it only picks default keys in ``__init__``) without hooks or kwargs; else ``None``."""
    return direct_network(critic, out_key, subclasses=(ValueOperator,))


def _computes_with_own_tensors(functional: TensorDictBase, module: nn.Module) -> bool:
    """Swapping the loss's functional tensors into ``module`` (``to_module``) changes nothing: its
    parameters are the very leaves the optimiser steps (so calling the module sends the gradients
    there) and its buffers share their memory (``TensorDictParams`` holds views of them)."""
    own = {**dict(module.named_parameters()), **dict(module.named_buffers())}
    leaves = {".".join(key) if isinstance(key, tuple) else key: leaf for key, leaf in functional.items(True, True)}
    if leaves.keys() != own.keys():
        return False
    for name, leaf in leaves.items():
        mine = own[name]
        if isinstance(mine, nn.Parameter):
            if leaf is not mine:
                return False
        elif (leaf.data_ptr(), leaf.shape, leaf.stride(), leaf.dtype) != (
                mine.data_ptr(), mine.shape, mine.stride(), mine.dtype):
            return False
    return True


class DirectPPOLoss:
    """torchrl 0.14.1 ``ClipPPOLoss.forward`` computed on the networks' tensors, for the
    configuration :class:`~ilrl.rl.ppo.PPOUpdater` builds (symmetric or asymmetric clipping, a
    scalar entropy coefficient, any critic coefficient and distance, per-minibatch advantage
    standardisation, no value clipping, no proximal/target actor, mean reduction, the advantage
    already in the batch) and the layouts ilrl's factories build: a ``make_actor`` actor (a plain parameter
    ``TensorDictModule`` + a categorical or [-1, 1] tanh-Gaussian distribution; encoders and latent
    codes are inside that network) and a ``make_value`` critic (a ``ValueOperator``).

    Same formulas and ops in the same order as ``ClipPPOLoss.forward`` and the methods it calls
    (``_log_weight``, ``_maybe_normalize_advantage``, ``_get_entropy``, ``loss_critic``,
    ``_weighted_loss_entropy``, ``_reduce_loss``), with the same outputs (``loss_objective``,
    ``clip_fraction``, ``kl_approx``, ``entropy``, ``loss_entropy``, ``loss_critic``,
    ``explained_variance``, ``ESS``, ``max_ratio``, ``mean_ratio``) in the same key order, which
    fixes the order the loss terms are summed in. The tanh-Gaussian's entropy is ClipPPOLoss's
    one-sample estimate from the same ``rsample`` draw, so under the same torch seed the losses and
    gradients are equal (tests/fast/test_ppo_direct.py). It skips the distribution objects and their
    argument validation: a non-finite network output surfaces as a non-finite loss, which
    ``optimizer_step`` reports, where ClipPPOLoss would raise while building the distribution.

    ``build`` returns ``None`` for any other configuration or layout, ``applies_to`` is false for
    batches ClipPPOLoss treats specially (no advantage yet, loss masks):
    :class:`~ilrl.rl.ppo.PPOUpdater` then runs ClipPPOLoss itself; so does :meth:`__call__` for
    unexpected shapes, before drawing anything."""

    def __init__(self, loss: ClipPPOLoss, actor_network: nn.Module, critic_network: nn.Module | None):
        self.loss = loss
        params_module = parameter_module(loss.actor_network)
        dist_module = loss.actor_network.module[1]
        self.actor_network = actor_network
        self.actor_in_keys = list(params_module.in_keys)
        self.categorical = dist_module.distribution_class is torch.distributions.Categorical
        # Where each distribution argument is among the parameter network's outputs.
        out_keys = list(params_module.out_keys)
        self.param_index = {
            (dist_key[-1] if isinstance(dist_key, tuple) else dist_key): out_keys.index(in_key)
            for dist_key, in_key in zip(dist_module.dist_keys, dist_module.in_keys)
        }
        self.critic_network = critic_network
        self.critic_in_keys = list(loss.critic_network.in_keys) if critic_network is not None else []
        keys = loss.tensor_keys
        self.advantage_key, self.value_target_key = keys.advantage, keys.value_target
        self.action_key, self.log_prob_key = keys.action, keys.sample_log_prob
        in_keys = [*self.actor_in_keys, *self.critic_in_keys, self.action_key, self.log_prob_key,
                   self.advantage_key, *([self.value_target_key] if critic_network is not None else [])]
        self.in_keys = list(dict.fromkeys(in_keys))  # what __call__ reads from a batch

    @classmethod
    def build(cls, loss: ClipPPOLoss) -> DirectPPOLoss | None:
        """The direct path for ``loss``, or ``None`` where it does not reproduce ClipPPOLoss exactly."""
        if (
            type(loss) is not ClipPPOLoss
            or not loss.functional
            or loss.delay_actor
            or loss.separate_losses
            or loss.clip_value
            or loss.max_importance_ratio is not None
            or loss.advantage_norm is not None
            or tuple(loss.normalize_advantage_exclude_dims)
            or loss._entropy_coeff_map is not None
            or loss.reduction != "mean"
        ):
            return None
        keys = loss.tensor_keys
        if not all(isinstance(key, (str, tuple)) for key in (keys.action, keys.sample_log_prob)):
            return None  # several action heads: a composite distribution
        actor = loss.actor_network
        params_module = parameter_module(actor)
        actor_network = direct_network(params_module) if params_module is not None else None
        if actor_network is None or getattr(actor, "return_composite", False):
            return None
        dist_module = actor.module[1]
        if list(getattr(dist_module, "in_keys", [])) != list(params_module.out_keys) or not hasattr(
            dist_module, "dist_keys"
        ):
            return None
        categorical = (
            dist_module.distribution_class is torch.distributions.Categorical
            and list(dist_module.dist_keys) == ["logits"]
            and not dict(dist_module.distribution_kwargs)
        )
        if not categorical and not is_unit_tanh_normal(dist_module):
            return None
        if not categorical and loss.entropy_bonus and loss.samples_mc_entropy != 1:
            return None
        if type(dist_module).get_dist is not ProbabilisticTensorDictModule.get_dist:
            return None  # the distribution is built some other way
        if not _computes_with_own_tensors(loss.actor_network_params, actor):
            return None
        critic_network = None
        if loss._has_critic:
            critic_network = _critic_network(loss.critic_network, keys.value)
            if critic_network is None or not _computes_with_own_tensors(loss.critic_network_params,
                                                                        loss.critic_network):
                return None
        return cls(loss, actor_network, critic_network)

    def applies_to(self, batch: TensorDictBase) -> bool:
        loss = self.loss
        if batch.get(self.advantage_key, None) is None:
            return False  # ClipPPOLoss would run its value estimator first
        if self.critic_network is not None and batch.get(self.value_target_key, None) is None:
            return False  # ClipPPOLoss raises its KeyError
        # Masks change the advantage standardisation ("shifted_valid") and every loss reduction.
        return all(batch.get(key, None) is None for key in loss._loss_mask_keys())

    def __call__(self, tensordict: TensorDictBase, diagnostics: bool = True) -> TensorDictBase:
        """ClipPPOLoss's output; ``diagnostics=False``: the three loss terms alone (the same values
        and gradients, in the same order)."""
        if not self.takes_shapes(tensordict):
            return self.loss(tensordict)  # ClipPPOLoss broadcasts these shapes or raises its own error
        out = self.terms({key: tensordict.get(key) for key in self.in_keys}, diagnostics)
        return self.loss(tensordict) if out is None else TensorDict(out, batch_size=[])

    def takes_shapes(self, tensordict: TensorDictBase) -> bool:
        """The stored advantage, log-probability and action have the shapes and no-grad state that
        :meth:`terms` computes ClipPPOLoss's terms for."""
        advantage = tensordict.get(self.advantage_key)
        prev_log_prob = tensordict.get(self.log_prob_key)
        return (advantage.shape == (*prev_log_prob.shape, 1) and not prev_log_prob.requires_grad
                and not tensordict.get(self.action_key).requires_grad)

    def terms(self, batch: Mapping, diagnostics: bool = True, entropy_noise: torch.Tensor | None = None,
              fallback: bool = True) -> dict[str, torch.Tensor] | None:
        """ClipPPOLoss's output entries on ``batch`` (``{in_key: tensor}``, :meth:`takes_shapes`
        true), or ``None`` where ClipPPOLoss must run instead (nothing has been drawn then).
        ``entropy_noise``: the tanh-Gaussian entropy estimate's standard normal draw, made by the
        caller (:class:`~ilrl.fast.compiled.CompiledPPOStep` draws it outside the compiled function); by default drawn
        here, where ClipPPOLoss draws it. ``fallback=False`` (inside a compiled function, where a
        data-dependent branch would break the graph): a categorical's non-finite entropy is kept, so
        ``loss_entropy`` is non-finite and ``check_finite`` stops the run, instead of ClipPPOLoss
        estimating it by sampling."""
        loss = self.loss
        advantage = batch[self.advantage_key]
        prev_log_prob = batch[self.log_prob_key]
        action = batch[self.action_key]
        if loss.normalize_advantage and advantage.numel() > 1:  # _maybe_normalize_advantage, unmasked
            advantage = _standardize(advantage)

        # _log_weight: the current policy's log-probability of the stored action.
        params = self.actor_network(*(batch[key] for key in self.actor_in_keys))
        if not isinstance(params, tuple):
            params = (params,)
        if self.categorical:
            logits = params[self.param_index["logits"]]
            # Categorical(logits=...) normalises the logits; log_prob gathers the action's.
            normalized = logits - logits.logsumexp(dim=-1, keepdim=True)
            log_prob = normalized.gather(-1, action.long().unsqueeze(-1)).squeeze(-1)
        else:
            loc, scale = params[self.param_index["loc"]], params[self.param_index["scale"]]
            log_prob = _unit_tanh_normal_log_prob(action, loc, scale)
        if log_prob.shape != prev_log_prob.shape:
            return None
        log_weight = (log_prob - prev_log_prob).unsqueeze(-1)
        gain1 = log_weight.exp() * advantage
        log_weight_clip = log_weight.clamp(*loss._clip_bounds)
        gain2 = log_weight_clip.exp() * advantage
        # stack + min(dim), not torch.minimum: on ties they route the gradient differently
        gain = torch.stack([gain1, gain2], -1).min(dim=-1).values
        out = {"loss_objective": -gain}
        if diagnostics:
            with torch.no_grad():
                lw = log_weight.squeeze(-1)
                ess = (2 * lw.logsumexp(0) - (2 * lw).logsumexp(0)).exp()
            out["clip_fraction"] = (log_weight_clip != log_weight).to(log_weight.dtype).mean()
            out["kl_approx"] = (prev_log_prob - log_prob).unsqueeze(-1).detach().mean()

        if loss.entropy_bonus:
            if self.categorical:
                # Categorical.entropy(), with its clamp of the normalised logits
                clamped = torch.clamp(normalized, min=torch.finfo(normalized.dtype).min)
                entropy = -(clamped * F.softmax(normalized, dim=-1)).sum(-1)
                if fallback and not entropy.isfinite().all():
                    # ClipPPOLoss then estimates it by sampling; nothing has been drawn here yet.
                    return None
            else:
                # A TanhNormal has no closed-form entropy: ClipPPOLoss estimates it as -log p of
                # one reparameterised draw (samples_mc_entropy = 1), the same draw as this one.
                entropy = -unit_tanh_normal_rsample_log_prob(loc, scale, entropy_noise)
            entropy = entropy.unsqueeze(-1)
            if diagnostics:
                out["entropy"] = entropy.detach().mean()
            out["loss_entropy"] = -loss.entropy_coeff * entropy

        if self.critic_network is not None:
            target_return = batch[self.value_target_key]
            state_value = self.critic_network(*(batch[key] for key in self.critic_in_keys))
            if isinstance(state_value, tuple):
                (state_value,) = state_value
            loss_value = distance_loss(target_return, state_value, loss_function=loss.loss_critic_type)
            out["loss_critic"] = loss.critic_coeff * loss_value
            if diagnostics and loss.log_explained_variance:
                with torch.no_grad():
                    target, predicted = target_return.detach(), state_value.detach()
                    eps = torch.finfo(target.dtype).eps
                    resid = torch.var(target - predicted, correction=0, dim=0)
                    total = torch.var(target, correction=0, dim=0)
                    out["explained_variance"] = 1.0 - resid / (total + eps)

        if diagnostics:
            out["ESS"] = ess / log_weight.shape[0]
            with torch.no_grad():
                ratio = log_weight.exp()
                out["max_ratio"] = ratio.max()
                out["mean_ratio"] = ratio.mean()
        for name in ("loss_objective", "loss_entropy", "loss_critic"):  # _reduce_loss, unmasked
            if name in out:
                out[name] = out[name].mean().squeeze(-1)
        return out
