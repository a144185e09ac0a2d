import os

import pytest
import torch

os.environ.setdefault("WANDB_MODE", "disabled")
# The recipes' compile=auto runs eager steps in the tests (and in the recipes they start): each
# compilation costs 10-60 s; the tests that compile ask for it with compile=true.
os.environ.setdefault("ILRL_COMPILE", "0")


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


@pytest.fixture
def steps_env():
    """A TorchRL env class for evaluation tests: episodes of unequal length across the batch."""
    from tensordict import TensorDict
    from torchrl.data import Bounded, Composite, Unbounded
    from torchrl.envs import EnvBase

    class StepsEnv(EnvBase):
        """Env ``i`` of the batch ends its episodes after ``lengths[i]`` steps, reward 1 per step (so an
        episode's return is its length): episodes of unequal length across the batch."""

        def __init__(self, lengths):
            super().__init__(batch_size=[len(lengths)])
            self.lengths = torch.tensor(lengths)
            n = len(lengths)
            self.observation_spec = Composite(observation=Unbounded((n, 1)), shape=(n,))
            self.action_spec = Bounded(-1.0, 1.0, (n, 1))
            self.reward_spec = Unbounded((n, 1))
            self.t = torch.zeros(n, dtype=torch.int64)

        def _reset(self, td):
            mask = td.get("_reset").reshape(-1) if td is not None and "_reset" in td.keys() else torch.ones(len(self.t), dtype=torch.bool)
            self.t[mask] = 0
            done = torch.zeros(len(self.t), 1, dtype=torch.bool)
            return TensorDict({"observation": self.t.float().unsqueeze(-1), "done": done, "terminated": done.clone(),
                               "truncated": done.clone()}, self.batch_size)

        def _step(self, td):
            self.t += 1
            done = (self.t >= self.lengths).unsqueeze(-1)
            return TensorDict({"observation": self.t.float().unsqueeze(-1), "reward": torch.ones(len(self.t), 1),
                               "done": done, "terminated": done.clone(), "truncated": torch.zeros_like(done)},
                              self.batch_size)

        def _set_seed(self, seed):
            return seed

    return StepsEnv
