"""Hostile-but-fair fuzzing of the public API: bad arguments, one at a time, and what comes back.

    python benchmarks/fuzz_api.py            # the table, per module; -v lists every call that is not a clear error
    python benchmarks/fuzz_api.py gaf dlm    # the cases written for those modules only

Every public function and class is tried: those in the __all__ of each public module (a module that the
package's __all__ reaches, through the packages' own __all__; see `public_modules`).  Besides the cases
written by hand below, `_generic_calls` holds one valid call of each callable they do not reach, and
`_every_public` gives each of its arguments, in turn, the bad values of its kind.  A case counts for the
module that defines the public callable it called (found by tracing the call, `_Tracer`).  Records the
package builds and the user only reads (RESULT_RECORDS) are not tried; the callables without arguments
have nothing to try.  The exit status is 1 when a module has under 95 % clear errors, or any leak, NaN,
MemoryError or hang, or when a public callable was not reached (all modules asked for).

Each call gets one bad argument (a wrong type, a string, complex where real is meant, NaN, inf, a
negative, zero or huge size, a wrong shape) with every other argument valid.  An outcome is
  clear     ValueError or TypeError whose message names the parameter (or the bad value) and is short;
  unclear   ValueError or TypeError that names neither (counted as leaked in the table);
  leaked    any other exception (AttributeError, IndexError, LinAlgError, ZeroDivisionError, ...);
  silent    the call returned a result: an invalid input accepted;
  nan       the call returned a NaN or inf result;
  memory    MemoryError (a size guard is missing);
  hang      no answer within the time limit.
A call that answers but takes over a second is also counted as slow (whatever its outcome).

The exercises' checks never raise: a check given a hostile answer (10**400, an object whose repr
raises, a 10 MB string, itertools.count(), bytes, deep nesting, complex, the right answer as text or
plus an imaginary part) is clear when it says "Not yet." in a short sentence; it is silent when it
accepts the answer, unclear when its sentence is long, leaked when it raises.
The process limits its address space to 4 GiB so that a missing size guard cannot take the machine.
"""

# ruff: noqa: E501  (one call per line reads as a table)
from __future__ import annotations

import math
import os
import resource
import signal
import sys
import tempfile
import time
import traceback
import warnings

import numpy as np

LIMIT_S = 20
SLOW_S = 1.0
CLEAR_SHARE = 0.95      # the bar of issue 23: clear errors naming the parameter, per module


def main(verbose: bool = False, only=()) -> bool:
    os.environ.setdefault("AEROWORKBOOK_CACHE", tempfile.mkdtemp(prefix="aw-fuzz-"))
    resource.setrlimit(resource.RLIMIT_AS, (4 * 2**30, 4 * 2**30))
    import aeroworkbook as aw
    from aeroworkbook import approximations as ap
    from aeroworkbook import example as rep
    from aeroworkbook import flutter, modes, paper, realization, rounding, theodorsen, timedomain, vlm
    from aeroworkbook.cases import section as textbook

    warnings.simplefilter("error", np.exceptions.ComplexWarning)   # a dropped imaginary part is not silent
    table1 = paper.table1()
    model = aw.build_model(table1, 1)
    foil = vlm.Airfoil(nc=8)
    wing = vlm.RectangularWing(nc=4, ns=4)
    heave_pitch = [modes.heave(), modes.pitch()]
    k_ok = np.array([0.1, 1.0])
    t_ok = np.linspace(0.0, 1.0, 11)
    q_ok = np.zeros((11, 3))
    section = textbook.structure()
    system = flutter.ModalSystem(np.eye(2), np.eye(2), 0.01)
    k_grid = np.logspace(-2, 0.3, 8)
    A_grid = theodorsen.airfoil_A(k_grid, -0.2)
    seq = realization.markov_sequence(table1, 2)

    NUM = ["abc", None, 1 + 1j, math.nan, math.inf, -math.inf, [1.0, 2.0], object()]
    POS = NUM + [0.0, -1.0]
    COUNT = ["3", None, 2.5, -1, 0, True, math.nan, 10**12]
    COUNT0 = ["3", None, 2.5, -1, True, math.nan, 10**12]
    FLAG = ["False", "no", 0.5, None, 2]
    KARR = ["abc", [0.1, 1 + 1j], [0.1, math.nan], [0.1, math.inf], [[0.1, 0.2]], None, 1e200]
    TARR = ["abc", [0.0, 1 + 1j], [0.0, math.nan], [0.0, math.inf], [[0.0, 1.0]], None]
    MAT3 = ["abc", np.zeros((2, 2)), np.full((3, 3), math.nan), np.eye(3) * (1 + 1j), None, np.zeros((3, 3, 3))]
    DATA = [None, "table1", {"A2": 1}, 3.0]
    MODES = [None, "bending", [lambda x, y: x], [], [3.0]]
    LATT = [None, "wing", 3.0]

    cases = []
    current = ["model"]

    def in_module(module):
        current[0] = module

    def add(label, param, values, call):
        for v in values:
            cases.append((current[0], f"{label}({param}={_show(v)})", param, v, lambda v=v: call(v)))

    # model building and the model
    in_module("model")
    add("build_model", "data", DATA, lambda v: aw.build_model(v, 1))
    add("build_model", "p", COUNT0 + [10**7], lambda v: aw.build_model(table1, v))
    add("build_model", "static", FLAG, lambda v: aw.build_model(table1, 1, static=v))
    add("build_model", "method", ["pade", None, 3], lambda v: aw.build_model(table1, 1, method=v))
    add("build_model", "rank", [v for v in COUNT if v is not None] + [100], lambda v: aw.build_model(table1, 2, method="svd", rank=v))
    add("build_model", "rtol", [v for v in NUM if v is not None] + [-1.0], lambda v: aw.build_model(table1, 2, method="svd", rtol=v))
    for name in ("frequency_response", "memory_response", "nonmemory_response"):
        add(f"model.{name}", "k", KARR, lambda v, name=name: getattr(model, name)(v))
    for name in ("weighting_pattern", "memory_step_response", "response_to_t2"):
        add(f"model.{name}", "t", TARR, lambda v, name=name: getattr(model, name)(v))
    add("model.markov", "n", ["1", None, 1.5, 1 + 1j, math.nan], lambda v: model.markov(v))
    add("model.asymptotic_series", "n_terms", COUNT0, lambda v: model.asymptotic_series(k_ok, v))
    add("model.asymptotic_series", "k", KARR + [[0.0, 1.0]], lambda v: model.asymptotic_series(v, 2))
    add("simulate", "q", ["abc", q_ok + 1j, np.full((11, 3), math.nan), np.zeros((11, 2)), None],
        lambda v: aw.simulate(model, t_ok, v, q_ok, q_ok))
    add("simulate", "t", TARR + [np.linspace(0, 1, 5)], lambda v: aw.simulate(model, v, q_ok, q_ok, q_ok))
    add("simulate", "model", [None, "model", table1], lambda v: aw.simulate(v, t_ok, q_ok, q_ok, q_ok))
    # AeroData
    in_module("aerodata")
    mk = np.array(table1.markov)
    for field in ("A2", "A1", "A0", "minus_int_phi"):
        add("AeroData", field, [v for v in MAT3 if not (field == "minus_int_phi" and v is None)],
            lambda v, field=field: table1.replace(**{field: v}))
    add("AeroData", "markov", ["abc", mk + 1j, np.zeros((0, 3, 3)), np.zeros((4, 3, 2)), None, mk * math.nan],
        lambda v: table1.replace(markov=v))
    add("AeroData", "mode_names", ["xyz", ("a", "b"), (1, 2, 3), 5], lambda v: table1.replace(mode_names=v))
    add("AeroData", "precision", NUM + [0.0, 2.0], lambda v: table1.replace(precision=v))
    add("AeroData", "markov_precision", [v for v in NUM if v is not None] + [[1e-3] * 3, [1e-3, 0.0, 1e-3, 1e-3], [[1e-3] * 4]],
        lambda v: table1.replace(markov_precision=v))
    add("AeroData", "static_precision", [v for v in NUM if v is not None] + [0.0, 2.0], lambda v: table1.replace(static_precision=v))
    add("AeroData", "markov_error", ["abc", 1e-3, np.zeros((3, 3, 3)), -np.ones((4, 3, 3)), mk * math.nan, mk + 1j],
        lambda v: table1.replace(markov_error=v))
    add("AeroData", "static_error", ["abc", 1e-3, np.zeros((3,)), -np.ones((3, 3)), np.full((3, 3), math.inf)],
        lambda v: table1.replace(static_error=v))
    add("AeroData", "A2", [np.zeros((0, 0))], lambda v: aw.AeroData(v, v, v, np.zeros((1, 0, 0))))
    add("AeroData.asymptotic_series", "n_terms", [v for v in COUNT0 if v is not None], lambda v: table1.asymptotic_series(k_ok, v))
    add("AeroData.nonmemory_response", "k", KARR, lambda v: table1.nonmemory_response(v))
    # realization
    in_module("realization")
    add("hankel", "p", COUNT0, lambda v: realization.hankel(seq, v))
    add("hankel", "shift", [-1, 2, "1", 0.5, None], lambda v: realization.hankel(seq, 2, shift=v))
    add("hankel", "seq", ["abc", seq + 1j, seq * math.nan, np.zeros((4, 3)), None], lambda v: realization.hankel(v, 2))
    add("partial_realization", "seq", ["abc", seq + 1j, seq * math.nan, np.zeros((4, 3)), None],
        lambda v: realization.partial_realization(v, 2))
    add("svd_realization", "rank", [v for v in COUNT if v is not None] + [100], lambda v: realization.svd_realization(seq, 2, rank=v))
    add("required_markov", "p", COUNT0[:-1], lambda v: realization.required_markov(v, False))
    add("conditioning", "p", COUNT0, lambda v: realization.conditioning(table1, v))
    add("diagonalize", "F", ["abc", np.eye(2) * math.nan, np.zeros((2, 3)), None],
        lambda v: realization.diagonalize(v, np.eye(2), np.eye(2)))
    # the lattice
    in_module("vlm")
    for field in ("chord", "semispan"):
        add("RectangularWing", field, POS, lambda v, field=field: vlm.RectangularWing(**{field: v}))
    for field in ("nc", "ns"):
        add("RectangularWing", field, COUNT, lambda v, field=field: vlm.RectangularWing(**{field: v}))
    add("RectangularWing", "wall", FLAG, lambda v: vlm.RectangularWing(wall=v))
    add("Airfoil", "nc", COUNT, lambda v: vlm.Airfoil(nc=v))
    add("Airfoil", "chord", POS, lambda v: vlm.Airfoil(chord=v))
    add("Operators", "lattice", LATT + [vlm.RectangularWing(nc=200, ns=200)],
        lambda v: vlm.Operators(v, heave_pitch, 4))
    add("Operators", "modes", MODES, lambda v: vlm.Operators(foil, v, 4))
    add("Operators", "rows", COUNT, lambda v: vlm.Operators(foil, heave_pitch, v))
    add("time_response", "steps", COUNT, lambda v: vlm.time_response(foil, heave_pitch, v))
    add("time_response", "lattice", LATT, lambda v: vlm.time_response(v, heave_pitch, 4))
    add("time_response", "modes", MODES, lambda v: vlm.time_response(foil, v, 4))
    add("time_response", "ops", [vlm.Operators(wing, heave_pitch, 8), "ops"],
        lambda v: vlm.time_response(vlm.RectangularWing(nc=3, ns=3), heave_pitch, 5, ops=v))
    add("indicial_response", "steps", COUNT, lambda v: vlm.indicial_response(foil, heave_pitch, v))
    add("motion_response", "q", ["abc", np.zeros((5, 2)) + 1j, np.full((5, 2), math.nan), np.zeros((5, 3)), None],
        lambda v: vlm.motion_response(foil, heave_pitch, v, np.zeros((5, 2))))
    add("aero_data", "lattice", LATT, lambda v: vlm.aero_data(v, heave_pitch, n_markov=1))
    add("aero_data", "modes", MODES, lambda v: vlm.aero_data(foil, v, n_markov=1))
    add("aero_data", "n_markov", COUNT, lambda v: vlm.aero_data(foil, heave_pitch, n_markov=v))
    add("aero_data", "max_error", [v for v in NUM if v != math.inf] + [-1.0], lambda v: vlm.aero_data(foil, heave_pitch, n_markov=1, max_error=v))
    add("aero_data", "windows", [(1e7,), (), ("a",), (math.nan,), (-1.0,), None],
        lambda v: vlm.aero_data(vlm.Airfoil(nc=20), heave_pitch, n_markov=1, windows=v, cache=False))
    add("harmonic", "k", KARR, lambda v: vlm.harmonic(foil, heave_pitch, v))
    add("harmonic", "wake_length", [v for v in POS if v is not None] + [1e9], lambda v: vlm.harmonic(foil, heave_pitch, k_ok, wake_length=v))
    add("harmonic", "lattice", LATT, lambda v: vlm.harmonic(v, heave_pitch, k_ok))
    add("steady", "modes", MODES, lambda v: vlm.steady(foil, v))
    add("steady", "lattice", LATT, lambda v: vlm.steady(v, heave_pitch))
    add("ring_history", "steps", COUNT, lambda v: vlm.ring_history(foil, modes.heave(), v))
    add("derivatives_at_zero", "n_derivs", COUNT, lambda v: vlm.derivatives_at_zero(t_ok, t_ok**2, v))
    add("derivatives_at_zero", "y", ["abc", t_ok + 1j, t_ok * math.nan, None],
        lambda v: vlm.derivatives_at_zero(t_ok, v, 2))
    add("richardson", "ratio", POS + [1.0], lambda v: vlm.richardson(1.0, 2.0, ratio=v))
    # modes
    in_module("modes")
    add("Mode", "name", [3, None], lambda v: modes.Mode(v, lambda x, y: x, lambda x, y: x))
    add("Mode.evaluate", "Z", [lambda x, y: x + 1j, lambda x, y: "a", lambda x, y: 1 / 0],
        lambda v: modes.Mode("m", v, lambda x, y: x).evaluate(t_ok, t_ok))
    add("control", "hinge", NUM + [5.0], lambda v: modes.control(hinge=v))
    add("control", "inboard", NUM + [7.0], lambda v: modes.control(inboard=v))
    add("pitch", "about", NUM, lambda v: modes.pitch(about=v))
    add("generalized_mass", "chord", POS, lambda v: modes.generalized_mass(modes.heave(), chord=v))
    add("generalized_mass", "n", COUNT, lambda v: modes.generalized_mass(modes.heave(), n=v))
    add("generalized_mass", "mu", NUM + [-1.0], lambda v: modes.generalized_mass(modes.heave(), mu=v))
    add("deflection", "q", ["abc", [1 + 1j, 0], [math.nan, 0], [1.0], None],
        lambda v: modes.deflection(heave_pitch, v, 0.0, 0.0))
    # Theodorsen
    in_module("theodorsen")
    add("theodorsen.C", "k", [v for v in KARR[:-1] if not isinstance(v, list) or np.ndim(v) == 1] + [1e300 * 1j, -1.0], lambda v: theodorsen.C(v))
    add("wagner", "s", TARR + [-1.0], lambda v: theodorsen.wagner(v))
    add("series_coefficients", "n", COUNT + [200], lambda v: theodorsen.series_coefficients(v))
    add("airfoil_A", "a", NUM, lambda v: theodorsen.airfoil_A(k_ok, v))
    add("airfoil_aero_data", "n_markov", COUNT, lambda v: theodorsen.airfoil_aero_data(0.0, v))
    # flutter
    in_module("flutter")
    for field in ("a", "e", "mu", "r2", "sigma"):
        kw = dict(textbook.NUMBERS)
        add("TypicalSection", field, NUM if field in ("a", "e") else POS,
            lambda v, field=field, kw=kw: flutter.TypicalSection(**{**kw, field: v}))
    in_module("cases.section")
    for field in textbook.NUMBERS:
        add("section.structure", field, NUM if field in ("a", "e") else POS,
            lambda v, field=field: textbook.structure(**{field: v}))
    add("section.structure", "nope", [1.0], lambda v: textbook.structure(nope=v))     # a number it does not have
    in_module("flutter")
    add("ModalSystem", "M", MAT3[:3] + [np.full((2, 2), math.nan), -np.eye(2)],
        lambda v: flutter.ModalSystem(v, np.eye(2), 0.01))
    add("ModalSystem", "nu", POS, lambda v: flutter.ModalSystem(np.eye(2), np.eye(2), v))
    add("pk_roots", "U", POS, lambda v: section.pk_roots(v, section.theodorsen))
    add("flutter_pk", "n_scan", COUNT, lambda v: section.flutter_pk(n_scan=v))
    add("flutter_pk", "U_max", POS, lambda v: section.flutter_pk(U_max=v))
    add("flutter_state_space", "p", COUNT0, lambda v: section.flutter_state_space(v))
    add("interpolate_A", "k_grid", KARR, lambda v: flutter.interpolate_A(v, A_grid))
    add("state_matrix", "masses", ["abc", [1, 2], [1 + 1j, 1, 1], [math.nan, 1, 1], [-1, 1, 1]],
        lambda v: aw.aeroelastic.state_matrix(model, v, [0.1, 0.2, 0.3]))
    add("state_matrix", "nu", NUM + [-1.0], lambda v: aw.aeroelastic.state_matrix(model, [1, 1, 1], [1, 2, 3], nu=v))
    add("state_matrix", "masses", [model.A2 + np.diag([1.0, 1.0, 0.0])],
        lambda v: aw.aeroelastic.state_matrix(model, v, stiffness=np.eye(3), nu=1.0))     # M - nu A2 singular
    add("ModalSystem.flutter_state_space", "model", [None, "m", table1],
        lambda v: system.flutter_state_space(v))
    # approximations
    in_module("approximations")
    add("roger", "lags", ["abc", [], [-0.2], [math.nan], [1 + 1j], None], lambda v: ap.roger(k_grid, A_grid, v))
    add("roger", "k", KARR, lambda v: ap.roger(v, A_grid, [0.2]))
    add("minimum_state", "iterations", COUNT, lambda v: ap.minimum_state(k_grid, A_grid, [0.2, 0.5], iterations=v))
    rec = vlm.lattice_result(vlm.Airfoil(nc=20), heave_pitch, n_markov=2)
    add("era", "order", COUNT + [100], lambda v: ap.era(rec.t, rec.phi, v, rec.data))
    add("era", "data", DATA, lambda v: ap.era(rec.t, rec.phi, 2, v))
    add("era", "phi", ["abc", rec.phi + 1j, rec.phi * math.nan, rec.phi[:, :1], None],
        lambda v: ap.era(rec.t, v, 2, rec.data))
    # rounding, time domain, reproduce
    in_module("rounding")
    add("pole_spread", "n_samples", COUNT, lambda v: rounding.pole_spread(table1, 1, n_samples=v))
    add("pole_spread", "digits", [v for v in COUNT if v is not None], lambda v: rounding.pole_spread(table1, 1, digits=v, n_samples=4))
    add("half_unit", "digits", COUNT, lambda v: rounding.half_unit([1.0], v))
    in_module("timedomain")
    add("convolve_response", "dt", POS, lambda v: timedomain.convolve_response(np.zeros((5, 1, 1)), np.zeros((5, 1)), v))
    add("memory_force", "t", TARR + [[0.0, 1.0, 3.0]], lambda v: timedomain.memory_force(v, np.zeros((2, 1, 1)),
                                                                                       np.zeros((2, 1))))
    in_module("example")
    add("table1_rows", "ours", [None, table1.replace(markov=table1.markov[:3])], lambda v: rep.table1_rows(v))
    add("band_errors", "k", KARR, lambda v: rep.band_errors(np.ones(2), np.ones(2), v))
    add("format_complex", "digits", COUNT, lambda v: rep.format_complex(1.0, 2.0, v))
    add("example.wing", "grid", [None, (0, 3), ("a", 3), 3], lambda v: rep.wing(v))
    in_module("widgets")
    add("explorer_state", "p", COUNT0[:-1], lambda v: aw.widgets.explorer_state(p=v))
    add("explorer_state", "source", ["nope", None, 3], lambda v: aw.widgets.explorer_state(source=v))
    add("explorer_state", "static", FLAG, lambda v: aw.widgets.explorer_state(static=v))
    add("explorer_state", "element", [(5, 0), ("a", 0), None, (0,)], lambda v: aw.widgets.explorer_state(element=v))
    # a mutable table must not poison later calls
    cases.append(("paper", "table2 poisoned", "lam", None, lambda: _poison(paper)))
    _exercises(cases)
    _plotting_and_helpers(add, in_module, dict(NUM=NUM, POS=POS, KARR=KARR, FLAG=FLAG, model=model, table1=table1,
                                                section=section, system=system))
    _new_modules(add, in_module, dict(NUM=NUM, POS=POS, COUNT=COUNT, COUNT0=COUNT0, FLAG=FLAG, KARR=KARR, TARR=TARR,
                                    MODES=MODES, heave_pitch=heave_pitch))
    _every_public(add, in_module, _generic_calls(dict(table1=table1, model=model)))
    if only:
        cases = [c for c in cases if any(name in c[0] for name in only)]
    return _run(cases, verbose, complete=not only)


def _run(cases: list, verbose: bool, complete: bool) -> bool:
    """Run every case, each under a time limit, and print the table per module (the module that defines
    the public callable a case called) and the public callables no case reached.  True when every
    module meets the bar (clear errors >= 95 %, no leak, NaN, MemoryError or hang) and none is missed."""
    public = public_callables()
    tracer = _Tracer(public)
    kinds = ("clear", "unclear", "leaked", "silent", "nan", "memory", "hang", "slow")
    per_module, covered, report = {}, set(), []

    def alarm(*_):
        raise TimeoutError

    signal.signal(signal.SIGALRM, alarm)
    for hint, label, param, value, thunk, *rest in cases:
        judge, target = (rest + [None, None])[:2]
        t0 = time.perf_counter()
        tracer.hits.clear()
        signal.alarm(LIMIT_S)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error", np.exceptions.ComplexWarning)
                with tracer:
                    out = thunk()
                out = judge(out) if judge else out
            signal.alarm(0)
            kind = "nan" if _has_nan(out) else "silent"
            detail = "returned " + ("NaN/inf" if kind == "nan" else "a result")
        except TimeoutError:
            kind, detail = "hang", f"> {LIMIT_S} s"
        except MemoryError:
            signal.alarm(0)
            kind, detail = "memory", "MemoryError"
        except (ValueError, TypeError) as exc:
            signal.alarm(0)
            msg = str(exc)
            named = (param.lower() in msg.lower() or _show(value).removesuffix("...") in msg
                     or (isinstance(value, str) and 0 < len(value) < 200 and value in msg))   # a file named
            if isinstance(exc, np.linalg.LinAlgError):
                kind = "leaked"
            elif named and len(msg) < 1000:
                kind = "clear"
            else:
                kind = "unclear"
            detail = f"{type(exc).__name__}: {msg[:160]}"
        except Exception as exc:  # noqa: BLE001 - classifying is the point
            signal.alarm(0)
            kind = "leaked"
            tb = traceback.extract_tb(exc.__traceback__)[-1]
            detail = f"{type(exc).__name__}: {str(exc)[:120]} ({os.path.basename(tb.filename)}:{tb.lineno})"
        key = target or (tracer.hits[-1] if tracer.hits else None)   # the last public call the case made
        module = public[key].module if key in public else hint
        covered.add(key)
        counts = per_module.setdefault(module, dict.fromkeys(("calls",) + kinds, 0))
        counts["calls"] += 1
        counts[kind] += 1
        elapsed = time.perf_counter() - t0
        if elapsed > SLOW_S:
            counts["slow"] += 1
            report.append(f"slow     [{module}] {label}: {elapsed:.1f} s")
        if kind != "clear":
            report.append(f"{kind:8s} [{module}] {label}: {detail}")
    if verbose:
        print("\n".join(report))
    meets = _table(per_module, kinds)
    return (_coverage(public, covered) if complete else True) and meets


def _table(per_module: dict, kinds) -> bool:
    """The table per module, in the order of the layers; True when every module meets the bar."""
    total = {key: sum(c[key] for c in per_module.values()) for key in ("calls",) + kinds}
    print("| module | calls tried | clear errors (%) | leaked exceptions (of them unclear) | silent results | "
          "NaN/inf returned | MemoryError | hangs | slow (> 1 s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    failing = []
    for module, c in [*sorted(per_module.items(), key=lambda item: _layer(item[0])), ("all", total)]:
        print(f"| {module} | {c['calls']} | {c['clear']} ({100 * c['clear'] / max(c['calls'], 1):.0f} %) "
              f"| {c['leaked'] + c['unclear']} ({c['unclear']}) | {c['silent']} | {c['nan']} | {c['memory']} "
              f"| {c['hang']} | {c['slow']} |")
        if module != "all" and (c["clear"] < CLEAR_SHARE * c["calls"] or c["leaked"] + c["unclear"] + c["nan"]
                                + c["memory"] + c["hang"]):
            failing.append(module)
    if failing:
        print(f"\nunder the bar (clear < {CLEAR_SHARE:.0%}, or a leak, NaN, MemoryError or hang):", ", ".join(failing))
    return not failing


def _coverage(public: dict, covered: set) -> bool:
    """Print which public callables the cases reached; True when every one that takes an argument was."""
    records = {key for key, e in public.items() if f"{e.module}.{e.name}" in RESULT_RECORDS}
    missed = [e for key, e in public.items() if e.arguments and key not in covered and key not in records]
    reached = sum(1 for key, e in public.items() if e.arguments and key in covered)
    print(f"\npublic callables (every module's __all__): {len(public)}; fuzzed {reached}; "
          f"without arguments (nothing to fuzz) {sum(1 for e in public.values() if not e.arguments)}; "
          f"result records (built by the package, only read) {len(records - covered)}; missed {len(missed)}")
    for e in sorted(missed, key=lambda e: (_layer(e.module), e.name)):
        print(f"  missed: {e.module}.{e.name}")
    return not missed


LAYERS = ("core", "geometry", "producers", "dynamics", "cases", "ui", "report", "exercises")


def _layer(module: str) -> tuple:
    head = module.split(".")[0]
    return (LAYERS.index(head) if head in LAYERS else len(LAYERS), module)


class _Public:
    """One public callable: the module that defines it (short name), its name, whether it takes arguments."""

    def __init__(self, module: str, name: str, obj):
        self.module, self.name, self.obj = module, name, obj
        self.arguments = _takes_arguments(obj)


def _takes_arguments(obj) -> bool:
    import inspect

    try:
        return bool(inspect.signature(obj).parameters)
    except (TypeError, ValueError):
        return True


# Public though no package lists it: the shape every case shares (its modules import it by path).
EXTRA_MODULES = ("cases.structure",)


def public_modules() -> list:
    """The package's public modules: those reached from `aeroworkbook` through the modules named in each
    package's __all__ (so `aw.vlm` is public through its own __all__, its inner modules are not), and
    EXTRA_MODULES."""
    import importlib
    import inspect

    import aeroworkbook as aw

    found, todo = {}, [aw]
    todo += [importlib.import_module(f"aeroworkbook.{name}") for name in EXTRA_MODULES]
    while todo:
        module = todo.pop()
        if module.__name__ in found:
            continue
        found[module.__name__] = module
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name, None)
            if inspect.ismodule(obj) and obj.__name__.startswith("aeroworkbook."):
                todo.append(obj)
    return [found[name] for name in sorted(found)]


def public_callables() -> dict:
    """{(module, name): _Public} of every function and class in the __all__ of every module of the package
    (exceptions and warnings left out: they take any message).  A name exported by several modules is
    counted once, in the module that defines it (or, for a callable object, the deepest that lists it)."""
    import inspect

    listed = {}
    for module in public_modules():
        for name in getattr(module, "__all__", ()):
            obj = getattr(module, name)
            if inspect.ismodule(obj) or not callable(obj) or (isinstance(obj, type) and issubclass(obj, BaseException)):
                continue
            listed.setdefault(id(obj), (obj, name, []))[2].append(module.__name__)
    public = {}
    for obj, name, modules in listed.values():
        home = getattr(obj, "__module__", None)
        module = home if home in modules and not hasattr(obj, "__self__") else max(modules, key=len)
        if module == "aeroworkbook":                     # build_model, AeroData ...: their own modules'
            module = min(modules, key=lambda name: (name == "aeroworkbook", -len(name)))
        short = module.removeprefix("aeroworkbook.")
        public[(short, name)] = _Public(short, name, obj)
    return public


class _Tracer:
    """While active, records (in `hits`) each public callable that this script calls (a case's own call,
    not the package's calls inside it), so that the last one is the callable a case tried.  Decorators'
    wrappers are looked through."""

    def __init__(self, public: dict):
        import inspect


        self.owner, self.wrappers, self.hits = {}, set(), []
        for key, entry in public.items():
            obj = entry.obj
            functions = [obj]
            if isinstance(obj, type):
                functions = []
                for value in vars(obj).values():
                    if isinstance(value, (staticmethod, classmethod)):
                        value = value.__func__
                    if isinstance(value, property):
                        functions += [value.fget, value.fset]
                    else:
                        functions.append(value)
            for function in functions:
                while hasattr(function, "__wrapped__"):
                    if hasattr(function, "__code__"):
                        self.wrappers.add(function.__code__)
                    function = function.__wrapped__
                code = getattr(inspect.unwrap(function), "__code__", None) if function is not None else None
                if code is not None:
                    self.owner.setdefault(code, key)
        for code in self.wrappers:
            self.owner.pop(code, None)

    def _inside(self, frame) -> bool:
        while frame is not None and frame.f_code in self.wrappers:
            frame = frame.f_back
        return frame is None or frame.f_code.co_filename != __file__

    def __call__(self, frame, event, arg):
        key = self.owner.get(frame.f_code)
        if key is not None and not self._inside(frame.f_back):
            self.hits.append(key)

    def __enter__(self):
        sys.settrace(self)

    def __exit__(self, *exc):
        sys.settrace(None)


def _new_modules(add, in_module, v: dict) -> None:
    """The modules added since the first fuzz: the frequency route, the GAF format, tabulated and
    beam modes, strip theory, the planform and the DLM, and the rest of theodorsen and timedomain."""
    import json
    from pathlib import Path

    from aeroworkbook import asymptotic, dlm, gaf, modes, planform, strip, theodorsen, timedomain
    from aeroworkbook.geometry import beam

    NUM, POS, COUNT, KARR, TARR, MODES = v["NUM"], v["POS"], v["COUNT"], v["KARR"], v["TARR"], v["MODES"]
    heave_pitch = v["heave_pitch"]
    FLAG = v["FLAG"]
    k_fit = np.linspace(0.0, 40.0, 161)
    A_fit = theodorsen.airfoil_A(k_fit)
    plate = gaf.GAFTable(k_fit, A_fit, mode_names=("heave", "pitch"))
    MAT2 = ["abc", np.zeros((3, 3)), np.full((2, 2), math.nan), np.eye(2) * (1 + 1j), np.zeros((2, 2, 2))]

    in_module("asymptotic")
    add("fit", "table", [None, "table", 3.0, {"k": 1}], lambda x: asymptotic.fit(x))
    add("fit", "A", ["abc", A_fit[:, :1], A_fit * math.nan, A_fit[:10], None, A_fit.astype(str)],
        lambda x: asymptotic.fit(k_fit, x, n_markov=2) if x is not None else asymptotic.fit(k_fit, x))
    add("fit", "n_markov", COUNT + [100], lambda x: asymptotic.fit(plate, n_markov=x))
    add("fit", "windows", [(1e-300, 3.0), (), ("a",), ("3", "5"), (math.nan,), (-1.0,), None, (3 + 1j, 5.0), 1e300,
                           [[3.0, 5.0]]], lambda x: asymptotic.fit(plate, n_markov=2, windows=x))
    add("fit", "degree_offsets", [1.5, "6", None, (), (0,), (-1,), 10**9, (6, 8.5), True, (math.nan,), 1 + 1j],
        lambda x: asymptotic.fit(plate, n_markov=2, degree_offsets=x))
    add("fit", "max_error", [x for x in NUM if x != math.inf] + [-1.0, 0.0], lambda x: asymptotic.fit(plate, n_markov=2, max_error=x))
    add("fit", "steady", MAT2, lambda x: asymptotic.fit(plate, n_markov=2, steady=x))
    add("fit", "mode_names", ["ab", (1, 2), 5, ("a",)], lambda x: asymptotic.fit(plate, n_markov=2, mode_names=x))
    u = np.linspace(0.0, 1.0, 12)
    add("taylor_at_zero", "n", COUNT, lambda x: asymptotic.taylor_at_zero(u, u**2, x, 4, 1.0))
    add("taylor_at_zero", "degree", COUNT + [50], lambda x: asymptotic.taylor_at_zero(u, u**2, 2, x, 1.0))
    add("taylor_at_zero", "u_max", POS, lambda x: asymptotic.taylor_at_zero(u, u**2, 2, 4, x))
    add("taylor_at_zero", "y", ["abc", u + 1j, u * math.nan, u[:5], None], lambda x: asymptotic.taylor_at_zero(u, x, 2, 4, 1.0))
    add("taylor_at_zero", "u", ["abc", u + 1j, u * math.nan, u[:5], None], lambda x: asymptotic.taylor_at_zero(x, u, 2, 4, 1.0))

    in_module("gaf")
    k3 = np.array([0.0, 0.5, 1.0])
    A3 = theodorsen.airfoil_A(k3)
    add("GAFTable", "k", KARR + [[1.0, 0.5, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 1.0], [], np.array(["a", "b", "c"])],
        lambda x: gaf.GAFTable(x, A3))
    add("GAFTable", "A", ["abc", None, A3[:2], A3 * math.nan, A3[:, :1], np.zeros((3, 0, 0)), np.full((3, 2, 2), "a")],
        lambda x: gaf.GAFTable(k3, x))
    add("GAFTable", "mode_names", ["ab", ("a",), (1, 2), 5, None], lambda x: gaf.GAFTable(k3, A3, mode_names=x))
    add("GAFTable", "reference_length", POS + ["1.0", True, 10**400], lambda x: gaf.GAFTable(k3, A3, reference_length=x))
    add("GAFTable", "provenance", [None, "x", {"a": math.nan}, {"a": object()}, {"a": math.inf}, [1]],
        lambda x: gaf.GAFTable(k3, A3, provenance=x))
    folder = Path(tempfile.mkdtemp(prefix="aw-fuzz-gaf-"))
    good = gaf.GAFTable(k3, A3, mode_names=("heave", "pitch")).to_json()
    text = json.dumps(good)

    def hostile(name, content):
        path = folder / name
        path.write_bytes(content if isinstance(content, bytes) else content.encode())
        return str(path)

    def changed(**fields):
        return json.dumps({**good, **fields})

    files = {
        "reference_length": [hostile("huge.json", text.replace('"reference_length": 1.0', '"reference_length": 1' + "0" * 400)),
                             hostile("digits.json", text.replace('"reference_length": 1.0', '"reference_length": ' + "7" * 5000)),
                             hostile("string.json", changed(reference_length="1.0")),
                             hostile("true.json", changed(reference_length=True))],
        "provenance": [hostile("deep.json", changed(provenance={"x": "@"}).replace('"@"', "[" * 100000 + "]" * 100000)),
                       hostile("nan.json", changed(provenance={"x": "@"}).replace('"@"', "NaN"))],
        "A_real": [hostile("duplicate.json", text[:-1] + ', "A_real": ' + json.dumps(np.zeros((3, 2, 2)).tolist()) + "}"),
                   hostile("strings.json", changed(A_real=[[[str(x) for x in row] for row in mat] for mat in good["A_real"]]))],
        "k": [hostile("kstrings.json", changed(k=["0", "0.5", "1"])), hostile("knan.json", text.replace("0.5,", "NaN,", 1))],
        "mode_names": [hostile("names.json", changed(mode_names="ab")), hostile("names2.json", changed(mode_names=[1, 2]))],
        "schema": [hostile("schema.json", changed(schema=3))],
        "path": [None, 3, "/dev/zero", "/dev/urandom", hostile("binary.json", bytes(range(256))),
                 hostile("notjson.json", "{k: 1"), hostile("list.json", "[1, 2]")],
    }
    for field, paths in files.items():
        add("gaf.read", field, paths, lambda x: gaf.read(x))
    add("gaf.write", "table", [None, "t", good], lambda x: gaf.write(x, folder / "out.json"))
    add("gaf.write", "path", [None, 3, b"out.json"], lambda x: gaf.write(plate, x))
    add("GAFTable.frequencies", "V", POS, lambda x: plate.frequencies(x))

    in_module("modes.tabulated")
    xt, yt = np.array([0.0, 1.0, 0.0, 1.0]), np.array([0.0, 0.0, 1.0, 1.0])
    PTS = ["abc", None, xt + 1j, xt * math.nan, xt[:2], xt.reshape(2, 2), [0.0, "a", 1.0, 2.0], object()]
    add("tabulated", "name", [3, None], lambda x: modes.tabulated(x, xt, yt, xt))
    add("tabulated", "x", PTS, lambda x: modes.tabulated("m", x, yt, xt))
    add("tabulated", "y", PTS, lambda x: modes.tabulated("m", xt, x, xt))
    add("tabulated", "Z", PTS, lambda x: modes.tabulated("m", xt, yt, x))
    add("tabulated", "dZdx", [p for p in PTS if p is not None], lambda x: modes.tabulated("m", xt, yt, xt, dZdx=x))
    add("tabulated", "region", ["flap", (1, 0, 0, 1), (0, 1), 3, (math.nan, 1, 0, 1), ("a", 1, 0, 1)],
        lambda x: modes.tabulated("m", xt, yt, xt, region=x))
    rng = np.random.default_rng(0)
    xb, yb = rng.uniform(-1, 1, 2000), rng.uniform(0, 6, 2000)
    add("tabulated", "x", [xb], lambda x: modes.tabulated("m", x, yb, x * yb, dZdx=yb))          # 2000 points and slopes
    add("tabulated", "x", [np.arange(10.0**5)], lambda x: modes.tabulated("m", x, x, x))
    add("tabulated", "x", [np.zeros(4)], lambda x: modes.tabulated("m", x, np.zeros(4), xt))       # one point, repeated

    in_module("strip")
    wing = planform.TrapezoidalWing()
    small = dict(n_strips=4, n_terms=8, points=16)
    add("StripTheory", "wing", [None, "w", v.get("rect", None) or 3.0], lambda x: strip.StripTheory(x, heave_pitch, **small))
    add("StripTheory", "modes", MODES, lambda x: strip.StripTheory(wing, x, **small))
    for field in ("n_strips", "n_terms", "points"):
        add("StripTheory", field, COUNT, lambda x, field=field: strip.StripTheory(wing, heave_pitch, **{**small, field: x}))
    add("StripTheory", "breaks", ["abc", [math.nan], None, 7.0, [-1.0], [1 + 1j]], lambda x: strip.StripTheory(wing, heave_pitch,
                                                                                                    breaks=x, **small))
    theory = strip.StripTheory(wing, heave_pitch, **small)
    add("StripTheory.A", "k", KARR + [[-1.0]], lambda x: theory.A(x))
    add("StripTheory.table", "k", KARR + [[1.0, 0.5]], lambda x: theory.table(x))
    add("StripTheory.aero_data", "n_markov", COUNT, lambda x: theory.aero_data(x))

    in_module("beam")
    props = dict(semispan=6.0, sweep=0.0, EI=1.0, GJ=1.0, m=1.0, I=1.0)
    add("cantilever_modes", "semispan", POS, lambda x: beam.cantilever_modes(**{**props, "semispan": x}))
    add("cantilever_modes", "sweep", NUM + [90.0], lambda x: beam.cantilever_modes(**{**props, "sweep": x}))
    for field in ("EI", "GJ", "m", "I"):
        add("cantilever_modes", field, POS + [lambda y: math.nan, lambda y: "a", lambda y: 1 / 0, lambda y: [1.0, 2.0]],
            lambda x, field=field: beam.cantilever_modes(**{**props, field: x}))
    add("cantilever_modes", "S", NUM + [10.0], lambda x: beam.cantilever_modes(**props, S=x))
    add("cantilever_modes", "n_elements", COUNT + [2000], lambda x: beam.cantilever_modes(**props, n_elements=x))
    add("cantilever_modes", "n_modes", COUNT + [10**6], lambda x: beam.cantilever_modes(**props, n_modes=x))

    in_module("planform")
    for field in ("root_chord", "semispan"):
        add("TrapezoidalWing", field, POS, lambda x, field=field: planform.TrapezoidalWing(**{field: x}))
    add("TrapezoidalWing", "taper", POS + [2.0], lambda x: planform.TrapezoidalWing(taper=x))
    add("TrapezoidalWing", "sweep", NUM + [80.0], lambda x: planform.TrapezoidalWing(sweep=x))
    add("control_surface", "wing", [None, "w", 3.0], lambda x: planform.control_surface(x))
    add("control_surface", "hinge", NUM + [0.0, 1.5], lambda x: planform.control_surface(wing, hinge=x))
    add("control_surface", "inboard", NUM + [7.0, -1.0], lambda x: planform.control_surface(wing, inboard=x))
    add("control_surface", "outboard", [x for x in NUM if x is not None] + [1.0, 9.0],
        lambda x: planform.control_surface(wing, outboard=x))
    add("control_surface", "name", [3, None], lambda x: planform.control_surface(wing, name=x))
    add("panel_grid", "wing", [None, "w", 3.0], lambda x: planform.panel_grid(x, 2, 2))
    add("panel_grid", "nc", COUNT + [1e5], lambda x: planform.panel_grid(wing, x, 1e5 if x == 1e5 else 2))
    add("panel_grid", "ns", COUNT, lambda x: planform.panel_grid(wing, 2, x))
    add("panel_grid", "hinge", [math.nan, 1.5, "a", 1 + 1j], lambda x: planform.panel_grid(wing, 2, 2, hinge=x))
    add("panel_grid", "span_lines", ["abc", [math.nan], None, 3, [1 + 1j]], lambda x: planform.panel_grid(wing, 2, 2, span_lines=x))

    add("TrapezoidalWing.chord", "y", ["abc", None, 1 + 1j, math.nan, object()], lambda x: wing.chord(x))
    add("TrapezoidalWing.leading_edge", "y", ["abc", None, 1 + 1j, math.inf], lambda x: wing.leading_edge(x))
    add("TrapezoidalWing.chord_fraction", "x", ["abc", None, 1 + 1j, math.nan], lambda x: wing.chord_fraction(x, 1.0))
    add("TrapezoidalWing.contains", "y", ["abc", None, 1 + 1j, math.nan], lambda x: wing.contains(0.0, x))

    in_module("modes")
    pts = [(np.zeros(3), np.ones(3))]
    add("fingerprint", "points", [None, 3, "ab", [(1.0,)], [("a", "b")], [(np.zeros(3) + 1j, np.ones(3))]],
        lambda x: modes.fingerprint(heave_pitch, x))
    add("fingerprint", "modes", MODES, lambda x: modes.fingerprint(x, pts))
    add("mode_values", "points", [None, 3, [(np.nan, 1.0)]], lambda x: modes.mode_values(heave_pitch, x))
    BADXY = ["abc", None, 1 + 1j, math.nan, object(), [1.0, 2.0, 3.0]]
    add("Mode.evaluate", "x", BADXY, lambda x: modes.heave().evaluate(x, [0.0, 1.0]))
    add("deflection", "y", BADXY, lambda x: modes.deflection(heave_pitch, [1.0, 0.0], [0.0, 1.0], x))
    add("generalized_forces", "modes", [None, "abc", [3.0]], lambda x: modes.generalized_forces(x, [1.0], [0.0], [0.0], [1.0]))
    for field in ("delta_cp", "area"):
        add("generalized_forces", field, BADXY, lambda x, field=field: modes.generalized_forces(
            heave_pitch, **{"delta_cp": [1.0, 1.0], "x": [0.0, 0.5], "y": [0.0, 0.0], "area": [1.0, 1.0], field: x}))

    in_module("vlm")
    from aeroworkbook import vlm
    grids = [(10, 10), (20, 10), (10, 20)]
    vals = [np.ones(2), np.ones(2), np.ones(2)]
    add("grid_extrapolation", "grids", [None, 3, [(10, 10)], [(10, 10), (20, 10), (30, 10)], [(1.5, 2), (2, 2), (2, 3)],
                                        [(10, "a"), (20, 10), (10, 20)], ["ab", "cd", "ef"]],
        lambda x: vlm.grid_extrapolation(x, vals))
    add("grid_extrapolation", "values", [None, "abc", 3, [np.ones(2)] * 2, [np.ones(2), np.ones(3), np.ones(2)],
                                         [np.full(2, math.nan)] * 3, [np.array(["a"])] * 3],
        lambda x: vlm.grid_extrapolation(grids, x))
    gfit = vlm.grid_extrapolation(grids, vals)
    add("harmonic", "cache", FLAG, lambda x: vlm.harmonic(vlm.Airfoil(nc=8), heave_pitch, [0.5], cache=x))
    add("aero_data", "cache", FLAG, lambda x: vlm.aero_data(vlm.Airfoil(nc=20), heave_pitch, n_markov=1, cache=x))
    add("derivatives_at_zero", "windows", ["abc", None, 3.0, [math.nan], [-1.0], [1 + 1j]],
        lambda x: vlm.derivatives_at_zero(np.arange(6.0), np.arange(6.0), 2, windows=x))
    add("GridFit.predict", "nc", ["abc", None, 0.0, -1.0, math.nan, 1 + 1j], lambda x: gfit.predict(x, 10))

    # 10**400: an int that no float holds (validation.number must refuse it, not leak OverflowError)
    BIG = [10**400]
    in_module("vlm")
    add("RectangularWing", "chord", BIG, lambda x: vlm.RectangularWing(chord=x))
    add("Airfoil", "chord", BIG, lambda x: vlm.Airfoil(chord=x))
    in_module("planform")
    add("TrapezoidalWing", "root_chord", BIG, lambda x: planform.TrapezoidalWing(root_chord=x))
    add("control_surface", "hinge", BIG, lambda x: planform.control_surface(wing, hinge=x))
    in_module("beam")
    add("cantilever_modes", "semispan", BIG, lambda x: beam.cantilever_modes(**{**props, "semispan": x}))
    in_module("asymptotic")
    add("fit", "max_error", BIG, lambda x: asymptotic.fit(plate, n_markov=2, max_error=x))
    in_module("theodorsen")
    add("airfoil_A", "a", BIG, lambda x: theodorsen.airfoil_A([0.1], x))
    in_module("timedomain")
    add("smooth_pulse", "duration", BIG, lambda x: timedomain.smooth_pulse([0.0], duration=x))

    in_module("dlm")
    dlm_ok = dict(modes=[modes.heave()], k=[0.1], nc=2, ns=2, cache=False)
    add("dlm.table", "wing", [None, "w", 3.0], lambda x: dlm.table(x, **dlm_ok))
    add("dlm.table", "modes", MODES + [[modes.Mode, 3], [modes.heave(), 3]], lambda x: dlm.table(wing, **{**dlm_ok, "modes": x}))
    add("dlm.table", "k", KARR + [[-1.0]], lambda x: dlm.table(wing, **{**dlm_ok, "k": x}))
    add("dlm.table", "nc", COUNT, lambda x: dlm.table(wing, **{**dlm_ok, "nc": x}))
    add("dlm.table", "ns", COUNT, lambda x: dlm.table(wing, **{**dlm_ok, "ns": x}))
    add("dlm.table", "method", ["cubic", None, 3], lambda x: dlm.table(wing, **{**dlm_ok, "method": x}))
    add("dlm.table", "cache", FLAG, lambda x: dlm.table(wing, **{**dlm_ok, "cache": x}))
    add("dlm.data_file", "grid", [None, (1,), "x", 3, (1, "a"), (-1, 2)], lambda x: dlm.data_file(x))
    add("dlm.shipped_tables", "folder", [3, b"x", folder / "missing"], lambda x: dlm.shipped_tables(x))

    in_module("cache")
    from aeroworkbook.producers import cache

    ok = dict(kind="probe", key={"a": 1}, compute=lambda: {"x": np.arange(3.0)}, shapes=None, sources=cache.DLM_SOURCES)
    for field, bad in (("kind", ["../up", 3, None, "A B"]), ("key", [None, "k", 3]),
                       ("compute", [3, lambda: [1.0], lambda: {"x": "text"}, lambda: {"__key__": np.zeros(1)}]),
                       ("shapes", ["x", 3]), ("sources", ["dlm.py", (), ("no_such.py",), None])):
        add("cached", field, bad, lambda x, field=field: cache.cached(**{**ok, field: x}))
    add("source_digest", "sources", ["dlm.py", None, ("no_such.py",), (3,)], lambda x: cache.source_digest(x))

    in_module("theodorsen")
    add("C_laplace", "p", ["abc", None, math.nan, math.inf, object(), [1.0, "a"], -1.0],
        lambda x: theodorsen.C_laplace(x))
    # elementwise functions: a 2-D array is a valid argument, and so is a huge k
    add("wagner", "s", [np.linspace(0.0, 10.0, 10**6)], lambda x: theodorsen.wagner(x))        # 10**6 integrals
    add("jones_C", "k", [x for x in KARR if np.ndim(x) < 2 and x != 1e200] + [-1.0], lambda x: theodorsen.jones_C(x))
    add("jones_wagner", "s", [x for x in TARR if np.ndim(x) < 2] + [-1.0], lambda x: theodorsen.jones_wagner(x))
    add("airfoil_A", "k", KARR + [[-1.0]], lambda x: theodorsen.airfoil_A(x))
    add("airfoil_aero_data", "a", NUM, lambda x: theodorsen.airfoil_aero_data(x, 2))
    add("lift_deficiency_data", "n_markov", COUNT, lambda x: theodorsen.lift_deficiency_data(x))

    in_module("timedomain")
    q2, I2 = np.ones((4, 2)), np.eye(2)
    nm = dict(A2=I2, A1=I2, A0=I2, q=q2, qd=q2, qdd=q2)
    for field in ("A2", "A1", "A0"):
        add("nonmemory_force", field, MAT2 + [None], lambda x, field=field: timedomain.nonmemory_force(**{**nm, field: x}))
    for field in ("q", "qd", "qdd"):
        add("nonmemory_force", field, ["abc", None, q2 + 1j, q2 * math.nan, np.ones((4, 3)), np.ones((3, 2))],
            lambda x, field=field: timedomain.nonmemory_force(**{**nm, field: x}))
    t4 = np.arange(6.0)
    phi = np.zeros((6, 1, 1))
    add("convolve_response", "phi_circ", ["abc", None, phi + 1j, phi * math.nan, np.zeros((6, 2))],
        lambda x: timedomain.convolve_response(x, np.zeros((6, 1)), 0.1))
    add("convolve_response", "q3", ["abc", None, np.zeros((6, 1)) + 1j, np.zeros((5, 1))],
        lambda x: timedomain.convolve_response(phi, x, 0.1))
    add("memory_kernel", "t", TARR + [[0.0, 1.0, 3.0, 4.0, 5.0, 6.0]], lambda x: timedomain.memory_kernel(x, phi))
    add("memory_kernel", "phi_circ", ["abc", None, phi + 1j, phi * math.nan, np.zeros((6, 2)), np.zeros((3, 1, 1))],
        lambda x: timedomain.memory_kernel(t4, x))
    add("memory_kernel", "markov", ["abc", np.zeros((2, 1, 1)) + 1j, np.zeros((2, 2, 2)), np.zeros((0, 1, 1)),
                                    np.full((2, 1, 1), math.nan)], lambda x: timedomain.memory_kernel(t4 + 0.5, phi, x))
    add("memory_force", "Phi", ["abc", None, phi + 1j, phi * math.nan, np.zeros((6, 2))],
        lambda x: timedomain.memory_force(t4, x, np.zeros((6, 1))))
    add("memory_force", "q", ["abc", None, np.zeros((6, 1)) + 1j, np.zeros((6, 2))],
        lambda x: timedomain.memory_force(t4, phi, x))
    add("smooth_pulse", "t", [x for x in TARR if np.ndim(x) < 2], lambda x: timedomain.smooth_pulse(x))
    add("smooth_pulse", "derivative", v["COUNT0"] + [4], lambda x: timedomain.smooth_pulse(t4, x))
    add("smooth_pulse", "duration", POS, lambda x: timedomain.smooth_pulse(t4, duration=x))


class _BadRepr:
    """An answer whose repr (and float) raise: a check must not pass the error on."""

    def __repr__(self):
        raise RuntimeError("repr refused")

    def __float__(self):
        raise RuntimeError("float refused")


def _deep(depth: int):
    out = [1.0]
    for _ in range(depth):
        out = [out]
    return out


def _hostile_answers(answer) -> list:
    """(label, factory) of hostile answers to one exercise; a factory, so that an iterator is fresh."""
    import itertools

    right = np.asarray(answer) if not isinstance(answer, list) or not all(isinstance(a, str) for a in answer) else None
    out = [("10**400", lambda: 10**400), ("-10**400", lambda: -(10**400)), ("[10**400]*3", lambda: [10**400] * 3),
           ("bad repr", _BadRepr), ("[bad repr]*3", lambda: [_BadRepr()] * 3), ("10 MB text", lambda: "1" * 10**7),
           ("itertools.count()", itertools.count), ("10 MB bytes", lambda: b"1" * 10**7), ("bytes", lambda: b"abc"),
           ("nested 5", lambda: _deep(5)), ("nested 10000", lambda: _deep(10000)), ("1+2j", lambda: 1 + 2j),
           ("nan", lambda: math.nan), ("object()", object), ("dict", lambda: {"a": 1}), ("lambda", lambda: lambda: 1),
           ("10**7 zeros", lambda: np.zeros(10**7)), ("generator", lambda: (i for i in range(10**9))),
           ("ragged", lambda: [[1.0, 2.0], [3.0]])]
    if right is not None and right.dtype.kind in "fc":
        out += [("right + 1j", lambda: right + 1j), ("right as text", lambda: [str(x) for x in right.ravel()]),
                ("right as one text", lambda: str(right.tolist()))]
    return out


def _exercises(cases: list) -> None:
    """Every registered check with hostile answers (see the module docstring)."""
    import aeroworkbook as aw

    for ex in aw.exercises.registry():
        name = f"check_{ex.name}"
        check = getattr(aw.exercises, name, ex.check)
        for label, factory in _hostile_answers(_reference_answer(ex)):
            cases.append(("exercises", f"{name}({label})", "answer", None,
                          lambda check=check, factory=factory: check(factory()), _judged, ("exercises", name)))


def _reference_answer(ex):
    """The exercise's reference answer (kept out of the record's view since the student edition)."""
    answer = getattr(ex, "answer", None)
    return answer if answer is not None else ex._answer()


def _judged(feedback):
    """A check's verdict on a hostile answer, as the table counts it: a short "Not yet." is a clear
    refusal (raised here as a ValueError naming the answer), a long one unclear, an accepted one silent."""
    text = str(feedback)
    if feedback:
        return feedback
    raise ValueError(("answer: " if len(text) < 300 else "") + text[:2000])


def _plotting_and_helpers(add, in_module, v: dict) -> None:
    """The figures (aw.plotting) and the helpers of issue 23: the nonmemory part and the asymptotic
    series of aerodata, the memory guard, perturb_rounding, the p-k iteration's A_of_k and the swept
    wing's generalized masses."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from aeroworkbook import plotting, rounding, validation
    from aeroworkbook.cases import swept
    from aeroworkbook.core import aerodata

    NUM, POS, KARR, FLAG = v["NUM"], v["POS"], v["KARR"], v["FLAG"]
    model, table1, section = v["model"], v["table1"], v["section"]
    k = np.array([0.1, 1.0])
    curve = [("model", np.array([1.0 + 1j, 2.0]))]

    def closing(call):
        def run(x):
            try:
                return call(x)
            finally:
                plt.close("all")
        return run

    in_module("plotting")
    add("bode", "k", ["x", None, [0.1, 1 + 1j], [0.1, math.nan], [0.0, 1.0], [[0.1, 1.0]], [0.1]],
        closing(lambda x: plotting.bode(x, curve)))
    add("bode", "curves", ["y", None, 3, [("a",)], [(3, np.ones(2))], [("a", "xy")], [("a", np.ones(3))],
                           [("a", [None, 1.0])]], closing(lambda x: plotting.bode(k, x)))
    add("bode", "reference", ["r", 3, ("a", k), ("a", k, np.ones(3)), ("a", "k", np.ones(2))],
        closing(lambda x: plotting.bode(k, curve, reference=x)))
    add("bode", "db", FLAG, closing(lambda x: plotting.bode(k, curve, db=x)))
    add("bode", "log_amplitude", FLAG, closing(lambda x: plotting.bode(k, curve, log_amplitude=x)))
    add("bode", "axes", ["ax", 3, (1, 2)], closing(lambda x: plotting.bode(k, curve, axes=x)))
    add("bode", "title", [3, object()], closing(lambda x: plotting.bode(k, curve, title=x)))
    add("amplitude", "values", ["abc", None, [[1.0], [2.0, 3.0]], object()], lambda x: plotting.amplitude(x))
    add("amplitude", "db", FLAG, lambda x: plotting.amplitude([1.0], x))
    add("phase", "values", ["abc", None, ["a"], object()], lambda x: plotting.phase(x))
    add("pole_map", "models", ["m", None, 3, [3], [table1]], closing(lambda x: plotting.pole_map(x)))
    add("pole_map", "labels", ["ab", [3], ["a", "b"]], closing(lambda x: plotting.pole_map([model], labels=x)))
    add("pole_map", "spread", ["s", 3], closing(lambda x: plotting.pole_map([model], spread=x)))
    add("pole_map", "ax", ["ax", 3], closing(lambda x: plotting.pole_map([model], ax=x)))
    add("label_pole_axes", "ax", [None, "ax", 3], lambda x: plotting.label_pole_axes(x))
    add("paper_figure", "figure", [None, "fig", 3], closing(lambda x: plotting.paper_figure(x)))

    in_module("helpers")
    I3 = np.eye(3)
    MAT = ["abc", None, np.zeros((2, 2)), np.full((3, 3), math.nan), I3 * (1 + 1j), np.zeros((3, 3, 3))]
    for field in ("A2", "A1", "A0"):
        add("aerodata.nonmemory_response", field, MAT,
            lambda x, field=field: aerodata.nonmemory_response(**{"A2": I3, "A1": I3, "A0": I3, field: x}, k=k))
        add("aerodata.asymptotic_series", field, MAT,
            lambda x, field=field: aerodata.asymptotic_series(**{"A2": I3, "A1": I3, "A0": I3, field: x},
                                                              markov=np.zeros((2, 3, 3)), k=k))
    add("aerodata.nonmemory_response", "k", KARR + [np.ones(10**7)], lambda x: aerodata.nonmemory_response(I3, I3, I3, x))
    add("aerodata.asymptotic_series", "markov", ["abc", None, np.zeros((2, 2, 2)), np.zeros((2, 3, 3)) + 1j,
                                                 np.full((2, 3, 3), math.nan), np.zeros((3, 3))],
        lambda x: aerodata.asymptotic_series(I3, I3, I3, x, k))
    add("check_memory", "n_bytes", [math.nan, math.inf, 10**400, -1.0, "abc", None],
        lambda x: validation.check_memory(x, "n_bytes probe", "use less"))
    add("memory_limit_gib", "AEROWORKBOOK_MEMORY_LIMIT_GIB", ["inf", "nan", "0", "-1", "abc"], _memory_limit)
    seq = np.ones((3, 3))
    add("perturb_rounding", "rng", ["rng", 3, 0.5],
        lambda x: rounding.perturb_rounding(seq, 3, x, 4))
    add("perturb_rounding", "n_samples", ["3", None, 2.5, 0, -1, 10**12],
        lambda x: rounding.perturb_rounding(seq, 3, None, x))
    add("perturb_rounding", "seq", ["abc", None, seq + 1j, seq * math.nan],
        lambda x: rounding.perturb_rounding(x, 3, None, 4))
    add("perturb_rounding", "digits", ["3", None, 0, 2.5, 100], lambda x: rounding.perturb_rounding(seq, x, None, 4))
    add("generalized_masses", "n", [0, -1, 2.5, "200", None, math.nan, True, 20000, 10**400],
        lambda x: swept.generalized_masses(n=x))
    add("generalized_masses", "mode_list", ["abc", 3, [3], [None]], lambda x: swept.generalized_masses(x, n=10))
    A = section.theodorsen
    add("pk_roots", "A_of_k", [None, "A", lambda k: np.zeros((3, 3)), lambda k: np.full((2, 2), math.nan),
                               lambda k: "A", lambda k: None, lambda k: 1 / 0, lambda k: [[1.0, 2.0], [3.0]],
                               lambda k: A(k) + np.nan],
        lambda x: section.pk_roots(1.0, x))
    del NUM, POS


# Records the package builds and the user only reads (models from build_model, roger, era and Table 2, and
# what an analysis returns): their fields are the package's own results.
LATTICE_GRID = (10, 4)     # the smallest chord that gives the fits of 7 derivatives the samples they need
RESULT_RECORDS = ("core.model.AeroModel", "core.model.FiniteStateModel", "core.approximations.RationalApproximation",
                  "core.approximations.ERAModel", "producers.paper.PrintedTriplet", "core.realization.Conditioning", "core.rounding.PoleSpread", "core.rounding.Stability",
                  "geometry.beam.BeamModes", "producers.asymptotic.AsymptoticFit", "producers.vlm.markov.LatticeResult",
                  "dynamics.flutter.FlutterPoint", "dynamics.flutter.NoFlutter", "cases.example.FigureCurves",
                  "ui.state.ExplorerState", "ui.state.Frame", "ui.flutter_state.FlutterState",
                  "producers.vlm.LatticeResult", "exercises.Exercise", "exercises.Feedback",
                  "grading.edition.Graded", "grading.edition.EditionNotebook", "grading.execution.Run",
                  "grading.grader.Report", "grading.grader.StudentResult", "grading.marking.Mark",
                  "grading.submissions.Submission")


def _hostile_values(valid, default) -> list:
    """Bad values for a parameter whose valid value is `valid` (its default `default`): chosen by the
    valid value's kind, never the default itself (None is left out where None is the default)."""
    if isinstance(valid, bool):
        out = ["yes", 2, 0.5]
    elif isinstance(valid, int):
        out = ["3", 2.5, True, math.nan, 10**12, -(10**12)]
    elif isinstance(valid, float):
        out = ["abc", 1 + 1j, math.nan, math.inf, -math.inf, object()]
    elif isinstance(valid, complex):
        out = ["abc", complex(math.nan, 0.0), object(), [1j, 2j]]
    elif isinstance(valid, str):
        out = [3, b"text", object()]
    elif isinstance(valid, np.ndarray) and valid.dtype.kind in "fc" and valid.size:
        nan = valid.astype(complex if valid.dtype.kind == "c" else float)
        nan.flat[0] = math.nan
        out = ["abc", nan, valid[..., None], object()]
        if valid.dtype.kind == "f":
            out.append(valid + 1j)
    elif isinstance(valid, tuple) and valid and all(isinstance(x, int) for x in valid):
        out = ["x", 3, (0,) * len(valid), ("a",) * len(valid), (2.5,) * len(valid)]
    elif callable(valid):
        out = [3, "f"]
    else:
        out = ["x", 3.0, object()]
    return out + ([None] if default is not None and valid is not None else [])


def _every_public(add, in_module, calls) -> None:
    """One valid call per public callable the hand-written cases above do not reach, and every argument
    of it, in turn, given the bad values of its kind (`_hostile_values`), the others left valid."""
    import inspect

    for module, function, args, kwargs, params, bad, run in calls:
        in_module(module)
        signature = inspect.signature(function)
        try:                                    # the valid call must answer, or its bad calls prove nothing
            bound = signature.bind(*args, **kwargs).arguments
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                if run:
                    function(*args, **kwargs)
        except Exception as exc:  # noqa: BLE001
            print(f"the valid call of {module}.{function.__name__} fails ({type(exc).__name__}: {str(exc)[:200]}): "
                  "its cases are left out")
            continue
        label = getattr(function, "__qualname__", getattr(function, "__name__", repr(function)))
        for name, valid in bound.items():
            parameter = signature.parameters[name]
            if parameter.kind in (parameter.VAR_POSITIONAL, parameter.VAR_KEYWORD) or (params and name not in params):
                continue
            default = None if parameter.default is parameter.empty else parameter.default

            def call(x, name=name, function=function, signature=signature, bound=bound):
                arguments = dict(bound)
                arguments[name] = x
                positional = [arguments.pop(p) for p in list(arguments)
                              if signature.parameters[p].kind is signature.parameters[p].POSITIONAL_ONLY]
                return function(*positional, **arguments)

            add(label, name, bad[name] if name in bad else _hostile_values(valid, default), call)


def _call(module, function, *args, _params=(), _bad=None, _run=True, **kwargs):
    """One valid call; _params: the only parameters to fuzz; _bad: {parameter: bad values} for those whose
    bad values are not those of their kind (a validator's contract); _run=False: the valid call is not run
    first (it computes for minutes: reproduce), and only parameters checked before any work are fuzzed."""
    return (module, function, args, kwargs, _params, _bad or {}, _run)


def _generic_calls(v: dict) -> list:
    """The valid call of each public callable that the hand-written cases do not reach."""
    import dataclasses

    from matplotlib.figure import Figure

    import aeroworkbook as aw
    from aeroworkbook.cases import example, rows, section, structure, swept
    from aeroworkbook.core import aerodata, model, realization, rounding, validation
    from aeroworkbook.geometry import modes, planform
    from aeroworkbook.producers import storage, strip
    from aeroworkbook.report import reproduce
    from aeroworkbook.ui import canvas, figures, flutter_state, sources, state

    table1, mdl = v["table1"], v["model"]
    seq = realization.markov_sequence(table1, 2)
    k = np.array([0.1, 1.0])
    result = aw.vlm.lattice_result(aw.vlm.Airfoil(nc=20), [modes.heave()], n_markov=1)
    axes = Figure().subplots(1, 3)
    section_system = flutter_state.flutter_system("section")
    foil = aw.vlm.Airfoil(nc=6)
    heave = [modes.heave()]
    poles = mdl.poles()
    I3 = np.eye(3)
    tmp = tempfile.mkdtemp(prefix="aw-fuzz-out-")
    trap = planform.TrapezoidalWing()
    small_rows = ((10, 4), (20, 4), (10, 8))
    k3 = np.array([0.05, 0.5, 2.0])                  # one k in each of the paper's bands
    error_rows = example.error_table({"p1": mdl}, table1, k3, np.ones((3, 3, 3), complex))
    c = {"k": k, "paper": np.ones((2, 3, 3), complex), "lattice": np.ones((2, 3, 3), complex),
         "lattice_extrapolated": np.ones((2, 3, 3), complex), "dlm": np.ones((2, 3, 3), complex)}
    out = [
        _call("core.aerodata", aerodata.Uncertainty, (1e-3, 1e-3)),
        _call("core.aerodata", aerodata.check_data, table1, _params=("data",)),
        _call("core.aerodata", aerodata.reduced_frequencies, k),
        _call("core.aerodata", aerodata.uncertainty_from_keywords, table1.markov, table1.minus_int_phi, precision=1e-3),
        _call("core.model", model.check_model, mdl, _params=("model", "m")),
        _call("core.realization", realization.balance, seq),
        _call("core.realization", realization.hankel_singular_values, seq, 2),
        _call("core.realization", realization.mark_reported, table1),
        _call("core.realization", realization.markov_sequence, table1, 2),
        _call("core.realization", realization.match_poles, poles, poles),
        _call("core.realization", realization.order_poles, poles),
        _call("core.realization", realization.pole_order, poles),
        _call("core.realization", realization.sequence_error, table1, 2),
        _call("core.realization", realization.sequence_precision, table1, 2),
        _call("core.realization", realization.static_condition, mdl.F, mdl.G, mdl.H),
        _call("core.realization", realization.transition_matrix, seq, 2),
        _call("core.rounding", rounding.corners, table1, n_samples=4),
        _call("core.rounding", rounding.determined, 1.234, 0.01),
        _call("core.rounding", rounding.determined_complex, 1.0 + 2.0j, 0.01),
        _call("core.rounding", rounding.over_box, table1, lambda d: d.A0[0, 0], n_samples=4),
        _call("core.rounding", rounding.pole_cloud, table1, 1, n_samples=8),
        _call("core.rounding", rounding.printed_digits, 1e-3),
        _call("core.rounding", rounding.span, np.array([1.0, 2.0])),
        _call("core.rounding", rounding.stability, table1, 1),
        _call("core.validation", validation.check_work, 1e3, "flops probe", "less", _params=("flops",)),
        _call("core.validation", validation.flag, "value", True, _params=("value",)),
        _call("core.validation", validation.integer, "value", 3, _params=("value",), _bad={"value": ["3", 2.5, True, math.nan, None, object()]}),
        _call("core.validation", validation.items_with, "value", [mdl], "poles", "models", _params=("value",)),
        _call("core.validation", validation.matrix, "value", I3, (3, 3), _params=("value",)),
        _call("core.validation", validation.mode_names, ("a", "b"), 2, _params=("value",)),
        _call("core.validation", validation.number, "value", 1.5, _params=("value",)),
        _call("core.validation", validation.number_array, "value", k, _params=("value",), _bad={"value": ["abc", None, object(), [[1.0], [1.0, 2.0]]]}),
        _call("core.validation", validation.numeric_array, "value", k, _params=("value",), _bad={"value": ["abc", None, object(), [[1.0], [1.0, 2.0]], [math.nan], [1j, math.inf]]}),
        _call("core.validation", validation.positive, "value", 1.5, _params=("value",)),
        _call("core.validation", validation.real_array, "value", k, _params=("value",), _bad={"value": ["abc", None, object(), [[1.0], [1.0, 2.0]], [math.nan], [1j, 1.0]]}),
        _call("core.validation", validation.real_vector, "value", k, _params=("value",)),
        _call("core.validation", validation.square, "value", I3, _params=("value",)),
        _call("core.validation", validation.frozen, k, _bad={"a": ["abc", None, [1.0], object()]}),
        _call("core.validation", validation.read_only_copy, k, _bad={"value": [[[1.0], [1.0, 2.0]]]}),
        _call("core.validation", validation.show, "text", limit=10, _params=("limit",)),
        _call("geometry.modes", modes.check_modes, heave),
        _call("geometry.modes", modes.downwash, heave, [1.0], [0.0], np.array([0.0, 0.5]), np.array([0.0, 0.0])),
        _call("geometry.planform", planform.ControlSurface, "flap", lambda x, y: x, lambda x, y: x),
        _call("producers.storage", storage.atomic_write, os.path.join(tmp, "a.txt"), lambda path: path.write_bytes(b"x")),
        _call("producers.storage", storage.stage, os.path.join(tmp, "b.txt"), lambda path: path.write_bytes(b"x")),
        _call("producers.storage", storage.commit, []),
        _call("producers.storage", storage.remove, os.path.join(tmp, "none.part")),
        _call("producers.strip", strip.strip_theory, trap, heave),
        _call("producers.vlm", aw.vlm.lattice_result, aw.vlm.Airfoil(nc=20), heave, n_markov=1),
        _call("producers.vlm", aw.vlm.steady_pressure, foil, heave),
        _call("dynamics.aeroelastic", aw.aeroelastic.state_matrix, mdl, [1.0, 1.0, 1.0], [0.1, 0.2, 0.3]),
        _call("cases.example", example.airspeed, 2.0),
        _call("cases.example", example.FigureSpec, 2, (0, 0), True, True, "caption"),
        _call("cases.example", example.data, LATTICE_GRID, 2),
        _call("cases.example", example.lattice, LATTICE_GRID, 2),
        _call("cases.example", example.reference, k, LATTICE_GRID),
        _call("cases.example", example.models, table1),
        _call("cases.example", example.error_table, {"p1": mdl}, table1, k3, np.ones((3, 3, 3), complex)),
        _call("cases.example", example.error_table_text, error_rows),
        _call("cases.example", example.worst_error, error_rows, "p1", example.BANDS[0][0]),
        _call("cases.example", example.figure_curves, 2, {"p1": mdl}, table1, k, k, np.ones((2, 3, 3), complex)),
        _call("cases.example", example.table1_text, table1),
        _call("cases.example", example.table2_rows, table1),
        _call("cases.example", example.table2_text, example.table2_rows()),
        _call("cases.rows", rows.paper_response, k),
        _call("cases.rows", rows.lattice_response, k, LATTICE_GRID),
        _call("cases.rows", rows.lattice_extrapolated, k, small_rows),
        _call("cases.rows", rows.comparison, LATTICE_GRID, {"k": k, "extrapolated": np.ones((2, 3, 3), complex),
                                                      "errors": np.zeros((2, 3, 3))}),
        _call("cases.rows", rows.comparison_text, c),
        _call("cases.rows", rows.row_ratios, np.ones((2, 3, 3)), np.ones((2, 3, 3))),
        _call("cases.rows", rows.steady_rows, LATTICE_GRID),
        _call("cases.section", section.data, 2),
        _call("cases.section", section.dimensional_airspeed, 2.0, 0.1, 10.0),
        _call("cases.section", section.model, 1),
        _call("cases.section", section.reference, k),
        _call("cases.structure", structure.Structure, 1.225, 0.1, 5.4, (10.0, 40.0, 64.0)),
        _call("cases.swept", swept.airspeed, 2.0),
        _call("cases.swept", swept.beam, 2),
        _call("cases.swept", swept.data, 2),
        _call("cases.swept", swept.data_file, swept.GRID),
        _call("cases.swept", swept.dlm_table, swept.GRID),
        _call("cases.swept", swept.frequency_route, 100.0, 2),
        _call("cases.swept", swept.mass_per_area, np.array([0.0]), np.array([1.0])),
        _call("cases.swept", swept.modes_signature, swept.GRID, points=8),
        _call("cases.swept", swept.strip_table, 100.0),
        _call("ui.sources", sources.check_source, sources.DEFAULT_SOURCE),
        _call("ui.sources", sources.source_data, sources.DEFAULT_SOURCE),
        _call("ui.sources", sources.source_reference, sources.DEFAULT_SOURCE),
        _call("ui.sources", sources.Reference, "ref", k, np.ones((2, 3, 3), complex)),
        _call("ui.sources", sources.DataSource, "probe", "a probe", lambda: table1, lambda: None),
        _call("ui.sources", sources.register, sources.SOURCES[sources.DEFAULT_SOURCE]),
        _call("ui.state", state.corner_responses, table1, 1, False, mdl, k),
        _call("ui.state", state.determine_stability, sources.DEFAULT_SOURCE, 1, False),
        _call("ui.state", state.explorer_frame, sources.DEFAULT_SOURCE, (0, 0),       # (0, 0) is an element
              _bad={"element": ["x", 3, ("a", "a"), (2.5, 2.5), (3, 0), (0, -1), (0, 0, 0)]}),
        _call("ui.state", state.explorer_model, table1, 1, False),
        _call("ui.state", state.order_available, table1, 1, False,     # False is its answer for p = 10**12
              _bad={"p": ["3", 2.5, True, math.nan, -(10**12), None]}),
        _call("report.reproduce", reproduce.check_out_dir, tmp),
        _call("report.reproduce", reproduce.write_table1, tmp, table1),
        _call("report.reproduce", reproduce.reproduce, tmp, "png", _params=("out", "fmt"), _run=False),
        _call("report.reproduce", reproduce.write_figures, tmp, result, "png", _params=("result", "fmt"), _run=False),
        _call("ui.canvas", canvas.accessibility_html, {"figure": "a figure"}),
        _call("ui.canvas", canvas.live_figure, 400, 300),
        _call("ui.canvas", canvas.live_panels, ("left", "right")),
        _call("ui.canvas", canvas.Blitter, Figure(), lambda: None),
        _call("ui.canvas", canvas.still_html, canvas.live_figure(420, 390)),
        _call("ui.canvas", canvas.live_row, [canvas.Blitter(canvas.live_figure(420, 390), lambda fig: None)],
              canvas.live_panels()[1]),
        _call("ui.figures", figures.ExplorerFigure, axes[0], axes[1:]),
        _call("ui.figures", figures.FlutterFigure, *axes),
        _call("ui.figures", figures.draw_state, aw.widgets.explorer_state(source="printed Table 1")),
        _call("ui.figures", figures.draw_flutter_state, flutter_state.flutter_state("section", 2.0, n_speeds=8)),
        _call("ui.flutter_state", flutter_state.FlutterSystem, **{f.name: getattr(section_system, f.name)
                                                                  for f in dataclasses.fields(section_system)}),
        _call("ui.widgets", aw.widgets.explorer, "printed Table 1"),
        _call("ui.widgets", aw.widgets.flutter_explorer, "section", 2.0),
        _call("cases.example", example.check_grid, (4, 4)),
        _call("geometry.planform", planform.stations, [0.0, 1.0, 6.0], 8),
        _call("producers.vlm", aw.vlm.TrapezoidalLattice, trap, 4, 4),
        _call("ui.widgets", aw.widgets.folded, "the output"),
        _call("report.reproduce", reproduce.output_names, "png"),
        _call("report.reproduce", reproduce.write_table2, tmp, table1, _params=("out", "data")),
        _call("ui.flutter_state", flutter_state.flutter_state, "section", 2.0, n_speeds=8),
        _call("ui.flutter_state", flutter_state.flutter_structure, "section"),
        _call("ui.flutter_state", flutter_state.flutter_system, "section"),
        _call("ui.widgets", aw.widgets.slider, "p", 0, 3, 1),
        _call("exercises", aw.exercises.find, "p1_poles"),
        # m is the size of the caller's own matrix (never a user's input): element is the argument to try
        _call("ui.state", state.check_element, (0, 1), 3, _params=("element",),
              _bad={"element": ["x", 3, None, (0,), ("a", "a"), (2.5, 2.5), (5, 0), (0, -1)]}),
    ]
    return out + _grading_calls(tmp)


def _grading_calls(tmp: str) -> list:
    """The grading package's calls on the cheapest valid input: a made-up one-cell notebook (one kernel, for
    run_notebook), a class of one student whose notebook is not the edition's (grade runs no kernel), and a
    report put together from the real edition's first exercise (no kernel)."""
    import io

    import nbformat
    from nbclient import NotebookClient

    from aeroworkbook import grading
    from aeroworkbook.grading import edition, execution, gradebook, grader, marking, submissions

    folder = os.path.join(tmp, "grading")
    subs, out, work = (os.path.join(folder, name) for name in ("submissions", "out", "work"))
    os.makedirs(os.path.join(subs, "ann"))
    tiny = os.path.join(folder, "tiny.ipynb")
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("my_x = 1")]), tiny)
    nbformat.write(nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("my_x = 1")]),
                   os.path.join(subs, "ann", "zz.ipynb"))
    text = os.path.join(folder, "notes.ipynb")
    with open(text, "w") as handle:
        handle.write("not a notebook")
    key = edition.read_edition()
    graded = next(g for nb in key.notebooks for g in nb.exercises)
    cells = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("my_x = 1")]).cells
    cells = [dict(c) for c in cells]
    result = grader.StudentResult("ann", marks=[marking.mark(graded, {graded.variable: None})])
    report = grader.Report(key.notebooks[:1], (graded,), [result], [])
    # a forged read-out line: decode answers what the read-out never writes with an error naming `item`
    forged = [{"t": "list", "v": 3}, {"t": "int"}, {"t": "complex", "re": "a", "im": 0.0},
              {"t": "array", "kind": "f", "shape": "x", "re": []}, {"t": "array", "kind": "q", "shape": [1], "re": [1.0]},
              "x", 3.0, object()]
    return [
        _call("grading.execution", execution.Limits, 60.0, 0.5,
              _bad={"seconds": ["abc", 1 + 1j, math.nan, math.inf, 0.0, -1.0, None],
                    "memory_gib": ["abc", 1 + 1j, math.nan, math.inf, -1.0, None]}),
        _call("grading.execution", execution.decode, {"t": "float", "v": 1.5}, _bad={"item": forged}),
        # a count of items no check reads: any size is what it means, so 10**12 is valid here
        _call("grading.execution", execution.TooMany, 5, _bad={"n": ["3", 2.5, True, math.nan, -(10**12), None]}),
        _call("grading.execution", execution.Unreadable, "function"),
        _call("grading.execution", execution.stop_kernel, NotebookClient(nbformat.v4.new_notebook())),
        _call("grading.execution", execution.run_notebook, tiny, ["my_x"], folder,
              execution.Limits(seconds=60, memory_gib=0), set(),
              _bad={"path": [3, b"text", object(), None, os.path.join(folder, "none.ipynb"), text],
                    "names": ["my_x", 3.0, object(), None, ["1x"], [3]], "cwd": [3, None, tiny]}),
        _call("grading.edition", edition.read_edition, str(edition.KEY)),
        _call("grading.edition", key.select, ["03"]),
        _call("grading.marking", marking.points_of, graded.exercise),
        _call("grading.marking", marking.mark, graded, {graded.variable: None}, True),
        _call("grading.marking", marking.attempts, cells),
        _call("grading.submissions", submissions.student_roots, subs),
        _call("grading.submissions", submissions.identify, cells, "zz.ipynb", key),
        _call("grading.submissions", submissions.collect, subs, key, work, key.notebooks),
        _call("grading.gradebook", gradebook.gradebook_rows, report),
        _call("grading.gradebook", gradebook.summary_rows, report),
        _call("grading.gradebook", gradebook.feedback_text, report, result),
        _call("grading.gradebook", gradebook.write_all, report, out),
        _call("grading.grader", grading.grade, subs, os.path.join(folder, "graded"), None, 1,
              execution.Limits(seconds=60, memory_gib=1), str(edition.KEY), io.StringIO()),
    ]


def _memory_limit(value: str):
    from aeroworkbook import validation

    old = os.environ.get("AEROWORKBOOK_MEMORY_LIMIT_GIB")
    os.environ["AEROWORKBOOK_MEMORY_LIMIT_GIB"] = value
    try:
        return validation.check_memory(1.0, "one byte", "none")
    finally:
        if old is None:
            del os.environ["AEROWORKBOOK_MEMORY_LIMIT_GIB"]
        else:
            os.environ["AEROWORKBOOK_MEMORY_LIMIT_GIB"] = old


def _poison(paper):
    try:
        paper.table2()["2a"].lam[0] = 99
    except (ValueError, TypeError):
        pass
    if paper.table2()["2a"].lam[0] == 99:
        return "poisoned"
    raise ValueError("lam: the printed table is read-only or a fresh copy (nothing to report)")


def _has_nan(out) -> bool:
    try:
        if isinstance(out, dict):
            return any(_has_nan(v) for v in out.values())
        if isinstance(out, (tuple, list)):
            return any(_has_nan(v) for v in out)
        a = np.asarray(out)
        return a.dtype.kind in "fc" and not np.all(np.isfinite(a))
    except Exception:
        return False


def _show(v) -> str:
    if isinstance(v, np.ndarray):
        return f"array{v.shape}"
    if callable(v) and getattr(v, "__name__", "") == "<lambda>":
        return "lambda"
    text = repr(v)
    return text if len(text) < 30 else text[:27] + "..."


if __name__ == "__main__":
    # python benchmarks/fuzz_api.py [-v] [module ...]: the modules of the table, all by default
    sys.exit(0 if main(verbose="-v" in sys.argv, only=[a for a in sys.argv[1:] if a != "-v"]) else 1)
