"""ilrl's fast paths: where speed needs a private name of TorchRL or tensordict, or a re-written
form of one of their paths, it lives here. Each fast path computes what the stock TorchRL path
computes (bitwise, or up to floating-point rounding where noted), falls back to the stock path for
any layout, setting or batch it does not reproduce, sits behind one switch that selects the stock
path instead, and has an equivalence test against that path under ``tests/fast/``.

- :class:`~ilrl.fast.ppo.DirectPPOLoss`: ``ClipPPOLoss.forward`` on each PPO minibatch, computed
  on the networks' tensors. Stock path: ``PPOUpdater(direct=False)``. Test:
  ``tests/fast/test_ppo_direct.py``.
- :class:`~ilrl.fast.compiled.CompiledPPOStep`: PPO's eager minibatch step (the direct loss,
  ``backward()``, ``clip_grad_norm_``, ``Adam.step()``) as one ``torch.compile``'d function, equal
  up to rounding. Stock path: ``PPOUpdater(compile=False)``, the class's default; the recipes'
  ``ppo.compile`` is ``auto`` (below). Test: ``tests/fast/test_ppo_compiled.py``.
- :class:`~ilrl.fast.compiled.CompiledStep`: the same compiled step for any loss (the BC recipe's
  ``compile``). Stock path: ``optimizer_step``, the BC recipe's ``compile=false``.
  Test: ``tests/fast/test_compiled_step.py``.
- :func:`~ilrl.fast.toolchain.resolve_compile`: the recipes' ``compile=auto`` (their default):
  compiled where the C++ toolchain works (checked once, the answer cached on disk), else eager
  with one line on stderr; inductor's cache kept in ilrl's cache folder between runs. Test:
  ``tests/fast/test_toolchain.py``.
- :class:`~ilrl.fast.sac.DirectSACLoss`: ``SACLoss.forward`` computed on the networks' tensors.
  Stock path: ``SACUpdater(direct=False)``. Test: ``tests/fast/test_sac_direct.py``.
- :class:`~ilrl.fast.iq_learn.DirectStateActionValue`, :class:`~ilrl.fast.iq_learn.DirectTanhNormalActor`,
  :class:`~ilrl.fast.iq_learn.PolyakPairs`: ``ContinuousIQLearnLoss``'s critic and actor calls on
  tensors and its target critics' Polyak step as one foreach lerp, bitwise the same. Stock path:
  ``ContinuousIQLearnLoss(direct=False)``. Test: ``tests/fast/test_iq_direct.py``.
- :class:`~ilrl.fast.targets.ForeachSoftUpdate`: ``SoftUpdate.step()``, the Polyak target update,
  as one foreach lerp. Stock path: ``SACUpdater(direct=False)``, ``TD3Updater(direct=False)``.
  Test: ``tests/fast/test_sac_direct.py``.
- :class:`~ilrl.fast.direct.DirectSampler`: a ``make_actor`` ``ProbabilisticActor`` under a
  collector's random interaction, its draws written out. Stock path:
  ``build_collector(..., direct_sampler=False)``. Test: ``tests/fast/test_direct_sampler.py``.
- :class:`~ilrl.fast.envs.LeanTransformedEnv`: TorchRL's ``TransformedEnv`` around ``make_env``'s
  gym and dm-control ``VectorGymEnv``, its empty transform stepped without the machinery. Stock
  path: ``make_env(..., lean=False)``. Test: ``tests/fast/test_lean_env.py``.
- :func:`~ilrl.fast.envs.lean_doors_step_and_maybe_reset`: ``DoorsEnv.step_and_maybe_reset``, a
  collector's per-step call, without ``EnvBase.step``'s and ``step_mdp``'s generic key handling
  (:func:`~ilrl.fast.envs.lean_step_and_maybe_reset`, which ``LeanTransformedEnv`` also takes).
  Stock path: ``DoorsEnv(lean=False)``. Test: ``tests/fast/test_lean_doors.py``.
- :func:`~ilrl.fast.replay.stored_index` and :func:`~ilrl.fast.replay.stored_rows`:
  ``buffer.sampler.sample`` and ``buffer.storage[index]`` in :func:`~ilrl.data.replay.stored_sample`,
  the random sampler's ``torch.randint`` drawn directly and the rows read from the storage's
  TensorDict. Stock path: ``stored_sample(..., direct=False)``. Test: ``tests/fast/test_replay.py``.

Helpers the fast paths share (:mod:`ilrl.fast.direct`): :func:`~ilrl.fast.direct.direct_network`
(the ``nn.Module`` inside a plain ``TensorDictModule``, or ``None`` for any other module),
:func:`~ilrl.fast.direct.module_outputs` / :func:`~ilrl.fast.direct.module_output` (what a
module writes, by its network called on the tensors where :func:`~ilrl.fast.direct.direct_network`
finds one, layer by layer where :func:`~ilrl.fast.direct.layer_calls` reads it as a stack of plain
layers, else by the module itself), and the sampling and
log-probabilities of TorchRL's ``TanhNormal`` and torch's ``Categorical`` written out op for op.
ilrl's own losses and reward transforms (``BCLoss``, ``DiscriminatorLoss``, the InfoGAIL and RIL-Co
losses, ``DiscriminatorReward``, ``MutualInformationBonus``, ``AIRLDiscriminator``) call their networks
through these helpers; they have no switch of their own, since a network is called directly only
where that is exactly what the ``TensorDictModule`` computes (``tests/fast/test_direct_calls.py``).

Not here, because they use TorchRL's public API only: :func:`~ilrl.data.replay.stored_sample`
(rows drawn by the buffer's own ``sampler.sample`` and read without the buffer's transform; only
its draw and its read from the storage's TensorDict, :mod:`ilrl.fast.replay`, are fast paths) and
:func:`~ilrl.data.rows.gather_rows` (``td[index]`` by ``index_select``, ``tests/data/test_rows.py``).
``ilrl.envs.vector.VectorGymEnv`` is an environment of its own, not a replacement of a TorchRL
path, and stays with the environments: it gives the TensorDicts of TorchRL's ``GymWrapper`` +
``DoubleToFloat`` + ``StepCounter`` (``ilrl.envs.vector.torchrl_vector_env``,
``tests/envs/test_vector.py``) and builds its step's TensorDict with ``TensorDict._new_unsafe``.

The names below import on first use, so that ``ilrl.modules``, ``ilrl.envs`` and ``ilrl.data`` can
read the submodules they need while they are being imported themselves.
"""

from __future__ import annotations

import importlib

_EXPORTS = {
    "CompiledPPOStep": "ilrl.fast.compiled",
    "CompiledStep": "ilrl.fast.compiled",
    "DirectPPOLoss": "ilrl.fast.ppo",
    "DirectSACLoss": "ilrl.fast.sac",
    "DirectSampler": "ilrl.fast.direct",
    "DirectStateActionValue": "ilrl.fast.iq_learn",
    "DirectTanhNormalActor": "ilrl.fast.iq_learn",
    "ForeachSoftUpdate": "ilrl.fast.targets",
    "LeanTransformedEnv": "ilrl.fast.envs",
    "PolyakPairs": "ilrl.fast.iq_learn",
    "lean_doors_step_and_maybe_reset": "ilrl.fast.envs",
    "lean_step_and_maybe_reset": "ilrl.fast.envs",
    "direct_network": "ilrl.fast.direct",
    "layer_calls": "ilrl.fast.direct",
    "module_output": "ilrl.fast.direct",
    "module_outputs": "ilrl.fast.direct",
    "parameter_module": "ilrl.fast.direct",
    "resolve_compile": "ilrl.fast.toolchain",
    "run_layer_calls": "ilrl.fast.direct",
    "stored_index": "ilrl.fast.replay",
    "stored_rows": "ilrl.fast.replay",
    "toolchain_problem": "ilrl.fast.toolchain",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str):
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'ilrl.fast' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted({*globals(), *_EXPORTS})
