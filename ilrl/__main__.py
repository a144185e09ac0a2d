"""``python -m ilrl``: the ``ilrl`` command (:func:`ilrl.cli.main`), plus ``--version``.

    python -m ilrl --version     # prints ilrl.__version__
    python -m ilrl list          # any ``ilrl`` subcommand
"""

from __future__ import annotations

import sys

import ilrl


def main(argv: list[str] | None = None) -> int:
    """Run ``ilrl`` with ``argv`` (default ``sys.argv[1:]``) and return its exit status;
    ``--version`` or ``-V`` as the first argument prints ``ilrl.__version__`` and returns 0."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] in (["--version"], ["-V"]):
        print(ilrl.__version__)
        return 0
    from ilrl.cli import main as cli_main

    return cli_main(argv)


if __name__ == "__main__":
    sys.exit(main())
