"""The figure data of the full problem (verify.bvp.figures) and the claims built on it (sec_bvp_figures).

Independent references: the shooting of the linearised hinged problem
(verify.references.stability.null_mode) for the singular points of
commensurate sheets; mpmath's K and E for the multiple-scale fold curve
(Eqs. pressure-fold, Deltafold) at the BVP's Delta; the identity P = dE/dDelta
along every branch (E and P are computed independently: quadrature of the
energy, and the multiplier); the full-space continuation (a different
route through the solver: arclength steps and determinant signs of the full
Jacobian, no symmetry class, no exact state) for an incommensurate sheet.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from asymptotics.wrinkle import delta_over_L
from tests.tolerances import report_bad, tol
from verify.bvp import figures as F

LAMBDA = 2 * math.pi


@pytest.fixture(scope="module")
def fig4():
    # a small Fig. 4: coarse grid, Delta/lambda <= 0.2
    return F.fig4_data(10.5, Delta_max_over_lambda=0.15, points_per_wavelength=32, periodic_points=5, ds_max=0.5)


def test_fig4_shape(fig4):
    assert {"singular_points", "periodic", "fold_centre", "fold_edges", "lopsided_plus", "lopsided_minus", "theory",
            "errors"} <= set(fig4)
    per_point = ["Delta", "Delta_over_lambda", "P", "E", "E_minus_periodic", "index", "s_of_max_deflection_over_lambda"]
    for name in ("periodic", "fold_centre", "fold_edges", "lopsided_plus"):
        b = fig4[name]
        lens = {k: len(b[k]) for k in per_point}
        assert len(set(lens.values())) == 1 and lens["Delta"] >= 5, (name, lens)
    assert [s["breaks_symmetry"] for s in fig4["singular_points"]] == [True, False]


def test_fig4_singular_points_are_the_fig5_ones(fig4):
    # the same routine as Fig. 5, whose points are checked against the shooting below; here their parities
    assert [s["parity"] for s in fig4["singular_points"]] == ["odd", "even"]
    th = fig4["theory"]["Delta_F_over_lambda"]
    assert abs(fig4["singular_points"][1]["Delta_over_lambda"] / th - 1) < 0.01
    assert abs(fig4["singular_points"][0]["Delta_over_lambda"] / (th / 4) - 1) < 0.01


def test_fig4_periodic_branch_is_the_exact_one_and_its_index(fig4):
    per = fig4["periodic"]
    _, atol = tol("P", "collocation")
    assert np.max(np.abs(per["P_error"])) <= atol
    odd = fig4["singular_points"][0]["Delta"]
    assert set(per["index"][per["Delta"] < odd]) == {0}
    assert set(per["index"][per["Delta"] > odd]) == {1}


def _fold_P_mpmath(Delta, L):
    """Eqs. (Deltafold), (pressure-fold) with mpmath's K, E: m from 16 K E/L = Delta, then P(m)."""
    with mpmath.workdps(30):
        f = lambda m: 16 * mpmath.ellipk(m) * mpmath.ellipe(m) / L - Delta
        m = mpmath.findroot(f, (mpmath.mpf("1e-30"), 1 - mpmath.mpf("1e-20")), solver="anderson")
        return float(2 - 16 * (2 - m) * mpmath.ellipk(m) ** 2 / L**2)


def test_fig4_fold_theory_curve_at_the_bvp_points(fig4):
    L = 10.5 * LAMBDA
    b = fig4["fold_centre"]
    ok = np.flatnonzero(np.isfinite(b["P_fold_theory"]))
    assert len(ok) >= 3
    for i in ok[:: max(1, len(ok) // 4)]:
        want = _fold_P_mpmath(b["Delta"][i], L)
        assert abs(b["P_fold_theory"][i] - want) < 1e-12, (b["Delta"][i], b["P_fold_theory"][i], want)
    # the reported error is the difference of the two columns
    assert np.array_equal(b["P_error_fold"][ok], b["P"][ok] - b["P_fold_theory"][ok])


@pytest.mark.parametrize("name", ["fold_centre", "fold_edges", "lopsided_plus"])
def test_fig4_load_is_dE_dDelta(fig4, name):
    # P = dE/dDelta (Sec. II): centred differences of E along the branch against the multiplier P
    b = fig4[name]
    o = np.argsort(b["Delta"])
    D, E, P = b["Delta"][o], b["E"][o], b["P"][o]
    keep = np.concatenate([[True], np.diff(D) > 1e-6])
    D, E, P = D[keep], E[keep], P[keep]
    hm, hp = D[1:-1] - D[:-2], D[2:] - D[1:-1]
    # the three-point derivative on an uneven grid; its error is h- h+ |E'''|/6 = h- h+ |P''|/6
    dEdD = (-hp / (hm * (hm + hp)) * E[:-2] + (hp - hm) / (hp * hm) * E[1:-1] + hm / (hp * (hm + hp)) * E[2:])
    Ppp = 2 * np.abs((P[2:] - P[1:-1]) / hp - (P[1:-1] - P[:-2]) / hm) / (hm + hp)  # |P''| by divided differences
    bound = 2 * hm * hp * np.max(Ppp) / 6 + 1e-9  # a factor 2 for the variation of P'' over the stencil
    assert np.all(np.abs(dEdD - P[1:-1]) <= bound), report_bad({"Delta": D[1:-1]}, dEdD, P[1:-1], 0.0, float(np.max(bound)))


def test_fig4_branch_character(fig4):
    Lol = 10.5
    fc, fe, lp, lm = (fig4[k] for k in ("fold_centre", "fold_edges", "lopsided_plus", "lopsided_minus"))
    assert np.max(np.abs(fc["s_of_max_deflection_over_lambda"])) < 0.05  # the fold at the centre
    assert np.min(np.abs(fe["s_of_max_deflection_over_lambda"][-3:])) > 0.4 * Lol  # folds at the edges
    assert np.all(np.abs(lp["s_of_max_deflection_over_lambda"][1:]) > 0.4 * Lol)  # one fold at one end
    assert np.allclose(lp["P"], lm["P"], rtol=0, atol=1e-9)  # mirror images
    assert np.allclose(lp["s_of_max_deflection_over_lambda"], -lm["s_of_max_deflection_over_lambda"], atol=1e-9)
    # the lopsided branch is the stable one, below the periodic energy; the central fold is not stable
    assert set(lp["index"]) == {0} and np.all(lp["E_minus_periodic"][1:] < 0)
    assert set(fc["index"]) == {1} and np.all(fc["E_minus_periodic"][1:] < 0)


def test_extrema_spread_of_exact_states_is_zero():
    from verify.bvp.collocation import Solution, grid_for, periodic_guess

    for Lol in (3.5, 3.3):
        L = Lol * LAMBDA
        n, cls = F.periodic_mode(L)
        g = grid_for(L, symmetry=cls)
        D = 0.1 * LAMBDA**2 / L
        assert F.extrema_spread(Solution(g, periodic_guess(g, D, n), D)) < 1e-6


def test_fig5_commensurate_against_shooting_and_theory_scale():
    from verify.references.stability import null_mode

    d = F.fig5_data([3.5], progress=False)
    rtol, _ = tol("Delta_singular", "collocation")
    for i, N in enumerate((7,)):
        L = N * math.pi
        for key, parity in (("even_Delta_over_lambda", "even"), ("odd_Delta_over_lambda", "odd")):
            want = float(delta_over_L(null_mode(N, parity)["k"])) * L / LAMBDA
            assert abs(d[key][i] - want) <= rtol * want, report_bad({"N": N, "point": parity}, d[key][i], want, rtol, 0)
    assert np.all(d["commensurate"]) and np.all(d["even_digits"] > 8)
    assert np.all(np.abs(d["rel_Delta"]) < 0.02)


def test_fig5_incommensurate_against_full_space_continuation():
    # L/lambda = 3.3 (n = 7, q = 7/6.6): located on the exact state in the class, against the full-space
    # continuation on one Chebyshev domain (no class, no exact state beyond the start)
    from verify.bvp import continuation as C
    from verify.bvp.collocation import solve

    Lol = 3.3
    d = F.fig5_data([Lol], progress=False)
    assert not d["commensurate"][0] and d["mode_n"][0] == 7
    L = Lol * LAMBDA
    start = solve(L, 0.02 * LAMBDA**2 / L, N=140, n=7)
    _, sings = C.continue_branch(start, 1.3 * LAMBDA**2 / L)
    got = sorted(s.Delta / LAMBDA for s in sings)[:2]
    want = sorted([d["odd_Delta_over_lambda"][0], d["even_Delta_over_lambda"][0]])
    rtol, _ = tol("Delta_singular", "collocation-class-branch")
    assert np.allclose(got, want, rtol=rtol, atol=0), (got, want)


def test_fig5_incommensurate_against_the_exact_singular_points():
    # a second, independent route: the exact periodic state linearised at mpmath precision
    # (verify.references.singular: Taylor integration over one period, Floquet powers), L/lambda = 6.2 (n = 12)
    from verify.references.singular import singular_points

    Lol = 6.2
    d = F.fig5_data([Lol], progress=False)
    exact = singular_points(Lol, 0.05, first_only=True)
    rtol, _ = tol("Delta_singular", "collocation")
    for key, env in (("even_Delta_over_lambda", "even"), ("odd_Delta_over_lambda", "odd")):
        want = float(exact.first(env).Delta_over_L) * Lol
        assert abs(d[key][0] - want) <= rtol * want, report_bad({"L/lambda": Lol, "point": env}, d[key][0], want, rtol, 0)


def test_long_sheet_accuracy_row():
    rows = F.long_sheet_accuracy(50.0, fractions=(0.5,), configurations=((1.0, 24),))
    assert len(rows) == 1
    r = rows[0]
    assert r["elements"] == 50 and r["rel_err_P"] < 1e-12 and r["rel_err_h"] < 1e-10


def test_timings_table_structure(capsys):
    rows = F.timings([3.5, 5.5], steps=2)
    out = capsys.readouterr().out
    assert "L/lambda" in out and len(rows) == 2
    assert {"newton_s", "step_full_s", "step_class_s", "nodes"} <= set(rows[0])


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: F.fig4_data(-1.0), "L"),
        (lambda: F.fig4_data(500.0), "L_over_lambda"),
        (lambda: F.fig4_data(10.5, Delta_max_over_lambda=0.0), "Delta_max_over_lambda"),
        (lambda: F.fig5_data([0.5], progress=False), "L_over_lambda"),
        (lambda: F.fig5_data([3.5], spread_threshold=2.0, progress=False), "spread_threshold"),
        (lambda: F.follow_branches(10.5, Delta_max_over_L=1.5), "Delta_max_over_L"),
    ],
)
def test_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()


# --------------------------------------------------------------------------- the claims
@pytest.fixture(scope="module")
def ctx():
    from verify.claims.context import Context

    return Context()


@pytest.mark.slow
@pytest.mark.parametrize("cid, verdict", [("fig04", "holds-with-correction"), ("fig05", "wrong"),
                                          ("text:incommensurate-negligible", "wrong")])
def test_claim_verdicts_corrected_and_mutated(ctx, cid, verdict):
    from verify.claims import REGISTRY

    c = REGISTRY[cid]
    assert c.check is not None and c.pending_issue is None
    assert c.run(ctx).verdict == verdict
    # the corrected statement holds; the corrected statement, misprinted, does not
    assert c.run(ctx, c.transcription("corrected")).verdict in ("holds", "holds-at-leading-order")
    assert c.run(ctx, c.mutated("corrected")).verdict not in ("holds", "holds-at-leading-order")
