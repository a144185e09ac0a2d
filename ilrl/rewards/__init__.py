"""Adversarial-imitation rewards: reward forms of discriminator logits (high = expert) and the
``DiscriminatorReward`` transform that writes them into ``("next", "reward")``."""

from ilrl.rewards.functional import (
    REWARDS,
    airl_reward,
    ap_reward,
    fairl_reward,
    gail_reward,
    log_d_reward,
    reward_function,
)
from ilrl.rewards.transforms import DiscriminatorReward, MutualInformationBonus

__all__ = [
    "REWARDS",
    "DiscriminatorReward",
    "MutualInformationBonus",
    "airl_reward",
    "ap_reward",
    "fairl_reward",
    "gail_reward",
    "log_d_reward",
    "reward_function",
]
