"""Experts: the scripted ones (Doors, lane keeping, the goal chain, pure pursuit on highway-env's racetrack; each defined with its env in
:mod:`ilrl.envs`), the zoo of shipped ones, and noisy demonstration sets built from the zoo."""

from ilrl.envs.doors import DoorsExpert, doors_expert_action
from ilrl.envs.goal_chain import GoalChainExpert
from ilrl.envs.highway import PurePursuitExpert
from ilrl.envs.lane import LaneExpert, lane_expert_action
from ilrl.experts.noisy import build_noisy_demonstrations, noisy_demonstrations
from ilrl.experts.zoo import expert_demonstrations, load_expert, reference_returns, shipped_envs, zoo_metadata

__all__ = ["DoorsExpert", "GoalChainExpert", "LaneExpert", "PurePursuitExpert", "build_noisy_demonstrations", "doors_expert_action",
           "expert_demonstrations", "lane_expert_action", "load_expert", "noisy_demonstrations",
           "reference_returns", "shipped_envs", "zoo_metadata"]
