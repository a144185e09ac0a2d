"""Many gymnasium or dm-control simulators behind one TorchRL step.

- :func:`sync_vector_env`: N copies of a gymnasium env in one ``SyncVectorEnv``, autoreset off.
- :class:`VectorGymEnv`: that vector env as one TorchRL ``EnvBase`` of batch size ``[N]``, with
  float32 observations and rewards and its own step counter (what ``make_env`` builds for ``gym:`` and
  ``dmc:`` ids).
- :class:`DMControlGymEnv`: a dm-control task as a gymnasium env, so that it can be vectorised too.

dm-control tasks as gymnasium environments:

Why this exists (ilrl adds a part only where TorchRL lacks it): TorchRL's ``DMControlEnv`` is a
single simulator, and its vectorised forms do not amortise TorchRL's per-step cost:
``SerialEnv(N, DMControlEnv)`` pays that overhead once per sub-env, and ``ParallelEnv`` adds
inter-process traffic on top. Wrapping each task as a ``gymnasium.Env`` lets gymnasium's
``SyncVectorEnv`` step N simulators inside *one* TorchRL step (the same path ``make_env`` uses for
``gym:`` ids), which pays the overhead once per batch (see BENCHMARKS.md for the measurements).

Gymnasium's vector autoreset is switched off (``AutoresetMode.DISABLED``): TorchRL resets finished
sub-envs itself through ``reset(options={"reset_mask": ...})``, so the final observation of an
episode is never replaced by the first one of the next.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import gymnasium as gym
import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import Compose, DoubleToFloat, EnvBase, GymWrapper, StepCounter, TransformedEnv

from ilrl.data import keys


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

    Wrap the result with :class:`VectorGymEnv` (or TorchRL's ``GymWrapper``) to get one env of batch
    size ``[num_envs]``; TorchRL then resets finished sub-envs through the ``reset_mask`` option.

    Example:
        >>> vector = sync_vector_env(lambda: gym.make("Pendulum-v1"), 3)
        >>> vector.reset(seed=0)[0].shape
        (3, 3)
    """
    return gym.vector.SyncVectorEnv([make_one] * num_envs, autoreset_mode=gym.vector.AutoresetMode.DISABLED)


class VectorGymEnv(EnvBase):
    """A gymnasium vector env (autoreset off, e.g. :func:`sync_vector_env`) as one TorchRL env.

    Why not TorchRL's ``GymWrapper`` + ``DoubleToFloat`` + ``StepCounter``, which give the same
    TensorDicts (``tests/envs/test_vector.py`` compares them step by step): those three pay
    TorchRL's per-step bookkeeping three times (spec checks, info reading, the casts as transforms)
    around simulators that take a fraction of the step. This env writes everything in one
    ``_step``: float32 ``observation`` and ``reward`` (gymnasium's float64 rounded to nearest, as
    ``DoubleToFloat`` does), ``terminated`` and ``truncated`` apart (``done`` = either), and
    ``step_count``, with ``truncated`` also set when it reaches ``max_episode_steps``.

    Sub-env ``i`` is seeded ``seed + i`` by :meth:`set_seed` (gymnasium's vector rule); finished
    sub-envs are reset through ``reset(options={"reset_mask": ...})``, so the last observation of
    an episode is never replaced by the first of the next.

    Args:
        vector_env: a gymnasium ``VectorEnv`` with ``AutoresetMode.DISABLED``, Box observations and
            Box actions.
        max_episode_steps: truncate after this many steps (``None``: only the env's own limits).
        device: device of the TensorDicts (the simulators run on the CPU); ``None``: CPU tensors in
            TensorDicts without a declared device, which a collector then never casts.
        step_sub_envs: for a ``SyncVectorEnv``, call its sub-envs' ``step`` directly (the same calls
            in the same order, without merging their info dicts, which ``_step`` drops); ``False``
            goes through ``SyncVectorEnv.step``, for comparison (``benchmarks/collection_throughput.py``).
        info_keys: sub-env ``info`` entries (one scalar each, at every step and reset) written as
            TensorDict entries of that name and dtype, e.g. ``{"road_lane": torch.int64}`` (the
            lane the car is on, :mod:`ilrl.envs.highway`); the rest of ``info`` is dropped.

    Example:
        >>> env = VectorGymEnv(sync_vector_env(lambda: gym.make("Pendulum-v1"), 3), max_episode_steps=5)
        >>> _ = env.set_seed(0)
        >>> rollout = env.rollout(5)
        >>> rollout["next", "observation"].dtype, rollout["next", "truncated"][:, -1].all().item()
        (torch.float32, True)
    """

    def __init__(self, vector_env: gym.vector.VectorEnv, max_episode_steps: int | None = None,
                 device: str | torch.device | None = None, step_sub_envs: bool = True,
                 info_keys: Mapping[str, torch.dtype] | None = None):
        if getattr(vector_env, "autoreset_mode", None) != gym.vector.AutoresetMode.DISABLED:
            raise ValueError("VectorGymEnv needs a vector env with autoreset_mode=AutoresetMode.DISABLED "
                             "(sync_vector_env builds one): TorchRL resets finished sub-envs itself")
        for name in ("single_observation_space", "single_action_space"):
            if not isinstance(getattr(vector_env, name), gym.spaces.Box):
                raise ValueError(f"VectorGymEnv needs Box spaces; {name} is {getattr(vector_env, name)}")
        n = vector_env.num_envs
        super().__init__(batch_size=torch.Size([n]), device=device)
        self.vector_env, self.max_episode_steps = vector_env, max_episode_steps
        self.info_keys = dict(info_keys or {})
        obs_shape = (n, *vector_env.single_observation_space.shape)
        action_space = vector_env.single_action_space
        limit = torch.iinfo(torch.int64).max if max_episode_steps is None else max_episode_steps
        self.observation_spec = Composite(
            {keys.OBSERVATION: Unbounded(shape=obs_shape, dtype=torch.float32, device=device),
             keys.STEP_COUNT: Bounded(0, limit, shape=(n, 1), dtype=torch.int64, device=device),
             **{key: Unbounded(shape=(n,), dtype=dtype, device=device) for key, dtype in self.info_keys.items()}},
            shape=(n,), device=device)
        low = torch.as_tensor(action_space.low, dtype=torch.float32).expand(n, *action_space.shape)
        high = torch.as_tensor(action_space.high, dtype=torch.float32).expand(n, *action_space.shape)
        self.action_spec = Bounded(low, high, shape=(n, *action_space.shape), dtype=torch.float32, device=device)
        self.reward_spec = Unbounded(shape=(n, 1), dtype=torch.float32, device=device)
        flag = Categorical(2, shape=(n, 1), dtype=torch.bool, device=device)
        self.done_spec = Composite({keys.DONE: flag, keys.TERMINATED: flag.clone(), keys.TRUNCATED: flag.clone()},
                                   shape=(n,), device=device)
        self._seed: int | None = None
        # gymnasium's SyncVectorEnv.step also merges each sub-env's info dict and copies the batch
        # through its space helpers, work nothing here reads: step the sub-envs directly (BENCHMARKS.md).
        direct = step_sub_envs and type(vector_env) is gym.vector.SyncVectorEnv
        self._sub_envs = list(vector_env.envs) if direct else None
        self._observation_shape = vector_env.single_observation_space.shape
        self._observation_dtype = vector_env.single_observation_space.dtype

    def _tensor(self, array, dtype) -> torch.Tensor:
        # from_numpy then .to: what as_tensor(..., dtype, device) computes (the memory shared where the
        # dtype matches), with less argument handling per call
        tensor = torch.from_numpy(np.asarray(array)).to(dtype)
        return tensor if self.device is None else tensor.to(self.device)

    def _zeros(self, dtype) -> torch.Tensor:
        """One [N, 1] entry per sub-env: a fresh episode's step count, or a false flag."""
        return torch.zeros(*self.batch_size, 1, dtype=dtype, device=self.device)

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        mask = None if tensordict is None else tensordict.get("_reset", None)
        options = {} if mask is None else {"options": {"reset_mask": mask.reshape(-1).cpu().numpy()}}
        seed, self._seed = self._seed, None
        observation, info = self.vector_env.reset(seed=seed, **options)
        step_count = self._zeros(torch.int64)
        if mask is not None and tensordict.get(keys.STEP_COUNT, None) is not None:
            step_count = torch.where(mask.reshape(-1, 1), step_count, tensordict.get(keys.STEP_COUNT))
        false = self._zeros(torch.bool)
        out = TensorDict({keys.OBSERVATION: self._tensor(observation, torch.float32), keys.STEP_COUNT: step_count,
                          keys.DONE: false, keys.TERMINATED: false.clone(), keys.TRUNCATED: false.clone()},
                         batch_size=self.batch_size, device=self.device)
        for key, dtype in self.info_keys.items():
            # The vector env's merged info: values where a sub-env reset, "_<key>" marks which did.
            value = self._tensor(info[key], dtype).reshape(-1)
            if mask is not None and tensordict.get(key, None) is not None:
                value = torch.where(self._tensor(info[f"_{key}"], torch.bool).reshape(-1), value, tensordict.get(key))
            out.set(key, value)
        return out

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        # detach: an actor called outside no_grad (env.rollout(n, actor)) returns actions requiring grad
        action = tensordict.get(keys.ACTION).detach().cpu().numpy()
        if self._sub_envs is None:
            observation, reward, terminated, truncated, info = self.vector_env.step(action)
        else:
            observation, reward, terminated, truncated, info = self._step_sub_envs(action)
        previous = tensordict.get(keys.STEP_COUNT, None)  # absent in a hand-built TensorDict: a fresh episode
        step_count = (self._zeros(torch.int64) if previous is None else previous) + 1
        terminated = self._tensor(terminated, torch.bool).reshape(-1, 1)
        truncated = self._tensor(truncated, torch.bool).reshape(-1, 1)
        if self.max_episode_steps is not None:
            truncated = truncated | (step_count >= self.max_episode_steps)
        # _new_unsafe skips the per-entry checks of TensorDict(...): every entry is made here, of the
        # batch size and device the specs declare (tests/envs/test_vector.py checks them against the specs)
        return TensorDict._new_unsafe(
            {keys.OBSERVATION: self._tensor(observation, torch.float32),
             keys.REWARD: self._tensor(reward, torch.float32).reshape(-1, 1),
             keys.STEP_COUNT: step_count, keys.DONE: terminated | truncated,
             keys.TERMINATED: terminated, keys.TRUNCATED: truncated,
             **{key: self._tensor(info[key], dtype).reshape(-1) for key, dtype in self.info_keys.items()}},
            batch_size=self.batch_size, device=self.device)

    def _step_sub_envs(self, action: np.ndarray) -> tuple:
        """``SyncVectorEnv.step`` without merging the infos (only ``info_keys`` are kept, one
        array each): fresh arrays each step, since the tensors made from them may share their memory."""
        n = len(self._sub_envs)
        observation = np.empty((n, *self._observation_shape), dtype=self._observation_dtype)
        reward, terminated, truncated = np.empty(n), np.empty(n, dtype=bool), np.empty(n, dtype=bool)
        kept = {key: [None] * n for key in self.info_keys}
        for i, env in enumerate(self._sub_envs):
            observation[i], reward[i], terminated[i], truncated[i], info = env.step(action[i])
            for key, values in kept.items():
                values[i] = info[key]
        return observation, reward, terminated, truncated, kept

    def _set_seed(self, seed: int | None) -> None:
        # As GymWrapper: the seed reaches gymnasium with the next reset, which restarts every sub-env.
        self._seed = seed
        self.reset()

    def close(self, *, raise_if_closed: bool = True) -> None:
        self.vector_env.close()
        super().close(raise_if_closed=raise_if_closed)


def torchrl_vector_env(vector_env: gym.vector.VectorEnv, max_episode_steps: int | None = None,
                       device: str | torch.device = "cpu") -> TransformedEnv:
    """The same env through TorchRL's ``GymWrapper`` + ``DoubleToFloat`` + ``StepCounter``: what
    ``make_env`` built before :class:`VectorGymEnv`, kept so that tests and benchmarks can compare
    the two (same TensorDicts, different cost)."""
    return TransformedEnv(GymWrapper(vector_env, device=device),
                          Compose(DoubleToFloat(), StepCounter(max_episode_steps)))
