"""dm-control tasks as gymnasium environments, so that many of them can share one TorchRL step.

Why this exists (DESIGN.md: write an ilrl part only where TorchRL lacks something): TorchRL's
``DMControlEnv`` is a single simulator, and its vectorised forms do not amortise TorchRL's per-step
cost on this machine. Measured on the 2 shared cores with ``cheetah-run``: raw dm-control steps at
~37k steps/s, one ``DMControlEnv`` at ~3.0k, ``SerialEnv(4, DMControlEnv)`` at ~2.9k (it pays the
TorchRL overhead once per sub-env) and ``ParallelEnv`` is slower still on 2 cores. Wrapping each task
as a ``gymnasium.Env`` lets gymnasium's ``SyncVectorEnv`` step N simulators inside *one* TorchRL step
(the same path ``make_env`` uses for ``gym:`` ids), which is what amortises the overhead.

Gymnasium's vector autoreset is switched off (``AutoresetMode.DISABLED``): TorchRL resets finished
sub-envs itself through ``reset(options={"reset_mask": ...})``, so the final observation of an
episode is never replaced by the first one of the next.
"""

from __future__ import annotations

from collections.abc import Callable

import gymnasium as gym
import numpy as np


class DMControlGymEnv(gym.Env):
    """A dm-control suite task seen as a gymnasium environment with one flat observation vector.

    The observation is every dm-control observation entry, flattened and concatenated in the
    order of the task's ``observation_spec()`` (float64, like dm-control; ``make_env`` casts to
    float32). The action space is float32 in the task's bounds.

    dm-control's time limit is a truncation: a last step with discount 1 reports
    ``truncated=True, terminated=False``; a last step with discount 0 (a task that ends itself)
    reports ``terminated=True``. This is the rule TorchRL's ``DMControlWrapper`` uses too.

    Args:
        domain: dm-control suite domain, e.g. ``"cheetah"``.
        task: task of that domain, e.g. ``"run"``.
        seed: seed of the task's random state (``reset(seed=...)`` re-seeds it).
        **task_kwargs: forwarded to the task constructor, e.g. ``time_limit`` in seconds
            (cheetah-run: 10 s of 0.01 s control steps = 1000 steps).

    Example:
        >>> env = DMControlGymEnv("cheetah", "run", time_limit=0.05)  # 5 control steps
        >>> obs, info = env.reset(seed=0)
        >>> obs.shape, obs.dtype
        ((17,), dtype('float64'))
        >>> for _ in range(5):
        ...     obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        >>> terminated, truncated
        (False, True)
    """

    metadata = {"render_modes": []}

    def __init__(self, domain: str, task: str, seed: int | None = None, **task_kwargs):
        # Imported here so that gym-only and Doors users never load dm-control's renderer setup.
        from dm_control import suite

        self.domain, self.task = domain, task
        task_kwargs["random"] = np.random.RandomState(seed)
        self._env = suite.load(domain, task, task_kwargs=task_kwargs)
        sizes = [int(np.prod(spec.shape)) for spec in self._env.observation_spec().values()]
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(sum(sizes),), dtype=np.float64)
        action_spec = self._env.action_spec()
        self.action_space = gym.spaces.Box(
            action_spec.minimum.astype(np.float32), action_spec.maximum.astype(np.float32), dtype=np.float32
        )

    def _flat_observation(self, time_step) -> np.ndarray:
        return np.concatenate(
            [np.asarray(value, dtype=np.float64).ravel() for value in time_step.observation.values()]
        )

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start an episode; a ``seed`` replaces the task's random state (as TorchRL's DMControlWrapper does)."""
        super().reset(seed=seed)
        if seed is not None:
            self._env.task._random = np.random.RandomState(seed)
        time_step = self._env.reset()
        return self._flat_observation(time_step), {}

    def step(self, action: np.ndarray):
        """One control step; the time limit comes back as ``truncated``, never ``terminated``."""
        time_step = self._env.step(np.asarray(action, dtype=np.float64))
        terminated = truncated = False
        if time_step.last():
            truncated = bool(np.isclose(time_step.discount, 1.0))
            terminated = not truncated
        return self._flat_observation(time_step), float(time_step.reward or 0.0), terminated, truncated, {}

    def close(self):
        self._env.close()


def sync_vector_env(make_one: Callable[[], gym.Env], num_envs: int) -> gym.vector.SyncVectorEnv:
    """``num_envs`` copies of ``make_one()`` stepped in this process, without gymnasium's autoreset.

    Wrap the result with TorchRL's ``GymWrapper`` to get one env of batch size ``[num_envs]``;
    TorchRL then resets finished sub-envs through the ``reset_mask`` option.

    Example:
        >>> vector = sync_vector_env(lambda: gym.make("Pendulum-v1"), 3)
        >>> vector.reset(seed=0)[0].shape
        (3, 3)
    """
    return gym.vector.SyncVectorEnv([make_one] * num_envs, autoreset_mode=gym.vector.AutoresetMode.DISABLED)
