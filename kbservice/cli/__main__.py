"""`python -m kbservice.cli` runs the `soho` command line."""

from kbservice.cli import main

# The robot simulation's child process (multiprocessing, spawn) imports this module again as
# `__mp_main__`: it must not run the command line a second time.
if __name__ == "__main__":
    raise SystemExit(main())
