"""The GAF file format: tabulated A(k) in, tabulated A(k) out, bad files refused with the reason."""

import json

import numpy as np
import pytest

from aeroworkbook import gaf, theodorsen


@pytest.fixture
def table():
    k = np.linspace(0.0, 5.0, 11)
    return gaf.GAFTable(k, theodorsen.airfoil_A(k, 0.0), mode_names=("heave", "pitch"), reference_length=0.5,
                        provenance={"code": "Theodorsen (exact)", "note": "flat plate, pitch about mid-chord"})


def test_round_trip_is_exact(table, tmp_path):
    path = gaf.write(table, tmp_path / "plate.gaf.json")
    back = gaf.read(path)
    assert np.array_equal(back.k, table.k) and np.array_equal(back.A, table.A)
    assert back.mode_names == table.mode_names and back.reference_length == 0.5
    assert back.provenance == table.provenance
    assert json.loads(path.read_text())["schema"] == gaf.SCHEMA


def test_table_properties(table):
    assert table.m == 2
    assert np.allclose(table.steady(), theodorsen.airfoil_A([0.0])[0].real)
    assert gaf.GAFTable(table.k[1:], table.A[1:]).steady() is None
    assert gaf.GAFTable([0.0, 1.0], [1.0, 0.5 + 0.1j]).A.shape == (2, 1, 1)       # one mode: a list
    with pytest.raises(ValueError):
        table.A[0, 0, 0] = 1.0                                                       # read-only


def _write(tmp_path, obj):
    path = tmp_path / "bad.json"
    path.write_text(obj if isinstance(obj, str) else json.dumps(obj))
    return path


@pytest.mark.parametrize(
    "change, match",
    [
        (lambda o: o.update(schema="something else"), "schema"),
        (lambda o: o.pop("k"), r"lacks the field\(s\) \['k'\]"),
        (lambda o: o.update(extra=1), "unknown field"),
        (lambda o: o.update(k=o["k"][::-1]), "increasing"),
        (lambda o: o.update(k=[0.0] + o["k"][:-1]), "duplicate"),
        (lambda o: o.update(A_imag=o["A_imag"][:-1]), "A_imag has shape"),
        (lambda o: o.update(A_real=[[["x"]]], A_imag=[[["y"]]]), "arrays of numbers"),
        (lambda o: o.update(mode_names=["heave"]), "name all 2 modes"),
        (lambda o: o.update(reference_length=-1), "positive length"),
        (lambda o: o["A_real"][3][0].__setitem__(1, float("nan")), "non-finite entry"),
    ],
)
def test_bad_files_are_refused(table, tmp_path, change, match):
    obj = table.to_json()
    change(obj)
    path = _write(tmp_path, obj)
    with pytest.raises(ValueError, match=match) as info:
        gaf.read(path)
    assert str(path) in str(info.value)


def test_not_json_not_text_not_object(tmp_path):
    with pytest.raises(ValueError, match="not valid JSON"):
        gaf.read(_write(tmp_path, "{k: 1"))
    with pytest.raises(ValueError, match="expected a JSON object"):
        gaf.read(_write(tmp_path, "[1, 2]"))
    binary = tmp_path / "bin.json"
    binary.write_bytes(b"\xff\xfe\x00\x01")
    with pytest.raises(ValueError, match="not UTF-8"):
        gaf.read(binary)
    with pytest.raises(TypeError, match="GAFTable"):
        gaf.write({"k": [0]}, tmp_path / "x.json")
    with pytest.raises(TypeError, match="provenance"):
        gaf.GAFTable([0.0], [1.0], provenance={"when": object()})
