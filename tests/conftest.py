import os

import pytest
import torch

os.environ.setdefault("WANDB_MODE", "disabled")


@pytest.fixture(autouse=True)
def _one_thread():
    torch.set_num_threads(1)
    yield


ROOT = __import__("pathlib").Path(__file__).resolve().parents[1]


def start_recipe(script: str, run_dir, *overrides: str):
    """``python recipes/<script> run_dir=... overrides`` as a subprocess (no logger, no bar)."""
    import subprocess
    import sys

    args = [sys.executable, str(ROOT / "recipes" / script), f"run_dir={run_dir}", "logger=none", "progress=false",
            *overrides]
    return subprocess.Popen(args, cwd=ROOT, env={**os.environ, "WANDB_MODE": "disabled"},
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def latest_component_state(run_dir, component: str = "actor") -> dict:
    """A component's weights in the run's latest checkpoint, as a flat dict."""
    from tensordict import TensorDict

    latest = sorted((run_dir / "checkpoints").glob("checkpoint-*"))[-1]
    (folder,) = (latest / "components").glob(f"*-{component}")
    return TensorDict.load_memmap(folder / "state").flatten_keys().to_dict()


def kill_and_resume(script: str, tmp_path, *overrides: str):
    """Run the recipe once uninterrupted and once SIGKILLed after its first checkpoint, then
    resumed; returns the two run folders. No deadline: a loaded machine only makes it slower."""
    import signal
    import time

    full, killed = tmp_path / "full", tmp_path / "killed"
    first = start_recipe(script, full, *overrides)
    assert first.wait() == 0, first.stderr.read().decode()[-2000:]
    process = start_recipe(script, killed, *overrides)
    while not list((killed / "checkpoints").glob("checkpoint-*")) and process.poll() is None:
        time.sleep(0.02)
    process.send_signal(signal.SIGKILL)
    process.wait()
    assert not (killed / "metrics.json").exists(), "the run must be killed mid-way"
    resumed = start_recipe(script, killed, *overrides, "resume=true")
    assert resumed.wait() == 0, resumed.stderr.read().decode()[-2000:]
    return full, killed


@pytest.fixture
def killed_and_resumed():
    return kill_and_resume


@pytest.fixture
def recipe_process():
    return start_recipe


@pytest.fixture
def component_state():
    return latest_component_state
