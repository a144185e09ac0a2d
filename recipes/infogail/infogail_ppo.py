"""InfoGAIL on PPO (Li, Song & Ermon 2017, "InfoGAIL: Interpretable Imitation Learning from
Visual Demonstrations", Algorithm 1).

    a latent code c ~ p(c) is drawn at the start of each episode; the policy is π(a | s, c)

    for each iteration:
        collect a batch of transitions with π, each episode under its own code c
        update the discriminator D on expert transitions against the batch's
        update the posterior Q(c | s, a) on the batch (the code each transition was taken under)
        reward the batch: D's reward + λ log Q(c | s, a), the mutual-information bonus
        one PPO update of π (TorchRL's ClipPPOLoss and GAE) on that reward
        every eval_every iterations: evaluate π (and the averaged policy), with the modes per code

    python recipes/infogail/infogail_ppo.py                             # multi-modal Doors, 3 codes
    python recipes/infogail/infogail_ppo.py env=lane-multimodal latent.dim=2 policy.encoding=grid \\
        critic.encoding=grid discriminator.encoding=grid posterior.encoding=grid num_envs=16 ...
    python recipes/infogail/infogail_ppo.py discriminator_loss.loss=wasserstein \\
        discriminator_loss.gradient_penalty=10 discriminator_optim.policy_buffer_size=20000

Every option is in ``config.yaml``; the run machinery (seeding, run folder, logger, checkpoints
with exact resume, Ctrl-C, ``metrics.json``) is :class:`ilrl.run.Run`.
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import (
    action_bounds,
    build_actor,
    build_collector,
    build_discriminator,
    build_posterior,
    build_value,
    register_env_state,
)
from ilrl.collectors.backends import batches, collector_options, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.envs.render import render_code_rollouts
from ilrl.imitation.adversarial import (
    DiscriminatorTrainer,
    ImitationSetup,
    PosteriorTrainer,
    eval_curves,
    iteration_metrics,
)
from ilrl.objectives import DiscriminatorLoss, InfoGAILPosteriorLoss
from ilrl.objectives.bc import pretrain_bc
from ilrl.objectives.training import adam
from ilrl.recipes import print_result
from ilrl.rewards import DiscriminatorReward, MutualInformationBonus
from ilrl.rl.averaging import PolicyAverage
from ilrl.rl.ppo import PPOUpdater
from ilrl.run import GeneratorState, Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="infogail")  # seeds every generator, makes the run folder and the logger

    # Demonstrations, the normalizer, the envs; each env draws a code c per episode (own stream).
    setup = ImitationSetup.from_config(cfg)
    latent = setup.add_latent(cfg.latent.dim, cfg.latent.kind, seed=cfg.seed + 20_000)

    # GAIL's discriminator D(s, a) and its reward; the posterior Q(c | s, a) and its bonus λ log Q.
    discriminator = build_discriminator(cfg.discriminator, setup.env)
    disc_loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    posterior = InfoGAILPosteriorLoss(build_posterior(cfg.posterior, setup.env, cfg.latent.dim, kind=cfg.latent.kind))
    reward = DiscriminatorReward(discriminator, reward=cfg.reward.form, clip=cfg.reward.clip,
                                 env_reward_coef=cfg.reward.env_coef)
    rewards_on_workers = collector_options(cfg.collector).get("rewards_on") == "workers"
    if rewards_on_workers:
        setup.env.append_transform(reward)  # after the normalizer: it sees what the loss sees

    # The policy π(a | s, c), the value V(s, c) and PPO.
    iterations = cfg.total_frames // cfg.frames_per_batch
    actor = build_actor(cfg.policy, setup.env, latent_dim=latent.dim)
    critic = build_value(cfg.critic, setup.env, latent_dim=latent.dim)
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo, total_updates=iterations)
    disc_optimizer = adam(disc_loss.parameters(), lr=cfg.discriminator_optim.lr)
    disc_trainer = DiscriminatorTrainer(disc_loss, disc_optimizer, setup.expert,
                                        batch_size=cfg.discriminator_optim.batch_size,
                                        policy_buffer_size=cfg.discriminator_optim.policy_buffer_size,
                                        policy_keys=list(discriminator.in_keys))
    bonus = MutualInformationBonus(posterior.posterior, coef=cfg.infogail.mi_coef, centered=cfg.infogail.centered)
    if rewards_on_workers:
        setup.env.append_transform(bonus)
    posterior_optimizer = adam(posterior.parameters(), lr=cfg.posterior_optim.lr)
    posterior_trainer = PosteriorTrainer(posterior, posterior_optimizer, batch_size=cfg.posterior_optim.batch_size,
                                         updates=cfg.posterior_optim.updates_per_iteration)
    average = PolicyAverage(actor, cfg.policy_average_decay) if cfg.policy_average_decay is not None else None

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, critic=critic, ppo=ppo, discriminator=disc_loss, disc_optimizer=disc_optimizer,
                 **register_env_state(setup.env, setup.normalizer), posterior=posterior,
                 posterior_optimizer=posterior_optimizer, latent_rng=GeneratorState(latent.generator))
    if disc_trainer.history is not None:
        run.register(policy_history=disc_trainer.history)
    if average is not None:
        run.register(policy_average=average.averaged)

    # Optional BC warm start of π: each demonstration gets a code from the prior, so π starts as
    # the demonstrations' mixture under every code and InfoGAIL separates the modes from there.
    warm = cfg.bc_warm_start
    if warm.updates and not run.will_resume():
        pretrain_bc(actor, setup.bc_demonstrations(), updates=warm.updates, lr=warm.lr, batch_size=warm.batch_size,
                    normalizer=setup.normalizer, **action_bounds(actor, setup.env))

    collector = build_collector(setup.env, actor, frames_per_batch=cfg.frames_per_batch, options=cfg.collector,
                                seed=cfg.seed)
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    disc_updates = cfg.discriminator_optim.updates_per_iteration
    for iteration in run.steps(iterations):  # checkpoints every checkpoint_every iterations
        # 1. Collect frames_per_batch transitions with π ([num_envs, T]), with their codes.
        batch = next(collected)
        run.counters["env_steps"] += batch.numel()

        # 2. Update D: expert against policy transitions.
        disc_trainer.observe(batch)
        disc_stats = {}
        for update in range(disc_updates):
            disc_stats = disc_trainer.step(diagnostics=update == disc_updates - 1)

        # 3. Update Q(c | s, a) on the batch: the codes its transitions were taken under.
        posterior_stats = posterior_trainer.step(batch)

        # 4. Reward the batch: D's reward, then the bonus λ log Q(c | s, a).
        if not rewards_on_workers:
            bonus(reward(batch))

        # 5. One PPO update on that reward.
        ppo_stats = ppo.update(batch, critic_only=iteration < warm.critic_iterations)
        run.counters["updates"] += 1
        if average is not None:
            average.update(actor)
        sync_weights(collector)

        # 6. Log; every eval_every iterations evaluate π (and the averaged policy), modes per code.
        run.log(iteration_metrics(ppo_stats, batch, disc_stats, posterior_stats), iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log(eval_curves(setup.evaluate(actor, cfg)), iteration + 1)
            if average is not None:
                run.log(eval_curves(setup.evaluate(average.policy, cfg), prefix="averaged_"), iteration + 1)
    collector.shutdown()

    # The final evaluation (the averaged policy's by default) into metrics.json, and on a
    # multi-modal env a picture of each code's rollouts.
    final = setup.evaluate(actor if average is None else average.policy, cfg, keep_rollouts=True)
    rollouts = final.pop("rollouts", None)
    if rollouts is not None:
        render_code_rollouts(rollouts, run.dir / "modes")
    return run.finish(final, n_demo_transitions=len(setup.demos))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
