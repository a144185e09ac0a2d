"""The speed benchmark runs, and the VAIL LP at |S| = 100, H = 100 stays far from its old minutes."""

import json
import os
import subprocess
import sys
from pathlib import Path

import torch

from ilrl.envs.tabular import ResetCliff
from ilrl.tabular import vail

REPO = Path(__file__).resolve().parents[2]


def test_tabular_speed_benchmark_quick_run(tmp_path):
    out = tmp_path / "speed.json"
    proc = subprocess.run([sys.executable, str(REPO / "benchmarks" / "tabular_speed.py"), "--quick", "--before",
                           "--out", str(out)], capture_output=True, text=True, cwd=REPO,
                          env={**os.environ, "OMP_NUM_THREADS": "1"})
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "| reset_cliff | uniform |" in proc.stdout and "TAIL, 50 iterations" in proc.stdout
    report = json.loads(out.read_text())
    before = [row for row in report["vail"] if "before" in row]
    assert len(before) == 2
    for row in before:  # the old formulation finds the same optimum and the same worst gap
        assert abs(row["before"]["loss"] - row["loss"]) < 1e-7
        assert abs(row["before"]["worst_gap"] - row["worst_gap"]) < 1e-6
    assert report["tail_vs_lp"]["tail"][0]["excess_loss"] < 0.05


def test_vail_lp_on_reset_cliff_at_size_100():
    # the LP formulation at size 100 (its speed is measured in benchmarks/tabular_speed.py, not here)
    mdp = ResetCliff(100, 2, 100)
    data = mdp.sample(mdp.expert_policy, 100, torch.Generator().manual_seed(0))
    result = vail(mdp, data)
    assert abs(mdp.imitation_gap(result.worst_policy) - 0.357273) < 1e-5
