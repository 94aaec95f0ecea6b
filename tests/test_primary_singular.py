"""The primary branch of other models: its small-amplitude law and its singular points, against the engine.

Independent routes: the multiple-scale engine's uniform wrinkle and thresholds
(asymptotics.multiscale, asymptotics.thresholds: symbolic) against the
collocation solver generated from the model (verify.bvp); for the paper's
model, the solver-located singular points against the certified exact ones
(verify.references.singular: the Jacobi branch and its Floquet maps at 30 and
45 digits).
"""

from __future__ import annotations

import math

import pytest
import sympy as sp

from asymptotics import model as M
from asymptotics.multiscale import leading_order
from tests.tolerances import tol
from verify.bvp.primary import primary_state, singular_points

LAMBDA = 2 * math.pi


@pytest.mark.parametrize("name", ["fluid-hinged", "winkler-hinged"])
def test_small_amplitude_law_against_the_engine(name):
    """dP/d(Delta/L) at Delta -> 0 on a commensurate sheet: -4/(A^2 k_c^2) from the engine's uniform wrinkle.

    h = eps A cos(k_c s) with P = P_W - eps^2 gives Delta/L = <phi^2>/2 = eps^2 A^2 k_c^2/4.  The solver's slope at
    Delta/L = 1e-3 and 5e-4, extrapolated linearly to 0 (Richardson), against it.
    """
    model = M.BUILTIN[name]
    lo = leading_order(model)
    slope = float(-4 / (lo.wrinkle_amplitude**2 * lo.k_c**2))
    L = 11 * math.pi
    d1, d2 = 1e-3, 5e-4
    s1 = (primary_state(model, L, d1 * L).P - float(lo.P_W)) / d1
    s2 = (primary_state(model, L, d2 * L).P - float(lo.P_W)) / d2
    rtol, _ = tol("small-amplitude slope", "solver", "float64")
    assert 2 * s2 - s1 == pytest.approx(slope, rel=rtol)


@pytest.mark.slow
def test_solver_singular_points_against_the_exact_ones():
    """The generic route (continuation in the symmetric class) on the paper's model against the certified points."""
    from verify.references.singular import singular_points as exact

    r = 5.5
    got = singular_points(M.FLUID_HINGED, LAMBDA * r, 0.1 * LAMBDA * r)["points"]
    ref = exact(r, 0.1).points
    assert [p["parity"] for p in got] == [p.parity for p in ref]
    rtol, _ = tol("singular Delta", "solver", "float64")
    for p, q in zip(got, ref):
        assert p["Delta"] / LAMBDA == pytest.approx(float(q.Delta_over_lambda), rel=rtol)
        assert p["digits"] >= 8


def _threshold(model, parity, order=1):
    """(Delta/lambda, P) of the lowest threshold of that envelope parity, as functions of l = lambda/L."""
    from asymptotics.thresholds import l, thresholds

    for b in thresholds(model, order=order):
        if b["parity"] == parity:
            return sp.lambdify(l, b["Delta_over_lambda"]), sp.lambdify(l, b["P"])
    raise AssertionError(f"no {parity} threshold for {model.name}")


@pytest.mark.slow
def test_winkler_thresholds_against_the_solver_with_their_rate():
    """The Winkler sheet's envelope thresholds, leading and next order, against its solver-located singular points.

    The thresholds are series in l = lambda/L whose terms fall by l^2 (eps^2 ~ l^2), so the relative error of the
    leading order must fall like l^2 and that of the next order (the engine's eps^6 functional for this model,
    asymptotics.multiscale.next_order) like l^4: the exponents measured between L/lambda = 5.5 and 10.5.
    """
    model = M.BUILTIN["winkler-hinged"]
    errors = {}
    for r in (5.5, 10.5):
        pts = singular_points(model, LAMBDA * r, 0.1 * LAMBDA * r)["points"]
        for parity in ("odd", "even"):
            first = next(p for p in pts if p["parity"] == parity)
            for order in (1, 2):
                D_th, _ = _threshold(model, parity, order)
                errors[(parity, order, r)] = abs(first["Delta"] / LAMBDA / D_th(1 / r) - 1)
    for order, row in ((1, "float64"), (2, "next order")):
        lo, hi = tol("threshold rate", "solver", row)
        for parity in ("odd", "even"):
            rate = math.log(errors[(parity, order, 5.5)] / errors[(parity, order, 10.5)]) / math.log(10.5 / 5.5)
            assert lo <= rate <= hi, (parity, order, rate, errors)
    for parity in ("odd", "even"):  # and the next order is the better one at both lengths
        assert all(errors[(parity, 2, r)] < errors[(parity, 1, r)] / 10 for r in (5.5, 10.5)), errors
