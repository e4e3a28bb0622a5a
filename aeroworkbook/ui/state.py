"""What the explorer shows, as plain functions (tested without any widgets): the model for the controls,
its stability over the data's error estimates, its band errors against the source's reference, and the
axis limits that hold every model of a source.

Everything is kept in memory against the data it was computed from (the entry holds those data, so no
other data can take their place), so that moving a control recomputes only what changed.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from ..cases import example
from ..core import realization as _realization
from ..core import rounding, validation
from ..core.aerodata import AeroData, check_data, reduced_frequencies
from ..core.errors import ArgumentTypeError, ArgumentValueError, ShapeError
from ..core.model import METHODS, FiniteStateModel, build_model, check_model
from ..core.realization import check_order, max_order, required_markov
from .plotting import amplitude, phase
from .sources import DEFAULT_SOURCE, SOURCES, check_source, source_data, source_reference

__all__ = ["STABILITY", "CLOUD_SAMPLES", "Stability", "determine_stability", "ExplorerState", "explorer_model",
           "order_available", "CORNERS", "corner_responses", "check_element", "explorer_state", "Frame",
           "explorer_frame"]

_stability_cache: dict = {}
_frame_cache: dict = {}
_corner_cache: dict = {}
_build_cache: dict = {}


#: The verdicts and the cloud's size come from the numerics (`aeroworkbook.rounding.stability`).
STABILITY, CLOUD_SAMPLES, Stability = rounding.STABILITY, rounding.CLOUD_SAMPLES, rounding.Stability


def determine_stability(source: str, p: int, static: bool, model: FiniteStateModel | None = None) -> Stability:
    """Whether the data of `source` determine the model of degree p to be stable, unstable or neither
    (kept in memory: the cloud is computed once per source, p and static condition)."""
    check_source(source)
    p, static = check_order(p), validation.flag("static", static)
    data = source_data(source)
    if model is not None:
        check_model(model, m=data.m)
    key = (source, p, static, id(data))
    if key not in _stability_cache:
        model = model if model is not None else explorer_model(data, p, static, SOURCES[source].method)[0]
        _stability_cache[key] = (data, rounding.stability(data, p, static, model=model, method=SOURCES[source].method))
    return _stability_cache[key][1]


def _pole_part(x: float, error: float) -> str:
    return rounding.determined(x, error) if np.isfinite(error) else "undetermined"


@dataclass
class ExplorerState:
    """What the explorer shows for one setting of its controls.

    curves: (label, values) of the 0th-order curve, the model and, for a source drawn against another
    computation's reference, the same model from that reference's data (its label says so).
    stability: "stable", "unstable" or "undetermined" (see `Stability`); cloud: the poles over the
    data's error estimates, drawn on the pole map; pole_error: how far each pole moves in it.
    """

    source: str
    p: int
    static: bool
    element: tuple
    mode_names: tuple
    model: FiniteStateModel | None
    message: str
    k: np.ndarray
    curves: list = field(default_factory=list)
    reference: tuple | None = None                   # (label, k_ref, values)
    poles: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))
    mismatch: str | None = None                       # label of the data-mismatch curve, if drawn
    stability: str | None = None
    cloud: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))
    pole_error: np.ndarray = field(default_factory=lambda: np.zeros(0))
    pole_stability: tuple = ()
    pole_range: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    @property
    def stable(self) -> bool | None:
        """True or False where the data determine it; None where they do not (or there is no model)."""
        return {"stable": True, "unstable": False}.get(self.stability)

    @property
    def summary(self) -> str:
        """One sentence on the model, then the notes."""
        if self.model is None:
            return f"Not available. {self.message}"
        if self.model.order == 0:
            head = "The 0th-order (nonmemory) model has no augmented states and no poles."
        else:
            order = self.model.name.split(",")[0].replace(" order", "-order")
            what = (f"The {order} model{' with the static condition' if self.static else ''} "
                    f"(N = {self.model.order} augmented states)")
            if self.stability == "stable":
                head = f"{what} is stable: every pole stays in the left half plane over the data's error estimates."
            elif self.stability == "unstable":
                head = (f"{what} is UNSTABLE: a pole stays in the right half plane over the data's "
                        "error estimates.")
            else:
                head = (f"{what}: stability not determined by the data. Over the data's error estimates a pole's "
                        "cloud reaches across the imaginary axis, so on another machine (other round-off) this "
                        "model may come out stable or unstable.")
        return f"{head} {self.message}".strip()

    @property
    def bode_summary(self) -> str:
        """One line that says what the Bode plot shows (its text alternative): the element, the curves,
        and the model's largest gap to the reference points in amplitude and phase, with where it is."""
        i, j = self.element
        names = self.mode_names
        label, k_ref, values = self.reference
        head = (f"Bode plot of A_{i + 1}{j + 1} ({names[i]} due to {names[j]}), k = {self.k[0]:g} to {self.k[-1]:g}: ")
        if self.model is None:
            return head + f"the 0th-order curve and the {label} (points) only; no model for these controls."
        ratio = self.model.frequency_response(k_ref)[:, i, j] / values
        with np.errstate(divide="ignore", invalid="ignore"):
            gap_db = np.abs(20 * np.log10(np.abs(ratio)))
        gap_deg = np.abs(np.degrees(np.angle(ratio)))
        worst = int(np.nanargmax(gap_db + gap_deg / 10))      # 1 dB weighed like 10 degrees
        order = self.model.name.split(",")[0].replace(" order", "-order")
        return (head + f"the {order} model (line) against the {label} (points) differs by at most "
                f"{np.nanmax(gap_db):.1f} dB in amplitude and {np.nanmax(gap_deg):.0f}° in phase, most near "
                f"k = {k_ref[worst]:.2g}.")

    def pole_table(self) -> list:
        """Rows (number, real part, imaginary part, stable) of the poles, as text: each part to the digits
        its cloud determines, else "undetermined" (with the range of Re over the cloud; Im "0" for a pole real
        all over its cloud); stable "yes", "NO" or "undetermined" over its cloud."""
        rows = []
        for n, z in enumerate(self.poles):
            err = self.pole_error[n] if n < len(self.pole_error) else np.inf
            re = _pole_part(z.real, err)
            if re == "undetermined" and n < len(self.pole_range) and np.all(np.isfinite(self.pole_range[n])):
                lo, hi = self.pole_range[n]
                re = f"undetermined ({lo:.1g} to {hi:.1g})"
            cloud = self.cloud.reshape(-1, self.poles.size)[:, n] if self.cloud.size else None
            real_all_over = z.imag == 0 and cloud is not None and np.all(cloud.imag == 0)
            im = "0" if real_all_over else _pole_part(z.imag, err)
            st = self.pole_stability[n] if n < len(self.pole_stability) else ("yes" if z.real < 0 else "NO")
            rows.append((n + 1, re, im, st))
        return rows

    def poles_html(self) -> str:
        """The table of poles as HTML (a sentence instead where no model is available)."""
        if self.model is None:
            return f"<p class='aw-message'><b>Not available.</b> {self.message}</p>"
        cell = "style='padding: 0 14px; text-align: right'"
        head = (f"<table class='aw-poles'><thead><tr><th {cell}>pole</th><th {cell}>Re λ [V/b]</th>"
                f"<th {cell}>Im λ [V/b]</th><th {cell}>stable</th></tr></thead><tbody>")
        body = "".join(f"<tr><td {cell}>{n}</td><td {cell}>{re}</td><td {cell}>{im}</td><td {cell}>{st}</td></tr>"
                       for n, re, im, st in self.pole_table())
        note = ("<p class='aw-note'><i>Each pole to the digits its cloud (the data's error estimates) "
                "determines.</i></p>") if self.poles.size else ""
        return head + body + "</tbody></table>" + note

    def pole_table_html(self) -> str:
        """The summary sentence and the table of poles."""
        if self.model is None:
            return self.poles_html()
        return f"<p>{self.summary}</p>" + self.poles_html()



def explorer_model(data: AeroData, p: int, static: bool, method: str = "hankel"):
    """The model, and whether it is ill-conditioned for the data's precision (`model.conditioning`); kept in
    memory.  The explorer says in its own words what the conditioning leaves of each model (its verdict, the
    cloud of poles, the ranges of its errors), so its builds mark the data set reported
    (`realization.conditioning(..., report_it=True)`) rather than raise IllConditionedWarning as well."""
    data, p, static = check_data(data), check_order(p), validation.flag("static", static)
    key = (id(data), p, static, method)
    if key not in _build_cache:
        if method == "hankel" and p > 0:
            _realization.conditioning(data, p, static, report_it=True)
        model = build_model(data, p, static, method=method)
        _build_cache[key] = (data, model, bool(model.conditioning is not None and model.conditioning.ill_conditioned))
    return _build_cache[key][1:]


#: What a realization of valid arguments may still raise for these data (a singular Hankel matrix): the
#: explorer says so.  The arguments (source, its method, p, static, element) are checked before, so a bad
#: one is raised, never taken for a failed realization; a TypeError is never caught.
REALIZATION_FAILURES = (ArgumentValueError, np.linalg.LinAlgError)


def order_available(data: AeroData, p: int, static: bool) -> bool:
    """Whether the data hold what the model of degree p (with the static condition) needs."""
    data, p, static = check_data(data), check_order(p), validation.flag("static", static)
    if static and data.minus_int_phi is None:
        return False
    return data.n_markov >= required_markov(p, static)


def _percent(x: float) -> str:
    return f"{x:.0%}" if x >= 0.1 else f"{x:.1%}" if x >= 0.001 else "< 0.1 %"


#: How many corners of the data's error box (`rounding.corners`) give the range of the band errors.
CORNERS = 16


def corner_responses(data: AeroData, p: int, static: bool, model: FiniteStateModel, k,
                      method: str = "hankel") -> np.ndarray:
    """A(k) (n, len(k), m, m) of the model rebuilt from each corner of the data's error box (kept in memory;
    empty for p = 0, whose A2, A1, A0 the corners do not move, or where the method is not the paper's).

    The memory is keyed by the data, p, static, method, the model and the values of k (not only how many
    there are), and holds the data and the model, so that no other object can take their place."""
    data, p, static = check_data(data), check_order(p), validation.flag("static", static)
    model, k = check_model(model, m=data.m), reduced_frequencies(k)
    if not isinstance(method, str) or method not in METHODS:
        raise ArgumentValueError(f"method must be one of {METHODS}; got {validation.show(method)}")
    if static and data.minus_int_phi is None:
        raise ArgumentValueError("static = True needs -int Phi dt, which the data do not give")
    if not order_available(data, p, static):
        raise ArgumentValueError(f"p = {p} needs {required_markov(p, static)} Markov parameters; the data hold "
                                 f"{data.n_markov}")
    key = (id(data), p, static, method, id(model), k.tobytes())
    if key not in _corner_cache:
        out = []
        if method == "hankel" and p > 0:
            for corner in rounding.corners(data, CORNERS):
                try:
                    F, G, H, _ = _realization.partial_realization(_realization.markov_sequence(corner, p, static), p)
                except REALIZATION_FAILURES:
                    continue
                if static:
                    H = _realization.static_condition(F, G, H)
                moved = dataclasses.replace(model, F=F, G=G, H=H, conditioning=None)
                out.append(moved.frequency_response(k))
        _corner_cache[key] = (data, model, np.array(out).reshape(len(out), len(k), data.m, data.m))
    return _corner_cache[key][2]


def _band_text(nominal: dict, corners: list) -> str:
    """Each band's error, or its range over the corners where the data leave it open."""
    parts = []
    for band, e in nominal.items():
        values = [e] + [c[band] for c in corners]
        lo, hi = _percent(min(values)), _percent(max(values))
        parts.append(f"{lo if lo == hi else f'{lo} to {hi}'} at {band}")
    return ", ".join(parts)


def check_element(element, m: int) -> tuple:
    """element as a pair (i, j) of whole numbers indexing an m x m matrix: ShapeError for what is not a pair,
    ArgumentTypeError for indices that are not whole numbers (2.5, "a"), ArgumentValueError out of range."""
    if isinstance(element, (str, bytes)) or not isinstance(element, (tuple, list, np.ndarray)) or len(element) != 2:
        raise ShapeError(f"element must be a pair (i, j) of mode indices; got {validation.show(element)}")
    try:
        i, j = (validation.integer("element", e) for e in element)
    except (ArgumentTypeError, ArgumentValueError):
        raise ArgumentTypeError(f"element must be a pair (i, j) of whole mode indices; got "
                                f"{validation.show(element)}") from None
    if not (0 <= i < m and 0 <= j < m):
        raise ArgumentValueError(f"element must index the {m} x {m} matrix; got {validation.show(element)}")
    return i, j


def explorer_state(source: str = DEFAULT_SOURCE, p: int = 1, static: bool = False, element=(0, 0),
                   k=None) -> ExplorerState:
    """Build the model for the controls and collect what the explorer draws.

    An impossible combination (more Markov parameters than the source holds) comes back with
    model None and a message saying why, never as an exception.
    """
    spec = check_source(source)
    data = source_data(source)
    ref = source_reference(source)
    i, j = check_element(element, data.m)
    k = example.FIGURE_K if k is None else reduced_frequencies(k)
    p, static = check_order(p), validation.flag("static", static)
    state = ExplorerState(source, p, static, (i, j), data.mode_names, None, "", k,
                          curves=[("0th order", build_model(data, 0).frequency_response(k)[:, i, j])],
                          reference=(ref.label, ref.k, ref.A[:, i, j]))
    notes, model, ill = [], None, False
    if not order_available(data, p, static):
        need = required_markov(p, static)
        cond = " with the static condition" if static else ""
        if static and data.minus_int_phi is None:
            notes.append(f"The static condition needs -int Phi dt, which {spec.phrase} does not give.")
        else:
            notes.append(f"p = {p}{cond} needs {need} Markov parameters, but {spec.phrase} holds {data.n_markov}: "
                         f"choose p <= {max_order(data.n_markov, static)}.")
    else:
        try:
            model, ill = explorer_model(data, p, static, spec.method)
        except REALIZATION_FAILURES as exc:   # e.g. a singular Hankel matrix: said, not raised
            notes.append(f"The realization fails: {str(exc).rstrip('.')}.")
    if model is not None:
        state.model, state.poles = model, model.poles()
        verdict = determine_stability(source, p, static, model)
        state.stability, state.cloud = verdict.verdict, verdict.cloud
        state.pole_error, state.pole_stability, state.pole_range = verdict.error, verdict.per_pole, verdict.re_range
        if p > 0:
            state.curves.append((model.name, model.frequency_response(k)[:, i, j]))
        if ill and state.stability != "undetermined":
            notes.append("Its poles are sensitive to the data (an ill-conditioned Hankel matrix, notebook 03): "
                         "the cloud on the pole map shows where the data's error estimates leave them.")
        if ref.data is None:
            A_ref = model.frequency_response(ref.k)[:, i, j]
            err = example.band_errors(A_ref, ref.A[:, i, j], ref.k)
            corners = [example.band_errors(A[:, i, j], ref.A[:, i, j], ref.k)
                       for A in corner_responses(data, p, static, model, ref.k, spec.method)]
            ranges = any(_percent(e) != _percent(c[band]) for c in corners for band, e in err.items())
            notes.append("Against its reference this model is off by " + _band_text(err, corners)
                         + (" (ranges: over the data's error estimates)" if ranges else "") + ".")
    if ref.data is not None:
        # The same model from the reference's own data: the gap to it is data, not model error.
        both = state.model is not None and order_available(ref.data, p, static)
        q, s = (p, static) if both else (0, False)
        twin, _ = explorer_model(ref.data, q, s)
        state.mismatch = f"{'same model' if q else '0th order'}, reference's data"
        state.curves.append((state.mismatch, twin.frequency_response(k)[:, i, j]))
        ours = state.model if both else build_model(data, 0)
        band = example.BANDS[0][0]
        gaps = [example.band_errors(ours.frequency_response(ref.k)[:, i, j], twin.frequency_response(ref.k)[:, i, j],
                                    ref.k)[band]]
        # over the corners of both data sets' error boxes (paired), where the data leave the gap open
        mine = corner_responses(data, q, s, ours, ref.k, spec.method)
        theirs = corner_responses(ref.data, q, s, twin, ref.k)
        gaps += [example.band_errors(a[:, i, j], b[:, i, j], ref.k)[band] for a, b in zip(mine, theirs)]
        lo, hi = _percent(min(gaps)), _percent(max(gaps))
        notes.append(f"The reference comes from another computation than {spec.phrase}: the gap between the "
                     f"{'0th-order' if q == 0 else 'two model'} curves is a difference in the data "
                     f"(its largest at {band} in this element: "
                     f"{hi if lo == hi else f'{lo} to {hi} over the data' + chr(39) + 's error estimates'}), "
                     "not model error.")
    state.message = " ".join(notes)
    return state


@dataclass(frozen=True)
class Frame:
    """Axis limits that hold every model of one source and element, so that the axes stay put
    while p and the static condition change (and a live figure only redraws its curves)."""

    re: tuple
    im: tuple
    amplitude: tuple
    phase: tuple
    db: bool


def _span(values, around=None, pad: float = 0.06) -> tuple:
    lo, hi = float(np.min(values)), float(np.max(values))
    if around is not None:     # no wild curve (an unstable model's) may squash the reference
        a_lo, a_hi = float(np.min(around)), float(np.max(around))
        reach = 0.6 * max(a_hi - a_lo, 1e-9)
        lo, hi = max(lo, a_lo - reach), min(hi, a_hi + reach)
    d = max(hi - lo, 1e-9)
    return lo - pad * d, hi + pad * d


def explorer_frame(source: str, element) -> Frame:
    """The axis limits for `source` and `element` over every model the source supports."""
    key = (source, check_element(element, source_data(source).m), id(source_data(source)))
    if key in _frame_cache:
        return _frame_cache[key][1]
    data, ref = source_data(source), source_reference(source)
    i, j = key[1]
    k = example.FIGURE_K
    db = (i, j) == (0, 0)
    datasets = [data] + ([ref.data] if ref.data is not None else [])
    curves, poles = [build_model(data, 0).frequency_response(k)[:, i, j]], [np.zeros(0)]
    for d in datasets:
        for p in range(1, max_order(d.n_markov, True) + 1):
            for static in (False, True):
                if order_available(d, p, static):
                    try:
                        model, _ = explorer_model(d, p, static, SOURCES[source].method if d is data else "hankel")
                    except REALIZATION_FAILURES:
                        continue
                    curves.append(model.frequency_response(k)[:, i, j])
                    if d is data:
                        poles.append(model.poles())
    lam = np.concatenate(poles)
    # the pole map is symmetric-log (figures.POLE_LINEAR): margins are factors, and the right half
    # plane gets at least the linear part beside zero
    re_min = min(-1.0, 1.5 * np.min(lam.real, initial=0))
    re_max = max(1.0, 1.5 * np.max(lam.real, initial=0))
    im_max = max(1.0, 1.5 * np.max(np.abs(lam.imag), initial=0))
    r = ref.A[:, i, j]
    # The reference and the 0th-order curve always in view; a wild model curve may leave it.
    keep_a = np.concatenate([amplitude(r, db), amplitude(curves[0], db)])
    keep_p = np.concatenate([phase(r), phase(curves[0])])
    frame = Frame((re_min, re_max), (-im_max, im_max),
                  _span(np.concatenate([amplitude(c, db) for c in curves] + [keep_a]), keep_a),
                  _span(np.concatenate([phase(c) for c in curves] + [keep_p]), keep_p), db)
    _frame_cache[key] = (source_data(source), frame)
    return frame
