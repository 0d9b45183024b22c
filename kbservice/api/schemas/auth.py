"""Login, logout, password change and the current user."""

from __future__ import annotations

from datetime import datetime

from pydantic import Field

from kbservice.api.schemas.common import Input, Public, Ref
from kbservice.auth import Role


class LoginCreate(Input):
    """Credentials."""

    username: str = Field(min_length=1, max_length=64)
    password: str = Field(min_length=1, max_length=1024)


class PasswordUpdate(Input):
    """A password change by its owner."""

    current_password: str = Field(min_length=1, max_length=1024)
    new_password: str = Field(min_length=1, max_length=1024)


class UserPublic(Public):
    """A user as the API shows them (never a hash)."""

    username: str
    role: Role
    worker: Ref | None = Field(description="the worker this user is (role worker)")
    password_change_required: bool = Field(
        description="the password is a one-time password: change it (POST /api/auth/password)"
    )


class SessionToken(Public):
    """A new session token; also set as the HttpOnly cookie `soho_token`."""

    token: str
    token_type: str = "bearer"
    expires_at: datetime
    user: UserPublic


class Done(Public):
    """An acknowledgement."""

    ok: bool = True
    detail: str = ""
