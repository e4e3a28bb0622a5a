"""FiniteStateModel: frequency response (24), asymptotic series (25), scipy hand-off, p = 0."""

import warnings

import numpy as np
import pytest
from conftest import quiet_build

import aeroworkbook as aw


def scalar_data(markov, minus_int=None):
    z = np.zeros((1, 1))
    return aw.AeroData(z - 1, z + 0.5, z + 2, markov=np.reshape(markov, (-1, 1, 1)),
                       minus_int_phi=None if minus_int is None else [[minus_int]])


def test_first_order_lag():
    """Phi(t) = c e^{-a t}: p = 1 gives exactly c / (jk + a)."""
    a, c = 0.3, 0.7
    data = scalar_data([c * (-a) ** n for n in range(2)])
    model = aw.build_model(data, 1)
    np.testing.assert_allclose(model.poles(), [-a])
    k = np.array([0.0, 0.1, 1.0, 10.0])
    np.testing.assert_allclose(model.memory_response(k)[:, 0, 0], c / (1j * k + a), rtol=1e-12)
    full = -(k**2) * -1 + 1j * k * 0.5 + 2 + c / (1j * k + a)
    np.testing.assert_allclose(model.frequency_response(k)[:, 0, 0], full, rtol=1e-12)


def test_p0_is_nonmemory(table1):
    model = aw.build_model(table1, 0)
    assert model.order == 0 and model.is_stable() and model.poles().size == 0
    k = np.array([0.1, 1.0])
    np.testing.assert_allclose(model.frequency_response(k), table1.nonmemory_response(k))
    np.testing.assert_array_equal(model.memory_response(k), 0)
    assert "0th order" in model.name
    ss = model.to_scipy()          # no states, zero output: the interface holds for N = 0 too
    assert (ss.A.shape, ss.B.shape, ss.C.shape) == ((0, 0), (0, 3), (3, 0))
    np.testing.assert_array_equal(ss.D, 0)


@pytest.mark.parametrize("p,static", [(1, False), (2, False), (2, True)])
def test_asymptotic_series_order_eq25(table1, p, static):
    """A_model - series truncated after n terms falls like k^-(n+1) (Eq. 25)."""
    model = quiet_build(table1, p, static)
    k = np.array([20.0, 40.0])  # large enough for the next term to dominate, small enough for round-off
    for n in (1, 2, 3):
        err = np.abs(model.frequency_response(k) - model.asymptotic_series(k, n)).max(axis=(1, 2))
        assert err[0] / err[1] == pytest.approx(2.0 ** (n + 1), rel=0.05)


@pytest.mark.parametrize("p,static", [(1, False), (2, False), (1, True), (2, True)])
def test_model_matches_exact_series_to_claimed_order(table1, p, static):
    """The model's series agrees with the data's Eq. (23) through (jk)^-2p (no static) or (jk)^-(2p-1)."""
    model = quiet_build(table1, p, static)
    n_match = 2 * p - (1 if static else 0)
    for n in range(n_match):
        np.testing.assert_allclose(model.markov(n), table1.markov[n], atol=1e-9)
    k = np.array([50.0])
    diff = model.asymptotic_series(k, n_match) - table1.asymptotic_series(k, n_match)
    assert np.abs(diff).max() < 1e-9


def test_to_scipy_weighting_pattern_eq16(table1):
    """scipy's impulse response of the memory part is H exp(F t) G, the weighting pattern of Eq. (16)."""
    from scipy import signal
    from scipy.linalg import expm

    model = quiet_build(table1, 2)
    ss = model.to_scipy()
    np.testing.assert_array_equal(ss.A, model.F)
    t = np.linspace(0, 4, 9)
    for j in range(3):
        _, y = signal.impulse((ss.A, ss.B[:, [j]], ss.C, ss.D[:, [j]]), T=t)
        expected = np.array([model.H @ expm(model.F * tt) @ model.G[:, j] for tt in t])
        np.testing.assert_allclose(y, expected, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(expected[0], table1.markov[0][:, 2], atol=1e-9)  # H G = Phi(0)


def test_repr_and_name(table1):
    model = quiet_build(table1, 1, True)
    assert "3rd order, static condition" in repr(model)
    assert "stable = False" in repr(model)


def test_markov_minus_one_needs_nonsingular(table1):
    data = scalar_data([0.0, 0.0])
    with pytest.raises(ValueError, match="singular"):
        aw.build_model(data, 1)


def test_warning_only_once_per_build(table1):
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        aw.build_model(table1, 1)
    assert len(rec) == 1 and issubclass(rec[0].category, aw.IllConditionedWarning)
