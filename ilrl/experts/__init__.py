"""Experts: scripted (Doors, lane keeping, the goal chain) and the zoo of shipped ones."""

from ilrl.envs.goal_chain import GoalChainExpert
from ilrl.experts.scripted import DoorsExpert, LaneExpert, doors_expert_action, lane_expert_action
from ilrl.experts.zoo import expert_demonstrations, load_expert, reference_returns, shipped_envs, zoo_metadata

__all__ = ["DoorsExpert", "GoalChainExpert", "LaneExpert", "doors_expert_action", "expert_demonstrations",
           "lane_expert_action", "load_expert", "reference_returns", "shipped_envs", "zoo_metadata"]
