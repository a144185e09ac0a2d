"""What the classifiers of finished ``rilco_ppo`` runs learned about their noisy demonstrations:
for each classifier (RIL-Co's two, GAIL's one) and for the policy's reward network, how well it
ranks the set's expert transitions above the non-expert ones, what it scores each group, and how
pure the pseudo-labels it would pick are. The true sources come from the set's ``metadata.json``;
the learner never reads them.

    python experiments/rilco/diagnose.py runs/rilco_walker_nowarm/runs/gym_Walker2d-v5/rilco_*/noise0.4/seed*
    python experiments/rilco/diagnose.py <run dirs> --csv diagnose.csv --curves <folder>

Each run is rebuilt from its ``config.yaml`` (the set, the normaliser fitted on it, the networks)
and its classifiers are loaded from its latest checkpoint. Columns, per network:

- ``auc``: ROC AUC of its logit, expert above non-expert (0.5: no ranking);
- ``z_expert``, ``z_nonexpert``: its mean logit on each group;
- ``below0``: the fraction of the set it scores below the pseudo-label threshold (the true non-expert
  fraction is ``noise``), ``precision`` and ``recall`` of those as non-expert labels;
- ``picks``, ``pick_precision``: the pseudo-labels it would hand the other classifier in one step
  (at most ``pseudo_label_size`` of ``candidate_ratio x batch_size`` candidates, the lowest below the
  threshold) and the fraction of them that are non-expert, over 200 random candidate draws;
- ``early_expert``: the fraction of the set's expert transitions in the first ``--early-steps`` (50)
  steps of their episode, and ``early_expert_picks``: the same fraction among the expert transitions
  picked. Far above ``early_expert``, the impure picks crowd at the episodes' starts.

- ``expert_margin``: λ·``pick_precision`` − ``noise`` (λ = ``rilco.mixture``; 0 for GAIL). Were the policy
  the expert, the classifiers' negatives ρ_π^λ would hold the expert share 1 − λ·q for picks of
  precision q, against 1 − noise in the noisy set; the symmetric-loss lemma of "Robust Imitation
  Learning from Noisy Demonstrations" (Tangkaratt et al.) ranks the expert above the non-expert only
  while the noisy set holds more of it, that is while this margin is > 0. At noise 0.4 and λ = ½ that asks for picks more than 80% pure.

``--separability`` adds ``oracle_auc`` (the same for every network of a run): the held-out ROC AUC
of a classifier of the run's own architecture trained with the TRUE labels on a random half of
the set (logistic loss, Adam 1e-3, batches of 256 per group, ``--oracle-steps`` 2000 steps). It
says how separable the set's expert and non-expert transitions are at all, the ceiling the
co-trained classifiers' ``auc`` is read against.

``--curves FOLDER`` also draws, one line per run and a mean per method, the runs' evaluation curves
of the normalised return and of the same two measures during training (``eval/demo_expert_auc``,
``eval/demo_pick_precision``: the reward network's, logged by every ``rilco_ppo`` evaluation).
"""

from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

import torch
from omegaconf import OmegaConf, open_dict
from tensordict import TensorDict
from torchrl.checkpoint import Checkpoint, CheckpointRotation

from ilrl.builders import build_discriminator
from ilrl.data import source_of_transitions
from ilrl.data.rows import gather_rows
from ilrl.data.validate import as_tensordict
from ilrl.evaluation import ranking_auc
from ilrl.fast.direct import module_output
from ilrl.imitation.adversarial import ImitationSetup
from ilrl.objectives import DiscriminatorLoss
from ilrl.objectives.rilco import pseudo_label_quality
from ilrl.recipes import available_recipes, load_script
from ilrl.sweep import plot_curves

DRAWS = 200
CURVES = ("eval/normalized_return", "eval/demo_expert_auc", "eval/demo_pick_precision")
EARLY_STEPS = 50
ORACLE_STEPS = 2000
ORACLE_BATCH = 256
FIELDS = ["run", "method", "loss", "noise", "seed", "network", "auc", "z_expert", "z_nonexpert", "below0", "precision",
          "recall", "picks", "pick_precision", "early_expert", "early_expert_picks", "expert_margin", "oracle_auc"]


def _recipe():
    return load_script(available_recipes()["rilco_ppo"], "rilco_ppo_recipe")


def load_run(run_dir: Path):
    """The run's config, its set-up (noisy set, normaliser, envs), its classifier loss with the
    latest checkpoint's weights, its reward network and its pseudo-label settings."""
    cfg = OmegaConf.load(run_dir / "config.yaml")
    if cfg.get("method") not in ("rilco", "gail"):
        raise ValueError(f"{run_dir} is not a rilco_ppo run (method={cfg.get('method')!r})")
    latest = CheckpointRotation(run_dir / "checkpoints", keep_last=1).latest()  # read only: nothing is pruned
    if latest is None:
        raise FileNotFoundError(f"no checkpoint in {run_dir / 'checkpoints'}")
    setup_cfg = cfg.copy()
    with open_dict(setup_cfg):
        setup_cfg.demos = {"path": str(cfg.demos.path or run_dir / "demos")}
        setup_cfg.num_envs = setup_cfg.eval_num_envs = 1  # the envs only give the networks their specs
    setup = ImitationSetup.from_config(setup_cfg)
    recipe = _recipe()
    loss, reward_network, _ = recipe.build_objective(cfg, setup)
    Checkpoint(discriminator=loss).load(latest)
    return cfg, setup, loss, reward_network, recipe.pick_settings(cfg, as_tensordict(setup.expert))


def oracle_auc(cfg, setup, demos, nonexpert: torch.Tensor, *, steps: int = ORACLE_STEPS, seed: int = 0) -> float:
    """Held-out ROC AUC (expert above non-expert) of a fresh classifier of the run's architecture
    trained ``steps`` steps with the true labels on a random half of ``demos``: GAIL's logistic
    discriminator loss with the expert half as ``expert`` and the non-expert half as ``policy``."""
    generator = torch.Generator().manual_seed(seed)
    torch.manual_seed(seed)  # the fresh network's initial weights
    loss = DiscriminatorLoss(build_discriminator(cfg.discriminator, setup.env), loss="logistic")
    optim = torch.optim.Adam(loss.parameters(), lr=1e-3)
    order = torch.randperm(nonexpert.numel(), generator=generator)
    train, held = order[: order.numel() // 2], order[order.numel() // 2 :]
    groups = {"expert": train[~nonexpert[train]], "policy": train[nonexpert[train]]}
    for _ in range(steps):
        batch = {name: gather_rows(demos, rows[torch.randint(rows.numel(), (ORACLE_BATCH,), generator=generator)])
                 for name, rows in groups.items()}
        optim.zero_grad()
        loss(TensorDict(batch, []))["loss_discriminator"].backward()
        optim.step()
    with torch.no_grad():
        z = module_output(loss.discriminator, gather_rows(demos, held)).reshape(-1)
    return ranking_auc(z, ~nonexpert[held])


def diagnose(run_dir: str | Path, *, draws: int = DRAWS, seed: int = 0, early_steps: int = EARLY_STEPS,
             separability: bool = False, oracle_steps: int = ORACLE_STEPS) -> list[dict]:
    """One row per network of the run (``classifier1``, ``classifier2`` and ``reward`` for RIL-Co,
    ``discriminator`` for GAIL); ``separability`` also trains the true-label classifier of
    :func:`oracle_auc` (else ``oracle_auc`` is None)."""
    run_dir = Path(run_dir)
    cfg, setup, loss, reward_network, picks = load_run(run_dir)
    demos = as_tensordict(setup.expert)
    sources = source_of_transitions(demos, setup.demos.metadata)
    if sources is None:
        raise ValueError(f"{run_dir}: its demonstrations record no mix (metadata noise.episode_sources)")
    nonexpert = sources > 0
    early = demos["step_count"].reshape(-1) < early_steps  # the transition's state's step in its episode
    early_expert = float(early[~nonexpert].float().mean())
    oracle = oracle_auc(cfg, setup, demos, nonexpert, steps=oracle_steps, seed=seed) if separability else None
    noise, mixture = float(nonexpert.float().mean()), cfg.rilco.mixture if cfg.method == "rilco" else 0.0
    if cfg.method == "rilco":
        networks = {"classifier1": loss.classifiers[0], "classifier2": loss.classifiers[1], "reward": reward_network}
    else:
        networks = {"discriminator": reward_network}
    rows = []
    for name, network in networks.items():
        with torch.no_grad():
            z = module_output(network, demos).reshape(-1)
        quality = pseudo_label_quality(z, nonexpert, **picks, draws=draws, generator=torch.Generator().manual_seed(seed),
                                       expert_group=early)
        rows.append({
            "run": str(run_dir), "method": cfg.method, "loss": cfg.loss, "noise": noise,
            "seed": cfg.seed, "network": name, "auc": ranking_auc(z, ~nonexpert),
            "z_expert": float(z[~nonexpert].mean()), "z_nonexpert": float(z[nonexpert].mean()),
            "below0": quality["labelled_nonexpert"], "precision": quality["threshold_precision"],
            "recall": quality["threshold_recall"], "picks": quality["picks"],
            "pick_precision": quality["pick_precision"], "early_expert": early_expert,
            "early_expert_picks": quality["expert_picks_in_group"], "oracle_auc": oracle,
            "expert_margin": mixture * quality["pick_precision"] - noise,
        })
    return rows


def method_label(cfg) -> str:
    """A run's method as compare.py names it, with a reward form that is not the default."""
    label = f"{'RIL-Co' if cfg.method == 'rilco' else 'GAIL'} ({'AP' if cfg.loss == 'ap' else cfg.loss})"
    return label + (f", reward {cfg.reward.form}" if cfg.reward.form != "gail" else "")


def draw_curves(run_dirs: list[Path], folder: Path) -> list[Path]:
    """One figure per entry of ``CURVES`` in ``folder`` (the runs that logged it), runs grouped
    by method; x in env steps."""
    drawn = []
    for metric in CURVES:
        groups: dict[str, list[Path]] = {}
        for run in run_dirs:
            if (run / "logs" / "scalars" / f"{metric}.csv").exists():
                groups.setdefault(method_label(OmegaConf.load(run / "config.yaml")), []).append(run)
        if groups:
            drawn.append(plot_curves(groups, folder / f"{metric.split('/')[-1]}.png", metric=metric))
    return drawn


def table(rows: list[dict]) -> str:
    """A markdown table of the rows, numbers to 3 decimals."""
    lines = ["| " + " | ".join(FIELDS) + " |", "|" + "---|" * len(FIELDS)]
    for row in rows:
        lines.append("| " + " | ".join(f"{row[k]:.3f}" if isinstance(row[k], float) else str(row[k])
                                       for k in FIELDS) + " |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", type=Path, help="rilco_ppo run folders (with config.yaml and checkpoints/)")
    parser.add_argument("--csv", type=Path, help="also write the rows here")
    parser.add_argument("--draws", type=int, default=DRAWS, help="random candidate draws per network")
    parser.add_argument("--curves", type=Path, help="also draw the runs' diagnostic curves into this folder")
    parser.add_argument("--early-steps", type=int, default=EARLY_STEPS,
                        help="the episode's first steps counted in early_expert and early_expert_picks")
    parser.add_argument("--separability", action="store_true",
                        help="also train a true-label classifier per run and report its held-out oracle_auc")
    parser.add_argument("--oracle-steps", type=int, default=ORACLE_STEPS, help="training steps of that classifier")
    args = parser.parse_args(argv)
    torch.set_num_threads(1)
    rows = [row for run in args.runs for row in diagnose(run, draws=args.draws, early_steps=args.early_steps,
                                                         separability=args.separability,
                                                         oracle_steps=args.oracle_steps)]
    print(table(rows))
    if args.csv:
        args.csv.parent.mkdir(parents=True, exist_ok=True)
        with open(args.csv, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=FIELDS)
            writer.writeheader()
            writer.writerows(rows)
    if args.curves:
        for path in draw_curves(args.runs, args.curves):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
