"""Per-step feature maps ``phi_h(s, a) in R^K`` for the feature-matching methods (FEM, GTAL, MaxEnt IRL).

A learner's per-step feature expectation is ``mu_h = sum_{s,a} d_h(s, a) phi_h(s, a)``. With the
one-hot features ``phi_h(s, a) = e_(s,a)`` it is the occupancy ``d_h`` itself, so matching
feature expectations is matching state-action distributions, as in the unified form of
the lecture "Imitation Learning: An Introduction",
``min_pi sum_h psi(d_h^pi, d_hat_h)``.
"""

from __future__ import annotations

import torch

from ilrl.envs.tabular import DTYPE, FiniteMDP


def one_hot_features(n_states: int, n_actions: int) -> torch.Tensor:
    """``phi(s, a) = e_(s,a)``, float64 ``[S, A, S * A]``."""
    return torch.eye(n_states * n_actions, dtype=DTYPE).reshape(n_states, n_actions, n_states * n_actions)


def step_features(mdp: FiniteMDP, features: torch.Tensor | None) -> torch.Tensor:
    """Validate ``features`` (``[S, A, K]``, broadcast over steps, or ``[H, S, A, K]``; ``None`` means
    one-hot) and return them as float64 ``[H, S, A, K]``."""
    if features is None:
        features = one_hot_features(mdp.n_states, mdp.n_actions)
    features = torch.as_tensor(features, dtype=DTYPE)
    if features.dim() == 3:
        features = features.expand(mdp.horizon, *features.shape)
    if features.dim() != 4 or tuple(features.shape[:3]) != (mdp.horizon, mdp.n_states, mdp.n_actions):
        raise ValueError(
            f"features must be [S={mdp.n_states}, A={mdp.n_actions}, K] or [H={mdp.horizon}, S, A, K], "
            f"got {tuple(features.shape)}"
        )
    return features


def feature_expectations(occupancy: torch.Tensor, features: torch.Tensor) -> torch.Tensor:
    """``mu[h, k] = sum_{s,a} d_h(s, a) phi_h(s, a)_k``, ``[H, K]``, from ``occupancy [H, S, A]``."""
    return torch.einsum("hsa,hsak->hk", occupancy, features)


def linear_reward(weights: torch.Tensor, features: torch.Tensor) -> torch.Tensor:
    """``r_h(s, a) = <w_h, phi_h(s, a)>``, ``[H, S, A]``, from ``weights [H, K]``."""
    return torch.einsum("hsak,hk->hsa", features, weights)
