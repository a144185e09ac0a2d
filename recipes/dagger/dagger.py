"""DAgger: dataset aggregation with a scripted or trained expert labelling the learner's states.

    python recipes/dagger/dagger.py                          # Doors, from 240 expert pairs
    python recipes/dagger/dagger.py dagger.beta.kind=linear dagger.rounds=6
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig
from torchrl.data import LazyMemmapStorage, TensorDictReplayBuffer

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
from ilrl.collectors import (
    BetaMixturePolicy,
    ExpertRelabel,
    RawObservationExpert,
    beta_schedule,
    dagger_round,
)
from ilrl.config import user_errors
from ilrl.data import keys
from ilrl.evaluation import evaluate
from ilrl.experts import load_expert
from ilrl.objectives.training import optimizer_step
from ilrl.recipes import print_result
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="dagger")
    demos = build_demonstrations(cfg.env, cfg.demos)
    normalizer = build_normalizer(demos, cfg.normalize)
    collect_env = build_env(cfg.env, num_envs=cfg.dagger.num_envs, seed=cfg.seed, normalizer=normalizer)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1, normalizer=normalizer)
    actor = build_actor(cfg.policy, eval_env)
    loss = build_bc_loss(cfg.loss, actor, eval_env)
    optimizer = build_optimizer(loss.parameters(), cfg.optim)
    # The learner sees normalised observations (the env's transform); the expert reads raw ones.
    expert = load_expert(cfg.env)
    if normalizer is not None:
        expert = RawObservationExpert(expert, normalizer)
    rounds, per_round = cfg.dagger.rounds, cfg.dagger.updates_per_round
    capacity = len(demos) + rounds * cfg.dagger.frames_per_round
    aggregate = TensorDictReplayBuffer(storage=LazyMemmapStorage(capacity), batch_size=cfg.batch_size)
    start = normalizer.apply_to(demos[:]) if normalizer is not None else demos[:]
    aggregate.extend(start.select(keys.OBSERVATION, keys.ACTION))
    run.register(actor=actor, optimizer=optimizer, aggregate=aggregate,
                 **register_env_state(collect_env, normalizer))

    def evaluation() -> dict:
        return evaluate(actor, eval_env, eval_episodes(cfg))

    for step in run.steps((rounds + 1) * per_round):
        round_index, update = divmod(step, per_round)
        if update == 0 and round_index > 0:
            beta = beta_schedule(cfg.dagger.beta.kind, round_index - 1, beta0=cfg.dagger.beta.beta0,
                                 n_rounds=rounds, decay=cfg.dagger.beta.decay)
            batch = dagger_round(collect_env, BetaMixturePolicy(actor, expert, beta), ExpertRelabel(expert),
                                 aggregate, cfg.dagger.frames_per_round, collector_options=cfg.get("collector"),
                                 seed=cfg.seed + 1000 * round_index)
            run.counters["env_steps"] += batch.numel()
            run.log({"train/beta": beta, "train/aggregate_size": len(aggregate),
                     "train/learner_agreement": (batch["executed_action"] == batch[keys.ACTION]).float().mean()}, step)
        stats = optimizer_step(loss(aggregate.sample()), optimizer, step=step)
        run.counters["updates"] = step + 1
        if update + 1 == per_round:
            run.log({"loss/bc": stats["loss_bc"], "eval/return_mean": evaluation()["return_mean"]}, step + 1)
    return run.finish(evaluation(), aggregate_size=len(aggregate))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
