"""The Doors grid of "Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal Imitation Learning"
as an exact tabular MDP, and MaxEnt IRL on it (the blog's table has no true MaxEnt IRL row).

The state is ``(agent row, agent column, start column)``: 15 * 15 * 15 = 3375 states, indexed
``(row * 15 + column) * 15 + start`` (:func:`state_index`). The start column never changes and
fixes the goal, ``(0, 14 - start)``, so the tabular state holds exactly what the observation
shows (the agent's cell and the start cell marked 2). Actions, moves, walls and the reward
(the decrease of the Euclidean distance to the goal) are those of :class:`ilrl.envs.DoorsEnv`,
computed with its own helpers (:func:`ilrl.envs.doors.move`, :func:`~ilrl.envs.doors.goal_of`,
:func:`~ilrl.envs.doors.wall_mask`); ``H = 32``; ``rho`` is uniform over the 15 start states. The
transitions are deterministic and stored sparse (:meth:`ilrl.envs.tabular.FiniteMDP.deterministic`),
so values and occupancies are exact and cost milliseconds.

:func:`maxent_doors` runs Ziebart's MaxEnt IRL (:func:`ilrl.tabular.maxent_irl`) on the blog's
low-data protocol and evaluates the recovered soft-optimal policy exactly, one value per start
column, which is what the main job's table reports for every other method.
"""

from __future__ import annotations

import functools
import time

import numpy as np
import torch
from scipy import sparse

from ilrl.envs import doors
from ilrl.envs.tabular import DTYPE, FiniteMDP, Trajectories
from ilrl.tabular.maxent import maxent_irl

SIZE = doors.SIZE
N_STATES = SIZE**3
FEATURES = ("cells", "goal_offset", "cells+goal_offset")


def state_index(row: torch.Tensor, column: torch.Tensor, start_column: torch.Tensor) -> torch.Tensor:
    """Tabular state of ``(row, column, start column)`` (int64 tensors of one shape): ``(row * 15 + column) * 15 + start``.

    Example:
        >>> state_index(torch.tensor(14), torch.tensor(3), torch.tensor(3)).item()  # the start state of column 3
        3198
    """
    return (row * SIZE + column) * SIZE + start_column


def state_coordinates(state: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Inverse of :func:`state_index`: ``(row, column, start column)``.

    Example:
        >>> [int(x) for x in state_coordinates(torch.tensor(3198))]
        [14, 3, 3]
    """
    return state // (SIZE * SIZE), (state // SIZE) % SIZE, state % SIZE


def start_states() -> torch.Tensor:
    """The 15 start states, ordered by start column: the agent on row 14 at its start column.

    Example:
        >>> start_states()[:3].tolist()
        [3150, 3166, 3182]
    """
    columns = torch.arange(SIZE)
    return state_index(torch.full_like(columns, doors.START_ROW), columns, columns)


def _all_states() -> tuple[torch.Tensor, torch.Tensor]:
    """``(position [S, 2], start column [S])`` of every tabular state."""
    row, column, start = state_coordinates(torch.arange(N_STATES))
    return torch.stack([row, column], -1), start


@functools.cache
def doors_mdp() -> FiniteMDP:
    """The Doors grid as a :class:`~ilrl.envs.tabular.FiniteMDP` (3375 states, 5 actions, ``H = 32``),
    with the scripted expert (:func:`ilrl.envs.doors.doors_expert_action`) as ``expert_policy``.

    Wall cells are states too (unreachable: no move enters the wall). Cached: treat it as read-only.

    Example:
        >>> mdp = doors_mdp()
        >>> mdp.n_states, mdp.n_actions, mdp.horizon
        (3375, 5, 32)
        >>> round(mdp.value(mdp.expert_policy), 2)  # the scripted expert's mean return over the 15 starts
        16.33
    """
    position, start = _all_states()
    n_actions = doors.N_ACTIONS
    actions = torch.arange(n_actions).expand(N_STATES, n_actions)
    moved = doors.move(position.unsqueeze(1).expand(N_STATES, n_actions, 2), actions)  # [S, A, 2]
    next_state = state_index(moved[..., 0], moved[..., 1], start.unsqueeze(1).expand(N_STATES, n_actions))
    goal = doors.goal_of(start).to(DTYPE).unsqueeze(1)  # [S, 1, 2]
    before = (position.to(DTYPE).unsqueeze(1) - goal).norm(dim=-1)
    rewards = before - (moved.to(DTYPE) - goal).norm(dim=-1)  # [S, A]: the decrease of the distance to the goal
    rho = torch.zeros(N_STATES, dtype=DTYPE)
    rho[start_states()] = 1.0 / SIZE
    expert = torch.nn.functional.one_hot(doors.doors_expert_action(position, start), n_actions).to(DTYPE)
    return FiniteMDP.deterministic(next_state, rewards, rho, doors.HORIZON, expert)


def next_states() -> torch.Tensor:
    """``s' = next_state[s, a]`` of :func:`doors_mdp`, int64 ``[S, A]``.

    Example (from the start state of column 3: stay, right, down (the grid's edge: stay), left, up):
        >>> [[int(x) for x in state_coordinates(s)] for s in next_states()[3198]]
        [[14, 3, 3], [14, 4, 3], [14, 3, 3], [14, 2, 3], [13, 3, 3]]
    """
    matrix = doors_mdp().transition_matrix(0)
    return torch.from_numpy(matrix.indices.astype(np.int64)).reshape(N_STATES, doors.N_ACTIONS)


def doors_features(kind: str = "cells+goal_offset") -> sparse.csr_matrix:
    """Reward features ``phi(s, a)`` for MaxEnt IRL, sparse ``[S * A, K]``: indicators of the cell the action lands on.

    * ``"cells"``: which of the 225 cells ``(row, column)`` (K = 225). The reward of a cell is
      shared by all start columns, as a reward over the grid's flat encoding would be; it cannot
      say where each start's goal is.
    * ``"goal_offset"``: the offset ``(row - 0, column - (14 - start))`` of that cell from the goal
      (15 * 29 = 435), a goal-relative grid: the goal is the start's mirror, which the observation
      shows, as the egocentric encoding of the BC recipe also uses. It knows nothing of walls or doors.
    * ``"cells+goal_offset"`` (default): both (K = 660), so the reward can single out the goal
      and the door cells.

    Features of the landing cell are Ziebart's path features (the sum over the states a path
    visits); none of them is the true reward, which MaxEnt must recover.

    Example:
        >>> doors_features("cells").shape, doors_features().shape
        ((16875, 225), (16875, 660))
    """
    if kind not in FEATURES:
        raise ValueError(f"features must be one of {FEATURES}, got {kind!r}")
    row, column, start = state_coordinates(next_states().reshape(-1))
    blocks = []
    if "cells" in kind.split("+"):
        blocks.append((row * SIZE + column, SIZE * SIZE))
    if "goal_offset" in kind.split("+"):
        offset = column - (SIZE - 1 - start) + (SIZE - 1)  # 0 .. 28
        blocks.append((row * (2 * SIZE - 1) + offset, SIZE * (2 * SIZE - 1)))
    n_rows = row.numel()
    matrices = [sparse.csr_matrix((np.ones(n_rows), (np.arange(n_rows), index.numpy())), shape=(n_rows, width))
                for index, width in blocks]
    return sparse.hstack(matrices, format="csr")


def doors_demonstrations(n_transitions: int | None = doors.LOW_DATA_TRANSITIONS) -> tuple[Trajectories, torch.Tensor]:
    """The blog's expert data as tabular trajectories: ``(Trajectories [N, 32], lengths [N])``.

    The first ``n_transitions`` state-action pairs of the 15 scripted-expert trajectories ordered
    by start column (:func:`ilrl.experts.expert_demonstrations` and
    :func:`ilrl.data.subset_trajectories`; 240: columns 0-6 and half of column 7), observations
    mapped to tabular states with :func:`ilrl.envs.doors.decode`. A trajectory cut after ``L < 32``
    pairs has ``lengths = L`` and holds the state its last action reached at index ``L``
    (the layout :func:`ilrl.tabular.maxent_irl` reads); later entries are 0.

    Example:
        >>> data, lengths = doors_demonstrations(240)
        >>> data.states.shape, lengths.tolist()
        (torch.Size([8, 32]), [32, 32, 32, 32, 32, 32, 32, 16])
    """
    from ilrl.data import keys, subset_trajectories
    from ilrl.data.validate import as_tensordict
    from ilrl.experts import expert_demonstrations

    td = as_tensordict(subset_trajectories(expert_demonstrations("doors"), n_transitions=n_transitions))
    position, start = doors.decode(td[keys.OBSERVATION])
    next_position, _ = doors.decode(td[keys.NEXT, keys.OBSERVATION])
    state = state_index(position[:, 0], position[:, 1], start)
    next_state = state_index(next_position[:, 0], next_position[:, 1], start)
    episodes = td[keys.EPISODE]
    ids = episodes.unique(sorted=True)
    horizon = doors.HORIZON
    states = torch.zeros(ids.numel(), horizon, dtype=torch.int64)
    actions = torch.zeros(ids.numel(), horizon, dtype=torch.int64)
    lengths = torch.zeros(ids.numel(), dtype=torch.int64)
    for i, episode in enumerate(ids):
        rows = torch.nonzero(episodes == episode).squeeze(-1)
        length = rows.numel()
        states[i, :length], actions[i, :length], lengths[i] = state[rows], td[keys.ACTION][rows].long(), length
        if length < horizon:
            states[i, length] = next_state[rows[-1]]
    return Trajectories(states, actions), lengths


def start_values(mdp: FiniteMDP, policy: torch.Tensor) -> torch.Tensor:
    """Exact return of ``policy`` from each of the 15 start states (true reward), float64 ``[15]``.

    Example:
        >>> mdp = doors_mdp()
        >>> [round(v, 2) for v in start_values(mdp, mdp.expert_policy)[:3].tolist()]
        [19.8, 18.44, 17.2]
    """
    values, _ = mdp.evaluate(policy)
    return values[0, start_states()]


def greedy(policy: torch.Tensor) -> torch.Tensor:
    """The deterministic policy that plays the most probable action (the lowest index on ties).

    Example:
        >>> greedy(torch.tensor([[0.2, 0.4, 0.4]])).tolist()
        [[0.0, 1.0, 0.0]]
    """
    return torch.nn.functional.one_hot(policy.argmax(-1), policy.shape[-1]).to(DTYPE)


def maxent_doors(
    n_transitions: int | None = doors.LOW_DATA_TRANSITIONS,
    seed: int = 0,
    features: str = "cells+goal_offset",
    learning_rate: float = 5.0,
    n_iterations: int = 300,
    l2: float = 0.0,
) -> dict:
    """MaxEnt IRL (Ziebart et al., 2008) on the Doors grid, evaluated exactly on the 15 start columns.

    Trains :func:`ilrl.tabular.maxent_irl` on :func:`doors_demonstrations` (the blog's first 240
    expert pairs; the half trajectory of column 7 enters through its prefix likelihood) with
    :func:`doors_features`, recovers a reward and its soft-optimal policy, and returns the exact
    value of that (stochastic) policy from every start column, in the keys of ``metrics.json``:
    ``return_mean``, ``return_std`` (population std over the 15 starts), ``returns``,
    ``n_episodes`` (15), ``expert_return``, ``random_return`` and ``normalized_return`` (against
    :func:`ilrl.evaluation.doors_reference_returns`, the main table's references), and the same
    for the policy's greedy version (``greedy_*``: what a deterministic evaluation of it would score).

    Everything is exact and deterministic (fixed data, zero initial weights, no sampling), so
    ``seed`` changes nothing; it is recorded so that the main job can treat this like a recipe.

    Example:
        >>> metrics = maxent_doors(features="cells", n_iterations=5)
        >>> metrics["n_episodes"], len(metrics["returns"])
        (15, 15)
    """
    from ilrl.evaluation import doors_reference_returns, normalized_return

    begin = time.perf_counter()
    mdp = doors_mdp()
    data, lengths = doors_demonstrations(n_transitions)
    result = maxent_irl(mdp, data, doors_features(features), learning_rate=learning_rate,
                        n_iterations=n_iterations, l2=l2, lengths=lengths)
    reference = doors_reference_returns()
    metrics = {}
    for prefix, policy in (("", result.policy), ("greedy_", greedy(result.policy))):
        returns = start_values(mdp, policy)
        mean = float(returns.mean())
        metrics.update({
            f"{prefix}return_mean": mean,
            f"{prefix}return_std": float(returns.std(unbiased=False)),
            f"{prefix}returns": returns.tolist(),
            f"{prefix}normalized_return": normalized_return(mean, reference["expert_return"], reference["random_return"]),
        })
    uniform = torch.full((mdp.n_states, mdp.n_actions), 1.0 / mdp.n_actions, dtype=DTYPE)
    metrics.update({
        "n_episodes": SIZE,
        "expert_return": reference["expert_return"],
        "random_return": reference["random_return"],
        "random_return_exact": float(start_values(mdp, uniform).mean()),
        "imitation_gap": reference["expert_return"] - metrics["return_mean"],
        "feature_gap": result.feature_gap,
        "features": features,
        "n_features": int(result.weights.numel()),
        "n_transitions": int(lengths.sum()),
        "n_iterations": n_iterations,
        "learning_rate": learning_rate,
        "l2": l2,
        "seed": seed,
        "deterministic": True,
        "wall_time_s": time.perf_counter() - begin,
    })
    return metrics
