"""``asymptotics.thresholds``: the branches that bifurcate from the wrinkle, against the exact singular points.

The exact singular points of the periodic branch (verify.references.singular: the
linearised problem about the exact Jacobi wrinkle, Floquet powers, certified to
20+ digits) share nothing with the envelope theory but the model.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import sympy as sp

from asymptotics import fold
from asymptotics import model as M
from asymptotics.thresholds import l, thresholds


def test_leading_order_of_the_paper():
    t = thresholds()
    assert [b["parity"] for b in t] == ["odd", "even", "odd"]
    # the symmetric threshold is the fold branch's m = 0 end, a different derivation (Eq. (bcm) at m = 0)
    L = M.L
    DF = fold.derive().Delta_F
    assert sp.simplify(t[1]["Delta_over_lambda"] - (DF / (2 * sp.pi)).subs(L, 2 * sp.pi / l)) == 0


def test_winkler_thresholds_and_the_lopsided_ratio():
    t = thresholds(M.BUILTIN["winkler-hinged"])
    # the lopsided point at a quarter of the symmetric one holds for this foundation too
    assert sp.simplify(t[0]["Delta_over_lambda"] / t[1]["Delta_over_lambda"]) == sp.Rational(1, 4)


def test_clamped_ends_are_refused_with_a_reason():
    with pytest.raises(ValueError, match="dirichlet"):
        thresholds(M.BUILTIN["fluid-clamped"])
    with pytest.raises(ValueError, match="dirichlet"):
        thresholds(M.BUILTIN["winkler-clamped"], order=2)


def test_winkler_next_order_extends_the_leading_order():
    """The Winkler sheet's order-2 series (its own eps^6 functional) start with its order-1 series; their
    values against the certified singular points are tests/test_primary_singular.py's (error rate l^4)."""
    one, two = thresholds(M.BUILTIN["winkler-hinged"]), thresholds(M.BUILTIN["winkler-hinged"], order=2)
    assert [b["name"] for b in one] == [b["name"] for b in two]
    for a, b in zip(one, two):
        assert b["order"] == 2
        assert sp.expand(b["Delta_over_lambda"] - a["Delta_over_lambda"]).as_poly(l).monoms() == [(3,)]
        assert sp.expand(b["P"] - a["P"]).as_poly(l).monoms() == [(4,)]


@pytest.mark.slow
def test_next_order_thresholds_against_exact_singular_points():
    """Order 2 leaves a relative error falling like (lambda/L)^4 (order 1: (lambda/L)^2), for every mode."""
    from verify.references.singular import singular_points

    t1, t2 = thresholds(order=1), thresholds(order=2)
    errs = {}
    for X in (5.5, 10.5):
        pts = singular_points(X, 2.5 / X**2, dps=25).points
        assert [p.envelope for p in pts] == ["odd", "even", "odd"]
        lv = 1 / sp.Rational(str(X))
        for i, p in enumerate(pts):
            exact = float(p.Delta_over_lambda)
            e1 = float(t1[i]["Delta_over_lambda"].subs(l, lv)) / exact - 1
            e2 = float(t2[i]["Delta_over_lambda"].subs(l, lv)) / exact - 1
            ep = float(t2[i]["P"].subs(l, lv)) - float(p.P)
            errs[(X, i)] = (e1, e2, ep)
    rate4 = (10.5 / 5.5) ** 4
    for i in range(3):
        # order 1 leaves (lambda/L)^2, order 2 (lambda/L)^4 (relative): their ratio falls like (lambda/L)^2
        q55, q105 = (abs(errs[(X, i)][1] / errs[(X, i)][0]) for X in (5.5, 10.5))
        assert q105 < q55 / (0.8 * (10.5 / 5.5) ** 2), (i, q55, q105)
        r = errs[(5.5, i)][1] / errs[(10.5, i)][1]
        assert 0.8 * rate4 < r < 1.25 * rate4, (i, r, rate4)
        # P: the error falls like l^6 or faster
        assert abs(errs[(10.5, i)][2]) < abs(errs[(5.5, i)][2]) / (10.5 / 5.5) ** 5


def test_command_json():
    out = subprocess.run([sys.executable, "-m", "asymptotics.thresholds", "--json"], capture_output=True, text=True,
                         check=True)
    data = json.loads(out.stdout)
    assert data["model"] == "fluid-hinged"
    b = data["branches"]
    assert len(b) >= 3 and b[0]["parity"] == "odd"
    assert set(b[0]) == {"name", "n", "envelope", "parity", "Delta_over_lambda", "P", "order"}
    assert b[1]["Delta_over_lambda"] == "l"


def test_command_rejects_bad_model():
    out = subprocess.run([sys.executable, "-m", "asymptotics.thresholds", "--model", "fluid-clamped"],
                         capture_output=True, text=True)
    assert out.returncode == 2 and "dirichlet" in out.stderr
