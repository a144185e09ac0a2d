"""Pure tensor math of ilrl's losses: no modules, no TensorDicts, so each formula can be read and
tested against its closed form on its own."""

from __future__ import annotations

import math
from collections.abc import Callable

import torch
from torch.nn import functional as F

from ilrl.distributions import tanh_log_abs_det_jacobian

_LOG_SQRT_2PI = 0.5 * math.log(2 * math.pi)


def categorical_log_prob(logits: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
    """log π(a | s) of integer actions [...] under categorical logits [..., n]."""
    return logits.log_softmax(-1).gather(-1, action.long().unsqueeze(-1)).squeeze(-1)


def categorical_entropy(logits: torch.Tensor) -> torch.Tensor:
    """Exact entropy [...] of categorical logits [..., n]."""
    log_p = logits.log_softmax(-1)
    return -(log_p.exp() * log_p).sum(-1)


def normal_log_prob(loc: torch.Tensor, scale: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
    """log N(a; loc, diag(scale²)) summed over the last (action) dimension."""
    z = (action - loc) / scale
    return (-0.5 * z.pow(2) - scale.log() - _LOG_SQRT_2PI).sum(-1)


def normal_entropy(scale: torch.Tensor) -> torch.Tensor:
    """Exact entropy of a diagonal Gaussian, summed over the action dimension."""
    return (scale.log() + 0.5 + _LOG_SQRT_2PI).sum(-1)


def tanh_normal_log_prob(
    loc: torch.Tensor,
    scale: torch.Tensor,
    action: torch.Tensor,
    low: torch.Tensor | float | None = None,
    high: torch.Tensor | float | None = None,
    eps: float = 1e-6,
) -> torch.Tensor:
    """log-density of a = low + (high - low)(tanh(u) + 1)/2 with u ~ N(loc, scale²); ``low`` and
    ``high`` None mean the unit box [-1, 1] (no rescaling, the common case kept cheap).

    Expert actions on (or beyond) the bounds have no finite pre-image, so they are first pulled
    inside by ``eps`` (in the [-1, 1] scale) rather than producing infinite losses.
    The Jacobian term is :func:`tanh_log_abs_det_jacobian`.
    """
    if low is None and high is None:
        unit, log_half_range = action, None
    else:
        low = -1.0 if low is None else low
        high = 1.0 if high is None else high
        half_range = (torch.as_tensor(high) - torch.as_tensor(low)) / 2
        unit = (action - low) / half_range - 1
        log_half_range = torch.log(half_range).to(loc).expand_as(loc)
    pre_tanh = torch.atanh(unit.clamp(-1 + eps, 1 - eps))
    log_det = tanh_log_abs_det_jacobian(pre_tanh)
    if log_half_range is not None:
        log_det = log_det + log_half_range
    return normal_log_prob(loc, scale, pre_tanh) - log_det.sum(-1)


def tanh_normal_entropy_estimate(loc: torch.Tensor, scale: torch.Tensor) -> torch.Tensor:
    """One-sample reparameterised estimate of the tanh-Gaussian entropy in the [-1, 1] scale
    (it has no closed form): H = E[-log p(tanh u)] = H_normal + E[log(1 - tanh² u)]."""
    pre_tanh = loc + scale * torch.randn_like(loc)
    log_det = tanh_log_abs_det_jacobian(pre_tanh)
    return normal_entropy(scale) + log_det.sum(-1)


# ---------------------------------------------------------------------------------------------
# Adversarial imitation: classification losses on discriminator logits (high = expert)
# ---------------------------------------------------------------------------------------------
#
# Every loss below is a margin loss ℓ(m) of the margin m = y·z, with z the discriminator logit and
# y = +1 for expert samples, -1 for policy samples. All are written on logits with softplus, so
# none of them takes the log of a sigmoid that has underflowed (finite values and gradients at
# z = ±100 in float32).


def posterior_log_prob(output: torch.Tensor, code: torch.Tensor, kind: str) -> torch.Tensor:
    """log Q(c | s, a) [...] of InfoGAIL's posterior: ``"categorical"``: Σ_k c_k log softmax(output)_k
    for a one-hot code c (the cross-entropy's negative); ``"continuous"``: the log-density of
    N(output, I) at c, -½‖c - output‖² - (d/2) log 2π.

    Example:
        >>> round(posterior_log_prob(torch.tensor([0.0, 0.0]), torch.tensor([1.0, 0.0]), "categorical").item(), 4)
        -0.6931
    """
    if kind == "categorical":
        return (code * torch.log_softmax(output, -1)).sum(-1)
    if kind == "continuous":
        return -0.5 * (code - output).pow(2).sum(-1) - code.shape[-1] * _LOG_SQRT_2PI
    raise ValueError(f"kind must be 'categorical' or 'continuous', got {kind!r}")


def logistic_loss(margin: torch.Tensor) -> torch.Tensor:
    """ℓ(m) = log(1 + e^{-m}) = softplus(-m): GAIL's binary cross-entropy (Ho & Ermon 2016) in
    logit form. Not symmetric: ℓ(m) + ℓ(-m) = |m| + 2 softplus(-|m|) grows with |m|."""
    return F.softplus(-margin)


def unhinged_loss(margin: torch.Tensor) -> torch.Tensor:
    """ℓ(m) = 1 - m (van Rooyen et al. 2015). Symmetric: ℓ(m) + ℓ(-m) = 2."""
    return 1 - margin


def sigmoid_loss(margin: torch.Tensor) -> torch.Tensor:
    """ℓ(m) = σ(-m). Symmetric: ℓ(m) + ℓ(-m) = 1."""
    return torch.sigmoid(-margin)


def ramp_loss(margin: torch.Tensor) -> torch.Tensor:
    """ℓ(m) = clip(½ - ½m, 0, 1). Symmetric: ℓ(m) + ℓ(-m) = 1."""
    return (0.5 - 0.5 * margin).clamp(0.0, 1.0)


def normalized_logistic_loss(margin: torch.Tensor) -> torch.Tensor:
    """ℓ(m) = log σ(m) / (log σ(m) + log σ(-m)) = softplus(-m) / (softplus(-m) + softplus(m)): the
    logistic loss normalised into a symmetric one (Ma et al. 2020's normalisation, which
    Tangkaratt, Charoenphakdee & Sugiyama's "Robust Imitation Learning from Noisy Demonstrations"
    notes makes the loss symmetric). Symmetric: ℓ(m) + ℓ(-m) = 1. The
    denominator is ≥ 2 log 2, so the ratio is always finite."""
    pos, neg = F.softplus(-margin), F.softplus(margin)
    return pos / (pos + neg)


def ap_loss(margin: torch.Tensor) -> torch.Tensor:
    """ℓ(m) = ½ normalized_logistic(m) + ½ sigmoid(m): the active-passive loss (Ma et al. 2020, "APL":
    an "active" normalised loss plus a "passive" one) that RIL-Co's reference code uses (its
    ``APL_Loss``, alpha = beta = ½, "NCE and RCE"; Tangkaratt et al. 2020). "AP" abbreviates
    active-passive, not average precision: the code computes no average precision. Symmetric:
    ℓ(m) + ℓ(-m) = 1."""
    return 0.5 * normalized_logistic_loss(margin) + 0.5 * sigmoid_loss(margin)


def wasserstein_loss(margin: torch.Tensor) -> torch.Tensor:
    """ℓ(m) = -m: the WGAN critic (Arjovsky et al. 2017; InfoGAIL's discriminator), whose balanced
    risk is -E_expert[z] + E_policy[z]. It is the unhinged loss minus 1 (same gradients), so it
    satisfies ℓ(m) + ℓ(-m) = 0 as well; unbounded below, it needs a Lipschitz constraint such as
    the gradient penalty (Gulrajani et al. 2017)."""
    return -margin


MARGIN_LOSSES = {
    "logistic": logistic_loss,
    "unhinged": unhinged_loss,
    "sigmoid": sigmoid_loss,
    "ramp": ramp_loss,
    "normalized_logistic": normalized_logistic_loss,
    "ap": ap_loss,
    "wasserstein": wasserstein_loss,
}

# ℓ(m) + ℓ(-m) for the symmetric losses (Charoenphakdee et al. 2019); "logistic" is not symmetric.
SYMMETRIC_LOSS_CONSTANTS = {
    "unhinged": 2.0,
    "sigmoid": 1.0,
    "ramp": 1.0,
    "normalized_logistic": 1.0,
    "ap": 1.0,
    "wasserstein": 0.0,
}


MarginLoss = Callable[[torch.Tensor], torch.Tensor]


def margin_loss_function(loss: str | MarginLoss) -> MarginLoss:
    """The margin loss ℓ named ``loss`` (a key of ``MARGIN_LOSSES``), or ``loss`` itself if it is
    callable: a function of the margins m [...] returning the per-sample losses ℓ(m) [...].

    Example:
        >>> margin_loss_function("sigmoid") is sigmoid_loss
        True
        >>> square = lambda m: (1 - m) ** 2
        >>> margin_loss_function(square) is square
        True
    """
    if callable(loss):
        return loss
    if loss not in MARGIN_LOSSES:
        raise ValueError(f"loss must be one of {sorted(MARGIN_LOSSES)} or a callable m -> per-sample loss ℓ(m), "
                         f"got {loss!r}")
    return MARGIN_LOSSES[loss]


def margin_loss(margin: torch.Tensor, loss: str | MarginLoss) -> torch.Tensor:
    """ℓ(m) elementwise for the classification loss ``loss``: a key of ``MARGIN_LOSSES`` or a
    callable (see :func:`margin_loss_function`).

    Example:
        >>> margin_loss(torch.tensor([0.0, 2.0]), "unhinged")
        tensor([ 1., -1.])
    """
    return margin_loss_function(loss)(margin)


def balanced_risk(
    expert_logits: torch.Tensor,
    policy_logits: torch.Tensor,
    loss: str | MarginLoss = "logistic",
    expert_weight: float = 1.0,
    policy_weight: float = 1.0,
) -> torch.Tensor:
    """The balanced risk w_E·mean ℓ(z_E) + w_π·mean ℓ(-z_π) (expert label +1, policy label -1),
    each group averaged on its own so unequal batch sizes do not reweight the classes (the
    balanced risk of "Robust Imitation Learning from Noisy Demonstrations"). ``loss`` is a name of
    ``MARGIN_LOSSES`` or a callable (:func:`margin_loss_function`). With weights ½, ½ and equal
    batch sizes, ``logistic`` is exactly ``BCEWithLogits`` on the concatenated batch;
    ``wasserstein`` gives -E_E[z] + E_π[z].

    Example:
        >>> balanced_risk(torch.zeros(4, 1), torch.zeros(2, 1), "sigmoid")
        tensor(1.)
    """
    expert_term = margin_loss(expert_logits, loss).mean()
    policy_term = margin_loss(-policy_logits, loss).mean()
    # A weight of 1 multiplies nothing (x · 1.0 == x exactly): skip the op and its backward.
    if expert_weight != 1.0:
        expert_term = expert_weight * expert_term
    if policy_weight != 1.0:
        policy_term = policy_weight * policy_term
    return expert_term + policy_term


def bernoulli_entropy(logits: torch.Tensor) -> torch.Tensor:
    """Entropy of Bernoulli(σ(z)), elementwise and stable: σ(z)·softplus(-z) + σ(-z)·softplus(z)."""
    return torch.sigmoid(logits) * F.softplus(-logits) + torch.sigmoid(-logits) * F.softplus(logits)


def interpolate(expert: torch.Tensor, policy: torch.Tensor, coefficient: torch.Tensor) -> torch.Tensor:
    """ε·expert + (1-ε)·policy with one coefficient ε per sample: ``coefficient`` has shape [n]
    and is broadcast over the trailing (feature) dimensions of the [n, ...] inputs."""
    eps = coefficient.reshape(coefficient.shape + (1,) * (expert.dim() - coefficient.dim()))
    return eps * expert + (1 - eps) * policy


def gradient_norm(logits: torch.Tensor, inputs: list[torch.Tensor], eps: float = 1e-12) -> torch.Tensor:
    """Per-sample norm ‖∇_x z(x)‖ [n] of logits [n] or [n, 1] w.r.t. the inputs ([n, ...] each,
    requiring grad): the input parts (observation, action, next observation) count as one
    vector x per sample. The graph is kept (``create_graph``) so a penalty on it trains the
    network; ``eps`` inside the square root keeps the gradient finite at a zero norm."""
    grads = torch.autograd.grad(logits.sum(), inputs, create_graph=True, allow_unused=True)
    if all(g is None for g in grads):
        raise ValueError(
            "gradient penalty: the logits do not depend differentiably on any input (is the observation "
            "encoder non-differentiable, e.g. the Doors egocentric encoder?); set gradient_penalty=0"
        )
    n = logits.shape[0]
    # An input the network reads through a non-differentiable encoder contributes no gradient.
    # (a [n, d] gradient is summed as it is: a reshape would add a node to the penalty's double backward)
    parts = [(g if g.dim() == 2 else g.reshape(n, -1)).pow(2).sum(-1) for g in grads if g is not None]
    squared = parts[0]
    for part in parts[1:]:
        squared = squared + part
    return (squared + eps).sqrt()


def gradient_penalty(logits: torch.Tensor, inputs: list[torch.Tensor], target: float = 1.0) -> torch.Tensor:
    """mean over samples of (‖∇_x z(x)‖ - target)²: WGAN-GP's penalty (Gulrajani et al. 2017) with
    the norm taken per sample (TorchRL's ``GAILLoss`` takes it per element). target=0 on expert
    inputs gives an R1-style penalty (Mescheder et al. 2018) without its ½ factor."""
    return (gradient_norm(logits, inputs) - target).pow(2).mean()


# ---------------------------------------------------------------------------------------------
# ValueDICE (Kostrikov, Nachum & Tompson 2020, "Imitation Learning via Off-Policy Distribution
# Matching"): the Donsker-Varadhan form of KL(d^π || d^E) through a ν-function
# ---------------------------------------------------------------------------------------------


def bellman_difference(nu: torch.Tensor, next_nu: torch.Tensor, gamma: float,
                       terminated: torch.Tensor | None = None) -> torch.Tensor:
    """x = ν(s, a) - γ (1 - terminated) ν(s', a'), a' ~ π(s'): ValueDICE's ν - B^π ν on one sample
    (no continuation after a termination, never after a truncation).

    Example:
        >>> bellman_difference(torch.tensor([1.0, 1.0]), torch.tensor([2.0, 2.0]), 0.5, torch.tensor([False, True]))
        tensor([0., 1.])
    """
    if terminated is not None:
        next_nu = torch.where(terminated.reshape(next_nu.shape), torch.zeros_like(next_nu), next_nu)
    return nu - gamma * next_nu


def valuedice_objective(expert_difference: torch.Tensor, initial_nu: torch.Tensor, gamma: float,
                        alpha: float = 0.0, replay_difference: torch.Tensor | None = None) -> torch.Tensor:
    """ValueDICE's J(π, ν) with replay regularisation α (eq. (16) of the paper):

        J = log E_{(1-α) d^E + α d^RB}[e^x] - (1 - α)(1 - γ) E_{s0, a0 ~ π}[ν(s0, a0)] - α E_{d^RB}[x],

    with x = :func:`bellman_difference` per sample ([n] each; the first term is a log-sum-exp with
    weight (1 - α)/n_E per expert sample and α/n_RB per replay sample). At ν's minimum
    J = -KL((1 - α) d^π + α d^RB || (1 - α) d^E + α d^RB): ν minimises J, π maximises it.
    α = 0 needs no replay samples.

    Example (x = 0 everywhere and ν(s0, a0) = 1: J = -(1 - γ)):
        >>> round(valuedice_objective(torch.zeros(3), torch.ones(3), gamma=0.9).item(), 6)
        -0.1
    """
    if not 0.0 <= alpha <= 1.0:
        raise ValueError(f"alpha must be in [0, 1], got {alpha!r}")
    terms = [expert_difference + math.log((1 - alpha) / expert_difference.numel())] if alpha < 1 else []
    linear = (1 - alpha) * (1 - gamma) * initial_nu.mean()
    if alpha > 0:
        if replay_difference is None:
            raise ValueError("alpha > 0 mixes in replay samples: pass replay_difference")
        terms.append(replay_difference + math.log(alpha / replay_difference.numel()))
        linear = linear + alpha * replay_difference.mean()
    return torch.logsumexp(torch.cat(terms), 0) - linear


class _ReverseGradient(torch.autograd.Function):
    @staticmethod
    def forward(ctx, x):
        return x.view_as(x)

    @staticmethod
    def backward(ctx, grad):
        return -grad


def reverse_gradient(x: torch.Tensor) -> torch.Tensor:
    """``x`` itself, whose gradient is negated on the way back (the gradient reversal of Ganin &
    Lempitsky 2015, "Unsupervised Domain Adaptation by Backpropagation"): in a min-max objective,
    what flows through it climbs the objective that the rest of the graph descends, so one backward
    pass gives both players their gradients.

    Example:
        >>> x = torch.tensor(2.0, requires_grad=True)
        >>> (reverse_gradient(x) ** 2).backward()
        >>> x.grad.item()
        -4.0
    """
    return _ReverseGradient.apply(x)


def orthogonal_regularization(weights: list[torch.Tensor]) -> torch.Tensor:
    """Σ_W ‖(W Wᵀ) ⊙ (1 - I)‖²_F over weight matrices W [out, in]: the orthogonality penalty
    (Brock et al. 2019, "Large Scale GAN Training") ValueDICE puts on its actor's hidden layers.

    Example:
        >>> orthogonal_regularization([torch.eye(2), torch.ones(2, 2)]).item()
        8.0
    """
    total = torch.zeros((), device=weights[0].device if weights else None)
    for weight in weights:
        gram = weight @ weight.T
        total = total + (gram * (1 - torch.eye(gram.shape[0], device=gram.device))).pow(2).sum()
    return total


IQ_VALUE_TERMS = ("online", "expert", "v0")
IQ_REGULARIZERS = ("chi2", "tv", "none")


def iq_learn_terms(expert: tuple[torch.Tensor, torch.Tensor, torch.Tensor],
                   policy: tuple[torch.Tensor, torch.Tensor, torch.Tensor] | None, *, gamma: float,
                   value: str = "online", regularizer: str = "chi2", chi2_coef: float = 0.5,
                   chi2_policy: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
    """IQ-Learn's inverse soft-Q objective (Garg et al. 2021), negated to be minimised, from each
    group's per-row ``(r, V(s), γ (1 − terminated) V(s'))`` with r = Q(s, a) − γ (1 − terminated) V(s')
    (r may be [K, N], a row per critic: its means are then over the critics too):

        loss_expert = −mean_expert[ r ]                                   (φ(r) = r: χ² adds the term below)
        loss_value  = mean_{expert ∪ policy}[ V(s) − γ (1 − terminated) V(s') ]   (value="online")
                    = mean_expert[ V(s) − γ (1 − terminated) V(s') ]              (value="expert", offline)
                    = (1 − γ) mean_expert[ V(s) ]                                 (value="v0", offline)
        loss_chi2   = mean_{expert ∪ policy}[ r² ] / (4 chi2_coef)                (regularizer="chi2")

    ``regularizer="tv"`` (or ``"none"``) leaves φ the identity, the total-variation form, without
    its range constraint. ``policy`` is ``None`` offline (``value`` "expert" or "v0"): every
    mean is then over the expert rows. ``chi2_policy``: the policy group's rewards that the χ² term
    reads in place of ``policy``'s own (the authors' ``method.regularize``: Q at the actor's fresh
    actions in the policy's states, where ``policy`` holds the replay rows' actions).

    Example:
        >>> r, v, nv = torch.tensor([1.0, 3.0]), torch.tensor([2.0, 2.0]), torch.tensor([0.5, 0.5])
        >>> {k: round(t.item(), 3) for k, t in iq_learn_terms((r, v, nv), None, gamma=0.9, value="v0").items()}
        {'loss_expert': -2.0, 'loss_value': 0.2, 'loss_chi2': 2.5}
    """
    if value not in IQ_VALUE_TERMS:
        raise ValueError(f"value must be one of {IQ_VALUE_TERMS}, got {value!r}")
    if regularizer not in IQ_REGULARIZERS:
        raise ValueError(f"regularizer must be one of {IQ_REGULARIZERS}, got {regularizer!r}")
    if policy is None and value == "online":
        raise ValueError("value='online' needs the policy group's rows (offline, use value='expert' or 'v0')")
    reward_e, value_e, next_e = expert
    groups = [expert] if policy is None else [expert, policy]
    out = {"loss_expert": -reward_e.mean()}
    if value == "online":
        out["loss_value"] = torch.cat([v - nv for _, v, nv in groups]).mean()
    elif value == "expert":
        out["loss_value"] = (value_e - next_e).mean()
    else:
        out["loss_value"] = (1 - gamma) * value_e.mean()
    if regularizer == "chi2":
        rewards = [r for r, _, _ in groups]
        if chi2_policy is not None:
            if policy is None:
                raise ValueError("chi2_policy replaces the policy group's rewards, which offline runs do not have")
            rewards[1] = chi2_policy
        out["loss_chi2"] = torch.cat([r.reshape(-1) for r in rewards]).pow(2).mean() / (4 * chi2_coef)
    return out


# ---------------------------------------------------------------------------------------------
# VILD: per-demonstrator Gaussian action noise and the posterior over the clean action
# ---------------------------------------------------------------------------------------------


def tanh_normal_rsample(
    loc: torch.Tensor,
    scale: torch.Tensor,
    noise: torch.Tensor,
    low: torch.Tensor | float | None = None,
    high: torch.Tensor | float | None = None,
) -> tuple[torch.Tensor, torch.Tensor]:
    """A reparameterised tanh-Gaussian sample and its log-density: with u = loc + scale·noise,
    a = low + (high - low)(tanh(u) + 1)/2 (``low``/``high`` None: the box [-1, 1]) and
    log q(a) = log N(u; loc, scale²) - Σ log|da/du|, summed over the last dimension. Taking the
    density at the pre-image it came from avoids the atanh of :func:`tanh_normal_log_prob`.

    Example:
        >>> a, log_q = tanh_normal_rsample(torch.zeros(2), torch.ones(2), torch.zeros(2), low=-2.0, high=2.0)
        >>> a.tolist(), round(log_q.item(), 4)  # 2·(-log √(2π)) - 2·log 2
        ([0.0, 0.0], -3.2242)
    """
    pre_tanh = loc + scale * noise
    log_det = tanh_log_abs_det_jacobian(pre_tanh)
    unit = torch.tanh(pre_tanh)
    if low is None and high is None:
        action = unit
    else:
        low = torch.as_tensor(-1.0 if low is None else low, dtype=loc.dtype, device=loc.device)
        high = torch.as_tensor(1.0 if high is None else high, dtype=loc.dtype, device=loc.device)
        half_range = (high - low) / 2
        action = low + half_range * (unit + 1)
        log_det = log_det + torch.log(half_range).expand_as(log_det)
    return action, normal_log_prob(loc, scale, pre_tanh) - log_det.sum(-1)


def gaussian_noise_log_likelihood(noisy: torch.Tensor, clean: torch.Tensor, log_variance: torch.Tensor) -> torch.Tensor:
    """VILD's noise model log p(u | a, k) = log N(u; a, diag(c_k)) [...] of noisy actions u
    [..., d] around clean ones a, with c_k = exp(``log_variance``) [..., d], summed over d:
    -½ Σ_d ((u_d - a_d)² / c_kd + log c_kd + log 2π).

    Example:
        >>> round(gaussian_noise_log_likelihood(torch.tensor([1.0]), torch.tensor([0.0]), torch.tensor([0.0])).item(), 4)
        -1.4189
    """
    return (-0.5 * ((noisy - clean).pow(2) * torch.exp(-log_variance) + log_variance) - _LOG_SQRT_2PI).sum(-1)


def demonstrator_importance_weights(noise_variance: torch.Tensor, frequencies: torch.Tensor) -> torch.Tensor:
    """VILD's truncated importance weights [K] of the demonstrators for the reward's expert term.
    VILD's code draws demonstrator k with probability p̃(k) ∝ 1 / mean_d c_kd (the less noisy,
    the likelier) instead of its data share p(k), and weights its samples min(1, p(k) / p̃(k));
    the expert term's expectation is then Σ_k min(p(k), p̃(k)) E_k[·]. On samples drawn by
    their data share, as a replay buffer draws them, the weight min(1, p̃(k) / p(k)) has that
    same expectation: the noisy demonstrators are down-weighted, the precise ones kept at 1.

    ``noise_variance`` [K, d] holds c_k, ``frequencies`` [K] the data shares p(k) (summing to 1).

    Example:
        >>> w = demonstrator_importance_weights(torch.tensor([[0.01], [0.01], [1.0]]), torch.tensor([0.5, 0.25, 0.25]))
        >>> [round(x, 3) for x in w.tolist()]
        [0.995, 1.0, 0.02]
    """
    if noise_variance.shape[:1] != frequencies.shape:
        raise ValueError(f"noise_variance {tuple(noise_variance.shape)} and frequencies {tuple(frequencies.shape)} "
                         f"must have one row per demonstrator")
    proposal = 1.0 / noise_variance.mean(-1)
    proposal = proposal / proposal.sum()
    return (proposal / frequencies).clamp(max=1.0)
