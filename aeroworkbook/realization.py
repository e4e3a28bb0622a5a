"""Minimal partial realization of the memory kernel from its Markov parameters.

The augmented system of Eq. (14),

    z' = F z + G q,    f_memo = H z,

is fitted to the memory kernel Phi(t) by matching the Markov parameters of Eq. (17),
H F^n G = Phi^(n)(0+), n = 0 .. 2p-1.  With the block Hankel matrices S0, S1 of Eq. (18)
the triplet is F = S0^-1 S1, G = E_m^T, H = E_m S0 (Eqs. 19-20).  The static condition,
Eq. (28) with Eq. (29) dropped, realizes the shifted sequence (-int Phi, Phi(0), ...) and
replaces H by H F.  Where S0 loses rank (the paper's footnote), `svd_realization` truncates
to the numerical rank (Ho and Kalman's algorithm).
"""

from __future__ import annotations

import operator
import warnings

import numpy as np

__all__ = [
    "IllConditionedWarning",
    "required_markov",
    "markov_sequence",
    "hankel",
    "transition_matrix",
    "hankel_singular_values",
    "partial_realization",
    "svd_realization",
    "static_condition",
    "diagonalize",
]

#: S0 is called ill-conditioned when cond(S0) times the data's relative precision exceeds this:
#: the relative error of the realized triplet may then exceed about 1 %.
ILL_CONDITIONED = 1e-2


class IllConditionedWarning(UserWarning):
    """The Hankel matrix S0 (or an eigenvector matrix) is ill-conditioned for the data's precision."""


def check_order(p) -> int:
    """p must be a non-negative integer (the degree of approximation of Eq. 17)."""
    if isinstance(p, bool):
        raise ValueError(f"p must be a non-negative integer; got {p!r}")
    try:
        p_int = operator.index(p)
    except TypeError:
        if isinstance(p, float) and float(p).is_integer():
            p_int = int(p)
        else:
            raise ValueError(f"p must be a non-negative integer; got {p!r}") from None
    if p_int < 0:
        raise ValueError(f"p must be a non-negative integer (p = 0 is the nonmemory model); got {p!r}")
    return p_int


def required_markov(p: int, static: bool) -> int:
    """How many Markov parameters Phi^(n)(0+) a model of degree p needs.

    Eq. (17) uses Phi(0) .. Phi^(2p-1)(0+): 2p of them.  With the static condition,
    Eq. (28) replaces the last one, Eq. (29): 2p - 1 of them plus -int Phi dt.
    """
    p = check_order(p)
    if p == 0:
        return 0
    return 2 * p - 1 if static else 2 * p


def markov_sequence(data, p: int, static: bool = False) -> np.ndarray:
    """The 2p blocks that the Hankel matrices of Eq. (18) are built from, shape (2p, m, m).

    Without the static condition: Phi(0), Phi'(0+), ..., Phi^(2p-1)(0+), Eq. (17).
    With it: -int Phi dt, Phi(0), ..., Phi^(2p-2)(0+), Eqs. (28) and (29),
    the sequence shifted by one so that its first member is H F^-1 G.
    """
    p = check_order(p)
    need = required_markov(p, static)
    if data.n_markov < need:
        listed = ", ".join(f"Phi^({n})" for n in range(need)) if need <= 6 else f"Phi^(0) .. Phi^({need - 1})"
        raise ValueError(
            f"p = {p}{' with the static condition' if static else ''} needs {need} Markov parameters "
            f"({listed}); the data hold {data.n_markov}: use p <= "
            f"{max_order(data.n_markov, static)}, or supply more Markov parameters"
        )
    if static:
        if data.minus_int_phi is None:
            raise ValueError("the static condition (28) needs -int Phi dt: the data have minus_int_phi = None")
        return np.concatenate([data.minus_int_phi[None], data.markov[:need]])
    return np.array(data.markov[:need])


def max_order(n_markov: int, static: bool) -> int:
    """The largest p that n_markov Markov parameters support."""
    return (n_markov + 1) // 2 if static else n_markov // 2


def hankel(seq, p: int, shift: int = 0) -> np.ndarray:
    """Block Hankel matrix of Eq. (18), mp x mp: block (r, c) is seq[r + c + shift].

    shift = 0 gives S0 (Phi_0 .. Phi_{2p-2}), shift = 1 gives S1 (Phi_1 .. Phi_{2p-1}).
    seq has shape (n, m, m), or (..., n, m, m) for a batch of sequences.
    """
    seq = np.asarray(seq, dtype=float)
    p = check_order(p)
    if seq.shape[-3] < 2 * p - 1 + shift:
        raise ValueError(
            f"a {p}-block Hankel matrix with shift {shift} needs {2 * p - 1 + shift} blocks; got {seq.shape[-3]}")
    m = seq.shape[-1]
    if p == 0:
        return np.zeros((*seq.shape[:-3], 0, 0))
    rows = [np.concatenate([seq[..., r + c + shift, :, :] for c in range(p)], axis=-1) for r in range(p)]
    return np.concatenate(rows, axis=-2).reshape(*seq.shape[:-3], m * p, m * p)


def transition_matrix(seq, p: int) -> np.ndarray:
    """F = S0^-1 S1 of Eq. (19); seq may be a batch (..., 2p, m, m)."""
    return np.linalg.solve(hankel(seq, p, 0), hankel(seq, p, 1))


def hankel_singular_values(seq, p: int) -> np.ndarray:
    """Singular values of S0 (Eq. 18), largest first: the numerical rank and the conditioning of the data."""
    return np.linalg.svd(hankel(seq, p), compute_uv=False)


def _empty_triplet(m: int):
    return np.zeros((0, 0)), np.zeros((0, m)), np.zeros((m, 0))


def partial_realization(seq, p: int, precision: float = float(np.finfo(float).eps)):
    """Triplet (F, G, H) of Eqs. (19)-(20) from the 2p blocks seq, and cond(S0).

    F = S0^-1 S1, G = E_m^T, H = E_m S0, with E_m = [I_m, 0] (Eq. 20).  Then H F^n G = seq[n]
    for n = 0 .. 2p-1.  Raises ValueError if S0 is singular, and warns (IllConditionedWarning,
    with the condition number) when cond(S0) * precision > 1e-2.
    """
    seq = np.asarray(seq, dtype=float)
    p = check_order(p)
    m = seq.shape[1]
    if p == 0:
        return (*_empty_triplet(m), 1.0)
    S0 = hankel(seq, p, 0)
    sv = np.linalg.svd(S0, compute_uv=False)
    cond = np.inf if sv[-1] == 0 else sv[0] / sv[-1]
    if not np.isfinite(cond) or cond > 1 / (m * p * np.finfo(float).eps):
        raise ValueError(
            f"the Hankel matrix S0 ({m * p} x {m * p}) is singular (cond = {cond:.3g}, singular values "
            f"{np.array2string(sv, precision=3)}): the assumption below Eq. (18) fails. "
            "Use method='svd' to realize at the numerical rank, or lower p"
        )
    if cond * precision > ILL_CONDITIONED:
        warnings.warn(
            f"S0 is ill-conditioned: cond(S0) = {cond:.3g} for p = {p}; data of relative precision "
            f"{precision:.1g} allow a relative error in F of up to about cond x precision = {cond * precision:.2g}. "
            "See aeroworkbook.rounding.pole_spread, or method='svd'",
            IllConditionedWarning,
            stacklevel=3,
        )
    F = transition_matrix(seq, p)
    G = np.eye(m * p)[:, :m]
    H = S0[:m, :].copy()
    return F, G, H, cond


def svd_realization(seq, p: int, rank: int | None = None, rtol: float | None = None):
    """Ho-Kalman realization at the numerical rank of S0: (F, G, H, singular values).

    S0 = U S V^T is truncated to its r largest singular values (r = rank, or the count above
    rtol * s_max; rtol defaults to mp * eps).  Then F = S_r^-1/2 U_r^T S1 V_r S_r^-1/2,
    G = first m columns of S_r^1/2 V_r^T, H = first m rows of U_r S_r^1/2.  At full rank this is
    a similarity transform of Eq. (19); below it, the Markov parameters are matched in the
    least-squares sense that the truncation implies.
    """
    seq = np.asarray(seq, dtype=float)
    p = check_order(p)
    m = seq.shape[1]
    if p == 0:
        return (*_empty_triplet(m), np.zeros(0))
    S0 = hankel(seq, p, 0)
    S1 = hankel(seq, p, 1)
    U, s, Vt = np.linalg.svd(S0)
    if rank is None:
        tol = (m * p * np.finfo(float).eps) if rtol is None else float(rtol)
        if not (np.isfinite(tol) and tol >= 0):
            raise ValueError(f"rtol must be a non-negative number; got {rtol!r}")
        rank = int(np.sum(s > tol * s[0])) if s[0] > 0 else 0
    else:
        rank = check_order(rank)
        if rank > m * p:
            raise ValueError(f"rank must be at most m p = {m * p}; got {rank}")
    if rank == 0:
        raise ValueError(f"S0 has numerical rank 0 (singular values {s}): the Markov parameters are zero")
    r = rank
    sq = np.sqrt(s[:r])
    Ur = U[:, :r]
    Vr = Vt[:r, :].T
    F = (Ur.T @ S1 @ Vr) / sq[:, None] / sq[None, :]
    G = (sq[:, None] * Vt[:r, :])[:, :m]
    H = (Ur * sq[None, :])[:m, :]
    return F, G, H, s


def static_condition(F, G, H_shifted):
    """H = H' F (the paper's "replacing H with H F^-1" applied to the shifted realization).

    If (F, G, H') realizes (-int Phi, Phi_0, ..., Phi_{2p-2}), then (F, G, H' F) has
    H F^-1 G = -int Phi, Eq. (28), and H F^n G = Phi_n for n = 0 .. 2p-2: Eq. (17) without Eq. (29).
    """
    return H_shifted @ F


def diagonalize(F, G, H):
    """Diagonal triplet of Eq. (31): F = diag(lambda), G^T = [g_1 .. g_N], H = [h_1 .. h_N].

    Returns (lam, Gd, Hd) with lam (N,), Gd (N, m) whose rows are g_i, Hd (m, N) whose columns
    are h_i, so that Hd diag(lam)^n Gd = H F^n G.  The paper's normalisation: each h_i has
    unit Euclidean norm and a real, non-negative first nonzero entry (the paper leaves the sign
    free); poles are ordered by decreasing real part, and within a conjugate pair the member
    with positive imaginary part comes first.
    """
    F = np.asarray(F, dtype=float)
    N = F.shape[0]
    if N == 0:
        return np.zeros(0, complex), np.zeros((0, np.shape(G)[1]), complex), np.zeros((np.shape(H)[0], 0), complex)
    lam, V = np.linalg.eig(F)
    cond_v = np.linalg.cond(V)
    if not np.isfinite(cond_v) or cond_v > 1e8:
        warnings.warn(
            f"F is close to defective (eigenvector matrix condition number {cond_v:.3g}): the diagonal "
            "form (31) is ill-determined although the triplet itself is fine",
            IllConditionedWarning,
            stacklevel=2,
        )
    Hd = np.asarray(H) @ V
    Gd = np.linalg.solve(V, np.asarray(G, dtype=complex))
    for i in range(N):
        col = Hd[:, i]
        norm = np.linalg.norm(col)
        if norm == 0:
            continue
        nz = np.flatnonzero(np.abs(col) > 1e-14 * norm)[0]
        alpha = np.conj(col[nz]) / abs(col[nz]) / norm
        Hd[:, i] = col * alpha
        Gd[i, :] = Gd[i, :] / alpha
    # Exact conjugate symmetry where a pair is complex, exactly real where a pole is real.
    real_pole = np.abs(lam.imag) <= 1e-12 * np.maximum(1.0, np.abs(lam))
    lam = np.where(real_pole, lam.real, lam)
    Hd[:, real_pole] = Hd[:, real_pole].real
    Gd[real_pole, :] = Gd[real_pole, :].real
    order = np.lexsort((-lam.imag, -lam.real))
    return lam[order], Gd[order, :], Hd[:, order]
