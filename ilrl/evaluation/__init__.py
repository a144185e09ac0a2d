"""Evaluation: returns over episodes (on Doors, one episode per start column), expert-normalised
score and imitation gap, and mode recovery for multi-modal imitation. Every recipe's
``metrics.json`` is built from :func:`evaluate`'s dict.

The generic part is here; :mod:`ilrl.evaluation.rollouts` counts the episodes of a batched env,
:mod:`ilrl.evaluation.doors` and :mod:`ilrl.evaluation.lane` hold what is specific to the Doors
grid and the two-lane road. The driving paper's score on a road's lanes lives with the envs that
pay it as reward (:mod:`ilrl.envs.driving`) and is exported here too. Every name is exported from
``ilrl.evaluation``."""

from __future__ import annotations

import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModuleBase
from torchrl.envs import Compose, EnvBase, TransformedEnv
from torchrl.envs.utils import ExplorationType, set_exploration_type

from ilrl.data import keys
from ilrl.data.demos import first_episode_mask
from ilrl.envs.doors import HORIZON, SIZE, DoorsEnv
from ilrl.envs.driving import driving_score, lane_shares, road_area_fractions
from ilrl.envs.make import base_env
from ilrl.envs.transforms import LatentCodeTransform
from ilrl.evaluation.doors import doors_door_modes, doors_eval_env, doors_reference_returns
from ilrl.evaluation.lane import lane_step_modes, road_lane_modes
from ilrl.evaluation.rollouts import UniformRandomPolicy, episode_quotas, rollout_returns

__all__ = [
    "MODES",
    "UniformRandomPolicy",
    "base_env",
    "dip_and_recovery",
    "doors_door_modes",
    "doors_eval_env",
    "doors_reference_returns",
    "driving_score",
    "episode_quotas",
    "evaluate",
    "evaluate_modes",
    "evaluate_with_modes",
    "first_episode_mask",
    "lane_shares",
    "lane_step_modes",
    "mode_recovery",
    "normalized_return",
    "ranking_auc",
    "reward_correlation",
    "road_area_fractions",
    "road_lane_modes",
    "rollout_returns",
]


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
    empty. 0.5: no ranking; 1: every positive above every negative. Computed as the Mann-Whitney
    U of the positives over ``n_pos * n_neg`` (``scipy.stats.mannwhitneyu``).

    Example:
        >>> ranking_auc(torch.tensor([0.9, 0.1, 0.4, 0.3]), torch.tensor([True, False, True, False]))
        1.0
    """
    scores, positive = scores.reshape(-1).double(), positive.reshape(-1).bool()
    n_pos, n_neg = int(positive.sum()), int((~positive).sum())
    if n_pos == 0 or n_neg == 0:
        return None
    from scipy.stats import mannwhitneyu

    u = mannwhitneyu(scores[positive].numpy(), scores[~positive].numpy(), method="asymptotic").statistic
    return float(u / (n_pos * n_neg))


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


def _latent_transform(env: EnvBase):
    """The env's LatentCodeTransform, or None."""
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


# Multi-modal env ids: how a rollout's mode is read, and how many modes there are.
MODES = {"doors-multimodal": (doors_door_modes, 3), "lane-multimodal": (lane_step_modes, 2),
         "highway:racetrack-multimodal": (road_lane_modes, 2)}


def evaluate_with_modes(policy: TensorDictModuleBase, env: EnvBase, env_id: str, n_episodes: int | None = None, *,
                        threshold: float = 0.9, keep_rollouts: bool = False, **reference) -> dict:
    """:func:`evaluate` (``reference``: its ``expert_return`` / ``random_return``), plus
    :func:`evaluate_modes` on the multi-modal env ids of ``MODES`` (any policy: one that ignores
    codes shows its mode collapse); ``keep_rollouts`` adds the per-code rollouts under
    ``"rollouts"`` (for pictures; not JSON)."""
    metrics = evaluate(policy, env, n_episodes, **reference)
    if env_id in MODES:
        mode_fn, n_modes = MODES[env_id]
        base = base_env(env)  # the episode length: Lane's horizon, a gymnasium vector env's time limit
        steps = getattr(base, "horizon", None) or getattr(base, "max_episode_steps", None)
        metrics.update(evaluate_modes(policy, env, mode_fn, n_modes, steps=steps, threshold=threshold,
                                      keep_rollouts=keep_rollouts))
    return metrics
