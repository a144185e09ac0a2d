"""ValueDICE (Kostrikov, Nachum & Tompson 2020, "Imitation Learning via Off-Policy Distribution Matching") as a
TorchRL loss module on an actor and a ν-network."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModule
from tensordict.utils import NestedKey
from torchrl.objectives import LossModule

from ilrl.data import keys
from ilrl.objectives import functional as Fn


class ValueDICELoss(LossModule):
    """ValueDICE: imitation as ``min_π KL(d^π || d^E)`` in the Donsker-Varadhan form, off-policy through a
    ν-function (Kostrikov, Nachum & Tompson 2020, "Imitation Learning via Off-Policy Distribution Matching"):

        J(π, ν) = log E_{(1-α) d^E + α d^RB}[exp(ν(s, a) - γ (1 - terminated) ν(s', a'))]
                  - (1 - α)(1 - γ) E_{s0, a0 ~ π}[ν(s0, a0)] - α E_{d^RB}[ν(s, a) - γ (1 - terminated) ν(s', a')],

    with ``a' ~ π(s')`` and ``a0 ~ π(s0)`` reparameterised (the actor's gradient flows through ν), α the replay
    regularisation (the paper's eq. (16); the terms are :func:`ilrl.objectives.functional.valuedice_objective`).
    At ν's minimum ``J = -KL((1 - α) d^π + α d^RB || (1 - α) d^E + α d^RB)``.

    Sign convention: ν minimises J and π maximises it. The ``loss_*`` outputs are summed and
    backpropagated once, as every TorchRL loss's are, and that gives each player its own gradient:

    - ``loss_objective = J``. ν descends it. The actor's sampled actions a' and a0 enter ν through a
      gradient reversal (:func:`ilrl.objectives.functional.reverse_gradient`), so the actor's gradient
      from this term is -∇_π J: π ascends J.
    - ``loss_gradient_penalty = gradient_penalty · mean (‖∇_{s,a} ν‖ - 1)²``, ν's alone: it is taken at
      random interpolates of expert and replay pairs, ``(s, a)`` and ``(s', a')`` (the paper's default
      weight 10), detached from the actor.
    - ``loss_orthogonal = orthogonal_regularization · Σ ‖W Wᵀ ⊙ (1 - I)‖²`` over the actor's hidden
      layers, the actor's alone.

    Step ν's and the actor's optimizers after that one backward
    (:func:`ilrl.objectives.training.optimizer_step` with both). The players' own losses are
    ``J + loss_gradient_penalty`` for ν and ``-J + loss_orthogonal`` for π.

    Offline (expert data only): put a second batch of expert transitions in the ``replay`` group; the lecture
    "Imitation Learning: An Introduction" notes that offline ValueDICE then reduces to BC in the tabular case
    (:func:`ilrl.tabular.valuedice`), so its results rest on these regularisers. Online: replay-buffer
    transitions of the agent.

    Batch layout (``set_keys``): groups ``expert`` and ``replay``, each with ``observation``, ``action``,
    ``("next", "observation")`` and ``("next", "terminated")``; the ``replay`` group may be absent when
    ``alpha = 0`` and ``gradient_penalty = 0``. Initial states ``s0`` are read from ``("initial",
    "observation")``, or, where the batch has no ``initial`` group, from the expert group's observations (the
    paper's implementation uses all expert states as initial states). The ν-network is a TensorDictModule
    reading ``observation`` and ``action`` and writing ``nu`` (default key ``state_action_value``, as
    :func:`ilrl.modules.make_state_action_value` writes).

    Example:
        >>> from torchrl.data import Bounded
        >>> from ilrl.modules import make_actor, make_state_action_value
        >>> spec = Bounded(-1.0, 1.0, shape=(2,))
        >>> loss = ValueDICELoss(make_actor(3, spec), make_state_action_value(3, 2), gamma=0.99, alpha=0.1)
        >>> def group(n):
        ...     return TensorDict({"observation": torch.randn(n, 3), "action": torch.rand(n, 2) * 2 - 1,
        ...         "next": {"observation": torch.randn(n, 3), "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])
        >>> out = loss(TensorDict({"expert": group(8), "replay": group(8)}, []))
        >>> sorted(k for k in out.keys() if k.startswith("loss_"))
        ['loss_gradient_penalty', 'loss_objective', 'loss_orthogonal']
        >>> torch.allclose(out["loss_orthogonal"], out["orthogonal_penalty"] * 1e-4)
        True
    """

    @dataclass
    class _AcceptedKeys:
        """Keys the loss reads; change them with ``set_keys``.

        Attributes:
            expert, replay, initial: the groups of expert transitions, replay transitions and initial states.
            observation, action, next_observation, terminated: the fields inside each group.
            nu: the ν-network's output.
        """

        expert: NestedKey = keys.EXPERT
        replay: NestedKey = "replay"
        initial: NestedKey = "initial"
        observation: NestedKey = keys.OBSERVATION
        action: NestedKey = keys.ACTION
        next_observation: NestedKey = (keys.NEXT, keys.OBSERVATION)
        terminated: NestedKey = (keys.NEXT, keys.TERMINATED)
        nu: NestedKey = "state_action_value"

    default_keys = _AcceptedKeys
    tensor_keys: _AcceptedKeys

    def __init__(
        self,
        actor_network: TensorDictModule,
        nu_network: TensorDictModule,
        *,
        gamma: float = 0.99,
        alpha: float = 0.1,
        gradient_penalty: float = 10.0,
        orthogonal_regularization: float = 1e-4,
    ):
        if not 0.0 <= gamma < 1.0:
            raise ValueError(f"gamma must be in [0, 1), got {gamma!r}")
        if not 0.0 <= alpha < 1.0:
            raise ValueError(f"alpha must be in [0, 1), got {alpha!r}")
        for name, value in (("gradient_penalty", gradient_penalty), ("orthogonal_regularization", orthogonal_regularization)):
            if value < 0:
                raise ValueError(f"{name} must be >= 0, got {value!r}")
        super().__init__()
        self._set_deprecated_ctor_keys()
        self.actor_network = actor_network
        self.nu_network = nu_network
        self.gamma = float(gamma)
        self.alpha = float(alpha)
        self.gradient_penalty = float(gradient_penalty)
        self.orthogonal_regularization = float(orthogonal_regularization)
        linears = [m for m in actor_network.modules() if isinstance(m, torch.nn.Linear)]
        self._hidden_weights = [m.weight for m in linears[:-1]]  # the output layer is left free

    def _forward_value_estimator_keys(self, **kwargs) -> None:
        pass

    @property
    def in_keys(self) -> list:
        """The nested keys the loss reads in its groups (the ``initial`` group is optional)."""
        k = self.tensor_keys
        fields = (k.observation, k.action, k.next_observation, k.terminated)
        groups = (k.expert, k.replay) if self.needs_replay else (k.expert,)
        return [(*keys.as_tuple(group), *keys.as_tuple(field)) for group in groups for field in fields]

    @property
    def needs_replay(self) -> bool:
        """Whether the loss reads the ``replay`` group (``alpha > 0`` or a gradient penalty)."""
        return self.alpha > 0 or self.gradient_penalty > 0

    def _group(self, tensordict: TensorDictBase, name: NestedKey) -> TensorDictBase:
        group = tensordict.get(name, None)
        if group is None:
            raise KeyError(f"ValueDICELoss reads the group {name!r} (observation, action, next observation, "
                           f"terminated), which the input lacks (it holds {sorted(map(str, tensordict.keys()))})")
        return group.reshape(-1)

    def _sample_action(self, observation: torch.Tensor) -> torch.Tensor:
        batch = TensorDict({self.actor_network.in_keys[0]: observation}, batch_size=observation.shape[:1])
        return self.actor_network.get_dist(batch).rsample()

    def _nu(self, observation: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
        batch = TensorDict({self.tensor_keys.observation: observation, self.tensor_keys.action: action},
                           batch_size=observation.shape[:1])
        return self.nu_network(batch).get(self.tensor_keys.nu).reshape(-1)

    def _penalty(self, expert: TensorDictBase, replay: TensorDictBase, expert_next_action: torch.Tensor,
                 replay_next_action: torch.Tensor) -> torch.Tensor:
        """mean (‖∇ ν‖ - 1)² at interpolates of the expert and replay (s, a) and (s', a')."""
        n = min(expert.shape[0], replay.shape[0])
        eps = torch.rand(n, device=expert_next_action.device)
        k = self.tensor_keys
        observations = torch.cat([Fn.interpolate(expert.get(key)[:n], replay.get(key)[:n], eps)
                                  for key in (k.observation, k.next_observation)])
        actions = torch.cat([Fn.interpolate(expert.get(k.action)[:n], replay.get(k.action)[:n], eps),
                             Fn.interpolate(expert_next_action[:n], replay_next_action[:n], eps)])
        observations = observations.detach().requires_grad_(True)
        actions = actions.detach().requires_grad_(True)
        return Fn.gradient_penalty(self._nu(observations, actions), [observations, actions])

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        k = self.tensor_keys
        groups = [self._group(tensordict, k.expert)]
        if self.needs_replay:
            groups.append(self._group(tensordict, k.replay))
        initial = tensordict.get(k.initial, None)
        initial_observation = (groups[0] if initial is None else initial.reshape(-1)).get(k.observation)
        # One actor call for every a' ~ π(s') and a0 ~ π(s0), one ν call for every pair: fewer,
        # larger network calls than one per group (the update is dominated by per-call overhead).
        next_observations = [group.get(k.next_observation) for group in groups]
        # π ascends J: its actions reach ν through a gradient reversal (one backward for both players).
        sampled = Fn.reverse_gradient(self._sample_action(torch.cat([*next_observations, initial_observation])))
        sampled = sampled.split([x.shape[0] for x in next_observations] + [initial_observation.shape[0]])
        observations, actions = [], []
        for group, next_observation, next_action in zip(groups, next_observations, sampled):
            observations += [group.get(k.observation), next_observation]
            actions += [group.get(k.action), next_action]
        nu = self._nu(torch.cat([*observations, initial_observation]), torch.cat([*actions, sampled[-1]]))
        nu = nu.split([x.shape[0] for x in observations] + [initial_observation.shape[0]])
        differences = [Fn.bellman_difference(nu[2 * i], nu[2 * i + 1], self.gamma, group.get(k.terminated).reshape(-1))
                       for i, group in enumerate(groups)]
        expert_difference, initial_nu = differences[0], nu[-1]
        replay_difference = differences[1] if self.needs_replay else None
        penalty = None
        if self.gradient_penalty > 0:
            penalty = self._penalty(groups[0], groups[1], sampled[0], sampled[1])
        objective = Fn.valuedice_objective(expert_difference, initial_nu, self.gamma, self.alpha, replay_difference)
        zero = torch.zeros((), device=objective.device)
        orthogonal = Fn.orthogonal_regularization(self._hidden_weights) if self._hidden_weights else zero
        return TensorDict({
            "loss_objective": objective,
            "loss_gradient_penalty": self.gradient_penalty * penalty if penalty is not None else zero,
            "loss_orthogonal": self.orthogonal_regularization * orthogonal if self.orthogonal_regularization else zero,
            "objective": objective.detach(),
            "gradient_penalty": (zero if penalty is None else penalty).detach(),
            "orthogonal_penalty": orthogonal.detach(),
            "bellman_difference_expert": expert_difference.mean().detach(),
            "nu_initial": initial_nu.mean().detach(),
        }, batch_size=[])
