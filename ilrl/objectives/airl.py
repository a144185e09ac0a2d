"""Adversarial inverse reinforcement learning's discriminator loss as a TorchRL loss module."""

from __future__ import annotations

from dataclasses import dataclass

from tensordict.nn import TensorDictModuleBase
from tensordict.utils import NestedKey

from ilrl.data import keys
from ilrl.modules.discriminators import AIRL_OUTPUTS, NEXT_OBSERVATION, AIRLDiscriminator
from ilrl.objectives.discriminator import DiscriminatorLoss


class AIRLLoss(DiscriminatorLoss):
    """AIRL (Fu, Luo & Levine 2018): a discriminator with the structure

        f(s, a, s') = g(s, a) + γ·(1 - terminated)·h(s') - h(s)      (g(s) with ``state_only``)
        logit       = f(s, a, s') - log π(a | s),    D = exp f / (exp f + π(a | s)),

    trained with the classification losses of :class:`DiscriminatorLoss` (``logistic`` by
    default, as in the paper; any other name works) on the same ``("expert", ...)`` /
    ``("policy", ...)`` groups, with the same ``loss_*`` entries and detached diagnostics. High
    logit = expert. The policy's reward is the logit itself (``airl_reward``:
    log D - log(1 - D) = f - log π), an entropy-regularised RL objective.

    Each group must hold ``observation``, ``action`` (unless the reward net is state-only),
    ``("next", "observation")``, ``("next", "terminated")`` and ``action_log_prob``: the
    **current** policy's log π(a | s) of the group's stored actions, on expert and policy data
    alike. The loss reads it without gradient; the recipe fills it by re-evaluating the policy
    just before the discriminator update (the log-probability the collector stored is the
    behaviour policy's, which is the current one only on-policy and before any PPO epoch).
    Only termination masks h(s'): after a time-limit truncation s' is a real state and the
    shaping term keeps its potential (terminated ≠ truncated).

    The gradient penalty, when on, differentiates the logit w.r.t. s, a and s' only (log π and
    the termination flag are data, not features).

    Reward recovery: ``reward_module("g")`` is the disentangled reward (state-only g(s) transfers
    across dynamics, Sec. 5 of the paper), ``reward_module("f")`` the shaped reward,
    ``reward_module("logits")`` the policy's training reward. Each writes ``logits``, the key
    :class:`~ilrl.rewards.DiscriminatorReward` reads, and shares its parameters with this loss.

    Args:
        reward_net: g, a TensorDictModule writing ``"g"`` [..., 1]
            (:func:`ilrl.modules.make_airl_reward_net`).
        shaping_net: h, a TensorDictModule writing ``"h"`` [..., 1] from one observation key
            (:func:`ilrl.modules.make_airl_shaping_net`).
        gamma: the discount of the shaping term, the RL algorithm's γ.
        state_only: declares that g reads no action (checked against the reward net's in_keys).
        loss: as in :class:`DiscriminatorLoss`.
        gradient_penalty: as in :class:`DiscriminatorLoss`.
        gp_target: as in :class:`DiscriminatorLoss`.
        gp_mode: as in :class:`DiscriminatorLoss`.
        entropy_bonus: as in :class:`DiscriminatorLoss`.
        weight_decay: as in :class:`DiscriminatorLoss`.
        expert_weight: as in :class:`DiscriminatorLoss`.
        policy_weight: as in :class:`DiscriminatorLoss`.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from ilrl.modules.discriminators import make_airl_reward_net, make_airl_shaping_net
        >>> g, h = make_airl_reward_net(3, state_only=True), make_airl_shaping_net(3)
        >>> loss = AIRLLoss(g, h, gamma=0.99, state_only=True)
        >>> def group(n):
        ...     return TensorDict({"observation": torch.randn(n, 3), "action_log_prob": torch.randn(n),
        ...                        "next": {"observation": torch.randn(n, 3),
        ...                                 "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])
        >>> out = loss(TensorDict({"expert": group(8), "policy": group(8)}, []))
        >>> out["loss_discriminator"].requires_grad, out["expert_accuracy"].requires_grad
        (True, False)
        >>> reward = loss.reward_module("g")  # the recovered reward, sharing g's parameters
        >>> reward(group(2))["logits"].shape
        torch.Size([2, 1])
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads; change them with ``set_keys``.

        Attributes:
            expert, policy: the two nested groups of the input TensorDict.
            observation: s, fed to h as h(s). action: a (read by g through its own in_keys).
            next_observation: s', fed to h as h(s'). terminated: the termination flag masking h(s').
            action_log_prob: the current policy's log π(a | s), read without gradient.
            logits: the AIRL logit the discriminator writes.
        """

        expert: NestedKey = keys.EXPERT
        policy: NestedKey = keys.POLICY
        observation: NestedKey = keys.OBSERVATION
        action: NestedKey = keys.ACTION
        next_observation: NestedKey = NEXT_OBSERVATION
        terminated: NestedKey = (keys.NEXT, keys.TERMINATED)
        action_log_prob: NestedKey = keys.SAMPLE_LOG_PROB
        logits: NestedKey = keys.LOGITS

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(
        self,
        reward_net: TensorDictModuleBase,
        shaping_net: TensorDictModuleBase,
        *,
        gamma: float,
        state_only: bool = False,
        loss: str = "logistic",
        gradient_penalty: float = 0.0,
        gp_target: float = 1.0,
        gp_mode: str = "interpolate",
        entropy_bonus: float = 0.0,
        weight_decay: float = 0.0,
        expert_weight: float = 1.0,
        policy_weight: float = 1.0,
    ):
        reads_action = any(key != keys.OBSERVATION for key in reward_net.in_keys)
        if state_only and reads_action:
            raise ValueError(f"state_only=True, but the reward net reads {reward_net.in_keys}")
        if not state_only and not reads_action:
            raise ValueError(
                f"the reward net reads {reward_net.in_keys} (no action): pass state_only=True for g(s)"
            )
        defaults = self._AcceptedKeys()
        discriminator = AIRLDiscriminator(
            reward_net,
            shaping_net,
            gamma,
            output="logits",
            observation_key=defaults.observation,
            next_observation_key=defaults.next_observation,
            terminated_key=defaults.terminated,
            log_prob_key=defaults.action_log_prob,
            out_key=defaults.logits,
        )
        super().__init__(
            discriminator,
            loss=loss,
            gradient_penalty=gradient_penalty,
            gp_target=gp_target,
            gp_mode=gp_mode,
            entropy_bonus=entropy_bonus,
            weight_decay=weight_decay,
            input=None,
            expert_weight=expert_weight,
            policy_weight=policy_weight,
        )
        self.reward_net = reward_net
        self.shaping_net = shaping_net
        self.gamma = float(gamma)
        self.state_only = state_only

    def _no_gradient_keys(self) -> set:
        return {self.tensor_keys.action_log_prob}

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        self.discriminator.set_keys(
            observation=self.tensor_keys.observation,
            next_observation=self.tensor_keys.next_observation,
            terminated=self.tensor_keys.terminated,
            log_prob=self.tensor_keys.action_log_prob,
        )
        self.discriminator.out_keys = [self.tensor_keys.logits]

    def reward_module(self, output: str = "logits", out_key: NestedKey = keys.LOGITS) -> AIRLDiscriminator:
        """A module writing ``out_key`` [..., 1] = the AIRL logit f - log π (``"logits"``), the
        shaped reward f (``"f"``) or the disentangled reward g (``"g"``), sharing g's and h's
        parameters with this loss (not a copy): give it to
        :class:`~ilrl.rewards.DiscriminatorReward` (``reward="airl"``: the value itself), or save
        its ``state_dict`` for reward recovery and transfer."""
        if output not in AIRL_OUTPUTS:
            raise ValueError(f"output must be one of {AIRL_OUTPUTS}, got {output!r}")
        return AIRLDiscriminator(
            self.reward_net,
            self.shaping_net,
            self.gamma,
            output=output,
            observation_key=self.tensor_keys.observation,
            next_observation_key=self.tensor_keys.next_observation,
            terminated_key=self.tensor_keys.terminated,
            log_prob_key=self.tensor_keys.action_log_prob,
            out_key=out_key,
        )
