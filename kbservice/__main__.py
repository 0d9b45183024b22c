"""`python -m kbservice` runs the `soho` command line."""

from kbservice.cli import main

raise SystemExit(main())
