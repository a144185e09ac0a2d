"""The files of a saved demonstration set: raw arrays, a manifest, and readers that never unpickle or write.

Format 3, written by :func:`ilrl.data.save_demonstrations`::

    <set>/metadata.json                     the buffer's metadata (JSON object)
    <set>/transitions/<key>.bin             one raw C-order array per field: ``next/reward.bin`` is ("next", "reward")
    <set>/next_observations/<key>.bin       ``row`` and ``observation``: the next observations kept apart
    <set>/manifest.json                     every other file: {"bytes", "sha256"}, arrays also {"dtype", "shape"}

A reader opens only the files that the manifest lists, each read-only and once, into memory; its
size and SHA-256 are compared with the manifest before the bytes are used, so a truncated,
extended or altered file is named and nothing is read twice. Any other file in the folder (a
``prefetch.pkl`` among them) is ignored and never opened.

Formats 1 and 2 (TorchRL's ``ReplayBuffer.dumps`` layout: ``storage/meta.json`` and one
``.memmap`` file per field) are read the same way, from ``meta.json`` and the memmap files;
their ``prefetch.pkl`` is ignored, never unpickled. They carry no checksums, so only sizes,
dtypes and shapes are checked; loading such a set and saving it again upgrades it.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import stat
from pathlib import Path

import torch
from tensordict import TensorDict, TensorDictBase

from ilrl.data.validate import DemonstrationError

MANIFEST_FILE = "manifest.json"
MANIFEST_FORMAT = "ilrl-demonstrations-manifest"
ARRAY_SUFFIX = ".bin"
DTYPES = {name: getattr(torch, name) for name in (
    "bool", "uint8", "int8", "int16", "int32", "int64", "float16", "bfloat16", "float32", "float64")}
# A relative path of plain names: no absolute path, no "..", no hidden file, nothing outside the set.
_SAFE_PATH = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.\-]*(/[A-Za-z0-9_][A-Za-z0-9_.\-]*)*")
_SHA256 = re.compile(r"[0-9a-f]{64}")


def sha256_file(path: str | Path) -> str:
    """The SHA-256 hex digest of a file, read in 1 MiB blocks."""
    digest = hashlib.sha256()
    with open(path, "rb") as file:
        for block in iter(lambda: file.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def dtype_name(dtype: torch.dtype) -> str:
    """``torch.float32`` -> ``"float32"``."""
    return str(dtype).removeprefix("torch.")


def parse_json(path: Path, data: bytes | None = None):
    """The JSON value of ``path`` (or of its already read ``data``); a DemonstrationError names the file."""
    try:
        return json.loads(path.read_bytes() if data is None else data)
    except FileNotFoundError:
        raise DemonstrationError(f"{path} is missing") from None
    except (ValueError, UnicodeDecodeError) as error:
        raise DemonstrationError(f"{path} is not valid JSON ({error})") from None


def _key_path(key) -> str:
    parts = key if isinstance(key, tuple) else (key,)
    path = "/".join(parts)
    if not _SAFE_PATH.fullmatch(path) or any(part.endswith(ARRAY_SUFFIX) for part in parts):
        raise DemonstrationError(
            f"field {key!r} cannot be saved: field names must be letters, digits, '_', '-' or '.', "
            "not starting with '.'"
        )
    return path


def write_set(folder: Path, groups: dict[str, TensorDictBase], files: dict[str, bytes]) -> dict:
    """Write the arrays of each TensorDict in ``groups`` under ``folder/<group>/``, the raw ``files``,
    and a manifest of all of them; returns the manifest. ``folder`` is a fresh staging folder."""
    entries = {}
    for group, td in groups.items():
        for key, value in td.items(include_nested=True, leaves_only=True):
            name = f"{group}/{_key_path(key)}{ARRAY_SUFFIX}"
            value = value.detach().cpu().contiguous()
            if dtype_name(value.dtype) not in DTYPES:
                raise DemonstrationError(f"field {key!r} has dtype {value.dtype}, which a set cannot store")
            data = value.reshape(-1).view(torch.uint8).numpy().tobytes() if value.numel() else b""
            entries[name] = {**_write(folder / name, data), "dtype": dtype_name(value.dtype),
                             "shape": list(value.shape)}
    for name, data in files.items():
        entries[name] = _write(folder / name, data)
    manifest = {"format": MANIFEST_FORMAT, "files": dict(sorted(entries.items()))}
    (folder / MANIFEST_FILE).write_text(json.dumps(manifest, indent=1))
    return manifest


def _write(path: Path, data: bytes) -> dict:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as file:
        file.write(data)
        file.flush()
        os.fsync(file.fileno())
    return {"bytes": len(data), "sha256": hashlib.sha256(data).hexdigest()}


def read_manifest(folder: Path) -> dict[str, dict]:
    """The ``files`` of ``folder/manifest.json``, every entry's fields checked for type and range."""
    path = folder / MANIFEST_FILE
    if not path.is_file():
        raise DemonstrationError(f"{path} is missing: a format-3 set lists its files there")
    manifest = parse_json(path)
    if not isinstance(manifest, dict) or not isinstance(manifest.get("files"), dict):
        raise DemonstrationError(f"{path} must be a JSON object with a 'files' object, got {json_kind(manifest)}")
    files = manifest["files"]
    for name, entry in files.items():
        where = f"{path} entry {name!r}"
        if not _SAFE_PATH.fullmatch(name) or name == MANIFEST_FILE:
            raise DemonstrationError(f"{where}: not a plain relative path inside the set")
        if not isinstance(entry, dict):
            raise DemonstrationError(f"{where} must be an object, got {json_kind(entry)}")
        size = entry.get("bytes")
        if not _is_int(size) or size < 0:
            raise DemonstrationError(f"{where} field 'bytes' must be a non-negative integer, got {size!r}")
        if not isinstance(entry.get("sha256"), str) or not _SHA256.fullmatch(entry["sha256"]):
            raise DemonstrationError(f"{where} field 'sha256' must be 64 lowercase hex digits, got {entry.get('sha256')!r}")
        if name.endswith(ARRAY_SUFFIX):
            if entry.get("dtype") not in DTYPES:
                raise DemonstrationError(f"{where} field 'dtype' must be one of {sorted(DTYPES)}, got {entry.get('dtype')!r}")
            shape = entry.get("shape")
            if not isinstance(shape, list) or not shape or not all(_is_int(n) and n >= 0 for n in shape):
                raise DemonstrationError(f"{where} field 'shape' must be a non-empty list of non-negative integers, "
                                         f"got {shape!r}")
            expected = math.prod(shape) * DTYPES[entry["dtype"]].itemsize
            if size != expected:
                raise DemonstrationError(f"{where}: 'bytes' is {size} but a {entry['dtype']} array of shape "
                                         f"{shape} has {expected}")
    return files


def read_verified(folder: Path, name: str, entry: dict, *, check_digest: bool = True) -> bytearray:
    """The bytes of ``folder/name``, read once; raises unless size and SHA-256 are the manifest ``entry``'s."""
    data = _read_regular(folder / name, entry["bytes"], f"{folder / MANIFEST_FILE} says {entry['bytes']}")
    if check_digest and hashlib.sha256(data).hexdigest() != entry["sha256"]:
        raise DemonstrationError(
            f"{folder / name} differs from {folder / MANIFEST_FILE}: its SHA-256 is not the one recorded "
            "(the file changed after the set was saved)"
        )
    return data


def _read_regular(path: Path, size: int, expected: str) -> bytearray:
    """Exactly ``size`` bytes of the regular file ``path``, opened read-only; its size is checked first."""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise DemonstrationError(f"{path} is missing") from None
    if not stat.S_ISREG(info.st_mode):
        raise DemonstrationError(f"{path} is not a regular file")
    if info.st_size != size:
        raise DemonstrationError(f"{path} has {info.st_size} bytes, {expected} (truncated, extended or replaced)")
    data = bytearray(size)
    with open(path, "rb") as file:
        read = file.readinto(data)
    if read != size:
        raise DemonstrationError(f"{path} changed while it was read ({read} of {size} bytes)")
    return data


def _tensor(data: bytearray, dtype: torch.dtype, shape: list[int], path: Path) -> torch.Tensor:
    if not shape or math.prod(shape) == 0:
        return torch.empty(shape, dtype=dtype)
    raw = torch.frombuffer(data, dtype=torch.uint8)
    if dtype == torch.bool and raw.gt(1).any():
        row = int(raw.gt(1).nonzero()[0]) // max(1, math.prod(shape[1:]))
        raise DemonstrationError(f"{path} is a bool array with bytes other than 0 and 1 (first at row {row})")
    return raw.view(dtype).reshape(shape)


def read_group(folder: Path, group: str, files: dict[str, dict], *, check_digest: bool = True) -> TensorDict:
    """The arrays that ``files`` (a checked manifest) lists under ``group/``, as a TensorDict over their
    common first dimension; a DemonstrationError names any file that differs or disagrees."""
    prefix = f"{group}/"
    arrays = {}
    for name, entry in files.items():
        if name.startswith(prefix) and name.endswith(ARRAY_SUFFIX):
            data = read_verified(folder, name, entry, check_digest=check_digest)
            key = tuple(name[len(prefix):-len(ARRAY_SUFFIX)].split("/"))
            arrays[key if len(key) > 1 else key[0]] = (
                _tensor(data, DTYPES[entry["dtype"]], entry["shape"], folder / name), folder / name)
    if not arrays:
        raise DemonstrationError(f"{folder / MANIFEST_FILE} lists no arrays under {prefix}")
    return _assemble(arrays)


# Entries of a TorchRL/tensordict meta.json that describe the TensorDict, not a field
# (tensordict 0.15 adds "_format_version" and "_class").
LEGACY_META_KEYS = ("shape", "device", "_type", "batch_size", "names", "_format_version", "_class")


def read_legacy_group(folder: Path) -> TensorDict:
    """A TorchRL ``dumps`` folder (``storage/meta.json`` and ``.memmap`` files) read as a TensorDict,
    without opening its ``prefetch.pkl`` and without a memmap that could write back."""
    storage = folder / "storage"
    if not (storage / "meta.json").is_file():
        raise DemonstrationError(f"{storage / 'meta.json'} is missing: {folder} is not a saved buffer")
    arrays = {}
    _legacy_arrays(storage, (), arrays)
    if not arrays:
        raise DemonstrationError(f"{storage / 'meta.json'} lists no arrays")
    return _assemble(arrays)


def _legacy_arrays(storage: Path, prefix: tuple, arrays: dict) -> None:
    meta_path = storage / "meta.json"
    meta = parse_json(meta_path)
    if not isinstance(meta, dict):
        raise DemonstrationError(f"{meta_path} must be a JSON object, got {json_kind(meta)}")
    for name, entry in meta.items():
        if name in LEGACY_META_KEYS:
            continue
        if not isinstance(entry, dict) or not _SAFE_PATH.fullmatch(name) or "/" in name:
            raise DemonstrationError(f"{meta_path} entry {name!r} is not a field description")
        if "type" in entry and "dtype" not in entry:  # a nested TensorDict in its own folder
            _legacy_arrays(storage / name, (*prefix, name), arrays)
            continue
        dtype = str(entry.get("dtype", "")).removeprefix("torch.")
        shape = entry.get("shape")
        if dtype not in DTYPES:
            raise DemonstrationError(f"{meta_path} entry {name!r} field 'dtype' is {entry.get('dtype')!r}, "
                                     f"expected one of {sorted(DTYPES)}")
        if not isinstance(shape, list) or not shape or not all(_is_int(n) and n >= 0 for n in shape):
            raise DemonstrationError(f"{meta_path} entry {name!r} field 'shape' must be a non-empty list of "
                                     f"non-negative integers, got {shape!r}")
        if entry.get("is_nested"):
            raise DemonstrationError(f"{meta_path} entry {name!r} is a nested tensor, which a set cannot hold")
        path = storage / f"{name}.memmap"
        size = math.prod(shape) * DTYPES[dtype].itemsize
        data = _read_regular(path, size, f"{meta_path} describes {dtype} {shape}, i.e. {size}")
        key = (*prefix, name)
        arrays[key if len(key) > 1 else key[0]] = (_tensor(data, DTYPES[dtype], shape, path), path)


def _assemble(arrays: dict) -> TensorDict:
    rows = {tuple(value.shape[:1]) for value, _ in arrays.values()}
    if len(rows) != 1:
        detail = ", ".join(f"{path}: {value.shape[0]}" for value, path in arrays.values())
        raise DemonstrationError(f"the arrays of a set must have the same number of rows, got {detail}")
    td = TensorDict({}, batch_size=[rows.pop()[0]])
    for key, (value, _) in arrays.items():
        td.set(key, value)
    return td


def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def json_kind(value) -> str:
    """``[1]`` -> ``"a JSON array"``: what a parsed JSON value is, for error messages."""
    kinds = {dict: "object", list: "array", str: "string", int: "number", float: "number", bool: "boolean"}
    return f"a JSON {kinds.get(type(value), 'null')}"
