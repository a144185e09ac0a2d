"""IQ-Learn for discrete actions (Garg, Chakraborty, Cundy, Song & Ermon 2021, "IQ-Learn: Inverse
soft-Q Learning for Imitation", online imitation with the χ² regulariser). One soft Q-function is
the policy and, through the inverse soft Bellman operator, the reward; the env's reward is never read.

    every frames_per_batch env steps: collect with ε-greedy Q into the replay buffer
        updates_per_batch times: one step of IQLearnLoss on batch_size expert rows and
            batch_size replay rows
    every eval_every iterations: evaluate the greedy policy

    python recipes/iq_learn/iq_learn.py                          # Doors, 240 expert pairs (Hands-On IL's protocol)
    python recipes/iq_learn/iq_learn.py critic.encoding=egocentric loss.value=v0

"Hands-On IL" is the blog "Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal
Imitation Learning". Every option is in ``config.yaml``.
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig
from tensordict import TensorDict
from tensordict.nn import TensorDictModule, TensorDictSequential
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.modules import EGreedyModule, QValueActor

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
from ilrl.data.replay import stored_sample
from ilrl.evaluation import evaluate
from ilrl.objectives import IQLearnLoss
from ilrl.objectives.training import adam, optimizer_step
from ilrl.recipes import print_result
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="iq_learn")
    demos = build_demonstrations(cfg.env, cfg.demos)
    env = build_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1)
    # Q(s, ·): the loss trains it, the greedy (evaluation) and ε-greedy (collection) policies read it.
    q_values = TensorDictModule(build_q_values(cfg.critic, env), [keys.OBSERVATION], ["action_value"])
    q_actor = QValueActor(q_values, spec=env.action_spec_unbatched)
    greedy = EGreedyModule(env.action_spec_unbatched, cfg.exploration.eps_init, cfg.exploration.eps_end,
                           annealing_num_steps=cfg.exploration.annealing_frames // cfg.frames_per_batch)
    loss = IQLearnLoss(q_values, **cfg.loss)
    optimizer = adam(loss.parameters(), lr=cfg.optim.lr)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size))
    run.register(loss=loss, optimizer=optimizer, greedy=greedy, buffer=buffer, **register_env_state(env))
    collector = build_collector(env, TensorDictSequential(q_actor, greedy), frames_per_batch=cfg.frames_per_batch,
                                init_random_frames=cfg.init_random_frames, options=cfg.get("collector"), seed=cfg.seed)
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
                # The expert's and the agent's rows as the loss's two groups.
                pair = TensorDict({keys.EXPERT: stored_sample(demos, cfg.batch_size),
                                   keys.POLICY: stored_sample(buffer, cfg.batch_size)}, [])
                stats = optimizer_step(loss(pair), optimizer, max_grad_norm=cfg.optim.max_grad_norm)
                run.counters["updates"] += 1
            sync_weights(collector)
            if (iteration + 1) % 20 == 0:
                run.log({**{f"loss/{k}": v for k, v in stats.items() if k.startswith("loss")},
                         "train/reward_expert": stats["reward_expert"], "train/reward_policy": stats["reward_policy"],
                         "train/epsilon": greedy.eps.item()}, iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log({"eval/return_mean": evaluation()["return_mean"]}, iteration + 1)
    collector.shutdown()
    return run.finish(evaluation(), n_demo_transitions=len(demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
