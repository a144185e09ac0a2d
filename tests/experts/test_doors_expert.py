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
