"""make_env: specs, dtypes, termination vs truncation, seeding, normalizer wiring, bad ids."""

import pytest
import torch
from torchrl.envs import check_env_specs

from ilrl.data.normalize import ObservationNormalizer
from ilrl.envs.make import make_env


def zero_action(env):
    """A policy writing zero actions: it keeps Hopper standing for many steps (no early termination)."""
    return lambda td: td.set("action", torch.zeros(env.action_spec.shape))


@pytest.mark.parametrize(
    "env_id, num_envs",
    [
        ("doors", 1),
        ("doors-multimodal", 3),
        ("gym:Pendulum-v1", 1),
        ("gym:HalfCheetah-v5", 1),
        ("gym:HalfCheetah-v5", 4),
        ("gym:Hopper-v5", 2),
        ("dmc:cheetah-run", 1),
        ("dmc:cheetah-run", 2),
    ],
)
def test_specs_dtypes_and_batch(env_id, num_envs):
    env = make_env(env_id, num_envs=num_envs, seed=0)
    check_env_specs(env, seed=0)
    assert env.batch_size == torch.Size([num_envs])
    rollout = env.rollout(5, break_when_any_done=False)
    assert rollout.batch_size == torch.Size([num_envs, 5])
    assert rollout["observation"].dtype == torch.float32
    assert rollout["next", "observation"].dtype == torch.float32
    assert rollout["next", "reward"].dtype == torch.float32
    for name in ("done", "terminated", "truncated"):
        assert rollout["next", name].shape == (num_envs, 5, 1)
    assert rollout["next", "step_count"][:, -1].eq(5).all()


def test_doors_kwargs_are_forwarded():
    rollout = make_env("doors", num_envs=3, start_column=5).rollout(2)
    assert rollout["start_column"].eq(5).all()
    assert "door" in make_env("doors-multimodal", num_envs=2).reset().keys()
    assert "door" not in make_env("doors", num_envs=2).reset().keys()


def test_hopper_termination_is_not_truncation():
    torch.manual_seed(0)
    env = make_env("gym:Hopper-v5", num_envs=4, seed=0)
    rollout = env.rollout(150, break_when_any_done=False)  # random actions topple Hopper in ~20 steps
    terminated = rollout["next", "terminated"].squeeze(-1)
    truncated = rollout["next", "truncated"].squeeze(-1)
    done = rollout["next", "done"].squeeze(-1)
    assert terminated.any()
    assert not truncated[terminated].any()
    assert torch.equal(done, terminated | truncated)
    # The sub-env that terminated was reset, the others carried on.
    env_index, step = terminated[:, :-1].nonzero()[0].tolist()
    assert rollout["step_count"][env_index, step + 1].item() == 0
    assert not torch.equal(
        rollout["observation"][env_index, step + 1], rollout["next", "observation"][env_index, step]
    )
    carried_on = ~done[:, :-1]
    continued = (rollout["observation"][:, 1:] == rollout["next", "observation"][:, :-1]).all(-1)
    assert continued[carried_on].all()


def test_max_episode_steps_truncates_without_terminating():
    env = make_env("gym:Hopper-v5", num_envs=2, seed=0, max_episode_steps=5)
    rollout = env.rollout(12, policy=zero_action(env), break_when_any_done=False)
    truncated = rollout["next", "truncated"].squeeze(-1)
    expected = torch.zeros(2, 12, dtype=torch.bool)
    expected[:, [4, 9]] = True
    assert torch.equal(truncated, expected)
    assert not rollout["next", "terminated"].any()
    assert rollout["step_count"][:, 5].eq(0).all()


def test_dmc_time_limit_is_truncation():
    # time_limit is forwarded to the dm-control task: 0.05 s of 0.01 s control steps = 5 steps.
    env = make_env("dmc:cheetah-run", num_envs=2, seed=0, time_limit=0.05)
    rollout = env.rollout(12, break_when_any_done=False)
    truncated = rollout["next", "truncated"].squeeze(-1)
    assert truncated[:, [4, 9]].all() and truncated.sum() == 4
    assert not rollout["next", "terminated"].any()


def test_dmc_default_episode_is_1000_steps():
    env = make_env("dmc:cheetah-run", seed=0)
    rollout = env.rollout(1000, break_when_any_done=False)  # ~1.5 s
    truncated = rollout["next", "truncated"].squeeze()
    assert truncated.nonzero().squeeze(-1).tolist() == [999]
    assert not rollout["next", "terminated"].any()
    assert rollout["next", "step_count"][0, -1].item() == 1000


@pytest.mark.parametrize("env_id", ["doors", "gym:Hopper-v5", "gym:Pendulum-v1", "dmc:cheetah-run"])
def test_same_seed_same_rollout(env_id):
    def rollout(seed):
        torch.manual_seed(123)  # random actions come from torch's generator
        return make_env(env_id, num_envs=2, seed=seed).rollout(20, break_when_any_done=False)

    first, second, other = rollout(7), rollout(7), rollout(8)
    assert (first == second).all()
    if env_id != "doors":  # Doors draws start columns; 2 envs x 15 columns can coincide
        assert not torch.equal(first["observation"], other["observation"])
        # Sub-envs get different seeds (seed + i), so they do not start alike.
        assert not torch.equal(first["observation"][0, 0], first["observation"][1, 0])


def test_normalizer_is_the_last_transform():
    normalizer = ObservationNormalizer(torch.full((225,), 0.5), torch.full((225,), 2.0))
    always_up = lambda td: td.set("action", torch.full((3,), 4))  # noqa: E731
    raw = make_env("doors", num_envs=3, seed=0).rollout(4, policy=always_up)
    env = make_env("doors", num_envs=3, seed=0, normalizer=normalizer)
    normed = env.rollout(4, policy=always_up)
    assert torch.equal(normed["observation"], normalizer.normalize(raw["observation"]))
    assert torch.equal(normed["next", "observation"], normalizer.normalize(raw["next", "observation"]))
    check_env_specs(env)


@pytest.mark.parametrize("env_id", ["atari:Pong", "gym:", "dmc:cheetah", "Hopper-v5", "door"])
def test_unknown_id_lists_accepted_forms(env_id):
    with pytest.raises(ValueError, match="accepted forms.*doors.*gym:.*dmc:"):
        make_env(env_id)


def test_bad_arguments():
    with pytest.raises(ValueError, match="32 steps"):
        make_env("doors", max_episode_steps=10)
    with pytest.raises(ValueError, match="num_envs"):
        make_env("doors", num_envs=0)
    with pytest.raises(ValueError, match="pixel"):
        make_env("doors", from_pixels=True)
