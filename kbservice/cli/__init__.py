"""The `soho` command line: the edge where errors become messages and exit codes."""

from kbservice.cli.main import EXIT_INPUT_ERROR, EXIT_INTERNAL_ERROR, EXIT_OK, EXIT_VIOLATIONS, main

__all__ = ["EXIT_INPUT_ERROR", "EXIT_INTERNAL_ERROR", "EXIT_OK", "EXIT_VIOLATIONS", "main"]
