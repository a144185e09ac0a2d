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
from torchrl.data import LazyTensorStorage, TensorStorage
from torchrl.data.replay_buffers import RandomSampler, Storage

from ilrl.data.rows import gather_rows, row_arrays, selects_rows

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
    if type(stored) is TensorDict and selects_rows(stored, index):
        arrays = row_arrays(stored, index, keys)
        if arrays is not None:
            return TensorDict._new_unsafe(arrays, batch_size=index.shape, device=stored.device)
    return gather_rows(stored, index, keys)
