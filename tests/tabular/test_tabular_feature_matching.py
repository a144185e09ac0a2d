import pytest
import torch

from ilrl.envs.tabular import FiniteMDP, ResetCliff, StandardImitation, Trajectories
from ilrl.tabular import (
    behavioral_cloning,
    feature_expectation_matching,
    gtal,
    maxent_irl,
    one_hot_features,
    soft_value_iteration,
)


def exact_data():
    """A dataset whose empirical occupancy equals the expert's on Standard Imitation (one trajectory per state)."""
    mdp = StandardImitation(n_states=3, n_actions=2, horizon=4)
    states = torch.arange(3).unsqueeze(-1).expand(3, 4)
    return mdp, Trajectories(states.clone(), torch.zeros(3, 4, dtype=torch.int64))


def test_fem_matches_realisable_expert_features():
    mdp, data = exact_data()
    result = feature_expectation_matching(mdp, data, n_iterations=500)
    assert result.distance < 1e-2
    assert mdp.imitation_gap(result.policy) < 0.05


def test_fem_accepts_stationary_custom_features_and_rejects_bad_ones():
    mdp, data = exact_data()
    result = feature_expectation_matching(mdp, data, features=one_hot_features(3, 2), n_iterations=20)
    assert result.policy.shape == (4, 3, 2)
    with pytest.raises(ValueError, match="features"):
        feature_expectation_matching(mdp, data, features=torch.zeros(3, 3, 4))


def test_gtal_on_realisable_data_reaches_zero_game_value():
    mdp, data = exact_data()
    assert gtal(mdp, data, method="lp").game_value == pytest.approx(0.0, abs=1e-9)
    assert gtal(mdp, data, method="mw", n_iterations=300).game_value > -0.1


def test_gtal_lp_value_bounds_the_multiplicative_weights_value():
    mdp = ResetCliff(6, 2, 5)
    data = mdp.sample(mdp.expert_policy, 8, torch.Generator().manual_seed(0))
    exact = gtal(mdp, data, method="lp").game_value
    approximate = gtal(mdp, data, method="mw", n_iterations=200).game_value
    assert approximate <= exact + 1e-9
    assert approximate > exact - 0.1


def test_gtal_rejects_unknown_method_and_unbounded_features():
    mdp, data = exact_data()
    with pytest.raises(ValueError, match="method"):
        gtal(mdp, data, method="simplex")
    with pytest.raises(ValueError, match=r"\[-1, 1\]"):
        gtal(mdp, data, features=2.0 * one_hot_features(3, 2))


def test_soft_value_iteration_tends_to_the_optimal_policy():
    mdp = ResetCliff(5, 2, 6)
    soft = soft_value_iteration(mdp, 50.0 * mdp.rewards)
    torch.testing.assert_close(soft.sum(-1), torch.ones(6, 5, dtype=torch.float64))
    assert mdp.imitation_gap(soft) < 1e-6


def test_maxent_irl_recovers_a_reward_that_explains_the_expert():
    mdp = StandardImitation(n_states=3, n_actions=2, horizon=4)
    data = mdp.sample(mdp.expert_policy, 30, torch.Generator().manual_seed(0))
    result = maxent_irl(mdp, data, n_iterations=300)
    assert (result.reward[..., 0] > result.reward[..., 1]).all()
    assert result.feature_gap < 0.02
    assert mdp.imitation_gap(result.policy) < 0.05
    assert mdp.imitation_gap(behavioral_cloning(data, 3, 2)) == 0.0


def deterministic_mdp_and_prefixes():
    generator = torch.Generator().manual_seed(0)
    next_state = torch.randint(5, (5, 3), generator=generator)
    rewards = torch.rand(5, 3, generator=generator, dtype=torch.float64)
    mdp = FiniteMDP.deterministic(next_state, rewards, torch.full((5,), 0.2, dtype=torch.float64), horizon=4)
    behaviour = torch.rand(5, 3, generator=generator, dtype=torch.float64)
    data = mdp.sample(behaviour / behaviour.sum(-1, keepdim=True), 3, generator)
    features = torch.randn(5, 3, 4, generator=generator, dtype=torch.float64)
    return mdp, data, features, torch.tensor([4, 2, 1])  # states[i, L] is where the last observed action led


def prefix_log_likelihood(mdp, data, features, lengths, weights):
    policy = soft_value_iteration(mdp, features @ weights)
    total = sum(float(torch.log(policy[h, data.states[i, h], data.actions[i, h]]))
                for i in range(len(lengths)) for h in range(int(lengths[i])))
    return total / (len(lengths) * mdp.horizon)


def test_maxent_gradient_is_the_prefix_log_likelihood_gradient():
    # one step of size 1 from 0 is the gradient at 0; a second step of size 0.5 gives the gradient at w1
    mdp, data, features, lengths = deterministic_mdp_and_prefixes()
    first = maxent_irl(mdp, data, features, learning_rate=0.5, n_iterations=1, lengths=lengths).weights
    second = maxent_irl(mdp, data, features, learning_rate=0.5, n_iterations=2, lengths=lengths).weights
    for point, gradient in ((torch.zeros(4, dtype=torch.float64), first / 0.5), (first, (second - first) / 0.5)):
        numeric = torch.zeros(4, dtype=torch.float64)
        for k in range(4):
            step = torch.zeros(4, dtype=torch.float64)
            step[k] = 1e-5
            numeric[k] = (prefix_log_likelihood(mdp, data, features, lengths, point + step)
                          - prefix_log_likelihood(mdp, data, features, lengths, point - step)) / 2e-5
        torch.testing.assert_close(gradient, numeric, atol=1e-7, rtol=1e-5)


def test_maxent_sparse_features_equal_dense_ones_and_lengths_are_checked():
    from scipy import sparse

    mdp, data, features, lengths = deterministic_mdp_and_prefixes()
    dense = maxent_irl(mdp, data, features, n_iterations=5, lengths=lengths)
    sparse_result = maxent_irl(mdp, data, sparse.csr_matrix(features.reshape(15, 4).numpy()), n_iterations=5,
                               lengths=lengths)
    torch.testing.assert_close(dense.weights, sparse_result.weights)
    torch.testing.assert_close(dense.policy, sparse_result.policy)
    full = maxent_irl(mdp, data, features, n_iterations=5)
    torch.testing.assert_close(full.weights, maxent_irl(mdp, data, features, n_iterations=5,
                                                        lengths=torch.full((3,), 4)).weights)
    with pytest.raises(ValueError, match="lengths"):
        maxent_irl(mdp, data, features, lengths=torch.tensor([0, 2, 1]))
