"""The fits behind the derivatives at t = 0+ (see `aeroworkbook.vlm.markov` for the method and its
validation): least-squares Chebyshev series on windows 0 <= t <= T, differentiated at 0."""

from __future__ import annotations

import numpy as np
from numpy.polynomial import Chebyshev

__all__ = ["WINDOWS", "derivatives_at_zero"]

#: Fit windows T (in semichords of travel, t = V t* / b) and the degree rule D = 10 + 2 T, D + 2.
WINDOWS = (2.0, 3.0, 4.0)


def _fits(windows, t):
    for T in windows:
        n = int(np.sum(t <= T + 1e-12))
        for D in (int(round(10 + 2 * T)), int(round(12 + 2 * T))):
            yield T, min(D, n - 4)


def derivatives_at_zero(t, y, n_derivs: int, windows=WINDOWS):
    """Estimate d^n y / dt^n at t = 0+, n = 0 .. n_derivs - 1, from samples y(t).

    t (L,) increasing, y (L, ...).  Returns (estimate, error), each (n_derivs, ...): the median
    over the admissible fits and half their range.  ValueError if fewer than two fits have the
    samples they need (a grid too coarse for the window) or if n_derivs is too large for them.
    """
    from .. import validation as _v

    t = _v.real_array("t", t)
    y = _v.real_array("y", y)
    n_derivs = _v.integer("n_derivs", n_derivs, minimum=1, maximum=40)
    if t.ndim != 1 or y.ndim < 1 or y.shape[0] != t.size:
        raise ValueError(f"t must be 1-D and y must have one row per sample; got {t.shape} and {y.shape}")
    flat = y.reshape(t.size, -1)
    estimates = []
    seen = set()
    for T, D in _fits(windows, t):
        if D < n_derivs + 2 or (T, D) in seen:
            continue
        seen.add((T, D))
        sel = t <= T + 1e-12
        coefs = []
        for col in flat.T:
            series = Chebyshev.fit(t[sel], col[sel], D, domain=[0.0, T])
            coefs.append([series(0.0)] + [series.deriv(k)(0.0) for k in range(1, n_derivs)])
        estimates.append(np.array(coefs).T)                                 # (n_derivs, cols)
    if len(estimates) < 2:
        dt = t[1] - t[0] if t.size > 1 else float("nan")
        raise ValueError(
            f"the response holds too few samples near t = 0 to estimate {n_derivs} derivatives: "
            f"{t.size} samples with dt = {dt:.3g} up to t = {t[-1]:.3g}; the fits need windows up to "
            f"t = {max(windows):g} and at least {n_derivs + 6} samples in t <= {min(windows):g} "
            "(refine the lattice chordwise, or ask for fewer Markov parameters)"
        )
    stack = np.stack(estimates)
    est = np.median(stack, axis=0)
    err = 0.5 * (stack.max(axis=0) - stack.min(axis=0))
    shape = (n_derivs, *y.shape[1:])
    return est.reshape(shape), err.reshape(shape)
