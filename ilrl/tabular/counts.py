"""Dataset statistics of expert trajectories: visited states and the empirical occupancy, eq. (2) of
the lecture "Imitation Learning: An Introduction"."""

from __future__ import annotations

import torch

from ilrl.envs.tabular import DTYPE, Trajectories


def visit_counts(trajectories: Trajectories, n_states: int, n_actions: int) -> torch.Tensor:
    """``#tr_h(., .) = (s, a)``: how often each ``(s, a)`` appears at step ``h``, float64 ``[H, S, A]``."""
    states, actions = trajectories
    if states.shape != actions.shape or states.dim() != 2:
        raise ValueError(f"states and actions must both be [N, H], got {tuple(states.shape)}, {tuple(actions.shape)}")
    if states.numel() and (states.min() < 0 or states.max() >= n_states):
        raise ValueError(f"states must lie in 0..{n_states - 1}")
    if actions.numel() and (actions.min() < 0 or actions.max() >= n_actions):
        raise ValueError(f"actions must lie in 0..{n_actions - 1}")
    horizon = states.shape[1]
    counts = torch.zeros(horizon, n_states * n_actions, dtype=DTYPE)
    flat = (states * n_actions + actions).T  # [H, N]
    counts.scatter_add_(1, flat, torch.ones_like(flat, dtype=DTYPE))
    return counts.reshape(horizon, n_states, n_actions)


def empirical_occupancy(trajectories: Trajectories, n_states: int, n_actions: int) -> torch.Tensor:
    """Eq. (2): ``d_hat_h(s, a) = #tr_h(., .) = (s, a) / N``, float64 ``[H, S, A]``; each step sums to 1.

    Example:
        >>> data = Trajectories(torch.tensor([[0, 1], [1, 1]]), torch.tensor([[0, 0], [0, 1]]))
        >>> empirical_occupancy(data, n_states=2, n_actions=2)[1]
        tensor([[0.0000, 0.0000],
                [0.5000, 0.5000]], dtype=torch.float64)
    """
    n_trajectories = trajectories.states.shape[0]
    if n_trajectories == 0:
        raise ValueError("empirical_occupancy needs at least one trajectory")
    return visit_counts(trajectories, n_states, n_actions) / n_trajectories


def visited_states(trajectories: Trajectories, n_states: int) -> torch.Tensor:
    """Bool ``[H, S]``: True where state ``s`` appears at step ``h`` in the dataset."""
    states = trajectories.states
    visited = torch.zeros(states.shape[1], n_states, dtype=torch.bool)
    if states.numel():
        visited.scatter_(1, states.T, True)
    return visited
