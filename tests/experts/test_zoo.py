"""The expert zoo: snapshot selection, and a tiny train -> record -> load round trip."""

import json

import pytest
import torch

from ilrl.experts import expert_demonstrations, load_expert, zoo
from ilrl.experts.train import pick_snapshots, train_expert


def test_pick_snapshots_spreads_weaker_policies():
    index = [{"env_steps": 1000 * i, "return_mean": r, "path": f"{i}.pt"}
             for i, r in enumerate([-1500, -1200, -900, -600, -300, -160, -150, -155])]
    best, weaker = pick_snapshots(index, random_return=-1400, n_snapshots=3)
    assert best["return_mean"] == -150
    returns = [row["return_mean"] for row in weaker]
    assert returns == sorted(returns) and len(set(returns)) == 3
    assert all(r <= -1400 + 0.9 * (1250) for r in returns)  # clearly below the best


def test_unknown_env_has_a_clear_error():
    with pytest.raises(KeyError, match="zoo train"):
        load_expert("gym:NoSuchEnv-v0")


def test_tiny_zoo_round_trip(tmp_path, monkeypatch):
    monkeypatch.setattr(zoo, "ZOO_DIR", tmp_path / "zoo")
    meta = train_expert(
        "gym:Pendulum-v1", out_root=tmp_path / "zoo", n_demos=2, n_snapshots=2, run_dir=tmp_path / "run",
        overrides=["total_frames=160", "init_random_frames=40", "eval_every=40", "eval_episodes=1",
                   "eval_num_envs=1", "batch_size=16", "max_episode_steps=20", "progress=false", "logger=none"],
    )
    folder = tmp_path / "zoo" / "gym_Pendulum-v1"
    on_disk = json.loads((folder / "metadata.json").read_text())
    assert on_disk == json.loads(json.dumps(meta))
    assert (folder / "expert.pt").exists() and on_disk["expert"]["env_steps"] > 0
    actor = load_expert("gym:Pendulum-v1")
    assert torch.equal(actor.state_dict()[next(iter(actor.state_dict()))],
                       torch.load(folder / "expert.pt")[next(iter(actor.state_dict()))])
    demos = expert_demonstrations("gym:Pendulum-v1", n_trajectories=1)
    assert demos.metadata["quality"] == "expert" and demos.metadata["n_episodes"] == 1
    for snapshot in on_disk["snapshots"]:
        assert expert_demonstrations("gym:Pendulum-v1", quality=snapshot["name"]).metadata["n_episodes"] == 2
    assert "gym:Pendulum-v1" in zoo.shipped_envs()


def test_reference_returns_for_trained_experts_only():
    from ilrl.experts import reference_returns, zoo_metadata

    meta = zoo_metadata("gym:Pendulum-v1")
    assert reference_returns("gym:Pendulum-v1") == {"expert_return": meta["expert"]["demo_return_mean"],
                                                   "random_return": meta["random_return"]}
    for scripted in ("doors", "goal-chain", "lane"):
        assert reference_returns(scripted) == {}
    assert reference_returns("gym:Ant-v5") == {}  # not in the zoo


def test_the_zoo_figures_are_the_shipped_demonstrations_own_returns():
    # README.md's zoo table reads metadata.json's demo_return_mean: it must be the mean return of
    # the shipped expert trajectories, summed here from their stored rewards
    from ilrl.experts import zoo_metadata

    trained = [env_id for env_id in zoo.shipped_envs() if env_id.startswith(("gym:", "dmc:"))]
    assert {"gym:Hopper-v5", "gym:HalfCheetah-v5", "gym:Walker2d-v5", "dmc:walker-walk"} <= set(trained)
    for env_id in trained:
        rows = expert_demonstrations(env_id)[:]
        episodes = rows["episode"]
        returns = torch.zeros(int(episodes.max()) + 1, dtype=torch.float64).index_add_(
            0, episodes, rows["next", "reward"].reshape(-1).double())
        present = torch.unique(episodes)
        meta = zoo_metadata(env_id)["expert"]
        assert len(present) == expert_demonstrations(env_id).metadata["n_episodes"], env_id
        assert returns[present].mean().item() == pytest.approx(meta["demo_return_mean"], abs=1e-3), env_id


def test_every_shipped_entry_matches_its_manifest():
    for folder in sorted(p for p in zoo.ZOO_DIR.iterdir() if p.is_dir()):
        zoo.verify_files(folder)  # raises on any missing, truncated or corrupted file
        listed = set(json.loads((folder / zoo.MANIFEST).read_text())["files"])
        on_disk = {p.relative_to(folder).as_posix() for p in folder.rglob("*") if p.is_file()} - {zoo.MANIFEST}
        assert listed == on_disk, folder.name


@pytest.fixture
def zoo_copy(tmp_path, monkeypatch):
    """The shipped Pendulum entry, copied where a test may damage it."""
    import shutil

    shutil.copytree(zoo.ZOO_DIR / "gym_Pendulum-v1", tmp_path / "zoo" / "gym_Pendulum-v1")
    monkeypatch.setattr(zoo, "ZOO_DIR", tmp_path / "zoo")
    return tmp_path / "zoo" / "gym_Pendulum-v1"


def test_damaged_zoo_files_give_a_clear_error(zoo_copy):
    load_expert("gym:Pendulum-v1")
    expert_demonstrations("gym:Pendulum-v1", n_trajectories=1)
    weights = (zoo_copy / "expert.pt").read_bytes()
    (zoo_copy / "expert.pt").write_bytes(weights[: len(weights) // 2])
    with pytest.raises(zoo.ZooIntegrityError, match=r"expert.pt is truncated.*zoo train gym:Pendulum-v1"):
        load_expert("gym:Pendulum-v1")
    observations = zoo_copy / "demos" / "expert" / "buffer" / "storage" / "observation.memmap"
    data = bytearray(observations.read_bytes())
    data[100] ^= 0xFF  # same size, one byte changed
    observations.write_bytes(bytes(data))
    with pytest.raises(zoo.ZooIntegrityError, match="observation.memmap is corrupted"):
        expert_demonstrations("gym:Pendulum-v1")
    (zoo_copy / "demos" / "snapshot1" / "metadata.json").unlink()
    with pytest.raises(zoo.ZooIntegrityError, match="metadata.json is missing"):
        expert_demonstrations("gym:Pendulum-v1", quality="snapshot1")
    (zoo_copy / zoo.MANIFEST).unlink()
    with pytest.raises(zoo.ZooIntegrityError, match="no manifest.json"):
        load_expert("gym:Pendulum-v1", quality="snapshot2")


@pytest.mark.parametrize("manifest, named", [
    ([], "must be a JSON object"),
    ({"files": []}, "must be a JSON object"),
    ({}, "must be a JSON object"),
    ({"files": {"expert.pt": "abc"}}, "entry 'expert.pt' must be an object"),
    ({"files": {"expert.pt": {"bytes": "12", "sha256": "0" * 64}}}, "'expert.pt' field 'bytes'"),
    ({"files": {"expert.pt": {"bytes": 12, "sha256": 7}}}, "'expert.pt' field 'sha256'"),
    ("{not json", "not valid JSON"),
])
def test_malformed_manifest_is_a_zoo_integrity_error(zoo_copy, manifest, named):
    text = manifest if isinstance(manifest, str) else json.dumps(manifest)
    (zoo_copy / zoo.MANIFEST).write_text(text)
    for load in (lambda: load_expert("gym:Pendulum-v1"), lambda: expert_demonstrations("gym:Pendulum-v1")):
        with pytest.raises(zoo.ZooIntegrityError, match=named):
            load()


def test_a_file_changed_in_place_is_checked_again(zoo_copy):
    import os

    load_expert("gym:Pendulum-v1")
    expert_demonstrations("gym:Pendulum-v1", n_trajectories=1)
    for path in (zoo_copy / "expert.pt", zoo_copy / "demos" / "expert" / "buffer" / "storage" / "action.memmap"):
        before = path.stat()
        data = bytearray(path.read_bytes())
        data[len(data) // 2] ^= 0x55  # same size; the mtime is set back below
        path.write_bytes(bytes(data))
        os.utime(path, ns=(before.st_atime_ns, before.st_mtime_ns))
    with pytest.raises(zoo.ZooIntegrityError, match="expert.pt is corrupted"):
        load_expert("gym:Pendulum-v1")
    with pytest.raises(zoo.ZooIntegrityError, match="action.memmap is corrupted"):
        expert_demonstrations("gym:Pendulum-v1")
