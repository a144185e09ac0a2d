"""Linear programs over the occupancy-measure polytope of a finite-horizon MDP (scipy HiGHS).

A vector ``d[h, s, a] >= 0`` is the occupancy measure of some Markov policy exactly when it
satisfies the flow constraints ``sum_a d_0(s, a) = rho(s)`` and
``sum_a d_{h+1}(s', a) = sum_{s,a} P_h(s'|s, a) d_h(s, a)``; the policy is then recovered by
normalising ``d`` (:func:`ilrl.envs.tabular.policy_from_occupancy`). Distribution-matching
imitation with known transitions (VAIL, MIMIC-MD, GTAL) is an LP over this polytope.

The L1 matching optimum is often not unique (the two-state example of the lecture "Imitation Learning: An Introduction"
has a whole interval of optimal policies), so :func:`l1_matching` returns the solver's optimum and,
from two more LPs over the optimal set, the optima of highest and lowest true value.

How :func:`l1_matching` stays fast at ``|S| = 100``, ``|A| = 2``, ``H = 100`` (orders of magnitude
faster than the plain formulation on Reset Cliff; ``benchmarks/tabular_speed.py`` measures both and
``BENCHMARKS.md`` has the figures), with the answers unchanged:

* **Aggregation.** At step ``h``, states whose target row is zero and that have the same
  transition rows, rewards and allowed actions are interchangeable: their cost is their mass
  whatever they play, and they send it to the same places. They become one variable block
  (Reset Cliff's unvisited good states: one block per step instead of ~36 at N = 100). A
  block's action distribution is played by each of its states, which reproduces the block's
  occupancy exactly.
* **Shared transition rows.** Rows of the (aggregated) transition matrix that repeat (Reset
  Cliff's reset row ``rho``, the same for every good state) enter the flow through one
  auxiliary variable per step, ``z = sum`` of the occupancies that share the row, instead of
  once per state: about 50 thousand non-zeros instead of a million.
* **L1 form.** ``|d - t| = d + t - 2 w`` with ``0 <= w <= t`` and ``w <= d``, one variable and
  one inequality per matched entry; HiGHS's dual simplex was several times faster on it
  than on the split form ``d - t = u - v``.
* **The optimal set by complementary slackness**, not by a loss cap. With one optimal dual of
  the matching LP fixed, a feasible point is optimal exactly when it is complementary to that
  dual: variables with positive reduced cost sit at their bounds, inequalities with non-zero
  multipliers are tight. The best and worst LPs keep the constraints, change bounds and turn
  the tight inequalities into equalities; the alternative, a constraint ``loss(d) <= L*`` (``optimal_set="loss_cap"``, kept for
  checking), is one dense row on a degenerate face, on which HiGHS is far slower at the size
  above.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import torch
from scipy import sparse
from scipy.optimize import linprog

from ilrl.envs.tabular import DTYPE, FiniteMDP, policy_from_occupancy

OPTIMAL_SETS = ("reduced_costs", "loss_cap")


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

    Example:
        >>> from ilrl.envs.tabular import ResetCliff
        >>> mdp = ResetCliff(n_states=3, horizon=2)
        >>> a_eq, b_eq = flow_constraints(mdp)
        >>> a_eq.shape, b_eq.tolist()
        ((6, 12), [0.5, 0.5, 0.0, 0.0, 0.0, 0.0])
        >>> bool(np.allclose(a_eq @ mdp.occupancy(mdp.expert_policy).reshape(-1).numpy(), b_eq))
        True
    """
    n_states, n_actions, horizon = mdp.n_states, mdp.n_actions, mdp.horizon
    sum_over_actions = sparse.kron(sparse.identity(n_states), np.ones((1, n_actions)), format="csr")  # [S, S*A]
    if horizon == 1:
        a_eq = sum_over_actions
    else:
        rows = [[None] * horizon for _ in range(horizon)]
        for h in range(horizon):
            rows[h][h] = sum_over_actions
            if h > 0:
                rows[h][h - 1] = -mdp.transition_matrix(h - 1).T  # [S', S*A]
        a_eq = sparse.bmat(rows, format="csr")
    b_eq = np.zeros(horizon * n_states)
    b_eq[:n_states] = mdp.rho.numpy()
    return a_eq, b_eq


def solve(cost: np.ndarray, method: str = "highs", **problem):
    """``linprog(cost, method=method, **problem)``, raising when HiGHS does not report an optimum.

    Example:
        >>> solve(np.array([1.0, 2.0]), A_eq=np.ones((1, 2)), b_eq=[1.0], bounds=(0, None)).x.tolist()
        [1.0, 0.0]
    """
    result = linprog(cost, method=method, **problem)
    if result.status != 0:
        raise RuntimeError(f"HiGHS did not solve the LP: {result.message}")
    return result


def _state_transition_ids(mdp: FiniteMDP, h: int, cache: dict) -> np.ndarray:
    """An int id per state, equal for states whose transition rows ``P_h(.|s, a)`` agree for every ``a``."""
    key = 0 if mdp.is_stationary else h
    if key not in cache:
        matrix = mdp.transition_matrix(h)
        n_actions = mdp.n_actions
        ids, seen = np.zeros(mdp.n_states, dtype=np.int64), {}
        indptr, indices, data = matrix.indptr, matrix.indices, matrix.data
        for s in range(mdp.n_states):
            start, stop = indptr[s * n_actions], indptr[(s + 1) * n_actions]
            row_key = (indptr[s * n_actions : (s + 1) * n_actions + 1] - start).tobytes()
            row_key += indices[start:stop].tobytes() + data[start:stop].tobytes()
            ids[s] = seen.setdefault(row_key, len(seen))
        cache[key] = ids
    return cache[key]


def _units(mdp: FiniteMDP, h: int, target: np.ndarray, allowed: np.ndarray, cache: dict) -> tuple[np.ndarray, np.ndarray]:
    """``(representatives [U], unit_of_state [S])`` at step ``h``: zero-target states with equal
    transition rows, rewards and allowed actions share a unit; every other state is its own unit."""
    label = np.arange(mdp.n_states)
    zero = np.flatnonzero(~target[h].any(-1))
    if zero.size > 1:
        rows = np.concatenate(
            [
                _state_transition_ids(mdp, h, cache)[zero, None].astype(float),
                mdp.rewards[h].numpy()[zero],
                allowed[h][zero].astype(float),
            ],
            axis=1,
        )
        _, first, inverse = np.unique(rows, axis=0, return_index=True, return_inverse=True)
        label[zero] = zero[first[inverse.ravel()]]
    representatives, unit_of_state = np.unique(label, return_inverse=True)
    return representatives, unit_of_state.ravel()


def _step_inflow(
    matrix: sparse.csr_matrix, picked: np.ndarray, next_unit: np.ndarray, n_next: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rows ``picked`` of ``P_h`` with their columns summed into the next step's units, as sorted COO
    arrays ``(row, unit, value)`` (row-major, units ascending within a row); plain numpy, no per-step
    scipy objects."""
    starts = matrix.indptr[picked]
    lengths = matrix.indptr[picked + 1] - starts
    row = np.repeat(np.arange(picked.size), lengths)
    entry = np.repeat(starts - np.cumsum(lengths) + lengths, lengths) + np.arange(int(lengths.sum()))
    key, inverse = np.unique(row * n_next + next_unit[matrix.indices[entry]], return_inverse=True)
    return key // n_next, key % n_next, np.bincount(inverse.ravel(), weights=matrix.data[entry])


def _shared_rows(row: np.ndarray, col: np.ndarray, val: np.ndarray, n_rows: int, rng) -> np.ndarray:
    """Group id per row of a sorted COO matrix, equal for identical rows: a random projection hashes
    the rows, an entry-by-entry comparison with each group's first row confirms."""
    nnz = np.bincount(row, minlength=n_rows)
    weights = rng.standard_normal((2, int(col.max(initial=0)) + 1))
    hashes = np.column_stack([np.bincount(row, val * w[col], minlength=n_rows) for w in weights] + [nnz])
    _, first, group = np.unique(hashes, axis=0, return_index=True, return_inverse=True)
    group = group.ravel()
    row_start = np.concatenate([[0], np.cumsum(nnz)])
    mirror = row_start[first[group[row]]] + np.arange(row.size) - row_start[row]  # same slot in the group's first row
    mismatch = np.zeros(n_rows, dtype=bool)
    np.logical_or.at(mismatch, row, (col != col[mirror]) | (val != val[mirror]))
    group[mismatch] = group.max(initial=0) + 1 + np.arange(int(mismatch.sum()))  # a hash collision: keep apart
    return group


@dataclass
class _Program:
    """The aggregated matching LP (w-form) and what is needed to map its solution back to policies."""

    problem: dict
    cost: np.ndarray
    value_cost: np.ndarray
    constant: float  # sum of the target: loss = cost @ x + constant
    blocks: list[tuple[int, np.ndarray, np.ndarray]]  # per step: (offset, representatives, unit_of_state)

    def policy(self, x: np.ndarray, n_actions: int) -> torch.Tensor:
        steps = []
        for offset, representatives, unit_of_state in self.blocks:
            block = x[offset : offset + representatives.size * n_actions].reshape(-1, n_actions)
            steps.append(block[unit_of_state])
        return policy_from_occupancy(torch.from_numpy(np.stack(steps)))


def _matching_program(mdp: FiniteMDP, target: np.ndarray, allowed: np.ndarray) -> _Program:
    n_actions, horizon = mdp.n_actions, mdp.horizon
    cache: dict = {}
    units = [_units(mdp, h, target, allowed, cache) for h in range(horizon)]
    sizes = np.array([representatives.size for representatives, _ in units])
    offsets = np.concatenate([[0], np.cumsum(sizes * n_actions)])
    row_offsets = np.concatenate([[0], np.cumsum(sizes)])
    n_x, n_mass = int(offsets[-1]), int(row_offsets[-1])
    x_target = np.concatenate([target[h][rep].ravel() for h, (rep, _) in enumerate(units)])
    x_reward = np.concatenate([mdp.rewards[h].numpy()[rep].ravel() for h, (rep, _) in enumerate(units)])
    x_allowed = np.concatenate([allowed[h][rep].ravel() for h, (rep, _) in enumerate(units)])

    rows, cols, vals = [], [], []
    # mass of each unit at step h: sum_a x[h, u, a]
    unit_index = np.concatenate([np.repeat(np.arange(size), n_actions) + row_offsets[h] for h, size in enumerate(sizes)])
    rows.append(unit_index)
    cols.append(np.arange(n_x))
    vals.append(np.ones(n_x))
    rng = np.random.default_rng(0)
    aux_rows, aux_cols, aux_vals, n_aux = [], [], [], 0
    for h in range(horizon - 1):
        representatives, _ = units[h]
        _, next_unit = units[h + 1]
        picked = (representatives[:, None] * n_actions + np.arange(n_actions)).ravel()
        row, col, val = _step_inflow(mdp.transition_matrix(h), picked, next_unit, int(sizes[h + 1]))
        row_nnz = np.bincount(row, minlength=picked.size)
        if row_nnz.max(initial=0) > 2:
            group = _shared_rows(row, col, val, picked.size, rng)
        else:  # rows of one or two entries: sharing them saves nothing
            group = np.arange(picked.size)
        members = np.bincount(group)
        group_nnz = np.zeros(members.size, dtype=np.int64)
        group_nnz[group] = row_nnz
        shared = members * group_nnz > members + group_nnz + 1  # an auxiliary variable saves non-zeros
        direct = ~shared[group[row]]
        rows.append(row_offsets[h + 1] + col[direct])
        cols.append(offsets[h] + row[direct])
        vals.append(-val[direct])
        for g in np.flatnonzero(shared):
            column = n_x + n_aux
            sharing = np.flatnonzero(group == g)
            # z = sum of the occupancies sharing the row; the flow takes z times the row
            aux_rows.append(np.full(sharing.size + 1, n_aux))
            aux_cols.append(np.concatenate([offsets[h] + sharing, [column]]))
            aux_vals.append(np.concatenate([np.ones(sharing.size), [-1.0]]))
            entries = row == sharing[0]
            rows.append(row_offsets[h + 1] + col[entries])
            cols.append(np.full(int(entries.sum()), column))
            vals.append(-val[entries])
            n_aux += 1
    for r, c, v in zip(aux_rows, aux_cols, aux_vals):
        rows.append(n_mass + r)
        cols.append(c)
        vals.append(v)
    n_flow_vars = n_x + n_aux
    flow = sparse.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n_mass + n_aux, n_flow_vars)
    )
    flow_rhs = np.zeros(n_mass + n_aux)
    flow_rhs[: sizes[0]] = np.bincount(units[0][1], weights=mdp.rho.numpy(), minlength=sizes[0])

    # |x - t| = x + t - 2 w with 0 <= w <= t and w <= x, for the matched entries (t > 0)
    matched = np.flatnonzero(x_target != 0)
    m = matched.size
    a_ub = sparse.hstack(
        [-sparse.csr_matrix((np.ones(m), (np.arange(m), matched)), shape=(m, n_flow_vars)), sparse.identity(m)],
        format="csr",
    )
    a_eq = sparse.hstack([flow, sparse.csr_matrix((flow.shape[0], m))], format="csr")
    upper = np.concatenate([np.where(x_allowed, np.inf, 0.0), np.full(n_aux, np.inf), x_target[matched]])
    bounds = np.column_stack([np.zeros_like(upper), upper])
    cost = np.concatenate([np.ones(n_x), np.zeros(n_aux), -2.0 * np.ones(m)])
    value_cost = np.concatenate([x_reward, np.zeros(n_aux + m)])
    problem = dict(A_eq=a_eq, b_eq=flow_rhs, A_ub=a_ub, b_ub=np.zeros(m), bounds=bounds)
    blocks = [(int(offsets[h]), rep, unit) for h, (rep, unit) in enumerate(units)]
    return _Program(problem, cost, value_cost, float(x_target.sum()), blocks)


def _optimal_face(program: _Program, result, threshold: float) -> dict:
    """The LP's optimal set as bounds and equalities: complementary slackness with HiGHS's optimal dual."""
    problem = program.problem
    bounds = problem["bounds"].copy()
    at_lower = result.lower.marginals > threshold  # positive reduced cost: the variable stays at its lower bound
    at_upper = result.upper.marginals < -threshold
    bounds[at_lower, 1] = bounds[at_lower, 0]
    bounds[at_upper, 0] = bounds[at_upper, 1]
    tight = result.ineqlin.marginals < -threshold  # a non-zero multiplier: the inequality holds with equality
    a_ub, b_ub = problem["A_ub"], problem["b_ub"]
    return dict(
        A_eq=sparse.vstack([problem["A_eq"], a_ub[tight]], format="csr"),
        b_eq=np.concatenate([problem["b_eq"], b_ub[tight]]),
        A_ub=a_ub[~tight],
        b_ub=b_ub[~tight],
        bounds=bounds,
    )


def l1_matching(
    mdp: FiniteMDP,
    target: torch.Tensor,
    allowed: torch.Tensor | None = None,
    tolerance: float = 1e-9,
    optimal_set: str = "reduced_costs",
) -> OptimalSet:
    """Solve ``min_d sum_h ||d_h - target_h||_1`` over occupancy measures ``d`` of ``mdp``.

    Args:
        mdp: the MDP whose (known) transitions define the polytope.
        target: ``[H, S, A]`` occupancy estimate to match (need not be realisable).
        allowed: optional bool ``[H, S, A]``; ``d_h(s, a)`` is forced to 0 where False (MIMIC-MD
            pins the expert action on states its first half of data visited).
        tolerance: ``"reduced_costs"``: reduced costs and multipliers above it count as non-zero
            (a point of the returned set is within ``tolerance`` per unit of mass of the optimal
            loss); ``"loss_cap"``: the optimal set is ``{d : loss(d) <= L* + tolerance (1 + L*)}``.
        optimal_set: how the best and worst LPs describe the optimal set (see the module notes);
            both give the same set, ``"reduced_costs"`` is the fast one.

    Two further LPs maximise and minimise the true value ``sum d * r`` over the optimal set.
    The LP is the aggregated, shared-row, w-form one of the module notes.

    Example (the lecture's two-state example: every pi(a1|s1) in [0.8, 1] is optimal):
        >>> from ilrl.envs.tabular import StandardImitation
        >>> mdp = StandardImitation(n_states=2, n_actions=2, horizon=1)
        >>> target = torch.tensor([[[0.4, 0.0], [0.6, 0.0]]], dtype=torch.float64)
        >>> result = l1_matching(mdp, target)
        >>> round(result.loss, 6), round(float(result.worst_policy[0, 0, 0]), 6)
        (0.2, 0.8)
    """
    if optimal_set not in OPTIMAL_SETS:
        raise ValueError(f"optimal_set must be one of {OPTIMAL_SETS}, got {optimal_set!r}")
    target = torch.as_tensor(target, dtype=DTYPE)
    shape = (mdp.horizon, mdp.n_states, mdp.n_actions)
    if tuple(target.shape) != shape:
        raise ValueError(f"target must be [H, S, A] = {shape}, got {tuple(target.shape)}")
    if allowed is None:
        allowed = torch.ones(shape, dtype=torch.bool)
    if tuple(allowed.shape) != shape:
        raise ValueError(f"allowed must be [H, S, A] = {shape}, got {tuple(allowed.shape)}")
    program = _matching_program(mdp, target.numpy(), allowed.numpy().astype(bool))
    result = solve(program.cost, method="highs-ds", **program.problem)
    loss = float(program.cost @ result.x) + program.constant
    if optimal_set == "reduced_costs":
        face = _optimal_face(program, result, tolerance)
    else:
        cap = program.cost @ result.x + tolerance * (1.0 + abs(loss))
        face = dict(program.problem)
        face["A_ub"] = sparse.vstack([face["A_ub"], sparse.csr_matrix(program.cost)], format="csr")
        face["b_ub"] = np.concatenate([face["b_ub"], [cap]])
    best = solve(-program.value_cost, method="highs-ds", **face)
    worst = solve(program.value_cost, method="highs-ds", **face)
    return OptimalSet(
        program.policy(result.x, mdp.n_actions),
        program.policy(best.x, mdp.n_actions),
        program.policy(worst.x, mdp.n_actions),
        loss,
    )
