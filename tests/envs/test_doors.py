"""Doors rules against hand-worked cases (DESIGN.md's exact rules)."""

import math

import pytest
import torch
from tensordict import TensorDict
from torchrl.envs.utils import check_env_specs

from ilrl.envs import DoorsEnv
from ilrl.envs.doors import DOOR_COLUMNS, HORIZON, decode, move, observe, wall_mask

STAY, RIGHT, DOWN, LEFT, UP = range(5)


def reset_at(env, columns):
    return env.reset(TensorDict({"start_column": torch.tensor(columns)}, [len(columns)]))


def step(env, td, actions):
    td["action"] = torch.tensor(actions)
    out = env.step(td)
    return out, env.step_mdp(out) if hasattr(env, "step_mdp") else out["next"]


def test_specs_pass_torchrl_check():
    check_env_specs(DoorsEnv(batch_size=7))
    check_env_specs(DoorsEnv(batch_size=3, multimodal=True))


def test_wall_has_doors_at_4_9_14():
    mask = wall_mask()
    assert mask.sum() == 15 - 3
    assert [c for c in range(15) if not mask[7, c]] == list(DOOR_COLUMNS) == [4, 9, 14]
    assert mask[[r for r in range(15) if r != 7]].sum() == 0


def test_action_deltas_and_blocking():
    pos = torch.tensor([[10, 5]] * 5)
    assert move(pos, torch.arange(5)).tolist() == [[10, 5], [10, 6], [11, 5], [10, 4], [9, 5]]
    # into the wall (row 7, column 5 is wall) and off the grid: stay
    assert move(torch.tensor([[8, 5]]), torch.tensor([UP])).tolist() == [[8, 5]]
    assert move(torch.tensor([[8, 4]]), torch.tensor([UP])).tolist() == [[7, 4]]  # a door
    assert move(torch.tensor([[14, 0]]), torch.tensor([DOWN])).tolist() == [[14, 0]]
    assert move(torch.tensor([[0, 14]]), torch.tensor([RIGHT])).tolist() == [[0, 14]]
    assert move(torch.tensor([[0, 0]]), torch.tensor([LEFT])).tolist() == [[0, 0]]
    assert move(torch.tensor([[0, 0]]), torch.tensor([UP])).tolist() == [[0, 0]]
    # sideways inside a door row moves into the wall: blocked
    assert move(torch.tensor([[7, 4]]), torch.tensor([RIGHT])).tolist() == [[7, 4]]


def test_reward_is_distance_decrease():
    env = DoorsEnv(batch_size=2)
    td = reset_at(env, [2, 2])  # start (14, 2), goal (0, 12)
    out, _ = step(env, td, [UP, LEFT])
    reward = out["next", "reward"].squeeze(-1)
    start = math.hypot(14, 10)
    assert reward[0].item() == pytest.approx(start - math.hypot(13, 10), abs=1e-5)
    assert reward[1].item() == pytest.approx(start - math.hypot(14, 11), abs=1e-5)


def test_observation_marks_start_agent_and_walls():
    env = DoorsEnv(batch_size=1)
    td = reset_at(env, [3])
    grid = td["observation"].view(15, 15)
    assert grid[14, 3] == 2 and (grid == 1).sum() == 0  # on its start cell the agent shows 2
    assert (grid == -1).sum() == 12 and grid[7, 4] == 0
    out, nxt = step(env, td, [UP])
    grid = nxt["observation"].view(15, 15)
    assert grid[14, 3] == 2 and grid[13, 3] == 1 and (grid == 1).sum() == 1
    position, start = decode(nxt["observation"])
    assert position.tolist() == [[13, 3]] and start.tolist() == [3]
    assert torch.equal(observe(torch.tensor([[13, 3]]), torch.tensor([3])), nxt["observation"])


def test_horizon_truncates_never_terminates():
    env = DoorsEnv(batch_size=4)
    rollout = env.rollout(HORIZON, auto_reset=True)
    assert rollout.shape == (4, HORIZON)
    truncated = rollout["next", "truncated"].squeeze(-1)
    assert not truncated[:, :-1].any() and truncated[:, -1].all()
    assert not rollout["next", "terminated"].any()
    assert torch.equal(rollout["next", "done"], rollout["next", "truncated"])
    assert rollout["next", "step_count"][:, -1].eq(HORIZON).all()


def test_seeding_and_start_column_option():
    a = DoorsEnv(batch_size=64, seed=3).reset()["start_column"]
    b = DoorsEnv(batch_size=64, seed=3).reset()["start_column"]
    c = DoorsEnv(batch_size=64, seed=4).reset()["start_column"]
    assert torch.equal(a, b) and not torch.equal(a, c)
    assert DoorsEnv(batch_size=5, start_column=6).reset()["start_column"].eq(6).all()
    with pytest.raises(ValueError, match="start_column"):
        DoorsEnv(start_column=15)


def test_multimodal_exposes_a_door_per_episode():
    env = DoorsEnv(batch_size=300, multimodal=True, seed=0)
    door = env.reset()["door"]
    assert set(door.tolist()) == {0, 1, 2}
    rollout = env.rollout(5)
    assert (rollout["door"] == rollout["door"][:, :1]).all()  # fixed through the episode


def test_partial_reset_keeps_other_envs():
    env = DoorsEnv(batch_size=3)
    td = reset_at(env, [0, 5, 10])
    _, nxt = step(env, td, [UP, UP, UP])
    nxt["_reset"] = torch.tensor([[True], [False], [False]])
    after = env.reset(nxt)
    assert after["position"].tolist()[1:] == [[13, 5], [13, 10]]
    assert after["step_count"].squeeze(-1).tolist() == [0, 1, 1]


def test_large_batch_steps_as_tensors():
    env = DoorsEnv(batch_size=4096)
    rollout = env.rollout(3)
    assert rollout.shape == (4096, 3)


def free_states():
    """(position [N, 2], start column [N]) of every state: the agent on a free cell, any start."""
    cells = torch.cartesian_prod(torch.arange(15), torch.arange(15))
    cells = cells[~wall_mask()[cells[:, 0], cells[:, 1]]]
    return cells.repeat(15, 1), torch.arange(15).repeat_interleave(len(cells))


def test_decode_inverts_observe_on_every_state():
    from ilrl.envs.doors import _CELL_POSITION, _decode_cells

    position, start = free_states()
    observation = observe(position, start)
    for obs in (observation, observation.to(torch.int8), observation.view(15, -1, 225)):
        got_position, got_start = decode(obs)
        assert torch.equal(got_position.reshape(-1, 2), position) and torch.equal(got_start.flatten(), start)
        cell, got_start = _decode_cells(obs)  # DoorsExpert's decoding
        assert torch.equal(_CELL_POSITION[cell].reshape(-1, 2), position) and torch.equal(got_start.flatten(), start)


def test_step_tables_follow_move_and_distance():
    from ilrl.envs import doors

    position, start = free_states()
    for action in range(5):
        moved = move(position, torch.full_like(start, action))
        cell = position[:, 0] * 15 + position[:, 1]
        assert torch.equal(doors._NEXT_CELL[cell * 5 + action], moved[:, 0] * 15 + moved[:, 1])
        goal = torch.stack([torch.zeros_like(start), 14 - start], -1).float()
        reward = (position.float() - goal).norm(dim=-1) - (moved.float() - goal).norm(dim=-1)
        assert torch.equal(doors._REWARD[(start * 225 + cell) * 5 + action], reward)


def test_int8_observation_holds_the_same_cells():
    from ilrl.experts import DoorsExpert
    from ilrl.modules import make_doors_encoder

    compact, full = (DoorsEnv(batch_size=16, multimodal=True, observation_dtype=dtype) for dtype in (torch.int8, torch.float32))
    check_env_specs(DoorsEnv(batch_size=2, observation_dtype=torch.int8))
    for policy in (None, DoorsExpert(door="from_env")):
        torch.manual_seed(0)
        a = compact.rollout(40, policy, break_when_any_done=False)
        torch.manual_seed(0)
        b = full.rollout(40, policy, break_when_any_done=False)
        assert a["observation"].dtype == torch.int8 and torch.equal(a["observation"].float(), b["observation"])
        for key in b.keys(True, True):
            if key[-1] != "observation":
                assert torch.equal(a[key], b[key]), key
    for encoding in ("egocentric", "egocentric_position", "position"):
        encoder = make_doors_encoder(encoding)
        assert torch.equal(encoder(a["observation"]), encoder(b["observation"])), encoding
    with pytest.raises(ValueError, match="observation_dtype"):
        DoorsEnv(observation_dtype=torch.float64)
