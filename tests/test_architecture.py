"""The package's structure: one direction for data (meta is provenance only) and typed producer results."""

import ast
from pathlib import Path

import numpy as np
import pytest

import aeroworkbook as aw

PACKAGE = Path(aw.__file__).resolve().parent


def package_modules():
    return sorted(PACKAGE.rglob("*.py"))


def meta_reads(tree):
    """Lines where code reads something out of a `.meta` attribute: x.meta[...], x.meta.get(...), ... in x.meta."""
    lines = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Subscript) and isinstance(node.value, ast.Attribute) and node.value.attr == "meta":
            lines.append(node.lineno)
        elif (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Attribute)
              and node.value.attr == "meta" and node.attr in ("get", "items", "keys", "values", "pop")):
            lines.append(node.lineno)
        elif isinstance(node, ast.Compare) and any(
                isinstance(c, ast.Attribute) and c.attr == "meta" for c in node.comparators):
            lines.append(node.lineno)
    return sorted(lines)


def test_no_package_module_reads_meta():
    """AeroData.meta is provenance: no consumer in the package takes data out of it."""
    found = {}
    for path in package_modules():
        lines = meta_reads(ast.parse(path.read_text(encoding="utf-8")))
        if lines:
            found[str(path.relative_to(PACKAGE))] = lines
    assert not found, f"modules that read meta keys: {found}"


def test_the_check_finds_a_meta_read():
    assert meta_reads(ast.parse("x = data.meta['t']\ny = data.meta.get('phi')\nz = 'a' in d.meta")) == [1, 2, 3]


def plain(value):
    return value is None or isinstance(value, (str, bool, int, float)) or (
        isinstance(value, (tuple, list)) and all(plain(v) for v in value))


def test_producers_put_only_provenance_in_meta():
    foil = aw.vlm.Airfoil(nc=20)
    for data in (aw.paper.table1(), aw.vlm.aero_data(foil, [aw.modes.heave(), aw.modes.pitch()], n_markov=2)):
        assert data.meta["producer"].startswith("aeroworkbook.")
        assert all(plain(v) for v in data.meta.values()), data.meta


def test_meta_refuses_computed_data():
    table1 = aw.paper.table1()
    with pytest.raises(TypeError, match=r"meta\['phi'\]"):
        table1.replace(meta={"phi": np.zeros((3, 3, 3))})
    with pytest.raises(TypeError, match=r"meta\['t'\]"):
        table1.replace(meta={"t": list(range(100))})      # a sampled signal is not provenance
    with pytest.raises(TypeError, match="meta must be a dict"):
        table1.replace(meta=[("t", 1.0)])


def test_lattice_result_holds_what_the_lattice_computed():
    foil = aw.vlm.Airfoil(nc=20)
    modes = [aw.modes.heave(), aw.modes.pitch()]
    res = aw.vlm.lattice_result(foil, modes, n_markov=2)
    assert isinstance(res, aw.vlm.LatticeResult)
    t, phi = aw.vlm.time_response(foil, modes, steps=res.t.size)
    np.testing.assert_allclose(res.t, t)
    np.testing.assert_allclose(res.phi, phi)
    np.testing.assert_allclose(res.data.A2, res.derivatives[0])
    np.testing.assert_allclose(res.data.markov, res.derivatives[3:])
    assert res.errors.shape == res.derivatives.shape == (5, 2, 2)
    assert set(res.relative_error) == {"A2", "A1", "A0", "Phi^(0)(0+)", "Phi^(1)(0+)"}
    np.testing.assert_allclose(res.data.minus_int_phi, res.data.A0 - res.steady)
    np.testing.assert_allclose(res.steady, aw.vlm.steady(foil, modes), rtol=1e-12)
    np.testing.assert_allclose(res.harmonic([0.5]), aw.vlm.harmonic(foil, modes, [0.5]))
    assert res.operators.lattice is foil and res.operators.m == 2
    assert res.lattice is foil and res.supported_markov(0.1) == 2
    one = res.truncated(1)
    assert one.n_markov == 1 and one.precision == max(res.relative_error["Phi^(0)(0+)"], np.finfo(float).eps)
    with pytest.raises(ValueError, match="n_markov"):
        res.truncated(3)
    with pytest.raises(ValueError):
        res.phi[0, 0, 0] = 1.0     # read-only
    # aero_data is the same numbers
    d = aw.vlm.aero_data(foil, modes, n_markov=2)
    np.testing.assert_array_equal(d.markov, res.data.markov)
