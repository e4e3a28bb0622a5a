"""aeroworkbook: the finite-state aerodynamic model of Miyazawa and Washizu (AIAA J., 1983).

    import aeroworkbook as aw
    data = aw.paper.table1()                        # Table 1 as AeroData
    model = aw.build_model(data, p=2, static=False) # Eqs. (17)-(20); static=True adds Eq. (28)
    model.poles(), model.is_stable(), model.frequency_response(k)
"""

from . import (
    aeroelastic,
    approximations,
    asymptotic,
    example,
    exercises,
    flutter,
    gaf,
    modes,
    paper,
    planform,
    plotting,
    realization,
    reproduce,
    rounding,
    theodorsen,
    timedomain,
    vlm,
    widgets,
)
from .aerodata import AeroData
from .model import AeroModel, FiniteStateModel, StateSpaceModel, build_model, simulate
from .realization import IllConditionedWarning

__version__ = "0.1.0"

__all__ = [
    "AeroData",
    "AeroModel",
    "StateSpaceModel",
    "aeroelastic",
    "approximations",
    "asymptotic",
    "example",
    "FiniteStateModel",
    "IllConditionedWarning",
    "build_model",
    "simulate",
    "exercises",
    "flutter",
    "gaf",
    "modes",
    "paper",
    "planform",
    "plotting",
    "realization",
    "reproduce",
    "rounding",
    "theodorsen",
    "timedomain",
    "vlm",
    "widgets",
    "__version__",
]
