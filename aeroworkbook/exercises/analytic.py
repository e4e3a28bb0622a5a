"""Exercises of notebook 09: the 2-D analytic case, Theodorsen's function."""

from __future__ import annotations

from .checking import Array, Exercise, Number

NOTEBOOK = "09-two-dimensional-analytic-case"


def _c(n):
    from ..theodorsen import series_coefficients

    return series_coefficients(n)


theodorsen_markov = Exercise(
    NOTEBOOK, "theodorsen_markov",
    "The first two Markov parameters [c1, c2] of C(k), from dividing the asymptotic series of K1 by that of K0 + K1, "
    "to 3 significant figures.",
    Array((2,), 3), lambda: _c(3)[1:3],
    lambda ref: (f"[c1, c2] = [{ref[0]:g}, {ref[1]:g}] = [1/8, -1/16]: C ~ 1/2 + (1/8)(jk)^-1 - (1/16)(jk)^-2 + ..."),
    "with x = (jk)^-1, K1 ~ 1 + (3/8) x - (15/128) x^2 and K0 ~ 1 - (1/8) x + (9/128) x^2 (after the common factor); "
    "divide the series term by term",
    lambda: [(_c(2)[0:2], "c0 = 1/2 is the nonmemory part; the Markov parameters start at c1"),
             (-_c(3)[1:3], "the signs: C falls from 1 at k = 0 toward 1/2, and c1 = +1/8")],
)


def _pole():
    from ..model import build_model
    from ..theodorsen import lift_deficiency_data

    return float(build_model(lift_deficiency_data(2), 1, static=True).poles()[0].real)


p1_static_pole = Exercise(
    NOTEBOOK, "p1_static_pole",
    "The pole lambda of the p = 1 model of C(k) with the static condition, built by hand from Eqs. (28)-(29), "
    "to 3 significant figures.",
    Number(3), _pole,
    lambda ref: (f"lambda = H G / (H F^-1 G) = (1/8) / (-1/2) = {ref:g}: Wagner's function 1/2 + s/8 at first, "
                 "rising to 1 with a time constant of 4"),
    "with m = 1 everything is a scalar: H G = c1 = 1/8 and H F^-1 G = H G / lambda = -1/2; solve for lambda",
    lambda: [(1 / _pole(), "that is 1 / lambda: H F^-1 G = (H G) / lambda for a scalar F"),
             (float(_c(3)[2] / _c(3)[1]), "that is the p = 1 pole without the static condition, F = c2 / c1")],
)

EXERCISES = [theodorsen_markov, p1_static_pole]

check_theodorsen_markov = theodorsen_markov.check
check_p1_static_pole = p1_static_pole.check

__all__ = ["NOTEBOOK", "EXERCISES", "check_theodorsen_markov", "check_p1_static_pole"]

