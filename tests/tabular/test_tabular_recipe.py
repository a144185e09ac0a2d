"""Smoke run of recipes/tabular/sample_complexity.py in quick mode (seconds)."""

import json

from ilrl.recipes import run_recipe


def test_sample_complexity_quick_run_writes_figures_and_fits(tmp_path):
    metrics = run_recipe("sample_complexity", ["quick=true", f"run_dir={tmp_path}", "progress=false",
                                                "instances=[reset_cliff]", "rho_kinds=[lower_bound]"])
    figures = json.loads((tmp_path / "figures.json").read_text())
    on_disk = json.loads((tmp_path / "metrics.json").read_text())
    assert (tmp_path / "gaps_reset_cliff_lower_bound.png").exists() and (tmp_path / "config.yaml").exists()
    tables = (tmp_path / "tables.md").read_text()
    assert "N-slope" in tables and "| vail_worst |" in tables and "| error_mimic_md |" in tables
    sweep = figures["reset_cliff/lower_bound"]["n_sweep"]
    assert len(sweep["gaps"]["bc"]["mean"]) == len(sweep["n_trajectories"])
    assert set(on_disk["fits"]["reset_cliff/lower_bound"]) >= {"bc", "vail", "vail_best", "vail_worst", "tail",
                                                                "error_vail", "error_mimic_md"}
    assert on_disk["fits"] == json.loads(json.dumps(metrics["fits"]))
