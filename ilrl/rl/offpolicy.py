"""The off-policy training loop shared by SAC, TD3 and the DAC recipes: collect, extend the replay
buffer, run the updates owed at the update-to-data ratio, evaluate periodically."""

from __future__ import annotations

import math
from collections.abc import Callable

from torchrl.data import ReplayBuffer

from ilrl.run import Run, UpdateBudget


def off_policy_loop(
    run: Run,
    *,
    collector,
    buffer: ReplayBuffer,
    update: Callable[[], dict],
    evaluation: Callable[[], dict],
    total_frames: int,
    frames_per_batch: int,
    init_random_frames: int,
    utd_ratio: float,
    eval_every: int,
    on_evaluation: Callable[[dict], None] | None = None,
) -> None:
    """``update()`` samples and trains once (so a DAC recipe can also train its discriminator);
    the loop owns the update budget and checkpoints it with the run. ``on_evaluation(metrics)``
    runs after each periodic evaluation (the expert zoo keeps snapshots there)."""
    budget = UpdateBudget(utd_ratio)
    run.register(budget=budget)
    eval_period = max(1, eval_every // frames_per_batch)
    batches = iter(collector)
    stats: dict = {}
    for iteration in run.steps(math.ceil(total_frames / frames_per_batch)):
        batch = next(batches)
        buffer.extend(batch.reshape(-1))
        run.counters["env_steps"] += batch.numel()
        if run.counters["env_steps"] >= init_random_frames:
            for _ in range(budget.take(batch.numel())):
                stats = update()
                run.counters["updates"] += 1
        collector.update_policy_weights_()
        if (iteration + 1) % eval_period == 0:
            evaluated = evaluation()
            if on_evaluation is not None:
                on_evaluation(evaluated)
            metrics = {"eval/return_mean": evaluated["return_mean"]}
            metrics.update({f"loss/{k}": v for k, v in stats.items() if k.startswith("loss")})
            run.log(metrics, run.counters["env_steps"])
    collector.shutdown()
