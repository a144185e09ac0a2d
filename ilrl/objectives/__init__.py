"""Imitation-learning losses as TorchRL ``LossModule``s; their math lives in ``functional``."""

from ilrl.objectives.bc import BCLoss

__all__ = ["BCLoss"]
