"""Builders that turn a recipe's sub-configs into ilrl/TorchRL objects, shared by all recipes
(a factory takes the sub-config it needs; YAML keys equal constructor kwargs)."""

from __future__ import annotations

from collections.abc import Mapping

import torch
from torchrl.data import TensorDictReplayBuffer
from torchrl.envs import EnvBase

from ilrl.collectors.backends import build_collector  # noqa: F401  (the recipes' collector builder)
from ilrl.data import ObservationNormalizer, load_demonstrations, subset_trajectories
from ilrl.data.validate import DemonstrationError, validate_demonstrations
from ilrl.envs import make_env
from ilrl.envs.doors import LOW_DATA_TRANSITIONS
from ilrl.envs.make import base_env
from ilrl.modules import make_q_values, make_state_action_value, make_value
from ilrl.modules.from_config import (
    actor_from_config,
    deterministic_actor_from_config,
    encoder_from_config,
    observation_dim,
)


def build_demonstrations(env_id: str, demos: Mapping) -> TensorDictReplayBuffer:
    """``demos.path`` or, when null, the zoo expert's demonstrations for ``env_id``; then the first
    ``demos.n_trajectories`` trajectories and the first ``demos.n_transitions`` rows.

    ``demos.n_transitions="auto"`` keeps the first
    :data:`~ilrl.envs.doors.LOW_DATA_TRANSITIONS` (240) rows of Doors' zoo set, the low-data protocol
    of the "Hands-On Imitation Learning" blog, and every row of any other env's set or of a
    ``demos.path``; null keeps every row.

    ``demos.path`` is an ilrl set (a folder saved by :func:`~ilrl.data.save_demonstrations`), an
    HDF5 file with D4RL keys (``.h5``/``.hdf5``), ``minari:<dataset-id>`` (a dataset under
    Minari's ``MINARI_DATASETS_PATH``) or a local Minari dataset folder
    (:func:`~ilrl.data.load_demonstrations`). float64 data is cast by the cast policy of
    :mod:`ilrl.data.validate`; ``demos.float64_to_float32=true`` also casts values beyond
    float32's range.

    Before anything trains, the set is checked against ``env_id``'s env (one copy, built and
    closed here): a set recorded on another env (its ``metadata.json`` ``env_name``), observations
    of another shape or dtype, actions of another shape or dtype, discrete actions outside the
    env's range and continuous actions outside its bounds (beyond the tolerance of
    :mod:`ilrl.data.validate`) raise a :class:`~ilrl.data.DemonstrationError` naming the set, the
    field, the first transition that breaks it and what the env expects.
    """
    from ilrl.experts import expert_demonstrations

    demos = dict(demos)
    known = ("path", "n_trajectories", "n_transitions", "float64_to_float32")
    unknown = set(demos) - set(known)
    if unknown:
        raise ValueError(f"unknown demos option(s) {sorted(unknown)}: expected {', '.join(known)}")
    env = make_env(env_id)
    try:
        if demos.get("path"):
            buffer = load_demonstrations(demos["path"], env=env, env_id=env_id,
                                         float64_to_float32=bool(demos.get("float64_to_float32")))
        else:
            buffer = expert_demonstrations(env_id, demos.get("n_trajectories"))
            try:
                validate_demonstrations(buffer, env)
            except DemonstrationError as error:
                raise DemonstrationError(f"the zoo's demonstrations for {env_id}: {error}") from None
    finally:
        env.close()
    n_transitions = demos.get("n_transitions")
    if n_transitions == "auto":
        n_transitions = LOW_DATA_TRANSITIONS if env_id == "doors" and not demos.get("path") else None
    return subset_trajectories(buffer, n_trajectories=demos.get("n_trajectories"), n_transitions=n_transitions)


def build_normalizer(demonstrations: TensorDictReplayBuffer, enabled: bool) -> ObservationNormalizer | None:
    """The one observation normalizer, fitted on the expert observations (or None)."""
    return ObservationNormalizer.fit(demonstrations[:]) if enabled else None


def build_env(env_id: str, *, num_envs: int = 1, seed: int | None = None, normalizer=None, **kwargs) -> EnvBase:
    return make_env(env_id, num_envs=num_envs, seed=seed, normalizer=normalizer, **kwargs)


def build_actor(policy: Mapping, env: EnvBase, *, latent_dim: int = 0):
    """``policy``: ``hidden_sizes``, ``activation``, ``distribution`` and, on Doors, ``encoding``
    (``grid``, ``egocentric`` or ``egocentric_position``) and ``radius``; ``latent_dim`` > 0 for
    π(a | s, c) (:func:`ilrl.modules.actor_from_config`, which the expert zoo uses too)."""
    return actor_from_config(policy, env, latent_dim=latent_dim)


def build_deterministic_actor(policy: Mapping, env: EnvBase):
    """A deterministic (TD3) actor from a ``policy`` sub-config (``hidden_sizes``, ``activation``;
    :func:`ilrl.modules.deterministic_actor_from_config`)."""
    return deterministic_actor_from_config(policy, env)


def build_value(critic: Mapping, env: EnvBase, *, latent_dim: int = 0):
    """V(s) (V(s, c) with ``latent_dim``) from a ``critic`` sub-config (``hidden_sizes``,
    ``activation``, ``encoding``)."""
    critic = dict(critic)
    encoder = encoder_from_config(critic, env)
    return make_value(observation_dim(env), encoder=encoder, latent_dim=latent_dim, **critic)


def build_q_values(critic: Mapping, env: EnvBase):
    """Q(s, ·) for a discrete-action env from a ``critic`` sub-config."""
    critic = dict(critic)
    encoder = encoder_from_config(critic, env)
    return make_q_values(observation_dim(env), env.action_spec_unbatched.space.n, encoder=encoder, **critic)


def build_state_action_value(critic: Mapping, env: EnvBase, *, absorbing: bool = False):
    """Q(s, a) for a continuous-action env from a ``critic`` sub-config (``absorbing``: the
    observations end with DAC's absorbing indicator, see ``make_state_action_value``)."""
    return make_state_action_value(observation_dim(env), env.action_spec_unbatched.shape[-1], absorbing=absorbing,
                                   **dict(critic))


def build_discriminator(discriminator: Mapping, env: EnvBase):
    """A discriminator (``ilrl.modules.make_discriminator``) from a ``discriminator`` sub-config:
    ``input`` (state, state_action, state_next, state_action_next), ``hidden_sizes``, ``activation``
    and, on Doors, ``encoding``."""
    from ilrl.modules.discriminators import make_discriminator

    discriminator = dict(discriminator)
    encoder = encoder_from_config(discriminator, env)
    return make_discriminator(observation_dim(env), env.action_spec_unbatched, encoder=encoder, **discriminator)


def build_posterior(posterior: Mapping, env: EnvBase, latent_dim: int, kind: str = "categorical"):
    """InfoGAIL's Q(c | s, a) (``ilrl.modules.make_posterior``) from a ``posterior`` sub-config
    shaped like the discriminator's (``input``, ``hidden_sizes``, ``activation``, ``encoding``)."""
    from ilrl.modules.posteriors import make_posterior

    posterior = dict(posterior)
    encoder = encoder_from_config(posterior, env)
    return make_posterior(observation_dim(env), env.action_spec_unbatched, latent_dim, kind=kind, encoder=encoder,
                          **posterior)


def build_airl_loss(airl: Mapping, loss: Mapping, env: EnvBase, *, gamma: float):
    """AIRL's g and h networks (``airl`` sub-config: ``state_only``, ``reward_hidden_sizes``,
    ``shaping_hidden_sizes``, ``activation``, ``encoding``) and their ``AIRLLoss``."""
    from ilrl.modules.discriminators import make_airl_reward_net, make_airl_shaping_net
    from ilrl.objectives import AIRLLoss

    airl = dict(airl)
    encoding = {"encoding": airl.pop("encoding", "grid"), "radius": airl.pop("radius", 3)}
    g = make_airl_reward_net(observation_dim(env), env.action_spec_unbatched, state_only=airl["state_only"],
                             hidden_sizes=airl["reward_hidden_sizes"], activation=airl["activation"],
                             encoder=encoder_from_config(dict(encoding), env))
    h = make_airl_shaping_net(observation_dim(env), hidden_sizes=airl["shaping_hidden_sizes"],
                              activation=airl["activation"], encoder=encoder_from_config(dict(encoding), env))
    return AIRLLoss(g, h, gamma=gamma, state_only=airl["state_only"], **dict(loss))


def build_learned_reward(run_dir, env: EnvBase, part: str = "g"):
    """AIRL's learned reward from a finished ``airl_ppo`` run folder (its ``config.yaml`` and
    ``airl_reward.pt``), as a module writing ``logits`` = g(s, a) (or g(s)) for ``part="g"``,
    or the shaped f(s, a, s') for ``part="f"``: the reward transfer of Fu et al. (2018), for a
    ``DiscriminatorReward(module, reward="airl")`` on a fresh learner's env."""
    from pathlib import Path

    from omegaconf import OmegaConf

    run_dir = Path(run_dir)
    for name in ("config.yaml", "airl_reward.pt"):
        if not (run_dir / name).exists():
            raise FileNotFoundError(f"reward transfer needs {run_dir / name}: an airl_ppo run folder")
    source = OmegaConf.load(run_dir / "config.yaml")
    airl = build_airl_loss(source.airl, source.discriminator_loss, env, gamma=source.ppo.gamma)
    saved = torch.load(run_dir / "airl_reward.pt", weights_only=True)
    module = airl.reward_module(part)
    module.load_state_dict(saved[part])
    return module


def build_bc_loss(loss: Mapping, actor, env: EnvBase):
    """``BCLoss`` for ``actor`` (its distribution) from a ``loss`` sub-config (``entropy_coef``),
    with the env's action bounds for a tanh-Gaussian."""
    from ilrl.objectives import BCLoss

    return BCLoss(actor, distribution=actor.distribution_name, **dict(loss), **action_bounds(actor, env))


def action_bounds(actor, env: EnvBase) -> dict:
    """``action_low``/``action_high`` of the env's box for a tanh-Gaussian actor's BC loss (the
    expert's actions are mapped from the box to (-1, 1)); empty for other distributions."""
    if actor.distribution_name != "tanh_normal":
        return {}
    space = env.action_spec_unbatched.space
    return {"action_low": space.low, "action_high": space.high}


def build_optimizer(parameters, optim: Mapping) -> torch.optim.Optimizer:
    """``optim``: ``name`` (adam, adamw, sgd) plus the optimizer's kwargs (``lr``, ``weight_decay``...).
    Adam and AdamW are fused unless ``fused: false`` (``ilrl.objectives.training.adam``)."""
    from ilrl.objectives.training import adam

    optim = dict(optim)
    name = optim.pop("name", "adam")
    classes = {"adam": torch.optim.Adam, "adamw": torch.optim.AdamW, "sgd": torch.optim.SGD}
    if name not in classes:
        raise ValueError(f"optim.name must be one of {sorted(classes)}, got {name!r}")
    if name in ("adam", "adamw"):
        return adam(parameters, optimizer_class=classes[name], **optim)
    return classes[name](parameters, **optim)


def eval_episodes(cfg) -> int | None:
    """Episodes per evaluation: ``None`` on Doors (``evaluate`` then runs one per start column,
    the Hands-On Imitation Learning blog's protocol), else ``cfg.eval_episodes``."""
    return None if cfg.env.startswith("doors") else cfg.eval_episodes


def register_env_state(env: EnvBase, normalizer=None) -> dict:
    """Checkpoint components a run needs beyond its networks: the env's own generator (Doors)
    and the observation normalizer, when there are any."""
    from ilrl.run import GeneratorState

    components = {}
    generator = getattr(base_env(env), "_generator", None)
    if generator is not None:
        components["env_rng"] = GeneratorState(generator)
    if normalizer is not None:
        components["normalizer"] = normalizer
    return components
