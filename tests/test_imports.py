"""The modules where ilrl's layers and its fast paths meet import first in a fresh interpreter: an
import cycle shows only in the order that hits it."""

import ast
import subprocess
import sys
from graphlib import CycleError, TopologicalSorter
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# The modules where the fast paths and the layers meet (each import costs a fresh interpreter).
FIRST_IMPORTS = ["ilrl.envs", "ilrl.modules", "ilrl.data", "ilrl.objectives", "ilrl.evaluation", "ilrl.experts",
                 "ilrl.fast.direct", "ilrl.fast.envs", "ilrl.fast.replay", "ilrl.fast.sac"]


@pytest.mark.parametrize("module", FIRST_IMPORTS)
def test_imports_first_in_a_fresh_interpreter(module):
    done = subprocess.run([sys.executable, "-c", f"import {module}"], cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-3000:]


def _subpackage_imports() -> dict[str, set[str]]:
    """Which of ilrl's subpackages (or top-level modules) each one imports when it is imported:
    module-level imports only (those inside functions run later, and break no import order)."""
    graph: dict[str, set[str]] = {}
    for path in (ROOT / "ilrl").rglob("*.py"):
        parts = path.relative_to(ROOT / "ilrl").with_suffix("").parts
        name = parts[0]
        targets = graph.setdefault(name, set())
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, ast.Import):
                modules = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and not node.level:
                modules = [node.module or ""]
            else:
                continue
            targets.update(m.split(".")[1] for m in modules if m.startswith("ilrl.") and m.split(".")[1] != name)
    return graph


def test_the_subpackages_import_each_other_without_a_circle():
    # ilrl.fast is the one package across the layers: each of its modules sits beside the layer it
    # speeds up (fast.replay under data's buffers, fast.envs over envs, fast.direct, fast.sac and
    # fast.ppo over modules and objectives), so it is left out of the layering
    graph = {name: targets - {"fast"} for name, targets in _subpackage_imports().items() if name != "fast"}
    try:
        order = list(TopologicalSorter(graph).static_order())
    except CycleError as error:
        raise AssertionError(f"import circle between subpackages: {error.args[1]}") from None
    # the layers of the architecture, bottom first
    assert order.index("data") < order.index("envs") < order.index("evaluation") < order.index("imitation")
    assert order.index("modules") < order.index("objectives") < order.index("rewards") < order.index("imitation")
