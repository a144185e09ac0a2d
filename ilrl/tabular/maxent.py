"""Maximum-entropy IRL (Ziebart et al., 2008) with exact soft value iteration and visitation frequencies."""

from __future__ import annotations

from typing import NamedTuple

import torch

from ilrl.envs.tabular import DTYPE, FiniteMDP, Trajectories
from ilrl.tabular.counts import empirical_occupancy
from ilrl.tabular.features import feature_expectations, step_features


class MaxEntResult(NamedTuple):
    """``weights`` ``[K]``; ``reward`` ``r_h(s, a) = <weights, phi_h(s, a)>`` ``[H, S, A]``; ``policy`` the
    soft-optimal policy of that reward ``[H, S, A]``; ``feature_gap`` ``||mu_hat_E - mu(pi)||_inf`` at the end."""

    weights: torch.Tensor
    reward: torch.Tensor
    policy: torch.Tensor
    feature_gap: float


def soft_value_iteration(mdp: FiniteMDP, reward: torch.Tensor) -> torch.Tensor:
    """Finite-horizon soft Bellman backup, ``Q_h = r_h + P_h V_{h+1}``, ``V_h = logsumexp_a Q_h``;
    returns the policy ``pi_h(a|s) = exp(Q_h(s, a) - V_h(s))``, ``[H, S, A]``."""
    values = torch.zeros(mdp.n_states, dtype=DTYPE)
    policy = torch.zeros(mdp.horizon, mdp.n_states, mdp.n_actions, dtype=DTYPE)
    for h in reversed(range(mdp.horizon)):
        q_values = reward[h] + mdp.transitions[h] @ values
        values = torch.logsumexp(q_values, dim=-1)
        policy[h] = torch.exp(q_values - values.unsqueeze(-1))
    return policy


def maxent_irl(
    mdp: FiniteMDP,
    trajectories: Trajectories,
    features: torch.Tensor | None = None,
    learning_rate: float = 1.0,
    n_iterations: int = 200,
    l2: float = 0.0,
) -> MaxEntResult:
    """Ziebart, Maas, Bagnell and Dey (2008), "Maximum Entropy Inverse Reinforcement Learning".

    The expert is modelled as ``P(tau) ~ exp(sum_h r(s_h, a_h))`` with ``r(s, a) = <theta, phi(s, a)>``;
    with known transitions the likelihood's gradient is ``mu_hat_E - mu(pi_theta)``, the
    empirical feature counts (summed over the ``H`` steps) minus those of the soft-optimal
    policy, whose state-visitation frequencies are computed exactly here (forward pass, started
    from the demonstrations' initial-state frequencies as in the paper's Algorithm 1) after a
    finite-horizon soft value iteration (backward pass). Gradient ascent (divided by ``H`` so
    the step does not grow with the horizon) with an optional L2 penalty ``l2 ||theta||^2 / 2``.

    Args:
        features: ``phi`` as ``[S, A, K]`` (one reward for all steps, as in the paper) or
            ``[H, S, A, K]``; ``None``: one-hot ``(s, a)`` features, a free tabular reward.

    Example:
        >>> from ilrl.envs.tabular import StandardImitation
        >>> mdp = StandardImitation(n_states=3, horizon=4)
        >>> data = mdp.sample(mdp.expert_policy, 30, torch.Generator().manual_seed(0))
        >>> result = maxent_irl(mdp, data)
        >>> bool((result.reward[0, :, 0] > result.reward[0, :, 1]).all())  # the expert action earns more
        True
        >>> mdp.imitation_gap(result.policy) < 0.1 * mdp.imitation_gap(torch.full((3, 2), 0.5))
        True
    """
    features = step_features(mdp, features)
    expert_occupancy = empirical_occupancy(trajectories, mdp.n_states, mdp.n_actions)
    expert_counts = feature_expectations(expert_occupancy, features).sum(0)
    initial = expert_occupancy[0].sum(-1)
    weights = torch.zeros(features.shape[-1], dtype=DTYPE)
    for _ in range(n_iterations):
        reward = features @ weights
        policy = soft_value_iteration(mdp, reward)
        counts = feature_expectations(mdp.occupancy(policy, initial), features).sum(0)
        weights = weights + learning_rate * ((expert_counts - counts) / mdp.horizon - l2 * weights)
    reward = features @ weights
    policy = soft_value_iteration(mdp, reward)
    counts = feature_expectations(mdp.occupancy(policy, initial), features).sum(0)
    return MaxEntResult(weights, reward, policy, float((expert_counts - counts).abs().max()))
