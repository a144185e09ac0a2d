"""The off-policy training loop shared by SAC, TD3 and the DAC recipes: collect, extend the replay
buffer, run the updates owed at the update-to-data ratio, evaluate periodically."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import torch
from tensordict import NestedKey, TensorDictBase
from torchrl.data import LazyTensorStorage, ReplayBuffer, TensorDictReplayBuffer

from ilrl.collectors.backends import batches, restart_episodes_at_checkpoints, sync_weights
from ilrl.data.rows import gather_rows
from ilrl.run import Run, UpdateBudget


def stored_sample(buffer: TensorDictReplayBuffer, batch_size: int | None = None,
                  keys: Sequence[NestedKey] | None = None) -> TensorDictBase:
    """``batch_size`` rows (default: the buffer's) drawn by the buffer's own sampler and read from
    its storage, without its transform: a batch that needs no sample-time reward (DAC's
    discriminator batch) or a buffer with none: DAC's discriminator batch then skips a reward it
    never reads (0.21 against 0.48 ms per sample, BENCHMARKS.md, DAC). It draws the same
    indices ``buffer.sample()`` would. ``keys``: only these entries of the rows
    (:func:`~ilrl.data.rows.gather_rows`).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
        >>> buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(4), batch_size=3)
        >>> _ = buffer.extend(TensorDict({"x": torch.arange(4.0)}, [4]))
        >>> stored_sample(buffer).shape
        torch.Size([3])
    """
    index, _ = buffer.sampler.sample(buffer.storage, buffer.batch_size if batch_size is None else batch_size)
    stored = getattr(buffer.storage, "_storage", None)
    if isinstance(stored, TensorDictBase) and isinstance(index, torch.Tensor):
        return gather_rows(stored, index, keys)  # the rows storage[index] returns, without its indexing cost
    rows = buffer.storage[index]
    return rows if keys is None else rows.select(*keys)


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
    preprocess: Callable | None = None,
    seed: int | None = None,
) -> None:
    """``update()`` samples and trains once (so a DAC recipe can also train its discriminator);
    the loop owns the update budget and checkpoints it with the run. ``on_evaluation(metrics)``
    runs after each periodic evaluation (the expert zoo keeps snapshots there); ``preprocess`` maps
    each collected (flattened) batch to the transitions stored (DAC's absorbing states).

    Exact resume with ``seed`` given: :func:`~ilrl.collectors.backends.restart_episodes_at_checkpoints`."""
    budget = UpdateBudget(utd_ratio)
    run.register(budget=budget)
    eval_period = max(1, eval_every // frames_per_batch)
    restart_episodes_at_checkpoints(run, collector, seed)  # its frame count: init_random_frames resumes too
    collected = batches(collector)
    stats: dict = {}
    for iteration in run.steps(math.ceil(total_frames / frames_per_batch)):
        batch = next(collected)
        transitions = batch.reshape(-1)
        buffer.extend(preprocess(transitions) if preprocess is not None else transitions)
        run.counters["env_steps"] += batch.numel()
        if run.counters["env_steps"] >= init_random_frames:
            for _ in range(budget.take(batch.numel())):
                stats = update()
                run.counters["updates"] += 1
        sync_weights(collector)
        if (iteration + 1) % eval_period == 0:
            evaluated = evaluation()
            if on_evaluation is not None:
                on_evaluation(evaluated)
            metrics = {"eval/return_mean": evaluated["return_mean"]}
            metrics.update({f"loss/{k}": v for k, v in stats.items() if k.startswith("loss")})
            run.log(metrics, run.counters["env_steps"])
    collector.shutdown()


def train_off_policy(cfg, run: Run, *, env, eval_env, actor, behaviour, updater) -> dict:
    """Wire and run an off-policy RL recipe from its config (``buffer_size``, ``batch_size``,
    ``frames_per_batch``, ``total_frames``, ``init_random_frames``, ``utd_ratio``, ``eval_every``,
    ``eval_episodes``, ``snapshots``): a replay buffer, a collector running ``behaviour`` (the actor,
    or the actor plus exploration noise), :func:`off_policy_loop`; returns the final metrics."""
    from ilrl.builders import build_collector
    from ilrl.evaluation import evaluate
    from ilrl.run import keep_snapshot

    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size)
    run.register(actor=actor, updater=updater, buffer=buffer)
    collector = build_collector(env, behaviour, frames_per_batch=cfg.frames_per_batch,
                                init_random_frames=cfg.init_random_frames, options=cfg.get("collector"), seed=cfg.seed)

    def evaluation() -> dict:  # the same start states every time (the eval env's seed)
        return evaluate(actor, eval_env, cfg.eval_episodes, seed=cfg.seed + 1000)

    off_policy_loop(run, collector=collector, buffer=buffer, update=lambda: updater.update(stored_sample(buffer)),
                    evaluation=evaluation, total_frames=cfg.total_frames,
                    frames_per_batch=cfg.frames_per_batch, init_random_frames=cfg.init_random_frames,
                    utd_ratio=cfg.utd_ratio, eval_every=cfg.eval_every,
                    on_evaluation=keep_snapshot(run, actor) if cfg.snapshots else None, seed=cfg.seed)
    return run.finish(evaluation())
