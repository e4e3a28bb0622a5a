"""The interactive explorer: the order p, the static condition, the data source and the matrix element,
with the pole map, the Bode plot against the vortex method and the table of poles.

`explorer_state` is a plain function that computes everything the widgets show (tested without any
widgets); `draw_state` draws it; `explorer()` puts ipywidgets on top.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from . import example, paper, validation
from .model import FiniteStateModel, build_model
from .realization import check_order, max_order

__all__ = ["SOURCES", "ExplorerState", "explorer_state", "draw_state", "explorer", "slider"]

#: Data sources: the printed Table 1, or our lattice on a grid (nc x ns on the semispan).
SOURCES = {
    "printed Table 1": None,
    "our lattice, 10 x 15": (10, 15),
    "our lattice, 20 x 30 (default)": (20, 30),
    "our lattice, 40 x 30": (40, 30),
}
#: The reference ("vortex method") always comes from a lattice: for the printed Table 1, the default grid.
REFERENCE_GRID = example.GRID
K = example.FIGURE_K


@lru_cache(maxsize=8)
def source_data(source: str):
    """The AeroData of a source (cached in memory; the lattice's also on disk)."""
    if source not in SOURCES:
        raise ValueError(f"unknown data source {source!r}; choose one of {list(SOURCES)}")
    grid = SOURCES[source]
    if grid is None:
        return paper.table1()
    # Up to six Markov parameters, as many as the grid's time response supports (error <= 10 %).
    result = example.lattice(grid, n_markov=6, max_error=np.inf)
    return result.truncated(result.supported_markov(0.1))


@lru_cache(maxsize=8)
def reference(grid):
    """(k, A_ref): the lattice's harmonic solution on `grid` at the explorer's reference frequencies."""
    return example.REFERENCE_K, example.reference(grid)


@dataclass
class ExplorerState:
    """What the explorer shows for one setting of its controls."""

    source: str
    p: int
    static: bool
    element: tuple
    mode_names: tuple
    model: FiniteStateModel | None
    message: str
    k: np.ndarray
    curves: list = field(default_factory=list)       # (label, values) of the model and the 0th order
    reference: tuple | None = None                   # (label, k_ref, values)
    poles: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))

    @property
    def stable(self) -> bool | None:
        return None if self.model is None else self.model.is_stable()

    def pole_table(self) -> list:
        """Rows (number, real part, imaginary part, stable) of the poles, as text."""
        return [(i + 1, f"{z.real:.4f}", f"{z.imag:.4f}", "yes" if z.real < 0 else "NO")
                for i, z in enumerate(self.poles)]

    def pole_table_html(self) -> str:
        if self.model is None:
            return f"<p class='aw-message'><b>Not available.</b> {self.message}</p>"
        cell = "style='padding: 0 14px; text-align: right'"
        head = (f"<table class='aw-poles'><thead><tr><th {cell}>pole</th><th {cell}>Re</th><th {cell}>Im</th>"
                f"<th {cell}>stable</th></tr></thead><tbody>")
        body = "".join(f"<tr><td {cell}>{n}</td><td {cell}>{re}</td><td {cell}>{im}</td><td {cell}>{st}</td></tr>"
                       for n, re, im, st in self.pole_table())
        verdict = "stable" if self.stable else "UNSTABLE: a pole in the right half plane"
        summary = f"<p><b>{self.model.name}</b> (N = {self.model.order}): {verdict}. {self.message}</p>"
        return summary + head + body + "</tbody></table>"


def explorer_state(source: str = "printed Table 1", p: int = 1, static: bool = False, element=(0, 0),
                   k=None) -> ExplorerState:
    """Build the model for the controls and collect what the explorer draws.

    An impossible combination (more Markov parameters than the source holds) comes back with
    model None and a message saying why, never as an exception.
    """
    if not isinstance(source, str):
        raise ValueError(f"source must be one of {list(SOURCES)}; got {source!r}")
    data = source_data(source)
    p = check_order(p)
    static = validation.flag("static", static)
    if isinstance(element, str) or not np.iterable(element) or len(element) != 2:
        raise ValueError(f"element must be a pair (i, j); got {element!r}")
    i, j = (validation.integer("element", e) for e in element)
    if not (0 <= i < data.m and 0 <= j < data.m):
        raise ValueError(f"element must index the {data.m} x {data.m} matrix; got {element!r}")
    k = K if k is None else np.asarray(k, dtype=float)
    k_ref, A_ref = reference(SOURCES[source] or REFERENCE_GRID)
    grid_text = f" (our lattice, {REFERENCE_GRID[0]} x {REFERENCE_GRID[1]})"
    ref_label = "vortex method" + ("" if SOURCES[source] else grid_text)
    zeroth = build_model(data, 0)
    state = ExplorerState(source, int(p), bool(static), (i, j), data.mode_names, None, "", k,
                          curves=[("0th order", zeroth.frequency_response(k)[:, i, j])],
                          reference=(ref_label, k_ref, A_ref[:, i, j]))
    top = max_order(data.n_markov, static)
    if p > top:
        need = 2 * p - 1 if static else 2 * p
        state.message = (f"p = {p}{' with the static condition' if static else ''} needs {need} Markov parameters; "
                         f"the {source} holds {data.n_markov}, enough for p <= {top}.")
        return state
    model = build_model(data, p, static)
    state.model = model
    state.poles = model.poles()
    if model.conditioning is not None and model.conditioning.ill_conditioned:
        state.message = (f"cond(S0) = {model.conditioning.cond_S0:.2g}: the poles may be off by up to "
                         f"{model.conditioning.error:.0%} for data of this precision (notebook 03).")
    if p > 0:
        state.curves.append((model.name, model.frequency_response(k)[:, i, j]))
    return state


def draw_state(state: ExplorerState, fig=None):
    """Pole map (left) and Bode plot of the chosen element (right), on one figure."""
    import matplotlib.pyplot as plt

    from . import plotting

    if fig is None:
        fig = plt.figure(figsize=(11, 4.6))
    fig.clear()
    grid = fig.add_gridspec(2, 2, width_ratios=(1, 1.35))
    ax_poles = fig.add_subplot(grid[:, 0])
    ax_amp = fig.add_subplot(grid[0, 1])
    ax_phase = fig.add_subplot(grid[1, 1], sharex=ax_amp)
    if state.model is not None and state.model.order:
        plotting.pole_map([state.model], [state.model.name], ax=ax_poles)
    else:
        ax_poles.text(0.5, 0.5, "no augmented states" if state.model is not None else "not available",
                      ha="center", va="center", transform=ax_poles.transAxes)
        ax_poles.set_xlabel("Re $\\lambda$")
        ax_poles.set_ylabel("Im $\\lambda$")
    ax_poles.set_title("poles in the s plane")
    i, j = state.element
    names = state.mode_names
    plotting.bode(state.k, state.curves, axes=(ax_amp, ax_phase), db=(i, j) == (0, 0), reference=state.reference,
                  title=f"$A_{{{i + 1}{j + 1}}}$: {names[i]} due to {names[j]}")
    fig.tight_layout()
    return fig


def slider(description: str, min: int, max: int, value: int):
    """An IntSlider that updates on release (continuous_update=False), the workbook's slider factory."""
    import ipywidgets as w

    return w.IntSlider(value=value, min=min, max=max, step=1, description=description, continuous_update=False)


def explorer(source: str = "printed Table 1", p: int = 1, static: bool = False, element=(0, 0)):
    """The explorer widget: controls on top, the figure and the pole table below, updated in place."""
    import ipywidgets as w
    import matplotlib.pyplot as plt
    from IPython.display import display

    names = paper.table1().mode_names
    pairs = [(f"A_{a + 1}{b + 1}: {names[a]} due to {names[b]}", (a, b)) for a in range(3) for b in range(3)]
    c_p = slider("order p", 0, 3, p)
    c_static = w.Checkbox(value=static, description="static condition (Eq. 28)", indent=False)
    c_source = w.Dropdown(options=list(SOURCES), value=source, description="data")
    c_element = w.Dropdown(options=pairs, value=tuple(element), description="element")
    out = w.Output()
    table = w.HTML()
    table.add_class("aw-pole-table")

    def update(*_):
        state = explorer_state(c_source.value, c_p.value, c_static.value, c_element.value)
        table.value = state.pole_table_html()
        with out:
            out.clear_output(wait=True)
            fig = draw_state(state)
            display(fig)
            plt.close(fig)

    for control in (c_p, c_static, c_source, c_element):
        control.observe(update, names="value")
    update()
    controls = w.HBox([w.VBox([c_p, c_static]), w.VBox([c_source, c_element])])
    box = w.VBox([controls, out, table])
    box.controls = {"p": c_p, "static": c_static, "source": c_source, "element": c_element}
    box.output, box.table = out, table
    return box
