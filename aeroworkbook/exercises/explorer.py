"""Prediction tasks of notebook 08, the explorer: predict, move the controls, then check."""

from __future__ import annotations

from .checking import ChoiceSet, Exercise

NOTEBOOK = "08-explorer"

GRIDS = {"10 x 15": (10, 15), "20 x 30": (20, 30), "40 x 30": (40, 30)}
SETTINGS = {"p = 1, static": (1, True), "p = 2": (2, False), "p = 2, static": (2, True),
            "p = 3": (3, False), "p = 3, static": (3, True)}


def _source(grid) -> str:
    """The explorer's data source of our lattice on `grid`."""
    from .. import widgets

    prefix = f"our lattice, {grid[0]} x {grid[1]}"
    names = [name for name in widgets.SOURCES if name == prefix or name.startswith(prefix + " ")]
    if not names:
        raise ValueError(f"the explorer has no data source {prefix!r}")
    return names[0]


def _stable(grid, p, static) -> bool:
    """The explorer's verdict for these controls."""
    from .. import widgets

    state = widgets.explorer_state(_source(grid), p=p, static=static)
    if state.model is None:
        raise ValueError(state.message)
    return bool(state.stable)


unstable_grids = Exercise(
    NOTEBOOK, "unstable_grids",
    "Predict on which lattice grids the sixth-order model WITHOUT the static condition (p = 2) is unstable; then "
    "check with the explorer. A list of some of '10 x 15', '20 x 30', '40 x 30' (an empty list if none).",
    ChoiceSet(tuple(GRIDS)), lambda: [name for name, grid in GRIDS.items() if not _stable(grid, 2, False)],
    lambda ref: (f"{', '.join(sorted(ref)) or 'none'}: the sixth-order model's fastest poles hang on the smallest "
                 "Hankel singular values, which the grid's errors move; a pole that crosses is noise (notebook 03)"),
    "set p = 2, leave the static condition off, and switch between the three lattice sources: look for a pole in "
    "the shaded half plane",
)


unstable_settings = Exercise(
    NOTEBOOK, "unstable_settings",
    "Predict which of these settings give an unstable model from our lattice, 20 x 30: 'p = 1, static', 'p = 2', "
    "'p = 2, static', 'p = 3', 'p = 3, static'; then check with the explorer.",
    ChoiceSet(tuple(SETTINGS)),
    lambda: [name for name, (p, static) in SETTINGS.items() if not _stable((20, 30), p, static)],
    lambda ref: (f"{', '.join(sorted(ref))}: the static condition costs damping and, at p = 1, stability (Table 2c); "
                 "the unmatched high derivatives make the fastest poles of the larger models noise"),
    "move the order slider through 1, 2, 3 with the static condition off and on, with the data source on our "
    "lattice, 20 x 30, and read the verdict under the pole table",
)

EXERCISES = [unstable_grids, unstable_settings]

__all__ = ["NOTEBOOK", "EXERCISES"]
