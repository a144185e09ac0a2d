"""PPO's minibatch step as one ``torch.compile``'d function (``PPOUpdater(compile=True)``).

At PPO's usual sizes on a CPU (64x64 networks, minibatches of 64) a step is op dispatch: about 85
autograd nodes forward and as many backward, then gradient clipping and Adam over 12 tensors, each
op a few microseconds of Python and dispatcher for well under a microsecond of arithmetic
(BENCHMARKS.md, PPO). Compiled, the loss, its gradient (``torch.func.grad_and_value`` on the
networks' parameters, so dynamo traces the backward pass too), the clipping and the optimizer's
update become a few fused C++ kernels.

The step computes :class:`~ilrl.rl.ppo.DirectPPOLoss`'s terms (ClipPPOLoss's formulas), with the
tanh-Gaussian entropy estimate's normal draw made outside the compiled function from torch's
generator, where the eager path draws it, so that a compiled update follows the eager one up to
floating-point rounding (fused kernels sum in another order; tests/rl/test_ppo_compiled.py). The
parameters and optimizer state stay those of the ClipPPOLoss and its optimizer, so checkpoints
are the same. One difference: the eager step checks the loss terms before stepping, this one after
(the step is one function), so a non-finite loss stops the run as before, naming the term, but the
in-memory parameters have taken the non-finite step; the last checkpoint has not.
"""

from __future__ import annotations

import torch
from torch import nn
from torch.func import functional_call, grad_and_value

from ilrl.run import check_finite

_LOSS_TERMS = ("loss_objective", "loss_entropy", "loss_critic")


class _Terms(nn.Module):
    """The actor and critic networks as one module, so that ``functional_call`` can swap the
    gradient's parameters into both; ``forward`` is the direct loss's terms."""

    def __init__(self, direct):
        super().__init__()
        self.actor = direct.actor_network
        if direct.critic_network is not None:
            self.critic = direct.critic_network
        self._direct = [direct]  # a list: not registered as a submodule

    def forward(self, batch: dict, entropy_noise, diagnostics: bool, critic_only: bool):
        out = self._direct[0].terms(batch, diagnostics, entropy_noise, fallback=False)
        if out is None:
            raise ValueError("the actor's log-probability does not have the stored log-probability's shape")
        names = ["loss_critic"] if critic_only else [name for name in _LOSS_TERMS if name in out]
        total = out[names[0]]
        for name in names[1:]:  # in key order, as total_loss sums them
            total = total + out[name]
        kept = {name: value.detach() for name, value in out.items()
                if not (critic_only and name in ("loss_objective", "loss_entropy"))}
        return total, kept


def _adam(params, grads, exp_avgs, exp_avg_sqs, steps, lr, beta1: float, beta2: float, eps: float) -> None:
    """``torch.optim.Adam``'s update (no weight decay, amsgrad or maximize), in place on its state
    tensors; ``lr`` a tensor, so that a schedule does not recompile the step."""
    for param, grad, exp_avg, exp_avg_sq, step in zip(params, grads, exp_avgs, exp_avg_sqs, steps):
        step.add_(1)
        bias_correction1 = 1 - beta1**step
        bias_correction2_sqrt = (1 - beta2**step).sqrt()
        exp_avg.lerp_(grad, 1 - beta1)
        exp_avg_sq.mul_(beta2).addcmul_(grad, grad, value=1 - beta2)
        denom = (exp_avg_sq.sqrt() / bias_correction2_sqrt).add_(eps)
        param.addcdiv_(exp_avg, denom * (bias_correction1 / lr), value=-1.0)


def _step(networks, names, params, state, lr, batch, entropy_noise, diagnostics: bool, critic_only: bool,
          max_grad_norm, beta1: float, beta2: float, eps: float):
    """The compiled step: a module-level function of its inputs alone, so that every
    :class:`CompiledPPOStep` of the same sizes reuses one compiled graph."""
    values = {name: p.detach() for name, p in zip(names, params)}
    grads, (_, out) = grad_and_value(functional_call, argnums=1, has_aux=True)(
        networks, values, (batch, entropy_noise, diagnostics, critic_only))
    grads = [grads[name] for name in names]
    if max_grad_norm is not None:  # clip_grad_norm_'s formula
        total_norm = torch.linalg.vector_norm(torch.stack([torch.linalg.vector_norm(g) for g in grads]))
        clip_coef = (max_grad_norm / (total_norm + 1e-6)).clamp(max=1.0)
        grads = [g * clip_coef for g in grads]
    with torch.no_grad():
        _adam(params, grads, *state, lr, beta1, beta2, eps)
    return out


# size_asserts off: the generated code re-checks every buffer's size and stride (about 60 checks a
# step, 10% of the compiled update here) that dynamo's guards have already checked on the inputs
_compiled_step = torch.compile(_step, dynamic=False, options={"size_asserts": False})


class CompiledPPOStep:
    """One PPO minibatch step: the direct loss's terms, their gradient with respect to every
    parameter, ``clip_grad_norm_``'s clipping at ``max_grad_norm`` and ``optimizer``'s Adam update,
    compiled together on the first call (and again for a new minibatch size or diagnostics
    setting). ``optimizer``: a ``torch.optim.Adam`` over exactly the actor's and critic's
    parameters, without weight decay, amsgrad or maximize; the step updates its state tensors
    (``exp_avg``, ``exp_avg_sq``, ``step``) as its own ``step()`` would, so it can be checkpointed,
    resumed and stepped eagerly as usual."""

    def __init__(self, direct, optimizer: torch.optim.Optimizer, max_grad_norm: float | None):
        self.direct = direct
        self.networks = _Terms(direct)
        named = dict(self.networks.named_parameters())
        stepped = [p for group in optimizer.param_groups for p in group["params"]]
        if {id(p) for p in named.values()} != {id(p) for p in stepped} or len(optimizer.param_groups) != 1:
            raise ValueError("CompiledPPOStep: the optimizer must step exactly the actor's and critic's "
                             "parameters, in one parameter group")
        group = optimizer.param_groups[0]
        if type(optimizer) is not torch.optim.Adam or group["weight_decay"] or group["amsgrad"] or group["maximize"]:
            raise ValueError("CompiledPPOStep: the optimizer must be a plain torch.optim.Adam "
                             "(no weight_decay, amsgrad or maximize)")
        self.names, self.parameters = list(named), list(named.values())
        self.optimizer = optimizer
        self.max_grad_norm = max_grad_norm
        self.tanh_normal_entropy = not direct.categorical and direct.loss.entropy_bonus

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

    def __call__(self, batch: dict, diagnostics: bool = True, critic_only: bool = False) -> dict[str, float]:
        """One step on a minibatch ``{in_key: tensor}`` (the direct loss's ``in_keys``); returns the
        scalar entries as floats, as ``optimizer_step`` does."""
        action = batch[self.direct.action_key]
        noise = None
        if self.tanh_normal_entropy:  # the draw ClipPPOLoss's entropy estimate makes, from the same stream
            noise = torch.empty(action.shape, dtype=action.dtype, device=action.device).normal_()
        group = self.optimizer.param_groups[0]
        beta1, beta2 = group["betas"]
        lr = torch.as_tensor(group["lr"], dtype=torch.float32)
        out = _compiled_step(self.networks, self.names, self.parameters, self._state(), lr, batch, noise,
                             diagnostics, critic_only, self.max_grad_norm, beta1, beta2, group["eps"])
        check_finite(out)
        return {name: value.item() for name, value in out.items() if value.numel() == 1}
