"""recipes/valuedice's online mode (tiny budget): a replay buffer of the agent's transitions beside the expert's."""

import json

from ilrl.recipes import run_recipe


def test_valuedice_online_collects_and_updates(tmp_path):
    metrics = run_recipe("valuedice", ["online=true", "total_frames=96", "init_random_frames=48", "eval_every=48",
                                       "batch_size=16", "eval_episodes=1", "eval_num_envs=1", "demos.n_trajectories=2",
                                       f"run_dir={tmp_path}", "progress=false"])
    on_disk = json.loads((tmp_path / "metrics.json").read_text())
    assert on_disk["env_steps"] == 96 and on_disk["updates"] == 96 - 48 + 8  # from the batch that reaches 48 on
    assert metrics["normalized_return"] is not None  # the zoo's Hopper demonstrations: expert-normalised
    assert (tmp_path / "logs" / "scalars" / "train" / "gradient_penalty.csv").exists()
