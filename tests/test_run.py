"""Run machinery: metrics.json, NaN stop, and kill-and-resume to the same weights."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch
from tensordict import TensorDict
from torchrl.checkpoint import Checkpoint

from ilrl.run import NonFiniteLossError, Run, check_finite

ROOT = Path(__file__).resolve().parents[1]
BC = ROOT / "recipes" / "bc" / "bc.py"


def test_check_finite_names_the_term():
    check_finite(TensorDict({"loss_a": torch.tensor(1.0)}, []))
    with pytest.raises(NonFiniteLossError, match="loss_b"):
        check_finite(TensorDict({"loss_a": torch.tensor(1.0), "loss_b": torch.tensor(float("nan"))}, []), step=3)


def test_run_writes_config_metrics_and_plot(tmp_path):
    run = Run({"seed": 1, "run_dir": str(tmp_path / "r"), "env": "doors", "progress": False}, algo="toy")
    weight = torch.nn.Parameter(torch.zeros(1))
    run.register(weight=torch.nn.ParameterList([weight]))
    for step in run.steps(5):
        run.log({"loss/x": float(step), "eval/return_mean": 2.0 * step}, step)
    metrics = run.finish({"return_mean": 1.0, "return_std": 0.0, "n_episodes": 1})
    on_disk = json.loads((tmp_path / "r" / "metrics.json").read_text())
    for key in ("return_mean", "return_std", "n_episodes", "env_steps", "updates", "wall_time_s", "seed", "config"):
        assert key in on_disk
    assert on_disk == json.loads(json.dumps(metrics))
    assert (tmp_path / "r" / "config.yaml").exists() and (tmp_path / "r" / "learning_curve.png").exists()


def _final_actor_state(run_dir: Path) -> dict:
    latest = sorted((run_dir / "checkpoints").glob("checkpoint-*"))[-1]
    actor_dir = latest / "components" / "0000-actor"
    from tensordict import TensorDict as TD

    return TD.load_memmap(actor_dir / "state").to_dict()


def _bc(run_dir: Path, *extra: str, updates: int = 1500, checkpoint_every: int = 100) -> subprocess.Popen:
    args = [sys.executable, str(BC), f"run_dir={run_dir}", f"updates={updates}", f"checkpoint_every={checkpoint_every}",
            "eval_every=100000", "logger=none", "progress=false", *extra]
    return subprocess.Popen(args, cwd=ROOT, env={**os.environ, "WANDB_MODE": "disabled"},
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def test_killed_run_resumes_to_the_same_weights(tmp_path):
    full, killed = tmp_path / "full", tmp_path / "killed"
    assert _bc(full).wait(timeout=300) == 0
    process = _bc(killed)
    deadline = time.time() + 120
    while not list((killed / "checkpoints").glob("checkpoint-*")) and time.time() < deadline:
        time.sleep(0.05)
    process.send_signal(signal.SIGKILL)
    process.wait(timeout=60)
    steps_done = sorted((killed / "checkpoints").glob("checkpoint-*"))
    assert steps_done and not (killed / "metrics.json").exists(), "the run must be killed mid-way"
    assert _bc(killed, "resume=true").wait(timeout=300) == 0
    a, b = _final_actor_state(full), _final_actor_state(killed)
    flat_a, flat_b = TensorDict(a, []).flatten_keys(), TensorDict(b, []).flatten_keys()
    assert set(flat_a.keys()) == set(flat_b.keys())
    for key in flat_a.keys():
        torch.testing.assert_close(flat_a[key], flat_b[key], rtol=0, atol=0)
    metrics_a = json.loads((full / "metrics.json").read_text())
    metrics_b = json.loads((killed / "metrics.json").read_text())
    assert metrics_a["returns"] == metrics_b["returns"] and metrics_b["updates"] == 1500


def test_sigterm_checkpoints_and_exits_130(tmp_path):
    run_dir = tmp_path / "term"
    process = _bc(run_dir, updates=100_000, checkpoint_every=1_000_000)
    deadline = time.time() + 120
    while not (run_dir / "config.yaml").exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(2.0)
    process.send_signal(signal.SIGTERM)
    assert process.wait(timeout=60) == 130, process.stderr.read().decode()[-2000:]
    checkpoints = sorted((run_dir / "checkpoints").glob("checkpoint-*"))
    assert len(checkpoints) == 1
    step = Checkpoint.manifest(checkpoints[0])["metadata"]["step"]
    assert 0 < step < 100_000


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
