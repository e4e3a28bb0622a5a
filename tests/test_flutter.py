"""Flutter from p-k and from the state equation (Eqs. 2 and 15)."""


import numpy as np
import pytest

import aeroworkbook as aw
from aeroworkbook import theodorsen as th
from aeroworkbook.cases import section as textbook
from aeroworkbook.dynamics.flutter import FlutterPoint, NoFlutter, TypicalSection, interpolate_A


@pytest.fixture(scope="module")
def section():
    return textbook.structure()


@pytest.fixture(scope="module")
def pk(section):
    return section.flutter_pk()


def test_pk_against_textbook(pk):
    assert pk.speed == pytest.approx(2.2, rel=0.01)          # the textbook's "near 2.2"
    assert 0.55 < pk.frequency < 0.75


def test_pk_root_is_neutral_at_flutter(section, pk):
    roots = section.pk_roots(pk.speed, section.theodorsen)
    assert np.max(roots.real) == pytest.approx(0.0, abs=1e-6)
    # At the flutter point the harmonic aerodynamics is exact, so the determinant vanishes there.
    p = roots[np.argmax(roots.real)]
    D = p**2 * section.M + section.K - section.nu * pk.speed**2 * th.airfoil_A([p.imag / pk.speed], section.a)[0]
    assert abs(np.linalg.det(D)) < 1e-8


def test_state_space_p2_close_to_pk(section, pk):
    p2 = section.flutter_state_space(section.aero_model(2))
    assert p2.speed == pytest.approx(pk.speed, rel=0.03)
    assert p2.speed == pytest.approx(2.2, rel=0.035)
    static = section.flutter_state_space(section.aero_model(2, static=True))
    assert static.speed == pytest.approx(pk.speed, rel=0.005)
    # Without the static condition every order is low; from p = 2 on it converges from below.
    speeds = [section.flutter_state_space(section.aero_model(p)).speed for p in (1, 2, 3, 4)]
    assert all(s < pk.speed for s in speeds) and np.all(np.diff(speeds[1:]) > 0)


def test_state_space_at_low_speed_is_the_structure_with_added_mass(section):
    model = section.aero_model(2)
    r = section.state_space_roots(model, 0.02)   # nu U^2 ~ 3e-6: the air hardly acts
    osc = np.sort(r[r.imag > 1e-9].imag)
    # what remains at low speed is the structure with the air's added mass, M - nu A2
    Mt = section.M - section.nu * model.A2
    expected = np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(Mt, section.K)).real))
    np.testing.assert_allclose(osc, expected, rtol=1e-3)


def _uniform_plate_masses() -> np.ndarray:
    """Eq. (3) for the uniform plate (mu = 1) of Eq. (30)'s modes, by separating x and y: every mode is a
    product Z(x) Z(y), the flap's on 0.2 <= x <= 1, 3.6 <= y <= 6.  The y integrals by quad, the x ones by
    hand (polynomials)."""
    from scipy.integrate import quad

    bend = aw.modes.bending().evaluate
    Zb = lambda y: float(bend(0.0, y)[0])                              # noqa: E731
    Zt = lambda y: np.sin(np.pi * y / 12)                              # noqa: E731
    int_y = lambda f, a, b: quad(f, a, b, epsabs=0, epsrel=1e-12)[0]   # noqa: E731
    M = np.zeros((3, 3))
    M[0, 0] = 2.0 * int_y(lambda y: Zb(y) ** 2, 0, 6)                  # int dx over the chord = 2
    M[1, 1] = (2 / 3) * int_y(lambda y: Zt(y) ** 2, 0, 6)              # int x^2 dx = 2/3
    M[2, 2] = (0.8**3 / 3) * 2.4                                       # int (x - 0.2)^2 dx times the flap's span
    M[0, 2] = M[2, 0] = -(0.8**2 / 2) * int_y(Zb, 3.6, 6)              # Z_c = -(x - 0.2)
    M[1, 2] = M[2, 1] = ((1 - 0.2**3) / 3 - 0.1 * (1 - 0.2**2)) * int_y(Zt, 3.6, 6)   # int x (x - 0.2) dx
    return M                                                           # M12 = 0: x odd against 1 even


def test_example_structure_keeps_the_mass_couplings_of_eq_3():
    """Issue 25: `example.structure()` kept only the diagonal of M.  Its M is Eq. (3) in full, the same as
    notebook 10 assembles: M13 = -0.558, M23 = +0.527.  Tolerance: the midpoint rule on 400 x 400 points
    (cell edges on the hinge and the flap's inboard edge) errs by L h^2 f'' / 24 per direction: in x,
    h = 0.005, at most a relative 1.0e-5 (M33's (x - 0.2)^2); in y, h = 0.015 and |f''/f| <= 0.1, about
    1e-6.  So rtol 2e-5; M12 vanishes by symmetry, to round-off."""
    M = aw.example.structure().M
    exact = _uniform_plate_masses()
    np.testing.assert_allclose(M[[0, 1, 2, 0, 1], [0, 1, 2, 2, 2]], exact[[0, 1, 2, 0, 1], [0, 1, 2, 2, 2]],
                               rtol=2e-5)
    np.testing.assert_array_equal(M, M.T)
    assert abs(M[0, 1]) < 1e-12
    assert (round(M[0, 2], 3), round(M[1, 2], 3)) == (-0.558, 0.527)
    np.testing.assert_array_equal(aw.example.generalized_masses(), M)     # the one place M is computed


def test_wing_flutters_lower_with_the_full_mass_matrix():
    """Issue 25: with the couplings of Eq. (3) the p-k flutter speed on the lattice's A(k) is 3.106, 4.8 %
    below 3.263 with the diagonal alone (notebook 10 prints both to three decimals, so |error| <= 5e-4 from
    the rounding; the search is converged to 1e-12 relative).  The explorer's wing is this structure."""
    wing = aw.example.structure()
    diagonal = aw.example.STRUCTURE.modal_system(np.diag(np.diag(wing.M)))
    k_grid = np.logspace(-3, 1.5, 200)
    A = interpolate_A(k_grid, aw.example.reference(k=k_grid))
    full, diag = wing.flutter_pk(A, U_max=10), diagonal.flutter_pk(A, U_max=10)
    assert full.speed == pytest.approx(3.106, abs=5e-4) and full.frequency == pytest.approx(0.603, abs=5e-4)
    assert diag.speed == pytest.approx(3.263, abs=5e-4) and diag.frequency == pytest.approx(0.610, abs=5e-4)
    coupled = np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(wing.M, wing.K)).real))
    np.testing.assert_allclose(coupled, [0.25, 0.93, 2.70], atol=5e-3)    # notebook 10: the flap at 2.70, not 1.60
    explorer = aw.widgets.flutter_state("wing", U=3.0, p=1, static=False)     # its own scan of U: the same root
    assert explorer.flutter_pk.speed == pytest.approx(full.speed, rel=1e-6)   # to the p-k iteration's tolerance


def test_wing_state_space_matches_pk_on_the_lattice():
    wing = aw.example.structure()
    assert wing.nu == pytest.approx(0.0113, abs=1e-4)
    np.testing.assert_allclose(np.diag(wing.K) / np.diag(wing.M), [0.25**2, 1.0, 1.6**2])
    k_grid = np.logspace(-3, 1.5, 200)
    A = aw.example.reference(k=k_grid)
    pk = wing.flutter_pk(interpolate_A(k_grid, A), U_max=10)
    with pytest.warns(aw.IllConditionedWarning):
        third = aw.build_model(aw.example.data(), 1)
        model = aw.build_model(aw.example.data(), 2, static=True)
        unstable = aw.build_model(aw.example.data(), 1, static=True)
    # The third-order model is stable over the whole sampled error box and flutters 6-7 % below p-k there
    # (notebook 10: U_F = 2.89 to 2.92 against 3.106, -7.0 % to -6.0 % over 65 copies of the data); the
    # bounds leave 1 % either side for the corners of the error box not sampled.
    ss3 = wing.flutter_state_space(third, U_max=10)
    assert -0.08 < ss3.speed / pk.speed - 1 < -0.05
    # The sixth-order static model's stability is not determined by the data: where this machine's
    # round-off makes it stable, it flutters within 1 % of p-k (notebook 10, over the stable corners).
    if model.is_stable():
        ss = wing.flutter_state_space(model, U_max=10)
        assert ss.speed == pytest.approx(pk.speed, rel=0.01)
        assert ss.frequency == pytest.approx(pk.frequency, rel=0.02)
    with pytest.raises(ValueError, match="model: the aerodynamic model .* is itself unstable"):
        wing.flutter_state_space(unstable)


def test_bad_sections():
    with pytest.raises(ValueError, match="must exceed x_theta"):
        textbook.structure(e=0.5, r2=0.1)
    with pytest.raises(ValueError, match="positive"):
        textbook.structure(mu=-1)
    with pytest.raises(ValueError, match="on the chord"):
        textbook.structure(a=-2)


def test_no_flutter_is_a_result_with_the_speeds_searched(section):
    """Below U = 1 the section does not flutter: a result saying so and where it looked, not a ValueError
    (which a bare `except ValueError` would confuse with a bad argument)."""
    result = section.flutter_pk(U_max=1.0, n_scan=11)
    assert isinstance(result, NoFlutter) and not result.found
    assert result.searched == pytest.approx((1.0 / 11, 1.0)) and result.method == "p-k, exact Theodorsen"
    assert str(result) == "no flutter below U = 1 (p-k, exact Theodorsen)"
    with pytest.raises(AttributeError, match=r"no flutter for 0.0909091 <= U <= 1 .*check .found"):
        result.speed  # noqa: B018
    state = section.flutter_state_space(section.aero_model(2), U_max=1.0, n_scan=11)
    assert not state.found and state.searched[1] == 1.0
    found = section.flutter_pk()
    assert isinstance(found, FlutterPoint) and found.found and found.searched == pytest.approx((6.0 / 121, 6.0))


@pytest.mark.parametrize("call, name", [
    (lambda s: s.flutter_pk(U_max=-1.0), "U_max"),
    (lambda s: s.flutter_pk(n_scan=1), "n_scan"),
    (lambda s: s.flutter_state_space(s.aero_model(2), U_max=float("nan")), "U_max"),
    (lambda s: s.pk_locus(s.theodorsen, [1.0, -2.0]), "speeds"),
])
def test_bad_arguments_still_raise_naming_the_parameter(section, call, name):
    with pytest.raises(ValueError, match=name):
        call(section)


def test_the_loci_are_the_roots_at_each_speed(section):
    speeds = [0.5, 1.5, 2.5]
    model = section.aero_model(2)
    pk = section.pk_locus(section.theodorsen, speeds)
    ss = section.state_space_locus(model, speeds)
    assert pk.shape == (3, 2) and ss.shape == (3, 2 * 2 + model.order)
    for n, U in enumerate(speeds):
        np.testing.assert_array_equal(pk[n], section.pk_roots(U, section.theodorsen))
        np.testing.assert_array_equal(ss[n], section.state_space_roots(model, U))


def test_the_typical_section_is_set_up_once():
    """cases.section: the textbook's numbers, any of them replaced by name, its data, model and reference."""
    s = textbook.structure()
    assert (s.a, s.e, s.mu, s.r2, s.sigma) == (-0.2, -0.1, 20.0, 6 / 25, 0.4)
    assert isinstance(s, TypicalSection) and s.nu == pytest.approx(1 / (40 * np.pi))
    heavy = textbook.structure(mu=40.0)
    assert heavy.mu == 40.0 and (heavy.a, heavy.e, heavy.r2, heavy.sigma) == (s.a, s.e, s.r2, s.sigma)
    with pytest.raises(TypeError, match="got 'omega'"):
        textbook.structure(omega=2.0)
    k = [0.1, 1.0]
    np.testing.assert_array_equal(textbook.reference(k), th.airfoil_A(k, -0.2))
    np.testing.assert_array_equal(textbook.data(4).markov, th.airfoil_aero_data(-0.2, 4).markov)
    np.testing.assert_array_equal(textbook.model(2, True).F, s.aero_model(2, True).F)
    V = textbook.dimensional_airspeed(2.0, semichord=0.1, pitch_frequency=10.0)
    assert V == pytest.approx(2.0 * 0.1 * 2 * np.pi * 10)
    with pytest.raises(ValueError, match="semichord"):
        textbook.dimensional_airspeed(2.0, semichord=0.0, pitch_frequency=10.0)


def test_section_shape_like_the_wing_cases_mass_ratio_and_no_differing_airspeed():
    """The section's mass_ratio() is the nu of its structure, as in every case; its dimensional conversion
    has its own name, so no `airspeed` means something else than the wings' airspeed(speed)."""
    assert textbook.mass_ratio() == textbook.structure().nu == pytest.approx(1 / (40 * np.pi))
    assert not hasattr(textbook, "airspeed") and not hasattr(textbook, "STRUCTURE")


def test_one_reference_signature_for_the_cases():
    """example.reference and section.reference: both reference(k=None), an array (len(k), m, m) at the
    case's REFERENCE_K by default."""
    A = textbook.reference()
    assert A.shape == (textbook.REFERENCE_K.size, 2, 2)
    np.testing.assert_array_equal(A, textbook.reference(k=textbook.REFERENCE_K))
    k = [0.1, 1.0]
    assert aw.example.reference(k).shape == (2, 3, 3)
    np.testing.assert_array_equal(aw.example.reference(k), aw.example.reference(k=k))


def test_modal_system_is_immutable_with_read_only_arrays():
    """A ModalSystem (kept by the explorer's caches) cannot be changed: M and K read-only, nu not settable."""
    ms = aw.flutter.ModalSystem(np.eye(2), np.diag([1.0, 4.0]), 0.01)
    for name in ("M", "K"):
        with pytest.raises(ValueError, match="read-only"):
            getattr(ms, name)[0, 0] = 5.0
    with pytest.raises(AttributeError, match="immutable"):
        ms.nu = -1.0
    with pytest.raises(AttributeError, match="immutable"):
        del ms.K
    assert ms.nu == 0.01 and ms.M[0, 0] == 1.0


def test_typical_section_derived_values_cannot_go_stale():
    """ts.mu = 1000 used to leave nu (1 / (2 pi mu)) and the explorer's cached sections stale."""
    ts = textbook.structure()
    for name, value in (("mu", 1000.0), ("a", 0.0), ("x_theta", 0.0)):
        with pytest.raises(AttributeError, match="immutable"):
            setattr(ts, name, value)
    assert ts.mu == 20.0 and ts.nu == pytest.approx(1 / (40 * np.pi))


def test_not_callable_A_of_k_and_non_numeric_A_are_type_errors(section):
    """The wrong kind of thing (not a function, a string for A) is an ArgumentTypeError, not a ValueError."""
    for call in (lambda: section.pk_roots(1.0, "not a function"), lambda: section.flutter_pk("not a function"),
                 lambda: section.flutter_pk(0)):
        with pytest.raises(aw.errors.ArgumentTypeError, match="A_of_k"):
            call()
    with pytest.raises(aw.errors.ArgumentTypeError, match="A must be"):
        interpolate_A([0.1, 1.0], "x")
    with pytest.raises(aw.errors.ArgumentValueError, match="A must be finite"):
        interpolate_A([0.1, 1.0], np.full((2, 2, 2), np.nan))


def test_flutter_pk_zero_is_refused_not_taken_for_theodorsen(section):
    """flutter_pk(0) used to run with Theodorsen's A(k) (`A_of_k or self.theodorsen`)."""
    with pytest.raises(TypeError, match="A_of_k"):
        section.flutter_pk(0)


def test_system_unstable_at_every_speed_is_refused_not_no_flutter(section):
    """ModalSystem(I, -I, nu) is unstable from U = 0 on: there is no boundary, so not NoFlutter."""
    ms = aw.flutter.ModalSystem(np.eye(2), -np.eye(2), 0.01)
    with pytest.raises(aw.errors.ArgumentValueError, match="unstable already at U = 0"):
        ms.flutter_pk(section.theodorsen)
    with pytest.raises(aw.errors.ArgumentValueError, match="unstable already at U = 0"):
        ms.flutter_state_space(section.aero_model(2))


def test_state_space_roots_checks_U(section):
    """U = 'x' was a raw TypeError and U = 0 blamed the stiffness."""
    model = section.aero_model(2)
    with pytest.raises(aw.errors.ArgumentTypeError, match="U"):
        section.state_space_roots(model, "x")
    with pytest.raises(aw.errors.ArgumentValueError, match="U must be"):
        section.state_space_roots(model, 0.0)


def test_pk_roots_checks_tol(section):
    """tol = -1 was accepted (every first step 'converged') and tol = 'x' a raw TypeError."""
    with pytest.raises(aw.errors.ArgumentValueError, match="tol"):
        section.pk_roots(1.0, section.theodorsen, tol=-1)
    with pytest.raises(aw.errors.ArgumentTypeError, match="tol"):
        section.pk_roots(1.0, section.theodorsen, tol="x")


def test_pk_tracks_every_mode_past_the_flutter_speed(section):
    """Issue 27: from U = 2.1 up both p-k modes returned the one unstable root (g = -0.126 twice), so the
    heavily damped plunge branch vanished from the V-g diagram.  Each column is now one mode: distinct
    roots, each a root of the p-k equation, each following on from the speed before."""
    speeds = np.linspace(0.1, 4.0, 40)
    locus = section.pk_locus(section.theodorsen, speeds)
    assert np.min(np.abs(locus[:, 0] - locus[:, 1])) > 0.05
    for U, roots in zip(speeds, locus):
        for p in roots:
            D = p**2 * section.M + section.K - section.nu * U**2 * th.airfoil_A([p.imag / U], section.a)[0]
            # p converged to 1e-10 relative and dD/dp = 2 p M is O(1): |det D| ~ 1e-10; 1e-8 leaves 100x
            assert abs(np.linalg.det(D)) < 1e-8, (U, p)
    # one branch per column: a step of 0.1 in U moves a root by at most 0.061 here (0.1 allowed; a jump
    # to the other branch is 0.2 or more)
    assert np.max(np.abs(np.diff(locus, axis=0))) < 0.1
    # past flutter one mode is unstable and the other (the plunge branch) ever more damped
    assert np.all(locus[speeds > 2.2].real.max(axis=1) > 0) and np.all(locus[speeds > 2.2].real.min(axis=1) < -0.3)


@pytest.mark.parametrize("n, error", [(0, ValueError), (2.5, ValueError), ("400", TypeError), (True, TypeError),
                                      (20000, ValueError)])
def test_example_generalized_masses_refuses_a_bad_n_naming_it(n, error):
    with pytest.raises(error, match=r"^n |n = "):
        aw.example.generalized_masses(n=n)


def test_state_space_search_where_no_root_is_oscillatory_at_high_speed():
    """mu = 5, omega_h / omega_theta = 0.1, a = -0.4 (the flutter explorer's slider ends) with p = 1 and the
    static condition: from U = 3.6 on every root of the state equation is real, and the search stopped with
    numpy's "zero-size array to reduction operation".  A speed without an oscillatory root cannot flutter;
    the boundary below it is found as before."""
    system = textbook.structure(mu=5.0, sigma=0.1, a=-0.4)
    model = system.aero_model(1, static=True)
    r = system.state_space_roots(model, 4.0)
    assert not np.any(r.imag > 1e-9)                                   # the case: no oscillatory root
    found = system.flutter_state_space(model)
    assert isinstance(found, FlutterPoint) and 1.0 < found.speed < 3.6
    osc = (r := system.state_space_roots(model, found.speed))[r.imag > 1e-9]
    assert np.max(osc.real) == pytest.approx(0.0, abs=1e-9)
    speeds, locus, search = aw.flutter.state_space_sweep(system, model)
    assert search.speed == found.speed and locus.shape == (121, 5)


def test_pk_iteration_converges_in_few_roots_to_the_same_root(section):
    """The secant on k (`_pk_mode`) reaches the p-k iteration's fixed point to its tolerance in a handful of
    root solves: 5.35 a mode here, against 7.95 for the plain iteration (12 for the explorer's tabulated A(k)),
    so that a slider at a new value redraws sooner.  6.5 leaves a root solve in four for round-off."""
    calls = []
    A = section.theodorsen

    def counted(k):
        calls.append(k)
        return A(k)
    speeds = np.linspace(0.3, 2.1, 10)
    for U in speeds:
        roots = section.pk_roots(U, counted)
        for p in roots:                                                 # each a fixed point: k = Im p / U
            D = p**2 * section.M + section.K - section.nu * U**2 * A(p.imag / U)
            assert abs(np.linalg.det(D)) < 1e-8, (U, p)
    assert len(calls) / (2 * len(speeds)) < 6.5, len(calls) / (2 * len(speeds))


def test_interpolated_A_of_k_has_an_array_form_with_the_same_values():
    """`interpolate_A(...).many(k)` is A_of_k at each k at once (what the p-k iteration calls); it agrees with
    the one-k form to round-off (the same formula; the array's logarithm may differ in the last bit)."""
    k_grid = np.logspace(-3, 1, 40)
    A = th.airfoil_A(k_grid, -0.4)
    A_of_k = interpolate_A(k_grid, A)
    ks = np.array([1e-4, 1e-3, 0.0123, 0.5, 2.0, 10.0, 30.0])
    np.testing.assert_allclose(A_of_k.many(ks), np.stack([A_of_k(k) for k in ks]), rtol=1e-13, atol=0)


def test_a_bad_array_form_of_A_of_k_is_refused_naming_it(section):
    def A_of_k(k):
        return section.theodorsen(k)

    def own(many):                       # an array form is this function's own when it says so
        many.scalar = A_of_k
        return many
    A_of_k.many = own(lambda ks: np.zeros((len(ks), 3, 3)))
    with pytest.raises(ValueError, match="A_of_k.many must return"):
        section.pk_roots(1.0, A_of_k)
    A_of_k.many = own(lambda ks: 1 / 0)
    with pytest.raises(ValueError, match="A_of_k.many raised ZeroDivisionError"):
        section.flutter_pk(A_of_k)
    A_of_k.many = lambda ks: 1 / 0       # not its own (no .scalar): the one-k form is called
    np.testing.assert_array_equal(section.pk_roots(1.0, A_of_k), section.pk_roots(1.0, section.theodorsen))


def test_a_wrapped_A_of_k_is_not_taken_for_the_function_it_wraps(section):
    """functools.wraps copies the wrapped function's attributes, `many` among them: the p-k iteration must
    call the wrapper, not the array form of what it wraps (it returned the unscaled flutter speed)."""
    import functools

    k = np.logspace(-4, 2, 600)
    A = interpolate_A(k, th.airfoil_A(k, section.a))

    @functools.wraps(A)
    def doubled(kk):
        return 2.0 * A(kk)
    assert section.flutter_pk(doubled).speed == pytest.approx(section.flutter_pk(lambda kk: 2.0 * A(kk)).speed,
                                                              rel=1e-9)
    assert section.flutter_pk(doubled).speed < 0.8 * section.flutter_pk(A).speed


def test_a_slowly_contracting_p_k_iteration_still_reaches_its_fixed_point():
    """At a = -0.55, mu = 5, omega ratio 0.3 and U = 3 (the explorer's slider ends) the plain iteration
    contracts by a ratio near 1; the secant step, clipped to MAX_SECANT plain steps, reaches the fixed point
    within max_iter (the rejected step left 200 plain steps and an error of 5e-5)."""
    spec = aw.widgets.FLUTTER_SYSTEMS["section"]
    system, A = spec.structure(5.0, 0.3, -0.55), spec.reference(-0.55)
    roots = system.pk_roots(3.0, A)
    np.testing.assert_allclose(roots, system.pk_roots(3.0, A, max_iter=5000), rtol=1e-9)
    for p in roots:
        D = p**2 * system.M + system.K - system.nu * 3.0**2 * A(p.imag / 3.0)
        assert abs(np.linalg.det(D)) < 1e-8, p


def test_speeds_too_large_for_nu_U2_and_no_speeds(section):
    with pytest.raises(ValueError, match="U: nu U"):
        section.pk_roots(1e155, section.theodorsen)
    with pytest.raises(ValueError, match="U: nu U"):
        section.flutter_pk(U_max=1e300, n_scan=10)
    assert section.pk_locus(section.theodorsen, []).shape == (0, 2)


def test_the_state_equations_sweep_is_the_roots_at_each_speed_bit_for_bit(section):
    """The sweep solves every speed's state matrix in one stack (`_state_space_many`): the same numbers, bit
    for bit, as `state_space_roots` at each speed, for the section and the wing (three modes, static
    condition), and a search that refines between the scan's speeds on the same roots."""
    wing = aw.example.structure()
    with pytest.warns(aw.IllConditionedWarning):
        wing_model = aw.build_model(aw.example.data(), 1)
    for system, model in ((section, section.aero_model(2)), (section, section.aero_model(1, static=True)),
                          (wing, wing_model)):
        speeds, locus, search = aw.flutter.state_space_sweep(system, model, U_max=6.0, n_scan=121)
        assert locus.shape == (121, 2 * system.M.shape[0] + model.order)
        assert np.array_equal(locus, np.array([system.state_space_roots(model, U) for U in speeds]))
        assert search == system.flutter_state_space(model, U_max=6.0, n_scan=121)
    assert section.state_space_locus(section.aero_model(2), []).shape == (0, 4 + section.aero_model(2).order)


def test_state_matrix_of_a_stack_of_stiffnesses_is_each_one_bit_for_bit(section):
    """`state_matrix` with n stiffness matrices gives the n state matrices one call each would give; any
    other shape is refused, naming the stiffness matrix."""
    model = section.aero_model(2)
    stiffnesses = section.K / np.array([0.5, 1.5, 2.5])[:, None, None] ** 2
    stack = aw.aeroelastic.state_matrix(model, section.M, nu=section.nu, stiffness=stiffnesses)
    for A, K in zip(stack, stiffnesses):
        assert np.array_equal(A, aw.aeroelastic.state_matrix(model, section.M, nu=section.nu, stiffness=K))
    for bad in (np.ones((2, 2, 2, 2)), np.ones((3, 3)), np.ones(2)):
        with pytest.raises(ValueError, match="stiffness matrix"):
            aw.aeroelastic.state_matrix(model, section.M, nu=section.nu, stiffness=bad)
