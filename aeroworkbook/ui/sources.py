"""The explorer's data sources, a registry: a new source is one `DataSource` entry with its data and its
own reference (`register`).

A source whose reference comes from another computation (the printed Table 1 against our lattice) names
that reference's data too, and the explorer draws the same model built from it, so the gap between the
two model curves reads as what it is: a difference in the data.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..cases import example, swept
from ..core import validation
from ..core.aerodata import AeroData, check_data, reduced_frequencies
from ..core.errors import ArgumentTypeError, ArgumentValueError, ShapeError
from ..core.model import METHODS
from ..producers import paper

__all__ = ["Reference", "DataSource", "SOURCES", "register", "check_source", "source_data", "source_reference",
           "DEFAULT_SOURCE"]


@dataclass(frozen=True)
class Reference:
    """The curve a source's models are drawn against: A(k) (len(k), m, m) at reduced frequencies k.

    data: the AeroData of the same computation as the reference, when it is not the source's own
    data (None when the source and its reference come from one computation).
    """

    label: str
    k: np.ndarray
    A: np.ndarray
    data: AeroData | None = None

    def __post_init__(self):
        # checked here, so that a malformed reference is refused when it is made, not when it is drawn
        if not isinstance(self.label, str):
            raise ArgumentTypeError(f"Reference label must be a string; got {validation.show(self.label)}")
        k = reduced_frequencies(validation.real_vector("Reference k", self.k))
        A = validation.numeric_array("Reference A", self.A)
        if A.ndim != 3 or A.shape[0] != k.size or A.shape[1] != A.shape[2]:
            raise ShapeError(f"Reference A must be (len(k), m, m) = ({k.size}, m, m); got shape {A.shape}")
        if self.data is not None:
            check_data(self.data, "Reference data", " or None")
            if self.data.m != A.shape[1]:
                raise ShapeError(f"Reference data must be of the m = {A.shape[1]} modes of A; got m = {self.data.m}")
        object.__setattr__(self, "k", validation.frozen(k))
        object.__setattr__(self, "A", validation.frozen(np.array(A, dtype=complex)))


@dataclass(frozen=True)
class DataSource:
    """One entry of the explorer's registry.

    name: the dropdown's label; phrase: how a sentence names it ("the printed Table 1");
    data: a function returning its AeroData; reference: a function returning its `Reference`;
    method: the realization `build_model` uses ("svd" for data whose S0 is singular, as in 2-D).
    """

    name: str
    phrase: str
    data: Callable[[], AeroData]
    reference: Callable[[], Reference]
    method: str = "hankel"

    def __post_init__(self):
        # checked here, so that a misspelt method is refused when the source is made, not reported
        # by the explorer as a failed realization
        for name in ("name", "phrase"):
            value = getattr(self, name)
            if not isinstance(value, str):
                raise ArgumentTypeError(f"DataSource {name} must be a string; got {validation.show(value)}")
        for name in ("data", "reference"):
            if not callable(getattr(self, name)):
                raise ArgumentTypeError(f"DataSource {name} must be a function of no arguments; got "
                                        f"{validation.show(getattr(self, name))}")
        if not isinstance(self.method, str):
            raise ArgumentTypeError(f"DataSource method must be one of {METHODS}; got {validation.show(self.method)}")
        if self.method not in METHODS:
            raise ArgumentValueError(f"DataSource method must be one of {METHODS}; got {validation.show(self.method)}")


#: The registry, in the dropdown's order.
SOURCES: dict[str, DataSource] = {}
_data_cache: dict = {}
_reference_cache: dict = {}


def register(source: DataSource) -> DataSource:
    """Add (or replace) a data source of the explorer."""
    if not isinstance(source, DataSource):
        raise ArgumentTypeError(f"register needs a DataSource; got {type(source).__name__}")
    SOURCES[source.name] = source
    # What the explorer computes from a source's data is kept against those data (not the name), so a
    # replaced source gets new numbers everywhere once its data are read again.
    _data_cache.pop(source.name, None)
    _reference_cache.pop(source.name, None)
    return source


def check_source(name: str) -> DataSource:
    """The registered source `name`; ValueError naming the sources there are."""
    if name not in SOURCES:
        raise ArgumentValueError(f"unknown data source {name!r}; choose one of {list(SOURCES)}")
    return SOURCES[name]


def source_data(name: str) -> AeroData:
    """The AeroData of a registered source (kept in memory; the lattice's also on disk)."""
    source = check_source(name)
    if name not in _data_cache:
        _data_cache[name] = source.data()
    return _data_cache[name]


def source_reference(name: str) -> Reference:
    """The `Reference` of a registered source (kept in memory)."""
    source = check_source(name)
    if name not in _reference_cache:
        _reference_cache[name] = source.reference()
    return _reference_cache[name]


def _lattice_reference(grid, label: str, with_data: bool = False) -> Reference:
    """The vortex method (the lattice's harmonic solution) on `grid` at the figures' reference points."""
    data = _lattice_data(grid) if with_data else None
    return Reference(label, example.REFERENCE_K, example.reference(grid=grid), data)


def _lattice_data(grid) -> AeroData:
    """The example's data on `grid` with as many Markov parameters as its time response supports
    (estimated error <= 10 %, the producer's count)."""
    result = example.lattice(grid, max_error=np.inf)
    return result.truncated(result.supported(0.1))


def _lattice_source(grid, default: bool = False) -> DataSource:
    nc, ns = grid
    return DataSource(
        name=f"our lattice, {nc} x {ns}" + (" (default)" if default else ""),
        phrase=f"our lattice on the {nc} x {ns} grid",
        data=lambda: _lattice_data(grid),
        reference=lambda: _lattice_reference(grid, f"vortex method ({nc} x {ns})"))


DEFAULT_SOURCE = "our lattice, {} x {} (default)".format(*example.GRID)
_REF = example.GRID
register(_lattice_source(example.GRID, default=True))
for _grid in example.GRIDS:
    if _grid != example.GRID:
        register(_lattice_source(_grid))
# The paper prints no vortex-method numbers, only Figs. 2-6: Table 1 is drawn against our lattice's
# reference, with the same model from our lattice's data beside it.
register(DataSource(
    name="printed Table 1", phrase="the printed Table 1", data=paper.table1,
    reference=lambda: _lattice_reference(_REF, f"our vortex method, {_REF[0]} x {_REF[1]}",
                                         with_data=True)))


def _swept_data() -> AeroData:
    """Notebook 12's wing by the time route, with as many Markov parameters as its lattice supports (<= 10 %)."""
    result = swept.time_route()
    return result.truncated(result.supported(0.1))


def _swept_reference() -> Reference:
    """The DLM of the same wing on its finest shipped grid: another method, so the curves show the whole gap."""
    table = swept.dlm_table()
    nc, ns = swept.GRID
    return Reference(f"DLM, {nc} x {ns}", table.k, table.A)


_nc, _ns = swept.TIME_ROUTE_GRID
register(DataSource(
    name=f"swept wing (notebook 12), lattice {_nc} x {_ns}",
    phrase=f"the swept, tapered wing of notebook 12 by our trapezoidal lattice on {_nc} x {_ns}",
    data=_swept_data, reference=_swept_reference))
