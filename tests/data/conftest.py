"""Shared fixtures for the demonstration tests: the 15 Doors expert trajectories and a value comparer."""

import pytest
import torch
from tensordict import TensorDict

from ilrl.data.demos import collect_demonstrations
from ilrl.data.validate import as_tensordict
from ilrl.envs import DoorsEnv
from ilrl.experts import DoorsExpert


@pytest.fixture
def doors_env():
    return DoorsEnv(batch_size=15)


@pytest.fixture
def doors_demos(doors_env):
    """Source 001's expert set: one episode per start column, episode i starting at column i."""
    start = TensorDict({"start_column": torch.arange(15)}, [15])
    return collect_demonstrations(doors_env, DoorsExpert(), 15, reset_tensordict=start, env_name="doors")


@pytest.fixture
def small_demos():
    """Two Doors expert episodes (64 transitions), for the cases where size does not matter."""
    return collect_demonstrations(DoorsEnv(batch_size=2), DoorsExpert(), 2, env_name="doors")


def assert_same_transitions(actual, expected):
    """Every field equal in keys, dtype, shape and value (the replay buffer's index aside)."""
    actual, expected = as_tensordict(actual), as_tensordict(expected)
    actual_keys = set(actual.keys(include_nested=True, leaves_only=True))
    expected_keys = set(expected.keys(include_nested=True, leaves_only=True))
    assert actual_keys == expected_keys
    for key in expected_keys:
        torch.testing.assert_close(
            actual.get(key), expected.get(key), rtol=0, atol=0, msg=f"field {key!r} differs"
        )


@pytest.fixture
def assert_same():
    return assert_same_transitions


def rewrite_set_file(folder, name, data: bytes) -> None:
    """Replace ``folder/name`` with ``data`` and record it in the set's manifest, as a consistent
    forgery would: the loader's checks of the content, not of the checksum, must catch it."""
    import hashlib
    import json
    from pathlib import Path

    folder = Path(folder)
    (folder / name).write_bytes(data)
    manifest = json.loads((folder / "manifest.json").read_text())
    entry = manifest["files"].setdefault(name, {})
    entry.update(bytes=len(data), sha256=hashlib.sha256(data).hexdigest())
    (folder / "manifest.json").write_text(json.dumps(manifest))


@pytest.fixture
def rewrite_in_set():
    return rewrite_set_file
