"""Time to a result on Hopper-v5: env steps, wall-clock and CPU seconds until a run's evaluation first
reaches a normalised return of 0.9, for ilrl's DAC-SAC and GAIL-PPO recipes and for
HumanCompatibleAI/imitation's GAIL with its benchmark settings, on one machine.

Rows:
- **ilrl DAC-SAC**: ``recipes/dac/dac_sac.py`` with the Hopper command of ``docs/results/dac.md``
  (10 zoo trajectories, observation normalisation, 5000 random frames, an evaluation every 10,000
  env steps), cut at ``--dac-frames`` env steps (the loop's length only: its curve up to there is the
  200,000-step command's).
- **ilrl GAIL-PPO**: ``recipes/gail/gail_ppo.py`` with the Hopper command of ``recipes/gail`` (10
  trajectories, 8 envs, 2048 frames per batch, 10 PPO epochs, a BC warm start of 5000 updates, an
  evaluation every 25 iterations, 622,592 env steps), with the recipe's default ``ppo.compile=auto``.
- **ilrl GAIL-PPO, no BC warm start**: the same with ``bc_warm_start.updates=0`` and 716,800 env
  steps (``recipes/gail``'s cold Hopper command): adversarial training alone, as imitation's GAIL.
- **imitation GAIL**: ``benchmarks/imitation_gail_train.py`` in ``benchmarks/.venv-imitation``
  (imitation 1.0.1's tuned seals-Hopper GAIL settings, on Hopper-v4; no BC warm start), on the same
  zoo demonstrations, for the CPU budget of ilrl's GAIL-PPO without a warm start: by default the
  longest of those runs (the GAIL-PPO row's, or any row's, where that row is not run).

An ilrl run stops after its first evaluation at the target (``--full-runs``: it runs to its end);
the imitation run stops at its budget.

Every time counts from the process's start: set-up, demonstrations, BC warm start, compilation,
evaluations. The recipes log ``time/wall_s`` and ``time/cpu_s`` at each evaluation; the
evaluations are 10 deterministic episodes on both sides, normalised with the zoo's expert and random
returns. The CPU time (one torch thread per run) is the figure to compare where runs share the
cores: with ``--jobs 2`` on 2 cores each run has a core but they share the memory bus.

    python benchmarks/time_to_result.py --jobs 2     # 3 seeds of each ilrl row, then imitation; 2-3 core-hours
    python benchmarks/time_to_result.py --report-only    # the table again from the run folders
    python benchmarks/time_to_result.py --quick          # smoke test (InvertedPendulum, tiny budgets)

The report is ``--out`` (default ``runs/benchmarks/time_to_result.json``), with a plot of each run's
curve against CPU minutes beside it; the runs go to ``--runs`` (default the report's path without
``.json``), one folder per row and seed. A folder that already holds a finished run (``metrics.json``)
or an evaluation at the target is read, not run again.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from reporting import command_line, machine_note, write_report

REPO = Path(__file__).resolve().parents[1]
IMITATION_PYTHON = REPO / "benchmarks" / ".venv-imitation" / "bin" / "python"
HOPPER_DEMOS = ["env=gym:Hopper-v5", "demos.n_trajectories=10", "normalize=true"]
GAIL_HOPPER = [*HOPPER_DEMOS, "demos.n_transitions=null", "num_envs=8", "frames_per_batch=2048", "ppo.epochs=10",
               "ppo.entropy_coeff=0.0", "eval_every=25", "eval_episodes=10", "checkpoint_every=25"]
GAIL_COLD = "ilrl GAIL-PPO, no BC warm start"
ROWS = {
    "ilrl DAC-SAC": ("recipes/dac/dac_sac.py", [*HOPPER_DEMOS, "init_random_frames=5000", "eval_every=10000"]),
    "ilrl GAIL-PPO": ("recipes/gail/gail_ppo.py", [*GAIL_HOPPER, "total_frames=622592", "bc_warm_start.updates=5000"]),
    GAIL_COLD: ("recipes/gail/gail_ppo.py", [*GAIL_HOPPER, "total_frames=716800", "bc_warm_start.updates=0"]),
}
QUICK = {
    "ilrl DAC-SAC": ["env=gym:InvertedPendulum-v5", "total_frames=400", "init_random_frames=100", "eval_every=200",
                     "eval_episodes=2", "eval_num_envs=2"],
    "ilrl GAIL-PPO": ["env=gym:InvertedPendulum-v5", "num_envs=2", "frames_per_batch=128", "total_frames=256",
                      "ppo.epochs=1", "ppo.compile=false", "eval_every=1", "eval_episodes=2", "eval_num_envs=2"],
}
QUICK[GAIL_COLD] = QUICK["ilrl GAIL-PPO"]
FOLDERS = {"ilrl DAC-SAC": "DAC-SAC", "ilrl GAIL-PPO": "GAIL-PPO", GAIL_COLD: "GAIL-PPO-cold"}
IMITATION = "imitation GAIL (tuned seals-Hopper settings)"


def read_scalar(run_dir: Path, name: str) -> dict[int, float]:
    path = run_dir / "logs" / "scalars" / f"{name}.csv"
    with open(path, newline="") as f:
        return {int(float(x)): float(v) for x, v in csv.reader(f)}


def ilrl_curve(run_dir: Path) -> list[dict]:
    """Each evaluation of a recipe run: env steps, normalised return, wall and CPU seconds then."""
    returns = read_scalar(run_dir, "eval/normalized_return")
    wall, cpu = read_scalar(run_dir, "time/wall_s"), read_scalar(run_dir, "time/cpu_s")
    return [{"env_steps": x, "normalized_return": v, "wall_s": wall[x], "cpu_s": cpu[x]} for x, v in sorted(returns.items())]


def first_at(curve: list[dict], target: float) -> dict | None:
    return next((point for point in curve if point["normalized_return"] >= target), None)


def reached_target(run_dir: Path, target: float) -> bool:
    """Whether an evaluation logged so far reached ``target`` (a line still being written is skipped)."""
    path = run_dir / "logs" / "scalars" / "eval" / "normalized_return.csv"
    if not path.exists():
        return False
    for line in path.read_text().splitlines():
        try:
            if float(line.split(",")[1]) >= target:
                return True
        except (IndexError, ValueError):
            continue
    return False


def run_ilrl(script: str, overrides: list[str], run_dir: Path, target: float, stop_at_target: bool) -> list[dict]:
    """Run a recipe (unless its folder holds a finished run) and read its evaluations. With
    ``stop_at_target`` the run is stopped (Ctrl-C: it checkpoints and exits) after its first
    evaluation at ``target``: the figure is read there, and the rest of the run would change nothing."""
    if not (run_dir / "metrics.json").exists() and not (stop_at_target and reached_target(run_dir, target)):
        shutil.rmtree(run_dir, ignore_errors=True)
        cmd = [sys.executable, str(REPO / script), *overrides, f"run_dir={run_dir}", "progress=false"]
        log = run_dir.with_suffix(".log")
        log.parent.mkdir(parents=True, exist_ok=True)
        print("running:", " ".join(cmd[1:]), flush=True)
        with open(log, "w") as out:
            proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, cwd=REPO,
                                    env={**os.environ, "OMP_NUM_THREADS": "1"})
            while proc.poll() is None:
                time.sleep(5)
                if stop_at_target and reached_target(run_dir, target):
                    proc.send_signal(signal.SIGINT)
                    proc.wait()
                    break
        if proc.returncode not in (0, 130):  # 130: stopped at the target
            raise subprocess.CalledProcessError(proc.returncode, cmd)
    return ilrl_curve(run_dir)


def run_imitation(demos: Path, seed: int, budget_cpu_s: float, reference: dict, out: Path, quick: bool) -> list[dict]:
    if out.exists():
        return [json.loads(line) for line in out.read_text().splitlines() if line.startswith("{")]
    cmd = [str(IMITATION_PYTHON), str(REPO / "benchmarks" / "imitation_gail_train.py"), "--demos", str(demos),
           "--seed", str(seed), "--budget-cpu-s", str(budget_cpu_s),
           "--expert-return", str(reference["expert_return"]), "--random-return", str(reference["random_return"])]
    if quick:
        cmd += ["--env", "InvertedPendulum-v4", "--eval-every", "4096", "--eval-episodes", "2"]
    print("running:", " ".join(cmd[1:]), flush=True)
    done = subprocess.run(cmd, check=True, capture_output=True, text=True, cwd=REPO)
    tmp = out.with_suffix(".tmp")
    tmp.write_text(done.stdout)
    os.replace(tmp, out)
    return [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]


def summary(name: str, seed: int, curve: list[dict], target: float) -> dict:
    reached = first_at(curve, target)
    last = curve[-1] if curve else {}
    return {
        "row": name, "seed": seed, "reached": reached is not None,
        **{f"{key}_to_target": (reached or {}).get(key) for key in ("env_steps", "wall_s", "cpu_s")},
        "final_env_steps": last.get("env_steps"), "final_normalized_return": last.get("normalized_return"),
        "best_normalized_return": max((p["normalized_return"] for p in curve), default=None),
        "total_cpu_s": last.get("cpu_s"), "curve": curve,
    }


def plot(rows: list[dict], target: float, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.6))
    colours: dict[str, str] = {}
    for row in rows:
        first = row["row"] not in colours  # one legend entry per row, on its first seed
        colour = colours.setdefault(row["row"], f"C{len(colours)}")
        ax.plot([p["cpu_s"] / 60 for p in row["curve"]], [p["normalized_return"] for p in row["curve"]],
                color=colour, marker=".", label=row["row"] if first else None)
    ax.axhline(target, color="grey", linestyle="--", linewidth=0.8)
    ax.set_xscale("log")  # GAIL-PPO's minutes beside DAC's tens of minutes
    ax.set_xlabel("CPU minutes since the run's start (one thread; log scale)")
    ax.set_ylabel("normalised return (Hopper)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def fmt(value, spec: str) -> str:
    return "—" if value is None else format(value, spec)


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--rows", nargs="+", default=list(ROWS), choices=list(ROWS))
    parser.add_argument("--dac-frames", type=int, default=120_000, help="DAC-SAC's total_frames")
    parser.add_argument("--target", type=float, default=0.9)
    parser.add_argument("--jobs", type=int, default=1, help="ilrl runs at a time")
    parser.add_argument("--imitation-seeds", type=int, nargs="*", default=[0])
    parser.add_argument("--imitation-budget-cpu-s", type=float, default=None,
                        help="default: the longest CPU time of ilrl's GAIL-PPO runs without a warm start")
    parser.add_argument("--no-imitation", action="store_true")
    parser.add_argument("--full-runs", action="store_true",
                        help="run each ilrl recipe to its end (default: stop after its first evaluation at the target)")
    parser.add_argument("--report-only", action="store_true", help="read the run folders; run nothing")
    parser.add_argument("--quick", action="store_true", help="smoke test: InvertedPendulum, tiny budgets")
    parser.add_argument("--out", default=str(REPO / "runs" / "benchmarks" / "time_to_result.json"),
                        help="the JSON report (the plot beside it)")
    parser.add_argument("--runs", default=None, help="the run folders (default: --out without .json)")
    args = parser.parse_args(argv)
    report_path = Path(args.out)
    out = Path(args.runs) if args.runs else report_path.with_suffix("")
    note = machine_note()
    jobs = []
    for name in args.rows:
        script, overrides = ROWS[name]
        if args.quick:
            overrides = QUICK[name]
        elif name == "ilrl DAC-SAC":
            overrides = [*overrides, f"total_frames={args.dac_frames}"]
        for seed in args.seeds:
            jobs.append((name, seed, script, [*overrides, f"seed={seed}"], out / f"{FOLDERS[name]}-seed{seed}"))

    def one(job):
        name, seed, script, overrides, run_dir = job
        curve = (ilrl_curve(run_dir) if args.report_only
                 else run_ilrl(script, overrides, run_dir, args.target, not args.full_runs))
        return summary(name, seed, curve, args.target)

    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        rows = list(pool.map(one, jobs))
    if not args.no_imitation:
        budget = args.imitation_budget_cpu_s
        if budget is None:
            gail = ([r for r in rows if r["row"] == GAIL_COLD] or [r for r in rows if r["row"] == "ilrl GAIL-PPO"]
                    or rows)
            budget = max(r["total_cpu_s"] for r in gail)
        for seed in args.imitation_seeds:
            result = out / f"imitation-seed{seed}.jsonl"
            if args.report_only and not result.exists():
                continue
            if not result.exists() and not IMITATION_PYTHON.exists():
                print(f"imitation rows skipped: {IMITATION_PYTHON} not found (benchmarks/setup_imitation_venv.sh)")
                break
            demos = out / "hopper_demos.npz"
            if not demos.exists():
                write_hopper_demos(demos, args.quick)
            curve = run_imitation(demos, seed, budget, reference_returns(args.quick), result, args.quick)
            rows.append({**summary(IMITATION, seed, curve, args.target), "budget_cpu_s": budget})
    print(f"\n| row | seed | env steps to {args.target} | wall s | CPU s | best | last (at env steps) |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        print(f"| {r['row']} | {r['seed']} | {fmt(r['env_steps_to_target'], ',')} | {fmt(r['wall_s_to_target'], '.0f')} "
              f"| {fmt(r['cpu_s_to_target'], '.0f')} | {fmt(r['best_normalized_return'], '.3f')} "
              f"| {fmt(r['final_normalized_return'], '.3f')} ({fmt(r['final_env_steps'], ',')}) |")
    plot(rows, args.target, report_path.with_suffix(".png"))
    report = {"benchmark": "time_to_result", "command": command_line(argv), "target": args.target,
              "machine": {**note, "loadavg_end": os.getloadavg()}, "rows": rows}
    write_report(report_path, report)
    return report


def reference_returns(quick: bool) -> dict:
    from ilrl.experts.zoo import reference_returns as zoo_reference

    return zoo_reference("gym:InvertedPendulum-v5" if quick else "gym:Hopper-v5")


def write_hopper_demos(path: Path, quick: bool) -> None:
    """The zoo's 10 demonstrations (ilrl's rows read the same) as imitation's .npz."""
    from gail_throughput import write_demos_npz
    from omegaconf import OmegaConf

    env = "gym:InvertedPendulum-v5" if quick else "gym:Hopper-v5"
    cfg = OmegaConf.create({"env": env, "demos": {"path": None, "n_trajectories": 10, "n_transitions": None}})
    write_demos_npz(cfg, path)


if __name__ == "__main__":
    main()
