"""The full hinged problem (verify.bvp): collocation, continuation, stability.

References: the exact periodic branch of Sec. III (asymptotics.wrinkle, closed
forms in K, E) and the independent shooting of verify.references.stability
for the first singular point; scipy.integrate.solve_bvp for one solution.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from asymptotics.wrinkle import delta_over_L, periodic_state
from tests.tolerances import report_bad, tol
from verify.bvp import continuation as C
from verify.bvp.collocation import (
    grid,
    jacobian,
    newton,
    periodic_guess,
    residual,
    solve,
)
from verify.bvp.stability import eigenvalues, index

LAMBDA = 2 * math.pi


@pytest.mark.parametrize("Nw, npts", [(7, 100), (11, 140)])
def test_reproduces_periodic_branch(Nw, npts):
    L = Nw * math.pi
    # below the first (odd) singular point Delta ~ pi^2/L (= Delta_F/4)
    Ds = np.linspace(0.05, 0.9, 5) * math.pi**2 / L
    got_P, want_P, got_h, want_h, got_D = [], [], [], [], []
    for D in Ds:
        s = solve(L, D, N=npts, n=Nw)
        st = periodic_state(D, L, Nw)
        got_P.append(s.P)
        want_P.append(st.P)
        got_h.append(np.max(np.abs(s.h)))
        want_h.append(st.amplitude)
        got_D.append(s.g.w @ (1 - np.cos(s.phi)))
    rtol, atol = tol("P", "collocation")
    assert np.allclose(got_P, want_P, rtol=rtol, atol=atol), report_bad({"Delta": Ds}, got_P, want_P, rtol, atol)
    rtol, atol = tol("max|h|", "collocation")
    assert np.allclose(got_h, want_h, rtol=rtol, atol=atol), report_bad({"Delta": Ds}, got_h, want_h, rtol, atol)
    assert np.allclose(got_D, Ds, rtol=rtol, atol=atol), report_bad({"Delta": Ds}, got_D, Ds, rtol, atol)


def test_newton_converges_quadratically():
    L = 7 * math.pi
    g = grid(L, 100)
    D = 0.5 * math.pi**2 / L
    # start off the solution: the periodic state of a slightly different Delta
    x0 = periodic_guess(g, 1.3 * D, 7)
    r = newton(g, x0, D).residuals
    # quadratic: each residual at most ~ C r_prev^2 until the round-off floor (1e-11)
    big = [v for v in r if v > 1e-9]
    assert len(big) >= 3, r
    for a, b in zip(big, big[1:]):
        assert b <= 10 * a * a, r


def test_solve_bvp_cross_check():
    # an independent route: SciPy's solve_bvp on the same first-order system (unknown P)
    from scipy.integrate import solve_bvp

    L = 7 * math.pi
    D = 0.5 * math.pi**2 / L
    sol = solve(L, D, N=100, n=7)

    def f(s, y, p):
        phi, dphi, h, Q, cum = y
        return np.vstack([dphi, -(0.5 * h * h + p[0]) * np.sin(phi) - Q * np.cos(phi), np.sin(phi), h * np.cos(phi), 1 - np.cos(phi)])

    def bc(ya, yb, p):
        return np.array([ya[1], yb[1], ya[2], yb[2], ya[4], yb[4] - D])

    st = periodic_state(D, L, 7)
    s = np.linspace(-L / 2, L / 2, 400)
    from scipy.special import ellipj

    sn, cn, dn, _ = ellipj(st.q * s, st.k**2)
    phi = 2 * np.arcsin(st.k * sn)
    y0 = np.vstack([phi, np.gradient(phi, s), -(2 * st.k / st.q) * cn, np.zeros_like(s), np.zeros_like(s)])
    r = solve_bvp(f, bc, s, y0, p=[st.P], tol=1e-10, max_nodes=200000)
    assert r.success
    assert abs(r.p[0] - sol.P) < 1e-7  # solve_bvp at tol 1e-10 (collocation residual), 4th order


def test_index_zero_at_small_delta_and_one_past_first_point():
    L = 7 * math.pi
    for f, want in [(0.3, 0), (0.9, 0), (1.2, 1)]:
        s = solve(L, f * math.pi**2 / L, N=100, n=7)
        assert index(s) == want, (f, eigenvalues(s))
    # at fixed load the uniform wrinkle already has one more negative direction (dP/dDelta < 0)
    assert index(solve(L, 0.3 * math.pi**2 / L, N=100, n=7), fixed="load") == 1


def test_first_singular_point_matches_shooting():
    from verify.references.stability import null_mode

    L = 7 * math.pi
    start = solve(L, 0.3 * math.pi**2 / L, N=100, n=7)
    _, sings = C.continue_branch(start, 1.3 * math.pi**2 / L)
    assert len(sings) == 1
    sp = sings[0]
    ref = null_mode(7, "odd")
    want = float(delta_over_L(ref["k"])) * L
    rtol, atol = tol("Delta_singular", "collocation")
    assert abs(sp.Delta - want) <= atol + rtol * want, report_bad({"N": 7}, sp.Delta, want, rtol, atol)
    assert sp.parity == "odd" and sp.kind == "branch"


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"L": 0.0, "Delta": 0.1}, "L"),
        ({"L": -1.0, "Delta": 0.1}, "L"),
        ({"L": float("nan"), "Delta": 0.1}, "L"),
        ({"L": 10.0, "Delta": -0.1}, "Delta"),
        ({"L": 10.0, "Delta": 10.0}, "Delta"),
        ({"L": 10.0, "Delta": float("nan")}, "Delta"),
    ],
)
def test_bad_input(kwargs, name):
    with pytest.raises(ValueError, match=name) as exc:
        solve(**kwargs)
    msg = str(exc.value)
    assert name in msg and ("[" in msg or "(" in msg or "finite" in msg)


def test_transitions_command_json():
    """The command's JSON for a short sheet: keys, an odd point first, index 0 then 1."""
    import json
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "verify", "transitions", "--L-over-lambda", "2.5", "--json"],
                         capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    assert {"singular_points", "periodic_index", "branches"} <= set(data)
    sp = data["singular_points"]
    assert {"Delta_over_lambda", "P", "parity", "digits"} <= set(sp[0])
    assert sp[0]["parity"] == "odd"
    # independent location of the same point by shooting (L = 5 pi)
    from asymptotics.wrinkle import delta_over_L
    from verify.references.stability import null_mode

    nm = null_mode(5, "odd")
    want = float(delta_over_L(nm["k"])) * 5 / 2
    assert abs(sp[0]["Delta_over_lambda"] - want) < 1e-8 * want
    assert [iv["index"] for iv in data["periodic_index"]][:2] == [0, 1]
    for b in data["branches"]:
        assert {"from_point", "Delta_over_lambda", "energy_minus_periodic", "index", "s_of_max_deflection"} <= set(b) or "error" in b


# --------------------------------------------------------------------------- several elements, symmetry classes
# References: the exact periodic branch of Sec. III (asymptotics.wrinkle, any L: q = 2 n K/L), the
# independent shooting of verify.references.stability (commensurate L), central finite differences of
# the residual (for the analytic Jacobian), numpy's slogdet (for the sign of det from SuperLU).


@pytest.mark.parametrize("M, p", [(4, 30), (7, 24)])
def test_elements_reproduce_periodic_branch(M, p):
    L = 7 * math.pi
    g = grid(L, p, M)
    n = g.N + 1
    for D in np.array([0.2, 0.8]) * math.pi**2 / L:
        s = newton(g, periodic_guess(g, 1.05 * D, 7), D)
        st = periodic_state(D, L, 7)
        exact = periodic_guess(g, D, 7)  # the exact state sampled on the nodes
        _, atol = tol("P", "collocation")
        assert abs(s.P - st.P) <= atol, report_bad({"M": M, "Delta": D}, s.P, st.P, 0.0, atol)
        _, atol = tol("max|h|", "collocation")
        err_h = np.max(np.abs(s.h - exact[n: 2 * n]))
        assert err_h <= atol, report_bad({"M": M, "Delta": D}, err_h, 0.0, 0.0, atol)


def test_long_sheet_50_wavelengths_against_exact_branch():
    # L/lambda = 50 on 50 elements of one wavelength (degree 24), Delta below the odd point lambda^2/(4L)
    L = 100 * math.pi
    g = grid(L, 24, 50)
    n = g.N + 1
    for f in (0.3, 0.9):
        D = f * math.pi**2 / L
        s = newton(g, periodic_guess(g, 1.05 * D, 100), D)
        st = periodic_state(D, L, 100)
        exact = periodic_guess(g, D, 100)
        _, atol = tol("P", "collocation")
        assert abs(s.P - st.P) <= atol, report_bad({"Delta": D}, s.P, st.P, 0.0, atol)
        rtol, _ = tol("h/A", "collocation-long")
        rel_h = np.max(np.abs(s.h - exact[n: 2 * n])) / st.amplitude
        assert rel_h <= rtol, report_bad({"Delta": D}, rel_h, 0.0, 0.0, rtol)


@pytest.mark.parametrize("Lol", [3.3, 2.7])
def test_incommensurate_against_exact_branch_and_solve_bvp(Lol):
    from scipy.integrate import solve_bvp
    from scipy.special import ellipj

    L = Lol * LAMBDA
    st0 = periodic_state(1e-12, L)
    n = st0.n  # the P-minimising mode, q = n pi/L != 1
    D = 0.5 * math.pi**2 / L
    s = solve(L, D, N=140, n=n)
    st = periodic_state(D, L, n)
    _, atol = tol("P", "collocation")
    assert abs(s.P - st.P) <= atol, report_bad({"L/lambda": Lol}, s.P, st.P, 0.0, atol)

    # an independent route that knows nothing of Sec. III: SciPy's solve_bvp on the same system
    def f(x, y, p):
        phi, dphi, h, Q, _cum = y
        return np.vstack([dphi, -(0.5 * h * h + p[0]) * np.sin(phi) - Q * np.cos(phi), np.sin(phi), h * np.cos(phi), 1 - np.cos(phi)])

    def bc(ya, yb, p):
        return np.array([ya[1], yb[1], ya[2], yb[2], ya[4], yb[4] - D])

    x = np.linspace(-L / 2, L / 2, 400)
    sn, cn, _, _ = ellipj(st.q * x + st.shift, st.k**2)
    phi = 2 * np.arcsin(st.k * sn) * 1.01  # a perturbed start
    y0 = np.vstack([phi, np.gradient(phi, x), -(2 * st.k / st.q) * cn, np.zeros_like(x), np.zeros_like(x)])
    r = solve_bvp(f, bc, x, y0, p=[1.001 * st.P], tol=1e-10, max_nodes=200000)
    assert r.success
    assert abs(r.p[0] - s.P) < 1e-7  # solve_bvp at tol 1e-10 (collocation residual), 4th order


def test_jacobian_matches_finite_differences_on_elements():
    L = 5 * math.pi
    g = grid(L, 16, 4)
    D = 0.6 * math.pi**2 / L
    x = periodic_guess(g, D, 5)
    rng = np.random.default_rng(3)
    v = rng.standard_normal(len(x))
    J = jacobian(g, x)
    eps = 1e-6
    fd = (residual(g, x + eps * v, D) - residual(g, x - eps * v, D)) / (2 * eps)
    # central differences: O(eps^2 |F'''|) plus rounding eps_mach |F|/eps; F ~ (2p/ell)^2 ~ 1e2
    assert np.max(np.abs(J @ v - fd)) < 1e-6 * np.max(np.abs(fd))
    assert np.array_equal(jacobian(g, x, sparse=False), J.toarray())


def test_sparse_determinant_sign_matches_slogdet():
    from verify.bvp.collocation import Factor

    L = 7 * math.pi
    g = grid(L, 20, 8)
    for D in (0.1, 0.5, 1.5):
        A = jacobian(g, periodic_guess(g, D, 7))
        f = Factor(A)
        assert f.sparse
        assert f.detsign() == np.linalg.slogdet(A.toarray())[0]


@pytest.mark.parametrize("sym, Nw", [("even", 7), ("odd", 8)])
def test_symmetry_class_solution_solves_the_full_system(sym, Nw):
    # the class is exact: its lifted solution is a solution of the full discrete system
    L = Nw * math.pi
    g = grid(L, 30, 4)
    D = 0.7 * math.pi**2 / L
    full = newton(g, periodic_guess(g, 1.05 * D, Nw), D)
    cls = newton(g, periodic_guess(g, 1.05 * D, Nw), D, symmetry=sym)
    assert cls.residual_norm <= 5 * g.floor
    assert np.max(np.abs(cls.x - full.x)) <= 1e3 * g.floor
    par = 1 if sym == "even" else -1
    assert np.max(np.abs(cls.h - par * cls.h[::-1])) == 0.0  # exactly of its class


def test_symmetric_branch_passes_the_odd_point_and_stops_at_the_even_one():
    from verify.references.stability import null_mode

    L = 7 * math.pi
    g = grid(L, 30, 6)
    D0 = 0.05 * math.pi**2 / L
    start = newton(g, periodic_guess(g, D0, 7), D0, symmetry="even")
    pts, sings = C.continue_branch(start, 1.3 * LAMBDA**2 / L)
    assert [s.breaks_symmetry for s in sings] == [True, False]
    odd, even = sings
    want = {p: float(delta_over_L(null_mode(7, p)["k"])) * L for p in ("odd", "even")}
    rtol, _ = tol("Delta_singular", "collocation")
    assert abs(odd.Delta - want["odd"]) <= rtol * want["odd"], report_bad({"point": "odd"}, odd.Delta, want["odd"], rtol, 0)
    # a branch point of the class itself: the corrector is singular there too, located to ~1e-9
    rtol_b, _ = tol("Delta_singular", "collocation-class-branch")
    assert abs(even.Delta - want["even"]) <= rtol_b * want["even"], report_bad({"point": "even"}, even.Delta, want["even"], rtol_b, 0)
    assert odd.parity == "odd" and even.parity == "even"
    # the class's own determinant does not see the odd point: it flips once, at the even point
    signs = [p.detsign for p in pts]
    assert np.count_nonzero(np.diff(signs)) == 1


def test_newton_at_the_odd_point_bordered_and_in_class():
    from verify.bvp.collocation import Factor, Problem, newton_bordered
    from verify.references.stability import null_mode

    L = 7 * math.pi
    g = grid(L, 30, 4)
    Dstar = float(delta_over_L(null_mode(7, "odd")["k"])) * L  # the singular point, by shooting
    x0 = periodic_guess(g, 1.001 * Dstar, 7)
    Pex = periodic_state(Dstar, L, 7).P
    s = newton(g, x0, Dstar, symmetry="even")  # regular in the class
    assert abs(s.P - Pex) < 1e-10
    pr = Problem(g)
    # kernel vectors of the full Jacobian at the singular point, by inverse iteration
    lu = Factor(pr.matrix(periodic_guess(g, Dstar, 7)))
    rng = np.random.default_rng(0)
    v, u = rng.standard_normal(pr.size), rng.standard_normal(pr.size)
    for _ in range(3):
        v = lu.solve(v)
        v /= np.linalg.norm(v)
        u = lu.solve(u, trans=True)
        u /= np.linalg.norm(u)
    sb, xi = newton_bordered(g, x0, Dstar, u, v)
    assert abs(sb.P - Pex) < 1e-10 and abs(xi) < 1e-9
    assert sb.residual_norm <= 5 * g.floor


def test_large_confinement_to_0_3_or_self_contact():
    from verify.bvp import figures as F
    from verify.bvp.collocation import grid_for

    L = 3.5 * LAMBDA
    # the periodic branch at Delta/L = 0.3 (k ~ 0.54): solved, and equal to the exact state
    s = solve(L, 0.3 * L, N=160, n=7)
    st = periodic_state(0.3 * L, L, 7)
    assert abs(s.P - st.P) < 1e-9
    n, cls = F.periodic_mode(L)
    g = F._grid(L, cls, 48)
    even = next(p for p in F.periodic_singular_points(L, g=g) if not p["breaks_symmetry"])
    spo = F._singular_point_object(g, cls, n, even)
    kw = dict(ds=0.05, ds_max=0.6, max_steps=400, stop=F._contact_stop(), anti=False)
    branches = {}
    for sign in (1, -1):
        pts, _ = C.follow_crossing(g, spo, sign, 0.3 * L, **kw)
        smax, _ = F._s_of_max(pts[-1].solution())
        branches["centre" if abs(smax) < 0.25 * L else "edges"] = pts
    # the central fold touches itself (crosses) before Delta/L = 0.3: the branch stops there, and says so
    centre = branches["centre"]
    assert centre.stopped.startswith("self-contact"), centre.stopped
    c = F.refine_contact(centre)
    assert c["bracket_over_L"][1] - c["bracket_over_L"][0] < 1e-6
    assert 0.0 < c["Delta_over_L"] < 0.3
    # the edge folds of this short sheet reach Delta/L = 0.3 without touching ...
    edges = branches["edges"]
    assert edges.stopped.startswith("Delta left"), edges.stopped
    last = edges[-1].solution()
    assert last.Delta >= 0.3 * L and F.contact_gap(last) > 0 and F.resolution(last) < 1e-9
    # ... and that point is grid-independent: re-solved at fixed Delta on a grid of 4/3 the density
    g2 = grid_for(L, points_per_wavelength=64, symmetry=cls)
    from verify.bvp.collocation import interpolate

    x2 = np.concatenate([interpolate(g, f, g2.s) for f in (last.phi, last.h, last.Q)] + [[last.P]])
    fine = newton(g2, x2, last.Delta, symmetry=cls)
    assert abs(fine.P - last.P) < 1e-8


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"L": 10.0, "Delta": 1.0, "symmetry": "sideways"}, "symmetry"),
        ({"L": 10.0, "Delta": 1.0, "elements": 0}, "elements"),
        ({"L": 10.0, "Delta": 1.0, "elements": 3, "symmetry": "even"}, "elements"),
        ({"L": 10.0, "Delta": 1.0, "N": 3}, "N"),
    ],
)
def test_bad_input_elements_and_symmetry(kwargs, name):
    with pytest.raises(ValueError, match=name):
        solve(**kwargs)
