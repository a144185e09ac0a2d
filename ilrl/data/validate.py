"""The demonstration schema and its checks.

A demonstration set is a TED TensorDict with one row per transition (see :mod:`ilrl.data.keys`):
``observation``, ``action``, ``("next", "observation" | "reward" | "done" | "terminated" |
"truncated")`` and ``episode``; any other per-step key is an extra that travels with the set.
:func:`validate_demonstrations` runs on every load and import, so a broken file fails loudly, with
the field named, instead of training on garbage.

Against an env (``env=``), the policy for actions is:

- discrete (``Categorical``/``OneHot``): every action must be in the env's range; the first one
  outside is named with its transition and the range;
- continuous (``Bounded``): an action may exceed a bound by at most ``ACTION_BOUND_TOLERANCE``
  (1e-6) times ``max(1, |bound|)``, a few float32 roundings, as an expert's tanh-squashed action
  at the edge of its box can; such actions are kept as they are (a tanh-Gaussian BC loss clamps
  its targets inside the box). Anything further out is an error naming the transition, the
  action component, its value and the bound;
- float64 data (the cast policy of every loader: ``load_demonstrations`` for an ilrl set, an
  HDF5 file or a Minari dataset, :func:`cast_float64`): each float64 field (observations,
  rewards, actions, extras) is cast to float32 when float32 holds it, with a logged notice and a
  record in ``metadata["cast_on_load"]``. "Holds" means the cast is exact, or rounds each value
  to the nearest float32 within float32's precision (a relative change of at most 2**-24, as
  for rewards computed in float64 by a gymnasium env); values beyond float32's range (above
  about 3.4e38, or non-zero below its smallest normal number, about 1.2e-38) are not held, and
  the error names the field, the first transition and the ``float64_to_float32`` option, which
  casts them anyway (``demos.float64_to_float32=true`` in a recipe). Actions stay float64 for an
  env whose actions are float64. :func:`validate_demonstrations` itself never casts: the schema
  is float32 observations and rewards.
"""

from __future__ import annotations

import logging

import torch
from tensordict import TensorDictBase
from torchrl.data import Bounded, Categorical, OneHot, ReplayBuffer

from ilrl.data import keys

NEXT_OBSERVATION = (keys.NEXT, keys.OBSERVATION)
NEXT_REWARD = (keys.NEXT, keys.REWARD)
NEXT_DONE = (keys.NEXT, keys.DONE)
NEXT_TERMINATED = (keys.NEXT, keys.TERMINATED)
NEXT_TRUNCATED = (keys.NEXT, keys.TRUNCATED)
DONE_FLAGS = (NEXT_DONE, NEXT_TERMINATED, NEXT_TRUNCATED)
REQUIRED_KEYS = (keys.OBSERVATION, keys.ACTION, NEXT_OBSERVATION, NEXT_REWARD, *DONE_FLAGS, keys.EPISODE)

# Written by TensorDictReplayBuffer.extend for priority updates; bookkeeping, not data.
BUFFER_INDEX = "index"
# How far (relative to max(1, |bound|)) a continuous action may exceed the env's box: float32
# rounding of a tanh-squashed action at the edge of its box, not a wrong action.
ACTION_BOUND_TOLERANCE = 1e-6
# Root-level done flags of a rollout describe the state before the step (always False inside a
# TED episode); the transition's flags live under "next".
ROOT_DONE_FLAGS = (keys.DONE, keys.TERMINATED, keys.TRUNCATED)
# A float64 value rounded to the nearest float32 in float32's normal range moves by at most half
# a float32 ulp, 2**-24 of its magnitude; a larger change is an overflow or an underflow.
FLOAT32_ROUNDING = 2.0**-24
CAST_OPTION = "float64_to_float32=True (demos.float64_to_float32=true in a recipe)"

log = logging.getLogger("ilrl.data")


class DemonstrationError(ValueError):
    """A demonstration set breaks the schema; the message names the field and the problem."""


def field_name(key) -> str:
    """``("next", "reward")`` -> ``"('next', 'reward')"``, ``"action"`` -> ``"'action'"``."""
    return repr(key)


def as_tensordict(demonstrations: TensorDictBase | ReplayBuffer) -> TensorDictBase:
    """The transitions of a replay buffer (or a TensorDict), without the buffer's ``index`` key."""
    if isinstance(demonstrations, ReplayBuffer):
        if len(demonstrations) == 0:
            raise DemonstrationError("demonstrations are empty: 0 transitions")
        demonstrations = demonstrations[:]
    if not isinstance(demonstrations, TensorDictBase):
        raise TypeError(f"expected a TensorDict or a replay buffer, got {type(demonstrations).__name__}")
    return demonstrations.exclude(BUFFER_INDEX)


def extra_keys(td: TensorDictBase) -> list:
    """Leaf keys beyond the schema (e.g. Doors' ``position``), root ones first, as stored."""
    schema = {*REQUIRED_KEYS, BUFFER_INDEX}
    return [key for key in td.keys(include_nested=True, leaves_only=True) if key not in schema]


def episode_bounds(episode: torch.Tensor) -> list[tuple[int, int]]:
    """``(start, stop)`` row ranges of the runs of equal episode ids, in storage order."""
    if episode.numel() == 0:
        return []
    changes = (episode[1:] != episode[:-1]).nonzero().flatten() + 1
    starts = [0, *changes.tolist()]
    stops = [*changes.tolist(), episode.numel()]
    return list(zip(starts, stops))


def validate_demonstrations(demonstrations: TensorDictBase | ReplayBuffer, env=None) -> None:
    """Check a demonstration set against the TED schema; raise :class:`DemonstrationError` if it breaks it.

    Checks: non-empty and one-dimensional; the required keys present; float32 observations and
    rewards, bool done flags, integer episode ids; no NaN or inf in any floating field;
    ``done == terminated | truncated``; each episode one contiguous run of rows that ends on
    ``done`` (and is not done before); inside an episode ``("next", "observation")[t] ==
    observation[t + 1]``, i.e. one more observation than actions. With ``env`` (a TorchRL env) also
    the observation shape and dtype, and the action shape, dtype and range of the env's specs
    (continuous bounds up to ``ACTION_BOUND_TOLERANCE``, see the module docstring); an error
    names the field, the first transition that breaks it and what the env expects.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> td = TensorDict({"observation": torch.zeros(2, 3), "action": torch.zeros(2, 1),
        ...     "episode": torch.zeros(2, dtype=torch.int64),
        ...     "next": {"observation": torch.zeros(2, 3), "reward": torch.zeros(2, 1),
        ...              "done": torch.tensor([[False], [True]]), "terminated": torch.zeros(2, 1, dtype=torch.bool),
        ...              "truncated": torch.tensor([[False], [True]])}}, [2])
        >>> validate_demonstrations(td)
        >>> validate_demonstrations(td.exclude("action"))
        Traceback (most recent call last):
        ...
        ilrl.data.validate.DemonstrationError: missing required key 'action'
    """
    td = as_tensordict(demonstrations)
    if td.batch_dims != 1:
        raise DemonstrationError(
            f"demonstrations must have one batch dimension (transitions), got {td.batch_size}"
        )
    if td.shape[0] == 0:
        raise DemonstrationError("demonstrations are empty: 0 transitions")
    for key in REQUIRED_KEYS:
        if key not in td.keys(include_nested=True):
            raise DemonstrationError(f"missing required key {field_name(key)}")
    _check_dtypes_and_shapes(td)
    _check_finite(td)
    _check_done_flags(td)
    _check_episodes(td)
    if env is not None:
        _check_against_env(td, env)


def _check_dtypes_and_shapes(td: TensorDictBase) -> None:
    n = td.shape[0]
    for key in (keys.OBSERVATION, NEXT_OBSERVATION, NEXT_REWARD):
        if td.get(key).dtype != torch.float32:
            raise DemonstrationError(
                f"{field_name(key)} has dtype {td.get(key).dtype}, expected torch.float32 "
                "(the loaders cast float64 by the cast policy of ilrl.data.validate; validation never casts)"
            )
    if td.get(NEXT_OBSERVATION).shape != td.get(keys.OBSERVATION).shape:
        raise DemonstrationError(
            f"{field_name(NEXT_OBSERVATION)} has shape {tuple(td.get(NEXT_OBSERVATION).shape)}, "
            f"but 'observation' has {tuple(td.get(keys.OBSERVATION).shape)}"
        )
    if td.get(NEXT_REWARD).shape != (n, 1):
        raise DemonstrationError(
            f"{field_name(NEXT_REWARD)} has shape {tuple(td.get(NEXT_REWARD).shape)}, expected ({n}, 1)"
        )
    for key in DONE_FLAGS:
        if td.get(key).dtype != torch.bool or td.get(key).shape != (n, 1):
            raise DemonstrationError(
                f"{field_name(key)} must be bool of shape ({n}, 1), got {td.get(key).dtype} {tuple(td.get(key).shape)}"
            )
    episode = td.get(keys.EPISODE)
    if episode.dtype != torch.int64 or episode.shape != (n,):
        raise DemonstrationError(
            f"{field_name(keys.EPISODE)} must be int64 of shape ({n},), got {episode.dtype} {tuple(episode.shape)}"
        )


def _check_finite(td: TensorDictBase) -> None:
    for key, value in td.items(include_nested=True, leaves_only=True):
        if value.is_floating_point() and not torch.isfinite(value).all():
            row = int((~torch.isfinite(value)).reshape(value.shape[0], -1).any(-1).nonzero()[0])
            raise DemonstrationError(f"{field_name(key)} has NaN or inf values (first at transition {row})")


def _check_done_flags(td: TensorDictBase) -> None:
    expected = td.get(NEXT_TERMINATED) | td.get(NEXT_TRUNCATED)
    mismatch = (td.get(NEXT_DONE) != expected).flatten()
    if mismatch.any():
        row = int(mismatch.nonzero()[0])
        raise DemonstrationError(f"{field_name(NEXT_DONE)} != terminated | truncated at transition {row}")


def _check_episodes(td: TensorDictBase) -> None:
    episode = td.get(keys.EPISODE)
    is_last = torch.ones_like(episode, dtype=torch.bool)
    is_last[:-1] = episode[1:] != episode[:-1]
    run_ids, run_counts = episode[is_last].unique(return_counts=True)
    if (run_counts > 1).any():
        repeated = int(run_ids[run_counts > 1][0])
        raise DemonstrationError(
            f"{field_name(keys.EPISODE)} {repeated} is not contiguous: its rows are split"
        )
    done = td.get(NEXT_DONE).flatten()
    if (is_last & ~done).any():
        row = int((is_last & ~done).nonzero()[0])
        raise DemonstrationError(
            f"episode {int(episode[row])} does not end with {field_name(NEXT_DONE)} (transition {row})"
        )
    if (~is_last & done).any():
        row = int((~is_last & done).nonzero()[0])
        raise DemonstrationError(
            f"episode {int(episode[row])} has {field_name(NEXT_DONE)} before its last transition "
            f"(at transition {row})"
        )
    observation = td.get(keys.OBSERVATION)
    changed = (td.get(NEXT_OBSERVATION)[:-1] != observation[1:]).reshape(len(episode) - 1, -1).any(-1)
    mismatch = changed & ~is_last[:-1]
    if mismatch.any():
        row = int(mismatch.nonzero()[0])
        raise DemonstrationError(
            f"{field_name(NEXT_OBSERVATION)}[{row}] != 'observation'[{row + 1}] inside episode {int(episode[row])}: "
            "an episode needs one more observation than actions, chained step to step"
        )


def cast_float64(td: TensorDictBase, env=None, *, float64_to_float32: bool = False) -> tuple[TensorDictBase, dict]:
    """``td`` with its float64 fields cast to float32 by the cast policy (module docstring), and a
    record of the casts made, ``{"next.reward": "float64 -> float32, exact" | "..., rounded" | "..., forced"}``.

    Actions stay float64 when ``env``'s actions are float64. Each cast is logged (``ilrl.data``
    logger: INFO for exact casts, WARNING for rounded or forced ones).

    Raises:
        DemonstrationError: a float64 field with values float32 cannot hold (beyond its range),
            without ``float64_to_float32=True``; the message names the field and the option.

    Example:
        >>> import torch
        >>> from tensordict import TensorDict
        >>> td = TensorDict({"reward": torch.tensor([0.1, 1.5], dtype=torch.float64)}, [2])
        >>> cast, casts = cast_float64(td)
        >>> cast["reward"].dtype, casts
        (torch.float32, {'reward': 'float64 -> float32, rounded'})
        >>> cast_float64(TensorDict({"reward": torch.tensor([1e39], dtype=torch.float64)}, [1]))
        Traceback (most recent call last):
        ...
        ilrl.data.validate.DemonstrationError: 'reward' is float64 and 1 value cannot be held by float32 (first at transition 0: 1e+39; float32 spans about 1.2e-38 to 3.4e38 in magnitude): pass float64_to_float32=True (demos.float64_to_float32=true in a recipe) to cast anyway
    """
    keep_action = env is not None and env.action_spec_unbatched.dtype == torch.float64
    casts, cast_td = {}, None
    for key, value in td.items(include_nested=True, leaves_only=True):
        if value.dtype != torch.float64 or (keep_action and key == keys.ACTION):
            continue
        cast = value.to(torch.float32)
        change = (cast.double() - value).abs()
        finite = torch.isfinite(value)  # NaN and inf pass through; validation names them
        outside = finite & (change > FLOAT32_ROUNDING * value.abs())
        if outside.any() and not float64_to_float32:
            rows = outside.reshape(len(value), -1).any(-1)
            row = int(rows.nonzero()[0])
            first = float(value[row][outside[row]].flatten()[0]) if value.dim() > 1 else float(value[row])
            count = int(outside.sum())
            raise DemonstrationError(
                f"{field_name(key)} is float64 and {count} value{'s' if count > 1 else ''} cannot be held by "
                f"float32 (first at transition {row}: {first:.3g}; float32 spans about 1.2e-38 to 3.4e38 in "
                f"magnitude): pass {CAST_OPTION} to cast anyway"
            )
        kind = "forced" if outside.any() else "rounded" if (change[finite] > 0).any() else "exact"
        casts[".".join(key) if isinstance(key, tuple) else key] = f"float64 -> float32, {kind}"
        if cast_td is None:
            cast_td = td.clone(recurse=False)
        cast_td.set(key, cast)
    if not casts:
        return td, {}
    exact = all(record.endswith("exact") for record in casts.values())
    log.log(logging.INFO if exact else logging.WARNING, "demonstrations cast from float64 to float32 "
            "(ilrl.data.validate's cast policy): %s", ", ".join(f"{k}: {v.split(', ')[1]}" for k, v in casts.items()))
    return cast_td, casts


def _check_against_env(td: TensorDictBase, env) -> None:
    if keys.OBSERVATION not in env.observation_spec_unbatched.keys():
        raise DemonstrationError(
            f"the env has no 'observation' in its observation spec (it has {list(env.observation_spec_unbatched.keys())})"
        )
    observation_spec = env.observation_spec_unbatched[keys.OBSERVATION]
    observation = td.get(keys.OBSERVATION)
    if observation.shape[1:] != observation_spec.shape:
        raise DemonstrationError(
            f"'observation' has shape {tuple(observation.shape[1:])} per transition (every transition, from 0), "
            f"but the env's observation spec expects {tuple(observation_spec.shape)}"
        )
    if observation.dtype != observation_spec.dtype:
        raise DemonstrationError(
            f"'observation' has dtype {observation.dtype}, but the env's observation spec expects {observation_spec.dtype}"
        )
    action_spec = env.action_spec_unbatched
    action = td.get(keys.ACTION)
    if action.shape[1:] != action_spec.shape:
        raise DemonstrationError(
            f"'action' has shape {tuple(action.shape[1:])} per transition (every transition, from 0), "
            f"but the env's action spec expects {tuple(action_spec.shape)} ({type(action_spec).__name__}, "
            f"{_spec_range(action_spec)})"
        )
    if action.dtype != action_spec.dtype:
        hint = f"; pass {CAST_OPTION} to cast" if action.dtype == torch.float64 else ""
        raise DemonstrationError(
            f"'action' has dtype {action.dtype}, but the env's action spec expects {action_spec.dtype}{hint}"
        )
    if isinstance(action_spec, Bounded) and action.is_floating_point():
        _check_bounds(td, action, action_spec)
        return
    outside = _outside_spec(action, action_spec)
    if outside.any():
        row = int(outside.nonzero()[0])
        raise DemonstrationError(
            f"'action' at transition {row} (episode {int(td.get(keys.EPISODE)[row])}) is {action[row].tolist()}, "
            f"outside the env's action spec: expected {type(action_spec).__name__} {_spec_range(action_spec)}"
        )


def _check_bounds(td: TensorDictBase, action: torch.Tensor, spec: Bounded) -> None:
    """Continuous actions inside the box, up to ``ACTION_BOUND_TOLERANCE`` (see the module docstring)."""
    flat = action.reshape(action.shape[0], -1).to(torch.float64)
    low = spec.space.low.reshape(-1).to(torch.float64)
    high = spec.space.high.reshape(-1).to(torch.float64)
    tolerance_low = ACTION_BOUND_TOLERANCE * low.abs().clamp_min(1)
    tolerance_high = ACTION_BOUND_TOLERANCE * high.abs().clamp_min(1)
    excess = torch.maximum(low - flat - tolerance_low, flat - high - tolerance_high)
    outside = excess > 0
    if not outside.any():
        return
    row, column = (int(i) for i in outside.nonzero()[0])
    value = float(flat[row, column])
    side, bound = ("below", float(low[column])) if value < low[column] else ("above", float(high[column]))
    rows = int(outside.any(-1).sum())
    raise DemonstrationError(
        f"'action'[{row}][{column}] (transition {row}, episode {int(td.get(keys.EPISODE)[row])}) is {value:.6g}, "
        f"{side} the env's bound {bound:.6g} by {abs(value - bound):.3g}; expected within "
        f"[{float(low[column]):.6g}, {float(high[column]):.6g}] (tolerance {ACTION_BOUND_TOLERANCE:g} x max(1, |bound|)); "
        f"{rows} of {len(flat)} transitions are outside"
    )


def _outside_spec(action: torch.Tensor, spec) -> torch.Tensor:
    """Bool [n]: rows whose action the spec does not contain."""
    flat = action.reshape(action.shape[0], -1)
    if isinstance(spec, Categorical):
        return ((flat < 0) | (flat >= spec.n)).any(-1)
    if isinstance(spec, Bounded):
        low = spec.space.low.reshape(-1).to(action.dtype)
        high = spec.space.high.reshape(-1).to(action.dtype)
        return ((flat < low) | (flat > high)).any(-1)
    if isinstance(spec, OneHot):
        not_binary = ((action != 0) & (action != 1)).reshape(action.shape[0], -1).any(-1)
        not_one_hot = (action.sum(-1) != 1).reshape(action.shape[0], -1).any(-1)
        return not_binary | not_one_hot
    return torch.tensor([not bool(spec.is_in(row)) for row in action], dtype=torch.bool)


def _spec_range(spec) -> str:
    if isinstance(spec, Categorical):
        return f"0..{spec.n - 1}"
    if isinstance(spec, OneHot):
        return f"one-hot over {spec.space.n}"
    if isinstance(spec, Bounded):
        return f"low {spec.space.low.min().item()}, high {spec.space.high.max().item()}"
    return repr(spec.space)
