"""The app's server (`bash workbook.sh app`): Voila as it is, less one traceback in its log.

When a reader closes the page while its kernel is still sending, jupyter_server hands the message to
tornado's `WebSocketHandler.write_message` without awaiting what that returns; the closed socket fails
it with `WebSocketClosedError`, and asyncio logs "Task exception was never retrieved" with a traceback
when the task is collected (voila-dashboards/voila#237, tornado#3359).  Nothing is lost (the page is
gone), but a log that shows tracebacks on every closed page hides the ones that matter.
`ClosedPageFilter` drops exactly these records from the `asyncio` logger; everything else, other
exceptions of that logger included, is logged as before.

    python app/voila_server.py [voila's arguments]

It runs outside the package (the server needs none of it) and takes its own folder off the path, where
`jupyter/` holds the app's template, not a module.
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

__all__ = ["ClosedPageFilter", "install", "main"]

#: The messages asyncio's default exception handler gives an exception nobody retrieved.
UNRETRIEVED = ("Task exception was never retrieved", "Future exception was never retrieved")


class ClosedPageFilter(logging.Filter):
    """False (drop) for asyncio's "... exception was never retrieved" records whose exception is
    tornado's `WebSocketClosedError`: a message sent to a page already closed."""

    def filter(self, record: logging.LogRecord) -> bool:
        from tornado.websocket import WebSocketClosedError

        exc = record.exc_info[1] if record.exc_info else None
        return not (isinstance(exc, WebSocketClosedError) and str(record.msg).startswith(UNRETRIEVED))


def install() -> ClosedPageFilter:
    """Put a `ClosedPageFilter` on the asyncio logger (once) and return it."""
    logger = logging.getLogger("asyncio")
    for existing in logger.filters:
        if isinstance(existing, ClosedPageFilter):
            return existing
    logger.addFilter(new := ClosedPageFilter())
    return new


def main(argv: list[str] | None = None) -> int:
    """Voila with `ClosedPageFilter` on the asyncio logger; argv: Voila's arguments (default: the command
    line's)."""
    install()
    sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != HERE]
    from voila.app import Voila

    Voila.launch_instance(argv=sys.argv[1:] if argv is None else argv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
