"""The driving score of "Comparison of Control Methods Based on Imitation Learning for Autonomous
Driving", computed from a road's lanes and a car's position (the highway-env tasks of
:mod:`ilrl.envs.highway`; the two-lane road of :mod:`ilrl.envs.lane` computes the same score in
closed form on its straight road).

Per step::

    score = 1.5 - 300 * collision - 10 * (p_offroad + p_wrong_lane)

Both fractions are of the car's width, from its lateral extent ``[d - w/2, d + w/2]`` in each
lane's own frame (``d`` the lateral coordinate of the car's centre, ``w`` its width; heading
ignored): the share of that extent on lane ``j`` is its overlap with ``[-width_j / 2, width_j / 2]``
divided by ``w``. ``p_wrong_lane`` sums the shares on every lane but the kept one, ``p_offroad``
is what is on no lane (one minus all shares). The lanes are those of the car's road segment, side
by side and not overlapping, as highway-env builds them.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ilrl.envs.lane import AREA_PENALTY, COLLISION_PENALTY, STEP_REWARD


def lane_shares(lanes: Sequence, position: np.ndarray, car_width: float) -> np.ndarray:
    """The share of a car's width on each lane, float64 ``[len(lanes)]`` in [0, 1].

    ``lanes`` are objects with highway-env's lane interface (``local_coordinates(position)`` ->
    (longitudinal, lateral), ``width_at(longitudinal)``); ``position`` is the car's centre (x, y).

    Example:
        >>> class Straight:  # a lane along x, centred at y = centre
        ...     def __init__(self, centre): self.centre = centre
        ...     def local_coordinates(self, position): return position[0], position[1] - self.centre
        ...     def width_at(self, longitudinal): return 4.0
        >>> lane_shares([Straight(0.0), Straight(4.0)], np.array([10.0, 1.5]), car_width=2.0).tolist()
        [0.75, 0.25]
    """
    if car_width <= 0:
        raise ValueError(f"car_width must be positive, got {car_width}")
    shares = []
    for lane in lanes:
        longitudinal, lateral = lane.local_coordinates(position)
        half = lane.width_at(longitudinal) / 2
        overlap = min(lateral + car_width / 2, half) - max(lateral - car_width / 2, -half)
        shares.append(max(overlap, 0.0) / car_width)
    return np.asarray(shares, dtype=np.float64)


def road_area_fractions(lanes: Sequence, kept_lane: int, position: np.ndarray, car_width: float) -> tuple[float, float]:
    """(p_offroad, p_wrong_lane) of a car at ``position`` that should keep lane ``kept_lane`` (an
    index into ``lanes``, the lanes of its road segment): the shares of its width on no lane and on
    the other lanes.

    Example:
        >>> class Straight:
        ...     def __init__(self, centre): self.centre = centre
        ...     def local_coordinates(self, position): return position[0], position[1] - self.centre
        ...     def width_at(self, longitudinal): return 4.0
        >>> lanes = [Straight(0.0), Straight(4.0)]
        >>> road_area_fractions(lanes, 1, np.array([0.0, 1.5]), 2.0)  # keep lane 1, a quarter on it
        (0.0, 0.75)
        >>> road_area_fractions(lanes, 1, np.array([0.0, 6.5]), 2.0)  # three quarters beyond lane 1's edge
        (0.75, 0.0)
    """
    if not 0 <= kept_lane < len(lanes):
        raise ValueError(f"kept_lane must index one of the {len(lanes)} lanes, got {kept_lane}")
    shares = lane_shares(lanes, position, car_width)
    p_offroad = max(0.0, 1.0 - float(shares.sum()))
    p_wrong_lane = float(shares.sum() - shares[kept_lane])
    return p_offroad, p_wrong_lane


def driving_score(collision: bool, p_offroad: float, p_wrong_lane: float) -> float:
    """One step's score, ``1.5 - 300 * collision - 10 * (p_offroad + p_wrong_lane)``; high is good,
    1.5 at most (on the kept lane, no collision).

    Example:
        >>> driving_score(False, 0.0, 0.0), driving_score(False, 0.25, 0.5), driving_score(True, 0.5, 0.0)
        (1.5, -6.0, -303.5)
    """
    return STEP_REWARD - COLLISION_PENALTY * float(collision) - AREA_PENALTY * (p_offroad + p_wrong_lane)
