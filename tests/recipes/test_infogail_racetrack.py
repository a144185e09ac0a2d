"""InfoGAIL on the two-style racetrack (``env=highway:racetrack-multimodal``, the ``highway``
extra) end to end at a tiny budget: it trains, and metrics.json holds each code's lane shares."""

import json

import pytest

pytest.importorskip("highway_env")

from ilrl.recipes import run_recipe  # noqa: E402

RACETRACK = ["env=highway:racetrack-multimodal", "normalize=true", "latent.dim=2", "policy.encoding=grid",
             "critic.encoding=grid", "discriminator.encoding=grid", "posterior.encoding=grid", "posterior.input=state",
             "posterior.features=[0,1]", "policy_average_decay=null", "demos.n_trajectories=4"]


def test_infogail_on_the_two_style_racetrack(tmp_path):
    # one PPO iteration, then the final evaluation only (eval_every past the run)
    metrics = run_recipe("infogail_ppo", [*RACETRACK, "num_envs=2", "frames_per_batch=300", "total_frames=300",
                                          "eval_every=10", "eval_episodes=1", "eval_num_envs=1",
                                          "bc_warm_start.updates=5", "ppo.minibatch_size=100",
                                          "discriminator_optim.batch_size=64", "posterior_optim.batch_size=64",
                                          f"run_dir={tmp_path}", "progress=false"])
    on_disk = json.loads((tmp_path / "metrics.json").read_text())
    assert on_disk["n_demo_transitions"] == 4 * 150 and on_disk["updates"] == 1
    shares = on_disk["mode_share"]  # [code][lane]: the fraction of the code's steps in each lane
    assert len(shares) == 2 and all(len(row) == 2 and sum(row) == pytest.approx(1.0) for row in shares)
    assert on_disk["modes_recovered"] in (0, 1, 2) and metrics["return_mean"] == on_disk["return_mean"]
