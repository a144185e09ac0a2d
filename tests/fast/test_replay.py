"""stored_sample's read from the storage's TensorDict (ilrl.fast.replay.stored_rows) gives the rows
TorchRL's storage indexing gives (``stored_sample(..., direct=False)``), bitwise."""

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import LazyMemmapStorage, LazyTensorStorage, TensorDictReplayBuffer

from ilrl.data.replay import stored_sample
from ilrl.fast.replay import stored_rows


def transitions(n: int) -> TensorDict:
    terminated = torch.rand(n, 1, generator=torch.Generator().manual_seed(1)) < 0.3
    return TensorDict({
        "observation": torch.randn(n, 3), "action": torch.randint(4, (n,)),
        "next": {"observation": torch.randn(n, 3), "reward": torch.randn(n, 1, dtype=torch.float64),
                 "done": terminated.clone(), "terminated": terminated},
    }, [n])


@pytest.mark.parametrize("keys", [None, ["observation", ("next", "reward")]])
@pytest.mark.parametrize("storage", [LazyTensorStorage, LazyMemmapStorage])
def test_stored_sample_equals_storage_indexing(storage, keys):
    buffer = TensorDictReplayBuffer(storage=storage(40), batch_size=16)
    buffer.extend(transitions(30))  # a partly filled storage: only stored rows can be drawn
    torch.manual_seed(5)
    index, _ = buffer.sampler.sample(buffer.storage, 16)
    expected = buffer.storage[index]
    if keys is not None:
        expected = expected.select(*keys)
    samples = {}
    for direct in (True, False):
        torch.manual_seed(5)
        samples[direct] = stored_sample(buffer, keys=keys, direct=direct)
    for rows in samples.values():
        assert rows.batch_size == expected.batch_size
        assert set(rows.keys(True, True)) == set(expected.keys(True, True))
        for key in expected.keys(True, True):
            assert rows[key].dtype == expected[key].dtype and torch.equal(rows[key], expected[key]), key


def test_stored_rows_leaves_other_indices_to_the_storage():
    storage = LazyTensorStorage(8)
    storage.set(torch.arange(8), transitions(8))
    assert stored_rows(storage, [0, 1]) is None  # not a tensor: the caller indexes the storage
    index = torch.tensor([5, 0, 5])
    assert (stored_rows(storage, index) == storage[index]).all()
