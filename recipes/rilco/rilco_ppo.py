"""RIL-Co on PPO (Tangkaratt, Charoenphakdee & Sugiyama 2021, "Robust Imitation Learning from
Noisy Demonstrations"): two classifiers trained by co-pseudo-labelling on noisy demonstrations
with a symmetric loss, and the GAIL/FAIRL baselines of the paper by config on the same data.

    for each iteration:
        collect a batch of transitions with the policy π
        update the two classifiers, each on one half of the noisy set against the batch, with
            pseudo-labels (the least expert-like demonstrations) picked by the other classifier
        reward the batch with the classifiers' logit (reward.combine of the two)
        one PPO update of π (TorchRL's ClipPPOLoss and GAE) on that reward
        every eval_every iterations: evaluate π, and how the reward ranks the noisy set

    python recipes/rilco/rilco_ppo.py                                        # RIL-Co (AP), noise 0.4
    python recipes/rilco/rilco_ppo.py method=gail loss=logistic              # GAIL (logistic)
    python recipes/rilco/rilco_ppo.py method=gail loss=unhinged reward.form=airl   # GAIL (unhinged)
    python recipes/rilco/rilco_ppo.py method=gail loss=logistic reward.form=fairl  # FAIRL
    python recipes/rilco/rilco_ppo.py loss=logistic                          # RIL-Co ablation
    python recipes/rilco/rilco_ppo.py demos.noise_rate=0.1 rilco.mixture_warmup_updates=2000
BC on the same data is the bc recipe with ``demos.path=<run_dir>/demos`` (``experiments/rilco/compare.py``
does it). Every option is in ``config.yaml``.
"""

from __future__ import annotations

import math
from functools import partial

import hydra
import torch
from omegaconf import DictConfig, open_dict

from ilrl.builders import (
    action_bounds,
    build_actor,
    build_collector,
    build_discriminator,
    build_env,
    build_value,
    eval_episodes,
    register_env_state,
)
from ilrl.collectors.backends import batches, collector_options, restart_episodes_at_checkpoints, sync_weights
from ilrl.config import user_errors
from ilrl.data import save_demonstrations, source_of_transitions
from ilrl.data.validate import as_tensordict
from ilrl.evaluation import evaluate, ranking_auc
from ilrl.experts import build_noisy_demonstrations, reference_returns
from ilrl.fast.direct import module_output
from ilrl.imitation.adversarial import DiscriminatorTrainer, ImitationSetup, eval_curves, iteration_metrics
from ilrl.objectives import DiscriminatorLoss, RILCoLoss
from ilrl.objectives.bc import pretrain_bc
from ilrl.objectives.rilco import CoTrainingBatches, candidate_pool, pseudo_label_quality
from ilrl.objectives.training import adam
from ilrl.recipes import print_result
from ilrl.rewards import DiscriminatorReward
from ilrl.rl.averaging import PolicyAverage
from ilrl.rl.ppo import PPOUpdater
from ilrl.run import Run

METHODS = ("rilco", "gail")
DIAGNOSTIC_DRAWS = 20  # random candidate sets per evaluation for demo_pick_precision


def demo_diagnostics(network, demonstrations, metadata: dict, *, size: int, candidates: int,
                     threshold: float = 0.0, pool: torch.Tensor | None = None) -> dict:
    """How the policy's reward network sees the noisy demonstrations, from the mix's labels in the
    metadata (for this diagnostic only; the learner never reads them): ``demo_expert_auc``, how
    well its logit ranks the expert transitions above the non-expert ones (ROC AUC; 0.5: not at
    all), and ``demo_pick_precision``, the fraction of non-expert transitions among the
    pseudo-labels it would pick (:func:`~ilrl.objectives.rilco.pseudo_label_quality`, on fixed
    draws, so it leaves the run's random streams alone). Empty for a set that is not a mix."""
    sources = source_of_transitions(demonstrations, metadata)
    if sources is None:
        return {}
    with torch.no_grad():
        z = module_output(network, demonstrations)
    quality = pseudo_label_quality(z, sources > 0, size=size, candidates=candidates, threshold=threshold, pool=pool,
                                   draws=DIAGNOSTIC_DRAWS, generator=torch.Generator().manual_seed(0))
    precision = quality["pick_precision"]  # NaN when nothing is picked: no value, not a curve point
    return {"demo_expert_auc": ranking_auc(z, sources == 0),
            "demo_pick_precision": None if math.isnan(precision) else precision}


def pick_settings(cfg: DictConfig, demonstrations) -> dict:
    """The pseudo-label picks one co-training step makes on ``demonstrations``, as keywords of
    :func:`~ilrl.objectives.rilco.pseudo_label_quality`: at most ``size`` of ``candidates`` samples
    drawn from ``pool`` and scored below ``threshold``."""
    return dict(size=cfg.rilco.pseudo_label_size or cfg.discriminator_optim.batch_size,
                candidates=cfg.co_training.candidate_ratio * cfg.discriminator_optim.batch_size,
                threshold=cfg.rilco.pseudo_label_threshold,
                pool=candidate_pool(demonstrations, cfg.co_training.get("candidate_min_step", 0)))


def build_objective(cfg: DictConfig, setup: ImitationSetup):
    """The method's classifier loss, the network the policy's reward reads, and what fills each
    classifier batch (RIL-Co's co-training halves; None for GAIL)."""
    if cfg.method == "gail":
        discriminator = build_discriminator(cfg.discriminator, setup.env)
        return DiscriminatorLoss(discriminator, loss=cfg.loss, **cfg.discriminator_loss), discriminator, None
    classifiers = [build_discriminator(cfg.discriminator, setup.env) for _ in range(2)]
    loss = RILCoLoss(*classifiers, loss=cfg.loss, **cfg.discriminator_loss, **cfg.rilco)
    halves = CoTrainingBatches(setup.expert, batch_size=cfg.discriminator_optim.batch_size,
                               candidate_ratio=cfg.co_training.candidate_ratio,
                               candidate_min_step=cfg.co_training.candidate_min_step)
    # Each batch's expert [2, n] and candidates [2, 5n] groups come from the two halves of the set.
    return loss, loss.reward_module(cfg.reward.combine), halves.fill


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    if cfg.method not in METHODS:
        raise ValueError(f"method must be one of {METHODS} (BC: the bc recipe on demos.path=<run_dir>/demos, "
                         f"as experiments/rilco/compare.py runs it), got {cfg.method!r}")
    run = Run(cfg, algo=f"rilco-{cfg.method}")  # seeds every generator, makes the run folder and the logger

    # The noisy set is built once (deterministic given demos.seed, else the run's seed) and saved in
    # the run folder with its mix in metadata.json; the shared set-up then loads it by path.
    path = cfg.demos.path or save_demonstrations(build_noisy_demonstrations(cfg.env, cfg.demos, seed=cfg.seed),
                                                 run.dir / "demos")
    setup_cfg = cfg.copy()
    with open_dict(setup_cfg):
        setup_cfg.demos = {"path": str(path)}
    setup = ImitationSetup.from_config(setup_cfg)

    # The classifier(s) and their loss, and the reward the policy's logit gives.
    loss, reward_network, fill_halves = build_objective(cfg, setup)
    reward = DiscriminatorReward(reward_network, reward=cfg.reward.form, clip=cfg.reward.clip,
                                 env_reward_coef=cfg.reward.env_coef)
    rewards_on_workers = collector_options(cfg.collector).get("rewards_on") == "workers"
    if rewards_on_workers:
        setup.env.append_transform(reward)  # after the normalizer: it sees what the loss sees

    # The policy π(a | s), the value V(s) and PPO.
    iterations = cfg.total_frames // cfg.frames_per_batch
    actor = build_actor(cfg.policy, setup.env)
    critic = build_value(cfg.critic, setup.env)
    ppo = PPOUpdater.from_config(actor, critic, cfg.ppo, total_updates=iterations)
    disc_optimizer = adam(loss.parameters(), lr=cfg.discriminator_optim.lr)
    disc_trainer = DiscriminatorTrainer(loss, disc_optimizer, setup.expert,
                                        batch_size=cfg.discriminator_optim.batch_size, prepare=fill_halves,
                                        policy_buffer_size=cfg.discriminator_optim.policy_buffer_size,
                                        policy_keys=list(reward_network.in_keys))
    average = PolicyAverage(actor, cfg.policy_average_decay) if cfg.policy_average_decay is not None else None

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, critic=critic, ppo=ppo, discriminator=loss, disc_optimizer=disc_optimizer,
                 **register_env_state(setup.env, setup.normalizer))
    if disc_trainer.history is not None:
        run.register(policy_history=disc_trainer.history)
    if average is not None:
        run.register(policy_average=average.averaged)

    # Evaluation: the returns, normalised by the zoo's expert and random returns (the noisy sets are
    # the zoo's), and the reward's view of the noisy set (the mix's labels, never read in training).
    reference = reference_returns(cfg.env)
    demos = as_tensordict(setup.expert)
    picks = pick_settings(cfg, demos)

    def evaluation(policy) -> dict:
        return evaluate(policy, setup.eval_env, eval_episodes(cfg), **reference)

    def demo_view() -> dict:
        return demo_diagnostics(reward_network, demos, setup.demos.metadata, **picks)

    # Optional BC warm start of π on the noisy demonstrations (a resumed run restores it instead).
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

        # 2. Update the classifier(s): RIL-Co co-trains two on halves of the noisy set, each
        # pseudo-labelling for the other; GAIL trains one on the noisy set against the batch.
        disc_trainer.observe(batch)
        disc_stats = {}
        for update in range(disc_updates):
            disc_stats = disc_trainer.step(diagnostics=update == disc_updates - 1)

        # 3. Reward the batch with the policy's logit from the classifier(s) just updated.
        if not rewards_on_workers:
            reward(batch)

        # 4. One PPO update on that reward.
        ppo_stats = ppo.update(batch, critic_only=iteration < warm.critic_iterations)
        run.counters["updates"] += 1
        if average is not None:
            average.update(actor)
        sync_weights(collector)

        # 5. Log; every eval_every iterations evaluate π (and the averaged policy) and the reward's view.
        run.log(iteration_metrics(ppo_stats, batch, disc_stats), iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log(eval_curves(evaluation(actor)), iteration + 1)
            if average is not None:
                run.log(eval_curves(evaluation(average.policy), prefix="averaged_"), iteration + 1)
            run.log(eval_curves(demo_view()), iteration + 1)
    collector.shutdown()

    final = actor if average is None else average.policy
    run.record_video(final, partial(build_env, cfg.env, seed=cfg.seed + 1, normalizer=setup.normalizer))
    noise = setup.demos.metadata.get("noise", {})
    return run.finish(
        {**evaluation(final), **demo_view()},
        n_demo_transitions=len(setup.demos), method=cfg.method, loss=cfg.loss, reward_form=cfg.reward.form,
        noise_rate=noise.get("noise_rate"), realised_noise_rate=noise.get("realised_noise_rate"),
    )


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
