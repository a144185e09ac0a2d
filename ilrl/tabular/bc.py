"""Behavioural cloning by counts, eq. (1) of the lecture "Imitation Learning: An Introduction" (the tabular
maximum-likelihood policy)."""

from __future__ import annotations

import torch

from ilrl.envs.tabular import Trajectories
from ilrl.tabular.counts import visit_counts


def behavioral_cloning(trajectories: Trajectories, n_states: int, n_actions: int) -> torch.Tensor:
    """Tabular BC (Pomerleau, 1991; analysed by Rajaraman et al., 2020), eq. (1) of the lecture.

    ``pi_h(a|s) = #tr_h = (s, a) / sum_a' #tr_h = (s, a')`` where state ``s`` was visited at
    step ``h``, and ``1/|A|`` on unvisited states, separately for every step ``h``. It maximises
    ``sum_h sum_{(s,a) in tr_h} log pi_h(a|s)``. Returns float64 ``[H, S, A]``.

    Example:
        >>> data = Trajectories(torch.tensor([[0, 0], [0, 1]]), torch.tensor([[1, 0], [1, 0]]))
        >>> behavioral_cloning(data, n_states=2, n_actions=2)
        tensor([[[0.0000, 1.0000],
                 [0.5000, 0.5000]],
        <BLANKLINE>
                [[1.0000, 0.0000],
                 [1.0000, 0.0000]]], dtype=torch.float64)
    """
    counts = visit_counts(trajectories, n_states, n_actions)
    visits = counts.sum(-1, keepdim=True)
    uniform = torch.full_like(counts, 1.0 / n_actions)
    return torch.where(visits > 0, counts / visits.clamp_min(1.0), uniform)
