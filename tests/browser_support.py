"""Servers on localhost and headless Chromium for tests/test_browser.py and benchmarks/explorer_latency.py.

Debian's `chromium` driven by Python playwright (which downloads no browser here); JupyterLab and Voila
started on 127.0.0.1 with a fresh token and stopped by their PID.
"""

from __future__ import annotations

import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"]

#: A JavaScript function: a short signature of the pixels of every live (ipympl) figure on the page
#: (SCOPE is replaced by a CSS selector: the explorer's box, say).
CANVAS_SIGNATURE = """() => Array.from(document.querySelectorAll('SCOPE .jupyter-matplotlib-canvas-div')).map(div => {
    const url = div.querySelector('canvas').toDataURL();
    let h = 0;
    for (let i = 0; i < url.length; i += 3) { h = (h * 31 + url.charCodeAt(i)) | 0; }
    return url.length + ':' + h;
}).join(' ')"""


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def environment(root: Path) -> dict:
    """The servers' environment: no MPLBACKEND (Agg would hide the plots), a config without pop-ups."""
    config = root / "jupyter-config"
    (config / "labconfig").mkdir(parents=True, exist_ok=True)
    (config / "labconfig" / "page_config.json").write_text(
        '{"disabledExtensions": {"@jupyterlab/apputils-extension:announcements": true}}')
    env = {key: val for key, val in os.environ.items() if key != "MPLBACKEND"}
    env["JUPYTER_CONFIG_DIR"] = str(config)
    env["AEROWORKBOOK_CACHE"] = os.environ.get("AEROWORKBOOK_CACHE", str(root / "cache"))
    env["AEROWORKBOOK_TRACE_FRAMES"] = "1"      # the kernels log every update and frame (for `log_tail`)
    return env


def wait_for(url: str, proc, timeout: float = 120.0):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"the server exited with {proc.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=5) as r:
                if r.status == 200:
                    return
        except OSError:
            time.sleep(0.5)
    raise TimeoutError(f"{url} did not answer in {timeout} s")


class Server:
    """A Jupyter server process on localhost; `url(path)` adds the token."""

    def __init__(self, cmd, env, cwd, port, token, ready_path):
        self.port, self.token = port, token
        # The server's and its kernels' output, for a failing test to show (`log_tail`).
        self.log = tempfile.NamedTemporaryFile(prefix="aeroworkbook-server-", suffix=".log", delete=False)
        self.proc = subprocess.Popen(cmd, env=env, cwd=cwd, stdout=self.log, stderr=subprocess.STDOUT)
        try:
            wait_for(self.url(ready_path), self.proc)
        except BaseException:
            self.stop()
            raise

    def url(self, path: str = "/") -> str:
        sep = "&" if "?" in path else "?"
        return f"http://127.0.0.1:{self.port}{path}{sep}token={self.token}"

    def kernels(self) -> int:
        """How many kernel processes this server has running (its child processes running ipykernel)."""
        count = 0
        for stat in Path("/proc").glob("[0-9]*/stat"):
            try:
                fields = stat.read_text().rsplit(")", 1)[1].split()
                cmdline = (stat.parent / "cmdline").read_bytes()
            except OSError:
                continue
            if int(fields[1]) == self.proc.pid and b"ipykernel" in cmdline:
                count += 1
        return count

    def log_tail(self, lines: int = 60) -> str:
        """The last lines the server and its kernels printed."""
        text = Path(self.log.name).read_text(errors="replace").splitlines()
        return "\n".join(text[-lines:])

    def stop(self):
        self.log.close()
        self.proc.terminate()
        try:
            self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        Path(self.log.name).unlink(missing_ok=True)


def voila(target: Path, env: dict, cwd: Path) -> Server:
    """Voila serving one notebook (or, for a directory, each notebook under /voila/render/NAME)."""
    port, token = free_port(), secrets.token_hex(16)
    exe = Path(sys.executable).with_name("voila")
    return Server([str(exe), "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1", f"--token={token}",
                   str(target)], env, cwd, port, token, "/")


def app(env: dict) -> Server:
    """The Voila app as `bash workbook.sh app` starts it (from the repository, with its voila.json).

    Ready when it serves a static file: a request for the page itself would run the app in a kernel that no
    page uses (and, with Voila's preheated kernel, take the one kept for the first reader)."""
    port, token = free_port(), secrets.token_hex(16)
    return Server(["bash", str(ROOT / "workbook.sh"), "app", "--no-browser", f"--port={port}",
                   "--Voila.ip=127.0.0.1", f"--token={token}"], env, ROOT, port, token,
                  "/voila/static/voila-style.js")


def jupyterlab(root_dir: Path, env: dict, cwd: Path) -> Server:
    port, token = free_port(), secrets.token_hex(16)
    return Server([sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ServerApp.ip=127.0.0.1",
                   f"--ServerApp.port={port}", f"--IdentityProvider.token={token}",
                   f"--ServerApp.root_dir={root_dir}", "--allow-root"], env, cwd, port, token, "/api/status")


def visit(page, url: str, timeout_ms: int = 180_000):
    """Open `url`, waiting only until the server answers: Voila sends the page while it runs the notebook, so
    its "load" event comes after the whole run (tens of seconds on a busy machine, with a cold cache); what the
    tests wait for is the explorer itself (`wait_for_explorer`)."""
    page.goto(url, wait_until="commit", timeout=timeout_ms)


def launch(playwright):
    return playwright.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)


def module_browser():
    """A headless Chromium for a test module's fixture; skips where Chromium or playwright is missing."""
    import pytest

    if CHROMIUM is None:
        pytest.skip("Chromium is not installed (Debian: apt-get install chromium); .ci/run installs it")
    sync_api = pytest.importorskip("playwright.sync_api",
                                   reason="Python playwright is not installed (pip install playwright)")
    with sync_api.sync_playwright() as p:
        b = launch(p)
        yield b
        b.close()
