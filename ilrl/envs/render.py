"""Pictures of episodes: Doors as a GIF of every step or a PNG strip of every k-th step; lane
keeping as a top-down PNG of the cars' paths on the road; an episode of a pixel env (MuJoCo,
dm-control) as a GIF (:func:`record_episode`, :func:`write_gif`: ``record_video=true``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from tensordict import TensorDictBase

from ilrl.data import keys
from ilrl.data.demos import first_episode_mask
from ilrl.envs.doors import SIZE, START_ROW, goal_of, wall_mask
from ilrl.envs.lane import CAR_WIDTH, LANE_WIDTH

COLORS = {  # RGB, the "Hands-On Imitation Learning" blog's palette: walls green, start blue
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


LANE_COLORS = ("tab:blue", "tab:orange")  # paths of episodes whose target lane is left (0) / right (1)


def lane_paths(rollout: TensorDictBase) -> list[tuple[np.ndarray, bool, int | None]]:
    """Per env of a lane rollout ([B, T] or [T], with ``pose``): the (x, y) path of its first episode
    (the reset pose, then every step's until the first done), whether it ended in a collision, and its
    target ``lane`` (None on the single-lane task)."""
    if rollout.batch_dims == 1:
        rollout = rollout.unsqueeze(0)
    poses = torch.cat([rollout[keys.POSE][:, :1], rollout[keys.NEXT, keys.POSE]], 1)
    done = rollout[keys.NEXT, keys.DONE].reshape(rollout.shape)
    terminated = rollout[keys.NEXT, keys.TERMINATED].reshape(rollout.shape)
    paths = []
    for i in range(rollout.shape[0]):
        ends = done[i].nonzero().flatten()
        last = int(ends[0]) if ends.numel() else rollout.shape[1] - 1
        lane = int(rollout[keys.LANE][i, 0]) if keys.LANE in rollout.keys() else None
        paths.append((poses[i, : last + 2, :2].numpy(), bool(terminated[i, last]), lane))
    return paths


def render_lane(rollout: TensorDictBase, path: str | Path, *, env_indices=None, title: str | None = None,
                barrier_offset: float | None = None) -> Path:
    """A top-down PNG of lane-keeping episodes: the road (grey, its edges solid, the centre line
    dashed, the barriers dark), each env's first-episode path (x along the road, y across it; the y
    axis is stretched), a cross where a car hit a barrier. Paths are coloured by the episode's target
    ``lane`` on the multi-modal task (blue left, orange right), by env otherwise.

    Args:
        rollout: a [B, T] (or [T]) rollout of :class:`~ilrl.envs.LaneEnv` with ``pose``.
        path: where to write the ``.png``.
        env_indices: which envs to draw (all by default).
        title: the figure's title.
        barrier_offset: distance of the barriers beyond the road edges (the env's default if None).

    Example:
        >>> import tempfile
        >>> from ilrl.envs import LaneEnv
        >>> from ilrl.experts import LaneExpert
        >>> rollout = LaneEnv(batch_size=4, multimodal=True, drivable="road").rollout(150, LaneExpert(lane=None))
        >>> render_lane(rollout, f"{tempfile.mkdtemp()}/lanes.png").suffix
        '.png'
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    if path.suffix != ".png":
        raise ValueError(f"render lane rollouts to a .png, got {path.suffix!r}")
    paths = lane_paths(rollout)
    if env_indices is not None:
        paths = [paths[i] for i in env_indices]
    barrier = LANE_WIDTH + (CAR_WIDTH if barrier_offset is None else barrier_offset)
    x_max = max(float(xy[:, 0].max()) for xy, _, _ in paths) if paths else 1.0
    x_min = min(float(xy[:, 0].min()) for xy, _, _ in paths) if paths else 0.0
    fig, ax = plt.subplots(figsize=(10, 3))
    ax.axhspan(-LANE_WIDTH, LANE_WIDTH, color="0.8", zorder=0)
    for edge in (-LANE_WIDTH, LANE_WIDTH):
        ax.axhline(edge, color="white", linewidth=2, zorder=1)
    ax.axhline(0.0, color="white", linewidth=1.5, linestyle=(0, (6, 6)), zorder=1)
    for side in (-barrier, barrier):
        ax.axhline(side, color="0.2", linewidth=3, zorder=1)
    for index, (xy, collided, target) in enumerate(paths):
        color = LANE_COLORS[target] if target is not None else plt.cm.tab10(index % 10)
        ax.plot(xy[:, 0], xy[:, 1], color=color, linewidth=1.2, alpha=0.9, zorder=2)
        ax.plot(xy[0, 0], xy[0, 1], "o", color=color, markersize=3, zorder=3)
        if collided:
            ax.plot(xy[-1, 0], xy[-1, 1], "x", color="red", markersize=8, markeredgewidth=2, zorder=3)
    ax.set_xlim(x_min, x_max)
    ax.set_ylim(-barrier - 0.5, barrier + 0.5)
    ax.set_xlabel("x along the road (m)")
    ax.set_ylabel("y (m)")
    if title:
        ax.set_title(title)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def render_doors_paths(rollout: TensorDictBase, path: str | Path, *, title: str | None = None) -> Path:
    """A PNG of every env's first-episode path on the Doors grid overlaid (a [B, T] rollout with
    ``position`` and ``start_column``): walls green, starts blue, goals yellow, one colour per env.
    The picture of one latent code's rollouts over the 15 start columns (InfoGAIL's modes).

    Example:
        >>> import tempfile
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.experts import DoorsExpert
        >>> rollout = DoorsEnv(batch_size=3).rollout(32, DoorsExpert())
        >>> render_doors_paths(rollout, f"{tempfile.mkdtemp()}/paths.png").suffix
        '.png'
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    first = first_episode_mask(rollout)
    grid = np.array(wall_mask(), dtype=float)
    fig, ax = plt.subplots(figsize=(4.2, 4.4))
    ax.imshow(grid, cmap=matplotlib.colors.ListedColormap(["#f5f5f5", "#3c963c"]), vmin=0, vmax=1)
    for env in range(rollout.batch_size[0]):
        steps = first[env]
        positions = torch.cat([rollout[keys.POSITION][env, :1], rollout[keys.NEXT, keys.POSITION][env][steps]]).float()
        start = int(rollout[keys.START_COLUMN][env, 0])
        jitter = (env - rollout.batch_size[0] / 2) * 0.012
        color = plt.cm.viridis(start / (SIZE - 1))
        ax.plot(positions[:, 1] + jitter, positions[:, 0] + jitter, color=color, linewidth=1.3, alpha=0.85)
        ax.plot(start, START_ROW, "s", color="#466edc", markersize=4)
        goal_row, goal_column = goal_of(torch.tensor(start)).tolist()
        ax.plot(goal_column, goal_row, "*", color="#f0be28", markersize=7)
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def render_code_rollouts(rollouts: list[TensorDictBase], folder: str | Path, *, prefix: str = "code") -> list[Path]:
    """One PNG per latent code (``rollouts[k]``: code k's rollout, as
    :func:`ilrl.evaluation.evaluate_modes` keeps them): Doors paths or lane paths, by what the
    rollout holds (``position`` or ``pose``); none (an empty list) for a rollout with neither,
    e.g. highway-env's racetrack."""
    folder = Path(folder)
    if keys.POSITION not in rollouts[0].keys() and keys.POSE not in rollouts[0].keys():
        return []
    draw = render_doors_paths if keys.POSITION in rollouts[0].keys() else render_lane
    return [draw(rollout, folder / f"{prefix}{code}.png", title=f"latent code {code}")
            for code, rollout in enumerate(rollouts)]


def record_episode(policy, env, *, max_steps: int = 1000) -> np.ndarray:
    """The frames ``[T + 1, H, W, 3]`` (uint8) of one episode of ``policy`` (deterministic, as
    evaluation runs it) on ``env``, an env of batch size ``[1]`` built with ``from_pixels=True``
    (:func:`ilrl.envs.make_env`: gym and dm-control ids), stopped at its end or ``max_steps``.

    Example:
        >>> import os
        >>> os.environ.setdefault("MUJOCO_GL", "egl")
        'egl'
        >>> from ilrl.envs import make_env
        >>> env = make_env("gym:InvertedPendulum-v5", num_envs=1, seed=0, from_pixels=True, max_episode_steps=5)
        >>> frames = record_episode(lambda td: td.set("action", torch.zeros(1, 1)), env)  # no push: it stays up
        >>> frames.shape[0], frames.shape[-1], frames.dtype
        (6, 3, dtype('uint8'))
    """
    from torchrl.envs.utils import ExplorationType, set_exploration_type

    with set_exploration_type(ExplorationType.DETERMINISTIC), torch.no_grad():
        rollout = env.rollout(max_steps, policy, break_when_any_done=True)
    episode = rollout[0] if rollout.batch_dims == 2 else rollout
    frames = torch.cat([episode["pixels"], episode["next", "pixels"][-1:]])
    return frames.to(torch.uint8).numpy()


def write_gif(frames: np.ndarray, path: str | Path, *, fps: float = 30, max_side: int = 240,
              max_frames: int = 300) -> Path:
    """Frames ``[T, H, W, 3]`` as an animated GIF at ``path``, shrunk (by taking every k-th pixel)
    to at most ``max_side`` pixels a side and (every k-th frame, the frame rate divided by k)
    to at most ``max_frames`` frames, so that a 1000-step MuJoCo episode stays a few MB.

    Example:
        >>> import tempfile
        >>> frames = np.zeros((4, 480, 480, 3), dtype=np.uint8)
        >>> write_gif(frames, f"{tempfile.mkdtemp()}/episode.gif").suffix
        '.gif'
    """
    import imageio.v3 as iio

    stride = max(1, -(-max(frames.shape[1:3]) // max_side))
    every = max(1, -(-len(frames) // max_frames))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    iio.imwrite(tmp, np.ascontiguousarray(frames[::every, ::stride, ::stride]), duration=1000 * every / fps, loop=0)
    tmp.replace(path)
    return path
