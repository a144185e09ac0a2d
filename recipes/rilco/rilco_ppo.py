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

import hydra
import torch
from omegaconf import DictConfig, open_dict

from ilrl.builders import build_discriminator, eval_episodes
from ilrl.data import build_noisy_demonstrations, save_demonstrations
from ilrl.data.validate import as_tensordict
from ilrl.evaluation import evaluate
from ilrl.experts import reference_returns
from ilrl.modules.direct import module_output
from ilrl.objectives import DiscriminatorLoss, RILCoLoss
from ilrl.objectives.rilco import CoTrainingBatches
from ilrl.recipes import print_result
from ilrl.rl.adversarial import ImitationSetup, train_adversarial_ppo
from ilrl.run import Run

METHODS = ("rilco", "gail")


def expert_auc(network, demonstrations, metadata: dict) -> float | None:
    """How well the policy's logit ranks the expert transitions of the noisy demonstrations above
    the non-expert ones (ROC AUC; 0.5: not at all). Reads the mix's labels from the metadata,
    for this diagnostic only."""
    sources = (metadata.get("noise") or {}).get("episode_sources")
    if not sources:
        return None
    is_expert = torch.tensor(sources)[demonstrations["episode"]] == 0
    if is_expert.all() or not is_expert.any():
        return None
    with torch.no_grad():
        z = module_output(network, demonstrations).reshape(-1)
    ranks = z.argsort().argsort().double() + 1  # ties are measure-zero for float logits
    n_pos, n_neg = int(is_expert.sum()), int((~is_expert).sum())
    return float((ranks[is_expert].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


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
    if cfg.method == "gail":
        discriminator = build_discriminator(cfg.discriminator, setup.env)
        loss = DiscriminatorLoss(discriminator, loss=cfg.loss, **cfg.discriminator_loss)
        reward_network, prepare = discriminator, None
    else:
        classifiers = [build_discriminator(cfg.discriminator, setup.env) for _ in range(2)]
        loss = RILCoLoss(*classifiers, loss=cfg.loss, **cfg.discriminator_loss, **cfg.rilco)
        batches = CoTrainingBatches(setup.expert, batch_size=cfg.discriminator_optim.batch_size,
                                    candidate_ratio=cfg.co_training.candidate_ratio)
        reward_network = loss.reward_module(cfg.reward.combine)

        def prepare(actor, pair):  # the expert [2, n] and candidates [2, 5n] groups from the two halves
            return batches.fill(pair)

    reference = reference_returns(cfg.env)  # normalized_return in eval/ and metrics (the noisy sets are the zoo's)

    def evaluation(policy) -> dict:
        return evaluate(policy, setup.eval_env, eval_episodes(cfg), **reference)

    actor = train_adversarial_ppo(cfg, run, setup, loss=loss, reward_network=reward_network, prepare=prepare,
                                  evaluation=evaluation)
    noise = setup.demos.metadata.get("noise", {})
    return run.finish(
        evaluation(actor),
        n_demo_transitions=len(setup.demos), method=cfg.method, loss=cfg.loss, reward_form=cfg.reward.form,
        noise_rate=noise.get("noise_rate"), realised_noise_rate=noise.get("realised_noise_rate"),
        demo_expert_auc=expert_auc(reward_network, as_tensordict(setup.expert), setup.demos.metadata),
    )


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
