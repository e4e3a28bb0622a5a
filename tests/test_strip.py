"""Strip theory (Kuessner-Schwarz on every strip): against Theodorsen, the 2-D lattice, and itself."""

import numpy as np
import pytest

from aeroworkbook import asymptotic, modes, planform, strip, theodorsen, vlm


def rel(a, b):
    return np.abs(np.asarray(a) - b).max() / np.abs(b).max()


@pytest.fixture(scope="module")
def unit_strip():
    """A rectangular wing of semichord 1 and semispan 1: strip theory is the airfoil's, per unit span."""
    return planform.TrapezoidalWing(root_chord=2.0, semispan=1.0, taper=1.0, sweep=0.0)


@pytest.mark.parametrize("a", [-0.5, 0.0, 0.3])
def test_flat_plate_is_theodorsen_to_round_off(unit_strip, a):
    # Heave and pitch about x = a: A(k) is Theodorsen's at every k, and the series is his too.
    st = strip.StripTheory(unit_strip, [modes.heave(), modes.pitch(a)], n_strips=4, n_terms=32, points=64)
    k = np.array([0.0, 0.01, 0.1, 0.5, 1.0, 5.0, 20.0, 100.0])
    assert rel(st.A(k), theodorsen.airfoil_A(k, a=a)) < 1e-13
    mine, exact = st.aero_data(6), theodorsen.airfoil_aero_data(a, 6)
    for name in ("A2", "A1", "A0", "minus_int_phi", "markov"):
        assert rel(getattr(mine, name), getattr(exact, name)) < 1e-13, name


def test_a_flap_agrees_with_the_two_dimensional_lattice(unit_strip):
    # Independent: our discrete 2-D lattice (vlm.Airfoil, continuous-time harmonic solution) on the
    # same airfoil with a 25 % flap converges to strip theory at first order in 1/nc (measured: the
    # largest difference 1.2 %, 0.63 %, 0.31 % of the largest entry at nc = 40, 80, 160).
    flap = planform.control_surface(unit_strip, hinge=0.75, inboard=0.0, outboard=1.0)
    st = strip.StripTheory(unit_strip, [modes.heave(), modes.pitch(0.0), flap], n_strips=2, n_terms=256, points=512)
    k = np.array([0.0, 0.2, 0.5, 1.0, 2.0])
    ref = st.A(k)
    lattice_modes = [modes.heave(), modes.pitch(0.0), modes.control(hinge=0.5, inboard=0.0, tip=1.0)]
    errors = []
    for nc in (40, 80):
        A = vlm.harmonic(vlm.Airfoil(nc=nc), lattice_modes, k)
        errors.append((np.abs(A - ref) / np.abs(ref).max(axis=(1, 2))[:, None, None]).max())
    assert errors[0] < 0.6 / 40 and errors[1] < 0.6 / 80, errors
    assert 1.7 < errors[0] / errors[1] < 2.3, errors


def test_the_glauert_series_converges_and_leaves_the_memory_part_exact(unit_strip):
    # The flap's kink makes the terms fall like n^-3: the nonmemory part converges like N^-2
    # (4e-5 of the largest entry at N = 256), while the memory part uses P_0, P_1 and I_0 alone.
    flap = planform.control_surface(unit_strip, hinge=0.75, inboard=0.0, outboard=1.0)
    ms = [modes.heave(), modes.pitch(0.0), flap]
    coarse = strip.StripTheory(unit_strip, ms, n_strips=2, n_terms=128, points=256)
    fine = strip.StripTheory(unit_strip, ms, n_strips=2, n_terms=512, points=1024)
    k = np.array([0.0, 0.5, 2.0, 10.0])
    assert rel(coarse.A(k), fine.A(k)) < 5e-4
    a, b = coarse.aero_data(4), fine.aero_data(4)
    assert rel(a.markov, b.markov) < 1e-12
    assert rel(a.A2, b.A2) < 1e-3


def test_the_frequency_route_recovers_strip_theory_markov_parameters():
    # The swept, tapered wing with a flap, tabulated to k = 100 (exact data): the asymptotic fit
    # returns the exact series (measured: A2 2e-11, A1 6e-10, A0 3e-8, Phi(0) 5e-6, Phi' 2e-4,
    # Phi'' 2e-3, Phi''' 9e-3) and its error estimates cover the true errors.
    from aeroworkbook import swept

    st = strip.StripTheory(swept.WING, swept.modes(), n_strips=24, n_terms=256, points=512)
    k = np.concatenate([[0.0], np.geomspace(0.01, 100, 400)])
    r = asymptotic.fit(st.table(k), n_markov=4)
    exact = st.aero_data(4)
    est = [r.data.A2, r.data.A1, r.data.A0, *r.data.markov]
    ref = [exact.A2, exact.A1, exact.A0, *exact.markov]
    errors = [rel(a, b) for a, b in zip(est, ref)]
    assert max(errors[:3]) < 1e-6 and errors[3] < 1e-4 and max(errors[4:]) < 0.02, errors
    for (name, estimate), e in zip(r.relative_error.items(), errors):
        assert e <= estimate, (name, e, estimate)
    assert rel(r.data.minus_int_phi, exact.minus_int_phi) < 1e-6


def test_bad_input_is_refused(unit_strip):
    with pytest.raises(TypeError, match="TrapezoidalWing"):
        strip.StripTheory("wing", [modes.heave()])
    st = strip.StripTheory(unit_strip, [modes.heave()], n_strips=2, n_terms=8, points=16)
    with pytest.raises(ValueError, match="k"):
        st.A([-1.0])
    with pytest.raises(ValueError, match="n_terms"):
        strip.StripTheory(unit_strip, [modes.heave()], n_terms=1)
    with pytest.raises(ValueError, match="memory|GiB"):
        strip.StripTheory(unit_strip, [modes.heave()], n_strips=10_000, n_terms=4096, points=20_000)
