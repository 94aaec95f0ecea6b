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
from tests.tolerances import tol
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


@pytest.mark.parametrize("ends", [("hinged", "free"), ("free", "hinged"), ("clamped", "free"), ("free", "free")])
def test_a_free_end_buckles_first_at_its_edge(ends):
    """A free end on a Winkler foundation has an edge mode below the bulk load 2, at P = 1 on a long sheet.

    Expected value, derived here: on a semi-infinite sheet the flat state's perturbation u = dh obeys
    u'''' + P u'' + u = 0; for P < 2 its decaying roots r1, r2 = -a +- i b satisfy |r|^2 = 1, and the free
    end's conditions u'' = 0, u''' + P u' = 0 on c1 e^(r1 s) + c2 e^(r2 s) have the determinant
    r1 r2 (r2 - r1)(r1 r2 - P), zero iff P = r1 r2 = |r1|^2 = 1.  A finite sheet's edge load differs by the
    overlap of the edge mode (decay rate a = 1/2) with the other end: e^(-L) for one free end, and a pair
    split by e^(-L/2) for two.  (The scan used to start at the bulk minimum 2 and missed these loads.)
    """
    import math

    sheet = M.BUILTIN["winkler-hinged"].with_ends(*ends, name="w-" + "-".join(ends))
    L = 3.5 * 2 * math.pi
    loads = onset_loads(sheet, L_over_lambda="3.5", count=3)
    edge = [float(o.P) for o in loads if float(o.P) < 1.5]
    assert len(edge) == (2 if ends == ("free", "free") else 1), loads
    bound = 4 * math.exp(-L / 2) if ends == ("free", "free") else 4 * math.exp(-L)
    assert all(abs(P - 1) <= bound for P in edge), (edge, bound)
    assert all(o.digits >= 25 for o in loads)
    if ends == ("free", "free"):
        assert sorted(o.parity for o in loads if float(o.P) < 1.5) == ["even", "odd"]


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


@pytest.mark.slow
def test_transitions_of_another_hinged_model_are_certified():
    """The Winkler sheet (hinged, no exact family): its periodic branch's singular points certified at two
    precisions, the solver's location beside each, the exact onset loads, the index on each interval."""
    import json
    import subprocess
    import sys

    from verify.transitions import format_text

    out = subprocess.run([sys.executable, "-m", "verify", "transitions", "--model", "winkler-hinged",
                          "--L-over-lambda", "3.5", "--Delta-over-L-max", "0.05", "--json"],
                         capture_output=True, text=True, check=True)
    res = json.loads(out.stdout)
    assert res["route"] == "periodic" and res["model"]["name"] == "winkler-hinged"
    assert res["branch_class"] == "even"  # L = 7 pi: h ~ cos s about the centre
    # the Winkler sheet's flat-state loads with hinged ends are the fluid's (same linearisation): closed form
    with mpmath.workdps(40):
        L = 7 * mpmath.pi
        want = [(n * mpmath.pi / L) ** 2 + (L / (n * mpmath.pi)) ** 2 for n in (7, 8, 6)]
        for o, w in zip(res["onset"], want):
            assert _close(o["P"], w)
    assert res["singular_points"], "no singular point up to Delta/L = 0.05"
    rtol, _ = tol("singular Delta", "solver", "float64")
    for p in res["singular_points"]:
        assert p["digits"] >= 25 and p["bvp_rel_diff"] <= rtol
    # the index grows by one at each branch point, from the stable flat-born branch
    assert [iv["index"] for iv in res["primary_index"]][:2] == [0, 1]
    assert "certified at two precisions" in " ".join(format_text(res).split())
    # the scan's count against the solver's, found independently
    assert res["count_check"]["agree"] and res["count_check"]["by_parity"]["odd"]["certified"] >= 1
    # the envelope's thresholds at both orders; the next order is the closer to the first (odd) point
    lop = {t["order"]: t for t in res["thresholds"] if t["parity"] == "odd" and "solver_rel_diff" in t
           and t["name"].startswith("lopsided")}
    assert set(lop) == {1, 2} and abs(lop[2]["solver_rel_diff"]) < abs(lop[1]["solver_rel_diff"]) / 10


@pytest.mark.slow
def test_transitions_of_a_clamped_model_are_certified():
    """Clamped ends: the symmetric branch by shooting to the centre, each point beside the solver's."""
    from verify.transitions import transitions

    res = transitions(5.5, 0.02, sheet=M.BUILTIN["winkler-clamped"])
    assert res["route"] == "clamped"
    rtol, _ = tol("singular Delta", "solver", "float64")
    assert res["singular_points"] and all(p["parity"] == "odd" for p in res["singular_points"])
    for p in res["singular_points"]:
        assert p["digits"] >= 25 and p["bvp_rel_diff"] <= rtol


@pytest.mark.slow
def test_clamped_route_on_a_long_sheet():
    """L/lambda = 10.5, where the shot over L/2 grows like exp(L/4): the scan starts each step from the solver's
    state and ends where the solver's branch does.  Every point certified to 20 digits or more at two mpmath
    precisions (raised where the shot's conditioning needs it); the first against the solver's own (float64
    continuation on two grids, an independent discretisation).  Past the first, the solver's two grids do not
    agree on this sheet (0-1 digits: the fold localises at the clamped ends), so they are no reference there."""
    import math

    from verify.bvp.primary import singular_points
    from verify.references import singular_model as SM

    sheet = M.BUILTIN["winkler-clamped"]
    reach = []
    pts = SM.clamped_singular_points(sheet, "10.5", 0.1, reach=reach)
    top, why = reach[0]
    assert 0.5 < top <= 1.05 and (why == "" or "under-resolved" in why or "self-contact" in why)
    assert len(pts) >= 2 and all(p.digits >= 20 for p in pts), pts
    solver = singular_points(sheet, 10.5 * 2 * math.pi, 0.1 * 2 * math.pi)["points"]
    first, mine = solver[0], pts[0]
    assert first["parity"] == mine.parity and first["digits"] >= 6, first  # resolved on both grids
    rel = abs(first["Delta"] / (2 * math.pi) / float(mine.Delta_over_lambda) - 1)
    assert rel <= 10.0 ** -(min(first["digits"], 8) - 1), (mine, first, rel)


def test_transitions_without_a_certified_route_are_the_solvers():
    """Free ends have no certified route: the solver's points, labelled, and the reasons."""
    from verify.transitions import format_text, transitions

    free = M.BUILTIN["winkler-hinged"].with_ends("free", "free", name="winkler-free")
    res = transitions(3.5, 0.02, sheet=free)
    assert res["route"] == "solver" and "free/free" in res["why_not_certified"]
    # the primary branch is born from a free end's edge mode (P ~ 1, the lowest onset load), and the index
    # (the second variation with the left end's dh as an unknown) is computed on every interval
    assert float(res["onset"][0]["P"]) < 1.5
    assert all(iv["index"] is not None for iv in res["primary_index"])
    assert all(p["kind"] in ("branch", "fold") for p in res["singular_points"])
    assert "not certified" in " ".join(format_text(res).split())
