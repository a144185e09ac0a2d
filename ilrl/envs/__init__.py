"""Environments: the batched Doors grid, the two-lane road, the goal chain, finite tabular MDPs and the ``make_env`` factory."""

from ilrl.envs.doors import DoorsEnv
from ilrl.envs.goal_chain import GoalChainEnv
from ilrl.envs.lane import LaneEnv, lane_index
from ilrl.envs.make import make_env
from ilrl.envs.tabular import FiniteMDP, ResetCliff, StandardImitation, TabularEnv
from ilrl.envs.transforms import ABSORBING, NEXT_ABSORBING, AbsorbingStateTransform, LatentCodeTransform

__all__ = ["ABSORBING", "NEXT_ABSORBING", "AbsorbingStateTransform", "DoorsEnv", "FiniteMDP", "GoalChainEnv", "LaneEnv", "LatentCodeTransform",
           "ResetCliff", "StandardImitation", "TabularEnv", "lane_index", "make_env"]
