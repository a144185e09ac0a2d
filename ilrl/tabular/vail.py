"""VAIL, vanilla adversarial imitation with known transitions (Xu et al., 2022), eq. (3)
of the lecture "Imitation Learning: An Introduction"."""

from __future__ import annotations

from ilrl.envs.tabular import FiniteMDP, Trajectories
from ilrl.tabular.counts import empirical_occupancy
from ilrl.tabular.occupancy_lp import OptimalSet, l1_matching


def vail(mdp: FiniteMDP, trajectories: Trajectories, tolerance: float = 1e-9) -> OptimalSet:
    """VAIL: ``min_pi sum_h ||d_h^pi - d_hat_h||_1`` with the true transitions, solved exactly as an LP.

    Eq. (3) of the lecture "Imitation Learning: An Introduction" with ``psi`` the L1 distance and
    ``d_hat`` the empirical occupancy of eq. (2); the adversarial form ``min_pi max_{||c||_inf <= 1} sum_h <c_h, d_hat_h - d_h^pi>`` is
    its dual. Xu et al. (2022) show the expected gap is ``~ H sqrt(|S|/N)`` in the worst case
    (Standard Imitation) and horizon-free ``<~ sqrt(|S|/N)`` on Reset Cliff. The optimum is
    usually not unique; the result holds the solver's optimum and the best and worst optima.

    Example (the lecture's two-state example: 4 of 10 trajectories start in s1, 6 in s2):
        >>> import torch
        >>> from ilrl.envs.tabular import StandardImitation
        >>> mdp = StandardImitation(n_states=2, n_actions=2, horizon=1)
        >>> data = Trajectories(torch.tensor([[0]] * 4 + [[1]] * 6), torch.zeros(10, 1, dtype=torch.int64))
        >>> result = vail(mdp, data)
        >>> round(result.loss, 6)  # pi(a1|s1) anywhere in [0.8, 1] is optimal
        0.2
        >>> {name: round(gap, 6) for name, gap in result.gaps(mdp).items() if name != "solver"}
        {'best': 0.0, 'worst': 0.1}
    """
    target = empirical_occupancy(trajectories, mdp.n_states, mdp.n_actions)
    return l1_matching(mdp, target, tolerance=tolerance)
