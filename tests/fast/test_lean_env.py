"""LeanTransformedEnv, make_env's wrapper of gym and dm-control envs, gives what TorchRL's
TransformedEnv gives (``make_env(..., lean=False)``): the same rollouts and collected batches."""

import pytest
import torch
from tensordict.nn import TensorDictModule
from torchrl.collectors import Collector
from torchrl.envs import RewardScaling, TransformedEnv

from ilrl.envs import make_env
from ilrl.fast.envs import LeanTransformedEnv


@pytest.mark.parametrize("env_id", ["gym:Hopper-v5", "dmc:cheetah-run"])
def test_make_env_switch(env_id):
    assert type(make_env(env_id, num_envs=2)) is LeanTransformedEnv
    assert type(make_env(env_id, num_envs=2, lean=False)) is TransformedEnv


@pytest.mark.parametrize("appended", [False, True])
def test_lean_transformed_env_equals_transformed_env(appended):
    """With an empty transform the lean step is taken; with a transform it is TransformedEnv's."""
    rollouts = []
    for lean in (True, False):
        env = make_env("gym:Hopper-v5", num_envs=3, seed=2, lean=lean)
        if appended:
            env.append_transform(RewardScaling(loc=1.0, scale=2.0))
        torch.manual_seed(0)
        rollouts.append(env.rollout(80, break_when_any_done=False))  # through step_and_maybe_reset
    assert rollouts[0]["next", "done"].any()
    assert set(rollouts[0].keys(True, True)) == set(rollouts[1].keys(True, True))
    for key in rollouts[1].keys(True, True):
        assert torch.equal(rollouts[0][key], rollouts[1][key]), key


# without trajectory ids (what build_collector asks for) the carrier holds tensors only and
# LeanTransformedEnv.step_and_maybe_reset takes its own path; with them, TransformedEnv's
@pytest.mark.parametrize("track_traj_ids", [False, True])
def test_collected_batches_equal_transformed_env(track_traj_ids):
    envs = {lean: make_env("gym:HalfCheetah-v5", num_envs=3, seed=5, max_episode_steps=40, lean=lean)
            for lean in (True, False)}
    torch.manual_seed(0)
    weights = torch.randn(envs[False].observation_spec["observation"].shape[-1], envs[False].action_spec.shape[-1])
    policy = TensorDictModule(lambda obs: torch.tanh(0.7 * obs @ weights), ["observation"], ["action"])
    lean_steps = []
    lean = envs[True]
    lean.step = lambda tensordict: lean_steps.append(1) or type(lean).step(lean, tensordict)
    options = dict(frames_per_batch=150, total_frames=450, track_traj_ids=track_traj_ids,
                   auto_register_policy_transforms=False)
    ends = 0
    for expected, got in zip(Collector(envs[False], policy, **options), Collector(lean, policy, **options),
                             strict=True):
        assert set(got.keys(True, True)) == set(expected.keys(True, True))
        for key in expected.keys(True, True):
            assert torch.equal(got[key], expected[key]), key
        ends += int(got["next", "done"].sum())
    assert ends > 0  # the comparison covered resets
    assert bool(lean_steps) == track_traj_ids  # the lean step_and_maybe_reset skips EnvBase.step
