"""DAC on TD3 (Kostrikov et al. 2019, "Discriminator-Actor-Critic: Addressing Sample Inefficiency and
Reward Bias in Adversarial Imitation Learning", Algorithm 1, with the paper's TD3 generator: a
deterministic actor, Gaussian exploration noise while collecting, clipped double Q, delayed actor
updates).

    absorbing states: after a termination (never a truncation) the episode enters an absorbing
        state that loops forever, in the agent's transitions and the expert's alike
    every frames_per_batch env steps: collect with π + N(0, exploration_noise²) into the replay buffer
        for each update owed at utd_ratio:
            every discriminator_optim.every updates: one D step, expert against replay samples
            one TD3 update on a replay batch rewarded by D as it is now (the reward is computed
                when the batch is sampled, never stored), expert_mix of it expert transitions
        every eval_every env steps: evaluate π (the same start states every time)

    python recipes/dac/dac_td3.py                                    # InvertedPendulum-v5, zoo demos
    python recipes/dac/dac_td3.py exploration_noise=0.2 expert_mix=0.25

Every option is in ``config.yaml`` (shared with ``dac_sac.py``); ``method=airl`` needs a stochastic
actor and is refused here (use dac_sac.py). The run machinery (seeding, run folder, logger,
checkpoints with exact resume, Ctrl-C, ``metrics.json``) is :class:`ilrl.run.Run`.
"""

from __future__ import annotations

import math

import hydra
import torch
from omegaconf import DictConfig
from tensordict.nn import TensorDictSequential
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.modules import AdditiveGaussianModule

from ilrl.builders import (
    build_collector,
    build_deterministic_actor,
    build_discriminator,
    build_state_action_value,
    register_env_state,
)
from ilrl.collectors.backends import batches, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.data.replay import MixedBatchSampler
from ilrl.imitation import OffPolicySetup, bc_warm_start, check_dac_config, discriminator_batch, eval_curves
from ilrl.objectives import DiscriminatorLoss
from ilrl.objectives.training import adam, optimizer_step
from ilrl.recipes import print_result
from ilrl.rewards import DiscriminatorReward
from ilrl.rl.sac import TD3Updater
from ilrl.run import Run, UpdateBudget


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    check_dac_config(cfg, "td3")
    run = Run(cfg, algo="dac_td3")  # seeds every generator, makes the run folder and the logger

    # Demonstrations, the one observation normalizer, envs with the absorbing indicator, and the
    # expert transitions with an absorbing self-loop after each termination (in expert_buffer).
    setup = OffPolicySetup.from_config(cfg, expert_batch_size=cfg.discriminator_optim.batch_size)
    env, expert_buffer = setup.env, setup.expert_buffer

    # The discriminator D(s, a) and its loss (logistic with a gradient penalty by default).
    discriminator = build_discriminator(cfg.discriminator, env)
    disc_loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    disc_loss.diagnostics = False  # the loop logs D's loss terms alone: no accuracy or logit-mean ops
    disc_optimizer = adam(discriminator.parameters(), lr=cfg.discriminator_optim.lr)
    # The replay buffer rewards each sampled batch with D as it is at that update (DAC).
    reward = DiscriminatorReward(discriminator, reward=cfg.reward.form, clip=cfg.reward.clip)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size,
                                    transform=reward)

    # TD3's deterministic actor and twin critic (which ignores the action in the absorbing state).
    actor = build_deterministic_actor({k: v for k, v in cfg.policy.items() if k != "distribution"}, env)
    qvalue = build_state_action_value(cfg.critic, env, absorbing=setup.absorbing is not None)
    warm = cfg.bc_warm_start
    if warm.updates and not run.will_resume():  # before TD3's target actor copies it; a resumed run restores it
        bc_warm_start(actor, setup.observed, env, updates=warm.updates, lr=warm.lr, batch_size=warm.batch_size)
    td3 = TD3Updater.from_config(actor, qvalue, cfg.td3, action_spec=env.action_spec_unbatched)
    noise = AdditiveGaussianModule(env.action_spec_unbatched, sigma_init=cfg.exploration_noise,
                                   sigma_end=cfg.exploration_noise, annealing_num_steps=1)
    behaviour = TensorDictSequential(actor, noise)  # what collects: π(s) + N(0, exploration_noise²)
    # Actor-critic batches: agent rows and a fraction expert_mix of expert rows, both rewarded by D now.
    actor_critic_batches = MixedBatchSampler(buffer, expert_buffer, batch_size=cfg.batch_size,
                                             expert_fraction=cfg.expert_mix, agent_reward=reward, expert_reward=reward)
    budget = UpdateBudget(cfg.utd_ratio)  # updates owed at the update-to-data ratio

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, td3=td3, discriminator=discriminator, disc_optimizer=disc_optimizer, buffer=buffer,
                 **register_env_state(env, setup.normalizer), budget=budget)

    collector = build_collector(env, behaviour, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                                init_random_frames=cfg.init_random_frames, options=cfg.collector, seed=cfg.seed)
    # Episodes in flight at a checkpoint restart from a seeded reset, in the killed run and the full one.
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    eval_period = max(1, cfg.eval_every // cfg.frames_per_batch)
    stats = {}
    for iteration in run.steps(math.ceil(cfg.total_frames / cfg.frames_per_batch)):
        # 1. Collect with π + noise (uniform random actions for the first init_random_frames); store the
        #    transitions with an absorbing self-loop after each termination.
        transitions = next(collected).reshape(-1)
        buffer.extend(setup.store(transitions))
        run.counters["env_steps"] += transitions.numel()

        if run.counters["env_steps"] >= cfg.init_random_frames:
            for _ in range(budget.take(transitions.numel())):
                # 2. A D step on expert against replay samples, every discriminator_optim.every updates.
                disc_stats = {}
                if run.counters["updates"] % cfg.discriminator_optim.every == 0:
                    pair = discriminator_batch(expert_buffer, buffer, discriminator.in_keys)
                    disc_stats = optimizer_step(disc_loss(pair), disc_optimizer)
                # 3. A TD3 update (the actor's every td3.policy_delay) on a batch rewarded by the D just updated.
                stats = {**td3.update(actor_critic_batches.sample()), **disc_stats}
                run.counters["updates"] += 1
        sync_weights(collector)  # the collector's workers act with the new weights

        # 4. Evaluate and log.
        if (iteration + 1) % eval_period == 0:
            evaluated = setup.evaluate(actor, cfg.eval_episodes, normalized=True)
            run.log({**eval_curves(evaluated),
                     **{f"loss/{k}": v for k, v in stats.items() if k.startswith("loss")}}, run.counters["env_steps"])
    collector.shutdown()

    # The final evaluation (expert-normalised with the zoo's demonstrations) into metrics.json.
    metrics = setup.evaluate(actor, cfg.eval_episodes, normalized=True)
    run.record_video(actor, setup.video_env)
    return run.finish(metrics, n_demo_transitions=len(setup.demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
