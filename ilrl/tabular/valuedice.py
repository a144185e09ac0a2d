"""Offline ValueDICE on a finite MDP, solved exactly: the tabular case of the lecture "Imitation Learning:
An Introduction", where offline ValueDICE (Kostrikov, Nachum and Tompson, 2020, "Imitation Learning via
Off-Policy Distribution Matching") reduces to behavioural cloning (Li et al., 2022, "Rethinking ValueDICE:
Does It Really Improve Performance?").

The objective, finite-horizon and time-indexed (``nu[h, s, a]``, ``pi[h, s, a]``, ``nu[H] = 0``), with
every expectation replaced by the expert data's, since offline the replay data is the expert data (so the
paper's replay mix ``alpha`` changes nothing)::

    J(pi, nu) = log E_{(h,s,a) ~ q}[exp(nu_h(s, a) - (P_hat_h pi_{h+1} nu_{h+1})(s, a))]
                - (1/H) E_{s ~ rho_hat, a ~ pi_0}[nu_0(s, a)]

with ``q = d_hat / H`` the empirical occupancy of eq. (2) spread uniformly over the H steps,
``P_hat_h(s'|s, a)`` the data's transition counts and ``rho_hat`` its initial states. ``nu`` minimises
``J``, ``pi`` maximises it (the paper's ``max_pi min_nu``).

Derivation of the optimum. The map ``nu -> x = nu - P_hat pi nu`` is invertible (triangular in ``h``)
and ``E_{p}[x] = (1/H) E_{rho_hat, pi_0}[nu_0]`` (telescoping), where ``p = d^pi / H`` is pi's
occupancy in the empirical MDP ``(P_hat, rho_hat)``. So ``J = log E_q[e^x] - E_p[x]``, the
Donsker-Varadhan form, and ``min_nu J = -KL(p || q)``, attained at ``x = log(p / q)`` (up to a constant):
``nu*`` is the value of the cost ``log(p / q)`` under ``pi``, by backward induction. If ``pi`` plays an
action the data never shows in a visited state, ``p`` leaves the support of ``q`` and ``min_nu J = -inf``;
otherwise ``max_pi -KL(p || q) = 0``, reached exactly when ``p = q``, i.e. ``pi = pi_BC`` on every visited
``(h, s)``. On unvisited states ``J`` does not depend on ``pi`` at all: every policy there is optimal, and
offline ValueDICE, like BC, has no information to choose one.

The solver does not assume this answer: it solves the inner problem in closed form as above and the outer
one by exact policy mirror ascent, ``pi_h(a|s) <- pi_h(a|s) exp(-eta nu*_h(s, a))`` normalised over the
actions seen at ``(h, s)`` (``dJ/dpi_h(a|s) = -p_h(s) nu*_h(s, a)``, by the envelope theorem), from the
uniform policy, halving ``eta`` whenever a step would lower ``J``, until the policy moves by less than
``tolerance``. Unvisited states keep the initial uniform
policy. The neural estimator of :class:`ilrl.objectives.ValueDICELoss` puts a sampled ``s'`` inside the
exponent instead of ``P_hat``'s expectation; the two agree when the data's transitions are deterministic.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import torch

from ilrl.envs.tabular import DTYPE, FiniteMDP, Trajectories
from ilrl.tabular.bc import behavioral_cloning
from ilrl.tabular.counts import visit_counts, visited_states


class ValueDICEResult(NamedTuple):
    """The saddle point found by :func:`valuedice`: ``policy`` and ``nu`` (float64 ``[H, S, A]``), the
    objective ``J(policy, nu) = -KL(p || q)`` and the number of mirror-ascent iterations."""

    policy: torch.Tensor
    nu: torch.Tensor
    objective: float
    iterations: int


class _EmpiricalModel(NamedTuple):
    q: np.ndarray  # [H, S, A] empirical occupancy d_hat (each step sums to 1)
    support: np.ndarray  # [H, S, A] bool: (s, a) seen at step h
    transitions: np.ndarray  # [H-1, S, A, S] P_hat_h(s'|s, a) on the support, 0 elsewhere
    rho: np.ndarray  # [S] empirical initial distribution


def _empirical_model(trajectories: Trajectories, n_states: int, n_actions: int) -> _EmpiricalModel:
    counts = visit_counts(trajectories, n_states, n_actions).numpy()
    n_trajectories, horizon = trajectories.states.shape
    if n_trajectories == 0:
        raise ValueError("valuedice needs at least one trajectory")
    states, actions = trajectories.states.numpy(), trajectories.actions.numpy()
    transitions = np.zeros((max(horizon - 1, 0), n_states, n_actions, n_states))
    for h in range(horizon - 1):
        np.add.at(transitions[h], (states[:, h], actions[:, h], states[:, h + 1]), 1.0)
    transitions /= np.maximum(counts[:-1, :, :, None], 1.0)
    return _EmpiricalModel(counts / n_trajectories, counts > 0, transitions, counts[0].sum(-1) / n_trajectories)


def _occupancy(model: _EmpiricalModel, policy: np.ndarray) -> np.ndarray:
    """pi's occupancy ``d_h(s, a)`` in the empirical MDP ``(P_hat, rho_hat)``, ``[H, S, A]``."""
    occupancy = np.zeros_like(policy)
    state = model.rho
    for h in range(policy.shape[0]):
        occupancy[h] = state[:, None] * policy[h]
        if h + 1 < policy.shape[0]:
            state = np.einsum("sa,sat->t", occupancy[h], model.transitions[h])
    return occupancy


def _next_values(model: _EmpiricalModel, policy: np.ndarray, nu: np.ndarray) -> np.ndarray:
    """``(P_hat_h pi_{h+1} nu_{h+1})(s, a)``, ``[H, S, A]`` (0 at the last step)."""
    backed = np.zeros_like(nu)
    for h in range(nu.shape[0] - 1):
        backed[h] = model.transitions[h] @ (policy[h + 1] * nu[h + 1]).sum(-1)
    return backed


def _objective(model: _EmpiricalModel, policy: np.ndarray, nu: np.ndarray) -> float:
    horizon = policy.shape[0]
    x = (nu - _next_values(model, policy, nu))[model.support]
    weights = model.q[model.support] / horizon
    shift = x.max()
    log_mean_exp = shift + math.log(float((weights * np.exp(x - shift)).sum()))
    return float(log_mean_exp - (model.rho[:, None] * policy[0] * nu[0]).sum() / horizon)


def _best_nu(model: _EmpiricalModel, policy: np.ndarray) -> np.ndarray:
    """The exact inner minimiser: ``nu`` with ``nu - P_hat pi nu = log(p / q)`` on the support, 0 off it."""
    occupancy = _occupancy(model, policy)
    cost = np.zeros_like(policy)
    cost[model.support] = np.log(np.maximum(occupancy[model.support], 1e-300) / model.q[model.support])
    nu = np.zeros_like(policy)
    for h in reversed(range(policy.shape[0])):
        nu[h] = cost[h]
        if h + 1 < policy.shape[0]:
            nu[h] += model.transitions[h] @ (policy[h + 1] * nu[h + 1]).sum(-1)
        nu[h] = np.where(model.support[h], nu[h], 0.0)
    return nu


def valuedice_objective(trajectories: Trajectories, policy: torch.Tensor, nu: torch.Tensor) -> float:
    """Offline ValueDICE's ``J(pi, nu)`` (see :mod:`ilrl.tabular.valuedice`) on the expert data.

    ``pi`` maximises it, ``nu`` minimises it; ``min_nu J(pi, nu) = -KL(p || q) <= 0``. Kostrikov, Nachum and
    Tompson (2020), "Imitation Learning via Off-Policy Distribution Matching", eq. (13), in the finite-horizon
    offline form. ``policy`` and ``nu`` are ``[H, S, A]``.

    Example (one trajectory: BC's policy and ``nu = 0`` give ``J = 0``):
        >>> data = Trajectories(torch.tensor([[0, 1]]), torch.tensor([[1, 0]]))
        >>> pi = behavioral_cloning(data, n_states=2, n_actions=2)
        >>> valuedice_objective(data, pi, torch.zeros(2, 2, 2))
        0.0
    """
    horizon, n_states, n_actions = policy.shape
    model = _empirical_model(trajectories, n_states, n_actions)
    policy = torch.as_tensor(policy, dtype=DTYPE).numpy()
    nu = torch.as_tensor(nu, dtype=DTYPE).numpy()
    if nu.shape != policy.shape or horizon != trajectories.states.shape[1]:
        raise ValueError(
            f"policy and nu must both be [H={trajectories.states.shape[1]}, S, A], got "
            f"{tuple(policy.shape)} and {tuple(nu.shape)}"
        )
    return _objective(model, policy, nu)


def valuedice(
    trajectories: Trajectories,
    n_states: int,
    n_actions: int,
    step_size: float = 0.5,
    tolerance: float = 1e-10,
    max_iterations: int = 10_000,
) -> ValueDICEResult:
    """Offline tabular ValueDICE (Kostrikov, Nachum and Tompson, 2020), solved exactly: ``max_pi min_nu J``.

    The inner minimum over ``nu`` is taken in closed form (``nu*`` is the value of the cost ``log(p / q)``),
    the outer maximum over ``pi`` by exact policy mirror ascent with ``step_size`` over the actions the data
    shows at each visited ``(h, s)``; the method and the derivation of the optimum (``pi_BC`` on visited
    states, anything on unvisited ones) are in :mod:`ilrl.tabular.valuedice`. It reads only the data, like
    :func:`ilrl.tabular.behavioral_cloning`. Unvisited states keep the uniform initial policy.

    Example (a stochastic expert: ValueDICE recovers the counts 2/3, 1/3 at the visited state):
        >>> data = Trajectories(torch.tensor([[0], [0], [0]]), torch.tensor([[0], [0], [1]]))
        >>> result = valuedice(data, n_states=2, n_actions=2)
        >>> result.policy[0].round(decimals=4)
        tensor([[0.6667, 0.3333],
                [0.5000, 0.5000]], dtype=torch.float64)
        >>> abs(result.objective) < 1e-9
        True
    """
    if not step_size > 0:
        raise ValueError(f"step_size must be > 0, got {step_size!r}")
    model = _empirical_model(trajectories, n_states, n_actions)
    visited = model.support.any(-1, keepdims=True)
    allowed = np.where(visited, model.support, True)  # unseen actions at visited states get probability 0
    policy = allowed / allowed.sum(-1, keepdims=True)
    nu = _best_nu(model, policy)
    objective = _objective(model, policy, nu)
    iterations = 0
    while iterations < max_iterations:
        iterations += 1
        logits = np.where(allowed, np.log(np.maximum(policy, 1e-300)) - step_size * nu, -np.inf)
        logits -= logits.max(-1, keepdims=True)
        updated = np.exp(logits)
        updated /= updated.sum(-1, keepdims=True)
        updated_nu = _best_nu(model, updated)
        updated_objective = _objective(model, updated, updated_nu)
        if updated_objective < objective - 1e-12:  # overshot: an ascent step must not lower J
            step_size /= 2
            continue
        change = np.abs(updated - policy).max()
        policy, nu, objective = updated, updated_nu, updated_objective
        if change < tolerance:
            break
    return ValueDICEResult(
        torch.from_numpy(policy), torch.from_numpy(nu), float(objective), iterations
    )


class ValueDICEComparison(NamedTuple):
    """Offline ValueDICE beside BC on one dataset, state by state, with exact values.

    ``visited``: bool ``[H, S]``; ``difference``: ``max_a |pi_VD - pi_BC|`` per ``(h, s)``, ``[H, S]``;
    ``value_bc``, ``value_valuedice``, ``value_expert``: ``V(pi)`` in the true MDP; ``value_best`` and
    ``value_worst``: the best and worst values over ValueDICE's whole optimal set (BC on visited states,
    any actions on unvisited ones).
    """

    visited: torch.Tensor
    difference: torch.Tensor
    value_bc: float
    value_valuedice: float
    value_expert: float
    value_best: float
    value_worst: float

    @property
    def max_difference_visited(self) -> float:
        """The largest policy difference on visited states (0 up to the solver's tolerance)."""
        return float(self.difference[self.visited].max()) if self.visited.any() else 0.0


def _extreme_value(mdp: FiniteMDP, fixed: torch.Tensor, visited: torch.Tensor, best: bool) -> float:
    """``max`` (or ``min``) of ``V(pi)`` over policies equal to ``fixed`` on ``visited`` ``(h, s)``."""
    values = np.zeros(mdp.n_states)
    fixed, visited, rewards = fixed.numpy(), visited.numpy(), mdp.rewards.numpy()
    for h in reversed(range(mdp.horizon)):
        q_values = rewards[h] + mdp.backup(h, values)
        free = q_values.max(-1) if best else q_values.min(-1)
        values = np.where(visited[h], (fixed[h] * q_values).sum(-1), free)
    return float(mdp.rho.numpy() @ values)


def compare_valuedice_bc(mdp: FiniteMDP, trajectories: Trajectories, **solver_kwargs) -> ValueDICEComparison:
    """Offline ValueDICE (:func:`valuedice`) against tabular BC (:func:`ilrl.tabular.behavioral_cloning`) on
    the same ``trajectories``, the lecture "Imitation Learning: An Introduction"'s claim that in the tabular
    case offline ValueDICE reduces to BC (Li et al., 2022, "Rethinking ValueDICE: Does It Really Improve
    Performance?"). ``solver_kwargs`` go to :func:`valuedice`.

    Example (Reset Cliff, 5 expert trajectories: equal on visited states, so equal values):
        >>> from ilrl.envs.tabular import ResetCliff
        >>> mdp = ResetCliff(n_states=6, horizon=4)
        >>> data = mdp.sample(mdp.expert_policy, 5, generator=torch.Generator().manual_seed(0))
        >>> comparison = compare_valuedice_bc(mdp, data)
        >>> comparison.max_difference_visited < 1e-9, abs(comparison.value_bc - comparison.value_valuedice) < 1e-9
        (True, True)
        >>> comparison.value_worst <= comparison.value_bc <= comparison.value_best  # the choice on unvisited states
        True
        >>> round(comparison.value_best, 9) == round(comparison.value_expert, 9)  # the expert's action there
        True
    """
    result = valuedice(trajectories, mdp.n_states, mdp.n_actions, **solver_kwargs)
    bc = behavioral_cloning(trajectories, mdp.n_states, mdp.n_actions)
    visited = visited_states(trajectories, mdp.n_states)
    return ValueDICEComparison(
        visited=visited,
        difference=(result.policy - bc).abs().amax(-1),
        value_bc=mdp.value(bc),
        value_valuedice=mdp.value(result.policy),
        value_expert=mdp.value(mdp.expert_policy) if mdp.expert_policy is not None else float("nan"),
        value_best=_extreme_value(mdp, bc, visited, best=True),
        value_worst=_extreme_value(mdp, bc, visited, best=False),
    )
