"""stored_sample's draw (ilrl.fast.replay.stored_index) and read from the storage's TensorDict
(ilrl.fast.replay.stored_rows) give the indices and rows of TorchRL's sampler and storage indexing
(``stored_sample(..., direct=False)``), bitwise."""

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import LazyMemmapStorage, LazyTensorStorage, TensorDictReplayBuffer
from torchrl.data.replay_buffers import RandomSampler, SamplerWithoutReplacement

from ilrl.data.replay import stored_sample
from ilrl.fast.replay import stored_index, stored_rows


def transitions(n: int) -> TensorDict:
    terminated = torch.rand(n, 1, generator=torch.Generator().manual_seed(1)) < 0.3
    return TensorDict({
        "observation": torch.randn(n, 3), "action": torch.randint(4, (n,)),
        "next": {"observation": torch.randn(n, 3), "reward": torch.randn(n, 1, dtype=torch.float64),
                 "done": terminated.clone(), "terminated": terminated},
    }, [n])


def same_rows(rows, expected):
    """Bitwise the same TensorDict: entries in the same order, dtypes, values, batch sizes, devices."""
    assert list(rows.keys(True)) == list(expected.keys(True))
    for key in expected.keys(True):
        a, b = rows.get(key), expected.get(key)
        assert type(a) is type(b), key
        if isinstance(b, torch.Tensor):
            assert a.dtype == b.dtype and a.device == b.device and torch.equal(a, b), key
        else:
            assert a.batch_size == b.batch_size and a.device == b.device, key
    assert rows.batch_size == expected.batch_size and rows.device == expected.device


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


@pytest.mark.parametrize("generator", [False, True])
def test_stored_index_draws_the_random_samplers_indices(generator):
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(40), batch_size=16)
    buffer.extend(transitions(30))
    if generator:
        buffer.set_rng(torch.Generator().manual_seed(3))
    draws = {}
    for name in ("fast", "stock"):
        torch.manual_seed(5)
        if generator:
            buffer.storage._rng.manual_seed(3)
        draws[name] = [stored_index(buffer, 16) if name == "fast" else buffer.sampler.sample(buffer.storage, 16)[0]
                       for _ in range(3)]
    for fast, stock in zip(draws["fast"], draws["stock"]):
        assert fast.dtype == stock.dtype and torch.equal(fast, stock)
        assert int(fast.max()) < 30  # only stored rows


class ShiftedSampler(RandomSampler):
    """A RandomSampler subclass drawing other indices: its own sample must run."""

    def sample(self, storage, batch_size):
        index, info = super().sample(storage, batch_size)
        return index.flip(0), info


@pytest.mark.parametrize("sampler", [SamplerWithoutReplacement, ShiftedSampler])
def test_stored_index_leaves_other_samplers_to_themselves(sampler):
    buffers = [TensorDictReplayBuffer(storage=LazyTensorStorage(40), sampler=sampler(), batch_size=8) for _ in "ab"]
    for buffer in buffers:
        buffer.extend(transitions(30))
    torch.manual_seed(2)
    fast = stored_index(buffers[0], 8)
    torch.manual_seed(2)
    stock, _ = buffers[1].sampler.sample(buffers[1].storage, 8)
    assert torch.equal(fast, stock)


@pytest.mark.parametrize("keys", [None, ["observation", ("next", "reward")], [("next", "done"), "action"],
                                  [("next", "observation"), ("next", "terminated")], []])
@pytest.mark.parametrize("storage", [LazyTensorStorage, LazyMemmapStorage])
def test_stored_rows_is_the_storages_rows(storage, keys):
    """Entry order, nested TensorDicts' batch sizes and devices as the stock rows, not only the values."""
    store = storage(40)
    store.set(torch.arange(30), transitions(30))
    index = torch.tensor([29, 0, 7, 7, 12])
    expected = store[index] if keys is None else store[index].select(*keys)
    same_rows(stored_rows(store, index, keys), expected)


def test_stored_rows_falls_back_for_layouts_it_does_not_take():
    data = transitions(6)
    data["next", "info"] = TensorDict({"x": torch.zeros(6, 2)}, [6, 2])  # a nested batch dimension
    store = LazyTensorStorage(6)
    store.set(torch.arange(6), data)
    index = torch.tensor([4, 1])
    same_rows(stored_rows(store, index), store[index])
    same_rows(stored_rows(store, index, [("next", "info", "x"), "observation"]),
              store[index].select(("next", "info", "x"), "observation"))
    with pytest.raises(KeyError):
        stored_rows(store, index, ["missing"])
