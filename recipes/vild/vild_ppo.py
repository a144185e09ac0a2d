"""VILD on PPO (Tangkaratt, Han, Khan & Sugiyama 2020, "Variational Imitation Learning with
Diverse-quality Demonstrations"): a reward learned from K demonstrators of unknown quality, each
with its own Gaussian action noise N(u; a, diag(c_k)), through a posterior q(a | s, u, k) over the
clean action and importance weights that trust the precise demonstrators most.

    warm start: clone the recorded actions u into q's mode
    for each iteration:
        collect a batch of transitions with the policy π
        VILD steps, each on noisy demonstrations (s, u, k) against the batch:
            draw ã ~ q(· | s, u, k); the discriminator on (s, ã), weighted by k's importance
            weight, against π's (s, a); q up the bound r(s, ã) + log N(u; ã, c_k) - α log q;
            c_k to the variance of u - ã
        reward the batch with the discriminator (reward.form of its logit)
        one PPO update of π (TorchRL's ClipPPOLoss and GAE) on that reward
        every eval_every iterations: evaluate π, and how the reward ranks the noisy set

    python recipes/vild/vild_ppo.py                                      # InvertedPendulum-v5, Gaussian noise
    python recipes/vild/vild_ppo.py demos.noise=snapshots                # the zoo's snapshots as demonstrators
    python recipes/vild/vild_ppo.py env=gym:Hopper-v5 normalize=true vild.importance_weighting=false

The demonstrations are :func:`ilrl.experts.noisy_demonstrations` with ``label_demonstrators``:
the expert part is demonstrator 0 and each noise source (a σ of ``demos.action_noise_std``, or a
snapshot) one more. GAIL, RIL-Co and BC on the same set: the rilco and bc recipes (README).
Every option is in ``config.yaml``.
"""

from __future__ import annotations

from functools import partial

import hydra
import torch
from omegaconf import DictConfig, open_dict
from tensordict import TensorDict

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
from ilrl.data import keys, save_demonstrations, source_of_transitions
from ilrl.data.rows import gather_rows
from ilrl.data.validate import as_tensordict
from ilrl.evaluation import evaluate, ranking_auc
from ilrl.experts import build_noisy_demonstrations, reference_returns
from ilrl.fast.direct import module_output
from ilrl.imitation.adversarial import DiscriminatorTrainer, ImitationSetup, eval_curves, iteration_metrics
from ilrl.modules import make_clean_action_posterior
from ilrl.modules.from_config import observation_dim
from ilrl.objectives import VILDLoss
from ilrl.objectives.bc import pretrain_bc
from ilrl.objectives.training import adam, optimizer_step
from ilrl.objectives.vild import demonstrator_frequencies
from ilrl.recipes import print_result
from ilrl.rewards import DiscriminatorReward
from ilrl.rl.ppo import PPOUpdater
from ilrl.run import Run


def noise_report(loss: VILDLoss, metadata: dict) -> dict:
    """The learned noise std of each demonstrator beside its true one where the set knows it
    (Gaussian sources; the expert part has none): ``noise_std`` and ``true_noise_std`` lists."""
    noise = metadata.get("noise", {})
    true = [0.0] + [noise.get("sources", {}).get(name, {}).get("action_noise_std") for name in noise["source_names"][1:]]
    return {"noise_std": loss.noise_std().mean(-1).tolist(), "true_noise_std": true,
            "demonstrators": noise["source_names"]}


def demo_expert_auc(discriminator, demonstrations, metadata: dict) -> dict:
    """``demo_expert_auc``: how well the reward's logit on the recorded (s, u) ranks the expert
    part's transitions above the noisy demonstrators' (ROC AUC; 0.5: not at all), the rilco
    recipe's diagnostic of the same name. From the mix's metadata, for this diagnostic only."""
    sources = source_of_transitions(demonstrations, metadata)
    if sources is None:
        return {}
    with torch.no_grad():
        z = module_output(discriminator, demonstrations)
    return {"demo_expert_auc": ranking_auc(z, sources == 0)}


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="vild")  # seeds every generator, makes the run folder and the logger

    # The noisy set with each transition's demonstrator k (VILD is given who recorded what, not
    # how well), built once and saved in the run folder; the shared set-up loads it by path.
    demos_cfg = dict(cfg.demos)
    if demos_cfg.get("path") is None:
        demos_cfg["label_demonstrators"] = True
    path = cfg.demos.path or save_demonstrations(build_noisy_demonstrations(cfg.env, demos_cfg, seed=cfg.seed),
                                                 run.dir / "demos")
    setup_cfg = cfg.copy()
    with open_dict(setup_cfg):
        setup_cfg.demos = {"path": str(path)}
    setup = ImitationSetup.from_config(setup_cfg)
    if keys.DEMONSTRATOR not in setup.expert.keys():
        raise ValueError(f"VILD needs each transition's {keys.DEMONSTRATOR!r}: the set at {path} has none "
                         f"(build it with label_demonstrators=True)")
    n_demonstrators = len(setup.demos.metadata["noise"]["source_names"])

    # The reward network r(s, a), the posterior q(a | s, u, k), the noise model and their loss.
    discriminator = build_discriminator(cfg.discriminator, setup.env)
    action_spec = setup.env.action_spec_unbatched
    posterior = make_clean_action_posterior(observation_dim(setup.env), action_spec.shape[-1], n_demonstrators,
                                            **cfg.posterior)
    loss = VILDLoss(discriminator, posterior, n_demonstrators=n_demonstrators, action_dim=action_spec.shape[-1],
                    low=action_spec.space.low, high=action_spec.space.high, loss=cfg.loss, reward=cfg.reward.form,
                    demonstrator_frequencies=demonstrator_frequencies(setup.expert[keys.DEMONSTRATOR], n_demonstrators),
                    **cfg.vild, **cfg.discriminator_loss)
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
    optim = cfg.vild_optim
    parts = loss.networks
    vild_optimizer = adam([{"params": parts["discriminator"], "lr": optim.discriminator_lr},
                           {"params": parts["posterior"], "lr": optim.posterior_lr},
                           {"params": parts["noise"], "lr": optim.noise_lr}])
    trainer = DiscriminatorTrainer(loss, vild_optimizer, setup.expert, batch_size=optim.batch_size,
                                   policy_keys=list(discriminator.in_keys))

    # What a checkpoint holds: a resumed run ends where an uninterrupted one does.
    run.register(actor=actor, critic=critic, ppo=ppo, vild=loss, vild_optimizer=vild_optimizer,
                 **register_env_state(setup.env, setup.normalizer))

    reference = reference_returns(cfg.env)

    demos = as_tensordict(setup.expert)

    def evaluation(policy) -> dict:
        return evaluate(policy, setup.eval_env, eval_episodes(cfg), **reference)

    def demo_view() -> dict:
        return demo_expert_auc(discriminator, demos, setup.demos.metadata)

    # Warm start of q: its mode clones the recorded actions (VILD's code), so ã starts at u.
    if optim.posterior_cloning_updates and not run.will_resume():
        for _ in range(optim.posterior_cloning_updates):
            rows = gather_rows(setup.expert, torch.randint(setup.expert.shape[0], (optim.batch_size,)))
            optimizer_step(loss.posterior_cloning_loss(TensorDict({keys.EXPERT: rows}, [])), vild_optimizer)

    # Optional BC warm start of π on the noisy demonstrations (not in VILD; as the rilco recipe's).
    warm = cfg.bc_warm_start
    if warm.updates and not run.will_resume():
        pretrain_bc(actor, setup.demos, updates=warm.updates, lr=warm.lr, batch_size=warm.batch_size,
                    normalizer=setup.normalizer, **action_bounds(actor, setup.env))

    collector = build_collector(setup.env, actor, frames_per_batch=cfg.frames_per_batch, options=cfg.collector,
                                seed=cfg.seed)
    restart_episodes_at_checkpoints(run, collector, cfg.seed)
    collected = batches(collector)
    updates = optim.updates_per_iteration
    for iteration in run.steps(iterations):  # checkpoints every checkpoint_every iterations
        # 1. Collect frames_per_batch transitions with π ([num_envs, T]).
        batch = next(collected)
        run.counters["env_steps"] += batch.numel()

        # 2. VILD steps: discriminator, posterior and noise model, on (s, u, k) against the batch.
        trainer.observe(batch)
        vild_stats = {}
        for _ in range(updates):
            vild_stats = trainer.step()

        # 3. Reward the batch with the discriminator just updated.
        if not rewards_on_workers:
            reward(batch)

        # 4. One PPO update on that reward.
        ppo_stats = ppo.update(batch, critic_only=iteration < warm.critic_iterations)
        run.counters["updates"] += 1
        sync_weights(collector)

        # 5. Log (the noise std of each demonstrator among them); every eval_every iterations evaluate π.
        run.log(iteration_metrics(ppo_stats, batch, vild_stats), iteration + 1)
        if (iteration + 1) % cfg.eval_every == 0:
            run.log(eval_curves(evaluation(actor)), iteration + 1)
            run.log(eval_curves(demo_view()), iteration + 1)
    collector.shutdown()

    run.record_video(actor, partial(build_env, cfg.env, seed=cfg.seed + 1, normalizer=setup.normalizer))
    noise = setup.demos.metadata.get("noise", {})
    return run.finish(
        {**evaluation(actor), **demo_view()}, **noise_report(loss, setup.demos.metadata),
        n_demo_transitions=len(setup.demos), loss=cfg.loss, reward_form=cfg.reward.form,
        noise=noise.get("noise"), noise_rate=noise.get("noise_rate"),
        realised_noise_rate=noise.get("realised_noise_rate"),
    )


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
