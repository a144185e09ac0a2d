"""experiments/valuedice/offline_table.py in quick mode: offline ValueDICE, BC and BC with weight decay on
the zoo's Hopper demonstrations, the table (CSV, Markdown), the curves, and resuming by skipping finished runs."""

import csv
import json
from pathlib import Path

from ilrl.recipes import load_script

SCRIPT = Path(__file__).resolve().parents[2] / "experiments" / "valuedice" / "offline_table.py"


def test_overrides_are_the_recipe_readme_commands(tmp_path):
    script = load_script(SCRIPT, "offline_table")
    bc_wd = script.overrides("bc_wd", "gym:Hopper-v5", 10, 2, tmp_path, [])
    assert {"updates=100000", "batch_size=256", "optim.name=adamw", "optim.weight_decay=0.01", "seed=2",
            "demos.n_trajectories=10", "env=gym:Hopper-v5"} <= set(bc_wd)
    assert script.overrides("valuedice", "gym:Hopper-v5", 1, 0, tmp_path, ["updates=5"])[:3] == [
        "env=gym:Hopper-v5", "demos.n_trajectories=1", "updates=5"]  # the recipe's own defaults otherwise


def test_quick_sweep_writes_the_table_and_the_curves_and_skips_finished_runs(tmp_path):
    script = load_script(SCRIPT, "offline_table")
    args = ["--quick", "--out", str(tmp_path), "--trajectories", "2"]
    assert script.main(args) == 0
    runs = list(csv.DictReader((tmp_path / "runs.csv").open()))
    assert sorted(r["method"] for r in runs) == ["bc", "bc_wd", "valuedice"]
    for row in runs:
        assert row["env"] == "gym:Hopper-v5" and row["n_trajectories"] == "2" and row["updates"] == "40"
        config = (Path(row["run_dir"]) / "config.yaml").read_text()
        assert "n_trajectories: 2" in config and ("weight_decay: 0.01" in config) == (row["method"] == "bc_wd")
    updates, values = script.curve(Path(runs[0]["run_dir"]))
    assert updates == [20.0, 40.0] and len(values) == 2  # evaluations every 20 updates, on the updates axis
    cells = list(csv.DictReader((tmp_path / "table.csv").open()))
    assert [c["method"] for c in cells] == ["valuedice", "bc", "bc_wd"] and {c["seeds"] for c in cells} == {"1"}
    assert len((tmp_path / "table.md").read_text().splitlines()) == 2 + 3
    assert (tmp_path / "curves.png").stat().st_size > 0
    metrics = sorted(tmp_path.glob("runs/*/*/n2/seed0/metrics.json"))
    assert len(metrics) == 3 and all(json.loads(p.read_text())["normalized_return"] is not None for p in metrics)
    stamps = [p.stat().st_mtime_ns for p in metrics]
    assert script.main(args) == 0  # resumable: nothing is run again
    assert [p.stat().st_mtime_ns for p in metrics] == stamps
