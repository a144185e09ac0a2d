"""Env transforms imitation learning needs and TorchRL lacks: absorbing states (DAC) and
InfoGAIL's per-episode latent code.

Absorbing states (Kostrikov et al. 2019, "Discriminator-Actor-Critic", Sec. 4.2).

An episode that *terminates* enters an absorbing state that loops on itself forever, so an
adversarial reward can value termination: a survival bonus (GAIL's positive −log(1 − D)) or a
termination incentive (log D, negative) no longer leaks into the policy through the episode's
length. Truncation (a time limit) is not an MDP event and gets no absorbing state (terminated ≠
truncated).

Observations gain one last feature, the absorbing indicator: 0 for every real state, ``indicator``
for the absorbing state (all other features 0). :class:`AbsorbingStateTransform` adds the 0 column
to an env's observations; :meth:`AbsorbingStateTransform.absorb` rewrites a batch of transitions
(expert demonstrations and agent data alike) the way the paper does: a terminated transition now
leads to the absorbing state and is no longer terminal (its value bootstraps through the absorbing
state's), and one absorbing → absorbing transition is added after it.

Every transition it returns carries two flags: ``("next", "absorbing")`` (:data:`NEXT_ABSORBING`),
true where the next state is the absorbing one, and ``"absorbing"`` (:data:`ABSORBING`), true where
the state itself is (the self-loops). A max-entropy learner (SAC) must not credit its entropy bonus
at absorbing states (:class:`ilrl.objectives.AbsorbingSACLoss`): actions do not matter there, so
the policy can be maximally random in it, and α · H / (1 − γ) would pay for falling over.
"""

from __future__ import annotations

import torch
from tensordict import TensorDictBase
from torchrl.data import Bounded, Unbounded
from torchrl.envs import Transform

from ilrl.data import keys

NEXT_OBSERVATION = (keys.NEXT, keys.OBSERVATION)
TERMINATED = (keys.NEXT, keys.TERMINATED)
ABSORBING = keys.ABSORBING
NEXT_ABSORBING = keys.NEXT_ABSORBING
TRANSITION_KEYS = (keys.OBSERVATION, keys.ACTION, NEXT_OBSERVATION, (keys.NEXT, keys.REWARD),
                   (keys.NEXT, keys.DONE), TERMINATED, (keys.NEXT, keys.TRUNCATED))
REQUIRED_KEYS = (keys.OBSERVATION, keys.ACTION, NEXT_OBSERVATION, TERMINATED)
DEFAULT_INDICATOR = 10.0


def with_indicator(observation: torch.Tensor, value: float = 0.0) -> torch.Tensor:
    """Observations [..., d] -> [..., d + 1] with the absorbing indicator set to ``value``."""
    return torch.cat([observation, torch.full_like(observation[..., :1], value)], -1)


def _missing(batch: TensorDictBase, required) -> list:
    present = set(batch.keys(True, True))
    return [key for key in required if key not in present]


class AbsorbingStateTransform(Transform):
    """Appends the absorbing indicator (0) to ``observation`` as an env transform, and rewrites
    transition batches with :meth:`absorb` (DAC's absorbing states, Kostrikov et al. 2019).

    Contract: the env transform turns observations [..., d] into [..., d + 1] (last feature 0).
    :meth:`add_indicator` does the same to offline data (``observation`` and
    ``("next", "observation")``, any batch shape). :meth:`absorb` takes transitions of any batch
    shape ([N], a collector's [1, T] or [B, T]), with the indicator, and returns them flattened to
    [N + n_terminated] with the absorbing self-loops appended and :data:`ABSORBING` /
    :data:`NEXT_ABSORBING` written.

    Why the default ``indicator`` is 10 (:data:`DEFAULT_INDICATOR`; the paper uses 1): the absorbing
    state is "all features 0, indicator set", so its distance to a real state s (indicator 0) is
    sqrt(|s|² + indicator²), and with observations standardised by the expert's statistics all
    features 0 is the expert's mean state. DAC's gradient penalty (coefficient 10, pulling
    ‖∇z‖ towards 1) keeps the discriminator's logit z near 1-Lipschitz, so
    |z(absorbing) - z(s)| ≲ that distance: at indicator 1 the absorbing state cannot be rated much
    below the expert states around it, and where the expert never terminates (Hopper-v5) it ends up
    rated above the agent's own states, which makes falling the best policy. At 10 the logit has
    room to rate it below them (recipes/dac/README.md). Pass ``indicator=1.0`` for the paper's value.

    Args:
        in_keys (Sequence[NestedKey]): the observation entries the env transform extends.
        indicator: the absorbing state's last feature (> 0).

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> absorbing = AbsorbingStateTransform()
        >>> batch = TensorDict({"observation": torch.ones(2, 3), "action": torch.ones(2, 1),
        ...     "next": {"observation": torch.ones(2, 3), "reward": torch.ones(2, 1),
        ...              "terminated": torch.tensor([[False], [True]]), "truncated": torch.zeros(2, 1, dtype=torch.bool),
        ...              "done": torch.tensor([[False], [True]])}}, [2])
        >>> out = absorbing.absorb(absorbing.add_indicator(batch))
        >>> out.shape, out["next", "observation"][1].tolist(), out["observation"][2].tolist()
        (torch.Size([3]), [0.0, 0.0, 0.0, 10.0], [0.0, 0.0, 0.0, 10.0])
        >>> out["next", "terminated"].any().item(), out["next", "absorbing"].flatten().tolist()
        (False, [False, True, True])
        >>> out["absorbing"].flatten().tolist()  # the state itself is absorbing: the self-loop
        [False, False, True]
        >>> absorbing.absorb(absorbing.add_indicator(batch).unsqueeze(0)).shape  # a collector's [1, T]
        torch.Size([3])
    """

    def __init__(self, in_keys=(keys.OBSERVATION,), indicator: float = DEFAULT_INDICATOR):
        if not indicator > 0:
            raise ValueError(f"indicator must be > 0 (the absorbing state's last feature), got {indicator}")
        super().__init__(in_keys=list(in_keys), out_keys=list(in_keys))
        self.indicator = float(indicator)

    def _apply_transform(self, observation: torch.Tensor) -> torch.Tensor:
        return with_indicator(observation)

    def _reset(self, tensordict: TensorDictBase, tensordict_reset: TensorDictBase) -> TensorDictBase:
        return self._call(tensordict_reset)

    def transform_observation_spec(self, observation_spec):
        for key in self.in_keys:
            spec = observation_spec[key]
            shape = (*spec.shape[:-1], spec.shape[-1] + 1)
            observation_spec[key] = Unbounded(shape=shape, dtype=spec.dtype, device=spec.device)
        return observation_spec

    @staticmethod
    def add_indicator(batch: TensorDictBase) -> TensorDictBase:
        """Offline data (demonstrations) of any batch shape: a shallow copy with the 0 indicator
        appended to ``observation`` and ``("next", "observation")`` ([..., d] -> [..., d + 1])."""
        missing = _missing(batch, (keys.OBSERVATION, NEXT_OBSERVATION))
        if missing:
            raise KeyError(f"add_indicator needs {missing}, which the batch lacks "
                           f"(its entries: {sorted(map(str, batch.keys(True, True)))})")
        batch = batch.clone(False)
        for key in (keys.OBSERVATION, NEXT_OBSERVATION):
            batch.set(key, with_indicator(batch.get(key)))
        return batch

    def absorb(self, batch: TensorDictBase) -> TensorDictBase:
        """Transitions with indicators, of any batch shape (N transitions in all) ->
        [N + n_terminated]: each terminated transition's next state becomes the absorbing state and
        stops being terminal, and an absorbing self-loop (zero action, zero reward, not done)
        follows it. Truncated transitions are left as they are. Only the transition entries
        (``observation``, ``action``, the ``next`` observation, reward and done flags) are kept;
        :data:`NEXT_ABSORBING` marks the transitions into the absorbing state and its loops,
        :data:`ABSORBING` the loops (whose state is absorbing)."""
        missing = _missing(batch, REQUIRED_KEYS)
        if missing:
            raise KeyError(f"absorb needs the transition entries {missing}, which the batch lacks "
                           f"(its entries: {sorted(map(str, batch.keys(True, True)))})")
        if batch.batch_dims == 0:
            raise ValueError("absorb needs a batch of transitions (batch_size [N], [1, T] or [B, T]), got batch_size []")
        batch = batch.select(*TRANSITION_KEYS, strict=False)
        batch = batch.reshape(-1).clone() if batch.batch_dims != 1 else batch.clone()
        flags = batch.get(TERMINATED)
        if flags.numel() != batch.shape[0]:
            raise ValueError(f"('next', 'terminated') must hold one flag per transition: {tuple(flags.shape)} "
                             f"for {batch.shape[0]} transitions")
        batch.set(NEXT_ABSORBING, flags.clone())
        batch.set(ABSORBING, torch.zeros_like(flags))
        terminated = flags.reshape(batch.shape[0])
        if not terminated.any():
            return batch
        absorbing = torch.zeros_like(batch.get(keys.OBSERVATION)[0])
        absorbing[-1] = self.indicator
        next_observation = batch.get(NEXT_OBSERVATION)
        next_observation[terminated] = absorbing
        loops = batch[terminated].clone()
        loops.set(keys.OBSERVATION, absorbing.expand_as(loops.get(keys.OBSERVATION)).clone())
        loops.set(NEXT_OBSERVATION, absorbing.expand_as(loops.get(keys.OBSERVATION)).clone())
        loops.set(keys.ACTION, torch.zeros_like(loops.get(keys.ACTION)))
        loops.set(ABSORBING, torch.ones_like(loops.get(ABSORBING)))
        for key in loops.keys(True, True):
            if key[0] == keys.NEXT and key not in (NEXT_OBSERVATION, NEXT_ABSORBING):
                loops.set(key, torch.zeros_like(loops.get(key)))
        batch.set(TERMINATED, torch.zeros_like(batch.get(TERMINATED)))
        # done marks the end of the stored trajectory (it still ends there); only bootstrapping changes.
        return torch.cat([batch, loops])


LATENT_KINDS = ("categorical", "uniform", "normal")


class LatentCodeTransform(Transform):
    """Draws a latent code c per episode and keeps it through the episode under ``latent_code``
    (InfoGAIL, Li et al. 2017: the policy π(a | s, c) is conditioned on a code drawn once per
    trajectory from a fixed prior p(c)). TorchRL has no such transform.

    ``kind``: ``"categorical"`` (a one-hot over ``dim`` codes, uniform prior; InfoGAIL's discrete
    modes), ``"uniform"`` (U(-1, 1)^dim) or ``"normal"`` (N(0, I)). At every reset the envs being
    reset draw a fresh code and the others keep theirs (partial resets in a collector); each step
    copies the code into ``("next", "latent_code")``. Set ``fixed_code`` (a code index for
    categorical, a vector otherwise; ``None`` to sample again) to roll out one code, as mode
    evaluation does. Its own ``generator`` (seeded by ``seed``) makes the codes reproducible.

    Example:
        >>> from torchrl.envs import TransformedEnv
        >>> from ilrl.envs import DoorsEnv
        >>> env = TransformedEnv(DoorsEnv(4), LatentCodeTransform(3, seed=0))
        >>> rollout = env.rollout(32, break_when_any_done=False)
        >>> rollout["latent_code"].shape, bool((rollout["latent_code"] == rollout["latent_code"][:, :1]).all())
        (torch.Size([4, 32, 3]), True)
    """

    def __init__(self, dim: int, kind: str = "categorical", *, seed: int | None = None,
                 out_key: str = keys.LATENT_CODE):
        if kind not in LATENT_KINDS:
            raise ValueError(f"kind must be one of {LATENT_KINDS}, got {kind!r}")
        if dim < 1 or (kind == "categorical" and dim < 2):
            raise ValueError(f"dim must be >= 1 (>= 2 codes for categorical), got {dim}")
        super().__init__(in_keys=[], out_keys=[out_key])
        self.dim = dim
        self.kind = kind
        self.out_key = out_key
        self.generator = torch.Generator()
        if seed is not None:
            self.generator.manual_seed(seed)
        self.fixed_code: int | torch.Tensor | None = None

    def sample(self, n: int) -> torch.Tensor:
        """n codes [n, dim] from the prior (or ``fixed_code`` repeated)."""
        if self.kind == "categorical":
            if self.fixed_code is not None:
                index = torch.full((n,), int(self.fixed_code), dtype=torch.long)
            else:
                index = torch.randint(self.dim, (n,), generator=self.generator)
            return torch.nn.functional.one_hot(index, self.dim).float()
        if self.fixed_code is not None:
            return torch.as_tensor(self.fixed_code, dtype=torch.float32).expand(n, self.dim).clone()
        if self.kind == "uniform":
            return torch.rand(n, self.dim, generator=self.generator) * 2 - 1
        return torch.randn(n, self.dim, generator=self.generator)

    def _reset(self, tensordict: TensorDictBase, tensordict_reset: TensorDictBase) -> TensorDictBase:
        batch = tensordict_reset.batch_size
        n = batch.numel()
        fresh = self.sample(n).reshape(*batch, self.dim)
        previous = tensordict.get(self.out_key, None) if tensordict is not None else None
        reset = tensordict.get("_reset", None) if tensordict is not None else None
        if previous is not None and reset is not None:
            reset = reset.reshape(*batch, 1)
            fresh = torch.where(reset, fresh, previous.to(fresh.dtype))
        tensordict_reset.set(self.out_key, fresh.to(tensordict_reset.device))
        return tensordict_reset

    def _step(self, tensordict: TensorDictBase, next_tensordict: TensorDictBase) -> TensorDictBase:
        next_tensordict.set(self.out_key, tensordict.get(self.out_key))
        return next_tensordict

    def transform_observation_spec(self, observation_spec):
        shape = (*observation_spec.shape, self.dim)
        device = observation_spec.device
        if self.kind == "categorical":
            observation_spec[self.out_key] = Bounded(0.0, 1.0, shape=shape, dtype=torch.float32, device=device)
        elif self.kind == "uniform":
            observation_spec[self.out_key] = Bounded(-1.0, 1.0, shape=shape, dtype=torch.float32, device=device)
        else:
            observation_spec[self.out_key] = Unbounded(shape=shape, dtype=torch.float32, device=device)
        return observation_spec

    def __repr__(self) -> str:
        return f"{type(self).__name__}(dim={self.dim}, kind={self.kind!r})"
