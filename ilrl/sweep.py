"""Gathering a sweep: every ``metrics.json`` under a folder, grouped by config keys, summarised
per group (runs, mean, std, interquartile mean with a bootstrap confidence interval) into a CSV
file, a Markdown table and a plot.

    ilrl gather runs/multirun/bc/20250101-120000 --by demos.noise_rate --x demos.noise_rate

A run is a folder with ``metrics.json`` (written by :meth:`ilrl.run.Run.finish`: the final
evaluation's metrics, the counters, ``seed``, ``config``, ``run_dir``); its ``config`` entry is the
path of the run's resolved ``config.yaml``, from which the group-by keys are read (dotted: ``env``,
``method``, ``demos.noise_rate``). The seeds are the replicates: ``seed`` is never a group key
unless asked for. Any folder tree works (a hydra multirun, ``recipes/rilco/compare.py``'s
``runs/``, hand-made ones); folders without ``metrics.json`` (unfinished runs) are skipped.

**IQM** (Agarwal et al. 2021, "Deep RL at the edge of the statistical precipice"): the mean of
the middle 50% of the per-run values, computed as the ``rliable`` library computes it:
``scipy.stats.trim_mean(x, 0.25)``, which drops ``floor(n / 4)`` whole runs from each end (n = 3
keeps all three, n = 5 drops one from each end).

**Confidence interval**: ``scipy.stats.bootstrap`` with ``method="percentile"`` (rliable's default
method) over runs: resampled with replacement, 2000 resamples drawn from
``numpy.random.default_rng(seed)``, so the same runs give the same interval (rliable draws 50,000
by default; the endpoints of two bootstraps differ by their Monte Carlo error). Stratified when
asked (``stratify=["env"]``: each env's runs resampled within that env, as rliable resamples runs
within each task). What TorchRL lacks: TorchRL has no sweep gathering.

Example:
    >>> iqm([1.0, 2.0, 3.0, 4.0]), iqm([1.0, 2.0, 3.0, 4.0, 100.0])
    (2.5, 3.0)
    >>> low, high = bootstrap_ci([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0], seed=0)
    >>> bool(low <= iqm([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]) <= high)
    True
"""

from __future__ import annotations

import csv
import json
import math
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path

import numpy as np
from scipy.stats import bootstrap, trim_mean

from ilrl.config import AXIS_LABELS, flatten
from ilrl.io import atomic_write_text

# run-machinery keys (ilrl.run.RUN_DEFAULTS) and the seed: never picked as group keys automatically
NOT_GROUPED = frozenset({"seed", "demos.seed", "run_dir", "runs_root", "resume", "logger", "wandb_mode",
                         "checkpoint_every", "keep_checkpoints", "progress", "key_metric", "project", "group",
                         "tags", "run_name", "record_video"})
SECOND_METRIC = "normalized_return"


class SweepError(ValueError):
    """A sweep folder that cannot be gathered: no runs, a run without a group-by key or metric."""


# --- statistics ----------------------------------------------------------------------------------
def iqm(values: Iterable[float]) -> float:
    """Interquartile mean of ``values``: ``scipy.stats.trim_mean(values, 0.25)``, rliable's IQM.

    Example:
        >>> iqm([5.0]), iqm([4.0, 1.0, 3.0, 2.0]), iqm([1.0, 2.0, 3.0, 4.0, 100.0])
        (5.0, 2.5, 3.0)
    """
    x = np.asarray(list(values), dtype=float)
    if x.size == 0:
        raise ValueError("the IQM of no values is undefined")
    return float(trim_mean(x, IQM_CUT))


IQM_CUT = 0.25  # the share of runs trimmed from each end


def _statistic(statistic: str | Callable) -> Callable:
    """``statistic`` as a function of an array [..., n] reducing the last axis."""
    if statistic == "iqm":
        return lambda x: trim_mean(x, IQM_CUT, axis=-1)
    if statistic == "mean":
        return lambda x: np.mean(x, axis=-1)
    if statistic == "median":
        return lambda x: np.median(x, axis=-1)
    if callable(statistic):
        return lambda x: np.apply_along_axis(statistic, -1, x)
    raise ValueError(f"statistic must be 'iqm', 'mean', 'median' or a function, got {statistic!r}")


def bootstrap_ci(
    values: Sequence[float],
    statistic: str | Callable = "iqm",
    *,
    n_resamples: int = 2000,
    confidence: float = 0.95,
    seed: int = 0,
    strata: Sequence | None = None,
) -> tuple[float, float]:
    """Percentile bootstrap confidence interval of ``statistic`` over the runs ``values``
    (``scipy.stats.bootstrap``, ``method="percentile"``, as rliable's interval estimates).

    Each resample draws, with replacement, as many runs as there are, from within each stratum
    when ``strata`` (one label per value) is given (the strata are scipy's independent samples);
    the interval is the (1 - confidence) / 2 and (1 + confidence) / 2 percentiles of the statistic
    over ``n_resamples`` resamples drawn by ``numpy.random.default_rng(seed)``. A stratum of one
    run is the same run in every resample.

    Example:
        >>> bootstrap_ci([3.0])
        (3.0, 3.0)
        >>> bootstrap_ci([1.0, 2.0, 4.0, 8.0], seed=1) == bootstrap_ci([1.0, 2.0, 4.0, 8.0], seed=1)
        True
    """
    x = np.asarray(values, dtype=float)
    if x.ndim != 1 or len(x) == 0:
        raise ValueError("bootstrap_ci needs a non-empty 1-d sequence of values")
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    labels = np.zeros(len(x), dtype=int) if strata is None else np.unique(np.asarray(strata, dtype=str),
                                                                           return_inverse=True)[1]
    if len(labels) != len(x):
        raise ValueError(f"strata has {len(labels)} labels for {len(x)} values")
    reduce = _statistic(statistic)
    groups = [x[labels == label] for label in np.unique(labels)]
    fixed = np.concatenate([group for group in groups if len(group) == 1] or [np.empty(0)])
    resampled = tuple(group for group in groups if len(group) > 1)
    if not resampled:  # scipy resamples samples of two or more; one run per stratum never varies
        value = float(reduce(x))
        return value, value

    def pooled(*samples, axis=-1):
        runs = np.concatenate(samples, axis=axis)
        constant = np.broadcast_to(fixed, (*runs.shape[:-1], len(fixed)))
        return reduce(np.concatenate([runs, constant], axis=-1))

    result = bootstrap(resampled, pooled, n_resamples=n_resamples, confidence_level=confidence,
                       method="percentile", vectorized=True, rng=np.random.default_rng(seed))
    low, high = result.confidence_interval
    return float(low), float(high)


def summarize(values: Sequence[float], *, n_resamples: int = 2000, confidence: float = 0.95, seed: int = 0,
              strata: Sequence | None = None) -> dict:
    """``mean``, ``std`` (over runs, ddof 1; NaN for one run), ``iqm`` and its bootstrap ``ci_low``/``ci_high``."""
    x = np.asarray(values, dtype=float)
    low, high = bootstrap_ci(x, "iqm", n_resamples=n_resamples, confidence=confidence, seed=seed, strata=strata)
    return {"mean": float(x.mean()), "std": float(x.std(ddof=1)) if len(x) > 1 else math.nan,
            "iqm": iqm(x), "ci_low": low, "ci_high": high}


# --- runs ----------------------------------------------------------------------------------------
def config_value(config: Mapping, key: str):
    """The value of the dotted ``key`` (``demos.noise_rate``) in a nested config; KeyError if absent."""
    node = config
    for i, part in enumerate(key.split(".")):
        if not isinstance(node, Mapping) or part not in node:
            raise KeyError(".".join(key.split(".")[: i + 1]))
        node = node[part]
    return node


def _hashable(value):
    if isinstance(value, list):
        return tuple(_hashable(v) for v in value)
    if isinstance(value, Mapping):
        return tuple(sorted((k, _hashable(v)) for k, v in value.items()))
    return value


def _config_path(metrics: Mapping, metrics_path: Path) -> Path:
    """The run's config: metrics.json's ``config`` (relative to the run folder if relative),
    else the ``config.yaml`` beside metrics.json (a sweep folder moved since it ran)."""
    named = metrics.get("config")
    if named:
        path = Path(named)
        path = path if path.is_absolute() else metrics_path.parent / path
        if path.exists():
            return path
    beside = metrics_path.parent / "config.yaml"
    if beside.exists():
        return beside
    raise SweepError(f"run {metrics_path.parent}: its config {named!r} does not exist and there is no config.yaml "
                     f"beside its metrics.json")


def load_runs(root: str | os.PathLike) -> list[dict]:
    """Every run under ``root`` (a folder holding ``metrics.json``), sorted by path: dicts with
    ``dir``, ``metrics`` and ``config`` (the parsed config.yaml)."""
    import yaml

    root = Path(root)
    if not root.is_dir():
        raise SweepError(f"{root} is not a folder")
    paths = sorted(root.rglob("metrics.json"))
    if not paths:
        raise SweepError(f"no metrics.json under {root}: no finished run to gather")
    runs = []
    for path in paths:
        metrics = json.loads(path.read_text())
        config_path = _config_path(metrics, path)
        config = yaml.safe_load(config_path.read_text()) or {}
        runs.append({"dir": str(path.parent), "metrics": metrics, "config": config, "config_path": str(config_path)})
    return runs


def varying_keys(runs: Sequence[Mapping]) -> list[str]:
    """Config keys that every run has and whose values differ between runs (the seed and the
    run-machinery keys left out): the default group-by keys."""
    flats = [flatten(run["config"]) for run in runs]
    keys = sorted(set(flats[0]).intersection(*flats[1:])) if flats else []
    return [key for key in keys if key not in NOT_GROUPED and len({repr(_hashable(flat[key])) for flat in flats}) > 1]


def _sort_key(value):
    """Order of group values: null, numbers, lists (element-wise), strings."""
    if value is None:
        return (0, 0.0)
    if isinstance(value, (bool, int, float)):
        return (1, float(value))
    if isinstance(value, tuple):
        return (2, tuple(_sort_key(v) for v in value))
    return (3, str(value))


def _metric_value(run: Mapping, metric: str) -> float | None:
    """The run's ``metric`` as a finite float, else None (absent, null, NaN, not a number)."""
    value = run["metrics"].get(metric)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        return None
    return float(value)


def gather(
    root: str | os.PathLike,
    by: Sequence[str] | None = None,
    metric: str = "return_mean",
    *,
    n_resamples: int = 2000,
    confidence: float = 0.95,
    seed: int = 0,
    stratify: Sequence[str] | None = None,
) -> list[dict]:
    """One row per group of the runs under ``root`` that share the values of the config keys
    ``by`` (None: every key that varies between the runs, except the seed and run machinery).

    A row holds the group's key values (by their dotted names), ``n`` (runs), ``seeds``,
    ``runs`` (their folders) and, for ``metric`` and for ``normalized_return`` where every run
    of the group has it, ``<name>_mean``, ``_std``, ``_iqm``, ``_ci_low``, ``_ci_high`` (see
    :func:`summarize`) and ``_values`` (per run, in the order of ``runs``). Rows are sorted by the key values. Raises :class:`SweepError` when there
    is no run, a run's config lacks a group-by (or ``stratify``) key, or a run lacks ``metric``.
    """
    return group_runs(load_runs(root), by, metric, n_resamples=n_resamples, confidence=confidence, seed=seed,
                      stratify=stratify)


def group_runs(runs: Sequence[dict], by: Sequence[str] | None = None, metric: str = "return_mean", *,
               n_resamples: int = 2000, confidence: float = 0.95, seed: int = 0,
               stratify: Sequence[str] | None = None) -> list[dict]:
    """:func:`gather` on runs already loaded by :func:`load_runs`."""
    by = list(varying_keys(runs) if by is None else by)
    stratify = list(stratify or [])
    groups: dict[tuple, list[dict]] = {}
    for run in runs:
        values = []
        for key in [*by, *stratify]:
            try:
                values.append(config_value(run["config"], key))
            except KeyError as missing:
                raise SweepError(f"run {run['dir']}: its config {run['config_path']} has no key {key!r} "
                                 f"(missing {missing.args[0]!r}); group-by keys: {by}") from None
        if _metric_value(run, metric) is None:
            raise SweepError(f"run {run['dir']}: metrics.json has no finite {metric!r} "
                             f"(its keys: {sorted(run['metrics'])})")
        run["strata"] = tuple(_hashable(v) for v in values[len(by):])
        groups.setdefault(tuple(_hashable(v) for v in values[: len(by)]), []).append(run)
    rows = []
    for values in sorted(groups, key=lambda vs: tuple(_sort_key(v) for v in vs)):
        members = sorted(groups[values], key=lambda run: (_sort_key(run["metrics"].get("seed")), run["dir"]))
        row = {**dict(zip(by, values)), "n": len(members),
               "seeds": [run["metrics"].get("seed", run["config"].get("seed")) for run in members],
               "runs": [run["dir"] for run in members]}
        for name in dict.fromkeys([metric, SECOND_METRIC]):
            scores = [_metric_value(run, name) for run in members]
            if any(score is None for score in scores):
                continue
            strata = [repr(run["strata"]) for run in members] if stratify else None
            stats = summarize(scores, n_resamples=n_resamples, confidence=confidence, seed=seed, strata=strata)
            row.update({f"{name}_{stat}": value for stat, value in stats.items()}, **{f"{name}_values": scores})
        rows.append(row)
    return rows


# --- outputs -------------------------------------------------------------------------------------
STATS = ("mean", "std", "iqm", "ci_low", "ci_high")


def _metrics_in(rows: Sequence[Mapping], metric: str) -> list[str]:
    return [name for name in dict.fromkeys([metric, SECOND_METRIC]) if any(f"{name}_iqm" in row for row in rows)]


def _display(value) -> str:
    if isinstance(value, tuple):
        return "[" + ", ".join(_display(v) for v in value) + "]"
    return "null" if value is None else str(value)


def _decimals(value: float) -> int:
    """Decimals to show for numbers of ``value``'s size (3 significant digits, at least one decimal)."""
    magnitude = abs(value) if math.isfinite(value) else 0.0
    return 1 if magnitude >= 100 else 2 if magnitude >= 1 else 3


def _number(value: float | None, decimals: int | None = None) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    return f"{value:.{_decimals(value) if decimals is None else decimals}f}"


def write_csv(rows: Sequence[Mapping], path: str | os.PathLike, by: Sequence[str], metric: str) -> Path:
    """One line per group: the key values, ``n``, ``seeds``, the statistics, ``runs``."""
    names = _metrics_in(rows, metric)
    fields = [*by, "n", "seeds", *(f"{name}_{stat}" for name in names for stat in STATS), "runs"]
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp")
    with open(tmp, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            line = {key: _display(row[key]) for key in by}
            line.update({k: row[k] for k in fields if k in row and k not in by})
            line["seeds"] = " ".join(str(s) for s in row["seeds"])
            line["runs"] = " ".join(row["runs"])
            writer.writerow(line)
    os.replace(tmp, path)
    return path


def markdown_table(rows: Sequence[Mapping], by: Sequence[str], metric: str, *, confidence: float = 0.95) -> str:
    """The groups as a Markdown table: keys, runs, seeds, mean ± std and IQM [CI] per metric."""
    names = _metrics_in(rows, metric)
    level = f"{confidence:.0%}"
    header = [*by, "runs", "seeds"]
    for name in names:
        header += [f"{name} mean ± std", f"{name} IQM [{level} CI]"]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] * len(by) + ["---:", "---"]
                                                             + ["---:"] * (2 * len(names))) + "|"]
    for row in rows:
        cells = [_display(row[key]) for key in by] + [str(row["n"]), ", ".join(str(s) for s in row["seeds"])]
        for name in names:
            if f"{name}_iqm" not in row:
                cells += ["–", "–"]
                continue
            digits = _decimals(row[f"{name}_mean"])  # one precision per cell
            cells += [f"{_number(row[f'{name}_mean'], digits)} ± {_number(row[f'{name}_std'], digits)}",
                      f"{_number(row[f'{name}_iqm'], digits)} [{_number(row[f'{name}_ci_low'], digits)}, "
                      f"{_number(row[f'{name}_ci_high'], digits)}]"]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot_sweep(rows: Sequence[Mapping], by: Sequence[str], metric: str, path: str | os.PathLike, *,
               x: str | None = None, title: str = "", confidence: float = 0.95) -> Path:
    """IQM of ``metric`` (and of ``normalized_return`` when gathered, in a second panel) against
    the key ``x`` (default: the first group-by key), one line per value of the other keys, with
    the bootstrap interval as a band (numeric ``x``) or error bars (categorical ``x``) and each
    run's value as a dot."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if x is None:
        x = by[0] if by else None
    if x is not None and x not in by:
        raise SweepError(f"the x key {x!r} must be one of the group-by keys {list(by)}")
    others = [key for key in by if key != x]
    names = _metrics_in(rows, metric)
    xs = [row[x] if x is not None else "all" for row in rows]
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in xs)
    categories = list(dict.fromkeys(_display(v) for v in xs))
    fig, axes = plt.subplots(1, len(names), figsize=(5.2 * len(names), 3.8), squeeze=False)
    for ax, name in zip(axes[0], names):
        lines: dict[tuple, list[Mapping]] = {}
        for row in rows:
            if f"{name}_iqm" in row:
                lines.setdefault(tuple(row[key] for key in others), []).append(row)
        for index, (line_key, members) in enumerate(lines.items()):
            members = sorted(members, key=lambda r: _sort_key(r[x]) if x is not None else 0)
            dodge = 0.0 if numeric else 0.12 * (index - (len(lines) - 1) / 2)  # categorical: side by side
            position = [float(r[x]) if numeric else categories.index(_display(r[x] if x else "all")) + dodge
                        for r in members]
            centre = np.array([r[f"{name}_iqm"] for r in members])
            low = np.array([r[f"{name}_ci_low"] for r in members])
            high = np.array([r[f"{name}_ci_high"] for r in members])
            label = ", ".join(f"{k}={_display(v)}" for k, v in zip(others, line_key)) or "IQM"
            if numeric and len(members) > 1:
                (handle,) = ax.plot(position, centre, marker="o", label=label)
                ax.fill_between(position, low, high, alpha=0.2, color=handle.get_color())
                color = handle.get_color()
            else:
                bars = ax.errorbar(position, centre, yerr=[centre - low, high - centre], marker="o", capsize=4,
                                   linestyle="-" if numeric else "none", label=label)
                color = bars[0].get_color()
            runs_x = [p for p, r in zip(position, members) for _ in r[f"{name}_values"]]
            runs_y = [v for r in members for v in r[f"{name}_values"]]
            ax.scatter(runs_x, runs_y, s=12, color=color, alpha=0.45, linewidths=0,
                       label="runs" if not others else None)
        if not numeric:
            ax.set_xticks(range(len(categories)), categories)
        ax.set_xlabel(x or "")
        ax.set_ylabel(f"{name} (IQM over runs)")
        ax.set_title(f"{name}: IQM, {confidence:.0%} bootstrap CI", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return _save_figure(fig, path, dpi=100)


def _save_figure(fig, path: str | os.PathLike, *, dpi: int) -> Path:
    """Write ``fig`` atomically (a temporary file renamed over ``path``) and close it."""
    import matplotlib.pyplot as plt

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, dpi=dpi)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def report(
    root: str | os.PathLike,
    by: Sequence[str] | None = None,
    *,
    x: str | None = None,
    metric: str = "return_mean",
    out: str | os.PathLike | None = None,
    n_resamples: int = 2000,
    seed: int = 0,
    stratify: Sequence[str] | None = None,
) -> dict:
    """:func:`gather`, then ``sweep.csv``, ``sweep.md`` and ``sweep.png`` in ``out`` (default:
    ``root``); returns the rows, the group-by keys, the Markdown table and the three paths."""
    runs_root = Path(root)
    runs = load_runs(runs_root)
    by = list(varying_keys(runs) if by is None else by)
    if x is not None and x not in by:
        raise SweepError(f"the x key {x!r} must be one of the group-by keys {by}")
    rows = group_runs(runs, by, metric, n_resamples=n_resamples, seed=seed, stratify=stratify)
    out = Path(out) if out is not None else runs_root
    out.mkdir(parents=True, exist_ok=True)
    table = markdown_table(rows, by, metric)
    n_runs = sum(row["n"] for row in rows)
    note = (f"{n_runs} runs under `{runs_root}`, grouped by {', '.join(f'`{k}`' for k in by) or 'nothing'}; "
            f"IQM = interquartile mean over runs (scipy's trim_mean(x, 0.25), as rliable), CI = percentile "
            f"bootstrap over runs (scipy.stats.bootstrap, {n_resamples} resamples, seed {seed}"
            + (f", stratified by {', '.join(stratify)}" if stratify else "") + ").\n\n")
    csv_path = write_csv(rows, out / "sweep.csv", by, metric)
    md_path = atomic_write_text(out / "sweep.md", note + table)
    png_path = plot_sweep(rows, by, metric, out / "sweep.png", x=x, title=f"{runs_root.name}: {n_runs} runs")
    return {"rows": rows, "by": list(by), "table": table, "csv": csv_path, "markdown": Path(md_path),
            "plot": png_path}


# --- learning curves -----------------------------------------------------------------------------
def read_curve(run_dir: str | os.PathLike, metric: str = "eval/return_mean") -> tuple[np.ndarray, np.ndarray]:
    """A run's logged ``metric`` against the run's axis (the CSV logger's
    ``logs/scalars/<metric>.csv``: axis value, value; see :func:`run_axis`)."""
    path = Path(run_dir) / "logs" / "scalars" / f"{metric}.csv"
    if not path.exists():
        raise SweepError(f"{path} not found: was {run_dir} run with logger=csv?")
    rows = [line.split(",") for line in path.read_text().splitlines() if line.strip()]
    return np.array([float(r[0]) for r in rows]), np.array([float(r[1]) for r in rows])


def run_axis(run_dir: str | os.PathLike) -> str:
    """What a run's CSV logs are logged against: the counter whose own column
    ``logs/scalars/train/<axis>.csv`` the run wrote, ``"env_steps"`` (env steps collected) or
    ``"samples_seen"`` (BC: demonstration samples read)."""
    folder = Path(run_dir) / "logs" / "scalars" / "train"
    for axis in AXIS_LABELS:
        if (folder / f"{axis}.csv").exists():
            return axis
    raise SweepError(f"{run_dir}: its logs have no {' or '.join(f'train/{a}' for a in AXIS_LABELS)} column, so "
                     "their axis is unknown (a run logged with logger=csv writes one)")


def plot_curves(groups: Mapping[str, Sequence[str | os.PathLike]], path: str | os.PathLike, *,
                metric: str = "eval/return_mean", hlines: Mapping[str, float] | None = None,
                title: str = "") -> Path:
    """Learning curves, one colour per group: ``groups`` maps a label to run folders; each run
    is a thin line, the groups' mean over the axis values all its runs logged a thick one. The
    x axis is what the runs' logs are logged against (:func:`run_axis`: env steps collected for
    every recipe but BC, demonstration samples seen for BC), read from the logs and named on the
    axis. ``hlines``: labelled reference levels (expert, 0.9 of expert).

    Example:
        >>> import tempfile
        >>> from pathlib import Path
        >>> run = Path(tempfile.mkdtemp())
        >>> for name, rows in {"eval/return_mean": "1000,1.5\\n2000,3.0\\n", "train/env_steps": "1000,1000\\n"}.items():
        ...     (run / "logs" / "scalars" / name).parent.mkdir(parents=True, exist_ok=True)
        ...     _ = (run / "logs" / "scalars" / f"{name}.csv").write_text(rows)
        >>> plot_curves({"gail": [run]}, run / "curves.png").name
        'curves.png'
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    axes = []
    for label, run_dirs in groups.items():
        curves = [read_curve(run_dir, metric) for run_dir in run_dirs]
        axes += [run_axis(run_dir) for run_dir in run_dirs]
        color = None
        for steps, values in curves:
            (line,) = ax.plot(steps, values, linewidth=0.8, alpha=0.45, color=color)
            color = line.get_color()
        common = sorted(set.intersection(*(set(steps.tolist()) for steps, _ in curves)))
        if common:
            mean = [np.mean([values[list(steps).index(s)] for steps, values in curves]) for s in common]
            ax.plot(common, mean, linewidth=2.2, color=color, label=f"{label} ({len(curves)} run{'' if len(curves) == 1 else 's'})")
    for name, level in (hlines or {}).items():
        ax.axhline(level, linestyle="--", linewidth=0.9, color="grey")
        ax.annotate(name, (ax.get_xlim()[0], level), fontsize=7, va="bottom", color="grey")
    ax.set_xlabel(" / ".join(AXIS_LABELS[axis] for axis in dict.fromkeys(axes)))
    ax.set_ylabel(metric)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return _save_figure(fig, path, dpi=110)
