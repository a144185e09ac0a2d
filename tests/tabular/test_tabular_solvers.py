"""Properties every tabular solver must have, and the LPs against independent formulations.

* every solver returns a valid policy (``[H, S, A]``, finite, non-negative, rows summing to 1);
* its occupancy satisfies the flow constraints, and what the solver reports about its solution
  (loss, distance, game value) is what that occupancy gives, so the solver's own occupancy was
  a point of the polytope;
* the aggregated LP of :func:`ilrl.tabular.l1_matching` equals the plain split-form LP with a
  loss cap, and both ways of describing the optimal set agree;
* on a tiny MDP, LPs over the flow polytope equal brute force over all deterministic policies
  (a linear objective: the best deterministic policy; L1 matching and GTAL's game: the best
  mixture of deterministic policies, the polytope's vertices).
"""

import itertools

import numpy as np
import pytest
import torch
from scipy import sparse

from ilrl.envs.tabular import FiniteMDP, ResetCliff, StandardImitation, lower_bound_rho
from ilrl.tabular import (
    behavioral_cloning,
    empirical_occupancy,
    feature_expectation_matching,
    flow_constraints,
    gtal,
    l1_matching,
    maxent_irl,
    mimic_md,
    mimic_md_estimator,
    signed_one_hot_features,
    tail,
    vail,
)
from ilrl.tabular.features import feature_expectations
from ilrl.tabular.occupancy_lp import solve


def random_mdp(n_states=4, n_actions=2, horizon=4, seed=0, time_dependent=False):
    generator = torch.Generator().manual_seed(seed)
    shape = (horizon, n_states, n_actions, n_states) if time_dependent else (n_states, n_actions, n_states)
    transitions = torch.rand(shape, generator=generator, dtype=torch.float64) ** 3  # uneven rows
    transitions /= transitions.sum(-1, keepdim=True)
    rewards = torch.rand(n_states, n_actions, generator=generator, dtype=torch.float64)
    rho = torch.rand(n_states, generator=generator, dtype=torch.float64)
    mdp = FiniteMDP(transitions, rewards, rho / rho.sum(), horizon)
    expert = mdp.optimal_policy()  # deterministic: no ties with continuous random rewards
    return FiniteMDP(transitions, rewards, rho / rho.sum(), horizon, expert)


INSTANCES = {
    "reset_cliff": lambda: ResetCliff(6, 2, 5, lower_bound_rho(5, 6)),
    "standard_imitation": lambda: StandardImitation(6, 3, 5, lower_bound_rho(6, 6)),
    "random": lambda: random_mdp(5, 2, 5, seed=3, time_dependent=True),
}


def all_solver_policies(mdp, data):
    """{name: policy} for every solver, its LP variants included."""
    n_states, n_actions = mdp.n_states, mdp.n_actions
    policies = {"bc": behavioral_cloning(data, n_states, n_actions)}
    for name, result in (("vail", vail(mdp, data)), ("mimic_md", mimic_md(mdp, data))):
        policies.update({name: result.policy, f"{name}_best": result.best_policy, f"{name}_worst": result.worst_policy})
    policies["fem"] = feature_expectation_matching(mdp, data, n_iterations=30).policy
    policies["gtal_mw"] = gtal(mdp, data, method="mw", n_iterations=30).policy
    policies["gtal_lp"] = gtal(mdp, data, method="lp").policy
    policies["tail"] = tail(mdp, data, n_iterations=30).policy
    policies["maxent"] = maxent_irl(mdp, data, n_iterations=30).policy
    return policies


@pytest.fixture(scope="module", params=list(INSTANCES))
def solved(request):
    mdp = INSTANCES[request.param]()
    data = mdp.sample(mdp.expert_policy, 6, torch.Generator().manual_seed(1))
    return mdp, data, all_solver_policies(mdp, data)


def test_every_solver_returns_a_valid_policy(solved):
    mdp, _, policies = solved
    assert len(policies) == 12
    for name, policy in policies.items():
        assert policy.shape == (mdp.horizon, mdp.n_states, mdp.n_actions), name
        assert policy.dtype == torch.float64 and torch.isfinite(policy).all(), name
        assert (policy >= 0).all(), name
        torch.testing.assert_close(policy.sum(-1), torch.ones(mdp.horizon, mdp.n_states, dtype=torch.float64),
                                   atol=1e-12, rtol=0, msg=name)


def test_every_solvers_occupancy_satisfies_the_flow_constraints(solved):
    mdp, _, policies = solved
    a_eq, b_eq = flow_constraints(mdp)
    for name, policy in policies.items():
        occupancy = mdp.occupancy(policy)
        assert (occupancy >= 0).all(), name
        np.testing.assert_allclose(a_eq @ occupancy.reshape(-1).numpy(), b_eq, atol=1e-12, err_msg=name)


def test_lp_solutions_are_the_occupancies_of_the_returned_policies(solved):
    # the LPs' losses are computed from their own (aggregated) solution vectors; the returned
    # policies reproduce them, so those vectors were occupancy measures of these policies
    mdp, data, _ = solved
    l1 = lambda policy, target: float((mdp.occupancy(policy) - target).abs().sum())  # noqa: E731
    for result, target in ((vail(mdp, data), empirical_occupancy(data, mdp.n_states, mdp.n_actions)),
                           (mimic_md(mdp, data), mimic_md_estimator(mdp, data).target)):
        for policy in (result.policy, result.best_policy, result.worst_policy):
            assert l1(policy, target) == pytest.approx(result.loss, abs=1e-8)


def test_iterative_solvers_report_what_their_policy_achieves(solved):
    mdp, data, _ = solved
    expert_occupancy = empirical_occupancy(data, mdp.n_states, mdp.n_actions)
    fem = feature_expectation_matching(mdp, data, n_iterations=30)
    assert float((mdp.occupancy(fem.policy) - expert_occupancy).norm()) == pytest.approx(fem.distance, abs=1e-9)
    features = signed_one_hot_features(mdp.n_states, mdp.n_actions).expand(mdp.horizon, -1, -1, -1)
    expert_features = feature_expectations(expert_occupancy, features)
    for method in ("mw", "lp"):
        result = gtal(mdp, data, method=method, n_iterations=30)
        value = feature_expectations(mdp.occupancy(result.policy), features) - expert_features
        assert float(value.min(-1).values.sum()) == pytest.approx(result.game_value, abs=1e-8)
    result = tail(mdp, data, n_iterations=30)
    target = mimic_md_estimator(mdp, data).target
    assert float((mdp.occupancy(result.policy) - target).abs().sum()) == pytest.approx(result.loss, abs=1e-12)


def plain_l1_matching(mdp, target, allowed=None):
    """Reference: the textbook LP, ``d - target = u - v`` for every entry, the optimal set by a loss cap."""
    target = target.reshape(-1).numpy()
    n = target.size
    flow, flow_rhs = flow_constraints(mdp)
    identity = sparse.identity(n, format="csr")
    a_eq = sparse.bmat([[flow, None, None], [identity, -identity, identity]], format="csr")
    b_eq = np.concatenate([flow_rhs, target])
    upper = np.full(3 * n, np.inf)
    if allowed is not None:
        upper[:n][~allowed.reshape(-1).numpy()] = 0.0
    bounds = np.column_stack([np.zeros(3 * n), upper])
    loss_cost = np.concatenate([np.zeros(n), np.ones(2 * n)])
    loss = solve(loss_cost, A_eq=a_eq, b_eq=b_eq, bounds=bounds).fun
    cap = dict(A_ub=loss_cost[None], b_ub=[loss + 1e-9])
    value_cost = np.concatenate([mdp.rewards.reshape(-1).numpy(), np.zeros(2 * n)])
    best = -solve(-value_cost, A_eq=a_eq, b_eq=b_eq, bounds=bounds, **cap).fun
    worst = solve(value_cost, A_eq=a_eq, b_eq=b_eq, bounds=bounds, **cap).fun
    return loss, best, worst


CASES = [
    ("reset_cliff", lambda: ResetCliff(8, 2, 6, lower_bound_rho(7, 5)), 5),
    ("reset_cliff_3_actions", lambda: ResetCliff(7, 3, 5), 3),
    ("reset_cliff_few_trajectories", lambda: ResetCliff(12, 2, 6), 2),  # most good states unseen: aggregated
    ("standard_imitation", lambda: StandardImitation(7, 2, 6, lower_bound_rho(7, 5)), 5),
    ("random_stationary", lambda: random_mdp(6, 3, 5, seed=1), 4),
    ("random_time_dependent", lambda: random_mdp(5, 2, 6, seed=2, time_dependent=True), 4),
]


@pytest.mark.parametrize("name, build, n_trajectories", CASES, ids=[case[0] for case in CASES])
@pytest.mark.parametrize("estimator", ["vail", "mimic_md"])
def test_aggregated_lp_equals_the_plain_lp(name, build, n_trajectories, estimator):
    mdp = build()
    for seed in range(3):
        data = mdp.sample(mdp.expert_policy, n_trajectories, torch.Generator().manual_seed(seed))
        if estimator == "vail":
            target, allowed = empirical_occupancy(data, mdp.n_states, mdp.n_actions), None
        else:
            estimate = mimic_md_estimator(mdp, data)
            target, allowed = estimate.target, estimate.allowed
        loss, best, worst = plain_l1_matching(mdp, target, allowed)
        for optimal_set in ("reduced_costs", "loss_cap"):
            result = l1_matching(mdp, target, allowed, optimal_set=optimal_set)
            assert result.loss == pytest.approx(loss, abs=1e-8)
            assert mdp.value(result.best_policy) == pytest.approx(best, abs=1e-6)
            assert mdp.value(result.worst_policy) == pytest.approx(worst, abs=1e-6)
            assert worst - 1e-6 <= mdp.value(result.policy) <= best + 1e-6


def test_l1_matching_rejects_an_unknown_optimal_set():
    mdp = StandardImitation(2, 2, 1)
    with pytest.raises(ValueError, match="optimal_set"):
        l1_matching(mdp, torch.zeros(1, 2, 2), optimal_set="cap")


# --- brute force over deterministic policies on a tiny MDP ------------------------------------------


@pytest.fixture(scope="module")
def tiny():
    """2 states, 2 actions, H = 3, time-dependent random transitions: 2^6 = 64 deterministic policies."""
    mdp = random_mdp(2, 2, 3, seed=5, time_dependent=True)
    eye = torch.eye(2, dtype=torch.float64)
    policies = [eye[list(choice)].reshape(3, 2, 2) for choice in itertools.product(range(2), repeat=6)]
    occupancies = np.stack([mdp.occupancy(policy).reshape(-1).numpy() for policy in policies])  # [64, 12]
    return mdp, occupancies


def test_lp_with_a_linear_objective_matches_the_best_deterministic_policy(tiny):
    mdp, occupancies = tiny
    a_eq, b_eq = flow_constraints(mdp)
    for seed in range(5):
        reward = torch.randn(mdp.horizon, 2, 2, generator=torch.Generator().manual_seed(seed), dtype=torch.float64)
        lp = solve(-reward.reshape(-1).numpy(), A_eq=a_eq, b_eq=b_eq, bounds=(0, None))
        brute = (occupancies @ reward.reshape(-1).numpy()).max()
        assert -lp.fun == pytest.approx(brute, abs=1e-9)
        assert mdp.value(mdp.optimal_policy(reward), reward) == pytest.approx(brute, abs=1e-12)


def hull_l1(occupancies, target, rewards):
    """min over mixtures lambda of the deterministic policies of ||sum lambda_i d_i - target||_1, and the
    highest and lowest value over that optimal set: the same problem, built without flow constraints."""
    k, n = occupancies.shape
    # variables (lambda [k], t [n]): t >= +-(D^T lambda - target), sum lambda = 1
    a_ub = np.block([[occupancies.T, -np.eye(n)], [-occupancies.T, -np.eye(n)]])
    b_ub = np.concatenate([target, -target])
    simplex = dict(A_eq=np.concatenate([np.ones(k), np.zeros(n)])[None], b_eq=[1.0], bounds=(0, None))
    loss_cost = np.concatenate([np.zeros(k), np.ones(n)])
    loss = solve(loss_cost, A_ub=a_ub, b_ub=b_ub, **simplex).fun
    capped = dict(A_ub=np.vstack([a_ub, loss_cost]), b_ub=np.concatenate([b_ub, [loss + 1e-9]]), **simplex)
    value_cost = np.concatenate([occupancies @ rewards, np.zeros(n)])
    best = -solve(-value_cost, **capped).fun
    worst = solve(value_cost, **capped).fun
    return loss, best, worst


def test_l1_matching_matches_brute_force_over_mixtures_of_deterministic_policies(tiny):
    mdp, occupancies = tiny
    rewards = mdp.rewards.reshape(-1).numpy()
    generator = torch.Generator().manual_seed(0)
    targets = [empirical_occupancy(mdp.sample(mdp.expert_policy, n, generator), 2, 2) for n in (1, 3, 7)]
    targets += [torch.rand(3, 2, 2, generator=generator, dtype=torch.float64) ** 2 for _ in range(3)]  # unrealisable
    for target in targets:
        loss, best, worst = hull_l1(occupancies, target.reshape(-1).numpy(), rewards)
        result = l1_matching(mdp, target)
        assert result.loss == pytest.approx(loss, abs=1e-8)
        assert result.loss <= np.abs(occupancies - target.reshape(-1).numpy()).sum(-1).min() + 1e-9
        assert mdp.value(result.best_policy) == pytest.approx(best, abs=1e-7)
        assert mdp.value(result.worst_policy) == pytest.approx(worst, abs=1e-7)


def test_gtal_lp_matches_brute_force_over_mixtures_of_deterministic_policies(tiny):
    mdp, occupancies = tiny
    data = mdp.sample(mdp.expert_policy, 3, torch.Generator().manual_seed(4))
    target = empirical_occupancy(data, 2, 2).reshape(mdp.horizon, -1).numpy()  # [H, S*A]
    k, horizon, block = occupancies.shape[0], mdp.horizon, 4
    # max_lambda sum_h min_j +-(d_h(lambda) - target_h)_j: variables (lambda [k], B [H])
    per_step = occupancies.reshape(k, horizon, block)
    rows, rhs = [], []
    for h in range(horizon):
        for sign in (1.0, -1.0):
            for j in range(block):  # B_h <= sign * (sum_i lambda_i d_ih_j - target_hj)
                row = np.zeros(k + horizon)
                row[:k], row[k + h] = -sign * per_step[:, h, j], 1.0
                rows.append(row)
                rhs.append(-sign * target[h, j])
    bounds = [(0, None)] * k + [(None, None)] * horizon
    simplex = np.concatenate([np.ones(k), np.zeros(horizon)])[None]
    brute = -solve(np.concatenate([np.zeros(k), -np.ones(horizon)]), A_ub=np.array(rows), b_ub=rhs,
                   A_eq=simplex, b_eq=[1.0], bounds=bounds).fun
    assert gtal(mdp, data, method="lp").game_value == pytest.approx(brute, abs=1e-8)
