"""TorchRL's storage messages, quiet by default.

TorchRL logs ``Initialized LazyMemmapStorage with ... shape`` (and the same for
``LazyTensorStorage``) at INFO on its ``torchrl`` logger each time a storage receives its first
data: four lines per demonstration load, dozens in a sweep. Importing :mod:`ilrl.data` hides
exactly those messages with a filter on that logger; every other TorchRL message, and TorchRL's
level, stay as they are. Setting TorchRL's own ``RL_LOGGING_LEVEL`` environment variable (e.g.
``RL_LOGGING_LEVEL=INFO``) leaves the messages to that level, and
``quiet_storage_logs(False)`` shows them again from Python.
"""

from __future__ import annotations

import logging
import os

STORAGE_MESSAGES = ("Initialized LazyMemmapStorage", "Initialized LazyTensorStorage")


class _StorageMessages(logging.Filter):
    """Drops TorchRL's INFO storage-initialisation messages, passes every other record."""

    def filter(self, record: logging.LogRecord) -> bool:
        return not (record.levelno == logging.INFO and str(record.msg).startswith(STORAGE_MESSAGES))


_FILTER = _StorageMessages()


def quiet_storage_logs(quiet: bool = True) -> None:
    """Hide (``quiet=True``) or show TorchRL's ``Initialized Lazy...Storage`` INFO messages.

    Example:
        >>> import logging
        >>> quiet_storage_logs()
        >>> _FILTER in logging.getLogger("torchrl").filters
        True
        >>> quiet_storage_logs(False)
        >>> _FILTER in logging.getLogger("torchrl").filters
        False
        >>> quiet_storage_logs()
    """
    logger = logging.getLogger("torchrl")
    if quiet:
        logger.addFilter(_FILTER)  # adding it twice keeps one
    else:
        logger.removeFilter(_FILTER)


if "RL_LOGGING_LEVEL" not in os.environ:
    quiet_storage_logs()
