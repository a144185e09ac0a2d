"""PWIL on SAC (Dadashi, Hussenot, Geist & Pietquin 2021, "Primal Wasserstein Imitation Learning",
Algorithm 1, with SAC in place of the paper's D4PG).

    the expert's N state-action pairs are atoms of weight 1/N, refilled at every episode start
    every frames_per_batch env steps: collect with π; at each step the step's (s, a), of weight
        1/T, is coupled greedily with the nearest atoms that have weight left (standardised
        distance), and r = α exp(−β T cost / √d) is stored with the transition
        for each update owed at utd_ratio: one SAC update on a replay batch (its stored rewards)
        every eval_every env steps: evaluate π on the env's reward (deterministic, the same start
        states every time)

    python recipes/pwil/pwil_sac.py                                  # Hopper-v5, zoo demos, 200k steps
    python recipes/pwil/pwil_sac.py env=gym:HalfCheetah-v5 demos.n_trajectories=1
    python recipes/pwil/pwil_sac.py reward.beta=1.0 reward.state_only=true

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
from ilrl.imitation import OffPolicySetup, eval_curves
from ilrl.recipes import print_result
from ilrl.rewards import PWILReward
from ilrl.rl.sac import SACUpdater
from ilrl.run import Run, UpdateBudget


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="pwil")  # seeds every generator, makes the run folder and the logger

    # Demonstrations and the one observation normalizer, the envs (no absorbing states) and the
    # expert's pairs as the env sees them; the training env rewards each step by its coupling with
    # those pairs, the evaluation env by its own reward.
    setup = OffPolicySetup.from_config(cfg)
    env = setup.env
    reward = dict(cfg.reward)
    reward["horizon"] = reward["horizon"] or cfg.max_episode_steps or 1000  # T: the episode length
    env.append_transform(PWILReward(setup.expert, **reward))
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size)

    actor = build_actor(cfg.policy, env)
    qvalue = build_state_action_value(cfg.critic, env)
    sac = SACUpdater.from_config(actor, qvalue, cfg.sac, action_spec=env.action_spec_unbatched)
    budget = UpdateBudget(cfg.utd_ratio)  # updates owed at the update-to-data ratio

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, sac=sac, buffer=buffer, **register_env_state(env, setup.normalizer), budget=budget)

    collector = build_collector(env, actor, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                                init_random_frames=cfg.init_random_frames, options=cfg.collector, seed=cfg.seed)
    # Episodes in flight at a checkpoint restart from a seeded reset (the coupling restarts with them).
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    eval_period = max(1, cfg.eval_every // cfg.frames_per_batch)
    stats = {}
    for iteration in run.steps(math.ceil(cfg.total_frames / cfg.frames_per_batch)):
        # 1. Collect with π (uniform random actions for the first init_random_frames); each
        #    transition carries its PWIL reward.
        transitions = next(collected).reshape(-1)
        buffer.extend(transitions)
        run.counters["env_steps"] += transitions.numel()

        if run.counters["env_steps"] >= cfg.init_random_frames:
            for _ in range(budget.take(transitions.numel())):
                # 2. A SAC update on a replay batch with its stored rewards.
                stats = sac.update(buffer.sample())
                run.counters["updates"] += 1
        sync_weights(collector)  # the collector's workers act with the new weights

        # 3. Evaluate and log.
        if (iteration + 1) % eval_period == 0:
            evaluated = setup.evaluate(actor, cfg.eval_episodes, normalized=True)
            run.log({**eval_curves(evaluated),
                     "train/pwil_reward_mean": transitions["next", "reward"].mean().item(),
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
