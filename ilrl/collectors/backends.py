"""Where collection runs: TorchRL's single-process ``Collector`` (``direct``), its multi-process
collectors (``process``) or Ray actors (``ray``), chosen by a recipe's ``collector`` config, and
the weight sync that keeps workers' reward networks current.

Rewards on the learner or on the workers. An adversarial recipe's reward
(:class:`~ilrl.rewards.DiscriminatorReward`, InfoGAIL's
:class:`~ilrl.rewards.MutualInformationBonus`) can be computed where the batch is trained on (the
learner rewrites every batch's rewards after its discriminator update anyway: only the policy
travels to the workers) or where it is collected (each worker's env carries the reward
transforms). In the second case the reward networks ride along with the policy: the collector's
policy is a :class:`PolicyWithRewards`, the actor plus the reward networks as submodules, so
TorchRL's one policy weight sync (``RayWeightSyncScheme`` on Ray, shared memory on processes)
carries all of them on every update, and :class:`RewardSyncCollector` points each worker's reward
transforms at the copies it receives. (One scheme, not one per network: TorchRL 0.14.1's Ray
receiver cannot address a model id with a ``"."`` in it, such as ``env.transform[0]``.)
"""

from __future__ import annotations

import copy
import inspect
import os
from collections.abc import Iterator, Mapping

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from torchrl.collectors import Collector
from torchrl.envs import EnvBase, TransformedEnv

from ilrl.fast.direct import DirectSampler
from ilrl.rewards.transforms import SharedNetworkTransform

BACKENDS = ("direct", "process", "ray")
REWARDS_ON = ("learner", "workers")
# RayCollector treats total_frames=-1 as "stop at once"; an endless run asks for this many.
ENDLESS = 2**62


def reward_transforms(env: EnvBase) -> list[SharedNetworkTransform]:
    """The env's transforms that read a network trained elsewhere, in transform order."""
    if not isinstance(env, TransformedEnv):
        return []
    return [t for t in env.transform if isinstance(t, SharedNetworkTransform)]


class PolicyWithRewards(TensorDictModuleBase):
    """Acts as ``policy``; also holds ``reward_models`` (the env's reward networks) as submodules,
    so that whatever syncs the policy's weights to a worker syncs theirs too."""

    def __init__(self, policy: TensorDictModuleBase, reward_models: list[torch.nn.Module]):
        super().__init__()
        self.policy = policy
        self.reward_models = torch.nn.ModuleList(reward_models)
        self.in_keys, self.out_keys = list(policy.in_keys), list(policy.out_keys)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        return self.policy(tensordict)


class RewardSyncCollector(Collector):
    """A worker's ``Collector``: when its policy is a :class:`PolicyWithRewards`, the env's reward
    transforms read the networks the policy carries (the ones weight updates reach)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        carried = getattr(self.policy, "reward_models", None)
        if carried is not None:
            transforms = reward_transforms(self.env)
            if len(transforms) != len(carried):
                raise RuntimeError(f"the worker's env has {len(transforms)} reward transforms, the policy carries "
                                   f"{len(carried)} networks")
            for transform, network in zip(transforms, carried):
                transform.share(network)


class ReseededEnv:
    """A picklable env factory: a copy of ``env`` (with its transforms) seeded ``seed``, so every
    worker steps its own random stream."""

    def __init__(self, env: EnvBase, seed: int | None):
        self.env, self.seed = env, seed

    def __call__(self) -> EnvBase:
        env = copy.deepcopy(self.env)
        if self.seed is not None:
            env.set_seed(self.seed)
        return env


def collector_options(options: Mapping | None) -> dict:
    """A recipe's ``collector`` config with defaults filled in and checked."""
    defaults = {"backend": "direct", "num_workers": 2, "sync": True, "cpus_per_worker": 1, "gpus_per_worker": 0,
                "memory_per_worker_gb": 2, "rewards_on": "learner", "ray_address": None}
    unknown = sorted(set(options or {}) - set(defaults))
    if unknown:
        raise ValueError(f"unknown collector option(s) {unknown}; known: {sorted(defaults)}")
    options = {**defaults, **dict(options or {})}
    if options["backend"] not in BACKENDS:
        raise ValueError(f"collector.backend must be one of {BACKENDS}, got {options['backend']!r}")
    if options["rewards_on"] not in REWARDS_ON:
        raise ValueError(f"collector.rewards_on must be one of {REWARDS_ON}, got {options['rewards_on']!r}")
    if int(options["num_workers"]) < 1:
        raise ValueError(f"collector.num_workers must be at least 1, got {options['num_workers']}")
    return options


def build_collector(env: EnvBase, policy, *, frames_per_batch: int, total_frames: int = -1,
                    options: Mapping | None = None, seed: int | None = None, direct_sampler: bool = True,
                    **kwargs):
    """A TorchRL collector over ``env`` by ``options`` (a recipe's ``collector`` config):

    * ``backend``: ``direct`` (TorchRL's single-process ``Collector``, the default), ``process``
      (``Collector(num_collectors=...)``: worker processes, a ``MultiSyncCollector`` with ``sync``)
      or ``ray`` (``Collector(backend="ray")``: Ray actors; a local Ray binds 127.0.0.1, and no GPU
      is requested unless ``gpus_per_worker`` says so; ``ray_address`` joins a running cluster);
    * ``num_workers``, ``cpus_per_worker``, ``gpus_per_worker``, ``memory_per_worker_gb``;
    * ``sync``: each batch holds every worker's data (``true``, the default) or is the first
      worker's that is ready.

    ``frames_per_batch`` counts env steps per yielded batch, over all workers; worker ``i`` steps a
    copy of ``env`` (its transforms, ``num_envs`` simulators) seeded ``seed + 1000 * (i + 1)``.
    The env's reward transforms (:func:`reward_transforms`) get their networks' weights with the
    policy's on every :func:`sync_weights`. Iterate with :func:`batches`.

    ``direct_sampler``: a ``make_actor`` policy is collected through
    :class:`~ilrl.fast.direct.DirectSampler` (the same draws, without the actor's per-step
    dispatch); ``False`` collects with the policy as given.
    """
    options = collector_options(options)
    width = env.batch_size[0] if env.batch_size else 1
    backend = options["backend"]
    workers = 1 if backend == "direct" else int(options["num_workers"])
    if frames_per_batch % (width * workers):
        raise ValueError(f"frames_per_batch={frames_per_batch} must be a multiple of num_envs={width}"
                         + (f" x collector.num_workers={workers}" if workers > 1 else ""))
    # TorchRL 0.16's default, set now (0.15 warns without it): the env already holds every transform
    # the policy needs, none is moved from the policy onto it.
    kwargs.setdefault("auto_register_policy_transforms", False)
    if direct_sampler and policy is not None:
        policy = DirectSampler.wrap(policy)
    if backend == "direct":
        # ("collector", "traj_ids") is read by nothing in ilrl (episodes end at the done flags) and
        # costs a measurable share of each collected step (BENCHMARKS.md).
        return Collector(env, policy, frames_per_batch=frames_per_batch, total_frames=total_frames,
                         **{"track_traj_ids": False, **kwargs})
    networks = [transform.shared_network for transform in reward_transforms(env)]
    carried = PolicyWithRewards(policy, networks) if networks else policy
    factories = [ReseededEnv(env, None if seed is None else seed + 1000 * (i + 1)) for i in range(workers)]
    common = dict(num_collectors=workers, sync=bool(options["sync"]), frames_per_batch=frames_per_batch)
    if backend == "process":
        collector = Collector(factories, carried, total_frames=total_frames, **common,
                              backend_options={"collector_class": RewardSyncCollector},
                              **{**atomic_weight_sync(), **kwargs})
    else:
        if options["ray_address"] is None:
            _local_ray_on_loopback()
        collector = Collector(
            factories, carried, backend="ray", total_frames=ENDLESS if total_frames < 0 else total_frames, **common,
            backend_options={
                "ray_init_config": {"address": options["ray_address"], "include_dashboard": False,
                                    "log_to_driver": False},
                "remote_configs": {"num_cpus": options["cpus_per_worker"], "num_gpus": options["gpus_per_worker"],
                                   "memory": int(float(options["memory_per_worker_gb"]) * 1024**3)},
                "collector_class": RewardSyncCollector, "collector_kwargs": kwargs})
    collector.synced_policy = carried
    sync_weights(collector)  # the workers start from the learner's weights
    return collector


def atomic_weight_sync() -> dict:
    """The process backend's weight sync: TorchRL's shared-memory scheme with ``atomic=True`` (each
    worker keeps a private copy and takes new weights only at :func:`sync_weights`, between two
    policy calls), which is TorchRL 0.16's default and what ilrl's loops need: they call
    :func:`sync_weights` after each update, and a worker never acts on half-updated weights.
    Passed explicitly on TorchRL 0.15 (which warns when it is left out); TorchRL 0.14 has no such
    option (``{}``: its workers read the learner's weights in place).

    Example:
        >>> sorted(atomic_weight_sync()) in ([], ["weight_sync_schemes"])
        True
    """
    from torchrl.weight_update import SharedMemWeightSyncScheme

    if "atomic" not in inspect.signature(SharedMemWeightSyncScheme).parameters:
        return {}
    return {"weight_sync_schemes": {"policy": SharedMemWeightSyncScheme(atomic=True)}}


def _local_ray_on_loopback() -> None:
    """Make a Ray started here bind 127.0.0.1, so that it opens no port beyond this machine. On
    Linux Ray turns a loopback ``_node_ip_address`` into the machine's routable address unless its
    cluster mode is off (``RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0``, read when ray is imported: torchrl has imported it
    by now, so the flag is also set on the imported constants; the env var reaches Ray's own
    processes)."""
    import ray
    from ray._private import ray_constants

    if ray.is_initialized():
        return
    os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"
    ray_constants.ENABLE_RAY_CLUSTER = False


def restart_episodes_at_checkpoints(run, collector, seed: int | None) -> None:
    """Exact resume of a collecting loop: a checkpoint cannot hold a simulator's in-flight
    episode, so with ``seed`` given (and the single-process collector) every periodic checkpoint
    of ``run`` restarts the episodes, the env seeded ``seed + step``, and a resumed run restarts
    them at its start step the same way. A run resumed from a periodic checkpoint (after a kill or
    a crash) then ends where an uninterrupted run does; one resumed from a Ctrl-C checkpoint
    restarts its in-flight episodes there. Also checkpoints the collector (its frame count).
    Multi-process and Ray collectors resume, but not to the same result."""
    if seed is None or not isinstance(collector, Collector):
        return

    def restart(step: int) -> None:
        collector.env.set_seed(seed + step)
        collector.reset()

    run.register(collector=collector)
    run.at_checkpoint.append(restart)


def sync_weights(collector) -> None:
    """Send the learner's policy weights (with the reward networks a :class:`PolicyWithRewards`
    carries) to the collector's workers; on the direct backend the collector runs the learner's
    own modules and nothing travels."""
    synced = getattr(collector, "synced_policy", None)
    if synced is None:
        collector.update_policy_weights_()
    else:
        collector.update_policy_weights_(TensorDict.from_module(synced))


def batches(collector) -> Iterator[TensorDictBase]:
    """The collector's batches as [envs, time]: a synchronous multi-worker batch [workers, envs,
    time] is flattened over its workers (every loop here reads time as the last dim)."""
    for batch in collector:
        yield batch.reshape(-1, batch.shape[-1]) if batch.ndim > 2 else batch
