"""A straight two-lane road with a kinematic bicycle car: the lane-keeping task of
"Comparison of Control Methods Based on Imitation Learning for Autonomous Driving", as a native
batched TorchRL environment.

The road runs along x; the left lane is y in [0, 3.5] m, the right lane y in [-3.5, 0] m, and a
barrier stands ``barrier_offset`` metres beyond each road edge (by default one car width, so the
car hits it exactly when it is fully off the road). The car (width 1.8 m, wheelbase 2.7 m) follows
a kinematic bicycle model with dt = 0.1 s::

    x += v cos(psi) dt,  y += v (sin(psi) + kappa) dt,  psi += v / L tan(delta + b) dt,  v += (a - c v) dt

with steering ``delta = action[0] * max_steer`` and acceleration ``a = action[1] * max_accel``
(throttle > 0, brake < 0) against a drag ``c``. Each episode draws a steering bias ``b`` (wheel
misalignment: an uncorrected car leaves its lane in about two seconds), a lateral drift ``kappa``
(crosswind / road camber, metres sideways per metre driven) and a start pose near its lane centre;
optional per-step gusts perturb y and psi (off by default: gusts excite the demonstrations, which
helps cloning, DART-style). A closed-loop driver corrects all of them; a policy cloned from one or
two demonstrations meets biases, drifts and poses it has not seen, and compounds its errors.

Score per step, the paper's shape::

    r = 1.5 - 300 * collision - 10 * (p_offroad + p_wrong_lane)

where ``p_offroad`` is the fraction of the car's width outside the road, ``p_wrong_lane`` the
fraction on the road's wrong side (the left lane, under ``drivable="right"``; zero under
``drivable="road"``), both from the car's lateral extent [y - 0.9, y + 0.9] (heading ignored: it
stays small). A collision (touching a barrier) terminates the episode; the time limit
(``horizon``, 150 steps by default) truncates it.

The batch is stepped as tensors: ``LaneEnv(batch_size=4096)`` drives 4096 cars in one TorchRL step.

The task's scripted drivers (:class:`LaneExpert`, :func:`lane_expert_action`) are defined here,
with the task; :mod:`ilrl.experts` exports them beside the expert zoo.
"""

from __future__ import annotations

import math

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from torchrl.data import Bounded, Composite, Unbounded
from torchrl.envs import EnvBase

from ilrl.data import keys
from ilrl.envs._batched import set_reward_done_and_rng

LANE_WIDTH = 3.5  # m; the left lane is y in [0, LANE_WIDTH], the right lane y in [-LANE_WIDTH, 0]
CAR_WIDTH = 1.8  # m
WHEELBASE = 2.7  # m
DT = 0.1  # s
MAX_STEER = 0.1  # rad at action[0] = 1
MAX_ACCEL = 3.0  # m/s^2 at action[1] = 1
DRAG = 0.05  # 1/s
MAX_SPEED = 20.0  # m/s
TARGET_SPEED = 10.0  # m/s, the experts' cruising speed
HORIZON = 150
LEFT, RIGHT = 0, 1
LANE_CENTRES = (LANE_WIDTH / 2, -LANE_WIDTH / 2)  # y of the left (0) and right (1) lane centres
DRIVABLE = ("road", "right")
STEP_REWARD, COLLISION_PENALTY, AREA_PENALTY = 1.5, 300.0, 10.0
# observation layout
OBS_LATERAL, OBS_HEADING, OBS_SPEED = 0, 1, 2
OBS_TO_LEFT_EDGE, OBS_TO_CENTRE_LINE, OBS_TO_RIGHT_EDGE = 3, 4, 5
OBS_PREV_STEER, OBS_PREV_THROTTLE = 6, 7
OBS_DIM = 8
# pose layout
POSE_X, POSE_Y, POSE_HEADING, POSE_SPEED = 0, 1, 2, 3


def lane_index(pose: torch.Tensor) -> torch.Tensor:
    """The lane a pose ``[..., 4]`` (x, y, heading, speed) is in, int64 [...]: 0 left (y >= 0), 1 right.

    Example:
        >>> lane_index(torch.tensor([[0.0, 1.75, 0.0, 10.0], [5.0, -1.0, 0.0, 10.0]])).tolist()
        [0, 1]
    """
    return (pose[..., POSE_Y] < 0).long()


def _outside(low: torch.Tensor, high: torch.Tensor, a: float, b: float) -> torch.Tensor:
    """Length of [low, high] that lies outside [a, b]."""
    inside = (torch.minimum(high, torch.full_like(high, b)) - torch.maximum(low, torch.full_like(low, a))).clamp_min(0)
    return (high - low) - inside


def area_fractions(y: torch.Tensor, drivable: str = "right", car_width: float = CAR_WIDTH) -> tuple[torch.Tensor, torch.Tensor]:
    """(p_offroad, p_wrong_lane) for cars centred at lateral positions ``y``: the fractions of the
    car's width off the road and, under ``drivable="right"``, on the left lane.

    Example:
        >>> p_off, p_wrong = area_fractions(torch.tensor([-1.75, -3.5, 1.75]), "right")
        >>> p_off.round(decimals=4).tolist(), p_wrong.round(decimals=4).tolist()
        ([0.0, 0.5, 0.0], [0.0, 0.0, 1.0])
    """
    if drivable not in DRIVABLE:
        raise ValueError(f"drivable must be one of {DRIVABLE}, got {drivable!r}")
    low, high = y - car_width / 2, y + car_width / 2
    p_off = _outside(low, high, -LANE_WIDTH, LANE_WIDTH) / car_width
    if drivable == "right":
        on_left_lane = (torch.minimum(high, torch.full_like(high, LANE_WIDTH)) - low.clamp_min(0)).clamp_min(0)
        p_wrong = on_left_lane / car_width
    else:
        p_wrong = torch.zeros_like(y)
    return p_off, p_wrong


def lane_reward(y: torch.Tensor, drivable: str = "right", *, barrier_offset: float = CAR_WIDTH,
                car_width: float = CAR_WIDTH) -> tuple[torch.Tensor, torch.Tensor]:
    """The lane-keeping paper's score per step and the collision flag for cars at lateral positions ``y``:
    ``1.5 - 300 * collision - 10 * (p_offroad + p_wrong_lane)``; a collision is touching a barrier
    (``barrier_offset`` beyond a road edge).

    Example:
        >>> reward, collision = lane_reward(torch.tensor([-1.75, -3.5, 1.75, -6.2]), "right")
        >>> reward.round(decimals=4).tolist(), collision.tolist()
        ([1.5, -3.5, -8.5, -308.5], [False, False, False, True])
    """
    p_off, p_wrong = area_fractions(y, drivable, car_width)
    collision = y.abs() + car_width / 2 >= LANE_WIDTH + barrier_offset
    reward = STEP_REWARD - COLLISION_PENALTY * collision.float() - AREA_PENALTY * (p_off + p_wrong)
    return reward, collision


def observe(pose: torch.Tensor, previous_action: torch.Tensor) -> torch.Tensor:
    """The policy's observation, float32 [..., 8]: lateral offset y from the centre line (m, left
    positive), heading error (rad), speed (m/s), distances to the left road edge, the centre line and
    the right road edge (m, signed: positive when the marking is to the car's left, right, right),
    and the previous action (steering, throttle). The target lane is not in it."""
    y = pose[..., POSE_Y]
    return torch.stack(
        [y, pose[..., POSE_HEADING], pose[..., POSE_SPEED], LANE_WIDTH - y, y, y + LANE_WIDTH,
         previous_action[..., 0], previous_action[..., 1]], -1,
    ).float()


class LaneEnv(EnvBase):
    """The lane keeping of "Comparison of Control Methods Based on Imitation Learning for Autonomous
    Driving" on a straight two-lane road, batched: one TorchRL step drives
    ``batch_size`` cars (kinematic bicycle, dt 0.1 s; the module docstring has the model).

    Args:
        batch_size: number of independent cars stepped together (an int or a 1-tuple).
        drivable: ``"right"`` (the paper's rule: the left lane is the wrong side and costs
            ``10 * p_wrong_lane``) or ``"road"`` (both lanes fine: the two-style InfoGAIL task).
        horizon: steps before truncation (150 by default).
        multimodal: draw a target lane per episode (0 left, 1 right), written under ``"lane"`` and
            kept as state through resets; policies do not see it (InfoGAIL must discover it).
        lane: pin the target lane (0 or 1) of a multi-modal env; ``None`` draws it uniformly.
        start_y: centre of the start lateral position; ``None``: the right lane's centre (-1.75 m),
            or the centre line (0) when ``multimodal``, so each style has to reach its lane.
        start_y_noise: half-width of the uniform start lateral-position noise (m).
        start_heading_noise: half-width of the uniform start heading noise (rad).
        start_speed: (low, high) of the uniform start speed (m/s).
        steer_bias: half-width of the uniform per-episode steering bias (rad).
        drift: half-width of the uniform per-episode lateral drift (m sideways per m driven).
        gust_y: std of the per-step lateral gusts (m).
        gust_heading: std of the per-step heading gusts (rad).
        barrier_offset: distance of the barriers beyond the road edges (m).
        device: torch device of the tensors.
        seed: seed of the env's own generator.

    Keys: ``observation`` float32 [8] (see :func:`observe`); ``action`` float32 [2] in [-1, 1]
    (steering, throttle/brake); ``pose`` float32 [4] (x, y, heading, speed: for metrics and
    pictures, not for policies); ``lane`` int64 [] when ``multimodal``; ``step_count`` int64 [1].

    A reset TensorDict may carry ``lane`` (multi-modal: the target lane per env) and, on the bare
    env, ``pose`` (the start pose per env, used as is, without noise).

    Example:
        >>> env = LaneEnv(batch_size=8, seed=0)
        >>> td = env.reset()
        >>> td["observation"].shape, td["pose"].shape
        (torch.Size([8, 8]), torch.Size([8, 4]))
        >>> from ilrl.experts import LaneExpert
        >>> rollout = env.rollout(150, LaneExpert())  # the right-lane driver: 1.5 per step, no crash
        >>> rollout["next", "truncated"][:, -1].all().item(), rollout["next", "reward"].sum(1).mean().item()
        (True, 225.0)
    """

    batch_locked = True

    def __init__(
        self,
        batch_size: int | tuple[int] = 1,
        *,
        drivable: str = "right",
        horizon: int = HORIZON,
        multimodal: bool = False,
        lane: int | None = None,
        start_y: float | None = None,
        start_y_noise: float = 0.6,
        start_heading_noise: float = 0.05,
        start_speed: tuple[float, float] = (8.0, 12.0),
        steer_bias: float = 0.02,
        drift: float = 0.03,
        gust_y: float = 0.0,
        gust_heading: float = 0.0,
        barrier_offset: float = CAR_WIDTH,
        device: str | torch.device = "cpu",
        seed: int | None = None,
    ):
        if isinstance(batch_size, int):
            batch_size = (batch_size,)
        if len(batch_size) != 1:
            raise ValueError(f"LaneEnv takes a 1-d batch_size, got {batch_size}")
        if drivable not in DRIVABLE:
            raise ValueError(f"drivable must be one of {DRIVABLE}, got {drivable!r}")
        if horizon < 1:
            raise ValueError(f"horizon must be >= 1, got {horizon}")
        if lane is not None and lane not in (LEFT, RIGHT):
            raise ValueError(f"lane must be None, 0 (left) or 1 (right), got {lane!r}")
        if lane is not None and not multimodal:
            raise ValueError("lane pins the target lane of a multimodal LaneEnv; pass multimodal=True")
        super().__init__(batch_size=torch.Size(batch_size), device=device)
        self.drivable = drivable
        self.horizon = horizon
        self.multimodal = multimodal
        self.lane = lane
        self.start_y = (0.0 if multimodal else LANE_CENTRES[RIGHT]) if start_y is None else float(start_y)
        self.start_y_noise = start_y_noise
        self.start_heading_noise = start_heading_noise
        self.start_speed = tuple(start_speed)
        self.steer_bias = steer_bias
        self.drift = drift
        self.gust_y = gust_y
        self.gust_heading = gust_heading
        self.barrier_offset = barrier_offset
        n = self.batch_size[0]
        self.observation_spec = Composite(
            {
                keys.OBSERVATION: Unbounded(shape=(n, OBS_DIM), dtype=torch.float32),
                keys.POSE: Unbounded(shape=(n, 4), dtype=torch.float32),
                keys.STEP_COUNT: Bounded(0, horizon, shape=(n, 1), dtype=torch.int64),
                **({keys.LANE: Bounded(0, 1, shape=(n,), dtype=torch.int64)} if multimodal else {}),
            },
            shape=(n,),
        )
        self.action_spec = Bounded(-1.0, 1.0, shape=(n, 2), dtype=torch.float32)
        # Declared as state so that a reset TensorDict's lane survives the input filtering of
        # TransformedEnv.reset (as Doors' door); step ignores it.
        self.state_spec = Composite(
            {keys.LANE: self.observation_spec[keys.LANE].clone()} if multimodal else {}, shape=(n,)
        )
        set_reward_done_and_rng(self, n, seed)
        self._pose = torch.zeros(n, 4, device=self.device)
        self._previous_action = torch.zeros(n, 2, device=self.device)
        self._bias = torch.zeros(n, device=self.device)
        self._drift = torch.zeros(n, device=self.device)
        self._lane = torch.zeros(n, dtype=torch.int64, device=self.device)
        self._steps = torch.zeros(n, 1, dtype=torch.int64, device=self.device)

    def _set_seed(self, seed: int | None) -> None:
        self._generator.manual_seed(0 if seed is None else seed)

    def _uniform(self, count: int, low: float, high: float) -> torch.Tensor:
        return low + (high - low) * torch.rand(count, generator=self._generator, device=self.device)

    def _normal(self, count: int, std: float) -> torch.Tensor:
        return std * torch.randn(count, generator=self._generator, device=self.device)

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        n = self.batch_size[0]
        mask = torch.ones(n, dtype=torch.bool, device=self.device)
        if tensordict is not None and "_reset" in tensordict.keys():
            mask = tensordict["_reset"].reshape(n)
        count = int(mask.sum())
        # Every draw is made for the reset envs whatever the options, so a given seed gives the
        # same stream of episodes with or without a chosen lane or pose.
        y = self.start_y + self._uniform(count, -self.start_y_noise, self.start_y_noise)
        heading = self._uniform(count, -self.start_heading_noise, self.start_heading_noise)
        speed = self._uniform(count, *self.start_speed)
        bias = self._uniform(count, -self.steer_bias, self.steer_bias)
        drift = self._uniform(count, -self.drift, self.drift)
        lane = torch.randint(2, (count,), generator=self._generator, device=self.device)
        pose = torch.stack([torch.zeros_like(y), y, heading, speed], -1)
        if tensordict is not None and keys.POSE in tensordict.keys():
            pose = tensordict[keys.POSE].reshape(n, 4)[mask].to(self.device, torch.float32)
        self._pose[mask] = pose
        self._bias[mask] = bias
        self._drift[mask] = drift
        self._previous_action[mask] = 0.0
        self._steps[mask] = 0
        if self.multimodal:
            if tensordict is not None and keys.LANE in tensordict.keys():
                lane = tensordict[keys.LANE].reshape(n)[mask].to(self.device, torch.int64)
            elif self.lane is not None:
                lane = torch.full_like(lane, self.lane)
            if ((lane < 0) | (lane > 1)).any():
                raise ValueError(f"lane must be 0 (left) or 1 (right), got {lane.tolist()}")
            self._lane[mask] = lane
        return self._state_td()

    def _state_td(self) -> TensorDictBase:
        state = {
            keys.OBSERVATION: observe(self._pose, self._previous_action),
            keys.POSE: self._pose.clone(),
            keys.STEP_COUNT: self._steps.clone(),
        }
        if self.multimodal:
            state[keys.LANE] = self._lane.clone()
        return TensorDict(state, batch_size=self.batch_size, device=self.device)

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        n = self.batch_size[0]
        action = tensordict[keys.ACTION].reshape(n, 2).to(torch.float32).clamp(-1.0, 1.0)
        x, y, heading, speed = self._pose.unbind(-1)
        steer = action[:, 0] * MAX_STEER + self._bias
        accel = action[:, 1] * MAX_ACCEL
        x = x + speed * torch.cos(heading) * DT
        y = y + speed * (torch.sin(heading) + self._drift) * DT
        heading = heading + speed / WHEELBASE * torch.tan(steer) * DT
        if self.gust_y > 0:
            y = y + self._normal(n, self.gust_y)
        if self.gust_heading > 0:
            heading = heading + self._normal(n, self.gust_heading)
        heading = torch.remainder(heading + math.pi, 2 * math.pi) - math.pi
        speed = (speed + (accel - DRAG * speed) * DT).clamp(0.0, MAX_SPEED)
        self._pose = torch.stack([x, y, heading, speed], -1)
        self._previous_action = action
        self._steps = self._steps + 1
        reward, collision = lane_reward(y, self.drivable, barrier_offset=self.barrier_offset)
        terminated = collision.unsqueeze(-1)
        truncated = (self._steps >= self.horizon) & ~terminated
        out = self._state_td()
        out.set(keys.REWARD, reward.unsqueeze(-1))
        out.set(keys.TERMINATED, terminated)
        out.set(keys.TRUNCATED, truncated)
        out.set(keys.DONE, terminated | truncated)
        return out


# -- the scripted drivers -----------------------------------------------------------------------


def lane_expert_action(observation: torch.Tensor, target_lane: torch.Tensor | int = RIGHT, *,
                       frequency: float = 2.5, damping: float = 1.0, speed_gain: float = 0.5,
                       target_speed: float = TARGET_SPEED) -> torch.Tensor:
    """A lane-keeping driver's action, float32 [..., 2], from raw :class:`~ilrl.envs.LaneEnv`
    observations ``[..., 8]`` and the target lane (0 left, 1 right; an int or a tensor [...]).

    Steering is a PD law on the lateral error e (to the lane centre) and the heading error psi,
    ``delta = -(k_e e + k_psi psi)``, with the gains scheduled on the speed v so that the linearised
    closed loop ``e'' = v^2 / L (delta + b)`` has natural ``frequency`` (rad/s) and ``damping``:
    ``k_e = frequency^2 L / v^2``, ``k_psi = 2 damping frequency L / v``. The episode's steering bias
    b and drift kappa leave a steady offset of (b + k_psi kappa) / k_e (at most 0.36 m with the
    defaults, at 10 m/s: the car stays 0.5 m inside its lane). Throttle holds
    ``target_speed`` (P control plus the drag feed-forward). Both are clipped to [-1, 1].
    """
    y = observation[..., OBS_LATERAL]
    heading = observation[..., OBS_HEADING]
    speed = observation[..., OBS_SPEED]
    centres = torch.tensor(LANE_CENTRES, dtype=observation.dtype, device=observation.device)
    target_lane = torch.as_tensor(target_lane, device=observation.device).long()
    error = y - centres[target_lane]
    v = speed.clamp_min(1.0)
    k_e = frequency**2 * WHEELBASE / v**2
    k_psi = 2 * damping * frequency * WHEELBASE / v
    steer = -(k_e * error + k_psi * heading) / MAX_STEER
    throttle = (speed_gain * (target_speed - speed) + DRAG * speed) / MAX_ACCEL
    return torch.stack([steer, throttle], -1).clamp(-1.0, 1.0)


class LaneExpert(TensorDictModuleBase):
    """The lane-keeping driver of "Comparison of Control Methods Based on Imitation Learning for
    Autonomous Driving" for :class:`~ilrl.envs.LaneEnv`, batched: a speed-scheduled
    PD steering law on the lateral and heading errors plus speed control
    (:func:`lane_expert_action`). Reads the raw ``observation`` and writes ``action``.

    With ``lane=0`` (left) or ``lane=1`` (right, the default: the paper's lane keeping) it keeps that
    lane; with ``lane=None`` it reads the multi-modal env's ``"lane"`` key (InfoGAIL's two styles).

    Example:
        >>> from ilrl.envs import LaneEnv
        >>> from ilrl.evaluation import evaluate
        >>> evaluate(LaneExpert(), LaneEnv(batch_size=10), 10)["return_mean"]  # 1.5 x 150 steps
        225.0
    """

    out_keys = [keys.ACTION]

    def __init__(self, lane: int | None = RIGHT, **gains):
        super().__init__()
        if lane is not None and lane not in (0, 1):
            raise ValueError(f"lane must be None (read the env's 'lane'), 0 (left) or 1 (right), got {lane!r}")
        self.lane = lane
        self.gains = gains
        self.in_keys = [keys.OBSERVATION] if lane is not None else [keys.OBSERVATION, keys.LANE]

    def forward(self, tensordict):
        target = self.lane if self.lane is not None else tensordict[keys.LANE]
        tensordict.set(keys.ACTION, lane_expert_action(tensordict[keys.OBSERVATION], target, **self.gains))
        return tensordict
