"""RIL-Co on PPO (source 004): two classifiers trained by co-pseudo-labelling on noisy
demonstrations, with the GAIL/FAIRL baselines of the paper by config on the same data.

    python recipes/rilco/rilco_ppo.py                                        # RIL-Co (AP), noise 0.4
    python recipes/rilco/rilco_ppo.py method=gail loss=logistic              # GAIL (logistic)
    python recipes/rilco/rilco_ppo.py method=gail loss=unhinged reward.form=airl   # GAIL (unhinged)
    python recipes/rilco/rilco_ppo.py method=gail loss=logistic reward.form=fairl  # FAIRL
    python recipes/rilco/rilco_ppo.py loss=logistic                          # RIL-Co ablation
    python recipes/rilco/rilco_ppo.py demos.noise_rate=0.1 rilco.mixture_warmup_updates=2000
BC on the same data is the bc recipe with ``demos.path=<run_dir>/demos`` (``compare.py`` does it).
"""

from __future__ import annotations

import math

import hydra
import torch
from omegaconf import DictConfig, open_dict

from ilrl.builders import build_discriminator, eval_episodes
from ilrl.data import build_noisy_demonstrations, save_demonstrations, source_of_transitions
from ilrl.data.validate import as_tensordict
from ilrl.evaluation import evaluate, ranking_auc
from ilrl.experts import reference_returns
from ilrl.modules.direct import module_output
from ilrl.objectives import DiscriminatorLoss, RILCoLoss
from ilrl.objectives.rilco import CoTrainingBatches, candidate_pool, pseudo_label_quality
from ilrl.recipes import print_result
from ilrl.rl.adversarial import ImitationSetup, train_adversarial_ppo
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
    """The method's classifier loss, the network the policy's reward reads, and the hook that
    fills each discriminator batch (RIL-Co's co-training halves; None for GAIL)."""
    if cfg.method == "gail":
        discriminator = build_discriminator(cfg.discriminator, setup.env)
        return DiscriminatorLoss(discriminator, loss=cfg.loss, **cfg.discriminator_loss), discriminator, None
    classifiers = [build_discriminator(cfg.discriminator, setup.env) for _ in range(2)]
    loss = RILCoLoss(*classifiers, loss=cfg.loss, **cfg.discriminator_loss, **cfg.rilco)
    batches = CoTrainingBatches(setup.expert, batch_size=cfg.discriminator_optim.batch_size,
                                candidate_ratio=cfg.co_training.candidate_ratio,
                                candidate_min_step=cfg.co_training.get("candidate_min_step", 0))

    def prepare(actor, pair):  # the expert [2, n] and candidates [2, 5n] groups from the two halves
        return batches.fill(pair)

    return loss, loss.reward_module(cfg.reward.combine), prepare


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    if cfg.method not in METHODS:
        raise ValueError(f"method must be one of {METHODS} (BC: the bc recipe on demos.path=<run_dir>/demos, "
                         f"as recipes/rilco/compare.py runs it), got {cfg.method!r}")
    run = Run(cfg, algo=f"rilco-{cfg.method}")
    # The noisy set is built once (deterministic given demos.seed, else the run's seed) and saved in
    # the run folder with its mix in metadata.json; the shared set-up then loads it by path.
    path = cfg.demos.path or save_demonstrations(build_noisy_demonstrations(cfg.env, cfg.demos, seed=cfg.seed),
                                                 run.dir / "demos")
    setup_cfg = cfg.copy()
    with open_dict(setup_cfg):
        setup_cfg.demos = {"path": str(path)}
    setup = ImitationSetup.from_config(setup_cfg)
    loss, reward_network, prepare = build_objective(cfg, setup)
    reference = reference_returns(cfg.env)  # normalized_return in eval/ and metrics (the noisy sets are the zoo's)

    demos = as_tensordict(setup.expert)
    picks = pick_settings(cfg, demos)

    def evaluation(policy) -> dict:
        return evaluate(policy, setup.eval_env, eval_episodes(cfg), **reference)

    def monitor() -> dict:  # the reward's view of the noisy set, logged beside the returns (eval/ curves)
        return demo_diagnostics(reward_network, demos, setup.demos.metadata, **picks)

    actor = train_adversarial_ppo(cfg, run, setup, loss=loss, reward_network=reward_network, prepare=prepare,
                                  evaluation=evaluation, monitor=monitor)
    noise = setup.demos.metadata.get("noise", {})
    return run.finish(
        {**evaluation(actor), **monitor()},
        n_demo_transitions=len(setup.demos), method=cfg.method, loss=cfg.loss, reward_form=cfg.reward.form,
        noise_rate=noise.get("noise_rate"), realised_noise_rate=noise.get("realised_noise_rate"),
    )


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
