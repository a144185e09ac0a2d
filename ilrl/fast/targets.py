"""TorchRL's ``SoftUpdate.step()`` (the Polyak update of target networks) as one
``torch._foreach_lerp_`` over cached leaves (:class:`ForeachSoftUpdate`), what ``SACUpdater`` and
``TD3Updater`` run after each step by default. The stock path is ``SACUpdater(direct=False)`` /
``TD3Updater(direct=False)``: ``SoftUpdate.step()`` itself, which walks the loss's TensorDicts for
the same lerp on each leaf. ``tests/fast/test_sac_direct.py`` checks the targets are bitwise
equal after several steps. It reads ``SoftUpdate``'s private ``_target_names`` /
``_source_names`` and the loss's ``_modules``, and calls ``torch._foreach_lerp_``.
"""

from __future__ import annotations

import torch
from torchrl.objectives import LossModule, SoftUpdate


class ForeachSoftUpdate:
    """``soft_update.step()`` on ``loss``'s targets: target ← target + (1 - eps)(source - target),
    as one ``torch._foreach_lerp_``. The (target, source) leaves are collected on the first
    :meth:`step` and again whenever the loss's target tensors have been replaced; while they cannot
    be collected (lazy parameters still uninitialised, an unexpected layout) it calls
    ``soft_update.step()`` itself."""

    def __init__(self, loss: LossModule, soft_update: SoftUpdate):
        self.loss = loss
        self.soft_update = soft_update
        self._pairs: tuple[list[torch.Tensor], list[torch.Tensor]] | None = None

    def step(self) -> None:
        pairs = self._pairs
        if pairs is None or pairs[0][0] is not self._first_target():
            pairs = self._pairs = self._collect_pairs()
        if pairs is None:  # lazy parameters still uninitialised, or an unexpected layout
            self.soft_update.step()
            return
        with torch.no_grad():
            torch._foreach_lerp_(pairs[0], pairs[1], 1 - self.soft_update.eps)

    def _first_target(self) -> torch.Tensor | None:
        params = self.loss._modules.get(self.soft_update._target_names[0])
        if params is None:
            return None
        return params.get(next(iter(params.keys(True, True))))

    def _collect_pairs(self) -> tuple[list[torch.Tensor], list[torch.Tensor]] | None:
        targets, sources = [], []
        for target_name, source_name in zip(self.soft_update._target_names, self.soft_update._source_names):
            target_params = self.loss._modules.get(target_name)
            if target_params is None or getattr(target_params, "uninitialized_keys", None):
                return None
            source_params = getattr(self.loss, source_name)
            for key in target_params.keys(True, True):
                target, source = target_params.get(key), source_params.get(key)
                if target.requires_grad or target.shape != source.shape:
                    return None
                targets.append(target)
                sources.append(source)
        return (targets, sources) if targets else None
