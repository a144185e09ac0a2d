import numpy as np
import pytest
import torch
from torchrl.envs.utils import check_env_specs

from ilrl.envs.tabular import (
    FiniteMDP,
    ResetCliff,
    StandardImitation,
    TabularEnv,
    lower_bound_rho,
    policy_from_occupancy,
    policy_module,
    trajectories_from_rollout,
)
from ilrl.tabular.counts import empirical_occupancy


def random_mdp(n_states=4, n_actions=3, horizon=6, seed=0, time_dependent=True):
    generator = torch.Generator().manual_seed(seed)
    shape = (horizon, n_states, n_actions, n_states) if time_dependent else (n_states, n_actions, n_states)
    transitions = torch.rand(shape, generator=generator, dtype=torch.float64)
    transitions /= transitions.sum(-1, keepdim=True)
    rewards = torch.rand(horizon, n_states, n_actions, generator=generator, dtype=torch.float64)
    rho = torch.rand(n_states, generator=generator, dtype=torch.float64)
    return FiniteMDP(transitions, rewards, rho / rho.sum(), horizon)


def random_policy(mdp, seed=1):
    generator = torch.Generator().manual_seed(seed)
    policy = torch.rand(mdp.horizon, mdp.n_states, mdp.n_actions, generator=generator, dtype=torch.float64)
    return policy / policy.sum(-1, keepdim=True)


@pytest.mark.parametrize("time_dependent", [True, False])
def test_occupancies_sum_to_one_per_step(time_dependent):
    mdp = random_mdp(time_dependent=time_dependent)
    policy = random_policy(mdp)
    states = mdp.state_occupancy(policy)
    pairs = mdp.occupancy(policy)
    torch.testing.assert_close(states.sum(-1), torch.ones(mdp.horizon, dtype=torch.float64))
    torch.testing.assert_close(pairs.sum((1, 2)), torch.ones(mdp.horizon, dtype=torch.float64))
    torch.testing.assert_close(pairs.sum(-1), states)


def test_value_from_occupancy_equals_backward_induction():
    mdp = random_mdp()
    policy = random_policy(mdp)
    values, q_values = mdp.evaluate(policy)
    assert values.shape == (mdp.horizon + 1, mdp.n_states) and q_values.shape == (mdp.horizon, mdp.n_states, mdp.n_actions)
    assert mdp.value(policy) == pytest.approx(float(values[0] @ mdp.rho), abs=1e-12)
    assert torch.all(values[-1] == 0)


def test_optimal_policy_beats_random_policies():
    mdp = random_mdp()
    best = mdp.value(mdp.optimal_policy())
    for seed in range(10):
        assert mdp.value(random_policy(mdp, seed)) <= best + 1e-12


def test_policy_from_occupancy_round_trip():
    mdp = random_mdp()
    policy = random_policy(mdp)
    occupancy = mdp.occupancy(policy)
    torch.testing.assert_close(mdp.occupancy(policy_from_occupancy(occupancy)), occupancy)


@pytest.mark.parametrize("mdp", [ResetCliff(5, 2, 7), StandardImitation(5, 3, 7)], ids=["cliff", "standard"])
def test_expert_is_optimal_with_value_h(mdp):
    assert mdp.value(mdp.expert_policy) == pytest.approx(mdp.horizon)
    assert mdp.imitation_gap(mdp.expert_policy) == 0.0
    assert mdp.value(mdp.optimal_policy()) == pytest.approx(mdp.horizon)


def test_reset_cliff_structure_and_closed_form():
    mdp = ResetCliff(n_states=4, n_actions=3, horizon=6, rho=torch.tensor([0.5, 0.25, 0.25]))
    assert mdp.bad_state == 3
    torch.testing.assert_close(mdp.transitions[0, 1, 0], mdp.rho)  # the expert action resets by rho
    assert mdp.transitions[0, 1, 2, 3] == 1.0 and mdp.transitions[0, 3, 0, 3] == 1.0
    # uniform policy: alive with probability (1/3)^h at step h, reward 1/3 per alive step
    uniform = torch.full((4, 3), 1 / 3)
    expected = sum((1 / 3) ** (h + 1) for h in range(6))
    assert mdp.value(uniform) == pytest.approx(expected)


def test_standard_imitation_closed_form():
    mdp = StandardImitation(n_states=3, n_actions=2, horizon=5, rho=torch.tensor([0.2, 0.3, 0.5]))
    policy = torch.tensor([[1.0, 0.0], [0.0, 1.0], [0.5, 0.5]])
    assert mdp.imitation_gap(policy) == pytest.approx(5 * (0.3 + 0.25))


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: StandardImitation(3, 2, 4, rho=torch.tensor([0.5, 0.2, 0.2])), "sum to 1"),
        (lambda: StandardImitation(3, 2, 4, rho=torch.tensor([0.5, 0.5])), "shape"),
        (lambda: StandardImitation(3, 2, 4, rho=torch.tensor([1.5, -0.5, 0.0])), "negative"),
        (lambda: ResetCliff(3, 2, 4, rho=torch.tensor([0.5, 0.25, 0.25])), "bad state"),
        (lambda: ResetCliff(1, 2, 4), "n_states"),
        (lambda: StandardImitation(3, 1, 4), "n_actions"),
        (lambda: StandardImitation(3, 2, 0), "horizon"),
        (lambda: FiniteMDP(torch.ones(2, 2, 3) / 3, torch.zeros(2, 2), torch.tensor([1.0, 0.0]), 3), "transitions"),
        (lambda: FiniteMDP(torch.ones(2, 2, 2), torch.zeros(2, 2), torch.tensor([1.0, 0.0]), 3), "sum to 1"),
        (lambda: FiniteMDP(torch.ones(2, 2, 2) / 2, torch.zeros(3, 2), torch.tensor([1.0, 0.0]), 3), "rewards"),
        (lambda: lower_bound_rho(10, 3), "n_trajectories"),
    ],
)
def test_bad_arguments_raise(build, message):
    with pytest.raises(ValueError, match=message):
        build()


def test_bad_policies_raise():
    mdp = StandardImitation(3, 2, 4)
    with pytest.raises(ValueError, match="policy must be"):
        mdp.value(torch.full((4, 3, 3), 1 / 3))
    with pytest.raises(ValueError, match="sum to 1"):
        mdp.value(torch.full((3, 2), 0.6))
    with pytest.raises(ValueError, match="no expert_policy"):
        random_mdp().imitation_gap(torch.full((4, 3), 1 / 3))


def test_lower_bound_rho():
    rho = lower_bound_rho(5, 9)
    assert rho.sum() == pytest.approx(1.0)
    torch.testing.assert_close(rho[1:], torch.full((4,), 0.1, dtype=torch.float64))


def test_sampled_trajectories_match_exact_occupancy():
    mdp = random_mdp(time_dependent=True)
    policy = random_policy(mdp)
    data = mdp.sample(policy, 20000, torch.Generator().manual_seed(0))
    assert data.states.shape == data.actions.shape == (20000, mdp.horizon)
    estimate = empirical_occupancy(data, mdp.n_states, mdp.n_actions)
    assert (estimate - mdp.occupancy(policy)).abs().max() < 0.02


def test_sampling_is_seeded():
    mdp = ResetCliff(6, 2, 5)
    first = mdp.sample(mdp.expert_policy, 10, torch.Generator().manual_seed(3))
    second = mdp.sample(mdp.expert_policy, 10, torch.Generator().manual_seed(3))
    assert torch.equal(first.states, second.states)


def test_env_passes_check_env_specs():
    env = TabularEnv(ResetCliff(5, 2, 4), batch_size=3, seed=0)
    check_env_specs(env)
    td = env.reset()
    assert td["observation"].dtype == torch.float32 and td["observation"].shape == (3, 5)
    assert td["state"].dtype == torch.int64 and td["step_count"].shape == (3, 1)


def test_env_rollout_is_truncated_at_horizon():
    mdp = StandardImitation(4, 2, 5)
    env = TabularEnv(mdp, batch_size=6, seed=1)
    rollout = env.rollout(5, policy_module(mdp.expert_policy))
    assert rollout.shape == (6, 5)
    assert rollout["next", "truncated"][:, -1].all() and not rollout["next", "truncated"][:, :-1].any()
    assert not rollout["next", "terminated"].any()
    torch.testing.assert_close(rollout["observation"].argmax(-1), rollout["state"])
    data = trajectories_from_rollout(rollout)
    assert data.states.shape == (6, 5)
    assert torch.equal(data.states[:, 0:1].expand(6, 5), data.states)  # Standard Imitation never moves


def test_monte_carlo_return_matches_exact_value():
    mdp = random_mdp(n_states=4, n_actions=3, horizon=6, time_dependent=True)
    policy = random_policy(mdp)
    env = TabularEnv(mdp, batch_size=4000, seed=0)
    rollout = env.rollout(mdp.horizon, policy_module(policy, seed=0))
    returns = rollout["next", "reward"].sum((1, 2)).double()
    standard_error = returns.std() / returns.numel() ** 0.5
    assert abs(returns.mean() - mdp.value(policy)) < 4 * standard_error
    estimate = empirical_occupancy(trajectories_from_rollout(rollout), mdp.n_states, mdp.n_actions)
    assert (estimate - mdp.occupancy(policy)).abs().max() < 0.04


def sparse_copy(mdp):
    """The same MDP with its (stationary) transitions stored as a scipy sparse [S * A, S] matrix."""
    from scipy import sparse

    matrix = sparse.csr_matrix(mdp.transitions[0].reshape(-1, mdp.n_states).numpy())
    return FiniteMDP(matrix, mdp.rewards, mdp.rho, mdp.horizon, mdp.expert_policy)


@pytest.mark.parametrize("mdp", [ResetCliff(6, 3, 5), random_mdp(5, 3, 6, time_dependent=False)], ids=["cliff", "random"])
def test_sparse_transitions_give_the_same_mdp(mdp):
    copy = sparse_copy(mdp)
    assert copy.is_sparse and not mdp.is_sparse and copy.is_stationary
    policy = random_policy(mdp)
    for dense_value, sparse_value in zip(mdp.evaluate(policy), copy.evaluate(policy)):
        torch.testing.assert_close(dense_value, sparse_value)
    torch.testing.assert_close(mdp.occupancy(policy), copy.occupancy(policy))
    torch.testing.assert_close(mdp.optimal_policy(), copy.optimal_policy())
    states, actions = torch.tensor([0, 1, 2]), torch.tensor([2, 0, 1])
    torch.testing.assert_close(mdp.next_state_distribution(1, states, actions),
                               copy.next_state_distribution(1, states, actions))
    first = mdp.sample(policy, 50, torch.Generator().manual_seed(0))
    second = copy.sample(policy, 50, torch.Generator().manual_seed(0))
    assert torch.equal(first.states, second.states) and torch.equal(first.actions, second.actions)
    with pytest.raises(AttributeError, match="sparse"):
        copy.transitions  # noqa: B018


def test_deterministic_constructor_and_its_checks():
    next_state = torch.tensor([[1, 0], [1, 1]])
    mdp = FiniteMDP.deterministic(next_state, torch.tensor([[0.0, 0.0], [1.0, 0.0]]), torch.tensor([1.0, 0.0]), 4)
    assert mdp.value(torch.tensor([[1.0, 0.0], [1.0, 0.0]])) == pytest.approx(3.0)
    with pytest.raises(ValueError, match="next_state"):
        FiniteMDP.deterministic(torch.tensor([[2, 0], [1, 1]]), torch.zeros(2, 2), torch.tensor([1.0, 0.0]), 4)
    from scipy import sparse

    with pytest.raises(ValueError, match="sum to 1"):
        FiniteMDP(sparse.csr_matrix(np.full((4, 2), 0.7)), torch.zeros(2, 2), torch.tensor([1.0, 0.0]), 4)
    with pytest.raises(ValueError, match=r"S \* A"):
        FiniteMDP(sparse.csr_matrix(np.full((3, 2), 0.5)), torch.zeros(2, 2), torch.tensor([1.0, 0.0]), 4)


@pytest.mark.parametrize("mdp", [ResetCliff(6, 2, 5, lower_bound_rho(5, 8)), random_mdp(time_dependent=True)],
                         ids=["cliff", "random"])
def test_empirical_occupancies_converge_to_the_exact_ones_at_the_monte_carlo_rate(mdp):
    # E ||d_hat - d||_1 shrinks like 1/sqrt(N): 16x the data, about 4x smaller error
    policy = random_policy(mdp, seed=2)
    exact = mdp.occupancy(policy)
    generator = torch.Generator().manual_seed(0)

    def mean_error(n, draws=8):
        return sum(float((empirical_occupancy(mdp.sample(policy, n, generator), mdp.n_states, mdp.n_actions)
                          - exact).abs().sum()) for _ in range(draws)) / draws

    small, large = mean_error(250), mean_error(4000)
    assert 3.0 < small / large < 5.3
    assert large < 0.3  # summed over all H * S * A entries
