"""The scripted lane-keeping drivers (source 002): each keeps its lane and scores near 1.5 per step."""

import pytest
import torch

from ilrl.envs import LaneEnv, lane_index, make_env
from ilrl.envs.lane import HORIZON, LANE_CENTRES, TARGET_SPEED
from ilrl.evaluation import evaluate
from ilrl.experts import LaneExpert, expert_demonstrations, lane_expert_action, load_expert


@pytest.mark.parametrize("lane", [0, 1])
def test_expert_keeps_its_lane_and_scores_near_the_maximum(lane):
    env = LaneEnv(batch_size=200, drivable="road", multimodal=True, lane=lane, start_y=LANE_CENTRES[lane], seed=1)
    rollout = env.rollout(HORIZON, LaneExpert(lane=lane), break_when_any_done=False)
    in_lane = lane_index(rollout["next", "pose"]) == lane
    assert in_lane.float().mean() >= 0.99
    returns = rollout["next", "reward"].sum((1, 2))
    assert returns.min() >= 0.99 * 1.5 * HORIZON
    assert not rollout["next", "terminated"].any()


def test_right_lane_expert_on_source_002_task():
    metrics = evaluate(load_expert("lane"), make_env("lane", num_envs=100, seed=2), 100)
    assert metrics["return_mean"] >= 0.99 * 1.5 * HORIZON


def test_expert_reads_the_env_lane_in_the_two_style_task():
    env = make_env("lane-multimodal", num_envs=200, seed=3)  # starts near the centre line
    rollout = env.rollout(HORIZON, load_expert("lane-multimodal"), break_when_any_done=False)
    lane = rollout["lane"]
    assert set(lane[:, 0].tolist()) == {0, 1}
    in_lane = lane_index(rollout["next", "pose"]) == lane
    assert in_lane[:, 20:].float().mean() >= 0.99  # after the first two seconds
    assert rollout["next", "reward"].sum((1, 2)).mean() >= 0.99 * 1.5 * HORIZON


def test_expert_rules_hand_worked():
    # On the right lane's centre, straight, at the cruising speed: no steering, drag feed-forward.
    obs = torch.tensor([[LANE_CENTRES[1], 0.0, TARGET_SPEED, 0, 0, 0, 0, 0]])
    action = lane_expert_action(obs, 1)
    assert action[0, 0].item() == pytest.approx(0.0)
    assert action[0, 1].item() == pytest.approx(0.05 * TARGET_SPEED / 3.0)
    # Left of the target: steer right (negative); heading left: steer right; slow: throttle up.
    assert lane_expert_action(obs + torch.tensor([[0.3, 0, 0, 0, 0, 0, 0, 0]]), 1)[0, 0] < 0
    assert lane_expert_action(obs + torch.tensor([[0, 0.02, 0, 0, 0, 0, 0, 0]]), 1)[0, 0] < 0
    assert lane_expert_action(obs - torch.tensor([[0, 0, 3.0, 0, 0, 0, 0, 0]]), 1)[0, 1] > action[0, 1]
    # Far off: clipped to the action box.
    assert lane_expert_action(obs, 0)[0, 0].item() == 1.0
    with pytest.raises(ValueError, match="lane"):
        LaneExpert(lane=2)


def test_lane_demonstrations():
    demos = expert_demonstrations("lane", 3)
    assert len(demos) == 3 * HORIZON and demos.metadata["n_episodes"] == 3
    assert demos.metadata["return_mean"] == pytest.approx(1.5 * HORIZON)
    two_styles = expert_demonstrations("lane-multimodal", 4)[:]
    assert two_styles["lane"].reshape(4, HORIZON)[:, 0].tolist() == [0, 1, 0, 1]
