"""VectorGymEnv: the same TensorDicts as TorchRL's GymWrapper + DoubleToFloat + StepCounter."""

from functools import partial

import gymnasium as gym
import pytest
import torch
from tensordict.nn import TensorDictModule
from torchrl.collectors import Collector
from torchrl.envs.utils import check_env_specs

from ilrl.envs import make_env
from ilrl.envs.vector import DMControlGymEnv, VectorGymEnv, sync_vector_env, torchrl_vector_env


def torchrl_reference(env_id: str, num_envs: int, seed: int, max_episode_steps: int | None):
    """The path make_env took before VectorGymEnv: TorchRL's wrapper and transforms."""
    if env_id.startswith("dmc:"):
        domain, task = env_id.removeprefix("dmc:").split("-", 1)
        make_one = partial(DMControlGymEnv, domain, task)
    else:
        limit = {} if max_episode_steps is None else {"max_episode_steps": max_episode_steps}
        make_one = partial(gym.make, env_id.removeprefix("gym:"), **limit)
    env = torchrl_vector_env(sync_vector_env(make_one, num_envs), max_episode_steps)
    env.set_seed(seed)
    return env


@pytest.mark.parametrize(("env_id", "max_episode_steps"), [
    ("gym:Hopper-v5", None),         # early terminations, partial resets
    ("gym:HalfCheetah-v5", 40),      # truncations by max_episode_steps
    ("dmc:cheetah-run", 25),
])
# without trajectory ids (what build_collector asks for) the carrier holds tensors only and
# LeanTransformedEnv.step_and_maybe_reset takes its own path; with them, TransformedEnv's
@pytest.mark.parametrize("track_traj_ids", [False, True])
def test_collected_batches_equal_torchrl_wrapper(env_id, max_episode_steps, track_traj_ids):
    reference = torchrl_reference(env_id, 3, 5, max_episode_steps)
    env = make_env(env_id, num_envs=3, seed=5, max_episode_steps=max_episode_steps)
    torch.manual_seed(0)
    weights = torch.randn(reference.observation_spec["observation"].shape[-1], reference.action_spec.shape[-1])
    policy = TensorDictModule(lambda obs: torch.tanh(0.7 * obs @ weights), ["observation"], ["action"])
    ends = 0
    options = dict(frames_per_batch=150, total_frames=450, track_traj_ids=track_traj_ids,
                   auto_register_policy_transforms=False)
    generic_steps = []
    env.step = lambda tensordict: generic_steps.append(1) or type(env).step(env, tensordict)
    for expected, got in zip(Collector(reference, policy, **options), Collector(env, policy, **options), strict=True):
        assert set(got.keys(True, True)) == set(expected.keys(True, True))
        for key in expected.keys(True, True):
            assert torch.equal(got[key], expected[key]), key
        ends += int(got["next", "done"].sum())
    assert ends > 0  # the comparison covered resets
    assert bool(generic_steps) == track_traj_ids
    check_env_specs(env)


def test_device_none_by_default_and_declared_on_request():
    assert make_env("gym:Pendulum-v1", num_envs=2).rollout(2).device is None
    assert make_env("gym:Pendulum-v1", num_envs=2, device="cpu").rollout(2).device == torch.device("cpu")
    assert make_env("doors", num_envs=2).rollout(2).device == torch.device("cpu")


def test_rejects_autoreset_and_non_box_spaces():
    with pytest.raises(ValueError, match="autoreset_mode"):
        VectorGymEnv(gym.vector.SyncVectorEnv([lambda: gym.make("Pendulum-v1")]))
    with pytest.raises(ValueError, match="single_action_space"):
        VectorGymEnv(sync_vector_env(lambda: gym.make("CartPole-v1"), 2))


def test_partial_reset_keeps_running_sub_envs():
    env = make_env("gym:Pendulum-v1", num_envs=3, seed=0)
    state = env.reset()
    state = env.rand_step(state)["next"]
    before = state["observation"].clone()
    state["_reset"] = torch.tensor([[True], [False], [False]])
    after = env.reset(state)
    assert torch.equal(after["observation"][1:], before[1:])
    assert after["step_count"].flatten().tolist() == [0, 1, 1]


def test_step_without_step_count_starts_counting():
    from tensordict import TensorDict

    env = make_env("gym:Pendulum-v1", num_envs=2, seed=0)
    state = env.reset()
    hand_built = TensorDict({"observation": state["observation"], "action": torch.zeros(2, 1)}, [2])
    assert env.step(hand_built)["next", "step_count"].flatten().tolist() == [1, 1]


def test_stepping_the_sub_envs_equals_the_vector_step():
    """VectorGymEnv steps a SyncVectorEnv's sub-envs itself; through SyncVectorEnv.step is the same."""
    rollouts = []
    for direct in (True, False):
        env = VectorGymEnv(sync_vector_env(partial(gym.make, "Hopper-v5"), 3), step_sub_envs=direct)
        env.set_seed(1)
        torch.manual_seed(0)
        rollouts.append(env.rollout(120, break_when_any_done=False))
    assert rollouts[0]["next", "done"].any()  # terminations and partial resets were covered
    for key in rollouts[1].keys(True, True):
        assert torch.equal(rollouts[0][key], rollouts[1][key]), key
