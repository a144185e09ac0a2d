"""The documentation site: ``mkdocs build --strict`` passes, every page of the navigation exists, and
each API page documents every public name of its package."""

from __future__ import annotations

import ast
import importlib
import importlib.util
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
# The API pages: docs/api/<name>.md documents ilrl.<name>.
API_PACKAGES = ["objectives", "rewards", "data", "envs", "modules", "collectors", "evaluation", "rl", "imitation", "reproduce",
                "experts", "tabular", "config", "run"]
DOCS_TOOLS = ("mkdocs", "material", "mkdocstrings", "mkdocstrings_handlers.python")


def _missing_tools() -> list[str]:
    return [name for name in DOCS_TOOLS if importlib.util.find_spec(name.split(".")[0]) is None
            or importlib.util.find_spec(name) is None]


needs_mkdocs = pytest.mark.skipif(bool(_missing_tools()), reason=f"the docs tools are not installed "
                                  f"({', '.join(_missing_tools())}): pip install -e '.[docs]'")


def nav_pages(nav) -> list[str]:
    """The Markdown files of an mkdocs ``nav`` (nested lists of ``{title: path or list}``)."""
    pages = []
    for item in nav:
        values = item.values() if isinstance(item, dict) else [item]
        for value in values:
            pages.extend(nav_pages(value) if isinstance(value, list) else [value])
    return pages


def mkdocs_config() -> dict:
    # mkdocs.yml uses no custom YAML tags, so the plain loader reads it.
    return yaml.safe_load((ROOT / "mkdocs.yml").read_text())


def public_names(module_name: str) -> list[str]:
    """``__all__``, or for a module without one, the names its source defines at top level
    (functions, classes and assignments not starting with ``_``)."""
    module = importlib.import_module(module_name)
    if hasattr(module, "__all__"):
        return list(module.__all__)
    tree = ast.parse(Path(module.__file__).read_text())
    names = []
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            names.append(node.name)
        elif isinstance(node, ast.Assign):
            names.extend(target.id for target in node.targets if isinstance(target, ast.Name))
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.append(node.target.id)
    return [name for name in names if not name.startswith("_")]


def anchors_for(module_name: str, name: str) -> list[str]:
    """The HTML ids a documented ``module.name`` may have: its exported path, or its defining path
    (for a function that shares its name with the submodule defining it)."""
    anchors = [f"{module_name}.{name}"]
    obj = getattr(importlib.import_module(module_name), name)
    defined_in, qualname = getattr(obj, "__module__", None), getattr(obj, "__qualname__", None)
    if isinstance(defined_in, str) and isinstance(qualname, str):
        anchors.append(f"{defined_in}.{qualname}")
    return anchors


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    """The site, built once with ``mkdocs build --strict`` (no time limit: the build's speed is not tested)."""
    if missing := _missing_tools():
        pytest.skip(f"the docs tools are not installed ({', '.join(missing)}): pip install -e '.[docs]'")
    out = tmp_path_factory.mktemp("site")
    result = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(out)], cwd=ROOT,
                            capture_output=True, text=True)
    assert result.returncode == 0, f"mkdocs build --strict failed:\n{result.stdout}\n{result.stderr}"
    return out


@needs_mkdocs
def test_strict_build_passes(site):
    assert (site / "index.html").is_file()
    assert (site / "api" / "objectives" / "index.html").is_file()


def test_every_nav_page_exists():
    pages = nav_pages(mkdocs_config()["nav"])
    assert "index.md" in pages and len(pages) == len(set(pages))
    missing = [page for page in pages if not (DOCS / page).is_file()]
    assert not missing, f"pages in mkdocs.yml's nav that do not exist under docs/: {missing}"


def test_every_api_package_has_a_page_in_the_nav():
    pages = set(nav_pages(mkdocs_config()["nav"]))
    assert {f"api/{name}.md" for name in API_PACKAGES} <= pages


@needs_mkdocs
def test_every_nav_page_is_built(site):
    for page in nav_pages(mkdocs_config()["nav"]):
        built = site / ("index.html" if page == "index.md" else Path(page).with_suffix("") / "index.html")
        assert built.is_file(), f"{page} was not built ({built})"


@needs_mkdocs
@pytest.mark.parametrize("package", API_PACKAGES)
def test_api_page_documents_every_public_name(site, package):
    module_name = f"ilrl.{package}"
    html = (site / "api" / package / "index.html").read_text()
    names = public_names(module_name)
    assert names, f"{module_name} has no public names"
    missing = [name for name in names
               if not any(f'id="{anchor}"' in html for anchor in anchors_for(module_name, name))]
    assert not missing, f"docs/api/{package}.md does not document {module_name}.{{{', '.join(missing)}}}"


def _griffe_extension():
    pytest.importorskip("griffe", reason="griffe comes with mkdocstrings-python: pip install -e '.[docs]'")
    spec = importlib.util.spec_from_file_location("griffe_ilrl", DOCS / "hooks" / "griffe_ilrl.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_griffe_extension_turns_rst_tables_into_markdown():
    ext = _griffe_extension()
    text = "Intro.\n\n=====  =====\nname   value\n=====  =====\n``a``  1 | 2\nb      two words\n=====  =====\n\nAfter."
    assert ext.rst_tables_to_markdown(text) == (
        "Intro.\n\n| name | value |\n| --- | --- |\n| ``a`` | 1 \\| 2 |\n| b | two words |\n\nAfter.")
    headless = "====  ====\nx     y\n====  ====\n"
    assert ext.rst_tables_to_markdown(headless) == "|  |  |\n| --- | --- |\n| x | y |\n"
    assert ext.rst_tables_to_markdown("a\n====\n") == "a\n====\n"  # a heading underline, not a table


def test_griffe_extension_reads_example_sections_and_sphinx_roles():
    ext = _griffe_extension()
    import griffe

    module = griffe.Module("pkg")
    function = griffe.Function("f", parent=module)
    module.set_member("f", function)
    text = ext.rewrite("Uses :class:`~pkg.sub.Thing` and :func:`helper`.\n\nExample:\n    >>> 1\n    1", function)
    assert "Examples:\n    >>> 1" in text
    assert '<autoref identifier="pkg.sub.Thing" optional><code>Thing</code></autoref>' in text
    assert '<autoref identifier="pkg.helper" optional><code>helper</code></autoref>' in text
