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
