"""Run machinery shared by every recipe: seeding, run folder, resolved config, TorchRL logger,
progress bar, periodic checkpoints with exact resume, clean interrupt, final metrics and a plot.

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
"""

from __future__ import annotations

import json
import math
import os
import random
import signal
import sys
import time
from collections.abc import Iterator, Mapping
from datetime import datetime
from pathlib import Path

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf
from torchrl.checkpoint import Checkpoint, CheckpointRotation, GlobalRNGState
from tqdm.auto import tqdm

from ilrl.io import atomic_write_json, atomic_write_text

LOGGERS = ("csv", "wandb", "none")
RUN_DEFAULTS = {
    "seed": 0,
    "run_dir": None,
    "runs_root": "runs",
    "resume": False,
    "logger": "csv",
    "wandb_mode": "offline",
    "checkpoint_every": 1000,
    "keep_checkpoints": 2,
    "progress": True,
    "key_metric": None,
}


class NonFiniteLossError(FloatingPointError):
    """A loss term became NaN or infinite; the message names the term."""


def check_finite(losses: Mapping[str, torch.Tensor], step: int | None = None) -> None:
    """Raise :class:`NonFiniteLossError` naming the first non-finite ``loss_*`` term."""
    for name, value in losses.items():
        if not name.startswith("loss"):
            continue
        # a scalar's .item() is ~20x cheaper than torch.isfinite(...).all() on this CPU (every update pays it)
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
    are read from it when present (``seed``, ``run_dir``, ``resume``, ``logger``, ...)."""

    def __init__(self, cfg, *, algo: str, env_name: str | None = None):
        self.config = _as_dict(cfg)
        self.options = {**RUN_DEFAULTS, **{k: self.config[k] for k in RUN_DEFAULTS if k in self.config}}
        if self.options["logger"] not in LOGGERS:
            raise ValueError(f"logger must be one of {LOGGERS}, got {self.options['logger']!r}")
        self.algo = algo
        self.seed = int(self.options["seed"])
        self.env_name = env_name or str(self.config.get("env", "env"))
        self.dir = self._resolve_dir()
        self.dir.mkdir(parents=True, exist_ok=True)
        self.config_path = atomic_write_text(self.dir / "config.yaml", OmegaConf.to_yaml(OmegaConf.create(self.config)))
        seed_everything(self.seed)
        self.history = _History()
        self.checkpoint = Checkpoint(rng=GlobalRNGState(), history=self.history)
        self.rotation = CheckpointRotation(self.dir / "checkpoints", keep_last=int(self.options["keep_checkpoints"]))
        self.logger = self._make_logger()
        self.start_step = 0
        self.step = 0
        self._stop_signal: int | None = None
        self._started = time.time()
        self._elapsed_before = 0.0
        self.counters = {"env_steps": 0, "updates": 0}
        # Called with the step after each periodic checkpoint, and at the start step of a resumed
        # run: what a loop must put in a reproducible state there (restart in-flight episodes,
        # ilrl.collectors.backends.restart_episodes_at_checkpoints), the same in both runs.
        self.at_checkpoint: list = []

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
        kind = self.options["logger"]
        if kind == "none":
            return None
        if kind == "csv":
            from torchrl.record.loggers import CSVLogger

            return CSVLogger(exp_name="logs", log_dir=str(self.dir))
        from torchrl.record.loggers import WandbLogger

        offline = self.options["wandb_mode"] != "online"
        return WandbLogger(exp_name=f"{self.algo}-{self.env_name}-seed{self.seed}", offline=offline, save_dir=str(self.dir))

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
        tqdm.write(f"resumed {self.dir} at step {self.start_step}")
        return self.start_step

    # --- the loop -----------------------------------------------------------------------------
    def save_checkpoint(self, step: int) -> Path:
        metadata = {"step": step, "counters": self.counters, "wall_time_s": self.wall_time()}
        return self.rotation.save(self.checkpoint, step=step, metadata=metadata)

    def wall_time(self) -> float:
        return self._elapsed_before + time.time() - self._started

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
        try:
            for step in range(start, total):
                self.step = step
                yield step
                done = step + 1
                bar.update(1)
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
        the history and the progress bar's postfix."""
        step = self.step if step is None else step
        values = {k: float(v) for k, v in metrics.items()}
        self.history.rows.append({"step": step, **values})
        if self.logger is not None:
            for name, value in values.items():
                self.logger.log_scalar(name, value, step=step)
        key = self.options["key_metric"]
        shown = {k: v for k, v in values.items() if key is None or k == key}
        if shown and getattr(self, "bar", None) is not None:
            self.bar.set_postfix({k.split("/")[-1]: f"{v:.3g}" for k, v in list(shown.items())[:3]}, refresh=False)

    def finish(self, evaluation: Mapping, **extra) -> dict:
        """Write ``metrics.json`` (DESIGN.md's keys) and the learning-curve plot; return the metrics."""
        metrics = {
            **dict(evaluation),
            **self.counters,
            "wall_time_s": self.wall_time(),
            "seed": self.seed,
            "config": str(self.config_path.resolve()),
            "run_dir": str(self.dir.resolve()),
            **extra,
        }
        atomic_write_json(self.dir / "metrics.json", metrics)
        plot_history(self.history.rows, self.dir / "learning_curve.png", title=f"{self.algo} on {self.env_name}")
        if self.logger is not None and hasattr(self.logger, "experiment") and self.options["logger"] == "wandb":
            self.logger.experiment.finish()
        return metrics


def threading_is_main() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def plot_history(rows: list[dict], path: Path, *, title: str = "") -> Path | None:
    """One panel per ``eval/`` and ``loss/`` series against the step, saved as a PNG."""
    series: dict[str, tuple[list, list]] = {}
    for row in rows:
        for name, value in row.items():
            if name != "step" and name.split("/")[0] in ("eval", "loss", "train") and math.isfinite(value):
                series.setdefault(name, ([], []))
                series[name][0].append(row["step"])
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
        ax.set_xlabel("step")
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
