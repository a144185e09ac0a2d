"""highway-env's racetrack (the ``highway`` extra): make_env's contract, the pure-pursuit expert's
score, the driving paper's score on constructed states, held-out starts."""

import numpy as np
import pytest
import torch

pytest.importorskip("highway_env")

from ilrl.envs import make_env  # noqa: E402
from ilrl.envs.highway import HighwayDrivingEnv, PurePursuitExpert, held_out_starts, lap_route  # noqa: E402
from ilrl.evaluation import evaluate  # noqa: E402
from ilrl.evaluation.driving import driving_score, lane_shares, road_area_fractions  # noqa: E402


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
    expert, the table and its CSV."""
    import csv
    import runpy
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parents[2] / "recipes" / "dagger" / "highway_table.py"
    out = tmp_path / "table.csv"
    monkeypatch.setattr(sys, "argv", [str(script), "--seeds", "0", "--train-starts", "2", "--per-start", "1",
                                      "--test-starts", "1", "--iterations", "1", "--per-iteration", "2",
                                      "--eval-episodes", "2", "--updates", "20", "--horizon", "10",
                                      "--hidden-sizes", "16", "--out", str(out)])
    runpy.run_path(str(script), run_name="__main__")
    rows = list(csv.DictReader(open(out)))
    assert [row["method"] for row in rows] == ["BC", "DAgger 1", "expert"]
    assert [int(row["trajectories"]) for row in rows[:2]] == [2, 4]
    assert float(rows[2]["score_mean"]) == pytest.approx(15.0)
    assert "| BC (2) | DAgger 1 (4) | expert |" in capsys.readouterr().out
