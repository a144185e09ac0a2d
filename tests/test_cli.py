"""The ``ilrl`` command's argument handling (no training: the zoo's trainer is replaced)."""

import pytest

import ilrl.experts.train as zoo_train
from ilrl.cli import main


@pytest.fixture
def zoo_calls(monkeypatch):
    calls = []

    def fake_train_expert(env_id, **kwargs):
        calls.append((env_id, kwargs))
        return {"expert": {"demo_return_mean": 1.0}, "snapshots": []}

    monkeypatch.setattr(zoo_train, "train_expert", fake_train_expert)
    return calls


@pytest.mark.parametrize("argv", [
    ["zoo", "train", "--n-snapshot-demos", "5", "dmc:cheetah-run", "resume=true", "seed=1"],
    ["zoo", "train", "dmc:cheetah-run", "--n-snapshot-demos", "5", "resume=true", "seed=1"],
    ["zoo", "train", "dmc:cheetah-run", "resume=true", "seed=1", "--n-snapshot-demos", "5"],
])
def test_zoo_options_anywhere(zoo_calls, argv):
    assert main(argv) == 0
    (env_id, kwargs), = zoo_calls
    assert env_id == "dmc:cheetah-run"
    assert kwargs["n_snapshot_demos"] == 5
    assert kwargs["overrides"] == ["resume=true", "seed=1"]


def test_unknown_option_is_an_error(zoo_calls, capsys):
    with pytest.raises(SystemExit):
        main(["zoo", "train", "gym:Hopper-v5", "--bogus"])
    assert "--bogus" in capsys.readouterr().err
    assert not zoo_calls


def test_leftover_without_overrides_is_an_error(capsys):
    with pytest.raises(SystemExit):
        main(["list", "extra=1"])
    assert "extra=1" in capsys.readouterr().err
