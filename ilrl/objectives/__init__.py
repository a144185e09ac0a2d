"""Imitation-learning losses as TorchRL ``LossModule``s; their math lives in ``functional``."""

from ilrl.objectives.airl import AIRLLoss
from ilrl.objectives.bc import BCLoss
from ilrl.objectives.discriminator import DiscriminatorLoss
from ilrl.objectives.infogail import InfoGAILPosteriorLoss
from ilrl.objectives.rilco import RILCoLoss

__all__ = ["AIRLLoss", "BCLoss", "DiscriminatorLoss", "InfoGAILPosteriorLoss", "RILCoLoss"]
