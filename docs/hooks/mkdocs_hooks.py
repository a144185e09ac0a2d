"""MkDocs hooks for ilrl's site: tolerate a short, explicit list of known docstring warnings.

``strict: true`` turns every warning into a failed build, which is what keeps the docs honest.
The docstrings listed in ``TOLERATED`` render acceptably but still make griffe or autorefs warn;
each entry names the file and the warning, so that no other warning is hidden. Remove an entry
once its docstring is fixed (the build reports entries that no longer match anything).
"""

from __future__ import annotations

import logging

# (file, fragment of the warning): both must appear in the message for it to be tolerated.
TOLERATED: list[tuple[str, str]] = []
LOGGERS = ("mkdocs.plugins.griffe", "mkdocs.plugins.mkdocs_autorefs._internal.references",
           "mkdocs.plugins.mkdocs_autorefs._internal.plugin")

_log = logging.getLogger("mkdocs.hooks.ilrl")


class _Tolerate(logging.Filter):
    def __init__(self) -> None:
        super().__init__()
        self.used: set[int] = set()

    def filter(self, record: logging.LogRecord) -> bool:
        if record.levelno < logging.WARNING:
            return True
        message = record.getMessage()
        for index, (path, fragment) in enumerate(TOLERATED):
            if path in message and fragment in message:
                self.used.add(index)
                return False
        return True


_FILTER = _Tolerate()


def _install() -> None:
    """Put the filter on griffe's logger and on every plugin logger that exists by now (a filter
    acts on the records of its own logger only, not on those of its children)."""
    names = {*LOGGERS, *(name for name in logging.Logger.manager.loggerDict if name.startswith("mkdocs.plugins."))}
    for name in sorted(names):
        logger = logging.getLogger(name)
        if _FILTER not in logger.filters:
            logger.addFilter(_FILTER)


def on_startup(**kwargs) -> None:
    _install()


def on_pre_build(**kwargs) -> None:
    _install()
    _FILTER.used.clear()


def on_post_build(**kwargs) -> None:
    unused = [TOLERATED[i] for i in range(len(TOLERATED)) if i not in _FILTER.used]
    if _FILTER.used:
        _log.info("tolerated known docstring warnings from %d entries of docs/hooks/mkdocs_hooks.py",
                  len(_FILTER.used))
    for path, fragment in unused:
        _log.info("docs/hooks/mkdocs_hooks.py: no warning matched (%s, %r); the entry can go", path, fragment)
