import pytest
import torch

from ilrl.envs.tabular import ResetCliff, StandardImitation, Trajectories
from ilrl.tabular import behavioral_cloning, empirical_occupancy, visit_counts, visited_states


def unseen_mass(mdp, data):
    """rho-mass of the states not visited at each step, ``m_h``, [H]."""
    return ((~visited_states(data, mdp.n_states)).double() * mdp.rho).sum(-1)


def test_bc_with_full_coverage_is_the_expert():
    mdp = StandardImitation(n_states=4, n_actions=3, horizon=5)
    data = mdp.sample(mdp.expert_policy, 200, torch.Generator().manual_seed(0))
    assert visited_states(data, 4).all()
    assert torch.equal(behavioral_cloning(data, 4, 3), mdp.expert_policy)
    assert mdp.imitation_gap(behavioral_cloning(data, 4, 3)) == 0.0


def test_bc_counts_and_uniform_on_unvisited_states():
    data = Trajectories(torch.tensor([[0, 1], [0, 1], [0, 2]]), torch.tensor([[1, 0], [0, 0], [1, 1]]))
    policy = behavioral_cloning(data, n_states=3, n_actions=2)
    torch.testing.assert_close(policy[0, 0], torch.tensor([1 / 3, 2 / 3], dtype=torch.float64))
    torch.testing.assert_close(policy[0, 1], torch.tensor([0.5, 0.5], dtype=torch.float64))  # unvisited at h = 0
    torch.testing.assert_close(policy[1, 1], torch.tensor([1.0, 0.0], dtype=torch.float64))
    torch.testing.assert_close(policy[1, 2], torch.tensor([0.0, 1.0], dtype=torch.float64))


@pytest.mark.parametrize("seed", range(5))
def test_bc_gap_on_reset_cliff_equals_closed_form(seed):
    # alive at step h with prob prod_{h' < h} (1 - c m_h'); c = 1 - 1/|A| is BC's error rate on unseen states
    mdp = ResetCliff(n_states=12, n_actions=3, horizon=8)
    data = mdp.sample(mdp.expert_policy, 6, torch.Generator().manual_seed(seed))
    error = (1 - 1 / 3) * unseen_mass(mdp, data)
    alive, value = 1.0, 0.0
    for h in range(mdp.horizon):
        value += alive * (1 - error[h])
        alive *= 1 - error[h]
    assert mdp.imitation_gap(behavioral_cloning(data, 12, 3)) == pytest.approx(mdp.horizon - float(value), abs=1e-12)


def test_bc_gap_on_standard_imitation_equals_closed_form():
    mdp = StandardImitation(n_states=12, n_actions=2, horizon=8)
    data = mdp.sample(mdp.expert_policy, 5, torch.Generator().manual_seed(0))
    expected = float(0.5 * unseen_mass(mdp, data).sum())
    assert mdp.imitation_gap(behavioral_cloning(data, 12, 2)) == pytest.approx(expected, abs=1e-12)


def test_counts_and_empirical_occupancy():
    data = Trajectories(torch.tensor([[0, 1], [0, 0]]), torch.tensor([[1, 1], [1, 0]]))
    counts = visit_counts(data, 2, 2)
    assert counts[0, 0, 1] == 2 and counts.sum() == 4
    torch.testing.assert_close(empirical_occupancy(data, 2, 2).sum((1, 2)), torch.ones(2, dtype=torch.float64))
    with pytest.raises(ValueError, match="states must lie"):
        visit_counts(data, 1, 2)
    with pytest.raises(ValueError, match="actions must lie"):
        visit_counts(data, 2, 1)
    with pytest.raises(ValueError, match=r"\[N, H\]"):
        visit_counts(Trajectories(torch.zeros(3, dtype=torch.int64), torch.zeros(3, dtype=torch.int64)), 2, 2)
