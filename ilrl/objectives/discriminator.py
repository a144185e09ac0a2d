"""The adversarial-imitation discriminator loss as a TorchRL loss module."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule

from ilrl.data import keys
from ilrl.modules.direct import direct_network
from ilrl.modules.discriminators import INPUTS, NEXT_OBSERVATION, DiscriminatorNet, input_keys, one_hot_action
from ilrl.objectives import functional as Fn

GP_MODES = ("interpolate", "expert")


class DiscriminatorLoss(LossModule):
    """Trains a discriminator between expert and policy transitions (GAIL, Ho & Ermon 2016; the
    symmetric losses of RIL-Co, Tangkaratt et al. 2020 / source 004; WGAN for InfoGAIL, Li et al.
    2017) on the logits it writes, **high = expert**.

    The input TensorDict holds two nested groups, ``("expert", ...)`` and ``("policy", ...)``, each
    a batch of transitions with the keys the discriminator reads (``observation``, ``action``,
    ``("next", "observation")`` depending on its ``input``); the groups may differ in batch size
    and shape (a [B, T] collector batch beside an [N] expert sample). With logits z and labels y
    (+1 expert, -1 policy), the classification term is the balanced risk

        loss_discriminator = expert_weight · mean_E ℓ(z) + policy_weight · mean_π ℓ(-z)

    for the margin loss ℓ named by ``loss`` (see :mod:`ilrl.objectives.functional`):
    ``logistic`` softplus(-m) (GAIL's BCE), ``unhinged`` 1 - m, ``sigmoid`` σ(-m), ``ramp``
    clip(½ - ½m, 0, 1), ``normalized_logistic``, ``ap`` (½ normalized_logistic + ½ sigmoid, the
    active-passive loss of RIL-Co's code; source 004's summary calls it "average precision"),
    ``wasserstein`` -m (the WGAN critic, -E_E[z] + E_π[z]). Symmetric (ℓ(m) + ℓ(-m) constant,
    ``functional.SYMMETRIC_LOSS_CONSTANTS``): all but ``logistic`` (``wasserstein`` trivially, being
    ``unhinged`` minus 1).

    Regularisers, each its own ``loss_*`` entry (present only when its coefficient is non-zero):

    * ``loss_gradient_penalty`` = gradient_penalty · mean_i (‖∇_x z(x_i)‖ - gp_target)², the norm
      taken **per sample** over all float inputs together (s, a, s'); x_i are interpolates
      ε_i·x_E + (1 - ε_i)·x_π with ε_i ~ U(0, 1) per sample (``gp_mode="interpolate"``, WGAN-GP,
      Gulrajani et al. 2017; the first min(N_E, N_π) samples of the flattened groups are paired),
      or the expert inputs themselves (``gp_mode="expert"``; with gp_target=0 an R1 penalty,
      Mescheder et al. 2018). Discrete actions are interpolated as one-hot vectors; non-float
      inputs the network cannot differentiate (e.g. a termination flag) take each sample's nearer
      endpoint.
    * ``loss_entropy`` = -entropy_bonus · mean H(Bernoulli(σ(z))) over both groups (the logit
      entropy bonus of OpenAI Baselines' GAIL adversary, its ``entcoeff``): a negative loss that keeps D from saturating.
    * ``loss_weight_decay`` = weight_decay · ½ Σ_θ ‖θ‖² over the discriminator's parameters (its
      gradient is weight_decay · θ, what ``torch.optim.SGD(weight_decay=...)`` adds).

    Detached diagnostics: ``expert_accuracy`` (z_E > 0), ``policy_accuracy`` (z_π < 0),
    ``expert_logit_mean``, ``policy_logit_mean``, plus ``gradient_norm`` and ``entropy`` when
    their terms are on. ``diagnostics=False`` leaves them out (the ``loss_*`` terms are the same):
    a loop that logs one step in several skips their ops on the others (about 3% of a 64x64 step
    with gradient penalty, BENCHMARKS.md, GAIL-PPO, session 13).

    Why not torchrl's ``GAILLoss``: it applies BCE to probabilities under ``d_logits``, takes the
    penalty's norm per element, has no state-only inputs, no loss choice and no AIRL.

    Args:
        discriminator: a TensorDictModule writing ``logits`` [..., 1] from the group keys
            (:func:`ilrl.modules.make_discriminator`); shared with
            :class:`~ilrl.rewards.DiscriminatorReward`.
        loss: the margin loss name.
        gradient_penalty, gp_target, gp_mode: see above.
        entropy_bonus, weight_decay: see above.
        input: ``"state"``, ``"state_action"``, ``"state_next"`` or ``"state_action_next"``; when
            given, the discriminator's in_keys must be the keys it names (after ``set_keys``);
            ``None`` takes whatever the discriminator reads.
        expert_weight, policy_weight: the balanced-risk weights.
        diagnostics: compute the detached diagnostics (an attribute; :class:`~ilrl.rl.DiscriminatorTrainer`
            turns it off for the steps it does not report).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from ilrl.modules.discriminators import make_discriminator
        >>> disc = make_discriminator(3, 2, input="state_action")
        >>> loss = DiscriminatorLoss(disc, loss="logistic", gradient_penalty=10.0)
        >>> group = lambda n: TensorDict({"observation": torch.randn(n, 3), "action": torch.randn(n, 2)}, [n])
        >>> out = loss(TensorDict({"expert": group(8), "policy": group(6)}, []))
        >>> sorted(out.keys())  # doctest: +NORMALIZE_WHITESPACE
        ['expert_accuracy', 'expert_logit_mean', 'gradient_norm', 'loss_discriminator',
         'loss_gradient_penalty', 'policy_accuracy', 'policy_logit_mean']
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads; change them with ``set_keys``.

        Attributes:
            expert, policy: the two nested groups of the input TensorDict.
            observation, action, next_observation: where each group holds s, a and s' (what
                ``input`` names; the discriminator must read these keys).
            logits: the discriminator's output key.
        """

        expert: NestedKey = keys.EXPERT
        policy: NestedKey = keys.POLICY
        observation: NestedKey = keys.OBSERVATION
        action: NestedKey = keys.ACTION
        next_observation: NestedKey = NEXT_OBSERVATION
        logits: NestedKey = keys.LOGITS

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(
        self,
        discriminator: TensorDictModuleBase,
        *,
        loss: str = "logistic",
        gradient_penalty: float = 0.0,
        gp_target: float = 1.0,
        gp_mode: str = "interpolate",
        entropy_bonus: float = 0.0,
        weight_decay: float = 0.0,
        input: str | None = None,
        expert_weight: float = 1.0,
        policy_weight: float = 1.0,
        diagnostics: bool = True,
    ):
        if loss not in Fn.MARGIN_LOSSES:
            raise ValueError(f"loss must be one of {sorted(Fn.MARGIN_LOSSES)}, got {loss!r}")
        if gp_mode not in GP_MODES:
            raise ValueError(f"gp_mode must be one of {GP_MODES}, got {gp_mode!r}")
        if input is not None and input not in INPUTS:
            raise ValueError(f"input must be one of {sorted(INPUTS)} or None, got {input!r}")
        for name, value in (
            ("gradient_penalty", gradient_penalty),
            ("gp_target", gp_target),
            ("entropy_bonus", entropy_bonus),
            ("weight_decay", weight_decay),
            ("expert_weight", expert_weight),
            ("policy_weight", policy_weight),
        ):
            if value < 0:
                raise ValueError(f"{name} must be >= 0, got {value}")
        super().__init__()
        self._set_deprecated_ctor_keys()
        self.discriminator = discriminator
        self.loss = loss
        self.gradient_penalty = float(gradient_penalty)
        self.gp_target = float(gp_target)
        self.gp_mode = gp_mode
        self.entropy_bonus = float(entropy_bonus)
        self.weight_decay = float(weight_decay)
        self.input = input
        self.expert_weight = float(expert_weight)
        self.policy_weight = float(policy_weight)
        self.diagnostics = bool(diagnostics)
        self._check_input_keys()

    # -- keys ---------------------------------------------------------------------------------

    @property
    def in_keys(self) -> list:
        """The nested keys the loss reads: each group's copy of the discriminator's in_keys."""
        groups = (self.tensor_keys.expert, self.tensor_keys.policy)
        return [(*keys.as_tuple(group), *keys.as_tuple(key)) for group in groups for key in self.discriminator.in_keys]

    def _no_gradient_keys(self) -> set:
        """Float inputs that are data, not features: excluded from the gradient penalty."""
        return set()

    def _check_input_keys(self) -> None:
        if self.input is None:
            return
        expected = input_keys(
            self.input,
            observation_key=self.tensor_keys.observation,
            action_key=self.tensor_keys.action,
            next_observation_key=self.tensor_keys.next_observation,
        )
        if list(self.discriminator.in_keys) != expected:
            raise ValueError(
                f"input={self.input!r} reads {expected}, but the discriminator reads "
                f"{list(self.discriminator.in_keys)}: build it with the same input and keys, or pass input=None"
            )

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        self._check_input_keys()

    # -- data ---------------------------------------------------------------------------------
    # The hot path works on plain tensors, one column per discriminator input key, in in_keys
    # order: selecting, flattening, interpolating and concatenating TensorDicts costs more than
    # the small MLPs of adversarial imitation (the update must keep up with a plain PyTorch loop).

    def _prepare(self, group: TensorDictBase) -> list[torch.Tensor]:
        """The discriminator's inputs of one group as columns [n, ...], the group's batch dims
        flattened into n, discrete actions one-hot encoded (so groups and interpolates concatenate
        with one dtype)."""
        batch_dims = group.batch_dims
        one_hot_sizes = getattr(self.discriminator, "one_hot_sizes", {})
        columns = []
        for key in self.discriminator.in_keys:
            x = group.get(key)
            if batch_dims != 1:  # a [B, T] collector batch, or a group built without batch_size
                x = x.reshape(-1, *x.shape[max(batch_dims, 1) :])
            if key in one_hot_sizes:
                x = one_hot_action(x, one_hot_sizes[key], columns[0] if columns else None)
            columns.append(x)
        return columns

    def _flat_mlp(self, expert: list[torch.Tensor], policy: list[torch.Tensor]) -> torch.nn.Module | None:
        """The MLP of a :class:`~ilrl.modules.discriminators.DiscriminatorNet` that only concatenates
        its inputs (no encoder, no one-hot actions), when every input column is a float of one dtype:
        the loss then concatenates each group's columns once, interpolates that one tensor and takes
        the penalty's gradient w.r.t. it. Same logits, points and per-sample norms as the per-key
        columns (the norm's sum of squares in another order), with fewer ops and a smaller graph."""
        network = direct_network(self.discriminator, self.tensor_keys.logits)
        if (
            not isinstance(network, DiscriminatorNet)
            or network.encoder is not None
            or network.n_actions is not None
            or self._no_gradient_keys()
        ):
            return None
        dtype = expert[0].dtype
        if not dtype.is_floating_point or any(x.dtype != dtype for x in (*expert, *policy)):
            return None
        return network.mlp

    def _penalty_inputs(
        self, expert: list[torch.Tensor], policy: list[torch.Tensor], flat: bool = False
    ) -> tuple[list[torch.Tensor], list[torch.Tensor]]:
        """The points x_i the gradient penalty is taken at (columns), and the float leaves requiring
        grad; ``flat``: one column holding all the inputs side by side (see :meth:`_flat_mlp`)."""
        no_grad = self._no_gradient_keys()
        if self.gp_mode == "expert":
            points = list(expert)
        else:
            n = min(expert[0].shape[0], policy[0].shape[0])
            eps = torch.rand(n, device=expert[0].device)
            points = []
            for x_e, x_p in zip(expert, policy):
                if x_e.shape[0] != n or x_p.shape[0] != n:
                    x_e, x_p = x_e[:n], x_p[:n]
                if x_e.is_floating_point():
                    points.append(Fn.interpolate(x_e, x_p, eps.to(x_e.dtype)))
                else:  # flags and indices: each sample takes its nearer endpoint
                    near = (eps >= 0.5).reshape((n,) + (1,) * (x_e.dim() - 1))
                    points.append(torch.where(near, x_e, x_p))
        leaves = []
        for i, key in enumerate([None] if flat else self.discriminator.in_keys):
            if points[i].is_floating_point() and key not in no_grad:
                points[i] = points[i].detach().requires_grad_(True)
                leaves.append(points[i])
        if not leaves:
            raise ValueError("the gradient penalty needs at least one float input of the discriminator")
        return points, leaves

    def _logits(self, columns: list[torch.Tensor], flat_mlp: torch.nn.Module | None = None) -> torch.Tensor:
        """The discriminator's logits on input columns (on the one concatenated column with ``flat_mlp``)."""
        if flat_mlp is not None:
            return flat_mlp(columns[0])
        disc = self.discriminator
        network = direct_network(disc, self.tensor_keys.logits)
        if network is not None:
            return network(*columns)
        batch = TensorDict({}, batch_size=columns[0].shape[:1])
        for key, column in zip(disc.in_keys, columns):
            batch.set(key, column)
        return disc(batch).get(self.tensor_keys.logits)

    # -- loss ---------------------------------------------------------------------------------

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        expert = self._prepare(tensordict.get(self.tensor_keys.expert))
        policy = self._prepare(tensordict.get(self.tensor_keys.policy))
        flat_mlp = self._flat_mlp(expert, policy)
        if flat_mlp is not None:
            expert, policy = [torch.cat(expert, -1)], [torch.cat(policy, -1)]
        leaves = points = None
        grad_enabled = torch.is_grad_enabled()
        if self.gradient_penalty:
            points, leaves = self._penalty_inputs(expert, policy, flat=flat_mlp is not None)
        if self.gradient_penalty and self.gp_mode == "expert":
            parts = [points, policy]
        elif self.gradient_penalty and grad_enabled:
            parts = [expert, policy, points]
        else:
            parts = [expert, policy]
        # One forward pass over everything: the MLP is row-wise, so the split logits are exactly
        # those of separate passes.
        columns = [torch.cat(column, 0) for column in zip(*parts)]
        logits = self._logits(columns, flat_mlp)
        chunks = logits.split([part[0].shape[0] for part in parts], 0)
        z_expert, z_policy = chunks[0], chunks[1]

        out = {
            "loss_discriminator": Fn.balanced_risk(
                z_expert, z_policy, self.loss, self.expert_weight, self.policy_weight
            ),
        }
        if self.gradient_penalty:
            if grad_enabled:
                z_points = chunks[0] if self.gp_mode == "expert" else chunks[2]
                norm = Fn.gradient_norm(z_points, leaves)
            else:  # evaluated under no_grad: the penalty's value still needs the input gradient
                with torch.enable_grad():
                    norm = Fn.gradient_norm(self._logits(points, flat_mlp), leaves).detach()
            out["loss_gradient_penalty"] = self.gradient_penalty * (norm - self.gp_target).pow(2).mean()
            if self.diagnostics:
                out["gradient_norm"] = norm.mean().detach()
        if self.entropy_bonus:
            entropy = Fn.bernoulli_entropy(torch.cat([z_expert, z_policy], 0)).mean()
            out["loss_entropy"] = -self.entropy_bonus * entropy
            if self.diagnostics:
                out["entropy"] = entropy.detach()
        if self.weight_decay:
            squared = sum(p.pow(2).sum() for p in self.discriminator.parameters())
            out["loss_weight_decay"] = 0.5 * self.weight_decay * squared
        if self.diagnostics:
            z_expert, z_policy = z_expert.detach(), z_policy.detach()
            out["expert_accuracy"] = (z_expert > 0).float().mean()
            out["policy_accuracy"] = (z_policy < 0).float().mean()
            out["expert_logit_mean"] = z_expert.mean()
            out["policy_logit_mean"] = z_policy.mean()
        return TensorDict(out, batch_size=[])
