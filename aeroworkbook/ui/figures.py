"""The explorers' figures: `ExplorerFigure` (the pole map and the Bode plot) and `FlutterFigure` (the root
locus, V-g and V-omega), each drawn once and then moved in place by `update(state)`; `draw_state` and
`draw_flutter_state` put them on one static figure.  Plotting only: the states come from `state` and
`flutter_state`.
"""

from __future__ import annotations

import numpy as np

from ..core import validation
from ..core.errors import ArgumentTypeError
from . import plotting
from .flutter_state import FlutterState
from .plotting import amplitude, phase
from .state import ExplorerState, explorer_frame

__all__ = ["ExplorerFigure", "draw_state", "OSCILLATORY", "FlutterFigure", "draw_flutter_state", "legend_points",
           "PHONE_PANEL_PX", "PHONE_LEGEND_PX"]

#: A live figure is shown at least this many CSS pixels wide (a phone of 390 px, the app's template:
#: tests/test_app_product.py), and its legends' text is at least PHONE_LEGEND_PX tall there.
PHONE_PANEL_PX = 360
PHONE_LEGEND_PX = 10.0


def _above_axes(ax, animated: bool) -> dict:
    """Where a legend above `ax` starts: on a live figure (one column of axes) at the figure's left edge, for
    the legends of `legend_points` (the space over the y tick labels is free); on a static one at the axes'."""
    from matplotlib.transforms import blended_transform_factory

    if not animated:
        return dict(bbox_to_anchor=(0.0, 1.02))
    return dict(bbox_to_anchor=(0.015, 1.02), bbox_transform=blended_transform_factory(ax.figure.transFigure,
                                                                                        ax.transAxes))


#: The pad (points) between the axes and the title over a legend of two rows (`_legend_above`): on a live
#: figure the legend is in the larger type of `legend_points`.
TITLE_PAD = {False: 36, True: 40}


def _legend_above(ax, animated: bool, static_points: float, *handles_labels, **style):
    """A legend of two columns above `ax`, under its title (`TITLE_PAD`), where no curve can be: from the
    axes' left on a static figure, from the figure's edge in `legend_points` type on a live one."""
    return ax.legend(*handles_labels, loc="lower left", ncol=2, borderaxespad=0.0, handlelength=1.6,
                     fontsize=legend_points(ax, animated, static_points), **_above_axes(ax, animated), **style)


def legend_points(ax, animated: bool, static_points: float) -> float:
    """The legends' font size in points: on a live (animated) figure, the size that is PHONE_LEGEND_PX
    tall when the figure is shown PHONE_PANEL_PX wide (rounded up to a quarter point: 8.5 on a 420 px panel,
    9.75 on a 480 px one); on a static figure, static_points."""
    if not animated:
        return static_points
    fig = ax.figure
    width_px = fig.get_figwidth() * fig.dpi
    return float(np.ceil(4 * PHONE_LEGEND_PX * width_px / PHONE_PANEL_PX * 72 / fig.dpi) / 4)


def _axes(name: str, value):
    """value if it is a matplotlib Axes, else ArgumentTypeError naming `name` (before any drawing)."""
    from matplotlib.axes import Axes

    if not isinstance(value, Axes):
        raise ArgumentTypeError(f"{name} must be a matplotlib Axes; got {validation.show(value)}")
    return value


def _figure(fig):
    """fig if it is None (a new figure) or a matplotlib Figure, else ArgumentTypeError."""
    from matplotlib.figure import Figure

    if fig is not None and not isinstance(fig, Figure):
        raise ArgumentTypeError(f"fig must be a matplotlib Figure or None; got {validation.show(fig)}")
    return fig


def _state(value, kind: type, maker: str):
    if not isinstance(value, kind):
        raise ArgumentTypeError(f"state must be a {kind.__name__} (from {maker}); got {validation.show(value)}")
    return value


class ExplorerFigure:
    """The explorer's two panels, drawn once; `update(state)` moves the artists in place.

    poles_ax: the pole map; bode_axes: (amplitude, phase).  They may live on one figure
    (`draw_state`) or on two (the live explorer, so that narrow screens can stack them).  The axes
    are fixed for a source and element (`explorer_frame`); with `animated=True` the curves that
    depend on p and the static condition are drawn over a saved background (blitting), so that
    moving a slider redraws only them.
    """

    def __init__(self, poles_ax, bode_axes, animated: bool = False):
        pair = isinstance(bode_axes, (tuple, list, np.ndarray)) and len(bode_axes) == 2
        if not pair:
            raise ArgumentTypeError(f"bode_axes must be a pair (amplitude, phase) of matplotlib Axes; got "
                                    f"{validation.show(bode_axes)}")
        self.ax_poles = _axes("poles_ax", poles_ax)
        self.ax_amp, self.ax_phase = (_axes("bode_axes", ax) for ax in bode_axes)
        self.animated = animated = validation.flag("animated", animated)
        self.frame_key = None
        ax = self.ax_poles
        ax.axvspan(0, 1e6, color="#c0392b", alpha=0.08, lw=0, label="right half plane (unstable)")
        ax.axvline(0, color="0.3", lw=0.8)
        dyn = dict(animated=animated)
        # The poles over the data's error estimates (`rounding.pole_cloud`): small light dots under the poles.
        (self.cloud,) = ax.plot([], [], ".", ms=2.5, color="C2", alpha=0.4, mew=0, zorder=1,
                                label="poles over the data's errors", **dyn)
        (self.poles,) = ax.plot([], [], "x", ms=8, mew=1.6, color="C0", label="poles of the model", zorder=3, **dyn)
        (self.rings,) = ax.plot([], [], "o", mfc="none", mec="#c0392b", ms=16, mew=1.2, zorder=2,
                                label="pole with Re λ ≥ 0", **dyn)
        self.empty = ax.text(0.5, 0.5, "", ha="center", va="center", transform=ax.transAxes, **dyn)
        plotting.label_pole_axes(ax)
        _near_zero_readable(ax)
        # The legend above the axes, under the title: the poles move with p, and no corner stays free.
        ax.set_title("poles $\\lambda$ of the model (eigenvalues of $F$)", pad=TITLE_PAD[animated])
        self.pole_legend = _legend_above(ax, animated, 8, columnspacing=1.2)
        for handle, text in zip(self.pole_legend.legend_handles, self.pole_legend.get_texts()):
            if text.get_text() == self.cloud.get_label():       # the cloud's dots, legible in the legend
                handle.set_markersize(6)
                handle.set_alpha(0.8)
        styles = {"0th order": ("C5", ":", False), "model": ("C0", "-", animated), "mismatch": ("0.55", "--", animated)}
        self.lines = {}
        for slot, (color, ls, anim) in styles.items():
            self.lines[slot] = (self.ax_amp.semilogx([], [], ls, color=color, animated=anim)[0],
                                self.ax_phase.semilogx([], [], ls, color=color, animated=anim)[0])
        self.ref_points = (self.ax_amp.semilogx([], [], "o", mfc="none", color="k", ms=4)[0],
                           self.ax_phase.semilogx([], [], "o", mfc="none", color="k", ms=4)[0])
        self.ax_phase.set_ylabel("phase [deg]")
        self.ax_phase.set_xlabel("reduced frequency $k = \\omega b / V$")
        self.ax_amp.tick_params(labelbottom=False)
        self.dynamic = [self.cloud, self.poles, self.rings, self.empty, *self.lines["model"], *self.lines["mismatch"]]

    def update(self, state: ExplorerState) -> bool:
        """Move the artists to `state`; True if the axes changed too (a full redraw is due)."""
        full = (state.source, state.element) != self.frame_key
        if full:
            self._set_frame(state)
        lam = state.poles
        self.cloud.set_data(state.cloud.real, state.cloud.imag)
        self.poles.set_data(lam.real, lam.imag)
        bad = lam[lam.real >= 0]
        self.rings.set_data(bad.real, bad.imag)
        self.empty.set_text("" if lam.size else
                            "no augmented states" if state.model is not None else "not available")
        db = self.frame.db
        slots = {"model": None, "mismatch": None}
        for label, values in state.curves:
            if label != "0th order":
                slots["mismatch" if label == state.mismatch else "model"] = values
        for slot, values in slots.items():
            for line, f in zip(self.lines[slot], (lambda v: amplitude(v, db), phase)):
                line.set_visible(values is not None)
                if values is not None:
                    line.set_data(state.k, f(values))
        return full

    def _set_frame(self, state: ExplorerState) -> None:
        """The parts that stay while p and the static condition change: limits, titles, legend."""
        self.frame_key = (state.source, state.element)
        self.frame = frame = explorer_frame(state.source, state.element)
        self.ax_poles.set_xlim(*frame.re)
        self.ax_poles.set_ylim(*frame.im)
        zeroth = dict(state.curves)["0th order"]
        for line, values in zip(self.lines["0th order"], (amplitude(zeroth, frame.db), phase(zeroth))):
            line.set_data(state.k, values)
        label, k_ref, values = state.reference
        self.ref_points[0].set_data(k_ref, amplitude(values, frame.db))
        self.ref_points[1].set_data(k_ref, phase(values))
        self.ax_amp.set_xlim(state.k[0], state.k[-1])
        self.ax_amp.set_ylim(*frame.amplitude)
        self.ax_phase.set_ylim(*frame.phase)
        self.ax_amp.set_ylabel("amplitude ratio [dB]" if frame.db else "amplitude ratio")
        i, j = state.element
        names = state.mode_names
        self.ax_amp.set_title(f"$A_{{{i + 1}{j + 1}}}$: {names[i]} due to {names[j]}", pad=TITLE_PAD[self.animated])
        labels = [(self.lines["0th order"][0], "0th order"), (self.lines["model"][0], "finite-state model")]
        if state.mismatch:
            labels.append((self.lines["mismatch"][0], state.mismatch))
        labels.append((self.ref_points[0], label))
        # Above the axes, under the title, as on the pole map: inside, no corner is free for every element.
        self.bode_legend = _legend_above(self.ax_amp, self.animated, 7.5, [_legend_key(line) for line, _ in labels],
                                         [text for _, text in labels], columnspacing=1.0)

    def background_key(self, fig=None):
        """What `fig` (None: both) shows under the animated artists: the pole map alone, its limits (the same
        for every element); the Bode plot, the frame of a source and element and the legend (the frame in the
        key keeps its id, the data it was computed from, taken while the key is kept)."""
        frame = getattr(self, "frame", None)            # none before the first update
        if frame and fig is self.ax_poles.figure and fig is not self.ax_amp.figure:
            return "pole map", frame.re, frame.im
        return self.frame_key, frame, id(frame), frame and tuple(t.get_text() for t in self.bode_legend.get_texts())

    def draw_dynamic(self, fig) -> None:
        """Draw this figure's animated artists (after a full draw, or over the restored background)."""
        for artist in self.dynamic:
            if artist.figure is fig and artist.get_visible():
                fig.draw_artist(artist)


#: The pole map is linear within this distance of each axis and logarithmic beyond: the poles near zero
#: (six between -5 and 0 at p = 3) spread apart, while a fast pole far out stays in the frame.
POLE_LINEAR = 1.0


def _near_zero_readable(ax) -> None:
    """Symmetric-log axes for the pole map, ticks written as plain numbers (1, 10, -10)."""
    from matplotlib.ticker import FixedLocator, FuncFormatter

    decades = [10.0**n for n in range(4)]
    for axis, scale in ((ax.xaxis, ax.set_xscale), (ax.yaxis, ax.set_yscale)):
        scale("symlog", linthresh=POLE_LINEAR, linscale=0.6)
        axis.set_major_locator(FixedLocator([-d for d in decades[::-1]] + [0.0] + decades))
        axis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))


def _legend_key(line):
    """A legend entry drawn like `line`: a legend copies its artist's visibility, and a curve hidden when
    the legend is made (the mismatch curve, before its first update) would leave its entry blank."""
    from matplotlib.lines import Line2D

    key = Line2D([], [])
    key.update_from(line)
    key.set_visible(True)
    return key



def _three_panels(fig, right_width: float):
    """A figure (new if None, else cleared) with one tall panel on the left and two on the right that
    share their x axis: (fig, left, right top, right bottom)."""
    import matplotlib.pyplot as plt

    if fig is None:
        fig = plt.figure(figsize=(11, 4.6))
    fig.clear()
    grid = fig.add_gridspec(2, 2, width_ratios=(1, right_width))
    top = fig.add_subplot(grid[0, 1])
    return fig, fig.add_subplot(grid[:, 0]), top, fig.add_subplot(grid[1, 1], sharex=top)


def draw_state(state: ExplorerState, fig=None):
    """Pole map (left) and Bode plot of the chosen element (right), on one figure."""
    state, fig = _state(state, ExplorerState, "explorer_state"), _figure(fig)
    fig, left, amp, phase = _three_panels(fig, 1.35)
    ExplorerFigure(left, (amp, phase)).update(state)
    fig.tight_layout()
    return fig


#: Roots with Im p above this are drawn in the V-g and V-omega diagrams (the structural, oscillatory ones).
OSCILLATORY = 0.1


def _damping(roots):
    """g = 2 Re p / Im p of the oscillatory roots, with their frequencies: (g, omega), flattened."""
    r = np.asarray(roots)
    r = r[r.imag > OSCILLATORY]
    return 2 * r.real / r.imag, r.imag


class FlutterFigure:
    """The flutter explorer's panels: the root locus (upper half plane), and V-g over V-omega.

    The loci are drawn once for the structure and the model; the current speed's roots and the
    speed marker are animated (blitted) when only U changes.
    """

    def __init__(self, ax_locus, ax_g, ax_w, animated: bool = False):
        ax_locus, ax_g, ax_w = _axes("ax_locus", ax_locus), _axes("ax_g", ax_g), _axes("ax_w", ax_w)
        animated = validation.flag("animated", animated)
        self.ax_locus, self.ax_g, self.ax_w, self.key = ax_locus, ax_g, ax_w, None
        self.animated = animated
        dyn = dict(animated=animated)
        ax = ax_locus
        ax.axvspan(0, 1e6, color="#c0392b", alpha=0.08, lw=0, label="right half plane (unstable)")
        ax.axvline(0, color="0.3", lw=0.8)
        (self.locus,) = ax.plot([], [], ".", ms=2.5, color="C0", alpha=0.45, label="state equation, all speeds",
                                **dyn)
        (self.now,) = ax.plot([], [], "o", mfc="none", mec="C1", ms=9, mew=1.6, label="state equation at U", **dyn)
        (self.now_pk,) = ax.plot([], [], "x", color="k", ms=8, mew=1.4, label="p-k at U", **dyn)
        ax.set_xlabel("Re $p$ (growth rate / $\\omega_{ref}$)")
        ax.set_ylabel("Im $p$ (frequency $\\omega / \\omega_{ref}$)")
        ax.set_title("root locus of the state equation (2) + (15)")
        self.pk_lines = [ax_g.plot([], [], "-", color="C2", lw=1.4, **dyn)[0] for _ in range(4)] + \
                        [ax_w.plot([], [], "-", color="C2", lw=1.4, **dyn)[0] for _ in range(4)]
        (self.ss_g,) = ax_g.plot([], [], ".", ms=3, color="C0", **dyn)
        (self.ss_w,) = ax_w.plot([], [], ".", ms=3, color="C0", **dyn)
        (self.flutter_g,) = ax_g.plot([], [], "*", ms=11, color="C1", mec="k", mew=0.6, zorder=4, **dyn)
        (self.flutter_w,) = ax_w.plot([], [], "*", ms=11, color="C1", mec="k", mew=0.6, zorder=4, **dyn)
        self.speed_lines = [ax_g.axvline(1, color="C1", lw=1.2, **dyn), ax_w.axvline(1, color="C1", lw=1.2, **dyn)]
        ax_g.axhline(0, color="0.3", lw=0.8)
        ax_g.set_ylabel("damping $g = 2\\,$Re $p$ / Im $p$")
        ax_w.set_ylabel("frequency $\\omega / \\omega_{ref}$")
        ax_w.set_xlabel("speed $U = V / (b\\,\\omega_{ref})$")
        ax_g.tick_params(labelbottom=False)
        self.dynamic = [self.now, self.now_pk, *self.speed_lines]
        # What changes with the structure and the model, not with U: the blitted layer under `dynamic`.
        self.layer = [self.locus, *self.pk_lines, self.ss_g, self.ss_w, self.flutter_g, self.flutter_w]
        self.legend_g = self.legend_locus = None
        self._keep_limits = False

    def update(self, state: FlutterState) -> bool:
        """Move the artists to `state`; True if more than the speed changed (a full redraw is due)."""
        key = (state.system, state.p, state.static, id(state.roots), id(state.pk))
        full = key != self.key
        if full:
            # a live figure keeps its limits within one system (`_set_limits`)
            self._keep_limits = self.animated and self.key is not None and self.key[0] == state.system
            self.key = key
            self._draw_loci(state)
        now = state.current[state.current.imag >= 0]
        full = self._reach(state.current[np.argmax(state.current.real)]) or full
        self.now.set_data(now.real, now.imag)
        self.now_pk.set_data(state.current_pk.real, state.current_pk.imag)
        for line in self.speed_lines:
            line.set_xdata([state.U, state.U])
        return full

    def _reach(self, roots) -> bool:
        """Widen the locus' real axis to hold `roots` (the current speed's, between the loci's speeds); True
        if it changed."""
        lo, hi = self.ax_locus.get_xlim()
        re = np.asarray(roots).real
        if re.size == 0 or (lo <= np.min(re) and np.max(re) <= hi):
            return False
        pad = 0.1 * (hi - lo)
        self.ax_locus.set_xlim(min(lo, np.min(re) - pad), max(hi, np.max(re) + pad))
        return True

    def _draw_loci(self, state: FlutterState) -> None:
        roots = state.roots[state.roots.imag >= 0]
        self.locus.set_data(roots.real, roots.imag)
        (re, im), (g_lim, w_lim) = _locus_limits(state), _vg_limits(state)
        for set_lim, (content, wanted) in ((self.ax_locus.set_xlim, re), (self.ax_locus.set_ylim, im),
                                           (self.ax_g.set_ylim, g_lim), (self.ax_w.set_ylim, w_lim)):
            _set_limits(set_lim, content, wanted, self._keep_limits)
        self.ax_g.set_xlim(0, state.speeds[-1])
        self.ax_w.set_xlim(0, state.speeds[-1])
        self.legend_locus = self.ax_locus.legend(loc="best", fontsize=legend_points(self.ax_locus, self.animated, 8))
        # "best" on a static figure; on a live one `draw_layer` places it (`_place_clear`) and draws it
        self.legend_locus.set_animated(self.animated)
        m = state.pk.shape[1]
        for n, line in enumerate(self.pk_lines):
            mode, panel = n % 4, n // 4
            line.set_visible(mode < m)
            if mode < m:
                r = state.pk[:, mode]
                line.set_data(state.speeds, 2 * r.real / r.imag if panel == 0 else r.imag)
        speeds, g, w = _state_space_damping(state)
        self.ss_g.set_data(speeds, g)
        self.ss_w.set_data(speeds, w)
        points = state.flutter_points
        self.flutter_g.set_data([fp.speed for fp in points], [0.0] * len(points))
        self.flutter_w.set_data([fp.speed for fp in points], [fp.frequency for fp in points])
        # Above the axes, so that it covers no curve whatever the structure; the state equation's model
        # is the one the controls and the summary name.
        self.legend_g = _legend_above(self.ax_g, self.animated, 8,
                                      [self.pk_lines[0], self.ss_g, self.flutter_g, self.speed_lines[0]],
                                      [f"p-k, {state.reference}", "state equation", "flutter points", "speed $U$"],
                                      columnspacing=1.2, markerscale=1.0)

    def background_key(self):
        """What the figures show under the animated artists: the system (its reference in the V-g legend)
        and the limits of the three axes."""
        return (self.key and self.key[0], self.legend_g and tuple(t.get_text() for t in self.legend_g.get_texts()),
                tuple(ax.get_xlim() + ax.get_ylim() for ax in (self.ax_locus, self.ax_g, self.ax_w)))

    def draw_layer(self, fig) -> None:
        """Draw the loci (animated in a live figure; they change with the structure and the model, not with U)."""
        if self.legend_locus is not None and self.legend_locus.figure is fig:
            _place_clear(self.legend_locus, self.ax_locus, (self.locus, self.now, self.now_pk))
        for artist in self.layer + [self.legend_locus]:
            if artist is not None and artist.figure is fig and artist.get_visible():
                fig.draw_artist(artist)

    def draw_dynamic(self, fig) -> None:
        for artist in self.dynamic:
            if artist.figure is fig:
                fig.draw_artist(artist)


#: Where a legend may go inside its axes, in the order matplotlib's "best" tries them: (vertical, horizontal).
_PLACES = {"upper right": ("upper", "right"), "upper left": ("upper", "left"), "lower left": ("lower", "left"),
           "lower right": ("lower", "right"), "center left": ("center", "left"), "center right": ("center", "right"),
           "lower center": ("lower", "center"), "upper center": ("upper", "center"), "center": ("center", "center")}


def _place_clear(legend, ax, lines) -> None:
    """Put `legend` where it covers the fewest points of `lines` (`_clearest_place`)."""
    points = np.concatenate([line.get_xydata().reshape(-1, 2) for line in lines])
    legend.set_loc(_clearest_place(ax, legend, ax.transData.transform(points)))


def _clearest_place(ax, legend, points) -> str:
    """The place of `_PLACES` where `legend` inside `ax` covers the fewest of `points` (display pixels, n x 2),
    the first on a tie: matplotlib's "best" over those places, without its test against every line segment,
    which took 29 ms of each draw of the flutter explorer's root locus."""
    renderer = ax.figure.canvas.get_renderer()
    box, frame = legend.get_window_extent(renderer), ax.get_window_extent(renderer)
    pad = legend.borderaxespad * legend.prop.get_size_in_points() * ax.figure.dpi / 72
    x0 = {"left": frame.x0 + pad, "center": frame.x0 + (frame.width - box.width) / 2,
          "right": frame.x1 - pad - box.width}
    y0 = {"lower": frame.y0 + pad, "center": frame.y0 + (frame.height - box.height) / 2,
          "upper": frame.y1 - pad - box.height}
    x, y = np.asarray(points, dtype=float).reshape(-1, 2).T

    def covered(place):
        vertical, horizontal = _PLACES[place]
        left, bottom = x0[horizontal], y0[vertical]
        return int(np.count_nonzero((x >= left) & (x <= left + box.width) & (y >= bottom) & (y <= bottom + box.height)))

    return min(_PLACES, key=covered)


def _state_space_damping(state: FlutterState):
    """(speed, g, omega) of every oscillatory root of the state equation over the speeds, flattened."""
    g, w, speeds = [], [], []
    for U, r in zip(state.speeds, state.roots):
        gi, wi = _damping(r)
        g.append(gi)
        w.append(wi)
        speeds.append(np.full(gi.size, U))
    return np.concatenate(speeds), np.concatenate(g), np.concatenate(w)


def _locus_limits(state: FlutterState):
    """((what the real axis must hold, its limits), the same for the imaginary axis) of the root locus."""
    osc = state.roots[state.roots.imag > OSCILLATORY]
    # The oscillatory roots, p-k's, and the rightmost root at every speed (the one the summary names,
    # a real one where divergence or an unstable aerodynamic lag leads): all in the frame.
    top = state.roots[np.arange(len(state.roots)), np.argmax(state.roots.real, axis=1)]
    now = state.current[np.argmax(state.current.real)]
    spread = np.concatenate([osc.ravel(), state.pk.ravel(), top, [now]])
    re_lo, re_hi = min(np.min(spread.real), -0.05), max(np.max(spread.real), 0.05)
    pad = 0.1 * (re_hi - re_lo)
    top = 1.15 * np.max(spread.imag)
    # the real roots (Im p = 0) whole, not cut in half
    return ((re_lo, re_hi), (re_lo - pad, re_hi + pad)), ((0, np.max(spread.imag)), (-0.04 * top, top))


def _vg_limits(state: FlutterState):
    """(content, limits) of the damping and of the frequency axis of V-g and V-omega."""
    _, g, w = _state_space_damping(state)
    g_pk = 2 * state.pk.real / state.pk.imag
    lo = max(min(np.min(g_pk), np.min(g, initial=0)), -1.0)
    hi = min(max(np.max(g_pk), np.max(g, initial=0), 0.05), 0.6)
    w_max = max(np.max(state.pk.imag), np.max(w, initial=0))
    return ((lo, hi), (lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo))), ((0, w_max), (0, 1.15 * w_max))


#: A live figure keeps its limits while they hold what it shows and it fills this share of them: a slider
#: moved a step (mu by 1, a by 0.01) moves the loci a little, and the axes (ticks, legends: the costly
#: full draw) stay put.
FILL = 0.7


def _set_limits(set_lim, content: tuple, wanted: tuple, keep: bool) -> None:
    """Set an axis to `wanted`, or, where `keep`, keep its limits if they hold `content` and it fills FILL."""
    lo, hi = getattr(set_lim.__self__, "get_" + set_lim.__name__[4:])()
    if not (keep and lo <= content[0] and content[1] <= hi and content[1] - content[0] >= FILL * (hi - lo)):
        set_lim(*wanted)


def draw_flutter_state(state: FlutterState, fig=None):
    """The flutter explorer's panels on one figure (root locus left, V-g over V-omega right)."""
    state, fig = _state(state, FlutterState, "flutter_state"), _figure(fig)
    fig, left, ax_g, ax_omega = _three_panels(fig, 1.2)
    FlutterFigure(left, ax_g, ax_omega).update(state)
    fig.tight_layout()
    return fig
