"""The recipes' ``compile`` switch: ``auto`` (their default), ``true`` or ``false``, resolved once
per run by :func:`resolve_compile`.

``torch.compile``'s CPU backend (inductor) writes C++ and builds it with the machine's C++ compiler
(``g++`` unless ``CXX`` names another), so a compiled step needs a compiler that works, with the
OpenMP headers inductor includes. ``auto`` compiles when one does and runs the eager step otherwise,
saying so in one line on stderr; ``true`` compiles or stops with an error naming the compiler it
tried; ``false`` runs the eager step (the stock path). ``ILRL_COMPILE=0`` in the environment makes
``auto`` mean ``false`` without a message (the test suite sets it, so that its many short runs do
not compile); ``true`` still compiles.

Whether the compiler works is checked once (:func:`toolchain_problem`: a one-line function compiled
by inductor with an empty cache) and the answer kept in ``<cache>/toolchain.json``, keyed on the
compiler's path and file, torch's version and the Python executable, so that a later run reads it
instead of compiling again.

The cache folder (:func:`cache_dir`) is ``$ILRL_CACHE_DIR``, else ``$XDG_CACHE_HOME/ilrl``, else
``~/.cache/ilrl``. When a step compiles, inductor's own cache (compiled kernels and the FX graph
cache) goes to ``<cache>/torchinductor`` unless ``TORCHINDUCTOR_CACHE_DIR`` names a folder of the
user's own, so that it outlives the temporary folder torch uses by default and a recipe's later
runs reuse the first run's kernels instead of building them again.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path


def cache_dir() -> Path:
    """ilrl's cache folder: ``$ILRL_CACHE_DIR``, else ``$XDG_CACHE_HOME/ilrl``, else ``~/.cache/ilrl``.

    Example:
        >>> import os
        >>> os.environ["ILRL_CACHE_DIR"] = "/some/where"
        >>> str(cache_dir())
        '/some/where'
        >>> del os.environ["ILRL_CACHE_DIR"]
    """
    if os.environ.get("ILRL_CACHE_DIR"):
        return Path(os.environ["ILRL_CACHE_DIR"]).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "ilrl"


def keep_inductor_cache() -> str:
    """Point inductor's cache at ``<cache_dir()>/torchinductor`` unless ``TORCHINDUCTOR_CACHE_DIR``
    names a folder other than torch's default (which torch writes into the variable when it is
    first imported); returns the folder in use."""
    from torch._inductor.runtime.cache_dir_utils import default_cache_dir

    current = os.environ.get("TORCHINDUCTOR_CACHE_DIR")
    if not current or os.path.abspath(current) == os.path.abspath(default_cache_dir()):
        os.environ["TORCHINDUCTOR_CACHE_DIR"] = str(cache_dir() / "torchinductor")
    return os.environ["TORCHINDUCTOR_CACHE_DIR"]


def cpp_compiler() -> str | None:
    """The C++ compiler inductor calls (``CXX`` when set, else ``g++``; ``clang++`` on macOS), or
    ``None`` when it finds none that runs."""
    from torch._inductor import cpp_builder

    try:
        return cpp_builder.get_cpp_compiler()
    except Exception:  # noqa: BLE001 - InvalidCxxCompiler, or a platform's own check failing
        return None


def _wanted_compilers() -> str:
    from torch._inductor import config

    names = config.cpp.cxx if isinstance(config.cpp.cxx, (list, tuple)) else (config.cpp.cxx,)
    return ", ".join(repr(name) for name in names if name) or "none"


def _probe_function(x):
    return (x * 2.0).sum()


def _probe() -> str | None:
    """Compile a function with a reduction (an OpenMP C++ kernel) with inductor, in this process
    and with an empty cache so that the compiler really runs; ``None`` if the compiled function
    returns the right value, else the error's first line."""
    import torch
    from torch._inductor.runtime.cache_dir_utils import temporary_cache_dir

    with tempfile.TemporaryDirectory(prefix="ilrl-toolchain-") as scratch, temporary_cache_dir(scratch):
        try:
            compiled = torch.compile(_probe_function, backend="inductor", dynamic=False)
            value = compiled(torch.ones(64)).item()
        except Exception as error:  # noqa: BLE001 - any failure to compile means: no working toolchain
            lines = str(error).strip().splitlines()
            return f"compiling a test function failed: {type(error).__name__}: {lines[0] if lines else ''}".strip()
    return None if value == 128.0 else f"a compiled test function returned {value}, not 128"


def _key(path: str) -> str:
    import torch

    stat = os.stat(path)
    fields = [path, str(stat.st_size), str(int(stat.st_mtime)), torch.__version__, sys.executable]
    return hashlib.sha256("\n".join(fields).encode()).hexdigest()[:16]


def toolchain_problem() -> str | None:
    """Why ``torch.compile`` cannot build CPU kernels here, or ``None`` when it can: the compiler
    is looked up on ``PATH`` on every call; whether it works is checked by compiling a test
    function once and read from ``<cache_dir()>/toolchain.json`` afterwards."""
    compiler = cpp_compiler()
    path = shutil.which(compiler) if compiler is not None else None
    if path is None:
        return f"no C++ compiler that runs (looked for {_wanted_compilers()}; set CXX to name another)"
    path = os.path.realpath(path)
    record = cache_dir() / "toolchain.json"
    try:
        known = json.loads(record.read_text())
    except (OSError, ValueError):
        known = {}
    key = _key(path)
    if not isinstance(known, dict) or not isinstance(known.get(key), dict):
        problem = _probe()
        known = {**(known if isinstance(known, dict) else {}),
                 key: {"compiler": path, "problem": problem}}
        try:
            record.parent.mkdir(parents=True, exist_ok=True)
            partial = record.with_suffix(f".tmp{os.getpid()}")
            partial.write_text(json.dumps(known, indent=1))
            partial.replace(record)
        except OSError:
            pass  # an unwritable cache only means checking again next time
    problem = known[key]["problem"]
    return None if problem is None else f"the C++ compiler {path} does not work ({problem})"


# BC's compiled update repays its compilation from about this many updates on (BENCHMARKS.md,
# "Compilation end to end": slower at 2,000 updates, 1.21x faster at 20,000, compilation included).
BC_AUTO_MIN_UPDATES = 20_000


def resolve_compile(setting, name: str = "compile", unsupported: str | None = None, *, repays: bool = True) -> bool:
    """Whether a run compiles its step, from its ``compile`` setting (``name``: the config key, for
    the messages): ``False``: no; ``True``: yes, or :class:`~ilrl.config.ConfigError` naming the
    compiler when :func:`toolchain_problem` finds one; ``"auto"``: yes when the toolchain works and
    the run is long enough to repay the compilation (``repays``), else no (one line on stderr
    when the toolchain is what is missing; no line and no check with ``ILRL_COMPILE=0`` or when
    the run is too short). When the answer is yes, inductor's cache is kept in ilrl's cache
    folder (:func:`keep_inductor_cache`).

    ``unsupported``: why this run's step has no compiled form (an optimizer other than a plain
    Adam, say), or ``None``: then ``"auto"`` means no, quietly, and ``True`` raises ``ValueError``
    with that reason. ``repays``: the caller's estimate, e.g. ``updates >= BC_AUTO_MIN_UPDATES``;
    ``True`` compiles whatever it says.

    Example:
        >>> resolve_compile(False)
        False
        >>> resolve_compile("yes", "ppo.compile")
        Traceback (most recent call last):
        ...
        ilrl.config.ConfigError: ppo.compile: must be auto, true or false, got 'yes'
    """
    from ilrl.config import ConfigError

    if setting is False:
        return False
    if setting is not True and setting != "auto":
        raise ConfigError(f"{name}: must be auto, true or false, got {setting!r}", [name])
    if unsupported is not None:
        if setting is True:
            raise ValueError(f"{name}=true: {unsupported}")
        return False
    if setting == "auto" and (not repays or os.environ.get("ILRL_COMPILE", "").strip().lower()
                              in ("0", "false", "no", "off")):
        return False
    problem = toolchain_problem()
    if problem is not None:
        if setting is True:
            raise ConfigError(f"{name}=true needs a working C++ compiler for torch.compile: {problem}; "
                              f"install one (e.g. g++) or set {name}=false", [name])
        print(f"ilrl: {name}=auto runs eager steps: {problem}; {name}=false skips this check",
              file=sys.stderr, flush=True)
        return False
    keep_inductor_cache()
    return True
