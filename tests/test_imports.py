"""The modules where ilrl's layers and its fast paths meet import first in a fresh interpreter: an
import cycle shows only in the order that hits it."""

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# The modules where the fast paths and the layers meet (each import costs a fresh interpreter).
FIRST_IMPORTS = ["ilrl.envs", "ilrl.modules", "ilrl.data", "ilrl.objectives", "ilrl.evaluation", "ilrl.experts",
                 "ilrl.fast.direct", "ilrl.fast.envs", "ilrl.fast.replay", "ilrl.fast.sac"]


@pytest.mark.parametrize("module", FIRST_IMPORTS)
def test_imports_first_in_a_fresh_interpreter(module):
    done = subprocess.run([sys.executable, "-c", f"import {module}"], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
