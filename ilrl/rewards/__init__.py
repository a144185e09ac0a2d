"""Imitation rewards: reward forms of discriminator logits (high = expert) and the
``DiscriminatorReward`` transform that writes them into ``("next", "reward")``; SQIL's constant
expert/agent rewards (``SQILReward``) and PWIL's Wasserstein-coupling reward (``PWILReward``)."""

from ilrl.rewards.functional import (
    REWARDS,
    airl_reward,
    ap_reward,
    fairl_reward,
    gail_reward,
    log_d_reward,
    reward_function,
)
from ilrl.rewards.pwil import PWILReward, greedy_coupling, pwil_reward
from ilrl.rewards.sqil import SQILReward
from ilrl.rewards.transforms import DiscriminatorReward, MutualInformationBonus

__all__ = [
    "REWARDS",
    "DiscriminatorReward",
    "MutualInformationBonus",
    "PWILReward",
    "SQILReward",
    "airl_reward",
    "ap_reward",
    "fairl_reward",
    "gail_reward",
    "greedy_coupling",
    "log_d_reward",
    "pwil_reward",
    "reward_function",
]
