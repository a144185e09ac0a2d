"""Behavioural cloning (BC, and BC with entropy) from demonstrations. "Hands-On IL" is the blog
"Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal Imitation Learning", whose
Doors table the Doors defaults reproduce.

    for each update: a minibatch of demonstrations; minimise -log π(a | s) (- entropy_coef · H(π))

    python recipes/bc/bc.py                                   # Doors, 240 expert pairs (Hands-On IL's protocol)
    python recipes/bc/bc.py loss.entropy_coef=0.5             # BC with entropy (Hands-On IL's MaxEnt row)
    python recipes/bc/bc.py env=gym:Hopper-v5 demos.path=... normalize=true
    python recipes/bc/bc.py env=gym:Pendulum-v1 demos.noise_rate=0.4 normalize=true
"""

from __future__ import annotations

from functools import partial

import hydra
import torch
from omegaconf import DictConfig

from ilrl.builders import (
    build_actor,
    build_bc_loss,
    build_demonstrations,
    build_env,
    build_normalizer,
    build_optimizer,
    eval_episodes,
    register_env_state,
)
from ilrl.config import user_errors
from ilrl.data import save_demonstrations
from ilrl.data.replay import stored_sample
from ilrl.evaluation import evaluate_with_modes, normalized_return
from ilrl.experts import build_noisy_demonstrations, reference_returns
from ilrl.experts.noisy import NOISY_OPTIONS
from ilrl.fast.compiled import CompiledStep
from ilrl.fast.toolchain import BC_AUTO_MIN_UPDATES, resolve_compile
from ilrl.imitation import eval_curves
from ilrl.objectives.training import optimizer_step
from ilrl.recipes import print_result
from ilrl.run import Run


def bc_demonstrations(cfg: DictConfig, run: Run):
    """The clean set of ``demos.path`` / the zoo, or with ``demos.noise_rate`` set a noisy set
    (built once, saved in the run folder so a resumed run reloads it), then the subset."""
    demos = dict(cfg.demos)
    noisy = {k: demos.pop(k) for k in NOISY_OPTIONS if k in demos}
    if noisy.get("noise_rate") is not None:
        if demos.get("path"):
            raise ValueError("demos.path and demos.noise_rate exclude each other: a saved set is used as it is")
        folder = run.dir / "demos"
        if not (folder / "metadata.json").exists():
            save_demonstrations(build_noisy_demonstrations(cfg.env, noisy, seed=cfg.seed), folder)
        demos["path"] = str(folder)
    return build_demonstrations(cfg.env, demos)


def with_reference(metrics: dict, reference: dict) -> dict:
    """Fill in the expert-demonstration and random returns of ``reference`` (the zoo's
    :func:`~ilrl.experts.reference_returns`; ``{}`` for a ``demos.path`` of the user's), and so
    ``normalized_return``, on the zoo's non-Doors envs, where ``evaluate`` does not know them."""
    if metrics.get("normalized_return") is None and reference:
        expert, random = reference["expert_return"], reference["random_return"]
        metrics = {**metrics, "expert_return": expert, "random_return": random,
                   "imitation_gap": expert - metrics["return_mean"],
                   "normalized_return": normalized_return(metrics["return_mean"], expert, random)}
    return metrics


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="bc", axis="samples_seen")  # BC collects no env steps: its axis is the demonstrations read
    demos = bc_demonstrations(cfg, run)
    normalizer = build_normalizer(demos, cfg.normalize)
    eval_env = build_env(cfg.env, num_envs=cfg.eval_num_envs, seed=cfg.seed + 1, normalizer=normalizer)
    actor = build_actor(cfg.policy, eval_env)
    loss = build_bc_loss(cfg.loss, actor, eval_env)
    optimizer = build_optimizer(loss.parameters(), cfg.optim)
    run.register(actor=actor, optimizer=optimizer, **register_env_state(eval_env, normalizer))
    # compile (auto: where the C++ toolchain works, the optimizer is a plain Adam and the run is long
    # enough to repay the compilation): loss, gradient and Adam as one compiled function, the same
    # update up to rounding
    setting = cfg.get("compile", False)  # get: configs saved before the option
    use_compiled = resolve_compile(setting, "compile", CompiledStep.unsupported(actor, optimizer),
                                   repays=cfg.updates >= BC_AUTO_MIN_UPDATES)
    compiled = CompiledStep(actor, loss, optimizer) if use_compiled else None

    # the zoo's own demonstrations (clean or noisy) are normalised by its expert and random returns
    reference = {} if cfg.demos.path else reference_returns(cfg.env)

    def evaluation() -> dict:
        return with_reference(evaluate_with_modes(actor, eval_env, cfg.env, eval_episodes(cfg)), reference)

    for step in run.steps(cfg.updates):
        # The buffer's own indices without its per-sample bookkeeping, and only the fields the loss
        # reads (2 of a zoo set's 11: BENCHMARKS.md, BC).
        batch = stored_sample(demos, cfg.batch_size, keys=loss.in_keys)
        if normalizer is not None:
            batch = normalizer.apply_to(batch)
        stats = compiled(batch, step=step) if compiled is not None else optimizer_step(loss(batch), optimizer, step=step)
        run.counters["updates"] = step + 1
        run.counters["samples_seen"] = (step + 1) * cfg.batch_size
        if (step + 1) % 50 == 0:
            run.log({f"loss/{k}" if k.startswith("loss") else f"train/{k}": v for k, v in stats.items()}, step + 1)
        if (step + 1) % cfg.eval_every == 0:
            run.log(eval_curves(evaluation()), step + 1)
    run.record_video(actor, partial(build_env, cfg.env, seed=cfg.seed + 1, normalizer=normalizer))  # record_video=true
    noise = demos.metadata.get("noise", {})
    return run.finish(evaluation(), n_demo_transitions=len(demos),
                      noise_rate=noise.get("noise_rate"), realised_noise_rate=noise.get("realised_noise_rate"))


@hydra.main(config_path=".", config_name="config", version_base="1.3")
@user_errors
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
