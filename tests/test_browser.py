"""The explorer in a real browser: JupyterLab and the Voila app on localhost, driven in headless Chromium.

Skips, saying why, where Chromium (Debian's `chromium`) or Python playwright is missing; .ci/run
installs both.  The notebooks are served from a temporary copy, so the committed ones are never
touched.  AEROWORKBOOK_UPDATE_SCREENSHOT=1 also writes the README's screenshot.
"""

import base64
import contextlib
import io
import json
import os
import re
import shutil
import time

import browser_support
import numpy as np
import pytest
from browser_support import CANVAS_SIGNATURE, CHROMIUM, ROOT, environment, jupyterlab, launch, visit
from PIL import Image

EXPLORER = ".aw-explorer"
FIGURES = CANVAS_SIGNATURE.replace("SCOPE", EXPLORER)

NOTEBOOK = "08-explorer.ipynb"

if CHROMIUM is None:
    pytest.skip("Chromium is not installed (Debian: apt-get install chromium); .ci/run installs it",
                allow_module_level=True)
sync_api = pytest.importorskip("playwright.sync_api",
                               reason="Python playwright is not installed (pip install playwright)")


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    """A copy of the notebooks (JupyterLab writes to what it opens) and the servers' environment."""
    root = tmp_path_factory.mktemp("served")
    shutil.copytree(ROOT / "notebooks", root / "notebooks")
    return root, environment(root)


@pytest.fixture(scope="module")
def browser():
    with sync_api.sync_playwright() as p:
        b = launch(p)
        yield b
        b.close()


@pytest.fixture(scope="module")
def app(served):
    root, env = served
    server = browser_support.app(env)
    yield server
    server.stop()


@pytest.fixture(scope="module")
def lab(served):
    root, env = served
    server = jupyterlab(root / "notebooks", env, root)
    yield server
    server.stop()


def new_page(browser, width: int, height: int):
    """A page of the given viewport that counts the frames it receives and keeps its console messages (for
    `wait_until_settled` and `reported`)."""
    page = browser.new_page(viewport={"width": width, "height": height})
    # Count the frames the page receives (ipympl makes an image URL of each): with the kernels' log of the
    # frames they sent, a figure that does not change tells where its frame was lost.
    page.add_init_script("""(() => { const make = URL.createObjectURL; window.awFrames = 0;
        URL.createObjectURL = function (blob) { if (blob && blob.type === 'image/png') { window.awFrames++; }
                                                return make.apply(this, arguments); }; })()""")
    page.console_lines = []
    page.on("console", lambda m: page.console_lines.append(f"{m.type}: {m.text}"))
    page.on("pageerror", lambda e: page.console_lines.append(f"page error: {e}"))
    return page


@contextlib.contextmanager
def reported(page, server):
    """A failing check also shows the browser's console and the server's (and kernels') last output."""
    try:
        yield
    except (AssertionError, sync_api.TimeoutError) as e:
        console = "\n".join(page.console_lines[-20:]) or "(empty)"
        try:
            frames = page.evaluate("window.awFrames")
        except Exception as error:              # the page may be gone
            frames = f"unknown ({error})"
        raise AssertionError(f"{e}\n--- frames the page received: {frames}\n--- browser console:\n{console}"
                             f"\n--- server log:\n{server.log_tail()}") from None


def summary(page, scope=EXPLORER) -> str:
    return page.locator(f"{scope} .aw-summary").inner_text()


def signature(page) -> str:
    return page.evaluate(FIGURES)


#: How long no frame may reach the page before its figures count as settled (`wait_until_settled`).
QUIET_MS = 2000


def wait_until_settled(page, quiet_ms: int = QUIET_MS, timeout_ms: int = 120_000):
    """Wait until no frame has reached the page (`new_page` counts them) for quiet_ms.

    A canvas is drawn more than once as it starts (ipympl's round trips after the page loads: refresh,
    resize, draw), each time as a new picture of the same state.  On a busy machine those frames still come
    in after the first control is moved, and a step that waits for "a new figure" would take one of them
    for its own (then the next step, which returns to that state, seems to change nothing).  So every
    step starts from, and ends on, a page where no frame is on its way."""
    page.wait_for_function(
        f"() => {{ if (window.awFrames === undefined) {{ return true; }} const now = performance.now();"
        f" if (window.awSettledAt !== window.awFrames) {{ window.awSettledAt = window.awFrames;"
        f" window.awSettledSince = now; return false; }} return now - window.awSettledSince >= {quiet_ms}; }}",
        timeout=timeout_ms, polling=100)


def wait_for_new_figure(page, old: str, timeout_ms=60_000):
    """Wait until every live figure (the pole map and the Bode plot) differs from `old`, and no frame is on
    its way (`wait_until_settled`)."""
    try:
        page.wait_for_function(f"() => {{ const now = ({FIGURES})().split(' '), old = {old!r}.split(' ');"
                               f" return now.length === old.length && now.every((s, n) => s !== old[n]); }}",
                               timeout=timeout_ms)
    except sync_api.TimeoutError:
        raise AssertionError(f"the figures did not change: {old} -> {signature(page)}; {summary(page)}") from None
    wait_until_settled(page)


def wait_for_summary(page, words: str, present: bool = True, timeout_ms=60_000):
    page.wait_for_function(f"() => document.querySelector('{EXPLORER} .aw-summary').innerText.includes({words!r})"
                           f" === {'true' if present else 'false'}", timeout=timeout_ms)


def wait_for_explorer(page, timeout_ms=180_000):
    page.wait_for_selector(".widget-slider", timeout=timeout_ms)
    text = page.locator("body").inner_text()
    assert "IntSlider(" not in text and "VBox(" not in text, "a widget is shown as its text fallback"
    page.wait_for_selector(f"{EXPLORER} .aw-summary p", timeout=timeout_ms)
    page.wait_for_selector(f"{EXPLORER} .jupyter-matplotlib-canvas-div canvas", timeout=timeout_ms)
    # Both live figures drawn (an undrawn canvas has the same signature as a blank one).
    page.wait_for_function(f"() => new Set(({FIGURES})().split(' ')).size === 2", timeout=timeout_ms)
    wait_until_settled(page, timeout_ms=timeout_ms)


def exercise_explorer(page):
    """Move the p slider with the keyboard, toggle the static condition: the text and both figures change."""
    text0, image0 = summary(page), signature(page)
    assert "3rd-order model" in text0
    handle = page.locator(f"{EXPLORER} .widget-slider .noUi-handle").first
    handle.focus()
    page.keyboard.press("ArrowRight")                                  # p = 1 -> 2
    wait_for_summary(page, "6th-order")
    wait_for_new_figure(page, image0)
    image1 = signature(page)
    page.locator(f"{EXPLORER} .widget-checkbox input").first.click()                # the static condition on
    wait_for_summary(page, "with the static condition")
    wait_for_new_figure(page, image1)
    assert "stable" in summary(page)
    assert page.locator(f"{EXPLORER} .jupyter-matplotlib").count() == 2, "figures pile up, not updated in place"
    image2 = signature(page)
    assert image2 != image1
    page.locator(f"{EXPLORER} .widget-checkbox input").first.click()                # and off again
    wait_for_summary(page, "with the static condition", present=False)
    wait_for_new_figure(page, image2)                                   # both figures, not just one


ORDERS = {0: "0th-order", 1: "3rd-order", 2: "6th-order", 3: "9th-order", 4: "Not available"}


def drag_changes_figure(page):
    """Hold the p slider's handle and drag it: the figures follow before the mouse is released."""
    track = page.locator(f"{EXPLORER} .widget-slider .noUi-target").first.bounding_box()
    handle = page.locator(f"{EXPLORER} .widget-slider .noUi-handle").first
    box = handle.bounding_box()
    readout = page.locator(f"{EXPLORER} .widget-slider .widget-readout").first
    p0 = int(readout.inner_text())
    p_max = int(handle.get_attribute("aria-valuemax").split(".")[0])
    step = track["width"] / p_max
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    seen = []
    try:
        for n in (1, 2):
            if p0 + n > p_max:
                break
            before = signature(page)
            page.mouse.move(x + n * step, y, steps=4)
            page.wait_for_function(f"() => document.querySelector('{EXPLORER} .widget-slider .widget-readout')"
                                   f".innerText.trim() === '{p0 + n}'", timeout=30_000)
            wait_for_summary(page, ORDERS[p0 + n])                      # the mouse is still held down
            wait_for_new_figure(page, before)
            seen.append(summary(page))
    finally:
        page.mouse.up()
    assert len(seen) == 2 and seen[0] != seen[1], seen


def controls_inside(page, width: int):
    """Every control of the explorer lies fully inside the viewport's width and is not clipped."""
    for selector in (".widget-slider", ".widget-checkbox", ".widget-dropdown"):
        boxes = page.locator(f"{EXPLORER} {selector}")
        assert boxes.count() >= 1
        for n in range(boxes.count()):
            b = boxes.nth(n).bounding_box()
            assert b is not None and b["x"] >= 0 and b["x"] + b["width"] <= width + 0.5, (selector, b)
            clipped = boxes.nth(n).evaluate(
                "el => { const r = el.getBoundingClientRect(); let p = el.parentElement;"
                " while (p) { const s = getComputedStyle(p); if (s.overflowX !== 'visible') {"
                " const q = p.getBoundingClientRect(); if (r.left < q.left - 0.5 || r.right > q.right + 0.5)"
                " return true; } p = p.parentElement; } return false; }")
            assert not clipped, f"{selector} #{n} is cut off by its container"


def figures_fit(page, width: int, scope: str = EXPLORER):
    """The figure is at least 600 px wide, or its two panels are stacked; both canvases lie inside the
    viewport's width and inside the output area they are shown in, shrunk (if at all) without distortion."""
    canvases = page.locator(f"{scope} .jupyter-matplotlib-canvas-div canvas:first-child")
    assert canvases.count() == 2
    a, b = (canvases.nth(n).bounding_box() for n in (0, 1))
    stacked = b["y"] >= a["y"] + a["height"] - 1
    assert stacked or b["x"] + b["width"] - a["x"] >= 600, (a, b)
    for n, box in enumerate((a, b)):
        assert box["x"] >= 0 and box["x"] + box["width"] <= width + 0.5, f"canvas #{n} leaves the viewport: {box}"
        area = canvases.nth(n).evaluate(
            "el => { const r = (el.closest('.jp-OutputArea-output') || document.body).getBoundingClientRect();"
            " return [r.left, r.right]; }")
        assert area[0] - 0.5 <= box["x"] and box["x"] + box["width"] <= area[1] + 0.5, (n, box, area)
        pixels = canvases.nth(n).evaluate("el => [el.width, el.height]")
        assert abs(box["width"] / box["height"] - pixels[0] / pixels[1]) < 0.02, (n, box, pixels)
    return stacked


def open_in_lab(browser, lab, width, height, file_browser=False):
    page = new_page(browser, width, height)
    visit(page, lab.url(f"/lab/tree/{NOTEBOOK}") + "&reset")
    page.wait_for_selector(".jp-Notebook", timeout=120_000)
    try:                                        # a cold start may ask for a kernel: take the default
        page.locator(".jp-Dialog .jp-mod-accept").click(timeout=5_000)
    except sync_api.TimeoutError:
        pass
    page.wait_for_function(
        "() => !!document.querySelector('.jp-Notebook-ExecutionIndicator, .jp-Toolbar-kernelStatus')",
        timeout=60_000)
    if file_browser and not page.locator("#filebrowser").is_visible():
        page.get_by_role("menuitem", name=re.compile(r"^View$")).click()
        page.get_by_role("menuitem", name=re.compile(r"^File Browser")).click()
        page.wait_for_selector("#filebrowser", state="visible", timeout=10_000)
    page.get_by_role("menuitem", name=re.compile(r"^Run$")).click()
    page.get_by_role("menuitem", name=re.compile(r"^Run All Cells")).click()
    wait_for_explorer(page)
    # Run All leaves the last cell in view; JupyterLab does not lay out cells out of view (their text
    # reads empty), so bring the explorer back, as a reader would scroll to it.
    page.locator(EXPLORER).first.scroll_into_view_if_needed()
    page.wait_for_function(f"() => document.querySelector('{EXPLORER} .aw-summary').innerText.length > 0",
                           timeout=30_000)
    return page


def test_explorer_in_jupyterlab(lab, browser, tmp_path):
    page = open_in_lab(browser, lab, 1400, 1000)
    try:
        exercise_explorer(page)
        shot = tmp_path / "explorer.png"                       # p = 2, as the notebook's picture shows
        page.locator(EXPLORER).first.screenshot(path=str(shot))
        assert shot.stat().st_size > 10_000
        if os.environ.get("AEROWORKBOOK_UPDATE_SCREENSHOT") == "1":
            shutil.copy(shot, ROOT / "notebooks" / "figures" / "explorer.png")
        drag_changes_figure(page)
    finally:
        page.close()


def test_jupyterlab_at_800px_with_the_file_browser(lab, browser):
    page = open_in_lab(browser, lab, 800, 900, file_browser=True)
    try:
        assert page.locator("#filebrowser").is_visible()
        page.locator(f"{EXPLORER} .widget-slider").first.scroll_into_view_if_needed()
        controls_inside(page, 800)
        figures_fit(page, 800)
    finally:
        page.close()


def test_voila_app_page(app, browser):
    page = new_page(browser, 1366, 768)
    outside = []
    page.on("request", lambda r: None if r.url.startswith(("http://127.0.0.1", "data:", "blob:"))
            else outside.append(r.url))
    try:
        with reported(page, app):
            visit(page, app.url("/"))
            wait_for_explorer(page)
            assert not outside, f"the app page loads from the network: {outside}"
            text = page.locator("body").inner_text()
            for words in ("Run all", "Run All", "Exercise", "Not yet", "my_", "Answers"):
                assert words not in text, f"the app page shows {words!r}"
            # The controls and the figure on the first screen.
            for selector in (".widget-slider", ".widget-dropdown", ".jupyter-matplotlib-canvas-div"):
                for n in range(page.locator(f"{EXPLORER} {selector}").count()):
                    b = page.locator(f"{EXPLORER} {selector}").nth(n).bounding_box()
                    assert b["y"] + b["height"] <= 768 and b["x"] + b["width"] <= 1366, (selector, b)
            exercise_explorer(page)
            drag_changes_figure(page)
    finally:
        page.close()


def test_voila_app_at_800px(app, browser):
    page = new_page(browser, 800, 900)
    try:
        visit(page, app.url("/"))
        wait_for_explorer(page)
        controls_inside(page, 800)
        figures_fit(page, 800)
        page.get_by_role("tab", name="Flutter").click()
        page.wait_for_function("() => new Set((" + CANVAS_SIGNATURE.replace("SCOPE", ".aw-flutter")
                               + ")().split(' ')).size === 2", timeout=120_000)
        figures_fit(page, 800, ".aw-flutter")
    finally:
        page.close()


def test_closed_app_pages_leave_at_most_one_kernel(served, browser):
    """Load and close the app page 5 times: the closed pages' kernels end (culled within a minute)."""
    root, env = served
    server = browser_support.app(env)
    try:
        for _ in range(5):
            page = new_page(browser, 1366, 768)
            visit(page, server.url("/"))
            wait_for_explorer(page)
            page.close()
        deadline = time.time() + 90
        while server.kernels() > 1 and time.time() < deadline:
            time.sleep(2)
        assert server.kernels() <= 1, f"{server.kernels()} kernels still run after the pages were closed"
    finally:
        server.stop()


def test_flutter_explorer_sliders_move_its_root_locus(app, browser):
    page = new_page(browser, 1366, 900)
    flutter = CANVAS_SIGNATURE.replace("SCOPE", ".aw-flutter")
    try:
        visit(page, app.url("/"))
        wait_for_explorer(page)
        page.get_by_role("tab", name="Flutter").click()
        page.wait_for_selector(".aw-flutter .aw-summary p", timeout=120_000)
        page.wait_for_function(f"() => new Set(({flutter})().split(' ')).size === 2", timeout=120_000)
        assert "flutter at U = 2.184" in summary(page, ".aw-flutter")
        for n, key in ((0, "ArrowRight"), (2, "ArrowLeft")):      # the speed, then the mass ratio
            before = page.evaluate(flutter).split(" ")
            text = summary(page, ".aw-flutter")
            page.locator(".aw-flutter .widget-slider .noUi-handle").nth(n).focus()
            for _ in range(5):
                page.keyboard.press(key)
            page.wait_for_function(f"() => document.querySelector('.aw-flutter .aw-summary').innerText !== {text!r}",
                                   timeout=60_000)
            page.wait_for_function(f"() => ({flutter})().split(' ')[0] !== {before[0]!r}", timeout=60_000)
    finally:
        page.close()


def _focus_in_canvas(page) -> bool:
    return page.evaluate("() => !!(document.activeElement && document.activeElement.closest"
                         " && document.activeElement.closest('.jupyter-matplotlib-canvas-div'))")


def _focused(page) -> str:
    return page.evaluate("() => { const e = document.activeElement; return e.tagName + ' '"
                         " + (e.getAttribute('aria-label') || e.textContent.trim().slice(0, 30)); }")


def leaves_the_canvas(page, scope=EXPLORER):
    """Issue 27: once on an ipympl canvas, focus stayed there (it swallowed Tab, Shift+Tab and Escape).
    Tab passes the canvases by; a canvas focused by a click lets each of those keys take focus away."""
    page.locator(f"{scope} .widget-slider .noUi-handle").first.focus()
    seen = []
    for _ in range(8):
        page.keyboard.press("Tab")
        seen.append(_focused(page))
        assert not _focus_in_canvas(page), f"Tab stopped on a canvas: {seen}"
    for key in ("Tab", "Shift+Tab", "Escape"):
        page.locator(f"{scope} .jupyter-matplotlib-canvas-div").first.click()
        page.keyboard.press(key)
        assert not _focus_in_canvas(page), f"{key} left focus on the canvas"


def test_app_keyboard_round_trip(app, browser):
    """A keyboard-only user goes past the figures, back to the controls, and on to the Flutter tab."""
    page = new_page(browser, 1366, 768)
    try:
        with reported(page, app):
            visit(page, app.url("/"))
            wait_for_explorer(page)
            leaves_the_canvas(page)
            page.locator(f"{EXPLORER} .jupyter-matplotlib-canvas-div").first.click()
            page.keyboard.press("Shift+Tab")                  # back to the last control before the figures
            assert page.evaluate(f"() => !!document.activeElement.closest('{EXPLORER}')"), _focused(page)
            page.locator(f"{EXPLORER} .widget-slider .noUi-handle").first.focus()
            page.keyboard.press("Shift+Tab")                  # the tab bar, then the Flutter tab by arrow key
            assert page.evaluate("() => document.activeElement.getAttribute('role')") == "tab", _focused(page)
            page.keyboard.press("ArrowRight")
            page.keyboard.press("Enter")
            page.wait_for_selector(".aw-flutter .aw-summary p", state="visible", timeout=120_000)
            assert page.get_by_role("tab", name="Flutter").get_attribute("aria-selected") == "true"
            page.wait_for_function("() => new Set((" + CANVAS_SIGNATURE.replace("SCOPE", ".aw-flutter")
                                   + ")().split(' ')).size === 2", timeout=120_000)
            leaves_the_canvas(page, ".aw-flutter")
    finally:
        page.close()


def test_app_controls_and_figures_have_names_and_words(app, browser):
    """Every slider and dropdown has an accessible name (its label); each canvas is an image named after
    its figure; a one-line live region says what the Bode plot shows, and follows the controls."""
    page = new_page(browser, 1366, 768)
    try:
        with reported(page, app):
            visit(page, app.url("/"))
            wait_for_explorer(page)
            page.wait_for_selector(f"{EXPLORER} .noUi-handle[aria-label]", timeout=30_000)
            names = page.evaluate("() => Array.from(document.querySelectorAll('.aw-live .noUi-handle,"
                                  " .aw-live select')).map(e => e.getAttribute('aria-label'))")
            assert names and all(names), names
            assert page.get_by_role("slider", name="order p").count() == 1          # the shown tab's
            for name in ("data", "element"):
                assert page.get_by_role("combobox", name=name).count() == 1, name
            for name in ("pole map", "Bode plot"):
                assert page.get_by_role("img", name=re.compile(name)).count() == 1, name
            bode = page.get_by_role("status").filter(has_text="Bode plot of A_11")
            assert bode.count() == 1 and "3rd-order model" in bode.inner_text()
            page.locator(f"{EXPLORER} .widget-slider .noUi-handle").first.focus()
            page.keyboard.press("ArrowRight")
            page.wait_for_function("() => Array.from(document.querySelectorAll('.aw-bode-summary'))"
                                   ".some(e => e.innerText.includes('6th-order model'))", timeout=60_000)
    finally:
        page.close()


CONTRAST = """() => {
  const rgb = s => s.match(/[\\d.]+/g).slice(0, 4).map(Number);
  const lum = c => { const [r, g, b] = c.slice(0, 3).map(v => { v /= 255;
    return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; }); return 0.2126 * r + 0.7152 * g + 0.0722 * b; };
  const ratio = (a, b) => { const [x, y] = [lum(a), lum(b)].sort((p, q) => q - p); return (x + 0.05) / (y + 0.05); };
  const background = el => { for (; el; el = el.parentElement) { const c = rgb(getComputedStyle(el).backgroundColor);
    if (c.length < 4 || c[3] > 0) return c; } return [255, 255, 255]; };
  const tab = document.querySelector('.widget-tab .lm-TabBar-tab:not(.lm-mod-current)');
  const handle = document.querySelector('.aw-explorer .noUi-handle');
  return [ratio(rgb(getComputedStyle(tab).color), background(tab)),
          ratio(rgb(getComputedStyle(handle).borderTopColor), background(handle.parentElement))];
}"""


def test_app_contrast_meets_aa(app, browser):
    """Issue 27: the inactive tab's text was 4.47:1 and the slider handle's border 1.4:1 against WCAG AA's
    4.5:1 (text) and 3:1 (a control's outline), as computed from the page's own colours."""
    page = new_page(browser, 1366, 768)
    try:
        with reported(page, app):
            visit(page, app.url("/"))
            wait_for_explorer(page)
            text, border = page.evaluate(CONTRAST)
            assert text >= 4.5 and border >= 3.0, (text, border)
    finally:
        page.close()


def test_jupyterlab_keeps_the_inline_backend_folds_solutions_and_leaves_the_canvas(lab, browser):
    """After Run All of notebook 08 the pyplot figure drawn after the explorer is a picture of the inline
    backend (an <img>), not a third ipympl canvas; the solutions' outputs stay folded; the explorer's
    canvases let Tab and Escape go."""
    page = open_in_lab(browser, lab, 1400, 1000)
    try:
        page.wait_for_function("() => !Array.from(document.querySelectorAll('.jp-InputPrompt'))"
                               ".some(p => p.innerText.includes('*'))", timeout=180_000)
        assert page.locator(".jp-Notebook .jupyter-matplotlib").count() == 2
        assert page.locator(".jp-Notebook .jp-RenderedImage img").count() >= 1
        # the key's solutions stay folded after Run All: their answers are in the page, none is shown
        folded = page.locator(".jp-Notebook details.aw-folded")
        assert folded.count() == 2 and not folded.locator("pre").first.is_visible()
        assert page.evaluate("() => Array.from(document.querySelectorAll('details.aw-folded'))"
                             ".every(d => !d.open && d.querySelector('pre').textContent.includes('Correct.'))")
        leaves_the_canvas(page)
    finally:
        page.close()


#: A JavaScript function: for each of the explorer's figures, [still's box, canvas's box, pixels that differ
#: between the still and the live canvas, pixels] (the boxes as [x, y, width, height] in CSS pixels).
STILL_AND_CANVAS = f"""() => Array.from(document.querySelectorAll('{EXPLORER} .aw-stack')).map(stack => {{
    const img = stack.querySelector('.aw-still img');
    const canvas = stack.querySelector('.jupyter-matplotlib-canvas-div canvas');
    const box = el => {{ const r = el.getBoundingClientRect(); return [r.x, r.y, r.width, r.height]; }};
    if (!canvas.width) {{ return [box(img), box(canvas), null, 0]; }}
    const copy = document.createElement('canvas');
    copy.width = canvas.width; copy.height = canvas.height;
    const context = copy.getContext('2d');
    context.drawImage(img, 0, 0, canvas.width, canvas.height);
    const a = context.getImageData(0, 0, copy.width, copy.height).data;
    const b = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    let differ = 0;
    for (let i = 0; i < a.length; i += 4) {{
        if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) {{ differ++; }}
    }}
    return [box(img), box(canvas), differ, a.length / 4];
}})"""


def test_run_all_shows_stills_until_the_canvases_are_live(served, lab, browser):
    """On Run All the canvases' first requests wait in the kernel's queue behind the cells still to run: the
    explorer shows a still of each figure meanwhile, at the size of the figure, and the live figure covers
    it exactly, pixel for pixel (device pixel ratio 1)."""
    root, _ = served
    cells = ["import aeroworkbook as aw\n\naw.widgets.explorer()", "import time\n\ntime.sleep(10)"]
    (root / "notebooks" / "stills.ipynb").write_text(json.dumps({
        "cells": [{"cell_type": "code", "execution_count": None, "metadata": {}, "outputs": [], "source": c}
                  for c in cells],
        "metadata": {"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
        "nbformat": 4, "nbformat_minor": 5}))
    page = new_page(browser, 1400, 1000)
    try:
        visit(page, lab.url("/lab/tree/stills.ipynb") + "&reset")
        page.wait_for_selector(".jp-Notebook", timeout=120_000)
        try:
            page.locator(".jp-Dialog .jp-mod-accept").click(timeout=5_000)
        except sync_api.TimeoutError:
            pass
        page.wait_for_function("() => !!document.querySelector('.jp-Notebook-ExecutionIndicator,"
                               " .jp-Toolbar-kernelStatus')", timeout=60_000)
        page.get_by_role("menuitem", name=re.compile(r"^Run$")).click()
        page.get_by_role("menuitem", name=re.compile(r"^Run All Cells")).click()
        page.wait_for_function(f"() => {{ const s = document.querySelectorAll('{EXPLORER} .aw-still img');"
                               f" return s.length === 2 && Array.from(s).every(i => i.complete && i.naturalWidth); }}",
                               timeout=180_000)
        early = page.evaluate(STILL_AND_CANVAS)            # the second cell sleeps: nothing live yet
        assert [e[0][2:] for e in early] == [[420, 390], [480, 390]], early
        assert all(e[2] is None for e in early), f"a canvas was live before the sleeping cell ended: {early}"
        # what the reader sees there is the still, pixel for pixel (nothing covers it)
        page.locator(f"{EXPLORER} .aw-stack").first.scroll_into_view_if_needed()
        for n, stack in enumerate(page.locator(f"{EXPLORER} .aw-stack").all()):
            img = stack.locator(".aw-still img")
            seen = np.asarray(Image.open(io.BytesIO(img.screenshot())).convert("RGB"))
            url = img.get_attribute("src")
            still = np.asarray(Image.open(io.BytesIO(base64.b64decode(url.split(",", 1)[1]))).convert("RGB"))
            h, w = still.shape[:2]            # an element's shot takes in a row or column it covers in part
            assert any(np.array_equal(seen[dy:dy + h, dx:dx + w], still) for dy in (0, 1) for dx in (0, 1)), (
                f"figure {n}: what is seen ({seen.shape}) is not its still {still.shape}")
        page.wait_for_function(f"() => new Set(({FIGURES})().split(' ')).size === 2", timeout=120_000)
        wait_until_settled(page)
        for still, canvas, differ, pixels in page.evaluate(STILL_AND_CANVAS):
            assert still == pytest.approx(canvas, abs=0.5), (still, canvas)
            assert pixels > 0 and differ == 0, f"{differ} of {pixels} pixels of the live figure differ from its still"
    finally:
        page.close()
