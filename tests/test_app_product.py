"""The app and the book as a reader gets them: `bash workbook.sh book --serve`, the book's search opened
as a file, and the Voila app (`bash workbook.sh app`): its console, its log on closing a page, a phone.

The book is a small one built from made-up notebooks (the real book is built by tests/test_book.py).
The browser checks skip, saying why, where Chromium (Debian's `chromium`) or Python playwright is
missing (.ci/run installs Chromium).
"""

import importlib.util
import json
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import browser_support
import pytest
from browser_support import CANVAS_SIGNATURE, environment, module_browser, visit

ROOT = Path(__file__).resolve().parents[1]
BUILD = ROOT / "book" / "build.py"

_spec = importlib.util.spec_from_file_location("book_build", BUILD)
book_build = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(book_build)

#: A sentence of the made-up chapter, and the word of it that the search looks for.
PASSAGE = "The lift slope of a thin aerofoil is two pi per radian"
TERM = "slope"


def write_notebook(path: Path, cells):
    nb = {"nbformat": 4, "nbformat_minor": 5, "metadata": {"kernelspec": {"name": "python3", "language": "python",
                                                                          "display_name": "Python 3"}},
          "cells": [{"cell_type": "markdown", "id": f"m{n}", "metadata": {}, "source": source}
                    for n, source in enumerate(cells)]}
    path.write_text(json.dumps(nb), encoding="utf-8")


def book_command(out: Path, notebooks: Path, *extra) -> list[str]:
    return [sys.executable, str(BUILD), "--out", str(out), "--notebooks", str(notebooks), *extra]


@pytest.fixture(scope="module")
def toy_book(tmp_path_factory):
    """A two-chapter book, built; (its notebooks, its output folder)."""
    root = tmp_path_factory.mktemp("toy-book")
    notebooks = root / "notebooks"
    notebooks.mkdir()
    write_notebook(notebooks / "00-start.ipynb", ["# A toy workbook\n\nRead [the chapter](01-lift.ipynb)."])
    write_notebook(notebooks / "01-lift.ipynb", [f"# 01 · Lift\n\n{PASSAGE}, as notebook 00 does not say."])
    out = root / "book"
    proc = subprocess.run(book_command(out, notebooks), capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return notebooks, out


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def fetch(url: str) -> str:
    with urllib.request.urlopen(url, timeout=30) as response:
        assert response.status == 200, (url, response.status)
        return response.read().decode("utf-8")


def indexed_pages(index_js: str, term: str) -> list[str]:
    """The pages Sphinx's search index (searchindex.js, `Search.setIndex({...})`) lists for `term`."""
    index = json.loads(index_js[index_js.index("(") + 1:index_js.rindex(")")])
    found = index["terms"].get(term, [])
    found = found if isinstance(found, list) else [found]
    return [index["docnames"][n] for n in found]


# ------------------------------------------------------------------------------------------- the book


def test_book_serve_command_serves_the_search_index_and_the_passages_it_quotes(toy_book):
    """`book/build.py --serve` (bash workbook.sh book --serve) serves the site on 127.0.0.1: over http the
    search index names the chapter a word is on, and the page it would quote has the passage."""
    notebooks, out = toy_book
    port = free_port()
    proc = subprocess.Popen(book_command(out, notebooks, "--serve", "--port", str(port)),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        url, lines = None, []
        deadline = time.time() + 300
        while url is None and time.time() < deadline:
            line = proc.stdout.readline()
            assert line or proc.poll() is None, f"the command ended: {''.join(lines)}{proc.stderr.read()}"
            lines.append(line)
            if match := re.search(r"serving the book at (http://\S+)", line):
                url = match[1]
        assert url == f"http://127.0.0.1:{port}/", lines
        pages = indexed_pages(fetch(url + "searchindex.js"), TERM)
        assert pages == ["01-lift"], pages
        assert PASSAGE in fetch(url + "01-lift.html")
        assert "00-start.html" in fetch(url)                 # index.html opens the start page
    finally:
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err
    assert "stopped serving" in err


def test_book_serve_refuses_a_bad_port(tmp_path, capsys):
    with pytest.raises(ValueError, match="port must be from 0 to 65535, got 70000"):
        book_build.server(tmp_path, 70000)
    with pytest.raises(TypeError, match="port must be an integer, got '8000'"):
        book_build.server(tmp_path, "8000")
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        with pytest.raises(ValueError, match=f"port {port} on 127.0.0.1 cannot be used .*--port N"):
            book_build.server(tmp_path, port)
    with pytest.raises(SystemExit):                       # before any build
        book_build.main(["--out", str(tmp_path), "--serve", "--port", "-1"])
    assert "--port must be from 0 to 65535, got -1" in capsys.readouterr().err
    assert not (tmp_path / "html").exists()


browser = pytest.fixture(scope="module", name="browser")(module_browser)


def search(browser, url: str):
    """Open the book's search page for TERM; its console errors and the page, once the results are listed.
    (Chromium asks a served site for /favicon.ico, which the book has not: that 404 is not counted.)"""
    page = browser.new_page()
    errors = []
    page.on("console", lambda m: m.type == "error" and not (url.startswith("http") and "status of 404" in m.text)
            and errors.append(m.text))
    page.on("response", lambda r: r.status >= 400 and errors.append(f"{r.status} {r.url}"))
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{url}search.html?q={TERM}")
    page.wait_for_function("() => document.querySelectorAll('#search-results li').length > 0", timeout=60_000)
    page.wait_for_timeout(1500)                   # the quotes are fetched after the list is shown
    return page, errors


def test_book_search_opened_as_a_file_logs_no_blocked_fetch_and_says_how_to_serve(toy_book, browser):
    """Opened from file://, the browser refuses the fetches of the pages a result would quote: one error
    per result.  There the results list the pages alone, and a note gives the command that serves the book."""
    _, out = toy_book
    page, errors = search(browser, (out / "html").as_uri() + "/")
    try:
        assert page.locator("#search-results li a").first.inner_text().startswith("01 · Lift")
        assert not errors, errors
        note = page.locator(".aw-search-note")
        assert note.is_visible() and "bash workbook.sh book --serve" in note.inner_text()
    finally:
        page.close()


def test_book_search_served_quotes_the_passage(toy_book, browser):
    _, out = toy_book
    server = book_build.server(out / "html", 0)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        page, errors = search(browser, f"http://127.0.0.1:{server.server_address[1]}/")
        try:
            page.wait_for_selector("#search-results p.context", timeout=30_000)
            assert "lift slope" in page.locator("#search-results p.context").first.inner_text()
            assert page.locator(".aw-search-note").count() == 0
            assert not errors, errors
        finally:
            page.close()
    finally:
        server.shutdown()
        server.server_close()


# -------------------------------------------------------------------------------------------- the app

#: What webpack's module federation prints when an extension was built against other JupyterLab packages
#: than the page provides (Voila 0.5.13 bundles JupyterLab 4.2.5; jupyterlab_widgets 3.0.17 needs ^4.6.2).
VERSION_MISMATCH = re.compile(r"Unsatisfied version|No satisfying version")


def drawn(scope: str) -> str:
    """A JavaScript condition: both live figures under `scope` drawn (two different pictures)."""
    return f"() => new Set(({CANVAS_SIGNATURE.replace('SCOPE', scope)})().split(' ')).size === 2"


@pytest.fixture(scope="module")
def app(browser, tmp_path_factory):
    root = tmp_path_factory.mktemp("app")
    server = browser_support.app(environment(root))
    yield server
    server.stop()


def open_app(browser, app, width: int, height: int):
    """The app page with both figures of the first tab drawn; its console lines."""
    page = browser.new_page(viewport={"width": width, "height": height})
    lines = []
    page.on("console", lambda m: lines.append(f"{m.type}: {m.text}"))
    page.on("pageerror", lambda e: lines.append(f"page error: {e}"))
    visit(page, app.url("/"))
    page.wait_for_function(drawn(".aw-explorer"), timeout=180_000)
    return page, lines


def test_app_loads_with_no_shared_module_version_warning(browser, app):
    """Both tabs drawn, and no extension of the page was built against other JupyterLab packages than the
    app's Voila provides (13 such warnings with Voila 0.5.13 and ipywidgets 8.1.9: requirements.txt pins
    a Voila whose JupyterLab the widgets' extensions were built for)."""
    page, lines = open_app(browser, app, 1366, 768)
    try:
        page.get_by_role("tab", name="Flutter").click()
        page.wait_for_function(drawn(".aw-flutter"), timeout=120_000)
        page.wait_for_timeout(1000)
        assert page.title().startswith("Finite-state aerodynamic model explorer")
        mismatches = [line for line in lines if VERSION_MISMATCH.search(line)]
        assert not mismatches, "\n".join(mismatches)
        assert not [line for line in lines if line.startswith(("error", "page error"))], "\n".join(lines)
    finally:
        page.close()


def test_app_on_a_phone_gives_its_width_to_the_figures(browser, app):
    """At 390 x 844 the page's margins and the tab's padding took 74 px, so the figures were drawn 316 px
    wide, their legends at 7.8 px; the app's template gives them the width (at least 360 px), and the live
    figures' legends are sized for that width (10 px or more)."""
    page, _ = open_app(browser, app, 390, 844)
    canvases = "Array.from(document.querySelectorAll('.aw-explorer .jupyter-matplotlib-canvas-div canvas:first-child'))"
    try:
        # under load the second canvas may not be laid out yet (width 0) when the first is: wait for both
        page.wait_for_function(f"() => {{ const c = {canvases}; return c.length == 2 && c.every(x => "
                               "x.getBoundingClientRect().width > 0); }", timeout=180_000)
        widths = page.evaluate(f"() => {canvases}.map(c => c.getBoundingClientRect().width)")
        assert len(widths) == 2 and min(widths) >= 360, widths
        # the legends' text at the width shown: 10 px or more (the font size comes from `legend_points`)
        from matplotlib.figure import Figure

        from aeroworkbook.ui.canvas import PANEL_SHAPES
        from aeroworkbook.ui.figures import PHONE_LEGEND_PX, legend_points

        for (w_px, h_px), shown in zip(PANEL_SHAPES.values(), widths):
            ax = Figure(figsize=(w_px / 100, h_px / 100), dpi=100).add_subplot()
            assert legend_points(ax, True, 0.0) * 100 / 72 * shown / w_px >= PHONE_LEGEND_PX, (w_px, shown)
        intro = page.locator(".jp-MarkdownCell").first.bounding_box()
        text = page.locator(".jp-MarkdownCell .jp-RenderedMarkdown").first.bounding_box()
        assert text["x"] - intro["x"] >= 8, "the introduction's text touches the screen's edge"
    finally:
        page.close()


# ------------------------------------------------------------------ the app's log on a closed page

def _logged_by_asyncio(exception, message="Task exception was never retrieved") -> list:
    """What asyncio's own handler logs for an exception nobody retrieved, with the app's filter on."""
    import asyncio
    import logging

    spec = importlib.util.spec_from_file_location("voila_server", ROOT / "app" / "voila_server.py")
    voila_server = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(voila_server)
    records = []
    handler = logging.Handler()
    handler.emit = records.append
    logger = logging.getLogger("asyncio")
    logger.addHandler(handler)
    installed = voila_server.install()
    assert voila_server.install() is installed                 # once only
    loop = asyncio.new_event_loop()
    try:
        loop.default_exception_handler({"message": message, "exception": exception})
    finally:
        loop.close()
        logger.removeHandler(handler)
        logger.removeFilter(installed)
    return records


def test_app_log_drops_only_the_closed_page_traceback():
    """jupyter_server leaves tornado's write_message unawaited, so a page closed while its kernel sends
    leaves asyncio's "Task exception was never retrieved ... WebSocketClosedError" in Voila's log; the app's
    server drops that record and no other."""
    from tornado.websocket import WebSocketClosedError

    assert _logged_by_asyncio(WebSocketClosedError()) == []
    assert _logged_by_asyncio(WebSocketClosedError(), "Future exception was never retrieved") == []
    kept = _logged_by_asyncio(RuntimeError("a real fault"))
    assert len(kept) == 1 and "Task exception was never retrieved" in kept[0].getMessage()
    assert len(_logged_by_asyncio(WebSocketClosedError(), "Exception in callback")) == 1


def test_app_is_served_with_the_filter():
    """`bash workbook.sh app` runs Voila through app/voila_server.py (which installs the filter)."""
    script = (ROOT / "workbook.sh").read_text()
    app = script[script.index("    app)"):script.index(";;", script.index("    app)"))]
    assert "app/voila_server.py" in app and "bin/voila\"" not in app, app


# ------------------------------------------------------------------ the preheated kernel and the culler

def _voila_server():
    spec = importlib.util.spec_from_file_location("voila_server", ROOT / "app" / "voila_server.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _culled_after_taking(fresh: bool) -> list:
    """Voila's own preheating kernel manager over jupyter_server's, with one pooled kernel that ran the app
    100 s ago (longer than the 45 s cull); a page takes it and, before it connects, the culler's tick comes.
    Returns the kernels the culler shut down.  Only the kernel itself is a stand-in (nothing is started)."""
    import asyncio
    from concurrent.futures import ThreadPoolExecutor
    from datetime import datetime, timedelta, timezone
    from types import SimpleNamespace

    from jupyter_server.services.kernels.kernelmanager import AsyncMappingKernelManager
    from traitlets import Unicode
    from traitlets.config import Config, Configurable
    from voila.voila_kernel_manager import voila_kernel_manager_factory

    factory = _voila_server().fresh_from_pool(voila_kernel_manager_factory) if fresh else voila_kernel_manager_factory
    shut = []

    class Manager(factory(AsyncMappingKernelManager, True, 1)):
        def fill_if_needed(self, *args, **kwargs):     # no new kernel for the pool: nothing is started here
            pass

        async def shutdown_kernel(self, kernel_id, *args, **kwargs):
            shut.append(kernel_id)

    class Parent(Configurable):
        root_dir = Unicode(str(ROOT / "app"))
        notebook_path = Unicode(None, allow_none=True)

    async def run():
        manager = Manager(parent=Parent(), config=Config(json.loads((ROOT / "voila.json").read_text())))
        # voila.json reaches the app's manager: its cull, and the pool's refill after a page takes a kernel
        assert (manager.cull_idle_timeout, manager.fill_delay) == (45, 10)
        kernel = SimpleNamespace(execution_state="idle", kernel_name="python3",
                                 kernel_spec=SimpleNamespace(metadata={}),
                                 last_activity=datetime.now(timezone.utc) - timedelta(seconds=100))
        manager._kernels["k1"] = kernel
        pooled = asyncio.get_running_loop().create_future()
        pooled.set_result({"kernel_id": "k1", "task": None, "renderer": SimpleNamespace(stop_generator=False,
                                                                                        rendered_cache=[])})
        manager._pools["explorer.ipynb"] = [pooled]
        await manager.cull_kernel_if_idle("k1")            # in the pool: Voila keeps the culler off it
        assert shut == []
        *_, kernel_id = await manager.get_rendered_notebook("explorer.ipynb")
        assert kernel_id == "k1"
        await manager.cull_kernel_if_idle("k1")            # taken by a page that has not connected yet
        return shut

    with ThreadPoolExecutor(1) as thread:           # its own event loop (the browser tests keep one here)
        return thread.submit(asyncio.run, run()).result()


def test_a_kernel_taken_from_the_pool_is_not_culled_before_its_page_connects():
    """Voila keeps the culler off a preheated kernel only while it sits in the pool: one that waited there
    longer than cull_idle_timeout was culled between a page taking it and connecting ("The model for kernel
    id ... does not exist").  The app's server marks it active when it is taken."""
    assert _culled_after_taking(fresh=False) == ["k1"]      # Voila alone: the race the browser tests met
    assert _culled_after_taking(fresh=True) == []


def test_app_keeps_a_preheated_kernel_and_wraps_voilas_factory_once(monkeypatch):
    """voila.json keeps one preheated kernel; the app's server wraps the factory that Voila's app calls, once,
    and hands Voila's own class through where nothing is preheated."""
    import voila.app
    from voila.voila_kernel_manager import voila_kernel_manager_factory

    config = json.loads((ROOT / "voila.json").read_text())
    assert config["VoilaConfiguration"] == {"preheat_kernel": True, "default_pool_size": 1}
    assert config["VoilaKernelManager"] == {"fill_delay": 10}
    monkeypatch.setattr(voila.app, "voila_kernel_manager_factory", voila_kernel_manager_factory)
    server = _voila_server()
    wrapped = server.install_pool_fix()
    assert voila.app.voila_kernel_manager_factory is wrapped and wrapped.factory is voila_kernel_manager_factory
    assert server.install_pool_fix() is wrapped                     # once only
    assert wrapped(dict, True, 1).__mro__[1].__name__ == "VoilaKernelManager"
    assert wrapped(dict, False, 1).__name__ == "NormalKernelManager"    # without preheating, as Voila makes it
    with pytest.raises(SystemExit):                                 # main installs it before Voila starts
        monkeypatch.setattr(voila.app, "voila_kernel_manager_factory", voila_kernel_manager_factory)
        monkeypatch.setattr(server, "install", lambda: None)
        monkeypatch.setattr(voila.app.Voila, "launch_instance", lambda **_: sys.exit(0))
        server.main([])
    assert voila.app.voila_kernel_manager_factory.factory is voila_kernel_manager_factory
