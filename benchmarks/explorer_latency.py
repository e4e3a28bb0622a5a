"""From a slider move to the updated figure, in headless Chromium: the explorer against the common way.

    python benchmarks/explorer_latency.py [--moves 20]

Both run in one Voila server, one after the other, on the same machine and data (our lattice,
20 x 30, element A_11):
  * the explorer (`aw.widgets.explorer()`): two ipympl canvases whose artists are moved in place;
  * the common way: `ipywidgets.interact` on an IntSlider, redrawing the same three axes with the
    inline backend (a new PNG figure each time, `aw.widgets.draw_state`).
The slider is moved with the arrow keys (p = 1, 2, 3, 2, 1, ...).  The time runs in the page, from
the keydown to the moment the new figure is on the screen: for the explorer, when both canvases
have drawn their new image; for the common way, when the new <img> has decoded.  Prints the median
and the spread of each, and their ratio.  Needs Debian's chromium and Python playwright.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from browser_support import CHROMIUM, environment, launch, voila  # noqa: E402

CELLS = {
    "explorer": "import aeroworkbook as aw\n\naw.widgets.explorer()",
    "common": (
        "import matplotlib.pyplot as plt\nimport ipywidgets as w\nimport aeroworkbook as aw\n\n"
        "aw.plotting.use_style()\n\n\n"
        "@w.interact(p=w.IntSlider(value=1, min=0, max=4, description='order p'))\n"
        "def show(p):\n"
        "    aw.widgets.draw_state(aw.widgets.explorer_state(aw.widgets.DEFAULT_SOURCE, p))\n"
        "    plt.show()\n"),
}

# Timestamps in the page: keydowns, draws onto a live canvas, decoded new <img> elements.
PROBE = """
window.__aw = {keys: [], draws: [], imgs: []};
document.addEventListener('keydown', () => window.__aw.keys.push(performance.now()), true);
const draw = CanvasRenderingContext2D.prototype.drawImage;
CanvasRenderingContext2D.prototype.drawImage = function (...args) {
    const div = this.canvas.closest && this.canvas.closest('.jupyter-matplotlib-canvas-div');
    if (div) {
        const all = Array.from(document.querySelectorAll('.jupyter-matplotlib-canvas-div'));
        window.__aw.draws.push([performance.now(), all.indexOf(div)]);
    }
    return draw.apply(this, args);
};
new MutationObserver(records => {
    for (const r of records) for (const n of r.addedNodes) {
        const imgs = n.tagName === 'IMG' ? [n] : (n.querySelectorAll ? Array.from(n.querySelectorAll('img')) : []);
        for (const img of imgs) img.decode().then(() => window.__aw.imgs.push(performance.now()), () => {});
    }
}).observe(document, {childList: true, subtree: true});
"""


def notebook(source: str) -> str:
    return json.dumps({"cells": [{"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [],
                                  "source": source}],
                       "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                   "language": "python"}},
                       "nbformat": 4, "nbformat_minor": 5})


def measure(page, kind: str, moves: int) -> list:
    page.wait_for_selector(".widget-slider .noUi-handle", timeout=180_000)
    if kind == "explorer":
        page.wait_for_function("() => document.querySelectorAll('.jupyter-matplotlib-canvas-div').length === 2",
                               timeout=180_000)
    else:
        page.wait_for_selector(".widget-output img", timeout=180_000)
    page.wait_for_timeout(3000)
    handle = page.locator(".widget-slider .noUi-handle").first
    handle.focus()
    keys = ["ArrowRight", "ArrowRight", "ArrowLeft", "ArrowLeft"]
    times = []
    for n in range(moves + 2):                  # the first two moves warm up
        page.evaluate("() => { window.__aw.draws = []; window.__aw.imgs = []; window.__aw.keys = []; }")
        page.keyboard.press(keys[n % 4])
        if kind == "explorer":
            page.wait_for_function("() => window.__aw.keys.length && new Set(window.__aw.draws"
                                   ".filter(d => d[0] > window.__aw.keys[0]).map(d => d[1])).size === 2",
                                   timeout=60_000)
            page.wait_for_timeout(400)          # let a late redraw land before the next move
            t = page.evaluate("() => { const t0 = window.__aw.keys[0], first = {};"
                              " for (const [t, i] of window.__aw.draws) if (t > t0 && !(i in first)) first[i] = t;"
                              " return Math.max(...Object.values(first)) - t0; }")
        else:
            page.wait_for_function("() => window.__aw.keys.length"
                                   " && window.__aw.imgs.some(t => t > window.__aw.keys[0])", timeout=60_000)
            page.wait_for_timeout(400)
            t = page.evaluate("() => Math.min(...window.__aw.imgs.filter(t => t > window.__aw.keys[0]))"
                              " - window.__aw.keys[0]")
        if n >= 2:
            times.append(t)
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=20, help="slider moves measured for each (default 20)")
    args = parser.parse_args()
    if CHROMIUM is None:
        sys.exit("Chromium is not installed (Debian: apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        for name, source in CELLS.items():
            (root / f"{name}.ipynb").write_text(notebook(source))
        server = voila(root, environment(root), root)
        results = {}
        try:
            with sync_playwright() as p:
                browser = launch(p)
                for kind in CELLS:
                    page = browser.new_page(viewport={"width": 1366, "height": 900})
                    page.add_init_script(PROBE)
                    page.goto(server.url(f"/voila/render/{kind}.ipynb"))
                    results[kind] = measure(page, kind, args.moves)
                    page.close()
                browser.close()
        finally:
            server.stop()
    for kind, label in (("explorer", "explorer (ipympl, artists moved in place)"),
                        ("common", "common way (interact + inline PNG figure)")):
        t = sorted(results[kind])
        print(f"{label:44s} median {statistics.median(t):6.0f} ms   "
              f"(min {t[0]:.0f}, max {t[-1]:.0f}, {len(t)} moves)")
    ratio = statistics.median(results["explorer"]) / statistics.median(results["common"])
    print(f"ratio explorer / common way: {ratio:.2f}")


if __name__ == "__main__":
    main()
