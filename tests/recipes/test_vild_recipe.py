"""The VILD recipe (tiny budgets), its smoke run: it runs end to end, reports each demonstrator's learned noise beside the true
one, saves the labelled set it trained on, and refuses a set without demonstrator labels."""

import json

import pytest

from ilrl.data import save_demonstrations
from ilrl.experts import noisy_demonstrations
from ilrl.recipes import run_recipe

SMOKE = ["total_frames=2048", "frames_per_batch=2048", "eval_every=1", "eval_episodes=1", "eval_num_envs=1",
         "demos.n_expert_samples=2000", "vild_optim.posterior_cloning_updates=5", "progress=false"]


def test_vild_reports_the_noise_of_each_demonstrator(tmp_path):
    metrics = run_recipe("vild_ppo", [*SMOKE, f"run_dir={tmp_path / 'vild'}"])
    on_disk = json.loads((tmp_path / "vild" / "metrics.json").read_text())
    assert on_disk["return_mean"] == metrics["return_mean"] and on_disk["n_episodes"] == 1 and on_disk["updates"] == 1
    assert (tmp_path / "vild" / "config.yaml").exists()
    assert metrics["demonstrators"] == ["expert", "gaussian0.1", "gaussian0.25", "gaussian0.5", "gaussian1"]
    assert metrics["true_noise_std"] == [0.0, 0.1, 0.25, 0.5, 1.0] and len(metrics["noise_std"]) == 5
    assert 0.0 <= metrics["demo_expert_auc"] <= 1.0  # the reward's ranking of the expert part
    saved = json.loads((tmp_path / "vild" / "demos" / "metadata.json").read_text())
    assert saved["noise"]["demonstrator_key"] == "demonstrator"
    curve = (tmp_path / "vild" / "logs" / "scalars" / "train" / "noise_std_4.csv").read_text().splitlines()
    assert len(curve) == 1


def test_vild_refuses_a_set_without_demonstrators(tmp_path):
    unlabelled = noisy_demonstrations("gym:InvertedPendulum-v5", noise_rate=0.4, n_expert_samples=1000,
                                      noise="gaussian")
    path = save_demonstrations(unlabelled, tmp_path / "demos")
    with pytest.raises(ValueError, match="needs each transition's 'demonstrator'"):
        run_recipe("vild_ppo", [*SMOKE, f"demos.path={path}", f"run_dir={tmp_path / 'run'}"])
