"""InfoGAIL's posterior loss (Li, Song & Ermon 2017, "InfoGAIL", Sec. 4) as a TorchRL loss module."""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule

from ilrl.data import keys
from ilrl.fast.direct import module_output
from ilrl.objectives import functional as Fn


class InfoGAILPosteriorLoss(LossModule):
    """Trains InfoGAIL's posterior Q(c | s, a) on the policy's own samples and their codes.

    InfoGAIL maximises a variational lower bound of the mutual information between the latent
    code c ~ p(c) the policy is conditioned on and the state-action pairs it produces,

        L_I(π, Q) = E_{c ~ p(c), (s, a) ~ π(·|·, c)} [log Q(c | s, a)] + H(c)  ≤  I(c; (s, a)),

    which Q maximises by maximum likelihood on policy samples (never on the unlabelled expert
    data, whose codes are unknown) and the policy maximises through the reward bonus
    λ · log Q(c | s, a) (:class:`ilrl.rewards.MutualInformationBonus`, sharing this ``posterior``).
    Here

        loss_posterior = - mean log Q(c | s, a)

    the cross-entropy against the one-hot code (``kind="categorical"``), or, for continuous codes,
    the negative log-density of a unit-variance Gaussian centred on Q's output (½‖c - μ‖² plus a
    constant). Detached diagnostics: ``mutual_information`` (the bound log K - loss_posterior for K
    uniform codes; for continuous codes, E log Q alone, the bound minus the prior's entropy),
    ``posterior_accuracy`` (categorical: argmax Q = c) or ``posterior_mse`` (continuous).

    The input TensorDict is a batch of policy transitions of any batch shape, with ``observation``,
    ``action`` (what the posterior reads) and ``latent_code``.

    Args:
        posterior: a TensorDictModule writing ``posterior_logits`` or ``posterior_loc``
            (:func:`ilrl.modules.make_posterior`; ``kind`` is read from its ``latent_kind``).
        kind: ``"categorical"`` or ``"continuous"``; default the posterior's ``latent_kind``.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import Categorical
        >>> from ilrl.modules import make_posterior
        >>> q = make_posterior(4, Categorical(3), latent_dim=2)
        >>> loss = InfoGAILPosteriorLoss(q)
        >>> batch = TensorDict({"observation": torch.randn(6, 4), "action": torch.randint(3, (6,)),
        ...                     "latent_code": torch.eye(2)[torch.randint(2, (6,))]}, [6])
        >>> sorted(loss(batch).keys())
        ['loss_posterior', 'mutual_information', 'posterior_accuracy']
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads; change them with ``set_keys``.

        Attributes:
            latent_code: the code c each transition was generated with.
            posterior: the posterior's output (logits or Gaussian mean).
        """

        latent_code: NestedKey = keys.LATENT_CODE
        posterior: NestedKey | None = None

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(self, posterior: TensorDictModuleBase, *, kind: str | None = None):
        kind = kind or getattr(posterior, "latent_kind", None)
        if kind not in ("categorical", "continuous"):
            raise ValueError(f"kind must be 'categorical' or 'continuous' (or set posterior.latent_kind), got {kind!r}")
        super().__init__()
        self._set_deprecated_ctor_keys()
        self.posterior = posterior
        self.kind = kind

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        pass

    def _output_and_code(self, tensordict: TensorDictBase) -> tuple[torch.Tensor, torch.Tensor]:
        output = module_output(self.posterior, tensordict, self.tensor_keys.posterior)
        return output, tensordict.get(self.tensor_keys.latent_code).to(output.dtype)

    def log_prob(self, tensordict: TensorDictBase) -> torch.Tensor:
        """log Q(c | s, a) [*batch] of each transition (with gradient when enabled)."""
        return Fn.posterior_log_prob(*self._output_and_code(tensordict), self.kind)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        output, code = self._output_and_code(tensordict)
        loss = -Fn.posterior_log_prob(output, code, self.kind).mean()
        out = {"loss_posterior": loss}
        if self.kind == "categorical":
            out["mutual_information"] = (math.log(code.shape[-1]) - loss).detach()
            out["posterior_accuracy"] = (output.argmax(-1) == code.argmax(-1)).float().mean().detach()
        else:
            out["mutual_information"] = (-loss).detach()
            out["posterior_mse"] = (output - code).pow(2).sum(-1).mean().detach()
        return TensorDict(out, batch_size=[])
