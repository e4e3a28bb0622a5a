"""Speed figures of the lattice pipeline and the explorer, printed (not timed tests).

    python benchmarks/pipeline.py

Targets (the 2-core machine): the paper modes' full pipeline (influence matrices, three time
responses, Markov estimate, steady, a 60-frequency harmonic sweep) <= 1 s at the default grid and
<= 15 s at a fine grid (>= 3000 elements on the full span), memory <= 2 GB; one explorer update
<= 100 ms; the continuous-time harmonic sweep (the default) within 2x of the discrete-time one.
The cache is switched off so every figure is a cold computation.
"""

from __future__ import annotations

import os
import resource
import time

os.environ["AEROWORKBOOK_CACHE"] = "off"

import numpy as np  # noqa: E402

import aeroworkbook as aw  # noqa: E402
from aeroworkbook import vlm  # noqa: E402


def pipeline(nc, ns):
    wing = vlm.RectangularWing(2.0, 6.0, nc, ns)
    modes = aw.modes.paper_modes()
    k = np.logspace(-2, 1, 60)
    t0 = time.perf_counter()
    data = vlm.aero_data(wing, modes, n_markov=4, cache=False)       # march, fits, steady
    t1 = time.perf_counter()
    vlm.harmonic(wing, modes, k, cache=False)
    t2 = time.perf_counter()
    vlm.harmonic(wing, modes, k, cache=False, method="discrete")
    t3 = time.perf_counter()
    return wing, data, t1 - t0, t2 - t1, t3 - t2


def main():
    print(f"{'grid (semispan)':18s}{'full-span elements':>20s}{'aero_data':>12s}{'harmonic x60':>14s}"
          f"{'(discrete)':>12s}{'ratio':>7s}{'total':>10s}")
    for nc, ns in [(20, 30), (20, 80), (30, 60)]:
        wing, _, ta, th, td = pipeline(nc, ns)
        print(f"{f'{nc} x {ns}':18s}{2 * wing.n:>20d}{ta:>11.2f}s{th:>13.2f}s{td:>11.2f}s{th / td:>7.2f}"
              f"{ta + th:>9.2f}s")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    print(f"peak resident memory: {peak:.0f} MB")

    from aeroworkbook import widgets

    widgets.explorer_state("our lattice, 20 x 30 (default)", 1)       # fill the in-memory caches
    times = []
    for p in (0, 1, 2, 3, 2, 1):
        for static in (False, True):
            t0 = time.perf_counter()
            widgets.explorer_state("our lattice, 20 x 30 (default)", p, static, (0, 1))
            times.append(time.perf_counter() - t0)
    print(f"explorer update (explorer_state): median {1000 * np.median(times):.1f} ms, "
          f"max {1000 * max(times):.1f} ms over {len(times)} updates")
    import matplotlib

    matplotlib.use("Agg")
    t0 = time.perf_counter()
    fig = widgets.draw_state(widgets.explorer_state("printed Table 1", 2, True))
    print(f"explorer redraw (matplotlib): {1000 * (time.perf_counter() - t0):.0f} ms")
    del fig


if __name__ == "__main__":
    main()
