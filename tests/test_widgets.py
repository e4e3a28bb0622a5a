"""The explorer's plain function, without widgets, and the widget wiring without a browser."""

import numpy as np
import pytest

import aeroworkbook as aw
from aeroworkbook import widgets as W


def test_static_condition_at_p1_destabilises():
    a = W.explorer_state("printed Table 1", p=1, static=False)
    b = W.explorer_state("printed Table 1", p=1, static=True)
    assert a.stable is True and b.stable is False
    assert np.sum(b.poles.real > 0) == 1
    assert "NO" in [row[3] for row in b.pole_table()]
    assert "UNSTABLE" in b.pole_table_html()


def test_impossible_combination_is_explained_not_raised():
    s = W.explorer_state("printed Table 1", p=3)
    assert s.model is None and s.stable is None
    assert "needs 6 Markov parameters" in s.message and "p <= 2" in s.message
    assert "Not available" in s.pole_table_html()
    assert s.curves and s.curves[0][0] == "0th order"       # the nonmemory curve is still drawn


def test_lattice_source_curves_and_reference():
    s = W.explorer_state("our lattice, 20 x 30 (default)", p=2, static=True, element=(0, 1))
    assert s.stable
    labels = [c[0] for c in s.curves]
    assert labels == ["0th order", "6th order, static condition"]
    label, k_ref, ref = s.reference
    assert label == "vortex method" and ref.shape == k_ref.shape
    # the model follows the reference at k = 0 (static condition) to within 1 %
    A0 = s.model.frequency_response([0.0])[0, 0, 1]
    assert abs(A0 - aw.vlm.harmonic(aw.example.wing(), aw.modes.paper_modes(), [0.0])[0, 0, 1]) < 1e-8


def test_p0_and_bad_inputs():
    s = W.explorer_state("printed Table 1", p=0)
    assert s.model.order == 0 and s.stable and len(s.curves) == 1
    with pytest.raises(ValueError, match="unknown data source"):
        W.explorer_state("table 9", p=1)
    with pytest.raises(ValueError, match="element must index"):
        W.explorer_state("printed Table 1", p=1, element=(3, 0))


def test_widget_wiring_updates_in_place():
    import matplotlib

    matplotlib.use("Agg")
    box = W.explorer()
    c = box.controls
    assert c["p"].continuous_update is False
    before = box.table.value
    c["p"].value = 2
    after = box.table.value
    assert after != before and "6th order" in after
    c["static"].value = True
    assert "static condition" in box.table.value
    c["p"].value = 3
    assert "Not available" in box.table.value
    # (That the figure is replaced in place, not piled up, needs a front end: tests/test_browser.py.)
