"""SQIL learns: SQIL-DQN on Doors with the 240 expert pairs and an 8k-step budget ends well above the
random policy (the env's reward is never read: only the expert-1 / agent-0 rewards)."""

from ilrl.recipes import run_recipe


def test_sqil_dqn_on_doors_beats_random_within_a_tiny_budget(tmp_path):
    metrics = run_recipe("sqil_dqn", [
        "critic.encoding=egocentric", "total_frames=8192", "init_random_frames=1024", "updates_per_batch=8",
        "dqn.lr=0.001", "exploration.annealing_frames=4096", "eval_every=1000", "logger=none",
        "checkpoint_every=100000", "seed=1", f"run_dir={tmp_path}", "progress=false"])
    assert metrics["updates"] == 8 * (8192 - 1024) // 256 + 8
    # random 2.27, expert 16.33: 0.4 normalised is a return of about 7.9
    assert metrics["normalized_return"] > 0.4, metrics["return_mean"]
