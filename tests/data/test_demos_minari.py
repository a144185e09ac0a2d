"""Minari export and import, read through Minari's own episode iterator."""

import sys

import gymnasium as gym
import numpy as np
import pytest
import torch

minari = pytest.importorskip("minari")
from minari.data_collector import EpisodeBuffer  # noqa: E402

from ilrl.data import minari as minari_module  # noqa: E402
from ilrl.data.minari import export_minari, gym_space, import_minari  # noqa: E402
from ilrl.data.validate import DemonstrationError  # noqa: E402


def test_round_trip_keeps_every_value(tmp_path, doors_demos, doors_env, assert_same):
    export_minari(doors_demos, "ilrl/doors-expert-v0", root=tmp_path, env=doors_env)
    loaded = import_minari("ilrl/doors-expert-v0", root=tmp_path, env=doors_env)
    assert_same(loaded, doors_demos)
    assert loaded.metadata["env_name"] == "doors"
    assert loaded.metadata["minari_dataset_id"] == "ilrl/doors-expert-v0"
    assert loaded.metadata["episode_returns"] == doors_demos.metadata["episode_returns"]


def test_minari_sees_the_values_too(tmp_path, doors_demos, doors_env):
    dataset = export_minari(doors_demos, "doors-v0", root=tmp_path, env=doors_env, author="ilrl")
    td = doors_demos[:]
    assert dataset.total_episodes == 15 and dataset.total_steps == 480
    assert dataset.action_space == gym.spaces.Discrete(5)
    assert dataset.observation_space.shape == (225,)
    reopened = minari.MinariDataset(tmp_path / "doors-v0" / "data")
    for episode in reopened.iterate_episodes([0, 14]):
        rows = td[td["episode"] == episode.id]
        assert episode.observations.shape == (33, 225)
        np.testing.assert_array_equal(episode.observations[:-1], rows["observation"].numpy())
        np.testing.assert_array_equal(episode.observations[-1], rows["next", "observation"][-1].numpy())
        np.testing.assert_array_equal(episode.actions, rows["action"].numpy())
        np.testing.assert_array_equal(episode.rewards, rows["next", "reward"].flatten().numpy())
        np.testing.assert_array_equal(episode.truncations, rows["next", "truncated"].flatten().numpy())
        np.testing.assert_array_equal(episode.infos["start_column"], rows["start_column"].numpy())


def test_spaces_from_the_data_without_an_env(tmp_path, small_demos, assert_same):
    dataset = export_minari(small_demos, "no-env-v0", root=tmp_path)
    assert dataset.action_space == gym.spaces.Discrete(5)  # n from the collection metadata
    assert_same(import_minari(dataset), small_demos)


def test_existing_dataset_is_not_overwritten(tmp_path, small_demos, doors_demos, assert_same):
    export_minari(small_demos, "doors-v0", root=tmp_path)
    with pytest.raises(ValueError, match="already exists"):
        export_minari(doors_demos, "doors-v0", root=tmp_path)
    assert_same(import_minari("doors-v0", root=tmp_path), small_demos)


def test_failed_export_removes_what_it_created(tmp_path, monkeypatch, small_demos):
    def crash(metadata):
        assert (tmp_path / "doors-v0" / "data").is_dir()  # Minari has written the episodes by now
        raise OSError("disk full")

    monkeypatch.setattr(minari_module, "metadata_json", crash)
    with pytest.raises(OSError, match="disk full"):
        export_minari(small_demos, "doors-v0", root=tmp_path)
    assert not (tmp_path / "doors-v0").exists()


def test_missing_dataset_is_a_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="no Minari dataset 'absent-v0'"):
        import_minari("absent-v0", root=tmp_path)


def _foreign_dataset(root, monkeypatch, dtype):
    """A dataset laid out as Minari's DataCollector writes it: T + 1 observations and infos per episode."""
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))
    rng = np.random.default_rng(0)
    episodes = []
    for length in (5, 3):
        episodes.append(
            EpisodeBuffer(
                observations=rng.normal(size=(length + 1, 4)).astype(dtype),
                actions=rng.normal(size=(length, 2)).astype(np.float32),
                rewards=rng.normal(size=length).astype(dtype),
                terminations=np.arange(length) == length - 1,
                truncations=np.zeros(length, dtype=bool),
                infos={"tick": np.arange(length + 1)},
            )
        )
    box = gym.spaces.Box(-np.inf, np.inf, shape=(4,), dtype=dtype)
    action_box = gym.spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)
    with pytest.warns(UserWarning):
        minari.create_dataset_from_buffers(
            "foreign-v0", episodes, observation_space=box, action_space=action_box
        )
    return episodes


def test_foreign_dataset_with_reset_infos(tmp_path, monkeypatch):
    episodes = _foreign_dataset(tmp_path, monkeypatch, np.float32)
    td = import_minari("foreign-v0", root=tmp_path)[:]
    assert td["episode"].tolist() == [0] * 5 + [1] * 3
    torch.testing.assert_close(td["observation"][:5], torch.from_numpy(episodes[0].observations[:-1]))
    torch.testing.assert_close(td["next", "observation"][5:], torch.from_numpy(episodes[1].observations[1:]))
    torch.testing.assert_close(td["tick"], torch.tensor([0, 1, 2, 3, 4, 0, 1, 2]))
    torch.testing.assert_close(td["next", "tick"], torch.tensor([1, 2, 3, 4, 5, 1, 2, 3]))
    assert td["next", "terminated"].flatten().tolist() == [False] * 4 + [True] + [False] * 2 + [True]


def test_float64_dataset_is_cast_within_float32_precision(tmp_path, monkeypatch):
    episodes = _foreign_dataset(tmp_path, monkeypatch, np.float64)
    demos = import_minari("foreign-v0", root=tmp_path)
    td = demos[:]
    assert td["observation"].dtype == td["next", "reward"].dtype == torch.float32
    torch.testing.assert_close(td["observation"][:5], torch.from_numpy(episodes[0].observations[:-1]).float())
    assert demos.metadata["cast_on_load"]["observation"] == "float64 -> float32, rounded"


def test_gym_space_from_specs(doors_env):
    observation_space = gym_space(doors_env.observation_spec_unbatched["observation"])
    assert observation_space == gym.spaces.Box(-1.0, 2.0, shape=(225,), dtype=np.float32)
    assert gym_space(doors_env.action_spec_unbatched) == gym.spaces.Discrete(5)


def test_without_minari_the_error_names_the_extra(monkeypatch, small_demos, tmp_path):
    monkeypatch.setitem(sys.modules, "minari", None)
    with pytest.raises(ImportError, match=r"ilrl\[minari\]"):
        export_minari(small_demos, "doors-v0", root=tmp_path)


# --- demos.path: Minari's own DataCollector, local folders, the env's spaces ----------------------
def _collected_pendulum(root, monkeypatch, dataset_id="pendulum/random-v0", episodes=2, steps=20):
    """A dataset made by Minari's DataCollector (as a user would) on Pendulum-v1, seeded random actions."""
    pytest.importorskip("jax", reason="minari.DataCollector needs jax (ilrl[minari])")
    monkeypatch.setenv("MINARI_DATASETS_PATH", str(root))
    env = minari.DataCollector(gym.make("Pendulum-v1", max_episode_steps=steps))
    env.action_space.seed(0)
    for episode in range(episodes):
        env.reset(seed=episode)
        done = False
        while not done:
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            done = terminated or truncated
    env.create_dataset(dataset_id, algorithm_name="random", author="ilrl tests", author_email="none@example.com",
                       code_permalink="https://example.com", description="random Pendulum-v1 actions")
    env.close()
    return dataset_id


def test_data_collector_dataset_through_demos_path(tmp_path, monkeypatch, caplog):
    from ilrl.builders import build_demonstrations

    dataset_id = _collected_pendulum(tmp_path, monkeypatch)
    raw = minari.load_dataset(dataset_id)
    assert next(raw.iterate_episodes()).rewards.dtype == np.float64  # Pendulum's rewards: Python floats
    with caplog.at_level("INFO", logger="ilrl.data"):
        demos = build_demonstrations("gym:Pendulum-v1", {"path": f"minari:{dataset_id}", "n_transitions": None})
    td = demos[:]
    assert len(td) == 40 and td["episode"].unique().tolist() == [0, 1]
    assert td["next", "reward"].dtype == torch.float32 and td["next", "truncated"][[19, 39]].all()
    np.testing.assert_allclose(td["next", "reward"][:20, 0].numpy(), next(raw.iterate_episodes()).rewards,
                               rtol=2.0**-24)
    assert demos.metadata["cast_on_load"] == {"next.reward": "float64 -> float32, rounded"}
    assert demos.metadata["env_name"] == "gym:Pendulum-v1"  # from the dataset's env_spec
    assert "next.reward: rounded" in caplog.text
    # the same dataset as a local folder, and as its data/ folder
    for folder in (tmp_path / dataset_id, tmp_path / dataset_id / "data"):
        again = build_demonstrations("gym:Pendulum-v1", {"path": str(folder), "n_transitions": None})
        assert torch.equal(again[:]["next", "reward"], td["next", "reward"])


def test_data_collector_dataset_for_another_env_is_refused(tmp_path, monkeypatch):
    from ilrl.builders import build_demonstrations

    dataset_id = _collected_pendulum(tmp_path, monkeypatch)
    with pytest.raises(DemonstrationError, match=r"env_name.*'gym:Pendulum-v1'.*gym:InvertedPendulum-v5"):
        build_demonstrations("gym:InvertedPendulum-v5", {"path": f"minari:{dataset_id}"})


def test_missing_minari_id_is_named_and_never_downloaded(tmp_path, monkeypatch):
    from ilrl.builders import build_demonstrations

    monkeypatch.setenv("MINARI_DATASETS_PATH", str(tmp_path))
    with pytest.raises(FileNotFoundError, match=r"no Minari dataset 'absent/none-v0'.*minari download"):
        build_demonstrations("gym:Pendulum-v1", {"path": "minari:absent/none-v0"})


def test_hdf5_file_through_demos_path(tmp_path):
    from ilrl.builders import build_demonstrations
    from ilrl.data import export_hdf5
    from ilrl.experts import expert_demonstrations

    demos = expert_demonstrations("gym:Pendulum-v1", n_trajectories=2)
    path = export_hdf5(demos, tmp_path / "pendulum.h5")
    loaded = build_demonstrations("gym:Pendulum-v1", {"path": str(path), "n_transitions": None})
    assert torch.equal(loaded[:]["action"], demos[:]["action"])
    with pytest.raises(DemonstrationError, match="env_name"):
        build_demonstrations("gym:InvertedPendulum-v5", {"path": str(path)})


def test_export_records_the_env_so_minari_recovers_it(tmp_path, monkeypatch):
    from ilrl.envs import make_env
    from ilrl.experts import expert_demonstrations

    monkeypatch.setenv("MINARI_DATASETS_PATH", str(tmp_path))
    demos = expert_demonstrations("gym:Pendulum-v1", n_trajectories=2)
    export_minari(demos, "pendulum/zoo-expert-v0", env=make_env("gym:Pendulum-v1"))
    dataset = minari.load_dataset("pendulum/zoo-expert-v0")
    recovered = dataset.recover_environment()
    assert recovered.spec.id == "Pendulum-v1"
    truth = gym.make("Pendulum-v1")
    assert dataset.observation_space == truth.observation_space == recovered.observation_space  # bounded
    assert dataset.action_space == truth.action_space
    assert np.isfinite(dataset.observation_space.high).all()
    again = import_minari("pendulum/zoo-expert-v0", env=make_env("gym:Pendulum-v1"))
    assert torch.equal(again[:]["observation"], demos[:]["observation"])
    recovered.close()
    truth.close()
