"""IQ-Learn's inverse soft-Q objective for discrete actions as a TorchRL loss module."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModule
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule

from ilrl.data import keys
from ilrl.fast.direct import module_output

REGULARIZERS = ("chi2", "none")
VALUE_TERMS = ("online", "v0")


class IQLearnLoss(LossModule):
    """IQ-Learn (Garg, Chakraborty, Cundy, Song & Ermon 2021, "IQ-Learn: Inverse soft-Q Learning for
    Imitation") for discrete actions: one soft Q-function Q(s, ·) is both the policy,
    π(a | s) = softmax(Q(s, ·) / τ), and, through the inverse soft Bellman operator, the reward
    r(s, a) = Q(s, a) − γ (1 − terminated) V(s'), with V(s) = τ log Σ_a exp(Q(s, a) / τ).

    On a batch of ``("expert", ...)`` and ``("policy", ...)`` transitions (the agent's replay rows)
    it minimises the negated inverse objective, with the χ² divergence's regulariser (the
    authors' online default):

        loss_expert = −mean_expert[ r(s, a) ]
        loss_value  = mean_{expert ∪ policy}[ V(s) − γ (1 − terminated) V(s') ]     (value="online")
                    or (1 − γ) mean_expert[ V(s) ]                                   (value="v0")
        loss_chi2   = mean_{expert ∪ policy}[ r(s, a)² ] / (4 chi2_coef)            (regularizer="chi2")

    ``value="v0"`` is the value-of-initial-states form, with the expert batch's states standing
    in for the initial-state distribution; ``"online"`` is its telescoped form over both groups
    of rows. Truncated transitions bootstrap (only ``terminated`` masks V(s')). Every term is
    differentiated through Q(s, ·) and Q(s', ·) alike (no target network).

    Sign convention: the recovered reward (:meth:`reward`) is high on the expert's transitions.
    Diagnostics (detached): ``reward_expert``, ``reward_policy`` (their mean recovered reward).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from tensordict.nn import TensorDictModule
        >>> q = TensorDictModule(torch.nn.Linear(3, 4), ["observation"], ["action_value"])
        >>> def rows(n):
        ...     return TensorDict({"observation": torch.randn(n, 3), "action": torch.randint(4, (n,)),
        ...         "next": {"observation": torch.randn(n, 3), "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])
        >>> out = IQLearnLoss(q, gamma=0.9)(TensorDict({"expert": rows(5), "policy": rows(5)}, []))
        >>> sorted(k for k in out.keys() if k.startswith("loss"))
        ['loss_chi2', 'loss_expert', 'loss_value']
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads within each group; change them with ``set_keys``.

        Attributes:
            action_value: Q(s, ·) written by the value network. action: the taken action
                (an index). terminated: ``("next", "terminated")``.
        """

        action_value: NestedKey = "action_value"
        action: NestedKey = keys.ACTION
        terminated: NestedKey = (keys.NEXT, keys.TERMINATED)

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(self, value_network: TensorDictModule, *, gamma: float = 0.99, temperature: float = 1.0,
                 regularizer: str = "chi2", chi2_coef: float = 0.5, value: str = "online"):
        if regularizer not in REGULARIZERS:
            raise ValueError(f"regularizer must be one of {REGULARIZERS}, got {regularizer!r}")
        if value not in VALUE_TERMS:
            raise ValueError(f"value must be one of {VALUE_TERMS}, got {value!r}")
        if not 0.0 <= gamma < 1.0:
            raise ValueError(f"gamma must be in [0, 1), got {gamma}")
        if temperature <= 0 or chi2_coef <= 0:
            raise ValueError(f"temperature and chi2_coef must be > 0, got {temperature} and {chi2_coef}")
        if len(value_network.in_keys) != 1:
            raise ValueError(f"the value network must read one observation key, got {value_network.in_keys}")
        super().__init__()
        self._set_deprecated_ctor_keys()
        self.value_network = value_network
        self.gamma, self.temperature, self.chi2_coef = float(gamma), float(temperature), float(chi2_coef)
        self.regularizer, self.value = regularizer, value

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        pass

    def _q(self, rows: TensorDictBase, source: NestedKey) -> torch.Tensor:
        """Q(·, ·) [N, n_actions] of the observations at ``source`` (s, or s' under "next")."""
        inputs = TensorDict({self.value_network.in_keys[0]: rows.get(source)}, rows.batch_size)
        return module_output(self.value_network, inputs, self.tensor_keys.action_value)

    def soft_value(self, action_value: torch.Tensor) -> torch.Tensor:
        """V = τ log Σ_a exp(Q(·, a) / τ), [...]."""
        return self.temperature * torch.logsumexp(action_value / self.temperature, -1)

    def _terms(self, rows: TensorDictBase) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(r(s, a), V(s), γ (1 − terminated) V(s')) of each row, [N]."""
        observation = self.value_network.in_keys[0]
        q = self._q(rows, observation)
        q_next = self._q(rows, (keys.NEXT, *keys.as_tuple(observation)))
        action = rows.get(self.tensor_keys.action).long().reshape(-1, 1)
        chosen = q.gather(-1, action).squeeze(-1)
        alive = (~rows.get(self.tensor_keys.terminated).reshape(-1)).to(q.dtype)
        next_value = self.gamma * alive * self.soft_value(q_next)
        return chosen - next_value, self.soft_value(q), next_value

    def reward(self, rows: TensorDictBase) -> torch.Tensor:
        """The recovered reward r(s, a) = Q(s, a) − γ (1 − terminated) V(s') of each row, [N, 1]
        (detached; high = expert)."""
        with torch.no_grad():
            return self._terms(rows)[0].unsqueeze(-1)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        expert, policy = tensordict.get(keys.EXPERT), tensordict.get(keys.POLICY)
        reward_e, value_e, next_e = self._terms(expert)
        reward_p, value_p, next_p = self._terms(policy)
        out = {"loss_expert": -reward_e.mean()}
        if self.value == "online":
            out["loss_value"] = torch.cat([value_e - next_e, value_p - next_p]).mean()
        else:
            out["loss_value"] = (1 - self.gamma) * value_e.mean()
        if self.regularizer == "chi2":
            out["loss_chi2"] = torch.cat([reward_e, reward_p]).pow(2).mean() / (4 * self.chi2_coef)
        out["reward_expert"] = reward_e.mean().detach()
        out["reward_policy"] = reward_p.mean().detach()
        return TensorDict(out, [])
