"""ilrl: imitation learning on TorchRL.

Algorithms are TorchRL ``LossModule``\\ s (:mod:`ilrl.objectives`), rewards learned from
discriminators are TorchRL transforms (:mod:`ilrl.rewards`), and the recipes under ``recipes/``
combine them with TorchRL environments, collectors and replay buffers.

``__version__`` is the single source of the package's version (``pyproject.toml`` reads it).

Importing ``ilrl`` sets ``MUJOCO_GL=egl`` on a Linux machine with no display (neither ``DISPLAY``
nor ``WAYLAND_DISPLAY`` set) when ``MUJOCO_GL`` is not already set, so that MuJoCo and dm-control
render off-screen on a headless machine. It has to happen here: dm-control reads ``MUJOCO_GL`` when it
is first imported, and every ilrl module that imports MuJoCo, gymnasium's MuJoCo envs or
dm-control runs after this file. Set ``MUJOCO_GL`` yourself (e.g. ``osmesa``) to choose another
backend, or import ``ilrl`` before ``mujoco`` and ``dm_control`` for this default to apply.

>>> import ilrl
>>> ilrl.__version__
'0.2.0'
"""

import os as _os
import sys as _sys

__version__ = "0.2.0"

if (
    _sys.platform.startswith("linux")
    and "MUJOCO_GL" not in _os.environ
    and not _os.environ.get("DISPLAY")
    and not _os.environ.get("WAYLAND_DISPLAY")
):
    _os.environ["MUJOCO_GL"] = "egl"

__all__ = ["__version__"]
