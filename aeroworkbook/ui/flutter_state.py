"""What the flutter explorer shows, as a plain function: its systems (a registry, one record each), the
loci over its speed range and the flutter points of p-k and of the state equation (2) + (15).

The systems are the typical section of notebook 10 (`cases.section`) and the AR = 6 wing with the
structure stated in `cases.example` (ours, not the paper's).  A new system is one `FlutterSystem`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..cases import example, section
from ..core import rounding, validation
from ..core.errors import ArgumentTypeError, ArgumentValueError
from ..dynamics.flutter import interpolate_A, pk_sweep, state_space_sweep
from .state import explorer_model

__all__ = ["FlutterSystem", "FLUTTER_SYSTEMS", "DEFAULT_SYSTEM", "flutter_system", "flutter_structure",
           "FlutterState", "flutter_state", "THEODORSEN_K", "WING_K"]

#: Theodorsen's A(k) is tabulated here and interpolated in log k for p-k (relative error below 1e-4,
#: so that a whole V-g diagram takes a fraction of a second); the wing's vortex method likewise.
THEODORSEN_K = np.logspace(-4, 2, 600)
WING_K = np.logspace(-3, 1.5, 200)
#: The most speeds a locus is computed at: a figure a few hundred pixels wide shows no more (1000 speeds take
#: 0.4 s for the section and 0.6 s for the wing here: an eigenvalue problem and a p-k iteration each).
N_SPEEDS_MAX = 1000
#: The highest order a system's p slider may reach: in double precision the section's exact Hankel matrix
#: is singular beyond about p = 8 (p = 10 already gives a 6th-order model), so a larger range shows nothing new.
P_MAX_LIMIT = 20


@dataclass(frozen=True)
class FlutterSystem:
    """One system of the flutter explorer.

    name: its identifier; label: the dropdown's text; structure(mu, sigma, a): its `flutter.ModalSystem`
    (the section's numbers on the sliders; a system without them ignores them); reference(a): A(k) for
    p-k, a function of k, and reference_label what it is; aero_model(p, static, a): the paper's model of
    degree p; stability(p, static): what the data determine about that model (None: exact data);
    describe(): a sentence on what the sliders do not set; U_max, p_max: the sliders' ranges;
    sliders: whether mu, sigma and a apply.
    """

    name: str
    label: str
    structure: Callable
    reference: Callable
    reference_label: str
    aero_model: Callable
    describe: Callable[[], str]
    U_max: float
    p_max: int
    sliders: bool
    stability: Callable = lambda p, static: None

    def __post_init__(self):
        # checked here, so that a malformed system is refused when it is made, not when the explorer draws it
        for name in ("name", "label", "reference_label"):
            if not isinstance(getattr(self, name), str):
                raise ArgumentTypeError(f"FlutterSystem {name} must be a string; got "
                                        f"{validation.show(getattr(self, name))}")
        for name in ("structure", "reference", "aero_model", "describe", "stability"):
            if not callable(getattr(self, name)):
                raise ArgumentTypeError(f"FlutterSystem {name} must be a function; got "
                                        f"{validation.show(getattr(self, name))}")
        object.__setattr__(self, "U_max", validation.positive("FlutterSystem U_max", self.U_max))
        object.__setattr__(self, "p_max", validation.integer("FlutterSystem p_max", self.p_max, minimum=0,
                                                                 maximum=P_MAX_LIMIT))
        object.__setattr__(self, "sliders", validation.flag("FlutterSystem sliders", self.sliders))


def _section_text() -> str:
    return (f"The typical section (notebook 10, section 1): mass centre at e = {section.MASS_CENTRE:g} and "
            f"r² = {section.R2:.2f} about the elastic axis, fixed; μ, ω_h / ω_θ and a on the sliders; "
            "ω_ref = ω_θ.")


def _wing_text() -> str:
    structure = example.structure()
    names = [mode.name for mode in example.modes()]
    return ("The AR = 6 wing, with our structure (notebook 10, section 2), not the paper's: natural frequencies "
            + ", ".join(f"{f:g} Hz ({n})" for f, n in zip(example.NATURAL_FREQUENCIES, names))
            + f", ω_ref = {example.REFERENCE_FREQUENCY:g} Hz; generalized masses "
            + ", ".join(f"{m:.3g}" for m in np.diag(structure.M))
            + f" and couplings M13 = {structure.M[0, 2]:.3g}, M23 = {structure.M[1, 2]:.3g} (Eq. 3, in full); "
            f"ν = {structure.nu:.4f}. The section's μ, ω_h / ω_θ and a are not used for the wing.")


SECTION = FlutterSystem(
    name="section", label="typical section",
    structure=lambda mu, sigma, a: section.structure(mu=mu, sigma=sigma, a=a),
    reference=lambda a: interpolate_A(THEODORSEN_K, section.reference(THEODORSEN_K, a)),
    reference_label="exact Theodorsen function",
    aero_model=lambda p, static, a: section.model(p, static, a=a),
    describe=_section_text, U_max=4.0, p_max=4, sliders=True)

WING = FlutterSystem(
    name="wing", label="AR = 6 wing",
    structure=lambda mu, sigma, a: example.structure(),
    reference=lambda a: interpolate_A(WING_K, example.reference(k=WING_K)),
    reference_label="vortex method (our lattice {} x {})".format(*example.GRID),
    aero_model=lambda p, static, a: explorer_model(example.data(), p, static)[0],
    describe=_wing_text, U_max=6.0, p_max=3, sliders=False,
    stability=lambda p, static: rounding.stability(example.data(), p, static))

#: The registry, in the dropdown's order.
FLUTTER_SYSTEMS: dict[str, FlutterSystem] = {system.name: system for system in (SECTION, WING)}
DEFAULT_SYSTEM = SECTION.name


def flutter_system(name: str) -> FlutterSystem:
    """The registered system `name`; ValueError naming the systems there are."""
    if name not in FLUTTER_SYSTEMS:
        raise ArgumentValueError(f"system must be one of {list(FLUTTER_SYSTEMS)}; got {name!r}")
    return FLUTTER_SYSTEMS[name]


def flutter_structure(system: str) -> str:
    """A sentence on the structure of `system` that the sliders do not set (for the wing: all of it)."""
    return flutter_system(system).describe()


@dataclass
class FlutterState:
    """What the flutter explorer shows for one setting (speeds U = V / (b omega_ref), tau = omega_ref t).

    roots: (n, 2m + N) eigenvalues of the state equation (2) + (15) at each of `speeds`; pk: (n, m)
    p-k roots with the reference A(k) (`reference` says which); current, current_pk: the same at U;
    flutter_pk, flutter_ss: each search's `flutter.FlutterResult` (found or not, over the speeds
    searched); flutter_ss is None where the aerodynamic model is unstable by itself (nothing to search).
    """

    system: str
    U: float
    p: int
    static: bool
    model_name: str
    aero_stable: bool
    speeds: np.ndarray
    roots: np.ndarray
    pk: np.ndarray
    current: np.ndarray
    current_pk: np.ndarray
    reference: str
    flutter_pk: object
    flutter_ss: object | None
    notes: str = ""

    @property
    def flutter_points(self) -> list:
        """The flutter points found (p-k first, then the state equation's)."""
        return [r for r in (self.flutter_pk, self.flutter_ss) if r is not None and r.found]

    @property
    def summary(self) -> str:
        """Sentences: the p-k flutter point, the state equation's, and the state at the current speed."""
        pk, ss = self.flutter_pk, self.flutter_ss
        out = []
        if pk.found:
            out.append(f"p-k with the {self.reference}: flutter at U = {pk.speed:.3f} "
                       f"(ω / ω_ref = {pk.frequency:.3f}).")
        else:
            out.append(f"p-k with the {self.reference}: no flutter below U = {pk.searched[1]:.1f}.")
        model = f"The state equation with the aerodynamic model ({self.model_name})"
        if ss is not None and ss.found:
            diff = (f", {abs(ss.speed / pk.speed - 1):.1%} {'low' if ss.speed < pk.speed else 'high'}"
                    if pk.found else "")
            out.append(f"{model}: flutter at U = {ss.speed:.3f}{diff}.")
        elif ss is not None:
            out.append(f"{model}: no flutter below U = {ss.searched[1]:.1f}.")
        top = self.current[np.argmax(self.current.real)]
        if top.real < 0:
            verdict = "stable"
        elif abs(top.imag) < 1e-9:
            verdict = "UNSTABLE: a real root has crossed (divergence, or an unstable aerodynamic lag)"
        else:
            verdict = "UNSTABLE: an oscillatory root has crossed (flutter)"
        out.append(f"At U = {self.U:.2f} the state equation is {verdict}; its largest real part is {top.real:.3g}.")
        return " ".join(out + ([self.notes] if self.notes else []))


def _check_flutter_inputs(system, U, p, static, mu, sigma, a):
    spec = flutter_system(system)
    U = validation.number("U", U)
    if not 0 < U <= 10 * spec.U_max:
        raise ArgumentValueError(f"U must be a positive speed up to {10 * spec.U_max:g}; got {U!r}")
    p = validation.integer("p", p, minimum=0)
    if p > spec.p_max:
        raise ArgumentValueError(f"p must be at most {spec.p_max} for the {spec.label}; got {p!r}")
    return (spec, U, p, validation.flag("static", static), validation.number("mu", mu),
            validation.number("sigma", sigma), validation.number("a", a))


@lru_cache(maxsize=16)
def _structure(system: str, mu: float, sigma: float, a: float):
    """(the structure, A(k) for p-k), kept: the section's A(k) is Theodorsen's, tabulated."""
    spec = FLUTTER_SYSTEMS[system]
    return spec.structure(mu, sigma, a), spec.reference(a)


@lru_cache(maxsize=16)
def _pk_curves(system: str, mu: float, sigma: float, a: float, n_speeds: int):
    """The p-k roots over the speed range and the p-k flutter search."""
    structure, A_of_k = _structure(system, mu, sigma, a)
    # the locus at the search's own speeds: each speed's p-k roots solved once for both
    return pk_sweep(structure, A_of_k, U_max=FLUTTER_SYSTEMS[system].U_max, n_scan=n_speeds)


@lru_cache(maxsize=32)
def _aero_model(system: str, a: float, p: int, static: bool):
    return FLUTTER_SYSTEMS[system].aero_model(p, static, a)


@lru_cache(maxsize=16)
def _stability(system: str, p: int, static: bool):
    return FLUTTER_SYSTEMS[system].stability(p, static)


@lru_cache(maxsize=32)
def _state_space_curves(system: str, mu: float, sigma: float, a: float, p: int, static: bool, n_speeds: int):
    """The model, the state equation's roots over the speed range and its flutter search (None where the
    model is unstable by itself: every speed is unstable, there is no boundary to search for)."""
    structure, _ = _structure(system, mu, sigma, a)
    model = _aero_model(system, a, p, static)
    _, roots, search = state_space_sweep(structure, model, U_max=FLUTTER_SYSTEMS[system].U_max, n_scan=n_speeds)
    return model, roots, search


def _notes(model, verdict) -> str:
    """What the data leave open about the aerodynamic model, or why there is no boundary."""
    if verdict is not None and verdict.verdict == "undetermined":
        here = "stable" if model.is_stable() else "unstable"
        return (f"The data do not determine whether the {model.name} aerodynamic model is stable (its poles "
                f"over the data's error box, notebook 08): on this machine it is {here}, so "
                + ("its flutter speed holds on this machine only." if model.is_stable() else
                   "the state equation has no flutter boundary here."))
    if not model.is_stable():
        top = int(np.argmax(model.poles().real))
        where = (f"{model.poles().real[top]:+.3g}" if verdict is None
                 else rounding.determined(model.poles().real[top], verdict.error[top]))
        return (f"The {model.name} aerodynamic model is unstable by itself (a pole at {where}), so the "
                "state equation has no flutter boundary.")
    return ""


def flutter_state(system: str = DEFAULT_SYSTEM, U: float = 2.0, p: int = 2, static: bool = True,
                  mu: float = section.MASS_RATIO, sigma: float = section.FREQUENCY_RATIO,
                  a: float = section.ELASTIC_AXIS, n_speeds: int = 40) -> FlutterState:
    """Everything the flutter explorer draws, as a plain function.

    system: a name of FLUTTER_SYSTEMS: the typical section ("section": `cases.section` with the elastic
    axis a, mass ratio mu and frequency ratio sigma = omega_h / omega_theta) or the AR = 6 wing ("wing":
    `example.structure()`; mu, sigma and a are not used), with the paper's aerodynamic model of degree p
    (2-D: exact Markov parameters of Theodorsen's function; the wing: our lattice's data).  The state
    equation's roots and the p-k roots with the exact reference are computed at n_speeds speeds up to
    the system's U_max, and at U.
    """
    spec, U, p, static, mu, sigma, a = _check_flutter_inputs(system, U, p, static, mu, sigma, a)
    n_speeds = validation.integer("n_speeds", n_speeds, minimum=2, maximum=N_SPEEDS_MAX)
    if not spec.sliders:
        mu, sigma, a = 0.0, 0.0, 0.0          # one cache entry: the structure is fixed
    structure, A_of_k = _structure(system, mu, sigma, a)
    speeds, pk, search_pk = _pk_curves(system, mu, sigma, a, n_speeds)
    model, roots, search_ss = _state_space_curves(system, mu, sigma, a, p, static, n_speeds)
    return FlutterState(system, U, p, static, model.name, model.is_stable(), speeds, roots, pk,
                        structure.state_space_roots(model, U), structure.pk_roots(U, A_of_k), spec.reference_label,
                        search_pk, search_ss, _notes(model, _stability(system, p, static)))
