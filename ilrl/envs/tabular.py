"""Finite-horizon tabular MDPs with exact tensors, and the two instances of the lecture
"Imitation Learning: An Introduction".

A :class:`FiniteMDP` holds ``P[h, s, a, s']``, ``r[h, s, a]``, ``rho[s]`` and the horizon ``H`` as
float64 tensors, so values, occupancy measures and imitation gaps are computed exactly (backward
induction and forward propagation) instead of estimated. :class:`ResetCliff` (Rajaraman et al.,
2020, the lower-bound instance of offline imitation) and :class:`StandardImitation` (the hard
instance for vanilla AIL, Xu et al., 2022) are the lecture's instances. :class:`TabularEnv` is a
batched TorchRL view of any :class:`FiniteMDP`, for sampling trajectories with TorchRL policies.

Conventions: a policy is a tensor ``pi[h, s, a]`` (a stationary ``pi[s, a]`` is broadcast over
steps); time steps run ``h = 0 .. H-1`` (the lecture counts from 1); the imitation gap is
``V(pi_E) - V(pi)``, non-negative when the expert is optimal (the lecture writes the difference
the other way round but bounds it from above, so it means this quantity).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import torch
from scipy import sparse
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModule
from torch import nn
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from ilrl.data import keys

STATE = "state"  # int64 []: index of the tabular state (TabularEnv); the one-hot is under "observation"
EXPERT_ACTION = 0  # the expert's (rewarded) action in ResetCliff and StandardImitation
DTYPE = torch.float64
PROBABILITY_ATOL = 1e-6


class Trajectories(NamedTuple):
    """N trajectories of length H as index tensors: ``states`` and ``actions``, int64 [N, H]."""

    states: torch.Tensor
    actions: torch.Tensor


def _check_distribution(probabilities: torch.Tensor, name: str) -> None:
    if (probabilities < -PROBABILITY_ATOL).any():
        raise ValueError(f"{name} has negative entries (min {probabilities.min().item():.3g})")
    sums = probabilities.sum(-1)
    if not torch.allclose(sums, torch.ones_like(sums), atol=PROBABILITY_ATOL):
        worst = (sums - 1).abs().max().item()
        raise ValueError(f"{name} must sum to 1 over its last dimension (off by up to {worst:.3g})")


def policy_from_occupancy(occupancy: torch.Tensor, min_mass: float = 1e-12) -> torch.Tensor:
    """The Markov policy ``pi_h(a|s) = d_h(s, a) / sum_a' d_h(s, a')`` that induces ``occupancy``.

    States with (almost) no mass get the uniform policy: their actions do not change the value.
    Solver noise (tiny negative entries) is clipped to zero.

    Example:
        >>> d = torch.tensor([[[0.3, 0.1], [0.0, 0.0]]], dtype=torch.float64)
        >>> policy_from_occupancy(d)
        tensor([[[0.7500, 0.2500],
                 [0.5000, 0.5000]]], dtype=torch.float64)
    """
    occupancy = occupancy.to(DTYPE).clamp_min(0.0)
    mass = occupancy.sum(-1, keepdim=True)
    uniform = torch.full_like(occupancy, 1.0 / occupancy.shape[-1])
    return torch.where(mass > min_mass, occupancy / mass.clamp_min(min_mass), uniform)


class FiniteMDP:
    """A finite-horizon MDP ``(S, A, P, r, rho, H)`` with exact policy evaluation.

    Args:
        transitions: ``P[s, a, s']`` (stationary, broadcast over steps) or ``P[h, s, a, s']`` as a
            dense tensor; or, for large MDPs, a ``scipy.sparse`` matrix ``[S * A, S]`` (row
            ``s * A + a`` is ``P(.|s, a)``, stationary): see :meth:`deterministic`.
        rewards: ``r[s, a]`` or ``r[h, s, a]``.
        rho: initial state distribution ``rho[s]``.
        horizon: number of decisions ``H`` per episode.
        expert_policy: optional ``pi_E[h, s, a]`` (or ``[s, a]``), used by :meth:`imitation_gap`.

    Everything is stored as float64; dense ``transitions`` are ``[H, S, A, S]`` and ``rewards``
    ``[H, S, A]`` (expanded views when given stationary). The backward and forward loops over
    ``h`` run on numpy views of these tensors and return tensors: on such small arrays numpy's
    per-call overhead is several times smaller than torch's, and the iterative solvers call them
    thousands of times. Solvers reach the transitions only through :meth:`backup`, :meth:`push`, :meth:`transition_matrix`
    and :meth:`next_state_distribution`, which work for both storages; a sparse MDP (the
    3375-state Doors grid, :mod:`ilrl.tabular.doors`, whose dense ``P`` would take 455 MB) has
    no dense ``transitions`` tensor.

    Example:
        >>> P = torch.tensor([[[1.0, 0.0], [0.0, 1.0]], [[0.0, 1.0], [0.0, 1.0]]])
        >>> r = torch.tensor([[1.0, 0.0], [0.0, 0.0]])
        >>> mdp = FiniteMDP(P, r, rho=torch.tensor([1.0, 0.0]), horizon=3)
        >>> mdp.value(torch.tensor([[0.5, 0.5], [0.5, 0.5]]))
        0.875
        >>> mdp.state_occupancy(torch.tensor([[0.5, 0.5], [1.0, 0.0]]))[2]
        tensor([0.2500, 0.7500], dtype=torch.float64)
    """

    def __init__(
        self,
        transitions: torch.Tensor | sparse.spmatrix | sparse.sparray,
        rewards: torch.Tensor,
        rho: torch.Tensor,
        horizon: int,
        expert_policy: torch.Tensor | None = None,
    ):
        if not isinstance(horizon, int) or horizon < 1:
            raise ValueError(f"horizon must be a positive int, got {horizon!r}")
        rewards = torch.as_tensor(rewards, dtype=DTYPE)
        rho = torch.as_tensor(rho, dtype=DTYPE)
        self._dense: torch.Tensor | None = None
        self._matrices: dict[int, sparse.csr_matrix] = {}
        if sparse.issparse(transitions):
            if rewards.dim() not in (2, 3):
                raise ValueError(f"rewards must be [S, A] or [H, S, A], got {tuple(rewards.shape)}")
            n_states, n_actions = rewards.shape[-2], rewards.shape[-1]
            matrix = sparse.csr_matrix(transitions, dtype=np.float64)
            if matrix.shape != (n_states * n_actions, n_states):
                raise ValueError(
                    f"sparse transitions must be [S * A = {n_states * n_actions}, S = {n_states}] (S, A from "
                    f"rewards), got {matrix.shape}"
                )
            if matrix.nnz and matrix.data.min() < -PROBABILITY_ATOL:
                raise ValueError(f"transitions has negative entries (min {matrix.data.min():.3g})")
            sums = np.asarray(matrix.sum(1)).ravel()
            if not np.allclose(sums, 1.0, atol=PROBABILITY_ATOL):
                raise ValueError(
                    f"transitions P[s, a, :] must sum to 1 over its last dimension "
                    f"(off by up to {np.abs(sums - 1).max():.3g})"
                )
            matrix.sort_indices()
            self._matrices = {h: matrix for h in range(horizon)}
            self._stationary = True
        else:
            transitions = torch.as_tensor(transitions, dtype=DTYPE)
            self._stationary = transitions.dim() == 3
            if transitions.dim() == 3:
                transitions = transitions.expand(horizon, *transitions.shape)
            if transitions.dim() != 4 or transitions.shape[0] != horizon or transitions.shape[1] != transitions.shape[3]:
                raise ValueError(
                    f"transitions must be [S, A, S] or [H={horizon}, S, A, S], got {tuple(transitions.shape)}"
                )
            n_states, n_actions = transitions.shape[1], transitions.shape[2]
            _check_distribution(transitions, "transitions P[h, s, a, :]")
            self._dense = transitions
            self._dense_np = transitions.numpy()
        if rewards.dim() == 2:
            rewards = rewards.expand(horizon, *rewards.shape)
        if tuple(rewards.shape) != (horizon, n_states, n_actions):
            raise ValueError(
                f"rewards must be [S={n_states}, A={n_actions}] or [H, S, A], got {tuple(rewards.shape)}"
            )
        if tuple(rho.shape) != (n_states,):
            raise ValueError(f"rho must have shape [S={n_states}], got {tuple(rho.shape)}")
        _check_distribution(rho, "rho")
        self.n_states = n_states
        self.n_actions = n_actions
        self.horizon = horizon
        self.rewards = rewards
        self.rho = rho
        self.expert_policy = None if expert_policy is None else self.as_policy(expert_policy)

    @classmethod
    def deterministic(
        cls,
        next_state: torch.Tensor,
        rewards: torch.Tensor,
        rho: torch.Tensor,
        horizon: int,
        expert_policy: torch.Tensor | None = None,
    ) -> FiniteMDP:
        """An MDP with deterministic stationary transitions ``s' = next_state[s, a]``, stored sparse.

        Example:
            >>> next_state = torch.tensor([[0, 1], [1, 1]])  # action 1 moves state 0 to state 1
            >>> mdp = FiniteMDP.deterministic(next_state, torch.tensor([[0.0, 0.0], [1.0, 1.0]]),
            ...                               torch.tensor([1.0, 0.0]), horizon=3)
            >>> mdp.is_sparse, mdp.value(torch.tensor([[0.0, 1.0], [1.0, 0.0]]))
            (True, 2.0)
        """
        next_state = torch.as_tensor(next_state, dtype=torch.int64)
        if next_state.dim() != 2:
            raise ValueError(f"next_state must be [S, A], got {tuple(next_state.shape)}")
        n_states, n_actions = next_state.shape
        if next_state.min() < 0 or next_state.max() >= n_states:
            raise ValueError(f"next_state must lie in 0..{n_states - 1}")
        flat = next_state.reshape(-1).numpy()
        matrix = sparse.csr_matrix((np.ones(flat.size), (np.arange(flat.size), flat)), shape=(flat.size, n_states))
        return cls(matrix, rewards, rho, horizon, expert_policy)

    @property
    def is_sparse(self) -> bool:
        """True when the transitions are stored as a sparse ``[S * A, S]`` matrix (no dense tensor)."""
        return self._dense is None

    @property
    def is_stationary(self) -> bool:
        """True when ``P_h`` is the same for every step (given as ``[S, A, S]`` or sparse)."""
        return self._stationary

    @property
    def transitions(self) -> torch.Tensor:
        """Dense ``P[h, s, a, s']``, ``[H, S, A, S]``; a sparse MDP has none (use :meth:`transition_matrix`)."""
        if self._dense is None:
            raise AttributeError(
                f"this MDP stores its {self.n_states}-state transitions sparse and has no dense tensor: "
                "use transition_matrix(h), backup, push or next_state_distribution"
            )
        return self._dense

    def transition_matrix(self, h: int) -> sparse.csr_matrix:
        """``P_h`` as a scipy CSR matrix ``[S * A, S]`` (row ``s * A + a``), cached."""
        if not 0 <= h < self.horizon:
            raise ValueError(f"h must be in 0..{self.horizon - 1}, got {h}")
        key = 0 if self._stationary else h
        if key not in self._matrices:
            matrix = sparse.csr_matrix(self._dense_np[h].reshape(self.n_states * self.n_actions, self.n_states))
            matrix.sort_indices()
            self._matrices[key] = matrix
        return self._matrices[key]

    def backup(self, h: int, values: np.ndarray) -> np.ndarray:
        """``sum_s' P_h(s'|s, a) values[s']``, numpy ``[S, A]`` (``values``: numpy ``[S]``).

        Example (Reset Cliff: the expert action resets by rho, the other one falls into the bad state 2):
            >>> mdp = ResetCliff(n_states=3, horizon=2)
            >>> mdp.backup(0, np.array([1.0, 3.0, 0.0])).tolist()
            [[2.0, 0.0], [2.0, 0.0], [0.0, 0.0]]
            >>> mdp.push(0, np.array([[0.5, 0.0], [0.0, 0.5], [0.0, 0.0]])).tolist()
            [0.25, 0.25, 0.5]
        """
        if self._dense is not None:
            return self._dense_np[h] @ values
        return (self.transition_matrix(h) @ values).reshape(self.n_states, self.n_actions)

    def push(self, h: int, state_action: np.ndarray) -> np.ndarray:
        """``sum_{s,a} state_action[s, a] P_h(s'|s, a)``, numpy ``[S]``: the next step's state distribution."""
        if self._dense is not None:
            return state_action.reshape(-1) @ self._dense_np[h].reshape(-1, self.n_states)
        return self.transition_matrix(h).T @ state_action.reshape(-1)

    def next_state_distribution(self, h: int, states: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """``P_h(.|s, a)`` for index tensors ``states`` and ``actions`` (shape ``[n]``), float64 ``[n, S]``."""
        if self._dense is not None:
            return self._dense[h, states, actions]
        rows = (states * self.n_actions + actions).numpy()
        return torch.from_numpy(self.transition_matrix(h)[rows].toarray())

    def as_policy(self, policy: torch.Tensor) -> torch.Tensor:
        """Validate a policy and return it as float64 ``[H, S, A]`` (a ``[S, A]`` one is broadcast)."""
        policy = torch.as_tensor(policy, dtype=DTYPE)
        if policy.dim() == 2:
            policy = policy.expand(self.horizon, *policy.shape)
        if tuple(policy.shape) != (self.horizon, self.n_states, self.n_actions):
            raise ValueError(
                f"policy must be [S={self.n_states}, A={self.n_actions}] or [H={self.horizon}, S, A], "
                f"got {tuple(policy.shape)}"
            )
        _check_distribution(policy, "policy pi[h, s, :]")
        return policy

    def _reward(self, reward: torch.Tensor | None) -> torch.Tensor:
        if reward is None:
            return self.rewards
        reward = torch.as_tensor(reward, dtype=DTYPE)
        if reward.dim() == 2:
            reward = reward.expand(self.horizon, *reward.shape)
        if tuple(reward.shape) != (self.horizon, self.n_states, self.n_actions):
            raise ValueError(f"reward must be [S, A] or [H, S, A], got {tuple(reward.shape)}")
        return reward

    def evaluate(self, policy: torch.Tensor, reward: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        """Backward induction: ``V[h, s]`` (``[H + 1, S]``, ``V[H] = 0``) and ``Q[h, s, a]`` (``[H, S, A]``).

        ``reward`` replaces the MDP's reward (IRL and adversarial methods evaluate learned rewards).
        """
        policy = self.as_policy(policy).numpy()
        reward = self._reward(reward).numpy()
        values = np.zeros((self.horizon + 1, self.n_states))
        q_values = np.zeros((self.horizon, self.n_states, self.n_actions))
        for h in reversed(range(self.horizon)):
            q_values[h] = reward[h] + self.backup(h, values[h + 1])
            values[h] = (policy[h] * q_values[h]).sum(-1)
        return torch.from_numpy(values), torch.from_numpy(q_values)

    def optimal_policy(self, reward: torch.Tensor | None = None, tie_tolerance: float = 1e-9) -> torch.Tensor:
        """An optimal policy ``[H, S, A]`` for ``reward`` (default: the MDP's), by backward induction.

        Actions whose ``Q`` is within ``tie_tolerance`` of the best share the probability evenly.
        Breaking ties by index instead would favour action 0, the expert's in the instances
        here, and flatter every method that best-responds to a learned reward (FEM, GTAL).
        """
        reward = self._reward(reward).numpy()
        values = np.zeros(self.n_states)
        policy = np.zeros((self.horizon, self.n_states, self.n_actions))
        for h in reversed(range(self.horizon)):
            q_values = reward[h] + self.backup(h, values)
            values = q_values.max(-1)
            best = q_values >= values[:, None] - tie_tolerance * (1.0 + np.abs(values[:, None]))
            policy[h] = best / best.sum(-1, keepdims=True)
        return torch.from_numpy(policy)

    def state_occupancy(self, policy: torch.Tensor, initial: torch.Tensor | None = None) -> torch.Tensor:
        """``d_h(s) = P(s_h = s)`` under ``policy``, ``[H, S]``; each row sums to 1.

        ``initial`` replaces ``rho`` as the distribution of ``s_0`` (MaxEnt IRL starts from the
        demonstrations' empirical one).
        """
        policy = self.as_policy(policy).numpy()
        if initial is None:
            initial = self.rho
        initial = torch.as_tensor(initial, dtype=DTYPE)
        if tuple(initial.shape) != (self.n_states,):
            raise ValueError(f"initial must have shape [S={self.n_states}], got {tuple(initial.shape)}")
        _check_distribution(initial, "initial")
        occupancy = np.zeros((self.horizon, self.n_states))
        occupancy[0] = initial.numpy()
        for h in range(self.horizon - 1):
            occupancy[h + 1] = self.push(h, occupancy[h][:, None] * policy[h])
        return torch.from_numpy(occupancy)

    def occupancy(self, policy: torch.Tensor, initial: torch.Tensor | None = None) -> torch.Tensor:
        """``d_h(s, a) = P(s_h = s, a_h = a)`` under ``policy``, ``[H, S, A]``; each step sums to 1."""
        policy = self.as_policy(policy)
        return self.state_occupancy(policy, initial).unsqueeze(-1) * policy

    def value(self, policy: torch.Tensor, reward: torch.Tensor | None = None) -> float:
        """``V(pi) = sum_h sum_{s,a} d_h(s, a) r_h(s, a)``."""
        return float((self.occupancy(policy) * self._reward(reward)).sum())

    def imitation_gap(self, policy: torch.Tensor, expert_policy: torch.Tensor | None = None) -> float:
        """``V(pi_E) - V(pi)``; ``expert_policy`` defaults to the MDP's own expert."""
        expert_policy = self.expert_policy if expert_policy is None else expert_policy
        if expert_policy is None:
            raise ValueError("this MDP has no expert_policy: pass one to imitation_gap")
        return self.value(expert_policy) - self.value(policy)

    def sample(
        self, policy: torch.Tensor, n_trajectories: int, generator: torch.Generator | None = None
    ) -> Trajectories:
        """Draw ``n_trajectories`` i.i.d. trajectories of ``policy`` (states and actions, int64 [N, H])."""
        if not isinstance(n_trajectories, int) or n_trajectories < 1:
            raise ValueError(f"n_trajectories must be a positive int, got {n_trajectories!r}")
        policy = self.as_policy(policy)
        states = torch.zeros(n_trajectories, self.horizon, dtype=torch.int64)
        actions = torch.zeros(n_trajectories, self.horizon, dtype=torch.int64)
        state = torch.multinomial(self.rho, n_trajectories, replacement=True, generator=generator)
        for h in range(self.horizon):
            action = torch.multinomial(policy[h, state], 1, generator=generator).squeeze(-1)
            states[:, h], actions[:, h] = state, action
            if h + 1 < self.horizon:
                next_distribution = self.next_state_distribution(h, state, action)
                state = torch.multinomial(next_distribution, 1, generator=generator).squeeze(-1)
        return Trajectories(states, actions)


def _good_state_rho(rho: torch.Tensor | None, n_good: int, n_states: int) -> torch.Tensor:
    """ResetCliff's rho over all states: uniform on the good ones by default, never on the bad state."""
    if rho is None:
        rho = torch.full((n_good,), 1.0 / n_good, dtype=DTYPE)
    rho = torch.as_tensor(rho, dtype=DTYPE)
    if tuple(rho.shape) == (n_good,):
        rho = torch.cat([rho, torch.zeros(1, dtype=DTYPE)])
    if tuple(rho.shape) != (n_states,):
        raise ValueError(f"rho must have shape [{n_good}] (good states) or [{n_states}], got {tuple(rho.shape)}")
    if rho[-1].abs() > PROBABILITY_ATOL:
        raise ValueError(f"ResetCliff's rho must put no mass on the bad state, got {rho[-1].item():.3g}")
    return rho


def _deterministic_expert(horizon: int, n_states: int, n_actions: int) -> torch.Tensor:
    policy = torch.zeros(horizon, n_states, n_actions, dtype=DTYPE)
    policy[..., EXPERT_ACTION] = 1.0
    return policy


def _check_sizes(n_states: int, n_actions: int, min_states: int) -> None:
    if not isinstance(n_states, int) or n_states < min_states:
        raise ValueError(f"n_states must be an int >= {min_states}, got {n_states!r}")
    if not isinstance(n_actions, int) or n_actions < 2:
        raise ValueError(f"n_actions must be an int >= 2, got {n_actions!r}")


class ResetCliff(FiniteMDP):
    """Reset Cliff (Rajaraman et al., 2020), the lower-bound instance for offline imitation.

    States ``0 .. S-2`` are good, state ``S-1`` is bad and absorbing. In a good state the expert
    action 0 earns reward 1 and resets the state by ``rho``; every other action earns 0 and falls
    into the bad state, where all actions earn 0. ``rho`` lives on the good states: give it over
    the ``S-1`` good states or over all ``S`` states with no mass on the bad one (default: uniform
    on the good states). The expert always plays action 0, so ``V(pi_E) = H``.

    Example:
        >>> mdp = ResetCliff(n_states=4, n_actions=2, horizon=5)
        >>> mdp.value(mdp.expert_policy)
        5.0
        >>> uniform = torch.full((4, 2), 0.5)
        >>> round(mdp.imitation_gap(uniform), 4)  # alive with prob 2^-h at step h: gap = 5 - (1 - 2^-5)
        4.0312
    """

    def __init__(self, n_states: int, n_actions: int = 2, horizon: int = 10, rho: torch.Tensor | None = None):
        _check_sizes(n_states, n_actions, min_states=2)
        bad_state = n_states - 1
        rho = _good_state_rho(rho, n_good=n_states - 1, n_states=n_states)
        transitions = torch.zeros(n_states, n_actions, n_states, dtype=DTYPE)
        transitions[:bad_state, :, bad_state] = 1.0
        transitions[:bad_state, EXPERT_ACTION] = rho
        transitions[bad_state, :, bad_state] = 1.0
        rewards = torch.zeros(n_states, n_actions, dtype=DTYPE)
        rewards[:bad_state, EXPERT_ACTION] = 1.0
        super().__init__(transitions, rewards, rho, horizon, _deterministic_expert(horizon, n_states, n_actions))
        self.bad_state = bad_state


class StandardImitation(FiniteMDP):
    """Standard Imitation (Rajaraman et al., 2020; Xu et al., 2022), the hard instance for vanilla AIL.

    Every state is absorbing; the expert action 0 earns reward 1, every other action 0, so the
    state never changes and ``V(pi_E) = H``. ``rho`` defaults to uniform.

    Example:
        >>> mdp = StandardImitation(n_states=3, n_actions=2, horizon=4)
        >>> round(mdp.imitation_gap(torch.full((3, 2), 0.5)), 6)  # half the H steps are wrong
        2.0
    """

    def __init__(self, n_states: int, n_actions: int = 2, horizon: int = 10, rho: torch.Tensor | None = None):
        _check_sizes(n_states, n_actions, min_states=1)
        if rho is None:
            rho = torch.full((n_states,), 1.0 / n_states, dtype=DTYPE)
        transitions = torch.eye(n_states, dtype=DTYPE).unsqueeze(1).expand(n_states, n_actions, n_states)
        rewards = torch.zeros(n_states, n_actions, dtype=DTYPE)
        rewards[:, EXPERT_ACTION] = 1.0
        super().__init__(transitions, rewards, rho, horizon, _deterministic_expert(horizon, n_states, n_actions))


def lower_bound_rho(n_states: int, n_trajectories: int) -> torch.Tensor:
    """Rajaraman et al. (2020)'s lower-bound initial distribution over ``n_states`` states, for N trajectories.

    States ``1 .. n-1`` get mass ``1 / (N + 1)`` each and state 0 the rest. Each light state is
    missed by all N draws of one step with probability ``(1 - 1/(N+1))^N ~ 1/e``, so the expected
    unseen mass per step is about ``(n - 1) / (e (N + 1))``: it decays like ``|S|/N`` for every N
    (under a uniform rho it decays exponentially once ``N >> |S|``). Needs ``n - 1 <= N + 1``.
    For :class:`ResetCliff` pass the number of good states, ``S - 1``.

    Example:
        >>> lower_bound_rho(4, 5)
        tensor([0.5000, 0.1667, 0.1667, 0.1667], dtype=torch.float64)
    """
    if n_states < 1 or n_trajectories < 1:
        raise ValueError(f"need n_states >= 1 and n_trajectories >= 1, got {n_states}, {n_trajectories}")
    if n_states - 1 > n_trajectories + 1:
        raise ValueError(
            f"lower_bound_rho needs n_states - 1 <= n_trajectories + 1, got {n_states} states, {n_trajectories} trajectories"
        )
    rho = torch.full((n_states,), 1.0 / (n_trajectories + 1), dtype=DTYPE)
    rho[0] = 1.0 - (n_states - 1) / (n_trajectories + 1)
    return rho


class TabularEnv(EnvBase):
    """A batched TorchRL view of a :class:`FiniteMDP`: ``batch_size`` independent episodes per step.

    Keys: ``observation`` float32 one-hot ``[S]``; ``state`` int64 ``[]``; ``step_count`` int64
    ``[1]`` (the time step ``h`` of the observation); ``action`` int64 index (Categorical);
    ``reward`` float32 ``[1]`` equal to ``r_h(s, a)``. Episodes are truncated after ``H`` steps and
    never terminated (the MDP's absorbing states are ordinary states here). TorchRL lacks an env
    built from explicit transition tensors, hence this class.

    Example:
        >>> from torchrl.envs.utils import check_env_specs
        >>> env = TabularEnv(ResetCliff(n_states=4, horizon=3), batch_size=8, seed=0)
        >>> check_env_specs(env)
        >>> rollout = env.rollout(3, policy_module(env.mdp.expert_policy))
        >>> rollout["next", "reward"].sum(1).squeeze(-1)
        tensor([3., 3., 3., 3., 3., 3., 3., 3.])
    """

    batch_locked = True

    def __init__(self, mdp: FiniteMDP, batch_size: int | tuple[int] = 1, seed: int | None = None):
        if isinstance(batch_size, int):
            batch_size = (batch_size,)
        if len(batch_size) != 1:
            raise ValueError(f"TabularEnv takes a 1-d batch_size, got {batch_size}")
        super().__init__(batch_size=torch.Size(batch_size), device="cpu")
        self.mdp = mdp
        n, n_states, horizon = self.batch_size[0], mdp.n_states, mdp.horizon
        self.observation_spec = Composite(
            {
                keys.OBSERVATION: Bounded(0.0, 1.0, shape=(n, n_states), dtype=torch.float32),
                STATE: Bounded(0, n_states - 1, shape=(n,), dtype=torch.int64),
                keys.STEP_COUNT: Bounded(0, horizon, shape=(n, 1), dtype=torch.int64),
            },
            shape=(n,),
        )
        self.action_spec = Categorical(mdp.n_actions, shape=(n,), dtype=torch.int64)
        self.reward_spec = Unbounded(shape=(n, 1), dtype=torch.float32)
        self.done_spec = Composite(
            {name: Categorical(2, shape=(n, 1), dtype=torch.bool) for name in (keys.DONE, keys.TERMINATED, keys.TRUNCATED)},
            shape=(n,),
        )
        self._generator = torch.Generator()
        self._generator.manual_seed(0 if seed is None else seed)
        self._state = torch.zeros(n, dtype=torch.int64)
        self._steps = torch.zeros(n, 1, dtype=torch.int64)

    def _set_seed(self, seed: int | None) -> None:
        self._generator.manual_seed(0 if seed is None else seed)

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        n = self.batch_size[0]
        mask = torch.ones(n, dtype=torch.bool)
        if tensordict is not None and "_reset" in tensordict.keys():
            mask = tensordict["_reset"].reshape(n)
        count = int(mask.sum())
        if count:
            self._state[mask] = torch.multinomial(self.mdp.rho, count, replacement=True, generator=self._generator)
            self._steps[mask] = 0
        return self._state_td()

    def _state_td(self) -> TensorDictBase:
        one_hot = nn.functional.one_hot(self._state, self.mdp.n_states).to(torch.float32)
        state = {keys.OBSERVATION: one_hot, STATE: self._state.clone(), keys.STEP_COUNT: self._steps.clone()}
        return TensorDict(state, batch_size=self.batch_size)

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        action = tensordict[keys.ACTION].reshape(self.batch_size[0]).long()
        # a step past the horizon (never taken by a rollout of H steps) reuses the last step's tensors
        h = self._steps.squeeze(-1).clamp_max(self.mdp.horizon - 1)
        reward = self.mdp.rewards[h, self._state, action]
        next_distribution = self.mdp.next_state_distribution(h, self._state, action)
        self._state = torch.multinomial(next_distribution, 1, generator=self._generator).squeeze(-1)
        self._steps = self._steps + 1
        out = self._state_td()
        truncated = self._steps >= self.mdp.horizon
        out.set(keys.REWARD, reward.to(torch.float32).unsqueeze(-1))
        out.set(keys.TERMINATED, torch.zeros_like(truncated))
        out.set(keys.TRUNCATED, truncated)
        out.set(keys.DONE, truncated.clone())
        return out


class TabularPolicy(nn.Module):
    """Samples ``a ~ pi[h, s, :]`` from a policy tensor, given ``state`` and ``step_count`` index tensors."""

    def __init__(self, policy: torch.Tensor, seed: int = 0):
        super().__init__()
        if policy.dim() != 3:
            raise ValueError(f"policy must be [H, S, A], got {tuple(policy.shape)}")
        self.register_buffer("policy", policy.to(DTYPE))
        self.generator = torch.Generator()
        self.generator.manual_seed(seed)

    def forward(self, state: torch.Tensor, step_count: torch.Tensor) -> torch.Tensor:
        h = step_count.reshape(state.shape).clamp_max(self.policy.shape[0] - 1)
        probabilities = self.policy[h, state].reshape(-1, self.policy.shape[-1])
        return torch.multinomial(probabilities, 1, generator=self.generator).reshape(state.shape)


def policy_module(policy: torch.Tensor, seed: int = 0) -> TensorDictModule:
    """A TensorDictModule reading ``state`` and ``step_count`` and writing a sampled ``action``."""
    return TensorDictModule(TabularPolicy(policy, seed), in_keys=[STATE, keys.STEP_COUNT], out_keys=[keys.ACTION])


def trajectories_from_rollout(rollout: TensorDictBase) -> Trajectories:
    """States and actions (int64 [N, H]) of a ``TabularEnv`` rollout of shape ``[N, H]``."""
    return Trajectories(rollout[STATE].long(), rollout[keys.ACTION].long())
