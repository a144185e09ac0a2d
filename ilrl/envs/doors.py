"""The Doors grid of "Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal Imitation Learning"
as a native batched TorchRL environment.

A 15x15 grid with a wall across row 7 pierced by doors at columns 4, 9 and 14. The agent starts
on the bottom row at column ``c``; the hidden goal sits on the top row at column ``14 - c`` (the
start's mirror), so a policy can infer it from the start cell, which the observation marks with 2.
Reward is the decrease of the Euclidean distance to the goal; episodes last 32 steps and are
truncated, never terminated.

The whole batch is stepped as tensors: a ``DoorsEnv(batch_size=4096)`` moves 4096 agents in one
TorchRL step, which is how the per-step TorchRL overhead is amortised on a CPU.
"""

from __future__ import annotations

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite
from torchrl.envs import EnvBase

from ilrl.data import keys
from ilrl.envs._batched import set_reward_done_and_rng

SIZE = 15
WALL_ROW = 7
DOOR_COLUMNS = (4, 9, 14)
HORIZON = 32
START_ROW = SIZE - 1
# (row, column) deltas of actions 0 stay, 1 right, 2 down, 3 left, 4 up
ACTION_DELTAS = torch.tensor([[0, 0], [0, 1], [1, 0], [0, -1], [-1, 0]])
N_ACTIONS = 5
EMPTY, WALL, AGENT, START = 0.0, -1.0, 1.0, 2.0


def wall_mask() -> torch.Tensor:
    """Bool [15, 15], True on wall cells."""
    mask = torch.zeros(SIZE, SIZE, dtype=torch.bool)
    mask[WALL_ROW] = True
    mask[WALL_ROW, list(DOOR_COLUMNS)] = False
    return mask


def goal_of(start_column: torch.Tensor) -> torch.Tensor:
    """(row, column) of the goal for each start column, int64 [..., 2]."""
    return torch.stack([torch.zeros_like(start_column), SIZE - 1 - start_column], -1)


def move(position: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
    """Apply actions to (row, column) positions; moves into the wall or off the grid stay put."""
    target = position + ACTION_DELTAS.to(position.device)[action]
    inside = ((target >= 0) & (target < SIZE)).all(-1)
    clamped = target.clamp(0, SIZE - 1)
    blocked = wall_mask().to(position.device)[clamped[..., 0], clamped[..., 1]]
    keep = ~inside | blocked
    return torch.where(keep.unsqueeze(-1), position, target)


def observe(position: torch.Tensor, start_column: torch.Tensor) -> torch.Tensor:
    """Flattened grid, float32 [..., 225]: empty 0, wall -1, agent 1, start cell 2 (it overrides the agent)."""
    batch = position.shape[:-1]
    grid = torch.where(wall_mask(), WALL, EMPTY).to(position.device).expand(*batch, SIZE, SIZE).clone()
    flat = grid.view(*batch, SIZE * SIZE)
    agent_index = position[..., 0] * SIZE + position[..., 1]
    flat.scatter_(-1, agent_index.unsqueeze(-1), AGENT)
    start_index = START_ROW * SIZE + start_column
    flat.scatter_(-1, start_index.unsqueeze(-1), START)
    return flat


def decode(observation: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Inverse of :func:`observe`: (position [..., 2], start_column [...]) from observations.

    When no cell shows 1 the agent stands on its start cell.
    """
    start_index = (observation == START).float().argmax(-1)
    start_column = start_index - START_ROW * SIZE
    on_agent = observation == AGENT
    agent_index = torch.where(on_agent.any(-1), on_agent.float().argmax(-1), start_index)
    position = torch.stack([agent_index // SIZE, agent_index % SIZE], -1)
    return position, start_column


class DoorsEnv(EnvBase):
    """The Doors grid of the "Hands-On Imitation Learning" blog, batched: one TorchRL step moves
    ``batch_size`` agents.

    Args:
        batch_size: number of independent grids stepped together (an int or a 1-tuple).
        start_column: fix every episode's start column (0-14); ``None`` draws it uniformly.
        multimodal: draw a door per episode (InfoGAIL's three modes), written under ``"door"``.
        device: torch device of the tensors.
        seed: seed of the env's own generator.

    Keys: ``observation`` float32 [225]; ``action`` int64 index in 0..4 (stay, right, down, left,
    up); ``position`` int64 [2] and ``start_column`` int64 [] for metrics; ``door`` int64 [] when
    ``multimodal``; ``step_count`` int64 [1]. Episodes are truncated after 32 steps.

    A reset TensorDict may carry ``start_column`` (and ``door``) to choose them per env.

    Example:
        >>> env = DoorsEnv(batch_size=15)
        >>> td = env.reset(TensorDict({"start_column": torch.arange(15)}, [15]))
        >>> td["observation"].shape
        torch.Size([15, 225])
        >>> env.rollout(32, break_when_any_done=False)["next", "truncated"][:, -1].all().item()
        True
    """

    batch_locked = True

    def __init__(
        self,
        batch_size: int | tuple[int] = 1,
        start_column: int | None = None,
        multimodal: bool = False,
        device: str | torch.device = "cpu",
        seed: int | None = None,
    ):
        if isinstance(batch_size, int):
            batch_size = (batch_size,)
        if len(batch_size) != 1:
            raise ValueError(f"DoorsEnv takes a 1-d batch_size, got {batch_size}")
        if start_column is not None and not 0 <= start_column < SIZE:
            raise ValueError(f"start_column must be in 0..{SIZE - 1}, got {start_column}")
        super().__init__(batch_size=torch.Size(batch_size), device=device)
        self.start_column = start_column
        self.multimodal = multimodal
        n = self.batch_size[0]
        self.observation_spec = Composite(
            {
                keys.OBSERVATION: Bounded(-1.0, 2.0, shape=(n, SIZE * SIZE), dtype=torch.float32),
                keys.POSITION: Bounded(0, SIZE - 1, shape=(n, 2), dtype=torch.int64),
                keys.START_COLUMN: Bounded(0, SIZE - 1, shape=(n,), dtype=torch.int64),
                keys.STEP_COUNT: Bounded(0, HORIZON, shape=(n, 1), dtype=torch.int64),
                **({keys.DOOR: Bounded(0, 2, shape=(n,), dtype=torch.int64)} if multimodal else {}),
            },
            shape=(n,),
        )
        self.action_spec = Categorical(N_ACTIONS, shape=(n,), dtype=torch.int64)
        # Declared as state so that a reset TensorDict's start_column (and door) survive the
        # input filtering of TransformedEnv.reset; step ignores them.
        self.state_spec = Composite(
            {key: self.observation_spec[key].clone() for key in (keys.START_COLUMN, keys.DOOR) if key in self.observation_spec},
            shape=(n,),
        )
        set_reward_done_and_rng(self, n, seed)
        self._position = torch.zeros(n, 2, dtype=torch.int64, device=self.device)
        self._start_column = torch.zeros(n, dtype=torch.int64, device=self.device)
        self._door = torch.zeros(n, dtype=torch.int64, device=self.device)
        self._steps = torch.zeros(n, 1, dtype=torch.int64, device=self.device)

    def _set_seed(self, seed: int | None) -> None:
        self._generator.manual_seed(0 if seed is None else seed)

    def _draw(self, high: int, count: int) -> torch.Tensor:
        return torch.randint(high, (count,), generator=self._generator, device=self.device)

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        n = self.batch_size[0]
        mask = torch.ones(n, dtype=torch.bool, device=self.device)
        if tensordict is not None and "_reset" in tensordict.keys():
            mask = tensordict["_reset"].reshape(n)
        count = int(mask.sum())
        if tensordict is not None and keys.START_COLUMN in tensordict.keys():
            start = tensordict[keys.START_COLUMN].reshape(n)[mask].to(self.device)
        elif self.start_column is not None:
            start = torch.full((count,), self.start_column, dtype=torch.int64, device=self.device)
        else:
            start = self._draw(SIZE, count)
        if ((start < 0) | (start >= SIZE)).any():
            raise ValueError(f"start_column must be in 0..{SIZE - 1}, got {start.tolist()}")
        self._start_column[mask] = start
        self._position[mask] = torch.stack([torch.full_like(start, START_ROW), start], -1)
        self._steps[mask] = 0
        if self.multimodal:
            if tensordict is not None and keys.DOOR in tensordict.keys():
                self._door[mask] = tensordict[keys.DOOR].reshape(n)[mask].to(self.device)
            else:
                self._door[mask] = self._draw(len(DOOR_COLUMNS), count)
        return self._state_td()

    def _state_td(self) -> TensorDictBase:
        state = {
            keys.OBSERVATION: observe(self._position, self._start_column),
            keys.POSITION: self._position.clone(),
            keys.START_COLUMN: self._start_column.clone(),
            keys.STEP_COUNT: self._steps.clone(),
        }
        if self.multimodal:
            state[keys.DOOR] = self._door.clone()
        return TensorDict(state, batch_size=self.batch_size, device=self.device)

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        action = tensordict[keys.ACTION].reshape(self.batch_size[0]).long()
        goal = goal_of(self._start_column).float()
        before = (self._position.float() - goal).norm(dim=-1)
        self._position = move(self._position, action)
        after = (self._position.float() - goal).norm(dim=-1)
        self._steps = self._steps + 1
        out = self._state_td()
        truncated = self._steps >= HORIZON
        out.set(keys.REWARD, (before - after).unsqueeze(-1))
        out.set(keys.TERMINATED, torch.zeros_like(truncated))
        out.set(keys.TRUNCATED, truncated)
        out.set(keys.DONE, truncated.clone())
        return out
