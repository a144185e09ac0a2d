"""Collection, save/load (memmap) round trips, atomic saves and subsets."""

import json
import os

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import LazyMemmapStorage, TensorDictReplayBuffer
from torchrl.envs import GymEnv

from ilrl.data import demos as demos_module
from ilrl.data import storage as storage_module
from ilrl.data.demos import (
    collect_demonstrations,
    load_demonstrations,
    save_demonstrations,
    subset_trajectories,
)
from ilrl.data.validate import DemonstrationError, validate_demonstrations
from ilrl.envs import DoorsEnv
from ilrl.envs.doors import HORIZON
from ilrl.experts import DoorsExpert


def test_doors_expert_collection_matches_source_001(doors_demos, doors_env):
    td = doors_demos[:]
    assert len(doors_demos) == 480
    assert isinstance(doors_demos.storage, LazyMemmapStorage)
    assert doors_demos.storage.max_size == 480
    assert doors_demos.metadata["n_episodes"] == 15
    assert doors_demos.metadata["n_transitions"] == 480
    returns = torch.tensor(doors_demos.metadata["episode_returns"])
    assert returns.mean().item() == pytest.approx(16.33, abs=5e-3)
    per_episode = torch.zeros(15).index_add_(0, td["episode"], td["next", "reward"].flatten())
    torch.testing.assert_close(per_episode, returns)
    # episode i starts at column i, lasts the full horizon and ends truncated, not terminated
    torch.testing.assert_close(td["episode"], torch.arange(15).repeat_interleave(HORIZON))
    torch.testing.assert_close(td["start_column"], torch.arange(15).repeat_interleave(HORIZON))
    first_steps = td[::HORIZON]
    torch.testing.assert_close(
        first_steps["position"], torch.stack([torch.full((15,), 14), torch.arange(15)], -1)
    )
    assert td["next", "truncated"].flatten().nonzero().flatten().tolist() == list(
        range(HORIZON - 1, 480, HORIZON)
    )
    assert not td["next", "terminated"].any()
    validate_demonstrations(doors_demos, doors_env)


def test_collection_keeps_env_keys_and_drops_root_flags(doors_demos):
    td = doors_demos[:]
    for key in [
        "observation",
        "action",
        "episode",
        "position",
        "start_column",
        "step_count",
        ("next", "position"),
    ]:
        assert key in td.keys(include_nested=True)
    for key in ["done", "terminated", "truncated"]:
        assert key not in td.keys()
    assert doors_demos.metadata["observation_shape"] == [225]
    assert doors_demos.metadata["observation_dtype"] == "float32"
    assert doors_demos.metadata["action_shape"] == []
    assert doors_demos.metadata["action_dtype"] == "int64"
    assert doors_demos.metadata["action_n"] == 5
    assert doors_demos.metadata["env_name"] == "doors"


def test_more_episodes_than_envs_runs_rounds_in_env_order():
    start = TensorDict({"start_column": torch.tensor([3, 5, 7, 9])}, [4])
    demos = collect_demonstrations(DoorsEnv(batch_size=4), DoorsExpert(), 6, reset_tensordict=start)
    td = demos[:]
    assert len(demos) == 6 * HORIZON
    assert td["episode"].unique().tolist() == list(range(6))
    starts = [int(td["start_column"][td["episode"] == i][0]) for i in range(6)]
    assert starts == [3, 5, 7, 9, 3, 5]


def test_user_metadata_and_policy_internal_keys():
    expert = DoorsExpert()

    def policy_with_logits(td):
        expert(td)
        return td.set("logits", torch.zeros(*td.shape, 5))

    demos = collect_demonstrations(DoorsEnv(batch_size=2), policy_with_logits, 2, metadata={"noise": 0.25})
    assert "logits" not in demos[:].keys()
    assert demos.metadata["noise"] == 0.25


def test_unbatched_env_with_variable_length_episodes():
    env = GymEnv("CartPole-v1")
    env.set_seed(0)
    demos = collect_demonstrations(env, lambda td: td.set("action", env.action_spec.rand()), 3)
    validate_demonstrations(demos, env)
    td = demos[:]
    assert td["episode"].unique().tolist() == [0, 1, 2]
    assert int(td["next", "done"].sum()) == 3
    assert demos.metadata["action_n"] == 2


def test_episode_longer_than_max_steps_is_an_error():
    with pytest.raises(RuntimeError, match="max_steps=10"):
        collect_demonstrations(DoorsEnv(batch_size=2), DoorsExpert(), 2, max_steps=10)


def test_save_load_round_trip_keeps_every_value(tmp_path, doors_demos, doors_env, assert_same):
    path = save_demonstrations(doors_demos, tmp_path / "doors", metadata={"noise": 0.0})
    loaded = load_demonstrations(path, env=doors_env)
    assert_same(loaded, doors_demos)
    assert isinstance(loaded, TensorDictReplayBuffer)
    assert isinstance(loaded.storage, LazyMemmapStorage) and loaded.storage.max_size == 480
    assert loaded.metadata["noise"] == 0.0
    assert loaded.metadata["episode_returns"] == doors_demos.metadata["episode_returns"]
    assert loaded.sample(8)["observation"].shape == (8, 225)


def test_loaded_buffer_does_not_depend_on_the_files(tmp_path, small_demos, assert_same):
    path = save_demonstrations(small_demos, tmp_path / "set")
    loaded = load_demonstrations(path)
    save_demonstrations(subset_trajectories(small_demos, n_trajectories=1), path)
    assert_same(loaded, small_demos)
    assert len(load_demonstrations(path)) == HORIZON


def test_a_tensordict_can_be_saved_too(tmp_path, small_demos, assert_same):
    path = save_demonstrations(small_demos[:], tmp_path / "from_td")
    assert_same(load_demonstrations(path), small_demos)


def test_load_with_n_trajectories(tmp_path, doors_demos, assert_same):
    path = save_demonstrations(doors_demos, tmp_path / "doors")
    loaded = load_demonstrations(path, n_trajectories=3)
    assert loaded.metadata["n_episodes"] == 3
    assert_same(loaded, doors_demos[: 3 * HORIZON])


def test_failed_save_leaves_the_old_set_intact(tmp_path, monkeypatch, doors_demos, small_demos, assert_same):
    path = save_demonstrations(small_demos, tmp_path / "doors")

    real_write = storage_module._write
    written = []

    def write_then_crash(target, data):
        if written:
            raise OSError("disk full")
        written.append(target)
        return real_write(target, data[: len(data) // 2])  # one half-written file, then the crash

    monkeypatch.setattr(storage_module, "_write", write_then_crash)
    with pytest.raises(OSError, match="disk full"):
        save_demonstrations(doors_demos, path)
    monkeypatch.undo()
    assert_same(load_demonstrations(path), small_demos)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["doors"]


def test_failed_swap_restores_the_old_set(tmp_path, monkeypatch, doors_demos, small_demos, assert_same):
    path = save_demonstrations(small_demos, tmp_path / "doors")
    real_replace = os.replace

    def replace_failing_on_the_new_set(source, target):
        if str(source).endswith(".tmp"):
            raise OSError("interrupted")
        real_replace(source, target)

    monkeypatch.setattr(demos_module.os, "replace", replace_failing_on_the_new_set)
    with pytest.raises(OSError, match="interrupted"):
        save_demonstrations(doors_demos, path)
    monkeypatch.undo()
    assert_same(load_demonstrations(path), small_demos)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["doors"]


def test_load_rejects_a_folder_that_is_not_a_set(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(DemonstrationError, match="metadata.json"):
        load_demonstrations(tmp_path / "empty")


def test_load_rejects_metadata_that_disagrees_with_the_buffer(tmp_path, small_demos, rewrite_in_set):
    path = save_demonstrations(small_demos, tmp_path / "set")
    metadata = json.loads((path / "metadata.json").read_text())
    rewrite_in_set(path, "metadata.json", json.dumps({**metadata, "n_transitions": 0}).encode())
    with pytest.raises(DemonstrationError, match="n_transitions"):
        load_demonstrations(path)


def test_load_validates_against_the_env(tmp_path, small_demos):
    path = save_demonstrations(small_demos, tmp_path / "set")
    wrong_env = GymEnv("CartPole-v1")
    with pytest.raises(DemonstrationError, match="'observation' has shape"):
        load_demonstrations(path, env=wrong_env)


def test_subset_gives_source_001s_first_240_pairs(doors_demos, assert_same):
    low_data = subset_trajectories(doors_demos, n_transitions=240)
    assert isinstance(low_data, TensorDictReplayBuffer) and len(low_data) == 240
    assert_same(low_data, doors_demos[:240])
    columns = low_data[:]["start_column"]
    assert columns.unique().tolist() == list(range(8))
    assert int((columns == 7).sum()) == 16  # half of column 7's 32 steps
    assert low_data.metadata["subset"] == {"n_trajectories": None, "n_transitions": 240}
    # a TensorDict in, a TensorDict out
    assert_same(subset_trajectories(doors_demos[:], n_transitions=240), doors_demos[:240])


def test_auto_transitions_cut_only_doors_zoo_set(tmp_path, small_demos, assert_same):
    from ilrl.builders import build_demonstrations
    from ilrl.experts import expert_demonstrations

    assert len(build_demonstrations("doors", {"n_transitions": "auto"})) == 240
    assert len(build_demonstrations("doors", {"n_transitions": None})) == len(expert_demonstrations("doors"))
    # another env's zoo set, and a set of the user's (even on Doors), are used whole
    pendulum = build_demonstrations("gym:Pendulum-v1", {"n_transitions": "auto", "n_trajectories": 2})
    assert len(pendulum) == len(expert_demonstrations("gym:Pendulum-v1", 2))
    path = tmp_path / "mine"
    save_demonstrations(small_demos, path)
    assert_same(build_demonstrations("doors", {"path": str(path), "n_transitions": "auto"}), small_demos)


def test_subset_takes_the_first_trajectories_by_id_not_by_position(small_demos):
    td = small_demos[:].exclude("index")
    reordered = torch.cat([td[HORIZON:], td[:HORIZON]])  # episode 1 stored first
    first = subset_trajectories(reordered, n_trajectories=1)
    assert first["episode"].unique().tolist() == [0]
    torch.testing.assert_close(first["observation"], td[:HORIZON]["observation"])


def test_subset_beyond_the_set_is_an_error(doors_demos):
    with pytest.raises(DemonstrationError, match="n_trajectories=16"):
        subset_trajectories(doors_demos, n_trajectories=16)
    with pytest.raises(DemonstrationError, match="n_transitions=481"):
        subset_trajectories(doors_demos, n_transitions=481)


def test_a_transition_cut_set_cannot_be_saved(tmp_path, doors_demos):
    with pytest.raises(DemonstrationError, match="does not end with"):
        save_demonstrations(subset_trajectories(doors_demos, n_transitions=240), tmp_path / "cut")
    assert not (tmp_path / "cut").exists()


def test_saved_set_stores_next_observations_only_at_episode_ends(tmp_path, doors_demos, assert_same):
    path = save_demonstrations(doors_demos, tmp_path / "set")
    metadata = json.loads((path / "metadata.json").read_text())
    assert metadata["format_version"] == 3
    assert metadata["n_stored_next_observations"] == 15  # one per episode
    assert not list((path / "transitions").rglob("next/observation*"))
    assert (path / "next_observations" / "observation.bin").stat().st_size == 15 * 225 * 4
    assert_same(load_demonstrations(path), doors_demos)


def test_round_trip_with_early_terminations_is_bitwise(tmp_path, assert_same):
    from ilrl.envs import make_env
    from ilrl.experts.zoo import load_expert

    demos = collect_demonstrations(make_env("goal-chain", num_envs=3), load_expert("goal-chain"), 4)
    assert demos[:].get(("next", "terminated")).any()
    assert_same(load_demonstrations(save_demonstrations(demos, tmp_path / "chain")), demos)


def test_version_1_sets_still_load(tmp_path, small_demos, assert_same):
    path = tmp_path / "v1"
    path.mkdir()
    small_demos.dumps(path / "buffer")  # version 1: the whole TED buffer, next observations included
    metadata = {**small_demos.metadata, "format": "ilrl-demonstrations", "format_version": 1}
    (path / "metadata.json").write_text(json.dumps(metadata))
    assert_same(load_demonstrations(path), small_demos)


@pytest.mark.parametrize("change, message", [
    ({"format_version": 7}, "format_version 7"),
    ({"n_stored_next_observations": 0}, "n_stored_next_observations"),
])
def test_load_rejects_a_bad_format_field(tmp_path, small_demos, change, message, rewrite_in_set):
    path = save_demonstrations(small_demos, tmp_path / "set")
    metadata = json.loads((path / "metadata.json").read_text())
    rewrite_in_set(path, "metadata.json", json.dumps({**metadata, **change}).encode())
    with pytest.raises(DemonstrationError, match=message):
        load_demonstrations(path)


def test_int64_fields_are_narrowed_only_when_lossless(tmp_path, small_demos, assert_same):
    td = small_demos[:].exclude("index")
    td.set("episode", td.get("episode") + 2**40)  # ids that do not fit in int32 stay int64
    path = save_demonstrations(td, tmp_path / "set")
    narrowed = json.loads((path / "metadata.json").read_text())["int64_stored_as_int32"]
    assert "episode" not in narrowed and "step_count" in narrowed
    loaded = load_demonstrations(path)
    assert loaded[:].get("step_count").dtype == torch.int64
    assert_same(loaded, td)
