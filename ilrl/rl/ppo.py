"""PPO's update on a collected batch: TorchRL's ``ClipPPOLoss`` and ``GAE``, epochs of shuffled
minibatches. The GAIL/AIRL/InfoGAIL recipes reuse it with a learned reward in ``("next", "reward")``."""

from __future__ import annotations

from collections.abc import Mapping

import torch
from tensordict import TensorDictBase
from torchrl.objectives import ClipPPOLoss
from torchrl.objectives.value import GAE

from ilrl.objectives.training import optimizer_step


class PPOUpdater:
    """Clipped-surrogate PPO (Schulman et al. 2017) on [B, T] batches from a TorchRL collector.

    GAE bootstraps through truncation and stops at termination (TorchRL's ``terminated`` key), so
    a time limit is never mistaken for a terminal state.

    Example:
        >>> import torch
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.modules import make_actor, make_value
        >>> env = DoorsEnv(batch_size=4)
        >>> ppo = PPOUpdater(make_actor(225, env.action_spec_unbatched), make_value(225), minibatch_size=32)
        >>> with torch.no_grad():
        ...     batch = env.rollout(16, ppo.actor)
        >>> stats = ppo.update(batch)
        >>> sorted(k for k in stats if k.startswith("loss"))
        ['loss_critic', 'loss_entropy', 'loss_objective']
    """

    def __init__(
        self,
        actor,
        critic,
        *,
        gamma: float = 0.99,
        lmbda: float = 0.95,
        clip_epsilon: float = 0.2,
        entropy_coeff: float = 0.01,
        critic_coeff: float = 0.5,
        normalize_advantage: bool = True,
        epochs: int = 4,
        minibatch_size: int = 256,
        lr: float = 3e-4,
        max_grad_norm: float | None = 0.5,
        anneal_lr: bool = False,
        total_updates: int | None = None,
    ):
        self.actor = actor
        self.critic = critic
        self.loss = ClipPPOLoss(
            actor,
            critic,
            clip_epsilon=clip_epsilon,
            entropy_coeff=entropy_coeff,
            critic_coeff=critic_coeff,
            loss_critic_type="smooth_l1",
            normalize_advantage=normalize_advantage,
        )
        self.advantage = GAE(gamma=gamma, lmbda=lmbda, value_network=critic, average_gae=False)
        self.optimizer = torch.optim.Adam(self.loss.parameters(), lr=lr)
        # anneal_lr: lr falls linearly to 0 over the run's total_updates update() calls (PPO's usual
        # schedule), so that the last policy is not one of the oscillations of adversarial training.
        self.scheduler = None
        if anneal_lr:
            if not total_updates:
                raise ValueError("anneal_lr needs total_updates (the number of update() calls of the run)")
            self.scheduler = torch.optim.lr_scheduler.LambdaLR(
                self.optimizer, lambda done: max(0.0, 1.0 - done / total_updates))
        self.epochs = epochs
        self.minibatch_size = minibatch_size
        self.max_grad_norm = max_grad_norm

    @classmethod
    def from_config(cls, actor, critic, config: Mapping, *, total_updates: int | None = None) -> PPOUpdater:
        return cls(actor, critic, total_updates=total_updates, **dict(config))

    def state_dict(self) -> dict:
        state = {"loss": self.loss.state_dict(), "optimizer": self.optimizer.state_dict()}
        if self.scheduler is not None:
            state["scheduler"] = self.scheduler.state_dict()
        return state

    def load_state_dict(self, state: Mapping) -> None:
        self.loss.load_state_dict(state["loss"])
        self.optimizer.load_state_dict(state["optimizer"])
        if self.scheduler is not None:
            self.scheduler.load_state_dict(state["scheduler"])

    def update(self, batch: TensorDictBase) -> dict[str, float]:
        """GAE on the [B, T] batch, then ``epochs`` passes of shuffled minibatches; mean stats."""
        with torch.no_grad():
            self.advantage(batch)
        flat = batch.reshape(-1)
        totals: dict[str, float] = {}
        count = 0
        for _ in range(self.epochs):
            order = torch.randperm(flat.shape[0])
            for start in range(0, flat.shape[0], self.minibatch_size):
                stats = optimizer_step(self.loss(flat[order[start : start + self.minibatch_size]]),
                                       self.optimizer, max_grad_norm=self.max_grad_norm)
                for name, value in stats.items():
                    totals[name] = totals.get(name, 0.0) + value
                count += 1
        if self.scheduler is not None:
            self.scheduler.step()
        return {name: value / count for name, value in totals.items()}
