"""The results registry: every published figure with its command, and ``ilrl reproduce``, which re-runs them.

A study's figures live in one YAML file, ``experiments/registry/<study>.yaml``. The results pages'
tables are generated from it (:func:`write_tables` rewrites the blocks between
``<!-- registry:<study>:<table> -->`` and ``<!-- /registry -->`` in the Markdown), so a page cannot
publish a figure the registry does not hold, and :func:`check_tables` tells whether the pages are up
to date. A file reads::

    study: doors
    defaults:                       # merged into every row (a row's own keys win)
      run_args: "run_dir={run_dir} progress=false"
      metric: {key: return_mean}
      tags: [doors]
    rows:
      bc-grid:
        label: BC, grid encoding
        command: python recipes/bc/bc.py policy.encoding=grid seed={seed}
        seeds: [0, 1, 2, 3, 4]
        value: {mean: 11.33, std: 0.12}
        per_seed: [11.30, 11.30, 11.30, 11.23, 11.54]
        tolerance: 0.1
        commit: 98fc41d
        duration_s: 40
        tags: [cheap]
    tables:
      bc:
        columns:
          - {header: method, field: label}
          - {header: return, field: mean, format: .2f}
        rows: [bc-grid]

A row's fields (:data:`ROW_FIELDS`):

- ``command``: the command a reader runs, with ``{seed}`` where the seed goes (a command without
  ``{seed}`` runs once and gives every seed's value, as ``ilrl main`` does). ``run_args`` is
  appended by ``ilrl reproduce`` only; it names the run folder, ``{run_dir}``.
- ``metric``: what to read from the run folder. ``file`` (default ``metrics.json``) and ``key``, a
  dotted path (``per_seed``, ``evaluation.return_mean``); a JSON list is searched for the item whose
  fields equal ``where``. ``aggregate: last`` (default) reads the key; ``aggregate: last_k`` is
  the mean of the last ``k`` logged evaluations of ``curve`` (default ``eval/return_mean``; see
  :func:`final_score`), which a single oscillating final evaluation misrepresents less.
- ``value``: ``mean`` and ``std`` over seeds (the sample standard deviation, ``n - 1``; 0 for one
  seed), ``per_seed`` the seeds' values in the order of ``seeds``.
- ``robust`` (optional): the same figure as the mean of the last ``k`` evaluations, with its own
  ``per_seed`` and ``value``; ``ilrl reproduce`` computes it from the same runs.
- ``tolerance``: how far a re-run's mean may fall from ``value.mean`` (absolute) and still hold.
- ``commit`` the figure was measured at; ``duration_s`` the re-run's wall time (for the estimate);
  ``tags`` (``cheap``: seconds to a few minutes; ``slow``: hours); ``cells``: other published text
  of the row (a paper's figure); ``note``.
- ``reproducible: false``: the figure has no recoverable command; ``ilrl reproduce`` skips it and
  the pages say so through the row's ``note``.
- ``spot_checks``: re-runs of some of the row's seeds on later code (``ilrl reproduce --seeds 0
  --update``), each ``{commit, seeds, per_seed}``; a spot check holds when each re-run value lies
  within the recorded seeds' range widened by ``tolerance``. The row's own figure is left as
  measured; a page reads the latest check through the ``spot.*`` fields.

:class:`RegistryError` names the file, the row and the field of a bad entry.
"""

from __future__ import annotations

import math
import os
import re
import shlex
import statistics
import subprocess
import sys
import time
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

__all__ = [
    "RegistryError",
    "Row",
    "Study",
    "RunResult",
    "ROW_FIELDS",
    "FIELDS",
    "load_study",
    "load_registry",
    "save_study",
    "select_rows",
    "final_score",
    "read_metric",
    "render_table",
    "write_tables",
    "check_tables",
    "reproduce",
    "check_report",
    "update_rows",
    "add_spot_check",
    "spot_seeds",
    "current_commit",
    "estimate_s",
]

REGISTRY_DIR = Path("experiments") / "registry"
AGGREGATES = ("last", "last_k")
# field -> (type description, checker); every other key of a row is an error naming the closest field.
ROW_FIELDS: dict[str, str] = {
    "label": "a string",
    "command": "a string",
    "run_args": "a string",
    "seeds": "a list of integers",
    "metric": "a mapping (file, key, where, aggregate, k, curve)",
    "value": "a mapping (mean, std)",
    "per_seed": "a list of numbers (or null for a seed not recorded)",
    "robust": "a mapping (k, curve, value, per_seed)",
    "ci": "a list [low, high]",
    "tolerance": "a number >= 0",
    "commit": "a string",
    "duration_s": "a number >= 0",
    "tags": "a list of strings",
    "cells": "a mapping of column name -> text",
    "note": "a string",
    "reproducible": "true or false",
    "spot_checks": "a list of mappings (commit, seeds, per_seed)",
}
REQUIRED = ("label", "command", "seeds", "metric", "value", "tolerance", "commit")
COLUMN_FIELDS = ("header", "field", "template", "otherwise", "of", "format", "align", "bold", "empty")
START = re.compile(r"<!-- registry:(?P<study>[\w-]+):(?P<table>[\w-]+) -->")
END = "<!-- /registry -->"


class RegistryError(ValueError):
    """A registry file, row or field that does not match the schema (the message names it).

    Example:
        >>> try:
        ...     Row.from_dict("bc", {"label": "BC"}, where="doors.yaml")
        ... except RegistryError as error:
        ...     print(str(error).splitlines()[0])
        doors.yaml: row 'bc': missing command, seeds, metric, value, tolerance, commit
    """


def _closest(key: str, known: Sequence[str]) -> str:
    import difflib

    match = difflib.get_close_matches(key, known, n=1)
    return f" (did you mean {match[0]!r}?)" if match else ""


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _spread(values: Sequence[float]) -> dict[str, float]:
    """mean and sample std (n - 1) over seeds; std 0 for one seed."""
    return {"mean": statistics.fmean(values), "std": statistics.stdev(values) if len(values) > 1 else 0.0}


@dataclass
class Row:
    """One published figure: its command over seeds, the metric read from each run, the value."""

    id: str
    label: str
    command: str
    seeds: list[int]
    metric: dict[str, Any]
    value: dict[str, float]
    tolerance: float
    commit: str
    study: str = ""
    run_args: str = ""
    per_seed: list[float | None] | None = None
    robust: dict[str, Any] | None = None
    ci: list[float] | None = None
    duration_s: float | None = None
    tags: list[str] = field(default_factory=list)
    cells: dict[str, str] = field(default_factory=dict)
    note: str = ""
    reproducible: bool = True
    spot_checks: list[dict[str, Any]] = field(default_factory=list)

    @classmethod
    def from_dict(cls, row_id: str, data: Mapping, *, where: str = "", study: str = "") -> Row:
        """Validate one row's mapping; :class:`RegistryError` names the first problems found."""
        at = f"{where}: row {row_id!r}"
        if not isinstance(data, Mapping):
            raise RegistryError(f"{at}: expects a mapping of fields, got {type(data).__name__}")
        unknown = [key for key in data if key not in ROW_FIELDS]
        if unknown:
            raise RegistryError(f"{at}: unknown field {unknown[0]!r}{_closest(unknown[0], list(ROW_FIELDS))}")
        missing = [key for key in REQUIRED if key not in data]
        if missing:
            raise RegistryError(f"{at}: missing {', '.join(missing)}")

        def bad(name: str, got) -> RegistryError:
            return RegistryError(f"{at}: {name}: expects {ROW_FIELDS.get(name.split('.')[0], '')}, got {got!r}")

        for name in ("label", "command", "commit", "run_args", "note"):
            if name in data and not isinstance(data[name], str):
                raise bad(name, data[name])
        seeds = data["seeds"]
        if not isinstance(seeds, list) or not seeds or not all(isinstance(s, int) and not isinstance(s, bool)
                                                               for s in seeds):
            raise bad("seeds", seeds)
        metric = cls._metric(data["metric"], at)
        value = data["value"]
        if not isinstance(value, Mapping) or set(value) - {"mean", "std"} or not _number(value.get("mean")) \
                or not _number(value.get("std", 0.0)):
            raise RegistryError(f"{at}: value: expects a mapping with a number mean (and std), got {value!r}")
        per_seed = data.get("per_seed")
        if per_seed is not None:
            if not isinstance(per_seed, list) or not all(v is None or _number(v) for v in per_seed):
                raise bad("per_seed", per_seed)
            if len(per_seed) != len(seeds):
                raise RegistryError(f"{at}: per_seed: {len(per_seed)} values for {len(seeds)} seeds {seeds}")
        robust = data.get("robust")
        if robust is not None:
            if not isinstance(robust, Mapping) or set(robust) - {"k", "curve", "value", "per_seed"}:
                raise bad("robust", robust)
            if not isinstance(robust.get("k"), int) or robust["k"] < 1:
                raise RegistryError(f"{at}: robust.k: expects an integer >= 1, got {robust.get('k')!r}")
            if "value" in robust and not _number(robust["value"].get("mean") if isinstance(robust["value"], Mapping)
                                                 else None):
                raise RegistryError(f"{at}: robust.value: expects a mapping with a number mean, got {robust['value']!r}")
        tolerance = data["tolerance"]
        if not _number(tolerance) or tolerance < 0:
            raise bad("tolerance", tolerance)
        duration = data.get("duration_s")
        if duration is not None and (not _number(duration) or duration < 0):
            raise bad("duration_s", duration)
        tags = data.get("tags", [])
        if not isinstance(tags, list) or not all(isinstance(t, str) for t in tags):
            raise bad("tags", tags)
        cells = data.get("cells", {})
        if not isinstance(cells, Mapping) or not all(isinstance(v, (str, int, float)) for v in cells.values()):
            raise bad("cells", cells)
        ci = data.get("ci")
        if ci is not None and (not isinstance(ci, list) or len(ci) != 2 or not all(_number(v) for v in ci)):
            raise bad("ci", ci)
        reproducible = data.get("reproducible", True)
        if not isinstance(reproducible, bool):
            raise bad("reproducible", reproducible)
        spot_checks = data.get("spot_checks", [])
        if not isinstance(spot_checks, list):
            raise bad("spot_checks", spot_checks)
        for i, check in enumerate(spot_checks):
            if not isinstance(check, Mapping) or set(check) != {"commit", "seeds", "per_seed"} \
                    or not isinstance(check["commit"], str) or not isinstance(check["seeds"], list) \
                    or not isinstance(check["per_seed"], list) or len(check["per_seed"]) not in (1, len(check["seeds"])) \
                    or not all(isinstance(v, int) and v in seeds for v in check["seeds"]) \
                    or not all(_number(v) for v in check["per_seed"]):
                raise RegistryError(f"{at}: spot_checks[{i}]: expects {{commit, seeds (some of {seeds}), per_seed "
                                    f"(one number per seed, or one pooled over them)}}, got {check!r}")
        return cls(id=row_id, label=data["label"], command=data["command"], seeds=list(seeds), metric=metric,
                   value={"mean": float(value["mean"]), "std": float(value.get("std", 0.0))},
                   tolerance=float(tolerance), commit=data["commit"], study=study, run_args=data.get("run_args", ""),
                   per_seed=list(per_seed) if per_seed is not None else None,
                   robust=dict(robust) if robust is not None else None, duration_s=duration, tags=list(tags),
                   ci=list(ci) if ci is not None else None, cells={k: str(v) for k, v in cells.items()}, note=data.get("note", ""), reproducible=reproducible,
                   spot_checks=[dict(c) for c in spot_checks])

    @staticmethod
    def _metric(metric, at: str) -> dict[str, Any]:
        if not isinstance(metric, Mapping):
            raise RegistryError(f"{at}: metric: expects {ROW_FIELDS['metric']}, got {metric!r}")
        known = ["file", "key", "ci_key", "where", "aggregate", "k", "curve"]
        unknown = [key for key in metric if key not in known]
        if unknown:
            raise RegistryError(f"{at}: metric.{unknown[0]}: unknown field{_closest(unknown[0], known)}")
        out = {"file": "metrics.json", "aggregate": "last", **metric}
        if out["aggregate"] not in AGGREGATES:
            raise RegistryError(f"{at}: metric.aggregate: expects one of {', '.join(AGGREGATES)}, "
                                f"got {out['aggregate']!r}")
        if out["aggregate"] == "last" and not isinstance(out.get("key"), str):
            raise RegistryError(f"{at}: metric.key: expects a string (the key to read), got {out.get('key')!r}")
        if out["aggregate"] == "last_k" and (not isinstance(out.get("k"), int) or out["k"] < 1):
            raise RegistryError(f"{at}: metric.k: expects an integer >= 1 with aggregate last_k, got {out.get('k')!r}")
        if "where" in out and not isinstance(out["where"], Mapping):
            raise RegistryError(f"{at}: metric.where: expects a mapping of field -> value, got {out['where']!r}")
        return out

    @property
    def per_run(self) -> bool:
        """True when the command runs once per seed (it holds ``{seed}``)."""
        return "{seed}" in self.command

    def shown_command(self) -> str:
        """The command as a page prints it: ``{seed}`` as ``S``, ``{run_dir}`` as ``runs/<study>``."""
        return self.command.replace("{seed}", "S").replace("{run_dir}", f"runs/{self.study}")

    def to_dict(self, defaults: Mapping | None = None) -> dict[str, Any]:
        """The row's fields as the file stores them (fields equal to the study's defaults left out)."""
        out: dict[str, Any] = {"label": self.label, "command": self.command}
        if self.run_args:
            out["run_args"] = self.run_args
        metric = {k: v for k, v in self.metric.items()
                  if not (k == "file" and v == "metrics.json") and not (k == "aggregate" and v == "last")}
        out.update(seeds=self.seeds, metric=metric, value=_rounded(self.value))
        if self.per_seed is not None:
            out["per_seed"] = [None if v is None else _round(v) for v in self.per_seed]
        if self.robust is not None:
            out["robust"] = {k: (_rounded(v) if k == "value" else [None if x is None else _round(x) for x in v]
                                 if k == "per_seed" else v) for k, v in self.robust.items()}
        if self.ci is not None:
            out["ci"] = [_round(v) for v in self.ci]
        out.update(tolerance=self.tolerance, commit=self.commit)
        if self.duration_s is not None:
            out["duration_s"] = round(float(self.duration_s), 1)
        for name in ("tags", "cells", "note"):
            if getattr(self, name):
                out[name] = getattr(self, name)
        if not self.reproducible:
            out["reproducible"] = False
        if self.spot_checks:
            out["spot_checks"] = [{"commit": c["commit"], "seeds": list(c["seeds"]),
                                   "per_seed": [_round(v) for v in c["per_seed"]]} for c in self.spot_checks]
        for key, default in (defaults or {}).items():
            if key == "tags":
                own = [t for t in out.get("tags", []) if t not in default]
                out.pop("tags", None)
                if own:
                    out["tags"] = own
            elif key == "metric":
                if {"file": "metrics.json", "aggregate": "last", **default} == {"file": "metrics.json",
                                                                                "aggregate": "last", **out["metric"]}:
                    del out["metric"]
            elif out.get(key) == default:
                del out[key]
        return out


def _round(value: float) -> float:
    return float(f"{value:.6g}")


def _rounded(value: Mapping) -> dict:
    return {k: _round(v) for k, v in value.items()}


@dataclass
class Study:
    """One registry file: its rows (in the file's order), tables and defaults."""

    name: str
    path: Path
    rows: dict[str, Row]
    tables: dict[str, dict[str, Any]]
    defaults: dict[str, Any] = field(default_factory=dict)
    title: str = ""


def _merge(defaults: Mapping, data: Mapping) -> dict:
    out = {**defaults, **data}
    if "tags" in defaults and "tags" in data:
        out["tags"] = list(dict.fromkeys([*defaults["tags"], *data["tags"]]))
    if isinstance(defaults.get("metric"), Mapping) and isinstance(data.get("metric"), Mapping):
        out["metric"] = {**defaults["metric"], **data["metric"]}
    return out


def load_study(path: str | os.PathLike) -> Study:
    """Read and validate one registry file (:class:`RegistryError` names the file, row and field).

    Example:
        >>> import tempfile, pathlib
        >>> path = pathlib.Path(tempfile.mkdtemp()) / "toy.yaml"
        >>> _ = path.write_text('''
        ... study: toy
        ... rows:
        ...   one:
        ...     label: a constant
        ...     command: python -c "print(1)" {seed}
        ...     seeds: [0, 1]
        ...     metric: {key: return_mean}
        ...     value: {mean: 1.0, std: 0.0}
        ...     tolerance: 0.0
        ...     commit: abc1234
        ... ''')
        >>> study = load_study(path)
        >>> study.name, list(study.rows), study.rows["one"].per_run
        ('toy', ['one'], True)
    """
    import yaml

    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as error:
        raise RegistryError(f"{path}: not valid YAML: {error}") from None
    if not isinstance(data, Mapping):
        raise RegistryError(f"{path}: expects a mapping with study, rows (and tables, defaults)")
    unknown = [key for key in data if key not in ("study", "title", "defaults", "rows", "tables")]
    if unknown:
        raise RegistryError(f"{path}: unknown top-level field {unknown[0]!r}"
                            f"{_closest(unknown[0], ['study', 'title', 'defaults', 'rows', 'tables'])}")
    name = data.get("study")
    if not isinstance(name, str) or not re.fullmatch(r"[\w-]+", name):
        raise RegistryError(f"{path}: study: expects a name (letters, digits, - or _), got {name!r}")
    defaults = data.get("defaults") or {}
    if not isinstance(defaults, Mapping) or (bad := [k for k in defaults if k not in ROW_FIELDS]):
        raise RegistryError(f"{path}: defaults: expects row fields, got {list(defaults) if isinstance(defaults, Mapping) else defaults!r}"
                            + (f" ({bad[0]!r} is not a row field)" if isinstance(defaults, Mapping) else ""))
    raw_rows = data.get("rows") or {}
    if not isinstance(raw_rows, Mapping) or not (raw_rows or data.get("tables")):
        raise RegistryError(f"{path}: rows: expects a mapping of row id -> fields")
    rows = {}
    for row_id, row in raw_rows.items():
        if not isinstance(row_id, str) or not re.fullmatch(r"[\w.-]+", row_id):
            raise RegistryError(f"{path}: row id {row_id!r}: expects letters, digits, '.', '-' or '_'")
        rows[row_id] = Row.from_dict(row_id, _merge(defaults, row) if isinstance(row, Mapping) else row,
                                     where=str(path), study=name)
    tables = data.get("tables") or {}
    if not isinstance(tables, Mapping):
        raise RegistryError(f"{path}: tables: expects a mapping of table name -> columns, rows")
    for table_name, table in tables.items():
        _check_table(table_name, table, rows, str(path))
    return Study(name=name, path=path, rows=rows, tables=dict(tables), defaults=dict(defaults),
                 title=data.get("title", ""))


def _check_table(name: str, table, rows: Mapping[str, Row], where: str) -> None:
    at = f"{where}: table {name!r}"
    if not isinstance(table, Mapping) or set(table) - {"columns", "rows"}:
        raise RegistryError(f"{at}: expects a mapping with columns and rows")
    columns = table.get("columns")
    if not isinstance(columns, list) or not columns:
        raise RegistryError(f"{at}: columns: expects a list of {{header, field}}")
    for i, column in enumerate(columns):
        if not isinstance(column, Mapping) or "header" not in column:
            raise RegistryError(f"{at}: columns[{i}]: expects a mapping with header and field, got {column!r}")
        if unknown := [k for k in column if k not in COLUMN_FIELDS]:
            raise RegistryError(f"{at}: columns[{i}].{unknown[0]}: unknown field{_closest(unknown[0], COLUMN_FIELDS)}")
        if ("field" in column) == ("template" in column):
            raise RegistryError(f"{at}: columns[{i}]: expects one of field or template, got {dict(column)!r}")
        for name in [column["field"]] if "field" in column else TEMPLATE_FIELD.findall(column["template"]):
            try:
                _check_field(name[0] if isinstance(name, tuple) else name)
            except RegistryError as error:
                raise RegistryError(f"{at}: columns[{i}]: {error}") from None
    table_rows = table.get("rows")
    if not isinstance(table_rows, list) or not table_rows:
        raise RegistryError(f"{at}: rows: expects a list of row ids")
    for entry in table_rows:
        if isinstance(entry, Mapping):
            if set(entry) - {"row", "cells"} or not isinstance(entry.get("cells", {}), Mapping):
                raise RegistryError(f"{at}: rows: an entry is a row id or {{row, cells}}, got {dict(entry)!r}")
            row_id = entry.get("row")
        else:
            row_id = entry
        if row_id is None or ":" in str(row_id):
            continue  # a line of text only, or another study's row (checked when drawn)
        for suffix in dict.fromkeys(c.get("of", "") for c in columns if _uses_row(c)):
            if f"{row_id}{suffix}" not in rows:
                raise RegistryError(f"{at}: rows: no row {row_id + suffix!r}{_closest(str(row_id) + suffix, list(rows))}")


def _dumper():
    import yaml

    class Dumper(yaml.SafeDumper):
        """Lists of numbers or short strings, and small mappings of numbers, on one line."""

    def flow_list(dumper, value):
        flow = all(isinstance(v, (int, float, type(None))) or (isinstance(v, str) and len(v) < 24) for v in value)
        return dumper.represent_sequence("tag:yaml.org,2002:seq", value, flow_style=flow)

    def flow_dict(dumper, value):
        flow = len(value) <= 4 and all(isinstance(v, (int, float, str)) and len(str(v)) < 40 for v in value.values())
        return dumper.represent_mapping("tag:yaml.org,2002:map", value, flow_style=flow)

    Dumper.add_representer(list, flow_list)
    Dumper.add_representer(dict, flow_dict)
    return Dumper


def save_study(study: Study) -> Path:
    """Write the study back to its file, atomically (a reader never sees half a file)."""
    import yaml

    from ilrl.io import atomic_write_text

    data: dict[str, Any] = {"study": study.name}
    if study.title:
        data["title"] = study.title
    if study.defaults:
        data["defaults"] = study.defaults
    data["rows"] = {row_id: row.to_dict(study.defaults) for row_id, row in study.rows.items()}
    if study.tables:
        data["tables"] = study.tables
    text = yaml.dump(data, Dumper=_dumper(), sort_keys=False, allow_unicode=True, width=120)
    return atomic_write_text(study.path, text)


def load_registry(root: str | os.PathLike = ".") -> dict[str, Study]:
    """Every ``experiments/registry/*.yaml`` under the repository ``root``, by study name."""
    folder = Path(root) / REGISTRY_DIR
    studies = {}
    for path in sorted(folder.glob("*.yaml")):
        study = load_study(path)
        if study.name in studies:
            raise RegistryError(f"{path}: study {study.name!r} is also {studies[study.name].path}")
        studies[study.name] = study
    if not studies:
        raise RegistryError(f"no registry files in {folder}")
    return studies


def select_rows(studies: Mapping[str, Study], *, study: Sequence[str] = (), row: Sequence[str] = (),
                tag: Sequence[str] = ()) -> list[Row]:
    """The rows of the named studies (all without ``study``) whose id is in ``row`` (``<study>:<id>``
    or ``<id>``; all without ``row``) and which carry every tag of ``tag``.

    Example:
        >>> fields = {"label": "x", "command": "true {seed}", "seeds": [0], "metric": {"key": "return_mean"},
        ...           "value": {"mean": 1.0}, "tolerance": 0.1, "commit": "abc1234"}
        >>> rows = {"a": Row.from_dict("a", {**fields, "tags": ["cheap"]}, study="toy"),
        ...         "b": Row.from_dict("b", {**fields, "tags": ["slow"]}, study="toy")}
        >>> studies = {"toy": Study("toy", Path("toy.yaml"), rows, {})}
        >>> [r.id for r in select_rows(studies, tag=["slow"])], [r.id for r in select_rows(studies, row=["toy:a"])]
        (['b'], ['a'])
    """
    for name in study:
        if name not in studies:
            raise RegistryError(f"--study {name}: no such study{_closest(name, list(studies))} "
                                f"(known: {', '.join(studies)})")
    picked = [r for s in studies.values() if not study or s.name in study for r in s.rows.values()]
    if row:
        known = {f"{r.study}:{r.id}" for r in picked} | {r.id for r in picked}
        for name in row:
            if name not in known:
                raise RegistryError(f"--row {name}: no such row{_closest(name, sorted(known))}")
        picked = [r for r in picked if r.id in row or f"{r.study}:{r.id}" in row]
    return [r for r in picked if all(t in r.tags for t in tag)]


# -- tables -------------------------------------------------------------------------------------

def _seeds_text(seeds: Sequence[int]) -> str:
    if len(seeds) > 2 and list(seeds) == list(range(seeds[0], seeds[0] + len(seeds))):
        return f"{seeds[0]}-{seeds[-1]}"
    return ", ".join(str(s) for s in seeds)


def _namespace(row: Row) -> dict[str, Any]:
    robust = (row.robust or {}).get("value") or {}
    spot = row.spot_checks[-1] if row.spot_checks else {}
    return {
        "label": row.label, "command": f"`{row.shown_command()}`", "seeds": _seeds_text(row.seeds),
        "n_seeds": len(row.seeds), "commit": row.commit, "note": row.note or None,
        "mean": row.value["mean"], "std": row.value["std"], "per_seed": row.per_seed,
        "robust.mean": robust.get("mean"), "robust.std": robust.get("std"),
        "robust.per_seed": (row.robust or {}).get("per_seed"), "robust.k": (row.robust or {}).get("k"),
        "ci.low": row.ci[0] if row.ci else None, "ci.high": row.ci[1] if row.ci else None,
        "spot.commit": spot.get("commit"), "spot.seeds": _seeds_text(spot["seeds"]) if spot else None,
        "spot.per_seed": spot.get("per_seed"),
        **{f"cells.{k}": v for k, v in row.cells.items()},
    }


FIELDS = ("label", "command", "seeds", "n_seeds", "commit", "note", "mean", "std", "per_seed", "robust.mean",
          "robust.std", "robust.per_seed", "robust.k", "ci.low", "ci.high", "spot.commit", "spot.seeds",
          "spot.per_seed", "cells.<name>", "line.<name>",
          "<study>:<row>.<field>")
# {field}, {field:spec} or {study:row.field:spec}; a spec starts with a non-letter (.2f, +.3f, ,)
TEMPLATE_FIELD = re.compile(r"\{((?:[\w-]+:)?\w[\w.<>-]*)(?::([^{}]*))?\}")


def _uses_row(column: Mapping) -> bool:
    """Whether a column reads the line's own row (not only line cells or other studies' rows)."""
    names = [column["field"]] if "field" in column else [n for n, _ in TEMPLATE_FIELD.findall(column["template"])]
    return any(not n.startswith("line.") and ":" not in n for n in names)


def _check_field(name: str) -> None:
    if ":" in name or name.startswith(("cells.", "line.")):
        return  # checked when the table is drawn (the other study may not be loaded yet)
    if name not in FIELDS:
        raise RegistryError(f"unknown field {name!r}{_closest(name, FIELDS)}")


def _format(value, fmt: str) -> str | None:
    if value is None:
        return None
    if isinstance(value, list):
        return ", ".join("—" if v is None else format(v, fmt) for v in value)
    return format(value, fmt) if isinstance(value, (int, float)) and fmt else str(value)


def _resolve(name: str, row: Row | None, line: Mapping[str, str], studies: Mapping[str, Study], where: str):
    if name.startswith("line."):
        if name[5:] not in line:
            raise RegistryError(f"{where}: no line cell {name[5:]!r}")
        return _expand(line[name[5:]], row, {}, studies, where)
    if ":" in name:  # <study>:<row>.<field>
        study_name, _, rest = name.partition(":")
        other = studies.get(study_name)
        parts = rest.split(".")
        # row ids may hold dots (bc.episode_std): the longest prefix that is a row is the row
        for cut in range(len(parts), 0, -1):
            if other is not None and ".".join(parts[:cut]) in other.rows:
                return _namespace(other.rows[".".join(parts[:cut])]).get(".".join(parts[cut:]) or "mean")
        raise RegistryError(f"{where}: {{{name}}}: no such row in study {study_name!r}")
    if row is None:
        raise RegistryError(f"{where}: {{{name}}} needs a row")
    return _namespace(row).get(name)


def _expand(template: str, row: Row | None, line: Mapping[str, str], studies: Mapping[str, Study],
            where: str) -> str | None:
    parts, position = [], 0
    for match in TEMPLATE_FIELD.finditer(template):
        text = _format(_resolve(match.group(1), row, line, studies, where), match.group(2) or "")
        if text is None:
            return None
        parts += [template[position:match.start()], text]
        position = match.end()
    return "".join([*parts, template[position:]])


def render_table(study: Study, table: str, studies: Mapping[str, Study] | None = None) -> str:
    """The Markdown table ``table`` of ``study``, one line per entry of the table's ``rows``.

    An entry is a row id, or ``{row: <id or study:id>, cells: {name: text}}`` (``cells`` are the
    line's own texts, ``{line.<name>}`` in a template). A column is ``{header, field or template,
    format, of, align, bold, empty}``: ``field`` is one of :data:`FIELDS` formatted with ``format``
    (a Python format spec such as ``.2f``; lists are joined with commas); ``template`` is a text
    with ``{field}`` or ``{field:spec}`` in it (e.g. ``"{mean:.2f} ± {std:.2f}"``, or another
    row's ``{doors:bc-ego.mean:.2f}``); ``of`` reads the fields from the row whose id is the line's
    id plus ``of`` (``.h``: the line's second figure); ``align: right``; ``bold: true`` puts the
    cell in ``**``; ``otherwise`` is a second template for the rows that lack a value the first
    names; ``empty`` is the text of a missing value (default ``—``).

    Example:
        >>> row = Row.from_dict("bc", {"label": "BC", "command": "python bc.py seed={seed}", "seeds": [0, 1],
        ...                     "metric": {"key": "return_mean"}, "value": {"mean": 11.3, "std": 0.1},
        ...                     "per_seed": [11.2, 11.4], "tolerance": 0.1, "commit": "abc1234"})
        >>> study = Study("toy", Path("toy.yaml"), {"bc": row}, {"t": {"rows": ["bc"], "columns": [
        ...     {"header": "method", "field": "label"},
        ...     {"header": "return", "template": "{mean:.2f} ± {std:.2f} ({per_seed:.1f})", "align": "right"}]}})
        >>> print(render_table(study, "t"), end="")
        | method | return |
        |---|---:|
        | BC | 11.30 ± 0.10 (11.2, 11.4) |
    """
    studies = {study.name: study, **(studies or {})}
    spec = study.tables[table]
    columns = spec["columns"]
    where = f"{study.path}: table {table!r}"
    lines = ["| " + " | ".join(c["header"] for c in columns) + " |",
             "|" + "|".join("---:" if c.get("align") == "right" else "---" for c in columns) + "|"]
    for entry in spec["rows"]:
        row_id, line = (entry, {}) if isinstance(entry, str) else (entry.get("row"), entry.get("cells", {}))
        cells = []
        for column in columns:
            row = None
            if row_id is not None and _uses_row(column):
                target = row_id + column.get("of", "")
                owner, _, own_id = target.rpartition(":") if ":" in target else (study.name, "", target)
                if own_id not in studies[owner].rows:
                    raise RegistryError(f"{where}: no row {target!r}")
                row = studies[owner].rows[own_id]
            if "field" in column:
                value = (_resolve(column["field"], row, line, studies, where))
                text = _format(value, column.get("format", ""))
            else:
                text = _expand(column["template"], row, line, studies, where)
                if text is None and "otherwise" in column:
                    text = _expand(column["otherwise"], row, line, studies, where)
            if text in (None, ""):
                text = column.get("empty", "—")
            elif column.get("bold"):
                text = f"**{text}**"
            cells.append(text)
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _rewrite(text: str, studies: Mapping[str, Study], where: str) -> str:
    out, position = [], 0
    for match in START.finditer(text):
        if match.start() < position:
            continue
        end = text.find(END, match.end())
        if end < 0:
            raise RegistryError(f"{where}: {match.group(0)} has no {END}")
        name, table = match.group("study"), match.group("table")
        if name not in studies or table not in studies[name].tables:
            raise RegistryError(f"{where}: {match.group(0)}: no table {table!r} in study {name!r}")
        out.append(text[position:match.end()] + "\n" + render_table(studies[name], table, studies))
        position = end
    out.append(text[position:])
    return "".join(out)


def _pages(root: Path) -> list[Path]:
    return [p for p in [root / "README.md", *sorted((root / "docs").rglob("*.md")),
                        *sorted((root / "recipes").glob("*/README.md"))] if p.is_file()]


def write_tables(root: str | os.PathLike = ".", studies: Mapping[str, Study] | None = None) -> list[Path]:
    """Regenerate every registry block of the repository's pages (README.md, docs/, the recipe
    READMEs) from the registry; returns the pages that changed (each written atomically)."""
    from ilrl.io import atomic_write_text

    root = Path(root)
    studies = load_registry(root) if studies is None else studies
    changed = []
    for page in _pages(root):
        text = page.read_text()
        new = _rewrite(text, studies, str(page))
        if new != text:
            atomic_write_text(page, new)
            changed.append(page)
    return changed


def check_tables(root: str | os.PathLike = ".", studies: Mapping[str, Study] | None = None) -> list[str]:
    """The pages whose registry blocks differ from what the registry generates (empty: all agree)."""
    root = Path(root)
    studies = load_registry(root) if studies is None else studies
    return [str(page.relative_to(root)) for page in _pages(root) if _rewrite(page.read_text(), studies, str(page))
            != page.read_text()]


# -- running ------------------------------------------------------------------------------------

def final_score(run_dir: str | os.PathLike, k: int = 5, metric: str = "eval/return_mean") -> float:
    """The mean of the last ``k`` logged values of ``metric`` in a run folder's CSV logs
    (``logs/scalars/<metric>.csv``): the final score of an adversarial run, whose last evaluation
    alone swings with the game. Fewer than ``k`` evaluations: the mean of those there are.

    Example:
        >>> import tempfile, pathlib
        >>> run = pathlib.Path(tempfile.mkdtemp())
        >>> (run / "logs" / "scalars" / "eval").mkdir(parents=True)
        >>> _ = (run / "logs" / "scalars" / "eval" / "return_mean.csv").write_text("1,10\\n2,14\\n3,12\\n4,16\\n")
        >>> final_score(run, k=2)
        14.0
    """
    from ilrl.sweep import read_curve

    _, values = read_curve(run_dir, metric)
    if len(values) == 0:
        raise RegistryError(f"{run_dir}: {metric} has no logged values")
    return float(values[-k:].mean())


def _lookup(data, key: str, where: Mapping | None, path: Path):
    if isinstance(data, list):
        found = [item for item in data if isinstance(item, Mapping)
                 and all(item.get(k) == v for k, v in (where or {}).items())]
        if len(found) != 1:
            raise RegistryError(f"{path}: {len(found)} items match where={dict(where or {})}, expected 1")
        data = found[0]
    for part in key.split("."):
        if not isinstance(data, Mapping) or part not in data:
            raise RegistryError(f"{path}: no key {key!r}")
        data = data[part]
    return data


def read_metric(row: Row, run_dir: Path, metric: Mapping | None = None, seed: int | None = None):
    """The row's metric in one run folder: a number, or a list of the seeds' values for a command
    that runs every seed at once. ``{seed}`` in ``metric.file`` names each seed's file
    (``runs/seed{seed}/metrics.json``); ``last_k`` reads the logs of the folder holding that file."""
    import json

    metric = row.metric if metric is None else metric
    file = metric.get("file", "metrics.json")
    if seed is None and "{seed}" in file:
        return [read_metric(row, run_dir, metric, s) for s in row.seeds]
    path = run_dir / file.replace("{seed}", str(seed))
    if metric.get("aggregate", "last") == "last_k":
        return final_score(path.parent, metric["k"], metric.get("curve", "eval/return_mean"))
    if not path.is_file():
        raise RegistryError(f"{path} not written by the command")
    return _lookup(json.loads(path.read_text()), metric["key"], metric.get("where"), path)


def _argv(command: str) -> list[str]:
    argv = shlex.split(command)
    # the interpreter running ilrl runs the commands too (the same venv and ilrl)
    if argv and argv[0] in ("python", "python3"):
        argv[0] = sys.executable
    elif argv and argv[0] == "ilrl":
        argv[:1] = [sys.executable, "-m", "ilrl"]
    return argv


@dataclass
class RunResult:
    """A re-run of one row: its per-seed values (and robust ones), wall time, error, and verdict."""

    row: Row
    seeds: list[int] | None = None  # a spot check: the seeds re-run, some of the row's
    per_seed: list[float] = field(default_factory=list)
    robust_per_seed: list[float] | None = None
    ci: list[float] | None = None
    pooled: float | None = None
    duration_s: float = 0.0
    error: str | None = None

    @property
    def mean(self) -> float | None:
        if self.error:
            return None
        return self.pooled if self.pooled is not None else statistics.fmean(self.per_seed) if self.per_seed else None

    @property
    def status(self) -> str:
        """``holds`` (within the row's tolerance), ``drifted`` or ``failed`` (the command failed)."""
        if self.error or self.mean is None:
            return "failed"
        if self.seeds is not None:
            ok = _within_spread(self.per_seed or [self.pooled], _recorded(self.row), self.row.tolerance)
            if ok and self.robust_per_seed and self.row.robust and self.row.robust.get("per_seed"):
                ok = _within_spread(self.robust_per_seed, self.row.robust["per_seed"], self.row.tolerance)
            return "holds" if ok else "drifted"
        ok = abs(self.mean - self.row.value["mean"]) <= self.row.tolerance + 1e-9
        if ok and self.robust_per_seed and self.row.robust and "value" in self.row.robust:
            ok = abs(statistics.fmean(self.robust_per_seed) - self.row.robust["value"]["mean"]) \
                <= self.row.tolerance + 1e-9
        return "holds" if ok else "drifted"


def _recorded(row: Row) -> list[float]:
    """The row's recorded per-seed values (its mean where none are recorded), the unrecorded left out."""
    return [v for v in (row.per_seed or [row.value["mean"]]) if v is not None]


def _within_spread(values: Sequence[float], recorded: Sequence[float | None], tolerance: float) -> bool:
    """Whether every value lies within the recorded values' range widened by ``tolerance``."""
    known = [v for v in recorded if v is not None]
    return bool(known) and all(min(known) - tolerance - 1e-9 <= v <= max(known) + tolerance + 1e-9 for v in values)


def spot_seeds(row: Row, seeds: Sequence[int] | None) -> list[int] | None:
    """The seeds of ``row`` that a spot check over ``seeds`` re-runs: ``None`` when no ``seeds``
    are asked (a full re-run), every seed of a command that runs them all at once, ``[]`` when
    none of them is the row's.

    Example:
        >>> row = Row.from_dict("r", {"label": "x", "command": "true {seed}", "seeds": [0, 1, 2],
        ...                           "metric": {"key": "k"}, "value": {"mean": 1.0}, "tolerance": 0.1, "commit": "c"})
        >>> spot_seeds(row, [0]), spot_seeds(row, None), spot_seeds(row, [7])
        ([0], None, [])
    """
    if seeds is None:
        return None
    return [s for s in row.seeds if s in seeds] if row.per_run else list(row.seeds)


def _jobs(row: Row, out: Path, seeds: Sequence[int] | None = None) -> list[tuple[str, int | None, Path]]:
    subset = spot_seeds(row, seeds)
    seeds = [None] if not row.per_run else row.seeds if subset is None else subset
    jobs = []
    for seed in seeds:
        run_dir = out / row.study / row.id / (f"seed{seed}" if seed is not None else "all")
        command = row.command.replace("{seed}", str(seed)) if seed is not None else row.command
        jobs.append((command, seed, run_dir))
    return jobs


def _stamp_path(run_dir: Path) -> Path:
    """Beside a run's folder and log: the command it ran and whether it finished (``--resume``)."""
    return run_dir.parent / f"{run_dir.name}.json"


def _read_stamp(path: Path) -> dict:
    import json

    try:
        stamp = json.loads(path.read_text())
    except (OSError, ValueError):
        return {}
    return stamp if isinstance(stamp, dict) else {}


def _execute(command: str, run_args: str, run_dir: Path, log: Path, resume: bool = False) -> tuple[float, str | None]:
    """Run one job into ``run_dir`` (emptied first); returns its wall time and an error or ``None``.

    With ``resume``, a job whose stamp shows it finished with the same command is not run again (its
    recorded time is returned), and one that was interrupted keeps its folder and continues:
    recipe commands (``run_dir={run_dir}`` in ``run_args``) with ``resume=true``, which restores their
    last checkpoint; other commands, such as the sweeps that skip their finished runs, as they are."""
    import shutil

    from ilrl.io import atomic_write_json

    recorded = command + (" " + run_args if run_args else "")
    stamp_path = _stamp_path(run_dir)
    previous = _read_stamp(stamp_path) if resume else {}
    continuing = previous.get("command") == recorded and run_dir.exists()
    if continuing and previous.get("finished"):
        return float(previous.get("elapsed_s", 0.0)), None
    if not continuing:
        if run_dir.exists():
            shutil.rmtree(run_dir)
        run_dir.mkdir(parents=True)
    full = recorded + (" resume=true" if continuing and "run_dir={run_dir}" in run_args else "")
    atomic_write_json(stamp_path, {"command": recorded, "finished": False})
    argv = _argv(full.replace("{run_dir}", shlex.quote(str(run_dir))))
    start = time.monotonic()
    with open(log, "a" if continuing else "w") as handle:  # a continued run's log keeps the interrupted part
        done = subprocess.run(argv, stdout=handle, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
    elapsed = time.monotonic() - start
    if done.returncode != 0:
        tail = log.read_text().strip().splitlines()[-1:] or [""]
        return elapsed, f"exit status {done.returncode}: {tail[0][:200]} (log: {log})"
    atomic_write_json(stamp_path, {"command": recorded, "finished": True, "elapsed_s": round(elapsed, 1)})
    return elapsed, None


def reproduce(rows: Sequence[Row], *, out: str | os.PathLike = "runs/reproduce", jobs: int = 1,
              progress: bool = True, seeds: Sequence[int] | None = None, resume: bool = False) -> list[RunResult]:
    """Re-run ``rows`` (their commands over their seeds, ``jobs`` at a time) and read each run's
    metric; runs shared by rows (the same command and seed) run once. Returns one
    :class:`RunResult` per row, in order. Rows marked ``reproducible: false`` are skipped.

    ``seeds`` makes it a spot check: only those of each row's seeds run (a row holding none of
    them is skipped; a command that runs every seed at once runs whole), and a re-run holds when
    each value lies within the row's recorded spread widened by its tolerance.

    ``resume``: keep the runs that an earlier call into the same ``out`` finished with the same
    command, and continue the interrupted ones from their last checkpoint (see :func:`_execute`), so
    that a long re-run can be stopped and started again."""
    from tqdm.auto import tqdm

    out = Path(out)
    rows = [r for r in rows if r.reproducible and spot_seeds(r, seeds) != []]
    planned: dict[tuple[str, str], tuple[Row, int | None, Path]] = {}
    row_jobs: dict[str, list[tuple[tuple[str, str], int | None]]] = {}
    for row in rows:
        for command, seed, run_dir in _jobs(row, out, seeds):
            key = (command, row.run_args)
            planned.setdefault(key, (row, seed, run_dir))
            row_jobs.setdefault(f"{row.study}:{row.id}", []).append((key, seed))
    done: dict[tuple[str, str], tuple[float, str | None]] = {}
    estimate = {key: (r.duration_s or 0.0) / max(1, len(_jobs(r, out))) for key, (r, _, _) in planned.items()}
    bar = tqdm(total=round(sum(estimate.values())) or None, unit="s", desc="reproduce", disable=not progress,
               bar_format="{l_bar}{bar}| {n_fmt}/{total_fmt} s of the recorded time [{elapsed}<{remaining}]")
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {}
        # longest first (by the recorded times), so that a long run does not start last
        for key in sorted(planned, key=lambda k: -estimate[k]):
            run_dir = planned[key][2]
            run_dir.parent.mkdir(parents=True, exist_ok=True)
            log = run_dir.parent / f"{run_dir.name}.log"
            futures[pool.submit(_execute, key[0], key[1], run_dir, log, resume)] = key
        for future in as_completed(futures):
            key = futures[future]
            done[key] = future.result()
            bar.update(round(estimate[key]))
            bar.set_postfix_str(planned[key][0].id)
    bar.close()
    results = []
    for row in rows:
        result = RunResult(row, seeds=spot_seeds(row, seeds))
        for key, seed in row_jobs[f"{row.study}:{row.id}"]:
            elapsed, error = done[key]
            result.duration_s += elapsed
            run_dir = planned[key][2]
            if error:
                result.error = error
                break
            try:
                value = read_metric(row, run_dir, seed=seed)
            except (RegistryError, OSError, ValueError, TypeError) as error:
                result.error = str(error)
                break
            robust = None
            if row.robust:
                try:  # a run without CSV logs (logger=none) keeps the row's robust figure as it is
                    robust = read_metric(row, run_dir, {"file": row.metric.get("file", "metrics.json"),
                                                        "aggregate": "last_k", "k": row.robust["k"],
                                                        "curve": row.robust.get("curve", "eval/return_mean")}, seed)
                except (RegistryError, OSError, ValueError):
                    robust = None
            if row.metric.get("ci_key"):
                try:
                    result.ci = [float(v) for v in read_metric(row, run_dir, {**row.metric, "key": row.metric["ci_key"]})]
                except (RegistryError, TypeError, ValueError) as error:
                    result.error = f"ci: {error}"
                    break
            if seed is None and not isinstance(value, list):  # one figure over every seed (a pooled mean)
                result.pooled = float(value)
            elif seed is None:
                values = value
                if len(values) != len(row.seeds):
                    result.error = f"{run_dir}: {len(values)} values for seeds {row.seeds}"
                    break
                result.per_seed.extend(float(v) for v in values)
                if robust is not None:
                    result.robust_per_seed = [float(v) for v in (robust if isinstance(robust, list) else [robust])]
            else:
                result.per_seed.append(float(value))
                if robust is not None:
                    result.robust_per_seed = [*(result.robust_per_seed or []), float(robust)]
        results.append(result)
    return results


def check_report(results: Sequence[RunResult]) -> str:
    """A Markdown table of re-runs against their rows: published, re-run, difference, tolerance, verdict.

    Example:
        >>> row = Row.from_dict("bc", {"label": "BC", "command": "true {seed}", "seeds": [0, 1], "metric": {"key": "return_mean"},
        ...                            "value": {"mean": 11.3}, "tolerance": 0.1, "commit": "abc1234"}, study="doors")
        >>> print(check_report([RunResult(row, per_seed=[11.0, 12.0], duration_s=4.0)]).splitlines()[-1])
        | doors:bc | 11.3 | 11.5 | +0.2 | 0.1 | 4 s | drifted |
    """
    lines = ["| row | published | re-run | difference | tolerance | wall time | verdict |",
             "|---|---:|---:|---:|---:|---:|---|"]
    for r in results:
        new = "—" if r.mean is None else f"{r.mean:.4g}"
        diff = "—" if r.mean is None else f"{r.mean - r.row.value['mean']:+.3g}"
        verdict = r.status + (f": {r.error}" if r.error else "")
        name, published = f"{r.row.study}:{r.row.id}", f"{r.row.value['mean']:.4g}"
        if r.seeds is not None:  # a spot check reads against the recorded spread
            known = _recorded(r.row)
            name += f" (seed {_seeds_text(r.seeds)})"
            published = f"{min(known):.4g} to {max(known):.4g}"
            new = "—" if r.mean is None else ", ".join(f"{v:.4g}" for v in r.per_seed or [r.mean])
        lines.append(f"| {name} | {published} | {new} | {diff} | {r.row.tolerance:g} "
                     f"| {r.duration_s:.0f} s | {verdict} |")
    return "\n".join(lines) + "\n"


def current_commit(root: str | os.PathLike = ".") -> str:
    """The repository's short commit (``+dirty`` when the work tree has uncommitted changes
    outside what ``ilrl reproduce --update`` itself writes, the registry and the Markdown pages, so
    that one update's rewrites do not mark the next re-run's code as changed; ``unknown`` outside a
    git checkout).

    Example:
        >>> import tempfile
        >>> current_commit(tempfile.mkdtemp())
        'unknown'
    """
    def git(*args):
        return subprocess.run(["git", *args], cwd=root, capture_output=True, text=True, check=False).stdout.strip()

    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    changed = git("status", "--porcelain", "--untracked-files=no", "--", ".", f":(exclude){REGISTRY_DIR.as_posix()}",
                  ":(exclude)*.md")
    return commit + ("+dirty" if changed else "")


def add_spot_check(row: Row, commit: str, seeds: Sequence[int], per_seed: Sequence[float]) -> None:
    """Record a spot check of ``seeds`` at ``commit`` in ``row.spot_checks``: merged into the
    check already there at the same commit (a seed run again takes its new value), else added,
    replacing an earlier check of the same seeds. ``per_seed`` holds one value per seed, or one
    pooled over them (then it is not merged).

    Example:
        >>> row = Row.from_dict("r", {"label": "x", "command": "true {seed}", "seeds": [0, 1, 2],
        ...                           "metric": {"key": "k"}, "value": {"mean": 1.0}, "tolerance": 0.1, "commit": "c"})
        >>> add_spot_check(row, "abc", [0], [0.9]); add_spot_check(row, "abc", [2, 1], [1.1, 1.0])
        >>> row.spot_checks
        [{'commit': 'abc', 'seeds': [0, 1, 2], 'per_seed': [0.9, 1.0, 1.1]}]
    """
    seeds, per_seed = list(seeds), [float(v) for v in per_seed]
    for check in row.spot_checks:
        if check["commit"] == commit and len(check["per_seed"]) == len(check["seeds"]) \
                and len(per_seed) == len(seeds):
            values = {**dict(zip(check["seeds"], check["per_seed"])), **dict(zip(seeds, per_seed))}
            check["seeds"] = [s for s in row.seeds if s in values]
            check["per_seed"] = [values[s] for s in check["seeds"]]
            return
    row.spot_checks = [c for c in row.spot_checks if c["seeds"] != seeds]
    row.spot_checks.append({"commit": commit, "seeds": seeds, "per_seed": per_seed})


def update_rows(studies: Mapping[str, Study], results: Sequence[RunResult], commit: str) -> list[Path]:
    """Write each re-run that did not fail into its row (values, spread, commit, wall time) and
    save the changed studies atomically; returns the files written. A spot check (some of the
    row's seeds) is added to the row's ``spot_checks`` instead, replacing an earlier check of the
    same seeds; the row's own figure stays as measured."""
    touched = {}
    for r in results:
        if r.error:
            continue
        row = studies[r.row.study].rows[r.row.id]
        touched[r.row.study] = studies[r.row.study]
        if r.seeds is not None:
            add_spot_check(row, commit, r.seeds, list(r.per_seed) or [r.pooled])
            continue
        if r.pooled is not None:
            row.per_seed, row.value = None, {"mean": r.pooled, "std": 0.0}
        else:
            row.per_seed, row.value = list(r.per_seed), _spread(r.per_seed)
        if r.robust_per_seed is not None and row.robust is not None:
            row.robust = {**row.robust, "value": _spread(r.robust_per_seed), "per_seed": list(r.robust_per_seed)}
        if r.ci is not None:
            row.ci = r.ci
        row.commit, row.duration_s = commit, r.duration_s
    return [save_study(study) for study in touched.values()]


def estimate_s(rows: Sequence[Row], jobs: int = 1, seeds: Sequence[int] | None = None) -> float:
    """The recorded wall time of ``rows``' runs with ``jobs`` at a time, started longest first as
    :func:`reproduce` starts them (a run that rows share counts once; rows with no record count 0).

    Example:
        >>> fields = {"label": "x", "command": "true {seed}", "seeds": [0], "metric": {"key": "return_mean"},
        ...           "value": {"mean": 1.0}, "tolerance": 0.1, "commit": "abc1234"}
        >>> a = Row.from_dict("a", {**fields, "duration_s": 90})
        >>> b = Row.from_dict("b", {**fields, "command": "false {seed}", "duration_s": 30})
        >>> c = Row.from_dict("c", {**fields, "command": "c {seed}", "duration_s": 50})
        >>> estimate_s([a, b, c], jobs=2), estimate_s([a, b, c]), estimate_s([a, a])   # a shared run counts once
        (90.0, 170.0, 90.0)
    """
    per_run: dict[tuple[str, str], float] = {}
    for r in rows:
        if r.reproducible:
            every_seed = len(_jobs(r, Path(".")))
            for command, _, _ in _jobs(r, Path("."), seeds):  # rows sharing a run count it once
                key = (command, r.run_args)
                per_run[key] = max(per_run.get(key, 0.0), (r.duration_s or 0.0) / every_seed)
    slots = [0.0] * max(1, jobs)
    for duration in sorted(per_run.values(), reverse=True):  # each run on the slot that frees first
        slots[slots.index(min(slots))] += duration
    return max(slots)


def main(args) -> int:
    """``ilrl reproduce``'s body (``args`` from its parser): list, re-run, check, update, tables."""
    root = Path(args.root)
    studies = load_registry(root)
    if args.tables:
        changed = write_tables(root, studies)
        print("\n".join(f"rewrote {p}" for p in changed) or "every table agrees with the registry")
        return 0
    rows = select_rows(studies, study=args.study or (), row=args.row or (), tag=args.tag or ())
    seeds = getattr(args, "seeds", None)
    if seeds is not None:
        rows = [r for r in rows if spot_seeds(r, seeds) != []]
    if not rows:
        print("no rows selected", file=sys.stderr)
        return 1
    skipped = [r for r in rows if not r.reproducible]
    rows = [r for r in rows if r.reproducible]
    runs = {(command, r.run_args) for r in rows for command, _, _ in _jobs(r, Path("."), seeds)}
    print(f"{len(rows)} rows, {len(runs)} runs"
          + (f" (a spot check of seed {_seeds_text(seeds)})" if seeds is not None else "")
          + f"; recorded wall time {estimate_s(rows, args.jobs, seeds) / 60:.1f} min with --jobs {args.jobs}"
          + (f"; {len(skipped)} rows without a command skipped" if skipped else ""))
    if args.list:
        for r in rows:
            print(f"{r.study}:{r.id:28s} {r.value['mean']:10.4g} ± {r.value['std']:.3g}  "
                  f"{(r.duration_s or 0) / 60:6.1f} min  {','.join(r.tags)}  {r.shown_command()}")
        return 0
    start = time.monotonic()
    results = reproduce(rows, out=root / args.out if not Path(args.out).is_absolute() else args.out,
                        jobs=args.jobs, progress=not args.no_progress, seeds=seeds,
                        resume=getattr(args, "resume", False))
    elapsed = time.monotonic() - start
    print(check_report(results), end="")
    counts = {s: sum(r.status == s for r in results) for s in ("holds", "drifted", "failed")}
    print(", ".join(f"{n} {s}" for s, n in counts.items()) + f"; wall time {elapsed:.0f} s")
    if args.update:
        for path in update_rows(studies, results, current_commit(root)):
            print(f"updated {path}")
        write_tables(root, studies)
    if args.check and (counts["drifted"] or counts["failed"]):
        return 1
    return 0
