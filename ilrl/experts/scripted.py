"""Scripted experts: the Doors expert of "Hands-On Imitation Learning: From Behaviour Cloning to
Multi-Modal Imitation Learning" and the lane-keeping drivers of "Comparison of Control Methods Based
on Imitation Learning for Autonomous Driving"."""

from __future__ import annotations

import torch
from tensordict.nn import TensorDictModuleBase

from ilrl.data import keys
from ilrl.envs import doors
from ilrl.envs import lane as lane_env

_DOORS = torch.tensor([[doors.WALL_ROW, c] for c in doors.DOOR_COLUMNS], dtype=torch.float32)


def doors_expert_action(
    position: torch.Tensor, start_column: torch.Tensor, door: torch.Tensor | None = None
) -> torch.Tensor:
    """The Doors expert's action (the "Hands-On Imitation Learning" blog's expert) for each (row,
    column) ``position``, int64 [...].

    Below the wall it heads for the nearest door (or ``door``, when pinned), then for the goal;
    it never stays before the goal and stays on it. Among the moves that do not hit the wall or
    leave the grid it picks the one whose direction is closest (cosine) to the target direction,
    the lowest action index on ties.
    """
    pos = position.float()
    goal = doors.goal_of(start_column).float()
    door_cells = _DOORS.to(position.device)
    if door is None:
        distances = (pos.unsqueeze(-2) - door_cells).norm(dim=-1)
        door = distances.argmin(-1)  # argmin keeps the first (lowest index) door on ties
    below_wall = position[..., 0] > doors.WALL_ROW
    target = torch.where(below_wall.unsqueeze(-1), door_cells[door], goal)
    direction = target - pos
    deltas = doors.ACTION_DELTAS.to(position.device)
    moves = deltas[1:].float()  # staying is never chosen before the goal
    cosine = (direction.unsqueeze(-2) * moves).sum(-1) / direction.norm(dim=-1, keepdim=True).clamp_min(1e-9)
    landing = position.unsqueeze(-2) + deltas[1:]
    inside = ((landing >= 0) & (landing < doors.SIZE)).all(-1)
    clamped = landing.clamp(0, doors.SIZE - 1)
    blocked = doors.wall_mask().to(position.device)[clamped[..., 0], clamped[..., 1]] | ~inside
    cosine = cosine.masked_fill(blocked, -float("inf"))
    action = cosine.argmax(-1) + 1  # argmax keeps the lowest index on ties
    at_goal = (position == goal.long()).all(-1)
    return torch.where(at_goal, torch.zeros_like(action), action)


class DoorsExpert(TensorDictModuleBase):
    """The scripted Doors expert of the "Hands-On Imitation Learning" blog as a batched
    TensorDictModule.

    Reads ``observation`` (and decodes the agent's position and start cell from it; the goal is the
    start's mirror) and writes ``action``. With ``door=k`` it always goes through door ``k`` (0, 1, 2
    for columns 4, 9, 14); with ``door="from_env"`` it reads the multi-modal env's ``"door"`` key.
    Over the 15 start columns it scores 16.33 ± 1.97.

    Example:
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.evaluation import evaluate
        >>> round(evaluate(DoorsExpert(), DoorsEnv())["return_mean"], 2)
        16.33
    """

    in_keys = [keys.OBSERVATION]
    out_keys = [keys.ACTION]

    def __init__(self, door: int | str | None = None):
        super().__init__()
        if door is not None and door != "from_env" and door not in range(len(doors.DOOR_COLUMNS)):
            raise ValueError(f"door must be None, 'from_env' or 0..{len(doors.DOOR_COLUMNS) - 1}, got {door!r}")
        self.door = door
        if door == "from_env":
            self.in_keys = [keys.OBSERVATION, keys.DOOR]

    def forward(self, tensordict):
        position, start_column = doors.decode(tensordict[keys.OBSERVATION])
        door = self.door
        if door == "from_env":
            door = tensordict[keys.DOOR]
        elif door is not None:
            door = torch.full_like(start_column, door)
        tensordict.set(keys.ACTION, doors_expert_action(position, start_column, door))
        return tensordict


def lane_expert_action(observation: torch.Tensor, target_lane: torch.Tensor | int = lane_env.RIGHT, *,
                       frequency: float = 2.5, damping: float = 1.0, speed_gain: float = 0.5,
                       target_speed: float = lane_env.TARGET_SPEED) -> torch.Tensor:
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
    y = observation[..., lane_env.OBS_LATERAL]
    heading = observation[..., lane_env.OBS_HEADING]
    speed = observation[..., lane_env.OBS_SPEED]
    centres = torch.tensor(lane_env.LANE_CENTRES, dtype=observation.dtype, device=observation.device)
    target_lane = torch.as_tensor(target_lane, device=observation.device).long()
    error = y - centres[target_lane]
    v = speed.clamp_min(1.0)
    k_e = frequency**2 * lane_env.WHEELBASE / v**2
    k_psi = 2 * damping * frequency * lane_env.WHEELBASE / v
    steer = -(k_e * error + k_psi * heading) / lane_env.MAX_STEER
    throttle = (speed_gain * (target_speed - speed) + lane_env.DRAG * speed) / lane_env.MAX_ACCEL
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

    def __init__(self, lane: int | None = lane_env.RIGHT, **gains):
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
