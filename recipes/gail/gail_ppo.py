"""GAIL on PPO (Ho & Ermon 2016, "Generative Adversarial Imitation Learning", Algorithm 1).

    for each iteration:
        collect a batch of transitions with the policy π
        update the discriminator D on expert transitions against the batch's
        reward the batch with the updated D (reward.form of its logit: gail = -log(1 - D))
        one PPO update of π (TorchRL's ClipPPOLoss and GAE) on that reward
        every eval_every iterations: evaluate π (and the averaged policy, with policy_average_decay)

    python recipes/gail/gail_ppo.py                                  # Doors, 240 expert pairs (the Hands-On
                                                                     # Imitation Learning blog's protocol)
    python recipes/gail/gail_ppo.py discriminator_loss.loss=unhinged reward.form=airl
    python recipes/gail/gail_ppo.py env=gym:Pendulum-v1 demos.n_trajectories=10 \
        normalize=true num_envs=8 frames_per_batch=2048

Every option is in ``config.yaml``. ``collector.rewards_on=workers`` puts the reward on the
collector's env instead, so each batch arrives rewarded by the discriminator of the previous
iteration (Ho & Ermon's order) and is not rewritten here. The run machinery (seeding, run folder,
logger, checkpoints with exact resume, Ctrl-C, ``metrics.json``) is :class:`ilrl.run.Run`.
"""

from __future__ import annotations

from functools import partial

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import (
    action_bounds,
    build_actor,
    build_collector,
    build_discriminator,
    build_env,
    build_value,
    register_env_state,
)
from ilrl.collectors.backends import batches, collector_options, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.imitation.adversarial import DiscriminatorTrainer, ImitationSetup, eval_curves, iteration_metrics
from ilrl.objectives import DiscriminatorLoss
from ilrl.objectives.bc import pretrain_bc
from ilrl.objectives.training import adam
from ilrl.recipes import print_result
from ilrl.rewards import DiscriminatorReward
from ilrl.rl.averaging import PolicyAverage
from ilrl.rl.ppo import PPOUpdater
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="gail")  # seeds every generator, makes the run folder and the logger

    # Demonstrations, the one observation normalizer fitted on them, the training and eval envs.
    setup = ImitationSetup.from_config(cfg)

    # The discriminator D(s, a), its loss (logistic by default) and the reward it gives.
    discriminator = build_discriminator(cfg.discriminator, setup.env)
    disc_loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    reward = DiscriminatorReward(discriminator, reward=cfg.reward.form, clip=cfg.reward.clip,
                                 env_reward_coef=cfg.reward.env_coef)
    rewards_on_workers = collector_options(cfg.collector).get("rewards_on") == "workers"
    if rewards_on_workers:
        setup.env.append_transform(reward)  # after the normalizer: it sees what the loss sees

    # The policy π(a | s), the value V(s) and PPO.
    iterations = cfg.total_frames // cfg.frames_per_batch
    actor = build_actor(cfg.policy, setup.env)
    critic = build_value(cfg.critic, setup.env)
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo, total_updates=iterations)
    disc_optimizer = adam(disc_loss.parameters(), lr=cfg.discriminator_optim.lr)
    # Each D step: batch_size expert transitions against batch_size of the latest policy batch (or
    # of a replay buffer of past policy transitions, discriminator_optim.policy_buffer_size > 0).
    disc_trainer = DiscriminatorTrainer(disc_loss, disc_optimizer, setup.expert,
                                        batch_size=cfg.discriminator_optim.batch_size,
                                        policy_buffer_size=cfg.discriminator_optim.policy_buffer_size,
                                        policy_keys=list(discriminator.in_keys))
    average = PolicyAverage(actor, cfg.policy_average_decay) if cfg.policy_average_decay is not None else None

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, critic=critic, ppo=ppo, discriminator=disc_loss, disc_optimizer=disc_optimizer,
                 **register_env_state(setup.env, setup.normalizer))
    if disc_trainer.history is not None:
        run.register(policy_history=disc_trainer.history)
    if average is not None:
        run.register(policy_average=average.averaged)

    # Optional BC warm start of π on the demonstrations (a resumed run restores it instead).
    warm = cfg.bc_warm_start
    if warm.updates and not run.will_resume():
        pretrain_bc(actor, setup.demos, updates=warm.updates, lr=warm.lr, batch_size=warm.batch_size,
                    normalizer=setup.normalizer, **action_bounds(actor, setup.env))

    collector = build_collector(setup.env, actor, frames_per_batch=cfg.frames_per_batch, options=cfg.collector,
                                seed=cfg.seed)
    # Episodes in flight at a checkpoint restart from a seeded reset, in the killed run and the full one.
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    disc_updates = cfg.discriminator_optim.updates_per_iteration
    for iteration in run.steps(iterations):  # checkpoints every checkpoint_every iterations
        # 1. Collect frames_per_batch transitions with π ([num_envs, T]).
        batch = next(collected)
        run.counters["env_steps"] += batch.numel()

        # 2. Update D: expert against policy transitions (the last step's diagnostics are logged).
        disc_trainer.observe(batch)
        disc_stats = {}
        for update in range(disc_updates):
            disc_stats = disc_trainer.step(diagnostics=update == disc_updates - 1)

        # 3. Reward the batch with the D just updated (the env's reward is kept as env_reward).
        if not rewards_on_workers:
            reward(batch)

        # 4. One PPO update on the imitation reward (the first critic_iterations fit the critic alone).
        ppo_stats = ppo.update(batch, critic_only=iteration < warm.critic_iterations)
        run.counters["updates"] += 1
        if average is not None:
            average.update(actor)
        sync_weights(collector)  # the collector's workers act with the new weights

        # 5. Log; every eval_every iterations evaluate π (and the averaged policy).
        run.log(iteration_metrics(ppo_stats, batch, disc_stats), iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log(eval_curves(setup.evaluate(actor, cfg)), iteration + 1)
            if average is not None:
                run.log(eval_curves(setup.evaluate(average.policy, cfg), prefix="averaged_"), iteration + 1)
    collector.shutdown()

    # The final evaluation (the averaged policy's, with policy_average_decay) into metrics.json.
    final = actor if average is None else average.policy
    run.record_video(final, partial(build_env, cfg.env, seed=cfg.seed + 1, normalizer=setup.normalizer))
    return run.finish(setup.evaluate(final, cfg), n_demo_transitions=len(setup.demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
