"""Singular points of a hinged model's periodic branch at mpmath precision (verify.references.singular_model).

Independent routes: for the paper's model, the certified points of
verify.references.singular (the exact Jacobi branch and its own Taylor
integrator in sn, cn, dn); for the Winkler sheet, which has no exact family,
the collocation solver's singular points (verify.bvp.primary, float64).
"""

from __future__ import annotations

import mpmath
import pytest

from asymptotics import model as M
from tests.tolerances import tol
from verify.references import singular_model as SM

# dps 20 certified against 30: the fast setting of the tests (the command uses 30 against 45)
FAST = dict(dps=20, extra=10, dps_scan=15, scan=16)


@pytest.mark.slow
def test_paper_model_against_the_exact_jacobi_route():
    from verify.references.singular import singular_points as exact

    got = SM.singular_points(M.FLUID_HINGED, "5.5", 0.04, **FAST)
    ref = exact(5.5, 0.04).points
    assert [p.parity for p in got] == [p.parity for p in ref] == ["odd", "even"]
    rtol, _ = tol("singular points", "mpmath20", "mpmath")
    with mpmath.workdps(40):
        for p, q in zip(got, ref):
            assert p.digits >= 18
            assert abs(mpmath.mpf(p.Delta_over_lambda) / mpmath.mpf(q.Delta_over_lambda) - 1) <= rtol
            assert abs(mpmath.mpf(p.P) / mpmath.mpf(q.P) - 1) <= rtol


@pytest.mark.slow
def test_winkler_sheet_against_the_solver():
    import math

    from verify.bvp.primary import singular_points as solver_points

    got = SM.singular_points(M.BUILTIN["winkler-hinged"], "5.5", 0.04, **FAST)
    lam = 2 * math.pi
    ref = solver_points(M.BUILTIN["winkler-hinged"], 5.5 * lam, 0.04 * 5.5 * lam)["points"]
    assert [p.parity for p in got] == [p["parity"] for p in ref] == ["odd"]
    rtol, _ = tol("singular Delta", "solver", "float64")
    for p, q in zip(got, ref):
        assert p.digits >= 18
        assert float(p.Delta_over_lambda) == pytest.approx(q["Delta"] / lam, rel=rtol)
        assert float(p.P) == pytest.approx(q["P"], rel=rtol)


def test_refusals_name_the_reason():
    with pytest.raises(ValueError, match="hinged ends"):
        SM.branch(M.BUILTIN["winkler-clamped"], "5.5")
    with pytest.raises(ValueError, match="clamped ends"):
        SM.clamped_branch(M.BUILTIN["winkler-hinged"], "5.5")
    E = M.ENERGY_SYMBOLS
    import sympy as sp

    odd_in_h = M.SheetModel("tilted", E["dphi"] ** 2 / 2 + E["h"] ** 2 / 2 + E["h"] ** 3 / 3, M.End("hinged"),
                            M.End("hinged"))
    with pytest.raises(ValueError, match="even in h"):
        SM.branch(odd_in_h, "5.5", n=11)
    expo = M.SheetModel("soft", E["dphi"] ** 2 / 2 + (1 - sp.exp(-E["h"] ** 2)) / 2, M.End("hinged"), M.End("hinged"))
    with pytest.raises(ValueError, match="not a polynomial"):
        SM.branch(expo, "5.5", n=11)
