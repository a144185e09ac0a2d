"""PPO's minibatch step as one ``torch.compile``'d function (``PPOUpdater(compile=True)``): the
direct loss's terms (:class:`~ilrl.rl.ppo.DirectPPOLoss`, ClipPPOLoss's formulas) through
:class:`~ilrl.objectives.compiled.CompiledStep`.

The tanh-Gaussian entropy estimate's normal draw is made outside the compiled function, from
torch's generator, where the eager path draws it, so that a compiled update follows the eager one
up to floating-point rounding (fused kernels sum in another order; tests/rl/test_ppo_compiled.py).
The parameters and optimizer state stay those of the ClipPPOLoss and its optimizer, so checkpoints
are the same.
"""

from __future__ import annotations

import torch
from torch import nn

from ilrl.objectives.compiled import CompiledStep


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
        return self.step(batch, noise, diagnostics, exclude=exclude)
