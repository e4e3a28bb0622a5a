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

    return (swept.frequency_route(noise=1e-8, max_error=1e6).supported(),
            swept.frequency_route(max_error=1e6).supported(),
            swept.frequency_route(noise=1e-6, max_error=1e6).supported())


route_with_noise = Exercise(
    NOTEBOOK, "route_with_noise",
    "Strip theory's table to k = 100 with random relative errors of 1e-8 (swept.strip_table(noise=1e-8)): how many "
    "Markov parameters, from Phi(0) on, does the frequency route support to 10 % "
    "(aw.asymptotic.fit(table, n_markov=4, max_error=1e6).supported())? A whole number.",
    WholeNumber(), lambda: _supported()[0],
    lambda ref: (f"{ref}: relative errors of 1e-8 leave {ref} of the four; the exact table supports "
                 f"{_supported()[1]}, errors of 1e-6 leave {_supported()[2]}. The DLM's own grids differ by "
                 "about 1e-2"),
    "build the table with swept.strip_table(noise=1e-8), fit it with max_error=1e6 (so that the fit reports "
    "instead of refusing) and call .supported() on the result",
    lambda: [(_supported()[1], "that is the exact table's count: add the noise with swept.strip_table(noise=1e-8)"),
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


own_wing_flutter_speed = Exercise(
    NOTEBOOK, "own_wing_flutter_speed",
    "The flutter speed of the wing in m/s from the state equation with the paper's third-order model with the "
    "static condition (p = 1), built from the frequency route's data (swept.frequency_route().data), to 3 "
    "significant figures.",
    Number(3), lambda: _flutter()[0].speed * _speed_unit(),
    lambda ref: (f"V_F = {ref:.1f} m/s (U_F = {_flutter()[0].speed:.4f}); the sixth-order model with the static "
                 f"condition gives {_flutter()[1].speed * _speed_unit():.1f} m/s"),
    "system.flutter_state_space(model, U_max=4.0) gives U = V / (b omega_ref); swept.airspeed(U) turns it into m/s",
    lambda: [(_flutter()[0].speed, "that is U_F = V / (b omega_ref), dimensionless: convert with swept.airspeed"),
             (_flutter()[1].speed * _speed_unit(), "that is the sixth-order model (p = 2); the question asks for "
                                                   "p = 1"),
             (_flutter()[0].speed * _speed_unit() / (2 * math.pi), "omega_ref is in rad/s: do not divide by 2 pi")],
)


def _speed_unit() -> float:
    from .. import swept

    return swept.airspeed(1.0)


EXERCISES = (tip_washout, route_with_noise, own_wing_flutter_speed)
