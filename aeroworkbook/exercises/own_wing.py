"""Exercises of notebook 12: your own wing (a swept, tapered wing, tabulated data, the frequency route)."""

from __future__ import annotations

import math
from functools import lru_cache

from .checking import Exercise, Number, WholeNumber
from .realization import build_quietly

NOTEBOOK = "12-your-own-wing"


@lru_cache(maxsize=1)
def _washout():
    from .. import swept

    b = swept.beam()
    a = math.radians(b.sweep)
    w_tip = b.w[0, -1] / swept.SEMICHORD
    theta, slope = b.theta[0, -1], b.slope[0, -1]
    right = (theta * math.cos(a) - slope * math.sin(a)) / w_tip
    swapped = (theta * math.sin(a) - slope * math.cos(a)) / w_tip
    sign = (theta * math.cos(a) + slope * math.sin(a)) / w_tip
    return right, swapped, sign


tip_washout = Exercise(
    NOTEBOOK, "tip_washout",
    "The streamwise twist theta_s = theta cos(sweep) - w' sin(sweep) at the tip node of the beam's bending mode "
    "(swept.beam(), mode 0, its elastic axis swept by beam.sweep degrees), divided by the tip deflection in "
    "semichords w_tip / b, to 2 significant figures (radians per semichord of deflection).",
    Number(2), lambda: _washout()[0],
    lambda ref: (f"theta_s / (w_tip / b) = {ref:.3f}: the tip bends up and its streamwise section pitches nose down, "
                 "the wash-out of a swept-back wing, which the DLM sees through dZ/dx = -theta_s"),
    "take b.theta[0, -1], b.slope[0, -1] (w' = dw/ds per metre) and b.w[0, -1] / swept.SEMICHORD, with "
    "math.radians(b.sweep)",
    lambda: [(_washout()[1], "sin and cos are swapped: the twist about the axis counts with cos(sweep), the slope "
                             "with sin(sweep)"),
             (_washout()[2], "the sign of the slope term: bending up of a swept-back wing lowers the streamwise "
                             "angle, theta_s = theta cos - w' sin")],
)


@lru_cache(maxsize=1)
def _supported():
    from .. import swept

    return (swept.frequency_route(k_max=20.0, noise=1e-10, max_error=1e6).supported(),
            swept.frequency_route(noise=1e-10, max_error=1e6).supported(),
            swept.frequency_route(k_max=20.0, max_error=1e6).supported())


route_with_noise = Exercise(
    NOTEBOOK, "route_with_noise",
    "Strip theory's table only to k = 20, with random relative errors of 1e-10 "
    "(swept.strip_table(k_max=20, noise=1e-10)): how many Markov parameters, from Phi(0) on, does the frequency route "
    "support to 10 % (aw.asymptotic.fit(table, n_markov=4, max_error=1e6).supported())? A whole number.",
    WholeNumber(), lambda: _supported()[0],
    lambda ref: (f"{ref}: to k = 100 the same errors leave {_supported()[1]}, and the exact table to k = 20 supports "
                 f"{_supported()[2]}: a shorter table gives the fits fewer points and none near k = infinity, "
                 "where the coefficients are read off, so the same errors cost more"),
    "build the table with swept.strip_table(k_max=20, noise=1e-10), fit it with max_error=1e6 (so that the fit "
    "reports instead of refusing) and call .supported() on the result",
    lambda: [(_supported()[1], "that is the count for the table to k = 100: stop it at k_max=20"),
             (4, "n_markov = 4 is what was asked for, not what the table supports: call .supported()")],
)


@lru_cache(maxsize=1)
def _flutter():
    from .. import swept

    system = swept.structure()
    data = swept.frequency_route().data
    p1 = system.flutter_state_space(build_quietly(data, 1, True), U_max=4.0, n_scan=41)
    p2 = system.flutter_state_space(build_quietly(data, 2, True), U_max=4.0, n_scan=41)
    return p1, p2


own_wing_flutter_frequency = Exercise(
    NOTEBOOK, "own_wing_flutter_frequency",
    "The flutter frequency of the wing in Hz from the state equation with the paper's third-order model with the "
    "static condition (p = 1), built from the frequency route's data (swept.frequency_route().data), to 4 "
    "significant figures.",
    Number(4), lambda: _flutter()[0].frequency * _reference_hz(),
    lambda ref: (f"f_F = {ref:.2f} Hz (omega / omega_ref = {_flutter()[0].frequency:.4f}); the sixth-order model with "
                 f"the static condition flutters at {_flutter()[1].frequency * _reference_hz():.2f} Hz"),
    "system.flutter_state_space(model, U_max=4.0).frequency is omega / omega_ref; omega_ref is the torsion mode's, "
    "swept.beam().frequencies[1] in rad/s",
    lambda: [(_flutter()[0].frequency, "that is omega / omega_ref, dimensionless: multiply by the torsion frequency "
                                       "in Hz"),
             (_flutter()[0].frequency * _reference_hz() * 2 * math.pi, "that is rad/s: the question asks for Hz"),
             (_flutter()[1].frequency * _reference_hz(), "that is the sixth-order model (p = 2); the question asks for "
                                                         "p = 1")],
)


def _reference_hz() -> float:
    from .. import swept

    return swept.beam().frequencies[1] / (2 * math.pi)


EXERCISES = (tip_washout, route_with_noise, own_wing_flutter_frequency)
