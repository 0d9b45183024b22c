"""Authentication and authorization: users, argon2 passwords, tokens, login throttling."""

from kbservice.auth.passwords import generate_password, hash_password, verify_password
from kbservice.auth.throttle import LoginThrottle
from kbservice.auth.tokens import IssuedToken, TokenStore
from kbservice.auth.users import Role, User, UserStore

__all__ = [
    "IssuedToken",
    "LoginThrottle",
    "Role",
    "TokenStore",
    "User",
    "UserStore",
    "generate_password",
    "hash_password",
    "verify_password",
]
