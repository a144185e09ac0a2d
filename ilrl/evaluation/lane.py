"""Evaluation of the two driving styles: the lane of every step (the modes of the multi-modal
variants), on the two-lane road (:mod:`ilrl.envs.lane`) and on highway-env's racetrack
(:mod:`ilrl.envs.highway`)."""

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


def road_lane_modes(rollout: TensorDict, mask: torch.Tensor) -> torch.Tensor:
    """The lane (0 left, 1 right) of every first-episode step on highway-env's racetrack, from the
    env's ``road_lane`` (the lane the car is on after the step): the modes of
    ``highway:racetrack-multimodal``, read as :func:`lane_step_modes` reads the straight road's.

    Example:
        >>> rollout = TensorDict({"next": {"road_lane": torch.tensor([[0, 0, 1], [1, 1, 1]])}}, [2, 3])
        >>> road_lane_modes(rollout, torch.tensor([[True, True, True], [True, True, False]])).tolist()
        [0, 0, 1, 1, 1]
    """
    return rollout[keys.NEXT, keys.ROAD_LANE][mask]
