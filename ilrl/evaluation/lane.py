"""Evaluation on the two-lane road (:mod:`ilrl.envs.lane`): the lane of every step (the modes of
the multi-modal variant)."""

from __future__ import annotations

import torch
from tensordict import TensorDict

from ilrl.data import keys
from ilrl.envs.lane import lane_index


def lane_step_modes(rollout: TensorDict, mask: torch.Tensor) -> torch.Tensor:
    """The lane (0 left, 1 right) of every first-episode step: a code "keeps its lane" when at
    least the threshold share of its steps are in one lane (the two driving styles of "Comparison
    of Control Methods Based on Imitation Learning for Autonomous Driving")."""
    return lane_index(rollout[keys.NEXT, keys.POSE])[mask]
