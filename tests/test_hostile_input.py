"""Issue 23 in the producers and the geometry: no silent wrong results from hostile input.

Each test is named after a defect the hostile test of the public API found; the GAF reader's are in
test_gaf.py.  The fuzz over all these modules is benchmarks/fuzz_api.py.
"""

import sys
import time
import types
import warnings

import numpy as np
import pytest

import aeroworkbook as aw
from aeroworkbook import asymptotic, dlm, gaf, planform, strip, theodorsen, timedomain, vlm
from aeroworkbook.geometry import beam
from aeroworkbook.geometry import modes as M
from aeroworkbook.producers import cache

# item 1: geometry is immutable, so it can never disagree with its repr

@pytest.mark.parametrize("lattice, field, value", [
    (vlm.RectangularWing(nc=4, ns=4), "semispan", 3.0), (vlm.RectangularWing(nc=4, ns=4), "nc", 8),
    (vlm.RectangularWing(nc=4, ns=4), "wall", False), (vlm.RectangularWing(nc=4, ns=4), "dy", 1.0),
    (vlm.Airfoil(nc=8), "chord", 1.0), (vlm.Airfoil(nc=8), "nc", 16),
])
def test_reassigning_a_lattice_attribute_raises(lattice, field, value):
    before = (repr(lattice), lattice.key)
    with pytest.raises(AttributeError, match="immutable"):
        setattr(lattice, field, value)
    with pytest.raises(AttributeError, match="immutable"):
        delattr(lattice, field)
    assert (repr(lattice), lattice.key) == before


def test_a_lattice_stations_are_read_only():
    wing = vlm.RectangularWing(nc=4, ns=4)
    with pytest.raises(ValueError):
        wing.y_centres[0] = 9.0
    assert wing == vlm.RectangularWing(nc=4, ns=4) and wing != vlm.RectangularWing(nc=4, ns=5)


def test_reassigning_planform_flap_mode_strip_or_beam_raises():
    wing = planform.TrapezoidalWing()
    flap = planform.control_surface(wing)
    theory = strip.StripTheory(wing, [M.heave()], n_strips=4, n_terms=4, points=8)
    modes_ = beam.cantilever_modes(6.0, 0.0, 1.0, 1.0, 1.0, 1.0, n_elements=4, n_modes=1)
    for obj, field in ((wing, "semispan"), (flap, "hinge"), (M.heave(), "name"), (theory, "wing"),
                       (modes_, "sweep")):
        with pytest.raises(AttributeError):
            setattr(obj, field, 1.0)
    with pytest.raises(ValueError):
        theory.I0[0, 0] = 1.0
    with pytest.raises(ValueError):
        modes_.w[0, 0] = 1.0


# item 1: complex values are refused, not truncated with a ComplexWarning

@pytest.fixture
def no_complex_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error", np.exceptions.ComplexWarning)
        yield


def test_gaftable_k_complex_is_refused(no_complex_warning):
    with pytest.raises(ValueError, match="k must be real"):
        aw.gaf.GAFTable([0.0, 1.0 + 1j], [1.0, 0.5])


@pytest.mark.parametrize("field", ["x", "y", "Z", "dZdx"])
def test_tabulated_mode_complex_is_refused(no_complex_warning, field):
    args = {"x": [0.0, 1.0, 0.0], "y": [0.0, 0.0, 1.0], "Z": [0.0, 1.0, 1.0], "dZdx": [1.0, 1.0, 1.0]}
    args[field] = np.array(args[field]) + 1j
    with pytest.raises(ValueError, match=f"{field} must be real"):
        M.tabulated("m", args["x"], args["y"], args["Z"], dZdx=args["dZdx"])


def test_asymptotic_fit_steady_complex_is_refused(no_complex_warning):
    k = np.linspace(0.0, 40.0, 161)
    A = theodorsen.airfoil_A(k)
    with pytest.raises(ValueError, match="steady must be real"):
        asymptotic.fit(k, A, n_markov=2, steady=np.eye(2) * (1 + 1j))


# item 4: arguments

@pytest.fixture(scope="module")
def plate_table():
    k = np.linspace(0.0, 40.0, 161)
    return aw.gaf.GAFTable(k, theodorsen.airfoil_A(k))


@pytest.mark.parametrize("kwargs, err, match", [
    ({"max_error": "x"}, TypeError, "max_error"), ({"max_error": None}, TypeError, "max_error"),
    ({"max_error": float("nan")}, ValueError, "max_error"),
    ({"windows": (1e-300, 3.0)}, ValueError, "windows"), ({"windows": ("3", "5")}, TypeError, "windows"),
    ({"windows": (3.0 + 1j, 5.0)}, ValueError, "windows"), ({"windows": None}, TypeError, "windows"),
    ({"degree_offsets": 1.5}, ValueError, "degree_offsets"),
    ({"degree_offsets": (6, 8.5)}, ValueError, "degree_offsets"),
    ({"degree_offsets": "6"}, TypeError, "degree_offsets"), ({"degree_offsets": 10**9}, ValueError, "degree_offsets"),
    ({"n_markov": 10**12}, ValueError, "n_markov"), ({"n_markov": True}, TypeError, "n_markov"),
    ({"mode_names": "ab"}, TypeError, "mode_names"),
])
def test_asymptotic_fit_bad_arguments_are_named(plate_table, kwargs, err, match):
    with pytest.raises(err, match=match):
        asymptotic.fit(plate_table, n_markov=kwargs.pop("n_markov", 2), **kwargs)


def test_asymptotic_fit_takes_whole_float_degree_offsets(plate_table):
    a = asymptotic.fit(plate_table, n_markov=2, degree_offsets=(6.0, 8.0))
    b = asymptotic.fit(plate_table, n_markov=2)
    np.testing.assert_array_equal(a.data.markov, b.data.markov)


@pytest.mark.parametrize("fn, arg", [(theodorsen.jones_C, None), (theodorsen.jones_wagner, None),
                                     (theodorsen.jones_C, "abc"), (theodorsen.jones_wagner, [0.0, np.nan]),
                                     (theodorsen.C_laplace, None), (theodorsen.C_laplace, np.inf)])
def test_theodorsen_helpers_refuse_what_used_to_return_nan(fn, arg):
    with pytest.raises((TypeError, ValueError), match=r"\b(k|s|p)\b"):
        fn(arg)


def test_C_laplace_at_huge_p_is_the_asymptotic_value_not_nan():
    p = np.array([1e10, 1e300, 1e300j, 5e9j])
    out = theodorsen.C_laplace(p)
    assert np.all(np.isfinite(out))
    np.testing.assert_allclose(out, 0.5 + 1 / (8 * p), rtol=1e-15)
    np.testing.assert_allclose(theodorsen.C_laplace(2j * np.arange(1, 5)), theodorsen.C(2.0 * np.arange(1, 5)),
                               rtol=1e-12)
    assert theodorsen.C_laplace(0.0) == 1.0


@pytest.mark.parametrize("change, err, match", [
    ({"A2": None}, TypeError, "A2"), ({"A1": np.eye(3)}, ValueError, "A1"), ({"q": "q"}, TypeError, r"\bq\b"),
    ({"qd": np.zeros((4, 3))}, ValueError, "qd"), ({"qdd": np.full((4, 2), np.nan)}, ValueError, "qdd"),
    ({"A0": np.eye(2) * 1j}, ValueError, "A0"),
])
def test_nonmemory_force_bad_arguments_are_named(change, err, match):
    args = {"A2": np.eye(2), "A1": np.eye(2), "A0": np.eye(2), "q": np.ones((4, 2)), "qd": np.ones((4, 2)),
            "qdd": np.ones((4, 2))}
    np.testing.assert_allclose(timedomain.nonmemory_force(**args), 3 * np.ones((4, 2)))
    with pytest.raises(err, match=match):
        timedomain.nonmemory_force(**{**args, **change})


@pytest.mark.parametrize("kwargs, err, match", [
    ({"kind": "../escape"}, ValueError, "kind"), ({"kind": 3}, ValueError, "kind"),
    ({"key": None}, TypeError, "key"), ({"compute": 3}, TypeError, "compute"),
    ({"compute": lambda: [1.0]}, TypeError, "compute"), ({"compute": lambda: {"x": "text"}}, TypeError, "compute"),
    ({"shapes": "x"}, TypeError, "shapes"), ({"sources": "dlm.py"}, TypeError, "sources"),
    ({"sources": ("no_such_module",)}, ValueError, "sources"),
])
def test_cache_cached_bad_arguments_are_named(tmp_path, monkeypatch, kwargs, err, match):
    monkeypatch.setenv("AEROWORKBOOK_CACHE", str(tmp_path))
    args = {"kind": "probe", "key": {"a": 1}, "compute": lambda: {"x": np.arange(3.0)}, "shapes": None,
            "sources": ("producers.dlm",)}
    with pytest.raises(err, match=match):
        cache.cached(**{**args, **kwargs})
    assert not list(tmp_path.parent.glob("escape*"))


@pytest.fixture
def panelaero_not_pip_installed(monkeypatch, tmp_path):
    """A PanelAero importable from a checkout on sys.path but unknown to pip; its DLM's Q_jj = -I."""
    source = tmp_path / "DLM.py"
    source.write_text("# a stand-in\n")
    package = types.ModuleType("panelaero")
    module = types.ModuleType("panelaero.DLM")
    module.__file__ = str(source)
    module.calc_Qjj = lambda grid, Ma, k, method: -np.eye(grid["n"])
    package.DLM = module
    monkeypatch.setitem(sys.modules, "panelaero", package)
    monkeypatch.setitem(sys.modules, "panelaero.DLM", module)
    monkeypatch.setenv("AEROWORKBOOK_CACHE", str(tmp_path / "cache"))


def test_panelaero_importable_but_not_pip_installed_has_a_cache_key(panelaero_not_pip_installed):
    assert dlm.available()
    assert "not installed by pip" in dlm.panelaero_version()
    table = dlm.table(planform.TrapezoidalWing(), [M.heave()], [0.0, 0.5], nc=2, ns=2)
    assert table.A.shape == (2, 1, 1) and np.all(np.isfinite(table.A))


@pytest.mark.parametrize("kwargs, err, match", [
    ({"modes": [M.Mode, 3]}, TypeError, "modes"), ({"modes": [M.heave(), 3]}, TypeError, "modes"),
    ({"k": [0.1, 1j]}, ValueError, r"\bk\b"), ({"k": None}, TypeError, r"\bk\b"),
    ({"method": 3}, ValueError, "method"), ({"cache": "no"}, TypeError, "cache"),
    ({"nc": 10**5, "ns": 10**5}, ValueError, "panels"),
])
def test_dlm_bad_arguments_are_named_with_or_without_panelaero(kwargs, err, match):
    args = {"modes": [M.heave()], "k": [0.1], "nc": 2, "ns": 2, "cache": False}
    with pytest.raises(err, match=match):
        dlm.table(planform.TrapezoidalWing(), **{**args, **kwargs})


# item 6: size guards, a clear ValueError with the limit before any allocation

def test_beam_with_2000_elements_is_refused_at_once():
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=f"n_elements must be <= {beam.MAX_ELEMENTS}"):
        beam.cantilever_modes(6.0, 0.0, 1.0, 1.0, 1.0, 1.0, n_elements=2000)
    assert time.perf_counter() - t0 < 1


def test_tabulated_mode_with_2000_points_and_slopes_is_refused_at_once():
    n = 2000
    rng = np.random.default_rng(1)
    x, y = rng.uniform(-1, 1, n), rng.uniform(0, 6, n)
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=f"at most {M.MAX_TABULATED_POINTS // 2} points"):
        M.tabulated("m", x, y, x * y, dZdx=y)
    assert time.perf_counter() - t0 < 1


def test_tabulated_mode_at_its_limit_takes_seconds_not_minutes():
    n = M.MAX_TABULATED_POINTS // 2
    rng = np.random.default_rng(2)
    x, y = rng.uniform(-1, 1, n), rng.uniform(0, 6, n)
    t0 = time.perf_counter()
    mode = M.tabulated("m", x, y, x * y, dZdx=y)
    assert time.perf_counter() - t0 < 30
    Z, Zx = mode.evaluate(x[:5], y[:5])
    np.testing.assert_allclose(Z, x[:5] * y[:5], atol=1e-8)
    np.testing.assert_allclose(Zx, y[:5], atol=1e-6)


def test_panel_grid_1e5_by_1e5_is_a_value_error_not_memory_error():
    with pytest.raises(ValueError, match="GiB, above the limit"):
        planform.panel_grid(planform.TrapezoidalWing(), 1e5, 1e5)
    with pytest.raises(TypeError, match="wing"):
        planform.panel_grid("wing", 2, 2)
    with pytest.raises(ValueError, match="hinge"):
        planform.panel_grid(planform.TrapezoidalWing(), 2, 2, hinge=1.5)


# item 4: 10**400 is no length (validation.number refuses an integer beyond the range of a float).
@pytest.mark.parametrize("build", [lambda: vlm.RectangularWing(chord=10**400), lambda: vlm.Airfoil(chord=10**400),
                                   lambda: planform.TrapezoidalWing(root_chord=10**400),
                                   lambda: beam.cantilever_modes(10**400, 0.0, 1.0, 1.0, 1.0, 1.0),
                                   lambda: M.control(hinge=10**400)])
def test_a_length_of_10_to_the_400_is_a_value_error(build):
    with pytest.raises(ValueError, match="finite|chord|semispan|hinge"):
        build()


def test_wagner_of_a_million_points_is_refused_not_an_hour_of_integrals():
    t0 = time.perf_counter()
    with pytest.raises(ValueError, match=f"at most {theodorsen.MAX_WAGNER_POINTS} points"):
        theodorsen.wagner(np.linspace(0.0, 10.0, 10**6))
    assert time.perf_counter() - t0 < 1


# item 4: the helpers of these modules, as the generic probe of every parameter found them

@pytest.mark.parametrize("call, err, match", [
    (lambda: planform.panel_grid(planform.TrapezoidalWing(), 2, 2, span_lines=b"x"), TypeError, "span_lines"),
    (lambda: planform.panel_grid(planform.TrapezoidalWing(), 2, 2, span_lines=[9.0]), ValueError, "span_lines"),
    (lambda: planform.TrapezoidalWing().chord("abc"), TypeError, r"\by\b"),
    (lambda: planform.TrapezoidalWing().chord_fraction(1j, 0.0), ValueError, r"\bx\b"),
    (lambda: M.deflection([M.heave()], [1.0], "abc", 0.0), TypeError, r"\bx\b"),
    (lambda: M.heave().evaluate(0.0, 1 + 1j), ValueError, r"\by\b"),
    (lambda: M.generalized_forces("abc", [1.0], [0.0], [0.0], [1.0]), TypeError, "modes"),
    (lambda: M.generalized_forces([M.heave()], [np.nan], [0.0], [0.0], [1.0]), ValueError, "delta_cp"),
    (lambda: M.generalized_forces([M.heave()], [1.0], [0.0], [0.0], [1j]), ValueError, "area"),
    (lambda: M.fingerprint([M.heave()], None), TypeError, "points"),
    (lambda: vlm.harmonic(vlm.Airfoil(nc=8), [M.heave()], [0.5], cache="no"), TypeError, "cache"),
    (lambda: vlm.aero_data(vlm.Airfoil(nc=8), [M.heave()], n_markov=1, cache=1.0), TypeError, "cache"),
    (lambda: vlm.derivatives_at_zero(np.arange(6.0), np.arange(6.0), 2, windows="abc"), ValueError, "windows"),
    (lambda: vlm.derivatives_at_zero(np.arange(6.0), np.arange(6.0), 2, windows=[np.nan]), ValueError, "windows"),
    (lambda: vlm.grid_extrapolation([(10, 10), (20, 10), (10, 20)], ["a", "b", "c"]), TypeError, "values"),
    (lambda: vlm.grid_extrapolation([(10, 10), (20, 10), (10, 20)], [[np.nan]] * 3), ValueError, "values"),
    (lambda: vlm.grid_extrapolation(3, [1.0] * 3), TypeError, "grids"),
    (lambda: vlm.grid_extrapolation([(10, 10), (20, 10), (10, 20)], [1.0] * 3).predict("a", 1), TypeError, "nc"),
    (lambda: cache.source_digest("dlm.py"), TypeError, "sources"),
    (lambda: cache.source_digest(("no_such",)), ValueError, "sources"),
    (lambda: cache.source_digest(("core.errors",)), ValueError, "sources"),
    (lambda: dlm.data_file((1,)), TypeError, "grid"), (lambda: dlm.data_file("x"), ValueError, "grid"),
    (lambda: dlm.shipped_tables(3), TypeError, "folder"),
    (lambda: strip.StripTheory(planform.TrapezoidalWing(), [M.heave()], breaks=[7.0]), ValueError, "breaks"),
    (lambda: strip.StripTheory(planform.TrapezoidalWing(), [M.heave()], n_strips=4, n_terms=8,
                               points=16).A([1e200]), ValueError, r"\bk\b"),
    (lambda: theodorsen.airfoil_A([1e200]), ValueError, r"\bk\b"),
    (lambda: asymptotic.taylor_at_zero(np.linspace(0, 1, 12), np.ones(12), 2, 50, 1.0), ValueError, "degree"),
    (lambda: asymptotic.taylor_at_zero(np.linspace(0, 1, 12), np.ones(12), 2, 4, 0.0), ValueError, "u_max"),
    (lambda: gaf.GAFTable([0.0, 1.0], np.array([["1", "2"]]).T), TypeError, r"\bA\b"),
])
def test_helpers_name_the_bad_parameter(call, err, match):
    with pytest.raises(err, match=match):
        call()


def test_operators_cannot_be_relabelled_for_another_lattice():
    # what check_operators compares (and the matrices it vouches for) cannot change after building
    ops = vlm.Operators(vlm.RectangularWing(nc=3, ns=3), [M.heave()], 4)
    other = vlm.RectangularWing(nc=4, ns=4)
    for field, value in (("lattice_key", other.key), ("lattice", other), ("rows", 8), ("modes", ())):
        with pytest.raises(AttributeError, match="immutable"):
            setattr(ops, field, value)
    with pytest.raises(ValueError):
        ops.C[0, 0, 0] = 1.0
    with pytest.raises(ValueError, match="ops were prepared for"):
        vlm.harmonic(other, [M.heave()], [0.5], ops=ops)


# ------------------------------------------- the earlier reliability review: one test per finding, named after it

def scalar(markov):
    z = np.zeros((1, 1))
    return aw.AeroData(z, z, z, np.reshape(markov, (-1, 1, 1)))


# 9. Silent coercion.
def test_wall_given_as_a_string_is_refused():
    with pytest.raises(TypeError, match="wall must be True or False; got 'no'"):     # a wrong kind (aw.errors)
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
    with pytest.raises(TypeError, match="a Mode's name must be a string"):
        aw.modes.Mode(3, lambda x, y: x, lambda x, y: x)


# 10. Other silent wrong results.
def test_time_response_with_another_lattices_operators_is_refused():
    modes = [aw.modes.heave()]
    ops = aw.vlm.Operators(aw.vlm.RectangularWing(nc=6, ns=8), modes, 8)
    with pytest.raises(ValueError, match="ops were prepared for RectangularWing.*nc=6"):
        aw.vlm.time_response(aw.vlm.RectangularWing(nc=4, ns=4), modes, 5, ops=ops)
    with pytest.raises(ValueError, match="ops were prepared for the modes"):
        aw.vlm.time_response(aw.vlm.RectangularWing(nc=6, ns=8), [aw.modes.pitch()], 5, ops=ops)


def test_table1_rows_with_three_markov_parameters_is_refused(table1):
    with pytest.raises(ValueError, match="four Markov parameters.*got m = 3, 3 Markov parameters"):
        aw.example.table1_rows(table1.replace(markov=table1.markov[:3]))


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
    (lambda t1: aw.cases.section.structure().pk_roots(0.0, lambda k: np.eye(2)), "U"),
    (lambda t1: aw.cases.section.structure().flutter_pk(n_scan=0), "n_scan"),
    (lambda t1: aw.approximations.minimum_state([0.1, 1.0], np.ones((2, 1, 1)), [0.2], iterations=0), "iterations"),
    (lambda t1: aw.AeroData(np.zeros((0, 0)), np.zeros((0, 0)), np.zeros((0, 0)), np.zeros((1, 0, 0))), "A2"),
    (lambda t1: aw.theodorsen.series_coefficients(200), "n"),
    (lambda t1: aw.realization.diagonalize(np.full((2, 2), np.nan), np.eye(2), np.eye(2)), "F"),
    (lambda t1: aw.build_model(t1, 2).markov("1"), "n"),
])
def test_bad_calls_name_their_parameter(table1, call, name):
    with pytest.raises((ValueError, TypeError), match=rf"\b{name}\b") as info:
        call(table1)
    assert isinstance(info.value, aw.errors.AeroworkbookError) or type(info.value) in (ValueError, TypeError)


def test_lattice_data_carry_the_error_of_each_markov_parameter():
    wing = aw.vlm.RectangularWing(chord=2.0, semispan=6.0, nc=10, ns=15)
    res = aw.vlm.lattice_result(wing, aw.modes.paper_modes(), n_markov=4, max_error=np.inf)
    data = res.data
    np.testing.assert_allclose(data.markov_precision, np.clip(res.markov_errors(), np.finfo(float).eps, 0.5))
    # -int Phi = A0 - Q_st: the error of A0 over the size of -int Phi (Q_st is a direct solve)
    assert data.static_precision == pytest.approx(res.errors[2].max() / np.abs(data.minus_int_phi).max())
    assert data.precision == max(*data.markov_precision, data.static_precision)
    assert data.markov_precision[0] < data.markov_precision[-1]
    two = res.truncated(2)
    assert two.markov_precision == data.markov_precision[:2] and two.static_precision == data.static_precision
    assert two.precision == max(*data.markov_precision[:2], data.static_precision)


# Issue 14, left: the interface's last points.
def test_state_matrix_with_singular_virtual_mass_is_a_clear_error(table1):
    """A mass matrix (not positive definite) that the virtual mass -nu A2 cancels in one direction."""
    model = aw.build_model(table1.replace(precision=1e-15), 1)
    for nu in (1.0, 0.25):
        mass = nu * model.A2 + np.diag([1.0, 2.0, 0.0])          # M - nu A2 = diag(1, 2, 0)
        with pytest.raises(ValueError, match=rf"M - nu A2 is singular .* nu = {nu:g}"):
            aw.aeroelastic.state_matrix(model, mass, stiffness=np.eye(3), nu=nu)
    A = aw.aeroelastic.state_matrix(model, [1.0, 2.0, 0.3], stiffness=np.eye(3), nu=1.0)
    assert A.shape == (9, 9) and np.all(np.isfinite(A))




# Issue 23, items 4 and 6: the helpers and the size guards name their parameter.
def test_perturb_rounding_rng_none_is_a_fresh_generator():
    from aeroworkbook import rounding

    assert rounding.perturb_rounding(np.ones(3), 3, None, 4).shape == (4, 3)
    with pytest.raises(aw.errors.ArgumentTypeError, match="rng"):
        rounding.perturb_rounding(np.ones(3), 3, "rng", 4)


@pytest.mark.parametrize("field, value", [("A2", "abc"), ("A1", np.zeros((2, 2))), ("A0", np.full((3, 3), np.nan))])
def test_aerodata_nonmemory_response_and_asymptotic_series_name_the_matrix(field, value):
    from aeroworkbook.core import aerodata

    args = {"A2": np.eye(3), "A1": np.eye(3), "A0": np.eye(3), field: value}
    with pytest.raises((aw.errors.ArgumentTypeError, aw.errors.ArgumentValueError), match=field):
        aerodata.nonmemory_response(**args, k=[0.5])
    with pytest.raises((aw.errors.ArgumentTypeError, aw.errors.ArgumentValueError), match=field):
        aerodata.asymptotic_series(**args, markov=np.zeros((1, 3, 3)), k=[0.5])


def test_aerodata_asymptotic_series_wrong_markov_shape_names_markov():
    from aeroworkbook.core import aerodata

    with pytest.raises(aw.errors.ShapeError, match="markov"):
        aerodata.asymptotic_series(np.eye(3), np.eye(3), np.eye(3), np.zeros((2, 2, 2)), [0.5])


@pytest.mark.parametrize("A_of_k, match", [
    (lambda k: np.zeros((3, 3)), "2 x 2"), (lambda k: np.full((2, 2), np.nan), "NaN"),
    (lambda k: "A", "matrix of numbers"), (lambda k: 1 / 0, "ZeroDivisionError")])
def test_pk_roots_with_a_bad_A_of_k_names_A_of_k(A_of_k, match):
    system = aw.flutter.ModalSystem(np.eye(2), np.diag([1.0, 4.0]), 0.1)
    with pytest.raises((aw.errors.ArgumentTypeError, aw.errors.ArgumentValueError), match=f"A_of_k.*{match}"):
        system.pk_roots(1.0, A_of_k)


@pytest.mark.parametrize("n", [0, -1, 2.5, "200"])
def test_generalized_masses_n_0_is_refused(n):
    from aeroworkbook.cases import swept

    with pytest.raises((aw.errors.ArgumentTypeError, aw.errors.ArgumentValueError), match="n must"):
        swept.generalized_masses(n=n)


def test_generalized_masses_n_20000_is_refused_naming_n():
    from aeroworkbook.cases import swept

    with pytest.raises(aw.errors.ArgumentValueError, match="generalized_masses with n = 20000"):
        swept.generalized_masses(n=20000)


# the fuzz over every public module (benchmarks/fuzz_api.py, every callable of every module's __all__):
# what it found in the helpers of realization, rounding, validation, storage and the cases

def _named(name, call):
    """call() raises a ValueError or TypeError whose message names `name` (nothing else leaks)."""
    with pytest.raises((ValueError, TypeError)) as info:
        call()
    assert name in str(info.value), str(info.value)


@pytest.mark.parametrize("call", [aw.realization.markov_sequence, aw.realization.sequence_precision,
                                  aw.realization.sequence_error])
@pytest.mark.parametrize("data", ["x", 3.0, object()])
def test_markov_sequence_of_something_not_aerodata_names_data(call, data):
    _named("data", lambda: call(data, 1))


@pytest.mark.parametrize("data", ["x", 3.0, None])
def test_mark_reported_of_something_not_aerodata_names_data(data):
    _named("data", lambda: aw.realization.mark_reported(data))


@pytest.mark.parametrize("lam", ["abc", [np.nan, 1.0], [1.0, np.inf], object(), [[1.0, 2.0], [3.0, 4.0]]])
def test_order_poles_of_text_nan_or_a_matrix_names_lam(lam):
    """Text was read as complex('abc') (a numpy message), a NaN pole sorted silently, a matrix flattened."""
    _named("lam", lambda: aw.realization.order_poles(lam))
    _named("lam", lambda: aw.realization.pole_order(lam))


def test_match_poles_of_a_nan_pole_names_it():
    poles = np.array([-1.0 + 0j, -2.0 + 1j])
    _named("reference", lambda: aw.realization.match_poles([np.nan, 1.0], poles))
    _named("poles", lambda: aw.realization.match_poles(poles, ["a", "b"]))
    np.testing.assert_array_equal(aw.realization.match_poles(poles, poles[::-1]), poles)


def test_static_condition_checks_its_matrices():
    """H_shifted of the wrong width, text for G or NaN in F gave a numpy error, a NaN model or a result."""
    F, G, H = -np.eye(2), np.ones((2, 1)), np.ones((1, 2))
    np.testing.assert_array_equal(aw.realization.static_condition(F, G, H), -H)
    _named("F", lambda: aw.realization.static_condition(np.full((2, 2), np.nan), G, H))
    _named("G", lambda: aw.realization.static_condition(F, "abc", H))
    _named("G", lambda: aw.realization.static_condition(F, np.ones((3, 1)), H))
    _named("H_shifted", lambda: aw.realization.static_condition(F, G, np.ones((1, 3))))


@pytest.mark.parametrize("seq", [np.ones((2, 2, 2)) + 1j, np.ones((2, 2, 2, 1)), object()])
def test_balance_of_complex_or_misshapen_markov_parameters_names_seq(seq):
    """A complex sequence lost its imaginary part (a ComplexWarning only), a 4-D one gave an IndexError."""
    _named("seq", lambda: aw.realization.balance(seq))


def test_uncertainty_from_keywords_checks_markov_and_minus_int_phi():
    table1 = aw.paper.table1()
    _named("markov", lambda: aw.aerodata.uncertainty_from_keywords("abc", table1.minus_int_phi))
    _named("markov", lambda: aw.aerodata.uncertainty_from_keywords(table1.markov * np.nan, table1.minus_int_phi))
    _named("minus_int_phi", lambda: aw.aerodata.uncertainty_from_keywords(table1.markov, "abc"))
    _named("minus_int_phi", lambda: aw.aerodata.uncertainty_from_keywords(table1.markov, np.ones((2, 2))))


@pytest.mark.parametrize("flops", [np.nan, "abc", 1 + 1j, None, -1.0, 10**400])
def test_check_work_refuses_an_amount_it_cannot_compare(flops):
    """NaN > limit is False: a NaN or negative estimate passed the guard; text or complex raised a bare
    comparison TypeError; 10**400 an OverflowError in the message's formatting."""
    _named("flops probe", lambda: aw.validation.check_work(flops, "flops probe", "use less"))


@pytest.mark.parametrize("precision", [np.nan, np.inf, -1.0, 0.0, 1 + 1j, object()])
def test_printed_digits_of_a_precision_that_is_not_positive_names_precision(precision):
    _named("precision", lambda: aw.rounding.printed_digits(precision))
    assert aw.rounding.printed_digits(5e-5) == 5


def test_span_of_complex_values_is_refused_not_cut():
    _named("values", lambda: aw.rounding.span(np.array([1.0 + 1j, 2.0])))
    assert aw.rounding.span(np.array([1.0, np.nan])) == "undetermined"


def test_validation_helpers_name_their_bad_arguments():
    _named("a", lambda: aw.validation.frozen("abc"))
    _named("value", lambda: aw.validation.read_only_copy([[1.0], [1.0, 2.0]]))
    for limit in ("3", 2.5, True, 2):
        _named("limit", lambda limit=limit: aw.validation.show("text", limit))


def test_storage_names_a_bad_path_writer_or_staged_list(tmp_path):
    from aeroworkbook.producers import storage

    for path in (3, None, b"out.txt", object()):
        _named("path", lambda path=path: storage.atomic_write(path, lambda tmp: tmp.write_text("x")))
        _named("tmp", lambda path=path: storage.remove(path))
    _named("write", lambda: storage.atomic_write(tmp_path / "a.txt", "not a function"))
    _named("staged", lambda: storage.commit(3.0))
    _named("staged", lambda: storage.commit([("only one",)]))
    assert not list(tmp_path.iterdir())                     # nothing was left behind
    assert storage.atomic_write(tmp_path / "a.txt", lambda tmp: tmp.write_text("x")).read_text() == "x"


@pytest.mark.parametrize("field, value", [("number", "3"), ("number", 0), ("element", "x"), ("element", (0, "a")),
                                          ("memory", "yes"), ("db", 2), ("caption", 3), ("log_amplitude", None)])
def test_figure_spec_checks_its_fields(field, value):
    """FigureSpec took any value (a figure numbered '3', element 'x'), which failed later in drawing."""
    spec = dict(number=2, element=(0, 0), memory=False, db=True, caption="Fig. 2")
    _named(field, lambda: aw.example.FigureSpec(**{**spec, field: value}))


def test_error_table_and_figure_curves_check_models_data_and_reference():
    """models as text gave AttributeError ('str' has no 'items'), data as text NaN rows, A_ref as text a
    TypeError of string indices."""
    table1 = aw.paper.table1()
    model = aw.build_model(table1.replace(precision=1e-15), 1)
    k = np.array([0.05, 0.5, 2.0])
    A = np.ones((3, 3, 3), complex)
    rows = aw.example.error_table({"p1": model}, table1, k, A)
    assert np.all(np.isfinite([r[b[0]] for r in rows for b in aw.example.BANDS]))
    for bad, name in (("x", "models"), ({"p1": "m"}, "models['p1']")):
        _named(name, lambda bad=bad: aw.example.error_table(bad, table1, k, A))
        _named(name, lambda bad=bad: aw.example.figure_curves(2, bad, table1, k, k, A))
    _named("data", lambda: aw.example.error_table({"p1": model}, "x", k, A))
    _named("data", lambda: aw.example.figure_curves(2, {"p1": model}, 3.0, k, k, A))
    for bad in ("abc", A[:2], A * np.nan):
        _named("A_ref", lambda bad=bad: aw.example.error_table({"p1": model}, table1, k, bad))
        _named("A_ref", lambda bad=bad: aw.example.figure_curves(2, {"p1": model}, table1, k, k, bad))
    _named("k_ref", lambda: aw.example.figure_curves(2, {"p1": model}, table1, k, "abc", A))
    _named("k", lambda: aw.example.figure_curves(2, {"p1": model}, table1, k + 1j, k, A))


def test_table_texts_check_their_rows():
    rows = aw.example.error_table({"p1": aw.build_model(aw.paper.table1().replace(precision=1e-15), 1)},
                                  aw.paper.table1(), [0.05, 0.5, 2.0], np.ones((3, 3, 3), complex))
    for bad in ("x", 3.0, [{"model": "p1"}]):
        _named("rows", lambda bad=bad: aw.example.error_table_text(bad))
        _named("rows", lambda bad=bad: aw.example.worst_error(bad, "p1", "k > 1"))
        _named("rows", lambda bad=bad: aw.example.table2_text(bad))
    _named("band", lambda: aw.example.worst_error(rows, "p1", "high"))          # was a KeyError
    assert aw.example.worst_error(rows, "p1", "k > 1") >= 0


def test_rows_comparison_and_row_ratios_check_their_arguments():
    """row_ratios leaked IndexError for text or 4-D arrays; comparison's errors named 'grid', not
    default_grid, and dlm_data as text gave a TypeError of string indices."""
    B = np.ones((2, 3, 3))
    for bad in ("abc", object(), np.ones((2, 3, 3, 1)), B * np.nan):
        _named("A", lambda bad=bad: aw.rows.row_ratios(bad, B))
        _named("B", lambda bad=bad: aw.rows.row_ratios(B, bad))
    _named("k_min", lambda: aw.rows.row_ratios(B, B, "low"))
    for grid in ((0, 3), ("a", 3), 3):
        _named("default_grid", lambda grid=grid: aw.rows.comparison(grid, {}))
    for data in ("x", 3.0, {"k": [0.1]}):
        _named("dlm_data", lambda data=data: aw.rows.comparison((4, 4), data))
    _named("grids", lambda: aw.rows.lattice_extrapolated([0.1], 3.0))


def test_swept_grid_points_and_mass_per_area_checked():
    """grid = 3 gave 'cannot unpack non-iterable int', (2.5, 2.5) a file name with 2.5 in it; points = '3'
    a comparison TypeError; mass_per_area took text for x and dropped an imaginary part of y."""
    for grid in (3, (0, 0), ("a", "a"), (2.5, 2.5)):
        _named("grid", lambda grid=grid: aw.swept.data_file(grid))
        _named("grid", lambda grid=grid: aw.swept.modes_signature(grid))
        _named("grid", lambda grid=grid: aw.swept.dlm_table(grid))
    for points in ("3", 2.5, np.nan, 0):
        _named("points", lambda points=points: aw.swept.modes_signature(aw.swept.GRID, points=points))
    _named("x", lambda: aw.swept.mass_per_area("abc", [1.0]))
    _named("y", lambda: aw.swept.mass_per_area([0.0], [1.0 + 1j]))
    _named("x and y", lambda: aw.swept.mass_per_area(np.zeros(2), np.zeros(3)))
    assert aw.swept.mass_per_area(0.0, 0.0) == pytest.approx(1.0)


def test_state_matrix_message_of_a_misshapen_mass_names_masses():
    model = aw.build_model(aw.paper.table1().replace(precision=1e-15), 1)
    _named("masses", lambda: aw.aeroelastic.state_matrix(model, 3.0, [0.1, 0.2, 0.3]))


@pytest.mark.parametrize("n_markov", ["3", 2.5, None, 10**12])
def test_swept_data_refuses_a_bad_n_markov_before_computing_the_table(n_markov):
    """A bad n_markov was refused only after strip theory's table was computed (2 s a call); now at once
    (0.5 s leaves room for a loaded machine: the check itself takes microseconds)."""
    aw.swept.strip_theory.cache_clear()
    t0 = time.perf_counter()
    _named("n_markov", lambda: aw.swept.data(n_markov))
    _named("n_markov", lambda: aw.swept.frequency_route(n_markov=n_markov))
    assert time.perf_counter() - t0 < 0.5


# the modules the fuzz left under its bar: planform.stations, report.reproduce, ui.sources, ui.flutter_state

@pytest.mark.parametrize("edges", [3.0, object(), "abc", [1.0, 1.0], [0.0, np.nan], [-1e308, 1e308]])
def test_stations_of_one_edge_an_object_or_an_overflowing_span_names_edges(edges):
    """edges = 3.0 gave 'need at least one array to concatenate', an object a float() TypeError, and two
    edges 2e308 apart a cast warning and nonsense counts."""
    _named("edges", lambda: planform.stations(edges, 8))


@pytest.mark.parametrize("n", [2.5, True, np.nan, 0, -(10**12), "8"])
def test_stations_of_a_fractional_bool_or_nan_n_names_n(n):
    """n = 2.5, True and NaN were taken (NaN as a garbage integer count), n <= 0 as one interval a part."""
    _named("n", lambda: planform.stations([0.0, 1.0, 6.0], n))


def test_stations_n_10_to_12_is_refused_naming_n_not_a_memory_error():
    _named("n = 1000000000000", lambda: planform.stations([0.0, 1.0, 6.0], 10**12))


def test_stations_still_puts_the_inner_edges_on_the_grid():
    y = planform.stations([6.0, 0.0, 1.0], 8.0)              # in any order; a whole float is a count
    assert y[0] == 0.0 and y[-1] == 6.0 and 1.0 in y
    assert y.size - 1 == 8                                   # 1 interval on [0, 1], 7 on [1, 6]
    np.testing.assert_allclose(np.diff(y[1:]), 5.0 / 7, rtol=1e-14)


@pytest.mark.parametrize("lattice_data", ["x", 3.0, object(), None])
def test_write_table1_of_something_not_aerodata_names_lattice_data(tmp_path, lattice_data):
    """The message said 'ours must be AeroData', a name the caller never wrote; and the directory was made."""
    from aeroworkbook.report import reproduce

    out = tmp_path / "out"
    _named("lattice_data", lambda: reproduce.write_table1(out, lattice_data))
    assert not out.exists()


def _reference_fields():
    return dict(label="ref", k=np.array([0.1, 1.0]), A=np.ones((2, 3, 3), complex), data=None)


@pytest.mark.parametrize("field, value, name", [
    ("label", 3, "label"), ("label", b"text", "label"), ("k", "abc", "k"), ("k", [np.nan, 1.0], "k"),
    ("k", [[0.1], [1.0]], "k"), ("k", [0.1 + 1j, 1.0], "k"), ("k", object(), "k"), ("A", "abc", "A"),
    ("A", np.ones((2, 3, 3, 1)), "A"), ("A", np.ones((3, 3, 3)), "A"), ("A", np.ones((2, 3, 2)), "A"),
    ("A", np.full((2, 3, 3), np.nan), "A"), ("A", object(), "A"), ("data", 3.0, "data"),
])
def test_reference_checks_its_fields(field, value, name):
    """Reference took any label, k and A (text, NaN, complex k, A of another length), failing only in drawing."""
    from aeroworkbook.ui import sources

    _named(f"Reference {name}", lambda: sources.Reference(**{**_reference_fields(), field: value}))


def test_reference_data_of_other_modes_than_a_is_refused_and_arrays_are_read_only():
    from aeroworkbook.ui import sources

    _named("Reference data", lambda: sources.Reference(**{**_reference_fields(), "A": np.ones((2, 2, 2)),
                                                          "data": aw.paper.table1()}))
    k = np.array([0.1, 1.0])
    ref = sources.Reference("ref", k, np.ones((2, 3, 3)), aw.paper.table1())
    k[0] = 9.0                                               # the caller's array stays theirs
    assert ref.k[0] == 0.1 and ref.A.dtype == complex
    with pytest.raises(ValueError):
        ref.A[0, 0, 0] = 2.0


def _flutter_system_fields():
    import dataclasses

    from aeroworkbook.ui import flutter_state

    return {f.name: getattr(flutter_state.SECTION, f.name) for f in dataclasses.fields(flutter_state.SECTION)}


@pytest.mark.parametrize("field, value", [
    ("name", 3), ("label", b"text"), ("reference_label", object()), ("structure", 3), ("reference", "f"),
    ("aero_model", None), ("describe", "f"), ("stability", None), ("U_max", "abc"), ("U_max", 1 + 1j),
    ("U_max", np.nan), ("U_max", np.inf), ("U_max", 0.0), ("p_max", "3"), ("p_max", 2.5), ("p_max", True),
    ("p_max", -1), ("p_max", 10**12), ("p_max", 21), ("sliders", "yes"), ("sliders", 2), ("sliders", 0.5),
])
def test_flutter_system_checks_its_fields(field, value):
    """FlutterSystem took any value (U_max NaN, p_max 2.5 or 10**12, sliders 'yes'), which failed later in the
    explorer; p_max is capped at P_MAX_LIMIT = 20 (beyond p = 8 the section's exact Hankel matrix is singular)."""
    from aeroworkbook.ui import flutter_state

    _named(f"FlutterSystem {field}", lambda: flutter_state.FlutterSystem(**{**_flutter_system_fields(),
                                                                            field: value}))


def test_flutter_system_of_valid_fields_keeps_them_as_numbers():
    from aeroworkbook.ui import flutter_state

    system = flutter_state.FlutterSystem(**{**_flutter_system_fields(), "U_max": 4, "p_max": 4.0})
    assert (system.U_max, system.p_max) == (4.0, 4) and type(system.p_max) is int


@pytest.mark.parametrize("n_speeds", [10**12, 1001])
def test_flutter_state_n_speeds_10_to_12_is_refused_at_once_not_a_memory_error(n_speeds):
    """n_speeds = 10**12 ran into a MemoryError; each speed costs tens of ms, so the cap is refused before
    any work (0.5 s leaves room for a loaded machine: the check takes microseconds)."""
    from aeroworkbook.ui import flutter_state

    t0 = time.perf_counter()
    _named("n_speeds", lambda: flutter_state.flutter_state(n_speeds=n_speeds))
    assert time.perf_counter() - t0 < 0.5


def test_live_canvases_name_their_bad_arguments():
    """The live panels' size, their accessible names and the blitter's figure and drawing function."""
    from aeroworkbook.ui import canvas

    for args, name in (((10**9, 300), "width_px"), (("a", 300), "width_px"), ((420, 2.5), "height_px")):
        with pytest.raises((ValueError, TypeError), match=name):
            canvas.live_figure(*args)
    for names in ("ab", ("a",), (1, 2), ("a", "b", "c")):
        with pytest.raises(TypeError, match="names"):
            canvas.live_panels(names)
    with pytest.raises(TypeError, match="fig"):
        canvas.Blitter("x", print)
    with pytest.raises(TypeError, match="draw_dynamic"):
        canvas.Blitter(canvas.live_figure(420, 390), 3)
    from matplotlib.figure import Figure

    with pytest.raises(TypeError, match="fig"):
        canvas.still_html("a figure")
    figures, page = canvas.live_panels()
    blitter = canvas.Blitter(figures[0], lambda fig: None)
    for blitters in (None, [], "ab", [figures[0]], [blitter, Figure()]):
        with pytest.raises(TypeError, match="blitters"):
            canvas.live_row(blitters, page)
    with pytest.raises(TypeError, match="page"):
        canvas.live_row([blitter], "page")
    with pytest.raises(TypeError, match="still"):
        canvas.live_row([blitter], page, still="no")


# issue 23 in the ui modules: the explorers' helpers, figures, widgets and canvases

def _ui_table1():
    return aw.paper.table1(), aw.build_model(aw.paper.table1(), 1)


@pytest.mark.parametrize("field, value, name", [
    ("p", 2.5, "p"), ("p", True, "p"), ("p", 10**12, "p"), ("p", -(10**12), "p"), ("p", float("nan"), "p"),
    ("static", "yes", "static"), ("static", 2, "static"), ("static", 0.5, "static"),
    ("model", "x", "model"), ("model", 3.0, "model"), ("model", object(), "model"),
    ("k", [float("nan"), 1.0], "k"), ("k", [1j, 1.0], "k"), ("k", [[0.1], [1.0]], "k"), ("k", object(), "k"),
    ("data", "x", "data"), ("method", "pade", "method"),
])
def test_corner_responses_refuses_what_it_took_p_2_5_static_yes_model_x_complex_k(field, value, name):
    """corner_responses took p = 2.5 (as 2), True, 10**12 (an empty answer), static 'yes', any model, a NaN,
    complex or (2, 1) k; p = NaN said "cannot convert float NaN to integer"."""
    from aeroworkbook.ui import state

    table1, model = _ui_table1()
    args = {"data": table1, "p": 1, "static": False, "model": model, "k": [0.1, 1.0], **{field: value}}
    _named(name, lambda: state.corner_responses(**args))


def test_corner_responses_at_other_k_of_the_same_length_are_not_the_cached_ones():
    """The memory was keyed by len(k): the corners' A(k) at k = (1, 0.1) came back as those at (0.1, 1).
    Reversing k must reverse the answer; both come from the same arithmetic per k, so they agree to
    round-off (rtol 1e-12 is far above it and far below the 100 % difference of the stale answer)."""
    from aeroworkbook.ui import state

    table1, model = _ui_table1()
    forward = state.corner_responses(table1, 1, False, model, [0.1, 1.0])
    backward = state.corner_responses(table1, 1, False, model, [1.0, 0.1])
    assert forward.shape[0] > 0
    np.testing.assert_allclose(backward, forward[:, ::-1], rtol=1e-12)


@pytest.mark.parametrize("call", ["determine_stability", "explorer_model", "order_available"])
@pytest.mark.parametrize("p", [True, float("nan"), 2.5, "3"])
def test_explorer_helpers_refuse_p_true_and_p_nan_naming_p(call, p):
    """determine_stability and explorer_model took p = True (as 1), and p = NaN said "cannot convert float
    NaN to integer"; order_available took any p and static."""
    from aeroworkbook.ui import sources, state

    table1, _ = _ui_table1()
    first = sources.DEFAULT_SOURCE if call == "determine_stability" else table1
    _named("p", lambda: getattr(state, call)(first, p, False))
    _named("static", lambda: getattr(state, call)(first, 1, "yes"))


@pytest.mark.parametrize("data", ["x", 3.0, object()])
def test_order_available_of_something_not_aerodata_names_data_not_attribute_error(data):
    from aeroworkbook.ui import state

    _named("data", lambda: state.order_available(data, 1, False))


@pytest.mark.parametrize("element, kind", [(3, ValueError), (("a", "a"), TypeError), ((2.5, 2.5), TypeError),
                                           ((3, 0), ValueError), ((0, -1), ValueError), ((0, 0, 0), ValueError)])
def test_explorer_frame_element_3_or_a_a_or_2_5_named_not_truncated(element, kind):
    """explorer_frame said "'int' object is not iterable" for element = 3 and "invalid literal for int()"
    for ('a', 'a'), and took (2.5, 2.5) as (2, 2); explorer_state refuses them alike."""
    from aeroworkbook.ui import sources, state

    for call in (lambda: state.explorer_frame(sources.DEFAULT_SOURCE, element),
                 lambda: state.explorer_state(sources.DEFAULT_SOURCE, 1, False, element)):
        with pytest.raises(kind, match="element"):
            call()


def test_explorer_frame_of_element_0_0_is_the_db_frame():
    from aeroworkbook.ui import sources, state

    assert state.explorer_frame(sources.DEFAULT_SOURCE, (0, 0)).db
    assert not state.explorer_frame(sources.DEFAULT_SOURCE, [1, 0]).db


@pytest.mark.parametrize("bad", ["x", 3.0, object()])
def test_figures_given_no_axes_or_no_state_name_the_parameter_not_attribute_error(bad):
    """ExplorerFigure(poles_ax='x'), FlutterFigure(ax_locus|ax_g|ax_w='x'), draw_state('x') and
    draw_flutter_state('x') leaked AttributeError ('str' object has no attribute 'axvspan'); bode_axes = 3.0
    said "cannot unpack non-iterable float object"."""
    from matplotlib.figure import Figure

    from aeroworkbook.ui import figures

    axes = Figure().subplots(1, 3)
    _named("poles_ax", lambda: figures.ExplorerFigure(bad, axes[1:]))
    _named("bode_axes", lambda: figures.ExplorerFigure(axes[0], bad))
    _named("bode_axes", lambda: figures.ExplorerFigure(axes[0], (axes[1], bad)))
    for n, name in enumerate(("ax_locus", "ax_g", "ax_w")):
        given = list(axes)
        given[n] = bad
        _named(name, lambda given=given: figures.FlutterFigure(*given))
    _named("state", lambda: figures.draw_state(bad))
    _named("state", lambda: figures.draw_flutter_state(bad))


@pytest.mark.parametrize("U", ["abc", 1 + 1j, object(), float("inf"), -float("inf"), float("nan"), None, 0.0, 100.0])
def test_flutter_explorer_U_abc_or_inf_or_none_is_refused_not_clamped_by_the_slider(U):
    """flutter_explorer(U='abc' | 1+1j | object()) leaked a TraitError; U = +-inf and None were clamped by
    the speed slider (to its end or its default) without a word."""
    _named("U", lambda: aw.widgets.flutter_explorer("section", U))


@pytest.mark.parametrize("summary", [3, b"text", object(), None])
def test_folded_summary_3_is_refused_at_the_call_not_when_entered(summary):
    """folded(summary=3) returned a context manager; the check ran only on entering the block."""
    _named("summary", lambda: aw.widgets.folded(summary))


def test_folded_still_folds_what_the_block_prints(capsys):
    with aw.widgets.folded("the answer"):
        print("42")
    assert capsys.readouterr().out == "42\n"        # a plain interpreter: printed as the block would have


@pytest.mark.parametrize("field, value", [
    ("description", 3), ("description", b"text"), ("description", object()),
    ("min", "3"), ("min", 2.5), ("min", True), ("min", float("nan")), ("min", 10**12), ("min", -(10**12)),
    ("max", "3"), ("max", 2.5), ("max", True), ("max", float("nan")), ("max", 10**12), ("max", -(10**12)),
    ("value", "3"), ("value", 2.5), ("value", True), ("value", float("nan")), ("value", 10**12),
    ("value", -(10**12)), ("continuous_update", "yes"),
])
def test_slider_min_nan_or_10_to_12_or_description_3_named_not_trait_error(field, value):
    """slider leaked TraitError for description = 3 and min|max|value = NaN, and for min = 10**12 ("setting
    min > max"); it took description b'text' and min/max/value '3', 2.5, True or +-10**12 (clamped)."""
    args = {"description": "p", "min": 0, "max": 3, "value": 1, **{field: value}}
    _named("min" if field == "max" and value == -(10**12) else field, lambda: aw.widgets.slider(**args))


def test_slider_of_valid_arguments_keeps_them():
    s = aw.widgets.slider("order p", 0, 4, 2.0)
    assert (s.min, s.max, s.value, s.description, s.continuous_update) == (0, 4, 2, "order p", False)


@pytest.mark.parametrize("names", ["x", 3.0, object(), {"a b": "name"}, {"panel": 3}, {"panel": "n" * 201}])
def test_accessibility_html_names_x_refused_not_json_error(names):
    """accessibility_html(names='x' | 3.0) was accepted (a script iterating a string's letters as CSS
    classes); names = object() said "Object of type object is not JSON serializable"."""
    from aeroworkbook.ui import canvas

    _named("names", lambda: canvas.accessibility_html(names))
