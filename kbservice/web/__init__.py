"""The worker interface: a static web app (plain ES modules, no build step) the service serves.

Everything the page needs is under `static/`: no CDN, no web fonts, no external scripts (the
cell network is closed). `mount_web_app` puts it on an app; the page talks to the API under
`/api` with the session cookie that `POST /api/auth/login` sets.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import Response
from fastapi.staticfiles import StaticFiles
from starlette.types import Scope

#: The page may load and connect to its own origin only (and draw data: images, the beep is
#: synthesized): a compromised ontology text can never pull in a script from elsewhere.
CONTENT_SECURITY_POLICY = (
    "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
    "connect-src 'self'; media-src 'self'; object-src 'none'; base-uri 'none'; "
    "form-action 'self'; frame-ancestors 'none'"
)
#: Revalidate on every load (ETag): an upgraded service never runs with yesterday's modules.
CACHE_CONTROL = "no-cache"


def static_root() -> Path:
    """Return the folder the interface's files are served from."""
    return Path(str(resources.files("kbservice.web") / "static"))


class _StaticFiles(StaticFiles):
    """Static files with the interface's cache policy and the CSP."""

    async def get_response(self, path: str, scope: Scope) -> Response:
        response = await super().get_response(path, scope)
        response.headers.setdefault("cache-control", CACHE_CONTROL)
        response.headers.setdefault("content-security-policy", CONTENT_SECURITY_POLICY)
        return response


def mount_web_app(app: FastAPI) -> None:
    """Serve the worker interface on `app`: the page at `/`, its files under `/static/`."""
    root = static_root()
    page = (root / "index.html").read_bytes()

    @app.get("/", include_in_schema=False)
    def worker_interface() -> Response:
        return Response(
            page,
            media_type="text/html; charset=utf-8",
            headers={
                "cache-control": CACHE_CONTROL,
                "content-security-policy": CONTENT_SECURITY_POLICY,
            },
        )

    app.mount("/static", _StaticFiles(directory=str(root)), name="worker-interface")


__all__ = ["CONTENT_SECURITY_POLICY", "mount_web_app", "static_root"]
