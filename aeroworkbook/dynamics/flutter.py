"""Flutter: p-k with a harmonic A(k), and eigenvalues of the state equation built from the paper's
finite-state model (Eqs. 2 and 15).

A modal system M q'' + K q = nu f (Eq. 2, with a coupled mass matrix allowed) is written in the time
tau = omega_ref t and the speed U = V / (b omega_ref).  In the paper's time b / V the stiffness is
K / U^2, so with f = A(k) q

    (p^2 M + K - nu U^2 A(k)) q = 0,   k = Im(p) / U   on the flutter boundary,

and the state equation's eigenvalues in tau time are U times those of `aeroelastic.state_matrix`
with stiffness K / U^2.  `TypicalSection` is the classic plunge-pitch airfoil (Hodges and Pierce's
notation: a, e, mu = m / (pi rho b^2), r^2, sigma = omega_h / omega_theta) with nu = 1 / (2 pi mu) and
omega_ref = omega_theta.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, linear_sum_assignment

from ..core import validation as _v
from ..core.errors import ArgumentTypeError, ArgumentValueError
from ..core.model import build_model, check_model
from ..producers.theodorsen import airfoil_A, airfoil_aero_data
from .aeroelastic import state_matrix

__all__ = ["FlutterPoint", "NoFlutter", "FlutterResult", "ModalSystem", "TypicalSection", "pk_sweep",
           "state_space_sweep", "interpolate_A"]


@dataclass(frozen=True)
class FlutterPoint:
    """The flutter boundary: speed = V / (b omega_ref), frequency = omega / omega_ref.

    searched: the speeds (lowest, highest) the search scanned."""

    speed: float
    frequency: float
    method: str
    searched: tuple = (0.0, np.inf)

    found = True

    @property
    def reduced_frequency(self) -> float:
        return self.frequency / self.speed


@dataclass(frozen=True)
class NoFlutter:
    """No flutter boundary in the speeds searched: every root's growth rate stays on one side of zero
    from searched[0] to searched[1].  A result, not an error: raise U_max to search further."""

    method: str
    searched: tuple

    found = False

    def __getattr__(self, name):
        # A caller that forgot to look at `found` is told so, not handed a made-up speed.
        if name in ("speed", "frequency", "reduced_frequency"):
            raise AttributeError(f"no flutter for {self.searched[0]:g} <= U <= {self.searched[1]:g} ({self.method}): "
                                 f"there is no {name}; check .found (raise U_max to search further)")
        raise AttributeError(f"'NoFlutter' object has no attribute {name!r}")

    def __str__(self) -> str:
        return f"no flutter below U = {self.searched[1]:g} ({self.method})"


#: What a flutter search returns: the point where it found one, else NoFlutter with the range searched.
FlutterResult = FlutterPoint | NoFlutter


class _Immutable:
    """Attributes set once, in __init__: a system kept by a cache (the explorer's) or derived from
    another number (nu from mu) cannot be changed behind the values computed from it."""

    def _set(self, **values):
        for name, value in values.items():
            object.__setattr__(self, name, value)

    def __setattr__(self, name, value):
        raise dataclasses.FrozenInstanceError(f"cannot assign to {name!r}: a {type(self).__name__} is immutable; "
                                              "build a new one (e.g. section.structure(mu=40.0))")

    def __delattr__(self, name):
        raise dataclasses.FrozenInstanceError(f"cannot delete {name!r}: a {type(self).__name__} is immutable")


def _check_structure(M, K):
    """Refuse a structure unstable by itself (a negative stiffness): unstable at every speed, which
    a scan of the flutter roots (Im p >= 0, oscillatory) would not see and call "no flutter"."""
    lam = np.linalg.eigvals(np.linalg.solve(M, K))
    if np.any(lam.real < -1e-12 * np.max(np.abs(lam), initial=1.0)):
        raise ArgumentValueError(f"K: the structure is unstable by itself (M^-1 K has eigenvalues "
                                 f"{np.round(lam, 4)}): the system is unstable already at U = 0, at every "
                                 "speed; there is no flutter boundary to find")


def _check_A_of_k(A_of_k):
    if not callable(A_of_k):
        raise ArgumentTypeError(f"A_of_k must be a function k -> A(k); got {_v.show(A_of_k)}")
    return A_of_k


class ModalSystem(_Immutable):
    """M q'' + K q = nu U^2 f in tau = omega_ref t; M may be coupled, K is in omega_ref units.

    Immutable, with read-only M and K."""

    def __init__(self, M, K, nu: float):
        M = _v.real_array("M", M)
        K = _v.real_array("K", K)
        if M.ndim != 2 or M.shape != K.shape or M.shape[0] != M.shape[1] or M.shape[0] == 0:
            raise ArgumentValueError(f"M and K must be square and alike; got {M.shape} and {K.shape}")
        if np.any(np.linalg.eigvalsh(0.5 * (M + M.T)) <= 0):
            raise ArgumentValueError("the mass matrix M must be positive definite")
        nu = _v.positive("nu", nu)
        self._set(M=_v.frozen(M), K=_v.frozen(K), nu=float(nu))

    def _check_structure(self):
        _check_structure(self.M, self.K)

    def pk_roots(self, U: float, A_of_k, tol: float = 1e-10, max_iter: int = 200) -> np.ndarray:
        """The m aeroelastic roots p (Im p >= 0) at speed U by the p-k iteration, k = Im(p) / U.

        Mode j (the structure's j-th frequency) takes the root of j-th lowest frequency at its own k:
        taking the root nearest the last iterate instead lets a heavily damped branch lose every mode
        to its neighbour (both modes then return one root and the damped branch is never drawn).
        A_of_k may carry `A_of_k.many`, the same function of an array of k ((n, m, m), with
        `A_of_k.many.scalar = A_of_k`; `interpolate_A` gives one): the iteration then costs one call a
        step for all modes and speeds.
        """
        U = _v.positive("U", U)
        _check_A_of_k(A_of_k)
        tol = _v.positive("tol", tol)
        max_iter = _v.integer("max_iter", max_iter, minimum=1)
        return _pk_many(self, np.array([U]), A_of_k, tol, max_iter)[0]

    def pk_locus(self, A_of_k, speeds) -> np.ndarray:
        """The p-k roots (len(speeds), m) at each speed, column j one mode followed from speed to speed.

        Each row holds the roots of `pk_roots`; where two frequencies cross, the columns are matched to
        the previous speed's roots (the nearest, one to one) so that a column stays one branch."""
        _check_A_of_k(A_of_k)
        roots = _pk_many(self, _speeds(speeds), A_of_k)
        return _followed(list(roots)) if len(roots) else roots

    def flutter_pk(self, A_of_k, U_max: float = 6.0, n_scan: int = 121) -> FlutterResult:
        """The lowest U where a p-k root's real part crosses zero (scan, then Brent's method); NoFlutter
        (found False, with the speeds searched) if none does below U_max."""
        _check_A_of_k(A_of_k)
        self._check_structure()
        return _boundary(lambda U: self.pk_roots(U, A_of_k), U_max, n_scan, "p-k",
                         scan=lambda Us: list(_pk_many(self, Us, A_of_k)))

    def state_space_roots(self, model, U: float) -> np.ndarray:
        """Eigenvalues (tau time) of the state equation (2) + (15) with the finite-state model."""
        U = _v.positive("U", U)
        return U * np.linalg.eigvals(state_matrix(model, self.M, nu=self.nu, stiffness=self.K / U**2))

    def state_space_locus(self, model, speeds) -> np.ndarray:
        """The state equation's eigenvalues (len(speeds), 2m + N) at each speed: `state_space_roots` at each,
        all solved at once (`_state_space_many`)."""
        check_model(model, m=self.M.shape[0])
        return _state_space_many(self, model, _speeds(speeds))

    def flutter_state_space(self, model, U_max: float = 6.0, n_scan: int = 121) -> FlutterResult:
        """The lowest U where an oscillatory root of the state equation crosses into Re > 0 (NoFlutter,
        found False, if none does below U_max).

        `model` is any aerodynamic model of the package (`model.AeroModel`: the Markov realization,
        ERA, Roger, minimum state, a printed triplet of Table 2) for these coordinates; for the
        typical section, `section.aero_model(p, static)` is the paper's.  ValueError if the
        aerodynamic model is unstable by itself (every speed would be unstable: a bad `model`, not
        "no flutter").
        """
        check_model(model, m=self.M.shape[0])
        self._check_structure()
        if not model.is_stable():
            raise ArgumentValueError(f"model: the aerodynamic model ({model.name}) is itself unstable: poles "
                             f"{np.round(model.poles(), 4)}; there is no flutter boundary to find")

        def oscillatory(U):
            r = self.state_space_roots(model, U)
            return r[r.imag > 1e-9]

        return _boundary(oscillatory, U_max, n_scan, f"state space, {model.name}")


class TypicalSection(ModalSystem):
    """A two-degree-of-freedom airfoil section (plunge h up, pitch nose up about x = a).

    q = (h / b, theta); M = [[1, -x_theta], [-x_theta, r^2]], K = diag(sigma^2, r^2), nu = 1 / (2 pi mu),
    with x_theta = e - a.  Speeds are U / (b omega_theta), frequencies omega / omega_theta.
    Immutable: nu and x_theta are derived once from mu, e and a (a changed number is a new section).
    """

    def __init__(self, a: float, e: float, mu: float, r2: float, sigma: float):
        a, e, mu, r2, sigma = (_v.number(name, val) for name, val in
                               (("a", a), ("e", e), ("mu", mu), ("r2", r2), ("sigma", sigma)))
        if mu <= 0 or r2 <= 0 or sigma <= 0:
            raise ArgumentValueError(f"mu, r2 and sigma must be positive; got mu={mu}, r2={r2}, sigma={sigma}")
        if not -1 <= a <= 1:
            raise ArgumentValueError(f"the elastic axis a must lie on the chord, -1 <= a <= 1; got {a}")
        x_theta = e - a
        if r2 <= x_theta**2:
            raise ArgumentValueError(f"r2 = {r2} must exceed x_theta^2 = {x_theta**2:.4g} (a positive-definite "
                                     "mass matrix)")
        self._set(a=a, e=e, mu=mu, r2=r2, sigma=sigma, x_theta=x_theta)
        super().__init__([[1.0, -x_theta], [-x_theta, r2]], np.diag([sigma**2, r2]), 1.0 / (2 * np.pi * mu))

    def theodorsen(self, k) -> np.ndarray:
        """Theodorsen's exact A(k) for this section's heave and pitch axis."""
        return airfoil_A([k], self.a)[0]

    def flutter_pk(self, A_of_k=None, U_max: float = 6.0, n_scan: int = 121) -> FlutterResult:
        """p-k with Theodorsen's exact A(k) (or a given A_of_k)."""
        result = super().flutter_pk(self.theodorsen if A_of_k is None else A_of_k, U_max, n_scan)
        return dataclasses.replace(result, method="p-k, exact Theodorsen" if A_of_k is None else "p-k")

    def aero_model(self, p: int = 2, static: bool = False):
        """The paper's finite-state model of this airfoil's forces from the exact Markov parameters.

        In 2-D the memory is rank one (every circulatory load is C(k) times the downwash at the
        three-quarter chord), so S0 is singular, the paper's footnote case: the SVD realization
        keeps its numerical rank, p augmented states in all.
        """
        from ..core.realization import check_order
        from ..producers.theodorsen import MAX_SERIES

        p = check_order(p)
        if p > (MAX_SERIES - 2) // 2:
            raise ArgumentValueError(f"p must be at most {(MAX_SERIES - 2) // 2} (the exact series of C(k) holds "
                             f"{MAX_SERIES} terms); got {p}")
        return build_model(airfoil_aero_data(self.a, max(2 * p, 1)), p, static, method="svd")


def pk_sweep(system: ModalSystem, A_of_k, U_max: float = 6.0, n_scan: int = 121):
    """(speeds, the p-k locus there, the p-k flutter search) of `system`: `pk_locus` at the speeds that
    `flutter_pk(A_of_k, U_max, n_scan)` scans, and that search, with each speed's roots solved once
    (the same numbers as the two calls, for little more than the cost of one)."""
    if not isinstance(system, ModalSystem):
        raise ArgumentTypeError(f"system must be a ModalSystem; got {_v.show(system)}")
    _check_A_of_k(A_of_k)
    _check_structure(system.M, system.K)
    speeds = _scan(U_max, n_scan)
    scanned = list(_pk_many(system, speeds, A_of_k))
    result = _boundary(lambda U: system.pk_roots(U, A_of_k), U_max, n_scan, "p-k", scan=lambda Us: scanned)
    return speeds, _followed(scanned), result


def state_space_sweep(system: ModalSystem, model, U_max: float = 6.0, n_scan: int = 121):
    """(speeds, the state equation's roots there, its flutter search, or None where the aerodynamic model
    is unstable by itself) of `system`: `state_space_locus` at the speeds that `flutter_state_space`
    scans, and that search, with each speed's eigenvalues solved once."""
    if not isinstance(system, ModalSystem):
        raise ArgumentTypeError(f"system must be a ModalSystem; got {_v.show(system)}")
    check_model(model, m=system.M.shape[0])
    speeds = _scan(U_max, n_scan)
    locus = _state_space_many(system, model, speeds)
    roots = _solved_once(lambda U: system.state_space_roots(model, U), dict(zip(speeds, locus)))
    if not model.is_stable():
        return speeds, locus, None
    _check_structure(system.M, system.K)
    result = _boundary(lambda U: (r := roots(U))[r.imag > 1e-9], U_max, n_scan, f"state space, {model.name}")
    return speeds, locus, result


def _pk_many(system, speeds, A_of_k, tol: float = 1e-10, max_iter: int = 200) -> np.ndarray:
    """`system.pk_roots` at each of `speeds` (checked positive), (n, m): every speed and mode iterated at once."""
    Minv = np.linalg.inv(system.M)
    w0 = np.sort(np.sqrt(np.abs(np.linalg.eigvals(Minv @ system.K).real)))
    m = w0.size
    many = getattr(A_of_k, "many", None)
    if getattr(many, "scalar", None) is not A_of_k:
        many = None          # not this function's own (functools.wraps copies a wrapped function's .many)

    def A_at(k):
        if many is None:
            return np.stack([_A_one(A_of_k, kk, m) for kk in k])
        return _A_many(many, k, m)

    def p_squared(k, U):
        return np.linalg.eigvals(-Minv @ (system.K - system.nu * (U**2)[:, None, None] * A_at(k)))

    speeds = np.asarray(speeds, dtype=float)
    with np.errstate(over="ignore"):
        scale = system.nu * speeds**2
    if not np.all(np.isfinite(scale)):
        raise ArgumentValueError(f"U: nu U^2 overflows at U = {speeds[~np.isfinite(scale)][0]:.3g}; give speeds "
                                 "of a size the aerodynamic matrix can be scaled by")
    out = np.empty((speeds.size, m), complex)
    for start in range(0, speeds.size, PK_CHUNK):      # memory bounded however many speeds
        U = np.repeat(speeds[start:start + PK_CHUNK], m)
        rank, w = np.tile(np.arange(m), U.size // m), np.tile(w0, U.size // m)
        out[start:start + PK_CHUNK] = _pk_modes(p_squared, U, rank, w, tol, max_iter).reshape(-1, m)
    return out


#: Speeds iterated at once by the p-k solution (a few hundred kB of work arrays for the wing's three modes).
PK_CHUNK = 1024


def _A_one(A_of_k, k: float, m: int) -> np.ndarray:
    """A_of_k(k) as a finite m x m matrix, else an error naming A_of_k, k and what it returned."""
    try:
        value = A_of_k(k)
    except (ArgumentTypeError, ArgumentValueError):
        raise
    except Exception as exc:  # the caller's function: say where its error came from
        raise ArgumentValueError(f"A_of_k raised {type(exc).__name__} at k = {k:.6g}: {_v.show(str(exc), 200)}"
                                 ) from exc
    if isinstance(value, (str, bytes)) or value is None:
        raise ArgumentTypeError(f"A_of_k must return a {m} x {m} matrix of numbers; at k = {k:.6g} it "
                                f"returned {_v.show(value)}")
    try:
        a = np.asarray(value)
    except Exception:  # ragged
        a = np.asarray(None)
    if a.dtype.kind not in "biufc":
        raise ArgumentTypeError(f"A_of_k must return a {m} x {m} matrix of numbers; at k = {k:.6g} it "
                                f"returned {_v.show(value)}")
    if a.shape != (m, m):
        raise ArgumentValueError(f"A_of_k must return a {m} x {m} matrix (the structure's modes); at "
                                 f"k = {k:.6g} it returned shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ArgumentValueError(f"A_of_k returned NaN or infinity at k = {k:.6g}: {_v.show(value)}")
    return a


def _A_many(many, k, m: int) -> np.ndarray:
    """many(k) for an array k: (len(k), m, m) finite numbers, else an error naming A_of_k.many."""
    try:
        a = np.asarray(many(k))
    except (ArgumentTypeError, ArgumentValueError):
        raise
    except Exception as exc:
        raise ArgumentValueError(f"A_of_k.many raised {type(exc).__name__}: {_v.show(str(exc), 200)}") from exc
    if a.dtype.kind not in "biufc" or a.shape != (len(k), m, m) or not np.all(np.isfinite(a)):
        raise ArgumentValueError(f"A_of_k.many must return {len(k)} finite {m} x {m} matrices for {len(k)} "
                                 f"values of k; it returned {_v.show(a)}")
    return a


def _pk_modes(p_squared, U, rank, w, tol, max_iter):
    """The fixed points p = (the rank-th lowest-frequency root at k = Im(p) / U), each from p = j w, for
    arrays U, rank, w of one (speed, mode) pair each; p_squared(k, U): the m values of p^2 at each pair's
    k and U, (len, m).

    Each step takes the root at the k of the last root (the p-k iteration); from the second step on, k is
    the secant's zero of Im(p(k)) / U - k, or MAX_SECANT plain steps towards it where it is farther
    (about 5 roots to 1e-10 instead of 12: the iteration's own steps shrink by a steady ratio).  A pair
    that has converged is left as it is, so each pair's root is the one it would have alone."""
    p = 1j * w.astype(complex)
    k = np.maximum(w, 1e-8) / U
    k_last, step_last = np.zeros_like(k), np.full_like(k, np.nan)
    active = np.arange(U.size)
    for _ in range(max_iter):
        if active.size == 0:
            break
        cand = np.sqrt(p_squared(k[active], U[active]).astype(complex))
        cand = np.where(cand.imag < 0, -cand, cand)
        order = np.lexsort((cand.real, cand.imag), axis=-1)
        new = np.take_along_axis(cand, order, axis=-1)[np.arange(active.size), rank[active]]
        old = p[active]
        done = np.abs(new - old) < tol * np.maximum(1.0, np.abs(old))
        p[active] = new
        go = active[~done]
        if go.size == 0:
            break
        kg, new_go = k[go], p[go]
        step = np.maximum(np.abs(new_go.imag), 1e-8) / U[go] - kg         # the plain p-k step from k
        k_next = kg + step
        with np.errstate(divide="ignore", invalid="ignore"):
            secant = kg - step * (kg - k_last[go]) / (step - step_last[go])
        # at most MAX_SECANT plain steps: a slowly contracting iteration (ratio near 1) gets that many at once
        secant = kg + np.clip(secant - kg, -MAX_SECANT * np.abs(step), MAX_SECANT * np.abs(step))
        take = ~np.isnan(step_last[go]) & (step != step_last[go]) & (secant > 0)
        k_next = np.where(take, secant, k_next)
        k_last[go], step_last[go], k[go] = kg, step, k_next
        active = go
    return p


#: The longest secant step `_pk_modes` takes, in plain p-k steps (a longer one could leave the branch).
MAX_SECANT = 10.0


def _followed(rows) -> np.ndarray:
    """The rows of roots, each reordered to match the row before one to one (the nearest in all)."""
    for n in range(1, len(rows)):
        _, order = linear_sum_assignment(np.abs(rows[n - 1][:, None] - rows[n][None, :]))
        rows[n] = rows[n][order]
    return np.array(rows)


#: The largest speed scan that a flutter search accepts (each point is an eigenvalue problem).
MAX_SCAN = 100_000


def _speeds(speeds) -> np.ndarray:
    speeds = np.atleast_1d(_v.real_array("speeds", speeds))
    if speeds.ndim != 1 or np.any(speeds <= 0):
        raise ArgumentValueError(f"speeds must be a 1-D array of positive speeds; got {_v.show(speeds)}")
    return speeds


def _state_space_many(system, model, speeds) -> np.ndarray:
    """`system.state_space_roots(model, U)` at each of `speeds` (checked positive), (n, 2m + N): one stack
    of state matrices (`state_matrix` with a stiffness for each speed) and its eigenvalues in one call:
    the same numbers, bit for bit (LAPACK solves each matrix of a stack as it solves one), about ten
    times faster."""
    if speeds.size == 0:
        return np.empty((0, 2 * system.M.shape[0] + model.order), complex)
    stack = state_matrix(model, system.M, nu=system.nu, stiffness=system.K / (speeds**2)[:, None, None])
    return speeds[:, None] * np.linalg.eigvals(stack)


def _solved_once(roots_of_U, solved=None):
    """roots_of_U, remembering each speed's roots (a sweep asks for the scan's speeds twice); solved: the
    roots already known, {speed: roots}."""
    solved = {} if solved is None else solved

    def roots(U):
        if U not in solved:
            solved[U] = roots_of_U(U)
        return solved[U]
    return roots


def _scan(U_max, n_scan) -> np.ndarray:
    """The speeds a flutter search scans: n_scan equally spaced up to U_max."""
    U_max = _v.positive("U_max", U_max)
    n_scan = _v.integer("n_scan", n_scan, minimum=2, maximum=MAX_SCAN)
    return np.linspace(U_max / n_scan, U_max, n_scan)


def _growth(roots) -> float:
    """The largest real part of `roots`; -inf where there are none (the state equation at a speed where no
    root is oscillatory: none can flutter there)."""
    return float(np.max(roots.real)) if roots.size else -np.inf


def _boundary(roots_of_U, U_max, n_scan, method, scan=None) -> FlutterResult:
    """The lowest speed of the scan's first crossing of zero growth, refined by Brent's method; scan(Us): the
    roots at all the scan's speeds at once (default: roots_of_U at each)."""
    Us = _scan(U_max, n_scan)
    U_max = float(Us[-1])
    searched = (float(Us[0]), float(U_max))
    growth = np.array([_growth(r) for r in (scan(Us) if scan is not None else [roots_of_U(U) for U in Us])])
    if growth[0] >= 0:
        # unstable from the lowest speed on: there is no boundary to cross (not "no flutter")
        raise ArgumentValueError(f"the system is unstable already at U = {Us[0]:.3g} (largest growth rate "
                                 f"{growth[0]:.3g}, {method}): is K positive definite? There is no flutter "
                                 "boundary to find")
    crossing = np.flatnonzero((growth[:-1] < 0) & (growth[1:] >= 0))
    if crossing.size == 0:
        return NoFlutter(method, searched)
    lo, hi = float(Us[crossing[0]]), float(Us[crossing[0] + 1])
    if growth[crossing[0] + 1] == 0:
        U = hi
    else:
        # Brent's method keeps the scan's bracket, as bisection would, and reaches 1e-12 of U in about 8 root
        # solves instead of bisection's 35 (the growth rate is smooth between two scan points; each solve is
        # an eigenvalue problem, for p-k an iteration): a slider at a new value redraws in half the time.
        # Where no root is oscillatory (-inf) it takes -1: only the sign keeps the bracket.
        U = brentq(lambda u: max(_growth(roots_of_U(u)), -1.0), lo, hi, xtol=1e-12 * hi, rtol=1e-12)
    r = roots_of_U(U)
    if not r.size:                       # the crossing's stable side, where no root is oscillatory yet
        r = roots_of_U(hi)
    crit = r[np.argmax(r.real)]
    return FlutterPoint(speed=float(U), frequency=float(abs(crit.imag)), method=method, searched=searched)


def interpolate_A(k_grid, A):
    """A function k -> A(k), interpolating tabulated A (len(k_grid), m, m) linearly in log k
    (real and imaginary parts), for p-k with a harmonic "vortex method" A(k)."""
    k_grid = _v.real_array("k_grid", k_grid)
    A = np.asarray(A)
    if A.dtype.kind not in "biufc":
        raise ArgumentTypeError(f"A must be an array of (complex) numbers; got {_v.show(A)}")
    if not np.all(np.isfinite(A)):
        raise ArgumentValueError(f"A must be finite; got {_v.show(A)}")
    if k_grid.ndim != 1 or A.shape[0] != k_grid.size or np.any(np.diff(k_grid) <= 0) or k_grid[0] <= 0:
        raise ArgumentValueError("k_grid must be increasing and positive, with one A(k) per value")
    logk = np.log(k_grid)
    A = A.astype(complex)

    def A_of_k(k):
        # one interval and one weight for every entry (a p-k search calls this thousands of times)
        lk = float(np.log(np.clip(k, k_grid[0], k_grid[-1])))
        if k_grid.size == 1:
            return A[0].copy()
        n = min(max(int(np.searchsorted(logk, lk, side="right")) - 1, 0), k_grid.size - 2)
        w = (lk - logk[n]) / (logk[n + 1] - logk[n])
        return (1 - w) * A[n] + w * A[n + 1]

    def many(k):
        # A_of_k at each of the array k, (len(k), m, m): what the p-k iteration calls for all its modes at once
        lk = np.log(np.clip(np.atleast_1d(np.asarray(k, dtype=float)), k_grid[0], k_grid[-1]))
        if k_grid.size == 1:
            return np.repeat(A[:1], lk.size, axis=0)
        n = np.clip(np.searchsorted(logk, lk, side="right") - 1, 0, k_grid.size - 2)
        w = ((lk - logk[n]) / (logk[n + 1] - logk[n]))[:, None, None]
        return (1 - w) * A[n] + w * A[n + 1]

    A_of_k.many, many.scalar = many, A_of_k
    return A_of_k
