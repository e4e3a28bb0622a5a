"""Hostile-but-fair fuzzing of the public API: bad arguments, one at a time, and what comes back.

    python benchmarks/fuzz_api.py            # the table; -v lists every call that is not a clear error

Each call gets one bad argument (a wrong type, a string, complex where real is meant, NaN, inf, a
negative, zero or huge size, a wrong shape) with every other argument valid.  An outcome is
  clear     ValueError or TypeError whose message names the parameter (or the bad value) and is short;
  unclear   ValueError or TypeError that names neither (counted as leaked in the table);
  leaked    any other exception (AttributeError, IndexError, LinAlgError, ZeroDivisionError, ...);
  silent    the call returned: a NaN/inf result or an invalid input accepted;
  memory    MemoryError (a size guard is missing);
  hang      no answer within the time limit.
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


def main(verbose: bool = False) -> dict:
    os.environ.setdefault("AEROWORKBOOK_CACHE", tempfile.mkdtemp(prefix="aw-fuzz-"))
    resource.setrlimit(resource.RLIMIT_AS, (4 * 2**30, 4 * 2**30))
    import aeroworkbook as aw
    from aeroworkbook import approximations as ap
    from aeroworkbook import example as rep
    from aeroworkbook import flutter, modes, paper, realization, rounding, theodorsen, timedomain, vlm

    warnings.simplefilter("error", np.exceptions.ComplexWarning)   # a dropped imaginary part is not silent
    table1 = paper.table1()
    model = aw.build_model(table1, 1)
    foil = vlm.Airfoil(nc=8)
    wing = vlm.RectangularWing(nc=4, ns=4)
    heave_pitch = [modes.heave(), modes.pitch()]
    k_ok = np.array([0.1, 1.0])
    t_ok = np.linspace(0.0, 1.0, 11)
    q_ok = np.zeros((11, 3))
    section = flutter.TypicalSection(a=-0.2, e=-0.1, mu=20.0, r2=0.24, sigma=0.4)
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

    def add(label, param, values, call):
        for v in values:
            cases.append((f"{label}({param}={_show(v)})", param, v, lambda v=v: call(v)))

    # model building and the model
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
    add("theodorsen.C", "k", [v for v in KARR[:-1] if not isinstance(v, list) or np.ndim(v) == 1] + [1e300 * 1j, -1.0], lambda v: theodorsen.C(v))
    add("wagner", "s", TARR + [-1.0], lambda v: theodorsen.wagner(v))
    add("series_coefficients", "n", COUNT + [200], lambda v: theodorsen.series_coefficients(v))
    add("airfoil_A", "a", NUM, lambda v: theodorsen.airfoil_A(k_ok, v))
    add("airfoil_aero_data", "n_markov", COUNT, lambda v: theodorsen.airfoil_aero_data(0.0, v))
    # flutter
    for field in ("a", "e", "mu", "r2", "sigma"):
        kw = dict(a=-0.2, e=-0.1, mu=20.0, r2=0.24, sigma=0.4)
        add("TypicalSection", field, NUM if field in ("a", "e") else POS,
            lambda v, field=field, kw=kw: flutter.TypicalSection(**{**kw, field: v}))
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
    add("roger", "lags", ["abc", [], [-0.2], [math.nan], [1 + 1j], None], lambda v: ap.roger(k_grid, A_grid, v))
    add("roger", "k", KARR, lambda v: ap.roger(v, A_grid, [0.2]))
    add("minimum_state", "iterations", COUNT, lambda v: ap.minimum_state(k_grid, A_grid, [0.2, 0.5], iterations=v))
    rec = vlm.lattice_result(vlm.Airfoil(nc=20), heave_pitch, n_markov=2)
    add("era", "order", COUNT + [100], lambda v: ap.era(rec.t, rec.phi, v, rec.data))
    add("era", "data", DATA, lambda v: ap.era(rec.t, rec.phi, 2, v))
    add("era", "phi", ["abc", rec.phi + 1j, rec.phi * math.nan, rec.phi[:, :1], None],
        lambda v: ap.era(rec.t, v, 2, rec.data))
    # rounding, time domain, reproduce
    add("pole_spread", "n_samples", COUNT, lambda v: rounding.pole_spread(table1, 1, n_samples=v))
    add("pole_spread", "digits", [v for v in COUNT if v is not None], lambda v: rounding.pole_spread(table1, 1, digits=v, n_samples=4))
    add("half_unit", "digits", COUNT, lambda v: rounding.half_unit([1.0], v))
    add("convolve_response", "dt", POS, lambda v: timedomain.convolve_response(np.zeros((5, 1, 1)), np.zeros((5, 1)), v))
    add("memory_force", "t", TARR + [[0.0, 1.0, 3.0]], lambda v: timedomain.memory_force(v, np.zeros((2, 1, 1)),
                                                                                       np.zeros((2, 1))))
    add("table1_rows", "ours", [None, table1.replace(markov=table1.markov[:3])], lambda v: rep.table1_rows(v))
    add("band_errors", "k", KARR, lambda v: rep.band_errors(np.ones(2), np.ones(2), v))
    add("format_complex", "digits", COUNT, lambda v: rep.format_complex(1.0, 2.0, v))
    add("example.wing", "grid", [None, (0, 3), ("a", 3), 3], lambda v: rep.wing(v))
    add("explorer_state", "p", COUNT0[:-1], lambda v: aw.widgets.explorer_state(p=v))
    add("explorer_state", "source", ["nope", None, 3], lambda v: aw.widgets.explorer_state(source=v))
    add("explorer_state", "static", FLAG, lambda v: aw.widgets.explorer_state(static=v))
    add("explorer_state", "element", [(5, 0), ("a", 0), None, (0,)], lambda v: aw.widgets.explorer_state(element=v))
    # a mutable table must not poison later calls
    cases.append(("table2 poisoned", "lam", None, lambda: _poison(paper)))

    counts = dict(calls=0, clear=0, unclear=0, leaked=0, silent=0, memory=0, hang=0)
    report = []

    def alarm(*_):
        raise TimeoutError

    signal.signal(signal.SIGALRM, alarm)
    for label, param, value, thunk in cases:
        counts["calls"] += 1
        t0 = time.perf_counter()
        signal.alarm(LIMIT_S)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error", np.exceptions.ComplexWarning)
                out = thunk()
            signal.alarm(0)
            kind = "silent"
            detail = "returned " + ("NaN/inf" if _has_nan(out) else "a result")
        except TimeoutError:
            kind, detail = "hang", f"> {LIMIT_S} s"
        except MemoryError:
            signal.alarm(0)
            kind, detail = "memory", "MemoryError"
        except (ValueError, TypeError) as exc:
            signal.alarm(0)
            msg = str(exc)
            named = param.lower() in msg.lower() or _show(value) in msg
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
        counts[kind] += 1
        elapsed = time.perf_counter() - t0
        if kind != "clear":
            report.append(f"{kind:8s} {label}: {detail}")
        if elapsed > 5 and verbose:
            report.append(f"slow     {label}: {elapsed:.1f} s")
    if verbose:
        print("\n".join(report))
    print("| calls tried | clear errors | leaked exceptions (of them unclear) | silent results | MemoryError | hangs |")
    print("|---|---|---|---|---|---|")
    print(f"| {counts['calls']} | {counts['clear']} | {counts['leaked'] + counts['unclear']} ({counts['unclear']}) "
          f"| {counts['silent']} | {counts['memory']} | {counts['hang']} |")
    return counts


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
    sys.exit(0 if main(verbose="-v" in sys.argv) else 1)
