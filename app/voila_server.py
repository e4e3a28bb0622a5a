"""The app's server (`bash workbook.sh app`): Voila as it is, less one traceback in its log, and with
its preheated kernels counted active from the moment a page takes one.

When a reader closes the page while its kernel is still sending, jupyter_server hands the message to
tornado's `WebSocketHandler.write_message` without awaiting what that returns; the closed socket fails
it with `WebSocketClosedError`, and asyncio logs "Task exception was never retrieved" with a traceback
when the task is collected (voila-dashboards/voila#237, tornado#3359).  Nothing is lost (the page is
gone), but a log that shows tracebacks on every closed page hides the ones that matter.
`ClosedPageFilter` drops exactly these records from the `asyncio` logger; everything else, other
exceptions of that logger included, is logged as before.

    python app/voila_server.py [voila's arguments]

With `preheat_kernel` (voila.json), Voila keeps a kernel that has run the app ready for the next
reader, and keeps the idle culler off it only while it is in the pool.  A page that takes a kernel
which waited there longer than `cull_idle_timeout` is sent the rendered page, and until it connects
(a second or more on a busy machine) the kernel is idle, unconnected and long inactive: the next cull
tick ended it, and the page found "The model for kernel id ... does not exist".  `FreshFromPool` marks
the kernel active when a page takes it, as its own page's first message would.

It runs outside the package (the server needs none of it) and takes its own folder off the path, where
`jupyter/` holds the app's template, not a module.
"""

from __future__ import annotations

import logging
import sys
from datetime import datetime, timezone
from pathlib import Path

HERE = Path(__file__).resolve().parent

__all__ = ["ClosedPageFilter", "install", "fresh_from_pool", "install_pool_fix", "main"]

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


def fresh_from_pool(factory):
    """Voila's kernel-manager factory (`voila_kernel_manager_factory`), whose preheating managers mark a
    pooled kernel active when a page takes it (the module's docstring says why)."""
    def make(base_class, preheat_kernel, *args, **kwargs):
        manager = factory(base_class, preheat_kernel, *args, **kwargs)
        if not preheat_kernel:
            return manager

        class FreshFromPool(manager):
            async def get_rendered_notebook(self, *args, **kwargs):
                taken = await super().get_rendered_notebook(*args, **kwargs)
                kernel_id = taken[-1]
                if kernel_id in self:
                    self.get_kernel(kernel_id).last_activity = datetime.now(timezone.utc)
                return taken

        return FreshFromPool

    make.factory = factory
    return make


def install_pool_fix():
    """Put `fresh_from_pool` around the kernel-manager factory that Voila's app calls (once) and return it."""
    import voila.app

    if not hasattr(voila.app.voila_kernel_manager_factory, "factory"):
        voila.app.voila_kernel_manager_factory = fresh_from_pool(voila.app.voila_kernel_manager_factory)
    return voila.app.voila_kernel_manager_factory


def main(argv: list[str] | None = None) -> int:
    """Voila with `ClosedPageFilter` on the asyncio logger and its pooled kernels `fresh_from_pool`; argv:
    Voila's arguments (default: the command line's)."""
    install()
    sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != HERE]
    install_pool_fix()
    from voila.app import Voila

    Voila.launch_instance(argv=sys.argv[1:] if argv is None else argv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
