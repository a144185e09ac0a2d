"""Scripted experts (source 001's Doors expert)."""

from __future__ import annotations

import torch
from tensordict.nn import TensorDictModuleBase

from ilrl.data import keys
from ilrl.envs import doors

_DOORS = torch.tensor([[doors.WALL_ROW, c] for c in doors.DOOR_COLUMNS], dtype=torch.float32)


def doors_expert_action(
    position: torch.Tensor, start_column: torch.Tensor, door: torch.Tensor | None = None
) -> torch.Tensor:
    """Source 001's expert action for each (row, column) ``position``, int64 [...].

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
    """Source 001's scripted Doors expert as a batched TensorDictModule.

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
