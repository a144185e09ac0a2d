"""One recipe, the same env steps, on each collection backend: final return and throughput.

Default: GAIL-PPO on Doors (egocentric encoding + BC warm start, recipes/gail/README.md's best
row), 800k env steps per run, seeds 0-2, the single-process collector (64 grids) against Ray
with 2 local workers (32 grids each: the same 64 simulators and 2048-step batches).

    python benchmarks/collector_backends.py                         # 3 seeds x 2 backends
    python benchmarks/collector_backends.py --quick                 # smoke: tiny budget, 1 seed
    python benchmarks/collector_backends.py --backends direct ray process --seeds 0 -- total_frames=200000

Whole runs cannot interleave like the other benchmarks' chunks, so the backend order alternates
from seed to seed. A run with a ``metrics.json`` under ``--out`` is read, not rerun. Prints a
Markdown table and writes ``--out``/collector_backends.json.
"""

from __future__ import annotations

import argparse
import json
import statistics
from pathlib import Path

from ilrl.io import atomic_write_json

GAIL_DOORS = ["policy.encoding=egocentric", "critic.encoding=egocentric", "discriminator.encoding=egocentric",
              "bc_warm_start.updates=2000"]
# backend -> overrides keeping 64 simulators per batch in all
BACKENDS = {
    "direct": ["collector.backend=direct", "num_envs=64"],
    "ray": ["collector.backend=ray", "collector.num_workers=2", "num_envs=32"],
    "process": ["collector.backend=process", "collector.num_workers=2", "num_envs=32"],
}
QUICK = ["total_frames=8192", "eval_every=2", "bc_warm_start.updates=50"]


def run_one(recipe: str, backend: str, seed: int, overrides: list[str], out: Path) -> dict:
    from ilrl.recipes import run_recipe

    run_dir = out / recipe / backend / f"seed{seed}"
    if (run_dir / "metrics.json").exists():
        return json.loads((run_dir / "metrics.json").read_text())
    return run_recipe(recipe, [*overrides, *BACKENDS[backend], f"seed={seed}", f"run_dir={run_dir}",
                               "progress=false", "resume=true"])


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--recipe", default="gail_ppo")
    parser.add_argument("--backends", nargs="+", default=["direct", "ray"], choices=sorted(BACKENDS))
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--out", type=Path, default=Path("runs/benchmarks/collector_backends"))
    parser.add_argument("overrides", nargs="*", help="recipe overrides (after --)")
    args = parser.parse_args(argv)
    overrides = [*(GAIL_DOORS if args.recipe == "gail_ppo" else []), *(QUICK if args.quick else []), *args.overrides]
    if args.quick:
        args.seeds = args.seeds[:1]
    rows: dict[str, list[dict]] = {backend: [] for backend in args.backends}
    for index, seed in enumerate(args.seeds):
        order = args.backends if index % 2 == 0 else list(reversed(args.backends))
        for backend in order:
            metrics = run_one(args.recipe, backend, seed, overrides, args.out)
            rows[backend].append({"seed": seed, "return_mean": metrics["return_mean"],
                                  "env_steps": metrics["env_steps"], "wall_time_s": metrics["wall_time_s"],
                                  "steps_per_s": metrics["env_steps"] / metrics["wall_time_s"]})
    baseline = statistics.median(r["steps_per_s"] for r in rows[args.backends[0]])
    print(f"| backend ({args.recipe}) | seeds | final return per seed | mean | env steps | wall s (median) "
          f"| env steps/s (median) | vs {args.backends[0]} |")
    print("|---|---|---|---:|---:|---:|---:|---:|")
    for backend, runs in rows.items():
        speed = statistics.median(r["steps_per_s"] for r in runs)
        returns = ", ".join(f"{r['return_mean']:.2f}" for r in runs)
        print(f"| {backend} | {', '.join(str(r['seed']) for r in runs)} | {returns} | "
              f"{statistics.mean(r['return_mean'] for r in runs):.2f} | {runs[0]['env_steps']} | "
              f"{statistics.median(r['wall_time_s'] for r in runs):.0f} | {speed:.0f} | {speed / baseline:.2f}x |")
    args.out.mkdir(parents=True, exist_ok=True)
    result = {"recipe": args.recipe, "overrides": overrides, "rows": rows}
    atomic_write_json(args.out / "collector_backends.json", result)
    return result


if __name__ == "__main__":
    main()
