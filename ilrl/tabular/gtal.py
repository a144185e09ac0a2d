"""GTAL: game-theoretic apprenticeship learning (Syed and Schapire, 2007), as an LP or by multiplicative weights."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import torch
from scipy import sparse

from ilrl.envs.tabular import FiniteMDP, Trajectories, policy_from_occupancy
from ilrl.tabular.counts import empirical_occupancy
from ilrl.tabular.features import feature_expectations, linear_reward, one_hot_features, step_features
from ilrl.tabular.occupancy_lp import flow_constraints, solve


class GTALResult(NamedTuple):
    """``policy`` (float64 ``[H, S, A]``) and its game value ``sum_h min_k (mu_h(pi) - mu_hat_h)_k`` (<= 0
    with the default features; 0 means the empirical expert is matched exactly)."""

    policy: torch.Tensor
    game_value: float


def signed_one_hot_features(n_states: int, n_actions: int) -> torch.Tensor:
    """``phi(s, a) = (e_(s,a), -e_(s,a))``, ``[S, A, 2 S A]``: a convex combination of these is any
    reward with ``||r||_1 <= 1``, so the game's inner minimum is ``-||d_h - d_hat_h||_inf``."""
    one_hot = one_hot_features(n_states, n_actions)
    return torch.cat([one_hot, -one_hot], dim=-1)


def _game_value(occupancy: torch.Tensor, expert_features: torch.Tensor, features: torch.Tensor) -> float:
    return float((feature_expectations(occupancy, features) - expert_features).min(-1).values.sum())


def gtal(
    mdp: FiniteMDP,
    trajectories: Trajectories,
    features: torch.Tensor | None = None,
    method: str = "mw",
    n_iterations: int = 200,
) -> GTALResult:
    """Syed and Schapire (2007), "A Game-Theoretic Approach to Apprenticeship Learning" (MWAL).

    The game ``max_pi sum_h min_{w_h in simplex} <w_h, mu_h(pi) - mu_hat_h>`` with per-step
    feature expectations ``mu_h = sum_{s,a} d_h(s, a) phi_h(s, a)`` and ``mu_hat`` from the
    empirical occupancy (eq. (2) of the lecture "Imitation Learning: An Introduction"). The
    reward player picks one convex combination of features per step (a finite-horizon reward may change with ``h``; the paper's discounted
    setting has one). With the default signed one-hot features (:func:`signed_one_hot_features`)
    the inner minimum is ``-||d_h^pi - d_hat_h||_inf``, so GTAL is the lecture's
    ``min_pi sum_h psi(d_h^pi, d_hat_h)`` with ``psi = L_inf``.

    Args:
        features: ``[S, A, K]`` or ``[H, S, A, K]`` with entries in ``[-1, 1]``; ``None``: signed one-hot.
        method: ``"mw"`` runs the paper's MWAL: multiplicative weights for ``w`` against best
            responses, returning the mixture of the ``n_iterations`` policies, iterate ``t``
            weighted by ``t`` (the paper mixes them uniformly; that keeps ``1/T`` of the first
            best response, to the uniform reward: the uniform policy, whose gap is ~H on Reset
            Cliff. With ``T = 100``, ``H = 20``, ``N = 1024`` that alone left a gap of 0.19);
            ``"lp"`` solves the game exactly as the LP ``max sum_h B_h`` s.t.
            ``B_h <= mu_h(d)_k - mu_hat_h,k`` over occupancy measures ``d`` (Syed, Bowling and
            Schapire, 2008). The L_inf game has a large optimal set and HiGHS returns one of its
            vertices, which can be far from the expert (on Standard Imitation, H = 40, a gap of
            14.9 where MWAL's mixture had 4.8), so ``"mw"`` is the default.

    Example:
        >>> from ilrl.envs.tabular import StandardImitation
        >>> mdp = StandardImitation(n_states=2, n_actions=2, horizon=1)
        >>> data = Trajectories(torch.tensor([[0]] * 4 + [[1]] * 6), torch.zeros(10, 1, dtype=torch.int64))
        >>> round(gtal(mdp, data, method="lp").game_value, 6)  # the best L_inf error: d(s2, a1) <= 0.5 < 0.6
        -0.1
        >>> round(gtal(mdp, data).game_value, 2)  # MWAL approaches it
        -0.1
    """
    if features is None:
        features = signed_one_hot_features(mdp.n_states, mdp.n_actions)
    features = step_features(mdp, features)
    expert_features = feature_expectations(empirical_occupancy(trajectories, mdp.n_states, mdp.n_actions), features)
    if method == "lp":
        occupancy = _solve_game_lp(mdp, features, expert_features)
    elif method == "mw":
        occupancy = _multiplicative_weights(mdp, features, expert_features, n_iterations)
    else:
        raise ValueError(f"method must be 'lp' or 'mw', got {method!r}")
    return GTALResult(policy_from_occupancy(occupancy), _game_value(occupancy, expert_features, features))


def _solve_game_lp(mdp: FiniteMDP, features: torch.Tensor, expert_features: torch.Tensor) -> torch.Tensor:
    horizon, n_features = expert_features.shape
    block = mdp.n_states * mdp.n_actions
    n = horizon * block
    flow, flow_rhs = flow_constraints(mdp)
    # row (h, k): B_h - sum_{s,a} phi_h(s, a)_k d_h(s, a) <= -mu_hat_h,k
    per_step = [sparse.csr_matrix(features[h].reshape(block, n_features).T.numpy()) for h in range(horizon)]
    a_ub = sparse.hstack(
        [-sparse.block_diag(per_step), sparse.kron(sparse.identity(horizon), np.ones((n_features, 1)))], format="csr"
    )
    b_ub = -expert_features.reshape(-1).numpy()
    a_eq = sparse.hstack([flow, sparse.csr_matrix((flow.shape[0], horizon))], format="csr")
    cost = np.concatenate([np.zeros(n), -np.ones(horizon)])
    bounds = [(0, None)] * n + [(None, None)] * horizon
    solution = solve(cost, A_ub=a_ub, b_ub=b_ub, A_eq=a_eq, b_eq=flow_rhs, bounds=bounds).x
    return torch.from_numpy(solution[:n].copy()).reshape(horizon, mdp.n_states, mdp.n_actions)


def _multiplicative_weights(
    mdp: FiniteMDP, features: torch.Tensor, expert_features: torch.Tensor, n_iterations: int
) -> torch.Tensor:
    scale = float(features.abs().max())
    if scale > 1.0:
        raise ValueError(f"MWAL needs features in [-1, 1], got max |phi| = {scale:.3g}")
    horizon, n_features = expert_features.shape
    beta = 1.0 / (1.0 + math.sqrt(2.0 * math.log(max(n_features, 2)) / n_iterations))  # the paper's rate
    log_weights = torch.zeros(horizon, n_features, dtype=torch.float64)
    occupancy_sum = torch.zeros(horizon, mdp.n_states, mdp.n_actions, dtype=torch.float64)
    for iteration in range(1, n_iterations + 1):
        weights = torch.softmax(log_weights, dim=-1)
        best_response = mdp.optimal_policy(linear_reward(weights, features))
        occupancy = mdp.occupancy(best_response)
        occupancy_sum += iteration * occupancy
        # the paper's loss G in [0, 1]: weight moves to the features where the learner trails the expert
        loss = (feature_expectations(occupancy, features) - expert_features + 2.0) / 4.0
        log_weights += loss * math.log(beta)
    return occupancy_sum / (n_iterations * (n_iterations + 1) / 2)
