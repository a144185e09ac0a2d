"""Environments: the batched Doors grid, finite tabular MDPs and the ``make_env`` factory."""

from ilrl.envs.doors import DoorsEnv
from ilrl.envs.make import make_env

__all__ = ["DoorsEnv", "make_env"]
