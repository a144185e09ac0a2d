"""Run machinery shared by every recipe: seeding, run folder, resolved config, TorchRL logger,
progress bar, periodic checkpoints with exact resume, clean interrupt, final metrics and a plot.

Every logged metric goes to the logger against the run's axis, a counter of ``Run.counters``:
the env steps collected (``axis="env_steps"``, every recipe that steps an env) or, for BC, the
demonstration samples read (``axis="samples_seen"``), with ``time/wall_s``, ``time/cpu_s`` and
``time/steps_per_s`` beside it, so that the curves of any two recipes share an x axis.

A recipe's loop::

    run = Run(cfg, algo="bc")
    run.register(actor=actor, optimizer=optimizer)
    for step in run.steps(cfg.updates):
        ...                                  # one update
        run.log({"loss/bc": loss}, step)
    run.finish(evaluate(actor, env))

``resume=true`` (with the same ``run_dir``) restores the latest checkpoint: weights, optimizer,
RNG states and history, so the resumed run ends where an uninterrupted one does. Ctrl-C or SIGTERM
stop at the end of the current step, write a checkpoint and exit with code 130.

What a run guards against:

- **A bad config.** ``Run`` checks ``cfg`` with :func:`ilrl.config.validate_config` against the
  recipe's ``config.yaml`` (the one beside the script that creates the ``Run``, or ``schema=``)
  before it creates the run folder: a wrong type or range, an appended key the recipe does not
  know, an env id that does not exist raise :class:`ilrl.config.ConfigError` /
  :class:`ilrl.config.UnknownEnvError` and nothing is written.
- **Two runs in one folder.** A live run holds an exclusive ``flock`` on ``run_dir/.lock`` (which
  holds its pid); a second process starting a run there gets :class:`RunDirLockedError` naming
  it. The kernel releases the lock when its process ends, however it ends, so a killed run's lock
  never blocks a resume. Runs within one process share the lock (a resumed run in the same
  process, or a ``Run`` made only to ask ``will_resume``).
- **Resuming with another config.** ``resume=true`` compares the config with the run's
  ``config.yaml`` and refuses any difference (naming each key, old -> new), except in the keys of
  :data:`RESUME_IGNORED` (where the run is shown and stored, not what it computes).
  ``resume=force`` continues with the new config: ``config.yaml`` keeps the original and the new
  one is saved as ``config.resume-<n>.yaml``.
- **Logs written twice.** A checkpoint records the size of each CSV log; resuming truncates the
  logs (atomically) to the checkpoint's sizes, so the steps run after it and lost by a ``kill -9``
  are not in the logs twice. A resume with no checkpoint starts over, without the earlier logs.
- **Divergence.** NaN or inf in a ``loss*`` term stops the run naming it (:func:`check_finite`);
  :class:`DivergenceGuard` also stops a logged ``loss/`` series that stays finite but leaves its
  scale (``divergence_factor``) or, when asked for, an evaluation return that collapses
  (``return_collapse``).
"""

from __future__ import annotations

import contextlib
import functools
import importlib.util
import inspect
import json
import math
import os
import random
import shutil
import signal
import socket
import statistics
import sys
import time
import uuid
import weakref
from collections import deque
from collections.abc import Iterator, Mapping
from datetime import datetime
from pathlib import Path

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from torchrl.checkpoint import Checkpoint, CheckpointRotation, GlobalRNGState
from tqdm.auto import tqdm

from ilrl.config import (
    AXIS_LABELS,
    INPUT_ERROR_HOOKS,
    LOGGERS,
    RUN_DEFAULTS,
    ConfigError,
    flatten,
    validate_config,
)
from ilrl.io import atomic_write_json, atomic_write_text

try:
    import fcntl
except ImportError:  # not on POSIX: runs are not locked
    fcntl = None

__all__ = ["LOGGERS", "RUN_DEFAULTS", "RESUME_IGNORED", "Run", "RunDirLockedError", "DivergenceError",
           "DivergenceGuard", "NonFiniteLossError", "check_finite", "shared_progress"]

# Keys that may change on resume: where the run is, how it is shown and stored, not what it computes.
RESUME_IGNORED = frozenset({"resume", "run_dir", "runs_root", "progress", "logger", "wandb_mode", "key_metric",
                            "keep_checkpoints", "project", "group", "tags", "run_name", "record_video"})


class RunDirLockedError(RuntimeError):
    """Another live process is running in this run folder; the message names its pid."""


class DivergenceError(FloatingPointError):
    """A logged loss left its running scale, or the evaluation return collapsed; names the term."""


class NonFiniteLossError(FloatingPointError):
    """A loss term became NaN or infinite; the message names the term."""


def check_finite(losses: Mapping[str, torch.Tensor], step: int | None = None) -> None:
    """Raise :class:`NonFiniteLossError` naming the first non-finite ``loss_*`` term."""
    for name, value in losses.items():
        if not name.startswith("loss"):
            continue
        # a scalar's .item() skips the isfinite kernel and the reduction of torch.isfinite(...).all()
        # (every update pays this check)
        if not (math.isfinite(value.item()) if value.numel() == 1 else bool(torch.isfinite(value).all())):
            where = f" at step {step}" if step is not None else ""
            values = value.detach().flatten()
            first = values[~torch.isfinite(values)][0].item()
            raise NonFiniteLossError(f"{name} is {first}{where}: stopping the run")


def seed_everything(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed % 2**32)
    torch.manual_seed(seed)


def _as_dict(cfg) -> dict:
    if isinstance(cfg, DictConfig):
        return OmegaConf.to_container(cfg, resolve=True)
    return dict(cfg)


class DivergenceGuard:
    """Stops a run whose logged losses blow up while staying finite, or whose return collapses.

    Every ``loss/<term>`` value given to :meth:`check` joins a window of that term's last
    ``window`` absolute values. Once ``warmup`` values are in, a value with
    ``|value| > factor * max(median(window), floor)`` raises :class:`DivergenceError` naming the
    term (``floor`` keeps terms that hover near zero, such as a PPO objective, from tripping
    the guard on an ordinary value). With the default ``factor`` of 1e4 a loss has to
    grow ten thousand times above its recent median: a learning rate of 1e6 does that, and ordinary
    training (critic losses growing with the returns, discriminator losses swinging) does not,
    because the median follows a slow trend. ``factor=0`` or ``None`` turns the loss check off.

    ``return_collapse`` (off by default: returns legitimately dip, e.g. after a BC warm start)
    is a fraction ``f``: with ``first`` the first ``eval/return_mean`` and ``best`` the best one so
    far, a value below ``best - f * (best - first)`` once ``best > first`` raises
    :class:`DivergenceError`; ``f = 1`` stops a run that falls back to its first evaluation.

    Example:
        >>> guard = DivergenceGuard(factor=1e3, warmup=3)
        >>> for value in (1.2, 0.9, 1.1, 1.0):
        ...     guard.check({"loss/bc": value}, step=value)
        >>> guard.check({"loss/bc": 8e6}, step=500)
        Traceback (most recent call last):
        ...
        ilrl.run.DivergenceError: loss/bc is 8e+06 at step 500, more than 1000 x its running median 1.05: the run diverged (lower the learning rate, clip gradients, or set divergence_factor=0 to turn this check off)
    """

    def __init__(self, factor: float | None = 1e4, warmup: int | None = 10, *, window: int = 200,
                 floor: float = 1.0, return_collapse: float | None = None, return_key: str = "eval/return_mean"):
        self.factor = float(factor or 0.0)
        self.warmup = int(warmup or 0)
        self.floor = floor
        self.window = window
        self.return_collapse = return_collapse
        self.return_key = return_key
        self.scales: dict[str, deque] = {}
        self.returns: list[float] = []

    def check(self, values: Mapping[str, float], step) -> None:
        for name, value in values.items():
            if name.startswith("loss/") and self.factor > 0 and math.isfinite(value):
                seen = self.scales.setdefault(name, deque(maxlen=self.window))
                if len(seen) >= max(self.warmup, 1):
                    median = statistics.median(seen)
                    if abs(value) > self.factor * max(median, self.floor):
                        raise DivergenceError(
                            f"{name} is {value:.3g} at step {step}, more than {self.factor:g} x its running median "
                            f"{median:.3g}: the run diverged (lower the learning rate, clip gradients, or set "
                            f"divergence_factor=0 to turn this check off)")
                seen.append(abs(value))
            elif name == self.return_key and self.return_collapse and math.isfinite(value):
                self.returns.append(value)
                first, best = self.returns[0], max(self.returns)
                if best > first and value < best - self.return_collapse * (best - first):
                    raise DivergenceError(
                        f"{name} collapsed to {value:.3g} at step {step} (first {first:.3g}, best {best:.3g}, "
                        f"return_collapse={self.return_collapse:g})")

    def replay(self, rows: list[Mapping]) -> None:
        """Refill the windows from logged rows (a resumed run's history), without checking them."""
        self.scales, self.returns = {}, []
        for row in rows:
            for name, value in row.items():
                if name.startswith("loss/") and math.isfinite(value):
                    self.scales.setdefault(name, deque(maxlen=self.window)).append(abs(value))
                elif name == self.return_key and math.isfinite(value):
                    self.returns.append(value)


# Progress bars that every run's steps also advance (a job of many runs: shared_progress).
_SHARED_BARS: list = []


@contextlib.contextmanager
def shared_progress(bar):
    """Within the block, every step of every :class:`Run` (its ``steps()`` loop) also advances
    ``bar`` by one: a job of many runs (``ilrl main``) shows one bar over all their steps.

    Example:
        >>> import tempfile
        >>> class Bar:  # anything with tqdm's update(n)
        ...     n = 0
        ...     def update(self, k):
        ...         self.n += k
        >>> with shared_progress(Bar()) as bar:
        ...     for n in (2, 3):
        ...         run = Run({"seed": 0, "run_dir": tempfile.mkdtemp(), "logger": "none", "progress": False},
        ...                   algo="toy")
        ...         _ = list(run.steps(n))
        >>> bar.n
        5
    """
    _SHARED_BARS.append(bar)
    try:
        yield bar
    finally:
        _SHARED_BARS.remove(bar)


# Run-folder locks this process holds: resolved folder -> [file descriptor, holders].
_LOCKS: dict[str, list] = {}


def _lock_run_dir(folder: Path) -> str:
    """Take (or share, within this process) the exclusive lock on ``folder/.lock``."""
    key = str(folder.resolve())
    if key in _LOCKS:
        _LOCKS[key][1] += 1
        return key
    path = folder / ".lock"
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    if fcntl is not None:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 200, 0).decode(errors="replace").strip()
            os.close(fd)
            who = f"process {holder}" if holder else "another process"
            raise RunDirLockedError(
                f"{folder} is in use by a live run ({who}): wait for it to end, stop it, or choose another "
                f"run_dir") from None
    os.ftruncate(fd, 0)
    os.pwrite(fd, f"pid {os.getpid()} on {socket.gethostname()} since {datetime.now().isoformat(timespec='seconds')}\n"
              .encode(), 0)
    _LOCKS[key] = [fd, 1]
    return key


def _discard_untouched(folder: Path, release, error: BaseException | None = None) -> None:
    """Remove ``folder`` (a run folder this process created) if it holds nothing but its lock,
    its ``config.yaml`` and empty files; release its lock first."""
    release()
    if not folder.exists():
        return
    files = [p for p in folder.rglob("*") if p.is_file()]
    if all(p.name in (".lock", "config.yaml", "tracker.json") or p.stat().st_size == 0 for p in files):
        shutil.rmtree(folder, ignore_errors=True)


def _unlock_run_dir(key: str) -> None:
    held = _LOCKS.get(key)
    if held is None:
        return
    held[1] -= 1
    if held[1] <= 0:
        del _LOCKS[key]
        if fcntl is not None:
            fcntl.flock(held[0], fcntl.LOCK_UN)
        os.close(held[0])


def _caller_schema(frame) -> Path | None:
    """The ``config.yaml`` beside the recipe script that called ``Run``, if the caller is one."""
    if frame is None:
        return None
    caller = Path(frame.f_code.co_filename)
    package = Path(__file__).resolve().parent
    if not caller.is_file() or package in caller.resolve().parents:
        return None
    config = caller.parent / "config.yaml"
    return config if config.is_file() else None


def _log_sizes(folder: Path) -> dict[str, int]:
    """Byte size of every CSV log under ``folder`` (the CSV logger flushes each row)."""
    return {str(p.relative_to(folder)): p.stat().st_size for p in sorted(folder.rglob("*.csv"))} if folder.is_dir() else {}


def _truncate_logs(folder: Path, sizes: Mapping[str, int] | None, step: int) -> None:
    """Cut the CSV logs under ``folder`` back to a checkpoint: to the byte ``sizes`` it recorded,
    or (a checkpoint without them) to the rows of steps up to ``step``; logs it did not know are
    removed. Each file is rewritten atomically."""
    if not folder.is_dir():
        return
    for path in sorted(folder.rglob("*.csv")):
        rel = str(path.relative_to(folder))
        data = path.read_bytes()
        if sizes is not None:
            if rel not in sizes:
                path.unlink()
                continue
            kept = data[: sizes[rel]]
        else:
            rows = [row for row in data.splitlines(keepends=True)
                    if row.strip() and _row_step(row) is not None and _row_step(row) <= step]
            kept = b"".join(rows)
        if kept != data:
            tmp = path.with_name(f".{path.name}.tmp")
            tmp.write_bytes(kept)
            os.replace(tmp, path)


def _row_step(row: bytes) -> float | None:
    try:
        return float(row.split(b",", 1)[0])
    except ValueError:
        return None


def _config_changes(old: Mapping, new: Mapping) -> list[str]:
    """``key: old -> new`` for each flattened key that differs (RESUME_IGNORED left out)."""
    old_flat, new_flat = flatten(old), flatten(new)
    changes = []
    for key in sorted(set(old_flat) | set(new_flat)):
        if key in RESUME_IGNORED:
            continue
        before, after = old_flat.get(key, "<absent>"), new_flat.get(key, "<absent>")
        if before != after:
            changes.append(f"{key}: {before!r} -> {after!r}")
    return changes


class _History:
    """Logged scalars kept in memory (and in the checkpoint) for the learning-curve plot."""

    def __init__(self):
        self.rows: list[dict] = []

    def state_dict(self) -> dict:
        return {"rows": self.rows}

    def load_state_dict(self, state: Mapping) -> None:
        self.rows = list(state["rows"])


class Run:
    """One training run. ``cfg`` is the recipe's (hydra) config; the keys of ``RUN_DEFAULTS``
    are read from it when present (``seed``, ``run_dir``, ``resume``, ``logger``, ...).

    ``axis``: the counter the logs are logged against (``"env_steps"``; BC: ``"samples_seen"``,
    which it counts itself); see :meth:`log`.

    ``schema``: what ``cfg`` is validated against before anything is written (see
    :func:`ilrl.config.validate_config`): the path of a ``config.yaml`` or its flattened
    defaults; ``None`` (the default) takes the ``config.yaml`` beside the recipe script that makes
    the ``Run`` (only the run machinery's keys when there is none); ``False`` skips the check.

    Example:
        >>> import tempfile
        >>> run = Run({"seed": 0, "run_dir": tempfile.mkdtemp(), "logger": "none", "progress": False}, algo="toy")
        >>> [step for step in run.steps(3)]
        [0, 1, 2]
        >>> Run({"seed": "abc", "run_dir": "never-made"}, algo="toy")
        Traceback (most recent call last):
        ...
        ilrl.config.ConfigError: invalid config for recipe toy:
          seed: expects an integer, got 'abc' (str)
    """

    def __init__(self, cfg, *, algo: str, env_name: str | None = None, schema=None, axis: str = "env_steps"):
        if schema is None:
            schema = _caller_schema(inspect.currentframe().f_back)
        self.config = validate_config(cfg, schema or None, recipe=algo) if schema is not False else _as_dict(cfg)
        self.options = {**RUN_DEFAULTS, **{k: self.config[k] for k in RUN_DEFAULTS if k in self.config}}
        if self.options["logger"] not in LOGGERS:
            raise ConfigError(f"logger must be one of {LOGGERS}, got {self.options['logger']!r}", ["logger"])
        self.algo = algo
        self.seed = int(self.options["seed"])
        self.env_name = env_name or str(self.config.get("env", "env"))
        self.dir = self._resolve_dir()
        fresh = not self.dir.exists() or not any(self.dir.iterdir())
        self.dir.mkdir(parents=True, exist_ok=True)
        self._lock_key = _lock_run_dir(self.dir)
        self._release = weakref.finalize(self, _unlock_run_dir, self._lock_key)
        if fresh:  # an input error before anything but the config is written leaves no folder behind
            INPUT_ERROR_HOOKS.append(functools.partial(_discard_untouched, self.dir, self._release))
        self.rotation = CheckpointRotation(self.dir / "checkpoints", keep_last=int(self.options["keep_checkpoints"]))
        try:
            self.config_path = self._write_config()
            self._cut_logs_to_checkpoint()
        except BaseException:
            self.close()
            raise
        seed_everything(self.seed)
        self.history = _History()
        self.guard = DivergenceGuard(self.options["divergence_factor"], self.options["divergence_warmup"],
                                     return_collapse=self.options["return_collapse"])
        self.checkpoint = Checkpoint(rng=GlobalRNGState(), history=self.history)
        self.logger = self._make_logger()
        self.start_step = 0
        self.step = 0
        self._stop_signal: int | None = None
        self._started = time.time()
        self._elapsed_before = 0.0
        self._cpu_started = time.process_time()
        self._cpu_before = 0.0
        self.axis = axis
        self.counters = {"env_steps": 0, "updates": 0, axis: 0}
        self._axis_logged: int | None = None
        # Called with the step after each periodic checkpoint, and at the start step of a resumed
        # run: what a loop must put in a reproducible state there (restart in-flight episodes,
        # ilrl.collectors.backends.restart_episodes_at_checkpoints), the same in both runs.
        self.at_checkpoint: list = []

    def close(self) -> None:
        """Release the run folder's lock (``finish`` does; so does the end of the process)."""
        self._release()

    def _write_config(self) -> Path:
        """``config.yaml`` for a new run. On resume the original is kept: the same config (up to
        ``RESUME_IGNORED``) continues, a changed one is refused, or with ``resume=force`` saved
        beside it as ``config.resume-<n>.yaml``."""
        from omegaconf import OmegaConf

        path = self.dir / "config.yaml"
        text = OmegaConf.to_yaml(OmegaConf.create(self.config))
        if not (self.options["resume"] and path.exists() and self.rotation.latest() is not None):
            return atomic_write_text(path, text)
        saved = OmegaConf.to_container(OmegaConf.load(path), resolve=True)
        changes = _config_changes(saved, self.config)
        if not changes:
            return path
        if self.options["resume"] != "force":
            listed = "\n".join(f"  {change}" for change in changes)
            raise ConfigError(
                f"resume=true with a config that differs from {path}:\n{listed}\n"
                f"resume with the run's own config, or pass resume=force to continue with the new one "
                f"(config.yaml is kept; the new config is saved beside it)", [c.split(":")[0] for c in changes])
        n = 1
        while (self.dir / f"config.resume-{n}.yaml").exists():
            n += 1
        tqdm.write(f"resume=force: continuing with a changed config ({'; '.join(changes)}); "
                   f"saved as config.resume-{n}.yaml, {path.name} kept")
        return atomic_write_text(self.dir / f"config.resume-{n}.yaml", text)

    def _cut_logs_to_checkpoint(self) -> None:
        """On resume, the CSV logs as they were at the checkpoint resumed from (empty with none)."""
        if not self.options["resume"]:
            return
        latest = self.rotation.latest()
        if latest is None:
            _truncate_logs(self.dir / "logs", {}, 0)
            return
        meta = Checkpoint.manifest(latest).get("metadata", {})
        _truncate_logs(self.dir / "logs", meta.get("log_sizes"), int(meta["step"]))

    # --- set-up -------------------------------------------------------------------------------
    def _resolve_dir(self) -> Path:
        """``run_dir`` when given; in a hydra multirun (``-m``) job, that job's own folder
        (``hydra.sweep.dir/hydra.sweep.subdir``: distinct per job, also under parallel launchers,
        and the same folder again when a sweep is rerun with ``resume=true`` and a fixed
        ``hydra.sweep.dir``); else ``runs_root/algo/env/<timestamp>-seed<N>``."""
        if self.options["run_dir"]:
            return Path(self.options["run_dir"])
        from hydra.core.hydra_config import HydraConfig
        from hydra.types import RunMode

        # A hydra multirun job (not a plain run, not a ``compose``-built config).
        hydra_cfg = HydraConfig.get() if HydraConfig.initialized() else None
        if hydra_cfg is not None and hydra_cfg.get("mode") == RunMode.MULTIRUN:
            output_dir = (hydra_cfg.get("runtime") or {}).get("output_dir")
            if output_dir:
                return Path(output_dir)
        root = Path(self.options["runs_root"]) / self.algo / self.env_name.replace(":", "_")
        if self.options["resume"] and root.exists():
            candidates = sorted(p for p in root.glob(f"*-seed{self.seed}") if (p / "checkpoints").exists())
            if candidates:
                return candidates[-1]
        stamp = datetime.now().strftime("%Y%m%d-%H%M%S-%f")
        return root / f"{stamp}-seed{self.seed}"

    def _make_logger(self):
        """The TorchRL logger that ``logger`` names (``torchrl.record.loggers``), or ``None``.

        ``csv``: ``logs/scalars/<namespace>/<name>.csv`` (step, value); ``tensorboard``: event
        files under ``tensorboard/``, the flattened config and the final metrics as its hparams
        table; ``mlflow``: a SQLite store ``mlflow.db`` in the run folder, experiment ``project``,
        the flattened config as params;
        ``wandb``: ``wandb/`` in the run folder, with the resolved config, ``project``, ``group``,
        ``tags`` and ``run_name``, in the mode the ``WANDB_MODE`` environment variable gives
        (else ``wandb_mode``; ``disabled``: no logger, nothing written). The wandb run's id is
        kept in ``tracker.json`` in the run folder, so ``resume=true`` continues the same run."""
        kind = self.options["logger"]
        name = self.options["run_name"] or f"{self.algo}-{self.env_name}-seed{self.seed}"
        if kind == "none":
            return None
        package = {"tensorboard": "tensorboard", "mlflow": "mlflow"}.get(kind)
        if package is not None and importlib.util.find_spec(package) is None:
            raise ConfigError(f"logger={kind} needs the {package} package: pip install 'ilrl[trackers]'", ["logger"])
        if kind == "csv":
            from torchrl.record.loggers import CSVLogger

            return CSVLogger(exp_name="logs", log_dir=str(self.dir))
        if kind == "tensorboard":
            from torchrl.record.loggers import TensorboardLogger

            # the config goes in with the final metrics (TensorBoard's hparams table), at the end
            return TensorboardLogger(exp_name="tensorboard", log_dir=str(self.dir))
        if kind == "mlflow":
            import mlflow
            from torchrl.record.loggers import MLFlowLogger

            logger = MLFlowLogger(exp_name=str(self.options["project"]),
                                  tracking_uri=f"sqlite:///{(self.dir / 'mlflow.db').resolve()}",
                                  artifact_location=(self.dir / "mlartifacts").resolve().as_uri())
            mlflow.set_tags({"mlflow.runName": name, "group": self.options["group"] or "",
                             **{f"tag.{tag}": "true" for tag in self.options["tags"] or ()}})
            logger.log_hparams(_hparams(self.config))
            return logger
        # WANDB_MODE's older names too; the mode goes to wandb.init, read anew for each run (TorchRL's
        # offline=True would set WANDB_MODE for the whole process)
        mode = os.environ.get("WANDB_MODE") or self.options["wandb_mode"]
        mode = {"dryrun": "offline", "run": "online"}.get(mode, mode)
        if mode == "disabled":
            return None
        from torchrl.record.loggers import WandbLogger

        extra = {"mode": mode}
        if "log_env_packages" in inspect.signature(WandbLogger.__init__).parameters:
            extra["log_env_packages"] = False  # it would overwrite the config's env key
        return WandbLogger(
            exp_name=name, save_dir=str(self.dir), id=self._tracker_id("wandb"), project=self.options["project"],
            group=self.options["group"], tags=list(self.options["tags"] or []), config=self.config, resume="allow",
            **extra)

    def _tracker_id(self, tracker: str) -> str:
        """The id of this run in ``tracker``: the one in ``tracker.json`` when the run resumes,
        else a new one (drawn from the OS, not from the seeded generators), saved there."""
        path = self.dir / "tracker.json"
        ids = json.loads(path.read_text()) if path.exists() else {}
        if not (self.will_resume() and ids.get(tracker)):
            ids[tracker] = uuid.uuid4().hex[:16]
            atomic_write_json(path, ids)
        return ids[tracker]

    def register(self, **components) -> Run:
        """Register what a checkpoint must hold (modules, optimizers, buffers, env generators...)."""
        for name, component in components.items():
            self.checkpoint.register(name, component)
        return self

    def will_resume(self) -> bool:
        """Whether ``steps()`` will restore a checkpoint (``resume=true`` and one exists): set-up
        that a checkpoint replaces (a BC warm start) is skipped only then."""
        return bool(self.options["resume"]) and self.rotation.latest() is not None

    def restore(self) -> int:
        """With ``resume=true``, load the latest checkpoint; returns the number of completed steps."""
        if not self.options["resume"]:
            return 0
        latest = self.rotation.latest()
        if latest is None:
            tqdm.write(f"resume=true but no checkpoint in {self.dir}: starting from scratch")
            return 0
        self.checkpoint.load(latest)
        meta = Checkpoint.manifest(latest).get("metadata", {})
        self.start_step = int(meta["step"])
        self.counters.update(meta.get("counters", {}))
        self._elapsed_before = float(meta.get("wall_time_s", 0.0))
        self._cpu_before = float(meta.get("cpu_time_s", 0.0))
        self.guard.replay(self.history.rows)
        tqdm.write(f"resumed {self.dir} at step {self.start_step}")
        return self.start_step

    # --- the loop -----------------------------------------------------------------------------
    def save_checkpoint(self, step: int) -> Path:
        metadata = {"step": step, "counters": self.counters, "wall_time_s": self.wall_time(),
                    "cpu_time_s": self.cpu_time(),
                    "log_sizes": _log_sizes(self.dir / "logs")}
        return self.rotation.save(self.checkpoint, step=step, metadata=metadata)

    def wall_time(self) -> float:
        """Seconds of wall time since the run began (resumed runs included)."""
        return self._elapsed_before + time.time() - self._started

    def cpu_time(self) -> float:
        """Seconds of this process's CPU time (all its threads) since the run began, resumed runs
        included: the run's cost without the time other processes took the cores (worker
        processes of a ``process`` or ``ray`` collector are not counted)."""
        return self._cpu_before + time.process_time() - self._cpu_started

    def _on_signal(self, signum, frame) -> None:
        if self._stop_signal is not None:  # a second Ctrl-C stops at once
            raise KeyboardInterrupt
        self._stop_signal = signum
        tqdm.write("stopping after this step (checkpointing); press Ctrl-C again to abort")

    def steps(self, total: int, *, desc: str | None = None) -> Iterator[int]:
        """Yield step indices from the restored step to ``total``; checkpoint every
        ``checkpoint_every`` steps and at the end; on Ctrl-C/SIGTERM checkpoint and exit(130)."""
        start = self.restore()
        if start > 0:
            for hook in self.at_checkpoint:
                hook(start)
        handlers = {}
        if threading_is_main():
            handlers = {sig: signal.signal(sig, self._on_signal) for sig in (signal.SIGINT, signal.SIGTERM)}
        every = int(self.options["checkpoint_every"])
        bar = tqdm(
            total=total, initial=start, desc=desc or self.algo, disable=not self.options["progress"], dynamic_ncols=True
        )
        self.bar = bar
        for shared in _SHARED_BARS:
            shared.update(start)
        try:
            for step in range(start, total):
                self.step = step
                yield step
                done = step + 1
                bar.update(1)
                for shared in _SHARED_BARS:
                    shared.update(1)
                if self._stop_signal is not None:
                    path = self.save_checkpoint(done)
                    bar.close()
                    tqdm.write(f"interrupted: checkpoint {path}; continue with resume=true run_dir={self.dir}")
                    sys.exit(130)
                if every > 0 and done % every == 0 and done < total:
                    self.save_checkpoint(done)
                    for hook in self.at_checkpoint:
                        hook(done)
            self.save_checkpoint(total)
        finally:
            bar.close()
            for sig, handler in handlers.items():
                signal.signal(sig, handler)

    def save_snapshot(self, module: torch.nn.Module, **info) -> Path:
        """Keep ``module``'s weights at the current env-step count under ``snapshots/`` with
        ``info`` (e.g. its evaluation return) appended to ``snapshots/index.json``; for the
        expert zoo's weaker policies."""
        folder = self.dir / "snapshots"
        folder.mkdir(exist_ok=True)
        env_steps = int(self.counters["env_steps"])
        path = folder / f"step{env_steps:09d}.pt"
        tmp = path.with_suffix(".tmp")
        torch.save(module.state_dict(), tmp)
        os.replace(tmp, path)
        index_path = folder / "index.json"
        index = json.loads(index_path.read_text()) if index_path.exists() else []
        index = [row for row in index if row["env_steps"] != env_steps]
        index.append({"env_steps": env_steps, "path": path.name, **info})
        atomic_write_json(index_path, index)
        return path

    def log(self, metrics: Mapping[str, float], step: int | None = None) -> None:
        """Log scalars (``train/``, ``eval/``, ``loss/``, ``time/`` namespaces) to the logger,
        the history and the progress bar's postfix.

        The logger's step is the run's axis, ``counters[axis]`` (env steps collected; BC:
        demonstration samples seen), so that the curves of any two recipes share an x axis;
        ``step`` (the loop's own step, default the current one) is kept in the history and named
        by the divergence guard. With the first values at each axis value go ``train/<axis>``
        (the axis as a column of its own), ``time/wall_s``, ``time/cpu_s`` (:meth:`cpu_time`) and
        ``time/steps_per_s`` (axis units per second of wall time since the run began, resumed runs
        included)."""
        step = self.step if step is None else step
        values = {k: float(v) for k, v in metrics.items()}
        self.guard.check(values, step)
        x = int(self.counters[self.axis])
        self.history.rows.append({"step": step, "x": x, **values})
        if self.logger is not None:
            logged = values
            if x != self._axis_logged:
                self._axis_logged = x
                wall = self.wall_time()
                logged = {f"train/{self.axis}": float(x), "time/wall_s": wall, "time/cpu_s": self.cpu_time(),
                          "time/steps_per_s": x / wall if wall > 0 else 0.0, **values}
            self.logger.log_metrics(logged, step=x)  # one row per call in wandb's history
        key = self.options["key_metric"]
        shown = {k: v for k, v in values.items() if key is None or k == key}
        if shown and getattr(self, "bar", None) is not None:
            self.bar.set_postfix({k.split("/")[-1]: f"{v:.3g}" for k, v in list(shown.items())[:3]}, refresh=False)

    def record_video(self, policy, make_env, *, name: str = "eval/video", max_steps: int = 1000,
                     fps: float = 30) -> Path | None:
        """With ``record_video=true``: one deterministic episode of ``policy`` on
        ``make_env(num_envs=1, from_pixels=True)`` (a gym or dm-control env, e.g.
        ``functools.partial(build_env, cfg.env, seed=cfg.seed + 1, normalizer=normalizer)``) as
        ``videos/<name>.gif`` in the run folder and, where the logger takes videos (wandb,
        TensorBoard and MLflow, given their video packages), through its ``log_video`` at the
        current axis value; returns the GIF's path (``None`` when off). The episode runs on
        forked random generators: a run records the same numbers with and without a video."""
        if not self.options["record_video"]:
            return None
        from ilrl.envs.render import record_episode, write_gif

        states = random.getstate(), np.random.get_state()
        try:
            with torch.random.fork_rng(devices=[]):
                env = make_env(num_envs=1, from_pixels=True)
                frames = record_episode(policy, env, max_steps=max_steps)
                env.close()
        except (ValueError, ImportError) as error:  # an env without pixel frames (Doors, Lane), a renderer missing
            tqdm.write(f"record_video: no video ({type(error).__name__}: {error})")
            return None
        finally:
            random.setstate(states[0])
            np.random.set_state(states[1])
        path = write_gif(frames, self.dir / "videos" / f"{name.replace('/', '_')}.gif", fps=fps)
        if self.logger is not None and self.options["logger"] != "csv":  # csv: the GIF is the video
            video = torch.from_numpy(frames).permute(0, 3, 1, 2).unsqueeze(0)  # [1, T, C, H, W]
            try:
                self.logger.log_video(name, video, step=int(self.counters[self.axis]), fps=fps)
            except ImportError as error:  # wandb and TensorBoard encode with moviepy, MLflow with torchcodec
                tqdm.write(f"record_video: {path} written, not sent to the {self.options['logger']} logger ({error})")
        return path

    def _close_logger(self, metrics: Mapping) -> None:
        """Give the tracker the final metrics (the numbers and strings of ``metrics.json``): the
        wandb run's summary, TensorBoard's hparams table, MLflow metrics ``final/<key>``; end its run."""
        if self.logger is None:
            return
        final = {k: v for k, v in metrics.items() if isinstance(v, (int, float, str)) and not isinstance(v, bool)}
        kind = self.options["logger"]
        if kind == "wandb":
            self.logger.experiment.summary.update(final)
            self.logger.experiment.finish()
        elif kind == "tensorboard":
            numbers = {f"final/{k}": float(v) for k, v in final.items() if not isinstance(v, str)}
            self.logger.experiment.add_hparams(_hparams(self.config), numbers, run_name=".")
            self.logger.experiment.flush()
        elif kind == "mlflow":
            import mlflow

            mlflow.log_metrics({f"final/{k}": float(v) for k, v in final.items() if not isinstance(v, str)})
            mlflow.end_run()

    def finish(self, evaluation: Mapping, **extra) -> dict:
        """Write ``metrics.json`` (the ``evaluation`` entries, the step counters, ``wall_time_s``,
        ``cpu_time_s``, ``seed``, ``config``, ``run_dir`` and ``extra``) and ``learning_curve.png``; return the metrics."""
        metrics = {
            **dict(evaluation),
            **self.counters,
            "wall_time_s": self.wall_time(),
            "cpu_time_s": self.cpu_time(),
            "seed": self.seed,
            "config": str(self.config_path.resolve()),
            "run_dir": str(self.dir.resolve()),
            **extra,
        }
        atomic_write_json(self.dir / "metrics.json", metrics)
        plot_history(self.history.rows, self.dir / "learning_curve.png", title=f"{self.algo} on {self.env_name}",
                     xlabel=AXIS_LABELS.get(self.axis, self.axis))
        self._close_logger(metrics)
        self.close()
        return metrics


def _hparams(config: Mapping) -> dict:
    """The config flattened to dotted keys, lists as strings: what TensorBoard and MLflow take."""
    return {key: value if isinstance(value, (bool, int, float, str)) else str(value)
            for key, value in flatten(config).items()}


def threading_is_main() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def plot_history(rows: list[dict], path: Path, *, title: str = "", xlabel: str = "step") -> Path | None:
    """One panel per ``eval/``, ``loss/`` and ``train/`` series against the run's axis (a row's
    ``x``; its ``step`` in rows without one), saved as a PNG."""
    series: dict[str, tuple[list, list]] = {}
    for row in rows:
        for name, value in row.items():
            if name not in ("step", "x") and name.split("/")[0] in ("eval", "loss", "train") and math.isfinite(value):
                series.setdefault(name, ([], []))
                series[name][0].append(row.get("x", row["step"]))
                series[name][1].append(value)
    if not series:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = sorted(series, key=lambda n: (not n.startswith("eval"), n))[:6]
    fig, axes = plt.subplots(1, len(names), figsize=(4 * len(names), 3.2), squeeze=False)
    for ax, name in zip(axes[0], names):
        steps, values = series[name]
        ax.plot(steps, values, marker="o" if len(steps) < 30 else None)
        ax.set_title(name)
        ax.set_xlabel(xlabel)
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    os.replace(tmp, path)
    return path


def load_metrics(run_dir: str | os.PathLike) -> dict:
    with open(Path(run_dir) / "metrics.json") as handle:
        return json.load(handle)


class GeneratorState:
    """A ``torch.Generator`` (an env's, a sampler's) as a checkpoint component, so a resumed run
    draws the same random numbers as an uninterrupted one."""

    def __init__(self, generator: torch.Generator):
        self.generator = generator

    def state_dict(self) -> dict:
        return {"state": self.generator.get_state()}

    def load_state_dict(self, state: Mapping) -> None:
        self.generator.set_state(state["state"])


def episode_returns(batch, reward_key=("next", "reward")) -> torch.Tensor:
    """Returns of the episodes that end inside a collected [B, T] batch, summed over the batch's
    rows (episodes that started before the batch are then partial); ``reward_key`` picks the
    reward (``("next", "env_reward")``: the true one under an imitation reward)."""
    done = batch["next", "done"].squeeze(-1)
    reward = batch[reward_key].squeeze(-1)
    returns = []
    for row in range(done.shape[0]):
        start = 0
        for end in done[row].nonzero().flatten().tolist():
            returns.append(reward[row, start : end + 1].sum())
            start = end + 1
    return torch.stack(returns) if returns else torch.zeros(0)


class UpdateBudget:
    """Gradient updates owed at an update-to-data ratio: ``take(n_env_steps)`` returns how many
    updates to run now, carrying the fraction over (UTD 0.25 gives one update every 4 steps)."""

    def __init__(self, ratio: float):
        if ratio <= 0:
            raise ValueError(f"the update-to-data ratio must be > 0, got {ratio}")
        self.ratio = ratio
        self.owed = 0.0

    def take(self, env_steps: int) -> int:
        self.owed += self.ratio * env_steps
        now = int(self.owed)
        self.owed -= now
        return now

    def state_dict(self) -> dict:
        return {"owed": self.owed}

    def load_state_dict(self, state: Mapping) -> None:
        self.owed = float(state["owed"])


def keep_snapshot(run: Run, module: torch.nn.Module):
    """An ``on_evaluation`` callback saving ``module`` with its evaluation return."""

    def callback(metrics: Mapping) -> None:
        run.save_snapshot(module, return_mean=metrics["return_mean"], return_std=metrics["return_std"])

    return callback
