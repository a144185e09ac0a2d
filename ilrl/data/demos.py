"""Collect, save, load and subset demonstrations as TED replay buffers.

A demonstration set is a TorchRL ``TensorDictReplayBuffer`` over a ``LazyMemmapStorage`` sized
exactly to its transitions, one TED row per transition (schema in :mod:`ilrl.data.validate`). The
buffer carries a plain ``dict`` as ``buffer.metadata`` (env, shapes, counts, episode returns and
whatever the caller adds, e.g. a noise mix). On disk (format 3, :mod:`ilrl.data.storage`) a set is
a folder of raw arrays, ``metadata.json`` and a ``manifest.json`` of every file's size and
SHA-256; it is packed losslessly to about half its size: a next observation is stored only where
it is not the next row's observation, and int64 fields that fit are stored as int32. Loading
never unpickles, never writes to the set, and checks the files against the manifest and the
metadata against the data.

What TorchRL lacks here: a rollout that stops once each env has finished one episode (``rollout``
either stops on the first done or runs a fixed length), episode ids in collection order, an
atomic on-disk set with checksums, a loader that never unpickles, and validation on load.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
import uuid
from pathlib import Path

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Categorical, LazyMemmapStorage, OneHot, ReplayBuffer, TensorDictReplayBuffer
from torchrl.envs.utils import ExplorationType, set_exploration_type

from ilrl.data import keys, storage
from ilrl.data.validate import (
    BUFFER_INDEX,
    NEXT_DONE,
    NEXT_OBSERVATION,
    NEXT_REWARD,
    REQUIRED_KEYS,
    ROOT_DONE_FLAGS,
    DemonstrationError,
    as_tensordict,
    cast_float64,
    episode_bounds,
    extra_keys,
    field_name,
    validate_demonstrations,
)

FORMAT = "ilrl-demonstrations"
# Version 3: raw arrays and a manifest of sizes and SHA-256 (no pickle anywhere). Versions 1 and
# 2 were TorchRL's ReplayBuffer.dumps layout; version 2 stored ("next", "observation") only where
# it is not the following row's observation (the ends of episodes), as version 3 does.
FORMAT_VERSION = 3
READABLE_VERSIONS = (1, 2, 3)
METADATA_FILE = "metadata.json"
TRANSITIONS_DIR = "transitions"
BUFFER_DIR = "buffer"  # versions 1 and 2: the transitions as a TorchRL dumps folder
EPISODE_ENDS_DIR = "next_observations"  # ("next", "observation") at the rows in "row"
# Outputs of stochastic policy heads: they describe the policy, not the demonstration.
POLICY_INTERNAL_KEYS = (keys.LOGITS, keys.LOC, keys.SCALE, keys.SAMPLE_LOG_PROB)
# Relative tolerance for episode returns recomputed from the data against the metadata's.
RETURN_RTOL = 1e-4


def describe(demonstrations: TensorDictBase | ReplayBuffer) -> dict:
    """Metadata computed from the data: shapes, dtypes, counts and per-episode returns.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> td = TensorDict({"observation": torch.zeros(3, 2), "action": torch.zeros(3, dtype=torch.int64),
        ...     "episode": torch.tensor([0, 0, 1]), "next": {"reward": torch.ones(3, 1)}}, [3])
        >>> info = describe(td)
        >>> info["n_episodes"], info["episode_returns"], info["observation_shape"]
        (2, [2.0, 1.0], [2])
    """
    td = as_tensordict(demonstrations)
    reward = td.get(NEXT_REWARD).flatten()
    returns = [float(reward[start:stop].sum()) for start, stop in episode_bounds(td.get(keys.EPISODE))]
    return {
        "observation_shape": list(td.get(keys.OBSERVATION).shape[1:]),
        "observation_dtype": str(td.get(keys.OBSERVATION).dtype).removeprefix("torch."),
        "action_shape": list(td.get(keys.ACTION).shape[1:]),
        "action_dtype": str(td.get(keys.ACTION).dtype).removeprefix("torch."),
        "n_episodes": len(returns),
        "n_transitions": td.shape[0],
        "episode_returns": returns,
        "return_mean": float(np.mean(returns)) if returns else float("nan"),
        "return_std": float(np.std(returns)) if returns else float("nan"),
    }


def demonstration_buffer(
    demonstrations: TensorDictBase, metadata: dict | None = None, *, scratch_dir: str | Path | None = None
) -> TensorDictReplayBuffer:
    """Put TED transitions in a ``TensorDictReplayBuffer`` over a ``LazyMemmapStorage`` of exactly their size.

    ``buffer.metadata`` is ``metadata`` updated with :func:`describe` of the data (the data wins
    on counts and shapes, so they never go stale).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> td = TensorDict({"observation": torch.zeros(3, 2), "action": torch.zeros(3, dtype=torch.int64),
        ...     "episode": torch.tensor([0, 0, 1]), "next": {"reward": torch.ones(3, 1)}}, [3])
        >>> buffer = demonstration_buffer(td, {"env_name": "toy"})
        >>> len(buffer), buffer.metadata["env_name"], buffer.metadata["n_transitions"]
        (3, 'toy', 3)
    """
    td = demonstrations.exclude(BUFFER_INDEX)
    if td.shape[0] == 0:
        raise DemonstrationError("demonstrations are empty: 0 transitions")
    buffer = TensorDictReplayBuffer(storage=LazyMemmapStorage(td.shape[0], scratch_dir=scratch_dir))
    buffer.extend(td)
    buffer.metadata = {**(metadata or {}), **describe(td)}
    return buffer


def collect_demonstrations(
    env,
    policy,
    n_episodes: int,
    *,
    max_steps: int = 1000,
    reset_tensordict: TensorDictBase | None = None,
    scratch_dir: str | Path | None = None,
    exploration_type: ExplorationType = ExplorationType.DETERMINISTIC,
    env_name: str | None = None,
    metadata: dict | None = None,
) -> TensorDictReplayBuffer:
    """Roll ``policy`` in ``env`` until ``n_episodes`` complete episodes are collected, as a TED buffer.

    ``env`` is a TorchRL env, unbatched or with a 1-d batch ``[B]``. Each round resets all ``B``
    envs (with ``reset_tensordict`` when given, e.g. Doors' ``start_column``) and steps them until
    each has finished one episode; episodes are numbered by env index within a round, rounds in
    order, so ``DoorsEnv(15)`` reset with ``start_column=arange(15)`` gives episode ``i`` starting
    at column ``i``. Runs under ``torch.no_grad()`` and ``set_exploration_type(exploration_type)``.

    The env's own keys are kept (Doors' ``position``, ``start_column``...), plus ``action`` and an
    int64 ``episode`` id; the root-level done flags and policy-distribution outputs (``logits``,
    ``loc``, ``scale``, ``action_log_prob``) are dropped. ``buffer.metadata`` holds ``env_name``,
    ``env_class``, ``action_n`` (discrete actions), the :func:`describe` fields and ``metadata``.

    Raises:
        RuntimeError: an episode did not end within ``max_steps`` (add a time limit to the env,
            e.g. TorchRL's ``StepCounter(max_steps)``).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> start = TensorDict({"start_column": torch.arange(15)}, [15])
        >>> demos = collect_demonstrations(DoorsEnv(batch_size=15), DoorsExpert(), 15, reset_tensordict=start)
        >>> len(demos), demos.metadata["n_episodes"], round(demos.metadata["return_mean"], 2)
        (480, 15, 16.33)
        >>> demos[:]["start_column"][demos[:]["episode"] == 3].unique().tolist()
        [3]
    """
    if n_episodes < 1:
        raise ValueError(f"n_episodes must be at least 1, got {n_episodes}")
    if env.batch_dims > 1:
        raise ValueError(
            f"collect_demonstrations takes an unbatched or 1-d batched env, got batch_size {env.batch_size}"
        )
    episodes = []
    with torch.no_grad(), set_exploration_type(exploration_type):
        while len(episodes) < n_episodes:
            wanted = n_episodes - len(episodes)
            rollout = _rollout_until_each_done(env, policy, max_steps, reset_tensordict, wanted)
            for env_index in range(min(wanted, rollout.shape[0])):
                done = rollout[env_index].get(NEXT_DONE).flatten()
                if not done.any():
                    raise RuntimeError(
                        f"the episode of env {env_index} did not end within max_steps={max_steps}; "
                        "raise max_steps or add a time limit to the env (e.g. StepCounter)"
                    )
                length = int(done.nonzero()[0]) + 1
                episode = rollout[env_index, :length]
                episode.set(keys.EPISODE, torch.full((length,), len(episodes), dtype=torch.int64))
                episodes.append(episode)
    transitions = torch.cat(episodes).exclude(*ROOT_DONE_FLAGS, *POLICY_INTERNAL_KEYS)
    env_metadata = {"env_name": env_name, "env_class": type(env).__name__}
    action_spec = env.action_spec_unbatched
    if isinstance(action_spec, (Categorical, OneHot)):
        env_metadata["action_n"] = int(action_spec.space.n)
    env_metadata["exploration_type"] = str(exploration_type)
    return demonstration_buffer(transitions, {**env_metadata, **(metadata or {})}, scratch_dir=scratch_dir)


def _rollout_until_each_done(env, policy, max_steps, reset_tensordict, wanted) -> TensorDictBase:
    """Step all envs until the first ``wanted`` of them have each ended an episode; TED [B, T]."""
    tensordict = env.reset(None if reset_tensordict is None else reset_tensordict.clone())
    batch = env.batch_size.numel() if env.batch_dims else 1
    finished = torch.zeros(batch, dtype=torch.bool)
    steps = []
    for _ in range(max_steps):
        tensordict.update(policy(tensordict))
        # Finished envs are reset and keep stepping with the rest; their later steps are discarded.
        transition, tensordict = env.step_and_maybe_reset(tensordict)
        steps.append(transition)
        finished |= transition.get(NEXT_DONE).reshape(batch).cpu()
        if finished[:wanted].all():
            break
    rollout = torch.stack(steps, dim=env.batch_dims)
    return rollout if env.batch_dims else rollout.unsqueeze(0)


def _to_json(value):
    if isinstance(value, (torch.Tensor, np.ndarray, np.generic)):
        return value.tolist()
    if isinstance(value, (set, torch.Size)):
        return list(value)
    if isinstance(value, (Path, torch.dtype)):
        return str(value)
    raise TypeError(f"metadata value {value!r} of type {type(value).__name__} is not JSON-serialisable")


def metadata_json(metadata: dict) -> str:
    """``metadata`` as JSON text (tensors and arrays become lists); a TypeError names a bad value."""
    return json.dumps(metadata, indent=2, default=_to_json)


def save_demonstrations(
    buffer: TensorDictReplayBuffer | TensorDictBase, path: str | Path, metadata: dict | None = None
) -> Path:
    """Save a demonstration buffer (or TED TensorDict) to the folder ``path``, atomically; returns ``path``.

    The folder (format 3, :mod:`ilrl.data.storage`) holds every field but ``("next",
    "observation")`` as one raw array under ``transitions/``, the next observations that are not
    the following row's observation (``next_observations/``: the ends of episodes, with their
    ``row``), ``metadata.json`` (the buffer's ``metadata`` updated with ``metadata`` and with the
    counts and shapes of the data) and ``manifest.json`` (each file's size and SHA-256).
    :func:`load_demonstrations` puts the set back bit for bit. The set is validated first, then
    written into a temporary folder beside ``path`` and moved into place, so an interrupted or
    failed save leaves either the old set or the new one, never half of one.

    Example:
        >>> import tempfile
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> demos = collect_demonstrations(DoorsEnv(batch_size=2), DoorsExpert(), 2)
        >>> folder = tempfile.mkdtemp()
        >>> path = save_demonstrations(demos, f"{folder}/doors", metadata={"noise": 0.0})
        >>> sorted(p.name for p in path.iterdir())
        ['manifest.json', 'metadata.json', 'next_observations', 'transitions']
    """
    if not isinstance(buffer, ReplayBuffer):
        buffer = demonstration_buffer(buffer)
    validate_demonstrations(buffer)
    path = Path(path)
    transitions, episode_ends, narrowed = _compact(as_tensordict(buffer).exclude(BUFFER_INDEX))
    stored_metadata = {
        **getattr(buffer, "metadata", {}),
        **(metadata or {}),
        **describe(buffer),
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "n_stored_next_observations": len(episode_ends),
        "int64_stored_as_int32": narrowed,
    }
    stored_metadata.pop("cast_on_load", None)  # a record of one load, not of the saved arrays
    text = metadata_json(stored_metadata)
    path.parent.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent))
    try:
        storage.write_set(staging, {TRANSITIONS_DIR: transitions, EPISODE_ENDS_DIR: episode_ends},
                          {METADATA_FILE: text.encode()})
        replace_path(staging, path)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return path


def _compact(td: TensorDictBase) -> tuple[TensorDictBase, TensorDictBase, list[str]]:
    """Format 2's lossless packing: ``td`` without ``("next", "observation")`` and with its int64
    fields as int32 where the values fit; that next observation only at the rows where it is not
    the following row's observation (bitwise: the ends of episodes), with their ``row``; and the
    names of the narrowed fields."""
    observation, next_observation = td.get(keys.OBSERVATION), td.get(NEXT_OBSERVATION)
    as_bytes = lambda x: x.reshape(len(x), -1).contiguous().view(torch.uint8)  # noqa: E731
    kept = torch.ones(len(td), dtype=torch.bool)
    kept[:-1] = (as_bytes(next_observation[:-1]) != as_bytes(observation[1:])).any(-1)
    rows = kept.nonzero().squeeze(-1)
    ends = TensorDict({"row": rows, keys.OBSERVATION: next_observation[rows]}, batch_size=[len(rows)])
    transitions = td.exclude(NEXT_OBSERVATION).clone()
    narrowed = []
    int32 = torch.iinfo(torch.int32)
    for key in transitions.keys(include_nested=True, leaves_only=True):
        value = transitions.get(key)
        if value.dtype == torch.int64 and value.numel() and int32.min <= value.min() and value.max() <= int32.max:
            transitions.set(key, value.to(torch.int32))
            narrowed.append(field_path(key))
    return transitions, ends, narrowed


def _expand(transitions: TensorDictBase, episode_ends: TensorDictBase, narrowed: list[str],
            where: Path) -> TensorDictBase:
    """The inverse of :func:`_compact`; ``where`` (the set's folder) names the files in errors."""
    for name in narrowed:
        key = tuple(name.split("."))
        transitions.set(key, transitions.get(key).to(torch.int64))
    if keys.OBSERVATION not in transitions.keys():
        return transitions  # the required-field check names it
    observation = transitions.get(keys.OBSERVATION)
    ends_file = where / EPISODE_ENDS_DIR
    for name in ("row", keys.OBSERVATION):
        if name not in episode_ends.keys():
            raise DemonstrationError(f"{ends_file} has no '{name}' array")
    rows, stored = episode_ends.get("row"), episode_ends.get(keys.OBSERVATION)
    if rows.dtype != torch.int64 or rows.dim() != 1:
        raise DemonstrationError(f"{ends_file}/row must be int64 of shape (n,), got {rows.dtype} {tuple(rows.shape)}")
    if stored.dtype != observation.dtype or stored.shape[1:] != observation.shape[1:]:
        raise DemonstrationError(
            f"{ends_file}/observation is {stored.dtype} {tuple(stored.shape[1:])} per row, but 'observation' is "
            f"{observation.dtype} {tuple(observation.shape[1:])}"
        )
    n = len(observation)
    if len(rows) == 0 or rows.min() < 0 or rows.max() >= n:
        raise DemonstrationError(f"{ends_file}/row has indices outside the {n} transitions")
    if (rows[1:] <= rows[:-1]).any():
        raise DemonstrationError(f"{ends_file}/row must be strictly increasing")
    if int(rows[-1]) != n - 1:
        raise DemonstrationError(
            f"{ends_file}/row does not hold the last transition ({n - 1}), whose next observation has no "
            "following row to come from"
        )
    next_observation = torch.empty_like(observation)
    next_observation[:-1] = observation[1:]
    next_observation[rows] = stored
    transitions.set(NEXT_OBSERVATION, next_observation)
    return transitions


def field_path(key) -> str:
    """A TensorDict key as a dotted name (``("next", "step_count")`` -> ``"next.step_count"``)."""
    return ".".join(key) if isinstance(key, tuple) else key


def replace_path(source: Path, target: Path) -> None:
    """Move ``source`` onto ``target`` (files or folders); an existing ``target`` survives a failure.

    ``os.replace`` is atomic for files but refuses a non-empty folder target, so an old folder is
    first renamed aside and removed only once the new one is in place.
    """
    if not target.exists() or target.is_file():
        os.replace(source, target)
        return
    aside = target.with_name(f".{target.name}.old-{uuid.uuid4().hex[:8]}")
    os.replace(target, aside)
    try:
        os.replace(source, target)
    except BaseException:
        os.replace(aside, target)
        raise
    shutil.rmtree(aside, ignore_errors=True)


def load_demonstrations(
    path: str | Path,
    env=None,
    n_trajectories: int | None = None,
    *,
    scratch_dir: str | Path | None = None,
    float64_to_float32: bool = False,
    env_id: str | None = None,
) -> TensorDictReplayBuffer:
    """Load a demonstration set, check it and return its buffer: an ilrl set (saved by
    :func:`save_demonstrations`), an HDF5 file with D4RL keys (``.h5``/``.hdf5``,
    :func:`~ilrl.data.import_hdf5`), ``"minari:<dataset-id>"`` (a dataset under Minari's
    ``MINARI_DATASETS_PATH``, never downloaded) or a local Minari dataset folder (the one holding
    ``data/``, or ``data/`` itself; :func:`~ilrl.data.import_minari`). Each goes through the same
    checks against ``env`` and ``env_id`` and the same float64 cast policy.

    An ilrl set is read without unpickling and without writing: only the files that the set's
    ``manifest.json`` lists are opened, read-only, each once; any other file (a ``prefetch.pkl``
    among them) is ignored and never opened. Every file's size and SHA-256 must be the
    manifest's, and the metadata (counts, shapes, dtypes, episode returns, the packing fields) must
    agree with the data. Sets of format 1 and 2 (TorchRL's ``dumps`` layout, without checksums)
    are read from their ``meta.json`` and memmap files the same way, their ``prefetch.pkl``
    ignored; saving such a set again gives it a manifest.

    The data is copied into a fresh ``LazyMemmapStorage`` (in ``scratch_dir``, a temporary folder
    by default), so the files on disk can be replaced while the buffer is in use. The saved
    metadata is ``buffer.metadata``. float64 fields are cast to float32 where float32 holds them
    (the cast policy of :mod:`ilrl.data.validate`: exact or within float32's precision, logged
    and recorded in ``metadata["cast_on_load"]``); values beyond float32's range need
    ``float64_to_float32=True``. With ``env`` the data is checked against its specs
    (:func:`~ilrl.data.validate.validate_demonstrations`: observation shape and dtype, action
    shape, dtype and range, with the bound tolerance stated there). With ``n_trajectories`` only
    the first that many episodes (by id) are kept. With ``env_id`` (the id the set is meant for,
    e.g. ``"gym:Hopper-v5"``) a set whose metadata names another env (``env_name``, or a Minari
    dataset's ``env_spec``; ``"gym:"`` may be left out) is refused before its data is compared
    with ``env``: two envs can share observation and action shapes (dm-control's cheetah and
    gymnasium's HalfCheetah do), so only the name tells them apart. A set without an env name is
    not refused on that account.

    Raises:
        DemonstrationError: naming the set and the file or field: the folder is not a set, a file
            differs from the manifest, the metadata disagrees with the data, or the data breaks
            the schema or does not fit ``env``.

    Example:
        >>> import tempfile
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> env = DoorsEnv(batch_size=3)
        >>> path = save_demonstrations(collect_demonstrations(env, DoorsExpert(), 3), f"{tempfile.mkdtemp()}/d")
        >>> demos = load_demonstrations(path, env=env, n_trajectories=2)
        >>> len(demos), demos.metadata["n_episodes"]
        (64, 2)
    """
    kind, source = demonstration_source(path)
    options = {"env": env, "env_id": env_id, "float64_to_float32": float64_to_float32, "scratch_dir": scratch_dir}
    if kind == "hdf5":
        from ilrl.data.hdf5 import import_hdf5

        buffer = import_hdf5(source, **options)
    elif kind == "minari":
        from ilrl.data.minari import import_minari

        buffer = import_minari(source, **options)
    else:
        buffer = _load_set(source, **options)
    if n_trajectories is not None:
        buffer = subset_trajectories(buffer, n_trajectories=n_trajectories, scratch_dir=scratch_dir)
    return buffer


HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
HDF5_SUFFIXES = (".h5", ".hdf5")
MINARI_PREFIX = "minari:"


def demonstration_source(path: str | Path) -> tuple[str, object]:
    """What ``demos.path`` names: ``("minari", dataset_id | MinariDataset folder)``,
    ``("hdf5", file)`` or ``("ilrl", folder)`` (anything else is read as an ilrl set, whose
    loader names what is missing).

    Example:
        >>> demonstration_source("minari:mujoco/hopper/expert-v0")
        ('minari', 'mujoco/hopper/expert-v0')
        >>> demonstration_source("runs/expert.hdf5")
        ('hdf5', PosixPath('runs/expert.hdf5'))
    """
    if isinstance(path, str) and path.startswith(MINARI_PREFIX):
        return "minari", path.removeprefix(MINARI_PREFIX)
    path = Path(path)
    if path.is_file() or not path.exists():
        if path.suffix.lower() in HDF5_SUFFIXES:
            return "hdf5", path
        if path.is_file():
            with open(path, "rb") as file:
                if file.read(len(HDF5_SIGNATURE)) == HDF5_SIGNATURE:
                    return "hdf5", path
        return "ilrl", path
    if (path / "data" / METADATA_FILE).is_file():
        return "minari", path / "data"
    if _is_minari_data_folder(path):
        return "minari", path
    return "ilrl", path


def _is_minari_data_folder(path: Path) -> bool:
    """A Minari ``data/`` folder: a ``metadata.json`` of Minari's keys, not an ilrl set's."""
    try:
        metadata = json.loads((path / METADATA_FILE).read_text())
    except (OSError, ValueError, UnicodeDecodeError):
        return False
    return isinstance(metadata, dict) and "format" not in metadata and {"dataset_id", "data_format"} <= set(metadata)


def _load_set(path: Path, *, env, env_id, float64_to_float32, scratch_dir) -> TensorDictReplayBuffer:
    td, metadata = read_demonstration_set(path)
    if env_id is not None:
        check_env_name(metadata, env_id, path / METADATA_FILE)
    try:
        td, casts = cast_float64(td, env, float64_to_float32=float64_to_float32)
        if casts:
            metadata["cast_on_load"] = casts
        validate_demonstrations(td, env)
    except DemonstrationError as error:
        raise DemonstrationError(f"{path}: {error}") from None
    buffer = demonstration_buffer(td, scratch_dir=scratch_dir)
    buffer.metadata = metadata
    return buffer


def _bare_env_name(name: str) -> str:
    return name.removeprefix("gym:")


def check_env_name(metadata: dict, env_id: str, metadata_file: str | Path = METADATA_FILE) -> None:
    """Raise a :class:`DemonstrationError` if ``metadata["env_name"]`` names an env other than
    ``env_id`` (``"gym:Hopper-v5"`` and ``"Hopper-v5"`` are the same); no ``env_name``: no check."""
    recorded = metadata.get("env_name")
    if recorded is None:
        return
    if not isinstance(recorded, str):
        raise DemonstrationError(f"{metadata_file} field 'env_name' must be a string or null, got {recorded!r}")
    if _bare_env_name(recorded) != _bare_env_name(env_id):
        raise DemonstrationError(
            f"{metadata_file} field 'env_name' is {recorded!r}: the set was recorded on another env than "
            f"{env_id!r}; use a set recorded on {env_id!r} (if the set is meant for it, save it again with "
            f"save_demonstrations(load_demonstrations(path), path, metadata={{'env_name': {env_id!r}}}))"
        )


def read_demonstration_set(path: str | Path, *, check_digest: bool = True) -> tuple[TensorDictBase, dict]:
    """The transitions (a TED TensorDict in memory) and metadata of the saved set ``path``.

    Read without unpickling or writing, the files checked against the manifest and the metadata
    against the data, but not yet against the TED schema or an env (:func:`load_demonstrations`
    does both). ``check_digest=False`` skips the SHA-256 comparison (sizes are still checked): it
    is there to measure what the comparison costs.

    Raises:
        DemonstrationError: naming the file and the field that is wrong.
    """
    path = Path(path)
    metadata_file = path / METADATA_FILE
    if not path.is_dir() or not metadata_file.is_file():
        raise DemonstrationError(f"{path} is not a demonstration set: it needs {METADATA_FILE} and its arrays")
    files = storage.read_manifest(path) if (path / storage.MANIFEST_FILE).exists() else None
    if files is not None:
        if METADATA_FILE not in files:
            raise DemonstrationError(f"{path / storage.MANIFEST_FILE} has no entry for {METADATA_FILE}")
        data = storage.read_verified(path, METADATA_FILE, files[METADATA_FILE], check_digest=check_digest)
    else:
        data = metadata_file.read_bytes()
    metadata = storage.parse_json(metadata_file, data)
    if not isinstance(metadata, dict):
        raise DemonstrationError(f"{metadata_file} must be a JSON object, got {storage.json_kind(metadata)}")
    version = metadata.get("format_version", 1)
    if isinstance(version, bool) or version not in READABLE_VERSIONS:
        raise DemonstrationError(
            f"{metadata_file} has format_version {version!r}; this ilrl reads {list(READABLE_VERSIONS)}"
        )
    n_transitions = metadata.get("n_transitions")
    if not _is_count(n_transitions) or n_transitions < 1:
        raise DemonstrationError(f"{metadata_file} has no positive 'n_transitions' (got {n_transitions!r})")
    if version == FORMAT_VERSION:
        if files is None:
            raise DemonstrationError(f"{path} has format_version 3 but no {storage.MANIFEST_FILE}")
        transitions = storage.read_group(path, TRANSITIONS_DIR, files, check_digest=check_digest)
        episode_ends = storage.read_group(path, EPISODE_ENDS_DIR, files, check_digest=check_digest)
        array_file = f"{TRANSITIONS_DIR}/{{}}{storage.ARRAY_SUFFIX}"
    else:
        transitions = storage.read_legacy_group(path / BUFFER_DIR)
        episode_ends = storage.read_legacy_group(path / EPISODE_ENDS_DIR) if version == 2 else None
        array_file = f"{BUFFER_DIR}/storage/{{}}.memmap"
    _check_counts(metadata, metadata_file, transitions, episode_ends)
    if episode_ends is not None:
        transitions = _expand(transitions, episode_ends, _narrowed_fields(metadata, metadata_file, transitions), path)
    td = transitions.exclude(BUFFER_INDEX)
    for key in REQUIRED_KEYS:
        if key not in td.keys(include_nested=True, leaves_only=True):
            name = array_file.format("/".join(key) if isinstance(key, tuple) else key)
            raise DemonstrationError(f"{path}: missing required field {field_name(key)} (no {name})")
    try:
        validate_demonstrations(td)
    except DemonstrationError as error:
        raise DemonstrationError(f"{path}: {error}") from None
    _check_described(metadata, metadata_file, td)
    return td, metadata


def _is_count(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _check_counts(metadata: dict, metadata_file: Path, transitions: TensorDictBase, episode_ends) -> None:
    if metadata["n_transitions"] != transitions.shape[0]:
        raise DemonstrationError(
            f"{metadata_file} says n_transitions={metadata['n_transitions']}, the arrays hold "
            f"{transitions.shape[0]} transitions"
        )
    if episode_ends is None:
        return
    n_ends = metadata.get("n_stored_next_observations")
    if not _is_count(n_ends) or n_ends < 1:
        raise DemonstrationError(f"{metadata_file} has no positive 'n_stored_next_observations' (got {n_ends!r})")
    if n_ends != episode_ends.shape[0]:
        raise DemonstrationError(
            f"{metadata_file} says n_stored_next_observations={n_ends}, {EPISODE_ENDS_DIR}/ holds "
            f"{episode_ends.shape[0]}"
        )


def _narrowed_fields(metadata: dict, metadata_file: Path, transitions: TensorDictBase) -> list[str]:
    narrowed = metadata.get("int64_stored_as_int32", [])
    if not isinstance(narrowed, list) or not all(isinstance(name, str) for name in narrowed):
        raise DemonstrationError(f"{metadata_file} field 'int64_stored_as_int32' must be a list of field names, "
                                 f"got {narrowed!r}")
    stored = {field_path(key): value.dtype for key, value in transitions.items(True, True)}
    for name in narrowed:
        if stored.get(name) != torch.int32:
            found = "not stored" if name not in stored else f"stored as {stored[name]}"
            raise DemonstrationError(
                f"{metadata_file} field 'int64_stored_as_int32' names {name!r}, which is {found}, not int32"
            )
    return narrowed


def _check_described(metadata: dict, metadata_file: Path, td: TensorDictBase) -> None:
    """Each field of :func:`describe` that the metadata holds must be what the data gives."""
    actual = describe(td)
    for name in ("observation_shape", "observation_dtype", "action_shape", "action_dtype", "n_episodes"):
        if name in metadata and metadata[name] != actual[name]:
            raise DemonstrationError(
                f"{metadata_file} field {name!r} is {metadata[name]!r}, but the data gives {actual[name]!r}"
            )
    if "episode_returns" in metadata:
        stored = metadata["episode_returns"]
        matches = isinstance(stored, list) and len(stored) == len(actual["episode_returns"]) and all(
            isinstance(r, (int, float)) and not isinstance(r, bool)
            and math.isclose(r, a, rel_tol=RETURN_RTOL, abs_tol=RETURN_RTOL)
            for r, a in zip(stored, actual["episode_returns"]))
        if not matches:
            raise DemonstrationError(
                f"{metadata_file} field 'episode_returns' does not match the returns of the data's "
                f"{actual['n_episodes']} episodes"
            )


def subset_trajectories(
    demonstrations: TensorDictBase | TensorDictReplayBuffer,
    n_trajectories: int | None = None,
    n_transitions: int | None = None,
    *,
    scratch_dir: str | Path | None = None,
) -> TensorDictBase | TensorDictReplayBuffer:
    """The first ``n_trajectories`` episodes (by episode id), then the first ``n_transitions`` rows.

    Returns the same kind it was given: a TensorDict, or a new buffer whose metadata records the
    subset. The low-data protocol of the Hands-On Imitation Learning blog is ``n_transitions=240``
    of the 15 Doors expert trajectories ordered by start column: columns 0-6 and half of column 7.
    A transition cut can end mid-episode, so such a subset is for training, and
    :func:`save_demonstrations` refuses it.
    With neither count the input is returned unchanged.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> start = TensorDict({"start_column": torch.arange(15)}, [15])
        >>> demos = collect_demonstrations(DoorsEnv(batch_size=15), DoorsExpert(), 15, reset_tensordict=start)
        >>> low_data = subset_trajectories(demos, n_transitions=240)
        >>> len(low_data), low_data[:]["start_column"].unique().tolist()
        (240, [0, 1, 2, 3, 4, 5, 6, 7])
        >>> len(subset_trajectories(demos, n_trajectories=2))
        64
    """
    if n_trajectories is None and n_transitions is None:
        return demonstrations
    td = as_tensordict(demonstrations)
    if n_trajectories is not None:
        ids = td.get(keys.EPISODE).unique(sorted=True)
        if not 1 <= n_trajectories <= ids.numel():
            raise DemonstrationError(
                f"n_trajectories={n_trajectories} asked of a set with {ids.numel()} episodes"
            )
        td = td[torch.isin(td.get(keys.EPISODE), ids[:n_trajectories])]
    if n_transitions is not None:
        if not 1 <= n_transitions <= td.shape[0]:
            raise DemonstrationError(
                f"n_transitions={n_transitions} asked of a set with {td.shape[0]} transitions"
            )
        td = td[:n_transitions]
    if not isinstance(demonstrations, ReplayBuffer):
        return td
    metadata = dict(getattr(demonstrations, "metadata", {}))
    metadata["subset"] = {"n_trajectories": n_trajectories, "n_transitions": n_transitions}
    return demonstration_buffer(td, metadata, scratch_dir=scratch_dir)


def infos_as_numpy(demonstrations: TensorDictBase) -> dict[str, np.ndarray]:
    """Episode ids and the extra per-step fields as numpy arrays named by ``/``-joined keys (``"next/position"``).

    Shared by the HDF5 and Minari writers, which both store them under ``infos``.
    """
    arrays = {keys.EPISODE: demonstrations.get(keys.EPISODE).cpu().numpy()}
    for key in extra_keys(demonstrations):
        name = "/".join(key) if isinstance(key, tuple) else key
        arrays[name] = demonstrations.get(key).cpu().numpy()
    return arrays


def with_extras(demonstrations: TensorDictBase, arrays: dict[str, np.ndarray]) -> TensorDictBase:
    """Set ``/``-named arrays (as :func:`infos_as_numpy` makes them) on ``demonstrations``; returns it."""
    for name, array in arrays.items():
        array = np.asarray(array)
        if array.ndim == 0 or len(array) != demonstrations.shape[0]:
            raise DemonstrationError(
                f"extra field '{name}' has shape {array.shape}, expected {demonstrations.shape[0]} rows"
            )
        demonstrations.set(tuple(name.split("/")), torch.as_tensor(array))
    return demonstrations


def episode_ids_from_done(done: torch.Tensor) -> torch.Tensor:
    """int64 [N] episode ids 0, 1, ... from a done flag per transition (each episode ends on done)."""
    done = done.reshape(-1).long()
    return torch.cumsum(done, 0) - done


def first_episode_mask(rollout: TensorDict) -> torch.Tensor:
    """[B, T] True on the steps of each env's first episode of a rollout (one that auto-resets)."""
    done = rollout[keys.NEXT, keys.DONE].reshape(*rollout.batch_size).long()
    return (done.cumsum(-1) - done) == 0
