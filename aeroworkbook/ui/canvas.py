"""The explorers' live canvases: matplotlib figures on ipympl canvas widgets that send whole frames, the
CSS that lets them shrink to a narrow output area, a still of each figure's first frame shown until its
canvas is live (`live_row`), redraws over a saved background (`Blitter`) and one update at a time
(`Serial`).  ipympl is imported without making it pyplot's backend.
"""

from __future__ import annotations

import contextlib
import os
import sys
import threading
import time
from functools import lru_cache

from ..core import validation as _v
from ..core.errors import ArgumentTypeError

__all__ = ["PANEL_PX", "PANEL_SHAPES", "live_figure", "fit_css", "CONTRAST_CSS", "contrast_css", "accessibility_html",
           "live_panels", "still_html", "live_row", "Blitter", "Serial"]

#: Figure size of each live panel, in pixels (dpi 100): two side by side fit 1366 px; in a narrower
#: output area they stack, and shrink to its width where it is narrower than a panel (`fit_css`).
PANEL_PX = (420, 390)
#: The largest side of a live figure, in pixels: each frame is sent whole (an RGBA buffer of w x h x 4 bytes).
MAX_PANEL_PX = 4000


@lru_cache(maxsize=1)
def _ipympl():
    """ipympl's backend module, imported without making it pyplot's backend: importing ipympl does that,
    and a figure drawn with pyplot after the explorer must stay a picture (the inline backend)."""
    import sys

    import matplotlib

    if "ipympl.backend_nbagg" in sys.modules:
        return sys.modules["ipympl.backend_nbagg"]
    use, matplotlib.use = matplotlib.use, lambda *args, **kwargs: None    # ipympl/__init__ calls it
    try:
        from ipympl import backend_nbagg
    finally:
        matplotlib.use = use
    return backend_nbagg


#: AEROWORKBOOK_TRACE_FRAMES=1 prints a line to the kernel's stderr (the server's log) for every update and
#: every frame sent: the browser tests set it, so that a figure that does not change tells whether the
#: kernel sent it.
_TRACE_FRAMES = os.environ.get("AEROWORKBOOK_TRACE_FRAMES", "") == "1"


def _trace(what: str) -> None:
    print(f"aeroworkbook {time.monotonic():.3f}: {what}", file=sys.__stderr__, flush=True)


@lru_cache(maxsize=1)
def _live_canvas_class():
    Canvas = _ipympl().Canvas

    class LiveCanvas(Canvas):
        """ipympl's canvas widget, sending every frame whole.

        The front end loads each frame as an image; when the next one arrives before the last has
        loaded (a fast drag, a busy browser), the last is never drawn.  A frame sent as a difference
        to the one before would then be painted over a stale picture, and the figure would stay wrong
        until the next whole frame: every frame here is whole, so the latest one is always right.
        """

        def draw(self):
            self._force_full = True
            super().draw()

        def blit_whole(self, bbox=None):
            self._force_full = True
            self.blit(bbox)

        def send_binary(self, data):
            super().send_binary(data)
            if _TRACE_FRAMES:
                _trace(f"frame sent by canvas {self.model_id[:8]} ({len(data)} bytes)")

        def __init__(self, figure, *args, **kwargs):
            super().__init__(figure, *args, **kwargs)
            self.on_msg(self._resizing_off)
            if _TRACE_FRAMES:
                self.on_msg(lambda _w, content, _b: _trace(f"canvas {self.model_id[:8]} handled {content.get('type')}"))

        def _resizing_off(self, _widget, content, _buffers):
            if content.get("type") == "initialized":
                # The front end turns resizing on once its kernel is live: a drag on the corner would
                # resize the panel, not move anything the explorer shows.  Off again.
                self.send_state("resizable")

    return LiveCanvas


def live_figure(width_px: int, height_px: int):
    """A matplotlib Figure on its own ipympl canvas widget (pyplot and the inline backend untouched)."""
    from matplotlib.figure import Figure

    width_px = _v.integer("width_px", width_px, minimum=50, maximum=MAX_PANEL_PX)
    height_px = _v.integer("height_px", height_px, minimum=50, maximum=MAX_PANEL_PX)
    FigureManager = _ipympl().FigureManager

    fig = Figure(figsize=(width_px / 100, height_px / 100), dpi=100)
    canvas = _live_canvas_class()(fig)
    FigureManager(canvas, 0)
    canvas.header_visible = False
    canvas.footer_visible = False
    canvas.resizable = False
    canvas.toolbar_visible = False
    canvas.layout.flex = "0 0 auto"
    return fig


def fit_css() -> str:
    """CSS that lets each live canvas scale down to the width it is given, keeping its aspect ratio.

    ipympl sets every canvas's size in pixels; in a narrow output area (JupyterLab at 800 px with the
    file browser open leaves about 370 px) the panels would be cut off on the right.  The figures keep
    their pixel size where there is room and shrink, text and all, where there is not.
    """
    rules = [".aw-live .jupyter-matplotlib, .aw-live .jupyter-matplotlib-figure,"
             " .aw-live .jupyter-matplotlib-canvas-container { max-width: 100%; min-width: 0; }",
             ".aw-live .jupyter-matplotlib-canvas-container { overflow: hidden; }",
             ".aw-live .jupyter-matplotlib-canvas-div { max-width: calc(100% - 4px); height: auto !important; }",
             ".aw-live .jupyter-matplotlib-canvas-div canvas { width: 100% !important; height: 100% !important; }",
             # A live figure over its still (`live_row`): both in one grid cell, the canvas on top.
             ".aw-live .widget-box.aw-stack { display: grid; grid-template-columns: minmax(0, auto); max-width: 100%;"
             " min-width: 0; flex: 0 1 auto; }",
             ".aw-live .aw-stack > * { grid-area: 1 / 1; align-self: start; justify-self: start; }",
             ".aw-live .aw-stack > .jupyter-matplotlib { z-index: 1; }",
             ".aw-live .aw-stack > .aw-still { margin: 0; padding: 0; min-width: 0; max-width: 100%; height: auto;"
             " line-height: 0; }",
             f".aw-live .aw-still img {{ display: block; margin: {STILL_MARGIN_PX}px; max-width: calc(100% -"
             f" {2 * STILL_MARGIN_PX}px); height: auto; }}"]
    for name, (width, height) in PANEL_SHAPES.items():
        rules.append(f".aw-live .{name} .jupyter-matplotlib-canvas-div {{ aspect-ratio: {width} / {height}; }}")
    return "<style>" + "\n".join(rules) + "</style>"


#: Where ipympl puts a canvas in its widget (the widget's margin, 2 px, and the canvas's own, 2 px): a still
#: sits there too, so that the live figure covers it exactly.
STILL_MARGIN_PX = 4

#: The two panel shapes of the live explorers (CSS class: width, height in pixels).
PANEL_SHAPES = {"aw-panel-narrow": PANEL_PX, "aw-panel-wide": (PANEL_PX[0] + 60, PANEL_PX[1])}

#: Colours that pass WCAG AA on the widgets' white: text 4.5:1, a control's outline 3:1.  The inactive
#: tab's text (#595959: 7.0:1) and the slider handle's border (#767676: 4.5:1); JupyterLab's light theme
#: gives them 4.47:1 and 1.4:1.
CONTRAST_CSS = (".jupyter-widgets.widget-tab > .lm-TabBar .lm-TabBar-tab:not(.lm-mod-current),"
                " .jupyter-widgets.widget-tab > .p-TabBar .p-TabBar-tab:not(.p-mod-current)"
                " { color: #595959; opacity: 1; }\n"
                ".aw-live .widget-slider .noUi-handle { border: 1px solid #767676; }\n"
                ".aw-live .widget-slider .noUi-handle:focus-visible"
                " { outline: 2px solid #1a5fb4; outline-offset: 1px; }")


def contrast_css() -> str:
    """The explorers' colours for WCAG AA contrast (`CONTRAST_CSS`), as a style element."""
    return f"<style>{CONTRAST_CSS}</style>"


#: What the page needs that the widgets cannot say from Python, run once per explorer in the browser:
#: ipympl's canvas takes focus with Tab and swallows every key (Tab, Escape included), so a keyboard
#: user could not leave it; the sliders and dropdowns carry no accessible name; the canvases no text.
#: The canvases leave the Tab order (a click may still focus one: Tab, Shift+Tab and Escape then go on,
#: not to matplotlib, which the explorers do not use keys for), each canvas is an image named after its
#: figure, each control is named by its label, and the text boxes of class aw-live-text are live regions.
_ACCESSIBILITY_JS = """(function accessible(img, names) {
  var root = img.closest('.aw-live');
  if (!root) { return setTimeout(function () { accessible(img, names); }, 200); }
  if (root.dataset.awAccessible) { return; }
  root.dataset.awAccessible = '1';
  function name(box) { var l = box.querySelector('.widget-label'); return l ? l.textContent.trim() : ''; }
  function set(el, key, value) { if (el && value && el.getAttribute(key) !== value) { el.setAttribute(key, value); } }
  function mark() {
    Object.keys(names).forEach(function (cls) {
      root.querySelectorAll('.' + cls + ' .jupyter-matplotlib-canvas-div').forEach(function (div) {
        set(div, 'tabindex', '-1'); set(div, 'role', 'img'); set(div, 'aria-label', names[cls]);
      });
    });
    root.querySelectorAll('.widget-slider').forEach(function (box) {
      set(box.querySelector('.noUi-handle'), 'aria-label', name(box));
      set(box.querySelector('.widget-readout'), 'aria-label', name(box) + ', typed value'); });
    root.querySelectorAll('.widget-dropdown').forEach(function (box) {
      set(box.querySelector('select'), 'aria-label', name(box)); });
    root.querySelectorAll('.aw-live-text').forEach(function (box) {
      set(box, 'role', 'status'); set(box, 'aria-live', 'polite'); });
  }
  root.addEventListener('keydown', function (e) {
    var div = e.target.closest && e.target.closest('.jupyter-matplotlib-canvas-div');
    if (!div || (e.key !== 'Tab' && e.key !== 'Escape')) { return; }
    e.stopPropagation();
    if (e.key === 'Escape') { div.blur(); }
  }, true);
  mark();
  new MutationObserver(mark).observe(root, {childList: true, subtree: true});
})"""


def accessibility_html(names: dict) -> str:
    """HTML that runs `_ACCESSIBILITY_JS` once in the page (an image that fails to load: the HTML widget
    runs no script element).  names: panel CSS class -> the accessible name of its canvas (at most 200
    characters); the classes go into a CSS selector, so each must be a CSS identifier."""
    import html
    import json
    import re

    if not isinstance(names, dict) or not all(
            isinstance(c, str) and re.fullmatch(r"-?[_a-zA-Z][_a-zA-Z0-9-]*", c) and isinstance(n, str)
            and len(n) <= 200 for c, n in names.items()):
        raise ArgumentTypeError("names must be a dict of panel CSS class (an identifier) -> accessible name (a "
                                f"string of at most 200 characters); got {_v.show(names)}")

    call = _ACCESSIBILITY_JS + "(this, " + json.dumps(names) + ")"
    call = " ".join(line.strip() for line in call.splitlines())
    return f'<img alt="" src="data:," style="display:none" onerror="{html.escape(call, quote=True)}">'


def live_panels(names=("", "")):
    """The two live figures of an explorer (narrow, wide) and an invisible widget holding their CSS and
    what makes them usable by keyboard and screen reader (`accessibility_html`); names: the accessible
    name of each figure."""
    import ipywidgets as w

    if (isinstance(names, (str, bytes)) or not isinstance(names, (tuple, list)) or len(names) != len(PANEL_SHAPES)
            or not all(isinstance(n, str) and len(n) <= 200 for n in names)):
        raise ArgumentTypeError(f"names must be {len(PANEL_SHAPES)} accessible names (strings of at most 200 "
                                f"characters), one per panel; got {_v.show(names)}")
    figures = []
    for name, size in PANEL_SHAPES.items():
        fig = live_figure(*size)
        fig.canvas.add_class(name)
        figures.append(fig)
    page = fit_css() + contrast_css() + accessibility_html(dict(zip(PANEL_SHAPES, names)))
    return figures, w.HTML(page, layout=w.Layout(display="none"))



def still_html(fig) -> str:
    """The figure as it is now, an <img> to show until its live canvas has a frame (`live_row`).

    Drawn here by Agg, on the figure's own canvas, without sending a frame: before the page says the canvas
    is `initialized`, a frame sent would break its start-up.  The image is decorative to a screen reader
    (the canvas carries the figure's name) and has the figure's size in CSS pixels (on a screen of device
    pixel ratio 2 it is blurred until the live frame comes)."""
    import base64
    import io

    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from PIL import Image

    if not isinstance(fig, Figure) or not isinstance(fig.canvas, FigureCanvasAgg):
        raise ArgumentTypeError(f"fig must be a matplotlib Figure on an Agg canvas (from live_figure); got "
                                f"{_v.show(fig)}")
    FigureCanvasAgg.draw(fig.canvas)
    with io.BytesIO() as png:
        Image.fromarray(np.asarray(fig.canvas.buffer_rgba())).save(png, format="png")
        data = base64.b64encode(png.getvalue()).decode("ascii")
    width, height = fig.canvas.get_width_height()
    return f'<img alt="" width="{width}" height="{height}" src="data:image/png;base64,{data}">'


def live_row(blitters, page, still: bool = True):
    """The blitters' live figures in a row that wraps, each over a still of it (`still_html`) if `still`,
    and the page's widget from `live_panels`.  Call it once the figures' artists show the first state.

    A canvas shows nothing until the page has asked the kernel for a frame, and on Run All in JupyterLab
    those requests wait behind every cell still to run: the still shows the figure meanwhile (drawn anew
    by its blitter on every update until then), and the live frame, drawn over it in the same place,
    replaces it.  Where the kernel is idle when the page asks (a Voila app: it runs the notebook before
    it sends the widgets), the live frame comes 0.1-0.2 s after the widgets, and a still would only add
    its drawing to the start-up."""
    import ipywidgets as w

    if isinstance(blitters, (str, bytes)) or not isinstance(blitters, (tuple, list)) or not blitters or not all(
            isinstance(b, Blitter) for b in blitters):
        raise ArgumentTypeError(f"blitters must be a list of Blitter, one per live figure; got {_v.show(blitters)}")
    if not isinstance(page, w.Widget):
        raise ArgumentTypeError(f"page must be the widget from live_panels; got {_v.show(page)}")
    still = _v.flag("still", still)
    stacks = []
    for blitter in blitters:
        children = [blitter.fig.canvas]
        if still:
            blitter.still = w.HTML(still_html(blitter.fig))
            blitter.still.add_class("aw-still")
            children.insert(0, blitter.still)
        stack = w.Box(children)
        stack.add_class("aw-stack")
        stacks.append(stack)
    return w.HBox([*stacks, page], layout=w.Layout(flex_flow="row wrap"))


class Blitter:
    """Redraw a live figure's animated artists over its saved background; a full draw saves a new one.

    draw_dynamic(fig) draws the figure's animated artists.  draw_layer(fig), if given, draws the animated
    artists that change only with a full refresh (the flutter explorer's loci): they are drawn once over
    the background and kept with it, so that a refresh that is not full draws only draw_dynamic's.
    key(), if given, names what the background shows (the panels' frame: limits, titles, legends): a
    background drawn once for a key is kept (`BACKGROUNDS` of them, the latest), so that coming back to a
    frame (a data source, an element, a system, limits kept while a slider moves) restores its pixels
    instead of drawing the whole figure again.
    """

    #: How many backgrounds each figure keeps: one element more than a 3 x 3 matrix has, so that a reader
    #: going through the elements in turn finds each one kept (with 8, each was drawn anew every time).  One
    #: is 420 x 390 x 4 bytes (0.66 MB; 2.6 MB on a screen of device pixel ratio 2), so the four live figures
    #: of the app keep at most 28 MB (112 MB).
    BACKGROUNDS = 10

    def __init__(self, fig, draw_dynamic, key=None, draw_layer=None):
        from matplotlib.figure import Figure

        if not isinstance(fig, Figure):
            raise ArgumentTypeError(f"fig must be a matplotlib Figure (from live_figure); got {_v.show(fig)}")
        for name, f in (("draw_dynamic", draw_dynamic), ("key", key), ("draw_layer", draw_layer)):
            if not callable(f) and not (f is None and name != "draw_dynamic"):
                raise ArgumentTypeError(f"{name} must be a function{'' if name == 'draw_dynamic' else ' or None'};"
                                        f" got {_v.show(f)}")
        self.fig, self.draw_dynamic, self.key, self.draw_layer = fig, draw_dynamic, key, draw_layer
        self.background = self.layered = None
        self.still = None         # the still shown until the canvas is live (set by live_row)
        self._kept: dict = {}
        fig.canvas.mpl_connect("draw_event", self._on_draw)

    def _key(self):
        """What the background shows, with the canvas's size in pixels (a new device pixel ratio draws anew)."""
        if self.key is None:
            return None
        return (self.fig.canvas.get_width_height(physical=True), self.key())

    def _on_draw(self, event):
        self.background = self.fig.canvas.copy_from_bbox(self.fig.bbox)
        key = self._key()
        if key is not None:
            self._kept.pop(key, None)
            self._kept[key] = self.background
            while len(self._kept) > self.BACKGROUNDS:
                self._kept.pop(next(iter(self._kept)))
        self._layer()
        self.draw_dynamic(self.fig)

    def _layer(self) -> None:
        """Over the background just drawn or restored: the layer's artists, kept as the layered background."""
        if self.draw_layer is None:
            self.layered = self.background
        else:
            self.draw_layer(self.fig)
            self.layered = self.fig.canvas.copy_from_bbox(self.fig.bbox)

    def _draw(self) -> None:
        # Once a front end is there, a full redraw now, not draw_idle(): ipympl's draw_idle asks the
        # front end to ask back for a draw, and the front end ignores that request while it waits for
        # an earlier frame.  Before it is there (it says `initialized`), a frame sent would break its
        # start-up (the canvas stays 0 x 0), so the draw waits for it.
        # Meanwhile the still, if there is one, shows each new state.
        if self.live:
            self.fig.canvas.draw()
        else:
            if self.still is not None:
                self.still.value = still_html(self.fig)
            self.fig.canvas.draw_idle()

    def _blit(self, background, layer: bool) -> bool:
        """The animated artists over `background`; False if it no longer fits the canvas."""
        try:
            self.fig.canvas.restore_region(background)
        except (ValueError, RuntimeError):     # the canvas was resized since the background was saved
            self.background = self.layered = None
            return False
        if layer:
            self._layer()
        self.draw_dynamic(self.fig)
        self.fig.canvas.blit_whole(self.fig.bbox)
        return True

    @property
    def live(self) -> bool:
        """Whether the page has said the canvas is `initialized` (ipympl then stops syncing its data URL)."""
        return not getattr(self.fig.canvas, "syncing_data_url", True)

    def refresh(self, full: bool) -> None:
        if full:
            kept = self._kept.get(self._key()) if self.key is not None else None
            if kept is not None and self.live:
                self.background = kept
                if self._blit(kept, layer=True):
                    return
            self._draw()
            return
        if not self.live or self.layered is None or not self._blit(self.layered, layer=False):
            self._draw()


class Serial:
    """One explorer update at a time, and none while `holding` (the controls being set together).

    ipykernel 7 may handle widget messages on a second thread (a subshell) while the first is still
    computing and drawing.  Two threads drawing one figure at once sent a half-drawn frame: the
    flutter explorer's first switch to the wing showed empty axes.  `with serial:` waits its turn.
    """

    def __init__(self):
        self._lock, self.holding = threading.RLock(), False

    def __enter__(self):
        self._lock.acquire()
        return self

    def __exit__(self, *_):
        self._lock.release()

    @contextlib.contextmanager
    def setting(self):
        """Set several controls together: the updates they trigger wait, and are skipped, until the end."""
        with self:
            self.holding = True
            try:
                yield
            finally:
                self.holding = False

    def updater(self, compute, panels, blitters):
        """The controls' callback: compute a state and draw it on the panels (unless controls are being set
        together)."""
        def update(*_):
            with self:
                if self.holding:
                    return
                if _TRACE_FRAMES:
                    _trace(f"update of canvases {' '.join(b.fig.canvas.model_id[:8] for b in blitters)}"
                           f" in thread {threading.current_thread().name}")
                full = panels.update(compute())
                for blitter in blitters:
                    blitter.refresh(full)
                if _TRACE_FRAMES:
                    _trace(f"update drawn ({'full' if full else 'blit'})")
        return update
