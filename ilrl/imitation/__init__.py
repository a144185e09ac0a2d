"""The wiring of adversarial imitation that the recipes share: on-policy (GAIL, AIRL, InfoGAIL,
RIL-Co on PPO, :mod:`ilrl.imitation.adversarial`) and off-policy, DAC-style (on SAC or TD3,
:mod:`ilrl.imitation.dac`, with the set-up every off-policy recipe (DAC, SQIL, PWIL) starts from in
:mod:`ilrl.imitation.offpolicy`). The losses are in :mod:`ilrl.objectives`, the rewards in
:mod:`ilrl.rewards`, the forward-RL updates in :mod:`ilrl.rl`; these parts connect them to the
data, the envs and the evaluation, and each recipe writes its loop with them."""

from ilrl.imitation.adversarial import (
    DiscriminatorTrainer,
    ImitationSetup,
    PosteriorTrainer,
    eval_curves,
    iteration_metrics,
    policy_log_prob,
)
from ilrl.imitation.dac import (
    bc_warm_start,
    build_dac_env,
    check_dac_config,
    discriminator_batch,
    expert_transitions,
)
from ilrl.imitation.offpolicy import OffPolicySetup
from ilrl.imitation.sqil import sqil_sampler

__all__ = ["DiscriminatorTrainer", "ImitationSetup", "OffPolicySetup", "PosteriorTrainer", "bc_warm_start", "build_dac_env",
           "check_dac_config", "discriminator_batch", "eval_curves", "expert_transitions", "iteration_metrics",
           "policy_log_prob", "sqil_sampler"]
