"""The Doors grid as a tabular MDP (ilrl.tabular.doors) against the batched DoorsEnv, and MaxEnt IRL on it."""

import pytest
import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModuleBase

from ilrl.data import keys
from ilrl.envs import DoorsEnv, doors
from ilrl.evaluation import rollout_returns
from ilrl.experts import DoorsExpert
from ilrl.tabular.doors import (
    N_STATES,
    doors_demonstrations,
    doors_features,
    doors_mdp,
    maxent_doors,
    next_states,
    start_states,
    start_values,
    state_coordinates,
    state_index,
)


class TablePolicy(TensorDictModuleBase):
    """Plays ``table[state]`` on DoorsEnv, the state decoded from the observation."""

    in_keys = [keys.OBSERVATION]
    out_keys = [keys.ACTION]

    def __init__(self, table):
        super().__init__()
        self.table = table

    def forward(self, tensordict):
        position, start = doors.decode(tensordict[keys.OBSERVATION])
        tensordict.set(keys.ACTION, self.table[state_index(position[..., 0], position[..., 1], start)])
        return tensordict


def env_returns(policy):
    """One DoorsEnv episode per start column (the evaluation protocol), returns as float64 [15]."""
    start = TensorDict({keys.START_COLUMN: torch.arange(doors.SIZE)}, [doors.SIZE])
    returns, _ = rollout_returns(policy, DoorsEnv(batch_size=doors.SIZE), doors.SIZE, reset_tensordict=start)
    return returns.double()


def test_state_index_round_trip_and_start_states():
    row, column, start = state_coordinates(torch.arange(N_STATES))
    assert torch.equal(state_index(row, column, start), torch.arange(N_STATES))
    assert torch.equal(state_coordinates(start_states())[2], torch.arange(15))
    mdp = doors_mdp()
    assert mdp.is_sparse and (mdp.n_states, mdp.n_actions, mdp.horizon) == (3375, 5, 32)
    torch.testing.assert_close(mdp.rho[start_states()], torch.full((15,), 1 / 15, dtype=torch.float64))


def test_exact_value_of_the_scripted_expert_is_16_33():
    mdp = doors_mdp()
    values = start_values(mdp, mdp.expert_policy)
    assert round(float(values.mean()), 2) == 16.33 and round(float(values.std(unbiased=False)), 2) == 1.97
    assert mdp.value(mdp.expert_policy) == pytest.approx(float(values.mean()), abs=1e-12)
    torch.testing.assert_close(values, env_returns(DoorsExpert()), atol=1e-5, rtol=0)  # float32 env rewards


def test_tabular_mdp_matches_the_env_off_the_expert_path():
    # random deterministic policies visit walls, edges and the goal's surroundings
    mdp = doors_mdp()
    for seed in range(3):
        table = torch.randint(5, (N_STATES,), generator=torch.Generator().manual_seed(seed))
        policy = torch.nn.functional.one_hot(table, 5).double()
        torch.testing.assert_close(start_values(mdp, policy), env_returns(TablePolicy(table)), atol=1e-4, rtol=0)


def test_moves_never_enter_the_wall():
    row, column, _ = state_coordinates(torch.arange(N_STATES))
    outside = ~doors.wall_mask()[row, column]  # wall cells are states too, but unreachable
    row, column, _ = state_coordinates(next_states()[outside].reshape(-1))
    assert not doors.wall_mask()[row, column].any()


def test_demonstrations_follow_the_mdp_and_the_expert():
    mdp = doors_mdp()
    data, lengths = doors_demonstrations(240)
    assert lengths.tolist() == [32] * 7 + [16] and int(lengths.sum()) == 240
    assert torch.equal(data.states[:, 0], start_states()[:8])
    successors = next_states()
    for i, length in enumerate(lengths.tolist()):
        states, actions = data.states[i], data.actions[i]
        assert (mdp.expert_policy[0, states[:length], actions[:length]] == 1).all()
        end = min(length + 1, 32)
        assert torch.equal(successors[states[: end - 1], actions[: end - 1]], states[1:end])


def test_features_shapes_and_names():
    assert doors_features("goal_offset").shape == (N_STATES * 5, 435)
    assert (doors_features().sum(1) == 2).all()  # one cell and one goal offset per (s, a)
    with pytest.raises(ValueError, match="features"):
        doors_features("distance")


def test_maxent_doors_quick_run():
    metrics = maxent_doors(n_iterations=15)
    assert metrics["n_episodes"] == 15 and len(metrics["returns"]) == 15 and metrics["n_transitions"] == 240
    assert metrics["return_std"] >= 0 and metrics["deterministic"]
    assert metrics["random_return"] < metrics["return_mean"] <= metrics["expert_return"] + 1e-6
    assert metrics["wall_time_s"] > 0
    assert set(metrics) >= {"return_mean", "return_std", "normalized_return", "greedy_return_mean", "feature_gap"}
