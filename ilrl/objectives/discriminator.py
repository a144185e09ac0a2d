"""The adversarial-imitation discriminator loss as a TorchRL loss module."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule

from ilrl.data import keys
from ilrl.fast.direct import direct_network
from ilrl.modules.discriminators import INPUTS, NEXT_OBSERVATION, DiscriminatorNet, input_keys, one_hot_action
from ilrl.objectives import functional as Fn

GP_MODES = ("interpolate", "expert")


class DiscriminatorLoss(LossModule):
    """Trains a discriminator between expert and policy transitions (GAIL, Ho & Ermon 2016; the
    symmetric losses of RIL-Co, Tangkaratt, Charoenphakdee & Sugiyama, "Robust Imitation Learning
    from Noisy Demonstrations"; WGAN for InfoGAIL, Li et al. 2017) on the logits it writes,
    **high = expert**.

    The input TensorDict holds two nested groups, ``("expert", ...)`` and ``("policy", ...)``, each
    a batch of transitions with the keys the discriminator reads (``observation``, ``action``,
    ``("next", "observation")`` depending on its ``input``); the groups may differ in batch size
    and shape (a [B, T] collector batch beside an [N] expert sample). With logits z and labels y
    (+1 expert, -1 policy), the classification term is the balanced risk

        loss_discriminator = expert_weight · mean_E ℓ(z) + policy_weight · mean_π ℓ(-z)

    for the margin loss ℓ given by ``loss`` (see :mod:`ilrl.objectives.functional`):
    ``logistic`` softplus(-m) (GAIL's BCE), ``unhinged`` 1 - m, ``sigmoid`` σ(-m), ``ramp``
    clip(½ - ½m, 0, 1), ``normalized_logistic``, ``ap`` (½ normalized_logistic + ½ sigmoid, the
    active-passive loss of RIL-Co's code), ``wasserstein`` -m (the WGAN critic, -E_E[z] + E_π[z]),
    or any callable m -> ℓ(m) elementwise. Symmetric (ℓ(m) + ℓ(-m) constant,
    ``functional.SYMMETRIC_LOSS_CONSTANTS``): all the named ones but ``logistic``
    (``wasserstein`` trivially, being ``unhinged`` minus 1).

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
      entropy bonus of OpenAI Baselines' GAIL adversary, its ``entcoeff``): a negative loss that
      keeps D from saturating.
    * ``loss_weight_decay`` = weight_decay · ½ Σ_θ ‖θ‖² over the discriminator's parameters (its
      gradient is weight_decay · θ, what ``torch.optim.SGD(weight_decay=...)`` adds).

    Detached diagnostics: ``expert_accuracy`` (z_E > 0), ``policy_accuracy`` (z_π < 0),
    ``expert_logit_mean``, ``policy_logit_mean``, plus ``gradient_norm`` and ``entropy`` when
    their terms are on. ``diagnostics=False`` leaves them out (the ``loss_*`` terms are the same):
    a loop that logs one step in several skips their ops on the others.

    Building blocks, for losses written on this one's public API (:class:`~ilrl.objectives.RILCoLoss`,
    ``examples/nnpu_discriminator.py``): :meth:`groups` (the checked expert and policy groups),
    :meth:`logits` (the logits of one or several groups, in one pass), :meth:`margin_loss` (ℓ),
    :meth:`risks` (the two class risks), :meth:`penalty_points` and :meth:`gradient_penalty_loss`
    (the penalty and its per-sample norms), :meth:`logit_diagnostics`. :meth:`forward` computes
    the same quantities in one fused pass.

    Why not torchrl's ``GAILLoss``: it applies BCE to probabilities under ``d_logits``, takes the
    penalty's norm per element, has no state-only inputs, no loss choice and no AIRL.

    Args:
        discriminator: a TensorDictModule writing ``logits`` [..., 1] from the group keys
            (:func:`ilrl.modules.make_discriminator`); shared with
            :class:`~ilrl.rewards.DiscriminatorReward`.
        loss: the margin loss: a name of ``functional.MARGIN_LOSSES`` or a callable mapping the
            margins m [...] to the per-sample losses ℓ(m) [...] (as ``DiscriminatorReward``
            accepts a callable reward).
        gradient_penalty: the coefficient of ``loss_gradient_penalty`` (0 turns it off).
        gp_target: the gradient norm the penalty pulls towards (1 for WGAN-GP; 0 with
            ``gp_mode="expert"`` for R1).
        gp_mode: ``"interpolate"`` (points between expert and policy samples) or ``"expert"``
            (the expert inputs themselves).
        entropy_bonus: the coefficient of ``loss_entropy`` (0 turns it off).
        weight_decay: the coefficient of ``loss_weight_decay`` (0 turns it off).
        input: ``"state"``, ``"state_action"``, ``"state_next"`` or ``"state_action_next"``; when
            given, the discriminator's in_keys must be the keys it names (after ``set_keys``);
            ``None`` takes whatever the discriminator reads.
        expert_weight: the weight of the expert risk in the balanced risk.
        policy_weight: the weight of the policy risk in the balanced risk.
        diagnostics: compute the detached diagnostics (an attribute; :class:`~ilrl.imitation.DiscriminatorTrainer`
            turns it off for the steps it does not report).

    Raises (on a call): ``KeyError`` naming a missing group or a discriminator input missing from
    a group; ``ValueError`` for a group that is not a TensorDict or holds no transition.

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
        loss: str | Fn.MarginLoss = "logistic",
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
        Fn.margin_loss_function(loss)  # a name of MARGIN_LOSSES or a callable, else a ValueError naming them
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

    def _prepare(self, group: TensorDictBase, name: NestedKey | None = None) -> list[torch.Tensor]:
        """The discriminator's inputs of one group as columns [n, ...], the group's batch dims
        flattened into n, discrete actions one-hot encoded (so groups and interpolates concatenate
        with one dtype). ``name``: the group's key, for the error on a missing input."""
        batch_dims = group.batch_dims
        one_hot_sizes = getattr(self.discriminator, "one_hot_sizes", {})
        columns = []
        for key in self.discriminator.in_keys:
            x = group.get(key, None)
            if x is None:
                where = "a group" if name is None else f"the {name!r} group"
                raise KeyError(
                    f"{where} lacks {key!r}, an input of the discriminator (it reads "
                    f"{list(self.discriminator.in_keys)}; the group holds {sorted(map(str, group.keys(True, True)))})"
                )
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

    def _penalty(self, norm: torch.Tensor) -> torch.Tensor:
        """gradient_penalty · mean_i (norm_i - gp_target)² of the per-sample norms [n]."""
        return self.gradient_penalty * (norm - self.gp_target).pow(2).mean()

    # -- building blocks (public) ---------------------------------------------------------------

    def groups(self, tensordict: TensorDictBase) -> tuple[TensorDictBase, TensorDictBase]:
        """The ``(expert, policy)`` groups of a loss input (under ``tensor_keys.expert`` and
        ``tensor_keys.policy``), checked: each must be a TensorDict holding at least one
        transition. The discriminator's inputs in them are checked where they are read
        (:meth:`logits`: a ``KeyError`` naming the group and the missing key).

        Raises:
            KeyError: a group is missing; the message names it, the two groups and the keys the
                loss reads in each, and the keys the input holds.
            ValueError: a group is not a TensorDict, or its batch holds no transition.

        Example:
            >>> from ilrl.modules.discriminators import make_discriminator
            >>> loss = DiscriminatorLoss(make_discriminator(3, 2))
            >>> try:
            ...     loss.groups(TensorDict({"expert": TensorDict({}, [4])}, []))
            ... except KeyError as error:
            ...     print(error.args[0])  # doctest: +NORMALIZE_WHITESPACE
            the discriminator loss reads two groups of transitions, 'expert' and 'policy', each a
            TensorDict holding the discriminator's inputs ['observation', 'action']; the input lacks
            'policy' (it holds ['expert'])
        """
        names = (self.tensor_keys.expert, self.tensor_keys.policy)
        groups = [tensordict.get(name, None) for name in names]
        expects = (
            f"the discriminator loss reads two groups of transitions, {names[0]!r} and {names[1]!r}, each a "
            f"TensorDict holding the discriminator's inputs {list(self.discriminator.in_keys)}"
        )
        missing = [name for name, group in zip(names, groups) if group is None]
        if missing:
            raise KeyError(
                f"{expects}; the input lacks {' and '.join(map(repr, missing))} "
                f"(it holds {sorted(map(str, tensordict.keys()))})"
            )
        for name, group in zip(names, groups):
            if not isinstance(group, TensorDictBase):
                raise ValueError(f"{expects}; {name!r} is a {type(group).__name__}")
            if group.batch_size.numel() == 0:
                raise ValueError(f"{expects}; {name!r} holds no transition (batch size {list(group.batch_size)})")
        return groups[0], groups[1]

    def logits(self, group: TensorDictBase, *groups: TensorDictBase) -> torch.Tensor | tuple[torch.Tensor, ...]:
        """The discriminator's logits z [n, 1] on one group of transitions, the group's batch dims
        flattened into n (discrete actions one-hot encoded, as the loss feeds them); given several
        groups, the tuple of their logits, computed in **one** forward pass over the groups
        concatenated (the network acts row by row, so each is the logits of that group).
        Gradients flow to the discriminator's parameters and to the group entries that require
        grad (the points of :meth:`penalty_points`).

        Raises:
            KeyError: a group lacks an input of the discriminator (named, with the group's keys).

        Example:
            >>> from ilrl.modules.discriminators import make_discriminator
            >>> loss = DiscriminatorLoss(make_discriminator(3, 2))
            >>> batch = lambda *b: TensorDict({"observation": torch.randn(*b, 3), "action": torch.randn(*b, 2)}, list(b))
            >>> loss.logits(batch(4, 5)).shape  # a [B, T] batch, flattened
            torch.Size([20, 1])
            >>> z_expert, z_policy = loss.logits(batch(8), batch(6))
            >>> z_expert.shape, z_policy.shape
            (torch.Size([8, 1]), torch.Size([6, 1]))
        """
        columns = [self._prepare(g) for g in (group, *groups)]
        if not groups:
            return self._logits(columns[0])
        logits = self._logits([torch.cat(column, 0) for column in zip(*columns)])
        return logits.split([c[0].shape[0] for c in columns], 0)

    def margin_loss(self, margin: torch.Tensor) -> torch.Tensor:
        """ℓ(m) elementwise for this loss's margin loss (``loss``: a name of
        ``functional.MARGIN_LOSSES`` or a callable). An expert sample's margin is z, a policy
        sample's -z.

        Example:
            >>> from ilrl.modules.discriminators import make_discriminator
            >>> DiscriminatorLoss(make_discriminator(3, 2), loss="unhinged").margin_loss(torch.tensor([0.0, 2.0]))
            tensor([ 1., -1.])
        """
        return Fn.margin_loss(margin, self.loss)

    def risks(self, tensordict: TensorDictBase) -> tuple[torch.Tensor, torch.Tensor]:
        """The two class risks of the classification term, unweighted: ``(expert_risk,
        policy_risk) = (mean_E ℓ(z), mean_π ℓ(-z))`` over the expert and policy groups (scalars,
        with gradients; one forward pass), so that ``loss_discriminator = expert_weight ·
        expert_risk + policy_weight · policy_risk``.

        Example:
            >>> from ilrl.modules.discriminators import make_discriminator
            >>> loss = DiscriminatorLoss(make_discriminator(3, 2), loss="sigmoid", policy_weight=0.5)
            >>> batch = lambda n: TensorDict({"observation": torch.randn(n, 3), "action": torch.randn(n, 2)}, [n])
            >>> td = TensorDict({"expert": batch(8), "policy": batch(6)}, [])
            >>> expert_risk, policy_risk = loss.risks(td)
            >>> torch.allclose(expert_risk + 0.5 * policy_risk, loss(td)["loss_discriminator"])
            True
        """
        expert, policy = self.groups(tensordict)
        z_expert, z_policy = self.logits(expert, policy)
        return self.margin_loss(z_expert).mean(), self.margin_loss(-z_policy).mean()

    def penalty_points(self, expert: TensorDictBase, policy: TensorDictBase) -> TensorDict:
        """The points x_i the gradient penalty is taken at, as a TensorDict [n] of the
        discriminator's inputs: interpolates ε_i·x_E + (1 - ε_i)·x_π, one ε_i ~ U(0, 1) per sample
        drawn from the global torch RNG, of the first n = min(N_E, N_π) samples of the two
        flattened groups (``gp_mode="interpolate"``), or the n = N_E expert inputs
        (``gp_mode="expert"``). Discrete actions come one-hot (interpolated as vectors); non-float
        inputs (flags) take each sample's nearer endpoint. Each float input the penalty
        differentiates is a fresh leaf requiring grad (all but data that is no feature, such as
        AIRL's log π); pass the points to :meth:`gradient_penalty_loss`, or to :meth:`logits`
        beside other groups.

        Example:
            >>> from ilrl.modules.discriminators import make_discriminator
            >>> loss = DiscriminatorLoss(make_discriminator(3, 2), gradient_penalty=10.0)
            >>> batch = lambda n: TensorDict({"observation": torch.randn(n, 3), "action": torch.randn(n, 2)}, [n])
            >>> points = loss.penalty_points(batch(8), batch(6))
            >>> points.batch_size, points["observation"].requires_grad
            (torch.Size([6]), True)
        """
        columns, _ = self._penalty_inputs(
            self._prepare(expert, self.tensor_keys.expert), self._prepare(policy, self.tensor_keys.policy)
        )
        points = TensorDict({}, batch_size=columns[0].shape[:1])
        for key, column in zip(self.discriminator.in_keys, columns):
            points.set(key, column)
        return points

    def gradient_penalty_loss(
        self, points: TensorDictBase, logits: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """The gradient penalty at ``points`` (from :meth:`penalty_points`) and its per-sample
        norms: ``(gradient_penalty · mean_i (‖∇_x z(x_i)‖ - gp_target)², ‖∇_x z(x_i)‖ [n])``, the
        norm taken over all the differentiated inputs of sample i together, with the graph kept so
        the penalty trains the discriminator. It is ``forward``'s ``loss_gradient_penalty`` (and
        ``gradient_norm`` the norms' mean) on points drawn from the same RNG state. ``logits``:
        the logits [n, 1] on ``points`` when already computed (in one :meth:`logits` pass with
        other groups); computed here when None, and always under ``torch.no_grad`` (the input
        gradient needs a graph), where both outputs come detached.

        Example:
            >>> from ilrl.modules.discriminators import make_discriminator
            >>> loss = DiscriminatorLoss(make_discriminator(3, 2), gradient_penalty=10.0, gp_target=1.0)
            >>> batch = lambda n: TensorDict({"observation": torch.randn(n, 3), "action": torch.randn(n, 2)}, [n])
            >>> points = loss.penalty_points(batch(8), batch(8))
            >>> penalty, norm = loss.gradient_penalty_loss(points)
            >>> norm.shape, torch.allclose(penalty, 10.0 * (norm - 1.0).pow(2).mean())
            (torch.Size([8]), True)
        """
        no_grad = self._no_gradient_keys()
        leaves = []
        for key in self.discriminator.in_keys:
            x = points.get(key, None)
            if x is not None and x.requires_grad and key not in no_grad:
                leaves.append(x)
        if not leaves:
            raise ValueError(
                "gradient_penalty_loss: no input of the points requires grad; build them with penalty_points"
            )
        if torch.is_grad_enabled():
            norm = Fn.gradient_norm(self.logits(points) if logits is None else logits, leaves)
        else:  # under no_grad the penalty's value still needs the input gradient
            with torch.enable_grad():
                norm = Fn.gradient_norm(self.logits(points), leaves).detach()
        return self._penalty(norm), norm

    def logit_diagnostics(self, z_expert: torch.Tensor, z_policy: torch.Tensor) -> dict[str, torch.Tensor]:
        """Detached scalar diagnostics of the two groups' logits: ``expert_accuracy`` (the fraction
        with z_E > 0), ``policy_accuracy`` (z_π < 0), ``expert_logit_mean`` and ``policy_logit_mean``.

        Example:
            >>> from ilrl.modules.discriminators import make_discriminator
            >>> loss = DiscriminatorLoss(make_discriminator(3, 2))
            >>> stats = loss.logit_diagnostics(torch.tensor([[2.0], [-1.0]]), torch.tensor([[-3.0]]))
            >>> {name: value.item() for name, value in stats.items()}
            {'expert_accuracy': 0.5, 'policy_accuracy': 1.0, 'expert_logit_mean': 0.5, 'policy_logit_mean': -3.0}
        """
        z_expert, z_policy = z_expert.detach(), z_policy.detach()
        return {
            "expert_accuracy": (z_expert > 0).float().mean(),
            "policy_accuracy": (z_policy < 0).float().mean(),
            "expert_logit_mean": z_expert.mean(),
            "policy_logit_mean": z_policy.mean(),
        }

    # -- loss ---------------------------------------------------------------------------------

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        """The ``loss_*`` terms and diagnostics above, in one fused pass: the building blocks'
        quantities (:meth:`risks`, :meth:`gradient_penalty_loss`, :meth:`logit_diagnostics`) on
        plain tensors, the two groups and the penalty points through one forward of the network."""
        expert_group, policy_group = self.groups(tensordict)
        expert = self._prepare(expert_group, self.tensor_keys.expert)
        policy = self._prepare(policy_group, self.tensor_keys.policy)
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
            out["loss_gradient_penalty"] = self._penalty(norm)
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
            out.update(self.logit_diagnostics(z_expert, z_policy))
        return TensorDict(out, batch_size=[])
