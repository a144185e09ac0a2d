"""Off-policy adversarial imitation, DAC-style (Kostrikov et al. 2019), on SAC or TD3: the wiring
``recipes/dac/dac_sac.py`` and ``recipes/dac/dac_td3.py`` share.

* The agent's replay buffer carries :class:`~ilrl.rewards.DiscriminatorReward` as its sample-time
  transform: every actor-critic batch is rewarded by the discriminator as it is at that update,
  never by a stored (stale) reward.
* The discriminator trains on expert versus replay samples (``discriminator_loss``: any
  :class:`~ilrl.objectives.DiscriminatorLoss` loss, gradient penalty included), one step every
  ``discriminator_optim.every`` actor-critic updates.
* Absorbing states after termination (``absorbing``), on the expert data and the agent's alike.
* ``method``: ``gail`` (a classifier D(s, a), the reward ``reward.form`` of its logit) or ``airl``
  (:class:`~ilrl.objectives.AIRLLoss`, off-policy AIRL: the discriminator's logit f - log π is
  computed with the *current* policy's log π(a | s) on both expert and replay samples, while the
  sample-time reward is ``reward.form`` of f(s, a, s') or g(s, a) (``airl.reward``), which need no
  log π: the log π stored in a replay buffer is the behaviour policy's, stale by many updates).
  AIRL needs a stochastic actor, so ``method=airl`` runs on SAC only.
* ``expert_mix``: the fraction of each actor-critic batch replaced by expert transitions
  (:class:`MixedBatches`), rewarded by the same sample-time transform.
* ``bc_warm_start``: behavioural cloning of the actor on the demonstrations before collection
  (:func:`bc_warm_start`), skipped when the run resumes from a checkpoint.

TorchRL has the pieces (replay buffers, SACLoss, TD3Loss, collectors); what it lacks is the
discriminator reward at sample time, absorbing states and the expert-mixed batches.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import torch
from tensordict import NestedKey, TensorDict, TensorDictBase
from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

from ilrl.data import keys
from ilrl.data.rows import gather_rows
from ilrl.rl.offpolicy import stored_sample

GENERATORS = ("sac", "td3")
METHODS = ("gail", "airl")
AIRL_REWARDS = ("f", "g")
# What an actor-critic update reads from a transition; a mixed batch keeps every entry both parts hold.
REQUIRED_KEYS = (keys.OBSERVATION, keys.ACTION, (keys.NEXT, keys.OBSERVATION), (keys.NEXT, keys.REWARD),
                 (keys.NEXT, keys.DONE), (keys.NEXT, keys.TERMINATED))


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


def mix_transitions(agent: TensorDictBase | None, expert: TensorDictBase) -> TensorDictBase:
    """``agent`` rows then ``expert`` rows in one batch, on the entries both hold (the expert's
    episode ids or the collector's log-probabilities are dropped); raises if an entry an
    actor-critic update reads is missing from either."""
    if agent is None:
        return expert
    common = set(agent.keys(True, True)) & set(expert.keys(True, True))
    missing = [key for key in REQUIRED_KEYS if key not in common]
    if missing:
        raise KeyError(f"agent and expert transitions must both hold {missing} to be mixed")
    ordered = [key for key in agent.keys(True, True) if key in common]
    return torch.cat([agent.select(*ordered), expert.select(*ordered)])


class MixedBatches:
    """Actor-critic batches of ``batch_size`` rows: ``batch_size - n`` sampled from the agent's
    replay buffer (rewarded by its sample-time transform) and ``n = round(expert_mix *
    batch_size)`` sampled from ``expert`` (a buffer of the expert's transitions, absorbing ones
    included when the run uses absorbing states), both rewarded by ``reward`` (the agent buffer's
    sample-time transform). With ``expert_mix = 0`` it is what the agent buffer's own
    ``sample()`` returns.

    Example:
        >>> from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
        >>> def transitions(n, value):
        ...     return TensorDict({"observation": torch.full((n, 2), value), "action": torch.zeros(n, 1),
        ...         "next": {"observation": torch.zeros(n, 2), "reward": torch.zeros(n, 1),
        ...                  "done": torch.zeros(n, 1, dtype=torch.bool),
        ...                  "terminated": torch.zeros(n, 1, dtype=torch.bool)}}, [n])
        >>> agent, expert = (TensorDictReplayBuffer(storage=LazyTensorStorage(10), batch_size=8) for _ in "ae")
        >>> _ = agent.extend(transitions(10, 0.0)); _ = expert.extend(transitions(10, 1.0))
        >>> batch = MixedBatches(agent, expert, lambda td: td, batch_size=8, expert_mix=0.25).sample()
        >>> batch.shape, int(batch["observation"][:, 0].sum())
        (torch.Size([8]), 2)
    """

    def __init__(self, buffer: TensorDictReplayBuffer, expert: TensorDictReplayBuffer,
                 reward: Callable[[TensorDictBase], TensorDictBase], *, batch_size: int, expert_mix: float):
        if not 0.0 <= expert_mix <= 1.0:
            raise ValueError(f"expert_mix must be in [0, 1], got {expert_mix}")
        self.buffer, self.expert, self.reward = buffer, expert, reward
        self.batch_size = int(batch_size)
        self.n_expert = round(expert_mix * self.batch_size)

    def sample(self) -> TensorDictBase:
        # The rows buffer.sample() would draw (stored_sample), rewarded by the same transform, so the
        # agent and expert parts take one path; both see the discriminator as it is now.
        n_agent = self.batch_size - self.n_expert
        agent = self.reward(stored_sample(self.buffer, n_agent)) if n_agent > 0 else None
        if self.n_expert == 0:
            return agent
        return mix_transitions(agent, self.reward(stored_sample(self.expert, self.n_expert)))


def discriminator_batch(expert: TensorDictReplayBuffer, agent: TensorDictReplayBuffer,
                        row_keys: Sequence[NestedKey] | None = None) -> TensorDictBase:
    """A discriminator step's input: ``{"expert": ..., "policy": ...}``, a batch from each buffer
    drawn by :func:`~ilrl.rl.offpolicy.stored_sample` (no sample-time reward: the discriminator
    never reads one), holding only ``row_keys`` of each row when given (the discriminator's in_keys:
    the other fields would be random reads of a large buffer for nothing, BENCHMARKS.md, DAC)."""
    return TensorDict({"expert": stored_sample(expert, keys=row_keys), "policy": stored_sample(agent, keys=row_keys)},
                      [])


def bc_warm_start(actor, demonstrations: TensorDictBase, env, *, updates: int, lr: float,
                  batch_size: int = 256) -> dict[str, float]:
    """Behavioural cloning of ``actor`` on ``demonstrations`` (transitions as the actor sees them:
    normalised, with the absorbing indicator where the run uses one), ``updates`` Adam steps on
    uniform minibatches: maximum likelihood (:class:`~ilrl.objectives.BCLoss`, with the env's
    action bounds for a tanh-Gaussian) for a stochastic actor, mean squared error on the action for
    a deterministic (TD3) one. Returns the last step's statistics."""
    from ilrl.builders import build_bc_loss
    from ilrl.objectives.training import adam, optimizer_step

    stochastic = hasattr(actor, "distribution_name")
    bc = build_bc_loss({}, actor, env) if stochastic else None
    optimizer = adam(actor.parameters(), lr=lr)
    n = demonstrations.shape[0]
    stats: dict[str, float] = {}
    for step in range(updates):
        batch = gather_rows(demonstrations, torch.randint(n, (min(batch_size, n),)))
        if stochastic:
            losses = bc(batch)
        else:
            predicted = actor(batch.select(*actor.in_keys).clone(False))[keys.ACTION]
            losses = TensorDict({"loss_bc": (predicted - batch[keys.ACTION]).pow(2).mean()}, [])
        stats = optimizer_step(losses, optimizer, step=step)
    return stats


def train_dac(cfg, run, generator: str = "sac") -> dict:
    """Wire and run DAC from a ``recipes/dac/config.yaml`` config with ``generator`` ``"sac"``
    (``policy``, ``critic``, ``sac``) or ``"td3"`` (``policy``, ``critic``, ``td3``,
    ``exploration_noise``), and the shared keys (``method``, ``discriminator*``, ``airl``,
    ``reward``, ``absorbing``, ``normalize``, ``expert_mix``, ``bc_warm_start``, ``collector``, the
    off-policy budget); returns the final metrics (written to ``metrics.json`` by ``run.finish``).

    Exact resume: the collector is built with ``seed=cfg.seed`` and the loop given it, and every
    evaluation reseeds the eval env, so a killed run resumed from its last checkpoint ends where an
    uninterrupted one does (:func:`ilrl.rl.offpolicy.off_policy_loop`)."""
    from tensordict.nn import TensorDictSequential
    from torchrl.modules import AdditiveGaussianModule

    from ilrl.builders import (
        build_actor,
        build_airl_loss,
        build_collector,
        build_demonstrations,
        build_deterministic_actor,
        build_discriminator,
        build_env,
        build_normalizer,
        build_state_action_value,
        register_env_state,
    )
    from ilrl.envs.transforms import NEXT_ABSORBING, AbsorbingStateTransform
    from ilrl.evaluation import evaluate
    from ilrl.experts import reference_returns
    from ilrl.objectives import DiscriminatorLoss
    from ilrl.objectives.training import adam, optimizer_step
    from ilrl.rewards import DiscriminatorReward
    from ilrl.rl.adversarial import policy_log_prob
    from ilrl.rl.offpolicy import off_policy_loop
    from ilrl.rl.sac import SACUpdater, TD3Updater

    check_dac_config(cfg, generator)
    method = cfg.get("method", "gail")
    demos = build_demonstrations(cfg.env, cfg.demos)
    normalizer = build_normalizer(demos, cfg.normalize)
    indicator = float(cfg.get("absorbing_indicator", 1.0))
    absorbing = AbsorbingStateTransform(indicator=indicator) if cfg.absorbing else None

    def make(num_envs, seed):
        env = build_env(cfg.env, num_envs=num_envs, seed=seed, normalizer=normalizer,
                        max_episode_steps=cfg.max_episode_steps)
        if absorbing is not None:
            env.append_transform(AbsorbingStateTransform(indicator=indicator))
        return env

    eval_seed = cfg.seed + 1000
    env, eval_env = make(cfg.num_envs, cfg.seed), make(cfg.eval_num_envs, eval_seed)
    observed = normalizer.apply_to(demos[:]) if normalizer is not None else demos[:]
    if absorbing is not None:
        observed = absorbing.add_indicator(observed)  # the demonstrations as the actor sees them
    expert = absorbing.absorb(observed) if absorbing is not None else observed
    expert_buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(expert.shape[0]),
                                           batch_size=cfg.discriminator_optim.batch_size)
    expert_buffer.extend(expert)

    if method == "airl":
        disc_loss = build_airl_loss(cfg.airl, cfg.discriminator_loss, env, gamma=cfg.sac.gamma)
        # The sample-time reward reads f(s, a, s') or g(s, a), never the logit f - log π: the replay
        # buffer's log π is the behaviour policy's. Its parameters are the loss's g and h.
        discriminator = disc_loss.reward_module(cfg.airl.get("reward", "f"))
    else:
        discriminator = build_discriminator(cfg.discriminator, env)
        disc_loss = DiscriminatorLoss(discriminator, **cfg.discriminator_loss)
    disc_optimizer = adam(discriminator.parameters(), lr=cfg.discriminator_optim.lr)
    # Rewards at sample time, from the discriminator as it is now (DAC): the stored ones are ignored.
    reward = DiscriminatorReward(discriminator, reward=cfg.reward.form, clip=cfg.reward.clip)
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size,
                                    transform=reward)
    if generator == "sac":
        actor = build_actor(cfg.policy, env)
    else:
        actor = build_deterministic_actor({k: v for k, v in cfg.policy.items() if k != "distribution"}, env)
    qvalue = build_state_action_value(cfg.critic, env, absorbing=absorbing is not None)
    warm = cfg.get("bc_warm_start") or {}
    if warm.get("updates", 0) and not run.will_resume():  # before the updater: TD3's target actor copies it
        bc_warm_start(actor, observed, env, updates=int(warm["updates"]), lr=float(warm.get("lr", 1e-3)),
                      batch_size=int(warm.get("batch_size", 256)))
    if generator == "sac":
        # No entropy bonus in the absorbing state (ilrl.envs.transforms): absorbing_entropy=true is plain SAC.
        no_entropy_key = NEXT_ABSORBING if absorbing is not None and not cfg.get("absorbing_entropy", False) else None
        updater = SACUpdater.from_config(actor, qvalue, cfg.sac, action_spec=env.action_spec_unbatched,
                                         no_entropy_key=no_entropy_key)
        behaviour = actor
    else:
        updater = TD3Updater.from_config(actor, qvalue, cfg.td3, action_spec=env.action_spec_unbatched)
        noise = AdditiveGaussianModule(env.action_spec_unbatched, sigma_init=cfg.exploration_noise,
                                       sigma_end=cfg.exploration_noise, annealing_num_steps=1)
        behaviour = TensorDictSequential(actor, noise)
    # dac_sac's checkpoint names (``sac`` for its updater) are kept, so older DAC-SAC runs resume.
    run.register(actor=actor, **{generator: updater}, discriminator=discriminator, disc_optimizer=disc_optimizer,
                 buffer=buffer, **register_env_state(env, normalizer))
    batches = MixedBatches(buffer, expert_buffer, reward, batch_size=cfg.batch_size,
                           expert_mix=float(cfg.get("expert_mix", 0.0)))

    def discriminator_pair() -> TensorDictBase:
        # GAIL's D reads its in_keys alone; AIRL's pair also feeds the policy's log π below.
        pair = discriminator_batch(expert_buffer, buffer, None if method == "airl" else discriminator.in_keys)
        if method == "airl":  # the current policy's log π(a|s) of the stored actions, on both groups
            for group in (keys.EXPERT, keys.POLICY):
                pair[group, keys.SAMPLE_LOG_PROB] = policy_log_prob(actor, pair[group])
        return pair

    def update() -> dict:
        stats = {}
        if run.counters["updates"] % cfg.discriminator_optim.every == 0:
            stats = optimizer_step(disc_loss(discriminator_pair()), disc_optimizer)
        return {**updater.update(batches.sample()), **stats}

    collector = build_collector(env, behaviour, frames_per_batch=cfg.frames_per_batch, total_frames=-1,
                                init_random_frames=cfg.init_random_frames, options=cfg.get("collector"),
                                seed=cfg.seed)

    def evaluation(**reference) -> dict:  # the same start states every time (the eval env's seed)
        return evaluate(actor, eval_env, cfg.eval_episodes, seed=eval_seed, **reference)

    off_policy_loop(run, collector=collector, buffer=buffer, update=update, evaluation=evaluation,
                    total_frames=cfg.total_frames, frames_per_batch=cfg.frames_per_batch,
                    init_random_frames=cfg.init_random_frames, utd_ratio=cfg.utd_ratio, eval_every=cfg.eval_every,
                    preprocess=absorbing.absorb if absorbing is not None else None, seed=cfg.seed)
    if method == "airl":  # the recovered rewards, as recipes/airl/airl_ppo.py saves them
        torch.save({"g": disc_loss.reward_module("g").state_dict(), "f": disc_loss.reward_module("f").state_dict()},
                   run.dir / "airl_reward.pt")
    metrics = evaluation(**({} if cfg.demos.path else reference_returns(cfg.env)))
    return run.finish(metrics, n_demo_transitions=len(demos))
