"""Flat-state buckling loads of every model against closed forms.

Closed forms (independent of the toolkit's linearisation): for a foundation
e = dphi^2/2 + h^2 c(phi)/2 with c(0) = 1 and hinged ends, the modes
h = cos or sin(n pi s/L) give P_n = (n pi/L)^2 + (L/(n pi))^2; for the Euler
elastica of length 1, pinned: P = (n pi)^2; clamped-clamped: 4 pi^2 (even)
and 4 x_1^2 with tan x_1 = x_1 (odd); clamped-free: ((2 n - 1) pi/2)^2.
"""

from __future__ import annotations

import mpmath
import pytest

from asymptotics import model as M
from verify.references.onset import onset_loads


def _close(got, want, digits=25):
    return abs(mpmath.mpf(got) - want) <= mpmath.mpf(10) ** (-digits) * abs(want)


@pytest.mark.parametrize("name", ["fluid-hinged", "winkler-hinged"])
@pytest.mark.parametrize("X", ["3.5", "5.25"])
def test_hinged_foundation_against_the_dispersion_relation(name, X):
    with mpmath.workdps(40):
        L = 2 * mpmath.pi * mpmath.mpf(X)
        closed = sorted(((n * mpmath.pi / L) ** 2 + (L / (n * mpmath.pi)) ** 2, n) for n in range(1, 60))[:3]
    got = onset_loads(M.BUILTIN[name], L_over_lambda=X, count=3)
    with mpmath.workdps(40):
        for g, (want, n) in zip(got, closed):
            assert _close(g.P, want), (g, want, n)
            # n odd: h = cos(n pi s/L), even about the centre
            assert g.parity == ("even" if n % 2 else "odd")
            assert g.digits >= 25


@pytest.mark.parametrize(("ends", "closed"), [
    (("hinged", "hinged"), lambda: [mpmath.pi**2, 4 * mpmath.pi**2]),
    (("clamped", "clamped"), lambda: [4 * mpmath.pi**2,
                                       4 * mpmath.findroot(lambda x: mpmath.tan(x) - x, 4.4934) ** 2]),
    (("clamped", "free"), lambda: [mpmath.pi**2 / 4, 9 * mpmath.pi**2 / 4]),
])
def test_euler_elastica_buckling_loads(ends, closed):
    got = onset_loads(M.BUILTIN["elastica"].with_ends(*ends), L=1, count=2)
    with mpmath.workdps(40):
        for g, want in zip(got, closed()):
            assert _close(g.P, want), (ends, g, want)


def test_length_needs_lambda_for_a_foundation():
    with pytest.raises(ValueError, match="no foundation"):
        onset_loads(M.BUILTIN["elastica"], L_over_lambda="1")
    with pytest.raises(ValueError, match="exactly one"):
        onset_loads(M.FLUID_HINGED)


def test_transitions_reports_onset_and_model():
    from verify.transitions import transitions

    res = transitions(3.5, 0.05, n_branches=0)
    assert res["model"]["name"] == "fluid-hinged"
    with mpmath.workdps(40):
        L = 7 * mpmath.pi
        # closed form (n pi/L)^2 + (L/(n pi))^2 for n = 7, 8, 6
        want = [(n * mpmath.pi / L) ** 2 + (L / (n * mpmath.pi)) ** 2 for n in (7, 8, 6)]
        for o, w in zip(res["onset"], want):
            assert _close(o["P"], w) and o["Delta_over_lambda"] == 0.0


def test_transitions_of_a_model_without_the_exact_route_says_so():
    """Another model gets the solver's singular points, labelled as such, and its exact onset loads."""
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "verify", "transitions", "--model", "winkler-hinged",
                          "--L-over-lambda", "3.5", "--Delta-over-L-max", "0.05", "--json"],
                         capture_output=True, text=True, check=True)
    res = json.loads(out.stdout)
    assert res["route"] == "solver" and "not certified" in res["legend"]["route"]
    assert res["model"]["name"] == "winkler-hinged" and res["branch_class"] == "even"  # L = 7 pi: h ~ cos s
    # the Winkler sheet's flat-state loads with hinged ends are the fluid's (same linearisation): closed form
    with mpmath.workdps(40):
        L = 7 * mpmath.pi
        want = [(n * mpmath.pi / L) ** 2 + (L / (n * mpmath.pi)) ** 2 for n in (7, 8, 6)]
        for o, w in zip(res["onset"], want):
            assert _close(o["P"], w)
    assert all(p["kind"] in ("branch", "fold") for p in res["singular_points"])
    text = subprocess.run([sys.executable, "-m", "verify", "transitions", "--model", "winkler-hinged",
                           "--L-over-lambda", "3.5", "--Delta-over-L-max", "0.05"],
                          capture_output=True, text=True, check=True).stdout
    assert "not certified" in text and "envelope thresholds" in text
