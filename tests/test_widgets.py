"""The explorer's plain function, without widgets, and the widget wiring without a browser."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

import aeroworkbook as aw
from aeroworkbook import widgets as W

ROOT = Path(__file__).resolve().parents[1]
LATTICE = [name for name in W.SOURCES if name.startswith("our lattice")]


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
    assert "p = 3 needs 6 Markov parameters, but the printed Table 1 holds 4: choose p <= 2." in s.message
    assert "Not available" in s.pole_table_html()
    assert s.curves and s.curves[0][0] == "0th order"       # the nonmemory curve is still drawn


def test_lattice_source_drawn_against_its_own_reference():
    s = W.explorer_state(W.DEFAULT_SOURCE, p=2, static=True, element=(0, 1))
    assert s.stable
    assert [c[0] for c in s.curves] == ["0th order", "6th order, static condition"]
    label, k_ref, ref = s.reference
    assert label == "vortex method (20 x 30)" and ref.shape == k_ref.shape
    assert W.source_reference(W.DEFAULT_SOURCE).data is None and s.mismatch is None
    # the model meets its own reference at k = 0 (static condition) to round-off
    A0 = s.model.frequency_response([0.0])[0, 0, 1]
    assert abs(A0 - aw.vlm.harmonic(aw.example.wing(), aw.modes.paper_modes(), [0.0])[0, 0, 1]) < 1e-8
    assert "Against its reference this model is off by" in s.message


def test_each_lattice_grid_has_its_own_reference():
    for name in LATTICE:
        ref = W.source_reference(name)
        nc, ns = (int(v) for v in re.findall(r"(\d+) x (\d+)", name)[0])
        assert ref.data is None and f"{nc} x {ns}" in ref.label
        A = aw.vlm.harmonic(aw.example.wing((nc, ns)), aw.modes.paper_modes(), ref.k)
        np.testing.assert_allclose(ref.A, A)


def test_printed_table1_mismatch_is_drawn_and_labelled():
    """The paper prints no vortex-method numbers: Table 1 is drawn against our lattice's, with the
    same model from our lattice's data beside it and the gap called a difference in the data."""
    s = W.explorer_state("printed Table 1", p=2, static=True, element=(1, 1))
    label = s.reference[0]
    assert "our lattice" in label and "not the paper's" in label
    assert s.mismatch == "same model, from the reference's data"
    twin = dict(s.curves)[s.mismatch]
    with pytest.warns(aw.IllConditionedWarning):           # as the explorer says: cond(S0) ~ 1e6
        lattice = aw.build_model(W.source_data(W.DEFAULT_SOURCE), 2, True)
    np.testing.assert_allclose(twin, lattice.frequency_response(s.k)[:, 1, 1])
    k_ref = s.reference[1]
    gap = aw.example.band_errors(s.model.frequency_response(k_ref)[:, 1, 1],
                                   lattice.frequency_response(k_ref)[:, 1, 1], k_ref)["k <= 0.1"]
    assert f"a difference in the data (up to {gap:.0%} at k <= 0.1" in s.message and "not model error" in s.message
    # where Table 1 cannot give the model, the 0th-order curves are compared instead
    s3 = W.explorer_state("printed Table 1", p=3)
    assert s3.mismatch.startswith("0th order") and "0th-order curves" in s3.message


@pytest.mark.parametrize("source", list(W.SOURCES))
def test_messages_are_sentences(source):
    for p in range(0, 6):
        for static in (False, True):
            text = W.explorer_state(source, p, static).summary
            assert text[0].isupper() and text.endswith("."), text
            assert "the our" not in text and "  " not in text and ".." not in text, text


def test_default_is_a_source_with_its_own_reference():
    assert W.DEFAULT_SOURCE in LATTICE
    assert W.explorer_state().source == W.DEFAULT_SOURCE


def test_what_to_try_is_true_on_every_grid():
    """Each sentence of notebook 08's "What to try", checked on every source it speaks of."""
    nb = json.loads((ROOT / "notebooks" / "08-explorer.ipynb").read_text())
    text = "".join(nb["cells"][0]["source"])
    held = {name: W.source_data(name).n_markov for name in W.SOURCES}
    assert held == {"printed Table 1": 4, "our lattice, 10 x 15": 4, "our lattice, 20 x 30 (default)": 6,
                    "our lattice, 40 x 30": 6}
    assert "The printed Table 1 and our lattice on the coarse 10 × 15 grid hold four Markov parameters" in text
    assert "On the 20 × 30 and 40 × 30 grids our lattice holds six" in text
    # "Static condition at p = 1 ... a pole crosses; p = 2 stable again; our lattice's data do the same on every grid"
    assert "Our lattice's data do the same on every grid" in text
    for name in W.SOURCES:
        assert W.explorer_state(name, 1, False).stable and not W.explorer_state(name, 1, True).stable, name
        assert W.explorer_state(name, 2, True).stable, name
        assert W.explorer_state(name, 3).model is None or held[name] >= 6
    # "At p = 3 without the static condition, compare the 20 x 30 and 40 x 30 grids: on one, a fast pole ..."
    assert "compare the 20 × 30 and 40 × 30 grids: on one, a fast pole lands" in text
    unstable = [not W.explorer_state(name, 3).stable for name in ("our lattice, 20 x 30 (default)",
                                                                   "our lattice, 40 x 30")]
    assert sum(unstable) == 1


def two_mode_source():
    """A new source is one entry: the 2-D airfoil's exact data with Theodorsen's function as its reference."""
    a = -0.2
    k = np.logspace(-2, 1, 31)
    return W.DataSource(
        name="airfoil (2-D, exact)", phrase="the exact airfoil data",
        data=lambda: aw.theodorsen.airfoil_aero_data(a, 6),
        reference=lambda: W.Reference("Theodorsen", k, aw.theodorsen.airfoil_A(k, a)), method="svd")


@pytest.fixture
def airfoil_source():
    source = W.register(two_mode_source())
    yield source.name
    del W.SOURCES[source.name]


def test_a_new_source_is_one_entry_with_any_number_of_modes(airfoil_source):
    data = W.source_data(airfoil_source)
    assert data.m == 2
    s = W.explorer_state(airfoil_source, p=1, element=(1, 0))
    assert s.model is not None and s.model.m == 2 and s.mismatch is None
    assert s.reference[0] == "Theodorsen"
    with pytest.raises(ValueError, match="element must index the 2 x 2 matrix"):
        W.explorer_state(airfoil_source, p=1, element=(2, 0))
    with pytest.raises(TypeError, match="needs a DataSource"):
        W.register({"name": "x"})


def test_p0_and_bad_inputs():
    s = W.explorer_state("printed Table 1", p=0)
    assert s.model.order == 0 and s.stable and len(s.curves) == 2      # 0th order, and the mismatch twin
    assert "no augmented states" in s.summary
    with pytest.raises(ValueError, match="unknown data source"):
        W.explorer_state("table 9", p=1)
    with pytest.raises(ValueError, match="element must index"):
        W.explorer_state("printed Table 1", p=1, element=(3, 0))
    with pytest.raises(ValueError, match="element must be a pair"):
        W.explorer_state("printed Table 1", p=1, element="a")


def test_frame_holds_the_reference_and_every_stable_model():
    for name in W.SOURCES:
        f = W.explorer_frame(name, (0, 1))
        s = W.explorer_state(name, 2, True, (0, 1))
        ref = np.abs(s.reference[2])
        assert f.amplitude[0] <= ref.min() and ref.max() <= f.amplitude[1]
        assert f.re[0] <= s.poles.real.min() and f.im[1] >= np.abs(s.poles.imag).max()


def test_widget_wiring_updates_in_place(airfoil_source):
    import matplotlib

    matplotlib.use("Agg")
    box = W.explorer()
    assert repr(box) == W.PLACEHOLDER and box._repr_mimebundle_()["text/plain"] == W.PLACEHOLDER
    c = box.controls
    assert c["p"].continuous_update is True                   # the figure follows a drag
    lines = [line for line in box.panels.lines["model"]]
    before = box.summary.value
    c["p"].value = 2
    assert box.summary.value != before and "6th-order" in box.summary.value
    assert [line for line in box.panels.lines["model"]] == lines     # the same artists, moved
    c["static"].value = True
    assert "with the static condition" in box.summary.value
    c["p"].value = 4
    assert "Not available" in box.summary.value and box.table.value == ""
    # Another source: the element list and the slider follow its modes and Markov parameters.
    c["source"].value = airfoil_source
    assert len(c["element"].options) == 4 and c["p"].max == 4
    assert "Theodorsen" in [t.get_text() for t in box.panels.ax_amp.get_legend().get_texts()]
    c["source"].value = "printed Table 1"
    assert len(c["element"].options) == 9 and c["p"].max == 3
