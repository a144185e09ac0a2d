"""Pictures of Doors episodes: a GIF of every step or a PNG strip of every k-th step."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from tensordict import TensorDictBase

from ilrl.data import keys
from ilrl.envs.doors import SIZE, START_ROW, goal_of, wall_mask

COLORS = {  # RGB, source 001's palette: walls green, start blue
    "empty": (245, 245, 245),
    "wall": (60, 150, 60),
    "start": (70, 110, 220),
    "goal": (240, 190, 40),
    "trail": (250, 180, 170),
    "agent": (210, 40, 40),
}


def doors_frame(position: torch.Tensor, start_column: int, visited: list, cell: int = 12) -> np.ndarray:
    """One RGB frame [15*cell, 15*cell, 3] of the grid with the agent, its trail, start and goal."""
    grid = np.empty((SIZE, SIZE, 3), dtype=np.uint8)
    grid[:] = COLORS["empty"]
    grid[wall_mask().numpy()] = COLORS["wall"]
    for row, column in visited:
        grid[row, column] = COLORS["trail"]
    goal_row, goal_column = goal_of(torch.tensor(start_column)).tolist()
    grid[goal_row, goal_column] = COLORS["goal"]
    grid[START_ROW, start_column] = COLORS["start"]
    grid[int(position[0]), int(position[1])] = COLORS["agent"]
    frame = grid.repeat(cell, 0).repeat(cell, 1)
    frame[::cell] = frame[:, ::cell] = 200  # grid lines
    return frame


def render_doors(rollout: TensorDictBase, path: str | Path, *, env_index: int = 0, every: int = 1,
                 fps: int = 6, cell: int = 12) -> Path:
    """Render one episode of a Doors rollout ([B, T] or [T], with ``position`` and
    ``start_column``) to ``path``: ``.gif`` animates every ``every``-th step, ``.png`` lays them
    side by side.

    Example:
        >>> import tempfile
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> rollout = DoorsEnv(batch_size=1).rollout(32, DoorsExpert())
        >>> render_doors(rollout, f"{tempfile.mkdtemp()}/episode.gif").suffix
        '.gif'
    """
    import imageio.v3 as iio

    episode = rollout[env_index] if rollout.batch_dims == 2 else rollout
    positions = torch.cat([episode[keys.POSITION][:1], episode[keys.NEXT, keys.POSITION]]).tolist()
    start_column = int(episode[keys.START_COLUMN][0])
    frames = [doors_frame(p, start_column, positions[:t], cell) for t, p in enumerate(positions)][::every]
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".gif":
        iio.imwrite(path, np.stack(frames), duration=1000 / fps, loop=0)
    elif path.suffix == ".png":
        gap = np.full((frames[0].shape[0], cell // 2, 3), 255, dtype=np.uint8)
        strip = np.concatenate([piece for frame in frames for piece in (frame, gap)][:-1], axis=1)
        iio.imwrite(path, strip)
    else:
        raise ValueError(f"render to a .gif or a .png, got {path.suffix!r}")
    return path
