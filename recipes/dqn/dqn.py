"""DQN (TorchRL's DQNLoss, double-Q, Polyak target, ε-greedy) with the environment's reward.

python recipes/dqn/dqn.py                                  # Doors
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig
from tensordict.nn import TensorDictSequential
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.modules import EGreedyModule, QValueActor
from torchrl.objectives import DQNLoss, SoftUpdate

from ilrl.builders import build_collector, build_env, build_q_values, eval_episodes, register_env_state
from ilrl.collectors.backends import batches, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.data import keys
from ilrl.evaluation import evaluate
from ilrl.objectives.training import adam, optimizer_step
from ilrl.recipes import print_result
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="dqn")
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1)
    q_actor = QValueActor(
        build_q_values(cfg.critic, env), in_keys=[keys.OBSERVATION], spec=env.action_spec_unbatched
    )
    annealing_steps = cfg.exploration.annealing_frames // cfg.frames_per_batch
    greedy = EGreedyModule(
        env.action_spec_unbatched,
        cfg.exploration.eps_init,
        cfg.exploration.eps_end,
        annealing_num_steps=annealing_steps,
    )
    loss = DQNLoss(
        q_actor, loss_function=cfg.dqn.loss_function, delay_value=True, double_dqn=cfg.dqn.double_dqn
    )
    loss.make_value_estimator(gamma=cfg.dqn.gamma)
    target = SoftUpdate(loss, tau=cfg.dqn.target_update_tau)
    optimizer = adam(loss.parameters(), lr=cfg.dqn.lr)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size)
    run.register(loss=loss, optimizer=optimizer, greedy=greedy, buffer=buffer, **register_env_state(env))
    collector = build_collector(
        env,
        TensorDictSequential(q_actor, greedy),
        frames_per_batch=cfg.frames_per_batch,
        init_random_frames=cfg.init_random_frames,
        options=cfg.get("collector"),
        seed=cfg.seed,
    )
    restart_episodes_at_checkpoints(run, collector, cfg.seed)  # exact resume
    collected = batches(collector)

    def evaluation() -> dict:
        return evaluate(q_actor, eval_env, eval_episodes(cfg))

    for iteration in run.steps(cfg.total_frames // cfg.frames_per_batch):
        batch = next(collected)
        buffer.extend(batch.reshape(-1))
        run.counters["env_steps"] += batch.numel()
        if run.counters["env_steps"] >= cfg.init_random_frames:
            greedy.step()
            for _ in range(cfg.updates_per_batch):
                stats = optimizer_step(loss(buffer.sample()), optimizer, max_grad_norm=cfg.dqn.max_grad_norm)
                target.step()
                run.counters["updates"] += 1
            sync_weights(collector)
            if (iteration + 1) % 20 == 0:
                run.log({"loss/value": stats["loss"], "train/epsilon": greedy.eps.item()}, iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log({"eval/return_mean": evaluation()["return_mean"]}, iteration + 1)
    collector.shutdown()
    return run.finish(evaluation())


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
