"""Dependencies of the routes: the service, the authenticated user, role checks."""

from __future__ import annotations

from collections.abc import Awaitable, Callable
from typing import Annotated

from fastapi import Depends, Request
from fastapi.security import APIKeyCookie, HTTPAuthorizationCredentials, HTTPBearer

from kbservice.auth import Role, User
from kbservice.errors import ForbiddenError, UnauthorizedError
from kbservice.service import CellService

TOKEN_COOKIE = "soho_token"

_bearer = HTTPBearer(
    auto_error=False,
    description="the token from POST /api/auth/login, as `Authorization: Bearer <token>`",
)
_cookie = APIKeyCookie(
    name=TOKEN_COOKIE,
    auto_error=False,
    description="the same token as an HttpOnly cookie (browsers, SSE and WebSocket)",
)


async def get_service(request: Request) -> CellService:
    """Return the app's service."""
    service: CellService = request.app.state.service
    return service


ServiceDep = Annotated[CellService, Depends(get_service)]


async def request_token(
    bearer: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)],
    cookie: Annotated[str | None, Depends(_cookie)],
) -> str | None:
    """Return the session token from the Authorization header or the cookie."""
    if bearer is not None and bearer.credentials:
        return bearer.credentials
    return cookie or None


TokenDep = Annotated[str | None, Depends(request_token)]


def authenticate(service: CellService, token: str | None) -> User:
    """Return the user of `token`; UnauthorizedError without a valid one."""
    if not token:
        raise UnauthorizedError(
            "this route needs a session token",
            code="not-authenticated",
            hint="log in (POST /api/auth/login) and send `Authorization: Bearer <token>`",
        )
    return service.tokens.authenticate(token)


def authorize(service: CellService, token: str | None) -> User:
    """Return the user of `token` if they may use the cell: authenticated, and their one-time
    password (a demo user's, or one an administrator set) replaced by their own."""
    user = authenticate(service, token)
    if user.must_change_password:
        raise ForbiddenError(
            f"user {user.username!r} still has a one-time password: choose your own first",
            code="password-change-required",
            hint="POST /api/auth/password with the one-time password as current_password and "
            "a new password, then log in again (the web interface asks for it at login)",
        )
    return user


async def signed_in_user(service: ServiceDep, token: TokenDep) -> User:
    """Return the authenticated user, one-time password or not (to change it, log out, me)."""
    return authenticate(service, token)


async def current_user(service: ServiceDep, token: TokenDep) -> User:
    """Return the authenticated user with a password of their own (a SQLite read of a few µs:
    no thread hop needed)."""
    return authorize(service, token)


SignedInUser = Annotated[User, Depends(signed_in_user)]
CurrentUser = Annotated[User, Depends(current_user)]


def require_role(*roles: Role) -> Callable[[User], Awaitable[User]]:
    """Return a dependency that admits only users with one of `roles`."""
    names = " or ".join(r.value for r in roles)

    async def check(user: CurrentUser) -> User:
        if user.role not in roles:
            raise ForbiddenError(
                f"user {user.username!r} ({user.role.value}) may not do this: it needs the "
                f"role {names}",
                hint=f"log in as a user with the role {names}",
            )
        return user

    return check


async def client_address(request: Request) -> str:
    """Return the client's address (for the login throttle)."""
    return request.client.host if request.client else "unknown"
