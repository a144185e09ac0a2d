"""Evaluation: returns over episodes (on Doors, one episode per start column), expert-normalised
score and imitation gap. Every recipe's ``metrics.json`` is built from :func:`evaluate`'s dict."""

from __future__ import annotations

import functools

import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModuleBase
from torchrl.envs import Compose, EnvBase, TransformedEnv
from torchrl.envs.utils import ExplorationType, set_exploration_type

from ilrl.data import keys
from ilrl.envs.doors import HORIZON, SIZE, DoorsEnv


def base_env(env: EnvBase) -> EnvBase:
    while isinstance(env, TransformedEnv):
        env = env.base_env
    return env


def doors_eval_env(env: EnvBase) -> tuple[EnvBase, TensorDict]:
    """A 15-wide copy of a Doors env (same variant, same transforms) and the reset TensorDict
    that starts episode i in column i."""
    doors = base_env(env)
    if doors.batch_size[0] != SIZE:
        copy = DoorsEnv(batch_size=SIZE, multimodal=doors.multimodal, device=doors.device)
        env = TransformedEnv(copy, env.transform.clone()) if isinstance(env, TransformedEnv) else copy
    reset = TensorDict({keys.START_COLUMN: torch.arange(SIZE, device=doors.device)}, [SIZE])
    return env, reset


@torch.no_grad()
def episode_quotas(n_episodes: int, width: int) -> torch.Tensor:
    """Episodes each of ``width`` envs contributes to ``n_episodes``: ``n_episodes // width`` each,
    one more for the first ``n_episodes % width`` envs.

    Example:
        >>> episode_quotas(10, 4).tolist()
        [3, 3, 2, 2]
    """
    quota = torch.full((width,), n_episodes // width, dtype=torch.int64)
    quota[: n_episodes % width] += 1
    return quota


def rollout_returns(
    policy: TensorDictModuleBase,
    env: EnvBase,
    n_episodes: int,
    *,
    reset_tensordict: TensorDict | None = None,
    max_steps: int = 100_000,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Undiscounted returns and lengths of ``n_episodes`` episodes of a batched env, a fixed number
    from each env (:func:`episode_quotas`: env ``i`` gives its first ``quota[i]`` episodes), in env
    order, each env's episodes in the order they ended.

    Counting per env, rather than the first ``n_episodes`` to end across the batch, keeps short
    episodes from being over-represented: with 10 envs and 10 episodes every env gives exactly one
    episode (one per start state, e.g. Doors' start columns), however long each one lasts.

    Raises:
        RuntimeError: an env had not ended its episodes within ``max_steps`` steps.
    """
    if n_episodes < 1:
        raise ValueError(f"n_episodes must be at least 1, got {n_episodes}")
    if len(env.batch_size) > 1:
        raise ValueError(f"evaluation takes envs with at most one batch dimension, got {env.batch_size}")
    td = env.reset(reset_tensordict.clone() if reset_tensordict is not None else None)
    width = env.batch_size[0] if env.batch_size else 1
    quota = episode_quotas(n_episodes, width)
    running = torch.zeros(width)
    length = torch.zeros(width, dtype=torch.int64)
    returns: list[list[float]] = [[] for _ in range(width)]
    lengths: list[list[int]] = [[] for _ in range(width)]
    for _ in range(max_steps):
        td = policy(td)
        td, next_td = env.step_and_maybe_reset(td)
        running += td[keys.NEXT, keys.REWARD].reshape(width).cpu()
        length += 1
        done = td[keys.NEXT, keys.DONE].reshape(width).cpu()
        for i in done.nonzero().flatten().tolist():
            if len(returns[i]) < quota[i]:
                returns[i].append(running[i].item())
                lengths[i].append(length[i].item())
        running[done] = 0
        length[done] = 0
        if all(len(r) >= q for r, q in zip(returns, quota.tolist())):
            break
        td = next_td
    else:
        missing = {i: int(q) - len(r) for i, (r, q) in enumerate(zip(returns, quota.tolist())) if len(r) < q}
        raise RuntimeError(f"within {max_steps} steps, envs {sorted(missing)} had not ended their episodes "
                           f"({sum(missing.values())} of {n_episodes} episodes missing)")
    return (torch.tensor([r for env_returns in returns for r in env_returns]),
            torch.tensor([n for env_lengths in lengths for n in env_lengths]))


def evaluate(
    policy: TensorDictModuleBase,
    env: EnvBase,
    n_episodes: int | None = None,
    *,
    deterministic: bool = True,
    expert_return: float | None = None,
    random_return: float | None = None,
    reset_tensordict: TensorDict | None = None,
    seed: int | None = None,
) -> dict:
    """Mean and std of the undiscounted return of ``policy`` on ``env``.

    On a Doors env with ``n_episodes=None`` it runs one episode per start column (the evaluation of
    the blog "Hands-On Imitation Learning: From Behaviour Cloning to Multi-Modal Imitation
    Learning"), and fills in the scripted expert's and a uniform random policy's returns.
    Elsewhere ``n_episodes`` defaults to 10, taken as a fixed number per env of the batch
    (:func:`rollout_returns`), so short episodes count no more than long ones. With both reference returns known, the dict holds
    ``normalized_return`` = (return - random) / (expert - random) and ``imitation_gap`` =
    expert - return. The std is the population std (over the episodes run). ``seed`` reseeds
    the env first, so that every evaluation of a run starts from the same states (and a resumed
    run's evaluations are the uninterrupted run's).

    Example:
        >>> from ilrl.experts import DoorsExpert
        >>> metrics = evaluate(DoorsExpert(), DoorsEnv())
        >>> metrics["n_episodes"], round(metrics["return_std"], 2), metrics["normalized_return"]
        (15, 1.97, 1.0)
    """
    if isinstance(base_env(env), DoorsEnv) and n_episodes is None and reset_tensordict is None:
        env, reset_tensordict = doors_eval_env(env)
        n_episodes = SIZE
        reference = doors_reference_returns(base_env(env).multimodal)
        expert_return = reference["expert_return"] if expert_return is None else expert_return
        random_return = reference["random_return"] if random_return is None else random_return
    n_episodes = 10 if n_episodes is None else n_episodes
    if seed is not None:
        env.set_seed(seed)
    exploration = ExplorationType.DETERMINISTIC if deterministic else ExplorationType.RANDOM
    with set_exploration_type(exploration):
        returns, lengths = rollout_returns(policy, env, n_episodes, reset_tensordict=reset_tensordict)
    metrics = {
        "return_mean": returns.mean().item(),
        "return_std": returns.std(unbiased=False).item(),
        "n_episodes": len(returns),
        "episode_length_mean": lengths.float().mean().item(),
        "returns": returns.tolist(),
        "expert_return": expert_return,
        "random_return": random_return,
        "normalized_return": None,
        "imitation_gap": None,
    }
    if expert_return is not None:
        metrics["imitation_gap"] = expert_return - metrics["return_mean"]
        if random_return is not None:
            metrics["normalized_return"] = normalized_return(metrics["return_mean"], expert_return, random_return)
    return metrics


def normalized_return(value: float, expert_return: float, random_return: float) -> float:
    """(return - random) / (expert - random): 0 is random, 1 is expert (HumanCompatibleAI/imitation)."""
    if expert_return == random_return:
        raise ValueError("expert and random returns are equal: the normalised return is undefined")
    return (value - random_return) / (expert_return - random_return)


def ranking_auc(scores: torch.Tensor, positive: torch.Tensor) -> float | None:
    """ROC AUC of ``scores`` for the ``positive`` samples against the others: the probability that
    a random positive scores above a random negative (ties count ½); None if either group is
    empty. 0.5: no ranking; 1: every positive above every negative.

    Example:
        >>> ranking_auc(torch.tensor([0.9, 0.1, 0.4, 0.3]), torch.tensor([True, False, True, False]))
        1.0
    """
    scores, positive = scores.reshape(-1).double(), positive.reshape(-1).bool()
    n_pos, n_neg = int(positive.sum()), int((~positive).sum())
    if n_pos == 0 or n_neg == 0:
        return None
    # Mann-Whitney: the positives' rank sum, with tied scores given their mean rank.
    _, inverse, counts = scores.unique(return_inverse=True, return_counts=True)
    mean_rank = counts.cumsum(0).double() - (counts.double() - 1) / 2
    rank_sum = mean_rank[inverse][positive].sum()
    return float((rank_sum - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def dip_and_recovery(values, *, recovered: float) -> tuple[int, int | None]:
    """Where a learning curve is lowest and where it first climbs back: the index of the (first)
    minimum of ``values`` and of the first later value at or above ``recovered`` (None if none).
    For runs that start from a warm start, fall, and must relearn within their budget.

    Example:
        >>> dip_and_recovery([0.9, 0.2, 0.05, 0.5, 0.85, 0.9], recovered=0.8)
        (2, 4)
    """
    values = [float(v) for v in values]
    if not values:
        raise ValueError("dip_and_recovery needs at least one value")
    lowest = min(range(len(values)), key=values.__getitem__)
    later = [i for i in range(lowest + 1, len(values)) if values[i] >= recovered]
    return lowest, (later[0] if later else None)


class UniformRandomPolicy(TensorDictModuleBase):
    """Uniform random actions from an env's action spec (random_return baseline)."""

    in_keys: list = []
    out_keys = [keys.ACTION]

    def __init__(self, action_spec, generator: torch.Generator | None = None):
        super().__init__()
        self.action_spec = action_spec
        self.generator = generator

    def forward(self, tensordict):
        spec = self.action_spec
        if hasattr(spec.space, "n"):
            shape = tensordict.batch_size
            action = torch.randint(spec.space.n, shape, generator=self.generator, device=spec.device)
        else:
            low, high = spec.space.low, spec.space.high
            noise = torch.rand(tensordict.batch_size + spec.shape[-1:], generator=self.generator, device=spec.device)
            action = low + (high - low) * noise
        tensordict.set(keys.ACTION, action)
        return tensordict


@functools.cache
def doors_reference_returns(multimodal: bool = False, random_episodes_per_start: int = 20) -> dict:
    """The scripted expert's return over the 15 starts and a uniform random policy's mean return
    (``random_episodes_per_start`` episodes per start, fixed seed) on the Doors grid."""
    from ilrl.experts import DoorsExpert

    expert_env = DoorsEnv(batch_size=SIZE, multimodal=multimodal)
    start = TensorDict({keys.START_COLUMN: torch.arange(SIZE)}, [SIZE])
    door = "from_env" if multimodal else None
    expert, _ = rollout_returns(DoorsExpert(door=door), expert_env, SIZE, reset_tensordict=start)
    width = SIZE * random_episodes_per_start
    random_env = DoorsEnv(batch_size=width, multimodal=multimodal, seed=0)
    random_start = TensorDict({keys.START_COLUMN: torch.arange(width) % SIZE}, [width])
    policy = UniformRandomPolicy(random_env.action_spec, torch.Generator().manual_seed(0))
    random, _ = rollout_returns(policy, random_env, width, reset_tensordict=random_start)
    return {"expert_return": expert.mean().item(), "random_return": random.mean().item()}


@torch.no_grad()
def reward_correlation(reward_module: TensorDictModuleBase, transitions: TensorDict,
                       true_reward_key=(keys.NEXT, keys.REWARD), out_key: str = keys.LOGITS) -> float:
    """Pearson correlation between a learned reward (``reward_module`` writing ``out_key``, e.g.
    AIRL's g or f) and the true reward on the same transitions (reward recovery, AIRL Sec. 5).

    Example:
        >>> from tensordict.nn import TensorDictModule
        >>> td = TensorDict({"x": torch.arange(5.0).unsqueeze(-1), "next": {"reward": torch.arange(5.0).unsqueeze(-1)}}, [5])
        >>> round(reward_correlation(TensorDictModule(lambda x: -2 * x, ["x"], ["logits"]), td), 6)
        -1.0
    """
    learned = reward_module(transitions.select(*reward_module.in_keys).clone())[out_key].flatten().double()
    true = transitions[true_reward_key].flatten().double()
    learned, true = learned - learned.mean(), true - true.mean()
    denominator = (learned.norm() * true.norm()).item()
    if denominator == 0:
        return float("nan")
    return (learned @ true).item() / denominator


# -- mode recovery (multi-modal imitation: InfoGAIL) ---------------------------------------------


def mode_recovery(modes_per_code: list[torch.Tensor], n_modes: int, *, threshold: float = 0.9) -> dict:
    """Which mode each latent code's rollouts follow, from one tensor of mode samples per code
    (mode indices in [0, n_modes), -1 for none; a sample is an episode or a step, as the caller's
    mode function defines).

    Returns ``mode_share`` of shape ``[n_codes, n_modes]`` (the fraction of each code's samples in each mode),
    ``assignment`` (the code -> mode matching maximising the matched share, Hungarian algorithm;
    each mode used once), ``mode_accuracy`` (the fraction of all samples in their code's assigned
    mode), and ``modes_recovered``: the number of codes whose assigned mode holds at least
    ``threshold`` of their samples (≥ 90% by default), so distinct modes by construction.

    Example:
        >>> out = mode_recovery([torch.tensor([0, 0, 0, 1]), torch.tensor([2, 2, 2, 2]), torch.tensor([2, 2, -1, 0])], 3)
        >>> out["assignment"], out["modes_recovered"], round(out["mode_accuracy"], 3)
        ([0, 2, 1], 1, 0.583)
    """
    from scipy.optimize import linear_sum_assignment

    share = torch.zeros(len(modes_per_code), n_modes, dtype=torch.float64)
    sizes = []
    for code, modes in enumerate(modes_per_code):
        modes = torch.as_tensor(modes).flatten()
        sizes.append(modes.numel())
        valid = modes[(modes >= 0) & (modes < n_modes)]
        share[code] = torch.bincount(valid, minlength=n_modes).double() / max(modes.numel(), 1)
    codes, matched = linear_sum_assignment(-share.numpy())
    assignment = [-1] * len(modes_per_code)
    for code, mode in zip(codes.tolist(), matched.tolist()):
        assignment[code] = mode
    matched_share = [share[c, m].item() if m >= 0 else 0.0 for c, m in enumerate(assignment)]
    total = sum(sizes)
    return {
        "mode_share": share.tolist(),
        "assignment": assignment,
        "mode_accuracy": sum(s * n for s, n in zip(matched_share, sizes)) / max(total, 1),
        "modes_recovered": sum(s >= threshold for s in matched_share),
    }


def first_episode_mask(rollout: TensorDict) -> torch.Tensor:
    """[B, T] True on the steps of each env's first episode of a rollout (one that auto-resets)."""
    done = rollout[keys.NEXT, keys.DONE].reshape(*rollout.batch_size).long()
    return (done.cumsum(-1) - done) == 0


def doors_door_modes(rollout: TensorDict, mask: torch.Tensor) -> torch.Tensor:
    """The door (0, 1, 2 for columns 4, 9, 14) each env's first episode passes, -1 if none: the
    column at its first visit of the wall row."""
    from ilrl.envs.doors import DOOR_COLUMNS, WALL_ROW

    position = rollout[keys.NEXT, keys.POSITION]  # [B, T, 2]
    on_wall = (position[..., 0] == WALL_ROW) & mask
    first = on_wall.float().argmax(-1)
    column = position[torch.arange(position.shape[0]), first, 1]
    door = torch.full_like(column, -1)
    for index, door_column in enumerate(DOOR_COLUMNS):
        door[column == door_column] = index
    return torch.where(on_wall.any(-1), door, torch.full_like(door, -1))


def _latent_transform(env: EnvBase):
    """The env's LatentCodeTransform, or None."""
    from ilrl.envs.transforms import LatentCodeTransform

    transform = env.transform if isinstance(env, TransformedEnv) else None
    transforms = list(transform) if isinstance(transform, Compose) else [transform]
    found = [t for t in transforms if isinstance(t, LatentCodeTransform)]
    if len(found) > 1 or (found and found[0].kind != "categorical"):
        raise ValueError("mode evaluation needs at most one LatentCodeTransform, a categorical one")
    return found[0] if found else None


@torch.no_grad()
def evaluate_modes(
    policy: TensorDictModuleBase,
    env: EnvBase,
    mode_fn,
    n_modes: int,
    *,
    steps: int | None = None,
    deterministic: bool = True,
    threshold: float = 0.9,
    keep_rollouts: bool = False,
    n_codes: int | None = None,
) -> dict:
    """Roll ``policy`` out once per categorical code (the env's ``LatentCodeTransform`` pinned to
    each in turn; one episode per env, first episodes only) and measure which mode each code
    follows with ``mode_fn(rollout, first_episode_mask) -> mode samples`` (e.g.
    :func:`doors_door_modes`); returns :func:`mode_recovery`'s dict plus ``return_per_code`` and,
    with ``keep_rollouts``, the rollouts. On Doors it runs the 15 start columns per code.

    A policy that ignores the code (BC, GAIL) is measured the same way (on an env without a code,
    ``n_codes`` codes, default ``n_modes``, are added to a wrapper): its codes all follow the same
    modes, so at most one is recovered (mode collapse, in numbers).
    """
    from ilrl.envs.transforms import LatentCodeTransform

    reset = None
    if isinstance(base_env(env), DoorsEnv):
        env, reset = doors_eval_env(env)
        steps = steps or HORIZON
    if steps is None:
        raise ValueError("steps is needed outside Doors (the episode length to roll out)")
    latent = _latent_transform(env)
    if latent is None:  # a copy of the env's transforms with a code added (the caller's env is left as it is)
        latent = LatentCodeTransform(n_codes or n_modes)
        if isinstance(env, TransformedEnv):
            env = TransformedEnv(env.base_env, env.transform.clone())
            env.append_transform(latent)
        else:
            env = TransformedEnv(env, latent)
    exploration = ExplorationType.DETERMINISTIC if deterministic else ExplorationType.RANDOM
    modes, returns, rollouts = [], [], []
    try:
        for code in range(latent.dim):
            latent.fixed_code = code
            with set_exploration_type(exploration):
                start = env.reset(reset.clone() if reset is not None else None)
                rollout = env.rollout(steps, policy, tensordict=start, auto_reset=False, break_when_any_done=False)
            mask = first_episode_mask(rollout)
            returns.append((rollout[keys.NEXT, keys.REWARD].reshape(mask.shape) * mask).sum(-1).mean().item())
            modes.append(mode_fn(rollout, mask))
            if keep_rollouts:
                rollouts.append(rollout)
    finally:
        latent.fixed_code = None
    out = {**mode_recovery(modes, n_modes, threshold=threshold), "return_per_code": returns}
    if keep_rollouts:
        out["rollouts"] = rollouts
    return out


def lane_step_modes(rollout: TensorDict, mask: torch.Tensor) -> torch.Tensor:
    """The lane (0 left, 1 right) of every first-episode step: a code "keeps its lane" when at
    least the threshold share of its steps are in one lane (the two driving styles of "Comparison
    of Control Methods Based on Imitation Learning for Autonomous Driving")."""
    from ilrl.envs.lane import lane_index

    return lane_index(rollout[keys.NEXT, keys.POSE])[mask]


# Multi-modal env ids: how a rollout's mode is read, and how many modes there are.
MODES = {"doors-multimodal": (doors_door_modes, 3), "lane-multimodal": (lane_step_modes, 2)}


def evaluate_with_modes(policy: TensorDictModuleBase, env: EnvBase, env_id: str, n_episodes: int | None = None, *,
                        threshold: float = 0.9, keep_rollouts: bool = False, **reference) -> dict:
    """:func:`evaluate` (``reference``: its ``expert_return`` / ``random_return``), plus
    :func:`evaluate_modes` on the multi-modal env ids of ``MODES`` (any policy: one that ignores
    codes shows its mode collapse); ``keep_rollouts`` adds the per-code rollouts under
    ``"rollouts"`` (for pictures; not JSON)."""
    metrics = evaluate(policy, env, n_episodes, **reference)
    if env_id in MODES:
        mode_fn, n_modes = MODES[env_id]
        steps = getattr(base_env(env), "horizon", None)
        metrics.update(evaluate_modes(policy, env, mode_fn, n_modes, steps=steps, threshold=threshold,
                                      keep_rollouts=keep_rollouts))
    return metrics
