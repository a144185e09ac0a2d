"""VILD's losses (the reward, the posterior over clean actions, the demonstrators' noise) as one
TorchRL loss module."""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from tensordict.utils import NestedKey
from torch import nn
from torchrl.objectives import LossModule

from ilrl.data import keys
from ilrl.modules.discriminators import NEXT_OBSERVATION
from ilrl.objectives import functional as Fn
from ilrl.objectives.discriminator import DiscriminatorLoss


def demonstrator_frequencies(demonstrator: torch.Tensor, n_demonstrators: int | None = None) -> torch.Tensor:
    """The data share p(k) [K] of each demonstrator in a set's ``demonstrator`` column (what
    uniform sampling of transitions draws each k with), for :class:`VILDLoss`.

    Example:
        >>> demonstrator_frequencies(torch.tensor([0, 0, 1, 2])).tolist()
        [0.5, 0.25, 0.25]
    """
    counts = torch.bincount(demonstrator.reshape(-1).long(), minlength=n_demonstrators or 0).double()
    if n_demonstrators is not None and counts.numel() > n_demonstrators:
        raise ValueError(f"the demonstrator ids reach {counts.numel() - 1}, beyond n_demonstrators={n_demonstrators}")
    if (counts == 0).any():
        raise ValueError(f"demonstrator(s) {(counts == 0).nonzero().flatten().tolist()} have no transition")
    return (counts / counts.sum()).float()


class VILDLoss(LossModule):
    """VILD (Tangkaratt, Han, Khan & Sugiyama 2020, "Variational Imitation Learning with
    Diverse-quality Demonstrations"): imitation from K demonstrators of unknown, different
    quality, each of whom records a noisy version u of the expert's action a,

        p_ω(u | a, k) = N(u; a, diag(c_k)),   c_k ∈ R^d learned per demonstrator (the noise model),

    with a variational posterior q_ψ(a | s, u, k) over the clean action
    (:func:`~ilrl.modules.make_clean_action_posterior`) and a reward network r_φ(s, a)
    (discriminator logits, **high = expert**) trained so that the learner π matches the
    estimated clean expert. Per call, on expert rows (s, u, k) and policy rows (s, a), with one
    reparameterised sample ã ~ q_ψ(· | s, u, k) per expert row:

    * ``loss_discriminator`` = mean_E[w_k ℓ(z(s, ã))] + mean_π[ℓ(-z(s, a))], ã detached: the
      discriminator loss of :class:`DiscriminatorLoss` (margin loss ℓ, ``logistic`` = GAIL's BCE)
      with the denoised expert actions, each weighted by VILD's truncated importance weight w_k
      (:func:`~ilrl.objectives.functional.demonstrator_importance_weights`: the noisier the
      demonstrator, the lower; 1 for all with ``importance_weighting=False``);
    * ``loss_gradient_penalty`` (when on) as in :class:`DiscriminatorLoss`, on (s, ã) and π's rows;
    * ``loss_posterior`` = -mean_E[β r(s, ã) + log p_ω(u | ã, k) - α log q_ψ(ã | s, u, k)] · c_min / d,
      the evidence lower bound VILD maximises over ψ, with r = ``reward`` form of the logit (the
      policy's reward) under a frozen φ and c_k detached; α is ``posterior_entropy_coef`` and β
      ``posterior_reward_coef`` (1; VILD's code: 1 / ``psi_coef``, 1 by default). As in
      VILD's code the terms are means over the d action dimensions and the loss is scaled by
      the smallest noise variance c_min (detached), so that its gradients keep one magnitude
      while the precise demonstrators' c_k shrink;
    * ``loss_noise`` = -mean_E[log p_ω(u | ã, k)] / d with ã detached: the maximum-likelihood
      step of the noise model; for fixed ã its minimiser c_kd is the mean of (u_d - ã_d)² over
      demonstrator k's rows (the variance of its residuals).

    The four terms touch disjoint parameters (φ; ψ; ω), so their sum trains each on its own
    with one optimizer (param groups may give each its own learning rate: :attr:`networks`).

    Detached diagnostics: ``expert_accuracy``, ``policy_accuracy``, ``expert_logit_mean``,
    ``policy_logit_mean`` (as :class:`DiscriminatorLoss`'s, the expert ones on (s, ã)),
    ``gradient_norm`` (penalty on), ``noise_std_<k>`` (the learned noise standard deviation of
    demonstrator k, √c_k averaged over action dimensions), ``importance_weight_mean`` (of the
    expert rows), ``posterior_shift`` (mean |ã - u|) and ``posterior_scale`` (the posterior's
    mean pre-tanh scale).

    The policy's reward reads the discriminator itself (:class:`~ilrl.rewards.DiscriminatorReward`
    with the same ``reward`` form).

    Args:
        discriminator: r_φ, a TensorDictModule writing ``logits`` [..., 1] from the state and the
            action (``input`` ``state_action`` or ``state_action_next``).
        posterior: q_ψ, a TensorDictModule reading ``observation``, ``action`` (u) and
            ``demonstrator`` and writing ``clean_action_loc`` and ``clean_action_scale``.
        n_demonstrators: K.
        action_dim: d.
        low: the low end of the action box q_ψ's tanh maps to (None with ``high`` None: [-1, 1]).
        high: its high end.
        loss: the discriminator's margin loss (as :class:`DiscriminatorLoss`).
        reward: the reward form of the logit in the posterior's bound (``gail``, ``airl``, ...:
            :func:`ilrl.rewards.functional.reward_function`); give the policy's reward the same.
        demonstrator_frequencies: p(k) [K] for the importance weights
            (:func:`demonstrator_frequencies` of the set; default uniform).
        importance_weighting: weight the expert term by w_k (VILD's default, truncated IS).
        posterior_entropy_coef: α (VILD's code: the RL learner's entropy coefficient, 1e-4).
        posterior_reward_coef: β, the weight of the reward (the prior over clean actions) in the
            posterior's bound.
        initial_noise_std: √c_k at the start, every k and dimension (VILD's code: c = e^-1).
        min_noise_std: a floor on √c_k, so the precise demonstrators' 1/c_k stays finite.
        gradient_penalty: as in :class:`DiscriminatorLoss` (VILD's code: 10).
        gp_target: as in :class:`DiscriminatorLoss`.
        gp_mode: as in :class:`DiscriminatorLoss`.

    Raises (on a call): ``KeyError`` naming a missing group or a missing key of the expert
    group (``demonstrator`` among them); ``ValueError`` for a demonstrator id outside [0, K).

    Example:
        >>> from ilrl.modules import make_clean_action_posterior, make_discriminator
        >>> loss = VILDLoss(make_discriminator(3, 2), make_clean_action_posterior(3, 2, 4), n_demonstrators=4,
        ...                 action_dim=2, gradient_penalty=10.0)
        >>> expert = TensorDict({"observation": torch.randn(8, 3), "action": torch.rand(8, 2) * 2 - 1,
        ...                      "demonstrator": torch.randint(4, (8,))}, [8])
        >>> policy = TensorDict({"observation": torch.randn(8, 3), "action": torch.rand(8, 2) * 2 - 1}, [8])
        >>> out = loss(TensorDict({"expert": expert, "policy": policy}, []))
        >>> [k for k in out.keys() if k.startswith("loss_")]
        ['loss_discriminator', 'loss_gradient_penalty', 'loss_posterior', 'loss_noise']
        >>> round(out["noise_std_0"].item(), 3)  # e^-1/2, before any update
        0.607
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads; change them with ``set_keys``.

        Attributes:
            expert, policy: the two nested groups of the input TensorDict.
            observation, action, next_observation: where each group holds s, a (u in the expert
                group) and s'.
            demonstrator: where the expert group holds k (int64).
            logits: the discriminator's output key.
            clean_action_loc, clean_action_scale: the posterior's output keys.
        """

        expert: NestedKey = keys.EXPERT
        policy: NestedKey = keys.POLICY
        observation: NestedKey = keys.OBSERVATION
        action: NestedKey = keys.ACTION
        next_observation: NestedKey = NEXT_OBSERVATION
        demonstrator: NestedKey = keys.DEMONSTRATOR
        logits: NestedKey = keys.LOGITS
        clean_action_loc: NestedKey = keys.CLEAN_ACTION_LOC
        clean_action_scale: NestedKey = keys.CLEAN_ACTION_SCALE

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(
        self,
        discriminator: TensorDictModuleBase,
        posterior: TensorDictModuleBase,
        *,
        n_demonstrators: int,
        action_dim: int,
        low: torch.Tensor | float | None = None,
        high: torch.Tensor | float | None = None,
        loss: str | Fn.MarginLoss = "logistic",
        reward: str = "gail",
        demonstrator_frequencies: torch.Tensor | None = None,
        importance_weighting: bool = True,
        posterior_entropy_coef: float = 1e-4,
        posterior_reward_coef: float = 1.0,
        initial_noise_std: float = math.exp(-0.5),
        min_noise_std: float = 1e-3,
        gradient_penalty: float = 0.0,
        gp_target: float = 1.0,
        gp_mode: str = "interpolate",
    ):
        if n_demonstrators < 1 or action_dim < 1:
            raise ValueError(f"n_demonstrators and action_dim must be >= 1, got {n_demonstrators} and {action_dim}")
        if not 0 < min_noise_std < initial_noise_std:
            raise ValueError(f"need 0 < min_noise_std < initial_noise_std, got {min_noise_std} and {initial_noise_std}")
        if posterior_entropy_coef < 0:
            raise ValueError(f"posterior_entropy_coef must be >= 0, got {posterior_entropy_coef}")
        from ilrl.rewards.functional import reward_function  # here: ilrl.rewards imports this package

        super().__init__()
        self._set_deprecated_ctor_keys()
        self.risk = DiscriminatorLoss(discriminator, loss=loss, gradient_penalty=gradient_penalty, gp_target=gp_target,
                                      gp_mode=gp_mode)
        if keys.ACTION not in self.risk.discriminator.in_keys:
            raise ValueError(f"VILD's reward reads the action: the discriminator reads {discriminator.in_keys}")
        self.posterior = posterior
        self.n_demonstrators, self.action_dim = int(n_demonstrators), int(action_dim)
        self.low, self.high = low, high
        self.reward_form = reward
        self._reward = reward_function(reward)
        self.importance_weighting = bool(importance_weighting)
        self.posterior_entropy_coef = float(posterior_entropy_coef)
        self.posterior_reward_coef = float(posterior_reward_coef)
        self.gradient_penalty = float(gradient_penalty)
        self.min_log_variance = 2 * math.log(min_noise_std)
        # log c_kd: a log keeps c positive without a clamp on the way up (VILD's code).
        self.noise_log_variance = nn.Parameter(torch.full((self.n_demonstrators, self.action_dim),
                                                          2 * math.log(initial_noise_std)))
        if demonstrator_frequencies is None:
            demonstrator_frequencies = torch.full((self.n_demonstrators,), 1.0 / self.n_demonstrators)
        demonstrator_frequencies = torch.as_tensor(demonstrator_frequencies, dtype=torch.float32)
        if demonstrator_frequencies.shape != (self.n_demonstrators,) or not torch.isclose(
                demonstrator_frequencies.sum(), torch.tensor(1.0)) or (demonstrator_frequencies <= 0).any():
            raise ValueError(f"demonstrator_frequencies must be {self.n_demonstrators} positive shares summing to 1, "
                             f"got {demonstrator_frequencies.tolist()}")
        self.register_buffer("demonstrator_frequencies", demonstrator_frequencies)

    @property
    def discriminator(self) -> TensorDictModuleBase:
        return self.risk.discriminator

    @property
    def networks(self) -> dict[str, list[nn.Parameter]]:
        """The parameters of each part, for one optimizer's param groups: ``discriminator`` (φ),
        ``posterior`` (ψ) and ``noise`` (ω, the log-variances)."""
        return {"discriminator": list(self.discriminator.parameters()), "posterior": list(self.posterior.parameters()),
                "noise": [self.noise_log_variance]}

    @property
    def in_keys(self) -> list:
        expert = [*self.posterior.in_keys, *(k for k in self.discriminator.in_keys if k not in self.posterior.in_keys)]
        return ([(*keys.as_tuple(self.tensor_keys.expert), *keys.as_tuple(k)) for k in expert]
                + [(*keys.as_tuple(self.tensor_keys.policy), *keys.as_tuple(k)) for k in self.discriminator.in_keys])

    @property
    def out_keys(self) -> list[str]:
        names = ["loss_discriminator"] + (["loss_gradient_penalty"] if self.gradient_penalty else [])
        names += ["loss_posterior", "loss_noise", "expert_accuracy", "policy_accuracy", "expert_logit_mean",
                  "policy_logit_mean"] + (["gradient_norm"] if self.gradient_penalty else [])
        return names + [f"noise_std_{k}" for k in range(self.n_demonstrators)] + [
            "importance_weight_mean", "posterior_shift", "posterior_scale"]

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        self.risk.set_keys(**{k: getattr(self.tensor_keys, k) for k in
                              ("expert", "policy", "observation", "action", "next_observation", "logits")})

    def log_variance(self) -> torch.Tensor:
        """log c [K, d], floored at 2·log(min_noise_std)."""
        return self.noise_log_variance.clamp(min=self.min_log_variance)

    def noise_std(self) -> torch.Tensor:
        """The learned noise standard deviation √c_k [K, d] of each demonstrator (detached)."""
        return self.log_variance().detach().mul(0.5).exp()

    def importance_weights(self) -> torch.Tensor:
        """w_k [K] (detached): :func:`~ilrl.objectives.functional.demonstrator_importance_weights`
        of the current noise variances, or ones without ``importance_weighting``."""
        if not self.importance_weighting:
            return torch.ones(self.n_demonstrators, device=self.noise_log_variance.device)
        return Fn.demonstrator_importance_weights(self.log_variance().detach().exp(), self.demonstrator_frequencies)

    # -- data ---------------------------------------------------------------------------------

    def _expert_columns(self, expert: TensorDictBase) -> tuple[TensorDictBase, torch.Tensor, torch.Tensor]:
        """The expert group flattened to [n], its noisy actions u [n, d] and demonstrators k [n]."""
        needed = list(dict.fromkeys([*self.posterior.in_keys, *self.discriminator.in_keys,
                                     self.tensor_keys.action, self.tensor_keys.demonstrator]))
        present = set(expert.keys(True, True))
        missing = [key for key in needed if key not in present]
        if missing:
            raise KeyError(f"VILD's expert group {self.tensor_keys.expert!r} lacks {missing} (it reads {needed}: "
                           f"the demonstrator id comes from noisy_demonstrations(label_demonstrators=True); "
                           f"the group holds {sorted(map(str, present))})")
        flat = expert.select(*needed).reshape(-1)
        demonstrator = flat.get(self.tensor_keys.demonstrator).reshape(-1).long()
        if demonstrator.numel() and (demonstrator.min() < 0 or demonstrator.max() >= self.n_demonstrators):
            raise ValueError(f"demonstrator ids must be in [0, {self.n_demonstrators}), got "
                             f"[{int(demonstrator.min())}, {int(demonstrator.max())}]")
        return flat, flat.get(self.tensor_keys.action), demonstrator

    def sample_clean_actions(self, expert: TensorDictBase, noise: torch.Tensor | None = None
                             ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """One reparameterised sample ã ~ q_ψ(· | s, u, k) [n, d] per row of a flat expert group, its
        log q_ψ(ã | s, u, k) [n] and the posterior's pre-tanh scale [n, d]; ``noise`` [n, d] is the
        standard normal draw (default: from the global torch RNG)."""
        out = self.posterior(expert.select(*self.posterior.in_keys).clone(False))
        loc, scale = out.get(self.tensor_keys.clean_action_loc), out.get(self.tensor_keys.clean_action_scale)
        noise = torch.randn_like(loc) if noise is None else noise
        clean, log_q = Fn.tanh_normal_rsample(loc, scale, noise, self.low, self.high)
        return clean, log_q, scale

    def posterior_mode(self, expert: TensorDictBase) -> torch.Tensor:
        """The posterior's mode-like point, the tanh of its pre-tanh mean mapped to the box [n, d]."""
        flat, _, _ = self._expert_columns(expert)
        loc = self.posterior(flat.select(*self.posterior.in_keys).clone(False)).get(self.tensor_keys.clean_action_loc)
        return Fn.tanh_normal_rsample(loc, torch.ones_like(loc), torch.zeros_like(loc), self.low, self.high)[0]

    def posterior_cloning_loss(self, tensordict: TensorDictBase) -> TensorDict:
        """``loss_posterior_cloning`` = mean ½‖mode(q_ψ) - u‖² over the expert group: VILD's
        warm start of q_ψ (its code: 1,000 such steps), so that ã starts at the recorded u."""
        expert = tensordict.get(self.tensor_keys.expert, None)
        if expert is None:
            raise KeyError(f"posterior_cloning_loss reads the {self.tensor_keys.expert!r} group, which the input lacks")
        _, noisy, _ = self._expert_columns(expert)
        return TensorDict({"loss_posterior_cloning": 0.5 * (self.posterior_mode(expert) - noisy).pow(2).mean()}, [])

    # -- loss ---------------------------------------------------------------------------------

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        expert_group, policy = self.risk.groups(tensordict)
        expert, noisy, demonstrator = self._expert_columns(expert_group)
        clean, log_q, scale = self.sample_clean_actions(expert)
        log_variance = self.log_variance()
        d = self.action_dim

        # ψ: the bound with φ frozen (no gradient into the discriminator) and c detached.
        denoised = expert.select(*self.discriminator.in_keys).clone(False)
        denoised.set(self.tensor_keys.action, clean)
        frozen = TensorDict.from_module(self.discriminator).detach()
        with frozen.to_module(self.discriminator):
            reward = self._reward(self.risk.logits(denoised)).reshape(-1)
        fixed_log_variance = log_variance.detach()[demonstrator]
        bound = (self.posterior_reward_coef * reward - self.posterior_entropy_coef * log_q
                 + Fn.gaussian_noise_log_likelihood(noisy, clean, fixed_log_variance)) / d
        loss_posterior = -bound.mean() * fixed_log_variance.exp().min()

        # ω: maximum likelihood of u around the detached ã.
        clean = clean.detach()
        loss_noise = -Fn.gaussian_noise_log_likelihood(noisy, clean, log_variance[demonstrator]).mean() / d

        # φ: the weighted discriminator risk on (s, ã) against π.
        denoised.set(self.tensor_keys.action, clean)
        points = self.risk.penalty_points(denoised, policy) if self.gradient_penalty else None
        grad_enabled = torch.is_grad_enabled()
        groups = [denoised, policy] + ([points] if points is not None and grad_enabled else [])
        z = self.risk.logits(*groups)
        z_expert, z_policy = z[0], z[1]
        weight = self.importance_weights()[demonstrator]
        out = {"loss_discriminator": (weight * self.risk.margin_loss(z_expert).reshape(-1)).mean()
               + self.risk.margin_loss(-z_policy).mean()}
        if points is not None:
            penalty, norm = self.risk.gradient_penalty_loss(points, z[2] if grad_enabled else None)
            out["loss_gradient_penalty"] = penalty
        out["loss_posterior"] = loss_posterior
        out["loss_noise"] = loss_noise
        out.update(self.risk.logit_diagnostics(z_expert, z_policy))
        if points is not None:
            out["gradient_norm"] = norm.mean().detach()
        for k, std in enumerate(self.noise_std().mean(-1)):
            out[f"noise_std_{k}"] = std
        out["importance_weight_mean"] = weight.mean()
        out["posterior_shift"] = (clean - noisy).abs().mean()
        out["posterior_scale"] = scale.detach().mean()
        return TensorDict(out, batch_size=[])
