"""An optimisation step as one ``torch.compile``'d function: a loss's ``loss_*`` terms, their
gradient, gradient-norm clipping and Adam's update (:class:`CompiledStep`, the BC recipe's ``compile``),
and PPO's minibatch step on it (:class:`CompiledPPOStep`, ``PPOUpdater(compile=...)``, the PPO-based
recipes' ``ppo.compile``). The recipes' default is ``compile=auto``: compiled when the machine's
C++ toolchain works (:func:`ilrl.fast.toolchain.resolve_compile`), eager otherwise. The stock path
is the eager step, ``compile=false`` (and ``PPOUpdater``'s default), where ``optimizer_step`` runs
the loss, ``backward()``, ``clip_grad_norm_`` and ``optimizer.step()``;
``tests/fast/test_compiled_step.py`` and ``tests/fast/test_ppo_compiled.py`` compare the two.

At these networks' sizes on a CPU an eager step is mostly op dispatch: every op of the loss, of
its backward pass and of Adam's per-tensor update costs a fixed share of Python and dispatcher work
for little arithmetic (BENCHMARKS.md). Compiled, the loss, its gradient (``torch.func.grad_and_value``
on the parameters, so dynamo traces the backward pass too), the clipping and the optimizer's update
become a few fused C++ kernels. The step function is module-level and takes everything it reads
as inputs, so every :class:`CompiledStep` of the same sizes reuses one compiled graph.

The update is ``torch.optim.Adam``'s (no weight decay, amsgrad or maximize), written out on the
optimizer's own state tensors (``exp_avg``, ``exp_avg_sq``, ``step``), so the optimizer checkpoints,
resumes and can be stepped eagerly as usual; its learning rate is read from its parameter group
on every call (a schedule needs no recompilation). One difference from ``optimizer_step``: the loss
terms are checked after the step, not before (the step is one function), so a non-finite loss
stops the run as before, naming the term, but the in-memory parameters have taken the step; the
last checkpoint has not.

PPO's compiled step computes the direct loss's terms (:class:`~ilrl.fast.ppo.DirectPPOLoss`,
ClipPPOLoss's formulas). The tanh-Gaussian entropy estimate's normal draw is made outside the
compiled function, from torch's generator, where the eager path draws it, so that a compiled
update follows the eager one up to floating-point rounding (fused kernels sum in another order).
The parameters and optimizer state stay those of the ClipPPOLoss and its optimizer, so checkpoints
are the same.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import torch
from torch import nn
from torch.func import functional_call, grad_and_value

from ilrl.objectives.training import total_loss
from ilrl.run import check_finite


def _adam(params, grads, exp_avgs, exp_avg_sqs, steps, lr, beta1: float, beta2: float, eps: float) -> None:
    """``torch.optim.Adam``'s update, in place on its state tensors; ``lr`` a tensor."""
    for param, grad, exp_avg, exp_avg_sq, step in zip(params, grads, exp_avgs, exp_avg_sqs, steps):
        step.add_(1)
        bias_correction1 = 1 - beta1**step
        bias_correction2_sqrt = (1 - beta2**step).sqrt()
        exp_avg.lerp_(grad, 1 - beta1)
        exp_avg_sq.mul_(beta2).addcmul_(grad, grad, value=1 - beta2)
        denom = (exp_avg_sq.sqrt() / bias_correction2_sqrt).add_(eps)
        param.addcdiv_(exp_avg, denom * (bias_correction1 / lr), value=-1.0)


def _loss_and_terms(call: nn.Module, values: dict, args: tuple, exclude: tuple):
    """``total_loss`` of the entries not in ``exclude``, and those entries detached."""
    out = functional_call(call, values, args)
    kept = {name: out[name] for name in out.keys() if name not in exclude}
    return total_loss(kept), {name: value.detach() for name, value in kept.items()}


def _step(call, names, params, state, lr, args, exclude: tuple, max_grad_norm, beta1: float, beta2: float,
          eps: float):
    values = {name: p.detach() for name, p in zip(names, params)}
    grads, (_, out) = grad_and_value(_loss_and_terms, argnums=1, has_aux=True)(call, values, args, exclude)
    grads = [grads[name] for name in names]
    if max_grad_norm is not None:  # clip_grad_norm_'s formula
        total_norm = torch.linalg.vector_norm(torch.stack([torch.linalg.vector_norm(g) for g in grads]))
        clip_coef = (max_grad_norm / (total_norm + 1e-6)).clamp(max=1.0)
        grads = [g * clip_coef for g in grads]
    with torch.no_grad():
        _adam(params, grads, *state, lr, beta1, beta2, eps)
    return out


# size_asserts off: the generated code re-checks every buffer's size and stride (about 60 checks a
# PPO step, 10% of a compiled PPO update here) that dynamo's guards have already checked on the inputs
_compiled_step = torch.compile(_step, dynamic=False, options={"size_asserts": False})


class _Call(nn.Module):
    """``loss(*args)`` as a module holding ``networks``, so that ``functional_call`` swaps the
    gradient's parameters into the modules the loss calls."""

    def __init__(self, networks: nn.Module, loss: Callable[..., Mapping]):
        super().__init__()
        self.networks = networks
        self._loss = [loss]  # a list: a LossModule is not registered as a submodule

    def forward(self, *args):
        return self._loss[0](*args)


class CompiledStep:
    """One optimisation step of ``loss`` (called as ``loss(*args)``, returning a mapping of scalar
    tensors with TorchRL's ``loss_*`` terms, e.g. a LossModule's TensorDict): the gradient of the
    terms' sum with respect to ``networks``' parameters, ``clip_grad_norm_``'s clipping at
    ``max_grad_norm``, then ``optimizer``'s update, compiled on the first call (and again for new
    input shapes or other static arguments).

    ``networks``: the module(s) whose parameters the loss uses, exactly the parameters ``optimizer``
    steps (one parameter group of a plain ``torch.optim.Adam``).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from tensordict.nn import TensorDictModule
        >>> from ilrl.objectives import BCLoss
        >>> net = TensorDictModule(torch.nn.Linear(4, 3), ["observation"], ["logits"])
        >>> loss = BCLoss(net, distribution="categorical")
        >>> step = CompiledStep(net, loss, torch.optim.Adam(net.parameters()))
        >>> batch = TensorDict({"observation": torch.randn(8, 4), "action": torch.randint(3, (8,))}, [8])
        >>> sorted(step(batch))  # doctest: +SKIP
        ['accuracy', 'entropy', 'log_prob', 'loss_bc', 'loss_entropy']
    """

    def __init__(self, networks: nn.Module, loss: Callable[..., Mapping], optimizer: torch.optim.Optimizer,
                 max_grad_norm: float | None = None):
        problem = self.unsupported(networks, optimizer)
        if problem is not None:
            raise ValueError(f"CompiledStep: {problem}")
        self.call = _Call(networks, loss)
        named = dict(self.call.named_parameters())
        self.names, self.parameters = list(named), list(named.values())
        self.optimizer = optimizer
        self.max_grad_norm = max_grad_norm

    @staticmethod
    def unsupported(networks: nn.Module, optimizer: torch.optim.Optimizer) -> str | None:
        """Why ``optimizer`` over ``networks`` has no compiled step, or ``None`` when it has one."""
        stepped = [p for group in optimizer.param_groups for p in group["params"]]
        if {id(p) for p in networks.parameters()} != {id(p) for p in stepped} or len(optimizer.param_groups) != 1:
            return "the optimizer must step exactly the networks' parameters, in one parameter group"
        group = optimizer.param_groups[0]
        if type(optimizer) is not torch.optim.Adam or group["weight_decay"] or group["amsgrad"] or group["maximize"]:
            return "the optimizer must be a plain torch.optim.Adam (no weight_decay, amsgrad or maximize)"
        return None

    def _state(self) -> tuple[list, list, list]:
        """Adam's state tensors, created as its first ``step()`` creates them."""
        state = self.optimizer.state
        for p in self.parameters:
            if not state[p]:
                state[p]["step"] = torch.tensor(0.0, dtype=torch.float32)
                state[p]["exp_avg"] = torch.zeros_like(p, memory_format=torch.preserve_format)
                state[p]["exp_avg_sq"] = torch.zeros_like(p, memory_format=torch.preserve_format)
        return ([state[p]["exp_avg"] for p in self.parameters], [state[p]["exp_avg_sq"] for p in self.parameters],
                [state[p]["step"] for p in self.parameters])

    def __call__(self, *args, exclude: tuple[str, ...] = (), step: int | None = None) -> dict[str, float]:
        """One step on ``loss(*args)``; the terms in ``exclude`` are neither summed nor returned.
        Returns the scalar entries as floats, as ``optimizer_step`` does."""
        group = self.optimizer.param_groups[0]
        beta1, beta2 = group["betas"]
        lr = torch.as_tensor(group["lr"], dtype=torch.float32)
        out = _compiled_step(self.call, self.names, self.parameters, self._state(), lr, args, tuple(exclude),
                             self.max_grad_norm, beta1, beta2, group["eps"])
        check_finite(out, step)
        return {name: value.item() for name, value in out.items() if value.numel() == 1}


class CompiledPPOStep:
    """One PPO minibatch step on the direct loss's terms (:class:`CompiledStep`, whose optimizer
    rules apply: a plain Adam over exactly the actor's and critic's parameters)."""

    def __init__(self, direct, optimizer: torch.optim.Optimizer, max_grad_norm: float | None):
        self.direct = direct
        networks = nn.ModuleDict({"actor": direct.actor_network})
        if direct.critic_network is not None:
            networks["critic"] = direct.critic_network
        self.step = CompiledStep(networks, self._terms, optimizer, max_grad_norm)
        self.tanh_normal_entropy = not direct.categorical and direct.loss.entropy_bonus

    def _terms(self, batch: dict, entropy_noise, diagnostics: bool) -> dict:
        out = self.direct.terms(batch, diagnostics, entropy_noise, fallback=False)
        if out is None:
            raise ValueError("the actor's log-probability does not have the stored log-probability's shape")
        return out

    def __call__(self, batch: dict, diagnostics: bool = True, critic_only: bool = False) -> dict[str, float]:
        """One step on a minibatch ``{in_key: tensor}`` (the direct loss's ``in_keys``); returns the
        scalar entries as floats, as ``optimizer_step`` does."""
        action = batch[self.direct.action_key]
        noise = None
        if self.tanh_normal_entropy:  # the draw ClipPPOLoss's entropy estimate makes, from the same stream
            noise = torch.empty(action.shape, dtype=action.dtype, device=action.device).normal_()
        exclude = ("loss_objective", "loss_entropy") if critic_only else ()
        # The diagnostics are detached, so computing them changes no step: the compiled function
        # always computes them and they are dropped here when not asked for, so that one graph
        # (not one with and one without them) is traced and compiled.
        stats = self.step(batch, noise, True, exclude=exclude)
        return stats if diagnostics else {name: value for name, value in stats.items() if name.startswith("loss_")}
