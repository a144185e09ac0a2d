"""Run machinery: metrics.json, NaN stop, and kill-and-resume to the same weights."""

import json
import signal
import time

import pytest
import torch
from tensordict import TensorDict
from torchrl.checkpoint import Checkpoint

from ilrl.run import NonFiniteLossError, Run, check_finite


def test_check_finite_names_the_term():
    check_finite(TensorDict({"loss_a": torch.tensor(1.0)}, []))
    with pytest.raises(NonFiniteLossError, match="loss_b"):
        check_finite(TensorDict({"loss_a": torch.tensor(1.0), "loss_b": torch.tensor(float("nan"))}, []), step=3)
    with pytest.raises(NonFiniteLossError, match="loss_c is inf"):  # a per-sample (unreduced) term
        check_finite(TensorDict({"loss_c": torch.tensor([1.0, float("inf")])}, []))


def test_run_writes_config_metrics_and_plot(tmp_path):
    run = Run({"seed": 1, "run_dir": str(tmp_path / "r"), "env": "doors", "progress": False}, algo="toy")
    weight = torch.nn.Parameter(torch.zeros(1))
    run.register(weight=torch.nn.ParameterList([weight]))
    for step in run.steps(5):
        run.log({"loss/x": float(step), "eval/return_mean": 2.0 * step}, step)
    metrics = run.finish({"return_mean": 1.0, "return_std": 0.0, "n_episodes": 1})
    on_disk = json.loads((tmp_path / "r" / "metrics.json").read_text())
    for key in ("return_mean", "return_std", "n_episodes", "env_steps", "updates", "wall_time_s", "cpu_time_s", "seed", "config"):
        assert key in on_disk
    assert on_disk == json.loads(json.dumps(metrics))
    assert (tmp_path / "r" / "config.yaml").exists() and (tmp_path / "r" / "learning_curve.png").exists()


def test_killed_run_resumes_to_the_same_weights(tmp_path, killed_and_resumed, component_state):
    full, killed = killed_and_resumed("bc/bc.py", tmp_path, "updates=1500", "checkpoint_every=100",
                                      "eval_every=100000")
    a, b = component_state(full), component_state(killed)
    assert set(a) == set(b)
    for key in a:
        torch.testing.assert_close(a[key], b[key], rtol=0, atol=0)
    metrics_a = json.loads((full / "metrics.json").read_text())
    metrics_b = json.loads((killed / "metrics.json").read_text())
    assert metrics_a["returns"] == metrics_b["returns"] and metrics_b["updates"] == 1500


def test_sigterm_checkpoints_and_exits_130(tmp_path, recipe_process):
    # No clock: the signal is sent once the loop has written its first periodic checkpoint (so the
    # handler is in place however slow the start), and the waits have no deadline a loaded
    # machine could miss; a stuck process fails the test run's own timeout, not a guess here.
    run_dir = tmp_path / "term"
    process = recipe_process("bc/bc.py", run_dir, "updates=100000", "checkpoint_every=200", "eval_every=100000")
    while not list((run_dir / "checkpoints").glob("checkpoint-*")) and process.poll() is None:
        time.sleep(0.05)
    assert process.poll() is None, process.stderr.read().decode()[-2000:]
    process.send_signal(signal.SIGTERM)
    assert process.wait() == 130, process.stderr.read().decode()[-2000:]
    steps = sorted(Checkpoint.manifest(path)["metadata"]["step"] for path in (run_dir / "checkpoints").glob("checkpoint-*"))
    assert not (run_dir / "metrics.json").exists()
    # the periodic checkpoints, then the one written on SIGTERM at the end of the step it arrived in
    assert all(step % 200 == 0 for step in steps[:-1]) and 200 < steps[-1] < 100_000


def test_wandb_logger_offline_by_config(tmp_path, monkeypatch):
    monkeypatch.setenv("WANDB_MODE", "disabled")
    run = Run({"seed": 0, "run_dir": str(tmp_path / "w"), "env": "doors", "progress": False, "logger": "wandb"},
              algo="toy")
    for step in run.steps(2):
        run.log({"loss/x": 1.0}, step)
    run.finish({"return_mean": 0.0, "return_std": 0.0, "n_episodes": 1})
    assert (tmp_path / "w" / "metrics.json").exists()


def test_bad_logger_is_a_clear_error(tmp_path):
    with pytest.raises(ValueError, match="logger"):
        Run({"run_dir": str(tmp_path), "logger": "tensorbored"}, algo="toy")


def test_will_resume_only_with_a_checkpoint(tmp_path):
    config = {"seed": 0, "run_dir": str(tmp_path / "r"), "progress": False, "resume": True, "logger": "none"}
    run = Run(config, algo="toy")
    assert not run.will_resume()  # resume=true on a fresh folder starts from scratch, set-up included
    run.register(weight=torch.nn.ParameterList([torch.nn.Parameter(torch.zeros(1))]))
    for _ in run.steps(2):
        pass
    assert Run(config, algo="toy").will_resume()
    assert not Run({**config, "resume": False}, algo="toy").will_resume()


def test_resumed_run_counts_the_time_before_its_checkpoint(tmp_path):
    config = {"seed": 0, "run_dir": str(tmp_path / "r"), "progress": False, "resume": True, "logger": "none"}
    run = Run(config, algo="toy")
    run.register(weight=torch.nn.ParameterList([torch.nn.Parameter(torch.zeros(1))]))
    for _ in run.steps(2):
        sum(i * i for i in range(20000))  # some CPU time to count
    saved = Checkpoint.manifest(run.rotation.latest())["metadata"]
    assert saved["cpu_time_s"] > 0 and saved["wall_time_s"] > 0
    resumed = Run(config, algo="toy")
    resumed.register(weight=torch.nn.ParameterList([torch.nn.Parameter(torch.zeros(1))]))
    assert resumed.restore() == 2
    assert resumed.cpu_time() >= saved["cpu_time_s"] and resumed.wall_time() >= saved["wall_time_s"]
