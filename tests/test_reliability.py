"""No silent wrong results: one test per finding of the reliability review, named after it."""

import numpy as np
import pytest
from scipy.linalg import expm

import aeroworkbook as aw


def scalar(markov):
    z = np.zeros((1, 1))
    return aw.AeroData(z, z, z, np.reshape(markov, (-1, 1, 1)))


# 1. A defective F (a repeated pole): Phi(t) = t e^-t has Markov parameters 0, 1, -2, 3 (n (-1)^(n-1)).
def test_defective_F_weighting_pattern_step_and_t2_response_exact():
    model = aw.build_model(scalar([0.0, 1.0, -2.0, 3.0]), 2)
    np.testing.assert_allclose(model.poles(), [-1, -1], atol=1e-7)        # a double pole, one eigenvector
    t = np.array([0.0, 0.5, 1.0, 2.0, 5.0])
    np.testing.assert_allclose(model.weighting_pattern(t)[:, 0, 0], t * np.exp(-t), rtol=1e-12, atol=1e-15)
    # int_0^t s e^-s ds = 1 - (1 + t) e^-t
    np.testing.assert_allclose(model.memory_step_response(t)[:, 0, 0], 1 - (1 + t) * np.exp(-t),
                               rtol=1e-12, atol=1e-15)
    # int_0^t (t - s) e^-(t-s) s^2/2 ds: the inverse Laplace transform of 1 / (s^3 (s + 1)^2)
    exact = 3 - 2 * t + t**2 / 2 - (3 + t) * np.exp(-t)
    np.testing.assert_allclose(model.response_to_t2(t)[:, 0, 0], exact, rtol=1e-10, atol=1e-14)


@pytest.mark.parametrize("delta", [1e-4, 1e-7, 1e-10])
def test_near_defective_F_weighting_pattern(delta):
    """Phi(t) = (e^-t - e^-(1 + delta) t) / delta: two poles delta apart, eigenvectors nearly parallel."""
    n = np.arange(4)
    markov = ((-1.0) ** n - (-(1 + delta)) ** n) / delta
    model = aw.build_model(scalar(markov), 2)
    t = np.linspace(0, 6, 13)
    exact = np.exp(-t) * -np.expm1(-delta * t) / delta
    # The Markov parameters themselves carry a relative error of about eps / delta.
    tol = max(1e-12, 10 * np.finfo(float).eps / delta)
    np.testing.assert_allclose(model.weighting_pattern(t)[:, 0, 0], exact, rtol=tol, atol=tol * 1e-3)
    F, G, H = model.F, model.G, model.H
    step = [(H @ np.linalg.solve(F, expm(F * tt) - np.eye(2)) @ G)[0, 0] for tt in t]
    np.testing.assert_allclose(model.memory_step_response(t)[:, 0, 0], step, rtol=1e-6, atol=1e-12)


def test_defective_F_frequency_response():
    model = aw.build_model(scalar([0.0, 1.0, -2.0, 3.0]), 2)
    k = np.array([0.0, 0.3, 3.0])
    np.testing.assert_allclose(model.memory_response(k)[:, 0, 0], 1 / (1j * k + 1) ** 2, rtol=1e-12)


# 2. A huge p: a short message, no huge allocation.
@pytest.mark.parametrize("p", [10**7, 10**8, 10**18])
def test_huge_p_gives_a_short_message(table1, p):
    with pytest.raises(ValueError, match=r"Phi\^\(0\) \.\. Phi\^") as info:
        aw.build_model(table1, p)
    assert len(str(info.value)) < 300
