"""Every broken demonstration set raises DemonstrationError naming the field."""

import re

import pytest
import torch
from torchrl.data import LazyMemmapStorage, TensorDictReplayBuffer

from ilrl.data.validate import REQUIRED_KEYS, DemonstrationError, validate_demonstrations
from ilrl.envs import DoorsEnv


@pytest.fixture
def td(small_demos):
    """A plain, writable copy of two valid Doors episodes."""
    return small_demos[:].exclude("index").clone()


def test_a_valid_set_passes(td):
    validate_demonstrations(td, DoorsEnv(batch_size=2))
    assert issubclass(DemonstrationError, ValueError)


@pytest.mark.parametrize("key", REQUIRED_KEYS)
def test_missing_key_is_named(td, key):
    with pytest.raises(DemonstrationError, match=re.escape(f"missing required key {key!r}")):
        validate_demonstrations(td.exclude(key))


@pytest.mark.parametrize("key", ["observation", ("next", "observation"), ("next", "reward")])
def test_float64_is_an_error_not_a_cast(td, key):
    td.set(key, td.get(key).double())
    with pytest.raises(DemonstrationError, match="float64") as error:
        validate_demonstrations(td)
    assert repr(key) in str(error.value)


@pytest.mark.parametrize(
    "key, value",
    [
        ("observation", float("nan")),
        (("next", "reward"), float("inf")),
        (("next", "observation"), -float("inf")),
    ],
)
def test_non_finite_values_are_named(td, key, value):
    td.get(key)[5] = value
    with pytest.raises(DemonstrationError, match="NaN or inf") as error:
        validate_demonstrations(td)
    assert repr(key) in str(error.value) and "transition 5" in str(error.value)


def test_next_observation_must_chain_to_the_following_observation(td):
    td["next", "observation"][3, 0] = 7.0
    with pytest.raises(DemonstrationError, match=r"\('next', 'observation'\)\[3\] != 'observation'\[4\]"):
        validate_demonstrations(td)


def test_a_dropped_transition_breaks_the_chain(td):
    gapped = torch.cat([td[:10], td[11:]])
    with pytest.raises(DemonstrationError, match="one more observation than actions"):
        validate_demonstrations(gapped)


def test_done_must_equal_terminated_or_truncated(td):
    td["next", "done"][5] = True
    with pytest.raises(
        DemonstrationError, match=r"\('next', 'done'\) != terminated \| truncated at transition 5"
    ):
        validate_demonstrations(td)


def test_episode_must_end_with_done(td):
    with pytest.raises(DemonstrationError, match="episode 1 does not end with"):
        validate_demonstrations(td[:-1])


def test_done_inside_an_episode_is_an_error(td):
    td["next", "truncated"][5] = True
    td["next", "done"][5] = True
    with pytest.raises(DemonstrationError, match="before its last transition"):
        validate_demonstrations(td)


def test_episodes_must_be_contiguous(td):
    td["episode"][40:50] = 0
    with pytest.raises(DemonstrationError, match="'episode' 0 is not contiguous"):
        validate_demonstrations(td)


def test_empty_sets_are_errors(td):
    with pytest.raises(DemonstrationError, match="empty"):
        validate_demonstrations(td[:0])
    with pytest.raises(DemonstrationError, match="empty"):
        validate_demonstrations(TensorDictReplayBuffer(storage=LazyMemmapStorage(4)))


def test_wrong_dtypes_of_flags_and_ids(td):
    bad_flags = td.clone()
    bad_flags["next", "terminated"] = bad_flags["next", "terminated"].float()
    with pytest.raises(DemonstrationError, match=r"\('next', 'terminated'\) must be bool"):
        validate_demonstrations(bad_flags)
    td["episode"] = td["episode"].int()
    with pytest.raises(DemonstrationError, match="'episode' must be int64"):
        validate_demonstrations(td)


def test_observation_shape_must_match_the_env(td):
    td["observation"] = td["observation"][:, :224]
    td["next", "observation"] = td["next", "observation"][:, :224]
    with pytest.raises(DemonstrationError, match=r"'observation' has shape \(224,\).*\(225,\)"):
        validate_demonstrations(td, DoorsEnv(batch_size=2))


def test_action_outside_the_spec_range(td):
    td["action"][7] = 5
    validate_demonstrations(td)  # without an env nothing says 5 is out of range
    with pytest.raises(DemonstrationError, match=r"'action' at transition 7 \(episode 0\) is 5, outside .*0\.\.4"):
        validate_demonstrations(td, DoorsEnv(batch_size=2))


def test_action_dtype_and_shape_must_match_the_env(td):
    env = DoorsEnv(batch_size=2)
    float_actions = td.clone()
    float_actions["action"] = float_actions["action"].float()
    with pytest.raises(DemonstrationError, match="'action' has dtype torch.float32"):
        validate_demonstrations(float_actions, env)
    td["action"] = td["action"].unsqueeze(-1)
    with pytest.raises(DemonstrationError, match=r"'action' has shape \(1,\)"):
        validate_demonstrations(td, env)


def test_shape_mismatch_between_observation_and_next(td):
    td["next", "observation"] = td["next", "observation"][:, :10]
    with pytest.raises(DemonstrationError, match=r"\('next', 'observation'\) has shape"):
        validate_demonstrations(td)
