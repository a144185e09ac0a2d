"""SQIL's reward (Reddy et al. 2020): 1 on the expert half of a batch, 0 on the agent half, whatever
reward the rows stored; the absorbing rows after an expert's termination are expert rows."""

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.envs.transforms import AbsorbingStateTransform
from ilrl.imitation import expert_transitions, sqil_sampler
from ilrl.rewards import SQILReward


def transitions(n, value, *, terminal_every=None):
    terminated = torch.zeros(n, 1, dtype=torch.bool)
    if terminal_every:
        terminated[terminal_every - 1::terminal_every] = True
    return TensorDict({
        "observation": torch.full((n, 3), float(value)), "action": torch.zeros(n, 1),
        "next": {"observation": torch.full((n, 3), float(value)), "reward": torch.full((n, 1), -7.0),
                 "done": terminated.clone(), "terminated": terminated},
    }, [n])


def buffer(rows):
    out = TensorDictReplayBuffer(storage=LazyTensorStorage(rows.shape[0]))
    out.extend(rows)
    return out


def test_constant_reward_replaces_the_stored_one_and_keeps_it_for_logging():
    rows = transitions(4, 0.0)
    rows["next", "reward"] = torch.arange(4.0, dtype=torch.float64).unsqueeze(-1)
    out = SQILReward.expert()(rows.clone())
    assert out["next", "reward"].dtype == torch.float64 and (out["next", "reward"] == 1).all()
    assert out["next", "env_reward"].flatten().tolist() == [0.0, 1.0, 2.0, 3.0]
    assert (SQILReward.agent()(rows.clone())["next", "reward"] == 0).all()
    assert "env_reward" not in SQILReward(0.5, env_reward_key=None)(rows.clone())["next"].keys()


@pytest.mark.parametrize("value", ["1", True, None])
def test_a_value_that_is_not_a_number_is_refused(value):
    with pytest.raises(TypeError, match="value must be a number"):
        SQILReward(value)


@pytest.mark.parametrize("batch_size, fraction, n_expert", [(8, 0.5, 4), (7, 0.5, 4), (10, 0.3, 3)])
def test_rewards_per_half_of_the_batch(batch_size, fraction, n_expert):
    """Agent rows (observations 0) first with reward 0, then expert rows (observations 1) with reward 1."""
    sampler = sqil_sampler(buffer(transitions(50, 0.0)), buffer(transitions(20, 1.0)), batch_size=batch_size,
                           expert_fraction=fraction)
    batch = sampler.sample()
    assert batch.shape == (batch_size,)
    from_expert = batch["observation"][:, 0] == 1.0
    assert from_expert.tolist() == [False] * (batch_size - n_expert) + [True] * n_expert
    assert batch["next", "reward"].flatten().tolist() == [0.0] * (batch_size - n_expert) + [1.0] * n_expert
    assert (batch["next", "env_reward"] == -7.0).all()  # what the rows stored, for logging


def test_the_expert_absorbing_rows_are_rewarded_one_and_the_agent_ones_zero():
    absorbing = AbsorbingStateTransform(indicator=1.0)
    _, expert = expert_transitions(transitions(12, 1.0, terminal_every=4), absorbing=absorbing)
    agent = absorbing.absorb(absorbing.add_indicator(transitions(12, 0.0, terminal_every=3)))
    batch = sqil_sampler(buffer(agent), buffer(expert), batch_size=400).sample()
    is_absorbing = batch["absorbing"].flatten()
    reward = batch["next", "reward"].flatten()
    assert is_absorbing[:200].any() and is_absorbing[200:].any()  # both halves drew absorbing rows
    assert (reward[:200] == 0).all() and (reward[200:] == 1).all()
    assert not batch["next", "terminated"].any()  # the absorbing loop bootstraps: 1 / (1 - γ) for the expert's
