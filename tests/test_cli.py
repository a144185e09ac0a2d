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


@pytest.mark.parametrize("overrides, named", [
    (["updates=abc"], "updates: expects an integer, got 'abc'"),
    (["optim.lr=fast"], "optim.lr: expects a number, got 'fast'"),
    (["batch_size=-5"], "batch_size: must be >= 1, got -5"),
    (["seed=1.5"], "seed: expects an integer, got 1.5"),
    (["polcy.encoding=egocentric"], "polcy.encoding: unknown key (did you mean policy.encoding?)"),
    (["+polcy.encoding=egocentric"], "polcy.encoding: unknown key (did you mean policy.encoding?)"),
    (["env=gym:Hoper-v5"], "unknown env id 'gym:Hoper-v5'"),
    (["env=doorz"], "unknown env id 'doorz' (did you mean 'doors'?)"),
    (["demos.path=/no/such/set"], "demos.path: /no/such/set is not a demonstration set"),
    (["updates"], "invalid override"),
])
def test_run_with_a_bad_config_is_one_message_before_anything_is_written(tmp_path, capsys, monkeypatch,
                                                                          overrides, named):
    monkeypatch.delenv("ILRL_TRACEBACK", raising=False)
    run_dir = tmp_path / "run"
    with pytest.raises(SystemExit) as stop:
        main(["run", "bc", f"run_dir={run_dir}", *overrides])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert named in err and "Traceback" not in err and "+polcy" not in err
    assert not run_dir.exists()


def test_unknown_recipe_is_named_with_the_closest(capsys):
    with pytest.raises(SystemExit):
        main(["run", "bcc"])
    assert "unknown recipe 'bcc' (did you mean bc?)" in capsys.readouterr().err


def test_traceback_on_request(monkeypatch):
    from ilrl.config import ConfigError

    monkeypatch.setenv("ILRL_TRACEBACK", "1")
    with pytest.raises(ConfigError, match="updates"):
        main(["run", "bc", "updates=abc"])
