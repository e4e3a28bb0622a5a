"""The discrete-time vortex lattice method of the paper's Appendix, Eqs. (A1)-(A7).

    wing = RectangularWing(chord=2.0, semispan=6.0, nc=20, ns=30, wall=True)
    t, phi = time_response(wing, modes, steps=40)      # Phi°_ij at t = (l - 1/2) dt, Eqs. (7), (10)
    data = aero_data(wing, modes, n_markov=4)          # AeroData: A2, A1, A0, Markov, -int Phi
    res = lattice_result(wing, modes, n_markov=4)      # LatticeResult: res.data, res.t, res.phi, errors, lattice
    Q_st = steady(wing, modes)                         # A0 + int Phi dt, Eqs. (A6)-(A7)
    A = harmonic(wing, modes, k)                       # (len(k), m, m), the "vortex method"
"""

from .harmonic import harmonic
from .lattice import Airfoil, RectangularWing
from .march import indicial_response, motion_response, ring_history, time_response
from .markov import LatticeResult, aero_data, derivatives_at_zero, lattice_result, richardson
from .solver import Operators
from .steady import steady, steady_pressure

__all__ = ["Airfoil", "RectangularWing", "Operators", "LatticeResult", "aero_data", "derivatives_at_zero", "harmonic",
           "lattice_result",
           "indicial_response", "motion_response", "richardson", "ring_history", "steady", "steady_pressure",
           "time_response"]
