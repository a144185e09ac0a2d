"""AIRL on PPO (Fu, Luo & Levine 2018, "Learning Robust Rewards with Adversarial Inverse
Reinforcement Learning", Algorithm 1).

    f(s, a, s') = g(s, a) + γ h(s') - h(s)           the AIRL f-function
    D(s, a, s') = exp f / (exp f + π(a | s))         its logit is f - log π(a | s)

    for each iteration:
        collect a batch of transitions with the policy π (the actor writes log π beside each action)
        update D on expert transitions against the batch's, log π taken under the current π
        reward the batch with D's logit f - log π (entropy-regularised RL)
        one PPO update of π (TorchRL's ClipPPOLoss and GAE) on that reward
        every eval_every iterations: evaluate π
    save g and f; correlate each with the true reward on expert and policy transitions

    python recipes/airl/airl_ppo.py                                  # Doors, 240 expert pairs
    python recipes/airl/airl_ppo.py airl.state_only=true             # g(s): the disentangled reward

Every option is in ``config.yaml``; the run machinery (seeding, run folder, logger, checkpoints
with exact resume, Ctrl-C, ``metrics.json``) is :class:`ilrl.run.Run`.
"""

from __future__ import annotations

from functools import partial

import hydra
import torch
from omegaconf import DictConfig
from torchrl.envs.utils import ExplorationType, set_exploration_type

from ilrl.builders import (
    action_bounds,
    build_actor,
    build_airl_loss,
    build_collector,
    build_env,
    build_value,
    register_env_state,
)
from ilrl.collectors.backends import batches, collector_options, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.data import keys
from ilrl.evaluation import reward_correlation
from ilrl.imitation.adversarial import (
    DiscriminatorTrainer,
    ImitationSetup,
    eval_curves,
    iteration_metrics,
    policy_log_prob,
)
from ilrl.objectives.bc import pretrain_bc
from ilrl.objectives.training import adam
from ilrl.recipes import print_result
from ilrl.rewards import DiscriminatorReward
from ilrl.rl.averaging import PolicyAverage
from ilrl.rl.ppo import PPOUpdater
from ilrl.run import Run


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="airl")  # seeds every generator, makes the run folder and the logger

    # Demonstrations, the one observation normalizer fitted on them, the training and eval envs.
    setup = ImitationSetup.from_config(cfg)

    # The f-function (g and h), the AIRL loss on D's logit f - log π, and the reward it gives.
    airl = build_airl_loss(cfg.airl, cfg.discriminator_loss, setup.env, gamma=cfg.ppo.gamma)
    logit = airl.reward_module("logits")
    reward = DiscriminatorReward(logit, reward=cfg.reward.form, clip=cfg.reward.clip,
                                 env_reward_coef=cfg.reward.env_coef)
    rewards_on_workers = collector_options(cfg.collector).get("rewards_on") == "workers"
    if rewards_on_workers:
        setup.env.append_transform(reward)  # after the normalizer: it sees what the loss sees

    # The policy π(a | s), the value V(s) and PPO.
    iterations = cfg.total_frames // cfg.frames_per_batch
    actor = build_actor(cfg.policy, setup.env)
    critic = build_value(cfg.critic, setup.env)
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo, total_updates=iterations)
    disc_optimizer = adam(airl.parameters(), lr=cfg.discriminator_optim.lr)

    def with_current_log_prob(pair):
        """D's logit reads log π(a | s) under the current π, on expert and policy data alike."""
        for group in (keys.EXPERT, keys.POLICY):
            pair[group, keys.SAMPLE_LOG_PROB] = policy_log_prob(actor, pair[group])
        return pair

    disc_trainer = DiscriminatorTrainer(airl, disc_optimizer, setup.expert,
                                        batch_size=cfg.discriminator_optim.batch_size,
                                        prepare=with_current_log_prob,
                                        policy_buffer_size=cfg.discriminator_optim.policy_buffer_size,
                                        policy_keys=list(logit.in_keys))
    average = PolicyAverage(actor, cfg.policy_average_decay) if cfg.policy_average_decay is not None else None

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, critic=critic, ppo=ppo, discriminator=airl, disc_optimizer=disc_optimizer,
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
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    disc_updates = cfg.discriminator_optim.updates_per_iteration
    for iteration in run.steps(iterations):  # checkpoints every checkpoint_every iterations
        # 1. Collect frames_per_batch transitions with π ([num_envs, T]).
        batch = next(collected)
        run.counters["env_steps"] += batch.numel()

        # 2. Update D (the f-function): expert against policy transitions.
        disc_trainer.observe(batch)
        disc_stats = {}
        for update in range(disc_updates):
            disc_stats = disc_trainer.step(diagnostics=update == disc_updates - 1)

        # 3. Reward the batch with the logit f - log π of the D just updated.
        if not rewards_on_workers:
            reward(batch)

        # 4. One PPO update on the AIRL reward.
        ppo_stats = ppo.update(batch, critic_only=iteration < warm.critic_iterations)
        run.counters["updates"] += 1
        if average is not None:
            average.update(actor)
        sync_weights(collector)

        # 5. Log; every eval_every iterations evaluate π (and the averaged policy).
        run.log(iteration_metrics(ppo_stats, batch, disc_stats), iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log(eval_curves(setup.evaluate(actor, cfg)), iteration + 1)
            if average is not None:
                run.log(eval_curves(setup.evaluate(average.policy, cfg), prefix="averaged_"), iteration + 1)
    collector.shutdown()
    final = actor if average is None else average.policy

    # Reward recovery: the learned g (the disentangled reward with state_only) and the shaped f,
    # saved, and correlated with the true reward on the expert's transitions and the policy's own.
    torch.save({"g": airl.reward_module("g").state_dict(), "f": airl.reward_module("f").state_dict()},
               run.dir / "airl_reward.pt")
    with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
        rollout = setup.eval_env.rollout(cfg.recovery_steps, final, break_when_any_done=False).reshape(-1)
    expert = setup.expert.clone()
    for data in (rollout, expert):
        data.set(keys.SAMPLE_LOG_PROB, policy_log_prob(final, data))
    recovery = {f"reward_correlation_{part}_{name}": reward_correlation(airl.reward_module(part), data)
                for part in ("g", "f") for name, data in (("expert", expert), ("policy", rollout))}
    run.record_video(final, partial(build_env, cfg.env, seed=cfg.seed + 1, normalizer=setup.normalizer))
    return run.finish(setup.evaluate(final, cfg), n_demo_transitions=len(setup.demos), **recovery)


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
