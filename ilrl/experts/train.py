"""Training the zoo's experts: ``ilrl zoo train <env_id>`` runs the env's RL recipe with snapshots,
keeps the best policy and several clearly weaker ones (their evaluation return and env-step
count), records demonstrations from each, and writes them under ``ilrl/experts/zoo/<env>/``:

    expert.pt            best actor weights           policy.json   how to rebuild the actor
    snapshots/<name>.pt  weaker actors                metadata.json returns, env steps, normalizer
    demos/<quality>/     TED demonstration sets (``expert``, ``snapshot1``, ...)
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import torch
from omegaconf import OmegaConf

from ilrl.io import atomic_write_json

# Recipe and budget per env id (what reached the returns recorded in each metadata.json).
ZOO_RECIPES = {
    "gym:Pendulum-v1": ("sac", ["total_frames=12000", "init_random_frames=1000", "eval_every=1000"]),
    "gym:InvertedPendulum-v5": ("sac", ["total_frames=15000", "init_random_frames=1000", "eval_every=1000"]),
    "gym:HalfCheetah-v5": ("sac", ["total_frames=1000000", "init_random_frames=10000", "eval_every=20000"]),
    "gym:Hopper-v5": ("sac", ["total_frames=200000", "init_random_frames=5000", "eval_every=10000"]),
    "gym:Walker2d-v5": ("sac", ["total_frames=1000000", "init_random_frames=10000", "eval_every=20000"]),
    "dmc:cheetah-run": ("sac", ["total_frames=1000000", "init_random_frames=10000", "eval_every=20000"]),
    "dmc:walker-walk": ("sac", ["total_frames=1000000", "init_random_frames=10000", "eval_every=20000"]),
}


def env_folder(env_id: str) -> str:
    return env_id.replace(":", "_", 1)


def pick_snapshots(index: list[dict], random_return: float, n_snapshots: int) -> tuple[dict, list[dict]]:
    """The best snapshot, and up to ``n_snapshots`` weaker ones spread between random and best
    (each at most 90% of the way from random to best, one per target fraction 1/(n+1)...n/(n+1))."""
    best = max(index, key=lambda row: (row["return_mean"], row["env_steps"]))
    span = best["return_mean"] - random_return
    weaker = [row for row in index if row["return_mean"] <= random_return + 0.9 * span and row is not best]
    chosen: list[dict] = []
    for k in range(1, n_snapshots + 1):
        target = random_return + span * k / (n_snapshots + 1)
        candidates = [row for row in weaker if row not in chosen]
        if candidates:
            chosen.append(min(candidates, key=lambda row: abs(row["return_mean"] - target)))
    return best, sorted(chosen, key=lambda row: row["return_mean"])


def train_expert(env_id: str, *, out_root: str | Path | None = None, seed: int = 0, n_demos: int = 25,
                 n_snapshot_demos: int = 10, n_snapshots: int = 4, overrides: list[str] | tuple = (), run_dir: str | Path | None = None,
                 retrain: bool = False) -> dict:
    """Train, select, record and write the zoo entry for ``env_id``; returns its metadata. A
    finished run already in ``run_dir`` is reused unless ``retrain``. ``n_demos`` trajectories are
    recorded from the expert, ``n_snapshot_demos`` from each weaker snapshot (10 x 1000 steps is
    the non-expert share of "Robust Imitation Learning from Noisy Demonstrations" (Tangkaratt et
    al.) many times over, and keeps a MuJoCo entry near 10 MB)."""
    from ilrl.data import ObservationNormalizer, collect_demonstrations, save_demonstrations
    from ilrl.envs import make_env
    from ilrl.evaluation import UniformRandomPolicy, evaluate
    from ilrl.experts.zoo import ZOO_DIR, build_zoo_actor, write_manifest
    from ilrl.recipes import compose_config, run_recipe

    if env_id not in ZOO_RECIPES:
        raise KeyError(f"no zoo recipe for {env_id!r}; known: {sorted(ZOO_RECIPES)}")
    recipe, budget = ZOO_RECIPES[env_id]
    run_dir = Path(run_dir or Path("runs") / "zoo" / env_folder(env_id))
    args = [f"env={env_id}", f"seed={seed}", "snapshots=true", f"run_dir={run_dir}", *budget, *overrides]
    finished = run_dir / "metrics.json"
    # A finished training run in run_dir is reused: selection and recording can be redone alone.
    final = json.loads(finished.read_text()) if finished.exists() and not retrain else run_recipe(recipe, args)
    config = compose_config(recipe, args)
    index = json.loads((run_dir / "snapshots" / "index.json").read_text())

    env = make_env(env_id, num_envs=5, seed=seed + 10_000)
    random = evaluate(UniformRandomPolicy(env.action_spec_unbatched, torch.Generator().manual_seed(seed)), env,
                      n_episodes=10, deterministic=False)["return_mean"]
    best, weaker = pick_snapshots(index, random, n_snapshots)

    target = Path(out_root or ZOO_DIR) / env_folder(env_id)
    staging = target.with_name(f".{target.name}.staging")
    shutil.rmtree(staging, ignore_errors=True)
    (staging / "snapshots").mkdir(parents=True)
    policy = {"recipe": recipe, "policy": OmegaConf.to_container(config.policy, resolve=True), "env_id": env_id}
    atomic_write_json(staging / "policy.json", policy)
    shutil.copy(run_dir / "snapshots" / best["path"], staging / "expert.pt")
    qualities = {"expert": staging / "expert.pt"}
    for k, row in enumerate(weaker, start=1):
        shutil.copy(run_dir / "snapshots" / row["path"], staging / "snapshots" / f"snapshot{k}.pt")
        qualities[f"snapshot{k}"] = staging / "snapshots" / f"snapshot{k}.pt"

    recorded = {}
    for quality, weights in qualities.items():
        actor = build_zoo_actor(policy, env)
        actor.load_state_dict(torch.load(weights, weights_only=True))
        count = n_demos if quality == "expert" else n_snapshot_demos
        demos = collect_demonstrations(env, actor, count, env_name=env_id, metadata={"quality": quality})
        save_demonstrations(demos, staging / "demos" / quality)
        recorded[quality] = {"return_mean": demos.metadata["return_mean"], "return_std": demos.metadata["return_std"]}
        if quality == "expert":
            normalizer = ObservationNormalizer.fit(demos[:])

    metadata = {
        "env_id": env_id,
        "recipe": recipe,
        "overrides": args,
        "seed": seed,
        "random_return": random,
        "expert": {"env_steps": best["env_steps"], "eval_return_mean": best["return_mean"],
                   "demo_return_mean": recorded["expert"]["return_mean"],
                   "demo_return_std": recorded["expert"]["return_std"]},
        "snapshots": [
            {"name": f"snapshot{k}", "env_steps": row["env_steps"], "eval_return_mean": row["return_mean"],
             "demo_return_mean": recorded[f"snapshot{k}"]["return_mean"]}
            for k, row in enumerate(weaker, start=1)
        ],
        "training": {"env_steps": final["env_steps"], "updates": final["updates"], "wall_time_s": final["wall_time_s"],
                     "final_return_mean": final["return_mean"]},
        "normalizer": normalizer.to_dict(),
        "n_demos": n_demos,
        "n_snapshot_demos": n_snapshot_demos,
    }
    atomic_write_json(staging / "metadata.json", metadata)
    write_manifest(staging)
    if target.exists():
        shutil.rmtree(target)
    staging.rename(target)
    return metadata
