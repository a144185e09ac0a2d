"""SAC (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and Applications": TorchRL's SACLoss,
twin Q, learned temperature) with the environment's reward; the expert zoo's trainer.

    for each round of frames_per_batch env steps:
        collect with π (uniform random actions for the first init_random_frames); store in the buffer
        the SAC updates owed at the update-to-data ratio, each on a uniform replay batch
        every eval_every env steps: evaluate π on fixed start states (and keep a snapshot with snapshots)

    python recipes/sac/sac.py                                          # Pendulum-v1, 20k steps
    python recipes/sac/sac.py env=gym:HalfCheetah-v5 total_frames=1000000 init_random_frames=10000

Every option is in ``config.yaml``; the run machinery (seeding, run folder, logger, checkpoints
with exact resume, Ctrl-C, ``metrics.json``) is :class:`ilrl.run.Run`.
"""

from __future__ import annotations

import math
from functools import partial

import hydra
import torch
from omegaconf import DictConfig
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.builders import build_actor, build_collector, build_env, build_state_action_value
from ilrl.collectors.backends import batches, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.data.replay import stored_sample
from ilrl.evaluation import evaluate
from ilrl.recipes import print_result
from ilrl.rl import SACUpdater
from ilrl.run import Run, UpdateBudget


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="sac")  # seeds every generator, makes the run folder and the logger
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, max_episode_steps=cfg.max_episode_steps)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1000,
                         max_episode_steps=cfg.max_episode_steps)

    # The actor π(a | s), the twin critic Q(s, a), SAC, and the replay buffer.
    actor, qvalue = build_actor(cfg.policy, env), build_state_action_value(cfg.critic, env)
    sac = SACUpdater.from_config(actor, qvalue, cfg.sac, action_spec=env.action_spec_unbatched)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size)
    budget = UpdateBudget(cfg.utd_ratio)  # updates owed at the update-to-data ratio
    run.register(actor=actor, updater=sac, buffer=buffer, budget=budget)

    def evaluation() -> dict:  # the same start states every time (the eval env's seed)
        return evaluate(actor, eval_env, cfg.eval_episodes, seed=cfg.seed + 1000)

    collector = build_collector(env, actor, frames_per_batch=cfg.frames_per_batch,
                                init_random_frames=cfg.init_random_frames, options=cfg.collector, seed=cfg.seed)
    # Episodes in flight at a checkpoint restart from a seeded reset, in the killed run and the full one.
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    eval_period = max(1, cfg.eval_every // cfg.frames_per_batch)
    stats = {}
    for iteration in run.steps(math.ceil(cfg.total_frames / cfg.frames_per_batch)):
        # 1. Collect with π and store the transitions.
        transitions = next(collected).reshape(-1)
        buffer.extend(transitions)
        run.counters["env_steps"] += transitions.numel()

        # 2. The SAC updates owed, each on a replay batch (the stored env reward: no transform).
        if run.counters["env_steps"] >= cfg.init_random_frames:
            for _ in range(budget.take(transitions.numel())):
                stats = sac.update(stored_sample(buffer))
                run.counters["updates"] += 1
        sync_weights(collector)  # the collector's workers act with the new weights

        # 3. Evaluate and log (the zoo keeps each evaluated actor as a snapshot).
        if (iteration + 1) % eval_period == 0:
            evaluated = evaluation()
            if cfg.snapshots:
                run.save_snapshot(actor, return_mean=evaluated["return_mean"], return_std=evaluated["return_std"])
            run.log({"eval/return_mean": evaluated["return_mean"],
                     **{f"loss/{k}": v for k, v in stats.items() if k.startswith("loss")}}, run.counters["env_steps"])
    collector.shutdown()
    run.record_video(actor, partial(build_env, cfg.env, seed=cfg.seed + 1000, max_episode_steps=cfg.max_episode_steps))
    return run.finish(evaluation())


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
