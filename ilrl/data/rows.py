"""Row gathering for minibatches: ``gather_rows(td, index)`` is ``td[index]``, faster.

TensorDict indexing with an index tensor costs about 10 µs a leaf more than the tensors' own
``index_select`` (advanced indexing plus the TensorDict's per-key bookkeeping); on a replay batch
that was a tenth of a DAC update (BENCHMARKS.md, DAC). Same rows, dtypes and values, bit for bit.
"""

from __future__ import annotations

import torch
from tensordict import TensorDict, TensorDictBase, is_tensor_collection


def gather_rows(td: TensorDictBase, index: torch.Tensor) -> TensorDictBase:
    """The rows ``index`` (a 1-D integer tensor) of ``td``, equal to ``td[index]``: one
    ``index_select`` per leaf when ``td`` is a plain ``TensorDict`` of tensors with one batch
    dimension, ``td[index]`` itself for anything else (lazy stacks, non-tensor data, other indices).

    Example:
        >>> td = TensorDict({"x": torch.arange(6.0).reshape(3, 2), "next": {"y": torch.arange(3)}}, [3])
        >>> rows = gather_rows(td, torch.tensor([2, 0]))
        >>> rows["x"].tolist(), rows["next", "y"].tolist(), bool((rows == td[torch.tensor([2, 0])]).all())
        ([[4.0, 5.0], [0.0, 1.0]], [2, 0], True)
    """
    if (isinstance(index, torch.Tensor) and index.ndim == 1 and not index.is_floating_point()
            and index.dtype != torch.bool and td.batch_dims == 1 and _plain_tensors(td)):
        return _gather(td, index)
    return td[index]


def _plain_tensors(td) -> bool:
    return type(td) is TensorDict and all(
        _plain_tensors(value) if is_tensor_collection(value) else isinstance(value, torch.Tensor)
        for value in td.values())


def _gather(td: TensorDict, index: torch.Tensor) -> TensorDict:
    return TensorDict({key: _gather(value, index) if isinstance(value, TensorDict) else value.index_select(0, index)
                       for key, value in td.items()}, batch_size=index.shape, device=td.device)
