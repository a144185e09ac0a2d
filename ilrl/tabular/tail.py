"""TAIL: the adversarial, low-memory form of MIMIC-MD (Xu et al., 2022), solved by no-regret dynamics."""

from __future__ import annotations

from typing import NamedTuple

import torch

from ilrl.envs.tabular import DTYPE, FiniteMDP, Trajectories, policy_from_occupancy
from ilrl.tabular.mimic_md import mimic_md_estimator


class TAILResult(NamedTuple):
    """``policy`` (float64 ``[H, S, A]``, the Markov policy of the averaged occupancy) and its
    MIMIC-MD loss ``sum_h ||d_h^pi - d_tilde_h||_1``."""

    policy: torch.Tensor
    loss: float


def tail(
    mdp: FiniteMDP,
    trajectories: Trajectories,
    n_iterations: int = 300,
    reward_step: float = 1.0,
    policy_step: float = 1.0,
) -> TAILResult:
    """TAIL (Xu et al., 2022, "Understanding Adversarial Imitation Learning in Small Sample Regime").

    The MIMIC-MD problem (:func:`ilrl.tabular.mimic_md.mimic_md`) written as a game,
    ``min_{pi in Pi_BC(D1)} max_{||w||_inf <= 1} sum_h <w_h, d_tilde_h - d_h^pi>``, whose inner
    maximum is the L1 loss. Instead of an LP with ``O(H |S| |A|)`` rows it keeps only ``w`` and
    the policy (the lecture "Imitation Learning: An Introduction": "polynomial in solving an
    eps-approximate solution but its space complexity is cheap"). Each iteration:

    * reward player, projected online gradient ascent with per-coordinate AdaGrad steps,
      ``g = d_tilde - d^pi``, ``G += g^2``, ``w <- clip(w + eta_w g / sqrt(G), -1, 1)``;
    * policy player, mirror descent (multiplicative weights per state on the ``Q`` values of the
      reward ``w``): ``pi_h(a|s) <- pi_h(a|s) exp(eta_pi Q_h^pi(s, a; w))`` on the states that
      ``D1`` did not visit; on visited ones ``pi`` plays BC's (the expert's) action.

    Both players are no-regret, so the averaged occupancy is an approximate solution; its Markov
    policy is returned. Two choices make a few hundred iterations enough (measured on Reset
    Cliff and Standard Imitation, ``|S| = 10``, against the LP of :func:`mimic_md`):

    * AdaGrad steps for ``w``: the gradient entries are occupancy masses, from about 1 on the
      frequent states down to ``1/(N+1)`` on the rare ones, and one plain step size moved ``w``
      too slowly on the rare ones. With plain steps (``H = 20``, ``N = 1024``) TAIL's gap stayed
      at 0.07 after 300 iterations while every LP optimum had a gap below 0.005; with AdaGrad
      it is 0.0025.
    * The average weighs iterate ``t`` by ``t`` (a standard weighted average of no-regret
      iterates, which forgets the poor early ones); with the plain mean the loss stayed ~1 %
      above the LP optimum on Reset Cliff with ``H = 100``.

    Example:
        >>> from ilrl.envs.tabular import ResetCliff
        >>> from ilrl.tabular.mimic_md import mimic_md
        >>> mdp = ResetCliff(n_states=5, horizon=6)
        >>> data = mdp.sample(mdp.expert_policy, 4, torch.Generator().manual_seed(0))
        >>> result = tail(mdp, data)
        >>> round(result.loss, 3), round(mimic_md(mdp, data).loss, 3)  # close to the exact LP optimum
        (6.153, 6.152)
        >>> round(mdp.imitation_gap(result.policy), 3)  # inside the LP's optimal set, whose gaps span [0, 0.5]
        0.25
    """
    if n_iterations < 1:
        raise ValueError(f"n_iterations must be >= 1, got {n_iterations}")
    estimate = mimic_md_estimator(mdp, trajectories)
    known = estimate.known.unsqueeze(-1)
    logits = torch.zeros(mdp.horizon, mdp.n_states, mdp.n_actions, dtype=DTYPE)
    reward = torch.zeros_like(logits)
    squared_gradients = torch.zeros_like(logits)
    occupancy_sum = torch.zeros_like(logits)
    for iteration in range(1, n_iterations + 1):
        policy = torch.where(known, estimate.bc_policy, torch.softmax(logits, dim=-1))
        occupancy = mdp.occupancy(policy)
        occupancy_sum += iteration * occupancy
        _, q_values = mdp.evaluate(policy, reward=reward)
        logits = logits + policy_step * q_values
        gradient = estimate.target - occupancy
        squared_gradients += gradient * gradient
        step = reward_step * gradient / squared_gradients.sqrt().clamp_min(1e-12)
        reward = (reward + step).clamp(-1.0, 1.0)
    policy = torch.where(known, estimate.bc_policy, policy_from_occupancy(occupancy_sum))
    loss = float((mdp.occupancy(policy) - estimate.target).abs().sum())
    return TAILResult(policy, loss)
