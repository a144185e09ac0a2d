"""PPO (TorchRL's ClipPPOLoss + GAE) with the environment's own reward, or with a reward
learnt by AIRL (``reward_model=<airl run folder>``: reward transfer).

python recipes/ppo/ppo.py                                 # Doors, 64 grids per tensor step
python recipes/ppo/ppo.py env=gym:InvertedPendulum-v5 num_envs=8 total_frames=200000
python recipes/ppo/ppo.py reward_model=runs/airl/doors/<run>  # train on AIRL's g; evaluate on the true reward
"""

from __future__ import annotations

from functools import partial

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import (
    build_actor,
    build_collector,
    build_env,
    build_learned_reward,
    build_value,
    eval_episodes,
    register_env_state,
)
from ilrl.collectors.backends import batches, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.evaluation import evaluate
from ilrl.recipes import print_result
from ilrl.rewards import DiscriminatorReward
from ilrl.rl.ppo import PPOUpdater, update_metrics
from ilrl.run import Run, episode_returns


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="ppo")
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed)
    true_reward = ("next", "reward")
    if cfg.get("reward_model"):  # the learnt reward replaces the env's; its own is kept for logging
        env.append_transform(DiscriminatorReward(build_learned_reward(cfg.reward_model, env, cfg.reward_part),
                                                 reward="airl"))
        true_reward = ("next", "env_reward")
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1)
    actor, critic = build_actor(cfg.policy, env), build_value(cfg.critic, env)
    iterations = cfg.total_frames // cfg.frames_per_batch
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo, total_updates=iterations)
    run.register(actor=actor, critic=critic, ppo=ppo, **register_env_state(env))

    def evaluation() -> dict:
        return evaluate(actor, eval_env, eval_episodes(cfg))

    collector = build_collector(env, actor, frames_per_batch=cfg.frames_per_batch, options=cfg.get("collector"),
                                seed=cfg.seed)
    restart_episodes_at_checkpoints(run, collector, cfg.seed)  # exact resume
    collected = batches(collector)
    for iteration in run.steps(iterations):
        batch = next(collected)
        run.counters["env_steps"] += batch.numel()
        stats = ppo.update(batch)
        run.counters["updates"] += 1
        sync_weights(collector)
        finished = episode_returns(batch, reward_key=true_reward)
        run.log(
            {
                **update_metrics(stats, batch),
                **({"train/return_mean": finished.mean().item()} if finished.numel() else {}),
            },
            iteration + 1,
        )
        if (iteration + 1) % cfg.eval_every == 0:
            run.log({"eval/return_mean": evaluation()["return_mean"]}, iteration + 1)
    collector.shutdown()
    run.record_video(actor, partial(build_env, cfg.env, seed=cfg.seed + 1))  # record_video=true
    return run.finish(evaluation())


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
