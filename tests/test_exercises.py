"""Every self-check accepts the right answer, rejects wrong ones with feedback that names the slip."""


import numpy as np
import pytest

import aeroworkbook as aw
from aeroworkbook import exercises as ex


def test_none_asks_for_an_answer():
    for check in (lambda a: ex.check_markov_count(2, False, a), ex.check_p1_poles, ex.check_static_gain,
                  ex.check_generalized_mass, ex.check_bending_steady_column, ex.check_added_mass_2d,
                  lambda a: ex.check_derivative_order(2, a), lambda a: ex.check_series_order(2, True, a),
                  ex.check_memory_limit, ex.check_steady_force, ex.check_stable_models,
                  lambda a: ex.check_wake_rows(10, a), ex.check_lift_slope_2d):
        fb = check(None)
        assert not fb and "replace None" in repr(fb)


def test_markov_count():
    assert ex.check_markov_count(3, False, 6)
    assert ex.check_markov_count(3, True, 5)
    assert "without the static condition" in repr(ex.check_markov_count(3, True, 6))
    assert "one block further" in repr(ex.check_markov_count(3, False, 5))
    assert not ex.check_markov_count(3, False, "six")


def test_p1_poles():
    d = aw.paper.table1()
    F = np.linalg.solve(d.markov[0], d.markov[1])
    assert ex.check_p1_poles(np.linalg.eigvals(F))
    assert "Phi'(0+) alone" in repr(ex.check_p1_poles(np.linalg.eigvals(d.markov[1])))
    assert "reciprocals" in repr(ex.check_p1_poles(1 / np.linalg.eigvals(F)))
    assert "3 poles" in repr(ex.check_p1_poles([-1.0]))


def test_static_gain():
    with pytest.warns(aw.IllConditionedWarning):
        m = aw.build_model(aw.paper.table1(), 2, static=True)
        plain = aw.build_model(aw.paper.table1(), 2)
    gain = m.H @ np.linalg.solve(m.F, m.G)
    assert ex.check_static_gain(gain)
    assert "the sign" in repr(ex.check_static_gain(-gain))
    assert "without the static condition" in repr(ex.check_static_gain(plain.H @ np.linalg.solve(plain.F, plain.G)))
    assert "shape" in repr(ex.check_static_gain(1.0))


def test_structure_checks():
    assert ex.check_generalized_mass(0.8**3 / 3 * 2.4)
    assert "squared" in repr(ex.check_generalized_mass(0.8**2 / 2 * 2.4))
    assert "3.6 <= y <= 6" in repr(ex.check_generalized_mass(0.8**3 / 3 * 6.0))
    assert ex.check_bending_steady_column([0, 0, 0])
    assert not ex.check_bending_steady_column([0, 1, 0])


def test_time_and_frequency_checks():
    assert ex.check_added_mass_2d(-2 * np.pi)
    assert "sign" in repr(ex.check_added_mass_2d(2 * np.pi))
    assert ex.check_derivative_order(2, 5)
    assert "third derivative" in repr(ex.check_derivative_order(2, 2))
    assert ex.check_series_order(2, True, 3) and ex.check_series_order(2, False, 4)
    assert "takes the place" in repr(ex.check_series_order(2, True, 4))
    t1 = aw.paper.table1()
    assert ex.check_memory_limit(t1.markov[0])
    assert "vanishes" in repr(ex.check_memory_limit(t1.markov[1]))
    assert "nonmemory" in repr(ex.check_memory_limit(t1.A0))


def test_static_and_lattice_checks():
    t1 = aw.paper.table1()
    assert ex.check_steady_force(t1.A0 - t1.minus_int_phi)
    assert "subtract" in repr(ex.check_steady_force(t1.A0 + t1.minus_int_phi))
    assert ex.check_stable_models(["2a", "2b", "2d"])
    assert "2c" in repr(ex.check_stable_models(["2a", "2b", "2c", "2d"]))
    assert "2d" in repr(ex.check_stable_models(["2a", "2b"]))
    assert ex.check_wake_rows(10, 9)
    assert "starting vortex" in repr(ex.check_wake_rows(10, 10))
    assert ex.check_lift_slope_2d(4 * np.pi)
    assert "per semichord" in repr(ex.check_lift_slope_2d(2 * np.pi))


@pytest.fixture(scope="module")
def example():
    data = aw.example.data()
    models = aw.example.models(data)
    k = np.logspace(-2, 1, 31)
    A_ref = aw.vlm.harmonic(aw.example.wing(), aw.modes.paper_modes(), k)
    return models, aw.example.error_table(models, data, k, A_ref)


def test_example_checks(example):
    models, rows = example
    best = min((r for r in rows if r["element"] == "A_12" and r["stable"]), key=lambda r: r["k <= 0.1"])["model"]
    assert ex.check_best_low_k_model(best, rows, "A_12")
    assert "unstable" in repr(ex.check_best_low_k_model("3rd order, static condition", rows, "A_12"))
    assert "smaller number" in repr(ex.check_best_low_k_model("0th order", rows, "A_12"))
    assert ex.check_smallest_stable_static(6, models)
    assert "is_stable" in repr(ex.check_smallest_stable_static(3, models))
