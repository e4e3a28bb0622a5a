"""The aeroelastic state equation: Eq. (2) for the structure with Eq. (15) for the aerodynamics.

    m_i q_i'' + m_i k_i^2 q_i = nu f_i                                   (2)
    f = A2 q'' + A1 q' + A0 q + H z,   z' = F z + G q                     (15)

With M = diag(m_i), K = diag(m_i k_i^2) the state x = (q, q', z) obeys x' = A x with
(M - nu A2) q'' = -(K - nu A0) q + nu A1 q' + nu H z.  Time is dimensionless (b / V), so
k_i = omega_i b / V: the structural frequencies fall as the airspeed rises.
"""

from __future__ import annotations

import numpy as np

from ..core import validation as _v
from ..core.errors import ArgumentValueError
from ..core.model import check_model

__all__ = ["state_matrix"]


def state_matrix(model, masses, k_modes=None, nu: float = 0.0, stiffness=None) -> np.ndarray:
    """A of x' = A x, x = (q, q', z), from Eqs. (2) and (15); shape (2m + N, 2m + N), or (n, 2m + N, 2m + N)
    for a stack of n stiffness matrices (a speed sweep: checked and built once, only K's block solved
    for each, the same numbers as one call per stiffness).

    masses: the generalized masses m_i (Eq. 3), or a full m x m mass matrix (coupled coordinates,
    e.g. the typical section); k_modes: the reduced natural frequencies k_i = omega_i b / V (then
    K = diag(m_i k_i^2)), or pass `stiffness`, the m x m stiffness matrix in the paper's time b / V;
    nu: the mass ratio rho b^3 / (2 reference mass) of the Nomenclature.
    """
    check_model(model)
    m = model.m
    M = _v.real_array("masses", masses)
    if M.ndim == 1:
        if M.shape != (m,):
            raise ArgumentValueError(f"masses need one value per mode ({m}); got shape {M.shape}")
        if np.any(M <= 0) or not np.all(np.isfinite(M)):
            raise ArgumentValueError(f"generalized masses must be positive and finite; got {M}")
        M = np.diag(M)
    elif M.shape != (m, m):
        raise ArgumentValueError(f"masses must be {m} values or an {m} x {m} mass matrix; got shape {M.shape}")
    if stiffness is None:
        if k_modes is None:
            raise ArgumentValueError("give k_modes (reduced natural frequencies) or a stiffness matrix")
        k_modes = _v.real_array("k_modes", k_modes)
        if k_modes.shape != (m,):
            raise ArgumentValueError(f"k_modes need one value per mode ({m}); got shape {k_modes.shape}")
        K = np.diag(np.diag(M) * k_modes**2)
    else:
        K = _v.real_array("stiffness", stiffness)
        if K.ndim not in (2, 3) or K.shape[-2:] != (m, m):
            raise ArgumentValueError(f"the stiffness matrix must be {m} x {m} (or a stack of them, n x {m} x {m}); "
                                     f"got shape {K.shape}")
    nu = _v.number("nu", nu)
    if nu < 0:
        raise ArgumentValueError(f"nu must be a non-negative mass ratio; got {nu!r}")
    Mt = M - nu * model.A2
    sv = np.linalg.svd(Mt, compute_uv=False)
    scale = max(np.linalg.norm(M, 2), nu * np.linalg.norm(model.A2, 2))      # what M - nu A2 is made of
    if not sv[-1] > 10 * m * np.finfo(float).eps * scale:
        raise ArgumentValueError(f"M - nu A2 is singular (singular values {np.array2string(sv, precision=3)}, with "
                         f"nu = {nu:g}): x' = A x does not exist, as q'' is not determined. Check the masses "
                         "(the virtual mass -nu A2 cancels them) or nu")
    N = model.order
    A = np.zeros(K.shape[:-2] + (2 * m + N, 2 * m + N))
    A[..., :m, m:2 * m] = np.eye(m)
    A[..., m:2 * m, :m] = np.linalg.solve(Mt, -(K - nu * model.A0))
    A[..., m:2 * m, m:2 * m] = np.linalg.solve(Mt, nu * model.A1)
    if N:
        A[..., m:2 * m, 2 * m:] = np.linalg.solve(Mt, nu * model.H)
        A[..., 2 * m:, :m] = model.G
        A[..., 2 * m:, 2 * m:] = model.F
    return A
