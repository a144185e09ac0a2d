"""Offline tabular ValueDICE reduces to BC on visited states (the lecture's offline-AIL claim)."""

import pytest
import torch

from ilrl.envs.tabular import ResetCliff, StandardImitation, Trajectories
from ilrl.tabular import (
    behavioral_cloning,
    compare_valuedice_bc,
    valuedice,
    valuedice_objective,
    visited_states,
)

INSTANCES = {
    "reset_cliff": lambda: ResetCliff(n_states=6, n_actions=3, horizon=5),
    "standard_imitation": lambda: StandardImitation(n_states=5, n_actions=3, horizon=5),
}


def _noisy_expert(mdp):
    """The expert action with probability 0.6, the others 0.2 each: BC's counts are then fractions."""
    policy = torch.full((mdp.n_states, mdp.n_actions), 0.2, dtype=torch.float64)
    policy[:, 0] = 0.6
    return policy


@pytest.mark.parametrize("instance", sorted(INSTANCES))
@pytest.mark.parametrize("n_trajectories", [1, 4, 16])
@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("noisy", [False, True])
def test_valuedice_equals_bc_on_visited_states(instance, n_trajectories, seed, noisy):
    mdp = INSTANCES[instance]()
    expert = _noisy_expert(mdp) if noisy else mdp.expert_policy
    data = mdp.sample(expert, n_trajectories, generator=torch.Generator().manual_seed(seed))
    comparison = compare_valuedice_bc(mdp, data)
    assert comparison.visited.equal(visited_states(data, mdp.n_states))
    assert comparison.max_difference_visited < 1e-8
    # unvisited states keep the uniform initial policy, BC's convention too, so the values agree
    assert (comparison.difference[~comparison.visited] < 1e-12).all()
    assert comparison.value_valuedice == pytest.approx(comparison.value_bc, abs=1e-8)
    assert comparison.value_worst - 1e-9 <= comparison.value_bc <= comparison.value_best + 1e-9


def test_values_on_reset_cliff_depend_on_unvisited_states_only():
    mdp = ResetCliff(n_states=8, horizon=6)
    data = mdp.sample(mdp.expert_policy, 2, generator=torch.Generator().manual_seed(0))
    comparison = compare_valuedice_bc(mdp, data)
    assert (~comparison.visited[:, : mdp.bad_state]).any()  # some good states are unseen at some step
    assert comparison.value_best == pytest.approx(mdp.horizon)  # the expert's action there: no gap
    assert comparison.value_worst < comparison.value_bc < comparison.value_best


def test_objective_at_the_saddle_point_is_zero_and_nu_is_an_inner_minimiser():
    mdp = ResetCliff(n_states=5, n_actions=3, horizon=4)
    data = mdp.sample(_noisy_expert(mdp), 12, generator=torch.Generator().manual_seed(3))
    result = valuedice(data, mdp.n_states, mdp.n_actions)
    assert result.objective == pytest.approx(0.0, abs=1e-10)  # -KL(p || q) = 0 at pi = pi_BC
    generator = torch.Generator().manual_seed(0)
    for _ in range(5):
        perturbed = result.nu + 0.1 * torch.randn(result.nu.shape, generator=generator, dtype=torch.float64)
        assert valuedice_objective(data, result.policy, perturbed) >= result.objective - 1e-12


def test_an_unseen_action_at_a_visited_state_makes_the_inner_minimum_unbounded():
    data = Trajectories(torch.tensor([[0, 0]]), torch.tensor([[0, 0]]))  # one state, action 0 only
    policy = torch.tensor([[[0.9, 0.1]], [[1.0, 0.0]]], dtype=torch.float64)  # mass on action 1 at h = 0
    objectives = []
    for t in (0.0, 10.0, 100.0):
        nu = torch.zeros(2, 1, 2, dtype=torch.float64)
        nu[0, 0, 1] = t
        objectives.append(valuedice_objective(data, policy, nu))
    assert objectives[0] > objectives[1] > objectives[2]
    assert objectives[2] == pytest.approx(-0.1 * 100.0 / 2)  # -(1/H) pi_0(1|s) nu_0(s, 1)


def test_policy_on_unvisited_states_does_not_change_the_objective():
    data = Trajectories(torch.tensor([[0, 0]]), torch.tensor([[1, 1]]))
    policy = behavioral_cloning(data, n_states=2, n_actions=2)
    nu = torch.randn(2, 2, 2, generator=torch.Generator().manual_seed(0), dtype=torch.float64)
    other = policy.clone()
    other[:, 1] = torch.tensor([0.9, 0.1], dtype=torch.float64)  # state 1 is never visited
    assert valuedice_objective(data, other, nu) == pytest.approx(valuedice_objective(data, policy, nu), abs=1e-12)


def test_bad_input_names_the_field():
    data = Trajectories(torch.tensor([[0]]), torch.tensor([[0]]))
    with pytest.raises(ValueError, match="step_size"):
        valuedice(data, 2, 2, step_size=0.0)
    with pytest.raises(ValueError, match="at least one trajectory"):
        valuedice(Trajectories(torch.zeros(0, 1, dtype=torch.int64), torch.zeros(0, 1, dtype=torch.int64)), 2, 2)
    with pytest.raises(ValueError, match="policy and nu"):
        valuedice_objective(data, torch.full((1, 2, 2), 0.5), torch.zeros(1, 2, 3))
