"""Smoke runs of every recipe (tiny budgets): they run end to end and write metrics.json."""

import json
import math

import pytest

from ilrl.recipes import available_recipes, run_recipe

SMOKE = {
    "bc": ["updates=60", "eval_every=30"],
    "ppo": ["total_frames=4096", "frames_per_batch=2048", "num_envs=64", "eval_every=1"],
    "dqn": ["total_frames=2048", "frames_per_batch=256", "init_random_frames=512", "eval_every=4"],
    "sac": ["total_frames=96", "init_random_frames=48", "eval_every=48", "eval_episodes=1", "eval_num_envs=1",
            "max_episode_steps=20", "batch_size=16"],
    "td3": ["total_frames=96", "init_random_frames=48", "eval_every=48", "eval_episodes=1", "eval_num_envs=1",
            "max_episode_steps=20", "batch_size=16"],
    "gail_ppo": ["total_frames=4096", "frames_per_batch=2048", "num_envs=64", "eval_every=1",
                 "discriminator_loss.gradient_penalty=1.0", "bc_warm_start.updates=5"],
    "airl_ppo": ["total_frames=4096", "frames_per_batch=2048", "num_envs=64", "eval_every=1"],
    "dac_sac": ["total_frames=96", "init_random_frames=48", "eval_every=48", "eval_episodes=1", "eval_num_envs=1",
                "batch_size=16", "discriminator_optim.batch_size=16", "demos.n_trajectories=2"],
    "dac_td3": ["total_frames=96", "init_random_frames=48", "eval_every=48", "eval_episodes=1", "eval_num_envs=1",
                "batch_size=16", "discriminator_optim.batch_size=16", "demos.n_trajectories=2"],
    "infogail_ppo": ["total_frames=4096", "frames_per_batch=2048", "num_envs=64", "eval_every=1",
                     "discriminator_loss.loss=wasserstein", "discriminator_loss.gradient_penalty=10",
                     "discriminator_optim.policy_buffer_size=3000", "bc_warm_start.updates=5", "reward.env_coef=0.5"],
    "rilco_ppo": ["total_frames=4096", "frames_per_batch=2048", "eval_every=1", "eval_episodes=1",
                  "eval_num_envs=1", "demos.n_expert_samples=2000"],
    "valuedice": ["updates=60", "eval_every=30", "batch_size=32", "eval_episodes=1", "eval_num_envs=1",
                  "demos.n_trajectories=2"],
    "sqil_sac": ["total_frames=96", "init_random_frames=48", "eval_every=48", "eval_episodes=1", "eval_num_envs=1",
                 "batch_size=16", "demos.n_trajectories=2"],
    "sqil_dqn": ["total_frames=2048", "frames_per_batch=256", "init_random_frames=512", "eval_every=4"],
    "pwil_sac": ["total_frames=96", "init_random_frames=48", "eval_every=48", "eval_episodes=1", "eval_num_envs=1",
                 "batch_size=16", "demos.n_trajectories=2", "max_episode_steps=20"],
    "iq_learn": ["total_frames=2048", "frames_per_batch=256", "init_random_frames=512", "eval_every=4"],
    "iq_learn_sac": ["env=gym:InvertedPendulum-v5", "total_frames=96", "init_random_frames=48", "eval_every=48",
                     "eval_episodes=1", "eval_num_envs=1", "batch_size=16", "demos.n_trajectories=2"],
    "dagger": ["dagger.rounds=1", "dagger.updates_per_round=30", "dagger.frames_per_round=64", "dagger.num_envs=2"],
}


DOORS_RECIPES = {"bc", "dagger", "ppo", "dqn", "gail_ppo", "airl_ppo", "infogail_ppo", "sqil_dqn", "iq_learn"}


# Recipes with smoke tests of their own: output that is not one policy's return, or more to check.
SMOKED_ELSEWHERE = {"sample_complexity": "tests/tabular/test_tabular_recipe.py",
                    "vild_ppo": "tests/recipes/test_vild_recipe.py"}  # its smoke run also checks the noise report


def test_every_recipe_has_a_smoke_run():
    missing = set(available_recipes()) - set(SMOKE) - set(SMOKED_ELSEWHERE)
    assert not missing, f"add a smoke run for {sorted(missing)}"


@pytest.mark.parametrize("name", sorted(SMOKE))
def test_recipe_smoke(name, tmp_path):
    metrics = run_recipe(name, [*SMOKE[name], f"run_dir={tmp_path}", "progress=false"])
    on_disk = json.loads((tmp_path / "metrics.json").read_text())
    assert on_disk["return_mean"] == metrics["return_mean"]
    assert on_disk["n_episodes"] == (15 if name in DOORS_RECIPES else 1) and on_disk["updates"] > 0
    assert (tmp_path / "config.yaml").exists()
    # every curve is logged against env steps collected (BC: demonstration samples seen), which
    # is also a column of its own, beside the wall time and the throughput
    axis = "samples_seen" if name in ("bc", "valuedice") else "env_steps"  # valuedice: offline by default
    scalars = tmp_path / "logs" / "scalars"
    column = [row.split(",") for row in (scalars / "train" / f"{axis}.csv").read_text().split()]
    assert all(float(x) == float(value) for x, value in column)
    evaluations = [row.split(",")[0] for row in (scalars / "eval" / "return_mean.csv").read_text().split()]
    assert float(evaluations[-1]) == on_disk[axis] > 0 and set(evaluations) <= {x for x, _ in column}
    assert all((scalars / "time" / f"{scalar}.csv").exists() for scalar in ("wall_s", "cpu_s", "steps_per_s"))
    if on_disk["normalized_return"] is not None and name not in DOORS_RECIPES:  # the zoo's demonstrations
        # the normalised learning curve too, which the results registry's robust figures read
        assert (scalars / "eval" / "normalized_return.csv").exists()
    if name in ("ppo", "gail_ppo"):  # PPO's statistics are logged; a categorical policy has no scale
        train_curves = tmp_path / "logs" / "scalars" / "train"
        assert (train_curves / "ppo_kl_approx.csv").exists() and not (train_curves / "policy_scale_mean.csv").exists()
    if name == "airl_ppo":
        assert (tmp_path / "airl_reward.pt").exists()
    if name == "infogail_ppo":
        assert len(on_disk["return_per_code"]) == 3 and 0 <= on_disk["modes_recovered"] <= 3
        assert (tmp_path / "modes" / "code2.png").exists()


def test_iq_learn_sac_offline_reads_expert_data_only(tmp_path):
    """online=false: no env stepped but the evaluation's, the axis is the expert samples read;
    loss.value=online is refused there, naming the field."""
    metrics = run_recipe("iq_learn_sac", ["env=gym:InvertedPendulum-v5", "online=false", "loss.value=expert",
                                          "updates=40", "eval_every=20", "batch_size=16", "eval_episodes=1",
                                          "eval_num_envs=1", "demos.n_trajectories=2", f"run_dir={tmp_path}",
                                          "progress=false"])
    assert metrics["env_steps"] == 0 and metrics["updates"] == 40 and metrics["samples_seen"] == 40 * 16
    with pytest.raises(Exception, match="loss.value"):
        run_recipe("iq_learn_sac", ["online=false", "loss.value=online", f"run_dir={tmp_path / 'bad'}"])


def test_iq_learn_sac_with_absorbing_states(tmp_path):
    """absorbing=true: the replay buffer stores OffPolicySetup.store's transitions (an absorbing
    self-loop after each termination, tested in tests/imitation) and the run completes."""
    metrics = run_recipe("iq_learn_sac", [*SMOKE["iq_learn_sac"], "absorbing=true", f"run_dir={tmp_path}",
                                          "progress=false"])
    assert metrics["env_steps"] == 96 and metrics["updates"] > 0


def test_bc_recipe_rejects_unknown_demos_option(tmp_path):
    with pytest.raises(ValueError, match="n_trajectory"):
        run_recipe("bc", ["+demos.n_trajectory=3", f"run_dir={tmp_path}", "progress=false"])


def test_bc_on_a_gym_env_from_saved_demonstrations(tmp_path):
    """Any make_env id works given demonstrations (here: a random Pendulum policy's)."""
    from ilrl.data import collect_demonstrations, save_demonstrations
    from ilrl.envs import make_env
    from ilrl.evaluation import UniformRandomPolicy

    env = make_env("gym:Pendulum-v1", num_envs=2, seed=0, max_episode_steps=50)
    demos = collect_demonstrations(env, UniformRandomPolicy(env.action_spec_unbatched), 4, env_name="gym:Pendulum-v1")
    path = save_demonstrations(demos, tmp_path / "demos")
    metrics = run_recipe("bc", ["env=gym:Pendulum-v1", f"demos.path={path}", "demos.n_transitions=null",
                                "normalize=true", "updates=40", "eval_every=20", "eval_episodes=2",
                                "eval_num_envs=2", f"run_dir={tmp_path / 'run'}", "progress=false"])
    assert metrics["n_episodes"] == 2 and metrics["n_demo_transitions"] == 4 * 50
    assert metrics["normalized_return"] is None  # no expert return known for a user's own demonstrations


def test_gail_on_a_zoo_env_reports_the_normalized_return(tmp_path):
    """With the zoo's demonstrations, metrics.json carries the zoo's expert and random returns."""
    from ilrl.experts import reference_returns

    metrics = run_recipe("gail_ppo", ["env=gym:Pendulum-v1", "demos.n_transitions=null", "demos.n_trajectories=2",
                                      "normalize=true", "num_envs=4", "frames_per_batch=400", "total_frames=400",
                                      "eval_every=1", "eval_episodes=2", "eval_num_envs=2",
                                      f"run_dir={tmp_path}", "progress=false"])
    reference = reference_returns("gym:Pendulum-v1")
    assert metrics["expert_return"] == reference["expert_return"] and metrics["random_return"] == reference["random_return"]
    expected = (metrics["return_mean"] - reference["random_return"]) / (reference["expert_return"] - reference["random_return"])
    assert metrics["normalized_return"] == pytest.approx(expected)


def test_gail_with_the_compiled_ppo_update(tmp_path):
    """ppo.compile reaches PPOUpdater (on an env with [-1, 1] actions: the direct path, which it
    compiles, reproduces the unit tanh-Gaussian)."""
    metrics = run_recipe("gail_ppo", ["env=gym:Hopper-v5", "demos.n_transitions=null", "demos.n_trajectories=2",
                                      "num_envs=4", "frames_per_batch=256", "total_frames=512", "ppo.minibatch_size=64",
                                      "ppo.compile=true",
                                      "eval_every=1", "eval_episodes=2", "eval_num_envs=2",
                                      f"run_dir={tmp_path}", "progress=false"])
    assert metrics["env_steps"] == 512 and math.isfinite(metrics["return_mean"])


def test_bc_with_the_compiled_update(tmp_path):
    """compile=true reaches the BC recipe's update; the run learns as the eager one does (Doors)."""
    common = ["updates=300", "eval_every=300", "batch_size=64", "progress=false"]
    compiled = run_recipe("bc", [*common, "compile=true", f"run_dir={tmp_path / 'compiled'}"])
    eager = run_recipe("bc", [*common, f"run_dir={tmp_path / 'eager'}"])
    assert compiled["updates"] == 300
    assert compiled["return_mean"] == pytest.approx(eager["return_mean"], abs=1.0)


def test_a_script_reads_its_own_yaml_beside_the_folder_config():
    """recipes/sqil: sqil_sac.py reads config.yaml (MuJoCo), sqil_dqn.py its own sqil_dqn.yaml (Doors),
    for ilrl run's checks as for the recipe's own run."""
    from ilrl.cli import compose_checked
    from ilrl.config import ConfigError
    from ilrl.recipes import compose_config, recipe_config

    recipes = available_recipes()
    assert recipe_config(recipes["sqil_dqn"]).name == "sqil_dqn.yaml"
    assert recipe_config(recipes["sqil_sac"]).name == "config.yaml"
    assert compose_config("sqil_dqn")["env"] == "doors" and compose_config("sqil_sac")["env"].startswith("gym:")
    with pytest.raises(ConfigError, match="did you mean dqn.lr"):
        compose_checked("sqil_dqn", ["dqn.lrr=1"])
