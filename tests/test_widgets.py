"""The explorer's plain function, without widgets, and the widget wiring without a browser."""

import json
import re
from pathlib import Path

import numpy as np
import pytest

import aeroworkbook as aw
from aeroworkbook import widgets as W
from aeroworkbook.cases import section

ROOT = Path(__file__).resolve().parents[1]
LATTICE = [name for name in W.SOURCES if name.startswith("our lattice")]


def test_static_condition_at_p1_destabilises():
    a = W.explorer_state("printed Table 1", p=1, static=False)
    b = W.explorer_state("printed Table 1", p=1, static=True)
    assert a.stable is True and b.stable is False
    assert a.stability == "stable" and b.stability == "unstable"
    assert np.sum(b.poles.real > 0) == 1
    assert [row[3] for row in b.pole_table()].count("NO") == 1
    assert "UNSTABLE" in b.pole_table_html()


def _verdict_from_cloud(state):
    """The rule, recomputed from the cloud the state carries: stable if every pole has Re < 0 over it,
    unstable if every copy of the data has a pole with Re > 0, else undetermined."""
    n = state.poles.size
    samples = state.cloud.reshape(-1, n).real
    if np.all(samples < 0) and np.all(state.poles.real < 0):
        return "stable"
    if np.all(samples.max(axis=1) > 0) and state.poles.real.max() > 0:
        return "unstable"
    return "undetermined"


@pytest.mark.parametrize("source", list(W.SOURCES))
def test_stability_is_said_only_where_the_data_determine_it(source):
    """The verdict holds over the cloud of poles (every Markov entry moved by + or - its error estimate).
    What the cloud says is set by margins far above round-off: a p = 1 cloud stays at least 0.1 V/b
    from the imaginary axis on every source, and the p >= 2 clouds reach across it by more than 0.3 V/b
    (measured under two BLAS kernels), so the verdicts below hold on any machine.  The swept wing's p = 1
    models are stable with and without the static condition (clouds 0.63 and 0.44 V/b left of the axis);
    the other sources' p = 1 model with the static condition is unstable."""
    swept = source.startswith("swept wing")
    for p in range(1, 4):
        for static in (False, True):
            s = W.explorer_state(source, p, static)
            if s.model is None:
                continue
            assert s.stability == _verdict_from_cloud(s), (p, static)
            assert s.cloud.size == W.CLOUD_SAMPLES * s.poles.size
            expected = ("unstable" if static and not swept else "stable") if p == 1 else "undetermined"
            assert s.stability == expected, (p, static)
            if expected == "undetermined":
                assert s.stable is None and "stability not determined by the data" in s.summary
                # the conditioning's own pole errors (16 corners) agree: some pole may lie on either side
                z, e = s.model.poles(), s.model.conditioning.pole_error
                assert np.any(np.abs(z.real) <= e * np.abs(z)), (p, static)
                assert "undetermined" in [row[3] for row in s.pole_table()]


def test_the_cloud_is_computed_once_per_setting():
    a = W.explorer_state(W.DEFAULT_SOURCE, 3, False, (0, 0))
    b = W.explorer_state(W.DEFAULT_SOURCE, 3, False, (1, 2))
    assert a.cloud is b.cloud
    assert W.determine_stability(W.DEFAULT_SOURCE, 3, False) is W.determine_stability(W.DEFAULT_SOURCE, 3, False)


def test_poles_are_printed_to_the_digits_their_cloud_determines():
    s = W.explorer_state(W.DEFAULT_SOURCE, 1, False)
    for (_, real, _, stable), z, err in zip(s.pole_table(), s.poles, s.pole_error):
        assert real == aw.rounding.determined(z.real, err) and stable == "yes"
    wild = W.explorer_state(W.DEFAULT_SOURCE, 3, False).pole_table()
    assert any(row[1].startswith("undetermined (") for row in wild)


def test_the_cloud_is_drawn_on_the_pole_map():
    import matplotlib

    matplotlib.use("Agg")
    s = W.explorer_state(W.DEFAULT_SOURCE, 3, True)
    fig = W.draw_state(s)
    label = "poles over the data's errors"
    panels_cloud = [line for ax in fig.axes for line in ax.get_lines() if line.get_label() == label]
    assert len(panels_cloud) == 1 and len(panels_cloud[0].get_xdata()) == s.cloud.size


def test_impossible_combination_is_explained_not_raised():
    s = W.explorer_state("printed Table 1", p=3)
    assert s.model is None and s.stable is None
    assert "p = 3 needs 6 Markov parameters, but the printed Table 1 holds 4: choose p <= 2." in s.message
    assert "Not available" in s.pole_table_html()
    assert s.curves and s.curves[0][0] == "0th order"       # the nonmemory curve is still drawn


def test_lattice_source_drawn_against_its_own_reference():
    s = W.explorer_state(W.DEFAULT_SOURCE, p=2, static=True, element=(0, 1))
    assert s.model is not None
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
    assert label.startswith("our vortex method")                # not the paper's, and the summary says so
    assert "another computation than the printed Table 1" in s.summary
    assert s.mismatch == "same model, reference's data"
    twin = dict(s.curves)[s.mismatch]
    # the explorer's build above already reported these data (once per data set); the model says it too
    lattice = aw.build_model(W.source_data(W.DEFAULT_SOURCE), 2, True)
    assert lattice.conditioning.ill_conditioned
    np.testing.assert_allclose(twin, lattice.frequency_response(s.k)[:, 1, 1])
    k_ref = s.reference[1]
    gap = aw.example.band_errors(s.model.frequency_response(k_ref)[:, 1, 1],
                                   lattice.frequency_response(k_ref)[:, 1, 1], k_ref)["k <= 0.1"]
    said = re.search(r"a difference in the data \(its largest at k <= 0\.1 in this element: (\d+)%(?: to (\d+)%)?",
                     s.message)
    assert said and "not model error" in s.message, s.message
    lo, hi = int(said[1]), int(said[2] or said[1])              # the range over the data's error estimates
    assert lo - 0.5 <= 100 * gap <= hi + 0.5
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
    """Each claim of notebook 08's "What to try", checked on every source it speaks of.  Only verdicts the
    data determine are claimed (see test_stability_is_said_only_where_the_data_determine_it for the margins)."""
    nb = json.loads((ROOT / "notebooks" / "08-explorer.ipynb").read_text())
    text = " ".join("".join(nb["cells"][0]["source"]).split())
    sources = [name for name in W.SOURCES if not name.startswith("swept wing")]      # the AR = 6 wing's
    held = {name: W.source_data(name).n_markov for name in sources}
    assert held == {"printed Table 1": 4, "our lattice, 10 x 15": 4, "our lattice, 20 x 30 (default)": 6,
                    "our lattice, 40 x 30": 6}
    assert "The printed Table 1 and our lattice on the coarse 10 × 15 grid hold four Markov parameters" in text
    assert "On the 20 × 30 and 40 × 30 grids our lattice holds six" in text
    # "Static condition at p = 1 ... determined unstable; without it determined stable; ... on every grid"
    assert "the data determine that this model is unstable" in text and "determined stable" in text
    assert "Our lattice's data do the same on every grid" in text
    for name in sources:
        assert W.explorer_state(name, 1, False).stability == "stable", name
        assert W.explorer_state(name, 1, True).stability == "unstable", name
        assert W.explorer_state(name, 3).model is None or held[name] >= 6
    # "p = 2: Table 2d is stable; from the printed Table 1 ... not determined; so on every grid, with and without"
    assert aw.paper.table2()["2d"].is_stable()
    assert "So it does on every grid of our lattice, with the static condition and without" in text
    for name in sources:
        for static in (False, True):
            assert W.explorer_state(name, 2, static).stability == "undetermined", (name, static)
    # "At p = 3, with the static condition or without, compare 20 x 30 and 40 x 30: on both not determined"
    # "The swept, tapered wing of notebook 12 ... at p = 1 determined stable with the static condition and without"
    swept = [name for name in W.SOURCES if name.startswith("swept wing")]
    assert swept and "notebook 12's swept, tapered wing" in text
    for name in swept:
        assert [W.explorer_state(name, 1, static).stability for static in (False, True)] == ["stable", "stable"]
    assert "compare the 20 × 30 and 40 × 30 grids: on both the stability is not determined by the data" in text
    for name in ("our lattice, 20 x 30 (default)", "our lattice, 40 x 30"):
        for static in (False, True):
            assert W.explorer_state(name, 3, static).stability == "undetermined", (name, static)
    # the summary's claims
    summary = " ".join("".join(next(c for c in nb["cells"] if "## Summary" in "".join(c["source"]))["source"]).split())
    assert "the note under the controls gives each model's gap to its reference in each band of $k$" in summary
    for name in LATTICE:                   # every element, the nominal model and each corner of the data's errors
        ref, data = W.source_reference(name), W.source_data(name)
        for p in range(0, 4):
            for static in (False, True):
                s = W.explorer_state(name, p, static)
                if s.model is None:
                    continue
                for A in [s.model.frequency_response(ref.k), *W.corner_responses(data, p, static, s.model, ref.k)]:
                    for i in range(data.m):
                        for j in range(data.m):
                            # measured at most 0.7 % (the 0th-order model, which no Markov parameter moves)
                            assert aw.example.band_errors(A[:, i, j], ref.A[:, i, j], ref.k)["k > 1"] < 0.01
    assert "A verdict counts only where the data determine it" in summary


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


def test_a_replaced_source_gets_new_numbers_everywhere(airfoil_source):
    """Registering a source again under its name replaces its data for the state, the stability verdict
    and the axis limits alike (what is kept is kept against the data, not the name)."""
    import dataclasses

    before = W.explorer_state(airfoil_source, p=1, element=(1, 1))
    frame = W.explorer_frame(airfoil_source, (1, 1))
    W.register(dataclasses.replace(W.SOURCES[airfoil_source], data=lambda: aw.theodorsen.airfoil_aero_data(0.3, 6)))
    after = W.explorer_state(airfoil_source, p=1, element=(1, 1))
    assert W.source_data(airfoil_source).A0[1, 1] == aw.theodorsen.airfoil_aero_data(0.3, 6).A0[1, 1]
    assert not np.allclose(after.curves[1][1], before.curves[1][1])
    assert W.explorer_frame(airfoil_source, (1, 1)) != frame
    assert after.cloud is not before.cloud and after.cloud is W.determine_stability(airfoil_source, 1, False).cloud


def test_a_source_with_an_unknown_method_is_refused_not_reported_as_a_failed_realization():
    """register() took DataSource(method="SVD") and the explorer's bare `except ValueError` said "the
    realization fails" for it; the source is now refused when made, naming the methods."""
    import dataclasses

    good = two_mode_source()
    for method, error in (("SVD", aw.errors.ArgumentValueError), (5, aw.errors.ArgumentTypeError)):
        with pytest.raises(error, match="method must be one of"):
            dataclasses.replace(good, method=method)
    with pytest.raises(aw.errors.ArgumentTypeError, match="data must be a function"):
        dataclasses.replace(good, data=aw.theodorsen.airfoil_aero_data(-0.2, 6))


def test_explorer_catches_only_a_failed_realization_not_a_bad_argument(airfoil_source):
    """A TypeError from a source's data (a bad argument somewhere) is raised, not said as a failed
    realization; a realization that fails for valid arguments is still said, not raised."""
    import dataclasses

    from aeroworkbook.ui import state as ui_state

    assert TypeError not in ui_state.REALIZATION_FAILURES
    assert not any(issubclass(TypeError, e) for e in ui_state.REALIZATION_FAILURES)
    hankel = W.register(dataclasses.replace(W.SOURCES[airfoil_source], method="hankel"))
    s = W.explorer_state(hankel.name, p=2)          # 2-D: S0 singular, the paper's footnote case
    assert s.model is None and "The realization fails" in s.message


def test_order_available_names_what_it_answers():
    """ui.state.available(data, p, static) beside dlm.available(): now order_available."""
    from aeroworkbook.ui import state as ui_state

    assert not hasattr(ui_state, "available")
    data = aw.paper.table1()
    assert ui_state.order_available(data, 1, False) and not ui_state.order_available(data, 9, False)


def test_the_explorers_reference_frequencies_are_read_only():
    """ui/sources.py hands example.REFERENCE_K itself to every Reference: it cannot be written into."""
    ref = W.source_reference(W.DEFAULT_SOURCE)
    with pytest.raises(ValueError, match="read-only"):
        ref.k[0] = 5.0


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


# ------------------------------------------------------------------ the flutter explorer
def test_flutter_state_of_the_typical_section_matches_exact_p_k():
    """The p-k flutter point from the tabulated Theodorsen function is the exact one (notebook 10:
    U = 2.184, omega = 0.649); the state equation with p = 2 and the static condition 0.3 % low."""
    s = W.flutter_state("section", U=2.0, p=2, static=True)
    exact = section.structure().flutter_pk(n_scan=41)
    assert abs(s.flutter_pk.speed / exact.speed - 1) < 1e-4 and abs(s.flutter_pk.frequency - exact.frequency) < 1e-3
    assert abs(s.flutter_ss.speed / s.flutter_pk.speed - 1 + 0.003) < 0.002
    assert "p-k with the exact Theodorsen function: flutter at U = 2.184" in s.summary
    assert "0.3% low" in s.summary and "At U = 2.00 the state equation is stable" in s.summary
    N = section.model(2, True).order
    assert s.roots.shape == (40, 2 * 2 + N) and s.pk.shape == (40, 2)


def test_flutter_state_reads_the_speed():
    below = W.flutter_state(U=2.0)
    above = W.flutter_state(U=2.5)
    assert np.max(below.current.real) < 0 < np.max(above.current.real)
    assert "oscillatory root has crossed (flutter)" in above.summary
    assert below.roots is above.roots                      # the loci are not recomputed for a new speed


def test_flutter_sliders_move_the_root_locus():
    base = W.flutter_state()
    for change in ({"mu": 40.0}, {"sigma": 0.6}, {"a": -0.3}, {"p": 1}, {"static": False}):
        other = W.flutter_state(**change)
        a, b = np.sort_complex(other.roots[-1]), np.sort_complex(base.roots[-1])
        assert a.shape != b.shape or not np.allclose(a, b), change


def test_flutter_state_of_the_wing_and_an_unstable_model():
    s = W.flutter_state("wing", U=3.0, p=2, static=True)
    assert "vortex method" in s.reference and s.pk.shape[1] == 3
    # The sixth-order static model's stability is not determined by the data (notebook 10): where this
    # machine's round-off makes it stable, it flutters within 1 % of p-k (notebook 10, over the stable
    # corners of the error box); where not, there is no boundary and the explorer says why.
    if s.aero_stable:
        assert s.flutter_ss.found and abs(s.flutter_ss.speed / s.flutter_pk.speed - 1) < 0.01
    else:
        assert s.flutter_ss is None and "do not determine" in s.summary
    bad = W.flutter_state("wing", U=3.0, p=1, static=True)        # Table 2c's kind: unstable alone
    assert not bad.aero_stable and bad.flutter_ss is None
    assert "unstable by itself" in bad.summary


def test_flutter_state_bad_input():
    with pytest.raises(ValueError, match="system must be one of"):
        W.flutter_state("glider")
    with pytest.raises(ValueError, match="U must be a positive speed"):
        W.flutter_state(U=-1.0)
    with pytest.raises(ValueError, match="p must be at most 3"):
        W.flutter_state("wing", p=4)
    with pytest.raises(TypeError, match="static must be True or False"):
        W.flutter_state(static="yes")
    with pytest.raises(ValueError, match="mu"):
        W.flutter_state(mu=float("nan"))


def test_flutter_widget_updates_in_place():
    import matplotlib

    matplotlib.use("Agg")
    box = W.flutter_explorer()
    assert repr(box) == W.FLUTTER_PLACEHOLDER
    c = box.controls
    locus = box.panels.locus.get_xydata().copy()
    text = box.summary.value
    c["U"].value = 2.5                                      # the speed: only the markers move
    assert box.summary.value != text and np.array_equal(box.panels.locus.get_xydata(), locus)
    assert box.panels.speed_lines[0].get_xdata()[0] == 2.5
    c["mu"].value = 40.0                                    # the structure: a new locus
    assert not np.array_equal(box.panels.locus.get_xydata(), locus)
    c["system"].value = "wing"
    assert c["mu"].disabled and c["p"].max == 3 and "vortex method" in box.summary.value
    # The section's sliders are hidden, not shown greyed with the section's numbers; the wing's data are said.
    assert all(c[name].layout.display == "none" for name in ("mu", "sigma", "a"))
    assert all(c[name].layout.display is None for name in ("system", "U", "p", "static"))
    assert "not used" in box.structure.value and "40 Hz (torsion)" in box.structure.value
    c["system"].value = "section"
    assert all(c[name].layout.display is None and not c[name].disabled for name in ("mu", "sigma", "a"))
    assert "r² = 0.24" in box.structure.value


def test_flutter_structure_states_the_wings_data():
    text = W.flutter_structure("wing")
    for hz, name in zip(aw.example.NATURAL_FREQUENCIES, ("bending", "torsion", "control")):
        assert f"{hz:g} Hz ({name})" in text
    assert f"ν = {aw.example.mass_ratio():.4f}" in text
    with pytest.raises(ValueError, match="system"):
        W.flutter_structure("glider")


def _phone_px(legend, fig) -> float:
    """The legend's text height in CSS pixels where its live figure is shown PHONE_PANEL_PX wide."""
    from aeroworkbook.ui.figures import PHONE_PANEL_PX

    points = min(t.get_fontsize() for t in legend.get_texts())
    return points * fig.dpi / 72 * PHONE_PANEL_PX / (fig.get_figwidth() * fig.dpi)


@pytest.mark.parametrize("source", list(W.SOURCES))
def test_the_explorers_legends_cover_no_curve(source):
    """The pole map's and the Bode plot's legends lie above their axes and under their titles, inside the
    figure, whatever p and the element do to the curves; every entry has its mark (none left blank); and
    their text is 10 px tall or more on a phone (issue 27: 7.9 px on the Bode plot, 9.6 px on the pole map).
    Every source: each has its own reference's label, the printed Table 1 a fourth entry."""
    import matplotlib

    from aeroworkbook.ui.figures import PHONE_LEGEND_PX

    matplotlib.use("Agg")
    box = W.explorer(source)
    for fig, legend, ax in ((box.figures[0], "pole_legend", box.panels.ax_poles),
                            (box.figures[1], "bode_legend", box.panels.ax_amp)):
        fig.canvas.draw()
        entry = getattr(box.panels, legend)
        extent = entry.get_window_extent()
        assert extent.y0 >= ax.get_window_extent().y1, f"the {legend} overlaps its axes"
        assert extent.y1 <= ax.title.get_window_extent().y0 + 1, f"the {legend} covers the title"
        assert fig.bbox.contains(extent.x0, extent.y0) and fig.bbox.contains(extent.x1, extent.y1), legend
        assert all(h.get_visible() for h in entry.legend_handles), f"a blank entry in the {legend}"
        assert _phone_px(entry, fig) >= PHONE_LEGEND_PX, (legend, _phone_px(entry, fig))


@pytest.mark.parametrize("system", list(W.FLUTTER_SYSTEMS))
def test_flutter_legends_cover_no_curve(system):
    """The V-g legend sits above both diagrams, inside the figure; the root locus's covers no root."""
    import matplotlib

    matplotlib.use("Agg")
    box = W.flutter_explorer(system)
    fig_locus, fig_vg = box.figures
    for fig in box.figures:
        fig.canvas.draw()
    panels = box.panels
    legend = panels.legend_g.get_window_extent()
    for ax in (panels.ax_g, panels.ax_w):
        assert legend.y0 >= ax.get_window_extent().y1, "the V-g legend overlaps a diagram"
    assert fig_vg.bbox.contains(legend.x0, legend.y0) and fig_vg.bbox.contains(legend.x1, legend.y1)
    from aeroworkbook.ui.figures import PHONE_LEGEND_PX

    for legend, fig in ((panels.legend_g, fig_vg), (panels.legend_locus, fig_locus)):
        assert _phone_px(legend, fig) >= PHONE_LEGEND_PX, _phone_px(legend, fig)
    box_locus = panels.ax_locus.get_legend().get_window_extent()
    points = panels.ax_locus.transData.transform(panels.locus.get_xydata())
    inside = ((points[:, 0] > box_locus.x0) & (points[:, 0] < box_locus.x1)
              & (points[:, 1] > box_locus.y0) & (points[:, 1] < box_locus.y1))
    assert not inside.any(), f"the root locus's legend covers {inside.sum()} roots"


@pytest.mark.parametrize("make, control, value", [
    (lambda: W.flutter_explorer(), "U", 2.5),
    (lambda: W.explorer(), "p", 2),
], ids=["flutter explorer", "explorer"])
def test_updates_from_two_threads_draw_one_at_a_time(make, control, value):
    """ipykernel 7 may handle widget messages on a second thread while the first still draws; two draws of
    one figure at once sent a half-drawn frame.  Here a draw is held open while a second thread moves a
    control: its drawing must wait for the first to end."""
    import threading
    import time

    import matplotlib

    matplotlib.use("Agg")
    box = make()
    active, seen, drawing = [0], [], threading.Event()

    def held(paint):
        def wrapper(*args, **kwargs):
            active[0] += 1
            seen.append(active[0])
            drawing.set()
            time.sleep(0.3)
            try:
                return paint(*args, **kwargs)
            finally:
                active[0] -= 1
        return wrapper

    for fig in box.figures:                                 # every way a canvas is asked to paint
        canvas = fig.canvas
        canvas.draw, canvas.draw_idle, canvas.blit_whole = (held(canvas.draw), held(canvas.draw_idle),
                                                            held(canvas.blit_whole))
    static = box.controls["static"]
    first = threading.Thread(target=lambda: setattr(static, "value", not static.value))     # a full redraw
    first.start()
    assert drawing.wait(30)
    second = threading.Thread(target=lambda: setattr(box.controls[control], "value", value))
    second.start()
    first.join(30)
    second.join(30)
    assert len(seen) >= 3 and max(seen) == 1, f"draws overlapped: {seen}"


def test_the_flutter_explorer_says_when_the_wing_model_is_not_determined():
    """The wing's sixth-order models are stable on some machines and not on others (their stability is
    not determined by the lattice's data): the explorer says so instead of calling them unstable; the
    third-order static model is unstable on every machine, and its pole is printed to determined digits."""
    wing = "wing"
    for static in (False, True):
        notes = W.flutter_state(wing, U=3.0, p=2, static=static).notes
        assert "do not determine whether" in notes and "on this machine" in notes, notes
    notes = W.flutter_state(wing, U=3.0, p=1, static=True).notes
    assert "unstable by itself (a pole at 0.12)" in notes, notes
    assert W.flutter_state(wing, U=3.0, p=1, static=False).notes == ""


def test_flutter_systems_are_one_registry_of_records():
    """Each system is one record (identifier, label, ranges, reference); the dropdown shows the labels and
    keys the identifiers, and a new system is one entry."""
    assert list(W.FLUTTER_SYSTEMS) == ["section", "wing"]
    for name, system in W.FLUTTER_SYSTEMS.items():
        assert system.name == name and system.label and system.U_max > 0 and system.p_max >= 1
        assert W.flutter_state(name, U=1.0, p=1).reference == system.reference_label
    assert W.flutter_system("section").label == "typical section"
    with pytest.raises(ValueError, match=r"system must be one of \['section', 'wing'\]; got 'typical section'"):
        W.flutter_state("typical section")
    box = W.flutter_explorer("wing")
    assert box.controls["system"].options == (("typical section", "section"), ("AR = 6 wing", "wing"))
    assert box.controls["U"].max == W.FLUTTER_SYSTEMS["wing"].U_max


@pytest.fixture
def heavy_section():
    """A heavier section on the registry: the same record with its mass ratio fixed at 100."""
    import dataclasses

    base = W.FLUTTER_SYSTEMS["section"]
    heavy = dataclasses.replace(base, name="heavy", label="heavy section",
                                structure=lambda mu, sigma, a: section.structure(mu=100.0, sigma=sigma, a=a))
    W.FLUTTER_SYSTEMS["heavy"] = heavy
    yield "heavy"
    del W.FLUTTER_SYSTEMS["heavy"]


def test_no_flutter_in_the_explorer_is_a_result_with_its_speed_range(heavy_section):
    """mu = 100 flutters near U = 4.9, above the section's U_max = 4: both searches come back not found,
    with the range they searched, and the summary says so (no exception caught on the way)."""
    s = W.flutter_state(heavy_section, U=2.0)
    assert not s.flutter_pk.found and not s.flutter_ss.found
    assert s.flutter_pk.searched[1] == s.flutter_ss.searched[1] == W.FLUTTER_SYSTEMS["section"].U_max
    assert s.flutter_points == []
    assert "p-k with the exact Theodorsen function: no flutter below U = 4.0." in s.summary
    assert "(2nd order, static condition): no flutter below U = 4.0." in s.summary
    W.draw_flutter_state(s)                                 # and the figure draws no flutter point


def test_the_flutter_explorer_still_refuses_bad_arguments():
    """Bad arguments raise ValueError naming the parameter; they are not taken for "no flutter"."""
    bad = (({"n_speeds": 1}, "n_speeds"), ({"sigma": float("inf")}, "sigma"), ({"a": 2.0}, "elastic axis a"))
    for kwargs, name in bad:
        with pytest.raises(ValueError, match=name):
            W.flutter_state(**kwargs)


def test_the_explorers_leave_the_kernels_backend_alone():
    """Importing ipympl makes it pyplot's backend; after the explorers a pyplot figure must still be what
    the kernel had (the inline backend's pictures): the backend's name is the same before and after."""
    import subprocess
    import sys

    code = ("import matplotlib; matplotlib.use('svg'); import aeroworkbook as aw; "
            "aw.widgets.explorer(); aw.widgets.flutter_explorer(); print(matplotlib.get_backend())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "svg"


def test_the_explorer_keeps_the_inline_backend():
    """Issue 27: importing ipympl calls matplotlib.use, which switched a kernel's inline backend to
    ipympl's (every later pyplot figure a widget that static views do not show).  In a fresh interpreter
    with the inline backend and a pyplot figure already made, building the explorer changes neither."""
    import subprocess
    import sys

    code = ("import matplotlib; matplotlib.use('module://matplotlib_inline.backend_inline'); "
            "import matplotlib.pyplot as plt; plt.figure(); before = matplotlib.get_backend(); "
            "import aeroworkbook as aw; aw.widgets.explorer(); "
            "print(before, matplotlib.get_backend(), type(plt.figure().canvas).__module__)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
    assert out[0] == out[1] == "module://matplotlib_inline.backend_inline", out
    assert "ipympl" not in out[2], f"a pyplot figure after the explorer is on {out[2]}"


def test_flutter_explorer_draws_each_pk_mode_past_flutter():
    """Issue 27: past U = 2.03 both p-k curves of the V-g diagram were the unstable one; the damped plunge
    branch must stay drawn (its g well below the flutter mode's)."""
    import matplotlib

    matplotlib.use("Agg")
    panels = W.flutter_explorer().panels
    (U, g1), (_, g2) = (line.get_xydata().T for line in panels.pk_lines[:2])
    past = U > 2.3
    assert np.all(np.abs(g1[past] - g2[past]) > 0.3), "the two p-k modes coincide past flutter"


@pytest.mark.parametrize("system", list(W.FLUTTER_SYSTEMS))
def test_every_root_the_flutter_summary_names_is_in_the_locus_frame(system):
    """Issue 27: with the wing at p = 3 and the static condition the summary named a real root at +0.609
    while the locus' x-axis ended near 0.3.  At every order, condition and speed tried, the state
    equation's root of largest real part (the one the summary names) lies inside the locus' frame."""
    import matplotlib

    matplotlib.use("Agg")
    box = W.flutter_explorer(system)
    c = box.controls
    spec = W.flutter_system(system)
    for p in range(spec.p_max + 1):
        for static in (False, True):
            for U in (0.5 * spec.U_max, 0.37 * spec.U_max, spec.U_max):
                c["p"].value, c["static"].value, c["U"].value = p, static, U
                state = W.flutter_state(system, U, p, static)
                top = state.current[np.argmax(state.current.real)]
                lo, hi = box.panels.ax_locus.get_xlim()
                assert lo < top.real < hi, (p, static, U, top, (lo, hi))
                assert f"largest real part is {top.real:.3g}" in box.summary.value


def test_the_pole_map_lets_the_poles_near_zero_be_seen():
    """Issue 27: the pole map's linear frame (-24 ... 6.5 for our lattice) squeezed the six poles of p = 3
    between -5 and 0 into a sixth of its width, two of them 4 px apart.  Symmetric-log axes: -5 ... 0
    takes more than 0.3 of the width, two poles 0.25 apart near zero are at least 10 px apart (2.7 px in
    the linear frame), and every pole is still in the frame.  The test asks this of the axes, not of
    the poles: p = 3's poles are not determined by the data and move with the machine (the Prescott
    kernel puts the unstable one at +19 instead of +4.3; the fraction is then 0.34 against 0.39 here,
    and 0.25 near zero 14 px against 16)."""
    import matplotlib

    matplotlib.use("Agg")
    box = W.explorer(W.DEFAULT_SOURCE, p=3)
    ax, fig = box.panels.ax_poles, box.figures[0]
    fig.canvas.draw()
    lam = box.panels.poles.get_xydata()[:, 0]
    assert np.sum((lam > -5) & (lam < 0)) >= 6
    x = ax.transData.transform(np.c_[[-5.0, 0.0, -0.45, -0.2], np.zeros(4)])[:, 0]
    assert (x[1] - x[0]) / ax.bbox.width > 0.3 and x[3] - x[2] >= 10, x
    for p in range(4):
        box.controls["p"].value = p
        poles = box.panels.poles.get_xydata()
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        assert np.all((x0 < poles[:, 0]) & (poles[:, 0] < x1) & (y0 < poles[:, 1]) & (poles[:, 1] < y1)), p


def test_folded_solution_output_stays_closed(monkeypatch):
    """Issue 27: JupyterLab unfolds a cell's outputs when it runs it, so the key's folded solutions showed
    their answers after Run All.  `folded` shows what a block prints inside a closed <details> (its plain
    text kept for nbval), and prints it plainly outside IPython."""
    import subprocess
    import sys

    import IPython
    import IPython.display

    shown = []
    monkeypatch.setattr(IPython, "get_ipython", lambda: object())          # as in a kernel
    monkeypatch.setattr(IPython.display, "display", lambda data, raw: shown.append(data))
    with W.folded():
        print("Correct. <42>")
    assert shown and shown[-1]["text/plain"] == "Correct. <42>"
    page = shown[-1]["text/html"]
    assert page.startswith("<details") and " open" not in page.split(">")[0] and "&lt;42&gt;" in page
    code = "import aeroworkbook as aw\nwith aw.widgets.folded():\n    print('Correct.')"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out == "Correct.\n"
    with pytest.raises(TypeError, match="summary"):
        with W.folded(summary=3):
            pass


def _live(box):
    """The explorer's canvases as with a front end there (frames go to a socket that drops them), and a
    count of the full draws each makes from now on."""
    class Socket:
        def send_binary(self, data):
            pass

        def send_json(self, content):
            pass

    full = [0, 0]
    for n, fig in enumerate(box.figures):
        fig.canvas.syncing_data_url = False
        fig.canvas.manager.web_sockets.append(Socket())
        fig.canvas.draw()
        fig.canvas.mpl_connect("draw_event", lambda _e, n=n: full.__setitem__(n, full[n] + 1))
    return full


def _pixels(fig):
    return np.asarray(fig.canvas.get_renderer().buffer_rgba()).copy()


def _same_pixels_as_a_full_draw(box):
    """The pixels on each canvas now, against those of a full draw of the same state."""
    shown = [_pixels(fig) for fig in box.figures]
    for fig in box.figures:
        fig.canvas.draw()
    return all(np.array_equal(a, _pixels(fig)) for a, fig in zip(shown, box.figures))


def test_coming_back_to_a_source_or_element_draws_no_whole_figure():
    """Issue 27: the data and element dropdowns took 6.3x the slider, each change a full draw of both
    figures (ticks, titles, legends: most of the time).  A frame shown before is restored from its kept
    background: no full draw, and the same pixels, exactly, as a full draw of that state."""
    import matplotlib

    matplotlib.use("Agg")
    box = W.explorer()
    c = box.controls
    other = [s for s in W.SOURCES if s != W.DEFAULT_SOURCE][0]
    full = _live(box)
    for value in (other, W.DEFAULT_SOURCE):          # the first visit of each frame draws it whole
        c["source"].value = value
    element = [v for _, v in c["element"].options][1]
    c["element"].value = element
    c["element"].value = (0, 0)
    drawn = list(full)
    for value in (other, W.DEFAULT_SOURCE):
        c["source"].value = value
        assert full == drawn, f"coming back to {value!r} drew a whole figure"
        assert _same_pixels_as_a_full_draw(box), value
        drawn = list(full)
    c["element"].value = element
    assert full == drawn and _same_pixels_as_a_full_draw(box)
    # a new element: the Bode plot is drawn whole, the pole map (the same frame for every element) is not
    drawn = list(full)
    c["element"].value = [v for _, v in c["element"].options][2]
    assert full == [drawn[0], drawn[1] + 1] and _same_pixels_as_a_full_draw(box)


def test_a_section_slider_step_keeps_the_flutter_axes_and_their_pixels():
    """Issue 27: the flutter explorer's mu, omega ratio and a sliders took 7-8x the slider: each step
    recomputed the loci and drew both figures whole, with axes moved by a few per cent.  A step that keeps
    every root in the frame keeps the axes: the loci are redrawn over the kept background (no full draw),
    with the numbers and pixels of a figure drawn anew for that state."""
    import matplotlib
    from matplotlib.figure import Figure

    matplotlib.use("Agg")
    box = W.flutter_explorer()
    c = box.controls
    full = _live(box)
    steps = [("mu", c["mu"].value + 1), ("a", round(c["a"].value + 0.01, 2)),
             ("sigma", round(c["sigma"].value + 0.01, 2)), ("p", 3), ("static", False)]
    for name, value in steps:
        c[name].value = value
        assert full == [0, 0], f"a step of {name} drew a whole figure"
        assert _same_pixels_as_a_full_draw(box), name
        full[:] = [0, 0]
        state = W.flutter_state(c["system"].value, c["U"].value, c["p"].value, c["static"].value, c["mu"].value,
                                c["sigma"].value, c["a"].value)
        fresh = W.FlutterFigure(*Figure().subplots(3))
        fresh.update(state)
        for live, direct in zip(box.panels.layer + box.panels.dynamic, fresh.layer + fresh.dynamic):
            assert np.array_equal(live.get_xydata(), direct.get_xydata()), name
        top = state.current[np.argmax(state.current.real)]
        lo, hi = box.panels.ax_locus.get_xlim()
        assert lo < top.real < hi


def test_the_flutter_sweeps_give_the_numbers_of_the_locus_and_the_search():
    """The flutter explorer's loci come from one scan with each speed solved once (`flutter.pk_sweep`,
    `flutter.state_space_sweep`): the same arrays and flutter points, exactly, as the locus and the search
    computed apart, for fewer root solves."""
    from aeroworkbook.dynamics import flutter

    structure = section.structure()
    A_of_k = W.FLUTTER_SYSTEMS["section"].reference(section.ELASTIC_AXIS)
    model = section.model(2, True)
    speeds = np.linspace(4.0 / 40, 4.0, 40)
    solves = []
    real = flutter._pk_many                        # every p-k solve, one speed or many at once

    def counted(system, Us, A, *args):
        solves.extend(Us)
        return real(system, Us, A, *args)

    flutter._pk_many = counted
    try:
        U, locus, search = flutter.pk_sweep(structure, A_of_k, U_max=4.0, n_scan=40)
        n_sweep = len(solves)
        solves.clear()
        apart = structure.pk_locus(A_of_k, speeds), structure.flutter_pk(A_of_k, U_max=4.0, n_scan=40)
    finally:
        flutter._pk_many = real
    assert np.array_equal(U, speeds) and np.array_equal(locus, apart[0])
    assert search.found and (search.speed, search.frequency) == (apart[1].speed, apart[1].frequency)
    assert n_sweep <= len(solves) - 40
    U, roots, search = flutter.state_space_sweep(structure, model, U_max=4.0, n_scan=40)
    assert np.array_equal(roots, structure.state_space_locus(model, speeds))
    direct = structure.flutter_state_space(model, U_max=4.0, n_scan=40)
    assert (search.speed, search.frequency, search.method) == (direct.speed, direct.frequency, direct.method)
    # the wing's p = 1 with the static condition is unstable by itself: a locus, and no search
    wing = aw.example.structure()
    unstable = aw.build_model(aw.example.data(), 1, True)
    assert not unstable.is_stable()
    U, roots, search = flutter.state_space_sweep(wing, unstable, U_max=6.0, n_scan=12)
    assert search is None and np.array_equal(roots, wing.state_space_locus(unstable, U))


def test_the_speed_sliders_own_rounding_draws_nothing():
    """The browser's slider puts U = 2.0 on its grid (0.05 + 195 x 0.01) and sends back 1.9999999999999998
    once it is shown: that drew both flutter figures whole before their first frame.  A change within
    round-off is no new state; a step of the slider is."""
    box = W.flutter_explorer()
    calls = []
    box.panels.update = lambda state, real=box.panels.update: calls.append(state.U) or real(state)
    box.controls["U"].value = 1.9999999999999998
    assert calls == []
    box.controls["U"].value = 2.01
    assert calls == [2.01]


@pytest.mark.parametrize("make", [W.explorer, W.flutter_explorer])
def test_each_live_figure_comes_with_a_still_of_its_first_frame(make):
    """Issue 27: on Run All in JupyterLab a canvas gets its first frame only after the notebook's last cell
    (its requests wait in the kernel's queue).  Each figure comes with a still meanwhile: a PNG at the
    figure's size with the very pixels of a full draw of the first state, decorative to a screen reader.
    `still=False` (the app) gives the canvas alone; anything but a bool is refused, naming `still`."""
    import base64
    import io
    import re

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    def stacks(box):
        return [c for row in box.children for c in getattr(row, "children", ()) if "aw-stack" in c._dom_classes]

    box = make()
    assert [s.children[-1] for s in stacks(box)] == [f.canvas for f in box.figures]
    for stack, fig in zip(stacks(box), box.figures):
        still = stack.children[0]
        assert "aw-still" in still._dom_classes
        found = re.fullmatch(r'<img alt="" width="(\d+)" height="(\d+)" src="data:image/png;base64,([A-Za-z0-9+/=]+)">',
                             still.value)
        assert found, still.value[:120]
        picture = np.asarray(Image.open(io.BytesIO(base64.b64decode(found[3]))))
        assert (int(found[1]), int(found[2])) == fig.canvas.get_width_height() == picture.shape[1::-1]
        FigureCanvasAgg.draw(fig.canvas)
        assert np.array_equal(picture, _pixels(fig))
    plain = stacks(make(still=False))
    assert len(plain) == 2 and all(len(s.children) == 1 for s in plain)
    for bad in ("yes", None, 2):
        with pytest.raises(TypeError, match="still"):
            make(still=bad)


@pytest.mark.parametrize("make, control, value", [(W.explorer, "p", 2), (W.explorer, "static", True),
                                                   (W.flutter_explorer, "U", 2.5), (W.flutter_explorer, "p", 1)])
def test_a_control_set_before_the_canvas_is_live_redraws_the_still_and_sends_no_frame(make, control, value):
    """A cell that sets an explorer's control during Run All runs before its canvases are live: a frame sent
    then would break the canvas's start-up (it stays 0 x 0), so none is; the still shows the new state, the
    pixels of a full draw of it."""
    import base64
    import io

    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    box = make()
    sent = []
    for fig in box.figures:
        fig.canvas.send_binary = lambda data, sent=sent: sent.append(len(data))
    stills = [c.children[0] for row in box.children for c in getattr(row, "children", ())
              if "aw-stack" in c._dom_classes]
    before = [s.value for s in stills]
    box.controls[control].value = value
    assert sent == [], f"{len(sent)} frames sent before the page said the canvas is live"
    assert any(s.value != b for s, b in zip(stills, before)), "the stills still show the first state"
    for still, fig in zip(stills, box.figures):
        picture = np.asarray(Image.open(io.BytesIO(base64.b64decode(still.value.split("base64,")[1][:-2]))))
        FigureCanvasAgg.draw(fig.canvas)
        assert np.array_equal(picture, _pixels(fig))
