"""Calling a TensorDictModule's network directly on tensors, where that gives the same result.

tensordict 0.14's ``TensorDictModule`` passes every output through ``TensorDict.from_any``, which
runs ``importlib.util.find_spec("pandas")`` on each call, a fixed cost that is a sizeable share of a
small network's update (BENCHMARKS.md); the losses and reward transforms skip that round trip on
their hot paths (:func:`module_outputs`, :func:`direct_network`; ``tests/fast/test_direct_calls.py``
compares them with the module's own call). :class:`DirectSampler` does the same for a collector's
policy; its stock path is ``build_collector(..., direct_sampler=False)``, the actor itself
(``tests/fast/test_direct_sampler.py``). These read private attributes of tensordict's modules
(``_kwargs``, the hook dictionaries) and write with ``TensorDict._set_str``, which is why they live here.
"""

from __future__ import annotations

import math

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import InteractionType, NormalParamExtractor, TensorDictModule, TensorDictModuleBase
from tensordict.nn.probabilistic import interaction_type
from tensordict.utils import NestedKey
from torch import nn
from torch.nn import functional as F
from torchrl.modules import MLP
from torchrl.modules.distributions.continuous import TanhNormal, safetanh_noeps

from ilrl.data import keys
from ilrl.distributions import tanh_log_abs_det_jacobian

_LOG_SQRT_2PI = math.log(math.sqrt(2 * math.pi))  # as torch.distributions.Normal.log_prob writes it


def direct_network(module: TensorDictModuleBase, out_key: NestedKey | None = None, *,
                   subclasses: tuple[type, ...] = ()) -> nn.Module | None:
    """The ``nn.Module`` inside a plain :class:`~tensordict.nn.TensorDictModule` (called
    positionally on its in_keys' tensors, it computes exactly what the TensorDictModule writes), or
    ``None`` for any other module (hooks, kwargs, methods, a subclass such as ``SafeModule``).
    With ``out_key``, the module must write that key alone. ``subclasses``: TensorDictModule
    subclasses accepted as well where they keep its ``forward`` (torchrl 0.14.1's ``ValueOperator``
    only picks default keys in ``__init__``)."""
    out_keys = module.out_keys
    kind = type(module)
    if (
        (kind is TensorDictModule or (kind in subclasses and kind.forward is TensorDictModule.forward))
        and (out_key is None or list(out_keys) == [out_key])
        and module._kwargs is None
        and module.method is None
        and not module._forward_hooks
        and not module._forward_pre_hooks
    ):
        return module.module
    return None


# Activation modules whose forward is exactly this one torch function.
_ELEMENTWISE = {nn.Tanh: torch.tanh, nn.ReLU: torch.relu}


def layer_calls(network: nn.Module) -> list | None:
    """``network`` as a list of plain calls, for an ``nn.Sequential`` of ``nn.Linear`` and tanh / ReLU
    layers (nested Sequentials and TorchRL's ``MLP`` with an int ``out_features`` included), which may
    end in a parameter extractor such as :class:`~ilrl.modules.actors.NormalParams`, called through its
    ``forward``. :func:`run_layer_calls` applies them in order and reads the parameters at each call.
    These are the modules' own ops, so the outputs are bitwise the same. What it skips is
    ``nn.Module``'s per-call dispatch, a large share of a small actor's call. Returns ``None`` for
    anything else, including a module with hooks.

    Example:
        >>> net = nn.Sequential(nn.Linear(3, 4), nn.Tanh(), nn.Linear(4, 2))
        >>> x = torch.randn(5, 3)
        >>> torch.equal(run_layer_calls(layer_calls(net), x), net(x))
        True
    """
    calls = []

    def walk(module: nn.Module, last: bool) -> bool:
        if module._forward_hooks or module._forward_pre_hooks or module._backward_hooks:
            return False
        kind = type(module)
        if kind is nn.Sequential or (kind is MLP and not module._reshape_out):  # MLP: one input, flat output
            children = list(module)
            return all(walk(child, last and i == len(children) - 1) for i, child in enumerate(children))
        if kind is nn.Linear:
            calls.append((_linear, module))
        elif kind in _ELEMENTWISE:
            calls.append((_ELEMENTWISE[kind], None))
        elif last and isinstance(module, NormalParamExtractor):
            calls.append((module.forward, None))
        else:
            return False
        return True

    return calls if walk(network, True) else None


def _linear(x: torch.Tensor, layer: nn.Linear) -> torch.Tensor:
    return F.linear(x, layer.weight, layer.bias)


def _linear_detached(x: torch.Tensor, layer: nn.Linear) -> torch.Tensor:
    bias = layer.bias.detach() if layer.bias is not None else None
    return F.linear(x, layer.weight.detach(), bias)


def run_layer_calls(calls: list, x: torch.Tensor, detach: bool = False):
    """Apply :func:`layer_calls`' list to ``x``; ``detach=True``: the linear layers on detached views
    of their parameters (the same values; the gradient reaches ``x`` and not the parameters)."""
    for function, module in calls:
        if module is None:
            x = function(x)
        elif detach and function is _linear:
            x = _linear_detached(x, module)
        else:
            x = function(x, module)
    return x


def module_outputs(module: TensorDictModuleBase, tensordict: TensorDictBase) -> dict:
    """``{out_key: tensor}`` of what ``module`` writes on ``tensordict``, without writing it back;
    through :func:`direct_network` when it can, and layer by layer (:func:`layer_calls`) when that
    network is a one-input stack of plain layers.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> net = TensorDictModule(torch.nn.Linear(2, 1), ["observation"], ["logits"])
        >>> td = TensorDict({"observation": torch.zeros(3, 2)}, [3])
        >>> torch.equal(module_outputs(net, td)["logits"], net(td)["logits"])
        True
    """
    network = direct_network(module)
    if network is None:
        out = module(tensordict.select(*module.in_keys, strict=True))
        return {key: out.get(key) for key in module.out_keys}
    # One input through a stack of plain layers: the layers' own calls, without nn.Module's dispatch
    # of each (read afresh on every call, so a hook or a replaced layer is always seen).
    calls = layer_calls(network) if len(module.in_keys) == 1 else None
    if calls is not None:
        outputs = run_layer_calls(calls, tensordict.get(module.in_keys[0]))
    else:
        outputs = network(*(tensordict.get(key) for key in module.in_keys))
    if not isinstance(outputs, tuple):
        outputs = (outputs,)
    if len(outputs) != len(module.out_keys):
        raise RuntimeError(f"{type(network).__name__} returned {len(outputs)} outputs for out_keys {module.out_keys}")
    return dict(zip(module.out_keys, outputs))


def module_output(module: TensorDictModuleBase, tensordict: TensorDictBase, out_key: NestedKey | None = None):
    """The tensor ``module`` writes under ``out_key`` (default its first out key)."""
    return module_outputs(module, tensordict)[module.out_keys[0] if out_key is None else out_key]


def parameter_module(actor: TensorDictModuleBase) -> TensorDictModuleBase | None:
    """The module computing a probabilistic actor's distribution parameters: the first of
    ``ProbabilisticActor(module, ...)``'s two parts, or ``None`` for any other layout."""
    parts = getattr(actor, "module", None)
    if isinstance(parts, nn.ModuleList) and len(parts) == 2 and hasattr(actor, "get_dist_params"):
        return parts[0]
    return None


def is_unit_tanh_normal(dist_module) -> bool:
    """A TorchRL ``TanhNormal`` on the box [-1, 1] with its default options (``tanh_loc=False``,
    ``safe_tanh=True``), parameterised by ``loc`` and ``scale``: what :func:`unit_tanh_normal_rsample`
    reproduces."""
    kwargs = dict(dist_module.distribution_kwargs)
    if dist_module.distribution_class is not TanhNormal or set(kwargs) - {"low", "high"}:
        return False
    if sorted(dist_module.dist_keys) != ["loc", "scale"]:
        return False
    low, high = torch.as_tensor(kwargs.get("low", -1.0)), torch.as_tensor(kwargs.get("high", 1.0))
    return bool((low == -1.0).all() and (high == 1.0).all())


def _safe_tanh_forward(x: torch.Tensor) -> torch.Tensor:
    """The forward of TorchRL's ``safetanh_noeps`` (``_SafeTanhNoEps.forward``), op for op, for
    tensors that need no gradient: calling the autograd ``Function`` adds a per-call cost that is a
    sizeable share of a collected step (BENCHMARKS.md)."""
    lim = 1.0 - torch.finfo(x.dtype).resolution
    return x.tanh().clamp(-lim, lim)


def safe_atanh_forward(action: torch.Tensor) -> torch.Tensor:
    """The forward of TorchRL's ``safeatanh_noeps`` (``_SafeaTanhNoEps.forward``), op for op, for
    actions that need no gradient (stored ones): the autograd ``Function`` binds its arguments
    through ``inspect.signature`` on every call."""
    lim = 1.0 - torch.finfo(action.dtype).resolution
    return action.clamp(-lim, lim).atanh()


def unit_tanh_normal_rsample(loc: torch.Tensor, scale: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """``TanhNormal(loc, scale).rsample_and_log_prob()`` (torchrl 0.14.1, box [-1, 1]) written out:
    the same random draw (``Normal.rsample``'s ``normal_``), TorchRL's safe tanh, ``Normal.log_prob``
    and ``TanhTransform.log_abs_det_jacobian``, summed over the action dimension, op for op, so the
    results are bitwise equal. It skips the distribution objects and their argument validation
    (a non-finite ``loc`` then surfaces as a non-finite loss, which ``optimizer_step`` reports)."""
    preimage = _normal_rsample(loc, scale)
    # before the log-probability, as TanhNormal does: the order in which autograd sums the two
    # branches' gradients into the pre-image is part of bitwise equality
    action = safetanh_noeps(preimage) if preimage.requires_grad else _safe_tanh_forward(preimage)
    return action, _unit_tanh_normal_log_prob_of_preimage(preimage, loc, scale)


def unit_tanh_normal_rsample_log_prob(loc: torch.Tensor, scale: torch.Tensor,
                                      noise: torch.Tensor | None = None) -> torch.Tensor:
    """The log-probability of :func:`unit_tanh_normal_rsample`'s draw alone (the same draw, so the
    random stream moves the same way), for a one-sample entropy estimate: the safe tanh of the
    action, which the log-probability does not read, is not computed. ``noise``: the standard normal
    draw, if it was made beforehand (outside a compiled function, which would draw from another stream)."""
    return _unit_tanh_normal_log_prob_of_preimage(_normal_rsample(loc, scale, noise), loc, scale)


def _normal_rsample(loc: torch.Tensor, scale: torch.Tensor, noise: torch.Tensor | None = None) -> torch.Tensor:
    if noise is None:
        noise = torch.empty(loc.shape, dtype=loc.dtype, device=loc.device).normal_()
    return loc + noise * scale


def _unit_tanh_normal_log_prob_of_preimage(preimage: torch.Tensor, loc: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    log_prob = (-((preimage - loc) ** 2) / (2 * scale**2) - scale.log() - _LOG_SQRT_2PI).sum(-1)
    return log_prob - tanh_log_abs_det_jacobian(preimage).sum(-1)


def categorical_sample(logits: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """``Categorical(logits=logits)``'s ``sample()`` and the sample's ``log_prob`` (torch 2.13),
    op for op: the same ``multinomial`` draw, so bitwise equal, without the distribution object."""
    normalized = logits - logits.logsumexp(dim=-1, keepdim=True)
    probs = F.softmax(normalized, dim=-1)
    action = torch.multinomial(probs.reshape(-1, probs.shape[-1]), 1, True).T.reshape(probs.shape[:-1])
    return action, normalized.gather(-1, action.unsqueeze(-1)).squeeze(-1)


class DirectSampler(TensorDictModuleBase):
    """A :func:`~ilrl.modules.make_actor` policy for collectors: under
    ``InteractionType.RANDOM`` (what a TorchRL collector sets) it writes what the
    ``ProbabilisticActor`` writes (distribution parameters, ``action``, ``action_log_prob``), with
    the same random draws, from its parameter network called on tensors and the sampling written
    out (:func:`categorical_sample`, :func:`unit_tanh_normal_rsample`). Any other interaction type
    (evaluation's deterministic one) runs the actor itself. It holds the actor, so it shares its
    parameters. Per collected step the actor's dispatch, distribution objects and
    ``TensorDict.from_any`` cost more than its small MLP (BENCHMARKS.md, collection section).

    Example:
        >>> from torchrl.data import Categorical
        >>> from ilrl.modules import make_actor
        >>> from tensordict import TensorDict
        >>> from tensordict.nn import InteractionType, set_interaction_type
        >>> actor = make_actor(4, Categorical(3))
        >>> policy = DirectSampler.wrap(actor)
        >>> td = TensorDict({"observation": torch.randn(5, 4)}, [5])
        >>> with set_interaction_type(InteractionType.RANDOM):
        ...     _ = torch.manual_seed(0); fast = policy(td.clone())
        ...     _ = torch.manual_seed(0); slow = actor(td.clone())
        >>> all(torch.equal(fast[k], slow[k]) for k in ("action", "action_log_prob", "logits"))
        True
    """

    def __init__(self, actor: TensorDictModuleBase, kind: str):
        super().__init__()
        # The actor's own ModuleList is this module's only child, so parameter names and state_dict
        # keys are the actor's (a collector's checkpoint of either loads into the other); the
        # actor and its parts are held outside nn.Module's registry.
        self.module = actor.module
        object.__setattr__(self, "actor", actor)
        params = parameter_module(actor)
        object.__setattr__(self, "network", direct_network(params))
        # one input: the network's layers called one by one (bitwise the same)
        self._layer_calls = layer_calls(self.network) if len(actor.in_keys) == 1 else None
        self.kind = kind
        self.in_keys = list(actor.in_keys)
        self.out_keys = list(actor.out_keys)
        self.param_keys = list(params.out_keys)
        self._flat_keys = all(isinstance(key, str) for key in self.out_keys)

    @classmethod
    def wrap(cls, policy: TensorDictModuleBase) -> TensorDictModuleBase:
        """``policy`` wrapped where the fast path reproduces it (a ``make_actor`` categorical or
        [-1, 1] tanh-Gaussian actor writing ``action`` and ``action_log_prob``); else ``policy``."""
        params = parameter_module(policy)
        if params is None or direct_network(params) is None:
            return policy
        dist_module = policy.module[1]
        if (list(getattr(dist_module, "in_keys", [])) != list(params.out_keys)
                or not getattr(dist_module, "return_log_prob", False)
                or list(getattr(dist_module, "out_keys", [])) != [keys.ACTION, keys.SAMPLE_LOG_PROB]
                or policy._forward_hooks or policy._forward_pre_hooks):
            return policy
        if dist_module.distribution_class is torch.distributions.Categorical and list(dist_module.dist_keys) == ["logits"] \
                and not dict(dist_module.distribution_kwargs):
            return cls(policy, "categorical")
        if is_unit_tanh_normal(dist_module):
            return cls(policy, "unit_tanh_normal")
        return policy

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        if interaction_type() is not InteractionType.RANDOM:
            return self.actor(tensordict)
        if self._layer_calls is not None:
            outputs = run_layer_calls(self._layer_calls, tensordict.get(self.in_keys[0]))
        else:
            outputs = self.network(*(tensordict.get(key) for key in self.in_keys))
        if not isinstance(outputs, tuple):
            outputs = (outputs,)
        if self.kind == "categorical":
            action, log_prob = categorical_sample(outputs[0])
        else:
            action, log_prob = unit_tanh_normal_rsample(*outputs)
        entries = (*zip(self.param_keys, outputs), (keys.ACTION, action), (keys.SAMPLE_LOG_PROB, log_prob))
        if type(tensordict) is TensorDict and self._flat_keys and tensordict.device in (None, action.device):
            # tensors computed here from the input's own entries, so of its batch size: TensorDict.set's
            # checks of each are skipped
            for key, value in entries:
                tensordict._set_str(key, value, validated=True, inplace=False)
        else:
            for key, value in entries:
                tensordict.set(key, value)
        return tensordict
