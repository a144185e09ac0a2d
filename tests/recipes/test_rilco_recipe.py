"""The RIL-Co recipe (tiny budgets): RIL-Co and the GAIL baseline on one saved noisy set, their
diagnostic curves and ``experiments/rilco/diagnose.py`` on their checkpoints, and the comparison
sweep's quick mode (CSV, figure, resume by skipping finished runs)."""

import json
import math
from pathlib import Path

import pytest

from ilrl import recipes
from ilrl.recipes import run_recipe

SMOKE = ["total_frames=4096", "frames_per_batch=2048", "eval_every=1", "eval_episodes=1", "eval_num_envs=1",
         "demos.n_expert_samples=2000"]


def test_rilco_and_gail_on_the_same_noisy_demonstrations(tmp_path):
    # candidates from step 50 on: the run and diagnose.py both draw them from there
    rilco = run_recipe("rilco_ppo", [*SMOKE, f"run_dir={tmp_path / 'rilco'}", "progress=false",
                                     "co_training.candidate_min_step=50"])
    on_disk = json.loads((tmp_path / "rilco" / "metrics.json").read_text())
    assert on_disk["return_mean"] == rilco["return_mean"] and on_disk["n_episodes"] == 1 and on_disk["updates"] == 2
    assert on_disk["method"] == "rilco" and on_disk["noise_rate"] == 0.4
    assert on_disk["n_demo_transitions"] == 2000 + 1333 and 0.0 <= on_disk["demo_expert_auc"] <= 1.0
    assert on_disk["expert_return"] == 1000.0 and on_disk["normalized_return"] is not None  # the zoo's references
    saved = json.loads((tmp_path / "rilco" / "demos" / "metadata.json").read_text())
    assert saved["noise"]["counts"]["expert"] == 2000  # the run's exact data, its mix in the metadata
    gail = run_recipe("rilco_ppo", [*SMOKE, "method=gail", "loss=logistic", f"demos.path={tmp_path / 'rilco' / 'demos'}",
                                    f"run_dir={tmp_path / 'gail'}", "progress=false", "policy_average_decay=0.9",
                                    "policy.max_scale=0.2"])
    assert gail["method"] == "gail" and gail["n_demo_transitions"] == rilco["n_demo_transitions"]
    assert not (tmp_path / "gail" / "demos").exists()  # a given set is read, not copied
    with pytest.raises(ValueError, match="method must be one of"):
        run_recipe("rilco_ppo", [*SMOKE, "method=bc", f"run_dir={tmp_path / 'bc'}", "progress=false"])
    # the reward's view of the noisy set is a curve beside the returns
    auc_curve = (tmp_path / "rilco" / "logs" / "scalars" / "eval" / "demo_expert_auc.csv").read_text().splitlines()
    assert len(auc_curve) == 2 and float(auc_curve[-1].split(",")[1]) == pytest.approx(on_disk["demo_expert_auc"])
    assert 0.0 <= on_disk["demo_pick_precision"] <= 1.0
    # PPO's own statistics and the collected actions' spread are curves too
    train_curves = tmp_path / "rilco" / "logs" / "scalars" / "train"
    for name in ("ppo_kl_approx", "ppo_clip_fraction", "ppo_explained_variance", "policy_scale_mean"):
        assert len((train_curves / f"{name}.csv").read_text().splitlines()) == 2, name
    assert float((train_curves / "policy_scale_mean.csv").read_text().splitlines()[-1].split(",")[1]) > 0
    # with an averaged policy evaluated too, the policy-free demo curves are still logged once
    gail_curves = tmp_path / "gail" / "logs" / "scalars" / "eval"
    assert (gail_curves / "averaged_return_mean.csv").exists() and not (gail_curves / "averaged_demo_expert_auc.csv").exists()
    assert len((gail_curves / "demo_expert_auc.csv").read_text().splitlines()) == 2
    gail_scale = (tmp_path / "gail" / "logs" / "scalars" / "train" / "policy_scale_mean.csv").read_text()
    assert 0 < float(gail_scale.splitlines()[-1].split(",")[1]) <= 0.2 + 1e-6  # the capped actor collected it

    # diagnose.py rebuilds each run from its folder and reads its classifiers from the checkpoint
    diagnose = load_script("diagnose")
    rows = diagnose.diagnose(tmp_path / "rilco", draws=5)
    assert [r["network"] for r in rows] == ["classifier1", "classifier2", "reward"]
    assert rows[2]["auc"] == pytest.approx(on_disk["demo_expert_auc"])  # the trained weights, not fresh ones
    assert rows[0]["noise"] == pytest.approx(1333 / 3333) and all(0 <= r["pick_precision"] <= 1 for r in rows)
    assert 0 < rows[0]["early_expert"] < 1  # the expert's 1000-step episodes: their first 50 steps are a part
    assert all(math.isnan(r["early_expert_picks"]) or r["early_expert_picks"] == 0.0 for r in rows)  # not candidates
    everything_early = diagnose.diagnose(tmp_path / "rilco", draws=5, early_steps=10**6)
    assert all(r["early_expert"] == 1.0 for r in everything_early)
    assert all(math.isnan(r["early_expert_picks"]) or r["early_expert_picks"] == 1.0 for r in everything_early)
    assert all(r["oracle_auc"] is None for r in rows)
    assert all(r["expert_margin"] == pytest.approx(0.5 * r["pick_precision"] - r["noise"]) for r in rows)  # λ = ½
    oracle = [r["oracle_auc"] for r in diagnose.diagnose(tmp_path / "rilco", draws=5, separability=True, oracle_steps=200)]
    untrained = diagnose.diagnose(tmp_path / "rilco", draws=5, separability=True, oracle_steps=0)[0]["oracle_auc"]
    assert len(set(oracle)) == 1 and oracle[0] > max(untrained, 0.9)  # the true labels teach it the expert apart
    (gail_row,) = diagnose.diagnose(tmp_path / "gail", draws=5)
    assert gail_row["network"] == "discriminator" and gail_row["auc"] == pytest.approx(gail["demo_expert_auc"])
    assert math.isnan(gail_row["expert_margin"]) or gail_row["expert_margin"] == pytest.approx(-gail_row["noise"])  # λ = 0
    assert "| classifier1 |" in diagnose.table(rows)
    drawn = diagnose.draw_curves([tmp_path / "rilco", tmp_path / "gail"], tmp_path / "curves")
    assert [p.name for p in drawn] == ["normalized_return.png", "demo_expert_auc.png", "demo_pick_precision.png"]
    with pytest.raises(FileNotFoundError, match="no checkpoint"):
        (tmp_path / "empty").mkdir()
        (tmp_path / "empty" / "config.yaml").write_text((tmp_path / "rilco" / "config.yaml").read_text())
        diagnose.diagnose(tmp_path / "empty")


EXPERIMENTS = Path(__file__).resolve().parents[2] / "experiments" / "rilco"


def load_script(name):
    """One of the RIL-Co study's scripts (``experiments/rilco/<name>.py``), which are not recipes."""
    return recipes.load_script(EXPERIMENTS / f"{name}.py", f"rilco_{name}")


def load_compare():
    return load_script("compare")


def test_compare_quick_writes_csv_and_figure_and_skips_finished_runs(tmp_path):
    compare = load_compare()
    args = ["--quick", "--out", str(tmp_path), "--methods", "rilco_ap", "bc"]
    assert compare.main(args) == 0
    rows = list((tmp_path / "results.csv").read_text().splitlines())
    assert len(rows) == 1 + 4 and (tmp_path / "noise_rate.png").stat().st_size > 0
    metrics = sorted(tmp_path.glob("runs/*/*/noise*/seed*/metrics.json"))
    assert len(metrics) == 4
    # both methods of one (noise rate, seed) read the same saved set
    data = tmp_path / "data" / "gym_InvertedPendulum-v5" / "noise0.4" / "seed0"
    for name in ("rilco_ap", "bc"):
        config = (tmp_path / "runs" / "gym_InvertedPendulum-v5" / name / "noise0.4" / "seed0" / "config.yaml").read_text()
        assert str(data.resolve()) in config
    stamps = [p.stat().st_mtime_ns for p in metrics]
    assert compare.main(args) == 0  # resumable: nothing is run again
    assert [p.stat().st_mtime_ns for p in metrics] == stamps
    bc_row = next(r for r in rows if ",bc," in r)
    assert ",1000.0," in bc_row  # BC's normalised return filled in from the zoo's references
    rilco_rows = [r for r in compare.read_csv(tmp_path / "results.csv") if r["method"] == "rilco_ap"]
    assert all(r["last5_return"] is not None and r["source"] == "run" for r in rilco_rows)
    assert "| RIL-Co (AP) |" in (tmp_path / "summary.md").read_text()


def test_compare_record_keeps_cells_of_lost_runs_and_lets_runs_replace_them(tmp_path):
    compare = load_compare()
    run = tmp_path / "runs" / "gym_Hopper-v5" / "rilco_ap" / "noise0.4" / "seed1"
    (run / "logs" / "scalars" / "eval").mkdir(parents=True)
    (run / "logs" / "scalars" / "eval" / "return_mean.csv").write_text("".join(f"{i},{v}\n" for i, v in enumerate([9, 1, 2, 3, 4, 5])))
    (run / "metrics.json").write_text(json.dumps({"return_mean": 6.0, "normalized_return": 0.6,
                                                  "expert_return": 11.0, "random_return": 1.0}))
    assert compare.last_evaluations(run) == 3.0  # the last five of six
    record = tmp_path / "record.csv"
    old = {k: None for k in compare.FIELDS}
    old.update(env="gym:Hopper-v5", method="rilco_ap", label="RIL-Co (AP)", run_dir="", source="transcribed",
               env_steps=622592, updates=304)
    compare.write_csv([{**old, "noise_rate": 0.4, "seed": 0, "return_mean": 8.0, "normalized_return": 0.7},
                       {**old, "noise_rate": 0.4, "seed": 1, "return_mean": 2.0, "normalized_return": 0.1}], record)
    written = record.read_text()
    compare.merge_record([], record)
    assert record.read_text() == written  # a merge rewrites the rows it keeps unchanged (counts stay integers)
    rows = compare.merge_record(compare.gather(tmp_path), record)
    assert [(r["seed"], r["normalized_return"], r["source"]) for r in rows] == [(0, 0.7, "transcribed"), (1, 0.6, "run")]
    assert rows[1]["last5_normalized"] == pytest.approx(0.2)  # (3 - 1) / (11 - 1)
    assert [r["seed"] for r in compare.read_csv(record)] == [0, 1]  # the record now holds the run's row
    assert "| RIL-Co (AP) | 0.650 ± 0.071; 2 |" in compare.summary(rows)  # the brackets need every seed's last five


def test_compare_fall_and_recovery_reads_the_lowest_evaluation_and_the_climb_back(tmp_path):
    compare = load_compare()
    (tmp_path / "logs" / "scalars" / "eval").mkdir(parents=True)
    (tmp_path / "config.yaml").write_text("frames_per_batch: 100\n")
    log = tmp_path / "logs" / "scalars" / "eval" / "normalized_return.csv"
    assert compare.fall_and_recovery(tmp_path) == (None, None)  # no log yet
    log.write_text("25,0.9\n50,0.1\n75,0.5\n100,0.85\n")
    assert compare.fall_and_recovery(tmp_path) == (0.1, 100 * 100)  # back at iteration 100: 10,000 env steps
    log.write_text("25,0.9\n50,0.1\n75,0.5\n")
    assert compare.fall_and_recovery(tmp_path) == (0.1, None)  # never back
    log.write_text("25,0.9\n50,0.85\n")
    assert compare.fall_and_recovery(tmp_path) == (0.85, 0)  # never fell below the threshold


def test_settings_side_by_side_counts_wins_on_shared_sets(tmp_path):
    settings = load_script("settings")
    compare = settings.compare
    blank = {k: None for k in compare.FIELDS}
    blank.update(env="gym:Hopper-v5", label="", run_dir="", source="run", noise_rate=0.4)

    def record(name, cells):
        path = tmp_path / f"{name}.csv"
        compare.write_csv([{**blank, "method": m, "seed": s, "normalized_return": v,
                            "last5_normalized": v - 0.1} for m, s, v in cells], path)
        return path

    grid = record("grid", [("rilco_ap", 0, 0.9), ("rilco_ap", 1, 0.5), ("gail_logistic", 0, 0.8),
                           ("gail_logistic", 1, 0.7), ("bc", 0, 0.6), ("bc", 1, 0.4)])
    capped = record("capped", [("rilco_ap", 0, 1.0), ("rilco_ap", 1, 0.9), ("gail_logistic", 0, 0.95),
                               ("gail_logistic", 2, 1.2)])
    loaded = settings.load_settings([f"grid={grid}", f"cap={capped}", f"cap={grid}:bc"])
    assert list(loaded) == ["grid", "cap"] and len(loaded["cap"]) == 4 + 2  # BC alone from the grid's file
    text = settings.table(loaded)
    assert "| RIL-Co (AP) | 0.700 ± 0.283 [0.600]; 2 | 0.950 ± 0.071 [0.850]; 2 |" in text
    assert "grid: RIL-Co (AP) above GAIL (logistic) 1/2, BC 2/2 (sets)" in text
    assert "cap: RIL-Co (AP) above GAIL (logistic) 1/1, BC 2/2 (sets)" in text  # seed 2 has no RIL-Co run
    assert settings.plot({0.4: loaded}, tmp_path / "fig.png").stat().st_size > 0
    assert settings.load_settings([f"grid={grid}"], 0.0) == {"grid": []}  # every row is at noise 0.4
    settings.main([f"grid={grid}", f"cap={capped}", "--noise-rate", "0", "0.4", "--plot", str(tmp_path / "two.png")])
    assert (tmp_path / "two.png").stat().st_size > 0
    with pytest.raises(ValueError, match="in two of its records"):
        settings.load_settings([f"cap={capped}", f"cap={capped}"])
    with pytest.raises(ValueError, match="unknown method"):
        settings.parse_setting(f"cap={capped}:gial")
    with pytest.raises(ValueError, match="name=record.csv"):
        settings.parse_setting(str(capped))
