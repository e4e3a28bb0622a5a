"""Partial realization against systems we know: Eqs. (17)-(20), (28)-(29), (31), the SVD path."""

import warnings

import numpy as np
import pytest
from conftest import random_stable_system

import aeroworkbook as aw
from aeroworkbook import realization as r


def data_from_system(F, G, H, n_markov, static=True):
    m = G.shape[1]
    markov = [H @ np.linalg.matrix_power(F, n) @ G for n in range(n_markov)]
    mip = H @ np.linalg.solve(F, G) if static else None
    z = np.zeros((m, m))
    return aw.AeroData(z, z, z, markov=markov, minus_int_phi=mip)


def test_hankel_layout_eq18():
    seq = np.arange(4)[:, None, None] * np.ones((4, 1, 1))
    np.testing.assert_array_equal(r.hankel(seq, 2, 0), [[0, 1], [1, 2]])
    np.testing.assert_array_equal(r.hankel(seq, 2, 1), [[1, 2], [2, 3]])


def test_p1_is_phi0_inverse_phi1(table1):
    with pytest.warns(aw.IllConditionedWarning):
        model = aw.build_model(table1, 1)
    np.testing.assert_allclose(model.F, np.linalg.solve(table1.markov[0], table1.markov[1]), rtol=1e-12)
    np.testing.assert_array_equal(model.G, np.eye(3))
    np.testing.assert_array_equal(model.H, table1.markov[0])


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_recovers_a_known_system(seed):
    """Markov parameters of a stable order-mp system realize back to its poles and transfer function."""
    rng = np.random.default_rng(seed)
    m, p = 2, 3
    F, G, H = random_stable_system(rng, m * p, m)
    data = data_from_system(F, G, H, 2 * p)
    model = aw.build_model(data, p)
    np.testing.assert_allclose(np.sort_complex(model.poles()), np.sort_complex(np.linalg.eigvals(F)), rtol=1e-7)
    k = np.logspace(-2, 1, 7)
    exact = np.array([H @ np.linalg.solve(1j * kk * np.eye(m * p) - F, G) for kk in k])
    np.testing.assert_allclose(model.memory_response(k), exact, rtol=1e-7, atol=1e-9)
    # With the static condition (Eqs. 28-29) the same system is recovered too.
    stat = aw.build_model(data, p, static=True)
    np.testing.assert_allclose(stat.memory_response(k), exact, rtol=1e-7, atol=1e-9)
    np.testing.assert_allclose(stat.markov(-1), data.minus_int_phi, rtol=1e-9)


def test_svd_equals_hankel_at_full_rank():
    rng = np.random.default_rng(3)
    F, G, H = random_stable_system(rng, 6, 3)
    data = data_from_system(F, G, H, 4)
    a = aw.build_model(data, 2)
    b = aw.build_model(data, 2, method="svd")
    assert b.order == 6
    np.testing.assert_allclose(np.sort_complex(a.poles()), np.sort_complex(b.poles()), rtol=1e-8)
    for n in range(4):
        np.testing.assert_allclose(b.markov(n), data.markov[n], atol=1e-10)
    assert b.hankel_sv.shape == (6,)


def test_rank_loss_footnote():
    """Data of an order-2 system with m = 3: S0 (3 x 3 at p = 1) is singular; the SVD path works."""
    rng = np.random.default_rng(4)
    F, G, H = random_stable_system(rng, 2, 3)
    data = data_from_system(F, G, H, 4)
    with pytest.raises(ValueError, match="singular"):
        aw.build_model(data, 1)
    model = aw.build_model(data, 2, method="svd", rtol=1e-10)
    assert model.order == 2
    np.testing.assert_allclose(np.sort_complex(model.poles()), np.sort_complex(np.linalg.eigvals(F)), rtol=1e-8)
    for n in range(4):
        np.testing.assert_allclose(model.markov(n), data.markov[n], atol=1e-10)
    assert model.hankel_sv[2] < 1e-12 * model.hankel_sv[0]


def test_ill_conditioned_warning_names_condition_number(table1):
    message = r"p = 2: cond\(S0\) = 1\.7e\+05 \(balanced per mode\).*off by more than 100 %"
    with pytest.warns(aw.IllConditionedWarning, match=message):
        aw.build_model(table1, 2)
    exact = table1.replace(precision=1e-16)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        aw.build_model(exact, 2)  # the same matrix is fine for data exact to machine precision


def test_diagonal_normalisation(table1):
    with pytest.warns(aw.IllConditionedWarning):
        model = aw.build_model(table1, 2, static=True)
    lam, g, h = model.diagonal()
    np.testing.assert_allclose(np.linalg.norm(h, axis=0), 1.0, rtol=1e-12)
    assert np.all(np.abs(h[0].imag) < 1e-14) and np.all(h[0].real >= 0)
    assert np.all(np.diff(lam.real) <= 1e-12)
    for n in range(-1, 3):
        np.testing.assert_allclose((h * lam**n) @ g, model.markov(n), atol=1e-10)


def test_static_condition_is_exact_at_k0(table1):
    with pytest.warns(aw.IllConditionedWarning):
        model = aw.build_model(table1, 2, static=True)
    np.testing.assert_allclose(model.frequency_response([0.0])[0], table1.steady(), atol=1e-10)
    np.testing.assert_allclose(model.steady(), table1.steady(), atol=1e-10)


def test_required_markov_counts():
    assert [r.required_markov(p, False) for p in range(4)] == [0, 2, 4, 6]
    assert [r.required_markov(p, True) for p in range(4)] == [0, 1, 3, 5]
    assert r.max_order(4, False) == 2 and r.max_order(4, True) == 2 and r.max_order(5, True) == 3


def test_pole_errors_follow_the_order_of_the_models_poles(table1):
    """pole_error[i] belongs to model.poles()[i]: for Table 1 at p = 1 the complex pair (first in
    poles(), by decreasing real part) shares one error and the real pole at -4.5 has its own."""
    from conftest import quiet_build

    model = quiet_build(table1, 1)
    poles, err = model.poles(), model.conditioning.pole_error
    assert poles[0].imag > 0 and poles[1] == np.conj(poles[0]) and poles[2].imag == 0
    assert err[0] == pytest.approx(err[1], rel=1e-12)
    assert abs(err[2] - err[0]) > 0.1 * err[0]
    spread = aw.rounding.pole_spread(table1, 1, n_samples=400)
    # the real pole moves most over the rounding box too (the spread's order is also that of poles())
    assert np.argmax(spread.relative_spread()) == np.argmax(err) == 2
