"""Parts of off-policy adversarial imitation, DAC-style (Kostrikov et al. 2019, "Discriminator-Actor-
Critic: Addressing Sample Inefficiency and Reward Bias in Adversarial Imitation Learning"), on SAC or
TD3, which ``recipes/dac/dac_sac.py`` and ``recipes/dac/dac_td3.py`` compose in their loops:

* :func:`build_dac_env`: an env whose observations carry the absorbing indicator
  (:class:`~ilrl.envs.transforms.AbsorbingStateTransform`), so the absorbing state after a
  termination (never a truncation) is a state the discriminator and the critic can tell apart.
* :func:`expert_transitions`: the demonstrations as the actor sees them (normalised, indicator
  added) and as the discriminator and the critic see them (absorbing transitions added).
* :func:`discriminator_batch`: a discriminator step's expert and replay samples, drawn without the
  reward transform; with ``policy`` (off-policy AIRL, :class:`~ilrl.objectives.AIRLLoss`) each
  group also carries the *current* policy's log π(a | s): the log π stored in a replay buffer is
  the behaviour policy's, stale by many updates.
* :func:`bc_warm_start`: behavioural cloning of a stochastic (SAC) or deterministic (TD3) actor
  on the demonstrations before collection.

The actor-critic batches (agent rows and a fraction of expert rows, both rewarded by the
discriminator as it is at that update) are :class:`~ilrl.data.replay.MixedBatchSampler`'s.
TorchRL has the rest (replay buffers, SACLoss, TD3Loss, collectors).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import torch
from tensordict import NestedKey, TensorDict, TensorDictBase
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
from torchrl.envs import EnvBase

from ilrl.data import keys
from ilrl.data.replay import NEXT_REWARD, TRANSITION_KEYS, stored_sample
from ilrl.data.rows import gather_rows

GENERATORS = ("sac", "td3")
METHODS = ("gail", "airl")
AIRL_REWARDS = ("f", "g")


def check_dac_config(cfg: Mapping, generator: str) -> None:
    """Clear errors for option combinations the DAC wiring cannot run."""
    if generator not in GENERATORS:
        raise ValueError(f"generator must be one of {GENERATORS}, got {generator!r}")
    method = cfg.get("method", "gail")
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if method == "airl" and generator != "sac":
        raise ValueError(
            f"method=airl needs the current policy's log π(a|s) for the AIRL logit f - log π, and "
            f"generator={generator} has a deterministic actor (no log π): run method=airl with "
            f"generator=sac (recipes/dac/dac_sac.py), or method=gail with {generator}")
    if method == "airl" and cfg.airl.get("reward", "f") not in AIRL_REWARDS:
        raise ValueError(f"airl.reward must be one of {AIRL_REWARDS}, got {cfg.airl.reward!r}")
    mix = float(cfg.get("expert_mix", 0.0))
    if not 0.0 <= mix <= 1.0:
        raise ValueError(f"expert_mix must be in [0, 1], got {mix}")


def build_dac_env(env_id: str, *, num_envs: int, seed: int, normalizer=None, max_episode_steps: int | None = None,
                  absorbing_indicator: float | None = None, **kwargs) -> EnvBase:
    """:func:`~ilrl.builders.build_env` (``normalizer`` applied to its observations; ``kwargs``
    such as ``from_pixels`` passed on), followed by an
    :class:`~ilrl.envs.transforms.AbsorbingStateTransform` with ``absorbing_indicator`` when that is
    not ``None``: each observation then ends with a 0 indicator feature, and the absorbing state
    (:meth:`~ilrl.envs.transforms.AbsorbingStateTransform.absorb`) is zeros with the indicator there.

    Example:
        >>> env = build_dac_env("gym:InvertedPendulum-v5", num_envs=1, seed=0, absorbing_indicator=10.0)
        >>> env.reset()["observation"].shape
        torch.Size([1, 5])
    """
    from ilrl.builders import build_env
    from ilrl.envs.transforms import AbsorbingStateTransform

    env = build_env(env_id, num_envs=num_envs, seed=seed, normalizer=normalizer, max_episode_steps=max_episode_steps,
                    **kwargs)
    if absorbing_indicator is not None:
        env.append_transform(AbsorbingStateTransform(indicator=absorbing_indicator))
    return env


def expert_transitions(demonstrations, *, normalizer=None, absorbing=None) -> tuple[TensorDictBase, TensorDictBase]:
    """``(observed, expert)`` from ``demonstrations`` (a replay buffer or a TensorDict of [N]
    transitions): ``observed`` are the transitions as the actor sees them (``normalizer`` applied,
    the absorbing indicator added with an ``absorbing``
    :class:`~ilrl.envs.transforms.AbsorbingStateTransform`), what a BC warm start clones;
    ``expert`` are those the discriminator and the critic see: with ``absorbing``, ``observed``
    plus one absorbing self-loop after each termination, and ``("next", "absorbing")``
    (:meth:`~ilrl.envs.transforms.AbsorbingStateTransform.absorb`); else ``observed`` itself.

    Example:
        >>> from ilrl.envs.transforms import AbsorbingStateTransform
        >>> demos = TensorDict({"observation": torch.zeros(3, 2), "action": torch.zeros(3, 1),
        ...     "next": {"observation": torch.ones(3, 2), "reward": torch.zeros(3, 1),
        ...              "done": torch.tensor([[False], [False], [True]]),
        ...              "terminated": torch.tensor([[False], [False], [True]])}}, [3])
        >>> observed, expert = expert_transitions(demos, absorbing=AbsorbingStateTransform(indicator=10.0))
        >>> observed["observation"].shape, expert.shape
        (torch.Size([3, 3]), torch.Size([4]))
    """
    data = demonstrations[:] if isinstance(demonstrations, TensorDictReplayBuffer) else demonstrations
    if not isinstance(data, TensorDictBase) or data.batch_dims != 1:
        raise TypeError(f"demonstrations must be a replay buffer or a TensorDict of [N] transitions, got "
                        f"{type(demonstrations).__name__}" + (f" of shape {list(data.shape)}"
                                                              if isinstance(data, TensorDictBase) else ""))
    # The reward is the discriminator's (written at sample time): the stored one is never read.
    missing = [key for key in TRANSITION_KEYS if key != NEXT_REWARD and key not in data.keys(True, True)]
    if missing:
        raise KeyError(f"demonstrations lack {missing}: DAC needs whole transitions")
    observed = normalizer.apply_to(data) if normalizer is not None else data
    if absorbing is None:
        return observed, observed
    observed = absorbing.add_indicator(observed)
    return observed, absorbing.absorb(observed)


def discriminator_batch(expert: TensorDictReplayBuffer, agent: TensorDictReplayBuffer,
                        row_keys: Sequence[NestedKey] | None = None, *, policy=None) -> TensorDictBase:
    """A discriminator step's input: ``{"expert": ..., "policy": ...}``, a batch from each buffer
    drawn by :func:`~ilrl.data.replay.stored_sample` (no sample-time reward: the discriminator
    never reads one), holding only ``row_keys`` of each row when given (the discriminator's in_keys:
    the other fields would be random reads of a large buffer for nothing, BENCHMARKS.md, DAC).
    ``policy`` (a stochastic actor, off-policy AIRL): each group also gets the actor's current
    log π(a | s) of its stored actions under ``"action_log_prob"``
    (:func:`~ilrl.imitation.adversarial.policy_log_prob`), which :class:`~ilrl.objectives.AIRLLoss` reads.

    Example:
        >>> buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(8), batch_size=4)
        >>> _ = buffer.extend(TensorDict({"observation": torch.zeros(8, 2), "action": torch.zeros(8, 1)}, [8]))
        >>> pair = discriminator_batch(buffer, buffer, ["observation"])
        >>> pair["expert"].shape, list(pair["policy"].keys())
        (torch.Size([4]), ['observation'])
    """
    if policy is not None and row_keys is not None:
        missing = [key for key in (*policy.in_keys, keys.ACTION) if key not in row_keys]
        if missing:
            raise ValueError(f"row_keys must hold what the policy's log π reads: {missing} are missing")
    pair = TensorDict({"expert": stored_sample(expert, keys=row_keys), "policy": stored_sample(agent, keys=row_keys)},
                      [])
    if policy is not None:
        from ilrl.imitation.adversarial import policy_log_prob

        for group in (keys.EXPERT, keys.POLICY):
            pair[group, keys.SAMPLE_LOG_PROB] = policy_log_prob(policy, pair[group])
    return pair


def bc_warm_start(actor, demonstrations: TensorDictBase, env, *, updates: int, lr: float,
                  batch_size: int = 256) -> dict[str, float]:
    """Behavioural cloning of ``actor`` on ``demonstrations`` (a TensorDict of [N] transitions as the
    actor sees them: normalised, with the absorbing indicator where the run uses one, e.g.
    :func:`expert_transitions`' ``observed``), ``updates`` Adam steps on ``min(batch_size, N)``
    uniformly drawn rows. A stochastic actor (``make_actor``'s, with a ``distribution_name``) is
    trained by :func:`~ilrl.objectives.bc.pretrain_bc` (maximum likelihood, the env's action
    bounds for a tanh-Gaussian); a deterministic (TD3) one by the mean squared error on the action.
    Returns the last step's statistics.

    Example:
        >>> from torchrl.data import Bounded
        >>> from ilrl.modules import make_deterministic_actor
        >>> actor = make_deterministic_actor(3, Bounded(-1.0, 1.0, shape=(1,)), hidden_sizes=[16])
        >>> demos = TensorDict({"observation": torch.randn(32, 3), "action": torch.full((32, 1), 0.5)}, [32])
        >>> stats = bc_warm_start(actor, demos, None, updates=200, lr=1e-2, batch_size=16)
        >>> stats["loss_bc"] < 0.01
        True
    """
    if not isinstance(demonstrations, TensorDictBase) or demonstrations.batch_dims != 1 or not demonstrations.numel():
        raise TypeError("demonstrations must be a non-empty TensorDict of [N] transitions")
    if updates < 0 or batch_size <= 0:
        raise ValueError(f"updates must be >= 0 and batch_size > 0, got updates={updates}, batch_size={batch_size}")
    from ilrl.objectives.training import adam, optimizer_step

    n = demonstrations.shape[0]
    if hasattr(actor, "distribution_name"):
        from ilrl.builders import action_bounds
        from ilrl.objectives.bc import pretrain_bc

        rows = TensorDictReplayBuffer(storage=LazyTensorStorage(n))
        rows.extend(demonstrations)
        # Its uniform draws are the same torch.randint(n, (batch,)) as the deterministic branch's.
        return pretrain_bc(actor, rows, updates=updates, lr=lr, batch_size=min(batch_size, n),
                           **action_bounds(actor, env))
    optimizer = adam(actor.parameters(), lr=lr)
    stats: dict[str, float] = {}
    for step in range(updates):
        batch = gather_rows(demonstrations, torch.randint(n, (min(batch_size, n),)))
        predicted = actor(batch.select(*actor.in_keys).clone(False))[keys.ACTION]
        stats = optimizer_step(TensorDict({"loss_bc": (predicted - batch[keys.ACTION]).pow(2).mean()}, []),
                               optimizer, step=step)
    return stats
