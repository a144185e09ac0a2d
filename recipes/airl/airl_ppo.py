"""AIRL on PPO: the AIRL f-function discriminator, its logit f - log π as the policy's reward,
and the disentangled reward g saved for recovery and transfer.

    python recipes/airl/airl_ppo.py                                  # Doors, source 001's 240 pairs
    python recipes/airl/airl_ppo.py airl.state_only=true             # g(s): the disentangled reward
"""

from __future__ import annotations

import hydra
import torch
from omegaconf import DictConfig
from torchrl.envs.utils import ExplorationType, set_exploration_type

from ilrl.builders import build_airl_loss
from ilrl.data import keys
from ilrl.evaluation import reward_correlation
from ilrl.recipes import print_result
from ilrl.rl.adversarial import ImitationSetup, policy_log_prob, train_adversarial_ppo
from ilrl.run import Run


def with_current_log_prob(actor, pair):
    """AIRL's logit needs the current policy's log π(a|s) on expert and policy data alike."""
    for group in (keys.EXPERT, keys.POLICY):
        pair[group, keys.SAMPLE_LOG_PROB] = policy_log_prob(actor, pair[group])
    return pair


def train(cfg: DictConfig) -> dict:
    torch.set_num_threads(1)
    run = Run(cfg, algo="airl")
    setup = ImitationSetup.from_config(cfg)
    airl = build_airl_loss(cfg.airl, cfg.discriminator_loss, setup.env, gamma=cfg.ppo.gamma)
    # The collector's actor writes log π(a|s) beside each action, which the logit f - log π reads.
    actor = train_adversarial_ppo(cfg, run, setup, loss=airl, reward_network=airl.reward_module("logits"),
                                  prepare=with_current_log_prob)
    # Reward recovery: the learned g (the disentangled reward with state_only) and the shaped f,
    # saved, and correlated with the true reward on the expert's transitions and the policy's own.
    torch.save({"g": airl.reward_module("g").state_dict(), "f": airl.reward_module("f").state_dict()},
               run.dir / "airl_reward.pt")
    with torch.no_grad(), set_exploration_type(ExplorationType.DETERMINISTIC):
        rollout = setup.eval_env.rollout(cfg.recovery_steps, actor, break_when_any_done=False).reshape(-1)
    expert = setup.expert.clone()
    for batch in (rollout, expert):
        batch.set(keys.SAMPLE_LOG_PROB, policy_log_prob(actor, batch))
    recovery = {f"reward_correlation_{part}_{data}": reward_correlation(airl.reward_module(part), batch)
                for part in ("g", "f") for data, batch in (("expert", expert), ("policy", rollout))}
    return run.finish(setup.evaluate(actor, cfg), n_demo_transitions=len(setup.demos), **recovery)


@hydra.main(config_path=".", config_name="config", version_base="1.3")
def main(cfg: DictConfig) -> None:
    print_result(train(cfg))


if __name__ == "__main__":
    main()
