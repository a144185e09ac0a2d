"""Returns of rollouts: a fixed number of episodes from each env of a batch, and the uniform random
policy whose return is the ``random_return`` end of the normalised return."""

from __future__ import annotations

import torch
from tensordict import TensorDict
from tensordict.nn import TensorDictModuleBase
from torchrl.envs import EnvBase, RewardSum, TransformedEnv

from ilrl.data import keys

EPISODE_REWARD = "episode_reward"  # RewardSum's default out_key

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

    Returns are summed by TorchRL's ``RewardSum`` (its ``episode_reward``, read where an episode
    ends), on a ``TransformedEnv`` around ``env``; ``env`` itself is left as it is.

    Raises:
        RuntimeError: an env had not ended its episodes within ``max_steps`` steps.
    """
    if n_episodes < 1:
        raise ValueError(f"n_episodes must be at least 1, got {n_episodes}")
    if len(env.batch_size) > 1:
        raise ValueError(f"evaluation takes envs with at most one batch dimension, got {env.batch_size}")
    summed = TransformedEnv(env, RewardSum(), auto_unwrap=False)
    td = summed.reset(reset_tensordict.clone() if reset_tensordict is not None else None)
    width = env.batch_size[0] if env.batch_size else 1
    quota = episode_quotas(n_episodes, width)
    length = torch.zeros(width, dtype=torch.int64)
    returns: list[list[float]] = [[] for _ in range(width)]
    lengths: list[list[int]] = [[] for _ in range(width)]
    for _ in range(max_steps):
        td = policy(td)
        td, next_td = summed.step_and_maybe_reset(td)
        length += 1
        done = td[keys.NEXT, keys.DONE].reshape(width).cpu()
        episode_return = td[keys.NEXT, EPISODE_REWARD].reshape(width).cpu()
        for i in done.nonzero().flatten().tolist():
            if len(returns[i]) < quota[i]:
                returns[i].append(episode_return[i].item())
                lengths[i].append(length[i].item())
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
