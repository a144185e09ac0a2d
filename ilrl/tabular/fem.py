"""FEM: apprenticeship learning by feature expectation matching, projection method (Abbeel and Ng, 2004)."""

from __future__ import annotations

from typing import NamedTuple

import torch

from ilrl.envs.tabular import FiniteMDP, Trajectories, policy_from_occupancy
from ilrl.tabular.counts import empirical_occupancy
from ilrl.tabular.features import feature_expectations, linear_reward, step_features


class FEMResult(NamedTuple):
    """``policy`` (float64 ``[H, S, A]``) of the final mixture; ``distance``: its ``||mu - mu_hat_E||_2``;
    ``n_iterations``: best responses computed."""

    policy: torch.Tensor
    distance: float
    n_iterations: int


def feature_expectation_matching(
    mdp: FiniteMDP,
    trajectories: Trajectories,
    features: torch.Tensor | None = None,
    n_iterations: int = 200,
    tolerance: float = 1e-6,
) -> FEMResult:
    """Abbeel and Ng (2004), "Apprenticeship Learning via Inverse Reinforcement Learning", projection method.

    Minimises ``||mu(pi) - mu_hat_E||_2`` over mixtures of policies, where ``mu`` stacks the
    per-step feature expectations ``mu_h = sum_{s,a} d_h(s, a) phi_h(s, a)`` and ``mu_hat_E``
    uses the empirical occupancy (eq. (2) of the lecture "Imitation Learning: An Introduction").
    With the default one-hot features ``phi_h(s, a) = e_(s,a)`` this is ``psi = L2`` distribution
    matching,
    ``min_pi (sum_h ||d_h^pi - d_hat_h||_2^2)^(1/2)``. Each iteration:

    1. ``w = mu_hat_E - mu_bar``; stop when ``||w||_2 <= tolerance``;
    2. ``pi_i`` = an optimal policy for the reward ``r_h(s, a) = <w_h, phi_h(s, a)>``;
    3. project ``mu_hat_E`` onto the segment ``[mu_bar, mu(pi_i)]``:
       ``mu_bar += alpha (mu_i - mu_bar)``, ``alpha = <mu_i - mu_bar, w> / ||mu_i - mu_bar||^2`` in [0, 1].

    The occupancy measure is mixed with the same ``alpha``s, and the returned policy is the
    Markov policy of that mixed occupancy (a mixture of policies has the occupancy of the mixed
    occupancy measures, so nothing is lost by returning one Markov policy).

    Example:
        >>> from ilrl.envs.tabular import ResetCliff
        >>> mdp = ResetCliff(n_states=4, horizon=5)
        >>> data = mdp.sample(mdp.expert_policy, 50, torch.Generator().manual_seed(0))
        >>> result = feature_expectation_matching(mdp, data)
        >>> round(mdp.imitation_gap(result.policy), 3)  # L2 matching trades a few wrong actions for a closer fit
        0.104
    """
    features = step_features(mdp, features)
    expert_features = feature_expectations(empirical_occupancy(trajectories, mdp.n_states, mdp.n_actions), features)
    policy = torch.full((mdp.horizon, mdp.n_states, mdp.n_actions), 1.0 / mdp.n_actions, dtype=torch.float64)
    mixed_occupancy = mdp.occupancy(policy)
    mixed_features = feature_expectations(mixed_occupancy, features)
    iterations = 0
    for iterations in range(1, n_iterations + 1):  # noqa: B007 (the count is returned)
        weights = expert_features - mixed_features
        if weights.norm() <= tolerance:
            break
        best_response = mdp.optimal_policy(linear_reward(weights, features))
        occupancy = mdp.occupancy(best_response)
        step = feature_expectations(occupancy, features) - mixed_features
        squared_length = float((step * step).sum())
        if squared_length == 0.0:  # the best response adds nothing new: mu_bar is the projection
            break
        alpha = min(1.0, max(0.0, float((step * weights).sum()) / squared_length))
        mixed_features = mixed_features + alpha * step
        mixed_occupancy = mixed_occupancy + alpha * (occupancy - mixed_occupancy)
    distance = float((expert_features - mixed_features).norm())
    return FEMResult(policy_from_occupancy(mixed_occupancy), distance, iterations)
