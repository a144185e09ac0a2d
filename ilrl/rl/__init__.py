"""Forward-RL update steps built on TorchRL's losses, shared by the RL and the adversarial recipes,
and the off-policy data helpers: transform-free replay sampling, expert/agent mixed batches and the
optimiser step."""

from ilrl.data.replay import MixedBatchSampler, mixed_batch, stored_sample
from ilrl.objectives.training import optimizer_step, optimizer_step_per_loss
from ilrl.rl.averaging import PolicyAverage
from ilrl.rl.ppo import PPOUpdater
from ilrl.rl.sac import SACUpdater, TD3Updater

__all__ = ["MixedBatchSampler", "PPOUpdater", "PolicyAverage", "SACUpdater", "TD3Updater", "mixed_batch", "optimizer_step",
           "optimizer_step_per_loss", "stored_sample"]
