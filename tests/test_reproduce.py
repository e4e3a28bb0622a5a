"""The numbers behind the figures of the example (not the pixels)."""

import numpy as np
import pytest

from aeroworkbook import example as ex


@pytest.fixture(scope="module")
def example():
    data = ex.data()
    models = ex.models(data)
    A_ref = ex.reference()
    return data, models, A_ref


def test_models_of_the_example(example):
    data, models, _ = example
    assert set(models) >= {"0th order", "3rd order", "6th order", "3rd order, static condition",
                           "6th order, static condition"}
    assert not models["3rd order, static condition"].is_stable()   # as in the paper's Table 2c
    assert models["6th order, static condition"].is_stable()


def test_every_model_approaches_the_0th_order_at_large_k(example):
    _, models, _ = example
    zeroth = models["0th order"]
    k = np.array([2.0, 5.0, 10.0, 20.0, 50.0])
    A0 = zeroth.frequency_response(k)
    for label, model in models.items():
        if model.order == 0 or not model.is_stable():
            continue
        rel = np.abs(model.frequency_response(k) - A0).max(axis=(1, 2)) / np.abs(A0).max(axis=(1, 2))
        assert np.all(np.diff(rel) < 0), (label, rel)
        assert rel[-1] < 1e-3, (label, rel)


def test_static_models_equal_the_steady_matrix_at_k0(example):
    data, models, _ = example
    for model in models.values():
        if model.static:
            np.testing.assert_allclose(model.frequency_response([0.0])[0], data.steady(), atol=1e-9)


def test_figure_data_come_from_the_models(example):
    data, models, A_ref = example
    k = ex.FIGURE_K
    for number, spec in ex.FIGURES.items():
        curves = ex.figure_curves(number, models, data, k, ex.REFERENCE_K, A_ref)
        assert curves.spec is spec and spec.number == number
        i, j = spec.element
        labels = [c[0] for c in curves.curves]
        assert "3rd order, static condition" in curves.excluded and "3rd order, static condition" not in labels
        for label, values in curves.curves:
            m = models[label]
            expected = m.memory_response(k) if spec.memory else m.frequency_response(k)
            np.testing.assert_array_equal(values, expected[:, i, j])
        ref_values = curves.reference[2]
        if spec.memory:
            assert "0th order" not in labels
            np.testing.assert_allclose(ref_values, A_ref[:, i, j] - data.nonmemory_response(ex.REFERENCE_K)[:, i, j])
        else:
            np.testing.assert_array_equal(ref_values, A_ref[:, i, j])
    with pytest.raises(ValueError, match="Figs"):
        ex.figure_curves(7, models, data, k, ex.REFERENCE_K, A_ref)


def test_error_table_answers_the_papers_questions(example):
    data, models, _ = example
    k = np.logspace(-2, 1, 61)
    rows = ex.error_table(models, data, k, ex.reference(k=k))

    def worst(model, band):
        return ex.worst_error(rows, model, band)

    assert worst("6th order", "0.1 < k <= 1") < worst("3rd order", "0.1 < k <= 1") / 3
    assert worst("6th order, static condition", "k <= 0.1") < worst("6th order", "k <= 0.1")
    assert worst("3rd order", "k <= 0.1") < worst("0th order", "k <= 0.1")
    text = ex.error_table_text(rows)
    assert "(unstable)" in text and "k > 1" in text


def test_band_errors_normalisation():
    k = np.array([0.05, 0.5, 5.0])
    ref = np.array([1.0, 2.0, 4.0])
    err = ex.band_errors(ref * 1.1, ref, k)
    assert err == pytest.approx({"k <= 0.1": 0.1, "0.1 < k <= 1": 0.1, "k > 1": 0.1})


def test_old_reproduce_names_forward_to_the_example_module_with_a_warning():
    from aeroworkbook import reproduce

    with pytest.warns(DeprecationWarning, match="moved to aeroworkbook.example.wing"):
        assert reproduce.example_wing is ex.wing
    with pytest.raises(AttributeError):
        reproduce.no_such_name  # noqa: B018


def test_reproduce_only_writes_the_command_line_outputs():
    from aeroworkbook import reproduce

    assert set(reproduce.__all__) == {"FORMATS", "check_out_dir", "output_names", "atomic_write", "write_table1",
                                      "write_table2", "write_figures", "reproduce"}


def test_table1_rows_refuses_data_that_do_not_fill_table1():
    """Issue 13, finding 10: three Markov parameters put -int Phi under the Phi''' label."""
    short = ex.data().replace(markov=ex.data().markov[:3])
    with pytest.raises(ValueError, match="at least four Markov parameters"):
        ex.table1_rows(short)
    with pytest.raises(ValueError, match="at least four Markov parameters"):
        ex.table1_text(short)


def test_example_refuses_bad_grids_and_data():
    with pytest.raises(ValueError, match="grid must be a pair"):
        ex.wing(20)
    with pytest.raises(ValueError, match=r"grid\[1\] \(ns\)"):
        ex.wing((20, 0))
    with pytest.raises(ValueError, match="data must be an AeroData"):
        ex.models({"A2": 1})
