"""The interactive explorers: ipywidgets and two live canvases on top of the plain functions.

`explorer()`: the order p, the static condition, the data source and the matrix element, with the pole
map, the Bode plot against the source's own reference and the table of poles.  `flutter_explorer()`:
the speed, the section's numbers, p and the static condition, with the root locus, V-g and V-omega.

What they show is computed without widgets (`explorer_state`, `flutter_state`, in `state` and
`flutter_state`), drawn by `figures` and sent by `canvas`; the names of those modules that the
notebooks call are here too, as `aw.widgets.<name>`.
"""

from __future__ import annotations

from functools import lru_cache, partial

from ..core import validation
from ..core.aerodata import AeroData
from ..core.errors import ArgumentTypeError, ArgumentValueError
from ..core.realization import check_order, max_order
from . import plotting
from .canvas import Blitter, Serial, live_panels, live_row
from .figures import ExplorerFigure, FlutterFigure, draw_flutter_state, draw_state
from .flutter_state import (
    DEFAULT_SYSTEM,
    FLUTTER_SYSTEMS,
    FlutterState,
    FlutterSystem,
    flutter_state,
    flutter_structure,
    flutter_system,
)
from .folding import folded
from .sources import DEFAULT_SOURCE, SOURCES, DataSource, Reference, register, source_data, source_reference
from .state import (
    CLOUD_SAMPLES,
    STABILITY,
    ExplorerState,
    Frame,
    Stability,
    check_element,
    corner_responses,
    determine_stability,
    explorer_frame,
    explorer_state,
)

__all__ = ["DataSource", "Reference", "SOURCES", "register", "source_data", "source_reference", "DEFAULT_SOURCE",
           "ExplorerState", "explorer_state", "STABILITY", "CLOUD_SAMPLES", "Stability", "determine_stability",
           "corner_responses", "Frame", "explorer_frame", "ExplorerFigure", "draw_state", "PLACEHOLDER", "explorer",
           "slider", "FlutterSystem", "FLUTTER_SYSTEMS", "DEFAULT_SYSTEM", "flutter_system", "FlutterState",
           "flutter_state", "FlutterFigure", "draw_flutter_state", "flutter_structure", "FLUTTER_PLACEHOLDER",
           "flutter_explorer", "folded"]


#: The most whole numbers a slider may offer: a few per pixel of its 260 px, beyond which a pointer cannot
#: pick one (and a range of 10**12 is a typo, not a control).
SLIDER_STEPS = 1000


def slider(description: str, min: int, max: int, value: int, continuous_update: bool = False):
    """An IntSlider, by default updating on release; the live explorer follows a drag instead.

    min <= value <= max, whole numbers at most SLIDER_STEPS apart (an IntSlider would clamp a value out of
    its range without a word)."""
    import ipywidgets as w

    if not isinstance(description, str):
        raise ArgumentTypeError(f"description must be a string; got {validation.show(description)}")
    lo, hi, value = (validation.integer(name, v) for name, v in (("min", min), ("max", max), ("value", value)))
    if not 0 <= hi - lo <= SLIDER_STEPS:
        raise ArgumentValueError(f"min and max must satisfy min <= max <= min + {SLIDER_STEPS}; got min = {lo}, "
                                 f"max = {hi}")
    if not lo <= value <= hi:
        raise ArgumentValueError(f"value must be between min = {lo} and max = {hi}; got {value}")
    continuous_update = validation.flag("continuous_update", continuous_update)

    return w.IntSlider(value=value, min=lo, max=hi, step=1, description=description,
                       continuous_update=continuous_update, style={"description_width": "initial"},
                       layout=w.Layout(width="260px", max_width="100%"))


#: The text shown where the explorer will be, by a viewer that cannot run it (before Run All).
PLACEHOLDER = "The explorer: its controls and live plots appear here when the notebook's cells are run."


def _element_options(data: AeroData) -> list:
    names = data.mode_names
    return [(f"A_{a + 1}{b + 1}: {names[a]} due to {names[b]}", (a, b)) for a in range(data.m) for b in range(data.m)]


def _html(css_class: str):
    """An HTML widget carrying a class, for the style sheet and the browser tests."""
    import ipywidgets as w

    box = w.HTML()
    box.add_class(css_class)
    return box


def _p_max(data: AeroData) -> int:
    """One beyond what the data support, so that the explorer can say why that order is not available."""
    return max(max_order(data.n_markov, False), max_order(data.n_markov, True)) + 1


def explorer(source: str = DEFAULT_SOURCE, p: int = 1, static: bool = False, element=(0, 0), still: bool = True):
    """The explorer widget: controls on top, the live figures and the pole table below, updated in place.

    still: show a picture of each figure until its canvas is live (`canvas.live_row`; on Run All in
    JupyterLab the canvases come after the notebook's last cell); the app turns it off."""
    import ipywidgets as w

    data = source_data(source)
    p, static, element = check_order(p), validation.flag("static", static), check_element(element, data.m)
    still = validation.flag("still", still)
    if p > _p_max(data):
        raise ArgumentValueError(f"p must be at most {_p_max(data)} for {source!r}; got {p}")
    c_p = slider("order p", 0, _p_max(data), p, continuous_update=True)
    c_static = w.Checkbox(value=static, description="static condition (Eq. 28)", indent=False,
                          layout=w.Layout(width="auto"))
    wide = w.Layout(width="330px", max_width="100%")
    c_source = w.Dropdown(options=list(SOURCES), value=source, description="data", layout=wide,
                          style={"description_width": "initial"})
    c_element = w.Dropdown(options=_element_options(data), value=tuple(element), description="element",
                           layout=wide, style={"description_width": "initial"})
    summary = _html("aw-summary")
    bode_text = _html("aw-bode-summary")
    bode_text.add_class("aw-live-text")                  # what the Bode plot shows, said as it changes
    table = _html("aw-pole-table")
    plotting.use_style()
    (fig_poles, fig_bode), css = live_panels(("pole map of the model; its poles are listed in the table below",
                                              "Bode plot of the chosen element; the line below says what it shows"))
    ax_amp = fig_bode.add_subplot(2, 1, 1)
    panels = ExplorerFigure(fig_poles.add_subplot(1, 1, 1), (ax_amp, fig_bode.add_subplot(2, 1, 2, sharex=ax_amp)),
                            animated=True)
    blitters = [Blitter(fig, panels.draw_dynamic, key=partial(panels.background_key, fig))
                for fig in (fig_poles, fig_bode)]
    fig_poles.subplots_adjust(left=0.17, right=0.96, top=0.80, bottom=0.13)   # the legend and title on top
    fig_bode.subplots_adjust(left=0.17, right=0.97, top=0.80, bottom=0.13, hspace=0.12)

    serial = Serial()

    def state():
        state = explorer_state(c_source.value, c_p.value, c_static.value, c_element.value)
        summary.value = f"<p>{state.summary}</p>"
        bode_text.value = f"<p>{state.bode_summary}</p>"
        table.value = state.poles_html() if state.model is not None else ""
        return state

    update = serial.updater(state, panels, blitters)

    def new_source(change):
        # Any number of modes and Markov parameters: the element list and the slider follow the data.
        d = source_data(change["new"])
        with serial.setting():
            c_p.max = _p_max(d)
            options = _element_options(d)
            keep = c_element.value if c_element.value in [v for _, v in options] else (0, 0)
            c_element.options = options
            c_element.value = keep

    c_source.observe(new_source, names="value")
    for control in (c_p, c_static, c_source, c_element):
        control.observe(update, names="value")
    update()
    row = w.Layout(display="flex", flex_flow="row wrap", align_items="center", grid_gap="4px 16px")
    controls = w.HBox([c_p, c_static, c_source, c_element], layout=row)
    with serial:
        figures = live_row(blitters, css, still)
    box = _placeholder_box([controls, summary, figures, bode_text, table], PLACEHOLDER)
    box.add_class("aw-explorer")
    box.add_class("aw-live")
    box.controls = {"p": c_p, "static": c_static, "source": c_source, "element": c_element}
    box.figures, box.table, box.summary, box.panels = (fig_poles, fig_bode), table, summary, panels
    box.bode_summary = bode_text
    return box


@lru_cache(maxsize=4)
def _box_class(text: str):
    import ipywidgets as w

    class Explorer(w.VBox):
        """An explorer's box; a viewer without the widget state shows `text`, not a widget repr."""

        def __repr__(self):
            return text

    return Explorer


def _placeholder_box(children, text: str):
    return _box_class(text)(children)


#: What a viewer that cannot run the flutter explorer shows where it will be.
FLUTTER_PLACEHOLDER = "The flutter explorer: its controls and live plots appear here when the cells are run."


def _section_sliders(style, layout):
    """The sliders of the section's numbers (mass ratio, frequency ratio, elastic axis), from `cases.section`."""
    import ipywidgets as w

    from ..cases import section

    def make(value, lo, hi, step, description, fmt):
        return w.FloatSlider(value=value, min=lo, max=hi, step=step, description=description,
                             continuous_update=False, readout_format=fmt, style=style, layout=layout())

    return (make(section.MASS_RATIO, 5.0, 100.0, 1.0, "mass ratio μ", ".0f"),
            make(section.FREQUENCY_RATIO, 0.1, 1.2, 0.01, "ω_h / ω_θ", ".2f"),
            make(section.ELASTIC_AXIS, -0.55, 0.35, 0.01, "elastic axis a", ".2f"))


#: The speed slider's lowest value (U = 0 has no aerodynamic forces to show).
U_MIN = 0.05


def _flutter_controls(spec: FlutterSystem, U, p, static) -> tuple:
    """U, p and static checked against the sliders' ranges, which would clamp them without a word."""
    U, p = validation.number("U", U), check_order(p)
    if not U_MIN <= U <= spec.U_max:
        raise ArgumentValueError(f"U must be between {U_MIN} and {spec.U_max:g} (the speed slider of the "
                                 f"{spec.label}); got {validation.show(U)}")
    if p > spec.p_max:
        raise ArgumentValueError(f"p must be at most {spec.p_max} for the {spec.label}; got {p}")
    return U, p, validation.flag("static", static)


def flutter_explorer(system: str = DEFAULT_SYSTEM, U: float = 2.0, p: int = 2, static: bool = True,
                     still: bool = True):
    """The flutter explorer: sliders for the speed, the section's mass ratio, frequency ratio and elastic
    axis, the order p and the static condition; the root locus with the current speed marked, V-g and
    V-omega of p-k beside the state equation's roots, and each flutter speed.  Updated in place.

    system: a name of FLUTTER_SYSTEMS ("section" or "wing"); still: as for `explorer`."""
    import ipywidgets as w

    spec = flutter_system(system)
    U, p, static = _flutter_controls(spec, U, p, static)
    still = validation.flag("still", still)
    style = {"description_width": "initial"}

    def narrow():         # one Layout each: the section's sliders are hidden on their own
        return w.Layout(width="290px", max_width="100%")

    c_system = w.Dropdown(options=[(s.label, s.name) for s in FLUTTER_SYSTEMS.values()], value=system,
                          description="system", style=style, layout=w.Layout(width="230px", max_width="100%"))
    c_U = w.FloatSlider(value=U, min=U_MIN, max=spec.U_max, step=0.01, description="speed U",
                        continuous_update=True, readout_format=".2f", style=style, layout=narrow())
    c_mu, c_sigma, c_a = _section_sliders(style, narrow)
    c_p = slider("order p", 0, spec.p_max, p)
    c_p.layout = narrow()
    c_static = w.Checkbox(value=static, description="static condition (Eq. 28)", indent=False,
                          layout=w.Layout(width="auto"))
    structure = _html("aw-structure")
    summary = _html("aw-summary")
    summary.add_class("aw-live-text")                    # the figures' flutter points and verdict, in words
    plotting.use_style()
    (fig_locus, fig_vg), css = live_panels(("root locus of the state equation; the summary above gives its "
                                            "flutter points", "V-g and V-omega diagrams; the summary above "
                                            "gives the flutter speeds"))
    ax_g = fig_vg.add_subplot(2, 1, 1)
    panels = FlutterFigure(fig_locus.add_subplot(1, 1, 1), ax_g, fig_vg.add_subplot(2, 1, 2, sharex=ax_g),
                           animated=True)
    fig_locus.subplots_adjust(left=0.17, right=0.96, top=0.92, bottom=0.13)
    fig_vg.subplots_adjust(left=0.17, right=0.97, top=0.86, bottom=0.13, hspace=0.12)   # the legend on top
    blitters = [Blitter(fig, panels.draw_dynamic, key=panels.background_key, draw_layer=panels.draw_layer)
                for fig in (fig_locus, fig_vg)]
    serial = Serial()

    def state():
        state = flutter_state(c_system.value, c_U.value, c_p.value, c_static.value, c_mu.value, c_sigma.value,
                              c_a.value)
        summary.value = f"<p>{state.summary}</p>"
        return state

    update = serial.updater(state, panels, blitters)

    def new_system(change):
        chosen = flutter_system(change["new"])
        with serial.setting():
            for c in (c_mu, c_sigma, c_a):      # the section's own: hidden where unused, not shown greyed
                c.disabled = not chosen.sliders
                c.layout.display = None if chosen.sliders else "none"
            structure.value = f"<p><i>{chosen.describe()}</i></p>"
            c_U.max = chosen.U_max
            c_p.max = chosen.p_max

    def new_speed(change):
        # The front end puts the first value on its slider's grid (2.0 comes back as 1.9999999999999998):
        # no new state, and no full draw of both figures before the first frame.
        if abs(change["new"] - change["old"]) > 1e-9 * c_U.max:
            update()

    c_system.observe(new_system, names="value")
    c_U.observe(new_speed, names="value")
    for control in (c_system, c_mu, c_sigma, c_a, c_p, c_static):
        control.observe(update, names="value")
    new_system({"new": system})
    update()
    row = w.Layout(display="flex", flex_flow="row wrap", align_items="center", grid_gap="4px 16px")
    controls = w.HBox([c_system, c_U, c_p, c_static, c_mu, c_sigma, c_a], layout=row)
    with serial:
        figures = live_row(blitters, css, still)
    box = _placeholder_box([controls, structure, summary, figures], FLUTTER_PLACEHOLDER)
    box.add_class("aw-flutter")
    box.add_class("aw-live")
    box.controls = {"system": c_system, "U": c_U, "mu": c_mu, "sigma": c_sigma, "a": c_a, "p": c_p,
                    "static": c_static}
    box.figures, box.summary, box.structure, box.panels = (fig_locus, fig_vg), summary, structure, panels
    return box
