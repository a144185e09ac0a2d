"""gather_rows: the rows td[index] gives, on every kind of input."""

import pytest
import torch
from tensordict import LazyStackedTensorDict, TensorDict

from ilrl.data.rows import gather_rows


def nested(n: int = 10) -> TensorDict:
    return TensorDict({"observation": torch.randn(n, 3), "action": torch.randint(5, (n,)),
                       "next": {"done": torch.rand(n, 1) > 0.5, "reward": torch.randn(n, 1)}}, [n])


def assert_same(actual, expected):
    assert actual.batch_size == expected.batch_size
    assert set(actual.keys(True, True)) == set(expected.keys(True, True))
    for key in expected.keys(True, True):
        assert actual[key].dtype == expected[key].dtype and torch.equal(actual[key], expected[key]), key


@pytest.mark.parametrize("index", [torch.tensor([3, 1, 3, 9]), torch.arange(10), torch.tensor([], dtype=torch.long),
                                   torch.tensor([0, 2], dtype=torch.int32)])
def test_equals_tensordict_indexing(index):
    td = nested()
    assert_same(gather_rows(td, index), td[index])


@pytest.mark.parametrize("index", [torch.rand(10) > 0.5, torch.tensor([[0, 1], [2, 3]]), slice(2, 5)])
def test_other_indices_fall_back_to_indexing(index):
    td = nested()
    assert_same(gather_rows(td, index), td[index])


def test_lazy_stacks_and_batched_dims_fall_back():
    stacked = LazyStackedTensorDict.lazy_stack([nested(4), nested(4)], dim=0)  # [2, 4]
    index = torch.tensor([1, 0])
    assert_same(gather_rows(stacked, index), stacked[index])
    two_dims = TensorDict({"x": torch.randn(4, 5)}, [4, 5])
    assert_same(gather_rows(two_dims, index), two_dims[index])
