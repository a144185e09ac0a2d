"""LaneEnv (source 002's lane keeping): specs, seeding, batching, closed-form scores, time limit,
the multi-modal lane key, make_env wiring and the top-down picture."""

import pytest
import torch
from tensordict import TensorDict
from torchrl.envs.utils import check_env_specs

from ilrl.envs import LaneEnv, lane_index, make_env
from ilrl.envs.lane import CAR_WIDTH, LANE_CENTRES, LANE_WIDTH, OBS_DIM, area_fractions, lane_reward, observe
from ilrl.envs.render import render_lane
from ilrl.experts import LaneExpert

CALM = {"steer_bias": 0.0, "drift": 0.0}  # no disturbance: a car driving straight stays where it is


def reset_at(env, ys, headings=None, speed=10.0):
    headings = [0.0] * len(ys) if headings is None else headings
    pose = torch.tensor([[0.0, y, heading, speed] for y, heading in zip(ys, headings)])
    return env.reset(TensorDict({"pose": pose}, [len(ys)]))


def step_straight(env, td):
    """One step without steering or throttle: at heading 0 a calm car keeps its y."""
    td["action"] = torch.zeros(env.batch_size[0], 2)
    return env.step(td)["next"]


@pytest.mark.parametrize("kwargs", [{}, {"drivable": "road"}, {"multimodal": True, "drivable": "road"},
                                    {"multimodal": True, "lane": 0}])
def test_specs_pass_torchrl_check(kwargs):
    check_env_specs(LaneEnv(batch_size=5, **kwargs))


@pytest.mark.parametrize("env_id", ["lane", "lane-multimodal"])
def test_make_env_specs_and_ids(env_id):
    env = make_env(env_id, num_envs=3, seed=0)
    check_env_specs(env)
    rollout = env.rollout(4)
    assert rollout["observation"].shape == (3, 4, OBS_DIM) and rollout["observation"].dtype == torch.float32
    assert rollout["action"].shape == (3, 4, 2) and rollout["pose"].shape == (3, 4, 4)
    assert ("lane" in rollout.keys()) == (env_id == "lane-multimodal")
    assert env.base_env.drivable == ("right" if env_id == "lane" else "road")
    assert make_env("lane", max_episode_steps=7).base_env.horizon == 7


def test_seeding_reproduces_rollouts():
    def run(seed):
        env = LaneEnv(batch_size=16, seed=seed, gust_y=0.01)
        torch.manual_seed(0)  # the random policy's actions
        return env.rollout(30, break_when_any_done=False)

    a, b, c = run(3), run(3), run(4)
    assert torch.equal(a["next", "pose"], b["next", "pose"]) and torch.equal(a["action"], b["action"])
    assert not torch.equal(a["pose"][:, 0], c["pose"][:, 0])
    env = make_env("lane", num_envs=8, seed=5)
    first = env.reset()["pose"]
    env.set_seed(5)
    assert torch.equal(env.reset()["pose"], first)


def test_batch_independence():
    """An env's trajectory depends only on its own start and actions, not on its batch neighbours."""
    wide = LaneEnv(batch_size=6, **CALM)
    narrow = LaneEnv(batch_size=2, **CALM)
    ys = [-1.75, -1.0, 0.5, -2.5, 1.0, -3.0]
    td_wide, td_narrow = reset_at(wide, ys), reset_at(narrow, ys[:2])
    for t in range(20):
        action = torch.tensor([[0.3 * (-1) ** t, 0.2], [-0.5, 0.1]])
        td_wide["action"] = torch.cat([action, torch.rand(4, 2) * 2 - 1])
        td_narrow["action"] = action
        td_wide = wide.step(td_wide)["next"]
        td_narrow = narrow.step(td_narrow)["next"]
        torch.testing.assert_close(td_wide["pose"][:2], td_narrow["pose"])
        torch.testing.assert_close(td_wide["observation"][:2], td_narrow["observation"])


def test_large_batch_steps_as_tensors():
    rollout = LaneEnv(batch_size=4096).rollout(3)
    assert rollout.shape == (4096, 3)


def test_observation_layout():
    pose = torch.tensor([[5.0, -1.0, 0.02, 9.0]])
    obs = observe(pose, torch.tensor([[0.3, -0.2]]))
    expected = [-1.0, 0.02, 9.0, LANE_WIDTH + 1.0, -1.0, LANE_WIDTH - 1.0, 0.3, -0.2]
    torch.testing.assert_close(obs, torch.tensor([expected]))


def test_closed_form_scores():
    half = LANE_WIDTH  # car centre on the road edge: half its width off the road
    reward, collision = lane_reward(torch.tensor([LANE_CENTRES[1], -half, LANE_CENTRES[0], -half - CAR_WIDTH]), "right")
    torch.testing.assert_close(reward, torch.tensor([1.5, 1.5 - 10 * 0.5, 1.5 - 10 * 1.0, 1.5 - 300 - 10 * 1.0]))
    assert collision.tolist() == [False, False, False, True]
    # drivable="road": both lanes are fine, the centre line costs nothing
    reward, _ = lane_reward(torch.tensor([LANE_CENTRES[0], 0.0, half]), "road")
    torch.testing.assert_close(reward, torch.tensor([1.5, 1.5, 1.5 - 10 * 0.5]))
    # straddling the centre line under drivable="right": half the car on the wrong side
    p_off, p_wrong = area_fractions(torch.tensor([0.0, 0.45]), "right")
    torch.testing.assert_close(p_wrong, torch.tensor([0.5, 0.75]))
    assert p_off.eq(0).all()
    with pytest.raises(ValueError, match="drivable"):
        LaneEnv(drivable="left")


def test_env_step_scores_and_barrier_terminates():
    env = LaneEnv(batch_size=4, **CALM)
    # centred in the right lane, half over the right edge, in the wrong (left) lane, and 5 cm from
    # the barrier heading into it (-0.1 rad at 10 m/s: 0.1 m sideways per step)
    ys = [LANE_CENTRES[1], -LANE_WIDTH, LANE_CENTRES[0], -LANE_WIDTH - CAR_WIDTH + 0.05]
    out = step_straight(env, reset_at(env, ys, headings=[0.0, 0.0, 0.0, -0.1]))
    reward = out["reward"].squeeze(-1)
    torch.testing.assert_close(reward, torch.tensor([1.5, -3.5, -8.5, -308.5]))
    assert out["terminated"].squeeze(-1).tolist() == [False, False, False, True]
    assert out["done"].squeeze(-1).tolist() == [False, False, False, True]
    assert not out["truncated"].any()
    env = LaneEnv(batch_size=1, drivable="road", **CALM)
    out = step_straight(env, reset_at(env, [LANE_CENTRES[0]]))
    assert out["reward"].item() == pytest.approx(1.5)


def test_horizon_truncates_never_terminates():
    env = LaneEnv(batch_size=4, horizon=12, seed=0)
    rollout = env.rollout(24, LaneExpert(), break_when_any_done=False)
    truncated = rollout["next", "truncated"].squeeze(-1)
    expected = torch.zeros(4, 24, dtype=torch.bool)
    expected[:, [11, 23]] = True
    assert torch.equal(truncated, expected)
    assert not rollout["next", "terminated"].any()
    assert torch.equal(rollout["next", "done"], rollout["next", "truncated"])
    assert rollout["next", "step_count"][:, 11].eq(12).all() and rollout["step_count"][:, 12].eq(0).all()
    assert LaneEnv(batch_size=2).rollout(150, LaneExpert())["next", "truncated"][:, -1].all()


def test_multimodal_lane_is_constant_within_an_episode_and_both_are_drawn():
    env = LaneEnv(batch_size=200, multimodal=True, drivable="road", horizon=10, seed=0)
    rollout = env.rollout(30, LaneExpert(lane=None), break_when_any_done=False)
    lane = rollout["lane"]
    assert set(lane[:, 0].tolist()) == {0, 1}
    for episode in range(3):
        chunk = lane[:, 10 * episode : 10 * (episode + 1)]
        assert (chunk == chunk[:, :1]).all()
    assert (lane[:, 0] != lane[:, 10]).any()  # a new lane is drawn at each reset
    # the target lane is not observed: two envs with the same pose but other lanes see the same
    both = LaneEnv(batch_size=2, multimodal=True, drivable="road")
    pose = torch.tensor([[0.0, 0.3, 0.01, 10.0]] * 2)
    td = both.reset(TensorDict({"pose": pose, "lane": torch.tensor([0, 1])}, [2]))
    assert torch.equal(td["observation"][0], td["observation"][1])
    pinned = LaneEnv(batch_size=50, multimodal=True, lane=1).reset()["lane"]
    assert pinned.eq(1).all()
    with pytest.raises(ValueError, match="multimodal"):
        LaneEnv(lane=0)


def test_lane_key_survives_transformed_env_reset():
    env = make_env("lane-multimodal", num_envs=4, seed=0)
    chosen = torch.tensor([0, 1, 1, 0])
    td = env.reset(TensorDict({"lane": chosen}, [4]))
    assert torch.equal(td["lane"], chosen)
    rollout = env.rollout(5, LaneExpert(lane=None), auto_reset=False, tensordict=td)
    assert torch.equal(rollout["lane"][:, -1], chosen)


def test_lane_index_of_poses():
    pose = torch.tensor([[0.0, 1.75, 0.0, 10.0], [0.0, -0.01, 0.0, 10.0], [0.0, 0.0, 0.0, 10.0]])
    assert lane_index(pose).tolist() == [0, 1, 0]
    assert lane_index(pose.expand(2, 3, 4)).shape == (2, 3)


def test_render_lane_png(tmp_path):
    env = LaneEnv(batch_size=4, multimodal=True, drivable="road", seed=0)
    rollout = env.rollout(150, LaneExpert(lane=None))
    png = render_lane(rollout, tmp_path / "lanes.png", title="two styles")
    assert png.stat().st_size > 0
    import imageio.v3 as iio

    image = iio.imread(png)
    assert image.ndim == 3 and image.shape[1] > image.shape[0]
    crash = LaneEnv(batch_size=2, seed=0).rollout(150, lambda td: td.set("action", torch.ones(2, 2)))
    assert render_lane(crash, tmp_path / "crash.png", env_indices=[1]).exists()
    with pytest.raises(ValueError, match="png"):
        render_lane(rollout, tmp_path / "lanes.gif")
