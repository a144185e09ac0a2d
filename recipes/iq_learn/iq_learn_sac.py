"""IQ-Learn for continuous actions (Garg, Chakraborty, Cundy, Song & Ermon 2021, "IQ-Learn: Inverse
soft-Q Learning for Imitation", the soft actor-critic form). A critic Q(s, a) (twin critics by
default, ``loss.num_qvalue_nets``) is trained by the inverse soft-Q objective, from which the reward
r(s, a) = Q(s, a) − γ V(s') is recovered; a tanh-Gaussian actor by SAC's actor loss on Q; the env's
reward is never read.

    online (default): every frames_per_batch env steps: collect with π into the replay buffer
        for each update owed at utd_ratio: one step of ContinuousIQLearnLoss on batch_size expert
            rows and batch_size replay rows (the critic on loss_expert + loss_value + loss_chi2,
            the actor on loss_actor)
        every eval_every env steps: evaluate π (deterministic, the same start states every time)
    online=false: the same step on expert rows alone (loss.value=expert or v0), updates times

    python recipes/iq_learn/iq_learn_sac.py                                       # Hopper-v5, 1 zoo trajectory
    python recipes/iq_learn/iq_learn_sac.py env=gym:InvertedPendulum-v5 total_frames=20000 eval_every=2000
    python recipes/iq_learn/iq_learn_sac.py online=false loss.value=expert updates=50000

Every option is in ``iq_learn_sac.yaml``. The run machinery (seeding, run folder, logger,
checkpoints with exact resume, Ctrl-C, ``metrics.json``) is :class:`ilrl.run.Run`.
"""

from __future__ import annotations

import math
from pathlib import Path

import hydra
import torch
from omegaconf import DictConfig
from tensordict import TensorDict
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.builders import (
    build_actor,
    build_collector,
    build_optimizer,
    build_state_action_value,
    register_env_state,
)
from ilrl.collectors.backends import batches, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import ConfigError, user_errors
from ilrl.imitation import OffPolicySetup, eval_curves
from ilrl.objectives import ContinuousIQLearnLoss
from ilrl.objectives.training import optimizer_step
from ilrl.recipes import print_result
from ilrl.run import Run, UpdateBudget


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    if not cfg.online and cfg.loss.value == "online":
        raise ConfigError("invalid config for recipe iq_learn_sac:\n  loss.value: online=false trains on expert data "
                          "alone, so loss.value must be expert or v0, got 'online'", ["loss.value"])
    # Offline, no env is stepped: the axis is the expert samples read, as BC's.
    run = Run(cfg, algo="iq_learn_sac", schema=Path(__file__).with_suffix(".yaml"),  # this script's own config
              axis="env_steps" if cfg.online else "samples_seen")

    # Demonstrations, the one observation normalizer, the envs, the expert transitions in a buffer.
    setup = OffPolicySetup.from_config(cfg, expert_batch_size=cfg.batch_size)
    env, expert_buffer = setup.env, setup.expert_buffer

    # The actor π and the critic Q(s, a), each with its own optimizer; one loss trains both.
    actor = build_actor(cfg.policy, env)
    critic = build_state_action_value(cfg.critic, env)
    loss = ContinuousIQLearnLoss(actor, critic, **cfg.loss)
    critic_optimizer = build_optimizer(loss.critic_parameters(), cfg.critic_optim)  # every critic (loss.num_qvalue_nets)
    actor_optimizer = build_optimizer(actor.parameters(), cfg.actor_optim)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size)

    def update() -> dict:
        groups = {"expert": expert_buffer.sample(), **({"policy": buffer.sample()} if cfg.online else {})}
        stats = optimizer_step(loss(TensorDict(groups, [])), [critic_optimizer, actor_optimizer], step=run.counters["updates"])
        loss.update_target()  # the target critic's Polyak step, with loss.target_tau
        run.counters["updates"] += 1
        if not cfg.online:
            run.counters["samples_seen"] += cfg.batch_size
        return stats

    def log(stats: dict, step: int) -> None:
        evaluated = setup.evaluate(actor, cfg.eval_episodes, normalized=True)
        run.log({**eval_curves(evaluated),
                 **{f"loss/{k}" if k.startswith("loss") else f"train/{k}": v for k, v in stats.items()}}, step)

    stats = {}
    if not cfg.online:
        run.register(loss=loss, critic_optimizer=critic_optimizer, actor_optimizer=actor_optimizer,
                     **register_env_state(env, setup.normalizer))
        for step in run.steps(cfg.updates):
            stats = update()
            if (step + 1) % cfg.eval_every == 0:
                log(stats, step + 1)
    else:
        budget = UpdateBudget(cfg.utd_ratio)  # updates owed at the update-to-data ratio
        # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
        run.register(loss=loss, critic_optimizer=critic_optimizer, actor_optimizer=actor_optimizer, buffer=buffer,
                     **register_env_state(env, setup.normalizer), budget=budget)
        collector = build_collector(env, actor, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                                    init_random_frames=cfg.init_random_frames, options=cfg.collector, seed=cfg.seed)
        # Episodes in flight at a checkpoint restart from a seeded reset, in the killed run and the full one.
        restart_episodes_at_checkpoints(run, collector, cfg.seed)
        collected = batches(collector)
        eval_period = max(1, cfg.eval_every // cfg.frames_per_batch)
        for iteration in run.steps(math.ceil(cfg.total_frames / cfg.frames_per_batch)):
            # 1. Collect with π (uniform random actions for the first init_random_frames).
            transitions = next(collected).reshape(-1)
            buffer.extend(setup.store(transitions))  # with absorbing states, a self-loop after each termination
            run.counters["env_steps"] += transitions.numel()
            # 2. The updates owed, expert rows against replay rows.
            if run.counters["env_steps"] >= cfg.init_random_frames:
                for _ in range(budget.take(transitions.numel())):
                    stats = update()
            sync_weights(collector)  # the collector's workers act with the new weights
            # 3. Evaluate and log.
            if (iteration + 1) % eval_period == 0:
                log(stats, run.counters["env_steps"])
        collector.shutdown()

    # The final evaluation (expert-normalised with the zoo's demonstrations) into metrics.json.
    metrics = setup.evaluate(actor, cfg.eval_episodes, normalized=True)
    return run.finish(metrics, n_demo_transitions=len(setup.demos))


@hydra.main(config_path=".", config_name="iq_learn_sac", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
