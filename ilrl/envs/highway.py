"""Lane keeping on highway-env's racetrack ("An Environment for Autonomous Driving
Decision-Making", Leurent; the ``highway-env`` package, ``pip install -e ".[highway]"``), scored as
in "Comparison of Control Methods Based on Imitation Learning for Autonomous Driving".

Why ``racetrack-v0`` and not ``lane-keeping-v0``: the racetrack is a closed two-lane circuit of
about 380 m with seven curves of 20-30 m radius, turning both ways, so a policy that drifts off
the expert's states meets curvature at poses it has not seen, and leaving the road ends the
episode. That is the covariate shift the paper's DAgger corrects. ``lane-keeping-v0`` is one
10 m wide sine-shaped lane with a fixed start, no termination and no second lane (so no wrong
lane), and it observes a dict of state, derivative and reference.

:class:`HighwayDrivingEnv` (``make_env("highway:racetrack-v0")``) is highway-env's racetrack with:

- **continuous steering** (highway-env's ``ContinuousAction``, lateral only: ``action[0]`` in
  [-1, 1] is ±45° of steering) at a constant 10 m/s; the env's own 15 Hz simulation and 5 Hz
  policy (one step is 0.2 s, 2 m);
- **no other vehicles** (``other_vehicles=0``): a lane-keeping task; a collision is leaving the
  road (the car's centre off every lane, where highway-env ends the episode), the CARLA barrier
  of the paper;
- **kinematic observations**, highway-env's ``Kinematics`` observation of the ego car in world
  coordinates, unnormalised, flattened to float32 [8]: ``x, y, vx, vy, cos_h, sin_h, lat_off,
  ang_off`` (``lat_off``/``ang_off``: lateral and heading offsets from the nearest lane's centre);
- **start positions** chosen per episode by the env's seeded generator: a fraction of the lap
  along the kept lane, drawn from ``starts`` (one of them uniformly) or uniform on the lap when
  ``starts`` is None, with a uniform lateral offset (±``start_jitter[0]`` m) and heading error
  (±``start_jitter[1]`` rad). :func:`held_out_starts` splits the lap into demonstration and
  evaluation starts by a seed;
- **the paper's score as reward** (:mod:`ilrl.envs.driving`): per step ``1.5 - 300 *
  collision - 10 * (p_offroad + p_wrong_lane)``, the kept lane being ``keep_lane`` ("right": the
  outer lane of highway-env's lane order, whose ids grow to the driver's right); an episode of
  ``horizon`` steps scores at most ``1.5 * horizon``;
- **the lane the car is on** (``info["road_lane"]``, 0 left, 1 right), for metrics: policies do
  not observe it.

``keep_lane=None`` is the two-style task of InfoGAIL (``make_env("highway:racetrack-multimodal")``,
as ``lane-multimodal`` is on the straight road): either lane is fine (no wrong lane, so
``p_wrong_lane`` is 0), and each episode starts on the centre line between the two lanes, so a
driving style has to pick its lane. That task also observes ``road_off`` (``road_offset=True``),
the car's lateral offset from the road's centre line (m, positive towards the right lane), as the
straight road's observation holds the distances to its centre line: ``lat_off`` is measured from
the *nearest* lane's centre, so in it the two lanes look alike.

The expert (:class:`PurePursuitExpert`) reads the same road geometry.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import gymnasium as gym
import numpy as np
import torch
from tensordict import TensorDictBase
from tensordict.nn import TensorDictModuleBase

from ilrl.data import keys
from ilrl.envs.driving import driving_score, lane_shares, road_area_fractions

TASKS = ("racetrack-v0",)
HORIZON = 200  # steps of 0.2 s: 400 m, a lap and a bit
MULTIMODAL_HORIZON = 150  # the two-style task: the driving paper's InfoGAIL trajectories of 150 steps (300 m)
KEEP_LANES = ("right", "left")  # and None: either lane (the two-style task)
FEATURES = ("x", "y", "vx", "vy", "cos_h", "sin_h", "lat_off", "ang_off")
ROAD_OFFSET = "road_off"  # the two-style task's ninth feature: lateral offset from the road's centre line
OBS_X, OBS_Y, OBS_COS_H, OBS_SIN_H = 0, 1, 4, 5
SPEED = 10.0  # m/s, the racetrack's speed limit, kept constant (steering only)
STEERING_RANGE = math.pi / 4  # rad at |action| = 1 (highway-env's ContinuousAction default)


def _require_highway_env():
    try:
        import highway_env  # noqa: F401  (registers the highway-env gymnasium ids)
    except ImportError as error:
        raise ImportError('the highway-env tasks need the highway extra: pip install -e ".[highway]"') from error


def task_config(task: str) -> dict:
    """The highway-env config of a task id of :data:`TASKS` (what this module changes from the
    env's defaults)."""
    if task not in TASKS:
        raise ValueError(f"unknown highway-env task {task!r}; accepted: {', '.join(TASKS)}")
    return {
        "observation": {"type": "Kinematics", "vehicles_count": 1, "features": list(FEATURES),
                        "absolute": True, "normalize": False, "clip": False},
        "action": {"type": "ContinuousAction", "longitudinal": False, "lateral": True},
        "other_vehicles": 0,
        "duration": 10_000,  # s; the TorchRL env's horizon truncates
        "terminate_off_road": True,
    }


def kept_lane_id(network, lane_index: tuple, keep_lane: str) -> int:
    """The id of lane ``keep_lane`` ("right": the highest id, "left": 0) on ``lane_index``'s segment."""
    if keep_lane not in KEEP_LANES:
        raise ValueError(f"keep_lane must be one of {KEEP_LANES}, got {keep_lane!r}")
    lanes = network.graph[lane_index[0]][lane_index[1]]
    return len(lanes) - 1 if keep_lane == "right" else 0


def lap_route(network, keep_lane: str) -> list[tuple]:
    """The kept lane's segments in driving order, from the network's first node until the route
    closes (or the road ends): a list of lane indices (from, to, id)."""
    start = next(iter(network.graph))
    route, node, seen = [], start, set()
    while node in network.graph and node not in seen:
        seen.add(node)
        to = next(iter(network.graph[node]))
        route.append((node, to, kept_lane_id(network, (node, to, 0), keep_lane)))
        node = to
    return route


def lane_ahead(network, lane_index: tuple, longitudinal: float) -> tuple:
    """(lane, longitudinal) of the point ``longitudinal`` metres along ``lane_index`` and, past its
    end, along the lanes that follow it (same id, first successor)."""
    lane = network.get_lane(lane_index)
    while longitudinal > lane.length and network.graph.get(lane_index[1]):
        following = network.graph[lane_index[1]]
        to = next(iter(following))
        longitudinal -= lane.length
        lane_index = (lane_index[1], to, min(lane_index[2], len(following[to]) - 1))
        lane = network.get_lane(lane_index)
    return lane, longitudinal


def pure_pursuit_steering(network, position: np.ndarray, heading: float, keep_lane: str,
                          lookahead: float, wheelbase: float) -> float:
    """The steering angle (rad) of pure pursuit ("Implementation of the Pure Pursuit Path Tracking
    Algorithm", Coulter) towards the point ``lookahead`` metres ahead on the kept lane's centre,
    for highway-env's kinematic bicycle (heading rate ``v sin(beta) / (wheelbase / 2)``, slip
    ``beta = atan(tan(steer) / 2)``). Positive steers towards increasing heading."""
    segment = network.get_closest_lane_index(position, heading)
    kept = (segment[0], segment[1], kept_lane_id(network, segment, keep_lane))
    longitudinal, _ = network.get_lane(kept).local_coordinates(position)
    lane, s = lane_ahead(network, kept, longitudinal + lookahead)
    target = lane.position(s, 0.0) - position
    alpha = math.atan2(target[1], target[0]) - heading
    curvature = 2.0 * math.sin(alpha) / max(float(np.hypot(*target)), 1e-6)
    sin_beta = float(np.clip(curvature * wheelbase / 2.0, -1.0, 1.0))
    return math.atan(2.0 * math.tan(math.asin(sin_beta)))


def held_out_starts(seed: int, n_train: int, n_test: int) -> tuple[list[float], list[float]]:
    """Demonstration and evaluation start positions (fractions of the lap), disjoint by
    construction: ``n_train + n_test`` evenly spaced points with an offset drawn by ``seed``,
    shuffled by ``seed`` into the two sets.

    Example:
        >>> train, test = held_out_starts(0, 6, 4)
        >>> len(train), len(test), set(train) & set(test)
        (6, 4, set())
    """
    if n_train < 1 or n_test < 0:
        raise ValueError(f"n_train must be >= 1 and n_test >= 0, got {n_train} and {n_test}")
    rng = np.random.default_rng(seed)
    total = n_train + n_test
    points = (np.arange(total) + rng.uniform()) / total
    order = rng.permutation(total)
    return sorted(points[order[:n_train]].tolist()), sorted(points[order[n_train:]].tolist())


class HighwayDrivingEnv(gym.Env):
    """highway-env's racetrack as a lane-keeping task with the paper's score as reward (the module
    docstring has the settings and why).

    Args:
        task: a highway-env id of :data:`TASKS` (``"racetrack-v0"``).
        keep_lane: ``"right"`` (the paper's rule: the other lane is the wrong one), ``"left"``, or
            ``None``: either lane (no wrong lane; episodes start on the centre line between them).
        starts: lap fractions in [0, 1) to start from (one drawn per episode); ``None``: anywhere.
        start_jitter: (lateral metres, heading radians): the half-widths of the uniform start
            offset from the kept lane's centre (the centre line with ``keep_lane=None``) and heading.
        config: highway-env config entries that override the task's.
        road_offset: also observe ``road_off`` (a ninth feature): the lateral offset from the road's
            centre line, the left lane's right edge (m, positive towards the right lane).

    Reward: the score per step (high is good, 1.5 at most). ``info`` holds ``collision``,
    ``p_offroad``, ``p_wrong_lane`` and ``road_lane`` (the lane the car is on: 0 left, 1 right;
    also at reset).

    Example:
        >>> env = HighwayDrivingEnv(starts=[0.5])
        >>> obs, info = env.reset(seed=0)
        >>> obs.shape, obs.dtype
        ((8,), dtype('float32'))
        >>> obs, reward, terminated, truncated, info = env.step(np.zeros(1, dtype=np.float32))
        >>> reward <= 1.5, terminated
        (True, False)
    """

    metadata = {"render_modes": []}

    def __init__(self, task: str = "racetrack-v0", *, keep_lane: str | None = "right",
                 starts: Sequence[float] | None = None, start_jitter: tuple[float, float] = (1.0, 0.1),
                 config: dict | None = None, road_offset: bool = False):
        _require_highway_env()
        if keep_lane not in (*KEEP_LANES, None):
            raise ValueError(f"keep_lane must be one of {KEEP_LANES} or None (either lane), got {keep_lane!r}")
        if starts is not None:
            starts = [float(u) for u in starts]
            if not starts or not all(0.0 <= u < 1.0 for u in starts):
                raise ValueError(f"starts must be a non-empty list of lap fractions in [0, 1), got {starts}")
        if len(start_jitter) != 2 or min(start_jitter) < 0:
            raise ValueError(f"start_jitter must be two non-negative numbers (metres, radians), got {start_jitter}")
        self.task, self.keep_lane, self.starts, self.road_offset = task, keep_lane, starts, bool(road_offset)
        self.start_jitter = tuple(float(j) for j in start_jitter)
        with warnings.catch_warnings():  # racetrack-v1 differs only in how traffic perceives neighbour lanes
            warnings.filterwarnings("ignore", message=".*is out of date.*")
            self._env = gym.make(task, config={**task_config(task), **(config or {})})
        width = len(FEATURES) + int(self.road_offset)
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(width,), dtype=np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)

    @property
    def road(self):
        return self._env.unwrapped.road

    @property
    def vehicle(self):
        return self._env.unwrapped.vehicle

    def _observe(self) -> np.ndarray:
        """highway-env's ``Kinematics`` observation of the ego car (:data:`FEATURES`, absolute,
        unnormalised), read from the vehicle directly: the env's own builds a pandas frame per
        step, most of a step's cost (``tests/envs/test_highway.py`` checks that they agree)."""
        vehicle = self.vehicle
        _, lateral, angle = vehicle.lane_offset
        features = [*vehicle.position, *vehicle.velocity, *vehicle.direction, lateral, angle]
        if self.road_offset:
            segment = vehicle.lane_index
            left = self.road.network.get_lane((segment[0], segment[1], 0))
            longitudinal, lateral_from_left = left.local_coordinates(vehicle.position)
            features.append(lateral_from_left - left.width_at(longitudinal) / 2)
        return np.array(features, dtype=np.float32)

    def _road_lane(self) -> int:
        """The id of the lane the car is on (0 left, 1 right on the racetrack's two lanes)."""
        return int(self.vehicle.lane_index[2])

    def _place(self, fraction: float) -> None:
        """Put the ego car ``fraction`` of the lap along the kept lane (with ``keep_lane=None``:
        on the centre line, the left lane's right edge), jittered."""
        network = self.road.network
        route = lap_route(network, self.keep_lane or "left")
        lengths = np.array([network.get_lane(index).length for index in route])
        distance = fraction * lengths.sum()
        segment = int(np.searchsorted(np.cumsum(lengths), distance, side="right"))
        segment = min(segment, len(route) - 1)
        lane = network.get_lane(route[segment])
        longitudinal = distance - (lengths[:segment].sum() if segment else 0.0)
        lateral_jitter, heading_jitter = self.start_jitter
        rng = self.np_random
        vehicle = self.vehicle
        centre = lane.width_at(longitudinal) / 2 if self.keep_lane is None else 0.0
        vehicle.position = lane.position(longitudinal, centre + rng.uniform(-lateral_jitter, lateral_jitter))
        vehicle.heading = lane.heading_at(longitudinal) + rng.uniform(-heading_jitter, heading_jitter)
        vehicle.speed = SPEED
        vehicle.lane_index = network.get_closest_lane_index(vehicle.position, vehicle.heading)
        vehicle.lane = network.get_lane(vehicle.lane_index)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        # The highway-env copy draws from its own generator, seeded from ours.
        self._env.reset(seed=int(self.np_random.integers(2**31)))
        fraction = self.np_random.choice(self.starts) if self.starts is not None else self.np_random.uniform()
        self._place(float(fraction))
        return self._observe(), {keys.ROAD_LANE: self._road_lane()}

    def step(self, action):
        # highway-env's step (AbstractEnv.step) without its observation, reward and info, which
        # this env computes itself: the same simulation at a fraction of the cost.
        env = self._env.unwrapped
        env.time += 1 / env.config["policy_frequency"]
        env._simulate(np.asarray(action, dtype=np.float32).reshape(1))
        terminated, truncated = env._is_terminated(), env._is_truncated()
        vehicle, network = self.vehicle, self.road.network
        collision = bool(vehicle.crashed or not vehicle.on_road)
        segment = vehicle.lane_index
        lanes = network.graph[segment[0]][segment[1]]
        if self.keep_lane is None:  # either lane: only leaving the road costs
            p_offroad, p_wrong_lane = max(0.0, 1.0 - float(lane_shares(lanes, vehicle.position, vehicle.WIDTH).sum())), 0.0
        else:
            p_offroad, p_wrong_lane = road_area_fractions(lanes, kept_lane_id(network, segment, self.keep_lane),
                                                         vehicle.position, vehicle.WIDTH)
        reward = driving_score(collision, p_offroad, p_wrong_lane)
        info = {"collision": collision, "p_offroad": p_offroad, "p_wrong_lane": p_wrong_lane,
                keys.ROAD_LANE: self._road_lane()}
        return self._observe(), reward, bool(terminated or collision), bool(truncated), info

    def close(self):
        self._env.close()


class PurePursuitExpert(TensorDictModuleBase):
    """A scripted driver for :class:`HighwayDrivingEnv`: pure pursuit on the kept lane's centre
    (:func:`pure_pursuit_steering`), from the observation's position and heading and the task's
    road (built once, from a copy of the env: the racetrack's geometry is fixed).

    Args:
        task: the highway-env task id (``"racetrack-v0"``).
        keep_lane: ``"right"`` or ``"left"``: the driving style, which lane it keeps; or a sequence
            of them, one style per sub-env: row ``b`` of the batch's leading dimension keeps
            ``keep_lane[b % len(keep_lane)]`` (``("left", "right")``: the two-style demonstrations
            of ``highway:racetrack-multimodal``, alternating by episode).
        lookahead: metres ahead of the car's projection on the lane where it aims.

    Reads raw ``observation`` [..., 8] (wrap it in :class:`ilrl.collectors.RawObservationExpert`
    for an env that normalises), writes ``action`` [..., 1] in [-1, 1].

    Example:
        >>> expert = PurePursuitExpert()
        >>> from tensordict import TensorDict
        >>> obs = torch.tensor([[60.0, 5.0, 10.0, 0.0, 1.0, 0.0, 0.0, 0.0]])  # on the right lane's centre
        >>> expert(TensorDict({"observation": obs}, [1]))["action"].abs().item() < 1e-3
        True
    """

    def __init__(self, task: str = "racetrack-v0", keep_lane: str | Sequence[str] = "right", lookahead: float = 8.0):
        super().__init__()
        styles = [keep_lane] if isinstance(keep_lane, str) else list(keep_lane)
        if not styles or any(style not in KEEP_LANES for style in styles):
            raise ValueError(f"keep_lane must be one of {KEEP_LANES} or a non-empty sequence of them, got {keep_lane!r}")
        if lookahead <= 0:
            raise ValueError(f"lookahead must be positive, got {lookahead}")
        env = HighwayDrivingEnv(task, keep_lane=styles[0])
        env.reset(seed=0)
        self.network, self.wheelbase = env.road.network, float(env.vehicle.LENGTH)
        env.close()
        self.keep_lane, self.styles, self.lookahead = keep_lane, styles, float(lookahead)
        self.in_keys, self.out_keys = [keys.OBSERVATION], [keys.ACTION]

    @torch.no_grad()
    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        obs = tensordict.get(keys.OBSERVATION)
        flat = obs.reshape(-1, obs.shape[-1]).double().cpu().numpy()
        # The style of each flat row: that of its index along the leading batch dimension.
        rows_per_lead = flat.shape[0] // obs.shape[0] if obs.dim() > 1 else 1
        styles = [self.styles[(index // rows_per_lead) % len(self.styles)] for index in range(flat.shape[0])]
        steer = [pure_pursuit_steering(self.network, row[[OBS_X, OBS_Y]], math.atan2(row[OBS_SIN_H], row[OBS_COS_H]),
                                       style, self.lookahead, self.wheelbase) for row, style in zip(flat, styles)]
        action = torch.tensor(steer, dtype=torch.float32).div(STEERING_RANGE).clamp(-1.0, 1.0)
        tensordict.set(keys.ACTION, action.reshape(*obs.shape[:-1], 1).to(obs.device))
        return tensordict
