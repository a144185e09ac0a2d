"""HDF5 export and import with D4RL-style keys.

Layout of the file (N transitions)::

    observations       [N, *obs]   float32
    actions            [N, *act]
    rewards            [N]         float32
    terminals          [N]         bool      ("next", "terminated")
    timeouts           [N]         bool      ("next", "truncated")
    next_observations  [N, *obs]   float32
    infos/<key>        [N, ...]    root-level extras, ``episode`` among them
    infos/next/<key>   [N, ...]    extras under "next"
    attrs["ilrl_metadata"]         the buffer's metadata as JSON

``done`` is not stored: it is ``terminals | timeouts``. A file without ``infos/episode`` (a D4RL
file) gets episode ids from those flags.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import h5py
import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import ReplayBuffer, TensorDictReplayBuffer

from ilrl.data import keys
from ilrl.data.demos import (
    check_env_name,
    demonstration_buffer,
    episode_ids_from_done,
    infos_as_numpy,
    metadata_json,
    with_extras,
)
from ilrl.data.validate import (
    NEXT_OBSERVATION,
    NEXT_REWARD,
    NEXT_TERMINATED,
    NEXT_TRUNCATED,
    DemonstrationError,
    as_tensordict,
    cast_float64,
    validate_demonstrations,
)

REQUIRED_DATASETS = ("observations", "actions", "rewards", "terminals", "timeouts", "next_observations")
METADATA_ATTR = "ilrl_metadata"


def export_hdf5(demonstrations: TensorDictBase | ReplayBuffer, path: str | Path) -> Path:
    """Write a demonstration set to an HDF5 file with D4RL-style keys, atomically; returns ``path``.

    The set is validated first; the file is written beside ``path`` and moved onto it, so a failed
    export leaves any previous file untouched.

    Example:
        >>> import tempfile
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> from ilrl.data.demos import collect_demonstrations
        >>> demos = collect_demonstrations(DoorsEnv(batch_size=2), DoorsExpert(), 2)
        >>> path = export_hdf5(demos, f"{tempfile.mkdtemp()}/doors.hdf5")
        >>> import h5py
        >>> with h5py.File(path) as f:
        ...     f["observations"].shape, f["rewards"].shape, sorted(f["infos"])
        ((64, 225), (64,), ['episode', 'next', 'position', 'start_column', 'step_count'])
    """
    validate_demonstrations(demonstrations)
    td = as_tensordict(demonstrations)
    metadata = getattr(demonstrations, "metadata", None) or {}
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, staging = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(handle)
    try:
        with h5py.File(staging, "w") as file:
            file.create_dataset("observations", data=td.get(keys.OBSERVATION).numpy())
            file.create_dataset("actions", data=td.get(keys.ACTION).numpy())
            file.create_dataset("rewards", data=td.get(NEXT_REWARD).reshape(-1).numpy())
            file.create_dataset("terminals", data=td.get(NEXT_TERMINATED).reshape(-1).numpy())
            file.create_dataset("timeouts", data=td.get(NEXT_TRUNCATED).reshape(-1).numpy())
            file.create_dataset("next_observations", data=td.get(NEXT_OBSERVATION).numpy())
            for name, array in infos_as_numpy(td).items():
                file.create_dataset(f"infos/{name}", data=array)
            file.attrs[METADATA_ATTR] = metadata_json(metadata)
        os.replace(staging, path)
    except BaseException:
        Path(staging).unlink(missing_ok=True)
        raise
    return path


def import_hdf5(
    path: str | Path,
    env=None,
    *,
    float64_to_float32: bool = False,
    scratch_dir: str | Path | None = None,
    env_id: str | None = None,
) -> TensorDictReplayBuffer:
    """Read a D4RL-style HDF5 file into a validated demonstration buffer (``buffer.metadata`` restored).

    float64 fields (D4RL files are float64) are cast to float32 by the cast policy of
    :mod:`ilrl.data.validate` (exact or within float32's precision, recorded in
    ``metadata["cast_on_load"]``); values beyond float32's range need ``float64_to_float32=True``.
    With ``env_id``, a file whose metadata names another env is refused
    (:func:`~ilrl.data.demos.check_env_name`). Datasets outside the layout (e.g. D4RL's
    ``metadata/``) are ignored.

    Example:
        >>> import tempfile
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> from ilrl.data.demos import collect_demonstrations
        >>> env = DoorsEnv(batch_size=2)
        >>> path = export_hdf5(collect_demonstrations(env, DoorsExpert(), 2), f"{tempfile.mkdtemp()}/d.hdf5")
        >>> demos = import_hdf5(path, env=env)
        >>> len(demos), demos.metadata["n_episodes"]
        (64, 2)
    """
    path = Path(path)
    try:
        file = h5py.File(path, "r")
    except FileNotFoundError:
        raise DemonstrationError(f"{path} is missing") from None
    except OSError as error:
        raise DemonstrationError(f"{path} is not a readable HDF5 file ({error})") from None
    try:
        with file:
            for name in REQUIRED_DATASETS:
                if not isinstance(file.get(name), h5py.Dataset):
                    raise DemonstrationError(
                        f"{path} has no dataset '{name}' (D4RL-style keys: {', '.join(REQUIRED_DATASETS)})"
                    )
            arrays = {name: file[name][()] for name in REQUIRED_DATASETS}
            extras = _read_group(file["infos"]) if "infos" in file else {}
            metadata = _metadata(path, file.attrs.get(METADATA_ATTR, "{}"))
    except OSError as error:  # a damaged dataset inside a file that opened
        raise DemonstrationError(f"{path} is damaged: {error}") from None
    if env_id is not None:
        check_env_name(metadata, env_id, f"{path} attribute '{METADATA_ATTR}'")
    try:
        td = _from_d4rl_arrays(arrays)
        with_extras(td, extras)
        if keys.EPISODE not in td.keys():
            td.set(keys.EPISODE, episode_ids_from_done(td.get((keys.NEXT, keys.DONE))))
        td, casts = cast_float64(td, env, float64_to_float32=float64_to_float32)
        if casts:
            metadata["cast_on_load"] = casts
        validate_demonstrations(td, env)
    except DemonstrationError as error:
        raise DemonstrationError(f"{path}: {error}") from None
    return demonstration_buffer(td, metadata, scratch_dir=scratch_dir)


def _metadata(path: Path, text) -> dict:
    """The file's ``ilrl_metadata`` attribute as a dict; a DemonstrationError names the file."""
    try:
        metadata = json.loads(text)
    except (TypeError, ValueError) as error:
        raise DemonstrationError(f"{path} attribute '{METADATA_ATTR}' is not valid JSON ({error})") from None
    if not isinstance(metadata, dict):
        raise DemonstrationError(f"{path} attribute '{METADATA_ATTR}' must be a JSON object, got "
                                 f"{type(metadata).__name__}")
    return metadata


def _read_group(group: h5py.Group) -> dict[str, np.ndarray]:
    """Every dataset under ``group``, named by its ``/`` path relative to it."""
    arrays = {}

    def keep(name, item):
        if isinstance(item, h5py.Dataset):
            arrays[name] = item[()]

    group.visititems(keep)
    return arrays


def _from_d4rl_arrays(arrays: dict[str, np.ndarray]) -> TensorDictBase:
    for name, array in arrays.items():
        if np.ndim(array) == 0:
            raise DemonstrationError(f"dataset '{name}' is a scalar, expected one row per transition")
    n = len(arrays["rewards"])
    for name, array in arrays.items():
        if len(array) != n:
            raise DemonstrationError(f"'{name}' has {len(array)} rows but 'rewards' has {n}")
    for name in ("rewards", "terminals", "timeouts"):
        if arrays[name].size != n:
            raise DemonstrationError(f"dataset '{name}' has shape {arrays[name].shape}, expected ({n},): one value "
                                     "per transition")
    for name in ("terminals", "timeouts"):
        if arrays[name].dtype != np.bool_ and not np.isin(arrays[name], (0, 1)).all():
            raise DemonstrationError(f"dataset '{name}' holds values other than 0 and 1 ({arrays[name].dtype})")
    terminated = torch.as_tensor(arrays["terminals"]).reshape(n, 1).bool()
    truncated = torch.as_tensor(arrays["timeouts"]).reshape(n, 1).bool()
    return TensorDict(
        {
            keys.OBSERVATION: torch.as_tensor(arrays["observations"]),
            keys.ACTION: torch.as_tensor(arrays["actions"]),
            keys.NEXT: {
                keys.OBSERVATION: torch.as_tensor(arrays["next_observations"]),
                keys.REWARD: torch.as_tensor(arrays["rewards"]).reshape(n, 1),
                keys.TERMINATED: terminated,
                keys.TRUNCATED: truncated,
                keys.DONE: terminated | truncated,
            },
        },
        batch_size=[n],
    )
