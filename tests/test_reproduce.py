"""The results registry (experiments/registry/*.yaml) and ``ilrl reproduce``: the schema's errors,
a drifted row failing ``--check``, a holding one passing, ``--update`` rewriting atomically, and the
pages' tables equal to what the registry generates."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from ilrl import reproduce as rp
from ilrl.cli import main as cli

ROOT = Path(__file__).resolve().parents[1]

# A fake command: writes metrics.json with return_mean = seed + OFFSET (argv: OFFSET, seed, run_dir).
FAKE = (f"{sys.executable} -c \"import json, pathlib, sys; o, s, d = sys.argv[1:]; "
        "pathlib.Path(d, 'metrics.json').write_text(json.dumps({'return_mean': float(s) + float(o)}))\"")


def _row(**change) -> dict:
    row = {"label": "fake", "command": FAKE + " 10 {seed}", "run_args": "{run_dir}", "seeds": [0, 1],
           "metric": {"key": "return_mean"}, "value": {"mean": 10.5, "std": 0.7071}, "per_seed": [10.0, 11.0],
           "tolerance": 0.1, "commit": "abc1234", "tags": ["cheap"], "duration_s": 2.0}
    row.update(change)
    return row


def _repo(tmp_path: Path, rows: dict, tables: dict | None = None, page: str | None = None) -> Path:
    (tmp_path / "experiments" / "registry").mkdir(parents=True)
    data = {"study": "toy", "rows": rows}
    if tables:
        data["tables"] = tables
    (tmp_path / "experiments" / "registry" / "toy.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    if page is not None:
        (tmp_path / "docs").mkdir()
        (tmp_path / "docs" / "page.md").write_text(page)
    return tmp_path


def _load_row(row: dict, tmp_path: Path):
    return rp.load_study(_repo(tmp_path, {"r": row}) / "experiments" / "registry" / "toy.yaml")


@pytest.mark.parametrize("change, message", [
    ({"tolerence": 0.1}, "unknown field 'tolerence' (did you mean 'tolerance'?)"),
    ({"seeds": [0, 1.5]}, "seeds: expects a list of integers"),
    ({"seeds": []}, "seeds: expects a list of integers"),
    ({"per_seed": [1.0]}, "per_seed: 1 values for 2 seeds"),
    ({"tolerance": -1}, "tolerance: expects a number >= 0"),
    ({"metric": {"key": "x", "aggregate": "median"}}, "metric.aggregate: expects one of last, last_k"),
    ({"metric": {"aggregate": "last_k"}}, "metric.k: expects an integer >= 1"),
    ({"metric": {"kee": "x"}}, "metric.kee: unknown field (did you mean 'key'?)"),
    ({"value": {"mean": "high"}}, "value: expects a mapping with a number mean"),
    ({"robust": {"k": 0}}, "robust.k: expects an integer >= 1"),
    ({"tags": "cheap"}, "tags: expects a list of strings"),
    ({"reproducible": "no"}, "reproducible: expects true or false"),
    ({"spot_checks": [{"commit": "c", "seeds": [5], "per_seed": [1.0]}]}, "spot_checks[0]: expects {commit, seeds"),
    ({"spot_checks": [{"commit": "c", "seeds": [0]}]}, "spot_checks[0]: expects {commit, seeds"),
])
def test_a_bad_field_is_named(tmp_path, change, message):
    with pytest.raises(rp.RegistryError) as error:
        _load_row(_row(**change), tmp_path)
    assert "row 'r'" in str(error.value) and message in str(error.value)


def test_a_missing_field_and_a_bad_table_are_named(tmp_path):
    row = _row()
    del row["commit"]
    with pytest.raises(rp.RegistryError, match="row 'r': missing commit"):
        _load_row(row, tmp_path / "a")
    bad = {"t": {"columns": [{"header": "x", "field": "meen"}], "rows": ["r"]}}
    with pytest.raises(rp.RegistryError, match="table 't': columns\\[0\\]: unknown field 'meen' \\(did you mean 'mean'"):
        rp.load_study(_repo(tmp_path / "b", {"r": _row()}, bad) / "experiments" / "registry" / "toy.yaml")
    missing = {"t": {"columns": [{"header": "x", "field": "mean"}], "rows": ["s"]}}
    with pytest.raises(rp.RegistryError, match="table 't': rows: no row 's'"):
        rp.load_study(_repo(tmp_path / "c", {"r": _row()}, missing) / "experiments" / "registry" / "toy.yaml")


def _reproduce(repo: Path, *args: str) -> int:
    return cli(["reproduce", "--root", str(repo), "--out", str(repo / "runs"), "--no-progress", *args])


def test_a_holding_row_passes_the_check(tmp_path, capsys):
    repo = _repo(tmp_path, {"r": _row()})
    assert _reproduce(repo, "--check") == 0
    out = capsys.readouterr().out
    assert "| toy:r | 10.5 | 10.5 | +0 | 0.1 |" in out and "1 holds, 0 drifted, 0 failed" in out


def test_a_drifted_row_fails_the_check(tmp_path, capsys):
    repo = _repo(tmp_path, {"r": _row(command=FAKE + " 12 {seed}"), "ok": _row()})
    assert _reproduce(repo, "--check") == 1
    out = capsys.readouterr().out
    assert "| toy:r | 10.5 | 12.5 | +2 | 0.1 |" in out and "drifted" in out and "1 holds, 1 drifted" in out
    # without --check the table is printed and the exit status is 0
    assert _reproduce(repo, "--row", "r") == 0


def test_a_failing_command_fails_the_check(tmp_path, capsys):
    repo = _repo(tmp_path, {"r": _row(command=f"{sys.executable} -c \"raise SystemExit(3)\" {{seed}}")})
    assert _reproduce(repo, "--check") == 1
    assert "failed: exit status 3" in capsys.readouterr().out


def test_rows_are_selected_by_study_row_and_tag(tmp_path, capsys):
    repo = _repo(tmp_path, {"a": _row(), "b": _row(command=FAKE + " 11 {seed}", tags=["slow"], duration_s=600.0)})
    studies = rp.load_registry(repo)
    assert [r.id for r in rp.select_rows(studies, tag=["slow"])] == ["b"]
    assert [r.id for r in rp.select_rows(studies, row=["toy:a"])] == ["a"]
    assert rp.estimate_s(rp.select_rows(studies), jobs=2) == 301.0  # two 300 s seeds of b, one on each slot
    with pytest.raises(rp.RegistryError, match="--study dors: no such study"):
        rp.select_rows(studies, study=["dors"])
    assert _reproduce(repo, "--list", "--tag", "slow") == 0
    assert "recorded wall time 10.0 min" in capsys.readouterr().out


def test_a_spot_check_runs_some_seeds_against_the_recorded_spread(tmp_path, capsys, monkeypatch):
    # seed 0 re-runs at 10.9: not its own recorded 10.0, but within the seeds' range 10.0-11.0
    spot = FAKE.replace("float(s) + float(o)", "float(o) + 0.9 + float(s)") + " 10 {seed}"
    repo = _repo(tmp_path, {"r": _row(command=spot), "far": _row(command=FAKE + " 12 {seed}"),
                            "other": _row(seeds=[3], per_seed=[13.0]),
                            "whole": _row(command=FAKE + " 10 0", per_seed=None, value={"mean": 10.0})},
                 {"t": {"columns": [{"header": "check", "template": "seed {spot.seeds}: {spot.per_seed} at {spot.commit}",
                                     "otherwise": "none"}], "rows": ["r", "other"]}},
                 page="<!-- registry:toy:t -->\n<!-- /registry -->\n")
    assert _reproduce(repo, "--seeds", "0", "--check") == 1  # 'far' drifted
    out = capsys.readouterr().out
    assert "3 rows, 3 runs (a spot check of seed 0)" in out  # 'other' has no seed 0: skipped
    assert "| toy:r (seed 0) | 10 to 11 | 10.9 |" in out and "| toy:far (seed 0) | 10 to 11 | 12 |" in out
    assert not (repo / "runs" / "toy" / "r" / "seed1").exists()
    monkeypatch.setattr(rp, "current_commit", lambda root=".": "def5678")
    assert _reproduce(repo, "--seeds", "0", "--row", "r", "--row", "whole", "--update") == 0
    whole = rp.load_study(repo / "experiments" / "registry" / "toy.yaml").rows["whole"]
    # a command that runs every seed at once runs whole, and is recorded as a check of them all
    assert whole.value["mean"] == 10.0 and whole.spot_checks == [{"commit": "def5678", "seeds": [0, 1], "per_seed": [10.0]}]
    row = rp.load_study(repo / "experiments" / "registry" / "toy.yaml").rows["r"]
    # the row's own figure stays as measured; the check is recorded beside it
    assert row.per_seed == [10.0, 11.0] and row.commit == "abc1234"
    assert row.spot_checks == [{"commit": "def5678", "seeds": [0], "per_seed": [10.9]}]
    assert (repo / "docs" / "page.md").read_text().splitlines()[3:5] == ["| seed 0: 10.9 at def5678 |", "| none |"]
    # a second check of the same seeds at the same commit merges into the first
    assert _reproduce(repo, "--seeds", "0", "--row", "r", "--update") == 0
    assert len(rp.load_study(repo / "experiments" / "registry" / "toy.yaml").rows["r"].spot_checks) == 1


def test_update_rewrites_the_rows_it_ran_atomically(tmp_path, monkeypatch):
    repo = _repo(tmp_path, {"r": _row(command=FAKE + " 12 {seed}"), "other": _row(tags=["slow"])},
                 {"t": {"columns": [{"header": "m", "template": "{mean:.2f} ± {std:.2f} at {commit}"}], "rows": ["r"]}},
                 page="# Page\n\n<!-- registry:toy:t -->\nstale\n<!-- /registry -->\n\nafter\n")
    before = (repo / "experiments" / "registry" / "toy.yaml").read_text()
    writes = []
    real = rp.save_study

    def spy(study):
        writes.append(study.path)
        return real(study)

    monkeypatch.setattr(rp, "save_study", spy)
    monkeypatch.setattr(rp, "current_commit", lambda root=".": "def5678")
    assert _reproduce(repo, "--update", "--tag", "cheap", "--jobs", "2") == 0
    study = rp.load_study(repo / "experiments" / "registry" / "toy.yaml")
    row = study.rows["r"]
    assert row.per_seed == [12.0, 13.0] and row.value["mean"] == 12.5 and row.commit == "def5678"
    assert study.rows["other"].commit == "abc1234"  # not selected, not touched
    assert writes == [repo / "experiments" / "registry" / "toy.yaml"]
    # atomic: no temporary file left beside it, and the file was replaced, not edited in place
    assert [p.name for p in (repo / "experiments" / "registry").iterdir()] == ["toy.yaml"]
    assert (repo / "experiments" / "registry" / "toy.yaml").read_text() != before
    assert "| 12.50 ± 0.71 at def5678 |" in (repo / "docs" / "page.md").read_text()
    assert (repo / "docs" / "page.md").read_text().endswith("<!-- /registry -->\n\nafter\n")
    assert rp.check_tables(repo) == []


def test_a_failed_write_leaves_the_file_as_it_was(tmp_path, monkeypatch):
    repo = _repo(tmp_path, {"r": _row()})
    path = repo / "experiments" / "registry" / "toy.yaml"
    before = path.read_text()
    study = rp.load_study(path)
    study.rows["r"].commit = "0000000"

    def broken(*args, **kwargs):
        raise OSError("disk full")

    monkeypatch.setattr("os.replace", broken)
    with pytest.raises(OSError):
        rp.save_study(study)
    assert path.read_text() == before and [p.name for p in path.parent.iterdir()] == ["toy.yaml"]


def test_a_stale_table_is_found(tmp_path):
    repo = _repo(tmp_path, {"r": _row()}, {"t": {"columns": [{"header": "m", "field": "mean", "format": ".1f"}],
                                                 "rows": ["r"]}},
                 page="<!-- registry:toy:t -->\n| m |\n|---|\n| 9.9 |\n<!-- /registry -->\n")
    assert rp.check_tables(repo) == ["docs/page.md"]
    rp.write_tables(repo)
    assert rp.check_tables(repo) == []
    assert "| 10.5 |" in (repo / "docs" / "page.md").read_text()


def test_the_last_k_evaluations(tmp_path):
    run = tmp_path / "run"
    (run / "logs" / "scalars" / "eval").mkdir(parents=True)
    (run / "logs" / "scalars" / "eval" / "return_mean.csv").write_text("1,10\n2,20\n3,14\n4,16\n")
    assert rp.final_score(run, k=3) == pytest.approx((20 + 14 + 16) / 3)
    assert rp.final_score(run, k=10) == pytest.approx(15.0)
    row = rp.Row.from_dict("r", _row(metric={"aggregate": "last_k", "k": 2}))
    assert rp.read_metric(row, run) == pytest.approx(15.0)


def test_the_registry_loads_and_the_pages_equal_it():
    studies = rp.load_registry(ROOT)
    assert {"doors"} <= set(studies)
    for study in studies.values():
        for row in study.rows.values():
            assert row.tags, f"{study.name}:{row.id} has no tags (cheap or slow)"
            assert "cheap" in row.tags or "slow" in row.tags, f"{study.name}:{row.id}: neither cheap nor slow"
    stale = rp.check_tables(ROOT, studies)
    assert not stale, f"tables differ from the registry in {stale}: run `ilrl reproduce --tables`"


def test_every_block_names_a_table():
    text = "\n".join(p.read_text() for p in rp._pages(ROOT))
    blocks = rp.START.findall(text)
    assert blocks and text.splitlines().count(rp.END) == len(blocks)


def test_the_command_line_reports_a_bad_registry(tmp_path):
    repo = _repo(tmp_path, {"r": _row(tolerance="tight")})
    done = subprocess.run([sys.executable, "-m", "ilrl", "reproduce", "--root", str(repo), "--list"],
                          capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 2 and "row 'r': tolerance: expects a number >= 0" in done.stderr


def test_rows_sharing_a_run_run_it_once(tmp_path, capsys):
    # two rows read two keys of one command's metrics.json: one run, counted once in the estimate
    shared = {"command": FAKE + " 10 0", "seeds": [0], "per_seed": None, "value": {"mean": 10.0}, "duration_s": 30.0}
    repo = _repo(tmp_path, {"a": _row(**shared), "b": _row(**shared, label="b")})
    assert not any(row.per_run for row in rp.load_registry(repo)["toy"].rows.values())
    assert rp.estimate_s(rp.select_rows(rp.load_registry(repo))) == 30.0
    assert _reproduce(repo, "--check") == 0
    out = capsys.readouterr().out
    assert "2 rows, 1 runs" in out and "2 holds" in out
    assert sorted(p.name for p in (repo / "runs" / "toy").iterdir()) == ["a"]


def test_a_cheap_registry_row_holds_on_the_current_code(tmp_path):
    # MaxEnt IRL on the Doors grid with cell features: one exact solve, the registry's quick check
    code = cli(["reproduce", "--root", str(ROOT), "--study", "tabular", "--row", "maxent-cells", "--check",
                "--out", str(tmp_path), "--no-progress"])
    assert code == 0


@pytest.mark.slow
def test_the_cheap_rows_hold_on_the_current_code(tmp_path):
    # every row tagged cheap (the Doors table, the tabular rates, BC, DAgger, ...): minutes
    code = cli(["reproduce", "--root", str(ROOT), "--tag", "cheap", "--check", "--out", str(tmp_path), "--no-progress"])
    assert code == 0


# A fake run with CSV logs: evaluations 10, 14, 12, 16 (+ seed), the last one in metrics.json.
FAKE_LOGS = (f"{sys.executable} -c \"import json, pathlib, sys; s, d = float(sys.argv[1]), pathlib.Path(sys.argv[2]); "
             "(d / 'logs/scalars/eval').mkdir(parents=True); "
             "(d / 'logs/scalars/eval/return_mean.csv').write_text(''.join(f'{i},{v + s}\\\\n' for i, v in enumerate([10, 14, 12, 16]))); "
             "(d / 'metrics.json').write_text(json.dumps({'return_mean': 16 + s}))\"")


def test_the_robust_figure_is_the_mean_of_the_last_k_evaluations(tmp_path):
    repo = _repo(tmp_path, {"r": _row(command=FAKE_LOGS + " {seed}", value={"mean": 16.5}, per_seed=[16.0, 17.0],
                                      robust={"k": 3})})
    assert _reproduce(repo, "--update") == 0
    row = rp.load_registry(repo)["toy"].rows["r"]
    assert row.per_seed == [16.0, 17.0]
    assert row.robust["per_seed"] == [14.0, 15.0] and row.robust["value"]["mean"] == 14.5
    # the check compares both figures: a robust mean that moved is a drift
    study = rp.load_registry(repo)["toy"]
    study.rows["r"].robust["value"]["mean"] = 12.0
    rp.save_study(study)
    assert _reproduce(repo, "--check") == 1


def test_the_commit_is_dirty_for_code_changes_not_for_what_update_writes(tmp_path):
    def git(*args):
        subprocess.run(["git", "-c", "user.email=t@t", "-c", "user.name=t", *args], cwd=tmp_path, check=True,
                       capture_output=True)

    repo = _repo(tmp_path, {"r": _row()}, page="# Page\n")
    (repo / "recipe.py").write_text("x = 1\n")
    git("init", "-q")
    git("add", "-A")
    git("commit", "-qm", "start")
    clean = rp.current_commit(repo)
    assert len(clean) >= 7 and not clean.endswith("+dirty")
    (repo / "experiments" / "registry" / "toy.yaml").write_text("changed\n")
    (repo / "docs" / "page.md").write_text("# Page, rewritten\n")
    assert rp.current_commit(repo) == clean  # the registry and the pages, as --update writes them
    (repo / "recipe.py").write_text("x = 2\n")
    assert rp.current_commit(repo) == clean + "+dirty"


# A fake recipe: key=value arguments, appends them to run_dir/calls.txt, exits 1 while a file 'stop'
# lies beside the run folders, else writes metrics.json with return_mean = 10 + seed.
RECIPE = (f"{sys.executable} -c \"import json, pathlib, sys; kv = dict(a.split('=', 1) for a in sys.argv[1:]); "
          "d = pathlib.Path(kv['run_dir']); open(d / 'calls.txt', 'a').write(' '.join(sys.argv[1:]) + chr(10)); "
          "sys.exit(1) if (d.parent / 'stop').exists() else "
          "(d / 'metrics.json').write_text(json.dumps({'return_mean': 10.0 + float(kv['seed'])}))\"")


def test_resume_keeps_finished_runs_and_continues_interrupted_ones(tmp_path, capsys):
    repo = _repo(tmp_path, {"r": _row(command=RECIPE + " seed={seed}", run_args="run_dir={run_dir}")})
    folders = repo / "runs" / "toy" / "r"
    folders.mkdir(parents=True)
    (folders / "stop").touch()  # the first call is interrupted
    assert _reproduce(repo, "--check") == 1

    def calls(seed: int) -> list[str]:
        return (folders / f"seed{seed}" / "calls.txt").read_text().splitlines()

    (folders / "stop").unlink()
    assert _reproduce(repo, "--check", "--resume") == 0
    # the interrupted run kept its folder and was continued with resume=true
    assert calls(0) == [f"seed=0 run_dir={folders / 'seed0'}", f"seed=0 run_dir={folders / 'seed0'} resume=true"]
    assert _reproduce(repo, "--check", "--resume") == 0
    assert len(calls(0)) == 2 and len(calls(1)) == 2  # finished with the same command: not run again
    assert "1 holds" in capsys.readouterr().out
    # without --resume, a run starts over in an emptied folder
    assert _reproduce(repo, "--check") == 0
    assert calls(0) == [f"seed=0 run_dir={folders / 'seed0'}"]
    # with --resume, a changed command starts over too
    changed = {"study": "toy", "rows": {"r": _row(command=RECIPE + " seed={seed} extra=1", run_args="run_dir={run_dir}")}}
    (repo / "experiments" / "registry" / "toy.yaml").write_text(yaml.safe_dump(changed, sort_keys=False))
    assert _reproduce(repo, "--check", "--resume") == 0
    assert calls(0) == [f"seed=0 extra=1 run_dir={folders / 'seed0'}"]
