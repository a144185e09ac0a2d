"""Evaluation on the Doors grid (:mod:`ilrl.envs.doors`): one episode per start column, the
scripted expert's and a uniform random policy's reference returns, and the door each episode
passes (the modes of the multi-modal variant). :func:`ilrl.evaluation.evaluate` and
:func:`ilrl.evaluation.evaluate_modes` use them on a Doors env."""

from __future__ import annotations

import functools

import torch
from tensordict import TensorDict
from torchrl.envs import EnvBase, TransformedEnv

from ilrl.data import keys
from ilrl.envs.doors import DOOR_COLUMNS, SIZE, WALL_ROW, DoorsEnv, DoorsExpert
from ilrl.envs.make import base_env
from ilrl.evaluation.rollouts import UniformRandomPolicy, rollout_returns


def doors_eval_env(env: EnvBase) -> tuple[EnvBase, TensorDict]:
    """A 15-wide copy of a Doors env (same variant, same transforms) and the reset TensorDict
    that starts episode i in column i."""
    doors = base_env(env)
    if doors.batch_size[0] != SIZE:
        copy = DoorsEnv(batch_size=SIZE, multimodal=doors.multimodal, device=doors.device)
        env = TransformedEnv(copy, env.transform.clone()) if isinstance(env, TransformedEnv) else copy
    reset = TensorDict({keys.START_COLUMN: torch.arange(SIZE, device=doors.device)}, [SIZE])
    return env, reset


@functools.cache
def doors_reference_returns(multimodal: bool = False, random_episodes_per_start: int = 20) -> dict:
    """The scripted expert's return over the 15 starts and a uniform random policy's mean return
    (``random_episodes_per_start`` episodes per start, fixed seed) on the Doors grid."""
    expert_env = DoorsEnv(batch_size=SIZE, multimodal=multimodal)
    start = TensorDict({keys.START_COLUMN: torch.arange(SIZE)}, [SIZE])
    door = "from_env" if multimodal else None
    expert, _ = rollout_returns(DoorsExpert(door=door), expert_env, SIZE, reset_tensordict=start)
    width = SIZE * random_episodes_per_start
    random_env = DoorsEnv(batch_size=width, multimodal=multimodal, seed=0)
    random_start = TensorDict({keys.START_COLUMN: torch.arange(width) % SIZE}, [width])
    policy = UniformRandomPolicy(random_env.action_spec, torch.Generator().manual_seed(0))
    random, _ = rollout_returns(policy, random_env, width, reset_tensordict=random_start)
    return {"expert_return": expert.mean().item(), "random_return": random.mean().item()}


def doors_door_modes(rollout: TensorDict, mask: torch.Tensor) -> torch.Tensor:
    """The door (0, 1, 2 for columns 4, 9, 14) each env's first episode passes, -1 if none: the
    column at its first visit of the wall row."""
    position = rollout[keys.NEXT, keys.POSITION]  # [B, T, 2]
    on_wall = (position[..., 0] == WALL_ROW) & mask
    first = on_wall.float().argmax(-1)
    column = position[torch.arange(position.shape[0]), first, 1]
    door = torch.full_like(column, -1)
    for index, door_column in enumerate(DOOR_COLUMNS):
        door[column == door_column] = index
    return torch.where(on_wall.any(-1), door, torch.full_like(door, -1))
