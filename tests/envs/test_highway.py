"""highway-env's racetrack (the ``highway`` extra): make_env's contract, the pure-pursuit expert's
score, the driving paper's score on constructed states, held-out starts."""

import numpy as np
import pytest
import torch
from tensordict.nn import TensorDictModuleBase

pytest.importorskip("highway_env")

from ilrl.envs import make_env  # noqa: E402
from ilrl.envs.driving import driving_score, lane_shares, road_area_fractions  # noqa: E402
from ilrl.envs.highway import HighwayDrivingEnv, PurePursuitExpert, held_out_starts, lap_route  # noqa: E402
from ilrl.evaluation import evaluate  # noqa: E402


def test_make_env_contract():
    env = make_env("highway:racetrack-v0", num_envs=2, seed=0, max_episode_steps=4)
    assert env.batch_size == torch.Size([2])
    rollout = env.rollout(4, PurePursuitExpert(), break_when_any_done=False)  # random steering may leave the road
    assert rollout["observation"].shape == (2, 4, 8) and rollout["observation"].dtype == torch.float32
    assert rollout["next", "reward"].dtype == torch.float32
    assert rollout["action"].shape == (2, 4, 1)
    assert rollout["next", "truncated"][:, -1].all() and rollout["next", "step_count"][:, -1].eq(4).all()
    assert (rollout["next", "reward"] <= 1.5).all()


def test_seeded_starts_are_reproducible_and_where_asked():
    observations = [make_env("highway:racetrack-v0", num_envs=2, seed=3, starts=[0.25, 0.75]).reset()["observation"]
                    for _ in range(2)]
    torch.testing.assert_close(observations[0], observations[1])
    env = HighwayDrivingEnv(starts=[0.5], start_jitter=(0.0, 0.0))
    env.reset(seed=0)
    network = env.road.network
    route = lap_route(network, "right")
    lengths = [network.get_lane(index).length for index in route]
    cumulative = np.cumsum(lengths)
    segment = int(np.searchsorted(cumulative, 0.5 * cumulative[-1], side="right"))
    lane = network.get_lane(route[segment])
    expected = lane.position(0.5 * cumulative[-1] - cumulative[segment - 1], 0.0)
    np.testing.assert_allclose(env.vehicle.position, expected, atol=1e-9)


def test_held_out_starts_are_disjoint_and_seeded():
    train, test = held_out_starts(1, 6, 4)
    assert len(train) == 6 and len(test) == 4 and not set(train) & set(test)
    assert (train, test) == held_out_starts(1, 6, 4) and (train, test) != held_out_starts(2, 6, 4)
    spacing = np.diff(sorted(train + test))
    np.testing.assert_allclose(spacing, 0.1)


def test_bad_arguments_name_the_field():
    with pytest.raises(ValueError, match="keep_lane"):
        HighwayDrivingEnv(keep_lane="middle")
    with pytest.raises(ValueError, match="starts"):
        HighwayDrivingEnv(starts=[1.5])
    with pytest.raises(ValueError, match="unknown env id 'highway:roundabout-v0'"):
        make_env("highway:roundabout-v0")


@pytest.mark.parametrize("keep_lane", ["right", "left"])
def test_expert_scores_the_maximum_on_a_lap(keep_lane):
    """Pure pursuit keeps its lane around the whole circuit: 1.5 per step, no area penalty."""
    env = make_env("highway:racetrack-v0", seed=0, starts=[0.0], keep_lane=keep_lane)  # 200 steps: 400 m, a lap
    metrics = evaluate(PurePursuitExpert(keep_lane=keep_lane), env, 1)
    assert metrics["episode_length_mean"] == 200
    assert metrics["return_mean"] == pytest.approx(300.0)


def test_score_on_constructed_states():
    """On the first straight (lanes 5 m wide, car 2 m): the kept lane scores 1.5, the other lane
    1.5 - 10, half a car over the outer edge 1.5 - 10 * 0.5, off the road a collision."""
    env = HighwayDrivingEnv(start_jitter=(0.0, 0.0))
    env.reset(seed=0)
    network, vehicle = env.road.network, env.vehicle
    lanes = network.graph["a"]["b"]
    right, left = lanes[1], lanes[0]
    assert road_area_fractions(lanes, 1, right.position(20.0, 0.0), vehicle.WIDTH) == (0.0, 0.0)
    assert road_area_fractions(lanes, 1, left.position(20.0, 0.0), vehicle.WIDTH) == (0.0, 1.0)
    assert road_area_fractions(lanes, 1, right.position(20.0, 2.5), vehicle.WIDTH) == (0.5, 0.0)
    assert road_area_fractions(lanes, 1, right.position(20.0, -2.0), vehicle.WIDTH) == pytest.approx((0.0, 0.25))
    np.testing.assert_allclose(lane_shares(lanes, right.position(20.0, -2.5), vehicle.WIDTH), [0.5, 0.5])
    # The env's reward is that score, from its own state: drive straight along the wrong lane.
    for lateral, expected, terminated in [(0.0, 1.5, False), (-5.0, 1.5 - 10.0, False), (2.5, 1.5 - 5.0, False)]:
        env.reset(seed=0)
        vehicle = env.vehicle
        vehicle.position, vehicle.heading = right.position(10.0, lateral), right.heading_at(10.0)
        vehicle.lane_index = network.get_closest_lane_index(vehicle.position, vehicle.heading)
        vehicle.lane = network.get_lane(vehicle.lane_index)
        _, reward, done, _, info = env.step(np.zeros(1, dtype=np.float32))
        assert reward == pytest.approx(expected, abs=1e-6) and done is terminated, lateral
    vehicle.position = right.position(10.0, 4.0)  # the centre off the road: highway-env ends the episode
    _, reward, done, _, info = env.step(np.zeros(1, dtype=np.float32))
    assert done and info["collision"] and reward == pytest.approx(driving_score(True, info["p_offroad"], 0.0))
    assert reward < -300


def test_dagger_table_smoke(tmp_path, monkeypatch, capsys):
    """recipes/dagger/highway_table.py end to end at a tiny size: BC, one DAgger iteration, the
    expert, the table and its CSV; then with ``--infogail 0 1``: BC's and DAgger 1's sets are saved
    as demonstration sets that load against the env (the relabelled learner episodes after the
    expert's), InfoGAIL trains on each, and the BC and DAgger rows are those of the run without it."""
    import csv
    import runpy
    import sys
    from pathlib import Path

    from ilrl.data import load_demonstrations

    script = Path(__file__).resolve().parents[2] / "recipes" / "dagger" / "highway_table.py"
    argv = [str(script), "--seeds", "0", "--train-starts", "2", "--per-start", "1", "--test-starts", "1",
            "--iterations", "1", "--per-iteration", "2", "--eval-episodes", "2", "--updates", "20",
            "--horizon", "10", "--hidden-sizes", "16"]
    rows = {}
    for name, extra in (("plain", []), ("infogail", ["--infogail", "0", "1", "--infogail-frames", "3200"])):
        out = tmp_path / name / "table.csv"
        monkeypatch.setattr(sys, "argv", [*argv, *extra, "--out", str(out), "--work-dir", str(tmp_path / name)])
        runpy.run_path(str(script), run_name="__main__")
        rows[name] = list(csv.DictReader(open(out)))
        if name == "plain":
            assert "| BC (2) | DAgger 1 (4) | expert |" in capsys.readouterr().out
    plain = rows["plain"]
    assert [row["method"] for row in plain] == ["BC", "DAgger 1", "expert"]
    assert [int(row["trajectories"]) for row in plain[:2]] == [2, 4]
    assert float(plain[2]["score_mean"]) == pytest.approx(15.0)

    scores = {row["method"]: float(row["score_mean"]) for row in rows["infogail"]}
    assert set(scores) == {"BC", "DAgger 1", "expert", "InfoGAIL (BC's data)", "InfoGAIL (DAgger 1's data)"}
    assert all(scores[row["method"]] == float(row["score_mean"]) for row in plain)
    env = make_env("highway:racetrack-v0", num_envs=1, seed=0)
    for iteration, episodes in ((0, 2), (1, 4)):
        demos = load_demonstrations(tmp_path / "infogail" / "datasets" / f"seed0-dagger{iteration}", env=env)
        assert demos.metadata["n_episodes"] == episodes and demos.metadata["env_name"] == "highway:racetrack-v0"
        assert (tmp_path / "infogail" / "runs" / f"seed0-infogail-dagger{iteration}" / "metrics.json").exists()


def test_observation_is_highway_envs_own():
    """The observation read from the vehicle is highway-env's Kinematics observation, bit for bit,
    along a drive that changes lanes and curves."""
    env = HighwayDrivingEnv(starts=[0.3])
    env.reset(seed=0)
    for step in range(60):
        obs, *_ = env.step(np.array([0.05 if step < 30 else -0.05], dtype=np.float32))
        own = np.asarray(env._env.unwrapped.observation_type.observe(), dtype=np.float32).reshape(-1)
        np.testing.assert_array_equal(obs, own)


def test_two_style_racetrack():
    """``highway:racetrack-multimodal``: either lane scores 1.5 per step, episodes start on the
    centre line and last 150 steps, ``road_lane`` says which lane the car is on; its demonstrations
    alternate the left- and the right-lane driver by episode."""
    from ilrl.experts import expert_demonstrations, load_expert

    env = make_env("highway:racetrack-multimodal", num_envs=2, seed=0)
    start = env.reset()
    assert start["observation"].shape == (2, 9)  # the kinematics, then road_off: the offset from the centre line
    assert start["observation"][:, 6].abs().gt(1.0).all()  # about half a lane (2.5 m) from either lane's centre
    assert start["observation"][:, 8].abs().le(1.0 + 1e-6).all()  # on the centre line, jittered by 1 m at most
    expert = PurePursuitExpert(keep_lane=("left", "right"))
    rollout = env.rollout(150, expert, tensordict=start, auto_reset=False, break_when_any_done=False)
    assert rollout["next", "truncated"][:, -1].all() and rollout.shape == (2, 150)
    assert rollout["next", "road_lane"][:, 10:].eq(torch.tensor([[0], [1]])).all()
    torch.testing.assert_close(rollout["next", "observation"][:, 10:, 8].mean(1), torch.tensor([-2.5, 2.5]), atol=0.5,
                               rtol=0)  # each lane's centre, half a 5 m lane from the centre line
    assert rollout["next", "reward"][:, 10:].eq(1.5).all()
    assert type(load_expert("highway:racetrack-multimodal")).__name__ == "PurePursuitExpert"
    demos = expert_demonstrations("highway:racetrack-multimodal", n_trajectories=4)[:]
    lanes = [demos["next", "road_lane"][demos["episode"] == episode][10:].float().mean().item() for episode in range(4)]
    assert lanes == [0.0, 1.0, 0.0, 1.0] and len(demos) == 4 * 150
    with pytest.raises(ValueError, match="keep_lane"):
        PurePursuitExpert(keep_lane=("left", "middle"))


def test_road_lane_follows_partial_resets():
    """A sub-env reset alone gets its own ``road_lane``; the others keep theirs."""
    env = make_env("highway:racetrack-multimodal", num_envs=2, seed=0, max_episode_steps=3)
    rollout = env.rollout(5, PurePursuitExpert(keep_lane="right"), break_when_any_done=False)
    assert rollout["road_lane"].shape == (2, 5) and rollout["road_lane"].dtype == torch.int64
    assert rollout["next", "road_lane"][:, 1].eq(1).all()


class CodeToRacetrackLane(TensorDictModuleBase):
    """Code 0 keeps the left lane, code 1 the right one (the two pure-pursuit drivers)."""

    in_keys = ["observation", "latent_code"]
    out_keys = ["action"]

    def __init__(self):
        super().__init__()
        self.experts = [PurePursuitExpert(keep_lane="left"), PurePursuitExpert(keep_lane="right")]

    def forward(self, td):
        right = td["latent_code"].argmax(-1, keepdim=True).bool()
        actions = [expert(td.clone())["action"] for expert in self.experts]
        return td.set("action", torch.where(right, actions[1], actions[0]))


def test_per_code_lane_keeping_on_the_racetrack():
    """The per-code lane metric of ``highway:racetrack-multimodal``: the share of each code's steps
    in each lane; a driver that follows its code keeps two lanes, one that ignores it keeps one."""
    from ilrl.envs.transforms import LatentCodeTransform
    from ilrl.evaluation import MODES, evaluate_with_modes

    env = make_env("highway:racetrack-multimodal", num_envs=2, seed=0, max_episode_steps=20)
    env.append_transform(LatentCodeTransform(2, seed=0))
    styles = evaluate_with_modes(CodeToRacetrackLane(), env, "highway:racetrack-multimodal", 2)
    assert styles["modes_recovered"] == 2 and styles["assignment"] == [0, 1]
    assert styles["mode_share"][0][0] > 0.9 and styles["mode_share"][1][1] > 0.9
    assert styles["return_per_code"] == pytest.approx([30.0, 30.0], abs=0.5)  # either lane scores 1.5 a step
    ignores = evaluate_with_modes(PurePursuitExpert(keep_lane="right"), env, "highway:racetrack-multimodal", 2)
    assert ignores["modes_recovered"] == 1 and ignores["mode_share"][0] == ignores["mode_share"][1]
    assert MODES["highway:racetrack-multimodal"][1] == 2
