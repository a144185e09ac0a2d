"""A ``TransformedEnv`` that skips an empty transform's machinery (:class:`LeanTransformedEnv`),
what ``make_env`` wraps its gym and dm-control envs in by default. The stock path is
``make_env(..., lean=False)``: TorchRL's ``TransformedEnv`` itself. ``tests/fast/test_lean_env.py``
checks the two give the same rollouts and collected batches, bitwise. Its step_and_maybe_reset,
:func:`lean_step_and_maybe_reset`, is also :class:`~ilrl.envs.DoorsEnv`'s (stock path:
``DoorsEnv(lean=False)``; ``tests/fast/test_lean_doors.py``), through
:func:`lean_doors_step_and_maybe_reset`. It calls the base env's
``_step`` and ``_complete_done`` and builds TensorDicts with ``TensorDict._new_unsafe``, which is
why it lives here.
"""

from __future__ import annotations

import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.envs import Compose, EnvBase, TransformedEnv

from ilrl.data import keys
from ilrl.envs.vector import VectorGymEnv

# what step_mdp leaves out of the root of a VectorGymEnv step (the done flags come again from "next")
_NOT_CARRIED = frozenset({"next", "_reset", keys.REWARD, keys.DONE, keys.TERMINATED, keys.TRUNCATED})


class LeanTransformedEnv(TransformedEnv):
    """A ``TransformedEnv`` whose step, while its transform is an empty ``Compose`` (what
    ``make_env`` builds for ``gym:`` and ``dmc:`` ids before a recipe appends anything), calls the
    base env's ``_step`` and completes its done flags, as ``TransformedEnv._step`` does, without
    the inverse transform's shallow copy and the empty forward pass, which do nothing there but
    still cost a share of each step (see BENCHMARKS.md, PPO). With any transform appended, or a
    partial step (``"_step"``) or a preset ``"next"`` in the input, it is ``TransformedEnv`` itself.
    Its :meth:`step_and_maybe_reset`, a collector's per-step call, is written out the same way.
    """

    def _is_lean(self, tensordict: TensorDictBase) -> bool:
        transform = self.transform
        return isinstance(transform, Compose) and len(transform) == 0 and "_step" not in tensordict.keys() \
            and "next" not in tensordict.keys()

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        if not self._is_lean(tensordict):
            return super()._step(tensordict)
        base = self.base_env
        next_tensordict = base._step(tensordict)
        base._complete_done(base.full_done_spec, next_tensordict)
        return next_tensordict

    def step_and_maybe_reset(self, tensordict: TensorDictBase) -> tuple[TensorDictBase, TensorDictBase]:
        """What a collector calls each step. Over a :class:`VectorGymEnv` with an empty transform,
        ``EnvBase.step``'s checks and ``step_mdp``'s key bookkeeping are written out for that env's
        flat keys (its ``_step`` writes every done flag at the spec's shapes), which skips generic
        key handling that this env's flat output does not need (see BENCHMARKS.md, GAIL-PPO). Anything else (a
        transform, a device cast, a nested entry such as a collector's trajectory ids, a compiled
        step) goes through ``TransformedEnv``'s own."""
        base = self.base_env
        # (an empty Compose has no post-step_mdp hooks to run)
        if not (type(base) is VectorGymEnv and self._is_lean(tensordict) and _plain_call(self, tensordict)):
            return super().step_and_maybe_reset(tensordict)
        stepped = lean_step_and_maybe_reset(self, base, tensordict, nested=False)
        return super().step_and_maybe_reset(tensordict) if stepped is None else stepped


def lean_step_and_maybe_reset(
    env: EnvBase, base: EnvBase, tensordict: TensorDictBase, nested: bool = True
) -> tuple[TensorDictBase, TensorDictBase] | None:
    """``EnvBase.step_and_maybe_reset`` written out for an env ``base`` whose ``_step`` writes the
    reward and every done flag at the spec's shapes with flat keys
    (:class:`~ilrl.envs.vector.VectorGymEnv`, :class:`~ilrl.envs.DoorsEnv`): ``base._step``, ``"next"`` set on the input, ``step_mdp``'s
    carrier (the input's entries but ``"next"``, ``"_reset"``, the reward and the done flags, then
    the next step's entries but the reward; a nested TensorDict copied shallowly, as ``step_mdp``
    copies it) and ``env.maybe_reset`` of it (``env`` is ``base`` or the ``TransformedEnv``
    around it). The caller checks what the stock path would do differently (a device cast, a
    ``"_step"`` or a preset ``"next"``, type checks, hooks). ``None``, for the caller's stock
    path, where an entry of the input is neither a tensor nor (with ``nested``) a TensorDict.
    """
    entries = {}
    for key, value in tensordict.items():
        if key in _NOT_CARRIED:
            continue
        if not isinstance(value, torch.Tensor):
            if not (nested and type(value) is TensorDict):
                return None
            value = value.copy()
        entries[key] = value
    next_tensordict = base._step(tensordict)
    tensordict.set("next", next_tensordict)
    # step_mdp: this step's policy outputs, then the next observation, step count and flags
    entries.update((key, value) for key, value in next_tensordict.items() if key != keys.REWARD)
    carrier = TensorDict._new_unsafe(entries, batch_size=tensordict.batch_size, device=tensordict.device)
    return tensordict, env.maybe_reset(carrier)


def lean_doors_step_and_maybe_reset(env: EnvBase, tensordict: TensorDictBase) -> tuple[TensorDictBase, TensorDictBase] | None:
    """:class:`~ilrl.envs.DoorsEnv`'s ``step_and_maybe_reset`` by :func:`lean_step_and_maybe_reset`,
    or ``None`` (the caller then takes TorchRL's own) where TorchRL's would do more than its
    generic bookkeeping: a device cast, a partial step (``"_step"``), a preset ``"next"``, type
    checks, post-``step_mdp`` hooks, native auto-reset or a compiled step."""
    if not (_plain_call(env, tensordict) and tensordict.batch_size == env.batch_size
            and "_step" not in tensordict.keys() and "next" not in tensordict.keys()
            and not env.run_type_checks and env._post_step_mdp_hooks is None):
        return None
    return lean_step_and_maybe_reset(env, env, tensordict)


def _plain_call(env: EnvBase, tensordict: TensorDictBase) -> bool:
    """What both lean steps need of a ``step_and_maybe_reset`` call: no device cast, no native
    auto-reset and no compiled step, each of which TorchRL's own path handles."""
    return (tensordict.device == env.device and not env.__dict__.get("_torchrl_native_autoreset", False)
            and env.__dict__.get("_compiled_step_and_maybe_reset") is None)
