"""Networks from a recipe's sub-configs: the mapping from a ``policy`` sub-config (YAML keys equal
:func:`~ilrl.modules.make_actor`'s keyword arguments, plus the Doors ``encoding``) and an env's specs
to an actor. The recipes' builders (:mod:`ilrl.builders`) and the expert zoo
(:func:`ilrl.experts.load_expert`) both build their actors here, so a zoo policy's ``policy.json``
rebuilds the very network it was trained as."""

from __future__ import annotations

from collections.abc import Mapping

import torch
from torch import nn
from torchrl.envs import EnvBase

from ilrl.envs.doors import DoorsEnv
from ilrl.envs.make import base_env
from ilrl.modules.actors import make_actor, make_deterministic_actor
from ilrl.modules.doors import make_doors_encoder


class SelectFeatures(nn.Module):
    """The observation's features at ``indices`` alone (``out_features`` of them): a network that
    reads only part of a flat observation. Why: InfoGAIL's posterior reading only the car's position
    (``posterior.features=[0,1]`` on highway-env's racetrack) pays for codes that drive in different
    places, not for codes told apart by a small lateral offset within the same lane.

    ``squash``: read tanh(squash · x) of each selected feature instead, which saturates away from
    0. On the racetrack, the posterior reading the squashed offset from the road's centre line sees
    which side of the road the car is on, and hardly where it is within its lane.

    Example:
        >>> SelectFeatures([0, 2])(torch.tensor([[1.0, 2.0, 3.0]])).tolist()
        [[1.0, 3.0]]
        >>> SelectFeatures([1], squash=100.0)(torch.tensor([[0.0, -0.5]])).tolist()
        [[-1.0]]
    """

    def __init__(self, indices, squash: float | None = None):
        super().__init__()
        indices = [int(i) for i in indices]
        if not indices or min(indices) < 0:
            raise ValueError(f"features must be a non-empty list of observation indices >= 0, got {indices}")
        if squash is not None and not squash > 0:
            raise ValueError(f"squash must be None or > 0, got {squash}")
        self.register_buffer("indices", torch.tensor(indices), persistent=False)
        self.out_features = len(indices)
        self.squash = None if squash is None else float(squash)

    def forward(self, observation: torch.Tensor) -> torch.Tensor:
        selected = observation.index_select(-1, self.indices)
        return selected if self.squash is None else torch.tanh(self.squash * selected)


def encoder_from_config(network: dict, env: EnvBase) -> nn.Module | None:
    """Pop ``encoding`` (``grid`` by default), ``radius`` (3), ``features`` and ``squash`` (null) from a
    network sub-config ``network`` (a dict, changed in place) and build the Doors observation encoder
    they name (:func:`~ilrl.modules.make_doors_encoder`); ``None`` for the raw observation. Elsewhere
    than on Doors only ``grid`` is accepted, and ``features`` (a list of observation indices) makes
    the network read only those, squashed by tanh(squash · x) with ``squash`` (:class:`SelectFeatures`).

    Example:
        >>> from ilrl.envs import make_env
        >>> network = {"hidden_sizes": [64], "encoding": "egocentric", "radius": 2}
        >>> encoder_from_config(network, make_env("doors")).out_features, network
        (27, {'hidden_sizes': [64]})
    """
    encoding = network.pop("encoding", "grid")
    radius = network.pop("radius", 3)
    features = network.pop("features", None)
    squash = network.pop("squash", None)
    if squash is not None and features is None:
        raise ValueError("squash applies to the selected features: set features too")
    if isinstance(base_env(env), DoorsEnv):
        if features is not None:
            raise ValueError("features is for flat observations; on Doors choose an encoding")
        return make_doors_encoder(encoding, **({"radius": radius} if encoding.startswith("egocentric") else {}))
    if encoding != "grid":
        raise ValueError(f"encoding={encoding!r} is for Doors envs only")
    if features is not None:
        width = observation_dim(env)
        if any(int(i) >= width for i in features):
            raise ValueError(f"features {list(features)} index past the observation's {width} features")
        return SelectFeatures(features, squash=squash)
    return None


def observation_dim(env: EnvBase) -> int:
    """The width of the env's flat ``observation``."""
    return env.observation_spec["observation"].shape[-1]


def actor_from_config(policy: Mapping, env: EnvBase, *, latent_dim: int = 0):
    """A stochastic actor (:func:`~ilrl.modules.make_actor`) for ``env`` from a ``policy`` sub-config:
    ``hidden_sizes``, ``activation``, ``distribution``, ``max_scale`` and, on Doors, ``encoding``
    (``grid``, ``egocentric`` or ``egocentric_position``) and ``radius``; ``latent_dim`` > 0 for
    π(a | s, c).

    Example:
        >>> from ilrl.envs import make_env
        >>> actor_from_config({"hidden_sizes": [64, 64], "activation": "tanh"}, make_env("doors")).distribution_name
        'categorical'
    """
    policy = dict(policy)
    encoder = encoder_from_config(policy, env)
    return make_actor(observation_dim(env), env.action_spec_unbatched, encoder=encoder, latent_dim=latent_dim,
                      **policy)


def deterministic_actor_from_config(policy: Mapping, env: EnvBase):
    """A deterministic (TD3) actor (:func:`~ilrl.modules.make_deterministic_actor`) for ``env`` from a
    ``policy`` sub-config (``hidden_sizes``, ``activation``)."""
    return make_deterministic_actor(observation_dim(env), env.action_spec_unbatched, **dict(policy))
