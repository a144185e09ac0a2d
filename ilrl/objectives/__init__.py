"""Imitation-learning losses as TorchRL ``LossModule``s; their math lives in ``functional``."""

from ilrl.objectives.airl import AIRLLoss
from ilrl.objectives.bc import BCLoss
from ilrl.objectives.discriminator import DiscriminatorLoss
from ilrl.objectives.infogail import InfoGAILPosteriorLoss
from ilrl.objectives.iq_learn import ContinuousIQLearnLoss, IQLearnLoss
from ilrl.objectives.rilco import RILCoLoss
from ilrl.objectives.sac import AbsorbingSACLoss
from ilrl.objectives.valuedice import ValueDICELoss
from ilrl.objectives.vild import VILDLoss

__all__ = ["AIRLLoss", "AbsorbingSACLoss", "BCLoss", "ContinuousIQLearnLoss", "DiscriminatorLoss", "IQLearnLoss",
           "InfoGAILPosteriorLoss", "RILCoLoss", "VILDLoss", "ValueDICELoss"]
