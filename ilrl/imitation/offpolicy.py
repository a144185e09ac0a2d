"""What an off-policy imitation recipe starts from (DAC on SAC or TD3, SQIL on SAC, PWIL on SAC):
:class:`OffPolicySetup` loads the demonstrations, fits the one observation normalizer on them,
builds the training and evaluation envs (normalised, with the absorbing indicator when absorbing
states are on) and the expert transitions as the actor, the critic and the discriminator see
them. The recipes write their loops on it; the on-policy counterpart is
:class:`~ilrl.imitation.ImitationSetup`.

The pieces in the order they are built (the order is part of the contract: a recipe's random
streams, hence its results, do not change when it moves onto this part):

1. the demonstrations (:func:`~ilrl.builders.build_demonstrations`, ``cfg.env`` and ``cfg.demos``);
2. the normalizer fitted on them (:func:`~ilrl.builders.build_normalizer`, ``cfg.normalize``);
3. the training env (``cfg.num_envs`` envs, seeded ``cfg.seed``) and the evaluation env
   (``cfg.eval_num_envs``, seeded ``cfg.seed + 1000`` so that every evaluation starts from the
   same states), both by :func:`~ilrl.imitation.dac.build_dac_env` with ``cfg.max_episode_steps``;
4. the expert transitions (:func:`~ilrl.imitation.dac.expert_transitions`) and a replay buffer
   holding them.
"""

from __future__ import annotations

from dataclasses import dataclass

from tensordict import TensorDictBase
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs import EnvBase

from ilrl.builders import build_demonstrations, build_normalizer
from ilrl.data import ObservationNormalizer
from ilrl.envs.transforms import NEXT_ABSORBING, AbsorbingStateTransform
from ilrl.evaluation import evaluate
from ilrl.experts import reference_returns
from ilrl.imitation.dac import build_dac_env, expert_transitions

EVAL_SEED_OFFSET = 1000


@dataclass
class OffPolicySetup:
    """The demonstrations, the normalizer, the envs and the expert buffer of an off-policy recipe.

    ``absorbing`` is the :class:`~ilrl.envs.transforms.AbsorbingStateTransform` when the run uses
    absorbing states (Kostrikov et al. 2019, "Discriminator-Actor-Critic"), else ``None``.
    ``observed`` holds the demonstrations as the actor sees them (normalised, indicator added: what
    a BC warm start clones); ``expert`` those the critic and the discriminator see (with an
    absorbing self-loop after each termination), also held by ``expert_buffer``.

    Example:
        >>> from omegaconf import OmegaConf
        >>> cfg = OmegaConf.create({"env": "gym:InvertedPendulum-v5", "seed": 0, "num_envs": 1,
        ...     "eval_num_envs": 1, "max_episode_steps": None, "absorbing": True, "absorbing_indicator": 10.0,
        ...     "normalize": True, "demos": {"path": None, "n_trajectories": 1}})
        >>> setup = OffPolicySetup.from_config(cfg, expert_batch_size=16)
        >>> setup.env.reset()["observation"].shape  # 4 features and the absorbing indicator
        torch.Size([1, 5])
        >>> setup.expert_buffer.sample().shape, setup.no_entropy_key()
        (torch.Size([16]), ('next', 'absorbing'))
    """

    demos: TensorDictReplayBuffer
    normalizer: ObservationNormalizer | None
    absorbing: AbsorbingStateTransform | None
    env: EnvBase
    eval_env: EnvBase
    observed: TensorDictBase
    expert: TensorDictBase
    expert_buffer: TensorDictReplayBuffer
    env_id: str
    eval_seed: int
    max_episode_steps: int | None = None
    zoo_demos: bool = True

    @classmethod
    def from_config(cls, cfg, *, expert_batch_size: int | None = None, absorbing: bool | None = None) -> OffPolicySetup:
        """Builds every piece from a recipe's config (the keys in the module docstring, and
        ``absorbing`` / ``absorbing_indicator`` where the recipe has them: absent means off).
        ``expert_batch_size`` is the expert buffer's ``sample()`` size (``None``: a size is given
        at each call, as :class:`~ilrl.data.replay.MixedBatchSampler` does). ``absorbing``, when
        given, replaces the config's ``absorbing`` (a recipe that uses them in one mode only)."""
        demos = build_demonstrations(cfg.env, cfg.demos)
        normalizer = build_normalizer(demos, cfg.normalize)
        use_absorbing = bool(cfg.get("absorbing", False) if absorbing is None else absorbing)
        indicator = cfg.absorbing_indicator if use_absorbing else None
        transform = AbsorbingStateTransform(indicator=indicator) if use_absorbing else None
        eval_seed = cfg.seed + EVAL_SEED_OFFSET
        max_steps = cfg.get("max_episode_steps")
        env = build_dac_env(cfg.env, num_envs=cfg.num_envs, seed=cfg.seed, normalizer=normalizer,
                            max_episode_steps=max_steps, absorbing_indicator=indicator)
        eval_env = build_dac_env(cfg.env, num_envs=cfg.eval_num_envs, seed=eval_seed, normalizer=normalizer,
                                 max_episode_steps=max_steps, absorbing_indicator=indicator)
        observed, expert = expert_transitions(demos, normalizer=normalizer, absorbing=transform)
        expert_buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(expert.shape[0]), batch_size=expert_batch_size)
        expert_buffer.extend(expert)
        return cls(demos, normalizer, transform, env, eval_env, observed, expert, expert_buffer, env_id=cfg.env,
                   eval_seed=eval_seed, max_episode_steps=max_steps, zoo_demos=not cfg.demos.get("path"))

    def store(self, transitions: TensorDictBase) -> TensorDictBase:
        """Collected ``[N]`` transitions as the replay buffer stores them: with absorbing states, an
        absorbing self-loop after each termination (never after a truncation)."""
        return self.absorbing.absorb(transitions) if self.absorbing is not None else transitions

    def no_entropy_key(self, absorbing_entropy: bool = False):
        """The key of SAC's ``no_entropy_key`` (:class:`~ilrl.rl.sac.SACUpdater`): with absorbing
        states and ``absorbing_entropy`` off, ``("next", "absorbing")``, so that no entropy bonus
        is paid in the absorbing state (it would pay the policy for terminating); else ``None``."""
        return NEXT_ABSORBING if self.absorbing is not None and not absorbing_entropy else None

    def evaluate(self, actor, episodes: int, *, normalized: bool = False) -> dict:
        """:func:`~ilrl.evaluation.evaluate` of ``actor`` on the evaluation env, from the same start
        states every call; ``normalized`` adds the zoo's expert and random returns (hence
        ``normalized_return``) when the demonstrations are the zoo's."""
        reference = reference_returns(self.env_id) if normalized and self.zoo_demos else {}
        return evaluate(actor, self.eval_env, episodes, seed=self.eval_seed, **reference)

    def video_env(self, **kwargs) -> EnvBase:
        """An evaluation env as :meth:`ilrl.run.Run.record_video` asks for one (``num_envs``,
        ``from_pixels`` in ``kwargs``): same seed, normalizer and absorbing indicator."""
        indicator = self.absorbing.indicator if self.absorbing is not None else None
        return build_dac_env(self.env_id, seed=self.eval_seed, normalizer=self.normalizer,
                             max_episode_steps=self.max_episode_steps, absorbing_indicator=indicator, **kwargs)
