"""Behavioural cloning (BC, and BC with entropy) from demonstrations.

    python recipes/bc/bc.py                                   # Doors, source 001's 240 pairs
    python recipes/bc/bc.py loss.entropy_coef=0.5             # BC with entropy (source 001's MaxEnt row)
    python recipes/bc/bc.py env=gym:Hopper-v5 demos.path=... normalize=true demos.n_transitions=null
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import (
    build_actor,
    build_bc_loss,
    build_demonstrations,
    build_env,
    build_normalizer,
    build_optimizer,
    eval_episodes,
    register_env_state,
)
from ilrl.evaluation import evaluate_with_modes
from ilrl.objectives.training import optimizer_step
from ilrl.recipes import print_result
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="bc")
    demos = build_demonstrations(cfg.env, cfg.demos)
    normalizer = build_normalizer(demos, cfg.normalize)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1, normalizer=normalizer)
    actor = build_actor(cfg.policy, eval_env)
    loss = build_bc_loss(cfg.loss, actor, eval_env)
    optimizer = build_optimizer(loss.parameters(), cfg.optim)
    run.register(actor=actor, optimizer=optimizer, **register_env_state(eval_env, normalizer))

    def evaluation() -> dict:
        return evaluate_with_modes(actor, eval_env, cfg.env, eval_episodes(cfg))

    for step in run.steps(cfg.updates):
        batch = demos.sample(cfg.batch_size)
        if normalizer is not None:
            batch = normalizer.apply_to(batch)
        stats = optimizer_step(loss(batch), optimizer, step=step)
        run.counters["updates"] = step + 1
        if (step + 1) % 50 == 0:
            run.log({f"loss/{k}" if k.startswith("loss") else f"train/{k}": v for k, v in stats.items()}, step + 1)
        if (step + 1) % cfg.eval_every == 0:
            run.log({"eval/return_mean": evaluation()["return_mean"]}, step + 1)
    return run.finish(evaluation(), n_demo_transitions=len(demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
