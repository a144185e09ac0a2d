import pytest
import torch
from tensordict import TensorDict

from ilrl.envs import DoorsEnv
from ilrl.evaluation import evaluate
from ilrl.experts import DoorsExpert, doors_expert_action


def test_expert_scores_source_001_figure():
    metrics = evaluate(DoorsExpert(), DoorsEnv())
    assert metrics["n_episodes"] == 15
    assert metrics["return_mean"] == pytest.approx(16.33, abs=0.005)
    assert metrics["return_std"] == pytest.approx(1.97, abs=0.005)


def test_expert_rules_hand_worked():
    # From (14, 0): target door (7, 4), direction (-7, 4): up is closer than right.
    assert doors_expert_action(torch.tensor([[14, 0]]), torch.tensor([0])).item() == 4
    # In a door the target is the goal (0, 14), direction (-7, 10): right would be closest but
    # walks into the wall, so up.
    assert doors_expert_action(torch.tensor([[7, 4]]), torch.tensor([0])).item() == 4
    # Above the wall the same direction gives right.
    assert doors_expert_action(torch.tensor([[6, 4]]), torch.tensor([0])).item() == 1
    # Tie (45 degrees) picks the lowest index: right (1) before up (4).
    assert doors_expert_action(torch.tensor([[5, 9]]), torch.tensor([0])).item() == 1  # goal (0,14): (-5, 5)
    # At the goal it stays.
    assert doors_expert_action(torch.tensor([[0, 14]]), torch.tensor([0])).item() == 0
    # Under the wall, right next to a door column, it never moves into the wall.
    action = doors_expert_action(torch.tensor([[8, 5]]), torch.tensor([5]))
    assert action.item() == 3  # left, toward door column 4


def test_pinned_door_goes_through_it():
    env = DoorsEnv(batch_size=15)
    for door, column in enumerate((4, 9, 14)):
        td = env.reset(TensorDict({"start_column": torch.arange(15)}, [15]))
        rollout = env.rollout(32, DoorsExpert(door=door), auto_reset=False, tensordict=td)
        on_wall_row = rollout["position"][..., 0] == 7
        assert (rollout["position"][..., 1][on_wall_row] == column).all()
        assert on_wall_row.any(-1).all()


def test_from_env_door_and_bad_door():
    env = DoorsEnv(batch_size=30, multimodal=True)
    rollout = env.rollout(32, DoorsExpert(door="from_env"), auto_reset=False, tensordict=env.reset())
    columns = torch.tensor([4, 9, 14])[rollout["door"][:, 0]]
    crossing = rollout["position"][..., 0] == 7
    for i in range(30):
        assert (rollout["position"][i, :, 1][crossing[i]] == columns[i]).all()
    with pytest.raises(ValueError, match="door"):
        DoorsExpert(door=3)


def test_table_expert_is_the_rule_on_every_state():
    """DoorsExpert reads doors_expert_action from a table of every state; each state alone gives it."""
    from ilrl.envs.doors import observe, wall_mask

    cells = torch.cartesian_prod(torch.arange(15), torch.arange(15))
    cells = cells[~wall_mask()[cells[:, 0], cells[:, 1]]]
    position, start = cells.repeat(15, 1), torch.arange(15).repeat_interleave(len(cells))
    observation = observe(position, start)
    door = torch.arange(len(start)) % 3
    for choice in (None, 0, 1, 2, "from_env"):
        pinned = door if choice == "from_env" else None if choice is None else torch.full_like(start, choice)
        got = DoorsExpert(choice)(TensorDict({"observation": observation, "door": door}, [len(start)]))["action"]
        one_by_one = [doors_expert_action(position[i : i + 1], start[i : i + 1], None if pinned is None else pinned[i : i + 1])
                      for i in range(0, len(start), 7)]
        assert torch.equal(got[::7], torch.cat(one_by_one)), choice
        assert torch.equal(got, doors_expert_action(position, start, pinned)), choice
