"""Row gathering for minibatches: ``gather_rows(td, index)`` is ``td[index]``, faster.

TensorDict indexing with an index tensor costs more per leaf than the tensors' own ``index_select``
(advanced indexing plus the TensorDict's per-key bookkeeping), a noticeable share of a small
update on a replay batch (see BENCHMARKS.md, DAC). Same rows, dtypes and values, bit for bit.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict import NestedKey, TensorDict, TensorDictBase
from tensordict.utils import unravel_key


def gather_rows(td: TensorDictBase, index: torch.Tensor, keys: Sequence[NestedKey] | None = None) -> TensorDictBase:
    """The rows ``index`` (a 1-D integer tensor) of ``td``, equal to ``td[index]``: one
    ``index_select`` per leaf when ``td`` is a plain ``TensorDict`` of tensors with one batch
    dimension, ``td[index]`` itself for anything else (lazy stacks, non-tensor data, nested batch
    dimensions, other indices).
    ``keys``: only these entries, ``td[index].select(*keys)``. A consumer that reads two of a replay
    buffer's ten fields (DAC's discriminator) then skips the rest; on a large buffer each skipped
    field is 256 random reads that miss the cache.

    Example:
        >>> td = TensorDict({"x": torch.arange(6.0).reshape(3, 2), "next": {"y": torch.arange(3)}}, [3])
        >>> rows = gather_rows(td, torch.tensor([2, 0]))
        >>> rows["x"].tolist(), rows["next", "y"].tolist(), bool((rows == td[torch.tensor([2, 0])]).all())
        ([[4.0, 5.0], [0.0, 1.0]], [2, 0], True)
        >>> list(gather_rows(td, torch.tensor([1]), keys=[("next", "y")]).keys(True, True))
        [('next', 'y')]
    """
    if type(td) is TensorDict and selects_rows(td, index):
        arrays = row_arrays(td, index, keys)
        if arrays is not None:
            return TensorDict(arrays, batch_size=index.shape, device=td.device)
    return td[index] if keys is None else td[index].select(*keys)


def row_arrays(td: TensorDict, index: torch.Tensor, keys: Sequence[NestedKey] | None = None) -> dict | None:
    """The rows ``index`` of a plain ``TensorDict`` of one batch dimension as nested dicts of
    ``index_select``-ed tensors (only ``keys``, if given), ready for a TensorDict constructor;
    ``None`` for a layout left to TensorDict indexing (non-tensor entries, lazy stacks, a nested
    TensorDict of another type or batch shape, a key and an entry below it both asked).

    Example:
        >>> td = TensorDict({"x": torch.arange(3.0), "next": {"y": torch.arange(3)}}, [3])
        >>> row_arrays(td, torch.tensor([2]), keys=[("next", "y")])
        {'next': {'y': tensor([2])}}
    """
    if keys is None:
        return _all_arrays(td, index)
    arrays: dict = {}
    for key in keys:
        value = td.get(key)  # a missing key raises, as td[index].select(key) does
        if not isinstance(value, torch.Tensor):
            return None
        path = unravel_key(key)
        path = (path,) if isinstance(path, str) else path
        node = arrays
        for depth, name in enumerate(path[:-1], 1):
            parent = td.get(path[:depth])
            if type(parent) is not TensorDict or parent.batch_dims != 1:
                return None
            node = node.setdefault(name, {})
            if not isinstance(node, dict):
                return None
        if isinstance(node.get(path[-1]), dict):
            return None
        node[path[-1]] = value.index_select(0, index)
    return arrays


def selects_rows(td: TensorDictBase, index) -> bool:
    """Whether ``index`` picks rows of ``td`` by ``index_select``: a 1-D integer tensor, and ``td``
    of one batch dimension."""
    return (isinstance(index, torch.Tensor) and index.ndim == 1 and not index.is_floating_point()
            and index.dtype != torch.bool and td.batch_dims == 1)


def _all_arrays(td: TensorDict, index: torch.Tensor) -> dict | None:
    arrays = {}
    for key, value in td.items():
        if isinstance(value, torch.Tensor):
            arrays[key] = value.index_select(0, index)
        elif type(value) is TensorDict and value.batch_dims == 1:
            value = _all_arrays(value, index)
            if value is None:
                return None
            arrays[key] = value
        else:
            return None
    return arrays
