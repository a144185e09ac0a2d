"""The Doors grid of "Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal Imitation Learning"
as a native batched TorchRL environment.

A 15x15 grid with a wall across row 7 pierced by doors at columns 4, 9 and 14. The agent starts
on the bottom row at column ``c``; the hidden goal sits on the top row at column ``14 - c`` (the
start's mirror), so a policy can infer it from the start cell, which the observation marks with 2.
Reward is the decrease of the Euclidean distance to the goal; episodes last 32 steps and are
truncated, never terminated.

The whole batch is stepped as tensors: a ``DoorsEnv(batch_size=4096)`` moves 4096 agents in one
TorchRL step, which is how the per-step TorchRL overhead is amortised on a CPU.

The task's scripted expert (:class:`DoorsExpert`, :func:`doors_expert_action`) is defined here,
with the task; :mod:`ilrl.experts` exports it beside the expert zoo.
"""

from __future__ import annotations

import functools

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from torchrl.data import Bounded, Categorical, Composite
from torchrl.envs import EnvBase

from ilrl.data import keys
from ilrl.envs._batched import set_reward_done_and_rng

SIZE = 15
WALL_ROW = 7
DOOR_COLUMNS = (4, 9, 14)
HORIZON = 32
START_ROW = SIZE - 1
# The low-data protocol of the "Hands-On Imitation Learning" blog: the first 240 state-action pairs
# of the scripted expert's 15 trajectories, ordered by start column (what `demos.n_transitions=auto` keeps).
LOW_DATA_TRANSITIONS = 240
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


# (row, column) of each cell index
_CELL_POSITION = torch.stack(torch.meshgrid(torch.arange(SIZE), torch.arange(SIZE), indexing="ij"), -1).reshape(-1, 2)
# _decode_cells' weights are cell index + _SHIFT; the walls (12 cells of -1) add _WALL_WEIGHT.
_SHIFT = 256
_WALL_WEIGHT = -float((wall_mask().flatten().nonzero() + _SHIFT).sum())


def _decode_cells(observation: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """(agent cell row * 15 + column, start column), int64 [...] each, of observations of the
    grid's states (:func:`observe` of an agent on a free cell), float32 or int8. Why sums rather than a search over the 225 cells: such an observation is fixed
    by two sums, the bottom row's value x (value - 1) x column (twice the start column, as only the
    start cell shows 2) and all cells' value x (index + 256) (the walls' and the start cell's known
    share, plus the agent's index + 256 where it shows 1), and a sum costs a fraction of a
    comparison and an argmax over the grid. Every partial sum is an integer far below 2**24, so
    the float32 sums are exact in any order."""
    cells = observation.float()
    bottom = cells[..., START_ROW * SIZE :]
    columns = torch.arange(SIZE, dtype=cells.dtype, device=cells.device)
    start_column = (bottom * (bottom - 1) * columns).sum(-1) / 2
    start_cell = START_ROW * SIZE + start_column
    weights = torch.arange(_SHIFT, _SHIFT + SIZE * SIZE, dtype=cells.dtype, device=cells.device)
    agent = (cells * weights).sum(-1) - _WALL_WEIGHT - START * (start_cell + _SHIFT)  # 0 if not shown
    agent_cell = torch.where(agent >= _SHIFT, agent - _SHIFT, start_cell)
    return agent_cell.long(), start_column.long()


def decode(observation: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Inverse of :func:`observe`: (position [..., 2], start_column [...]) from observations.

    When no cell shows 1 the agent stands on its start cell. A search over the cells, so that it
    reads any input the same way, such as a gradient penalty's interpolates between observations
    (:class:`DoorsExpert` decodes the env's own observations by two sums instead).
    """
    start_index = (observation == START).float().argmax(-1)
    start_column = start_index - START_ROW * SIZE
    on_agent = observation == AGENT
    agent_index = torch.where(on_agent.any(-1), on_agent.float().argmax(-1), start_index)
    position = torch.stack([agent_index // SIZE, agent_index % SIZE], -1)
    return position, start_column


# The rules of move, goal_of and observe as look-up tables over the 225 cells, which is how DoorsEnv
# steps: one gather per rule instead of the arithmetic on every grid of the batch.
_NEXT_CELL = move(_CELL_POSITION.unsqueeze(1).expand(-1, N_ACTIONS, 2), torch.arange(N_ACTIONS).expand(SIZE * SIZE, -1))
_NEXT_CELL = (_NEXT_CELL[..., 0] * SIZE + _NEXT_CELL[..., 1]).flatten()  # [cell * 5 + action]
# each cell's distance to each start column's goal [start, cell], as a step computes it on positions
_GOAL_DISTANCE = (_CELL_POSITION.float() - goal_of(torch.arange(SIZE)).float().unsqueeze(1)).norm(dim=-1)
# the reward, distance before - distance after, of every [(start * 225 + cell) * 5 + action]
_REWARD = (_GOAL_DISTANCE.unsqueeze(-1) - _GOAL_DISTANCE[:, _NEXT_CELL].view(SIZE, SIZE * SIZE, N_ACTIONS)).flatten()
_BACKGROUND = torch.where(wall_mask(), WALL, EMPTY).flatten()


class _Grids:
    """DoorsEnv's state, a plain object (an env attribute's assignment goes through
    ``nn.Module.__setattr__``, a sizeable share of a step at small batches)."""

    __slots__ = ("cell", "start_column", "start_cell", "reward_offset", "door", "steps")

    def __init__(self, n: int, device: torch.device):
        zeros = functools.partial(torch.zeros, n, dtype=torch.int64, device=device)
        self.cell = zeros()  # the agent's cell, row * 15 + column
        self.start_column = zeros()
        self.start_cell = zeros()  # the start cell's index in the flattened batch of observations
        self.reward_offset = zeros()  # start column * 225 * 5, the start's block of _REWARD
        self.door = zeros()
        self.steps = torch.zeros(n, 1, dtype=torch.int64, device=device)


class DoorsEnv(EnvBase):
    """The Doors grid of the "Hands-On Imitation Learning" blog, batched: one TorchRL step moves
    ``batch_size`` agents.

    Args:
        batch_size: number of independent grids stepped together (an int or a 1-tuple).
        start_column: fix every episode's start column (0-14); ``None`` draws it uniformly.
        multimodal: draw a door per episode (InfoGAIL's three modes), written under ``"door"``.
        device: torch device of the tensors.
        seed: seed of the env's own generator.
        observation_dtype: ``torch.float32`` (the default) or ``torch.int8``, which holds the
            same cell values in a quarter of the memory (what a collector stores and copies each
            step); a policy reads it through a Doors encoder (:func:`~ilrl.modules.make_doors_encoder`
            ``egocentric`` and ``position`` decode either) or a cast to float, and then computes
            exactly what it computes on the float32 observation.
        lean: :meth:`step_and_maybe_reset`, a collector's per-step call, written out
            (:func:`ilrl.fast.envs.lean_doors_step_and_maybe_reset`, the same TensorDicts bitwise) rather
            than TorchRL's generic ``step`` and ``step_mdp``; ``False`` for TorchRL's own.

    Keys: ``observation`` float32 (or ``observation_dtype``) [225]; ``action`` int64 index in 0..4
    (stay, right, down, left, up); ``position`` int64 [2] and ``start_column`` int64 [] for metrics; ``door`` int64 [] when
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
        observation_dtype: torch.dtype = torch.float32,
        lean: bool = True,
    ):
        if isinstance(batch_size, int):
            batch_size = (batch_size,)
        if len(batch_size) != 1:
            raise ValueError(f"DoorsEnv takes a 1-d batch_size, got {batch_size}")
        if start_column is not None and not 0 <= start_column < SIZE:
            raise ValueError(f"start_column must be in 0..{SIZE - 1}, got {start_column}")
        if observation_dtype not in (torch.float32, torch.int8):
            raise ValueError(f"observation_dtype must be torch.float32 or torch.int8, got {observation_dtype}")
        super().__init__(batch_size=torch.Size(batch_size), device=device)
        self.start_column = start_column
        self.multimodal = multimodal
        self.lean = lean
        n = self.batch_size[0]
        self.observation_spec = Composite(
            {
                keys.OBSERVATION: Bounded(-1, 2, shape=(n, SIZE * SIZE), dtype=observation_dtype),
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
        device = self.device
        self._next_cell = _NEXT_CELL.to(device)
        self._reward = _REWARD.to(device)
        self._cell_position = _CELL_POSITION.to(device)
        self._background = _BACKGROUND.to(device, observation_dtype)
        self._grid_offset = torch.arange(n, device=device) * (SIZE * SIZE)  # each grid's first cell
        self._grids = _Grids(n, device)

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
        grids = self._grids
        grids.start_column[mask] = start
        grids.cell[mask] = START_ROW * SIZE + start
        grids.start_cell = self._grid_offset + START_ROW * SIZE + grids.start_column
        grids.reward_offset = grids.start_column * (SIZE * SIZE * N_ACTIONS)
        grids.steps[mask] = 0
        if self.multimodal:
            if tensordict is not None and keys.DOOR in tensordict.keys():
                grids.door[mask] = tensordict[keys.DOOR].reshape(n)[mask].to(self.device)
            else:
                grids.door[mask] = self._draw(len(DOOR_COLUMNS), count)
        return TensorDict(self._state(), batch_size=self.batch_size, device=self.device)

    def _state(self) -> dict[str, torch.Tensor]:
        """This step's observation (observe's grid, written as the background with two cells set)
        and state keys, each a tensor of its own."""
        grids, n = self._grids, self.batch_size[0]
        observation = self._background.expand(n, SIZE * SIZE).clone()
        flat = observation.view(-1)
        flat.index_fill_(0, self._grid_offset + grids.cell, AGENT)
        flat.index_fill_(0, grids.start_cell, START)  # the start cell overrides the agent
        state = {
            keys.OBSERVATION: observation,
            keys.POSITION: self._cell_position.index_select(0, grids.cell),
            keys.START_COLUMN: grids.start_column.clone(),
            keys.STEP_COUNT: grids.steps.clone(),
        }
        if self.multimodal:
            state[keys.DOOR] = grids.door.clone()
        return state

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        grids = self._grids
        action = tensordict.get(keys.ACTION).reshape(self.batch_size[0]).long()
        move_index = torch.add(action, grids.cell, alpha=N_ACTIONS)  # cell * 5 + action
        reward = self._reward.index_select(0, move_index + grids.reward_offset)
        grids.cell = self._next_cell.index_select(0, move_index)
        grids.steps = grids.steps + 1
        state = self._state()
        truncated = grids.steps >= HORIZON
        state[keys.REWARD] = reward.unsqueeze(-1)
        state[keys.TERMINATED] = torch.zeros_like(truncated)
        state[keys.TRUNCATED] = truncated
        state[keys.DONE] = truncated.clone()
        return TensorDict(state, batch_size=self.batch_size, device=self.device)

    def step_and_maybe_reset(self, tensordict: TensorDictBase) -> tuple[TensorDictBase, TensorDictBase]:
        """TorchRL's ``step_and_maybe_reset``; with ``lean`` (the default) written out where it
        would take its generic path only (no device cast, partial step, preset ``"next"``, type
        checks, hooks or compiled step)."""
        if self.lean:
            from ilrl.fast.envs import lean_doors_step_and_maybe_reset

            stepped = lean_doors_step_and_maybe_reset(self, tensordict)
            if stepped is not None:
                return stepped
        return super().step_and_maybe_reset(tensordict)


# -- the scripted expert ------------------------------------------------------------------------

_DOORS = torch.tensor([[WALL_ROW, c] for c in DOOR_COLUMNS], dtype=torch.float32)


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
    goal = goal_of(start_column).float()
    door_cells = _DOORS.to(position.device)
    if door is None:
        distances = (pos.unsqueeze(-2) - door_cells).norm(dim=-1)
        door = distances.argmin(-1)  # argmin keeps the first (lowest index) door on ties
    below_wall = position[..., 0] > WALL_ROW
    target = torch.where(below_wall.unsqueeze(-1), door_cells[door], goal)
    direction = target - pos
    deltas = ACTION_DELTAS.to(position.device)
    moves = deltas[1:].float()  # staying is never chosen before the goal
    cosine = (direction.unsqueeze(-2) * moves).sum(-1) / direction.norm(dim=-1, keepdim=True).clamp_min(1e-9)
    landing = position.unsqueeze(-2) + deltas[1:]
    inside = ((landing >= 0) & (landing < SIZE)).all(-1)
    clamped = landing.clamp(0, SIZE - 1)
    blocked = wall_mask().to(position.device)[clamped[..., 0], clamped[..., 1]] | ~inside
    cosine = cosine.masked_fill(blocked, -float("inf"))
    action = cosine.argmax(-1) + 1  # argmax keeps the lowest index on ties
    at_goal = (position == goal.long()).all(-1)
    return torch.where(at_goal, torch.zeros_like(action), action)


@functools.cache
def _expert_actions(device: torch.device) -> torch.Tensor:
    """:func:`doors_expert_action` of every (door choice, start column, cell), int64 [4 * 15 * 225]:
    the index is (door choice * 15 + start column) * 225 + cell, door choice 0 for the nearest door
    and 1 + k for door k. Why a table: the rule is a dozen tensor operations per grid; the table
    is the rule evaluated once, on every state, and read with one gather."""
    start_column = torch.arange(SIZE).repeat_interleave(SIZE * SIZE)
    position = _CELL_POSITION.repeat(SIZE, 1)
    nearest = doors_expert_action(position, start_column)
    pinned = [doors_expert_action(position, start_column, torch.full_like(start_column, k)) for k in range(len(DOOR_COLUMNS))]
    return torch.cat([nearest, *pinned]).to(device)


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
        if door is not None and door != "from_env" and door not in range(len(DOOR_COLUMNS)):
            raise ValueError(f"door must be None, 'from_env' or 0..{len(DOOR_COLUMNS) - 1}, got {door!r}")
        self.door = door
        if door == "from_env":
            self.in_keys = [keys.OBSERVATION, keys.DOOR]

    def forward(self, tensordict):
        observation = tensordict[keys.OBSERVATION]
        cell, start_column = _decode_cells(observation)
        if self.door == "from_env":
            choice = tensordict[keys.DOOR].to(cell.device) + 1
        else:
            choice = 0 if self.door is None else self.door + 1
        index = (choice * SIZE + start_column) * (SIZE * SIZE) + cell
        tensordict.set(keys.ACTION, _expert_actions(observation.device)[index])
        return tensordict
