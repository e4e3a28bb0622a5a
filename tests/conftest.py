import numpy as np
import pytest

import aeroworkbook as aw


@pytest.fixture(scope="session")
def table1():
    return aw.paper.table1()


@pytest.fixture(autouse=True)
def fresh_conditioning_reports():
    """Each test starts with no data set reported, so a test that means the warning can expect it."""
    aw.realization.forget_reports()
    yield


def quiet_build(data, p, static=False, **kw):
    """build_model after the conditioning of the data has been reported (as a notebook displays it):
    for tests about something else than the ill-conditioning of the printed Table 1."""
    aw.realization.conditioning(data, p, static)
    return aw.build_model(data, p, static, **kw)


def random_stable_system(rng, n, m):
    """A random stable real triplet of order n with m inputs and outputs (distinct poles)."""
    re = -rng.uniform(0.2, 3.0, n)
    F = np.diag(re)
    # a couple of complex pairs
    for i in range(0, n - 1, 3):
        w = rng.uniform(0.2, 1.0)
        F[i, i + 1], F[i + 1, i] = w, -w
        F[i + 1, i + 1] = F[i, i]
    T = rng.normal(size=(n, n)) + 3 * np.eye(n)
    F = np.linalg.solve(T, F @ T)
    return F, rng.normal(size=(n, m)), rng.normal(size=(m, n))
