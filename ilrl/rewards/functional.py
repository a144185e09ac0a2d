"""Reward forms of adversarial imitation: discriminator logits z (high = expert, D = σ(z)) to rewards.

All are written on the logit with softplus, never as the log of a sigmoid, so they are exact and
finite where D rounds to 0 or 1 (except FAIRL's e^z, which overflows float32 above z ≈ 88: clip).
At the optimal logistic discriminator z = log(ρ_E / ρ_π) (Goodfellow et al. 2014), which is how
each form is read below.

=================  ======================  ===============  ==========================================
name               formula                 in D             shape
=================  ======================  ===============  ==========================================
``gail``           softplus(z)             -log(1 - D)      > 0, increasing: a survival bonus
``airl``           z                       log D - log(1-D) increasing, unbounded both ways
``log_d``          -softplus(-z)           log D            < 0, increasing: a per-step cost
``fairl``          -z·e^z                  -D/(1-D)·logit   NOT monotone (see :func:`fairl_reward`)
``ap``             ℓ_AP(-z) (RIL-Co code)  ½·NL(-z) + ½·D   in (0, 1), increasing: a bounded bonus
=================  ======================  ===============  ==========================================

Which of gail and log_d suits a task depends on its episodes' ends (Kostrikov et al. 2019, DAC):
a positive reward biases a policy towards long episodes, a negative one towards early
termination; AIRL's logit has no fixed sign. Every function takes ``clip=(low, high)`` (either
may be ``None``), applied after the transform.
"""

from __future__ import annotations

from collections.abc import Callable

import torch
from torch.nn import functional as F

from ilrl.objectives.functional import ap_loss

Clip = tuple[float | None, float | None] | None


def _clip(reward: torch.Tensor, clip: Clip) -> torch.Tensor:
    if clip is None:
        return reward
    low, high = clip
    if low is not None and high is not None and low > high:
        raise ValueError(f"clip low must be <= high, got {clip}")
    return reward.clamp(min=low, max=high)


def gail_reward(logits: torch.Tensor, clip: Clip = None) -> torch.Tensor:
    """-log(1 - D) = softplus(z): the GAIL reward (Ho & Ermon 2016) in the form
    HumanCompatibleAI/imitation computes it (``-logsigmoid(-logits)``), positive and increasing in
    the logit.

    Example:
        >>> gail_reward(torch.tensor([0.0, 100.0, -100.0]))
        tensor([6.9315e-01, 1.0000e+02, 3.7835e-44])
    """
    return _clip(F.softplus(logits), clip)


def airl_reward(logits: torch.Tensor, clip: Clip = None) -> torch.Tensor:
    """log D - log(1 - D) = z: AIRL's reward (Fu et al. 2018), the logit itself. With AIRL's
    logit f - log π it is the entropy-regularised reward f (the policy's -log π is its entropy).

    Example:
        >>> airl_reward(torch.tensor([-3.0, 0.0, 3.0]), clip=(-1.0, None))
        tensor([-1.,  0.,  3.])
    """
    return _clip(logits.clone(), clip)


def log_d_reward(logits: torch.Tensor, clip: Clip = None) -> torch.Tensor:
    """log D = -softplus(-z): the GAIL reward as rl_swiss (Ghasemipour et al.'s code) computes it
    for its ``gail`` mode, negative and increasing in the logit.

    Example:
        >>> log_d_reward(torch.tensor([0.0, 2.0]))
        tensor([-0.6931, -0.1269])
    """
    return _clip(-F.softplus(-logits), clip)


def fairl_reward(logits: torch.Tensor, clip: Clip = None) -> torch.Tensor:
    """-z·e^z: FAIRL's reward (Ghasemipour, Zemel & Gu 2019, "A Divergence Minimization
    Perspective on Imitation Learning Methods"; their code ``rl_swiss`` computes
    ``exp(logits) * (-logits)``), with z the logit of a logistic discriminator.

    Derivation: FAIRL minimises the forward KL, KL(ρ_E ‖ ρ_π) = E_{ρ_E}[log(ρ_E/ρ_π)]
    = E_{ρ_π}[(ρ_E/ρ_π)·log(ρ_E/ρ_π)], i.e. the f-divergence E_{ρ_π}[f(ρ_E/ρ_π)] with
    f(u) = u log u. The optimal discriminator gives ρ_E/ρ_π = e^z, so the policy maximises
    E_{ρ_π}[-f(e^z)] = E_{ρ_π}[-z·e^z] with the ratio held fixed, the same construction that gives
    AIRL's reward z for the reverse KL E_{ρ_π}[log(ρ_E/ρ_π)]. (Differentiating the ratio as well,
    the exact policy gradient of -KL(ρ_E ‖ ρ_π) is that of reward e^z; this function follows the
    paper.)

    Shape: NOT monotone in z. It rises for z < -1, peaks at e^{-1} at z = -1, falls for z > -1,
    crosses 0 at z = 0 and is negative (→ -∞) for expert-like z > 0; it tends to 0 from above as
    z → -∞. e^z overflows float32 above z ≈ 88 (the reward becomes -inf): pass ``clip``.

    Example:
        >>> fairl_reward(torch.tensor([-1.0, 1.0]))
        tensor([ 0.3679, -2.7183])
        >>> fairl_reward(torch.tensor([100.0]), clip=(-10.0, 10.0))
        tensor([-10.])
    """
    return _clip(-logits * logits.exp(), clip)


def ap_reward(logits: torch.Tensor, clip: Clip = None) -> torch.Tensor:
    """ℓ_AP(-z), the active-passive loss of the policy label: the reward RIL-Co's reference code
    gives its AP classifiers (it rewards ℓ(-g(x)) with the classifier's own loss ℓ; for the
    logistic loss that is softplus(z), ``gail``). ℓ_AP(-z) = ½ softplus(z) / (softplus(z) +
    softplus(-z)) + ½ σ(z) (NL: the normalised logistic term), so ap_reward(z) + ap_reward(-z) = 1:
    it lies in (0, 1), ½ at z = 0, increasing, a survival bonus that no logit can make large.

    Example:
        >>> ap_reward(torch.tensor([0.0, 50.0, -50.0]))
        tensor([5.0000e-01, 1.0000e+00, 9.8366e-23])
    """
    return _clip(ap_loss(-logits), clip)


REWARDS: dict[str, Callable[..., torch.Tensor]] = {
    "gail": gail_reward,
    "airl": airl_reward,
    "log_d": log_d_reward,
    "fairl": fairl_reward,
    "ap": ap_reward,
}


def reward_function(reward: str | Callable[..., torch.Tensor]) -> Callable[..., torch.Tensor]:
    """The reward form named ``reward`` (a key of ``REWARDS``), or ``reward`` itself if callable.

    Example:
        >>> reward_function("gail") is gail_reward
        True
    """
    if callable(reward):
        return reward
    if reward not in REWARDS:
        raise ValueError(f"reward must be one of {sorted(REWARDS)} or a callable, got {reward!r}")
    return REWARDS[reward]
