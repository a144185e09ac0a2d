"""Observation encoders for the Doors grid."""

from __future__ import annotations

import functools

import torch
from torch import nn

from ilrl.envs.doors import SIZE, decode, wall_mask


class DoorsEgocentricEncoder(nn.Module):
    """An agent-centred view of the Doors grid: the (2r+1)² cells around the agent (1 = wall or
    off-grid, 0 = free) and the offset to the goal (inferred from the start cell, scaled by 1/14).

    Why: the flat 225-cell grid of "Hands-On Imitation Learning: From Behaviour Cloning to
    Multi-Modal Imitation Learning" gives an MLP no way to transfer "walk through the gap" from the
    start columns it has seen to those it has not; a local, translation-invariant view does.
    It reads only what the observation holds (the goal is the start cell's mirror). With
    ``position=True`` it also gives the agent's (row, column) / 14.

    Example:
        >>> from ilrl.envs import DoorsEnv
        >>> encoder = DoorsEgocentricEncoder(radius=3)
        >>> encoder(DoorsEnv(4).reset()["observation"]).shape
        torch.Size([4, 51])
    """

    def __init__(self, radius: int = 3, position: bool = False):
        super().__init__()
        if radius < 1:
            raise ValueError(f"radius must be >= 1, got {radius}")
        self.radius = radius
        width = 2 * radius + 1
        blocked = torch.ones(SIZE + 2 * radius, SIZE + 2 * radius)
        blocked[radius : radius + SIZE, radius : radius + SIZE] = wall_mask().float()
        self.register_buffer("blocked", blocked, persistent=False)
        self.register_buffer("window", torch.arange(width), persistent=False)
        self.position = position
        self.out_features = width * width + 2 + (2 if position else 0)

    def forward(self, observation: torch.Tensor) -> torch.Tensor:
        position, start_column = decode(observation)
        batch = observation.shape[:-1]
        rows = position[..., 0].reshape(-1, 1, 1) + self.window.view(1, -1, 1)
        cols = position[..., 1].reshape(-1, 1, 1) + self.window.view(1, 1, -1)
        view = self.blocked[rows, cols].reshape(*batch, -1)
        goal_offset = torch.stack([-position[..., 0], SIZE - 1 - start_column - position[..., 1]], -1)
        features = [view, goal_offset.float() / (SIZE - 1)]
        if self.position:
            features.append(position.float() / (SIZE - 1))
        return torch.cat(features, -1)


class DoorsPositionEncoder(nn.Module):
    """The agent's (row, column) / 14 alone. Why: InfoGAIL's posterior reading only where the agent
    is can name a door mode only when each code uses its door from every start column (the paths
    to a door overlap near it); one that also sees the start (the goal offset, the start cell) is
    as sure of a code whose door changes with the start, so it does not favour consistent modes.

    Example:
        >>> from ilrl.envs import DoorsEnv
        >>> DoorsPositionEncoder()(DoorsEnv(2).reset()["observation"]).shape
        torch.Size([2, 2])
    """

    out_features = 2

    def forward(self, observation: torch.Tensor) -> torch.Tensor:
        position, _ = decode(observation)
        return position.float() / (SIZE - 1)


ENCODERS = {
    "grid": None,
    "egocentric": DoorsEgocentricEncoder,
    "egocentric_position": functools.partial(DoorsEgocentricEncoder, position=True),
    "position": DoorsPositionEncoder,
}


def make_doors_encoder(encoding: str, **kwargs) -> nn.Module | None:
    """``"grid"``: the raw 225-cell observation (the "Hands-On Imitation Learning" blog's
    encoding), ``None``; ``"egocentric"``: the encoder above; ``"egocentric_position"``: it plus the
    agent's (row, column) / 14, which a policy needs to head for a *particular* door (the
    multi-modal variant), not just the nearest one; ``"position"``: the (row, column) alone
    (:class:`DoorsPositionEncoder`)."""
    if encoding not in ENCODERS:
        raise ValueError(f"encoding must be one of {sorted(ENCODERS)}, got {encoding!r}")
    return None if ENCODERS[encoding] is None else ENCODERS[encoding](**kwargs)
