"""An exponential moving average of a policy's weights, for evaluation.

Adversarial training does not settle: the policy keeps moving as the discriminator (and, in
InfoGAIL, the posterior) move, so a snapshot of it is one draw from an oscillation. Evaluating a
running average of the generator's weights is the GAN remedy (Yazıcı et al. 2019, "The unusual
effectiveness of averaging in GAN training"); ``PolicyAverage`` applies it to the policy. The
average never acts in the env: collection and PPO use the policy itself.
"""

from __future__ import annotations

import torch
from torch import nn
from torch.optim.swa_utils import AveragedModel, get_ema_multi_avg_fn


class PolicyAverage:
    """θ̄ ← decay · θ̄ + (1 − decay) · θ after each :meth:`update` (the first one copies θ;
    buffers are always the policy's own).

    ``averaged`` is the :class:`torch.optim.swa_utils.AveragedModel` (an ``nn.Module``: register
    it with the run's checkpoint so a resumed run keeps its average); ``policy`` is the averaged
    copy of the policy, usable wherever the policy is (deterministic evaluation, rendering).

    Example:
        >>> import torch
        >>> from torch import nn
        >>> policy = nn.Linear(2, 1)
        >>> average = PolicyAverage(policy, decay=0.5)
        >>> with torch.no_grad():
        ...     _ = policy.weight.fill_(2.0)
        ...     average.update(policy)          # first update: a copy
        ...     _ = policy.weight.fill_(4.0)
        ...     average.update(policy)          # 0.5 * 2 + 0.5 * 4
        >>> average.policy.weight.tolist()
        [[3.0, 3.0]]
    """

    def __init__(self, policy: nn.Module, decay: float):
        if not 0.0 <= decay < 1.0:
            raise ValueError(f"policy_average_decay must be in [0, 1), got {decay}")
        self.averaged = AveragedModel(policy, multi_avg_fn=get_ema_multi_avg_fn(decay))
        self.averaged.requires_grad_(False)

    @property
    def policy(self) -> nn.Module:
        return self.averaged.module

    @torch.no_grad()
    def update(self, policy: nn.Module) -> None:
        self.averaged.update_parameters(policy)
        # Buffers (running statistics, counters) are state, not weights: the policy's current ones.
        for mine, theirs in zip(self.policy.buffers(), policy.buffers(), strict=True):
            mine.copy_(theirs)
