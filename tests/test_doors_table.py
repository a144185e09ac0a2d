import json

import pytest

from ilrl.doors_table import ROWS, main, markdown_table


def test_main_job_writes_table_json_and_plot(tmp_path):
    results = main(seeds=2, out_dir=tmp_path, rows=["Expert (scripted)", "BC, grid encoding"],
                   extra=["updates=50", "eval_every=25", "logger=none"])
    assert [r["label"] for r in results] == ["Expert (scripted)", "BC, grid encoding"]
    assert results[0]["return_mean"] == pytest.approx(16.33, abs=0.005) and results[0]["n_seeds"] == 2
    assert len(results[1]["per_seed"]) == 2
    on_disk = json.loads((tmp_path / "table.json").read_text())
    assert on_disk[1]["per_seed"] == results[1]["per_seed"]
    assert (tmp_path / "table.png").stat().st_size > 0
    assert "| BC, grid encoding |" in (tmp_path / "table.md").read_text()
    # only what the table needs stays: the runs' metrics and logs, not their checkpoints
    assert (tmp_path / "runs" / "BC_grid_encoding" / "seed1" / "metrics.json").exists()
    assert not list((tmp_path / "runs").rglob("checkpoints"))


def test_main_job_shows_one_bar_over_every_training_step_and_keeps_checkpoints_when_asked(tmp_path, monkeypatch):
    import ilrl.doors_table

    bars = []

    class Bar:  # what the job's tqdm bar is given
        def __init__(self, total, **kwargs):
            self.total, self.n = total, 0
            bars.append(self)

        def update(self, n=1):
            self.n += n

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            return False

    monkeypatch.setattr(ilrl.doors_table, "tqdm", type("tqdm", (Bar,), {"write": staticmethod(lambda text: None)}))
    main(seeds=2, out_dir=tmp_path, rows=["Expert (scripted)", "BC, grid encoding"],
         extra=["updates=30", "eval_every=30", "logger=none"], keep_checkpoints=True)
    (bar,) = bars
    assert bar.total == bar.n == 2 * 30
    assert len(list((tmp_path / "runs").rglob("checkpoints"))) == 2


def test_default_rows_are_the_quick_ones():
    labels = [r.label for r in ROWS if r.default]
    assert "Expert (scripted)" in labels and not any("PPO" in label for label in labels)
    assert markdown_table([]).count("\n") == 2
