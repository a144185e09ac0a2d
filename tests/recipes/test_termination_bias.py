"""experiments/dac/termination_bias.py in quick mode: DAC-SAC runs on the goal chain with absorbing
states on and off, the table (CSV, Markdown), the figure, and resuming by skipping finished runs."""

import csv
from pathlib import Path

from ilrl.recipes import available_recipes
from ilrl.recipes import load_script as load_file
from ilrl.reproduce import load_registry, read_metric

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "dac" / "termination_bias.py"


def load_script():
    return load_file(SCRIPT, "termination_bias")


def test_outcomes_read_the_goal_chain_returns():
    rates = load_script().outcomes([1.0, -1.0, 0.0, 1.0])
    assert rates == {"success_rate": 0.5, "pit_rate": 0.25, "timeout_rate": 0.25}


def test_quick_sweep_writes_the_table_and_skips_finished_runs(tmp_path):
    script = load_script()
    assert "termination_bias" not in available_recipes()  # a sweep over dac_sac, not a recipe
    args = ["--quick", "--out", str(tmp_path), "--forms", "gail"]
    assert script.main(args) == 0
    runs = list(csv.DictReader((tmp_path / "runs.csv").open()))
    assert sorted(r["absorbing"] for r in runs) == ["False", "True"] and all(r["form"] == "gail" for r in runs)
    for row in runs:
        assert float(row["success_rate"]) + float(row["pit_rate"]) + float(row["timeout_rate"]) == 1.0
        assert int(row["env_steps"]) == 96 and int(row["n_episodes"]) == 2
    cells = list(csv.DictReader((tmp_path / "table.csv").open()))
    assert len(cells) == 2 and {c["seeds"] for c in cells} == {"1"}
    markdown = (tmp_path / "table.md").read_text().splitlines()
    assert len(markdown) == 2 + 2 and "| on |" in markdown[2] and "| off |" in markdown[3]
    assert (tmp_path / "table.png").stat().st_size > 0
    # the results registry's goal-chain rows read each run's outcomes.json
    registry = load_registry(SCRIPT.parents[2])["dac"].rows
    for row in runs:
        absorbing = "on" if row["absorbing"] == "True" else "off"
        assert read_metric(registry[f"goal-chain-gail-{absorbing}"], tmp_path, seed=0) == float(row["success_rate"])
    metrics = sorted(tmp_path.glob("runs/*/seed*/metrics.json"))
    assert len(metrics) == 2
    config = (metrics[0].parent / "config.yaml").read_text()
    assert "env: goal-chain" in config and "reward:" in config
    stamps = [p.stat().st_mtime_ns for p in metrics]
    assert script.main(args) == 0  # resumable: nothing is run again
    assert [p.stat().st_mtime_ns for p in metrics] == stamps
