"""`soho users add | list | remove | reset-password`: the cell's accounts (in the data directory).

Safe while the server runs: the records database is SQLite in WAL mode. Passwords are read from
standard input with `--password-stdin`, else generated and printed once.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from kbservice.cli.main import EXIT_OK, CliError


def register(subparsers: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    """Add `soho users …`."""
    users = subparsers.add_parser(
        "users",
        help="manage the cell's users (workers, supervisors, integrators)",
        description="Accounts live in DATA_DIR/records.sqlite3 (default ./soho-data, or "
        "$SOHO_DATA_DIR). A worker account names the worker it is: an IRI, or the worker's "
        "id, name or label in the served ontology.",
    )
    actions = users.add_subparsers(dest="action", metavar="ACTION")
    actions.required = True

    add = actions.add_parser("add", help="create a user")
    add.add_argument("username")
    add.add_argument("--role", required=True, choices=("worker", "supervisor", "integrator"))
    add.add_argument("--worker", help="the worker this user is (required for --role worker)")
    _password_options(add)
    _data_dir_option(add)
    add.set_defaults(handler=_guarded(run_add))

    listing = actions.add_parser("list", help="list the users")
    listing.add_argument("--json", action="store_true")
    _data_dir_option(listing)
    listing.set_defaults(handler=_guarded(run_list))

    remove = actions.add_parser("remove", help="delete a user and revoke their tokens")
    remove.add_argument("username")
    _data_dir_option(remove)
    remove.set_defaults(handler=_guarded(run_remove))

    reset = actions.add_parser(
        "reset-password", help="set a new (one-time) password and revoke the user's tokens"
    )
    reset.add_argument("username")
    _password_options(reset)
    _data_dir_option(reset)
    reset.set_defaults(handler=_guarded(run_reset))


def _password_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--password-stdin",
        action="store_true",
        help="read the password from standard input (else one is generated and printed)",
    )


def _data_dir_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--data-dir", type=Path, help="data directory (default ./soho-data)")
    parser.add_argument("--cache-dir", type=Path, help="reasoning cache (to resolve --worker)")


def _guarded(handler: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
    def run(args: argparse.Namespace) -> int:
        from kbservice.errors import ServiceError

        try:
            return handler(args)
        except ServiceError as error:
            raise CliError(error.detail, hint=error.hint) from None

    return run


def _settings(args: argparse.Namespace) -> Any:
    from kbservice.settings import Settings

    overrides: dict[str, Any] = {}
    if args.data_dir is not None:
        overrides["data_dir"] = args.data_dir
    if getattr(args, "cache_dir", None) is not None:
        overrides["cache_dir"] = args.cache_dir
    return Settings(**overrides)


def _store(args: argparse.Namespace) -> Any:
    from kbservice.auth import UserStore
    from kbservice.store.database import Database

    settings = _settings(args)
    return UserStore(Database(settings.records_db, synchronous=settings.synchronous))


def _password(args: argparse.Namespace) -> tuple[str, bool]:
    """Return the password and whether it was generated (and must be changed)."""
    from kbservice.auth import generate_password

    if args.password_stdin:
        password = sys.stdin.readline().rstrip("\r\n")
        if not password:
            raise CliError("no password on standard input", hint="pipe the password in")
        return password, False
    return generate_password(), True


def _resolve_worker(args: argparse.Namespace, key: str) -> str:
    """Return the worker IRI `key` names (IRIs are taken as given)."""
    if "://" in key or key.startswith("urn:"):
        return key
    import soho
    from kbservice.cell.catalog import Catalog
    from kbservice.cell.knowledge import CellKnowledgeBase

    settings = _settings(args)
    files, _ = CellKnowledgeBase(settings).files_to_serve()
    kb = soho.load(files, cache_dir=settings.cache_dir)
    try:
        kb.reason(reasoner=settings.reasoner)
        return Catalog(kb.knowledge()).worker(key).iri
    finally:
        kb.close()


def run_add(args: argparse.Namespace) -> int:
    """Create a user; print a generated password once."""
    from kbservice.auth import Role

    role = Role(args.role)
    if role is Role.WORKER and not args.worker:
        raise CliError("a worker account needs --worker", hint="--worker worker_anna (or an IRI)")
    worker = _resolve_worker(args, args.worker) if args.worker else None
    password, generated = _password(args)
    user = _store(args).add(
        args.username, password, role=role, worker_iri=worker, must_change_password=generated
    )
    print(f"user {user.username} ({user.role.value}{', ' + worker if worker else ''}) created")
    if generated:
        print(f"one-time password: {password}")
    return EXIT_OK


def run_list(args: argparse.Namespace) -> int:
    """Print the users."""
    users = _store(args).all()
    if args.json:
        print(
            json.dumps(
                [
                    {
                        "username": u.username,
                        "role": u.role.value,
                        "worker": u.worker_iri,
                        "password_change_required": u.must_change_password,
                        "created_at": u.created_at,
                    }
                    for u in users
                ],
                indent=2,
            )
        )
        return EXIT_OK
    for user in users:
        flag = "  (one-time password)" if user.must_change_password else ""
        print(f"{user.username:<16} {user.role.value:<11} {user.worker_iri or '-'}{flag}")
    if not users:
        print("no users (soho serve creates demo users on its first start)")
    return EXIT_OK


def run_remove(args: argparse.Namespace) -> int:
    """Delete a user."""
    _store(args).remove(args.username)
    print(f"user {args.username} removed; their session tokens are revoked")
    return EXIT_OK


def run_reset(args: argparse.Namespace) -> int:
    """Set a new password (generated ones must be changed at the next login)."""
    password, generated = _password(args)
    _store(args).set_password(args.username, password, must_change=generated)
    print(f"password of {args.username} reset; their session tokens are revoked")
    if generated:
        print(f"one-time password: {password}")
    return EXIT_OK
