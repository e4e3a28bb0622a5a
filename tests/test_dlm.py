"""The independent reference: PanelAero's DLM (skipped without PanelAero) and its shipped data."""

import numpy as np
import pytest

import aeroworkbook as aw
from aeroworkbook import dlm, vlm

needs_panelaero = pytest.mark.skipif(not dlm.available(), reason="PanelAero is not installed "
                                     "(pip install 'aeroworkbook[dlm]')")


@pytest.fixture(autouse=True)
def no_cache(monkeypatch):
    monkeypatch.setenv("AEROWORKBOOK_CACHE", "off")


@needs_panelaero
def test_dlm_at_k0_is_our_horseshoe_lattice_with_quarter_element_loads():
    """The normalisation and signs: at k = 0 the DLM is a steady horseshoe lattice, vortices at the
    panels' quarter chords and collocation at three quarters.  Ours has the same geometry shifted by
    a quarter element, so with its loads at the quarter-element point it gives the same forces."""
    modes = aw.modes.paper_modes()
    A = dlm.generalized_forces([0.0], modes, 5, 5)[0]
    ours = vlm.steady(vlm.RectangularWing(2.0, 6.0, 5, 5, load_point=0.25), modes)
    np.testing.assert_allclose(A.real, ours, rtol=1e-9, atol=1e-9)
    assert np.abs(A.imag).max() == 0.0
    # With the loads at the leading edges (Eq. A2) the lift is the same and the moments are not.
    le = vlm.steady(vlm.RectangularWing(2.0, 6.0, 5, 5), modes)
    np.testing.assert_allclose(le[0], ours[0], rtol=1e-9, atol=1e-9)
    assert abs(le[1, 1] / ours[1, 1] - 1) > 0.05


@needs_panelaero
def test_dlm_recomputes_a_shipped_point():
    ref = dlm.reference()
    i = int(np.argmin(np.abs(ref["k"] - 0.5)))
    grid = min(ref["grids"], key=lambda g: g[0] * g[1])                 # the coarsest
    A = dlm.generalized_forces([ref["k"][i]], aw.modes.paper_modes(), *grid, method=ref["method"])[0]
    np.testing.assert_allclose(A, ref["A"][grid][i], rtol=1e-8, atol=1e-10)


def test_shipped_dlm_data():
    """Provenance, shapes, and the fit's check on the grid it did not see."""
    ref = dlm.reference()
    assert "PanelAero" in ref["provenance"]["code"] and ref["provenance"]["script"].endswith(".py")
    assert ref["k"][0] == 0.0 and ref["k"][-1] == 2.0
    assert ref["mode_names"] == tuple(mo.name for mo in aw.modes.paper_modes())
    fit = vlm.grid_extrapolation(ref["fit_grids"], [ref["A"][g] for g in ref["fit_grids"]])
    np.testing.assert_allclose(fit.limit, ref["extrapolated"], rtol=1e-8, atol=1e-9)
    for g in ref["held_out"]:
        miss = np.abs(fit.predict(*g) - ref["A"][g])
        big = np.abs(ref["A"][g]) > 0.05 * np.abs(ref["A"][g]).max(axis=(1, 2), keepdims=True)
        assert np.all(miss[big] <= fit.error[big]), g


def test_dlm_bad_input():
    if not dlm.available():
        with pytest.raises(ImportError, match="PanelAero"):
            dlm.generalized_forces([0.1], aw.modes.paper_modes(), 5, 5)
        return
    with pytest.raises(ValueError, match="finite and >= 0"):
        dlm.generalized_forces([-1.0], aw.modes.paper_modes(), 5, 5)
    with pytest.raises(ValueError, match="nc must be >= 1"):
        dlm.generalized_forces([0.1], aw.modes.paper_modes(), 0, 5)
    with pytest.raises(ValueError, match="method must be"):
        dlm.generalized_forces([0.1], aw.modes.paper_modes(), 5, 5, method="cubic")
