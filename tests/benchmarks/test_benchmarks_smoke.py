"""Smoke runs of the benchmark scripts with --quick: they run, print a markdown table, write JSON.

The imitation rows are skipped (they need benchmarks/.venv-imitation and ~10 s of imports).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def run_script(name: str, tmp_path: Path, *extra: str) -> tuple[str, dict]:
    out = tmp_path / f"{name}.json"
    env = {**os.environ, "OMP_NUM_THREADS": "1", "WANDB_MODE": "disabled"}
    proc = subprocess.run(
        [sys.executable, str(REPO / "benchmarks" / f"{name}.py"), "--quick", "--out", str(out), *extra],
        capture_output=True,
        text=True,
        cwd=REPO,
        env=env,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout, json.loads(out.read_text())


def table_rows(stdout: str) -> list[str]:
    lines = [line for line in stdout.splitlines() if line.startswith("|")]
    assert len(lines) >= 3, stdout  # header, separator, at least one row
    assert set(lines[1].replace("|", "").replace(":", "").strip()) <= {"-", " "}, lines[1]
    return lines[2:]


def test_bc_throughput_quick(tmp_path):
    stdout, report = run_script("bc_throughput", tmp_path, "--no-imitation")
    rows = table_rows(stdout)
    assert any(row.startswith("| plain PyTorch loop |") for row in rows)
    assert any(row.startswith("| ilrl BCLoss + TensorDictReplayBuffer |") for row in rows)
    assert {r["row"] for r in report["rows"]} >= {"plain PyTorch loop", "ilrl BCLoss (update only)"}
    assert all(r["samples_per_s"] > 0 for r in report["rows"])
    assert report["ratios"]["ilrl_rb_vs_plain"]["wall"] > 0
    assert report["ratios"]["ilrl_rb_vs_plain"]["cpu"] > 0
    assert report["ratios"]["ilrl_recipe_vs_plain"]["wall"] > 0  # the recipe's own update
    # The baseline steps ilrl's optimiser (fused Adam); PyTorch's default Adam is a context row.
    assert "plain PyTorch loop, default Adam" in {r["row"] for r in report["rows"]}
    assert "imitation" in " ".join(report["notes"])


@pytest.mark.parametrize("script", ["doors_throughput"])
def test_doors_throughput_quick(tmp_path, script):
    stdout, report = run_script(script, tmp_path)
    rows = table_rows(stdout)
    assert len(rows) == len(report["rows"])
    methods = {(r["policy"], r["method"]) for r in report["rows"]}
    assert ("random", "env.rollout") in methods and ("expert", "env.rollout") in methods
    assert any(m.startswith("Collector") for _, m in methods)
    assert ("random", "per-env numpy loop (baseline)") in methods
    assert all(r["env_steps_per_s"] > 0 and r["ratio_vs_numpy_loop"] > 0 for r in report["rows"])


def test_dac_throughput_quick(tmp_path):
    stdout, report = run_script("dac_throughput", tmp_path)
    rows = table_rows(stdout)
    assert len(rows) == len(report["rows"])
    names = {r["row"] for r in report["rows"]}
    assert {"plain PyTorch SAC + discriminator", "ilrl DAC (recipe's update)", "plain PyTorch SAC"} <= names
    assert all(r["updates_per_s"] > 0 and r["updates_per_cpu_s"] > 0 for r in report["rows"])
    for key in ("ilrl_dac_vs_plain_dac", "ilrl_sac_vs_plain_sac", "ilrl_dac_vs_ilrl_sac"):
        assert report["ratios"][f"halfcheetah_{key}"]["wall"] > 0
        assert report["ratios"][f"halfcheetah_{key}"]["cpu"] > 0
    assert report["blocks"][0]["loss_gap"] < 1e-4  # the plain loop computes ilrl's losses


def test_collection_throughput_quick(tmp_path):
    stdout, report = run_script("collection_throughput", tmp_path)
    table_rows(stdout)
    kinds = {(r["kind"], r["num_envs"]) for r in report["rows"]}
    assert {("raw", 1), ("vector", 8), ("ilrl_mlp", 1), ("ilrl_mlp", 8), ("ilrl_random", 8), ("torchrl_gymenv", 1)} <= kinds
    assert all(r["env_steps_per_s"] > 0 and r["env_steps_per_cpu_s"] > 0 for r in report["rows"])
    assert report["rows"][0]["kind"] == "raw" and report["rows"][0]["ratio"] == 1.0
    assert [b["num_envs"] for b in report["breakdown_cpu_us_per_env_step"]] == [1, 8]
    assert report["summary"]["target"] == 0.5


def test_ppo_throughput_quick(tmp_path):
    stdout, report = run_script("ppo_throughput", tmp_path)
    rows = table_rows(stdout)
    assert len(rows) == len(report["rows"]) == 2
    assert {r["row"] for r in report["rows"]} == {"plain PyTorch PPO (SyncVectorEnv)",
                                                  "ilrl PPO (build_collector + PPOUpdater)"}
    assert all(r["env_steps_per_s"] > 0 and r["ratio"] > 0 and r["ratio_cpu"] > 0 for r in report["rows"])
    assert max(report["same_work_gaps"]["8"].values()) < 1e-3  # the plain loop does ilrl's GAE and losses


def test_collector_backends_quick(tmp_path):
    out = tmp_path / "cb"
    proc = subprocess.run(
        [sys.executable, str(REPO / "benchmarks" / "collector_backends.py"), "--quick", "--backends", "direct",
         "process", "--out", str(out)],
        capture_output=True, text=True, cwd=REPO,
        env={**os.environ, "OMP_NUM_THREADS": "1", "WANDB_MODE": "disabled"},
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    report = json.loads((out / "collector_backends.json").read_text())
    assert set(report["rows"]) == {"direct", "process"}
    for runs in report["rows"].values():
        assert runs[0]["env_steps"] == 8192 and runs[0]["steps_per_s"] > 0
    assert "| process |" in proc.stdout


def test_gail_throughput_quick(tmp_path):
    stdout, report = run_script("gail_throughput", tmp_path, "--no-imitation")
    rows = table_rows(stdout)
    names = {r["row"] for r in report["rows"]}
    assert {"ilrl GAIL-PPO (recipe's objects)", "ilrl PPO (no discriminator)", "plain PyTorch discriminator step",
            "ilrl DiscriminatorLoss + optimizer_step"} <= names
    assert any(row.startswith("| ilrl GAIL-PPO (recipe's objects) |") for row in rows)
    assert any(row.startswith("| ilrl DiscriminatorLoss + optimizer_step |") for row in rows)
    assert all(r["per_s"] > 0 and r["per_cpu_s"] > 0 and r["ratio"] > 0 and r["ratio_cpu"] > 0 for r in report["rows"])
    for key in ("gail_vs_ppo", "disc_ilrl_vs_plain"):
        assert report["ratios"][key]["wall"] > 0 and report["ratios"][key]["cpu"] > 0
    assert report["loss_gap_plain_vs_ilrl"] < 1e-4  # the plain loop computes ilrl's discriminator loss
    assert report["recipe"]["n_demo_transitions"] == 10_000  # the zoo expert's first 10 trajectories
    assert "imitation" in " ".join(report["notes"])


def test_offpolicy_throughput_quick(tmp_path):
    stdout, report = run_script("offpolicy_throughput", tmp_path)
    rows = table_rows(stdout)
    assert len(rows) == len(report["rows"]) == 6
    assert report["rows"][0]["row"].startswith("DAC") and report["rows"][0]["ratio_vs_dac"] == 1.0
    assert {r["row"] for r in report["rows"]} >= {"SQIL-SAC", "IQ-Learn, continuous", "ValueDICE, online"}
    assert all(r["updates_per_s"] > 0 and r["ratio_vs_dac_cpu"] > 0 for r in report["rows"])
    assert report["pwil_reward_env_steps_per_s"] > 0


def test_time_to_result_quick(tmp_path):
    stdout, report = run_script("time_to_result", tmp_path, "--no-imitation", "--seeds", "0")
    rows = table_rows(stdout)
    assert len(rows) == len(report["rows"]) == 3
    for row in report["rows"]:
        assert row["curve"] and all(p["cpu_s"] > 0 and p["wall_s"] > 0 for p in row["curve"])
        assert row["reached"] == (row["env_steps_to_target"] is not None)
    assert (tmp_path / "time_to_result.png").exists()
