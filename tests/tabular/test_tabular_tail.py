import pytest
import torch

from ilrl.envs.tabular import ResetCliff, StandardImitation, lower_bound_rho
from ilrl.tabular import mimic_md, mimic_md_estimator, tail


@pytest.mark.parametrize("instance", [ResetCliff, StandardImitation])
def test_tail_reaches_the_mimic_md_lp_loss(instance):
    mdp = instance(8, 2, 10, lower_bound_rho(7 if instance is ResetCliff else 8, 12))
    data = mdp.sample(mdp.expert_policy, 12, torch.Generator().manual_seed(0))
    exact = mimic_md(mdp, data)
    result = tail(mdp, data, n_iterations=300)
    assert exact.loss - 1e-6 <= result.loss <= 1.01 * exact.loss
    gaps = exact.gaps(mdp)
    assert gaps["best"] - 0.05 <= mdp.imitation_gap(result.policy) <= gaps["worst"] + 0.05


def test_tail_plays_the_expert_action_on_known_states():
    mdp = ResetCliff(8, 3, 6)
    data = mdp.sample(mdp.expert_policy, 4, torch.Generator().manual_seed(2))
    known = mimic_md_estimator(mdp, data).known
    policy = tail(mdp, data, n_iterations=20).policy
    assert torch.equal(policy[known][:, 0], torch.ones(int(known.sum()), dtype=torch.float64))
    with pytest.raises(ValueError, match="n_iterations"):
        tail(mdp, data, n_iterations=0)
