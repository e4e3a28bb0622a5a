"""The lattice of Fig. A1: closed rectangular vortex rings on the wing and in the wake.

Every element is the same rectangle, dx by dy; the ring of element (ic, is) runs along its four
edges, so the potential jump over the element equals the ring's strength gamma.  A positive ring
has its leading-edge segment along +y: over its element the flow above is faster than below
(Delta phi = phi_upper - phi_lower = gamma > 0 gives lift).  Collocation points are the element
centres; pressures sit at the elements' leading edges (Eq. A2), or at `load_point` of their chord.

The kernels give the upward velocity w induced in the plane z = 0 (Biot-Savart); the boundary
condition (A4) sets it equal to the surface's own normal velocity dZ/dt + dZ/dx (Eq. 6).
Because all elements are alike and the wake rows continue the wing's rows, the influence of a
ring depends only on the chordwise offset d = ic - jc and the two spanwise indices: one table
K[d] serves the wing matrix and every wake row.
"""

from __future__ import annotations

import numpy as np

from ...core import validation as _v
from ...core.errors import ArgumentTypeError, ArgumentValueError

__all__ = ["Lattice", "RectangularWing", "Airfoil", "segment_w", "semi_infinite_w", "MAX_ELEMENTS_PER_SIDE"]

#: This module's source as it was executed (at import or reload): the disk cache's key digests the code
#: that runs, not the file on disk now, which may have been edited since (producers.cache).
SOURCE = __spec__.loader.get_source(__name__)

_4PI = 4.0 * np.pi


def segment_w(xp, yp, xa, ya, xb, yb):
    """Upward velocity at (xp, yp, 0) of a unit vortex segment from (xa, ya, 0) to (xb, yb, 0).

    Biot-Savart for a straight filament, w = (1/4 pi) r0.(r1/|r1| - r2/|r2|) / (r1 x r2)_z,
    all points in one plane.  Broadcasts over its arguments.  Never evaluated on the segment's
    own line (collocation points lie off every lattice line).
    """
    r1x, r1y = xp - xa, yp - ya
    r2x, r2y = xp - xb, yp - yb
    r0x, r0y = xb - xa, yb - ya
    n1 = np.hypot(r1x, r1y)
    n2 = np.hypot(r2x, r2y)
    cross = r1x * r2y - r1y * r2x
    dot = r0x * (r1x / n1 - r2x / n2) + r0y * (r1y / n1 - r2y / n2)
    return dot / (_4PI * cross)


def _corner(rx, ry):
    """(r, r / |r|) from a point to a corner of a ring: what `segment_w` computes for each end of a segment."""
    n = np.hypot(rx, ry)
    return (rx, ry), (rx / n, ry / n)


def _side_w(a, b, axis: int, length):
    """`segment_w` of a segment from corner a to corner b (from `_corner`) along x (axis 0) or y (axis 1),
    `length` its signed length along that axis."""
    (r1x, r1y), e1 = a
    (r2x, r2y), e2 = b
    cross = r1x * r2y - r1y * r2x
    return length * (e1[axis] - e2[axis]) / (_4PI * cross)


def semi_infinite_w(xp, yp, xa, ya):
    """Upward velocity at (xp, yp, 0) of a unit vortex from (xa, ya, 0) to x = +infinity along +x."""
    dx, dy = xp - xa, yp - ya
    return (1.0 + dx / np.hypot(dx, dy)) / (_4PI * dy)


class Lattice:
    """What every lattice shares: ns strips, a time step dx, a key; the influences `Operators` asks for.

    Immutable: every derived number (dx, dy, the stations, the cache key) is computed once from
    the arguments, so an attribute reassigned later would leave the lattice disagreeing with its
    repr; reassigning or deleting one raises AttributeError (build a new lattice instead)."""

    chord: float
    nc: int
    ns: int
    dx: float
    dy: float

    def _freeze(self, **values):
        """Set the attributes once (arrays read-only), then refuse any change."""
        for name, value in values.items():
            if isinstance(value, np.ndarray):
                value.setflags(write=False)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_frozen", True)

    def __setattr__(self, name, value):
        if getattr(self, "_frozen", False):
            raise AttributeError(f"a {type(self).__name__} is immutable: cannot set {name!r} "
                                 f"(build a new one, e.g. {type(self).__name__}({self._args()}) with {name} changed)")
        object.__setattr__(self, name, value)

    def __delattr__(self, name):
        raise AttributeError(f"a {type(self).__name__} is immutable: cannot delete {name!r}")

    def __eq__(self, other):
        return type(other) is type(self) and other.key == self.key

    def __hash__(self):
        return hash(self.key)

    def modes_fingerprint(self, modes) -> str:
        """`aeroworkbook.modes.fingerprint` of the modes where this lattice samples them: the
        collocation and pressure points.  Equal fingerprints give this lattice the same numbers."""
        from ...geometry.modes import fingerprint

        return fingerprint(modes, [self.collocation(), self.pressure_points()])

    def __repr__(self):
        return f"{type(self).__name__}({self._args()})"



class _TableLattice(Lattice):
    """nc chordwise rows of ns identical elements, dx = chord / nc: the influences from the tables K[d]
    and S[d] of `ring_table` and `strip_table` (a ring's influence depends only on the row offset d)."""

    @property
    def n(self) -> int:
        """Number of wing elements (and unknowns) N = nc ns."""
        return self.nc * self.ns

    @property
    def x_edges(self) -> np.ndarray:
        return -self.chord / 2 + self.dx * np.arange(self.nc + 1)

    @property
    def x_le(self) -> float:
        return -self.chord / 2

    @property
    def x_te(self) -> float:
        return self.chord / 2

    def grid(self, x_rel: float):
        """(X, Y), each (nc, ns): points at fraction x_rel of each element's chord, spanwise centres."""
        x = self.x_edges[:-1] + x_rel * self.dx
        return np.meshgrid(x, self.y_centres, indexing="ij")

    def collocation(self):
        """Element centres (X, Y), each (nc, ns): where the boundary condition (A4) holds."""
        return self.grid(0.5)

    #: Where an element's load acts, as a fraction of its chord: 0 is the leading edge, where Eq. (A2)
    #: places the pressure (the default); 0.25 is the quarter-element point of the classic VLM and DLM.
    load_point: float = 0.0

    def pressure_points(self):
        """(X, Y), each (nc, ns): where the elements' loads act, Eq. (A2); the leading edges by default."""
        return self.grid(self.load_point)

    # The influences `Operators` asks every lattice for (`TrapezoidalLattice` computes them ring by ring).
    def pressure_lengths(self) -> np.ndarray:
        """(nc, ns): the streamwise length over which each pressure point's Delta C_p acts (dx here)."""
        return np.full((self.nc, self.ns), self.dx)

    def wing_matrix(self) -> np.ndarray:
        """A_wing (N, N) of Eq. (A4): w at collocation ic * ns + is of the unit ring jc * ns + js."""
        nc, ns = self.nc, self.ns
        K = self.ring_table(np.arange(-(nc - 1), nc))
        ic = np.arange(nc)
        return K[ic[:, None] - ic[None, :] + nc - 1].transpose(0, 2, 1, 3).reshape(nc * ns, nc * ns)

    @property
    def element_shape(self) -> tuple:
        """How arrays over the elements are laid out: (nc, ns) here."""
        return (self.nc, self.ns)

    def trailing_edge(self) -> np.ndarray:
        """(ns,) the indices of the trailing-edge elements (the last chordwise row)."""
        return (self.nc - 1) * self.ns + np.arange(self.ns)

    def steady_delta_cp(self, gamma) -> np.ndarray:
        """Delta C_p (m, nc, ns) at the pressure points of steady ring strengths gamma (m, N), Eq. (A2)."""
        gamma = gamma.reshape(-1, self.nc, self.ns)
        prev = np.concatenate([np.zeros((gamma.shape[0], 1, self.ns)), gamma[:, :-1]], axis=1)
        return 2.0 * (gamma - prev) / self.dx

    def pressure_projections(self, Zp) -> tuple:
        """(P1, P0), each (m, N): f(l - 1/2) = P1 gamma(l) + P0 gamma(l - 1), Eqs. (A2) and (4), Zp (m, N)
        the modes at the pressure points.  Delta C_p dx dy = 2 (gamma_ic(l) - gamma_(ic-1)(l - 1)) dy."""
        m = Zp.shape[0]
        Zp = Zp.reshape(m, self.nc, self.ns)
        weight = 2.0 * self.span_weight
        P0 = np.zeros_like(Zp)
        P0[:, :-1, :] = -weight * Zp[:, 1:, :]                          # ring ic at l-1 enters element ic+1
        return weight * Zp.reshape(m, -1), P0.reshape(m, -1)

    def wake_projections(self, Y, rows: int) -> np.ndarray:
        """C_r = Y^T W_r for the wake rows r = 1 .. rows, (rows, p, ns), Y (N, p)."""
        nc, ns = self.nc, self.ns
        d_min = -(nc + rows - 1)
        K = self.ring_table(np.arange(d_min, 0))
        Yb = Y.reshape(nc, ns, -1)
        C = np.zeros((rows, Yb.shape[2], ns))
        for c in range(nc):
            # Wake row r meets element row c at offset c - nc - r + 1: a contiguous run of K.
            start = c - nc - d_min                                       # r = 1
            K_c = K[start - rows + 1:start + 1][::-1]                   # (rows, ns, ns), r ascending
            C += np.einsum("ip,rij->rpj", Yb[c], K_c, optimize=True)
        return C

    def wake_row(self, r: int) -> np.ndarray:
        """W_r (N, ns): the downwash on the wing of wake row r (1-based) per unit trailing-edge strength."""
        nc, ns = self.nc, self.ns
        return self.ring_table(np.arange(nc) - nc - r + 1).reshape(nc * ns, ns)

    def wake_strips(self, first_row: int) -> np.ndarray:
        """(N, ns): w at the collocation points of unit semi-infinite wake strips whose first ring is wake
        row first_row + 1 (first_row = 0: horseshoe legs from the trailing edge, Eq. A6)."""
        nc, ns = self.nc, self.ns
        return self.strip_table(np.arange(nc) - nc - first_row).reshape(nc * ns, ns)


class RectangularWing(_TableLattice):
    """A rectangular lifting surface: chord (x in [-chord/2, chord/2]), semispan (y in [0, semispan]).

    nc x ns elements on the semispan. wall=True makes y = 0 a reflection plane (the wind-tunnel
    wall of the paper's example): the aerodynamic planform is y in [-semispan, semispan] with a
    symmetric load, aspect ratio (2 semispan)^2 / (2 semispan chord). wall=False leaves the panel
    alone, a wing of span `semispan` with two free tips.
    """

    def __init__(self, chord: float = 2.0, semispan: float = 6.0, nc: int = 10, ns: int = 10, wall: bool = True,
                 load_point: float = 0.0):
        load_point = _fraction("load_point", load_point)
        chord, semispan = _positive("chord", chord), _positive("semispan", semispan)
        nc, ns = _count("nc", nc), _count("ns", ns)
        dy = semispan / ns
        y_edges = dy * np.arange(ns + 1)
        self._freeze(load_point=load_point, chord=chord, semispan=semispan, nc=nc, ns=ns, wall=_v.flag("wall", wall),
                     dx=chord / nc, dy=dy, y_edges=y_edges, y_centres=0.5 * (y_edges[:-1] + y_edges[1:]))

    def _args(self):
        extra = f", load_point={self.load_point:g}" if self.load_point else ""
        return f"chord={self.chord:g}, semispan={self.semispan:g}, nc={self.nc}, ns={self.ns}, wall={self.wall}{extra}"

    @property
    def key(self) -> tuple:
        base = ("RectangularWing", self.chord, self.semispan, self.nc, self.ns, self.wall)
        return base + (("load_point", self.load_point),) if self.load_point else base

    @property
    def span_weight(self) -> float:
        """Width of one element in the force integrals (Eq. 4 over the wing, y >= 0)."""
        return self.dy

    def _ring_spans(self):
        """(y1, y2) of the rings' left and right sides, shape (1, 1, ns): the wing's own rings and,
        with the wall, their mirror images.  A mirror image keeps the strength and the orientation
        (leading edge along +y), so the load is symmetric about y = 0."""
        spans = [(self.y_edges[:-1], self.y_edges[1:])]
        if self.wall:
            spans.append((-self.y_edges[1:], -self.y_edges[:-1]))
        return [(y1[None, None, :], y2[None, None, :]) for y1, y2 in spans]

    def ring_table(self, offsets) -> np.ndarray:
        """K[d, is, js]: w at collocation (ic, is) of a unit ring at (ic - d, js), with its image.

        The Biot-Savart law of the rings is the discrete form of the kernel of Eq. (5)."""
        offsets = np.asarray(offsets, dtype=float)
        xp = (offsets[:, None, None] + 0.5) * self.dx          # collocation relative to the ring's LE
        yp = self.y_centres[None, :, None]
        out = np.zeros((offsets.size, self.ns, self.ns))
        x1, x2 = 0.0, self.dx
        for y1, y2 in self._ring_spans():
            # Leading edge along +y, side at y2 along +x, trailing edge along -y, side at y1 along -x:
            # `segment_w` of each, with the unit vectors to each corner computed once for the two segments
            # that meet there, and without the product by the zero component of each segment (the same
            # numbers, bit for bit, in half the time).
            rx, ry = (xp - x1, xp - x2), (yp - y1, yp - y2)
            corners = [_corner(rx[a], ry[b]) for a, b in ((0, 0), (0, 1), (1, 1), (1, 0))]
            out += (_side_w(corners[0], corners[1], 1, y2 - y1) + _side_w(corners[1], corners[2], 0, x2 - x1)
                    + _side_w(corners[2], corners[3], 1, y1 - y2) + _side_w(corners[3], corners[0], 0, x1 - x2))
        return out

    def strip_table(self, offsets) -> np.ndarray:
        """S[d, is, js]: w at collocation (ic, is) of a unit semi-infinite wake strip in column js
        whose first ring starts at row ic - d: its leading segment along +y and two trailing legs."""
        offsets = np.asarray(offsets, dtype=float)
        xp = (offsets[:, None, None] + 0.5) * self.dx
        yp = self.y_centres[None, :, None]
        out = np.zeros((offsets.size, self.ns, self.ns))
        for y1, y2 in self._ring_spans():
            out += (segment_w(xp, yp, 0.0, y1, 0.0, y2) + semi_infinite_w(xp, yp, 0.0, y2)
                    - semi_infinite_w(xp, yp, 0.0, y1))
        return out


class Airfoil(_TableLattice):
    """The same scheme in 2-D (infinite span): nc elements on the chord, rings become vortex pairs.

    Forces are per unit span (span_weight = 1).  Modes are evaluated at y = 0.
    """

    def __init__(self, nc: int = 40, chord: float = 2.0):
        chord, nc = _positive("chord", chord), _count("nc", nc)
        self._freeze(chord=chord, nc=nc, ns=1, dx=chord / nc, dy=1.0, y_centres=np.zeros(1), wall=False)

    def _args(self):
        return f"nc={self.nc}, chord={self.chord:g}"

    @property
    def key(self) -> tuple:
        return ("Airfoil", self.chord, self.nc)

    @property
    def span_weight(self) -> float:
        return 1.0

    def ring_table(self, offsets) -> np.ndarray:
        """K[d, 0, 0]: w at collocation ic of a unit 2-D ring (+1 at its LE, -1 at its TE) at ic - d."""
        xp = (np.asarray(offsets, dtype=float) + 0.5) * self.dx
        w = -1.0 / (2 * np.pi * xp) + 1.0 / (2 * np.pi * (xp - self.dx))
        return w[:, None, None]

    def strip_table(self, offsets) -> np.ndarray:
        """S[d, 0, 0]: a semi-infinite 2-D wake strip is its leading vortex alone."""
        xp = (np.asarray(offsets, dtype=float) + 0.5) * self.dx
        return (-1.0 / (2 * np.pi * xp))[:, None, None]


#: More elements than this on one side of a lattice is beyond any memory (the wing matrix is N^2).
MAX_ELEMENTS_PER_SIDE = 100_000


def _positive(name, value) -> float:
    return _v.positive(name, value)


def _fraction(name, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ArgumentValueError(f"{name} must be a number between 0 and 1; got {value!r}") from None
    if not (np.isfinite(v) and 0.0 <= v < 1.0):
        raise ArgumentValueError(f"{name} must be a fraction of the element chord, 0 <= {name} < 1; got {value!r}")
    return v


def _count(name, value) -> int:
    return _v.integer(name, value, minimum=1, maximum=MAX_ELEMENTS_PER_SIDE)


def check_lattice(lattice):
    """lattice must be a RectangularWing, an Airfoil or a TrapezoidalLattice (ArgumentTypeError otherwise)."""
    if not isinstance(lattice, Lattice):
        raise ArgumentTypeError("lattice must be an aeroworkbook.vlm.RectangularWing, Airfoil or TrapezoidalLattice; "
                                f"got {_v.show(lattice)}")
    return lattice
