"""Environments: the batched Doors grid, finite tabular MDPs and the ``make_env`` factory."""

from ilrl.envs.doors import DoorsEnv
from ilrl.envs.make import make_env
from ilrl.envs.tabular import FiniteMDP, ResetCliff, StandardImitation, TabularEnv

__all__ = ["DoorsEnv", "FiniteMDP", "ResetCliff", "StandardImitation", "TabularEnv", "make_env"]
