"""Builders that turn a recipe's sub-configs into ilrl/TorchRL objects, shared by all recipes
(DESIGN.md: a factory takes the sub-config it needs; YAML keys equal constructor kwargs)."""

from __future__ import annotations

from collections.abc import Mapping

import torch
from torchrl.data import TensorDictReplayBuffer
from torchrl.envs import EnvBase

from ilrl.data import ObservationNormalizer, load_demonstrations, subset_trajectories
from ilrl.envs import make_env
from ilrl.envs.doors import DoorsEnv
from ilrl.evaluation import base_env
from ilrl.modules import make_actor, make_doors_encoder


def build_demonstrations(env_id: str, demos: Mapping) -> TensorDictReplayBuffer:
    """``demos.path`` (a saved set) or, when null, the zoo expert's demonstrations for ``env_id``;
    then the first ``demos.n_trajectories`` trajectories and the first ``demos.n_transitions`` rows."""
    from ilrl.experts import expert_demonstrations

    demos = dict(demos)
    unknown = set(demos) - {"path", "n_trajectories", "n_transitions"}
    if unknown:
        raise ValueError(f"unknown demos option(s) {sorted(unknown)}: expected path, n_trajectories, n_transitions")
    if demos.get("path"):
        buffer = load_demonstrations(demos["path"])
    else:
        buffer = expert_demonstrations(env_id)
    return subset_trajectories(buffer, n_trajectories=demos.get("n_trajectories"), n_transitions=demos.get("n_transitions"))


def build_normalizer(demonstrations: TensorDictReplayBuffer, enabled: bool) -> ObservationNormalizer | None:
    """The one observation normalizer, fitted on the expert observations (or None)."""
    return ObservationNormalizer.fit(demonstrations[:]) if enabled else None


def build_env(env_id: str, *, num_envs: int = 1, seed: int | None = None, normalizer=None, **kwargs) -> EnvBase:
    return make_env(env_id, num_envs=num_envs, seed=seed, normalizer=normalizer, **kwargs)


def build_actor(policy: Mapping, env: EnvBase):
    """``policy``: ``hidden_sizes``, ``activation``, ``distribution`` and, on Doors, ``encoding``
    (``grid`` or ``egocentric``) and ``radius``."""
    policy = dict(policy)
    encoding = policy.pop("encoding", "grid")
    radius = policy.pop("radius", 3)
    encoder = None
    if isinstance(base_env(env), DoorsEnv):
        encoder = make_doors_encoder(encoding, **({"radius": radius} if encoding == "egocentric" else {}))
    elif encoding != "grid":
        raise ValueError(f"policy.encoding={encoding!r} is for Doors envs only")
    observation_dim = env.observation_spec["observation"].shape[-1]
    action_spec = env.action_spec_unbatched if hasattr(env, "action_spec_unbatched") else env.action_spec
    return make_actor(observation_dim, action_spec, encoder=encoder, **policy)


def build_optimizer(parameters, optim: Mapping) -> torch.optim.Optimizer:
    """``optim``: ``name`` (adam, adamw, sgd) plus the optimizer's kwargs (``lr``, ``weight_decay``...)."""
    optim = dict(optim)
    name = optim.pop("name", "adam")
    classes = {"adam": torch.optim.Adam, "adamw": torch.optim.AdamW, "sgd": torch.optim.SGD}
    if name not in classes:
        raise ValueError(f"optim.name must be one of {sorted(classes)}, got {name!r}")
    return classes[name](parameters, **optim)
