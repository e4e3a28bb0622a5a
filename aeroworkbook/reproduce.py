"""The paper's tables (and, as they are added, its figures) recomputed, for the CLI and notebooks."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from . import paper, validation
from .aerodata import AeroData
from .model import build_model
from .rounding import match_poles

__all__ = ["table2_rows", "write_table2", "TABLE2_COLUMNS", "table2_text", "band_errors", "BANDS", "format_complex",
           "EXAMPLE_GRID", "FIGURES", "FIGURE_K", "REFERENCE_K", "example_wing", "example_data", "example_models",
           "figure_curves", "error_table", "error_table_text", "table1_rows", "table1_text", "TABLE1_COLUMNS",
           "write_table1", "write_figures", "FORMATS"]

TABLE2_COLUMNS = ("source", "model", "p", "static", "order", "pole", "re", "im", "stable",
                  "printed_re", "printed_im", "relative_difference")


def table2_rows(data=None, source: str = "printed Table 1") -> list:
    """One row per pole of the four models of Table 2, built from `data` (the printed Table 1
    by default), beside the printed pole it matches.  `stable` is the whole model's stability."""
    data = paper.table1() if data is None else data
    rows = []
    for key, printed in paper.table2().items():
        # Every Table 1 build is ill-conditioned: warned once per data set; the notebook explains it.
        model = build_model(data, printed.p, printed.static)
        poles = model.poles()
        matched = match_poles(poles, printed.poles())
        for i, (lam, ref) in enumerate(zip(poles, matched)):
            rows.append({
                "source": source, "model": key, "p": printed.p, "static": printed.static, "order": model.order,
                "pole": i + 1, "re": lam.real, "im": lam.imag, "stable": model.is_stable(),
                "printed_re": ref.real, "printed_im": ref.imag,
                "relative_difference": abs(lam - ref) / abs(ref),
            })
    return rows


def _check_out_dir(out) -> Path:
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"cannot create the output directory {str(out)!r}: {exc.strerror}") from None
    probe = out / ".write-test"
    try:
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise ValueError(f"the output directory {str(out)!r} is not writable: {exc.strerror}") from None
    return out


def _write_csv(path: Path, columns, rows) -> Path:
    with path.open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=columns)
        writer.writeheader()
        for row in rows:
            writer.writerow({key: (f"{val:.6g}" if isinstance(val, (float, np.floating)) else val)
                             for key, val in row.items()})
    return path


def write_table2(out, data=None, lattice_data=None) -> Path:
    """Write table2.csv into the directory `out`: the models built from the printed Table 1 and,
    if given, from `lattice_data`, each pole beside the printed one; returns the path."""
    out = _check_out_dir(out)
    rows = table2_rows(data)
    if lattice_data is not None:
        rows += table2_rows(lattice_data, source="our lattice")
    return _write_csv(out / "table2.csv", TABLE2_COLUMNS, rows)


def write_table1(out, lattice_data) -> Path:
    """Write table1.csv: Table 1 from our lattice beside the printed one, entry by entry."""
    out = _check_out_dir(out)
    return _write_csv(out / "table1.csv", TABLE1_COLUMNS, table1_rows(lattice_data))


FORMATS = ("png", "pdf", "svg")


def write_figures(out, lattice_data, fmt: str = "png", progress=None) -> list:
    """Write fig2 .. fig6 in `fmt` into `out`: the paper's Bode plots from our lattice."""
    import matplotlib

    if fmt not in FORMATS:
        raise ValueError(f"unknown figure format {fmt!r}; use one of {FORMATS}")
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    from . import plotting
    from .modes import paper_modes
    from .vlm import harmonic

    out = _check_out_dir(out)
    plotting.use_style()
    lattice = lattice_data.meta["lattice"]
    if progress:
        progress(f"harmonic solution (the vortex method) at {REFERENCE_K.size} frequencies on {lattice!r}")
    A_ref = harmonic(lattice, paper_modes(), REFERENCE_K)
    models = example_models(lattice_data)
    paths = []
    for number in FIGURES:
        curves = figure_curves(number, models, lattice_data, FIGURE_K, None, REFERENCE_K, A_ref)
        fig = plotting.paper_figure(curves, FIGURE_K)
        path = out / f"fig{number}.{fmt}"
        fig.savefig(path)
        plt.close(fig)
        paths.append(path)
        if progress:
            progress(f"wrote {path}")
    return paths


def table2_text(rows=None) -> str:
    """Table 2's poles, ours beside the printed ones, as a fixed-width text table."""
    rows = table2_rows() if rows is None else rows
    source = rows[0]["source"] if rows else "printed Table 1"
    ours = "ours (from Table 1)" if source == "printed Table 1" else f"ours ({source})"
    lines = [f"{'model':5} {'pole':>4}  {ours:>22}  {'printed Table 2':>20}  {'rel. diff':>9}  model stable"]
    for r in rows:
        ours = format_complex(r["re"], r["im"], 4)
        printed = format_complex(r["printed_re"], r["printed_im"], 4)
        lines.append(f"{r['model']:5} {r['pole']:>4}  {ours:>22}  {printed:>20}  {r['relative_difference']:>9.1%}  "
                     f"{'yes' if r['stable'] else 'NO'}")
    return "\n".join(lines)


def format_complex(re, im, digits: int = 4) -> str:
    """a + bj as text with `digits` significant digits; a real number (b = 0) without the j."""
    digits = validation.integer("digits", digits, minimum=1, maximum=17)
    re, im = validation.number("re", re), validation.number("im", im)
    if im == 0:
        return f"{re:.{digits}g}"
    return f"{re:.{digits}g} {'+' if im > 0 else '-'} {abs(im):.{digits}g}j"


#: The paper's way of speaking about accuracy: low (k <= 0.1), middle (0.1 < k <= 1), high (k > 1).
BANDS = (("k <= 0.1", 0.0, 0.1), ("0.1 < k <= 1", 0.1, 1.0), ("k > 1", 1.0, np.inf))


def band_errors(A_model, A_ref, k, bands=BANDS) -> dict:
    """Largest error of A_model against A_ref in each band of k, relative to the band's largest |A_ref|.

    A_model, A_ref: (len(k),) complex, one matrix element; k: (len(k),).  Normalising by the band's
    largest |A_ref| keeps the number meaningful where an element passes near zero (A_11 vanishes at
    k = 0: the bending mode has no steady force).
    """
    k = validation.real_vector("k", k)
    A_model, A_ref = np.asarray(A_model), np.asarray(A_ref)
    if A_model.shape != k.shape or A_ref.shape != k.shape:
        raise ValueError(f"A_model and A_ref need one value per k ({k.size}); got {A_model.shape}, {A_ref.shape}")
    out = {}
    for name, lo, hi in bands:
        sel = (k > lo) & (k <= hi) if lo > 0 else (k <= hi)
        if not np.any(sel):
            out[name] = np.nan
            continue
        out[name] = float(np.max(np.abs(A_model[sel] - A_ref[sel])) / np.max(np.abs(A_ref[sel])))
    return out


# ------------------------------------------------------------------ the example, from our lattice
#: The grid of the reproduction: nc x ns elements on the semispan (dt = dx = 0.1).  Element edges fall on
#: the flap's hinge (x = 0.2) and inboard edge (y = 3.6) when nc and ns are multiples of 5.
EXAMPLE_GRID = (20, 30)

#: The paper's Figs. 2-6: element (i, j), memory part only or the whole A(k), amplitude in dB or linear.
FIGURES = {
    2: dict(element=(0, 0), memory=False, db=True,
            caption="Fig. 2 Bode plot of generalized force of bending mode due to bending mode motion."),
    3: dict(element=(0, 0), memory=True, db=False,
            caption="Fig. 3 Bode plot of memory component in generalized force of bending mode due to bending "
                    "mode motion."),
    4: dict(element=(0, 1), memory=False, db=False,
            caption="Fig. 4 Bode plot of generalized force of bending mode due to torsion mode motion."),
    5: dict(element=(0, 2), memory=False, db=False,
            caption="Fig. 5 Bode plot of generalized force of bending mode due to control mode motion."),
    6: dict(element=(1, 1), memory=False, db=False,
            caption="Fig. 6 Bode plot of generalized force of torsion mode due to torsion mode motion."),
}

#: Reduced frequencies of the figures (the paper's range) and of the "vortex method" points.
FIGURE_K = np.logspace(-2, 1, 121)
REFERENCE_K = np.logspace(-2, 1, 31)


def example_wing(grid=EXAMPLE_GRID):
    """The paper's AR = 6 wing (chord 2, semispan 6, wall at the root) on an nc x ns lattice."""
    from .vlm import RectangularWing

    nc, ns = grid
    return RectangularWing(chord=2.0, semispan=6.0, nc=nc, ns=ns, wall=True)


def example_data(grid=EXAMPLE_GRID, n_markov: int = 6):
    """AeroData of the example from our lattice (Eq. 30 modes), n_markov Markov parameters."""
    from .modes import paper_modes
    from .vlm import aero_data

    return aero_data(example_wing(grid), paper_modes(), n_markov=n_markov)


def example_models(data) -> dict:
    """The models of the paper's example from `data`: 0th order, the four of Table 2 and, where the
    data hold six Markov parameters, the ninth-order pair (p = 3).  {label: FiniteStateModel}."""
    from .realization import max_order

    specs = [("0th order", 0, False), ("3rd order", 1, False), ("6th order", 2, False),
             ("3rd order, static condition", 1, True), ("6th order, static condition", 2, True),
             ("9th order", 3, False), ("9th order, static condition", 3, True)]
    out = {}
    for label, p, static in specs:
        if p > max_order(data.n_markov, static) or (static and data.minus_int_phi is None):
            continue
        out[label] = build_model(data, p, static)
    return out


def figure_curves(number: int, models: dict, data, k, A_ref_k, k_ref, A_ref) -> dict:
    """What Fig. `number` draws: the stable models' curves and the vortex-method points.

    Unstable models are left out, as in the paper ("an unstable model can not be adopted"), and
    listed under 'excluded'.  For Fig. 3 the nonmemory part is subtracted from everything.
    """
    if number not in FIGURES:
        raise ValueError(f"the paper's Bode plots are Figs. {sorted(FIGURES)}; got {number!r}")
    spec = FIGURES[number]
    i, j = spec["element"]
    curves, excluded = [], []
    for label, model in models.items():
        if not model.is_stable():
            excluded.append(label)
            continue
        if spec["memory"] and model.order == 0:
            continue
        A = model.memory_response(k) if spec["memory"] else model.frequency_response(k)
        curves.append((label, A[:, i, j]))
    ref = A_ref[:, i, j] - (data.nonmemory_response(k_ref)[:, i, j] if spec["memory"] else 0)
    return {**spec, "curves": curves, "reference": ("vortex method", k_ref, ref), "excluded": excluded}


def error_table(models: dict, data, k, A_ref, elements=((0, 0), (0, 1), (0, 2), (1, 1))) -> list:
    """Rows (model, element, band errors) against the vortex-method A(k): the paper's words as numbers."""
    rows = []
    for label, model in models.items():
        A = model.frequency_response(k)
        for i, j in elements:
            rows.append({"model": label, "stable": model.is_stable(), "element": f"A_{i + 1}{j + 1}",
                         **band_errors(A[:, i, j], A_ref[:, i, j], k)})
    return rows


def error_table_text(rows) -> str:
    names = [b[0] for b in BANDS]
    lines = [f"{'model':30s} {'element':8s}" + "".join(f"{n:>15s}" for n in names)]
    for r in rows:
        flag = "" if r["stable"] else "   (unstable)"
        lines.append(f"{r['model']:30s} {r['element']:8s}" + "".join(f"{r[n]:15.1%}" for n in names) + flag)
    return "\n".join(lines)


TABLE1_COLUMNS = ("matrix", "row", "column", "ours", "printed", "relative_difference")
_TABLE1_NAMES = ["A2", "A1", "A0", "Phi(0)", "Phi'(0+)", "Phi''(0+)", "Phi'''(0+)", "-int Phi dt"]


def _table1_matrices(data, name="ours"):
    """The eight matrices of Table 1; ValueError unless data are 3 x 3 with 4 Markov parameters and -int Phi."""
    if not isinstance(data, AeroData):
        raise ValueError(f"{name} must be an AeroData; got {validation.show(data)}")
    if data.m != 3 or data.n_markov < 4 or data.minus_int_phi is None:
        raise ValueError(f"{name} must hold Table 1's contents (3 modes, 4 Markov parameters, -int Phi dt); "
                         f"got m = {data.m}, {data.n_markov} Markov parameters"
                         f"{', no -int Phi dt' if data.minus_int_phi is None else ''}")
    return [data.A2, data.A1, data.A0, *data.markov[:4], data.minus_int_phi]


def table1_rows(ours, printed=None) -> list:
    """Table 1 entry by entry, ours beside the printed one, with the relative difference."""
    printed = paper.table1() if printed is None else printed
    rows = []
    for name, a, b in zip(_TABLE1_NAMES, _table1_matrices(ours), _table1_matrices(printed, "printed")):
        for i in range(3):
            for j in range(3):
                rel = float(abs(a[i, j] - b[i, j]) / abs(b[i, j]))
                rows.append({"matrix": name, "row": i + 1, "column": j + 1, "ours": float(a[i, j]),
                             "printed": float(b[i, j]), "relative_difference": rel})
    return rows


def table1_text(ours, printed=None) -> str:
    """Table 1 as the paper prints it (three rows per matrix), ours / printed / difference side by side."""
    printed = paper.table1() if printed is None else printed
    lines = [f"{'':12s}{'ours (lattice)':^36s}  {'printed Table 1':^36s}  {'relative difference':^24s}"]
    for name, a, b in zip(_TABLE1_NAMES, _table1_matrices(ours), _table1_matrices(printed, "printed")):
        for i in range(3):
            lab = name if i == 0 else ""
            rel = np.abs(a[i] - b[i]) / np.abs(b[i])
            lines.append(f"{lab:12s}" + "".join(f"{v:12.4g}" for v in a[i]) + "  "
                         + "".join(f"{v:12.5g}" for v in b[i]) + "  " + "".join(f"{v:8.0%}" for v in rel))
    return "\n".join(lines)
