"""IQ-Learn's inverse soft-Q objective as TorchRL loss modules: :class:`IQLearnLoss` for discrete
actions (the soft-Q policy), :class:`ContinuousIQLearnLoss` for continuous ones (an actor, soft
actor-critic style). The objective's terms are :func:`ilrl.objectives.functional.iq_learn_terms`."""

from __future__ import annotations

import contextlib
import copy
from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModule
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule
from torchrl.objectives.sac import compute_rsample_log_prob

from ilrl.data import keys
from ilrl.fast.direct import module_output
from ilrl.fast.iq_learn import DirectStateActionValue, DirectTanhNormalActor, PolyakPairs
from ilrl.objectives.functional import IQ_REGULARIZERS as REGULARIZERS
from ilrl.objectives.functional import IQ_VALUE_TERMS as VALUE_TERMS
from ilrl.objectives.functional import iq_learn_terms

CHI2_ACTIONS = ("replay", "actor")  # the policy rows' actions the continuous loss's χ² term reads


@contextlib.contextmanager
def detached_parameters(networks):
    """Within the block, ``networks`` compute with detached copies of their parameters (the same
    values, no gradient to them); the parameters are put back after."""
    swapped = [TensorDict.from_module(net).detach().to_module(net) for net in networks]
    try:
        yield
    finally:
        for net, original in zip(networks, swapped):
            original.to_module(net)


def reinitialised(network: torch.nn.Module) -> torch.nn.Module:
    """A copy of ``network`` whose layers are initialised afresh (``reset_parameters`` of each)."""
    fresh = copy.deepcopy(network)
    for module in fresh.modules():
        if hasattr(module, "reset_parameters"):
            module.reset_parameters()
    return fresh


def check_options(*, gamma: float, temperature: float, regularizer: str, chi2_coef: float, value: str) -> None:
    """Clear errors for the IQ-Learn losses' options, naming the one that is wrong."""
    if regularizer not in REGULARIZERS:
        raise ValueError(f"regularizer must be one of {REGULARIZERS}, got {regularizer!r}")
    if value not in VALUE_TERMS:
        raise ValueError(f"value must be one of {VALUE_TERMS}, got {value!r}")
    if not 0.0 <= gamma < 1.0:
        raise ValueError(f"gamma must be in [0, 1), got {gamma}")
    if temperature <= 0 or chi2_coef <= 0:
        raise ValueError(f"temperature and chi2_coef must be > 0, got {temperature} and {chi2_coef}")


def groups(tensordict: TensorDictBase, value: str, loss: str) -> tuple[TensorDictBase, TensorDictBase | None]:
    """The ``expert`` group (required) and the ``policy`` group (required with ``value="online"``,
    read when present otherwise), each flattened to [N]; a clear error naming a missing one."""
    present = sorted(str(key) for key in tensordict.keys())
    expert = tensordict.get(keys.EXPERT, None)
    if expert is None:
        raise KeyError(f"{loss} reads the group 'expert' (observation, action, next observation, terminated), "
                       f"which the input lacks (it holds {present})")
    policy = tensordict.get(keys.POLICY, None)
    if policy is None and value == "online":
        raise KeyError(f"{loss} with value='online' reads the group 'policy' (the agent's replay rows), which "
                       f"the input lacks (it holds {present}); offline, use value='expert' or 'v0'")
    return expert.reshape(-1), (policy.reshape(-1) if policy is not None else None)


def critic_terms(loss, tensordict: TensorDictBase) -> tuple[dict, TensorDictBase, TensorDictBase | None]:
    """The inverse objective's terms of an IQ-Learn loss (its ``_terms`` of each group, then
    :func:`~ilrl.objectives.functional.iq_learn_terms`) with the mean recovered reward of each
    group as detached diagnostics; also returns the groups' rows. A loss with a ``_policy_terms``
    gives the policy group's terms through it, with the rewards its χ² term reads instead (or None)."""
    expert_rows, policy_rows = groups(tensordict, loss.value, type(loss).__name__)
    expert = loss._terms(expert_rows)
    policy_terms = getattr(loss, "_policy_terms", None)
    if policy_rows is None:
        policy, chi2_policy = None, None
    elif policy_terms is not None:
        policy, chi2_policy = policy_terms(policy_rows)
    else:
        policy, chi2_policy = loss._terms(policy_rows), None
    out = iq_learn_terms(expert, policy, gamma=loss.gamma, value=loss.value, regularizer=loss.regularizer,
                         chi2_coef=loss.chi2_coef, chi2_policy=chi2_policy)
    out["reward_expert"] = expert[0].mean().detach()
    if policy is not None:
        out["reward_policy"] = policy[0].mean().detach()
    return out, expert_rows, policy_rows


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
                    or mean_expert[ V(s) − γ (1 − terminated) V(s') ]                 (value="expert")
                    or (1 − γ) mean_expert[ V(s) ]                                   (value="v0")
        loss_chi2   = mean_{expert ∪ policy}[ r(s, a)² ] / (4 chi2_coef)            (regularizer="chi2")

    ``value="v0"`` is the value-of-initial-states form, with the expert batch's states standing
    in for the initial-state distribution; ``"online"`` is its telescoped form over both groups
    of rows, ``"expert"`` over the expert's rows alone. ``"expert"`` and ``"v0"`` work offline
    (expert data only: the batch may then have no ``policy`` group). ``regularizer="tv"`` (or
    ``"none"``) is the total-variation form, φ the identity. Truncated transitions bootstrap
    (only ``terminated`` masks V(s')). Every term is differentiated through Q(s, ·) and Q(s', ·)
    alike (no target network).

    Sign convention: the recovered reward (:meth:`reward`) is high on the expert's transitions.
    Diagnostics (detached): ``reward_expert``, ``reward_policy`` (their mean recovered reward;
    the latter only with a ``policy`` group).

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
        check_options(gamma=gamma, temperature=temperature, regularizer=regularizer, chi2_coef=chi2_coef,
                      value=value)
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
        return TensorDict(critic_terms(self, tensordict)[0], [])


class ContinuousIQLearnLoss(LossModule):
    """IQ-Learn (Garg, Chakraborty, Cundy, Song & Ermon 2021, "IQ-Learn: Inverse soft-Q Learning for
    Imitation") for continuous actions, soft actor-critic style: a critic Q(s, a) carries the
    inverse objective and a stochastic actor π(a | s) (a tanh-Gaussian ``ProbabilisticActor``,
    :func:`ilrl.modules.make_actor`) the soft-greedy policy. The soft value is estimated with one
    action of the actor, V(s) = Q(s, ã) − α log π(ã | s), ã ~ π(· | s), and the recovered reward is
    r(s, a) = Q(s, a) − γ (1 − terminated) V(s').

    The critic's terms are :class:`IQLearnLoss`'s (``loss_expert``, ``loss_value``, ``loss_chi2``;
    ``value`` "online" | "expert" | "v0", ``regularizer`` "chi2" | "tv"), with ã and log π
    detached so that only the critic gets their gradients. The actor's term is SAC's,

        loss_actor = mean_{expert ∪ policy}[ α log π(ã | s) − Q(s, ã) ],   ã reparameterised,

    over the states of the rows given (the expert's alone offline), with the critic's parameters
    detached so that only the actor gets its gradient. Every ``loss_*`` can therefore be summed and
    stepped by one optimizer (or one per network, with their own learning rates). α is the fixed
    ``temperature`` (the authors' MuJoCo runs fix it too). With ``target_tau``, V(s') is read from
    a Polyak-averaged copy of the critic, without gradient (call :meth:`update_target` after each
    optimizer step); without it (the default), from the critic itself, differentiated.
    ``chi2_actions``: which actions the χ² term reads in the policy group's states, ``"replay"`` (the
    replay rows' own, the authors' ``method.chi``) or ``"actor"`` (the actor's fresh ones ã, as the
    authors' ``method.regularize``: r = Q(s, ã) − γ (1 − terminated) V(s')).
    ``num_qvalue_nets=2``: twin critics (the second a copy of ``qvalue_network`` initialised afresh,
    in ``extra_qvalue_networks``), as the authors' ``DoubleQCritic``: V(s), V(s') and the actor's term
    read their minimum, and each critic's own Q(s, a) enters the first term and the χ² (the terms
    are means over the critics). Step :meth:`critic_parameters` with the critic's optimizer.
    ``direct`` (default): the networks of :func:`ilrl.modules.make_actor` (tanh-Gaussian) and
    :func:`ilrl.modules.make_state_action_value` are called on tensors (:mod:`ilrl.fast.iq_learn`,
    bitwise the same results); ``direct=False`` calls every network as its ``TensorDictModule``.

    Sign convention: the recovered reward (:meth:`reward`) is high on the expert's transitions.
    Diagnostics (detached): ``reward_expert``, ``reward_policy``, ``log_prob`` (the mean log π of
    the actor's actions in ``loss_actor``).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.data import Bounded
        >>> from ilrl.modules import make_actor, make_state_action_value
        >>> loss = ContinuousIQLearnLoss(make_actor(3, Bounded(-1.0, 1.0, shape=(2,))), make_state_action_value(3, 2))
        >>> def rows(n):
        ...     return TensorDict({"observation": torch.randn(n, 3), "action": torch.rand(n, 2) * 2 - 1,
        ...         "next": {"observation": torch.randn(n, 3), "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])
        >>> out = loss(TensorDict({"expert": rows(5), "policy": rows(5)}, []))
        >>> sorted(k for k in out.keys() if k.startswith("loss"))
        ['loss_actor', 'loss_chi2', 'loss_expert', 'loss_value']
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads within each group; change them with ``set_keys``.

        Attributes:
            observation: s (``("next", observation)`` is s'). action: the taken action.
            terminated: ``("next", "terminated")``. state_action_value: the critic's output.
        """

        observation: NestedKey = keys.OBSERVATION
        action: NestedKey = keys.ACTION
        terminated: NestedKey = (keys.NEXT, keys.TERMINATED)
        state_action_value: NestedKey = "state_action_value"

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(self, actor_network: TensorDictModule, qvalue_network: TensorDictModule, *, gamma: float = 0.99,
                 temperature: float = 0.01, regularizer: str = "chi2", chi2_coef: float = 0.5, value: str = "online",
                 target_tau: float | None = None, chi2_actions: str = "replay", num_qvalue_nets: int = 1,
                 direct: bool = True):
        check_options(gamma=gamma, temperature=temperature, regularizer=regularizer, chi2_coef=chi2_coef,
                      value=value)
        if chi2_actions not in CHI2_ACTIONS:
            raise ValueError(f"chi2_actions must be one of {CHI2_ACTIONS}, got {chi2_actions!r}")
        if not hasattr(actor_network, "get_dist"):
            raise TypeError("actor_network must be a stochastic actor with get_dist (a ProbabilisticActor, "
                            f"e.g. ilrl.modules.make_actor), got {type(actor_network).__name__}")
        if target_tau is not None and not 0.0 < target_tau <= 1.0:
            raise ValueError(f"target_tau must be None or in (0, 1], got {target_tau}")
        if int(num_qvalue_nets) != num_qvalue_nets or num_qvalue_nets < 1:
            raise ValueError(f"num_qvalue_nets must be an integer >= 1, got {num_qvalue_nets}")
        super().__init__()
        self._set_deprecated_ctor_keys()
        self.actor_network, self.qvalue_network = actor_network, qvalue_network
        self.gamma, self.temperature, self.chi2_coef = float(gamma), float(temperature), float(chi2_coef)
        self.regularizer, self.value, self.chi2_actions = regularizer, value, chi2_actions
        self.target_tau = None if target_tau is None else float(target_tau)
        # More critics: copies of the first, each initialised afresh (the soft value reads their minimum).
        self.extra_qvalue_networks = torch.nn.ModuleList(
            [reinitialised(qvalue_network) for _ in range(int(num_qvalue_nets) - 1)])
        # A Polyak-averaged copy of each critic for V(s') (update_target after each step), or none.
        self.target_qvalue_network = (copy.deepcopy(qvalue_network).requires_grad_(False)
                                      if target_tau is not None else None)
        self.extra_target_qvalue_networks = torch.nn.ModuleList(
            [copy.deepcopy(net).requires_grad_(False) for net in self.extra_qvalue_networks]
            if target_tau is not None else [])
        self.direct = bool(direct)
        self._direct_calls: dict[int, tuple] = {}  # id(network) -> (network, its direct call or None)
        self._polyak = PolyakPairs()  # the target step's parameter pairs (direct only)

    def critics(self, target: bool = False) -> list[TensorDictModule]:
        """The critics (``num_qvalue_nets`` of them), or their target copies."""
        if target:
            return [self.target_qvalue_network, *self.extra_target_qvalue_networks]
        return [self.qvalue_network, *self.extra_qvalue_networks]

    def critic_parameters(self):
        """The parameters of every critic (what the critic's optimizer steps)."""
        return [p for net in self.critics() for p in net.parameters()]

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        pass

    @torch.no_grad()
    def update_target(self) -> None:
        """One Polyak step of the target critic, θ' ← (1 − target_tau) θ' + target_tau θ (call it
        after each optimizer step; nothing to do without a target)."""
        if self.target_qvalue_network is None:
            return
        if self.direct:
            self._polyak.step(self.critics(target=True), self.critics(), self.target_tau)
            return
        for target_net, online_net in zip(self.critics(target=True), self.critics()):
            for target, online in zip(target_net.parameters(), online_net.parameters()):
                target.lerp_(online, self.target_tau)

    def _direct(self, network: TensorDictModule):
        """``network``'s direct call (:mod:`ilrl.fast.iq_learn`), or ``None`` where it has none or
        ``direct`` is off; built on first use."""
        if not self.direct:
            return None
        entry = self._direct_calls.get(id(network))
        if entry is None or entry[0] is not network:
            if network is self.actor_network:
                call = DirectTanhNormalActor.build(network)
            else:
                k = self.tensor_keys
                call = DirectStateActionValue.build(network, k.observation, k.action, k.state_action_value)
            entry = self._direct_calls[id(network)] = (network, call)
        return entry[1]

    def _q(self, observation: torch.Tensor, action: torch.Tensor, network: TensorDictModule | None = None,
           detach: bool = False) -> torch.Tensor:
        """Q(s, a) of ``network`` (default: the first critic), [N]; ``detach``: with its parameters
        detached (the gradient reaches the action only)."""
        network = network or self.qvalue_network
        call = self._direct(network)
        if call is not None:
            return call(observation, action, detach=detach).reshape(-1)
        if detach:
            with detached_parameters([network]):
                return self._q(observation, action, network)
        k = self.tensor_keys
        batch = TensorDict({k.observation: observation, k.action: action}, observation.shape[:1])
        return network(batch).get(k.state_action_value).reshape(-1)

    def _q_each(self, observation: torch.Tensor, action: torch.Tensor, networks=None, detach: bool = False) -> torch.Tensor:
        """Q(s, a) of each of ``networks`` (default: the critics), [len(networks), N]."""
        return torch.stack([self._q(observation, action, net, detach) for net in networks or self.critics()])

    def _act(self, observation: torch.Tensor, reparameterise: bool) -> tuple[torch.Tensor, torch.Tensor]:
        """ã ~ π(· | s) (reparameterised or not) and log π(ã | s), [N, A] and [N]. The density is
        taken at the draw's own pre-image (TorchRL's ``compute_rsample_log_prob``, as SAC's loss
        does): recovering it through the atanh of a saturated tanh action gives log π of order
        −10⁴, which would swamp V(s) = Q − α log π."""
        call = self._direct(self.actor_network)
        if call is not None:
            return call(observation, reparameterise)
        batch = TensorDict({self.actor_network.in_keys[0]: observation}, observation.shape[:1])
        dist = self.actor_network.get_dist(batch)
        with torch.set_grad_enabled(reparameterise and torch.is_grad_enabled()):
            action, log_prob = compute_rsample_log_prob(dist)
        return action, log_prob.reshape(-1)

    def soft_value(self, observation: torch.Tensor, network: TensorDictModule | None = None) -> torch.Tensor:
        """V(s) = Q(s, ã) − α log π(ã | s) with one ã ~ π(· | s) (the actor not differentiated), [N];
        Q is ``network``, or by default the minimum over the critics."""
        return self._soft_value_parts(observation, [network] if network is not None else None)[0]

    def _soft_value_parts(self, observation: torch.Tensor, networks=None):
        """V(s) (the minimum over ``networks``, default the critics, at one ã ~ π(· | s)) and each
        one's Q(s, ã), [K, N]."""
        with torch.no_grad():
            action, log_prob = self._act(observation, reparameterise=False)
        q_each = self._q_each(observation, action, networks)
        return q_each.min(0).values - self.temperature * log_prob, q_each

    def _terms(self, rows: TensorDictBase) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(r(s, a), V(s), γ (1 − terminated) V(s')) of each row, [N]; V(s') from the target
        critic, without gradient, when there is one."""
        return self._policy_terms(rows, actor_rewards=False)[0]

    def _policy_terms(self, rows: TensorDictBase, actor_rewards: bool | None = None):
        """``_terms`` of ``rows`` and, with ``chi2_actions="actor"``, the rewards at the actor's
        actions, Q(s, ã) − γ (1 − terminated) V(s'), which the χ² term reads (else None). The ã is
        the one V(s) was estimated with, so Q(s, ã) costs no extra critic call."""
        if actor_rewards is None:
            actor_rewards = self.chi2_actions == "actor"
        k = self.tensor_keys
        observation, next_observation = rows.get(k.observation), rows.get((keys.NEXT, *keys.as_tuple(k.observation)))
        n = observation.shape[0]
        if self.target_qvalue_network is None:
            # one actor call and one call of each critic for both
            values, q_each = self._soft_value_parts(torch.cat([observation, next_observation]))
            value, next_value, q_actor = values[:n], values[n:], q_each[:, :n]
        else:
            value, q_actor = self._soft_value_parts(observation)
            with torch.no_grad():
                next_value = self._soft_value_parts(next_observation, self.critics(target=True))[0]
        alive = (~rows.get(k.terminated).reshape(-1)).to(value.dtype)
        next_value = self.gamma * alive * next_value
        # each critic's own r(s, a), [K, N] ([N] with one critic)
        rewards = self._q_each(observation, rows.get(k.action)) - next_value
        one = len(self.extra_qvalue_networks) == 0
        terms = (rewards[0] if one else rewards, value, next_value)
        if not actor_rewards:
            return terms, None
        at_actor = q_actor - next_value
        return terms, (at_actor[0] if one else at_actor)

    def reward(self, rows: TensorDictBase) -> torch.Tensor:
        """The recovered reward r(s, a) = Q(s, a) − γ (1 − terminated) V(s') of each row, [N, 1]
        (detached; one sampled action per V(s'); high = expert)."""
        with torch.no_grad():
            rewards = self._terms(rows.reshape(-1))[0]
            return (rewards.min(0).values if rewards.dim() == 2 else rewards).unsqueeze(-1)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        out, expert_rows, policy_rows = critic_terms(self, tensordict)
        # The actor's SAC term on every state given, through the critic with its parameters detached.
        states = torch.cat([rows.get(self.tensor_keys.observation)
                            for rows in (expert_rows, policy_rows) if rows is not None])
        action, log_prob = self._act(states, reparameterise=True)
        q = self._q_each(states, action, detach=True).min(0).values
        out["loss_actor"] = (self.temperature * log_prob - q).mean()
        out["log_prob"] = log_prob.mean().detach()
        return TensorDict(out, [])
