"""SQIL on SAC (Reddy, Dragan & Levine 2020, "SQIL: Imitation Learning via Reinforcement Learning with
Sparse Rewards", Algorithm 1, with SAC as the soft Q-learner and DAC's absorbing states).

    absorbing states: after a termination (never a truncation) the episode enters an absorbing
        state that loops forever, in the agent's transitions and the expert's alike
    every frames_per_batch env steps: collect with π into the replay buffer
        for each update owed at utd_ratio:
            one SAC update on a balanced batch: half expert transitions with reward 1, half replay
                transitions with reward 0 (whatever reward was stored)
        every eval_every env steps: evaluate π (deterministic, the same start states every time)

    python recipes/sqil/sqil_sac.py                                        # InvertedPendulum-v5, zoo demos
    python recipes/sqil/sqil_sac.py env=gym:HalfCheetah-v5 total_frames=300000
    python recipes/sqil/sqil_sac.py expert_fraction=0.25 absorbing=false

Every option is in ``config.yaml``. The run machinery (seeding, run folder, logger, checkpoints
with exact resume, Ctrl-C, ``metrics.json``) is :class:`ilrl.run.Run`.
"""

from __future__ import annotations

import math

import hydra
import torch
from omegaconf import DictConfig
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.builders import (
    build_actor,
    build_collector,
    build_state_action_value,
    register_env_state,
)
from ilrl.collectors.backends import batches, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.imitation import OffPolicySetup, eval_curves, sqil_sampler
from ilrl.recipes import print_result
from ilrl.rl.sac import SACUpdater
from ilrl.run import Run, UpdateBudget


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="sqil")  # seeds every generator, makes the run folder and the logger

    # Demonstrations, the one observation normalizer, envs with the absorbing indicator, and the
    # expert transitions with an absorbing self-loop after each termination, as the critic sees them.
    setup = OffPolicySetup.from_config(cfg)
    env = setup.env
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size))

    # SAC's actor and twin critic (which ignores the action in the absorbing state).
    actor = build_actor(cfg.policy, env)
    qvalue = build_state_action_value(cfg.critic, env, absorbing=setup.absorbing is not None)
    # No entropy bonus in the absorbing state: it would pay the policy for terminating.
    sac = SACUpdater.from_config(actor, qvalue, cfg.sac, action_spec=env.action_spec_unbatched,
                                 no_entropy_key=setup.no_entropy_key(cfg.absorbing_entropy))
    # SQIL's batches: expert rows rewarded 1, replay rows rewarded 0, half and half by default.
    sqil_batches = sqil_sampler(buffer, setup.expert_buffer, batch_size=cfg.batch_size, expert_fraction=cfg.expert_fraction)
    budget = UpdateBudget(cfg.utd_ratio)  # updates owed at the update-to-data ratio

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, sac=sac, buffer=buffer, **register_env_state(env, setup.normalizer), budget=budget)

    collector = build_collector(env, actor, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                                init_random_frames=cfg.init_random_frames, options=cfg.collector, seed=cfg.seed)
    # Episodes in flight at a checkpoint restart from a seeded reset, in the killed run and the full one.
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    eval_period = max(1, cfg.eval_every // cfg.frames_per_batch)
    stats = {}
    for iteration in run.steps(math.ceil(cfg.total_frames / cfg.frames_per_batch)):
        # 1. Collect with π (uniform random actions for the first init_random_frames); store the
        #    transitions with an absorbing self-loop after each termination.
        transitions = next(collected).reshape(-1)
        buffer.extend(setup.store(transitions))
        run.counters["env_steps"] += transitions.numel()

        if run.counters["env_steps"] >= cfg.init_random_frames:
            for _ in range(budget.take(transitions.numel())):
                # 2. A SAC update on a balanced batch, expert rows rewarded 1 and replay rows 0.
                stats = sac.update(sqil_batches.sample())
                run.counters["updates"] += 1
        sync_weights(collector)  # the collector's workers act with the new weights

        # 3. Evaluate and log.
        if (iteration + 1) % eval_period == 0:
            evaluated = setup.evaluate(actor, cfg.eval_episodes, normalized=True)
            run.log({**eval_curves(evaluated),
                     **{f"loss/{k}": v for k, v in stats.items() if k.startswith("loss")}}, run.counters["env_steps"])
    collector.shutdown()

    # The final evaluation (expert-normalised with the zoo's demonstrations) into metrics.json.
    metrics = setup.evaluate(actor, cfg.eval_episodes, normalized=True)
    return run.finish(metrics, n_demo_transitions=len(setup.demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
