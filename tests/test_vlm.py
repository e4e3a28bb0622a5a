"""The vortex lattice method of the Appendix, validated in 2-D and 3-D."""


import numpy as np
import pytest

import aeroworkbook as aw
from aeroworkbook import theodorsen as th
from aeroworkbook import vlm

HP = [aw.modes.heave(), aw.modes.pitch(0.0)]
DEFAULT = dict(chord=2.0, semispan=6.0, nc=20, ns=30)


@pytest.fixture(autouse=True)
def no_cache(monkeypatch):
    monkeypatch.setenv("AEROWORKBOOK_CACHE", "off")


@pytest.fixture(scope="module")
def ar6():
    wing = vlm.RectangularWing(chord=2.0, semispan=6.0, nc=40, ns=30)
    modes = aw.modes.paper_modes()
    import os

    old = os.environ.get("AEROWORKBOOK_CACHE")
    os.environ["AEROWORKBOOK_CACHE"] = "off"
    try:
        data = vlm.aero_data(wing, modes, n_markov=6)
    finally:
        if old is None:
            os.environ.pop("AEROWORKBOOK_CACHE")
        else:
            os.environ["AEROWORKBOOK_CACHE"] = old
    return wing, modes, data


# ---------------------------------------------------------------- 2-D
def test_2d_steady_lift_slope():
    q = vlm.steady(vlm.Airfoil(nc=10), HP)
    assert q[0, 1] / 2 == pytest.approx(2 * np.pi, rel=0.01)   # C_l alpha per unit chord 2
    assert q[0, 0] == 0.0 and q[1, 0] == 0.0                    # heave at rest: no force


def test_2d_lift_deficiency_is_theodorsen():
    k = np.array([0.1, 0.5, 1.0])
    A = vlm.harmonic(vlm.Airfoil(nc=40), HP, k)
    # A_hh = 2 pi k^2 + 4 pi C(k) (-jk): the lift deficiency from harmonic heave
    C_est = (A[:, 0, 0] - 2 * np.pi * k**2) / (-4j * np.pi * k)
    expected = np.array([0.8319 - 0.1723j, 0.5979 - 0.1507j, 0.5394 - 0.1003j])
    np.testing.assert_allclose(np.abs(C_est - expected) / np.abs(expected), 0, atol=0.02)
    assert np.abs(C_est - expected).max() < 3e-3


def test_2d_indicial_response_is_wagner():
    foil = vlm.Airfoil(nc=40)
    t, f = vlm.indicial_response(foil, HP, steps=int(10 / foil.dx))
    idx = [int(round(s / foil.dx)) for s in (1.0, 2.0, 5.0, 9.9)]
    np.testing.assert_allclose(f[idx, 0, 1] / (4 * np.pi), th.wagner(t[idx]), rtol=0.005)


def test_2d_markov_parameters_against_exact_series():
    exact = th.airfoil_aero_data(0.0, n_markov=6)
    ex = np.array([exact.A2, exact.A1, exact.A0, *exact.markov])
    est = {}
    for nc in (40, 80):
        res = vlm.lattice_result(vlm.Airfoil(nc=nc), HP, n_markov=6)
        d = res.data
        est[nc] = np.array([d.A2, d.A1, d.A0, *d.markov])
        rel = np.abs(est[nc] - ex).max(axis=(1, 2)) / np.abs(ex).max(axis=(1, 2))
        assert np.all(rel[:7] < 1.5 * 40 / nc * 0.013), rel   # O(dx): 1.3 % at nc = 40 through Phi^(3)
        assert np.all(rel[7:] < 0.05), rel                    # Phi^(4), Phi^(5): fit-limited
        assert res.relative_error["Phi^(5)(0+)"] < 0.05
    # Extrapolation in dt = dx removes the first-order error of the lattice.
    rich = vlm.richardson(est[40], est[80])
    rel = np.abs(rich - ex).max(axis=(1, 2)) / np.abs(ex).max(axis=(1, 2))
    assert np.all(rel[:6] < 1e-3), rel


def test_2d_harmonic_wake_length_convergence():
    k = np.array([0.05, 0.5])
    foil = vlm.Airfoil(nc=20)
    a = vlm.harmonic(foil, HP, k, wake_length=400)
    b = vlm.harmonic(foil, HP, k, wake_length=800)
    assert np.abs(a - b).max() / np.abs(b).max() < 3e-3


def test_2d_large_k_approaches_asymptotic_series():
    foil = vlm.Airfoil(nc=160)
    data = vlm.aero_data(foil, HP, n_markov=2)
    k = np.array([2.0, 5.0])
    A = vlm.harmonic(foil, HP, k)
    rel = np.abs(A - data.asymptotic_series(k, 1)).max(axis=(1, 2)) / np.abs(A).max(axis=(1, 2))
    assert rel[1] < rel[0] / 5 and rel[1] < 1e-3


def test_2d_continuous_harmonic_is_theodorsen():
    """The continuous-time harmonic solution on 40 elements against Theodorsen's C(k), within 0.5 %
    from k = 0.1 to 5 (we see at most 0.06 %: the lattice's own error and the 400-semichord wake).
    The discrete-time solution is 1.7 % off at k = 5 on the same lattice (k dt = 0.25)."""
    k = np.array([0.1, 0.5, 1.0, 2.0, 5.0])
    foil = vlm.Airfoil(nc=40)
    C_of = {}
    for method in vlm.harmonic_methods():
        A = vlm.harmonic(foil, HP, k, method=method)
        C_of[method] = (A[:, 0, 0] - 2 * np.pi * k**2) / (-4j * np.pi * k)
    rel = np.abs(C_of["continuous"] / th.C(k) - 1)
    assert rel.max() < 0.005, rel
    assert abs(C_of["discrete"][-1] / th.C(5.0) - 1) > 0.01        # what the default replaces


def test_continuous_and_discrete_agree_at_small_k_dt():
    wing = vlm.RectangularWing(2.0, 6.0, 10, 12)
    modes = aw.modes.paper_modes()
    k = np.array([0.0, 0.01, 0.1, 0.5])
    a = vlm.harmonic(wing, modes, k)
    b = vlm.harmonic(wing, modes, k, method="discrete")
    rel = np.abs(a - b).max(axis=(1, 2)) / np.abs(b).max(axis=(1, 2))
    assert rel[0] < 1e-12 and rel.max() < 5e-3, rel


def test_bad_harmonic_method():
    with pytest.raises(ValueError, match="method must be one of"):
        vlm.harmonic(vlm.Airfoil(nc=10), HP, [1.0], method="exact")


# ---------------------------------------------------------------- 3-D
def test_ar6_flat_plate_lift_slope_converges_to_0_931_of_helmbold():
    """Issue 25: the AR = 6 flat plate's lift slope was held to an unsourced "about 4.21".  Now against what
    can be checked: the lattice's own convergence and Helmbold's equation a = 2 pi A / (2 + sqrt(4 + A^2))
    = 4.529 (DATCOM; J. D. Anderson, Aircraft Performance and Design, 1999, Eq. 2.19), an approximation
    of lifting-surface theory.

    On 4 x 12, 8 x 24 and 16 x 48 elements (h = 1/nc halved each time) the slope falls by 0.053, then
    0.028: first order in h, the ratio 2 + O(h) (measured 1.91), so we ask 1.7 to 2.3.  The Richardson
    extrapolation from the two finest, 4.2155, has a next term |first-order - quadratic| of 8e-4 (we ask
    < 2e-3: three decimals determined); 32 x 96 gives 4.2291 and with 16 x 48 4.2148, inside it.  Its
    ratio to Helmbold, 0.9308, is what tests/test_trapezoidal.py extrapolates on the trapezoidal lattice
    from other grids (0.931, next term 4e-4 of Helmbold): we ask |ratio - 0.931| < 2e-3, the sum of both
    next terms (6e-4) and that 0.931's rounding (5e-4), with room for the two grid families' different
    second-order terms.  The formula's own approximation is the larger error (0.92 < ratio < 1 there too)."""
    slopes = []
    for nc, ns in ((4, 12), (8, 24), (16, 48)):
        wing = vlm.RectangularWing(2.0, 6.0, nc, ns)
        q = vlm.steady(wing, HP)
        slopes.append(q[0, 1] / (2.0 * 6.0))    # lift / (q S) on the semispan, per radian
    drops = -np.diff(slopes)
    assert np.all(drops > 0) and 1.7 < drops[0] / drops[1] < 2.3, drops
    h = 1.0 / np.array([4.0, 8.0, 16.0])
    first = (h[1] * slopes[2] - h[2] * slopes[1]) / (h[1] - h[2])
    quadratic = np.polyfit(h, slopes, 2)[-1]
    assert abs(first - quadratic) < 2e-3, (first, quadratic)
    aspect_ratio = 2 * 6.0 / 2.0
    helmbold = 2 * np.pi * aspect_ratio / (2 + np.sqrt(4 + aspect_ratio**2))
    assert 0.92 < first / helmbold < 1.0
    assert first / helmbold == pytest.approx(0.931, abs=2e-3), first / helmbold


def test_wall_is_a_reflection_plane():
    """A semispan with the wall equals the full span without it, for a symmetric mode."""
    half = vlm.RectangularWing(2.0, 3.0, 4, 6, wall=True)
    q_half = vlm.steady(half, HP)[0, 1]
    full = vlm.RectangularWing(2.0, 6.0, 4, 12, wall=False)
    # the same planform, shifted so that y = 3 is the middle: compare the totals
    shifted = [aw.modes.Mode("heave", HP[0].Z, HP[0].dZdx), aw.modes.Mode("pitch", HP[1].Z, HP[1].dZdx)]
    q_full = vlm.steady(full, shifted)[0, 1]
    assert q_full == pytest.approx(2 * q_half, rel=1e-10)


def test_paper_example_invariants(ar6):
    wing, modes, data = ar6
    assert np.abs(data.A2 - data.A2.T).max() < 0.02 * np.abs(data.A2).max()
    np.testing.assert_allclose(data.minus_int_phi[:, 0], data.A0[:, 0], atol=1e-12)  # bending has no slope
    q0 = vlm.harmonic(wing, modes, [0.0])[0]
    np.testing.assert_allclose(q0, data.steady(), rtol=1e-10, atol=1e-10)
    q_small = vlm.harmonic(wing, modes, [1e-4])[0]
    assert np.abs(q_small - data.steady()).max() < 1e-2 * np.abs(data.steady()).max()


def test_high_k_memory_follows_asymptotic_series():
    """Eq. (25) on the default grid: the memory part M(k) = A(k) - (-k^2 A2 + jk A1 + A0) of the
    continuous-time solution is Phi(0)/(jk) + Phi'(0)/(jk)^2 within 10 % at k = 10, for every element
    of the paper modes, with the lattice's own A2, A1, A0, Phi(0), Phi'(0) (we see at most 0.5 %).
    The discrete-time solution (k dt = 1 there) misses by a factor of tens to thousands."""
    wing = aw.example.wing()
    modes = aw.modes.paper_modes()
    data = vlm.aero_data(wing, modes, n_markov=2)
    k = np.array([10.0])
    s = 1j * k[:, None, None]
    series = data.markov[0] / s + data.markov[1] / s**2
    for method, bound in (("continuous", 0.1), ("discrete", None)):
        M = vlm.harmonic(wing, modes, k, method=method) - data.nonmemory_response(k)
        rel = (np.abs(M - series) / np.abs(series))[0]
        if bound is None:
            assert rel.min() > 1.0, rel
        else:
            assert rel.max() < bound, rel


def test_grid_extrapolation_predicts_a_held_out_grid():
    """A* + a/nc + b/ns from three grids predicts the steady forces on two grids it did not see,
    every nonzero entry within the fit's own error estimate (we see 3 to 10 times less)."""
    modes = aw.modes.paper_modes()
    fit_grids = [(10, 10), (20, 10), (10, 20)]
    fit = vlm.grid_extrapolation(fit_grids, [vlm.steady(aw.example.wing(g), modes) for g in fit_grids])
    nonzero = np.abs(fit.limit) > 1e-9
    assert np.all(fit.errors[nonzero] < 0.2 * np.abs(fit.limit[nonzero]))         # an estimate, not a shrug
    for nc, ns in [(15, 15), (40, 30)]:
        true = vlm.steady(aw.example.wing((nc, ns)), modes)
        miss = np.abs(fit.predict(nc, ns) - true)
        assert np.all(miss[nonzero] <= fit.errors[nonzero]), (nc, ns, miss, fit.errors)
    with pytest.raises(ValueError, match="one line"):
        vlm.grid_extrapolation([(10, 10), (20, 20), (40, 40)], [np.zeros(2)] * 3)
    with pytest.raises(ValueError, match="three"):
        vlm.grid_extrapolation([(10, 10), (20, 10)], [np.zeros(2)] * 2)


def test_paper_example_against_table1(ar6):
    """Table 1 from our lattice (40 x 30 on the semispan), entries above 5 % of each matrix's largest.
    A2 within 5 %; the bending and control rows of A1, A0, Phi(0), -int Phi within 20 %; the torsion
    row within 40 % (it differs from the paper by a common 20-25 %, and A1[1, 1], a difference of
    two larger terms, by 36 %: notebook 07 shows the grid convergence and discusses it)."""
    _, _, data = ar6
    paper = aw.paper.table1()
    pairs = {"A2": (data.A2, paper.A2), "A1": (data.A1, paper.A1), "A0": (data.A0, paper.A0),
             "Phi(0)": (data.markov[0], paper.markov[0]), "-int Phi": (data.minus_int_phi, paper.minus_int_phi)}
    for name, (ours, printed) in pairs.items():
        big = np.abs(printed) > 0.05 * np.abs(printed).max()
        rel = np.abs(ours - printed) / np.abs(printed)
        if name == "A2":
            assert rel[big].max() < 0.05, (name, rel)
            continue
        rows = np.arange(3)[:, None] * np.ones(3, int)
        assert rel[big & (rows != 1)].max() < 0.20, (name, rel)
        assert rel[big & (rows == 1)].max() < 0.40, (name, rel)


@pytest.mark.parametrize("nc, ns", [(20, 30), (20, 45), (30, 30), (40, 30)])
def test_models_from_our_data(nc, ns):
    """As in the paper: p = 1 stable, p = 1 with the static condition unstable, p = 2 with it stable.

    p = 2 without it, by Eq. (19), is stable on some grids and not on others: the sixth Hankel
    singular value (about 1e-6 of the first) lies below the precision of the Markov parameters it
    uses (2e-3 for Phi^(3)(0+)), so one pole is noise.  Truncating S0 at that precision (method='svd',
    the paper's footnote) gives stable models on every grid for p = 2 and 3.  p = 1 uses only
    Phi(0) and Phi'(0+) (or -int Phi and Phi(0)), known to 2e-5 or better: it keeps its three
    states, so it is the Hankel model, and with the static condition unstable, as in the paper.
    """
    result = vlm.lattice_result(vlm.RectangularWing(2.0, 6.0, nc, ns), aw.modes.paper_modes(), n_markov=6)
    data = result.data
    with pytest.warns(aw.IllConditionedWarning):
        assert aw.build_model(data, 1).is_stable()
        assert not aw.build_model(data, 1, static=True).is_stable()
        assert aw.build_model(data, 2, static=True).is_stable()
        sv = aw.build_model(data, 2).hankel_sv
    assert sv[-1] / sv[0] < aw.realization.sequence_precision(data, 2).max()
    for p in (1, 2, 3):
        for static in (False, True):
            rtol = aw.realization.sequence_precision(data, p, static).max()      # truncate at the precision
            svd = aw.build_model(data, p, static, method="svd", rtol=rtol)
            assert svd.is_stable() == ((p, static) != (1, True)), (p, static)
            assert svd.order == 3 or p > 1, (p, static, svd.order)         # p = 1: its full rank
    # The differentiation supports six Markov parameters on these grids (Phi^(5) to better than 10 %).
    assert result.relative_error["Phi^(5)(0+)"] < 0.1
    assert result.supported(0.1) == 6


def test_time_response_shapes_and_first_sample():
    foil = vlm.Airfoil(nc=20)
    t, phi = vlm.time_response(foil, HP, steps=5)
    assert t.shape == (5,) and phi.shape == (5, 2, 2)
    np.testing.assert_allclose(t, (np.arange(5) + 0.5) * foil.dx)
    # The first sample of the heave response is the added mass plus the start of A1 t.
    assert phi[0, 0, 0] == pytest.approx(-2 * np.pi * (1 + t[0]), rel=1e-9)


# ---------------------------------------------------------------- bad input
@pytest.mark.parametrize("kwargs, message", [
    (dict(nc=0), "nc must be >= 1"), (dict(ns=-2), "ns must be >= 1"), (dict(nc=2.5), "whole number"),
    (dict(chord=np.nan), "chord must be a positive, finite"), (dict(semispan=np.inf), "semispan must be"),
    (dict(chord=-1.0), "positive"), (dict(load_point=1.0), "load_point must be a fraction"),
    (dict(load_point="front"), "load_point must be a number"),
])
def test_bad_lattice(kwargs, message):
    with pytest.raises(ValueError, match=message):
        vlm.RectangularWing(**{**DEFAULT, **kwargs})


def test_bad_modes():
    wing = vlm.RectangularWing(2.0, 6.0, 4, 6)
    wrong_shape = aw.modes.Mode("wrong", lambda x, y: np.zeros(3), lambda x, y: np.zeros(3))
    with pytest.raises(ValueError, match="'wrong'.*returned shape"):
        vlm.steady(wing, [wrong_shape])
    nan = aw.modes.Mode("nan", lambda x, y: np.full(np.shape(x), np.nan), lambda x, y: np.zeros(np.shape(x)))
    with pytest.raises(ValueError, match="'nan'.*not finite"):
        vlm.time_response(wing, [nan], steps=3)
    with pytest.raises(ValueError, match="non-empty list"):
        vlm.steady(wing, [])


def test_too_many_markov_parameters():
    with pytest.raises(ValueError, match="too few samples|does not support"):
        vlm.aero_data(vlm.RectangularWing(2.0, 6.0, 4, 6), aw.modes.paper_modes(), n_markov=6)
    with pytest.raises(ValueError, match="n_markov must be"):
        vlm.aero_data(vlm.Airfoil(nc=20), HP, n_markov=0)
    with pytest.raises(ValueError, match="steps must be"):
        vlm.time_response(vlm.Airfoil(nc=20), HP, steps=0)


def test_bad_frequencies():
    with pytest.raises(ValueError, match="finite and >= 0"):
        vlm.harmonic(vlm.Airfoil(nc=10), HP, [-1.0])


# ---------------------------------------------------------------- operators carry what they were built for
def _wake_rows(wing, wake_length=120.0):
    return int(np.ceil(wake_length / wing.dx))


def test_harmonic_with_the_operators_it_would_build_gives_the_same_numbers():
    wing = vlm.RectangularWing(nc=4, ns=4)
    ops = vlm.Operators(wing, HP, _wake_rows(wing))
    np.testing.assert_allclose(vlm.harmonic(wing, HP, [0.3], ops=ops, method="discrete"),
                               vlm.harmonic(wing, HP, [0.3], method="discrete"), rtol=1e-12)


def test_harmonic_refuses_operators_of_another_lattice():
    """A 4 x 4 wing given the operators of 6 x 8 got the 6 x 8 wing's A(k) (heave and pitch, k = 0.5:
    4.6 % off its own)."""
    small, big = vlm.RectangularWing(nc=4, ns=4), vlm.RectangularWing(nc=6, ns=8)
    ops = vlm.Operators(big, HP, _wake_rows(small))
    with pytest.raises(ValueError, match=r"ops were prepared for RectangularWing\(.*nc=6"):
        vlm.harmonic(small, HP, [0.5], ops=ops, method="discrete")


def test_harmonic_refuses_operators_of_other_modes():
    """[heave] given the operators of the three paper modes returned a (1, 3, 3) array."""
    wing = vlm.RectangularWing(nc=4, ns=4)
    ops = vlm.Operators(wing, aw.modes.paper_modes(), _wake_rows(wing))
    with pytest.raises(ValueError, match="ops were prepared for the modes"):
        vlm.harmonic(wing, [aw.modes.heave()], [0.5], ops=ops, method="discrete")


def test_harmonic_refuses_operators_of_another_wake_length():
    wing = vlm.RectangularWing(nc=4, ns=4)
    ops = vlm.Operators(wing, HP, _wake_rows(wing, 60.0))
    with pytest.raises(ValueError, match="ops were prepared for a wake of 120 rows"):
        vlm.harmonic(wing, HP, [0.5], ops=ops, method="discrete")
    assert vlm.harmonic(wing, HP, [0.5], wake_length=60.0, ops=ops, method="discrete").shape == (1, 2, 2)


def test_time_response_refuses_operators_of_a_flap_with_another_hinge():
    """A flap hinged at 0.6 given the operators of the hinge-0.2 flap, both named "control", got the
    other flap's response: operators are matched to modes by their shapes on the lattice, not by name."""
    wing = vlm.RectangularWing(nc=5, ns=5)
    ops = vlm.Operators(wing, [aw.modes.control(hinge=0.2)], 8)
    with pytest.raises(ValueError, match="ops were prepared for the modes"):
        vlm.time_response(wing, [aw.modes.control(hinge=0.6)], 5, ops=ops)
    t, phi = vlm.time_response(wing, [aw.modes.control(hinge=0.2)], 5, ops=ops)
    assert phi.shape == (5, 1, 1)


def test_time_response_refuses_operators_of_another_load_point_or_kind():
    wing = vlm.RectangularWing(nc=4, ns=4)
    ops = vlm.Operators(wing, HP, 8)
    other = vlm.RectangularWing(nc=4, ns=4, load_point=0.25)
    with pytest.raises(ValueError, match="ops were prepared for"):
        vlm.time_response(other, HP, 5, ops=ops)
    with pytest.raises(TypeError, match="ops must be"):
        vlm.time_response(wing, HP, 5, ops="ops")


def _fit():
    grids = [(10, 10), (20, 10), (10, 20)]
    return vlm.grid_extrapolation(grids, [np.array([[1.0 + 1 / nc + 2 / ns]]) for nc, ns in grids])


def test_gridfit_arrays_are_read_only():
    """GridFit.limit, .a and .b were writable: a fit handed out could be corrupted."""
    fit = _fit()
    for arr in (fit.limit, fit.a, fit.b):
        with pytest.raises(ValueError, match="read-only"):
            arr.flat[0] = 0.0


def test_gridfit_equality_and_hash_do_not_raise():
    fit, same = _fit(), _fit()
    assert fit == same and hash(fit) == hash(same)
    other = vlm.grid_extrapolation(fit.grids, [np.array([[3.0]])] * 3)
    assert fit != other and fit != 3


def test_gridfit_per_entry_estimate_is_called_errors():
    """GridFit.error was an array, entry by entry, where every other per-entry estimate is `errors`."""
    fit = _fit()
    assert fit.errors.shape == fit.limit.shape and not hasattr(fit, "error")


def test_none_non_list_modes_and_non_lattice_are_type_errors():
    """check_modes and check_lattice raised ValueError for None, a number or a list of non-modes: the wrong
    kind of thing is an ArgumentTypeError, like everywhere else; an empty list is a wrong value."""
    from aeroworkbook.core.errors import ArgumentTypeError, ArgumentValueError
    from aeroworkbook.geometry.modes import check_modes
    from aeroworkbook.producers.vlm.lattice import check_lattice

    for bad in (None, 3, "heave", aw.modes.heave(), [3], [aw.modes.heave(), None]):
        with pytest.raises(ArgumentTypeError, match="modes"):
            check_modes(bad)
    with pytest.raises(ArgumentValueError, match="modes"):
        check_modes([])
    for bad in (None, 3, [vlm.Airfoil(nc=8)], "airfoil"):
        with pytest.raises(ArgumentTypeError, match="lattice"):
            check_lattice(bad)
    with pytest.raises(ArgumentTypeError, match="lattice"):
        vlm.aero_data(None, [aw.modes.heave()], n_markov=1)


def test_mode_with_shapes_that_are_not_callable_is_a_type_error():
    from aeroworkbook.core.errors import ArgumentTypeError

    with pytest.raises(ArgumentTypeError, match="callable"):
        aw.modes.Mode("m", 5, 5)
    with pytest.raises(ArgumentTypeError, match="name"):
        aw.modes.Mode(3, lambda x, y: x, lambda x, y: x)


def _same_outcome_as_the_rule(call, rule):
    """call() fails with the exception type `rule()` raises, or both succeed."""
    try:
        rule()
    except (TypeError, ValueError) as exc:
        with pytest.raises(type(exc)):
            call()
        return
    call()


def test_lattice_result_counts_and_max_error_follow_the_one_rule():
    """lattice_result(n_markov=True / '2'), LatticeResult.truncated and max_error='0.1' raised ValueError where
    build_model raised TypeError: every count goes through validation.integer, every number through its check."""
    from aeroworkbook.core import validation
    from aeroworkbook.core.errors import ArgumentTypeError, ArgumentValueError

    foil, modes = vlm.Airfoil(nc=12), [aw.modes.heave()]
    for bad in (True, "2", None, 2.5, 2.0, 0):
        _same_outcome_as_the_rule(lambda bad=bad: vlm.lattice_result(foil, modes, n_markov=bad),
                                  lambda bad=bad: validation.integer("n_markov", bad, minimum=1))
    with pytest.raises(ArgumentTypeError, match="n_markov"):
        vlm.lattice_result(foil, modes, n_markov=True)
    with pytest.raises(ArgumentTypeError, match="n_markov"):
        vlm.lattice_result(foil, modes, n_markov="2")
    for bad, err in (("0.1", ArgumentTypeError), (None, ArgumentTypeError), (True, ArgumentTypeError),
                     (-1.0, ArgumentValueError), (0.0, ArgumentValueError), (np.nan, ArgumentValueError)):
        with pytest.raises(err, match="max_error"):
            vlm.lattice_result(foil, modes, n_markov=1, max_error=bad)
    result = vlm.lattice_result(foil, modes, n_markov=2)
    for bad in (True, "1", None, 1.5, 1.0):
        _same_outcome_as_the_rule(lambda bad=bad: result.truncated(bad),
                                  lambda bad=bad: validation.integer("n_markov", bad, minimum=1, maximum=2))
    with pytest.raises(ArgumentTypeError, match="n_markov"):
        result.truncated("1")


def test_supported_checks_max_error():
    """supported('x') leaked a numpy error and supported(-1) returned 0: max_error is checked as everywhere."""
    from aeroworkbook.core.errors import ArgumentTypeError, ArgumentValueError

    result = vlm.lattice_result(vlm.Airfoil(nc=12), [aw.modes.heave()], n_markov=2)
    with pytest.raises(ArgumentTypeError, match="max_error"):
        result.supported("x")
    with pytest.raises(ArgumentValueError, match="max_error"):
        result.supported(-1)
    assert result.supported(np.inf) == 2


def test_uncached_harmonic_and_steady_are_read_only():
    """harmonic(cache=False), harmonic(ops=...) and vlm.steady returned writable arrays (read-only from the cache)."""
    from aeroworkbook.producers.vlm.harmonic import wake_rows

    foil, modes = vlm.Airfoil(nc=12), [aw.modes.heave(), aw.modes.pitch()]
    ops = vlm.Operators(foil, modes, wake_rows(foil, None))
    for arr in (vlm.harmonic(foil, modes, [0.3], method="discrete", cache=False),
                vlm.harmonic(foil, modes, [0.3], method="discrete", ops=ops),
                vlm.steady(foil, modes), vlm.steady_pressure(foil, modes)):
        with pytest.raises(ValueError, match="read-only"):
            arr.flat[0] = 0.0


@pytest.mark.parametrize("wall", [True, False])
def test_ring_table_is_the_biot_savart_law_of_each_ring_bit_for_bit(wall):
    """The ring table shares each corner's unit vector between the two segments that meet there and drops
    the product by each segment's zero component: the same numbers, bit for bit (the cache and every
    printed digit unchanged), as the four segments of each ring (and of its image) summed one by one."""
    from aeroworkbook.producers.vlm.lattice import segment_w

    lat = vlm.RectangularWing(chord=2.0, semispan=6.0, nc=4, ns=5, wall=wall)
    offsets = np.arange(-12, 4)
    xp = (offsets[:, None, None] + 0.5) * lat.dx
    yp = lat.y_centres[None, :, None]
    plain = np.zeros((offsets.size, lat.ns, lat.ns))
    for y1, y2 in lat._ring_spans():
        x1, x2 = 0.0, lat.dx
        plain += (segment_w(xp, yp, x1, y1, x1, y2) + segment_w(xp, yp, x1, y2, x2, y2)
                  + segment_w(xp, yp, x2, y2, x2, y1) + segment_w(xp, yp, x2, y1, x1, y1))
    assert np.array_equal(lat.ring_table(offsets), plain)
