"""Maximum-entropy IRL (Ziebart et al., 2008) with exact soft value iteration and visitation frequencies."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
import torch
from scipy import sparse

from ilrl.envs.tabular import DTYPE, FiniteMDP, Trajectories
from ilrl.tabular.features import step_features


class MaxEntResult(NamedTuple):
    """``weights`` ``[K]``; ``reward`` ``r_h(s, a) = <weights, phi_h(s, a)>`` ``[H, S, A]``; ``policy`` the
    soft-optimal policy of that reward ``[H, S, A]``; ``feature_gap`` ``||mu_hat_E - mu(pi)||_inf`` at the end
    (feature counts per trajectory, summed over steps)."""

    weights: torch.Tensor
    reward: torch.Tensor
    policy: torch.Tensor
    feature_gap: float


def soft_value_iteration(mdp: FiniteMDP, reward: torch.Tensor) -> torch.Tensor:
    """Finite-horizon soft Bellman backup, ``Q_h = r_h + P_h V_{h+1}``, ``V_h = logsumexp_a Q_h``;
    returns the policy ``pi_h(a|s) = exp(Q_h(s, a) - V_h(s))``, ``[H, S, A]``.

    Example:
        >>> from ilrl.envs.tabular import StandardImitation
        >>> mdp = StandardImitation(n_states=1, n_actions=2, horizon=2)
        >>> soft_value_iteration(mdp, torch.tensor([[[float(np.log(3.0)), 0.0]]] * 2))[0]
        tensor([[0.7500, 0.2500]], dtype=torch.float64)
    """
    reward = torch.as_tensor(reward, dtype=DTYPE).expand(mdp.horizon, mdp.n_states, mdp.n_actions).numpy()
    return torch.from_numpy(_soft_policy(mdp, reward))


def _soft_policy(mdp: FiniteMDP, reward: np.ndarray) -> np.ndarray:
    values = np.zeros(mdp.n_states)
    policy = np.zeros((mdp.horizon, mdp.n_states, mdp.n_actions))
    for h in reversed(range(mdp.horizon)):
        q_values = reward[h] + mdp.backup(h, values)
        top = q_values.max(-1, keepdims=True)
        weights = np.exp(q_values - top)
        total = weights.sum(-1, keepdims=True)
        policy[h] = weights / total
        values = (top + np.log(total)).squeeze(-1)
    return policy


class _Features:
    """``phi`` as dense ``[H, S, A, K]`` (or one ``[S, A, K]`` for all steps) or sparse ``[S * A, K]``."""

    def __init__(self, mdp: FiniteMDP, features):
        self.shape = (mdp.horizon, mdp.n_states, mdp.n_actions)
        self.sparse = sparse.issparse(features)
        if self.sparse:
            matrix = sparse.csr_matrix(features, dtype=np.float64)
            if matrix.shape[0] != mdp.n_states * mdp.n_actions:
                raise ValueError(f"sparse features must be [S * A = {mdp.n_states * mdp.n_actions}, K], got {matrix.shape}")
            self.matrix, self.n_features, self.stationary = matrix, matrix.shape[1], True
        else:
            dense = step_features(mdp, features)
            self.stationary = dense.stride(0) == 0  # given as [S, A, K] (or one-hot): the same for every step
            self.dense = dense[0].numpy() if self.stationary else dense.numpy()
            self.n_features = dense.shape[-1]

    def reward(self, weights: np.ndarray) -> np.ndarray:
        """``r_h(s, a) = <w, phi_h(s, a)>``, ``[H, S, A]``."""
        if self.sparse:
            return np.broadcast_to((self.matrix @ weights).reshape(self.shape[1:]), self.shape)
        if self.stationary:
            return np.broadcast_to(self.dense @ weights, self.shape)
        return self.dense @ weights

    def counts(self, occupancy: np.ndarray) -> np.ndarray:
        """``sum_h sum_{s,a} occupancy[h, s, a] phi_h(s, a)``, ``[K]``."""
        if self.sparse:
            return self.matrix.T @ occupancy.sum(0).reshape(-1)
        if self.stationary:
            return np.einsum("sa,sak->k", occupancy.sum(0), self.dense)
        return np.einsum("hsa,hsak->k", occupancy, self.dense)


def maxent_irl(
    mdp: FiniteMDP,
    trajectories: Trajectories,
    features: torch.Tensor | sparse.spmatrix | None = None,
    learning_rate: float = 1.0,
    n_iterations: int = 200,
    l2: float = 0.0,
    lengths: torch.Tensor | None = None,
) -> MaxEntResult:
    """Ziebart, Maas, Bagnell and Dey (2008), "Maximum Entropy Inverse Reinforcement Learning".

    The expert is modelled as ``P(tau) ~ exp(sum_h r(s_h, a_h))`` with ``r(s, a) = <theta, phi(s, a)>``;
    with known transitions the likelihood's gradient is ``mu_hat_E - mu(pi_theta)``, the
    empirical feature counts (summed over the ``H`` steps) minus those of the soft-optimal
    policy, whose state-visitation frequencies are computed exactly here (forward pass, started
    from the demonstrations' initial-state frequencies as in the paper's Algorithm 1) after a
    finite-horizon soft value iteration (backward pass). Gradient ascent (on the mean
    log-likelihood per trajectory, divided by ``H`` so the step does not grow with the horizon)
    with an optional L2 penalty ``l2 ||theta||^2 / 2``.

    Args:
        features: ``phi`` as ``[S, A, K]`` (one reward for all steps, as in the paper),
            ``[H, S, A, K]``, or a scipy sparse ``[S * A, K]`` (large MDPs: the Doors grid);
            ``None``: one-hot ``(s, a)`` features, a free tabular reward.
        lengths: optional int64 ``[N]``: trajectory ``i`` is observed for its first
            ``lengths[i]`` pairs only (a demonstration cut mid-episode, as in the Doors
            240-pair protocol of the "Hands-On Imitation Learning" blog); ``states[i, lengths[i]]``
            must then hold the state its last observed action led to, and later entries are ignored. The likelihood is that of
            the observed prefix: with the soft-optimal policy ``pi``, the gradient of
            ``sum_{h < L} log pi_h(a_h|s_h)`` is ``sum_{h < L} phi(s_h, a_h) + mu_L(s_L) - mu_0(s_0)``,
            where ``mu_h(s)`` is the policy's expected feature count from state ``s`` at step
            ``h`` on (the soft values' gradient), so the model's counts are those of the full
            episode minus those it would collect after ``s_L``: one forward pass that injects
            mass ``+1`` at ``s_0`` and ``-1`` at ``(L, s_L)``.
            With deterministic transitions (the Doors grid) this is the exact gradient of the
            prefix log-likelihood; with stochastic ones it makes the same approximation as the
            full-trajectory gradient above, using the observed ``s_L``.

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
    phi = _Features(mdp, features)
    expert_counts, injected, n_trajectories = _demonstration_statistics(mdp, trajectories, lengths, phi)

    def model_counts(policy: np.ndarray) -> np.ndarray:
        occupancy = np.zeros(phi.shape)
        mass = injected[0].copy()
        for h in range(mdp.horizon):
            occupancy[h] = mass[:, None] * policy[h]
            if h + 1 < mdp.horizon:
                mass = mdp.push(h, occupancy[h]) + injected[h + 1]
        return phi.counts(occupancy)

    weights = np.zeros(phi.n_features)
    for _ in range(n_iterations):
        policy = _soft_policy(mdp, phi.reward(weights))
        gradient = (expert_counts - model_counts(policy)) / (n_trajectories * mdp.horizon)
        weights = weights + learning_rate * (gradient - l2 * weights)
    reward = torch.from_numpy(np.ascontiguousarray(phi.reward(weights)))
    policy = soft_value_iteration(mdp, reward)
    gap = np.abs(expert_counts - model_counts(policy.numpy())).max() / n_trajectories
    return MaxEntResult(torch.from_numpy(weights), reward, policy, float(gap))


def _demonstration_statistics(
    mdp: FiniteMDP, trajectories: Trajectories, lengths: torch.Tensor | None, phi: _Features
) -> tuple[np.ndarray, np.ndarray, int]:
    """Expert feature counts ``[K]`` (summed over the observed pairs), the signed mass injected into
    the model's forward pass ``[H, S]`` and the number of trajectories."""
    states, actions = (torch.as_tensor(x, dtype=torch.int64) for x in trajectories)
    n_trajectories, horizon = states.shape
    if actions.shape != states.shape or horizon != mdp.horizon:
        raise ValueError(f"trajectories must be [N, H={mdp.horizon}], got {tuple(states.shape)}, {tuple(actions.shape)}")
    if n_trajectories == 0:
        raise ValueError("maxent_irl needs at least one trajectory")
    if lengths is None:
        lengths = torch.full((n_trajectories,), horizon, dtype=torch.int64)
    lengths = torch.as_tensor(lengths, dtype=torch.int64)
    if lengths.shape != (n_trajectories,) or lengths.min() < 1 or lengths.max() > horizon:
        raise ValueError(f"lengths must be [N={n_trajectories}] with entries in 1..{horizon}")
    observed = torch.arange(horizon) < lengths[:, None]  # [N, H]
    cut = torch.nonzero(lengths < horizon).squeeze(-1)
    last_states = states[cut, lengths[cut]]
    for name, values, high in (("states", states[observed], mdp.n_states), ("actions", actions[observed], mdp.n_actions),
                               ("states after a cut", last_states, mdp.n_states)):
        if values.numel() and (values.min() < 0 or values.max() >= high):
            raise ValueError(f"{name} must lie in 0..{high - 1}")
    steps = torch.arange(horizon).expand(n_trajectories, horizon)[observed]
    counts = np.zeros(phi.shape)
    np.add.at(counts, (steps.numpy(), states[observed].numpy(), actions[observed].numpy()), 1.0)
    injected = np.zeros((horizon, mdp.n_states))
    np.add.at(injected[0], states[:, 0].numpy(), 1.0)
    np.add.at(injected, (lengths[cut].numpy(), last_states.numpy()), -1.0)
    return phi.counts(counts), injected, n_trajectories
