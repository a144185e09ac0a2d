"""Noisy demonstration sets built from the zoo: snapshot and Gaussian-noise sources, and the
recipes' ``demos`` builder."""

import pytest

from ilrl.data import save_demonstrations
from ilrl.experts import build_noisy_demonstrations, noisy_demonstrations


def test_zoo_builder_snapshots_and_gaussian(tmp_path):
    demos = noisy_demonstrations("gym:Pendulum-v1", noise_rate=0.2, n_expert_samples=2000, seed=0)
    noise = demos.metadata["noise"]
    assert len(demos) == 2500 and noise["counts"]["expert"] == 2000
    assert noise["snapshots"] == ["snapshot1", "snapshot2", "snapshot3", "snapshot4"]
    assert noise["sources"]["snapshot1"]["return_mean"] < noise["sources"]["expert"]["return_mean"]
    gaussian = noisy_demonstrations("gym:Pendulum-v1", noise_rate=0.4, n_expert_samples=1000, noise="gaussian",
                                    action_noise_std=[0.5, 2.0], seed=0)
    assert gaussian.metadata["noise"]["counts"] == {"expert": 1000, "gaussian0.5": 334, "gaussian2": 333}
    assert gaussian[:]["action"].abs().max() <= 2.0  # Pendulum's torque bounds
    assert "return_mean" not in gaussian.metadata["noise"]["sources"]["gaussian2"]  # clean-action returns
    # the config builder: noisy options, the run's seed by default, or a saved set by path
    cfg = {"path": None, "noise_rate": 0.2, "n_expert_samples": 2000, "seed": None, "snapshots": None}
    built = build_noisy_demonstrations("gym:Pendulum-v1", cfg, seed=0)
    assert (built[:] == demos[:]).all()
    path = save_demonstrations(built, tmp_path / "noisy")
    again = build_noisy_demonstrations("gym:Pendulum-v1", {"path": str(path), "noise_rate": 0.4}, seed=1)
    assert again.metadata["noise"]["noise_rate"] == 0.2
    with pytest.raises(ValueError, match="noise_rat"):
        build_noisy_demonstrations("gym:Pendulum-v1", {"noise_rat": 0.2}, seed=0)
