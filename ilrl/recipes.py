"""Finding and running the recipe scripts under ``recipes/<algo>/`` from Python (the ``ilrl``
command and the main job): a recipe's ``train(cfg)`` is called with its hydra config composed
with overrides, exactly as ``python recipes/<algo>/<script>.py key=value`` would."""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path
from types import ModuleType

from omegaconf import DictConfig


def recipes_root() -> Path:
    """``$ILRL_RECIPES`` or the ``recipes/`` folder of the source checkout (``pip install -e .``)."""
    root = Path(os.environ.get("ILRL_RECIPES", Path(__file__).resolve().parents[1] / "recipes"))
    if not root.is_dir():
        raise FileNotFoundError(f"no recipes folder at {root}: install ilrl with `pip install -e .` or set ILRL_RECIPES")
    return root


def available_recipes() -> dict[str, Path]:
    """Recipe name -> script: every ``recipes/<algo>/<name>.py`` beside a ``config.yaml`` that
    defines ``train(cfg)`` (sweeps and tables over a recipe, such as ``rilco/compare.py``, do not).
    A script reads ``<name>.yaml`` beside it when there is one (a folder whose scripts need
    different defaults, such as ``sqil/sqil_dqn.py`` on Doors beside ``sqil_sac.py`` on MuJoCo),
    else the folder's ``config.yaml`` (:func:`recipe_config`)."""
    found = {}
    for config in sorted(recipes_root().glob("*/config.yaml")):
        for script in sorted(config.parent.glob("*.py")):
            if "\ndef train(" in script.read_text():
                found[script.stem] = script
    return found


def recipe_config(script: Path) -> Path:
    """The config file a recipe script reads: ``<script>.yaml`` beside it, else ``config.yaml``."""
    own = script.with_suffix(".yaml")
    return own if own.is_file() else script.parent / "config.yaml"


def load_script(path: Path, module_name: str) -> ModuleType:
    """The Python file at ``path`` imported as a module (recipe scripts are not a package)."""
    spec = importlib.util.spec_from_file_location(module_name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def load_recipe(name: str) -> ModuleType:
    recipes = available_recipes()
    if name not in recipes:
        raise KeyError(f"unknown recipe {name!r}; available: {sorted(recipes)}")
    return load_script(recipes[name], f"ilrl_recipe_{name}")


def compose_config(name: str, overrides: list[str] | tuple = ()) -> DictConfig:
    """The recipe's ``config.yaml`` with hydra-style ``key=value`` overrides applied."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    config = recipe_config(available_recipes()[name])
    GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(config.parent.resolve()), version_base="1.3"):
        return compose(config_name=config.stem, overrides=list(overrides))


def run_recipe(name: str, overrides: list[str] | tuple = ()) -> dict:
    """Run recipe ``name`` in this process; returns its final metrics (``metrics.json``)."""
    return load_recipe(name).train(compose_config(name, overrides))


def print_result(metrics: dict) -> None:
    """A recipe's last line: its final return and where its run folder is."""
    print(f"return {metrics['return_mean']:.2f} ± {metrics['return_std']:.2f}  ->  {metrics['run_dir']}")
