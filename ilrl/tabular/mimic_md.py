"""MIMIC-MD (Rajaraman et al., 2020; LP form of Rajaraman et al., 2021), eqs. (4)-(5) of
the lecture "Imitation Learning: An Introduction"."""

from __future__ import annotations

from typing import NamedTuple

import torch

from ilrl.envs.tabular import DTYPE, FiniteMDP, Trajectories
from ilrl.tabular.bc import behavioral_cloning
from ilrl.tabular.counts import visited_states
from ilrl.tabular.occupancy_lp import OptimalSet, l1_matching


class MimicTarget(NamedTuple):
    """The split estimator of the lecture's eq. (5) and the constraint set it comes with.

    ``target``: ``d_tilde[h, s, a]``, float64 ``[H, S, A]``. ``known``: bool ``[H, S]``, state ``s``
    visited at step ``h`` in ``D1``. ``bc_policy``: BC (eq. (1)) on ``D1``, the expert's action on
    known states. ``allowed``: bool ``[H, S, A]``, the actions a MIMIC policy may take (BC's on
    known states, any elsewhere). ``red``: the exactly computed part of ``target``.
    """

    target: torch.Tensor
    known: torch.Tensor
    bc_policy: torch.Tensor
    allowed: torch.Tensor
    red: torch.Tensor


def split_dataset(trajectories: Trajectories) -> tuple[Trajectories, Trajectories]:
    """The lecture's half cut ``D = D1 u D1^c``: the first ``ceil(N/2)`` trajectories and the rest.

    The trajectories are i.i.d., so a fixed cut is as good as a random one and keeps runs deterministic.
    """
    n_first = (trajectories.states.shape[0] + 1) // 2
    first = Trajectories(trajectories.states[:n_first], trajectories.actions[:n_first])
    rest = Trajectories(trajectories.states[n_first:], trajectories.actions[n_first:])
    return first, rest


def mimic_md_estimator(mdp: FiniteMDP, trajectories: Trajectories) -> MimicTarget:
    """The lecture's eq. (5): ``d_tilde_h(s, a) = red_h(s, a) + blue_hat_h(s, a)``.

    Split ``D`` into ``D1`` and ``D1^c``. A length-``h`` trajectory prefix is in ``Tr_h^{D1}`` when
    every state ``s_tau`` (``tau <= h``) was visited at step ``tau`` in ``D1``.

    * red (eq. (4a)), computed exactly from the known transitions: the probability, under the
      expert, of staying inside ``Tr_h^{D1}`` up to ``h`` and being at ``(s, a)``. On these
      states the expert's action is known: BC on ``D1`` (a deterministic expert is assumed).
    * blue (eq. (4b)), estimated by maximum likelihood on ``D1^c``: the fraction of its
      trajectories that are at ``(s, a)`` at step ``h`` and have left ``Tr_h^{D1}`` by then.
    """
    first, rest = split_dataset(trajectories)
    n_states, n_actions, horizon = mdp.n_states, mdp.n_actions, mdp.horizon
    if first.states.shape[1] != horizon:
        raise ValueError(f"trajectories must have length H={horizon}, got {first.states.shape[1]}")
    known = visited_states(first, n_states)
    bc_policy = behavioral_cloning(first, n_states, n_actions)

    red = torch.zeros(horizon, n_states, n_actions, dtype=DTYPE)
    inside = mdp.rho * known[0]  # mass at step h of expert prefixes that stayed on D1's states
    for h in range(horizon):
        red[h] = inside.unsqueeze(-1) * bc_policy[h]
        if h + 1 < horizon:
            inflow = torch.from_numpy(mdp.push(h, red[h].numpy()))
            inside = inflow * known[h + 1]

    blue = torch.zeros(horizon, n_states * n_actions, dtype=DTYPE)
    n_rest = rest.states.shape[0]
    if n_rest:
        steps = torch.arange(horizon)
        off_known = ~known[steps, rest.states]  # [N2, H]: s_h unvisited at step h in D1
        has_left = off_known.cummax(dim=1).values  # left Tr_h^{D1} at some tau <= h
        flat = (rest.states * n_actions + rest.actions).T  # [H, N2]
        blue.scatter_add_(1, flat, has_left.T.to(DTYPE))
        blue /= n_rest
    blue = blue.reshape(horizon, n_states, n_actions)

    allowed = torch.where(known.unsqueeze(-1), bc_policy > 0, torch.ones_like(bc_policy, dtype=torch.bool))
    return MimicTarget(red + blue, known, bc_policy, allowed, red)


def mimic_md(mdp: FiniteMDP, trajectories: Trajectories, tolerance: float = 1e-9) -> OptimalSet:
    """MIMIC-MD: ``min_{pi in Pi_BC(D1)} sum_h ||d_h^pi - d_tilde_h||_1``, an LP with the true transitions.

    Rajaraman et al. (2020), "Toward the Fundamental Limits of Imitation Learning"; the LP form
    is from Rajaraman et al. (2021). ``Pi_BC(D1)`` holds the policies that play the expert's
    (BC on ``D1``) action on every state visited at that step in ``D1``; ``d_tilde`` is the
    split estimator :func:`mimic_md_estimator` (the lecture's eq. (5)). For every policy in
    ``Pi_BC(D1)`` the red part of ``d^pi`` equals the expert's, so matching ``d_tilde`` in
    total is matching the blue part, as the paper states it. The lecture gives the estimation
    error ``sum_h ||d_tilde_h - d_h^E||_1 <~ min(H^{3/2} |S| / N, H sqrt(|S| / N))``; the paper's
    gap bound is ``~ |S| H^{3/2} / N``. Like VAIL the optimum need not be unique.

    Example (Standard Imitation, expert data: MIMIC-MD never errs on a state it has seen):
        >>> from ilrl.envs.tabular import StandardImitation
        >>> mdp = StandardImitation(n_states=3, n_actions=2, horizon=4)
        >>> data = mdp.sample(mdp.expert_policy, 20, torch.Generator().manual_seed(0))
        >>> result = mimic_md(mdp, data)
        >>> round(mdp.imitation_gap(result.worst_policy), 6)
        0.0
    """
    estimate = mimic_md_estimator(mdp, trajectories)
    return l1_matching(mdp, estimate.target, allowed=estimate.allowed, tolerance=tolerance)
