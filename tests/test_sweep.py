"""Sweep gathering (ilrl.sweep, `ilrl gather`) and hydra multiruns of a recipe."""

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from ilrl.cli import main as cli
from ilrl.sweep import SweepError, bootstrap_ci, gather, iqm, varying_keys

ROOT = Path(__file__).resolve().parents[1]
BC = ROOT / "recipes" / "bc" / "bc.py"


# --- IQM -----------------------------------------------------------------------------------------
def test_iqm_closed_forms():
    assert iqm([7.0]) == 7.0
    assert iqm([1.0, 9.0]) == 5.0
    assert iqm([4.0, 1.0, 3.0, 2.0]) == pytest.approx(2.5)  # the middle two of four
    assert iqm([1.0, 2.0, 3.0]) == pytest.approx(2.0)  # n = 3: floor(3 / 4) = 0 runs cut, the mean
    assert iqm([10.0, 0.0, 1.0, 2.0, 1000.0]) == pytest.approx((1.0 + 2.0 + 10.0) / 3)  # one cut at each end
    assert iqm(range(1, 9)) == pytest.approx(4.5)
    with pytest.raises(ValueError, match="no values"):
        iqm([])


@pytest.mark.parametrize("n", [1, 2, 3, 5, 6, 7, 9, 10])
def test_iqm_is_scipys_trim_mean(n):
    from scipy.stats import trim_mean

    values = np.random.default_rng(n).normal(size=n) ** 3
    assert iqm(values) == pytest.approx(trim_mean(values, 0.25))


# The sweeps guide's 3-seed BC returns on noisy Pendulum (docs/guides/sweeps.md), by noise rate, and all
# nine together (where the IQM trims two runs from each end); rliable 1.2.0's IQM and 95% interval
# (percentile, 50,000 resamples) on them, printed by (SCORES as GUIDE_SCORES):
#   python -c 'import numpy as np; from rliable import library as rly, metrics; s = {k: np.array(v)[:, None]
#   for k, v in SCORES.items()}; p, ci = rly.get_interval_estimates(s, metrics.aggregate_iqm, reps=50000,
#   random_state=np.random.RandomState(0)); print({k: (float(p[k]), *map(float, np.ravel(ci[k]))) for k in s})'
GUIDE_SCORES = {"0": [-154.5, -166.4, -166.8], "0.2": [-535.4, -200.9, -352.2], "0.4": [-436.1, -486.7, -648.3]}
GUIDE_SCORES["all"] = [score for scores in GUIDE_SCORES.values() for score in scores]
RLIABLE = {"0": (-162.5666666666667, -166.8, -154.5), "0.2": (-362.8333333333333, -535.4, -200.9),
           "0.4": (-523.6999999999999, -648.3, -436.1000000000001), "all": (-328.54, -496.06000000000006, -177.9)}


def _rliable_live(scores):
    try:
        from rliable import library as rly
        from rliable import metrics
    except ImportError:
        pytest.skip("rliable is not installed")
    except Exception as error:  # an arch release that breaks on this pandas, say
        pytest.skip(f"rliable does not import here: {error}")
    score_dict = {k: np.array(v)[:, None] for k, v in scores.items()}
    try:
        point, interval = rly.get_interval_estimates(score_dict, metrics.aggregate_iqm, reps=50000,
                                                     random_state=np.random.RandomState(0))
    except TypeError as error:  # an arch release whose API rliable does not follow
        pytest.skip(f"rliable's interval estimates do not run here: {error}")
    return {k: (float(point[k]), float(interval[k][0]), float(interval[k][1])) for k in scores}


@pytest.mark.parametrize("live", [False, True], ids=["recorded", "live"])
def test_iqm_and_interval_agree_with_rliable(live):
    figures = _rliable_live(GUIDE_SCORES) if live else RLIABLE
    for noise, scores in GUIDE_SCORES.items():
        rliable_iqm, rliable_low, rliable_high = figures[noise]
        assert iqm(scores) == pytest.approx(rliable_iqm, rel=1e-12)
        low, high = bootstrap_ci(scores, n_resamples=50000, seed=0)
        spread = max(scores) - min(scores)
        # Two percentile bootstraps of the same runs: equal up to their Monte Carlo error.
        assert low == pytest.approx(rliable_low, abs=0.02 * spread)
        assert high == pytest.approx(rliable_high, abs=0.02 * spread)


# --- bootstrap -----------------------------------------------------------------------------------
def test_bootstrap_ci_contains_the_iqm_and_is_seeded():
    values = np.random.default_rng(0).normal(100.0, 30.0, size=9)
    low, high = bootstrap_ci(values, n_resamples=2000, seed=3)
    assert low < iqm(values) < high
    assert bootstrap_ci(values, n_resamples=2000, seed=3) == (low, high)
    assert bootstrap_ci(values, n_resamples=2000, seed=4) != (low, high)
    narrow = bootstrap_ci(values, confidence=0.5, seed=3)
    assert low <= narrow[0] <= narrow[1] <= high
    assert bootstrap_ci([2.5]) == (2.5, 2.5)


def test_stratified_bootstrap_resamples_within_strata():
    # each stratum is constant, so every stratified resample holds two 0s and two 10s
    values, strata = [0.0, 0.0, 10.0, 10.0], ["a", "a", "b", "b"]
    assert bootstrap_ci(values, "mean", strata=strata) == (5.0, 5.0)
    low, high = bootstrap_ci(values, "mean")
    assert low < 5.0 < high
    with pytest.raises(ValueError, match="labels"):
        bootstrap_ci(values, strata=["a"])


# --- gather on synthetic run folders -------------------------------------------------------------
def _run(folder: Path, *, seed: int, noise: float, method: str, value: float, normalized: float | None = 0.5,
         extra: dict | None = None) -> Path:
    folder.mkdir(parents=True)
    config = {"env": "gym:Pendulum-v1", "seed": seed, "method": method, "run_dir": None,
              "demos": {"noise_rate": noise, "seed": None}, "policy": {"hidden_sizes": [64, 64]}, **(extra or {})}
    (folder / "config.yaml").write_text(yaml.safe_dump(config))
    metrics = {"return_mean": value, "return_std": 1.0, "normalized_return": normalized, "seed": seed,
               "config": str((folder / "config.yaml").resolve()), "run_dir": str(folder)}
    (folder / "metrics.json").write_text(json.dumps(metrics))
    return folder


def _tree(root: Path) -> dict:
    values = {}
    job = 0
    for method in ("bc", "rilco"):
        for noise in (0.0, 0.4):
            for seed in range(3):
                value = -100.0 * (1 + seed) * (1 + 3 * noise) - (50.0 if method == "bc" else 0.0)
                values.setdefault((noise, method), []).append(value)
                _run(root / f"{job}-seed{seed}", seed=seed, noise=noise, method=method, value=value)
                job += 1
    (root / "unfinished").mkdir()  # a run without metrics.json is skipped
    (root / "unfinished" / "config.yaml").write_text("seed: 9\n")
    return values


def test_gather_groups_and_summarises(tmp_path):
    values = _tree(tmp_path)
    rows = gather(tmp_path, by=["demos.noise_rate", "method"])
    assert [(r["demos.noise_rate"], r["method"]) for r in rows] == [(0.0, "bc"), (0.0, "rilco"), (0.4, "bc"),
                                                                   (0.4, "rilco")]
    for row in rows:
        scores = values[(row["demos.noise_rate"], row["method"])]
        assert row["n"] == 3 and sorted(row["seeds"]) == [0, 1, 2]
        assert row["return_mean_mean"] == pytest.approx(np.mean(scores))
        assert row["return_mean_std"] == pytest.approx(np.std(scores, ddof=1))
        assert row["return_mean_iqm"] == pytest.approx(iqm(scores))
        assert row["return_mean_ci_low"] <= row["return_mean_iqm"] <= row["return_mean_ci_high"]
        assert row["normalized_return_iqm"] == pytest.approx(0.5)
    assert gather(tmp_path, by=["demos.noise_rate", "method"]) == rows  # deterministic
    # the seed and run machinery are never picked automatically; lists are values too
    assert varying_keys([{"config": {"seed": 1, "a": [1], "b": 1}}, {"config": {"seed": 2, "a": [2]}}]) == ["a"]
    assert [r["method"] for r in gather(tmp_path)] == ["bc", "rilco", "bc", "rilco"]  # by=None
    one = gather(tmp_path, by=[])
    assert len(one) == 1 and one[0]["n"] == 12


def test_gather_normalized_only_where_every_run_has_it_and_lists_group(tmp_path):
    _run(tmp_path / "a", seed=0, noise=0.0, method="bc", value=1.0, normalized=None,
         extra={"policy": {"hidden_sizes": [256, 256]}})
    _run(tmp_path / "b", seed=1, noise=0.0, method="bc", value=3.0, normalized=0.2,
         extra={"policy": {"hidden_sizes": [256, 256]}})
    _run(tmp_path / "c", seed=0, noise=0.0, method="bc", value=5.0, normalized=0.9)
    rows = gather(tmp_path, by=["policy.hidden_sizes"])
    assert [r["policy.hidden_sizes"] for r in rows] == [(64, 64), (256, 256)]
    assert "normalized_return_iqm" in rows[0] and "normalized_return_iqm" not in rows[1]
    assert rows[1]["return_mean_iqm"] == pytest.approx(2.0)
    with pytest.raises(SweepError, match="no finite 'normalized_return'"):
        gather(tmp_path, by=[], metric="normalized_return")


def test_gather_errors_name_the_key_and_the_run(tmp_path):
    with pytest.raises(SweepError, match="no metrics.json"):
        gather(tmp_path, by=["seed"])
    _run(tmp_path / "with", seed=0, noise=0.2, method="bc", value=1.0)
    odd = _run(tmp_path / "without", seed=1, noise=0.2, method="bc", value=2.0)
    config = yaml.safe_load((odd / "config.yaml").read_text())
    del config["demos"]["noise_rate"]
    (odd / "config.yaml").write_text(yaml.safe_dump(config))
    with pytest.raises(SweepError, match=r"run .*without.* no key 'demos.noise_rate'"):
        gather(tmp_path, by=["demos.noise_rate"])
    with pytest.raises(SweepError, match="no key 'loss.kind'"):
        gather(tmp_path, by=["loss.kind"])
    with pytest.raises(SweepError, match="is not a folder"):
        gather(tmp_path / "nowhere", by=["seed"])


def test_gather_finds_the_config_of_a_moved_sweep(tmp_path):
    _run(tmp_path / "old" / "0", seed=0, noise=0.2, method="bc", value=1.0)
    (tmp_path / "old").rename(tmp_path / "new")  # metrics.json's config path is now stale
    assert gather(tmp_path / "new", by=["demos.noise_rate"])[0]["demos.noise_rate"] == 0.2


# --- the command ---------------------------------------------------------------------------------
def test_cli_writes_table_and_plot(tmp_path, capsys):
    _tree(tmp_path / "sweep")
    out = tmp_path / "out"
    assert cli(["gather", str(tmp_path / "sweep"), "--by", "demos.noise_rate", "method", "--x", "demos.noise_rate",
                "--out", str(out), "--resamples", "500"]) == 0
    printed = capsys.readouterr().out
    assert "| demos.noise_rate | method | runs | seeds |" in printed and str(out / "sweep.png") in printed
    with open(out / "sweep.csv") as handle:
        lines = list(csv.DictReader(handle))
    assert len(lines) == 4 and lines[0]["method"] == "bc" and lines[0]["n"] == "3" and lines[0]["seeds"] == "0 1 2"
    assert float(lines[0]["return_mean_iqm"]) == pytest.approx(-250.0)
    markdown = (out / "sweep.md").read_text()
    assert "12 runs" in markdown and "500 resamples" in markdown and markdown.count("\n| ") == 5
    assert (out / "sweep.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # by default the output goes into the sweep folder; a categorical x draws error bars
    assert cli(["gather", str(tmp_path / "sweep"), "--by", "method", "demos.noise_rate", "--resamples", "50"]) == 0
    assert (tmp_path / "sweep" / "sweep.png").exists()


def test_cli_reports_a_missing_key(tmp_path, capsys):
    _tree(tmp_path)
    with pytest.raises(SystemExit) as stop:
        cli(["gather", str(tmp_path), "--by", "loss"])
    assert stop.value.code == 2 and "no key 'loss'" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        cli(["gather", str(tmp_path), "--by", "method", "--x", "seed"])
    assert "must be one of the group-by keys" in capsys.readouterr().err
    assert not (tmp_path / "sweep.csv").exists()


# --- BC's noisy demonstrations (the sweep demonstration's option) ---------------------------------
def test_bc_noise_rate_builds_a_noisy_set(tmp_path):
    from types import SimpleNamespace

    from ilrl.recipes import compose_config, load_recipe

    bc = load_recipe("bc")
    cfg = compose_config("bc", ["env=gym:Pendulum-v1", "demos.noise_rate=0.2", "demos.n_transitions=null",
                                "demos.n_expert_samples=800"])
    demos = bc.bc_demonstrations(cfg, SimpleNamespace(dir=tmp_path))
    assert len(demos) == 1000 and demos.metadata["noise"]["noise_rate"] == 0.2
    assert (tmp_path / "demos" / "metadata.json").exists()
    cfg = compose_config("bc", ["env=gym:Pendulum-v1", "demos.noise_rate=0.2", "demos.path=/x"])
    with pytest.raises(ValueError, match="exclude each other"):
        bc.bc_demonstrations(cfg, SimpleNamespace(dir=tmp_path))


# --- a real hydra multirun -----------------------------------------------------------------------
@pytest.mark.parametrize("n_jobs", [1, pytest.param(2, marks=pytest.mark.slow)])
def test_hydra_multirun_jobs_land_in_distinct_folders(tmp_path, n_jobs):
    """``-m`` with the joblib launcher (n_jobs=1 runs the jobs in this process one by one, 2 in
    loky worker processes): one folder per job under hydra.sweep.dir, which gather finds."""
    sweep = tmp_path / "sweep"
    args = [sys.executable, str(BC), "-m", "seed=0,1", "updates=5", "eval_every=5", "checkpoint_every=5",
            "logger=none", "progress=false", f"runs_root={tmp_path / 'runs'}", f"hydra.sweep.dir={sweep}",
            "hydra/launcher=joblib", f"hydra.launcher.n_jobs={n_jobs}"]
    done = subprocess.run(args, cwd=tmp_path, env={**os.environ, "WANDB_MODE": "disabled", "OMP_NUM_THREADS": "1"},
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]
    folders = sorted(p.parent for p in sweep.rglob("metrics.json"))
    assert [f.name for f in folders] == ["0-seed0", "1-seed1"]
    for folder, seed in zip(folders, (0, 1)):
        metrics = json.loads((folder / "metrics.json").read_text())
        assert metrics["seed"] == seed and Path(metrics["run_dir"]) == folder.resolve()
        assert Path(metrics["config"]) == (folder / "config.yaml").resolve()
    assert (sweep / "multirun.yaml").exists() and not (tmp_path / "runs").exists()
    rows = gather(sweep, by=["seed"])
    assert [(r["seed"], r["n"]) for r in rows] == [(0, 1), (1, 1)]


def fake_curve(folder, steps, values, axis="env_steps"):
    scalars = folder / "logs" / "scalars"
    for name, rows in {"eval/return_mean": zip(steps, values), f"train/{axis}": zip(steps, steps)}.items():
        (scalars / name).parent.mkdir(parents=True, exist_ok=True)
        (scalars / f"{name}.csv").write_text("".join(f"{s},{v}\n" for s, v in rows))
    return folder


def _xlabels(monkeypatch):
    """The x labels of the figures ilrl.sweep saves from now on."""
    import ilrl.sweep

    labels, save = [], ilrl.sweep._save_figure
    monkeypatch.setattr(ilrl.sweep, "_save_figure", lambda fig, *a, **k: (labels.append(fig.axes[0].get_xlabel()),
                                                                         save(fig, *a, **k))[1])
    return labels


def test_curves_are_read_from_the_logged_axis_and_plotted(tmp_path, monkeypatch):
    from ilrl.cli import main
    from ilrl.sweep import plot_curves, read_curve, run_axis

    on_policy = [fake_curve(tmp_path / f"ppo{i}", [2048, 4096, 6144], [1.0 + i, 2.0, 3.0]) for i in range(2)]
    off_policy = fake_curve(tmp_path / "dac", [1000, 2000], [5.0, 6.0])
    steps, values = read_curve(on_policy[0])
    assert steps.tolist() == [2048, 4096, 6144] and values.tolist() == [1.0, 2.0, 3.0]
    assert run_axis(off_policy) == "env_steps"
    labels = _xlabels(monkeypatch)
    out = plot_curves({"ppo": on_policy, "dac": [off_policy]}, tmp_path / "c.png", hlines={"expert": 6})
    assert out.exists() and out.stat().st_size > 0 and labels == ["env steps"]
    bc = fake_curve(tmp_path / "bc", [64, 128], [1.0, 2.0], axis="samples_seen")
    assert main(["curves", str(tmp_path / "d.png"), "--group", "bc", str(bc)]) == 0
    assert labels[-1] == "demonstration samples seen"
    (off_policy / "logs" / "scalars" / "train" / "env_steps.csv").unlink()
    with pytest.raises(SweepError, match="train/env_steps"):
        run_axis(off_policy)
    with pytest.raises(SweepError, match="logger=csv"):
        read_curve(tmp_path / "missing")
