"""Smoke runs of every recipe (tiny budgets): they run end to end and write metrics.json."""

import json

import pytest

from ilrl.recipes import available_recipes, run_recipe

SMOKE = {
    "bc": ["updates=60", "eval_every=30"],
    "dagger": ["dagger.rounds=1", "dagger.updates_per_round=30", "dagger.frames_per_round=64", "dagger.num_envs=2"],
}


def test_every_recipe_has_a_smoke_run():
    missing = set(available_recipes()) - set(SMOKE)
    assert not missing, f"add a smoke run for {sorted(missing)}"


@pytest.mark.parametrize("name", sorted(SMOKE))
def test_recipe_smoke(name, tmp_path):
    metrics = run_recipe(name, [*SMOKE[name], f"run_dir={tmp_path}", "progress=false"])
    on_disk = json.loads((tmp_path / "metrics.json").read_text())
    assert on_disk["return_mean"] == metrics["return_mean"]
    assert on_disk["n_episodes"] == 15 and on_disk["updates"] > 0
    assert (tmp_path / "config.yaml").exists()


def test_bc_recipe_rejects_unknown_demos_option(tmp_path):
    with pytest.raises(ValueError, match="n_trajectory"):
        run_recipe("bc", ["+demos.n_trajectory=3", f"run_dir={tmp_path}", "progress=false"])
