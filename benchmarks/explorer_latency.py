"""From a slider move to the updated figure, in headless Chromium: the explorer against the common way,
then every control of both explorers beside the slider, and the start-up.

    python benchmarks/explorer_latency.py [--moves 20] [--controls 15]

Both run in one Voila server, one after the other, on the same machine and data (our lattice,
20 x 30, element A_11):
  * the explorer (`aw.widgets.explorer()`): two ipympl canvases whose artists are moved in place;
  * the common way: `ipywidgets.interact` on an IntSlider, redrawing the same three axes with the
    inline backend (a new PNG figure each time, `aw.widgets.draw_state`).
The slider is moved with the arrow keys (p = 1, 2, 3, 2, 1, ...).  The time runs in the page, from
the keydown to the moment the new figure is on the screen: for the explorer, when both canvases
have drawn their new image; for the common way, when the new <img> has decoded.  Prints the median
and the spread of each, and their ratio.

Then each control of the explorer and of the flutter explorer, used `--controls` times (alternating
between two values), from the input event (a key, a click, a dropdown's change) to both canvases
drawn anew, side by side with that explorer's own slider (issue 27's goal: every control within 2x
the slider); and the start-up, from the page's navigation to both figures shown (as the stills the explorers
show until their canvases are live, or live) and to both canvases drawn live, once with the server just
started and once more (its cache warm).  Last, the app as `bash workbook.sh app` serves it
(with its voila.json): the first page opened as the server starts, with a fresh cache, then `--app`
more, each a while after the one before; and notebook 08 in JupyterLab, from Run All to the explorer's
figures, with the moments its cell and the last cell have run.
Needs Debian's chromium and Python playwright.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from browser_support import CHROMIUM, ROOT, app, environment, jupyterlab, launch, voila  # noqa: E402

# In Voila as in the app (app/explorer.ipynb): without stills, which Voila has no use for.
CELLS = {
    "explorer": "import aeroworkbook as aw\n\naw.widgets.explorer(still=False)",
    "flutter": "import aeroworkbook as aw\n\naw.widgets.flutter_explorer(still=False)",
    "common": (
        "import matplotlib.pyplot as plt\nimport ipywidgets as w\nimport aeroworkbook as aw\n\n"
        "aw.plotting.use_style()\n\n\n"
        "@w.interact(p=w.IntSlider(value=1, min=0, max=4, description='order p'))\n"
        "def show(p):\n"
        "    aw.widgets.draw_state(aw.widgets.explorer_state(aw.widgets.DEFAULT_SOURCE, p))\n"
        "    plt.show()\n"),
}

# Timestamps in the page: keydowns, draws onto a live canvas, decoded new <img> elements (and, for the stills
# the explorers show until their canvases are live, which figure: [time, index]).
PROBE = """
window.__aw = {keys: [], draws: [], imgs: [], stills: []};
for (const kind of ['keydown', 'click', 'change']) {
    document.addEventListener(kind, () => window.__aw.keys.push(performance.now()), true);
}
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
        for (const img of imgs) img.decode().then(() => {
            const t = performance.now(), still = img.closest('.aw-still');
            window.__aw.imgs.push(t);
            if (still) window.__aw.stills.push([t, Array.from(document.querySelectorAll('.aw-still')).indexOf(still)]);
        }, () => {});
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


#: The controls timed, for each explorer: (label, what to do with the page at move n).  Sliders by key
#: (ArrowRight, ArrowLeft in turn: the value goes back and forth), dropdowns between two options, the
#: checkbox by click; then, as a reader exploring would, values not shown before (a slider moved one way,
#: the elements in turn): what the explorers keep does not help there.
def _key(index):
    def act(page, n):
        page.locator(".widget-slider .noUi-handle").nth(index).focus()
        page.keyboard.press("ArrowRight" if n % 2 == 0 else "ArrowLeft")
    return act


def _dropdown(index, options):
    def act(page, n):
        page.locator(".widget-dropdown select").nth(index).select_option(index=options[n % 2])
    return act


def _click(page, n):
    page.locator(".widget-checkbox input").first.click()


def _key_on(index):
    """A slider moved one way only: every use is a new value (nothing computed or drawn before)."""
    def act(page, n):
        page.locator(".widget-slider .noUi-handle").nth(index).focus()
        page.keyboard.press("ArrowRight")
    return act


def _each_option(index):
    """A dropdown through its options in turn: most uses show a frame not shown before."""
    def act(page, n):
        select = page.locator(".widget-dropdown select").nth(index)
        select.select_option(index=(n + 1) % select.locator("option").count())
    return act


CONTROLS = {
    "explorer": [("order p slider", _key(0)), ("static checkbox", _click), ("data dropdown", _dropdown(0, (1, 0))),
                 ("element dropdown", _dropdown(1, (4, 0))), ("element, each in turn", _each_option(1))],
    "flutter": [("speed U slider", _key(0)), ("order p slider", _key(1)), ("static checkbox", _click),
                ("mass ratio slider", _key(2)), ("frequency ratio slider", _key(3)),
                ("elastic axis slider", _key(4)), ("system dropdown", _dropdown(0, (1, 0))),
                ("mass ratio, new values", _key_on(2)), ("elastic axis, new values", _key_on(4))],
}

#: Both canvases drawn after the last input event: a move is done.
DRAWN = ("() => window.__aw.keys.length && new Set(window.__aw.draws"
         ".filter(d => d[0] > window.__aw.keys[window.__aw.keys.length - 1]).map(d => d[1])).size === 2")
SINCE = ("() => { const t0 = window.__aw.keys[0], first = {};"
         " for (const [t, i] of window.__aw.draws) if (t > t0 && !(i in first)) first[i] = t;"
         " return Math.max(...Object.values(first)) - t0; }")


def control_times(page, act, uses: int) -> list:
    """Milliseconds from each use of a control to both canvases drawn (the first use warms up)."""
    times = []
    for n in range(uses + 1):
        page.evaluate("() => { window.__aw.draws = []; window.__aw.keys = []; }")
        act(page, n)
        page.wait_for_function(DRAWN, timeout=120_000)
        page.wait_for_timeout(400)              # let a late redraw land before the next use
        if n >= 1:
            times.append(page.evaluate(SINCE))
    return times


def shown_and_live(page, t0: float = 0) -> tuple:
    """Once both live canvases have drawn after t0 (page time, ms): when both figures were on the screen, as a
    still or live, and when both were live, in ms of page time."""
    page.wait_for_function(f"() => [0, 1].every(i => window.__aw.draws.some(d => d[1] === i && d[0] > {t0}))",
                           timeout=300_000)
    return tuple(page.evaluate(
        f"() => {{ const first = (list, i) => Math.min(...list.filter(d => d[1] === i && d[0] > {t0}).map(d => d[0]));"
        f" const live = [0, 1].map(i => first(window.__aw.draws, i));"
        f" const shown = [0, 1].map(i => Math.min(live[i], first(window.__aw.stills, i)));"
        f" return [Math.max(...shown), Math.max(...live)]; }}"))


def start_up(browser, url: str) -> tuple:
    """Milliseconds from the page's navigation to both figures shown (a still or live) and to both canvases
    drawn live (the app: its first tab)."""
    page = browser.new_page(viewport={"width": 1366, "height": 900})
    page.add_init_script(PROBE)
    page.goto(url, timeout=300_000)
    times = shown_and_live(page)
    page.close()
    return times


#: Seconds between two visits of the app (with Voila's preheated kernel, as voila.json may set, the next kernel
#: runs the app in that time, about 5 s here, before the next reader comes).
APP_REFILL_S = 30


def app_start_up(browser, uses: int) -> list:
    """The app as `bash workbook.sh app` serves it (with its voila.json), with a fresh cache:
    the first page opened as soon as the server answers (its kernel still running the app), then `uses` more,
    each APP_REFILL_S after the one before."""
    with tempfile.TemporaryDirectory() as tmp:
        env = environment(Path(tmp))
        env["AEROWORKBOOK_CACHE"] = str(Path(tmp) / "cache")
        server = app(env)
        try:
            times = [start_up(browser, server.url("/"))]
            for _ in range(uses):
                time.sleep(APP_REFILL_S)
                times.append(start_up(browser, server.url("/")))
        finally:
            server.stop()
    return times


#: In JupyterLab: when each code cell's prompt gets its number (the cell has run), as [time, numbered cells].
PROMPTS = """
window.__cells = [];
new MutationObserver(() => {
    const done = Array.from(document.querySelectorAll('.jp-CodeCell .jp-InputPrompt'))
        .filter(p => /\\d/.test(p.textContent)).length;
    const last = window.__cells[window.__cells.length - 1];
    if (!last || last[1] !== done) window.__cells.push([performance.now(), done]);
}).observe(document, {childList: true, subtree: true, characterData: true});
"""


def lab_run_all(browser, runs: int) -> list:
    """Notebook 08 in JupyterLab (a copy, a fresh cache): seconds from "Run All Cells" to the explorer's two
    figures shown and to its canvases drawn live, the first time (cold: the kernel started with the notebook,
    the lattice computed) and `runs` more times on a restarted, idle kernel (warm: nothing imported yet, the
    cache filled)."""
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        shutil.copytree(ROOT / "notebooks", root / "notebooks")
        server = jupyterlab(root / "notebooks", environment(root), root)
        times = []
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.add_init_script(PROBE)
            page.add_init_script(PROMPTS)
            page.goto(server.url("/lab/tree/08-explorer.ipynb") + "&reset", timeout=300_000)
            page.wait_for_selector(".jp-Notebook", timeout=120_000)
            try:                                # a cold start may ask for a kernel: take the default
                page.locator(".jp-Dialog .jp-mod-accept").click(timeout=5_000)
            except Exception:
                pass
            page.wait_for_function("() => !!document.querySelector('.jp-Notebook-ExecutionIndicator,"
                                   " .jp-Toolbar-kernelStatus')", timeout=60_000)
            page.wait_for_timeout(3000)
            for n in range(runs + 1):
                if n > 0:                       # a new kernel, idle, as when a reader opens the notebook
                    page.get_by_role("menuitem", name=re.compile(r"^Kernel$")).click()
                    page.get_by_role("menuitem", name=re.compile(r"^Restart Kernel…|^Restart Kernel\.\.\.")).click()
                    page.locator(".jp-Dialog .jp-mod-accept").click()
                    page.wait_for_timeout(8000)
                page.get_by_role("menuitem", name=re.compile(r"^Run$")).click()
                item = page.get_by_role("menuitem", name=re.compile(r"^Run All Cells"))
                page.evaluate("() => { window.__aw.draws = []; window.__aw.stills = []; window.__cells = []; }")
                item.click()
                t0 = page.evaluate("() => performance.now()")
                # the explorer's figures: the first two of the page's, shown and drawn live after the click
                shown, live = shown_and_live(page, t0)
                page.wait_for_timeout(5000)      # the rest of the notebook runs on
                # the explorer is notebook 08's second code cell; the last numbered cell ends the run
                cells = page.evaluate("() => window.__cells")
                ran = [c[0] for c in cells if c[0] > t0 and c[1] >= 2][:1] + [max(c[0] for c in cells)]
                times.append(tuple((t - t0) / 1000 for t in (shown, live, *ran)))
            page.close()
        finally:
            server.stop()
    return times


def every_control(browser, server, uses: int) -> dict:
    results = {}
    for kind, controls in CONTROLS.items():
        page = browser.new_page(viewport={"width": 1366, "height": 900})
        page.add_init_script(PROBE)
        page.goto(server.url(f"/voila/render/{kind}.ipynb"), timeout=300_000)
        page.wait_for_function("() => new Set(window.__aw.draws.map(d => d[1])).size === 2", timeout=300_000)
        page.wait_for_timeout(3000)
        for label, act in controls:
            results[kind, label] = control_times(page, act, uses)
        page.close()
    return results


def report_controls(results: dict) -> None:
    for kind in CONTROLS:
        slider = statistics.median(results[kind, CONTROLS[kind][0][0]])
        print(f"{kind} notebook: median of {len(results[kind, CONTROLS[kind][0][0]])} uses, ms (and / slider)")
        for label, _ in CONTROLS[kind]:
            t = sorted(results[kind, label])
            med = statistics.median(t)
            print(f"  {label:24s} {med:6.0f}  (min {t[0]:.0f}, max {t[-1]:.0f})  {med / slider:4.1f} x"
                  + ("" if med <= 2 * slider else "   over 2x the slider"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--moves", type=int, default=20, help="slider moves measured for each (default 20)")
    parser.add_argument("--controls", type=int, default=15, help="uses of every control (default 15; 0: skip)")
    parser.add_argument("--lab", type=int, default=2, help="warm runs of notebook 08 in JupyterLab after the "
                        "first (default 2; 0: skip JupyterLab)")
    parser.add_argument("--app", type=int, default=3, help="warm visits of the app after the first (default 3; "
                        "0: skip the app)")
    args = parser.parse_args()
    if CHROMIUM is None:
        sys.exit("Chromium is not installed (Debian: apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = launch(p)
        with tempfile.TemporaryDirectory() as tmp:
            root = Path(tmp)
            for name, source in CELLS.items():
                (root / f"{name}.ipynb").write_text(notebook(source))
            server = voila(root, environment(root), root)
            results, startup, controls = {}, {}, {}
            try:
                for kind in ("explorer", "flutter"):
                    url = server.url(f"/voila/render/{kind}.ipynb")
                    startup[kind] = [start_up(browser, url), start_up(browser, url)]
                for kind in ("explorer", "common"):
                    page = browser.new_page(viewport={"width": 1366, "height": 900})
                    page.add_init_script(PROBE)
                    page.goto(server.url(f"/voila/render/{kind}.ipynb"), timeout=300_000)
                    results[kind] = measure(page, kind, args.moves)
                    page.close()
                if args.controls:
                    controls = every_control(browser, server, args.controls)
            finally:
                server.stop()
        report_voila(results, startup, controls)
        # each with its own server, after the one above has stopped
        if args.app:
            report_app(app_start_up(browser, args.app))
        if args.lab:
            report_lab(lab_run_all(browser, args.lab))
        browser.close()


def report_voila(results, startup, controls) -> None:
    for kind, label in (("explorer", "explorer (ipympl, artists moved in place)"),
                        ("common", "common way (interact + inline PNG figure)")):
        t = sorted(results[kind])
        print(f"{label:44s} median {statistics.median(t):6.0f} ms   "
              f"(min {t[0]:.0f}, max {t[-1]:.0f}, {len(t)} moves)")
    ratio = statistics.median(results["explorer"]) / statistics.median(results["common"])
    print(f"ratio explorer / common way: {ratio:.2f}")
    for kind, (first, again) in startup.items():
        print(f"start-up ({kind} notebook), navigation to both figures shown: {first[0] / 1000:.1f} s the first "
              f"time (a fresh cache unless AEROWORKBOOK_CACHE is set), {again[0] / 1000:.1f} s the second (warm "
              f"cache); live: {first[1] / 1000:.1f} s and {again[1] / 1000:.1f} s")
    if controls:
        report_controls(controls)
    sys.stdout.flush()


def report_app(app_times) -> None:
    """app_times: (shown, live) in ms for each visit, the first with the server just started."""
    for n, what in enumerate(("shown (a still or live)", "live")):
        warm = sorted(t[n] for t in app_times[1:])
        print(f"start-up (the app, `bash workbook.sh app`), navigation to the first tab's figures {what}: "
              f"{app_times[0][n] / 1000:.1f} s opened as the server starts (a fresh cache)"
              + (f", then {statistics.median(warm) / 1000:.1f} s (median of {len(warm)}; min {warm[0] / 1000:.1f}, "
                 f"max {warm[-1] / 1000:.1f}) each {APP_REFILL_S} s after the last" if warm else ""), flush=True)


def report_lab(lab_times) -> None:
    """lab_times: (figures shown, live, explorer's cell run, last cell run) in seconds from Run All, each run."""
    def run(t):
        return f"{t[0]:.1f} s, live at {t[1]:.1f} s (its cell had run at {t[2]:.1f} s, the last cell at {t[3]:.1f} s)"
    print("notebook 08 in JupyterLab, Run All to the explorer's figures shown: " + run(lab_times[0])
          + " the first time (the kernel started with the notebook, a fresh cache)"
          + "".join(f"; then {run(t)} on a restarted kernel, the cache warm" for t in lab_times[1:]), flush=True)
    print("  (the stills come with the explorer's cell; ipympl draws a canvas live when the page asks, and the "
          "page's first requests wait in the kernel's queue behind every cell Run All has sent)", flush=True)


if __name__ == "__main__":
    main()
