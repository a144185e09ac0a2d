"""A killed on-policy run (PPO, DQN's collector loop, InfoGAIL with its latent codes, posterior and
discriminator) resumes from its last checkpoint to the same weights and the same final evaluation:
the episodes in flight at each checkpoint restart from a seeded reset in both runs
(``ilrl.collectors.backends.restart_episodes_at_checkpoints``)."""

import json

import pytest
import torch

DOORS = ["total_frames=8192", "frames_per_batch=2048", "num_envs=64", "checkpoint_every=1", "eval_every=100"]


@pytest.mark.parametrize("script, extra, components", [
    ("ppo/ppo.py", DOORS, ["actor", "critic"]),
    ("dqn/dqn.py", ["total_frames=2048", "frames_per_batch=256", "init_random_frames=512", "checkpoint_every=2",
                    "eval_every=100"], ["loss"]),
    ("infogail/infogail_ppo.py", [*DOORS, "bc_warm_start.updates=5"], ["actor", "discriminator", "posterior"]),
])
def test_killed_on_policy_run_resumes_to_the_same_result(script, extra, components, tmp_path, killed_and_resumed,
                                                         component_state):
    full, killed = killed_and_resumed(script, tmp_path, *extra)
    for component in components:
        a, b = component_state(full, component), component_state(killed, component)
        assert set(a) == set(b) and a
        for key in a:
            torch.testing.assert_close(a[key], b[key], rtol=0, atol=0, msg=f"{component}.{key}")
    metrics_a = json.loads((full / "metrics.json").read_text())
    metrics_b = json.loads((killed / "metrics.json").read_text())
    assert metrics_a["returns"] == metrics_b["returns"] and metrics_a["updates"] == metrics_b["updates"] > 0
