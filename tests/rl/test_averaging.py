"""PolicyAverage: the moving average's closed form, buffers, errors; the adversarial recipes'
``policy_average_decay`` (curves of both policies, the average returned, resume keeps it)."""

import json

import pytest
import torch
from torch import nn

from ilrl.recipes import run_recipe
from ilrl.rl.averaging import PolicyAverage


def test_average_is_the_exponential_moving_average_of_the_weights():
    torch.manual_seed(0)
    policy = nn.Linear(3, 2)
    average = PolicyAverage(policy, decay=0.9)
    expected = None
    for _ in range(5):
        with torch.no_grad():
            policy.weight.add_(torch.randn_like(policy.weight))
        average.update(policy)
        current = policy.weight.detach().clone()
        expected = current if expected is None else 0.9 * expected + 0.1 * current
    torch.testing.assert_close(average.policy.weight, expected)
    assert not average.policy.weight.requires_grad
    assert average.policy is not policy  # a copy: the policy itself keeps training


def test_buffers_follow_the_policy_not_the_average():
    policy = nn.BatchNorm1d(2)
    average = PolicyAverage(policy, decay=0.5)
    for value in (1.0, 3.0):
        policy.running_mean.fill_(value)
        average.update(policy)
    assert average.policy.running_mean.tolist() == [3.0, 3.0]


@pytest.mark.parametrize("decay", [1.0, -0.1])
def test_decay_outside_the_unit_interval_is_an_error(decay):
    with pytest.raises(ValueError, match="policy_average_decay"):
        PolicyAverage(nn.Linear(1, 1), decay)


GAIL_DOORS = ["total_frames=8192", "frames_per_batch=2048", "num_envs=64", "bc_warm_start.updates=5",
              "policy_average_decay=0.5"]


def test_gail_logs_both_policies_and_reports_the_average(tmp_path):
    metrics = run_recipe("gail_ppo", [*GAIL_DOORS, "eval_every=2", f"run_dir={tmp_path}", "progress=false"])
    curves = tmp_path / "logs" / "scalars" / "eval"
    for name in ("return_mean", "averaged_return_mean"):
        assert len((curves / f"{name}.csv").read_text().strip().splitlines()) == 2  # evaluations at 2 and 4
    # The final evaluation is the average's: the same (deterministic, same eval starts) as its last curve point.
    last = float((curves / "averaged_return_mean.csv").read_text().strip().splitlines()[-1].split(",")[1])
    assert metrics["return_mean"] == pytest.approx(last, abs=1e-4)


def test_killed_gail_run_resumes_with_its_average(tmp_path, killed_and_resumed, component_state):
    full, killed = killed_and_resumed("gail/gail_ppo.py", tmp_path, *GAIL_DOORS, "checkpoint_every=1",
                                      "eval_every=100")
    a, b = component_state(full, "policy_average"), component_state(killed, "policy_average")
    assert set(a) == set(b) and a
    for key in a:
        torch.testing.assert_close(a[key], b[key], rtol=0, atol=0, msg=key)
    metrics_a = json.loads((full / "metrics.json").read_text())
    metrics_b = json.loads((killed / "metrics.json").read_text())
    assert metrics_a["returns"] == metrics_b["returns"]
