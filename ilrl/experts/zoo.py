"""The expert zoo: experts and demonstrations that need no training and no network.

Doors' expert is scripted (source 001); trained experts for gym and dm-control ids are shipped
under ``ilrl/experts/zoo/<env>/`` by the expert-training issue. Until an env has a shipped expert,
:func:`load_expert` says so and how to pass your own demonstrations (``demos.path=...``).
"""

from __future__ import annotations

from pathlib import Path

import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModuleBase

from ilrl.data import keys
from ilrl.envs.doors import SIZE, DoorsEnv
from ilrl.experts.scripted import DoorsExpert

ZOO_DIR = Path(__file__).parent / "zoo"
SCRIPTED = {"doors": DoorsExpert, "doors-multimodal": lambda: DoorsExpert(door="from_env")}


def shipped_envs() -> list[str]:
    """Env ids with an expert: the scripted ones and those with a folder in the zoo."""
    shipped = sorted(p.name.replace("_", ":", 1) for p in ZOO_DIR.glob("*") if p.is_dir()) if ZOO_DIR.exists() else []
    return sorted(SCRIPTED) + shipped


def load_expert(env_id: str) -> TensorDictModuleBase:
    """The expert policy for ``env_id`` as a TensorDictModule writing ``action``.

    Example:
        >>> type(load_expert("doors")).__name__
        'DoorsExpert'
    """
    if env_id in SCRIPTED:
        return SCRIPTED[env_id]()
    raise KeyError(f"no expert for {env_id!r} in the zoo (available: {shipped_envs()}); "
                   "pass recorded demonstrations with demos.path=... instead")


def expert_demonstrations(env_id: str, n_trajectories: int | None = None, *, multimodal_doors_per_start: int = 1):
    """Demonstrations of the zoo expert for ``env_id`` as a TED replay buffer.

    On Doors: one trajectory per start column, ordered by column (source 001's set, 15 x 32
    transitions); on ``doors-multimodal``, each start is demonstrated through each of the three
    doors (``3 * 15`` trajectories, door-major), unlabelled for the learner but with ``door`` kept.

    Example:
        >>> demos = expert_demonstrations("doors")
        >>> len(demos), demos.metadata["n_episodes"]
        (480, 15)
    """
    from ilrl.data import collect_demonstrations, subset_trajectories

    if env_id == "doors":
        env = DoorsEnv(batch_size=SIZE)
        start = TensorDict({keys.START_COLUMN: torch.arange(SIZE)}, [SIZE])
        buffer = collect_demonstrations(env, DoorsExpert(), SIZE, reset_tensordict=start, env_name=env_id)
    elif env_id == "doors-multimodal":
        width = 3 * SIZE * multimodal_doors_per_start
        env = DoorsEnv(batch_size=width, multimodal=True)
        door = torch.arange(width) // (SIZE * multimodal_doors_per_start)
        start = TensorDict({keys.START_COLUMN: torch.arange(width) % SIZE, keys.DOOR: door}, [width])
        buffer = collect_demonstrations(env, DoorsExpert(door="from_env"), width, reset_tensordict=start, env_name=env_id)
    else:
        raise KeyError(f"no demonstrations for {env_id!r} in the zoo (available: {shipped_envs()})")
    return subset_trajectories(buffer, n_trajectories=n_trajectories)
