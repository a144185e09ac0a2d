import pytest
import torch
from tensordict import TensorDict

from ilrl.envs import DoorsEnv, make_env
from ilrl.evaluation import UniformRandomPolicy, evaluate, normalized_return, rollout_returns
from ilrl.experts import DoorsExpert


def test_doors_default_is_one_episode_per_start_column():
    metrics = evaluate(DoorsExpert(), make_env("doors", num_envs=4))
    assert metrics["n_episodes"] == 15
    # each start column's return is its initial distance to the goal: sqrt(14² + (14 - 2c)²)
    expected = [((14**2 + (14 - 2 * c) ** 2) ** 0.5) for c in range(15)]
    assert metrics["returns"] == pytest.approx(expected, abs=1e-4)
    assert metrics["normalized_return"] == pytest.approx(1.0)
    assert metrics["imitation_gap"] == pytest.approx(0.0, abs=1e-6)


def test_random_policy_is_the_zero_of_the_normalised_score():
    env = DoorsEnv(batch_size=15)
    start = TensorDict({"start_column": torch.arange(15)}, [15])
    returns, lengths = rollout_returns(UniformRandomPolicy(env.action_spec, torch.Generator().manual_seed(1)), env,
                                       15, reset_tensordict=start)
    assert lengths.eq(32).all() and returns.mean() < 6
    assert normalized_return(2.0, 10.0, 2.0) == 0.0 and normalized_return(10.0, 10.0, 2.0) == 1.0
    with pytest.raises(ValueError):
        normalized_return(1.0, 3.0, 3.0)


def test_episode_count_on_generic_env():
    env = make_env("gym:Pendulum-v1", num_envs=2, seed=0, max_episode_steps=20)
    metrics = evaluate(UniformRandomPolicy(env.action_spec_unbatched), env, n_episodes=3)
    assert metrics["n_episodes"] == 3 and metrics["episode_length_mean"] == 20
    assert metrics["normalized_return"] is None
