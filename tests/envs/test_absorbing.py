"""Absorbing states: added after termination only, never after truncation; sample-time rewards."""

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs.utils import check_env_specs

import ilrl.envs
from ilrl.data import keys
from ilrl.envs import ABSORBING, NEXT_ABSORBING, AbsorbingStateTransform, make_env
from ilrl.envs.transforms import DEFAULT_INDICATOR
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
    assert out["next", "observation"][1].tolist() == [0.0, 0.0, 10.0]
    assert out["next", "observation"][2].tolist() == [5.0, 6.0, 0.0]  # truncated: a real next state
    assert out["observation"][3].tolist() == [0.0, 0.0, 10.0] == out["next", "observation"][3].tolist()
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


def test_default_indicator_is_the_gradient_penalty_one():
    # 10, not the paper's 1: far enough from every real state for a gradient-penalised
    # discriminator to rate the absorbing state below them (the class docstring).
    assert DEFAULT_INDICATOR == 10.0 == AbsorbingStateTransform().indicator


def test_absorbing_keys_are_exported_from_ilrl_envs():
    assert {"ABSORBING", "NEXT_ABSORBING", "AbsorbingStateTransform"} <= set(ilrl.envs.__all__)
    assert ABSORBING == keys.ABSORBING and NEXT_ABSORBING == keys.NEXT_ABSORBING == (keys.NEXT, ABSORBING)


@pytest.mark.parametrize("shape", [(6,), (1, 6), (2, 3)], ids=["N", "1xT", "BxT"])
def test_absorb_and_add_indicator_take_any_batch_shape(shape):
    # Terminated rows 1 and 4 (row-major), truncated row 5: the same rows whatever the batch shape.
    flat = transitions([False, True, False, False, True, False], [False, False, False, False, False, True])
    batch = flat.reshape(shape)
    absorbing = AbsorbingStateTransform()
    with_indicator = absorbing.add_indicator(batch)
    assert with_indicator.batch_size == torch.Size(shape)
    assert with_indicator["observation"].shape == (*shape, 3) == with_indicator["next", "observation"].shape
    assert with_indicator["observation"][..., -1].eq(0).all()
    out = absorbing.absorb(with_indicator)
    expected = absorbing.absorb(absorbing.add_indicator(flat))
    assert out.batch_size == (8,)  # 6 transitions and 2 absorbing self-loops, flattened
    for key in expected.keys(True, True):
        assert torch.equal(out[key], expected[key]), key
    assert out[NEXT_ABSORBING].squeeze(-1).tolist() == [False, True, False, False, True, False, True, True]
    assert out[ABSORBING].squeeze(-1).tolist() == [False] * 6 + [True, True]
    assert out["next", "observation"][1].tolist() == [0.0, 0.0, 10.0] == out["observation"][7].tolist()
    assert not out["next", "terminated"].any()


@pytest.mark.parametrize("num_envs", [1, 3])
def test_absorb_takes_a_collector_batch(num_envs):
    from torchrl.collectors import Collector

    from ilrl.envs.goal_chain import GoalChainExpert

    env = make_env("goal-chain", num_envs=num_envs, seed=0)
    env.append_transform(AbsorbingStateTransform())
    frames = 20 * num_envs
    collector = Collector(env, GoalChainExpert(), frames_per_batch=frames, total_frames=frames,
                          auto_register_policy_transforms=False)
    batch = next(iter(collector))
    collector.shutdown()
    assert batch.batch_size == (num_envs, 20)  # [1, T] or [B, T]
    n_terminated = int(batch["next", "terminated"].sum())
    assert n_terminated > 0  # the full-speed expert reaches the goal in under 20 steps
    out = AbsorbingStateTransform().absorb(batch)
    assert out.batch_size == (frames + n_terminated,)
    assert int(out[ABSORBING].sum()) == n_terminated and int(out[NEXT_ABSORBING].sum()) == 2 * n_terminated
    assert out["observation"][-n_terminated:, -1].eq(DEFAULT_INDICATOR).all()
