"""Row gathering for minibatches: ``gather_rows(td, index)`` is ``td[index]``, faster.

TensorDict indexing with an index tensor costs more per leaf than the tensors' own ``index_select``
(advanced indexing plus the TensorDict's per-key bookkeeping), a noticeable share of a small
update on a replay batch (see BENCHMARKS.md, DAC). Same rows, dtypes and values, bit for bit.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from tensordict import NestedKey, TensorDict, TensorDictBase, is_tensor_collection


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
    if selects_rows(td, index) and _plain_tensors(td):
        if keys is None:
            return _gather(td, index)
        rows = TensorDict({}, batch_size=index.shape, device=td.device)
        for key in keys:
            rows.set(key, td.get(key).index_select(0, index))
        return rows
    return td[index] if keys is None else td[index].select(*keys)


def selects_rows(td: TensorDictBase, index) -> bool:
    """Whether ``index`` picks rows of ``td`` by ``index_select``: a 1-D integer tensor, and ``td``
    of one batch dimension."""
    return (isinstance(index, torch.Tensor) and index.ndim == 1 and not index.is_floating_point()
            and index.dtype != torch.bool and td.batch_dims == 1)


def _plain_tensors(td) -> bool:
    """A plain TensorDict of tensors whose nested TensorDicts have one batch dimension too (a
    nested one of more keeps them in ``td[index]``: that layout is left to TensorDict indexing)."""
    return type(td) is TensorDict and td.batch_dims == 1 and all(
        _plain_tensors(value) if is_tensor_collection(value) else isinstance(value, torch.Tensor)
        for value in td.values())


def _gather(td: TensorDict, index: torch.Tensor) -> TensorDict:
    return TensorDict({key: _gather(value, index) if isinstance(value, TensorDict) else value.index_select(0, index)
                       for key, value in td.items()}, batch_size=index.shape, device=td.device)
