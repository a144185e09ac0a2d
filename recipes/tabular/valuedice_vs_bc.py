"""Offline ValueDICE against BC on the lecture's tabular instances, exactly (ilrl.tabular.compare_valuedice_bc).

The lecture "Imitation Learning: An Introduction" notes that in the tabular case offline ValueDICE reduces to
BC. This prints, for Reset Cliff and Standard Imitation (|S| = 10, |A| = 2, H = 20), expert data and data of a
noisy expert (the expert action with probability 0.8), N = 1 ... 64 trajectories and 5 datasets each: the
largest policy difference on visited states, the visited fraction, and the exact values of BC, ValueDICE and
the best and worst policies of ValueDICE's optimal set (free on unvisited states). Then one small dataset
state by state.

    python recipes/tabular/valuedice_vs_bc.py
"""

from __future__ import annotations

import torch

from ilrl.envs.tabular import ResetCliff, StandardImitation
from ilrl.tabular import behavioral_cloning, compare_valuedice_bc, valuedice

INSTANCES = {"Reset Cliff": ResetCliff(n_states=10, horizon=20), "Standard Imitation": StandardImitation(10, horizon=20)}
SIZES = (1, 4, 16, 64)
SEEDS = range(5)


def noisy(mdp, wrong: float = 0.2) -> torch.Tensor:
    """The expert action with probability 1 - wrong, the other action with probability wrong."""
    return mdp.expert_policy * (1 - 2 * wrong) + wrong


def table() -> None:
    print("| instance | data | N | max diff. on visited | visited (h, s) | V(BC) | V(ValueDICE) | best / worst optimum |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for name, mdp in INSTANCES.items():
        for data_name, policy in (("expert", mdp.expert_policy), ("noisy expert", noisy(mdp))):
            for n in SIZES:
                rows = [compare_valuedice_bc(mdp, mdp.sample(policy, n, generator=torch.Generator().manual_seed(seed)))
                        for seed in SEEDS]
                mean = {f: sum(getattr(r, f) for r in rows) / len(rows)
                        for f in ("value_bc", "value_valuedice", "value_best", "value_worst")}
                diff = max(r.max_difference_visited for r in rows)
                visited = sum(r.visited.float().mean().item() for r in rows) / len(rows)
                print(f"| {name} | {data_name} | {n} | {diff:.1e} | {visited:.0%} | {mean['value_bc']:.3f} | "
                      f"{mean['value_valuedice']:.3f} | {mean['value_best']:.3f} / {mean['value_worst']:.3f} |")


def state_by_state() -> None:
    mdp = ResetCliff(n_states=4, horizon=3)
    data = mdp.sample(noisy(mdp), 8, generator=torch.Generator().manual_seed(0))
    bc, vd = behavioral_cloning(data, mdp.n_states, mdp.n_actions), valuedice(data, mdp.n_states, mdp.n_actions)
    counts = torch.zeros(mdp.horizon, mdp.n_states, dtype=torch.int64)
    counts.index_put_((torch.arange(mdp.horizon).expand_as(data.states), data.states), torch.tensor(1), accumulate=True)
    print("\nReset Cliff, |S| = 4 (state 3 is the bad one), H = 3, 8 noisy-expert trajectories:\n")
    print("| h | s | visits | π_BC(a0 \\| s) | π_ValueDICE(a0 \\| s) |")
    print("|---:|---:|---:|---:|---:|")
    for h in range(mdp.horizon):
        for s in range(mdp.n_states):
            print(f"| {h} | {s} | {counts[h, s].item()} | {bc[h, s, 0]:.4f} | {vd.policy[h, s, 0]:.4f} |")
    print(f"\nJ at the solution: {vd.objective:.2e} ({vd.iterations} mirror-ascent iterations); "
          f"V(BC) = {mdp.value(bc):.4f}, V(ValueDICE) = {mdp.value(vd.policy):.4f}")


if __name__ == "__main__":
    table()
    state_by_state()
