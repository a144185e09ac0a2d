"""``make_env``: one factory for every environment ilrl trains on.

Accepted ids:

- ``"doors"``, ``"doors-multimodal"``: the batched Doors grid (:class:`ilrl.envs.DoorsEnv`);
- ``"lane"``: the lane keeping of "Comparison of Control Methods Based on
  Imitation Learning for Autonomous Driving" (:class:`ilrl.envs.LaneEnv`, ``drivable="right"``: keep the
  right lane); ``"lane-multimodal"``: its two-style task (a target lane drawn per episode under
  ``"lane"``, both lanes drivable);
- ``"goal-chain"``: a 1-D point between a pit and a goal, both terminal (:class:`ilrl.envs.GoalChainEnv`,
  the termination-bias test of absorbing states; ``max_episode_steps`` sets its ``horizon``, 50);
- ``"highway:racetrack-v0"``: lane keeping with continuous steering on highway-env's racetrack, scored
  by the driving paper's metric (:class:`ilrl.envs.highway.HighwayDrivingEnv`; the ``highway`` extra;
  200 steps unless ``max_episode_steps`` says otherwise; ``keep_lane``, ``starts``, ``start_jitter``);
  ``"highway:racetrack-multimodal"``: its two-style task (``keep_lane=None``: either lane, starts on
  the centre line; 150 steps; ``road_offset=True``: a ninth feature, the offset from the road's
  centre line), as ``"lane-multimodal"`` is on the straight road. Both write
  ``road_lane``, the lane the car is on (for metrics);
- ``"gym:<id>"``: a gymnasium environment, e.g. ``gym:Hopper-v5``, ``gym:HalfCheetah-v5``;
- ``"dmc:<domain>-<task>"``: a dm-control suite task, e.g. ``dmc:cheetah-run``, ``dmc:walker-walk``.

Conventions shared by every env it returns:

- **Batch size ``[num_envs]``, also for ``num_envs=1``**, so code downstream never branches on an
  empty batch (Doors is batched natively and cannot be unbatched anyway).
- One TorchRL step moves all ``num_envs`` simulators: gym and dm-control envs are gymnasium
  ``SyncVectorEnv`` s behind one :class:`ilrl.envs.vector.VectorGymEnv` (see :mod:`ilrl.envs.vector`
  for why, and why not TorchRL's ``GymEnv(num_envs=N)``, which spawns gymnasium's subprocess
  ``AsyncVectorEnv``).
- ``observation`` is one float32 vector; rewards are float32 (MuJoCo and dm-control give float64:
  ``VectorGymEnv`` casts them, the pixel path adds ``DoubleToFloat``).
- ``terminated`` and ``truncated`` are kept apart, ``done`` is either. Time limits (gymnasium's
  ``TimeLimit``, dm-control's 1000-step limit, ``max_episode_steps``) are truncations.
- ``step_count`` counts the steps of the current episode (every env writes it itself; the pixel
  path adds a ``StepCounter``).
- An :class:`ilrl.data.ObservationNormalizer` passed as ``normalizer`` is the last transform, so
  policies see normalised ``observation`` and ``("next", "observation")``.
"""

from __future__ import annotations

from functools import partial

import gymnasium as gym
import torch
from torchrl.envs import (
    CatTensors,
    DMControlEnv,
    DoubleToFloat,
    EnvBase,
    GymEnv,
    SerialEnv,
    StepCounter,
    TransformedEnv,
)

from ilrl.data import keys
from ilrl.data.normalize import ObservationNormalizer
from ilrl.envs.doors import HORIZON, DoorsEnv
from ilrl.envs.goal_chain import GoalChainEnv
from ilrl.envs.lane import LaneEnv
from ilrl.envs.vector import DMControlGymEnv, VectorGymEnv, sync_vector_env

ACCEPTED_IDS = (
    '"doors"',
    '"doors-multimodal"',
    '"lane"',
    '"lane-multimodal"',
    '"goal-chain"',
    '"highway:racetrack-v0"',
    '"highway:racetrack-multimodal"',
    '"gym:<gymnasium id>" (e.g. "gym:Hopper-v5")',
    '"dmc:<domain>-<task>" (e.g. "dmc:cheetah-run")',
)


def make_env(
    env_id: str,
    *,
    num_envs: int = 1,
    seed: int | None = None,
    device: str | torch.device | None = None,
    normalizer: ObservationNormalizer | None = None,
    max_episode_steps: int | None = None,
    from_pixels: bool = False,
    lean: bool = True,
    **kwargs,
) -> TransformedEnv:
    """Build the environment ``env_id`` with ``num_envs`` simulators behind one TorchRL env.

    Args:
        env_id: ``"doors"``, ``"doors-multimodal"``, ``"lane"``, ``"lane-multimodal"``, ``"goal-chain"``,
            ``"highway:racetrack-v0"``, ``"highway:racetrack-multimodal"``, ``"gym:<id>"``
            or ``"dmc:<domain>-<task>"``.
        num_envs: simulators stepped together; the env's batch size is ``[num_envs]``.
        seed: passed to ``env.set_seed`` (gym and dm-control sub-env ``i`` gets ``seed + i``).
        device: device of the env's tensors. ``None`` (the default): CPU tensors in TensorDicts that
            declare no device; for gym and dm-control ids that spares the collector a device cast of
            every step's TensorDict (a sizeable share of a step, see BENCHMARKS.md); Doors, Lane and the
            goal chain then run on the CPU.
        normalizer: an :class:`~ilrl.data.ObservationNormalizer` appended as the last transform.
        max_episode_steps: truncate episodes after this many steps (``StepCounter``; for gym ids it
            also replaces gymnasium's own ``TimeLimit``). Doors episodes always last 32 steps; on
            Lane it sets ``horizon`` (150 by default).
        from_pixels: also return rendered frames under ``"pixels"`` (gym and dm-control only). This
            path uses TorchRL's own single envs in a ``SerialEnv``: rendering dominates its cost.
            Needs a headless GL, e.g. ``MUJOCO_GL=egl``.
        lean: gym and dm-control envs (without pixels) come in a
            :class:`~ilrl.fast.envs.LeanTransformedEnv`, which steps an empty transform without its
            machinery; ``False``: in TorchRL's ``TransformedEnv`` itself (the same TensorDicts).
        **kwargs (Any): forwarded to the env: ``DoorsEnv`` (``start_column``), ``LaneEnv`` (``drivable``,
            ``lane``, ``horizon``, the noise options), ``HighwayDrivingEnv`` (``keep_lane``, ``starts``,
            ``start_jitter``, ``config``), ``gymnasium.make``
            (e.g. ``forward_reward_weight``) or the dm-control task (e.g. ``time_limit`` in seconds).

    Returns:
        a ``TransformedEnv`` of batch size ``[num_envs]``.

    Raises:
        ValueError: for an unknown id (the message lists the accepted forms) or bad arguments.

    Example:
        >>> env = make_env("gym:Pendulum-v1", num_envs=4, seed=0)
        >>> env.batch_size
        torch.Size([4])
        >>> rollout = env.rollout(3)
        >>> rollout["next", "observation"].shape, rollout["next", "observation"].dtype
        (torch.Size([4, 3, 3]), torch.float32)
        >>> make_env("doors", num_envs=15).rollout(32)["next", "truncated"][:, -1].all().item()
        True
        >>> make_env("atari:Pong")  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        ValueError: unknown env id 'atari:Pong'; accepted forms: "doors", "doors-multimodal", ...
    """
    if num_envs < 1:
        raise ValueError(f"num_envs must be >= 1, got {num_envs}")
    if max_episode_steps is not None and max_episode_steps < 1:
        raise ValueError(f"max_episode_steps must be >= 1, got {max_episode_steps}")
    grid_device = "cpu" if device is None else device  # the batched tensor envs keep one declared device
    if env_id in ("doors", "doors-multimodal"):
        env = _make_doors(env_id, num_envs, seed, grid_device, max_episode_steps, from_pixels, kwargs)
    elif env_id in ("lane", "lane-multimodal"):
        env = _make_lane(env_id, num_envs, seed, grid_device, max_episode_steps, from_pixels, kwargs)
    elif env_id == "goal-chain":
        if from_pixels:
            raise ValueError("the goal chain has no pixel observations")
        if max_episode_steps is not None:
            kwargs = {**kwargs, "horizon": max_episode_steps}
        # No StepCounter: GoalChainEnv writes step_count and truncates at its horizon itself.
        env = TransformedEnv(GoalChainEnv(batch_size=num_envs, device=grid_device, seed=seed, **kwargs))
    elif env_id.startswith("highway:"):
        env = _make_highway(env_id.removeprefix("highway:"), num_envs, device, max_episode_steps, from_pixels, lean,
                            kwargs)
    elif env_id.startswith("gym:") and len(env_id) > len("gym:"):
        env = _make_gym(env_id.removeprefix("gym:"), num_envs, device, max_episode_steps, from_pixels, lean, kwargs)
    elif env_id.startswith("dmc:") and "-" in env_id:
        domain, task = env_id.removeprefix("dmc:").split("-", 1)
        env = _make_dmc(domain, task, num_envs, device, max_episode_steps, from_pixels, lean, kwargs)
    else:
        raise ValueError(f"unknown env id {env_id!r}; accepted forms: {', '.join(ACCEPTED_IDS)}")
    if normalizer is not None:
        env.append_transform(normalizer.as_transform())
    if seed is not None:
        env.set_seed(seed)
    return env


def _make_doors(env_id, num_envs, seed, device, max_episode_steps, from_pixels, kwargs) -> TransformedEnv:
    if max_episode_steps not in (None, HORIZON):
        raise ValueError(f"Doors episodes last {HORIZON} steps; got max_episode_steps={max_episode_steps}")
    if from_pixels:
        raise ValueError("Doors has no pixel observations; its observation already is the grid")
    multimodal = env_id == "doors-multimodal"
    # No StepCounter: DoorsEnv writes step_count and truncates at 32 itself.
    return TransformedEnv(
        DoorsEnv(batch_size=num_envs, multimodal=multimodal, device=device, seed=seed, **kwargs)
    )


def _make_lane(env_id, num_envs, seed, device, max_episode_steps, from_pixels, kwargs) -> TransformedEnv:
    if from_pixels:
        raise ValueError("Lane has no pixel observations; render_lane draws a rollout's poses")
    if max_episode_steps is not None:
        if kwargs.get("horizon", max_episode_steps) != max_episode_steps:
            raise ValueError(f"max_episode_steps={max_episode_steps} and horizon={kwargs['horizon']} disagree")
        kwargs = {**kwargs, "horizon": max_episode_steps}
    if env_id == "lane-multimodal":
        kwargs = {"multimodal": True, "drivable": "road", **kwargs}
    # No StepCounter: LaneEnv writes step_count and truncates at its horizon itself.
    return TransformedEnv(LaneEnv(batch_size=num_envs, device=device, seed=seed, **kwargs))


def _pixel_env(env: TransformedEnv, max_episode_steps) -> TransformedEnv:
    """TorchRL's rendering envs with the casts and the step counter that VectorGymEnv writes itself."""
    env.append_transform(DoubleToFloat())
    env.append_transform(StepCounter(max_episode_steps))
    return env


def _make_gym(name, num_envs, device, max_episode_steps, from_pixels, lean, kwargs) -> TransformedEnv:
    if max_episode_steps is not None:
        # Match gymnasium's TimeLimit to ours, so that neither cuts an episode before the other.
        kwargs = {**kwargs, "max_episode_steps": max_episode_steps}
    if from_pixels:
        make_one = partial(GymEnv, name, from_pixels=True, pixels_only=False, device=device or "cpu", **kwargs)
        return _pixel_env(TransformedEnv(SerialEnv(num_envs, make_one)), max_episode_steps)
    vector = sync_vector_env(partial(gym.make, name, **kwargs), num_envs)
    from ilrl.fast.envs import LeanTransformedEnv  # here: ilrl.fast.envs reads ilrl.envs.vector as it loads

    return (LeanTransformedEnv if lean else TransformedEnv)(VectorGymEnv(vector, max_episode_steps, device=device))


def _make_highway(task, num_envs, device, max_episode_steps, from_pixels, lean, kwargs) -> TransformedEnv:
    from ilrl.envs.highway import HORIZON, MULTIMODAL_HORIZON, TASKS, HighwayDrivingEnv  # an optional extra

    horizon = HORIZON
    if task == "racetrack-multimodal":  # the two-style task: either lane, from the centre line
        task, horizon, kwargs = "racetrack-v0", MULTIMODAL_HORIZON, {"keep_lane": None, "road_offset": True, **kwargs}
    if task not in TASKS:
        raise ValueError(f"unknown env id 'highway:{task}'; accepted forms: {', '.join(ACCEPTED_IDS)}")
    if from_pixels:
        raise ValueError("the highway-env tasks observe kinematics here, not pixels")
    vector = sync_vector_env(partial(HighwayDrivingEnv, task, **kwargs), num_envs)
    from ilrl.fast.envs import LeanTransformedEnv  # here: ilrl.fast.envs reads ilrl.envs.vector as it loads

    horizon = horizon if max_episode_steps is None else max_episode_steps
    env = VectorGymEnv(vector, horizon, device=device, info_keys={keys.ROAD_LANE: torch.int64})
    return (LeanTransformedEnv if lean else TransformedEnv)(env)


def _make_dmc(domain, task, num_envs, device, max_episode_steps, from_pixels, lean, kwargs) -> TransformedEnv:
    if from_pixels:
        make_one = partial(
            DMControlEnv, domain, task, from_pixels=True, pixels_only=False, device=device or "cpu", **kwargs
        )
        env = SerialEnv(num_envs, make_one)
        # The same order as DMControlGymEnv: the task's observation_spec order.
        state_keys = [key for key in env.observation_spec.keys() if key != "pixels"]
        return _pixel_env(TransformedEnv(env, CatTensors(state_keys, "observation", sort=False)), max_episode_steps)
    vector = sync_vector_env(partial(DMControlGymEnv, domain, task, **kwargs), num_envs)
    from ilrl.fast.envs import LeanTransformedEnv  # here: ilrl.fast.envs reads ilrl.envs.vector as it loads

    return (LeanTransformedEnv if lean else TransformedEnv)(VectorGymEnv(vector, max_episode_steps, device=device))


def base_env(env: EnvBase) -> EnvBase:
    """The env inside every ``TransformedEnv`` layer of ``env`` (``env`` itself when it has none).

    Example:
        >>> type(base_env(make_env("doors"))).__name__
        'DoorsEnv'
    """
    while isinstance(env, TransformedEnv):
        env = env.base_env
    return env
