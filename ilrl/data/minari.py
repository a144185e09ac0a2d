"""Minari export and import.

Import goes through Minari's own episode iterator (``MinariDataset.iterate_episodes``), not through
TorchRL's ``MinariExperienceReplay``: in torchrl 0.14.1 that class returns all-zero values for
local datasets. Each Minari episode holds T actions and T + 1 observations; the TED rows are
``observation = observations[:-1]`` and ``("next", "observation") = observations[1:]``. Extras
travel as ``infos``: ilrl writes root-level extras (``episode`` among them) with T rows and those
under "next" as ``infos["next"]``; an info with T + 1 rows (Minari's ``DataCollector`` layout,
reset info first) is read as a root field ``info[:-1]`` plus a next field ``info[1:]``.

Minari finds datasets under ``MINARI_DATASETS_PATH`` (or ``~/.minari/datasets``); here the root is
a parameter, and a dataset lives in the folder ``root / dataset_id``.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import warnings
from pathlib import Path

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, ReplayBuffer, TensorDictReplayBuffer, Unbounded

from ilrl.data import keys
from ilrl.data.demos import check_env_name, demonstration_buffer, infos_as_numpy, metadata_json, with_extras
from ilrl.data.validate import (
    NEXT_OBSERVATION,
    NEXT_REWARD,
    NEXT_TERMINATED,
    NEXT_TRUNCATED,
    DemonstrationError,
    as_tensordict,
    cast_float64,
    episode_bounds,
    validate_demonstrations,
)

METADATA_KEY = "ilrl_metadata"


def _minari():
    try:
        import minari
    except ImportError as error:
        raise ImportError(
            'Minari import/export needs the minari package: pip install "ilrl[minari]"'
        ) from error
    return minari


def gym_space(spec):
    """A gymnasium space for a TorchRL spec without batch dims: Categorical -> Discrete, Bounded/Unbounded -> Box.

    Example:
        >>> from torchrl.data import Categorical
        >>> gym_space(Categorical(5))
        Discrete(5)
    """
    import gymnasium as gym

    dtype = torch.empty((), dtype=spec.dtype).numpy().dtype
    if isinstance(spec, Categorical):
        if spec.shape != ():
            return gym.spaces.MultiDiscrete(np.full(spec.shape, spec.space.n), dtype=dtype)
        return gym.spaces.Discrete(spec.space.n)
    if isinstance(spec, Bounded):
        low = spec.space.low.cpu().numpy()
        high = spec.space.high.cpu().numpy()
        return gym.spaces.Box(low, high, shape=tuple(spec.shape), dtype=dtype)
    if isinstance(spec, Unbounded):
        bound = np.inf if spec.dtype.is_floating_point else np.iinfo(dtype).max
        return gym.spaces.Box(-bound, bound, shape=tuple(spec.shape), dtype=dtype)
    raise TypeError(f"no gymnasium space for {type(spec).__name__}; pass observation_space/action_space")


def _registered_gym_id(env_name) -> str | None:
    """``"gym:Pendulum-v1"`` -> ``"Pendulum-v1"`` when gymnasium has it registered, else None."""
    import gymnasium as gym

    if not isinstance(env_name, str) or not env_name.startswith("gym:"):
        return None
    gym_id = env_name.removeprefix("gym:")
    return gym_id if gym_id in gym.registry else None


def _data_spaces(td: TensorDictBase, metadata: dict):
    """Spaces read off the data when no env is given: an unbounded Box, a Discrete for integer actions."""
    import gymnasium as gym

    observation = td.get(keys.OBSERVATION)
    observation_space = gym.spaces.Box(-np.inf, np.inf, shape=tuple(observation.shape[1:]), dtype=np.float32)
    action = td.get(keys.ACTION)
    if action.is_floating_point():
        action_space = gym.spaces.Box(
            -np.inf, np.inf, shape=tuple(action.shape[1:]), dtype=action.numpy().dtype
        )
    elif action.dim() == 1:
        action_space = gym.spaces.Discrete(int(metadata.get("action_n") or int(action.max()) + 1))
    else:
        raise TypeError("integer action vectors need an explicit action_space (or env)")
    return observation_space, action_space


@contextlib.contextmanager
def _datasets_root(root: str | Path | None):
    """Point Minari at ``root`` for the duration (Minari reads the root from an environment variable)."""
    if root is None:
        yield
        return
    previous = os.environ.get("MINARI_DATASETS_PATH")
    os.environ["MINARI_DATASETS_PATH"] = str(Path(root).absolute())
    try:
        yield
    finally:
        if previous is None:
            del os.environ["MINARI_DATASETS_PATH"]
        else:
            os.environ["MINARI_DATASETS_PATH"] = previous


def export_minari(
    demonstrations: TensorDictBase | ReplayBuffer,
    dataset_id: str,
    *,
    root: str | Path | None = None,
    env=None,
    observation_space=None,
    action_space=None,
    gym_env=None,
    **dataset_kwargs,
):
    """Create the Minari dataset ``dataset_id`` (under ``root``) from a demonstration set; returns it.

    ``gym_env`` (a gymnasium env, id or ``EnvSpec``) is recorded as Minari's ``env_spec``, so that
    ``minari.load_dataset(dataset_id).recover_environment()`` makes the env; by default it is the
    set's ``metadata["env_name"]`` when that names a gymnasium env (``"gym:Pendulum-v1"``).
    Spaces come from ``observation_space``/``action_space``, else from that gymnasium env (its
    true bounds, e.g. Pendulum's), else from the TorchRL ``env``'s specs, else from the data (an
    unbounded Box; Discrete for integer actions). ``dataset_kwargs`` go to
    ``minari.create_dataset_from_buffers`` (``author``, ``description``...). The buffer's metadata
    is stored in the dataset's metadata under ``"ilrl_metadata"``. A failed export removes what it
    created; an existing dataset is never overwritten (Minari raises).

    Example:
        >>> import tempfile
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> from ilrl.data.demos import collect_demonstrations
        >>> env = DoorsEnv(batch_size=2)
        >>> dataset = export_minari(collect_demonstrations(env, DoorsExpert(), 2), "doors/expert-v0",
        ...                         root=tempfile.mkdtemp(), env=env)
        >>> dataset.total_episodes, dataset.total_steps, dataset.action_space
        (2, 64, Discrete(5))
    """
    minari = _minari()
    from minari.data_collector import EpisodeBuffer

    validate_demonstrations(demonstrations, env)
    td = as_tensordict(demonstrations)
    metadata = getattr(demonstrations, "metadata", None) or {}
    if gym_env is None:
        gym_env = _registered_gym_id(metadata.get("env_name"))
    if gym_env is not None and (observation_space is None or action_space is None):
        import gymnasium as gym

        made = gym.make(gym_env) if isinstance(gym_env, (str, gym.envs.registration.EnvSpec)) else gym_env
        observation_space = observation_space or made.observation_space
        action_space = action_space or made.action_space
        if made is not gym_env:
            made.close()
    if env is not None:
        observation_space = observation_space or gym_space(env.observation_spec_unbatched[keys.OBSERVATION])
        action_space = action_space or gym_space(env.action_spec_unbatched)
    if observation_space is None or action_space is None:
        data_observation_space, data_action_space = _data_spaces(td, metadata)
        observation_space = observation_space or data_observation_space
        action_space = action_space or data_action_space

    observation = td.get(keys.OBSERVATION).numpy()
    next_observation = td.get(NEXT_OBSERVATION).numpy()
    action = td.get(keys.ACTION).numpy()
    reward = td.get(NEXT_REWARD).reshape(-1).numpy()
    terminated = td.get(NEXT_TERMINATED).reshape(-1).numpy()
    truncated = td.get(NEXT_TRUNCATED).reshape(-1).numpy()
    extras = infos_as_numpy(td)
    episodes = [
        EpisodeBuffer(
            observations=np.concatenate([observation[start:stop], next_observation[stop - 1 : stop]]),
            actions=action[start:stop],
            rewards=reward[start:stop],
            terminations=terminated[start:stop],
            truncations=truncated[start:stop],
            infos=_nest({name: array[start:stop] for name, array in extras.items()}),
        )
        for start, stop in episode_bounds(td.get(keys.EPISODE))
    ]

    with _datasets_root(root):
        dataset_path = minari.storage.get_dataset_path(dataset_id)
        existed = dataset_path.exists()
        try:
            with warnings.catch_warnings():
                # Minari warns for every optional field left out (author, permalink, ...).
                warnings.filterwarnings(
                    "ignore", message=r".*(is set to None|env_spec is None)", category=UserWarning
                )
                dataset = minari.create_dataset_from_buffers(
                    dataset_id,
                    episodes,
                    env=gym_env,
                    observation_space=observation_space,
                    action_space=action_space,
                    jpeg_encoding=False,
                    **dataset_kwargs,
                )
            dataset.storage.update_metadata({METADATA_KEY: metadata_json(metadata)})
        except BaseException:
            if not existed:
                shutil.rmtree(dataset_path, ignore_errors=True)
            raise
    return dataset


def import_minari(
    dataset,
    *,
    root: str | Path | None = None,
    env=None,
    float64_to_float32: bool = False,
    scratch_dir: str | Path | None = None,
    env_id: str | None = None,
) -> TensorDictReplayBuffer:
    """Read a Minari dataset (an id, under ``root`` or Minari's ``MINARI_DATASETS_PATH``; a
    dataset's ``data`` folder; or a ``MinariDataset``) into a validated demonstration buffer.

    Episodes come from Minari's ``iterate_episodes`` in id order; ``episode`` ids are the stored
    ones when ilrl wrote the dataset, else 0..n-1. ``buffer.metadata`` is the stored ilrl metadata
    (if any) plus ``minari_dataset_id``, and ``env_name`` (``"gym:<id>"``) from the dataset's
    ``env_spec`` when the stored metadata has none. float64 fields (Minari's ``DataCollector``
    stores a gymnasium env's float64 rewards, MuJoCo datasets float64 observations) are cast to
    float32 by the cast policy of :mod:`ilrl.data.validate` (exact or within float32's precision,
    recorded in ``metadata["cast_on_load"]``); values beyond float32's range need
    ``float64_to_float32=True``. With ``env_id``, a dataset recorded on another env is refused
    (:func:`~ilrl.data.demos.check_env_name`). Nothing is downloaded.

    Example:
        >>> import tempfile
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> from ilrl.data.demos import collect_demonstrations
        >>> root = tempfile.mkdtemp()
        >>> _ = export_minari(collect_demonstrations(DoorsEnv(batch_size=2), DoorsExpert(), 2), "doors-v0", root=root)
        >>> demos = import_minari("doors-v0", root=root)
        >>> len(demos), demos.metadata["n_episodes"], demos.metadata["minari_dataset_id"]
        (64, 2, 'doors-v0')
    """
    minari = _minari()
    dataset = _open_dataset(minari, dataset, root)
    try:
        stored = dataset.storage.metadata.get(METADATA_KEY)
        try:
            metadata = json.loads(stored) if stored else {}
        except (TypeError, ValueError) as error:
            raise DemonstrationError(f"its metadata '{METADATA_KEY}' is not valid JSON ({error})") from None
        if not isinstance(metadata, dict):
            raise DemonstrationError(f"its metadata '{METADATA_KEY}' must be a JSON object, got "
                                     f"{type(metadata).__name__}")
        spec = dataset.env_spec
        if "env_name" not in metadata and spec is not None:
            metadata["env_name"] = f"gym:{spec.id}"
        if env_id is not None:
            check_env_name(metadata, env_id, "its env (ilrl_metadata's env_name, else the dataset's env_spec)")
        episodes = [
            _episode_tensordict(episode, index) for index, episode in enumerate(dataset.iterate_episodes())
        ]
        if not episodes:
            raise DemonstrationError("it is empty: 0 episodes")
        td, casts = cast_float64(torch.cat(episodes), env, float64_to_float32=float64_to_float32)
        if casts:
            metadata["cast_on_load"] = casts
        validate_demonstrations(td, env)
    except DemonstrationError as error:
        raise DemonstrationError(f"Minari dataset {dataset.id!r}: {error}") from None
    metadata = {**metadata, "minari_dataset_id": dataset.id}
    return demonstration_buffer(td, metadata, scratch_dir=scratch_dir)


def _open_dataset(minari, dataset, root):
    """A ``MinariDataset`` from one, from its ``data`` folder (a Path) or from its id, never downloading."""
    if isinstance(dataset, minari.MinariDataset):
        return dataset
    if isinstance(dataset, Path):
        return minari.MinariDataset(dataset)
    folder = Path(root) / dataset if root is not None else Path(minari.storage.get_dataset_path(dataset))
    data_path = folder / "data"
    if not data_path.is_dir():
        where = root if root is not None else "Minari's datasets folder (MINARI_DATASETS_PATH)"
        raise FileNotFoundError(f"no Minari dataset {dataset!r} under {where} (looked for {data_path}); "
                                f"ilrl never downloads: fetch it first with `minari download {dataset}`")
    return minari.MinariDataset(data_path)


def _episode_tensordict(episode, index: int) -> TensorDictBase:
    observations = episode.observations
    if not isinstance(observations, np.ndarray):
        raise DemonstrationError(
            f"episode {episode.id}: observations are a {type(observations).__name__}, ilrl needs one array "
            "(flatten dict/tuple observation spaces first)"
        )
    length = len(episode.rewards)
    if len(observations) != length + 1:
        raise DemonstrationError(
            f"episode {episode.id}: {len(observations)} observations for {length} actions, expected {length + 1}"
        )
    for name in ("actions", "terminations", "truncations"):
        value = np.asarray(getattr(episode, name))
        if value.ndim == 0 or len(value) != length or (name != "actions" and value.size != length):
            raise DemonstrationError(
                f"episode {episode.id}: '{name}' has shape {value.shape} for {length} rewards, expected "
                f"{length} rows" + ("" if name == "actions" else f" of one flag ({length},)")
            )
    terminated = torch.as_tensor(episode.terminations).reshape(length, 1).bool()
    truncated = torch.as_tensor(episode.truncations).reshape(length, 1).bool()
    td = TensorDict(
        {
            keys.OBSERVATION: torch.as_tensor(observations[:-1]),
            keys.ACTION: torch.as_tensor(np.asarray(episode.actions)),
            keys.EPISODE: torch.full((length,), index, dtype=torch.int64),
            keys.NEXT: {
                keys.OBSERVATION: torch.as_tensor(observations[1:]),
                keys.REWARD: torch.as_tensor(episode.rewards).reshape(length, 1),
                keys.TERMINATED: terminated,
                keys.TRUNCATED: truncated,
                keys.DONE: terminated | truncated,
            },
        },
        batch_size=[length],
    )
    extras = {}
    for name, array in _flatten(episode.infos or {}).items():
        if len(array) == length + 1 and not name.startswith(f"{keys.NEXT}/"):
            extras[name], extras[f"{keys.NEXT}/{name}"] = array[:-1], array[1:]
        else:
            extras[name] = array
    try:
        return with_extras(td, extras)
    except DemonstrationError as error:
        raise DemonstrationError(f"episode {episode.id} infos: {error}") from None


def _nest(arrays: dict[str, np.ndarray]) -> dict:
    """``{"next/position": a}`` -> ``{"next": {"position": a}}``, the nesting Minari stores as groups."""
    nested: dict = {}
    for name, array in arrays.items():
        *parents, leaf = name.split("/")
        level = nested
        for parent in parents:
            level = level.setdefault(parent, {})
        level[leaf] = array
    return nested


def _flatten(nested: dict, prefix: str = "") -> dict[str, np.ndarray]:
    flat = {}
    for name, value in nested.items():
        if isinstance(value, dict):
            flat.update(_flatten(value, f"{prefix}{name}/"))
        else:
            flat[f"{prefix}{name}"] = np.asarray(value)
    return flat
