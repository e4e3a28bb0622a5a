"""Self-checks for the notebooks' exercises.

Each check takes the student's answer, prints feedback that says what is right or which
common slip the answer looks like, and returns True or False.  The expected values are
computed by the package, never typed in.
"""

from __future__ import annotations

import numpy as np

from . import paper
from .model import build_model
from .realization import required_markov

__all__ = ["Feedback", "check_markov_count", "check_p1_poles", "check_static_gain", "check_generalized_mass",
           "check_bending_steady_column", "check_added_mass_2d", "check_derivative_order",
           "check_series_order", "check_memory_limit", "check_steady_force", "check_stable_models",
           "check_wake_rows", "check_lift_slope_2d", "check_best_low_k_model", "check_smallest_stable_static",
           "check_theodorsen_markov", "check_theodorsen_p1_static_pole", "check_typical_section_nu",
           "check_flutter_reduced_frequency", "check_choice_counts", "check_time_domain_models"]


class Feedback:
    """The result of a self-check: truthy if right; prints as its message."""

    def __init__(self, ok: bool, message: str):
        self.ok = bool(ok)
        self.message = ("Correct. " if ok else "Not yet. ") + message

    def __bool__(self) -> bool:
        return self.ok

    def __repr__(self) -> str:
        return self.message


def _missing(answer) -> Feedback | None:
    if answer is None:
        return Feedback(False, "replace None with your answer and run the cell again.")
    return None


def _matrix_feedback(answer, expected, right: str, slips, hint: str, rtol: float = 1e-6) -> Feedback:
    """Feedback for a matrix answer: right, one of the known slips [(matrix, message)], or the hint."""
    if (missing := _missing(answer)) is not None:
        return missing
    try:
        ans = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        return Feedback(False, f"give a matrix of numbers; got {answer!r}")
    if ans.shape != np.shape(expected):
        return Feedback(False, f"give a {' x '.join(map(str, np.shape(expected)))} matrix; got shape {ans.shape}")
    if _close(ans, expected, rtol):
        return Feedback(True, right)
    for matrix, message in slips:
        if _close(ans, matrix, rtol):
            return Feedback(False, message)
    return Feedback(False, hint)


def _number_feedback(answer, expected: float, right: str, slips, hint: str, tol: float = 0.0,
                     integer: bool = False) -> Feedback:
    """Feedback for a number: right within tol, one of the known slips [(value, message)], or the hint."""
    if (missing := _missing(answer)) is not None:
        return missing
    try:
        value = int(answer) if integer else float(np.real(answer))
    except (TypeError, ValueError):
        return Feedback(False, f"give a {'whole ' if integer else ''}number; got {answer!r}")
    if abs(value - expected) <= tol:
        return Feedback(True, right)
    for slip, message in slips:
        if abs(value - slip) <= tol:
            return Feedback(False, message)
    return Feedback(False, hint)


def _close(a, b, rtol=1e-3) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and np.allclose(a, b, rtol=rtol, atol=rtol * np.abs(b).max())


def _as_poles(answer):
    try:
        return np.sort_complex(np.asarray(answer, dtype=complex).ravel())
    except (TypeError, ValueError):
        return None


def check_markov_count(p: int, static: bool, answer) -> Feedback:
    """How many Markov parameters Phi^(n)(0+) does a model of degree p need (Eqs. 17, 28-29)?"""
    if (missing := _missing(answer)) is not None:
        return missing
    need = required_markov(p, static)
    try:
        value = int(answer)
    except (TypeError, ValueError):
        return Feedback(False, f"give a whole number; got {answer!r}")
    if value == need:
        why = (f"Eq. (17) matches Phi(0) .. Phi^({2 * p - 1})(0+), and the static condition (28) takes the place "
               f"of the last one (29): {need} Markov parameters plus -int Phi dt." if static else
               f"Eq. (17) matches Phi(0) .. Phi^({2 * p - 1})(0+): 2p = {need}.")
        return Feedback(True, why)
    if static and value == 2 * p:
        return Feedback(False, "that is the count without the static condition; Eq. (29) drops one condition "
                               "to make room for Eq. (28).")
    if value == need - 1:
        return Feedback(False, "count the blocks of S0 and S1 in Eq. (18): S1 reaches one block further than S0.")
    return Feedback(False, f"S0 and S1 of Eq. (18) are p x p blocks; list the blocks they contain for p = {p}.")


def check_p1_poles(answer, data=None) -> Feedback:
    """The poles of the third-order model (p = 1) from Table 1: eigenvalues of F = Phi(0)^-1 Phi'(0+)."""
    if (missing := _missing(answer)) is not None:
        return missing
    data = paper.table1() if data is None else data
    expected = np.sort_complex(build_model(data, 1).poles())
    got = _as_poles(answer)
    if got is None:
        return Feedback(False, f"give the poles as a list or array of numbers; got {answer!r}")
    if got.size == expected.size and _close(got, expected):
        return Feedback(True, f"the poles are {np.array2string(expected, precision=4)}; "
                              "a complex pair and a fast real pole, all stable (Table 2a).")
    phi0, phi1 = data.markov[0], data.markov[1]
    slips = {
        "the eigenvalues of Phi'(0+) alone: F = S0^-1 S1 needs S0 = Phi(0) too": np.linalg.eigvals(phi1),
        "the eigenvalues of Phi'(0+)^-1 Phi(0), which is F^-1 (the poles' reciprocals)":
            np.linalg.eigvals(np.linalg.solve(phi1, phi0)),
        "the eigenvalues of Phi(0); F is Phi(0)^-1 Phi'(0+)": np.linalg.eigvals(phi0),
    }
    for slip, values in slips.items():
        if got.size == values.size and _close(got, np.sort_complex(values)):
            return Feedback(False, f"these are {slip}.")
    if got.size != expected.size:
        return Feedback(False, f"p = 1 with m = 3 modes gives N = m p = {expected.size} poles; you gave {got.size}.")
    return Feedback(False, "compute F = np.linalg.solve(Phi_0, Phi_1) (Eq. 19 with p = 1) and take its eigenvalues.")


def check_static_gain(answer, p: int = 2, data=None) -> Feedback:
    """H F^-1 G of the model with the static condition, which Eq. (28) sets to -int Phi dt."""
    if (missing := _missing(answer)) is not None:
        return missing
    data = paper.table1() if data is None else data
    stat = build_model(data, p, static=True)
    plain = build_model(data, p, static=False)
    expected = stat.markov(-1)
    return _matrix_feedback(
        answer, expected, "H F^-1 G equals -int Phi dt (Table 1): the model is exact at k = 0.",
        [(-expected, "the sign: Eq. (27) has A0 - H F^-1 G, so H F^-1 G = -int Phi dt, not +int Phi dt."),
         (plain.markov(-1), "that is H F^-1 G of the model without the static condition, which Eq. (28) "
                            "does not constrain; build it with static=True.")],
        "use model.H @ np.linalg.solve(model.F, model.G) for the model built with static=True.")


def check_generalized_mass(answer) -> Feedback:
    """The generalized mass (Eq. 3) of the control mode for a uniform plate, mu = 1."""
    from .modes import control, generalized_mass

    expected = generalized_mass(control(), 1.0, n=1200)
    return _number_feedback(
        answer, expected, f"m_3 = int_0.2^1 (x - 0.2)^2 dx * 2.4 = {expected:.4f}: the flap is light because "
                          "its deflection is small.",
        [(0.8**2 / 2 * 2.4, "Eq. (3) integrates Z squared: (x - 0.2)^2, not (x - 0.2)."),
         (0.8**3 / 3 * 6.0, "the flap spans 3.6 <= y <= 6, 2.4 of the 6.")],
        "integrate (x - 0.2)^2 over 0.2 <= x <= 1 and multiply by the flap's span.", tol=2e-3 * expected)


def check_bending_steady_column(answer) -> Feedback:
    """The steady forces [f1, f2, f3] due to a constant bending deflection q1 = 1."""
    if (missing := _missing(answer)) is not None:
        return missing
    ans = np.asarray(answer, dtype=float).ravel()
    if ans.shape != (3,):
        return Feedback(False, f"give three numbers, one per mode; got shape {np.shape(answer)}")
    if np.allclose(ans, 0.0, atol=1e-9):
        return Feedback(True, "dZ1/dx = 0, so the steady downwash (A7) and with it every steady force vanish: "
                              "the first columns of A0 and -int Phi dt in Table 1 are equal.")
    return Feedback(False, "the steady downwash of Eq. (A7) is dZ/dx; what is it for the bending mode?")


def check_added_mass_2d(answer) -> Feedback:
    """A2 of a 2-D flat plate in heave, force per span by rho V^2 b / 2."""
    from .theodorsen import airfoil_aero_data

    expected = airfoil_aero_data(0.0, 1).A2[0, 0]
    return _number_feedback(
        answer, expected, f"A2 = -2 pi = {expected:.4f}: half of Theodorsen's -pi rho b^2, doubled by the "
                          "normalisation with rho V^2 b / 2.",
        [(-expected, "the sign: an upward acceleration pushes on the air, which pushes down."),
         (-np.pi, "that is -pi rho b^2 itself; the paper divides forces by rho V^2 b / 2."),
         (np.pi, "that is pi rho b^2 itself; the paper divides forces by rho V^2 b / 2.")],
        "start from L = -pi rho b^2 h'' and divide by rho V^2 b / 2 with b = V = 1.", tol=1e-3)


def check_derivative_order(n: int, answer) -> Feedback:
    """Phi^(n)(0+) is which derivative of the t^2/2-response Phi°?  (Eq. 12: Phi = Phi°''')"""
    return _number_feedback(
        answer, n + 3, f"Phi = Phi°''' (Eq. 12), so Phi^({n}) is the {n + 3}-th derivative of Phi°.",
        [(n, "Phi is not Phi° itself: Eq. (12) says Phi = the third derivative of Phi°.")],
        "use Eq. (12): Phi = Phi°''', then differentiate n more times.", integer=True)


def check_series_order(p: int, static: bool, answer) -> Feedback:
    """Through which power of (jk)^-1 does the model's series (25) match the exact one (23)?"""
    expected = 2 * p - 1 if static else 2 * p
    slips = [(expected - 1, "Phi^(n) multiplies (jk)^-(n+1), not (jk)^-n.")]
    if static:
        slips.insert(0, (2 * p, "the static condition (28) takes the place of the last Markov condition (29): "
                                "one less."))
    return _number_feedback(
        answer, expected, f"(jk)^-{expected}: the matched Markov parameters are Phi(0) .. Phi^({expected - 1}), "
                          f"and Phi^(n) multiplies (jk)^-(n+1).", slips,
        "count the matched Markov parameters and remember Phi^(n) goes with (jk)^-(n+1).", integer=True)


def check_memory_limit(answer) -> Feedback:
    """lim jk Phi~(k) as k -> infinity, for the data of Table 1."""
    data = paper.table1()
    return _matrix_feedback(
        answer, data.markov[0], "Phi(0): the first memory term of Eq. (23) is (jk)^-1 Phi(0).",
        [(data.markov[1], "Phi'(0+) goes with (jk)^-2; multiplied by jk it vanishes."),
         (data.A0, "A0 is nonmemory; Phi~(k) is the memory part alone.")],
        "look at the first memory term of Eq. (23).")


def check_steady_force(answer) -> Feedback:
    """The steady force matrix of Eq. (26) for the data of Table 1."""
    data = paper.table1()
    return _matrix_feedback(
        answer, data.steady(), "A0 + int Phi dt = A0 - (-int Phi dt); its first column is zero (bending has no slope).",
        [(data.A0 + data.minus_int_phi, "Table 1 prints -int Phi dt: subtract it from A0."),
         (data.A0, "A0 alone is the force at t = 0+; the memory adds int Phi dt as t grows.")],
        "Eq. (26): A0 + int Phi dt, with -int Phi dt from Table 1.")


def check_stable_models(answer) -> Feedback:
    """Which of the four models of Table 2 ('2a' .. '2d') are stable?"""
    if (missing := _missing(answer)) is not None:
        return missing
    expected = {key for key, t in paper.table2().items() if t.is_stable()}
    try:
        got = {str(a).lower().replace("table", "").strip() for a in answer}
    except TypeError:
        return Feedback(False, f"give a list of keys such as ['2a', '2b']; got {answer!r}")
    if got == expected:
        return Feedback(True, "2a, 2b and 2d; the third-order model with the static condition (2c) has a pole at "
                              "s = +0.58.")
    if "2c" in got:
        return Feedback(False, "look at 2c's poles: one is in the right half plane.")
    missing_keys = expected - got
    return Feedback(False, f"{', '.join(sorted(missing_keys))} also has every pole in the left half plane.")


def check_wake_rows(step: int, answer) -> Feedback:
    """How many wake rows does the lattice have at step l (Fig. A1)?"""
    return _number_feedback(
        answer, step - 1, f"{step - 1}: the first row is shed between steps 1 and 2, one more each step.",
        [(step, "at step 1 the wing has just started: its trailing-edge ring is the starting vortex, "
                "and no wake row has been shed yet.")],
        "dt = dx: the wake grows by one row per step, starting from none at step 1.", integer=True)


def check_lift_slope_2d(answer) -> Feedback:
    """The 2-D steady lift per radian, force per span by rho V^2 b / 2."""
    return _number_feedback(
        answer, 4 * np.pi, "4 pi: C_l = 2 pi alpha on the chord 2 b, divided by rho V^2 b / 2 "
                           "instead of rho V^2 c / 2.",
        [(2 * np.pi, "2 pi is the lift coefficient per chord; the paper's forces are per semichord.")],
        "lift per span = (rho V^2 / 2) (2 b) 2 pi alpha; divide by rho V^2 b / 2.", tol=1e-3)


def check_best_low_k_model(answer, rows, element: str = "A_12") -> Feedback:
    """The stable model with the smallest k <= 0.1 error for `element`, from `example.error_table` rows."""
    if (missing := _missing(answer)) is not None:
        return missing
    cands = [r for r in rows if r["element"] == element and r["stable"]]
    if not cands:
        return Feedback(False, f"the rows hold no stable model for {element}")
    best = min(cands, key=lambda r: r["k <= 0.1"])
    if answer == best["model"]:
        return Feedback(True, f"{best['model']}: {best['k <= 0.1']:.1%} at k <= 0.1.")
    known = {r["model"]: r for r in rows if r["element"] == element}
    if answer not in known:
        return Feedback(False, f"give one of the model labels: {sorted(known)}")
    if not known[answer]["stable"]:
        return Feedback(False, f"{answer} is unstable: the paper would not use it.")
    return Feedback(False, f"{answer} has {known[answer]['k <= 0.1']:.1%}; look for a smaller number in that column.")


def check_smallest_stable_static(answer, models: dict) -> Feedback:
    """The smallest order N of a stable model with the static condition among `models`."""
    if (missing := _missing(answer)) is not None:
        return missing
    orders = sorted(m.order for m in models.values() if m.static and m.is_stable())
    if not orders:
        return Feedback(False, "none of these models with the static condition is stable")
    try:
        value = int(answer)
    except (TypeError, ValueError):
        return Feedback(False, f"give a whole number; got {answer!r}")
    if value == orders[0]:
        return Feedback(True, f"N = {orders[0]}: the third-order static model is unstable, as in the paper's Table 2c.")
    if value == 3:
        return Feedback(False, "check models['3rd order, static condition'].is_stable().")
    return Feedback(False, "list the models with static=True and look at is_stable() and order.")


def check_theodorsen_markov(answer) -> Feedback:
    """The first two Markov parameters [c1, c2] of Theodorsen's function."""
    from .theodorsen import series_coefficients

    if (missing := _missing(answer)) is not None:
        return missing
    c = series_coefficients(3)
    ans = np.asarray(answer, dtype=float).ravel()
    if ans.shape != (2,):
        return Feedback(False, f"give two numbers [c1, c2]; got shape {np.shape(answer)}")
    if np.allclose(ans, c[1:3]):
        return Feedback(True, "1/8 and -1/16: C ~ 1/2 + (1/8)(jk)^-1 - (1/16)(jk)^-2 + ...")
    if np.allclose(ans, c[0:2]):
        return Feedback(False, "c0 = 1/2 is the nonmemory part; the Markov parameters start at c1.")
    return Feedback(False, "divide the series of K1 by that of K0 + K1, or expand C(k) at large k.")


def check_theodorsen_p1_static_pole(answer) -> Feedback:
    """The pole of the p = 1 model of C(k) with the static condition."""
    from .model import build_model
    from .theodorsen import lift_deficiency_data

    expected = build_model(lift_deficiency_data(2), 1, static=True).poles()[0].real
    return _number_feedback(
        answer, expected, f"lambda = H G / (H F^-1 G) = (1/8) / (-1/2) = {expected:g}: Wagner's 1/2 + s/8 rising "
                          "to 1 with a time constant of 4.",
        [(1 / expected, "that is 1/lambda: H F^-1 G = (H G) / lambda for a scalar F."),
         (-0.5, "-1/2 is the p = 1 pole without the static condition (F = c2 / c1).")],
        "with m = 1: HG = c1 and H F^-1 G = HG / lambda = -1/2.", tol=1e-9)


def check_typical_section_nu(mu: float, answer) -> Feedback:
    """nu of Eq. (2) for a typical section of mass ratio mu = m / (pi rho b^2)."""
    from .validation import positive

    mu = positive("mu", mu)
    expected = 1.0 / (2 * np.pi * mu)
    return _number_feedback(
        answer, expected, f"nu = 1 / (2 pi mu) = {expected:.5f}: the force scale rho V^2 b^2 / 2 over m V^2.",
        [(1 / (np.pi * mu), "the paper's forces are by rho V^2 b^2 / 2: a factor 1/2 is missing.")],
        "divide rho V^2 b^2 / 2 (the force scale) by m V^2 (mass times V^2/b^2 times b^2).", tol=1e-6 * expected)


def check_flutter_reduced_frequency(answer) -> Feedback:
    """k = omega b / V at the typical section's flutter point (the textbook case, p-k)."""
    from .flutter import TypicalSection

    fp = TypicalSection(-0.2, -0.1, 20.0, 6 / 25, 0.4).flutter_pk()
    return _number_feedback(
        answer, fp.reduced_frequency, f"k = (omega/omega_theta) / (V / (b omega_theta)) = {fp.reduced_frequency:.3f}.",
        [(fp.frequency, "that is omega / omega_theta; divide by U = V / (b omega_theta).")],
        "k = omega b / V = frequency / speed in the section's units.", tol=1e-3)


def check_choice_counts(answer, roger_fit) -> Feedback:
    """(numbers chosen for a Roger fit, numbers chosen for the Markov model)."""
    if (missing := _missing(answer)) is not None:
        return missing
    c = roger_fit.choices
    expected = (len(c["lags"]) + c["frequency points"] + 1, 1)
    try:
        got = tuple(int(v) for v in answer)
    except (TypeError, ValueError):
        return Feedback(False, f"give two whole numbers (roger, markov); got {answer!r}")
    if got == expected:
        n_lags, n_freq = len(c["lags"]), c["frequency points"]
        return Feedback(True, f"{expected[0]} against 1: {n_lags} lags, {n_freq} frequencies and a "
                              "weighting, against the degree p alone.")
    if got[1] != 1:
        return Feedback(False, "the Markov model needs one choice, p (the static condition is a yes or no on top).")
    return Feedback(False, "count the lags, the frequency points and the weighting (one choice, uniform here).")


def check_time_domain_models(answer, sims: dict, reference, index: int, tolerance: float) -> Feedback:
    """The names of the models in `sims` whose force `index` is within `tolerance` of `reference`."""
    if (missing := _missing(answer)) is not None:
        return missing
    peak = np.abs(reference[:, index]).max()
    expected = {n for n, f in sims.items() if np.abs(f[:, index] - reference[:, index]).max() / peak < tolerance}
    got = set(answer) if not isinstance(answer, str) else {answer}
    if got == expected:
        return Feedback(True, f"{', '.join(sorted(expected))}.")
    wrong = got - expected
    if wrong:
        return Feedback(False, f"{', '.join(sorted(wrong))} misses by more than {tolerance:.0%}.")
    return Feedback(False, f"{', '.join(sorted(expected - got))} also stays within {tolerance:.0%}.")
