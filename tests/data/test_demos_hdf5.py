"""HDF5 (D4RL-style keys) export and import."""

import h5py
import numpy as np
import pytest
import torch

from ilrl.data import hdf5 as hdf5_module
from ilrl.data.demos import subset_trajectories
from ilrl.data.hdf5 import export_hdf5, import_hdf5
from ilrl.data.validate import DemonstrationError


def test_round_trip_keeps_every_value(tmp_path, doors_demos, doors_env, assert_same):
    path = export_hdf5(doors_demos, tmp_path / "doors.hdf5")
    loaded = import_hdf5(path, env=doors_env)
    assert_same(loaded, doors_demos)
    assert loaded.metadata["env_name"] == "doors"
    assert loaded.metadata["episode_returns"] == doors_demos.metadata["episode_returns"]


def test_file_uses_d4rl_keys(tmp_path, doors_demos):
    td = doors_demos[:]
    with h5py.File(export_hdf5(doors_demos, tmp_path / "doors.hdf5")) as file:
        assert file["observations"].shape == (480, 225) and file["observations"].dtype == np.float32
        assert file["next_observations"].shape == (480, 225)
        assert file["actions"].shape == (480,) and file["actions"].dtype == np.int64
        assert file["rewards"].shape == (480,) and file["rewards"].dtype == np.float32
        assert file["terminals"].dtype == bool and not file["terminals"][()].any()
        np.testing.assert_array_equal(file["timeouts"][()], td["next", "truncated"].flatten().numpy())
        np.testing.assert_array_equal(file["rewards"][()], td["next", "reward"].flatten().numpy())
        np.testing.assert_array_equal(file["infos/episode"][()], td["episode"].numpy())
        np.testing.assert_array_equal(file["infos/next/position"][()], td["next", "position"].numpy())


def _write_d4rl(path, observations, actions, rewards, terminals, timeouts, next_observations):
    with h5py.File(path, "w") as file:
        for name, data in dict(
            observations=observations,
            actions=actions,
            rewards=rewards,
            terminals=terminals,
            timeouts=timeouts,
            next_observations=next_observations,
        ).items():
            file.create_dataset(name, data=data)
        file.create_dataset("metadata/algorithm", data="SAC")  # D4RL extras outside the layout are ignored


def _chained_episodes(lengths, obs_dim=3, dtype=np.float32):
    """D4RL arrays for episodes of the given lengths, each ending on a timeout."""
    observations, next_observations, timeouts = [], [], []
    rng = np.random.default_rng(0)
    for length in lengths:
        states = rng.normal(size=(length + 1, obs_dim)).astype(dtype)
        observations.append(states[:-1])
        next_observations.append(states[1:])
        timeouts.append(np.arange(length) == length - 1)
    n = sum(lengths)
    return dict(
        observations=np.concatenate(observations),
        actions=rng.normal(size=(n, 2)).astype(np.float32),
        rewards=rng.normal(size=n).astype(dtype),
        terminals=np.zeros(n, dtype=bool),
        timeouts=np.concatenate(timeouts),
        next_observations=np.concatenate(next_observations),
    )


def test_d4rl_file_without_episode_ids_gets_them_from_the_flags(tmp_path):
    arrays = _chained_episodes([4, 2, 3])
    _write_d4rl(tmp_path / "d4rl.hdf5", **arrays)
    demos = import_hdf5(tmp_path / "d4rl.hdf5")
    td = demos[:]
    assert td["episode"].tolist() == [0, 0, 0, 0, 1, 1, 2, 2, 2]
    torch.testing.assert_close(td["observation"], torch.from_numpy(arrays["observations"]))
    torch.testing.assert_close(td["action"], torch.from_numpy(arrays["actions"]))
    torch.testing.assert_close(td["next", "reward"], torch.from_numpy(arrays["rewards"]).unsqueeze(-1))
    assert demos.metadata["n_episodes"] == 3


def test_float64_file_is_cast_within_float32_precision(tmp_path, caplog):
    """The cast policy: float64 that float32 holds (rounded to the nearest float32) is cast, logged and recorded."""
    arrays = _chained_episodes([3, 3], dtype=np.float64)
    _write_d4rl(tmp_path / "f64.hdf5", **arrays)
    with caplog.at_level("INFO", logger="ilrl.data"):
        demos = import_hdf5(tmp_path / "f64.hdf5")
    assert demos[:]["observation"].dtype == demos[:]["next", "reward"].dtype == torch.float32
    torch.testing.assert_close(demos[:]["observation"], torch.from_numpy(arrays["observations"]).float())
    assert demos.metadata["cast_on_load"]["next.reward"] == "float64 -> float32, rounded"
    assert "cast from float64 to float32" in caplog.text


def test_float64_beyond_float32_is_an_error_naming_the_option(tmp_path):
    arrays = _chained_episodes([3, 3], dtype=np.float64)
    arrays["rewards"][4] = 1e-46  # non-zero, below float32's smallest subnormal: it would become 0
    _write_d4rl(tmp_path / "f64.hdf5", **arrays)
    with pytest.raises(DemonstrationError, match=r"\('next', 'reward'\) is float64 .* transition 4: 1e-46.*"
                                                 r"float64_to_float32=True"):
        import_hdf5(tmp_path / "f64.hdf5")
    demos = import_hdf5(tmp_path / "f64.hdf5", float64_to_float32=True)
    assert demos[:]["next", "reward"][4].item() == 0.0
    assert demos.metadata["cast_on_load"]["next.reward"] == "float64 -> float32, forced"


def test_missing_dataset_is_named(tmp_path):
    with h5py.File(tmp_path / "partial.hdf5", "w") as file:
        file.create_dataset("observations", data=np.zeros((2, 3), np.float32))
    with pytest.raises(DemonstrationError, match="no dataset 'actions'"):
        import_hdf5(tmp_path / "partial.hdf5")


def test_import_validates(tmp_path):
    arrays = _chained_episodes([3, 3])
    arrays["next_observations"][1] += 1.0
    _write_d4rl(tmp_path / "broken.hdf5", **arrays)
    with pytest.raises(DemonstrationError, match=r"\('next', 'observation'\)\[1\] != 'observation'\[2\]"):
        import_hdf5(tmp_path / "broken.hdf5")


def test_failed_export_leaves_the_old_file_intact(
    tmp_path, monkeypatch, doors_demos, small_demos, assert_same
):
    path = export_hdf5(small_demos, tmp_path / "doors.hdf5")

    def crash(td):
        raise OSError("disk full")

    monkeypatch.setattr(hdf5_module, "infos_as_numpy", crash)
    with pytest.raises(OSError, match="disk full"):
        export_hdf5(doors_demos, path)
    monkeypatch.undo()
    assert_same(import_hdf5(path), small_demos)
    assert [p.name for p in tmp_path.iterdir()] == ["doors.hdf5"]


def test_export_refuses_an_invalid_set(tmp_path, doors_demos):
    with pytest.raises(DemonstrationError, match="does not end with"):
        export_hdf5(subset_trajectories(doors_demos, n_transitions=240), tmp_path / "cut.hdf5")
    assert not (tmp_path / "cut.hdf5").exists()
