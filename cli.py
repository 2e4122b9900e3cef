"""Source-checkout launcher: ``python cli.py ...`` is ``striptheory ...``.

The command line lives in :mod:`striptheory.cli` (the installed ``striptheory`` entry point and
``python -m striptheory``); this file only re-exports it, so ``import cli`` keeps working in the tests.
It is not installed.
"""

from striptheory.cli import build_parser, main, run_command_line

__all__ = ["build_parser", "main"]

if __name__ == "__main__":
    run_command_line()
