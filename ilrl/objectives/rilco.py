"""RIL-Co's co-pseudo-labelling classifier loss as a TorchRL loss module."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from tensordict.utils import NestedKey
from torch import nn
from torchrl.objectives import LossModule

from ilrl.data import keys
from ilrl.data.rows import gather_rows
from ilrl.fast.direct import module_output
from ilrl.modules.discriminators import NEXT_OBSERVATION
from ilrl.objectives.discriminator import DiscriminatorLoss
from ilrl.objectives.functional import MarginLoss

CANDIDATES = "candidates"  # the group of noisy demonstrations offered for pseudo-labelling
COMBINES = ("mean", "min", "first")


def candidate_pool(demonstrations: TensorDictBase, min_step: int = 0, *,
                   step_key: NestedKey = keys.STEP_COUNT) -> torch.Tensor | None:
    """The mask [n] of the demonstrations that may be offered as pseudo-label candidates: those
    whose state is at step ``min_step`` or later of its episode; None (all of them) for
    ``min_step`` 0. Every source starts its episodes from the same poses, so the first steps of
    expert and non-expert episodes look alike, and a classifier trained against a policy that
    falls often labels them non-expert (Hopper, Walker2d: recipes/rilco/README.md). The step
    count is data the learner has, not the mix's labels.

    Example:
        >>> demos = TensorDict({"step_count": torch.tensor([[0], [1], [2], [0]])}, [4])
        >>> candidate_pool(demos, 1).tolist()
        [False, True, True, False]
    """
    if min_step < 0:
        raise ValueError(f"min_step must be >= 0, got {min_step}")
    if min_step == 0:
        return None
    if step_key not in demonstrations.keys(True):
        raise KeyError(f"a candidate min_step needs the demonstrations' {step_key!r} field, which they lack "
                       f"(their fields: {sorted(map(str, demonstrations.keys(True, True)))})")
    pool = demonstrations.get(step_key).reshape(demonstrations.shape[0], -1)[:, 0] >= min_step
    if not pool.any():
        raise ValueError(f"no demonstration is at step {min_step} or later of its episode")
    return pool


def pseudo_label_indices(scores: torch.Tensor, size: int, threshold: float = 0.0) -> torch.Tensor:
    """Indices of the at most ``size`` samples with the lowest ``scores`` among those below
    ``threshold``, most confident (lowest) first: the noisy demonstrations a classifier labels
    non-expert with confidence (RIL-Co's code: logits < 0, ascending, the first batch-size).

    Example:
        >>> pseudo_label_indices(torch.tensor([0.5, -2.0, -0.1, -3.0, 1.0]), 2).tolist()
        [3, 1]
    """
    scores = scores.reshape(-1)
    below = (scores < threshold).nonzero().flatten()
    return below[scores[below].argsort()[:size]]


def pseudo_label_quality(scores: torch.Tensor, nonexpert: torch.Tensor, *, size: int, candidates: int,
                         threshold: float = 0.0, draws: int = 100,
                         generator: torch.Generator | None = None,
                         expert_group: torch.Tensor | None = None,
                         pool: torch.Tensor | None = None) -> dict[str, float]:
    """How pure a classifier's pseudo-labels are on a set whose true sources are known (a
    diagnostic: the labels come from the mix's metadata, never from the learner's data).

    ``scores`` [n] are the classifier's logits on the noisy demonstrations and ``nonexpert`` [n]
    marks the non-expert ones. Returns ``labelled_nonexpert`` (the fraction of the set scored
    below ``threshold``), ``threshold_precision`` (the fraction of those that are non-expert),
    ``threshold_recall`` (the fraction of the non-expert ones scored below it), and, over
    ``draws`` random draws of ``candidates`` samples as :class:`CoTrainingBatches` makes them,
    ``picks`` (the mean number :func:`pseudo_label_indices` keeps, at most ``size``) and
    ``pick_precision`` (the fraction of all picks that are non-expert; NaN with no pick).
    ``expert_group`` [n] (a mask, e.g. the first steps of each episode) also returns
    ``expert_picks_in_group``: the fraction of the expert samples picked that lie in it (NaN when
    no expert sample is picked), to be read against the fraction of all expert samples in it.
    ``pool`` [n] (a mask, :func:`candidate_pool`) restricts the draws to its samples, as
    ``CoTrainingBatches(candidate_min_step=...)`` does.

    Example:
        >>> q = pseudo_label_quality(torch.tensor([-2.0, -1.0, 1.0, 2.0]), torch.tensor([True, False, False, False]),
        ...                          size=1, candidates=4, draws=1)
        >>> q["threshold_precision"], q["pick_precision"], q["picks"]
        (0.5, 1.0, 1.0)
    """
    scores, nonexpert = scores.reshape(-1), nonexpert.reshape(-1).bool()
    if scores.shape != nonexpert.shape:
        raise ValueError(f"scores {tuple(scores.shape)} and nonexpert {tuple(nonexpert.shape)} differ in size")
    below = scores < threshold
    if expert_group is not None and expert_group.numel() != scores.numel():
        raise ValueError(f"expert_group has {expert_group.numel()} entries, scores {scores.numel()}")
    if expert_group is not None:
        expert_group = expert_group.reshape(-1).bool()
    if pool is not None and pool.numel() != scores.numel():
        raise ValueError(f"pool has {pool.numel()} entries, scores {scores.numel()}")
    eligible = pool.reshape(-1).bool().nonzero().flatten() if pool is not None else torch.arange(scores.numel())
    n_picked = n_true = n_expert_in_group = 0
    for _ in range(draws):
        drawn = eligible[torch.randperm(eligible.numel(), generator=generator)[:candidates]]
        picked = drawn[pseudo_label_indices(scores[drawn], size, threshold)]
        n_picked, n_true = n_picked + picked.numel(), n_true + int(nonexpert[picked].sum())
        if expert_group is not None:
            expert_picked = picked[~nonexpert[picked]]
            n_expert_in_group += int(expert_group[expert_picked].sum())
    group = {}
    if expert_group is not None:
        n_expert_picks = n_picked - n_true
        group["expert_picks_in_group"] = n_expert_in_group / n_expert_picks if n_expert_picks else float("nan")
    return {
        "labelled_nonexpert": float(below.float().mean()),
        "threshold_precision": float(nonexpert[below].float().mean()) if below.any() else float("nan"),
        "threshold_recall": float(below[nonexpert].float().mean()) if nonexpert.any() else float("nan"),
        "picks": n_picked / draws,
        "pick_precision": n_true / n_picked if n_picked else float("nan"),
        **group,
    }


class RILCoLoss(LossModule):
    """RIL-Co (Tangkaratt, Charoenphakdee & Sugiyama 2021, "Robust Imitation Learning from Noisy
    Demonstrations"): two classifiers g1, g2 (logits, **high = expert**) trained on
    noisy demonstrations ρ' = α ρ_E + (1 - α) ρ_N by co-pseudo-labelling.

    The policy maximises, and each classifier minimises, the balanced risk against the mixture
    ρ_π^λ = λ ρ_N + (1 - λ) ρ_π with a symmetric loss ℓ (ℓ(z) + ℓ(-z) constant):

        R(g; ρ', ρ_π^λ) = w_E · E_ρ'[ℓ(g(x))] + w_π · ((1 - λ) E_ρπ[ℓ(-g(x))] + λ E_ρN[ℓ(-g(x))]).

    With ℓ symmetric the minimiser of R(g; ρ', ρ_π^λ) is that of R(g; ρ_E, ρ_N) for λ ≥ ½ (the
    paper's lemma, after Charoenphakdee et al. 2019), without knowing α. ρ_N is unknown, so its
    samples are **co-pseudo-labelled**: the noisy demonstrations that one classifier scores
    below ``pseudo_label_threshold`` (0: labelled non-expert), at most ``pseudo_label_size`` of
    them, lowest first (:func:`pseudo_label_indices`), stand in for ρ_N in the OTHER classifier's
    risk. Following RIL-Co's code (``RIL_CO.update``), the data is split into two disjoint halves:
    row k of ``("expert", ...)`` [2, n] (from half k) is classifier k's ρ' sample, row k of
    ``("candidates", ...)`` [2, m] (from half k, the code uses m = 5n) is scored by classifier k,
    and its picks enter classifier k̄'s risk; ``("policy", ...)`` (any batch shape) is shared.
    A classifier whose candidates yield no pseudo-label takes λ = 0 for that step, as the code
    does; without a ``candidates`` group both classifiers train as plain GAIL (λ = 0).

    λ follows ``mixture_at(update)``: linear from 0 (GAIL) to ``mixture`` over the first
    ``mixture_warmup_updates`` updates (the paper's remedy for low noise rates), then constant; 0 warmup
    is the code's constant λ = 0.5. ``update`` counts the forward calls made with gradients
    enabled (a buffer, so it is checkpointed); calls under ``torch.no_grad`` do not advance it.

    Outputs: ``loss_classifier1``, ``loss_classifier2`` (R(g1), R(g2); their parameters are
    disjoint, so the sum trains each on its own) and ``loss_gradient_penalty`` (the sum over
    both; each as :class:`DiscriminatorLoss`'s, on interpolates of row k and the policy batch).
    Detached diagnostics: ``expert_accuracy``, ``policy_accuracy``, ``expert_logit_mean``,
    ``policy_logit_mean`` (means over both classifiers), ``mixture`` (λ), ``pseudo_labels1``,
    ``pseudo_labels2`` (how many samples stood in for ρ_N in each risk),
    ``candidate_nonexpert_fraction`` (the candidates scored below the threshold), and
    ``gradient_norm`` when the penalty is on.

    The policy's reward reads :meth:`reward_module` (the two logits combined, written under
    ``logits``, through a reward form of :class:`~ilrl.rewards.DiscriminatorReward`); RIL-Co's
    code rewards ℓ(-g1(x)) of classifier 1 alone.

    Args:
        classifier1: a TensorDictModule writing ``logits`` [..., 1]
            (:func:`ilrl.modules.make_discriminator`).
        classifier2: a second one reading the same keys, initialised independently.
        loss: the margin loss (``ap`` default; ``unhinged``, ``sigmoid``, ``ramp``,
            ``normalized_logistic``; ``logistic``, not symmetric, is the paper's ablation; or a
            callable m -> ℓ(m), as in :class:`DiscriminatorLoss`).
        mixture: λ (above).
        mixture_warmup_updates: the warm-up of λ (above).
        pseudo_label_size: the most pseudo-labels per classifier and step (default: the expert
            rows' size n, the code's batch size).
        pseudo_label_threshold: the logit below which a candidate counts as non-expert.
        gradient_penalty: as in :class:`DiscriminatorLoss` (the paper: 10).
        gp_target: as in :class:`DiscriminatorLoss`.
        gp_mode: as in :class:`DiscriminatorLoss`.
        input: as in :class:`DiscriminatorLoss`.
        expert_weight: as in :class:`DiscriminatorLoss`.
        policy_weight: as in :class:`DiscriminatorLoss`.

    Example:
        >>> from ilrl.modules import make_discriminator
        >>> g1, g2 = make_discriminator(3, 2), make_discriminator(3, 2)
        >>> loss = RILCoLoss(g1, g2, loss="ap", gradient_penalty=10.0)
        >>> group = lambda *b: TensorDict({"observation": torch.randn(*b, 3), "action": torch.randn(*b, 2)}, list(b))
        >>> out = loss(TensorDict({"expert": group(2, 8), "candidates": group(2, 40), "policy": group(8)}, []))
        >>> [k for k in out.keys() if k.startswith("loss_")]
        ['loss_classifier1', 'loss_classifier2', 'loss_gradient_penalty']
        >>> reward_net = loss.reward_module()  # for DiscriminatorReward: writes the mean logit
        >>> reward_net(group(4))["logits"].shape
        torch.Size([4, 1])
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads; change them with ``set_keys``.

        Attributes:
            expert, candidates, policy: the three nested groups of the input TensorDict.
            observation, action, next_observation: where each group holds s, a and s'.
            logits: the classifiers' output key.
        """

        expert: NestedKey = keys.EXPERT
        candidates: NestedKey = CANDIDATES
        policy: NestedKey = keys.POLICY
        observation: NestedKey = keys.OBSERVATION
        action: NestedKey = keys.ACTION
        next_observation: NestedKey = NEXT_OBSERVATION
        logits: NestedKey = keys.LOGITS

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(
        self,
        classifier1: TensorDictModuleBase,
        classifier2: TensorDictModuleBase,
        *,
        loss: str | MarginLoss = "ap",
        mixture: float = 0.5,
        mixture_warmup_updates: int = 0,
        pseudo_label_size: int | None = None,
        pseudo_label_threshold: float = 0.0,
        gradient_penalty: float = 0.0,
        gp_target: float = 1.0,
        gp_mode: str = "interpolate",
        input: str | None = None,
        expert_weight: float = 1.0,
        policy_weight: float = 1.0,
    ):
        if not 0.0 <= mixture < 1.0:
            raise ValueError(f"mixture (λ) must be in [0, 1), got {mixture}")
        if mixture_warmup_updates < 0 or (pseudo_label_size is not None and pseudo_label_size < 1):
            raise ValueError("mixture_warmup_updates must be >= 0 and pseudo_label_size >= 1")
        if list(classifier1.in_keys) != list(classifier2.in_keys):
            raise ValueError(f"the classifiers read different keys: {classifier1.in_keys} vs {classifier2.in_keys}")
        super().__init__()
        self._set_deprecated_ctor_keys()
        # One DiscriminatorLoss per classifier, used through its public building blocks (groups,
        # logits, margin loss, penalty points and penalty, diagnostics); its weights are these.
        self.risks = nn.ModuleList(
            DiscriminatorLoss(g, loss=loss, gradient_penalty=gradient_penalty, gp_target=gp_target, gp_mode=gp_mode,
                              input=input, expert_weight=expert_weight, policy_weight=policy_weight)
            for g in (classifier1, classifier2)
        )
        self.loss = loss
        self.mixture = float(mixture)
        self.mixture_warmup_updates = int(mixture_warmup_updates)
        self.pseudo_label_size = pseudo_label_size
        self.pseudo_label_threshold = float(pseudo_label_threshold)
        self.gradient_penalty = float(gradient_penalty)
        self.gp_target = float(gp_target)
        self.expert_weight, self.policy_weight = float(expert_weight), float(policy_weight)
        self.register_buffer("updates", torch.zeros((), dtype=torch.int64))

    @property
    def classifiers(self) -> tuple[TensorDictModuleBase, TensorDictModuleBase]:
        return self.risks[0].discriminator, self.risks[1].discriminator

    @property
    def in_keys(self) -> list:
        groups = (self.tensor_keys.expert, self.tensor_keys.candidates, self.tensor_keys.policy)
        return [(*keys.as_tuple(group), *keys.as_tuple(key)) for group in groups for key in self.classifiers[0].in_keys]

    @property
    def out_keys(self) -> list[str]:
        names = ["loss_classifier1", "loss_classifier2"] + (["loss_gradient_penalty"] if self.gradient_penalty else [])
        names += ["expert_accuracy", "policy_accuracy", "expert_logit_mean", "policy_logit_mean", "mixture",
                  "pseudo_labels1", "pseudo_labels2", "candidate_nonexpert_fraction"]
        return names + (["gradient_norm"] if self.gradient_penalty else [])

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        for risk in self.risks:  # the per-classifier losses read the same groups and data keys
            risk.set_keys(**{k: getattr(self.tensor_keys, k) for k in
                             ("expert", "policy", "observation", "action", "next_observation", "logits")})

    def mixture_at(self, update: int) -> float:
        """λ after ``update`` classifier updates."""
        if self.mixture_warmup_updates == 0:
            return self.mixture
        return self.mixture * min(1.0, update / self.mixture_warmup_updates)

    def reward_module(self, combine: str = "mean") -> CoClassifierLogits:
        """A TensorDictModule writing the combined logit of both classifiers under ``logits``,
        sharing their parameters (for :class:`~ilrl.rewards.DiscriminatorReward`)."""
        return CoClassifierLogits(*self.classifiers, combine=combine, out_key=self.tensor_keys.logits)

    # -- loss ---------------------------------------------------------------------------------

    def _pseudo_labels(self, candidates: TensorDictBase | None, n_expert: int) -> tuple[list, list[torch.Tensor]]:
        """Per classifier k, the group of its pseudo-labelled samples (picked from the OTHER row of
        candidates by the other classifier, without gradient), and the fraction of each candidate
        row scored below the threshold."""
        if candidates is None:
            return [None, None], []
        size = self.pseudo_label_size or n_expert
        picks, fractions = [None, None], []
        for k, risk in enumerate(self.risks):
            row = candidates[k]
            with torch.no_grad():
                scores = risk.logits(row).reshape(-1)
            index = pseudo_label_indices(scores, size, self.pseudo_label_threshold)
            fractions.append((scores < self.pseudo_label_threshold).float().mean())
            if index.numel():  # k's picks train the other one
                row = row.select(*risk.discriminator.in_keys)
                picks[1 - k] = (row if row.batch_dims == 1 else row.reshape(-1))[index]
        return picks, fractions

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        expert, policy = self.risks[0].groups(tensordict)
        if expert.batch_size[:1] != torch.Size([2]):
            raise ValueError(f"the expert group must have batch [2, n] (one row per classifier), got {expert.batch_size}")
        candidates = tensordict.get(self.tensor_keys.candidates, None)
        grad_enabled = torch.is_grad_enabled()
        mixture = self.mixture_at(int(self.updates))
        picks, fractions = self._pseudo_labels(candidates, expert[0].numel())
        out, stats, penalties, norms = {}, [], [], []
        for k, risk in enumerate(self.risks):
            # One pass of classifier k over its ρ' row, the policy batch, its pseudo-labels (ρ_N)
            # and, when training with a penalty, its penalty points.
            groups = [expert[k], policy] + ([picks[k]] if picks[k] is not None else [])
            points = risk.penalty_points(expert[k], policy) if self.gradient_penalty else None
            if points is not None and grad_enabled:
                groups.append(points)
            z = risk.logits(*groups)
            z_e, z_p = z[0], z[1]
            lam = mixture if picks[k] is not None else 0.0
            policy_term = (1 - lam) * risk.margin_loss(-z_p).mean()
            if lam:
                policy_term = policy_term + lam * risk.margin_loss(-z[2]).mean()
            out[f"loss_classifier{k + 1}"] = (self.expert_weight * risk.margin_loss(z_e).mean()
                                              + self.policy_weight * policy_term)
            if points is not None:
                penalty, norm = risk.gradient_penalty_loss(points, z[-1] if grad_enabled else None)
                penalties.append(penalty)
                norms.append(norm.mean().detach())
            stats.append(risk.logit_diagnostics(z_e, z_p))
        if self.gradient_penalty:
            out["loss_gradient_penalty"] = penalties[0] + penalties[1]
        for name in stats[0]:  # means over both classifiers
            out[name] = torch.stack([stat[name] for stat in stats]).mean()
        scalar = out["expert_logit_mean"].new_tensor  # diagnostics on the data's device (no stored device)
        out["mixture"] = scalar(mixture)
        for k in range(2):
            out[f"pseudo_labels{k + 1}"] = scalar(0.0 if picks[k] is None else float(picks[k].shape[0]))
        out["candidate_nonexpert_fraction"] = torch.stack(fractions).mean() if fractions else scalar(0.0)
        if self.gradient_penalty:
            out["gradient_norm"] = torch.stack(norms).mean()
        if grad_enabled:
            self.updates += 1
        return TensorDict(out, batch_size=[])


class CoTrainingBatches:
    """RIL-Co's data split: the noisy demonstrations cut once into two disjoint random halves;
    :meth:`sample` draws (1 + ``candidate_ratio``)·``batch_size`` transitions from each half
    (without replacement where the half is large enough) into the ``expert`` [2, batch_size] and
    ``candidates`` [2, candidate_ratio·batch_size] groups :class:`RILCoLoss` reads (RIL-Co's
    code: ``b_size_multiplier = 5``). Draws from the global torch RNG unless given a generator.

    ``candidate_min_step`` > 0 (not in RIL-Co) draws the candidates only from the half's
    transitions at that step of their episode or later (:func:`candidate_pool`); the ``expert``
    group still comes from the whole half, drawn apart from the candidates, so the two may share
    a transition.

    Example:
        >>> demos = TensorDict({"observation": torch.randn(100, 3)}, [100])
        >>> batch = CoTrainingBatches(demos, batch_size=4).sample()
        >>> batch["expert"].batch_size, batch["candidates"].batch_size
        (torch.Size([2, 4]), torch.Size([2, 20]))
    """

    def __init__(self, demonstrations: TensorDictBase, *, batch_size: int, candidate_ratio: int = 5,
                 candidate_min_step: int = 0, generator: torch.Generator | None = None,
                 expert_key: NestedKey = keys.EXPERT, candidates_key: NestedKey = CANDIDATES,
                 step_key: NestedKey = keys.STEP_COUNT):
        n = demonstrations.shape[0]
        if n < 2:
            raise ValueError(f"co-training needs at least 2 demonstrations, got {n}")
        pool = candidate_pool(demonstrations, candidate_min_step, step_key=step_key)
        order = torch.randperm(n, generator=generator)
        parts = (order[: n // 2], order[n // 2 :])
        self.halves = tuple(demonstrations[part] for part in parts)
        # Per half, the rows the candidates may come from (None: any row, drawn jointly with the expert group).
        self.pools = (None, None) if pool is None else tuple(pool[part].nonzero().flatten() for part in parts)
        if any(p is not None and p.numel() == 0 for p in self.pools):
            raise ValueError(f"a co-training half has no transition at step {candidate_min_step} or later")
        self.batch_size, self.candidate_ratio = int(batch_size), int(candidate_ratio)
        self.generator = generator
        self.expert_key, self.candidates_key = expert_key, candidates_key

    def _indices(self, n: int, size: int) -> torch.Tensor:
        if n >= size:
            return torch.randperm(n, generator=self.generator)[:size]
        return torch.randint(n, (size,), generator=self.generator)

    def _draw(self, half: TensorDictBase, pool: torch.Tensor | None) -> TensorDictBase:
        n_candidates = self.candidate_ratio * self.batch_size
        if pool is None:
            index = self._indices(half.shape[0], self.batch_size + n_candidates)
        else:
            index = torch.cat([self._indices(half.shape[0], self.batch_size),
                               pool[self._indices(pool.numel(), n_candidates)]])
        return gather_rows(half, index)

    def sample(self) -> TensorDict:
        rows = torch.stack([self._draw(half, pool) for half, pool in zip(self.halves, self.pools)])
        return TensorDict({self.expert_key: rows[:, : self.batch_size],
                           self.candidates_key: rows[:, self.batch_size :]}, [])

    def fill(self, pair: TensorDictBase) -> TensorDictBase:
        """Put a fresh sample's groups into ``pair`` (e.g. a discriminator batch whose
        ``policy`` group is already there); returns ``pair``."""
        for key, group in self.sample().items():
            pair.set(key, group)  # replaces a group of another batch size
        return pair


class CoClassifierLogits(TensorDictModuleBase):
    """The policy's logit from RIL-Co's two classifiers: their ``mean`` (default), ``min`` (the
    more sceptical one) or ``first`` (g1 alone, as RIL-Co's code), written under ``out_key``.
    It holds the classifiers themselves (no copy), so it shares their parameters with
    :class:`RILCoLoss`.

    Example:
        >>> from ilrl.modules import make_discriminator
        >>> g1, g2 = make_discriminator(3, 2), make_discriminator(3, 2)
        >>> td = TensorDict({"observation": torch.randn(5, 3), "action": torch.randn(5, 2)}, [5])
        >>> z = CoClassifierLogits(g1, g2)(td.clone())["logits"]
        >>> torch.allclose(z, (g1(td.clone())["logits"] + g2(td.clone())["logits"]) / 2)
        True
    """

    def __init__(self, classifier1, classifier2, *, combine: str = "mean", out_key: NestedKey = keys.LOGITS):
        super().__init__()
        if combine not in COMBINES:
            raise ValueError(f"combine must be one of {COMBINES}, got {combine!r}")
        self.classifier1, self.classifier2 = classifier1, classifier2
        self.combine = combine
        self.in_keys = list(classifier1.in_keys)
        self.out_keys = [out_key]
        self.one_hot_sizes = dict(getattr(classifier1, "one_hot_sizes", {}))

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        z1 = module_output(self.classifier1, tensordict)
        if self.combine == "first":
            value = z1
        else:
            z2 = module_output(self.classifier2, tensordict)
            value = (z1 + z2) / 2 if self.combine == "mean" else torch.minimum(z1, z2)
        tensordict.set(self.out_keys[0], value)
        return tensordict
