"""A replay buffer's rows read straight from its storage's TensorDict (:func:`stored_rows`), what
:func:`~ilrl.data.replay.stored_sample` reads by default. The stock path is
``stored_sample(..., direct=False)``: TorchRL's ``buffer.storage[index]`` (then ``select``).
``tests/fast/test_replay.py`` checks the rows are bitwise the same. It reads the storage's private
``_storage`` TensorDict, which is why it lives here.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict import NestedKey, TensorDictBase
from torchrl.data.replay_buffers import Storage

from ilrl.data.rows import gather_rows


def stored_rows(storage: Storage, index, keys: Sequence[NestedKey] | None = None) -> TensorDictBase | None:
    """``storage[index]`` (only ``keys``, if given) by one ``index_select`` per field of the
    storage's TensorDict (:func:`~ilrl.data.rows.gather_rows`), without the storage's indexing
    cost; ``None`` where the storage holds no TensorDict or ``index`` is not a tensor (the caller
    then indexes the storage itself).

    Example:
        >>> from tensordict import TensorDict
        >>> from torchrl.data import LazyTensorStorage
        >>> storage = LazyTensorStorage(4)
        >>> storage.set(torch.arange(4), TensorDict({"x": torch.arange(4.0)}, [4]))
        >>> index = torch.tensor([3, 1])
        >>> bool((stored_rows(storage, index) == storage[index]).all())
        True
    """
    stored = getattr(storage, "_storage", None)
    if isinstance(stored, TensorDictBase) and isinstance(index, torch.Tensor):
        return gather_rows(stored, index, keys)  # the rows storage[index] returns, without its indexing cost
    return None
