"""``python -m striptheory ...``: the ``striptheory`` command line."""

from striptheory.cli import run_command_line

run_command_line()
