"""PPO's update on a collected batch: TorchRL's ``ClipPPOLoss`` and ``GAE``, epochs of shuffled
minibatches. The GAIL/AIRL/InfoGAIL recipes reuse it with a learned reward in ``("next", "reward")``.

``PPOUpdater`` computes ClipPPOLoss's terms on the networks' tensors directly where the actor and
critic have the layouts ilrl's factories build (``direct=True``, the default): per minibatch,
torchrl 0.14.1's ClipPPOLoss swaps parameters into the modules (``to_module``), routes each network
call through TensorDict dispatch (whose ``TensorDict.from_any`` looks pandas up on ``sys.path`` for
every output), builds distribution objects (validating their arguments) and output TensorDicts,
which on CPU cost more than the 64x64 networks (``benchmarks/ppo_throughput.py``, BENCHMARKS.md).
The direct path (:class:`DirectPPOLoss`) evaluates the same formulas with the same ops, draws the
same random numbers and leaves parameters, optimizer and ``state_dict`` in the ClipPPOLoss
(tests/rl/test_ppo_direct.py checks losses, gradients and updates against ``ClipPPOLoss.forward``).
"""

from __future__ import annotations

import warnings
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
from torchrl.objectives.value import GAE

from ilrl.data.rows import gather_rows
from ilrl.modules.direct import (
    _LOG_SQRT_2PI,
    direct_network,
    is_unit_tanh_normal,
    parameter_module,
    safe_atanh_forward,
    unit_tanh_normal_rsample_log_prob,
)
from ilrl.modules.distributions import tanh_log_abs_det_jacobian
from ilrl.objectives.training import adam, optimizer_step
from ilrl.rl.ppo_compiled import CompiledPPOStep


class PPOUpdater:
    """Clipped-surrogate PPO (Schulman et al. 2017) on [B, T] batches from a TorchRL collector.

    GAE bootstraps through truncation and stops at termination (TorchRL's ``terminated`` key), so
    a time limit is never mistaken for a terminal state. ``direct`` (default): minibatch losses go
    through :class:`DirectPPOLoss` wherever it reproduces ClipPPOLoss (module notes); ``False``
    always runs ClipPPOLoss. Both train the same parameters, held by ``self.loss``.

    ``compile``: each minibatch step (the direct loss, its gradient, clipping and Adam's update on
    the optimizer's own state) runs as one ``torch.compile``'d function
    (:class:`~ilrl.rl.ppo_compiled.CompiledPPOStep`): the same update up to floating-point rounding,
    3.5-3.9x faster on this CPU at 64x64 networks and minibatches of 64 (BENCHMARKS.md, GAIL-PPO
    throughput, session 12), after 10-40 s of compilation on the first update.

    ``diagnostics``: on which minibatches the direct path computes ClipPPOLoss's diagnostics
    (``clip_fraction``, ``kl_approx``, ``entropy``, ``explained_variance``, ``ESS``, ``max_ratio``,
    ``mean_ratio``): ``"epoch"`` (default) the last of each epoch, ``"minibatch"`` every one, as
    ClipPPOLoss does. They are detached, so training is the same either way; every minibatch's were
    about 6% of an update's time here (BENCHMARKS.md, PPO). ``update`` averages each statistic
    over the minibatches that computed it, and reports how many ``epochs`` it ran.

    ``target_kl``: stop an update early, after the first epoch whose last minibatch's
    ``kl_approx`` (measured before its step) is above it; ``None`` (default) always runs ``epochs``.
    It bounds how far one batch can move the policy, the usual early stop of PPO implementations
    (recipes/rilco/README.md measures it against the fall after a BC warm start).

    Example:
        >>> import torch
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.modules import make_actor, make_value
        >>> env = DoorsEnv(batch_size=4)
        >>> ppo = PPOUpdater(make_actor(225, env.action_spec_unbatched), make_value(225), minibatch_size=32)
        >>> with torch.no_grad():
        ...     batch = env.rollout(16, ppo.actor)
        >>> stats = ppo.update(batch)
        >>> sorted(k for k in stats if k.startswith("loss"))
        ['loss_critic', 'loss_entropy', 'loss_objective']
    """

    def __init__(
        self,
        actor,
        critic,
        *,
        gamma: float = 0.99,
        lmbda: float = 0.95,
        clip_epsilon: float = 0.2,
        entropy_coeff: float = 0.01,
        critic_coeff: float = 0.5,
        normalize_advantage: bool = True,
        epochs: int = 4,
        minibatch_size: int = 256,
        lr: float = 3e-4,
        max_grad_norm: float | None = 0.5,
        anneal_lr: bool = False,
        total_updates: int | None = None,
        direct: bool = True,
        diagnostics: str = "epoch",
        compile: bool = False,
        target_kl: float | None = None,
    ):
        if diagnostics not in ("epoch", "minibatch"):
            raise ValueError(f"diagnostics must be 'epoch' or 'minibatch', got {diagnostics!r}")
        if target_kl is not None and not target_kl > 0:
            raise ValueError(f"target_kl must be a positive number or None, got {target_kl!r}")
        self.target_kl = target_kl
        self.diagnostics = diagnostics
        self.actor = actor
        self.critic = critic
        self.loss = ClipPPOLoss(
            actor,
            critic,
            clip_epsilon=clip_epsilon,
            entropy_coeff=entropy_coeff,
            critic_coeff=critic_coeff,
            loss_critic_type="smooth_l1",
            normalize_advantage=normalize_advantage,
        )
        # ClipPPOLoss's forward on the networks directly (module notes); None: ClipPPOLoss itself runs.
        self.direct = DirectPPOLoss.build(self.loss) if direct else None
        if compile and self.direct is None:
            raise ValueError("compile=True compiles the direct path, which this actor/critic/setting does not "
                             "take (direct=False, or a layout DirectPPOLoss does not reproduce)")
        self.advantage = GAE(gamma=gamma, lmbda=lmbda, value_network=critic, average_gae=False)
        self.optimizer = adam(self.loss.parameters(), lr=lr)
        # anneal_lr: lr falls linearly to 0 over the run's total_updates update() calls (PPO's usual
        # schedule), so that the last policy is not one of the oscillations of adversarial training.
        self.scheduler = None
        if anneal_lr:
            if not total_updates:
                raise ValueError("anneal_lr needs total_updates (the number of update() calls of the run)")
            self.scheduler = torch.optim.lr_scheduler.LambdaLR(
                self.optimizer, lambda done: max(0.0, 1.0 - done / total_updates))
        self.epochs = epochs
        self.minibatch_size = minibatch_size
        self.max_grad_norm = max_grad_norm
        self.compiled = CompiledPPOStep(self.direct, self.optimizer, max_grad_norm) if compile else None

    @classmethod
    def from_config(cls, actor, critic, config: Mapping, *, total_updates: int | None = None) -> PPOUpdater:
        return cls(actor, critic, total_updates=total_updates, **dict(config))

    def state_dict(self) -> dict:
        state = {"loss": self.loss.state_dict(), "optimizer": self.optimizer.state_dict()}
        if self.scheduler is not None:
            state["scheduler"] = self.scheduler.state_dict()
        return state

    def load_state_dict(self, state: Mapping) -> None:
        self.loss.load_state_dict(state["loss"])
        self.optimizer.load_state_dict(state["optimizer"])
        if self.scheduler is not None:
            self.scheduler.load_state_dict(state["scheduler"])

    def losses(self, batch: TensorDictBase, diagnostics: bool = True) -> TensorDictBase:
        """ClipPPOLoss's output on a minibatch (``loss_objective``, ``loss_entropy``,
        ``loss_critic`` and, unless ``diagnostics`` is false on the direct path, its diagnostics),
        through the direct path when it applies to the batch."""
        if self.direct is not None and self.direct.applies_to(batch):
            return self.direct(batch, diagnostics=diagnostics)
        return self.loss(batch)

    def update(self, batch: TensorDictBase, critic_only: bool = False) -> dict[str, float]:
        """GAE on the [B, T] batch, then ``epochs`` passes of shuffled minibatches; mean stats.
        ``critic_only``: step on ``loss_critic`` alone, the policy untouched (a critic warm-up: after a
        BC warm start the value net is still random, and its first advantages would push the cloned
        policy off the demonstrations before the critic has fitted the imitation reward)."""
        with torch.no_grad():
            self.advantage(batch)
        flat = batch.reshape(-1)
        tensors = None  # the compiled step's inputs
        if self.direct is not None and self.direct.applies_to(flat):
            # The direct path reads a few entries: each minibatch then indexes those alone.
            flat = flat.select(*self.direct.in_keys, strict=False)
            if self.compiled is not None and self.direct.takes_shapes(flat):
                tensors = {key: flat.get(key) for key in self.direct.in_keys}
        totals: dict[str, float] = {}
        counts: dict[str, int] = {}
        starts = range(0, flat.shape[0], self.minibatch_size)
        epochs_run, kl_approx = 0, 0.0
        for _ in range(self.epochs):
            if self.target_kl is not None and epochs_run and kl_approx > self.target_kl:
                break
            epochs_run += 1
            order = torch.randperm(flat.shape[0])
            for start in starts:
                diagnostics = self.diagnostics == "minibatch" or start == starts[-1]
                rows = order[start : start + self.minibatch_size]
                if tensors is not None:
                    minibatch = {key: value.index_select(0, rows) for key, value in tensors.items()}
                    stats = self.compiled(minibatch, diagnostics, critic_only)
                else:
                    losses = self.losses(gather_rows(flat, rows), diagnostics)
                    if critic_only:
                        losses = losses.exclude("loss_objective", "loss_entropy")
                    stats = optimizer_step(losses, self.optimizer, max_grad_norm=self.max_grad_norm)
                for name, value in stats.items():
                    totals[name] = totals.get(name, 0.0) + value
                    counts[name] = counts.get(name, 0) + 1
            kl_approx = stats.get("kl_approx", 0.0)  # the epoch's last minibatch always has diagnostics
        if self.scheduler is not None:
            with warnings.catch_warnings():
                # the compiled step updates Adam's state without calling optimizer.step(), which the
                # scheduler checks for; the schedule itself is the same
                warnings.filterwarnings("ignore", message=r"Detected call of `lr_scheduler\.step\(\)` before")
                self.scheduler.step()
        return {**{name: value / counts[name] for name, value in totals.items()}, "epochs": epochs_run}


def update_metrics(stats: Mapping[str, float], batch: TensorDictBase | None = None) -> dict[str, float]:
    """What a recipe logs of one :meth:`PPOUpdater.update`: its loss terms under ``loss/``, the rest
    of its statistics (``kl_approx``, ``clip_fraction``, ``explained_variance``, ``entropy``...)
    under ``train/ppo_``, and with ``batch`` (the collected batch) holding the policy's ``scale``,
    its mean as ``train/policy_scale_mean``: how widely the collected actions spread, which after a
    BC warm start is the spread cloned from the demonstrations.

    Example:
        >>> update_metrics({"loss_objective": 0.5, "kl_approx": 0.01})
        {'loss/loss_objective': 0.5, 'train/ppo_kl_approx': 0.01}
    """
    metrics = {f"loss/{k}" if k.startswith("loss") else f"train/ppo_{k}": v for k, v in stats.items()}
    if batch is not None and "scale" in batch.keys():
        metrics["train/policy_scale_mean"] = batch["scale"].mean().item()
    return metrics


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
    (:func:`~ilrl.modules.direct.direct_network`) or a ``ValueOperator`` (``make_value``'s; in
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
    configuration :class:`PPOUpdater` builds (symmetric or asymmetric clipping, a scalar entropy
    coefficient, any critic coefficient and distance, per-minibatch advantage standardisation, no
    value clipping, no proximal/target actor, mean reduction, the advantage already in the batch)
    and the layouts ilrl's factories build: a ``make_actor`` actor (a plain parameter
    ``TensorDictModule`` + a categorical or [-1, 1] tanh-Gaussian distribution; encoders and latent
    codes are inside that network) and a ``make_value`` critic (a ``ValueOperator``).

    Same formulas and ops in the same order as ``ClipPPOLoss.forward`` and the methods it calls
    (``_log_weight``, ``_maybe_normalize_advantage``, ``_get_entropy``, ``loss_critic``,
    ``_weighted_loss_entropy``, ``_reduce_loss``), with the same outputs (``loss_objective``,
    ``clip_fraction``, ``kl_approx``, ``entropy``, ``loss_entropy``, ``loss_critic``,
    ``explained_variance``, ``ESS``, ``max_ratio``, ``mean_ratio``) in the same key order, which
    fixes the order the loss terms are summed in. The tanh-Gaussian's entropy is ClipPPOLoss's
    one-sample estimate from the same ``rsample`` draw, so under the same torch seed the losses and
    gradients are equal (tests/rl/test_ppo_direct.py). It skips the distribution objects and their
    argument validation: a non-finite network output surfaces as a non-finite loss, which
    ``optimizer_step`` reports, where ClipPPOLoss would raise while building the distribution.

    ``build`` returns ``None`` for any other configuration or layout, ``applies_to`` is false for
    batches ClipPPOLoss treats specially (no advantage yet, loss masks): :class:`PPOUpdater` then
    runs ClipPPOLoss itself; so does :meth:`__call__` for unexpected shapes, before drawing anything."""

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
        caller (:class:`CompiledPPOStep` draws it outside the compiled function); by default drawn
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
