"""What every benchmark script records beside its figures: the machine, and the JSON report."""

from __future__ import annotations

import cProfile
import io
import json
import os
import platform
import pstats
import sys
import time
from collections.abc import Callable
from pathlib import Path

import tensordict
import torch
import torchrl


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def machine_note(**extra) -> dict:
    """Cores, CPU, versions, torch threads and the load average now (the machine is shared)."""
    return {
        "cpu_count": os.cpu_count(),
        "processor": cpu_model(),
        "python": platform.python_version(),
        "torch": torch.__version__,
        "torchrl": torchrl.__version__,
        "tensordict": tensordict.__version__,
        "torch_threads": torch.get_num_threads(),
        "loadavg_start": os.getloadavg(),
        **extra,
    }


def command_line(argv: list[str] | None) -> str:
    return " ".join([Path(sys.argv[0]).name] + (argv if argv is not None else sys.argv[1:]))


def write_report(out: str | Path, report: dict) -> Path:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(report, indent=2))
    print(f"\nwrote {out}")
    return out


def timed(step: Callable[[], object]) -> Callable[[int], tuple[float, float]]:
    """A chunk function: run ``step`` ``n`` times, return (wall seconds, this process's CPU seconds)."""

    def chunk(n: int) -> tuple[float, float]:
        cpu, wall = time.process_time(), time.perf_counter()
        for _ in range(n):
            step()
        return time.perf_counter() - wall, time.process_time() - cpu

    return chunk


def interleaved(chunks: dict[str, Callable[[int], tuple[float, float]]], n: int, repeats: int) -> dict[str, list]:
    """Each chunk function (:func:`timed`'s) once on ``max(2, n // 5)`` steps as a warm-up
    (allocator, autograd caches, first-call paths), then ``repeats`` rounds of ``n`` steps each,
    the rows' order rotating every round; returns each row's (wall, CPU) seconds per round."""
    names = list(chunks)
    for name in names:
        chunks[name](max(2, n // 5))
    times: dict[str, list] = {name: [] for name in names}
    for repeat in range(repeats):
        shift = repeat % len(names)
        for name in names[shift:] + names[:shift]:
            times[name].append(chunks[name](n))
    return times


def cprofile(run: Callable[[], object], top: int) -> str:
    """cProfile of one call of ``run``: the ``top`` functions by own time, then by cumulative time."""
    profiler = cProfile.Profile()
    profiler.enable()
    try:
        run()
    finally:
        profiler.disable()
    out = io.StringIO()
    stats = pstats.Stats(profiler, stream=out)
    stats.sort_stats("tottime").print_stats(top)
    stats.sort_stats("cumulative").print_stats(top)
    return out.getvalue()
