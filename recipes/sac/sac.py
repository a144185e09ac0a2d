"""SAC (TorchRL's SACLoss, learned temperature) with the environment's reward.

    python recipes/sac/sac.py                                          # Pendulum-v1, 20k steps
    python recipes/sac/sac.py env=gym:HalfCheetah-v5 total_frames=1000000 init_random_frames=10000
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.builders import build_actor, build_collector, build_env, build_state_action_value
from ilrl.evaluation import evaluate
from ilrl.rl import SACUpdater
from ilrl.rl.offpolicy import off_policy_loop
from ilrl.run import Run, keep_snapshot


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="sac")
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, max_episode_steps=cfg.max_episode_steps)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1000,
                         max_episode_steps=cfg.max_episode_steps)
    actor, qvalue = build_actor(cfg.policy, env), build_state_action_value(cfg.critic, env)
    sac = SACUpdater.from_config(actor, qvalue, cfg.sac, action_spec=env.action_spec_unbatched)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size)
    run.register(actor=actor, sac=sac, buffer=buffer)
    collector = build_collector(env, actor, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                                init_random_frames=cfg.init_random_frames)
    off_policy_loop(run, collector=collector, buffer=buffer, update=lambda: sac.update(buffer.sample()),
                    evaluation=lambda: evaluate(actor, eval_env, cfg.eval_episodes), total_frames=cfg.total_frames,
                    frames_per_batch=cfg.frames_per_batch, init_random_frames=cfg.init_random_frames,
                    utd_ratio=cfg.utd_ratio, eval_every=cfg.eval_every,
                    on_evaluation=keep_snapshot(run, actor) if cfg.snapshots else None)
    return run.finish(evaluate(actor, eval_env, cfg.eval_episodes))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    metrics = train(cfg)
    print(f"return {metrics['return_mean']:.2f} ± {metrics['return_std']:.2f}  ->  {metrics['run_dir']}")


if __name__ == "__main__":
    main()
