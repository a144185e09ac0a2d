"""``DiscriminatorReward``: the learned reward as a TorchRL transform, for envs and replay buffers."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from tensordict.utils import NestedKey
from torchrl.data import Composite, Unbounded
from torchrl.envs import Transform

from ilrl.data import keys
from ilrl.fast.direct import direct_network, module_output
from ilrl.objectives.functional import posterior_log_prob
from ilrl.rewards.functional import Clip, _clip, reward_function

NEXT_REWARD = (keys.NEXT, keys.REWARD)
NEXT_ENV_REWARD = (keys.NEXT, "env_reward")


def _strip_next(key: NestedKey) -> NestedKey:
    """("next", *rest) -> rest (a str when one name is left); raises for keys outside "next"."""
    key = keys.as_tuple(key)
    if len(key) < 2 or key[0] != keys.NEXT:
        raise ValueError(f"the key must live under 'next', got {key}")
    rest = key[1:]
    return rest[0] if len(rest) == 1 else rest


def _transition_getter(tensordict: TensorDictBase, next_tensordict: TensorDictBase) -> Callable:
    """``get(key)`` over one env step: ("next", ...) keys from the step's output, others from its input."""

    def get(key):
        key = keys.as_tuple(key)
        if key[0] == keys.NEXT:
            return next_tensordict.get(key[1:] if len(key) > 2 else key[1])
        return tensordict.get(key if len(key) > 1 else key[0])

    return get


class SharedNetworkTransform(Transform):
    """A transform that reads a network trained elsewhere, held by reference (never a submodule:
    see :class:`DiscriminatorReward`). ``shared_network`` is that network; ``share(network)``
    points the transform at another copy (a collector worker's, which receives the learner's
    weights)."""

    _network_slot = "_network"

    @property
    def shared_network(self) -> TensorDictModuleBase:
        return self.__dict__[self._network_slot]

    def share(self, network: TensorDictModuleBase) -> None:
        self.__dict__[self._network_slot] = network


class DiscriminatorReward(SharedNetworkTransform):
    """Writes a discriminator's reward into ``("next", "reward")``: the adversarial-imitation
    reward (GAIL, AIRL, FAIRL, ...) as a TorchRL transform. TorchRL has no such transform.

    It holds a **reference** to the very network the loss trains (``DiscriminatorLoss(disc)`` and
    ``DiscriminatorReward(disc)`` share ``disc``; nothing is copied), evaluated under
    ``torch.no_grad``, so every reward it writes reflects the latest discriminator update. The
    network is deliberately not registered as a submodule: a replay buffer calls ``.eval()`` on
    its transforms and an env may be moved with ``.to()``, neither of which should change the
    trained network's mode or device, and the env's ``state_dict`` does not duplicate its weights.

    Two uses:

    * **Env / collector transform** (on-policy): ``TransformedEnv(env, DiscriminatorReward(disc))``.
      At each step it reads (s, a, s') of the transition (``in_keys`` under ``"next"`` from the
      step's output, the others from its input) and overwrites ``("next", "reward")``. Put it
      after any observation normalisation so it sees what the loss sees.
    * **Replay-buffer transform** (off-policy):
      ``TensorDictReplayBuffer(storage=..., transform=DiscriminatorReward(disc))``: the reward is
      computed on each sampled batch at sample time, so it is never stale (DAC, Kostrikov et al.
      2019), whatever reward was stored.

    For AIRL give it ``AIRLLoss.reward_module()`` with ``reward="airl"``: the logit f - log π
    reads ``action_log_prob``, which an on-policy collector's actor writes (the current policy).
    At replay-buffer sample time that stored value is the behaviour policy's; refresh it (or use
    ``reward_module("f")``/``("g")``, which need no log π) before relying on it off-policy.

    The env's own reward is kept under ``("next", "env_reward")`` (``env_reward_key``; ``None``
    drops it) for logging the true return; it is copied only where that key is absent, so a
    buffer of transitions that already carry it keeps the true value.

    Sign convention: logits high = expert; ``reward`` names a form of :mod:`ilrl.rewards.functional`
    (``"gail"`` softplus(z), ``"airl"`` z, ``"log_d"`` log D, ``"fairl"`` -z·e^z, ``"ap"`` ℓ_AP(-z)) or is a callable
    logits -> reward; ``clip=(low, high)`` is applied after it.

    Args:
        discriminator: a TensorDict module writing ``logits_key`` [..., 1] (e.g.
            :func:`ilrl.modules.make_discriminator`, or ``AIRLLoss.reward_module()``).
        reward: the reward form.
        clip: optional (low, high) clipping of the reward.
        in_keys: the transition keys fed to the discriminator, positionally matched to its
            ``in_keys`` (a rename); default its own ``in_keys``.
        out_key: where the reward is written; must live under ``"next"``.
        env_reward_key: where the env's reward is kept (under ``"next"``), or ``None``.
        logits_key: the discriminator's output key.
        normalizer: optional callable (e.g. :class:`ilrl.data.normalize.ObservationNormalizer`)
            applied to the ``normalize_keys`` inputs, for a transform that sees raw observations
            while the discriminator was trained on normalised ones. Leave it ``None`` when the env
            or the buffer already holds normalised observations (one normalizer,
            applied once).
        normalize_keys: the input keys the normalizer applies to.
        env_reward_coef: η of InfoGAIL's reward augmentation (Li et al. 2017, Sec. 5): the reward
            becomes form(logits) + η · env reward, prior knowledge added to the imitation reward
            (with η = 0, the default, the env's reward is only kept for logging).

    Example:
        >>> import torch
        >>> from torchrl.envs import TransformedEnv
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.modules.discriminators import make_discriminator
        >>> disc = make_discriminator(225, DoorsEnv(1).action_spec_unbatched, input="state_action")
        >>> env = TransformedEnv(DoorsEnv(4), DiscriminatorReward(disc, reward="gail"))
        >>> rollout = env.rollout(3)
        >>> bool((rollout["next", "reward"] > 0).all())  # softplus rewards are positive
        True
        >>> rollout["next", "env_reward"].shape
        torch.Size([4, 3, 1])
    """

    def __init__(
        self,
        discriminator: TensorDictModuleBase,
        reward: str | Callable[[torch.Tensor], torch.Tensor] = "gail",
        *,
        clip: Clip = None,
        in_keys: Sequence[NestedKey] | None = None,
        out_key: NestedKey = NEXT_REWARD,
        env_reward_key: NestedKey | None = NEXT_ENV_REWARD,
        logits_key: NestedKey = keys.LOGITS,
        normalizer: Callable[[torch.Tensor], torch.Tensor] | None = None,
        normalize_keys: Sequence[NestedKey] = (keys.OBSERVATION, (keys.NEXT, keys.OBSERVATION)),
        env_reward_coef: float = 0.0,
    ):
        disc_keys = list(discriminator.in_keys)
        in_keys = disc_keys if in_keys is None else list(in_keys)
        if len(in_keys) != len(disc_keys):
            raise ValueError(
                f"in_keys {in_keys} must match the discriminator's in_keys {disc_keys} one to one"
            )
        self._reward_leaf = _strip_next(out_key)
        self._env_reward_leaf = None if env_reward_key is None else _strip_next(env_reward_key)
        out_keys = [self._reward_leaf] + ([] if self._env_reward_leaf is None else [self._env_reward_leaf])
        super().__init__(in_keys=in_keys, out_keys=out_keys)
        # A plain reference, not a submodule (see the class docstring).
        self.share(discriminator)
        self.reward_fn = reward_function(reward)
        self.reward_name = reward if isinstance(reward, str) else getattr(reward, "__name__", "custom")
        self.clip = clip
        self.out_key = keys.as_tuple(out_key)
        self.env_reward_key = None if env_reward_key is None else keys.as_tuple(env_reward_key)
        self.logits_key = logits_key
        self.__dict__["_normalizer"] = normalizer  # a reference too: the checkpoint saves the one normalizer
        self.normalize_keys = [keys.as_tuple(k) for k in normalize_keys]
        self._rename = list(zip(in_keys, disc_keys))
        self.env_reward_coef = float(env_reward_coef)
        if self.env_reward_coef and self._env_reward_leaf is None:
            raise ValueError("env_reward_coef needs env_reward_key: the augmentation reads the env's reward")

    @property
    def discriminator(self) -> TensorDictModuleBase:
        """The shared network (the loss's own object)."""
        return self.shared_network

    @property
    def normalizer(self) -> Callable[[torch.Tensor], torch.Tensor] | None:
        """The observation normalizer applied to the inputs, if any."""
        return self.__dict__["_normalizer"]

    # -- the reward -----------------------------------------------------------------------------

    def reward(self, get: Callable[[NestedKey], torch.Tensor], batch_size: torch.Size) -> torch.Tensor:
        """The reward [..., 1] from the transition entries ``get(key)`` returns."""
        network = None if self.normalizer is not None else direct_network(self.discriminator, self.logits_key)
        if network is not None:  # a plain TensorDictModule: its network on the tensors, no scratch TensorDict
            with torch.no_grad():
                logits = network(*(get(source) for source, _ in self._rename))
                return _clip(self.reward_fn(logits), self.clip)
        inputs = TensorDict({}, batch_size=batch_size)
        for source, target in self._rename:
            value = get(source)
            if self.normalizer is not None and keys.as_tuple(source) in self.normalize_keys:
                value = self.normalizer(value)
            inputs.set(target, value)
        with torch.no_grad():
            logits = module_output(self.discriminator, inputs, self.logits_key)
            return _clip(self.reward_fn(logits), self.clip)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        """On a full transition batch (a replay-buffer sample): writes the reward in place."""
        reward = self.reward(tensordict.get, tensordict.batch_size)
        existing = tensordict.get(self.out_key, None)
        if (
            self.env_reward_key is not None
            and existing is not None
            and tensordict.get(self.env_reward_key, None) is None
        ):
            tensordict.set(self.env_reward_key, existing)
        if self.env_reward_coef:
            reward = reward + self.env_reward_coef * tensordict.get(self.env_reward_key).to(reward.dtype)
        tensordict.set(self.out_key, reward.to(existing.dtype if existing is not None else torch.float32))
        return tensordict

    def _step(self, tensordict: TensorDictBase, next_tensordict: TensorDictBase) -> TensorDictBase:
        reward = self.reward(_transition_getter(tensordict, next_tensordict), next_tensordict.batch_size)
        existing = next_tensordict.get(self._reward_leaf, None)
        if self._env_reward_leaf is not None and existing is not None:
            if self._env_reward_leaf not in next_tensordict.keys(include_nested=True):
                next_tensordict.set(self._env_reward_leaf, existing)
        if self.env_reward_coef:
            reward = reward + self.env_reward_coef * next_tensordict.get(self._env_reward_leaf).to(reward.dtype)
        dtype = existing.dtype if existing is not None else torch.float32
        next_tensordict.set(self._reward_leaf, reward.to(dtype))
        return next_tensordict

    def _call(self, next_tensordict: TensorDictBase) -> TensorDictBase:
        return next_tensordict  # rewards need (s, a, s'): written in _step, not from s' alone

    def _reset(self, tensordict: TensorDictBase, tensordict_reset: TensorDictBase) -> TensorDictBase:
        # The extra entries are declared as observations (so collectors preallocate them);
        # zeros at reset, as TorchRL's RewardSum does for its episode reward.
        parent = self.parent
        if parent is None:
            return tensordict_reset
        template = self._reward_template(parent.full_reward_spec)
        present = tensordict_reset.keys(include_nested=True)
        for leaf in self._extra_leaves(parent.full_reward_spec):
            if leaf not in present:
                tensordict_reset.set(leaf, template.zero())
        return tensordict_reset

    # -- specs ----------------------------------------------------------------------------------

    @staticmethod
    def _reward_template(reward_spec: Composite):
        reward_keys = list(reward_spec.keys(True, True))
        return reward_spec[keys.REWARD] if keys.REWARD in reward_keys else reward_spec[reward_keys[0]]

    def _extra_leaves(self, reward_spec: Composite) -> list:
        """Entries this transform adds beside the env's reward(s): declared as observations."""
        leaves = [] if self._env_reward_leaf is None else [self._env_reward_leaf]
        if self._reward_leaf not in list(reward_spec.keys(True, True)):
            leaves.append(self._reward_leaf)
        return leaves

    def transform_output_spec(self, output_spec: Composite) -> Composite:
        output_spec = output_spec.clone()
        reward_spec = output_spec["full_reward_spec"]
        observation_spec = output_spec["full_observation_spec"]
        template = self._reward_template(reward_spec)
        for leaf in self._extra_leaves(reward_spec):
            dtype = template.dtype if leaf == self._env_reward_leaf else torch.float32
            observation_spec[leaf] = Unbounded(shape=template.shape, dtype=dtype, device=template.device)
        return output_spec

    def __repr__(self) -> str:
        return f"{type(self).__name__}(reward={self.reward_name!r}, clip={self.clip}, out_key={self.out_key})"


class MutualInformationBonus(SharedNetworkTransform):
    """Adds InfoGAIL's mutual-information bonus λ · log Q(c | s, a) to ``("next", "reward")``
    (Li et al. 2017, Sec. 4: the policy maximises the variational bound E[log Q(c | s, a)] on the
    mutual information between its code and its behaviour). TorchRL has no such transform.

    Like :class:`DiscriminatorReward` it holds a reference to the posterior that
    :class:`~ilrl.objectives.InfoGAILPosteriorLoss` trains, evaluated under ``torch.no_grad``, and
    works as an env transform (put it after the ``DiscriminatorReward``: it adds to the reward that
    one wrote) or on a batch (``bonus(batch)`` after ``reward(batch)`` rewrites a collected batch
    with the updated networks). Sign: the bonus is ≤ 0 for categorical codes and rises to 0 as Q
    becomes sure of the code the transition was generated with, so the policy is paid for
    behaving distinguishably per code.

    With ``centered=True`` (categorical codes, uniform prior) the bonus is λ (log Q(c | s, a) + log K)
    = λ (log Q − log p(c)), the variational bound's per-step term with the prior's entropy: 0 while
    Q knows nothing. Why: an always-negative bonus pays a policy for ending its episodes early
    wherever episodes can *terminate* (a car hitting the barrier), the termination bias of negative
    per-step rewards; on fixed-length episodes the shift changes nothing.

    Args:
        posterior: the TensorDictModule of :func:`ilrl.modules.make_posterior`.
        coef: λ, the bonus weight (InfoGAIL's λ₁).
        centered: add log K (see above); categorical codes only.
        latent_key: where the transition's code is (the step's input).
        out_key: the reward the bonus is added to (under ``"next"``).

    Example:
        >>> import torch
        >>> from torchrl.envs import TransformedEnv
        >>> from ilrl.envs import DoorsEnv
        >>> from ilrl.envs.transforms import LatentCodeTransform
        >>> from ilrl.modules import make_posterior
        >>> q = make_posterior(225, DoorsEnv(1).action_spec_unbatched, latent_dim=3)
        >>> env = TransformedEnv(DoorsEnv(2), LatentCodeTransform(3, seed=0))
        >>> env.append_transform(MutualInformationBonus(q, coef=0.1))  # doctest: +ELLIPSIS
        TransformedEnv(...)
        >>> bool((env.rollout(4)["next", "reward"] < 1.5).all())
        True
    """

    def __init__(self, posterior: TensorDictModuleBase, coef: float = 1.0, *, centered: bool = False,
                 latent_key: NestedKey = keys.LATENT_CODE, out_key: NestedKey = NEXT_REWARD):
        if coef < 0:
            raise ValueError(f"coef must be >= 0, got {coef}")
        if centered and getattr(posterior, "latent_kind", None) != "categorical":
            raise ValueError("centered=True needs a categorical posterior (a uniform prior over K codes)")
        self.centered = centered
        self._reward_leaf = _strip_next(out_key)
        super().__init__(in_keys=[*posterior.in_keys, latent_key], out_keys=[self._reward_leaf])
        self.share(posterior)  # a reference, not a submodule (see DiscriminatorReward)
        self.coef = float(coef)
        self.latent_key = latent_key
        self.out_key = keys.as_tuple(out_key)

    @property
    def posterior(self) -> TensorDictModuleBase:
        return self.shared_network

    def bonus(self, get: Callable[[NestedKey], torch.Tensor], batch_size: torch.Size) -> torch.Tensor:
        """λ log Q(c | s, a) [..., 1] from the transition entries ``get(key)`` returns."""
        inputs = TensorDict({key: get(key) for key in self.posterior.in_keys}, batch_size=batch_size)
        with torch.no_grad():
            output = module_output(self.posterior, inputs)
            code = get(self.latent_key).to(output.dtype)
            log_q = posterior_log_prob(output, code, self.posterior.latent_kind)
            if self.centered:
                log_q = log_q + math.log(code.shape[-1])
            return self.coef * log_q.unsqueeze(-1)

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        reward = tensordict.get(self.out_key)
        tensordict.set(self.out_key, reward + self.bonus(tensordict.get, tensordict.batch_size).to(reward.dtype))
        return tensordict

    def _step(self, tensordict: TensorDictBase, next_tensordict: TensorDictBase) -> TensorDictBase:
        reward = next_tensordict.get(self._reward_leaf)
        bonus = self.bonus(_transition_getter(tensordict, next_tensordict), next_tensordict.batch_size)
        next_tensordict.set(self._reward_leaf, reward + bonus.to(reward.dtype))
        return next_tensordict

    def _call(self, next_tensordict: TensorDictBase) -> TensorDictBase:
        return next_tensordict  # the bonus needs (s, a, c): written in _step

    def __repr__(self) -> str:
        return f"{type(self).__name__}(coef={self.coef})"
