"""Goal chain: a 1-D point between a pit and a goal, the termination-bias test of adversarial
imitation (Kostrikov et al. 2019, "Discriminator-Actor-Critic"), as a native batched TorchRL
environment.

The point sits at x in [-1, 1] and moves by ``step_size * (action - drift)`` per step (``action``
in [-1, 1], a velocity; ``drift`` 0 by default, a slope towards the pit when positive). Reaching the **goal** at x = +1 *terminates* the episode (success, env reward +1);
falling into the **pit** at x = -1 *terminates* it too (failure, env reward -1); every other step
pays 0, and the time limit (``horizon``, 50 steps) *truncates* (terminated ≠ truncated).
Episodes start at x = ``start`` (-0.7) plus uniform noise of half-width ``start_noise`` (0.05): the
pit is 3 full-speed steps away, the goal 17 or 18.

The expert (:class:`GoalChainExpert`) drives to the goal at full speed, so its episodes always end
*early, by termination*. That is what exposes the reward forms' biases when episodes end without
an absorbing state:

- a positive per-step reward (GAIL's −log(1 − D)) pays for every step survived, so a learner
  that never terminates (hovers until the time limit) beats one that reaches the goal
  (survival bias: success 0, episodes of ``horizon`` steps);
- a negative per-step reward (log D) charges for every step, so the quickest termination wins,
  and the pit is nearer than the goal (termination bias: episodes of ~3 steps, return −1).

With absorbing states (:class:`~ilrl.envs.transforms.AbsorbingStateTransform`) the discriminator
also learns the reward of the state after termination, so the reward's sign no longer decides
between surviving and terminating. What DAC-SAC does here, per reward form, absorbing states on and
off, is measured by ``recipes/dac/termination_bias.py`` (table in ``recipes/dac/README.md``: the
survival bias shows, the termination bias did not with SAC on this flat chain).

The env reward is for evaluation only (imitation learners do not see it): +1 goal, −1 pit, 0
time-out, so an episode's return is its outcome and a mean return reads as success rate minus
pit rate.

Example:
    >>> from ilrl.evaluation import evaluate
    >>> evaluate(GoalChainExpert(), GoalChainEnv(batch_size=4, seed=0), 4)["returns"]  # 4 goals
    [1.0, 1.0, 1.0, 1.0]
"""

from __future__ import annotations

import torch
from tensordict import TensorDict, TensorDictBase
from tensordict.nn import TensorDictModuleBase
from torchrl.data import Bounded, Composite
from torchrl.envs import EnvBase

from ilrl.data import keys
from ilrl.envs._batched import set_reward_done_and_rng

GOAL, PIT = 1.0, -1.0  # positions of the two terminal ends
HORIZON = 50
STEP_SIZE = 0.1  # displacement per step per unit of (action - drift)
DRIFT = 0.0  # a slope: action units lost per step towards the pit (0: flat)
START, START_NOISE = -0.7, 0.05
GOAL_REWARD, PIT_REWARD = 1.0, -1.0
START_POSITION = "start_position"  # optional reset key: float32 [1], the start per env
REACH_TOLERANCE = 1e-5  # float32 round-off: a step that lands within this of an end reaches it


class GoalChainEnv(EnvBase):
    """A point on [-1, 1] between a pit (x = -1, terminates, reward -1) and a goal (x = +1,
    terminates, reward +1), moved by ``step_size * (action - drift)`` per step; the time limit truncates.
    Batched: one TorchRL step moves ``batch_size`` points. The module docstring explains the design.

    Args:
        batch_size: number of independent points stepped together (an int or a 1-tuple).
        horizon: steps before truncation (50).
        step_size: displacement per step per unit of ``action - drift`` (0.1).
        drift: the slope, in action units lost per step towards the pit (0: flat; with 0.5, doing
            nothing slides into the pit and ``action = drift`` holds still). The scripted expert
            takes the same ``step_size`` and ``drift``.
        start: centre of the start position (-0.7: the pit is nearer than the goal).
        start_noise: half-width of the uniform start noise (0.05).
        device: torch device of the tensors.
        seed: seed of the env's own generator (start positions).

    Keys: ``observation`` float32 [1] (the position x); ``action`` float32 [1] in [-1, 1];
    ``step_count`` int64 [1]; ``reward`` float32 [1]; ``done``/``terminated``/``truncated`` bool [1].
    A reset TensorDict may carry ``start_position`` float32 [1] (the start per env, used as is, on the
    bare env).

    Example:
        >>> from torchrl.envs.utils import check_env_specs
        >>> check_env_specs(GoalChainEnv(batch_size=3))
        >>> env = GoalChainEnv(batch_size=2, seed=0)
        >>> td = env.rollout(50, lambda td: td.set("action", torch.zeros(2, 1)), break_when_any_done=False)
        >>> td.shape, td["next", "truncated"][:, -1].all().item(), td["next", "terminated"].any().item()
        (torch.Size([2, 50]), True, False)
    """

    batch_locked = True

    def __init__(self, batch_size: int | tuple[int] = 1, *, horizon: int = HORIZON, step_size: float = STEP_SIZE,
                 drift: float = DRIFT, start: float = START, start_noise: float = START_NOISE, device: str | torch.device = "cpu",
                 seed: int | None = None):
        if isinstance(batch_size, int):
            batch_size = (batch_size,)
        if len(batch_size) != 1:
            raise ValueError(f"GoalChainEnv takes a 1-d batch_size, got {batch_size}")
        if horizon < 1:
            raise ValueError(f"horizon must be >= 1, got {horizon}")
        if step_size <= 0:
            raise ValueError(f"step_size must be > 0, got {step_size}")
        if not PIT < start - start_noise <= start + start_noise < GOAL:
            raise ValueError(f"start ± start_noise must lie strictly inside ({PIT}, {GOAL}), got {start} ± {start_noise}")
        super().__init__(batch_size=torch.Size(batch_size), device=device)
        self.horizon = horizon
        self.step_size = float(step_size)
        self.drift = float(drift)
        self.start = float(start)
        self.start_noise = float(start_noise)
        n = self.batch_size[0]
        self.observation_spec = Composite(
            {
                keys.OBSERVATION: Bounded(PIT, GOAL, shape=(n, 1), dtype=torch.float32),
                keys.STEP_COUNT: Bounded(0, horizon, shape=(n, 1), dtype=torch.int64),
            },
            shape=(n,),
        )
        self.action_spec = Bounded(-1.0, 1.0, shape=(n, 1), dtype=torch.float32)
        set_reward_done_and_rng(self, n, seed)
        self._x = torch.zeros(n, 1, device=self.device)
        self._steps = torch.zeros(n, 1, dtype=torch.int64, device=self.device)

    def _set_seed(self, seed: int | None) -> None:
        self._generator.manual_seed(0 if seed is None else seed)

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs) -> TensorDictBase:
        n = self.batch_size[0]
        mask = torch.ones(n, dtype=torch.bool, device=self.device)
        if tensordict is not None and "_reset" in tensordict.keys():
            mask = tensordict["_reset"].reshape(n)
        count = int(mask.sum())
        noise = torch.rand(count, 1, generator=self._generator, device=self.device) * 2 - 1
        x = self.start + self.start_noise * noise
        if tensordict is not None and START_POSITION in tensordict.keys():
            x = tensordict[START_POSITION].reshape(n, 1)[mask].to(self.device, torch.float32)
            if ((x <= PIT) | (x >= GOAL)).any():
                raise ValueError(f"start positions must lie strictly inside ({PIT}, {GOAL}), got {x.flatten().tolist()}")
        self._x[mask] = x
        self._steps[mask] = 0
        return self._state_td()

    def _state_td(self) -> TensorDictBase:
        return TensorDict({keys.OBSERVATION: self._x.clone(), keys.STEP_COUNT: self._steps.clone()},
                          batch_size=self.batch_size, device=self.device)

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        n = self.batch_size[0]
        action = tensordict[keys.ACTION].reshape(n, 1).to(torch.float32).clamp(-1.0, 1.0)
        x = self._x + self.step_size * (action - self.drift)
        at_goal, in_pit = x >= GOAL - REACH_TOLERANCE, x <= PIT + REACH_TOLERANCE
        self._x = torch.where(at_goal, GOAL, torch.where(in_pit, PIT, x)).clamp(PIT, GOAL)
        self._steps = self._steps + 1
        terminated = at_goal | in_pit
        truncated = (self._steps >= self.horizon) & ~terminated
        reward = GOAL_REWARD * at_goal.float() + PIT_REWARD * in_pit.float()
        out = self._state_td()
        out.set(keys.REWARD, reward)
        out.set(keys.TERMINATED, terminated)
        out.set(keys.TRUNCATED, truncated)
        out.set(keys.DONE, terminated | truncated)
        return out


def goal_chain_expert_action(observation: torch.Tensor, *, step_size: float = STEP_SIZE,
                             drift: float = DRIFT) -> torch.Tensor:
    """The expert's action [..., 1] for positions ``observation`` [..., 1]: the action that would
    land exactly on the goal, ``drift + (1 - x) / step_size``, clipped to [-1, 1] (full speed uphill
    until the last step)."""
    return (drift + (GOAL - observation[..., :1]) / step_size).clamp(-1.0, 1.0)


class GoalChainExpert(TensorDictModuleBase):
    """The goal chain's scripted expert, batched: heads for the goal at full speed
    (:func:`goal_chain_expert_action`) and so terminates early, on purpose, in every episode.
    Reads the raw ``observation`` (the position) and writes ``action``.

    Example:
        >>> from ilrl.evaluation import evaluate
        >>> metrics = evaluate(GoalChainExpert(), GoalChainEnv(batch_size=10), 10)
        >>> metrics["return_mean"], round(metrics["episode_length_mean"], 1)
        (1.0, 17.6)
    """

    in_keys = [keys.OBSERVATION]
    out_keys = [keys.ACTION]

    def __init__(self, *, step_size: float = STEP_SIZE, drift: float = DRIFT):
        super().__init__()
        self.step_size = step_size
        self.drift = drift

    def forward(self, tensordict):
        action = goal_chain_expert_action(tensordict[keys.OBSERVATION], step_size=self.step_size, drift=self.drift)
        tensordict.set(keys.ACTION, action)
        return tensordict
