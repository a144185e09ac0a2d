"""The off-policy updaters refuse a batch without ("next", "terminated") rather than read ``done``
in its place (a time limit would then cut the critic's bootstrap)."""

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import Bounded

from ilrl.modules import make_actor, make_deterministic_actor, make_state_action_value
from ilrl.rl import SACUpdater, TD3Updater

SPEC = Bounded(-1.0, 1.0, shape=(2,))


def batch(with_terminated: bool) -> TensorDict:
    n = 8
    nxt = {"observation": torch.randn(n, 4), "reward": torch.randn(n, 1), "done": torch.zeros(n, 1, dtype=torch.bool)}
    if with_terminated:
        nxt["terminated"] = torch.zeros(n, 1, dtype=torch.bool)
    return TensorDict({"observation": torch.randn(n, 4), "action": torch.rand(n, 2) * 2 - 1, "next": nxt}, [n])


@pytest.mark.parametrize("direct", [True, False])
def test_sac_needs_terminated(direct):
    updater = SACUpdater(make_actor(4, SPEC), make_state_action_value(4, 2), action_spec=SPEC, direct=direct)
    assert set(updater.update(batch(True))) >= {"loss_actor", "loss_qvalue"}
    with pytest.raises(KeyError, match="terminated"):
        updater.update(batch(False))


@pytest.mark.parametrize("direct", [True, False])
def test_td3_needs_terminated(direct):
    updater = TD3Updater(make_deterministic_actor(4, SPEC), make_state_action_value(4, 2), action_spec=SPEC,
                         direct=direct)
    updater.update(batch(True))
    with pytest.raises(KeyError, match="terminated"):
        updater.update(batch(False))
