"""DAC on SAC (Kostrikov et al. 2019, "Discriminator-Actor-Critic: Addressing Sample Inefficiency and
Reward Bias in Adversarial Imitation Learning", Algorithm 1, with SAC as the actor-critic).

    absorbing states: after a termination (never a truncation) the episode enters an absorbing
        state that loops forever, in the agent's transitions and the expert's alike
    every frames_per_batch env steps: collect with π into the replay buffer
        for each update owed at utd_ratio:
            every discriminator_optim.every updates: one D step, expert against replay samples
            one SAC update on a replay batch rewarded by D as it is now (the reward is computed
                when the batch is sampled, never stored), expert_mix of it expert transitions
        every eval_every env steps: evaluate π (deterministic, the same start states every time)

    python recipes/dac/dac_sac.py                                    # InvertedPendulum-v5, zoo demos
    python recipes/dac/dac_sac.py absorbing=false reward.form=log_d  # the termination-biased variant
    python recipes/dac/dac_sac.py method=airl reward.form=airl       # off-policy AIRL, reward f(s, a, s')
    python recipes/dac/dac_sac.py expert_mix=0.25 bc_warm_start.updates=2000

Every option is in ``config.yaml`` (shared with ``dac_td3.py``). The run machinery (seeding, run
folder, logger, checkpoints with exact resume, Ctrl-C, ``metrics.json``) is :class:`ilrl.run.Run`.
"""

from __future__ import annotations

import math

import hydra
import torch
from omegaconf import DictConfig
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.builders import (
    build_actor,
    build_airl_loss,
    build_collector,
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
from ilrl.rl.sac import SACUpdater
from ilrl.run import Run, UpdateBudget


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    check_dac_config(cfg, "sac")
    run = Run(cfg, algo="dac")  # seeds every generator, makes the run folder and the logger

    # Demonstrations, the one observation normalizer, envs with the absorbing indicator, and the
    # expert transitions with an absorbing self-loop after each termination (in expert_buffer).
    setup = OffPolicySetup.from_config(cfg, expert_batch_size=cfg.discriminator_optim.batch_size)
    env, expert_buffer = setup.env, setup.expert_buffer

    # The discriminator: a classifier D(s, a) (method=gail) or AIRL's f = g + γ h(s') - h(s).
    if cfg.method == "airl":
        disc_loss = build_airl_loss(cfg.airl, cfg.discriminator_loss, env, gamma=cfg.sac.gamma)
        # The reward reads f(s, a, s') or g(s, a), never the logit f - log π (the replay buffer's
        # log π is the behaviour policy's); its parameters are the loss's g and h.
        discriminator = disc_loss.reward_module(cfg.airl.reward)
    else:
        discriminator = build_discriminator(cfg.discriminator, env)
        disc_loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    disc_loss.diagnostics = False  # the loop logs D's loss terms alone: no accuracy or logit-mean ops
    disc_optimizer = adam(discriminator.parameters(), lr=cfg.discriminator_optim.lr)
    # The replay buffer rewards each sampled batch with D as it is at that update (DAC).
    reward = DiscriminatorReward(discriminator, reward=cfg.reward.form, clip=cfg.reward.clip)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size,
                                    transform=reward)

    # SAC's actor and twin critic (which ignores the action in the absorbing state).
    actor = build_actor(cfg.policy, env)
    qvalue = build_state_action_value(cfg.critic, env, absorbing=setup.absorbing is not None)
    warm = cfg.bc_warm_start
    if warm.updates and not run.will_resume():  # a resumed run restores the cloned actor instead
        bc_warm_start(actor, setup.observed, env, updates=warm.updates, lr=warm.lr, batch_size=warm.batch_size)
    # No entropy bonus in the absorbing state: it would pay the policy for terminating.
    sac = SACUpdater.from_config(actor, qvalue, cfg.sac, action_spec=env.action_spec_unbatched,
                                 no_entropy_key=setup.no_entropy_key(cfg.absorbing_entropy))
    # Actor-critic batches: agent rows and a fraction expert_mix of expert rows, both rewarded by D now.
    actor_critic_batches = MixedBatchSampler(buffer, expert_buffer, batch_size=cfg.batch_size,
                                             expert_fraction=cfg.expert_mix, agent_reward=reward, expert_reward=reward)
    budget = UpdateBudget(cfg.utd_ratio)  # updates owed at the update-to-data ratio

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, sac=sac, discriminator=discriminator, disc_optimizer=disc_optimizer, buffer=buffer,
                 **register_env_state(env, setup.normalizer), budget=budget)

    collector = build_collector(env, actor, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                                init_random_frames=cfg.init_random_frames, options=cfg.collector, seed=cfg.seed)
    # Episodes in flight at a checkpoint restart from a seeded reset, in the killed run and the full one.
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    eval_period = max(1, cfg.eval_every // cfg.frames_per_batch)
    # GAIL's D reads its in_keys alone; AIRL's pair also holds what the current log π reads.
    disc_keys, log_prob_policy = (None, actor) if cfg.method == "airl" else (discriminator.in_keys, None)
    stats = {}
    for iteration in run.steps(math.ceil(cfg.total_frames / cfg.frames_per_batch)):
        # 1. Collect with π (uniform random actions for the first init_random_frames); store the
        #    transitions with an absorbing self-loop after each termination.
        transitions = next(collected).reshape(-1)
        buffer.extend(setup.store(transitions))
        run.counters["env_steps"] += transitions.numel()

        if run.counters["env_steps"] >= cfg.init_random_frames:
            for _ in range(budget.take(transitions.numel())):
                # 2. A D step on expert against replay samples, every discriminator_optim.every updates.
                disc_stats = {}
                if run.counters["updates"] % cfg.discriminator_optim.every == 0:
                    pair = discriminator_batch(expert_buffer, buffer, disc_keys, policy=log_prob_policy)
                    disc_stats = optimizer_step(disc_loss(pair), disc_optimizer)
                # 3. A SAC update on a batch rewarded by the D just updated.
                stats = {**sac.update(actor_critic_batches.sample()), **disc_stats}
                run.counters["updates"] += 1
        sync_weights(collector)  # the collector's workers act with the new weights

        # 4. Evaluate and log.
        if (iteration + 1) % eval_period == 0:
            evaluated = setup.evaluate(actor, cfg.eval_episodes, normalized=True)
            run.log({**eval_curves(evaluated),
                     **{f"loss/{k}": v for k, v in stats.items() if k.startswith("loss")}}, run.counters["env_steps"])
    collector.shutdown()

    if cfg.method == "airl":  # the recovered rewards, as recipes/airl/airl_ppo.py saves them
        torch.save({"g": disc_loss.reward_module("g").state_dict(), "f": disc_loss.reward_module("f").state_dict()},
                   run.dir / "airl_reward.pt")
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
