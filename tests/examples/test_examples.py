"""The examples in ``examples/`` run as a user runs them (a subprocess from the repository root),
each on a short budget; the full budgets, which must reach the expert, are marked slow."""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def run_example(name: str, *args: str) -> str:
    env = {**os.environ, "WANDB_MODE": "disabled"}
    done = subprocess.run([sys.executable, str(ROOT / "examples" / name), *args], cwd=ROOT, env=env,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout


def normalised(output: str, pattern: str) -> float:
    found = re.findall(pattern, output)
    assert found, output[-2000:]
    return float(found[-1])


def test_dac_from_parts_runs():
    output = run_example("dac_from_parts.py", "--steps", "300", "--eval-every", "300")
    assert "best normalised return" in output


def test_bc_own_actor_runs():
    output = run_example("bc_own_actor.py", "--updates", "100")
    assert -1.0 < normalised(output, r"normalised (-?[\d.]+)") < 2.0


def test_gail_ppo_one_page_runs():
    output = run_example("gail_ppo_one_page.py", "--frames", "2048")
    assert "env steps 2048" in output


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_dac_from_parts_reaches_the_expert(seed):
    output = run_example("dac_from_parts.py", "--seed", str(seed))
    assert normalised(output, r"best normalised return (-?[\d.]+)") >= 0.9


@pytest.mark.slow
def test_bc_own_actor_reaches_the_expert():
    output = run_example("bc_own_actor.py")
    assert normalised(output, r"normalised (-?[\d.]+)") >= 0.8


@pytest.mark.slow
def test_gail_ppo_one_page_reaches_the_expert():
    output = run_example("gail_ppo_one_page.py")
    assert normalised(output, r"normalised (-?[\d.]+)") >= 0.9


# nnPU (a new loss on DiscriminatorLoss's public building blocks): a toy, so its default budget runs in
# the quick suite.
def results(output: str) -> dict[str, tuple[float, float]]:
    found = re.findall(r"^(.+?): accuracy ([\d.]+) .* AUC ([\d.]+) after", output, re.MULTILINE)
    return {name: (float(accuracy), float(auc)) for name, accuracy, auc in found}


def test_nnpu_example_runs():
    assert set(results(run_example("nnpu_discriminator.py", "--steps", "30"))) == {"nnPU", "balanced (GAIL-style)"}


def test_nnpu_example_separates_the_sources():
    scores = results(run_example("nnpu_discriminator.py"))
    assert scores["nnPU"][1] > 0.95 and scores["nnPU"][0] > 0.85, scores
