"""kbservice: the `soho` command line, the cell's HTTP service and the wiring of a running cell.

    from kbservice import Settings, create_app
    app = create_app(Settings(data_dir="cell-data"))   # then: uvicorn.run(app)

The app factory is imported lazily so the command line starts without loading FastAPI.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from kbservice.api.app import create_app
    from kbservice.settings import Settings

__all__ = ["Settings", "create_app"]


def __getattr__(name: str) -> Any:
    if name == "create_app":
        from kbservice.api.app import create_app

        return create_app
    if name == "Settings":
        from kbservice.settings import Settings

        return Settings
    raise AttributeError(f"module 'kbservice' has no attribute {name!r}")
