"""SQIL on DQN (Reddy, Dragan & Levine 2020, "SQIL: Imitation Learning via Reinforcement Learning with
Sparse Rewards", Algorithm 1, with TorchRL's DQNLoss, double-Q and a Polyak target, as the
Q-learner), for discrete actions. The env's reward is never read.

    every frames_per_batch env steps: collect with ε-greedy Q into the replay buffer
        updates_per_batch times: one DQN update on a balanced batch, half expert transitions with
            reward 1, half replay transitions with reward 0 (whatever reward was stored)
    every eval_every iterations: evaluate the greedy policy

    python recipes/sqil/sqil_dqn.py                              # Doors, 240 expert pairs (Hands-On IL's protocol)
    python recipes/sqil/sqil_dqn.py critic.encoding=egocentric

"Hands-On IL" is the blog "Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal
Imitation Learning". Every option is in ``sqil_dqn.yaml``.
"""

from __future__ import annotations

from pathlib import Path

import hydra
import torch
from omegaconf import DictConfig
from tensordict.nn import TensorDictSequential
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.modules import EGreedyModule, QValueActor
from torchrl.objectives import DQNLoss, SoftUpdate

from ilrl.builders import (
    build_collector,
    build_demonstrations,
    build_env,
    build_q_values,
    eval_episodes,
    register_env_state,
)
from ilrl.collectors.backends import batches, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.data import keys
from ilrl.evaluation import evaluate
from ilrl.imitation import sqil_sampler
from ilrl.objectives.training import adam, optimizer_step
from ilrl.recipes import print_result
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="sqil", schema=Path(__file__).with_suffix(".yaml"))  # this script's own config
    demos = build_demonstrations(cfg.env, cfg.demos)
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
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size))
    # SQIL's batches: the demonstrations' rows rewarded 1, the replay rows rewarded 0.
    sqil_batches = sqil_sampler(buffer, demos, batch_size=cfg.batch_size, expert_fraction=cfg.expert_fraction)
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
                stats = optimizer_step(loss(sqil_batches.sample()), optimizer, max_grad_norm=cfg.dqn.max_grad_norm)
                target.step()
                run.counters["updates"] += 1
            sync_weights(collector)
            if (iteration + 1) % 20 == 0:
                run.log({"loss/value": stats["loss"], "train/epsilon": greedy.eps.item()}, iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log({"eval/return_mean": evaluation()["return_mean"]}, iteration + 1)
    collector.shutdown()
    return run.finish(evaluation(), n_demo_transitions=len(demos))


@hydra.main(config_path=".", config_name="sqil_dqn", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
