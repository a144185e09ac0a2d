"""Source 000's two worked examples, reproduced exactly.

1. "Why can VAIL be worse than BC?": Standard Imitation with 2 states, H = 1, rho = (0.5, 0.5) and
   10 expert trajectories, 4 from s1 and 6 from s2. BC's gap is 0; VAIL's empirical loss is
   optimal at 0.2 for a whole interval of policies, among them the lecture's pi(a1|s1) = 0.8,
   pi(a1|s2) = 1 with occupancy (0.4, 0.1, 0.5, 0.0) and gap 0.1.
2. "AIL can be much better than BC": the simplified Reset Cliff, 3 states (s1, s2 good, b bad),
   2 actions, H = 2, tr1 = (s1, a1) -> (s1, a1), tr2 = (s1, a1) -> (s2, a1). BC errs on the unseen
   s2 at h = 1 with probability rho(s2) pi(a2|s2) = 0.25 and its gap is 0.5 (so rho(s2) = 0.5);
   VAIL's loss along pi_1(a2|s2) = 1 - beta is 2 - beta, uniquely optimal at beta = 1: gap 0.

The lecture counts steps from h = 1; the code from h = 0.
"""

import numpy as np
import pytest
import torch

from ilrl.envs.tabular import ResetCliff, StandardImitation, Trajectories
from ilrl.tabular import behavioral_cloning, empirical_occupancy, flow_constraints, vail
from ilrl.tabular.occupancy_lp import solve

A1, A2 = 0, 1  # the lecture's green (expert, reward 1) and blue actions


def l1_loss(mdp, policy, data):
    return float((mdp.occupancy(policy) - empirical_occupancy(data, mdp.n_states, mdp.n_actions)).abs().sum())


# --- example 1: simplified Standard Imitation ------------------------------------------------------


def standard_imitation_example():
    mdp = StandardImitation(n_states=2, n_actions=2, horizon=1, rho=torch.tensor([0.5, 0.5]))
    data = Trajectories(torch.tensor([[0]] * 4 + [[1]] * 6), torch.full((10, 1), A1))
    return mdp, data


def two_state_policy(p_s1, p_s2=1.0):
    """pi(a1|s1) = p_s1, pi(a1|s2) = p_s2, as an [H = 1, S, A] tensor."""
    return torch.tensor([[[p_s1, 1 - p_s1], [p_s2, 1 - p_s2]]], dtype=torch.float64)


def test_example1_empirical_occupancy_and_bc():
    mdp, data = standard_imitation_example()
    torch.testing.assert_close(empirical_occupancy(data, 2, 2)[0],
                               torch.tensor([[0.4, 0.0], [0.6, 0.0]], dtype=torch.float64))
    bc = behavioral_cloning(data, 2, 2)
    torch.testing.assert_close(bc, mdp.expert_policy)  # BC exactly recovers the expert
    assert mdp.imitation_gap(bc) == 0.0


def test_example1_the_lectures_vail_optimum():
    mdp, data = standard_imitation_example()
    policy = two_state_policy(0.8)
    torch.testing.assert_close(mdp.occupancy(policy)[0], torch.tensor([[0.4, 0.1], [0.5, 0.0]], dtype=torch.float64))
    assert l1_loss(mdp, policy, data) == pytest.approx(0.2)  # "the empirical loss is 0.2"
    assert mdp.imitation_gap(policy) == pytest.approx(0.1)  # "its imitation gap is 0.1, larger than BC"
    assert vail(mdp, data).loss == pytest.approx(0.2, abs=1e-9)  # and 0.2 is the optimum: it is globally optimal


def test_example1_optimal_set_is_an_interval_of_gaps_from_0_to_0_1():
    mdp, data = standard_imitation_example()
    # the loss over the whole (p_s1, p_s2) square: optimal exactly on p_s1 in [0.8, 1], p_s2 = 1
    grid = np.linspace(0.0, 1.0, 51)
    losses = np.array([[l1_loss(mdp, two_state_policy(p, q), data) for q in grid] for p in grid])
    optimal = np.isclose(losses, 0.2, atol=1e-12)
    assert losses.min() == pytest.approx(0.2)
    assert np.array_equal(np.flatnonzero(optimal.any(0)), [50])  # p_s2 = 1 only
    np.testing.assert_allclose(grid[optimal[:, -1]], grid[grid >= 0.8 - 1e-12])
    gaps = [mdp.imitation_gap(two_state_policy(p)) for p in grid[optimal[:, -1]]]
    assert min(gaps) == pytest.approx(0.0, abs=1e-12) and max(gaps) == pytest.approx(0.1)
    # the best / worst LPs over VAIL's optimal set find exactly that range
    result = vail(mdp, data)
    gaps = result.gaps(mdp)
    assert gaps["best"] == pytest.approx(0.0, abs=1e-9)
    assert gaps["worst"] == pytest.approx(0.1, abs=1e-9)
    assert -1e-9 <= gaps["solver"] <= 0.1 + 1e-9
    torch.testing.assert_close(result.worst_policy, two_state_policy(0.8))  # the lecture's optimum is the worst one
    torch.testing.assert_close(result.best_policy, mdp.expert_policy)
    for policy in result:
        if isinstance(policy, torch.Tensor):
            assert l1_loss(mdp, policy, data) == pytest.approx(0.2, abs=1e-9)


# --- example 2: simplified Reset Cliff ----------------------------------------------------------------


def reset_cliff_example():
    mdp = ResetCliff(n_states=3, n_actions=2, horizon=2, rho=torch.tensor([0.5, 0.5]))
    data = Trajectories(torch.tensor([[0, 0], [0, 1]]), torch.full((2, 2), A1))
    return mdp, data


def beta_policy(beta):
    """The expert everywhere except pi_1(a1|s2) = beta at the lecture's h = 1 (code: h = 0)."""
    policy = torch.zeros(2, 3, 2, dtype=torch.float64)
    policy[..., A1] = 1.0
    policy[0, 1] = torch.tensor([beta, 1 - beta], dtype=torch.float64)
    return policy


def test_example2_bc_errs_on_the_unseen_state():
    mdp, data = reset_cliff_example()
    bc = behavioral_cloning(data, 3, 2)
    torch.testing.assert_close(bc[0, 1], torch.tensor([0.5, 0.5], dtype=torch.float64))  # s2 unseen at h = 1
    assert (bc[0, 0] == torch.tensor([1.0, 0.0], dtype=torch.float64)).all() and (bc[1, :2, A1] == 1).all()
    mistake = float(mdp.rho[1] * bc[0, 1, A2])
    assert mistake == pytest.approx(0.25)
    assert mdp.imitation_gap(bc) == pytest.approx(0.25 * 2)


@pytest.mark.parametrize("beta", [0.0, 0.25, 0.5, 0.8, 1.0])
def test_example2_vail_loss_is_two_minus_beta(beta):
    mdp, data = reset_cliff_example()
    assert l1_loss(mdp, beta_policy(beta), data) == pytest.approx(2 - beta, abs=1e-12)
    assert mdp.imitation_gap(beta_policy(beta)) == pytest.approx(2 * 0.5 * (1 - beta))


def test_example2_vail_has_the_unique_optimum_beta_1_and_gap_0():
    mdp, data = reset_cliff_example()
    result = vail(mdp, data)
    assert result.loss == pytest.approx(1.0, abs=1e-9)  # 2 - beta at beta = 1
    for gap in result.gaps(mdp).values():
        assert gap == pytest.approx(0.0, abs=1e-9)
    for policy in (result.policy, result.best_policy, result.worst_policy):
        assert policy[0, 1, A1] == pytest.approx(1.0, abs=1e-9)  # beta = 1, also on the unseen s2
    # uniqueness over all policies, not only along beta: every coordinate of d is pinned on the optimal set
    a_eq, b_eq = flow_constraints(mdp)
    target = empirical_occupancy(data, 3, 2).reshape(-1).numpy()
    n = target.size
    # variables (d, t) with t >= |d - target|, loss sum t <= L*
    a_ub = np.block([[np.eye(n), -np.eye(n)], [-np.eye(n), -np.eye(n)], [np.zeros((1, n)), np.ones((1, n))]])
    b_ub = np.concatenate([target, -target, [1.0 + 1e-9]])
    problem = dict(A_ub=a_ub, b_ub=b_ub, A_eq=np.hstack([a_eq.toarray(), np.zeros((a_eq.shape[0], n))]), b_eq=b_eq)
    expert = mdp.occupancy(mdp.expert_policy).reshape(-1).numpy()
    for j in range(n):
        unit = np.zeros(2 * n)
        unit[j] = 1.0
        low, high = solve(unit, **problem).x[j], solve(-unit, **problem).x[j]
        assert low == pytest.approx(expert[j], abs=1e-7) and high == pytest.approx(expert[j], abs=1e-7)
