"""PWIL's reward (Dadashi, Hussenot, Geist & Pietquin 2021, "Primal Wasserstein Imitation Learning",
Algorithm 1): each agent step is coupled greedily with the expert's state-action distribution, and
the cost of that coupling becomes a reward, at collection time, episode by episode.

The expert's N state-action pairs are atoms of weight 1/N; each of the T steps of an agent episode
brings weight 1/T (T, the ``horizon``, the episode length). Step t moves its weight onto the
nearest expert atoms that still hold weight (standardised Euclidean distance: each feature divided
by its standard deviation over the expert's pairs), consuming their weight, nearest first:

    c_t = Σ_k m_k · ‖x_t − e_k‖,   m_k = min(w_k, 1/T − Σ_{j<k} m_j) over the atoms by distance
    r_t = α · exp(−β · T · c_t / √d)

with d the state-action dimension and the paper's α = β = 5. T · c_t is the mean distance of the
step's weight to the atoms it took, so r_t is in (0, α], α for a step on top of unused expert
pairs. The atoms' weights are refilled at every episode start: a policy that stays at one expert
pair uses it up and is then paid by ever more distant atoms, which is what makes the reward
match a distribution rather than a nearest neighbour.
"""

from __future__ import annotations

import math

import torch
from tensordict import TensorDictBase
from tensordict.utils import NestedKey
from torchrl.envs import Transform

from ilrl.data import keys

NEXT_REWARD = (keys.NEXT, keys.REWARD)
ALPHA, BETA = 5.0, 5.0


def greedy_coupling(points: torch.Tensor, atoms: torch.Tensor, weights: torch.Tensor,
                    step_weight: float) -> tuple[torch.Tensor, torch.Tensor]:
    """One step of PWIL's greedy coupling, for B episodes at once: ``points`` [B, d] (this step's
    state-action of each episode, standardised), ``atoms`` [N, d] (the expert's, standardised),
    ``weights`` [B, N] (each episode's remaining weight per atom). The step's ``step_weight`` (1/T)
    moves onto the nearest atoms with weight left, nearest first. Returns ``(cost [B], weights
    [B, N])``: Σ moved weight · distance, and the weights left after the move. If less than
    ``step_weight`` is left, all of it is moved (the cost then covers only what was moved).

    Example:
        >>> atoms = torch.tensor([[0.0], [1.0], [3.0]])
        >>> cost, left = greedy_coupling(torch.tensor([[0.9]]), atoms, torch.full((1, 3), 1 / 3), 0.5)
        >>> round(cost.item(), 4), [round(w, 4) for w in left[0].tolist()]  # 1/3 at 0.1, then 1/6 at 0.9
        (0.1833, [0.1667, 0.0, 0.3333])
    """
    points = points.to(atoms.dtype)
    distance = (points.unsqueeze(-2) - atoms).pow(2).sum(-1).sqrt()  # [B, N], exact (cdist's matmul form is not)
    # Atoms already used up are never nearest: they sort after every atom with weight left.
    available = torch.where(weights > 0, distance, torch.inf)
    # Only the nearest few atoms can receive the step's weight: sort k of them (full atoms hold
    # 1/N each), more while they hold too little, all of them at the end of an episode.
    n = atoms.shape[0]
    k = min(n, math.ceil(step_weight * n) + 2)
    while True:
        order = available.topk(k, largest=False, sorted=True).indices
        sorted_weight = weights.gather(-1, order)
        if k == n or bool((sorted_weight.sum(-1) >= step_weight).all()):
            break
        k = min(n, 2 * k)
    taken_before = sorted_weight.cumsum(-1) - sorted_weight
    moved = torch.minimum(sorted_weight, (step_weight - taken_before).clamp_min(0.0))
    cost = (moved * distance.gather(-1, order)).sum(-1)
    left = weights.scatter(-1, order, sorted_weight - moved)
    return cost, left


def pwil_reward(cost: torch.Tensor, horizon: int, dim: int, alpha: float = ALPHA, beta: float = BETA) -> torch.Tensor:
    """r = α · exp(−β · T · cost / √d) (Dadashi et al. 2021, Algorithm 1), with T = ``horizon``, d = ``dim``.

    Example:
        >>> [round(r, 4) for r in pwil_reward(torch.tensor([0.0, 0.01]), horizon=100, dim=4).tolist()]  # 5 e^-2.5
        [5.0, 0.4104]
    """
    return alpha * torch.exp(-beta * horizon * cost / math.sqrt(dim))


class PWILReward(Transform):
    """PWIL's reward (Dadashi, Hussenot, Geist & Pietquin 2021, "Primal Wasserstein Imitation
    Learning") as an env transform: at each step it couples the step's (s, a) greedily with the
    expert's remaining state-action atoms (:func:`greedy_coupling`) and writes
    α · exp(−β · T · cost / √d) (:func:`pwil_reward`) into ``("next", "reward")``; at each reset
    (of the episodes that reset, for a batched env) the atoms' weights are refilled. The reward is
    therefore computed once, at collection time, and stored in the replay buffer with the
    transition, as in the paper (it depends on the episode so far, not only on the transition).

    Sign convention: high = expert-like; the reward is in (0, α], so like GAIL's it is a survival
    bonus (no absorbing states needed: the paper uses none). The env's own reward is overwritten;
    put this transform after any observation normalisation and give it the expert's pairs as the
    env sees them. The distance is Euclidean on the features divided by their standard deviation
    over the expert's pairs (constant features, std 0, are left unscaled).

    Args:
        expert: a TensorDict [N] of the expert's transitions with ``observation`` and ``action``.
        horizon: T, the agent's episode length (1000 on Gym MuJoCo); an episode that runs past T
            steps raises a ``RuntimeError`` (its weight would have nothing to move to).
        alpha: the reward's scale α (the paper's 5).
        beta: the reward's sharpness β (the paper's 5).
        state_only: couple states only, no actions (the paper's variant for learning from
            observations).
        observation_key: where a step's state is read.
        action_key: where a step's action is read.
        out_key: where the reward is written (under ``"next"``).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> from torchrl.envs import TransformedEnv
        >>> from ilrl.envs import make_env
        >>> expert = TensorDict({"observation": torch.randn(200, 3), "action": torch.rand(200, 1) * 4 - 2}, [200])
        >>> env = TransformedEnv(make_env("gym:Pendulum-v1", seed=0), PWILReward(expert, horizon=200))
        >>> reward = env.rollout(5)["next", "reward"]
        >>> bool(((reward > 0) & (reward <= 5)).all())
        True
    """

    def __init__(self, expert: TensorDictBase, *, horizon: int, alpha: float = ALPHA, beta: float = BETA,
                 state_only: bool = False, observation_key: NestedKey = keys.OBSERVATION,
                 action_key: NestedKey = keys.ACTION, out_key: NestedKey = NEXT_REWARD):
        if not isinstance(expert, TensorDictBase) or expert.batch_dims != 1 or expert.numel() == 0:
            raise TypeError("expert must be a non-empty TensorDict [N] of transitions")
        if int(horizon) < 1:
            raise ValueError(f"horizon must be >= 1 (the agent's episode length), got {horizon}")
        if alpha <= 0 or beta < 0:
            raise ValueError(f"alpha must be > 0 and beta >= 0, got alpha={alpha}, beta={beta}")
        self.input_keys = [observation_key] if state_only else [observation_key, action_key]
        missing = [key for key in self.input_keys if key not in expert.keys(True, True)]
        if missing:
            raise KeyError(f"the expert transitions lack {missing}, which PWIL couples")
        out_key = keys.as_tuple(out_key)
        if out_key[0] != keys.NEXT or len(out_key) < 2:
            raise ValueError(f"out_key must live under 'next', got {out_key}")
        super().__init__(in_keys=[], out_keys=[out_key[1:] if len(out_key) > 2 else out_key[1]])
        pairs = self._pairs(expert.get)
        std = pairs.std(0) if pairs.shape[0] > 1 else torch.ones(pairs.shape[-1], dtype=pairs.dtype)
        self.register_buffer("scale", torch.where(std > 0, std, torch.ones_like(std)))
        self.register_buffer("atoms", pairs / self.scale)
        self.horizon, self.alpha, self.beta = int(horizon), float(alpha), float(beta)
        self.dim = pairs.shape[-1]
        self.out_key = out_key
        self._weights: torch.Tensor | None = None  # [B, N] per episode in flight; set at reset
        self._steps: torch.Tensor | None = None

    def _pairs(self, get) -> torch.Tensor:
        """The state-action pairs [B, d] (float64) of rows whose observations are [..., d_s]."""
        observation = get(self.input_keys[0])
        rows = observation.shape[:-1].numel()
        return torch.cat([get(key).reshape(rows, -1).to(torch.float64) for key in self.input_keys], -1)

    def reset_weights(self, batch: int, mask: torch.Tensor | None = None) -> None:
        """Refill the atoms' weights (1/N each) of the ``batch`` episodes, or of those where ``mask``."""
        n = self.atoms.shape[0]
        if self._weights is None or self._weights.shape[0] != batch:
            self._weights = torch.full((batch, n), 1.0 / n, dtype=torch.float64, device=self.atoms.device)
            self._steps = torch.zeros(batch, dtype=torch.long, device=self.atoms.device)
            return
        mask = torch.ones(batch, dtype=torch.bool, device=self.atoms.device) if mask is None else mask.reshape(batch)
        self._weights[mask] = 1.0 / n
        self._steps[mask] = 0

    def reward(self, get) -> torch.Tensor:
        """The reward [B] of this step for the B episodes (their state-action pairs from ``get``)."""
        points = self._pairs(get) / self.scale
        if self._weights is None or self._weights.shape[0] != points.shape[0]:
            self.reset_weights(points.shape[0])
        self._steps += 1
        if bool((self._steps > self.horizon).any()):
            raise RuntimeError(f"an episode ran past horizon={self.horizon} steps: set PWIL's horizon to the "
                               "episode length (the env's time limit)")
        cost, self._weights = greedy_coupling(points, self.atoms, self._weights, 1.0 / self.horizon)
        return pwil_reward(cost, self.horizon, self.dim, self.alpha, self.beta)

    def _step(self, tensordict: TensorDictBase, next_tensordict: TensorDictBase) -> TensorDictBase:
        reward = self.reward(tensordict.get)
        leaf = self.out_key[1:] if len(self.out_key) > 2 else self.out_key[1]
        existing = next_tensordict.get(leaf, None)
        shape = existing.shape if existing is not None else (*next_tensordict.batch_size, 1)
        dtype = existing.dtype if existing is not None else torch.float32
        next_tensordict.set(leaf, reward.reshape(shape).to(dtype))
        return next_tensordict

    def _call(self, next_tensordict: TensorDictBase) -> TensorDictBase:
        return next_tensordict  # the reward needs (s, a): written in _step

    def _reset(self, tensordict: TensorDictBase, tensordict_reset: TensorDictBase) -> TensorDictBase:
        batch = max(1, tensordict_reset.batch_size.numel())
        mask = tensordict.get("_reset", None) if tensordict is not None else None
        if mask is not None:
            mask = mask.reshape(batch, -1).any(-1)
        self.reset_weights(batch, mask)
        return tensordict_reset

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        raise RuntimeError("PWILReward depends on the episode so far: use it as an env transform (collection "
                           "time), not on a replay-buffer batch")

    def __repr__(self) -> str:
        return f"{type(self).__name__}(atoms={self.atoms.shape[0]}, horizon={self.horizon}, alpha={self.alpha}, " \
               f"beta={self.beta})"
