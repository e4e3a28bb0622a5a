"""Simple harmonic analysis on the same lattice: the "vortex method" reference of Figs. 2-6."""

from __future__ import annotations

import hashlib

import numpy as np

from .. import validation as _v
from ..aerodata import K_MAX
from ..modes import check_modes
from .lattice import Airfoil, check_lattice
from .solver import Operators

__all__ = ["harmonic", "DEFAULT_WAKE_LENGTH"]

#: Wake length in semichords for the harmonic solution; beyond it the wake is one semi-infinite
#: strip carrying the phase of its first row (exact at k = 0).  Doubling it changes A(k) by about
#: 3e-4 relative in 3-D (AR = 6, k >= 0.01) and 2e-3 in 2-D (the 2-D wake's influence decays
#: only like 1 / distance): see tests/test_vlm.py.
DEFAULT_WAKE_LENGTH = {"3d": 120.0, "2d": 400.0}


def wake_rows(lattice, wake_length: float | None) -> int:
    check_lattice(lattice)
    if wake_length is None:
        wake_length = DEFAULT_WAKE_LENGTH["2d" if isinstance(lattice, Airfoil) else "3d"]
    wake_length = _v.positive("wake_length", wake_length)
    rows = wake_length / lattice.dx
    _v.check_memory(8.0 * rows * lattice.ns * (lattice.ns + 4), f"a harmonic wake of {wake_length:g} semichords "
                    f"({rows:.3g} rows)", "use a shorter wake_length (the default is 120 in 3-D, 400 in 2-D)")
    return max(1, int(np.ceil(rows)))


def _frequencies(k) -> np.ndarray:
    k = _v.real_vector("k (reduced frequencies)", k)
    if np.any(k < 0) or np.any(k > K_MAX):
        raise ValueError(f"k (reduced frequencies) must be finite and >= 0 (at most {K_MAX:g}); got {_v.show(k)}")
    return k


def harmonic_from_operators(ops: Operators, k) -> np.ndarray:
    """A(k) from prepared operators; see `harmonic`."""
    k = _frequencies(k)
    _v.check_memory(16.0 * k.size * (2 * ops.rows + ops.C.shape[1] * ops.lattice.ns),
                    f"the harmonic solution at {k.size} frequencies", "ask for fewer frequencies at once")
    _v.check_work(8.0 * k.size * (ops.rows + ops.lattice.ns) * ops.C.shape[1] * ops.lattice.ns,
                  f"the harmonic solution at {k.size} frequencies with {ops.rows} wake rows",
                  "ask for fewer frequencies or a shorter wake_length")
    dt = ops.lattice.dx
    e, p1, p0 = ops.slice_te, ops.slice_p1, ops.slice_p0
    ns = ops.lattice.ns
    r = np.arange(1, ops.rows + 1)
    # Wake row r carries the trailing-edge strength of r steps ago: phase exp(-jk r dt).
    phase = np.exp(-1j * np.outer(k, r) * dt)                                   # (K, rows)
    W = np.einsum("kr,rpj->kpj", phase, ops.C, optimize=True)
    W += np.exp(-1j * k * (ops.rows + 1) * dt)[:, None, None] * ops.C_tail[None]
    out = np.empty((k.size, ops.m, ops.m), complex)
    for i, kk in enumerate(k):
        w = ops.YZx + 1j * kk * ops.YZ                                          # downwash (Z_x + jk Z)
        g = np.linalg.solve(np.eye(ns) + W[i][e], w[e])
        proj = w - W[i] @ g                                                     # projections of gamma
        # f((l - 1/2) dt) = P1 gamma(l) + P0 gamma(l - 1), referred to the time (l - 1/2) dt.
        out[i] = (proj[p1] + np.exp(-1j * kk * dt) * proj[p0]) * np.exp(0.5j * kk * dt)
    return out


def harmonic(lattice, modes, k, wake_length: float | None = None, ops: Operators | None = None,
             cache: bool = True) -> np.ndarray:
    """A(k) of Eq. (21) by simple harmonic analysis of the same discrete-time scheme, (len(k), m, m).

    The motion q_j = exp(jkt) gives the downwash (Z_x + jk Z) exp(jkt) at the collocation points
    (Eq. 6); the wing rings and the trailing-edge row oscillate with it and each wake row carries
    the trailing-edge strength of r steps before, exp(-jk r dt) (Eq. A5).  Forces as in (A2), at
    t = (l - 1/2) dt.  So the time response and this reference share the space discretization, as
    in the paper, and a finite-state model built from the former is judged against the latter.

    The wing matrix is factorised once (O(N^3)); per frequency the cost is O(rows ns^2 (ns + m))
    for the wake sum and O(ns^3) for the trailing-edge coupling: no factorisation per k.
    wake_length in semichords (default 120 in 3-D, 400 in 2-D), beyond which one semi-infinite
    strip closes the wake.  Results are cached on disk (see `aeroworkbook.vlm.cache`).
    """
    if ops is not None:
        return harmonic_from_operators(ops, k)
    from .cache import cached, mode_fingerprint

    modes = check_modes(modes)
    rows = wake_rows(lattice, wake_length)
    k = _frequencies(k)

    def compute():
        return {"A": harmonic_from_operators(Operators(lattice, modes, rows), k)}

    if not cache:
        return compute()["A"]
    key = {"lattice": lattice.key, "modes": mode_fingerprint(lattice, modes), "rows": rows,
           "k": hashlib.sha256(np.ascontiguousarray(k).tobytes()).hexdigest()}
    return cached("harmonic", key, compute, {"A": (k.size, len(modes), len(modes))})["A"]
