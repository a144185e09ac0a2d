"""Speed of the exact tabular solvers (ilrl.tabular) at |S| = 100, |A| = 2, H = 100.

1. The VAIL LP (``ilrl.tabular.vail``: the matching LP and the best / worst LPs over its optimal
   set) on Reset Cliff and Standard Imitation, split into build / solver LP / best LP / worst LP,
   for N in {10, 100, 1000} and a uniform or the lower-bound rho. ``--before`` adds the
   plain formulation (d - target = u - v on the matched entries, one flow row per
   state and step with dense reset rows, the optimal set as a loss cap): minutes on Reset Cliff.
2. TAIL (``ilrl.tabular.tail``, no-regret iterations) against the MIMIC-MD LP it approximates
   (``ilrl.tabular.mimic_md``) on a random MDP of that size (dense random transitions, where no
   aggregation applies and the LP has 2 million non-zeros): time, loss above the LP optimum,
   and TAIL's gap beside the LP optimal set's range of gaps.
3. ``--recipe``: the wall time of the whole default figure set,
   ``python recipes/tabular/sample_complexity.py``.

Times are wall-clock seconds with one thread (median of ``--repeats`` runs) and, beside them,
CPU seconds of this process (less sensitive to other jobs on the machine).

    python benchmarks/tabular_speed.py                    # VAIL grid + TAIL vs LP, a few minutes
    python benchmarks/tabular_speed.py --before --recipe  # + the plain formulation and the figure set
    python benchmarks/tabular_speed.py --quick            # smoke test (small sizes, seconds)
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from scipy import sparse

from ilrl.envs.tabular import FiniteMDP, ResetCliff, StandardImitation, lower_bound_rho
from ilrl.tabular import empirical_occupancy, flow_constraints, mimic_md, tail, vail
from ilrl.tabular.occupancy_lp import _matching_program, _optimal_face, solve

REPO = Path(__file__).resolve().parents[1]


def timed(function, *args, **kwargs):
    """``(result, wall seconds, CPU seconds)`` of one call."""
    wall, cpu = time.perf_counter(), time.process_time()
    result = function(*args, **kwargs)
    return result, time.perf_counter() - wall, time.process_time() - cpu


def make(instance: str, n_states: int, horizon: int, rho_kind: str, n_trajectories: int) -> FiniteMDP:
    cls = ResetCliff if instance == "reset_cliff" else StandardImitation
    n_rho = n_states - 1 if instance == "reset_cliff" else n_states
    rho = lower_bound_rho(n_rho, max(n_trajectories, n_rho)) if rho_kind == "lower_bound" else None
    return cls(n_states, 2, horizon, rho)


def vail_breakdown(mdp: FiniteMDP, data) -> dict:
    """Build, solver LP, best LP and worst LP of ``vail`` timed separately (the same steps as ``l1_matching``)."""
    target = empirical_occupancy(data, mdp.n_states, mdp.n_actions).numpy()
    allowed = np.ones(target.shape, dtype=bool)
    program, build, build_cpu = timed(_matching_program, mdp, target, allowed)
    result, main, main_cpu = timed(solve, program.cost, method="highs-ds", **program.problem)
    face = _optimal_face(program, result, 1e-9)
    best, best_s, best_cpu = timed(solve, -program.value_cost, method="highs-ds", **face)
    worst, worst_s, worst_cpu = timed(solve, program.value_cost, method="highs-ds", **face)
    return {
        "build_s": build, "solver_lp_s": main, "best_lp_s": best_s, "worst_lp_s": worst_s,
        "cpu_s": build_cpu + main_cpu + best_cpu + worst_cpu,
        "rows": program.problem["A_eq"].shape[0] + program.problem["A_ub"].shape[0],
        "columns": program.problem["A_eq"].shape[1],
        "nonzeros": program.problem["A_eq"].nnz + program.problem["A_ub"].nnz,
        "loss": float(program.cost @ result.x) + program.constant,
    }


def plain_vail(mdp: FiniteMDP, data) -> dict:
    """The plain formulation of ``l1_matching``'s LP: split slacks on the matched entries, every state's
    flow row (dense reset rows on Reset Cliff), the optimal set as a loss cap (one dense row)."""
    target = empirical_occupancy(data, mdp.n_states, mdp.n_actions).reshape(-1).numpy()
    start = time.perf_counter()
    n = target.size
    matched = np.flatnonzero(target != 0)
    m = matched.size
    flow, flow_rhs = flow_constraints(mdp)
    pick = sparse.csr_matrix((np.ones(m), (np.arange(m), matched)), shape=(m, n))
    slack = sparse.identity(m, format="csr")
    problem = dict(A_eq=sparse.bmat([[flow, None, None], [pick, -slack, slack]], format="csr"),
                   b_eq=np.concatenate([flow_rhs, target[matched]]), bounds=(0, None))
    loss_cost = np.concatenate([(target == 0).astype(float), np.ones(2 * m)])
    build = time.perf_counter() - start
    cpu = time.process_time()
    result, main, _ = timed(solve, loss_cost, **problem)
    cap = dict(A_ub=sparse.csr_matrix(loss_cost), b_ub=[result.fun + 1e-9 * (1.0 + result.fun)])
    value_cost = np.concatenate([mdp.rewards.reshape(-1).numpy(), np.zeros(2 * m)])
    best, best_s, _ = timed(solve, -value_cost, **problem, **cap)
    worst, worst_s, _ = timed(solve, value_cost, **problem, **cap)
    return {
        "build_s": build, "solver_lp_s": main, "best_lp_s": best_s, "worst_lp_s": worst_s,
        "cpu_s": time.process_time() - cpu, "nonzeros": problem["A_eq"].nnz, "loss": result.fun,
        "worst_gap": mdp.horizon - worst.fun,  # V(pi_E) = H on both instances
    }


def vail_rows(args) -> list[dict]:
    rows = []
    settings = [(instance, rho, n) for n in args.n_trajectories for rho in ("uniform", "lower_bound")
                for instance in ("reset_cliff", "standard_imitation")]
    for instance, rho_kind, n_trajectories in settings:
        mdp = make(instance, args.n_states, args.horizon, rho_kind, n_trajectories)
        data = mdp.sample(mdp.expert_policy, n_trajectories, torch.Generator().manual_seed(0))
        totals = []
        for _ in range(args.repeats):
            result, wall, _ = timed(vail, mdp, data)
            totals.append(wall)
        row = {"instance": instance, "rho": rho_kind, "n_trajectories": n_trajectories,
               "vail_s": statistics.median(totals), **vail_breakdown(mdp, data),
               **{f"{name}_gap": gap for name, gap in result.gaps(mdp).items()}}
        if args.before and rho_kind == "uniform" and n_trajectories == args.before_n:
            row["before"] = plain_vail(mdp, data)
        rows.append(row)
        print(f"  {instance:18s} {rho_kind:11s} N={n_trajectories:5d}  vail {row['vail_s']:.3f} s", file=sys.stderr)
    return rows


def random_mdp(n_states: int, n_actions: int, horizon: int, seed: int = 0) -> FiniteMDP:
    """Dense random stationary transitions and rewards; the expert is the (deterministic) optimal policy."""
    generator = torch.Generator().manual_seed(seed)
    transitions = torch.rand(n_states, n_actions, n_states, generator=generator, dtype=torch.float64)
    transitions /= transitions.sum(-1, keepdim=True)
    rewards = torch.rand(n_states, n_actions, generator=generator, dtype=torch.float64)
    rho = torch.full((n_states,), 1.0 / n_states, dtype=torch.float64)
    expert = FiniteMDP(transitions, rewards, rho, horizon).optimal_policy()
    return FiniteMDP(transitions, rewards, rho, horizon, expert)


def tail_rows(args) -> dict:
    mdp = random_mdp(args.n_states, 2, args.horizon)
    data = mdp.sample(mdp.expert_policy, args.random_n, torch.Generator().manual_seed(1))
    exact, lp_s, lp_cpu = timed(mimic_md, mdp, data)
    lp_gaps = exact.gaps(mdp)
    out = {"n_states": args.n_states, "horizon": args.horizon, "n_trajectories": args.random_n,
           "lp": {"time_s": lp_s, "cpu_s": lp_cpu, "loss": exact.loss, **{f"{k}_gap": v for k, v in lp_gaps.items()}},
           "tail": []}
    for n_iterations in args.tail_iterations:
        result, wall, cpu = timed(tail, mdp, data, n_iterations=n_iterations)
        out["tail"].append({"n_iterations": n_iterations, "time_s": wall, "cpu_s": cpu, "loss": result.loss,
                            "excess_loss": result.loss / exact.loss - 1.0, "gap": mdp.imitation_gap(result.policy)})
        print(f"  TAIL {n_iterations} iterations: {wall:.2f} s", file=sys.stderr)
    return out


def recipe_time() -> dict:
    with tempfile.TemporaryDirectory() as run_dir:
        command = [sys.executable, str(REPO / "recipes" / "tabular" / "sample_complexity.py"), f"run_dir={run_dir}",
                   "progress=false"]
        _, wall, _ = timed(subprocess.run, command, check=True, capture_output=True, cwd=REPO)
        metrics = json.loads((Path(run_dir) / "metrics.json").read_text())
    return {"command": "python recipes/tabular/sample_complexity.py", "wall_s": wall,
            "recipe_wall_time_s": metrics["wall_time_s"]}


def markdown(report: dict) -> str:
    lines = [f"VAIL LP, |S| = {report['n_states']}, |A| = 2, H = {report['horizon']} (seconds; CPU s beside the total)", "",
             "| instance | rho | N | vail() total | CPU | build | solver LP | best LP | worst LP | non-zeros | gaps solver / best / worst |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in report["vail"]:
        lines.append(f"| {r['instance']} | {r['rho']} | {r['n_trajectories']} | {r['vail_s']:.3f} | {r['cpu_s']:.3f} "
                     f"| {r['build_s']:.3f} | {r['solver_lp_s']:.3f} | {r['best_lp_s']:.3f} | {r['worst_lp_s']:.3f} "
                     f"| {r['nonzeros']} | {r['solver_gap']:.4f} / {r['best_gap']:.4f} / {r['worst_gap']:.4f} |")
    before = [r for r in report["vail"] if "before" in r]
    if before:
        lines += ["", "Plain formulation (split slacks, loss-cap optimal set), same datasets:", "",
                  "| instance | N | total | build | solver LP | best LP | worst LP | non-zeros | loss plain / ilrl | worst gap plain / ilrl |",
                  "|---|---:|---:|---:|---:|---:|---:|---:|---|---|"]
        for r in before:
            b = r["before"]
            total = b["build_s"] + b["solver_lp_s"] + b["best_lp_s"] + b["worst_lp_s"]
            lines.append(f"| {r['instance']} | {r['n_trajectories']} | {total:.2f} | {b['build_s']:.3f} | {b['solver_lp_s']:.3f} "
                         f"| {b['best_lp_s']:.2f} | {b['worst_lp_s']:.2f} | {b['nonzeros']} | {b['loss']:.6f} / {r['loss']:.6f} "
                         f"| {b['worst_gap']:.6f} / {r['worst_gap']:.6f} |")
    t = report["tail_vs_lp"]
    lp = t["lp"]
    lines += ["", f"TAIL against the MIMIC-MD LP, random MDP |S| = {t['n_states']}, |A| = 2, H = {t['horizon']}, "
              f"N = {t['n_trajectories']}:", "",
              "| method | time (s) | CPU (s) | loss | above the LP optimum | gap |", "|---|---:|---:|---:|---:|---|",
              f"| MIMIC-MD LP (solver / best / worst LPs) | {lp['time_s']:.2f} | {lp['cpu_s']:.2f} | {lp['loss']:.4f} | 0 "
              f"| {lp['solver_gap']:.4f} (optimal set {lp['best_gap']:.4f} .. {lp['worst_gap']:.4f}) |"]
    for r in t["tail"]:
        lines.append(f"| TAIL, {r['n_iterations']} iterations | {r['time_s']:.2f} | {r['cpu_s']:.2f} | {r['loss']:.4f} "
                     f"| {100 * r['excess_loss']:.3f} % | {r['gap']:.4f} |")
    if "recipe" in report:
        lines += ["", f"Figure set (`{report['recipe']['command']}`): {report['recipe']['wall_s']:.0f} s wall "
                  f"({report['recipe']['recipe_wall_time_s']:.0f} s inside the recipe)."]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="small sizes, for a smoke test")
    parser.add_argument("--before", action="store_true", help="also time the previous formulation (minutes)")
    parser.add_argument("--before-n", type=int, default=100, help="N of the --before rows (uniform rho)")
    parser.add_argument("--recipe", action="store_true", help="also time the default figure set (minutes)")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--out", type=Path, default=None, help="write the figures as JSON here")
    args = parser.parse_args()
    torch.set_num_threads(1)
    args.n_states, args.horizon, args.n_trajectories = 100, 100, [10, 100, 1000]
    args.random_n, args.tail_iterations = 100, [300, 1000]
    if args.quick:
        args.n_states, args.horizon, args.n_trajectories, args.repeats = 12, 10, [10], 1
        args.random_n, args.tail_iterations, args.before_n = 10, [50], 10
    report = {"n_states": args.n_states, "horizon": args.horizon, "vail": vail_rows(args), "tail_vs_lp": tail_rows(args)}
    if args.recipe:
        report["recipe"] = recipe_time()
    table = markdown(report)
    print(table)
    if args.out is not None:
        args.out.write_text(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
