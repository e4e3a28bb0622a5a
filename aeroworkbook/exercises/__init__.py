"""Self-checks for the notebooks' exercises, one module per notebook.

    import aeroworkbook as aw
    print(aw.exercises.check_p1_poles(my_poles))      # feedback, truthy when right
    for ex in aw.exercises.registry():                # every exercise of the workbook
        ex.notebook, ex.name, ex.check, ex.answer

Each question says what it wants (a number to N significant figures, a matrix, a set of poles, a
whole number, a choice) and its check judges the answer the way a teacher marks it (see
`aeroworkbook.exercises.checking`): right within that precision is right; right with too few figures
is "close"; a known slip is named only when the answer is that slip. Every reference answer is
computed by the package when first needed, never typed in.
"""

from __future__ import annotations

from . import (
    analytic,
    competing,
    explorer,
    flutter,
    frequency,
    lattice,
    motion,
    own_wing,
    realization,
    reproducing,
    static,
    time_domain,
)
from .checking import Exercise, Feedback

#: The chapter modules in the order of the notebooks.
CHAPTERS = (motion, time_domain, realization, frequency, static, lattice, reproducing, explorer, analytic, flutter,
            competing, own_wing)


def registry() -> list:
    """Every exercise of the workbook, in notebook order: `Exercise` records with `notebook` (the
    notebook's file stem), `name`, `question`, `check` (a callable on the answer alone, returning
    Feedback that is truthy when right), `answer` (the reference, as a student would enter it) and
    `kind` (what is asked, with `digits`, the significant figures, where it applies)."""
    return [exercise for chapter in CHAPTERS for exercise in chapter.EXERCISES]


def find(name: str) -> Exercise:
    """The exercise called `name` (its check is `check_<name>`)."""
    for exercise in registry():
        if exercise.name == name:
            return exercise
    raise ValueError(f"no exercise called {name!r}; the registry has {[e.name for e in registry()]}")


# aw.exercises.check_<name> for every exercise of the registry (each check is its record's `check`).
globals().update({f"check_{exercise.name}": exercise.check for exercise in registry()})

__all__ = ["Exercise", "Feedback", "registry", "find", "CHAPTERS",
           *(f"check_{exercise.name}" for exercise in registry())]
