"""Project hygiene: the version in one place, ``python -m ilrl --version``, the LICENSE, and no
development history in the project's code and documentation."""

import importlib.metadata
import re
import subprocess
import sys
from pathlib import Path

import pytest

import ilrl

ROOT = Path(__file__).resolve().parents[1]

# What the documentation and code must not carry: session numbers, references to a design
# document outside the repository, and numbered source documents instead of their titles.
HISTORY = re.compile(r"session [0-9]|DESIGN\.md|source 00[0-9]", re.IGNORECASE)
SCANNED = ["README.md", "docs", "ilrl", "recipes", "benchmarks", "BENCHMARKS.md"]
TEXT_SUFFIXES = {".py", ".md", ".yaml", ".yml", ".txt", ".rst", ".toml", ".cfg", ".sh"}


def test_version_matches_installed_metadata():
    assert ilrl.__version__ == importlib.metadata.version("ilrl")


def test_python_m_ilrl_version_prints_it():
    result = subprocess.run([sys.executable, "-m", "ilrl", "--version"], capture_output=True, text=True,
                            check=True, cwd=ROOT)
    assert result.stdout.strip() == ilrl.__version__


def test_license_exists():
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("MIT License") and "the ilrl authors" in text


def scanned_files() -> list[Path]:
    files = []
    for name in SCANNED:
        path = ROOT / name
        if path.is_file():
            files.append(path)
        elif path.is_dir():
            files.extend(p for p in sorted(path.rglob("*")) if p.is_file() and p.suffix in TEXT_SUFFIXES
                         and not any(part.startswith(".") or part == "__pycache__" for part in p.relative_to(ROOT).parts))
    return files


def test_scanned_files_exist():
    names = {p.relative_to(ROOT).parts[0] for p in scanned_files()}
    assert {"README.md", "ilrl", "recipes", "benchmarks"} <= names


def test_no_development_history():
    offending = {}
    for path in scanned_files():
        text = path.read_text(errors="replace")
        count = len(HISTORY.findall(text))
        if count:
            offending[str(path.relative_to(ROOT))] = count
    listing = "\n".join(f"  {name}: {count}" for name, count in sorted(offending.items()))
    assert not offending, f"{HISTORY.pattern!r} in {len(offending)} files:\n{listing}"


# Also no machine-specific timings in docstrings and comments (BENCHMARKS.md holds the measurements).
HISTORY_AND_TIMINGS = re.compile(HISTORY.pattern + r"|on this (machine|CPU|host)|µs|microsecond", re.IGNORECASE)
# The library, the recipes, the examples and the benchmark scripts; each must stay at zero hits.
CLEAN = ["ilrl", "recipes", "examples", "benchmarks"]


@pytest.mark.parametrize("name", CLEAN)
def test_no_development_history_or_machine_timings_in(name):
    path = ROOT / name
    # (not under hidden folders: benchmarks/.venv-imitation is a virtual environment of other packages)
    files = [path] if path.is_file() else sorted(
        p for p in path.rglob("*.py")
        if "__pycache__" not in p.parts and not any(part.startswith(".") for part in p.relative_to(path).parts))
    assert files, f"{name} has no Python files"
    offending = {str(p.relative_to(ROOT)): [m.group(0) for m in HISTORY_AND_TIMINGS.finditer(p.read_text())]
                 for p in files}
    offending = {file: hits for file, hits in offending.items() if hits}
    assert not offending, f"{HISTORY_AND_TIMINGS.pattern!r} in {offending}"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the default applies on Linux only")
@pytest.mark.parametrize(("env", "expected"), [
    ({}, "egl"),                              # headless: ilrl picks EGL
    ({"MUJOCO_GL": "osmesa"}, "osmesa"),      # the user's choice is kept
    ({"DISPLAY": ":0"}, None),                # a display: MuJoCo picks its own backend
])
def test_import_sets_mujoco_gl_on_headless_linux(env, expected):
    import os

    base = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "DISPLAY", "WAYLAND_DISPLAY")}
    code = "import os, ilrl; print(os.environ.get('MUJOCO_GL'))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                            env={**base, **env})
    assert result.stdout.strip() == str(expected)
