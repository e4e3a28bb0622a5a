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


# 6. method="svd" warns honestly, and its truncation does not depend on units.
def exact_data(F, G, H, n):
    """AeroData whose Markov parameters are H F^n G exactly (to rounding)."""
    m = G.shape[1]
    z = np.zeros((m, m))
    markov = [H @ np.linalg.matrix_power(F, i) @ G for i in range(n)]
    return aw.AeroData(z, z, z, markov, minus_int_phi=-H @ np.linalg.solve(F, G))


def stable_system(seed, n=6, m=3):
    from conftest import random_stable_system

    return random_stable_system(np.random.default_rng(seed), n, m)


@pytest.mark.parametrize("seed", range(5))
def test_svd_recovers_six_states_of_exact_stable_data(seed):
    F, G, H = stable_system(seed)
    model = aw.build_model(exact_data(F, G, H, 8), 4, method="svd")
    assert model.order == 6
    assert model.is_stable()
    np.testing.assert_allclose(np.sort_complex(model.poles()), np.sort_complex(np.linalg.eigvals(F)), rtol=1e-7)
    assert not model.conditioning.ill_conditioned and model.conditioning.error < 1e-9


def test_svd_warns_on_an_ill_conditioned_truncation():
    """Airfoil data, p = 4, rtol = 0: every singular value kept, the round-off ones too."""
    from aeroworkbook.flutter import airfoil_aero_data

    data = airfoil_aero_data(-0.2, 8)
    with pytest.warns(aw.IllConditionedWarning, match=r"method='svd' at N = 8.*ill-conditioned"):
        model = aw.build_model(data, 4, method="svd", rtol=0.0)
    assert model.conditioning.ill_conditioned
    # the default truncation keeps the numerical rank and is well conditioned
    assert not aw.build_model(data, 4, method="svd").conditioning.ill_conditioned


def rescale(data, mode, factor):
    """The same data with mode `mode`'s coordinate and force in other units (rows and columns scaled)."""
    s = np.ones(data.m)
    s[mode] = factor
    S = np.diag(s)
    return data.replace(A2=S @ data.A2 @ S, A1=S @ data.A1 @ S, A0=S @ data.A0 @ S,
                        markov=S @ data.markov @ S, minus_int_phi=S @ data.minus_int_phi @ S)


@pytest.mark.parametrize("factor", [1e-3, 1e-6, 1e3])
@pytest.mark.parametrize("method", ["hankel", "svd"])
def test_truncation_and_poles_do_not_depend_on_units(table1, method, factor):
    """Table 1 with the bending mode in other units: the same order, poles, stability and conditioning."""
    for p, static in ((1, False), (2, False), (2, True)):
        base = aw.build_model(table1, p, static, method=method) if p else None
        aw.realization.forget_reports()
        scaled = aw.build_model(rescale(table1, 0, factor), p, static, method=method)
        assert scaled.order == base.order and scaled.is_stable() == base.is_stable()
        np.testing.assert_allclose(scaled.poles(), base.poles(), rtol=1e-8)
        assert scaled.conditioning.cond_S0 == pytest.approx(base.conditioning.cond_S0, rel=1e-8)
        assert scaled.conditioning.ill_conditioned == base.conditioning.ill_conditioned


# 7. The warning's error estimate is honest: it tracks the observed pole error.
def test_warning_estimate_is_honest_for_exact_data_in_small_units():
    F, G, H = stable_system(1)
    data = exact_data(F, G, H, 4)
    for factor in (1.0, 1e-3, 1e-6):
        model = aw.build_model(rescale(data, 0, factor), 2)      # no warning, no refusal as singular
        observed = np.max(np.abs(np.sort_complex(model.poles()) - np.sort_complex(np.linalg.eigvals(F)))
                          / np.abs(np.sort_complex(np.linalg.eigvals(F))))
        assert model.conditioning.error < 1e-10
        assert observed < 1e-10


def test_warning_estimate_is_honest_for_printed_data(table1):
    """The estimated pole error of Table 1 is of the size of the spread that rounding causes.

    The estimate moves every entry by the stated precision, 5e-5 relative; the rounding to five
    digits moves an entry by 5e-6 to 5e-5 relative, so the estimate may exceed the spread by up to
    about 10 (at p = 2 it is far beyond first order, both are over 50 %)."""
    for p, static in ((1, False), (2, False)):
        est = aw.realization.conditioning(table1, p, static)
        spread = aw.rounding.pole_spread(table1, p, static, n_samples=400).relative_spread().max()
        assert spread / 2 < est.error < 10 * spread, (p, static, est.error, spread)


# Issue 14: a warning that can stay on.
def test_ill_conditioning_is_warned_once_per_data_set(table1):
    with pytest.warns(aw.IllConditionedWarning, match="Reported once per data set") as caught:
        first = aw.build_model(table1, 2)
        aw.build_model(aw.paper.table1(), 2, static=True)     # the same numbers: the same data set
        aw.build_model(table1, 1)
    assert len([w for w in caught if issubclass(w.category, aw.IllConditionedWarning)]) == 1
    assert first.conditioning.ill_conditioned and "more than 100 %" in str(first.conditioning)
    other = table1.replace(markov=table1.markov * 1.001)
    with pytest.warns(aw.IllConditionedWarning):                 # another data set warns again
        aw.build_model(other, 2)


def test_displayed_conditioning_reports_the_data_set(table1, recwarn):
    text = str(aw.realization.conditioning(table1, 2))
    assert "ill-conditioned" in text and "cond(S0)" in text
    aw.build_model(table1, 2)
    assert not [w for w in recwarn if issubclass(w.category, aw.IllConditionedWarning)]


def _ignore_filters(tree):
    import ast

    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and node.func.attr in ("simplefilter", "filterwarnings") and node.args
                and isinstance(node.args[0], ast.Constant) and node.args[0].value == "ignore"):
            yield node.lineno


def test_no_notebook_cell_or_package_module_installs_an_ignore_filter():
    import ast
    import json
    from pathlib import Path

    root = Path(aw.__file__).parent
    found = []
    for path in sorted(root.rglob("*.py")):
        found += [f"{path.relative_to(root.parent)}:{line}" for line in _ignore_filters(ast.parse(path.read_text()))]
    for path in sorted((root.parent / "notebooks").glob("*.ipynb")):
        for i, cell in enumerate(json.loads(path.read_text())["cells"]):
            if cell["cell_type"] == "code":
                source = "\n".join(line for line in "".join(cell["source"]).splitlines()
                                   if not line.lstrip().startswith(("%", "!")))
                found += [f"{path.name} cell {i}" for _ in _ignore_filters(ast.parse(source))]
    assert found == []


# 9. Silent coercion.
def test_static_given_as_a_string_is_refused(table1):
    with pytest.raises(ValueError, match="static must be True or False; got 'False'"):
        aw.build_model(table1, 1, static="False")


def test_wall_given_as_a_string_is_refused():
    with pytest.raises(ValueError, match="wall must be True or False; got 'no'"):
        aw.vlm.RectangularWing(wall="no")


def test_complex_input_is_refused_not_truncated(table1):
    with pytest.raises(ValueError, match="A2 must be real"):
        table1.replace(A2=table1.A2 + 1e-3j)
    with pytest.raises(ValueError, match="markov must be real"):
        table1.replace(markov=table1.markov * (1 + 1j))
    bad = aw.modes.Mode("twisted", lambda x, y: x + 1j, lambda x, y: 0 * x)
    with pytest.raises(ValueError, match="must return real numbers"):
        bad.evaluate(np.zeros(2), np.zeros(2))
    model = aw.build_model(scalar([1.0, -0.5]), 1)
    t = np.linspace(0, 1, 5)
    with pytest.raises(ValueError, match="q must be real"):
        aw.simulate(model, t, np.zeros((5, 1)) + 1j, np.zeros((5, 1)), np.zeros((5, 1)))
    with pytest.raises(ValueError, match="q must be real"):
        aw.vlm.motion_response(aw.vlm.Airfoil(nc=8), [aw.modes.heave()], np.zeros((4, 1)) + 1j, np.zeros((4, 1)))


def test_mode_names_as_one_string_is_refused(table1):
    with pytest.raises(TypeError, match="mode_names must be a sequence of 3 names; got .xyz."):
        table1.replace(mode_names="xyz")   # not three names x, y, z
    with pytest.raises(ValueError, match="a Mode's name must be a string"):
        aw.modes.Mode(3, lambda x, y: x, lambda x, y: x)


# 10. Other silent wrong results.
def test_era_with_a_negative_order_is_refused():
    res = aw.vlm.lattice_result(aw.vlm.Airfoil(nc=20), [aw.modes.heave(), aw.modes.pitch()], n_markov=2)
    with pytest.raises(ValueError, match="order must be >= 1; got -1"):
        aw.approximations.era(res.t, res.phi, -1, res.data)


def test_time_response_with_another_lattices_operators_is_refused():
    modes = [aw.modes.heave()]
    ops = aw.vlm.Operators(aw.vlm.RectangularWing(nc=6, ns=8), modes, 8)
    with pytest.raises(ValueError, match="ops were prepared for RectangularWing.*nc=6"):
        aw.vlm.time_response(aw.vlm.RectangularWing(nc=4, ns=4), modes, 5, ops=ops)
    with pytest.raises(ValueError, match="ops were prepared for the modes"):
        aw.vlm.time_response(aw.vlm.RectangularWing(nc=6, ns=8), [aw.modes.pitch()], 5, ops=ops)


def test_hankel_with_a_negative_shift_is_refused(table1):
    with pytest.raises(ValueError, match="shift must be >= 0; got -1"):
        aw.realization.hankel(table1.markov, 2, shift=-1)


def test_table1_rows_with_three_markov_parameters_is_refused(table1):
    with pytest.raises(ValueError, match="four Markov parameters.*got m = 3, 3 Markov parameters"):
        aw.example.table1_rows(table1.replace(markov=table1.markov[:3]))


def test_aerodata_owns_its_arrays():
    big = np.eye(4)
    data = aw.AeroData(big[:3, :3], big[:3, :3], big[:3, :3], [big[:3, :3]])
    big[0, 0] = 123.0
    assert data.A2[0, 0] == 1.0 and big.flags.writeable


def test_printed_table2_cannot_be_poisoned():
    with pytest.raises(ValueError, match="read-only"):
        aw.paper.table2()["2a"].lam[0] = 99
    assert aw.paper.table2()["2a"].lam[0] != 99


def test_generalized_mass_of_a_negative_chord_is_refused():
    with pytest.raises(ValueError, match="chord must be a positive"):
        aw.modes.generalized_mass(aw.modes.heave(), chord=-2)


def test_modal_system_with_a_nan_mass_is_refused():
    with pytest.raises(ValueError, match="M has a non-finite entry"):
        aw.flutter.ModalSystem(np.full((2, 2), np.nan), np.eye(2), 0.01)


def test_control_surface_with_a_nan_hinge_is_refused():
    with pytest.raises(ValueError, match="hinge must be finite"):
        aw.modes.control(hinge=np.nan)


# 11. NaN for large finite input.
def test_theodorsen_C_is_finite_and_continuous_for_large_k():
    k = np.array([1e7, 1e8, 1.0000001e8, 1e16, 1e300])
    c = aw.theodorsen.C(k)
    assert np.all(np.isfinite(c))
    np.testing.assert_allclose(c[:3], 0.5 + 1 / (8j * k[:3]), rtol=1e-12)
    assert c[-1] == pytest.approx(0.5)


def test_frequency_response_at_huge_k_is_refused_not_nan(table1):
    model = aw.build_model(scalar([1.0, -0.5]), 1)
    assert np.all(np.isfinite(model.frequency_response([1e150])))
    with pytest.raises(ValueError, match="must not exceed 1e\\+150"):
        model.frequency_response([1e155])


# 12. Size guards: refused at once, with the size and what to change, above a limit the caller can raise.
@pytest.mark.parametrize("call, what", [
    (lambda: aw.vlm.Operators(aw.vlm.RectangularWing(nc=200, ns=200), [aw.modes.heave()], 4), "lattice operators"),
    (lambda: aw.vlm.harmonic(aw.vlm.Airfoil(nc=8), [aw.modes.heave()], [0.1], wake_length=1e9), "harmonic wake"),
    (lambda: aw.vlm.aero_data(aw.vlm.Airfoil(nc=8), [aw.modes.heave()], n_markov=1, windows=(1e9,)), "windows"),
])
def test_huge_computations_are_refused_with_the_memory_they_need(call, what):
    import time

    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=rf"{what}.*would need about [\d.e+]+ GiB, above the limit"):
        call()
    assert time.perf_counter() - t0 < 2.0


def test_pole_spread_refuses_a_huge_sample():
    with pytest.raises(ValueError, match="n_samples must be <= 200000; got 100000000"):
        aw.rounding.pole_spread(aw.paper.table1(), 1, n_samples=10**8)


def test_a_march_of_a_million_steps_is_refused_not_run():
    with pytest.raises(ValueError, match="a march of 1000000 time steps .* floating-point operations"):
        aw.vlm.time_response(aw.vlm.Airfoil(nc=6), [aw.modes.heave()], 10**6)


def test_the_memory_limit_can_be_raised(monkeypatch):
    foil = aw.vlm.Airfoil(nc=40)
    monkeypatch.setenv("AEROWORKBOOK_MEMORY_LIMIT_GIB", "1e-6")
    with pytest.raises(ValueError, match="limit of 1e-06 GiB"):
        aw.vlm.Operators(foil, [aw.modes.heave()], 200)
    monkeypatch.setenv("AEROWORKBOOK_MEMORY_LIMIT_GIB", "1")
    assert aw.vlm.Operators(foil, [aw.modes.heave()], 200).rows == 200


# 13. Leaked internals: each bad call names its parameter in a ValueError or TypeError.
@pytest.mark.parametrize("call, name", [
    (lambda t1: t1.nonmemory_response("abc"), "k"),
    (lambda t1: aw.build_model(t1, 1).frequency_response([0.1 + 1j]), "k"),
    (lambda t1: aw.vlm.aero_data(None, aw.modes.paper_modes()), "lattice"),
    (lambda t1: aw.vlm.aero_data(aw.vlm.Airfoil(nc=8), [lambda x, y: x]), "modes"),
    (lambda t1: aw.modes.generalized_mass(aw.modes.heave(), n=0), "n"),
    (lambda t1: aw.flutter.TypicalSection(-0.2, -0.1, 20.0, 0.24, 0.4).pk_roots(0.0, lambda k: np.eye(2)), "U"),
    (lambda t1: aw.flutter.TypicalSection(-0.2, -0.1, 20.0, 0.24, 0.4).flutter_pk(n_scan=0), "n_scan"),
    (lambda t1: aw.approximations.minimum_state([0.1, 1.0], np.ones((2, 1, 1)), [0.2], iterations=0), "iterations"),
    (lambda t1: aw.AeroData(np.zeros((0, 0)), np.zeros((0, 0)), np.zeros((0, 0)), np.zeros((1, 0, 0))), "A2"),
    (lambda t1: aw.theodorsen.series_coefficients(200), "n"),
    (lambda t1: aw.realization.diagonalize(np.full((2, 2), np.nan), np.eye(2), np.eye(2)), "F"),
    (lambda t1: aw.build_model(t1, 2).markov("1"), "n"),
])
def test_bad_calls_name_their_parameter(table1, call, name):
    with pytest.raises((ValueError, TypeError), match=rf"\b{name}\b") as info:
        call(table1)
    assert type(info.value) in (ValueError, TypeError)
