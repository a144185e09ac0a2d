"""A replay buffer's rows drawn and read without the buffer's per-call machinery, what
:func:`~ilrl.data.replay.stored_sample` does by default: :func:`stored_index` (the random sampler's
indices) and :func:`stored_rows` (the rows read from the storage's TensorDict). The stock path is
``stored_sample(..., direct=False)``: ``buffer.sampler.sample`` and TorchRL's
``buffer.storage[index]`` (then ``select``). ``tests/fast/test_replay.py`` checks the indices and
the rows are bitwise the same. They read the storage's private ``_storage`` TensorDict and ``_rng``
generator and build the rows with ``TensorDict._new_unsafe``, which is why they live here.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict import NestedKey, TensorDict, TensorDictBase
from tensordict.utils import unravel_key
from torchrl.data import LazyTensorStorage, TensorStorage
from torchrl.data.replay_buffers import RandomSampler, Storage

from ilrl.data.rows import gather_rows, selects_rows

# Storages whose random draw is RandomSampler's torch.randint over len(storage) (ndim 1).
_RANDINT_STORAGES = (LazyTensorStorage, TensorStorage)


def stored_index(buffer, batch_size: int) -> torch.Tensor:
    """``buffer.sampler.sample(buffer.storage, batch_size)[0]``: for a ``RandomSampler`` over a
    one-dimensional tensor storage, the very ``torch.randint`` it draws (the same generator, so the
    same indices), without its ``compile``-disabled wrappers; any other sampler or storage draws
    by itself.

    Example:
        >>> from torchrl.data import TensorDictReplayBuffer
        >>> buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(8), batch_size=4)
        >>> _ = buffer.extend(TensorDict({"x": torch.arange(8.0)}, [8]))
        >>> _ = torch.manual_seed(0); fast = stored_index(buffer, 4)
        >>> _ = torch.manual_seed(0); stock, _ = buffer.sampler.sample(buffer.storage, 4)
        >>> torch.equal(fast, stock)
        True
    """
    sampler, storage = buffer.sampler, buffer.storage
    if type(sampler) is RandomSampler and type(storage) in _RANDINT_STORAGES and storage.ndim == 1:
        size = len(storage)
        if size > 0:  # (an empty storage: the sampler raises its own error)
            return torch.randint(0, size, (batch_size,), generator=storage._rng,
                                 device=getattr(storage, "device", None))
    return sampler.sample(storage, batch_size)[0]


def stored_rows(storage: Storage, index, keys: Sequence[NestedKey] | None = None) -> TensorDictBase | None:
    """``storage[index]`` (only ``keys``, if given): one ``index_select`` per field of the
    storage's TensorDict, the rows put together by ``TensorDict._new_unsafe`` (the constructor's
    per-entry device checks cost more than the reads of a small batch; the fields are read from a
    TensorDict on that device already); :func:`~ilrl.data.rows.gather_rows` for a layout it does
    not take (lazy stacks, non-tensor data, nested batch dimensions); ``None`` where the storage
    holds no TensorDict or ``index`` is not a tensor (the caller then indexes the storage itself).

    Example:
        >>> from torchrl.data import LazyTensorStorage
        >>> storage = LazyTensorStorage(4)
        >>> storage.set(torch.arange(4), TensorDict({"x": torch.arange(4.0)}, [4]))
        >>> index = torch.tensor([3, 1])
        >>> bool((stored_rows(storage, index) == storage[index]).all())
        True
    """
    stored = getattr(storage, "_storage", None)
    if not (isinstance(stored, TensorDictBase) and isinstance(index, torch.Tensor)):
        return None
    rows = None
    if type(stored) is TensorDict and selects_rows(stored, index):
        rows = _all_rows(stored, index, index.shape) if keys is None else _key_rows(stored, index, keys)
    return rows if rows is not None else gather_rows(stored, index, keys)


def _all_rows(td: TensorDict, index: torch.Tensor, batch_size: torch.Size) -> TensorDict | None:
    """``td[index]`` for a TensorDict of tensors and plain sub-TensorDicts of one batch dimension."""
    source = {}
    for key, value in td.items():
        if isinstance(value, torch.Tensor):
            source[key] = value.index_select(0, index)
        elif type(value) is TensorDict and value.batch_dims == 1:
            value = _all_rows(value, index, batch_size)
            if value is None:
                return None
            source[key] = value
        else:
            return None
    return TensorDict._new_unsafe(source, batch_size=batch_size, device=td.device)


def _key_rows(td: TensorDict, index: torch.Tensor, keys: Sequence[NestedKey]) -> TensorDict | None:
    """``td[index].select(*keys)``, the nested entries under plain sub-TensorDicts as ``set`` makes them."""
    source: dict = {}
    for key in keys:
        value = td.get(key)  # a missing key raises here, as gather_rows does
        if not isinstance(value, torch.Tensor):
            return None
        path = unravel_key(key)
        path = (path,) if isinstance(path, str) else path
        node = source
        for depth, name in enumerate(path[:-1], 1):
            parent = td.get(path[:depth])
            if type(parent) is not TensorDict or parent.batch_dims != 1:
                return None
            node = node.setdefault(name, {})
            if not isinstance(node, dict):  # a key and an entry below it: leave it to gather_rows
                return None
        if isinstance(node.get(path[-1]), dict):
            return None
        node[path[-1]] = value.index_select(0, index)
    return TensorDict._new_unsafe(source, batch_size=index.shape, device=td.device)
