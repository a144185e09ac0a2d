"""Absorbing states: added after termination only, never after truncation; sample-time rewards."""

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs.utils import check_env_specs

from ilrl.envs import make_env
from ilrl.envs.transforms import AbsorbingStateTransform
from ilrl.modules import make_discriminator
from ilrl.rewards import DiscriminatorReward


def transitions(terminated, truncated):
    n = len(terminated)
    terminated = torch.tensor(terminated).unsqueeze(-1)
    truncated = torch.tensor(truncated).unsqueeze(-1)
    return TensorDict({
        "observation": torch.arange(n * 2.0).view(n, 2), "action": torch.ones(n, 1),
        "next": {"observation": torch.arange(n * 2.0).view(n, 2) + 1, "reward": torch.ones(n, 1),
                 "terminated": terminated, "truncated": truncated, "done": terminated | truncated},
    }, [n])


def test_terminated_gets_an_absorbing_state_truncated_does_not():
    absorbing = AbsorbingStateTransform()
    out = absorbing.absorb(absorbing.add_indicator(transitions([False, True, False], [False, False, True])))
    assert out.shape == (4,)  # one absorbing self-loop, for the terminated transition only
    assert out["next", "observation"][1].tolist() == [0.0, 0.0, 1.0]
    assert out["next", "observation"][2].tolist() == [5.0, 6.0, 0.0]  # truncated: a real next state
    assert out["observation"][3].tolist() == [0.0, 0.0, 1.0] == out["next", "observation"][3].tolist()
    assert not out["next", "terminated"].any()  # bootstraps through the absorbing state
    assert out["next", "truncated"][2].item() and out["next", "done"][2].item()
    assert out["observation"][:3, -1].eq(0).all()
    # Into the absorbing state, and its loop: where SAC's target drops the entropy bonus.
    assert out["next", "absorbing"].squeeze(-1).tolist() == [False, True, False, True]


def test_indicator_value_marks_the_absorbing_state_and_must_be_positive():
    absorbing = AbsorbingStateTransform(indicator=10.0)
    out = absorbing.absorb(absorbing.add_indicator(transitions([True, False], [False, False])))
    assert out["next", "observation"][0].tolist() == [0.0, 0.0, 10.0] == out["observation"][2].tolist()
    assert out["observation"][:2, -1].eq(0).all()  # real states keep the 0 indicator
    with pytest.raises(ValueError, match="indicator"):
        AbsorbingStateTransform(indicator=0.0)


def test_no_termination_leaves_the_batch_alone():
    absorbing = AbsorbingStateTransform()
    batch = absorbing.add_indicator(transitions([False, False], [False, True]))
    assert torch.equal(absorbing.absorb(batch)["next", "observation"], batch["next", "observation"])


def test_env_transform_adds_the_zero_indicator():
    env = make_env("gym:Hopper-v5", num_envs=2, seed=0)
    env.append_transform(AbsorbingStateTransform())
    check_env_specs(env)
    rollout = env.rollout(5, break_when_any_done=False)
    assert rollout["observation"].shape[-1] == 12 and rollout["observation"][..., -1].eq(0).all()


def test_sample_time_rewards_follow_the_discriminator():
    disc = make_discriminator(3, 1, input="state_action")
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(10), batch_size=4,
                                    transform=DiscriminatorReward(disc, reward="airl"))
    absorbing = AbsorbingStateTransform()
    buffer.extend(absorbing.absorb(absorbing.add_indicator(transitions([False] * 4, [False] * 4))))
    before = buffer[:]["next", "reward"].clone()
    with torch.no_grad():
        for p in disc.parameters():
            p.add_(1.0)
    after = buffer[:]["next", "reward"]
    assert not torch.allclose(before, after)  # not frozen at insertion time
