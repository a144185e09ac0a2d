"""Linear programs over the occupancy-measure polytope of a finite-horizon MDP (scipy HiGHS).

A vector ``d[h, s, a] >= 0`` is the occupancy measure of some Markov policy exactly when it
satisfies the flow constraints ``sum_a d_0(s, a) = rho(s)`` and
``sum_a d_{h+1}(s', a) = sum_{s,a} P_h(s'|s, a) d_h(s, a)``; the policy is then recovered by
normalising ``d`` (:func:`ilrl.envs.tabular.policy_from_occupancy`). Distribution-matching
imitation with known transitions (VAIL, MIMIC-MD, GTAL) is an LP over this polytope.

The L1 matching optimum is often not unique (source 000's two-state example has a whole interval
of optimal policies), so :func:`l1_matching` returns the solver's optimum and, from two more LPs
restricted to the optimal set, the optima of highest and lowest true value.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import torch
from scipy import sparse
from scipy.optimize import linprog

from ilrl.envs.tabular import DTYPE, FiniteMDP, policy_from_occupancy


class OptimalSet(NamedTuple):
    """The solver's optimum of a matching LP and the extremes, in true value, of its optimal set.

    ``policy``: the policy of the solver's (HiGHS) optimum. ``best_policy`` / ``worst_policy``:
    the optimal-set policies of highest / lowest true value ``V``, i.e. smallest / largest
    imitation gap. ``loss``: the optimal matching loss. Policies are float64 ``[H, S, A]``.
    """

    policy: torch.Tensor
    best_policy: torch.Tensor
    worst_policy: torch.Tensor
    loss: float

    def gaps(self, mdp: FiniteMDP) -> dict[str, float]:
        """Imitation gaps ``{"solver", "best", "worst"}`` of the three policies on ``mdp``."""
        return {
            "solver": mdp.imitation_gap(self.policy),
            "best": mdp.imitation_gap(self.best_policy),
            "worst": mdp.imitation_gap(self.worst_policy),
        }


def flow_constraints(mdp: FiniteMDP) -> tuple[sparse.csr_matrix, np.ndarray]:
    """``(A_eq, b_eq)`` with ``A_eq @ d = b_eq`` the flow constraints; ``d`` flattened from ``[H, S, A]``.

    Rows ``h * S + s'``: for ``h = 0`` the mass of ``s'`` equals ``rho(s')``; for ``h > 0`` the
    mass of ``s'`` at step ``h`` equals the inflow from step ``h - 1``.
    """
    n_states, n_actions, horizon = mdp.n_states, mdp.n_actions, mdp.horizon
    block = n_states * n_actions
    sum_over_actions = sparse.kron(sparse.identity(n_states), np.ones((1, n_actions)))  # [S, S*A]
    rows = []
    for h in range(horizon):
        row = [None] * horizon
        row[h] = sum_over_actions
        if h > 0:
            inflow = mdp.transitions[h - 1].reshape(block, n_states).T.numpy()  # [S', S*A]
            row[h - 1] = -sparse.csr_matrix(inflow)
        rows.append(row)
    if horizon == 1:
        a_eq = sparse.csr_matrix(sum_over_actions)
    else:
        a_eq = sparse.bmat(rows, format="csr")
    b_eq = np.zeros(horizon * n_states)
    b_eq[:n_states] = mdp.rho.numpy()
    return a_eq, b_eq


def solve(cost: np.ndarray, **problem) -> np.ndarray:
    """``linprog(cost, method="highs", **problem).x``, raising when HiGHS does not report an optimum."""
    result = linprog(cost, method="highs", **problem)
    if result.status != 0:
        raise RuntimeError(f"HiGHS did not solve the LP: {result.message}")
    return result.x


def l1_matching(
    mdp: FiniteMDP,
    target: torch.Tensor,
    allowed: torch.Tensor | None = None,
    tolerance: float = 1e-9,
) -> OptimalSet:
    """Solve ``min_d sum_h ||d_h - target_h||_1`` over occupancy measures ``d`` of ``mdp``.

    Args:
        mdp: the MDP whose (known) transitions define the polytope.
        target: ``[H, S, A]`` occupancy estimate to match (need not be realisable).
        allowed: optional bool ``[H, S, A]``; ``d_h(s, a)`` is forced to 0 where False (MIMIC-MD
            pins the expert action on states its first half of data visited).
        tolerance: the optimal set is taken as ``{d : loss(d) <= L* + tolerance * (1 + L*)}``.

    The LP: where the target is 0, ``|d - 0| = d`` costs ``d`` directly; elsewhere
    ``d - u + v = target`` with ``u, v >= 0`` and cost ``u + v``. (Fewer variables and rows than
    one slack ``t >= |d - target|`` per entry: on |S| = 10, H = 40 the capped LPs below ran in
    milliseconds instead of seconds.) Two
    further LPs maximise and minimise the true value ``sum d * r`` over the optimal set.
    """
    target = torch.as_tensor(target, dtype=DTYPE)
    shape = (mdp.horizon, mdp.n_states, mdp.n_actions)
    if tuple(target.shape) != shape:
        raise ValueError(f"target must be [H, S, A] = {shape}, got {tuple(target.shape)}")
    flat_target = target.reshape(-1).numpy()
    n = flat_target.size
    matched = np.flatnonzero(flat_target != 0)  # entries that get a split slack u - v
    m = matched.size
    flow, flow_rhs = flow_constraints(mdp)
    pick = sparse.csr_matrix((np.ones(m), (np.arange(m), matched)), shape=(m, n))
    slack = sparse.identity(m, format="csr")
    a_eq = sparse.bmat([[flow, None, None], [pick, -slack, slack]], format="csr")
    b_eq = np.concatenate([flow_rhs, flat_target[matched]])
    upper = np.full(n + 2 * m, np.inf)
    if allowed is not None:
        if tuple(allowed.shape) != shape:
            raise ValueError(f"allowed must be [H, S, A] = {shape}, got {tuple(allowed.shape)}")
        upper[:n][~allowed.reshape(-1).numpy()] = 0.0
    bounds = np.stack([np.zeros(n + 2 * m), upper], axis=1)
    problem = dict(A_eq=a_eq, b_eq=b_eq, bounds=bounds)

    loss_cost = np.concatenate([(flat_target == 0).astype(float), np.ones(2 * m)])
    solution = solve(loss_cost, **problem)
    loss = float(loss_cost @ solution)

    # the optimal set: the same polytope with the loss capped at its optimum
    cap = dict(A_ub=sparse.csr_matrix(loss_cost), b_ub=[loss + tolerance * (1.0 + loss)])
    value_cost = np.concatenate([mdp.rewards.reshape(-1).numpy(), np.zeros(2 * m)])
    best = solve(-value_cost, **problem, **cap)
    worst = solve(value_cost, **problem, **cap)

    def policy_of(x: np.ndarray) -> torch.Tensor:
        return policy_from_occupancy(torch.from_numpy(x[:n].copy()).reshape(shape))

    return OptimalSet(policy_of(solution), policy_of(best), policy_of(worst), loss)
