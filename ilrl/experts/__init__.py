"""Experts: scripted (Doors) and the zoo of shipped ones."""

from ilrl.experts.scripted import DoorsExpert, doors_expert_action
from ilrl.experts.zoo import expert_demonstrations, load_expert, shipped_envs, zoo_metadata

__all__ = ["DoorsExpert", "doors_expert_action", "expert_demonstrations", "load_expert", "shipped_envs", "zoo_metadata"]
