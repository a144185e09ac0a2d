import numpy as np
import pytest
import torch

from ilrl.envs.tabular import ResetCliff, StandardImitation, Trajectories, lower_bound_rho
from ilrl.tabular import (
    flow_constraints,
    l1_matching,
    mimic_md,
    mimic_md_estimator,
    split_dataset,
    vail,
)

TOLERANCE = 1e-6


@pytest.mark.parametrize("instance", [ResetCliff, StandardImitation])
@pytest.mark.parametrize("solver", [vail, mimic_md])
def test_worst_ge_solver_ge_best(instance, solver):
    for seed in range(4):
        mdp = instance(8, 2, 6, lower_bound_rho(7 if instance is ResetCliff else 8, 10))
        data = mdp.sample(mdp.expert_policy, 10, torch.Generator().manual_seed(seed))
        gaps = solver(mdp, data).gaps(mdp)
        assert gaps["worst"] >= gaps["solver"] - TOLERANCE
        assert gaps["solver"] >= gaps["best"] - TOLERANCE


def test_flow_constraints_hold_for_occupancy_measures():
    mdp = ResetCliff(5, 3, 4)
    policy = torch.full((4, 5, 3), 1 / 3, dtype=torch.float64)
    a_eq, b_eq = flow_constraints(mdp)
    np.testing.assert_allclose(a_eq @ mdp.occupancy(policy).reshape(-1).numpy(), b_eq, atol=1e-12)


@pytest.mark.parametrize("instance", [ResetCliff, StandardImitation])
def test_matching_the_exact_expert_occupancy_recovers_the_expert(instance):
    mdp = instance(5, 2, 4)
    result = l1_matching(mdp, mdp.occupancy(mdp.expert_policy))
    assert result.loss == pytest.approx(0.0, abs=1e-9)
    for gap in result.gaps(mdp).values():
        assert gap == pytest.approx(0.0, abs=1e-6)


def test_l1_matching_rejects_bad_shapes():
    mdp = StandardImitation(3, 2, 4)
    with pytest.raises(ValueError, match="target"):
        l1_matching(mdp, torch.zeros(4, 3, 3))
    with pytest.raises(ValueError, match="allowed"):
        l1_matching(mdp, torch.zeros(4, 3, 2), allowed=torch.ones(4, 3, dtype=torch.bool))


def test_split_dataset_halves():
    data = Trajectories(torch.arange(5).unsqueeze(-1), torch.zeros(5, 1, dtype=torch.int64))
    first, rest = split_dataset(data)
    assert first.states.flatten().tolist() == [0, 1, 2] and rest.states.flatten().tolist() == [3, 4]


def test_mimic_md_estimator_with_full_coverage_is_exact():
    mdp = StandardImitation(3, 2, 4)
    data = mdp.sample(mdp.expert_policy, 100, torch.Generator().manual_seed(0))
    estimate = mimic_md_estimator(mdp, data)
    assert estimate.known.all()
    torch.testing.assert_close(estimate.target, mdp.occupancy(mdp.expert_policy))  # red part only, no noise


@pytest.mark.parametrize("instance", [ResetCliff, StandardImitation])
def test_mimic_md_estimator_is_unbiased(instance):
    # red is exact given D1 and blue is an unbiased frequency on the independent half D1^c
    mdp = instance(6, 2, 4, lower_bound_rho(5 if instance is ResetCliff else 6, 6))
    expert_occupancy = mdp.occupancy(mdp.expert_policy)
    generator = torch.Generator().manual_seed(0)
    draws = 1500
    mean = sum(mimic_md_estimator(mdp, mdp.sample(mdp.expert_policy, 6, generator)).target for _ in range(draws)) / draws
    assert (mean - expert_occupancy).abs().max() < 0.02


def test_mimic_md_keeps_the_expert_action_on_known_states():
    mdp = ResetCliff(8, 3, 5)
    data = mdp.sample(mdp.expert_policy, 6, torch.Generator().manual_seed(1))
    estimate = mimic_md_estimator(mdp, data)
    result = mimic_md(mdp, data)
    for policy in (result.policy, result.best_policy, result.worst_policy):
        assert torch.equal(policy[estimate.known][:, 0], torch.ones(int(estimate.known.sum()), dtype=torch.float64))
