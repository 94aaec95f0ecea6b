"""Exact singular points of the periodic branch (verify.references.singular) and what uses them.

Independent routes for the expected values, each computed here:

* the float64 collocation solver's own continuation and singular-point
  locator (:mod:`verify.bvp`), which shares nothing with the Taylor/Floquet
  route but the physics;
* the fixed-load shooting of :mod:`verify.references.stability` (SciPy
  DOP853 and ``ellipj``), for the odd modes and, through the fixed-load /
  fixed-Delta coincidence, the even ones;
* closed forms: the translation mode of the exact wrinkle, the flat-state
  spectrum;
* the collocation solver's index at fixed Delta (dense eigenvalues).
"""

from __future__ import annotations

import concurrent.futures as cf
import json
import math

import mpmath
import pytest

from verify.references import singular as S
from verify.references.certify import agreeing_digits

from .tolerances import report_bad, tol

LAMBDA = 2 * math.pi


@pytest.fixture(scope="module")
def exact35():
    # Delta/L <= 0.1: the odd point 0.0712 and the even point 0.2829 (Delta/lambda), three intervals
    return S.singular_points(3.5, 0.1)


@pytest.fixture(scope="module")
def exact4():
    # Delta/L <= 0.07: the points at Delta/lambda = 0.0624 and 0.2481 (Delta/L = 0.0156, 0.0620)
    return S.singular_points(4, 0.07)


def _bvp_point(L_over_lambda, n, Delta, h=3e-5):
    """The solver's own singular point next to ``Delta``, and the parity of its kernel.

    The eigenvalue of the solver's second variation at fixed Delta nearest 0
    (:func:`verify.bvp.stability.eigenvalues`) at Delta (1 -+ h), linearly
    interpolated to its zero: the interpolation error is O(h^2) ~ 1e-9
    relative.  The kernel is the solver's Jacobian's, by two steps of inverse
    iteration at Delta (1 + h), and its parity that of dh about s = 0.
    """
    import numpy as np

    from verify.bvp.collocation import jacobian, solve
    from verify.bvp.stability import eigenvalues

    L = L_over_lambda * LAMBDA
    pts = []
    for D in (Delta * (1 - h), Delta * (1 + h)):
        # 100 points: the transitions command's floor, >= 28 per wavelength here
        sol = solve(L, D, N=100, n=n)
        ev = eigenvalues(sol, "Delta", 4)
        pts.append((D, ev[np.argmin(np.abs(ev))]))
    (Da, sa), (Db, sb) = pts
    root = Da - sa * (Db - Da) / (sb - sa)
    J = jacobian(sol.g, sol.x)
    w = np.random.default_rng(1).standard_normal(J.shape[0])
    for _ in range(2):
        w = np.linalg.solve(J, w)
        w /= np.linalg.norm(w)
    # h away from the point the near-kernel carries an O(h) admixture of the other parity (measured
    # 1.6e-4 at h = 3e-5, where kernel_parity's 1e-4 is too strict): 1e-2 against ~2 separates them
    n1 = sol.g.N + 1
    dh = w[n1: 2 * n1] / np.max(np.abs(w[n1: 2 * n1]))
    ev, od = np.max(np.abs(dh - dh[::-1])), np.max(np.abs(dh + dh[::-1]))
    return root, "even" if ev < 1e-2 < od else "odd" if od < 1e-2 < ev else "mixed"


@pytest.mark.parametrize("which, count", [("3.5", 2), ("4", 2)])
def test_exact_points_match_the_collocation_solver(which, count, exact35, exact4):
    """Singular points of L/lambda = 3.5 (N = 7) and 4 (N = 8) against the float64 collocation solver."""
    ex = exact35 if which == "3.5" else exact4
    L = float(which) * LAMBDA
    pts = ex.points[:count]
    rtol, atol = tol("Delta_singular", "exact-vs-collocation")
    for p in pts:
        got = float(p.Delta_over_L) * L
        want, parity = _bvp_point(float(which), ex.branch.n, got)
        assert abs(got - want) <= rtol * want + atol, report_bad({"L/lambda": which, "parity": p.parity}, got, want, rtol, atol)
        assert parity == p.parity
    # N = 7: the lopsided (odd) mode first, then the symmetric fold; N = 8 (antisymmetric wrinkle): the labels swap
    assert [p.envelope for p in ex.points[:2]] == ["odd", "even"]
    assert [p.parity for p in ex.points[:2]] == (["odd", "even"] if which == "3.5" else ["even", "odd"])


@pytest.mark.parametrize("N, envelope", [(7, "odd"), pytest.param(7, "even", marks=pytest.mark.slow),
                                         pytest.param(11, "odd", marks=pytest.mark.slow),
                                         pytest.param(11, "even", marks=pytest.mark.slow)])
def test_against_fixed_load_shooting(N, envelope):
    """Odd modes (no multiplier) and even ones (same points at fixed load) against SciPy shooting."""
    from verify.references.stability import null_mode

    p = S.singular_points(N / 2, 0.2, first_only=True, envelopes=(envelope,)).first(envelope)
    rtol, atol = tol("k_singular", "exact-vs-shooting")
    want = null_mode(N, p.parity)["k"]
    got = float(p.k)
    assert abs(got - want) <= rtol * want, report_bad({"N": N, "parity": p.parity}, got, want, rtol, atol)


def test_two_precisions_and_digits(exact35):
    """Each point certified to >= 20 digits; a run at other precisions (40 against 50) agrees to 28."""
    assert all(p.digits >= 20 for p in exact35.points)
    other = S.singular_points(3.5, 0.05, dps=40, extra=10)
    assert len(other.points) == 1
    a, b = exact35.points[0], other.points[0]
    with mpmath.workdps(50):
        for key in ("k", "Delta_over_lambda", "P"):
            assert agreeing_digits(getattr(a, key), getattr(b, key)) >= 28, key


def test_parity_and_multiplier_from_the_unsplit_problem(exact35, exact4):
    """The unsplit problem from s = -L/2 has the same roots; its kernel has the reported parity and dP = 0."""
    for ex in (exact35, exact4):
        x = ex.branch.L_over_lambda.split("/")[0]
        Lol = int(x) / 2
        for p in ex.points[:2]:
            with mpmath.workdps(45):
                k = mpmath.mpf(p.k)
                here = abs(S.full_determinant(Lol, k, 30))
                near = abs(S.full_determinant(Lol, k * (1 + mpmath.mpf(10) ** -8), 30))
            assert here < 1e-15 * near  # a simple root: |D| ~ 1e-8 |D'| k next to it, ~1e-30 at it
            kern = S.full_kernel(Lol, k, 30)
            own = kern["parity_defect_even" if p.parity == "even" else "parity_defect_odd"]
            other = kern["parity_defect_odd" if p.parity == "even" else "parity_defect_even"]
            assert own < 1e-20 and other > 0.5
            assert kern["dP_share"] < 1e-20


def test_fixed_load_and_fixed_Delta_share_the_points(exact35):
    """The bordered (fixed-Delta) determinant of the symmetric class changes sign where the fixed-load one does."""
    p = next(p for p in exact35.points if p.envelope == "even")
    with mpmath.workdps(45):
        k = mpmath.mpf(p.k)
        eps = mpmath.mpf(10) ** -20
        for fixed in ("Delta", "load"):
            lo = S.determinant(3.5, k * (1 - eps), p.parity, 30, fixed=fixed)
            hi = S.determinant(3.5, k * (1 + eps), p.parity, 30, fixed=fixed)
            assert (lo > 0) != (hi > 0), fixed


def test_translation_mode_is_carried_by_the_half_period_map():
    """A maps z(0) of the translation mode (phi', phi'', h', Q', 0, I) to its closed-form value at u = K."""
    with mpmath.workdps(50):
        k = mpmath.mpf("0.3")
        L = 7 * mpmath.pi
        A, _ = S.half_period_maps(k, L, 7, 35)
        K = mpmath.ellipk(k * k)
        q = 14 * K / L
        kp = mpmath.sqrt(1 - k * k)
        # phi' = 2kq cn, phi'' = -q^2 sin phi, h' = sin phi = 2k sn dn, Q' = -cos(phi) phi'/q^2,
        # I = int_0 sin(phi) phi' = cos phi(0) - cos phi (DLMF 22.5.1: sn, cn, dn at 0 and K)
        z0 = [2 * k * q, 0, 0, -2 * k / q, 0, 0]
        zK = [0, -q * q * 2 * k * kp, 2 * k * kp, 0, 0, 2 * k * k]
        got = [sum(S._to_mpf(A[i, j]) * z0[j] for j in range(6)) for i in range(6)]
        assert max(abs(g - w) for g, w in zip(got, zK)) < mpmath.mpf(10) ** -32


def test_reflection_gives_the_second_half_map():
    with mpmath.workdps(45):
        _, B = S.half_period_maps(mpmath.mpf("0.35"), 8 * mpmath.pi, 8, 30)
        _, B2 = S.half_period_maps(mpmath.mpf("0.35"), 8 * mpmath.pi, 8, 30, reflect=False)
        assert max(abs(S._to_mpf(x - y)) for x, y in zip(B.ravel(), B2.ravel())) < mpmath.mpf(10) ** -30


def test_index_against_the_collocation_solver(exact35):
    """Index 0, 1, 2 on the first intervals of L/lambda = 3.5, as the dense second variation counts it."""
    from verify.bvp.collocation import solve
    from verify.bvp.stability import index

    assert exact35.small_delta["all_positive"]
    L = 3.5 * LAMBDA
    for iv in exact35.intervals[:3]:
        mid = 0.5 * (iv["from"] + iv["to"]) * LAMBDA
        assert index(solve(L, mid, N=126, n=7)) == iv["index"], iv


def test_odd_point_of_L_is_even_point_of_2L():
    """The lopsided mode of L = 7 pi is the symmetric-fold mode of L = 14 pi (same k, P, Delta/L)."""
    a = S.singular_points(3.5, 0.2, first_only=True, envelopes=("odd",)).first("odd")
    b = S.singular_points(7, 0.2, first_only=True, envelopes=("even",)).first("even")
    with mpmath.workdps(50):
        assert agreeing_digits(a.k, b.k) >= 28 and agreeing_digits(a.P, b.P) >= 28


def test_incommensurate_length():
    """L/lambda = 3.25 (n = 7): first points against the collocation solver on the same mode."""
    ex = S.singular_points(3.25, 0.07)  # Delta/L of the first two points: 0.00145, 0.0632
    assert ex.branch.n == 7 and not ex.branch.commensurate
    # the flat-state gap of modes 6 and 7 is small, so the first (odd) point comes early
    assert ex.small_delta["lowest"][0][0] == 6
    L = 3.25 * LAMBDA
    pts = ex.points[:2]
    assert [p.parity for p in pts] == ["odd", "even"]
    rtol, atol = tol("Delta_singular", "exact-vs-collocation")
    for p in pts:
        got = float(p.Delta_over_L) * L
        want, parity = _bvp_point(3.25, 7, got)
        assert abs(got - want) <= rtol * want + atol, report_bad({"L/lambda": 3.25, "parity": p.parity}, got, want, rtol, atol)
        assert parity == p.parity


def test_a_mode_that_does_not_minimise_the_load_is_refused():
    with pytest.raises(ValueError, match="does not minimise"):
        S.singular_points(3.5, 0.1, n=6)


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"L_over_lambda": 0.0}, "L_over_lambda"),
        ({"L_over_lambda": -3.5}, "L_over_lambda"),
        ({"L_over_lambda": float("nan")}, "L_over_lambda"),
        ({"L_over_lambda": float("inf")}, "L_over_lambda"),
        ({"L_over_lambda": 3.5, "Delta_over_L_max": 0.0}, "Delta_over_L_max"),
        ({"L_over_lambda": 3.5, "Delta_over_L_max": 0.6}, "Delta_over_L_max"),
        ({"L_over_lambda": 3.5, "Delta_over_L_max": float("nan")}, "Delta_over_L_max"),
        ({"L_over_lambda": 3.5, "dps": 20}, "dps"),
        ({"L_over_lambda": 3.5, "n": 0}, "n"),
        ({"L_over_lambda": 3.5, "envelopes": ("sideways",)}, "envelopes"),
    ],
)
def test_bad_input(kwargs, name):
    with pytest.raises(ValueError, match=name) as exc:
        S.singular_points(**kwargs)
    msg = str(exc.value)
    assert "[" in msg or "(" in msg or ">=" in msg


def test_bad_parity_and_modulus():
    with pytest.raises(ValueError, match="parity"):
        S.determinant(3.5, 0.1, "sideways")
    with pytest.raises(ValueError, match="k"):
        S.determinant(3.5, 1.0, "odd")


# --------------------------------------------------------------------------- the sweep
LENGTHS = ("2.5", "3")


@pytest.fixture(scope="module")
def serial_sweep():
    from verify.singular_sweep import first_points
    from verify.sweeps import sweep

    return sweep(first_points, LENGTHS, None, progress=False)


def test_sweep_serial_and_process_pool(serial_sweep):
    """The same points whatever the executor, in input order."""
    from verify.singular_sweep import first_points
    from verify.sweeps import sweep

    with cf.ProcessPoolExecutor(2) as ex:
        pooled = sweep(first_points, LENGTHS, ex, progress=False)
    for a, b, x in zip(serial_sweep, pooled, LENGTHS):
        assert a["L_over_lambda"] == b["L_over_lambda"] == x
        assert [r["k"] for r in a["rows"]] == [r["k"] for r in b["rows"]]
        assert {r["envelope"] for r in a["rows"]} == {"even", "odd"}


def test_sweep_on_a_dask_local_cluster(serial_sweep):
    """A threaded in-process cluster (two threads share mpmath's global precision: the workers take turns)."""
    distributed = pytest.importorskip("distributed", reason="dask.distributed not installed (optional)")
    from verify.singular_sweep import first_points
    from verify.sweeps import sweep

    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=2, dashboard_address=None) as cl, \
            distributed.Client(cl) as client:
        out = sweep(first_points, LENGTHS[:1], client, progress=False)
    assert [r["k"] for r in out[0]["rows"]] == [r["k"] for r in serial_sweep[0]["rows"]]


def test_fit_series_recovers_a_polynomial():
    from verify.singular_sweep import fit_series

    with mpmath.workdps(50):
        ys = [mpmath.mpf(2) / N for N in range(9, 30)]
        vals = [1 - y**2 / 8 + y**4 / 32 - 3 * y**6 for y in ys]
        c = fit_series(ys, vals, 4)
        assert max(abs(a - b) for a, b in zip(c, [1, -mpmath.mpf(1) / 8, mpmath.mpf(1) / 32, -3])) < mpmath.mpf(10) ** -40


@pytest.mark.slow
def test_fold_point_series_matches_the_next_order():
    """The fitted Delta L/lambda^2 and P of the first even-envelope points against the engine's next order.

    Expected values: :func:`asymptotics.multiscale.next_order` (symbolic, eps^6 functional), not the fit.
    The truncation of a 3-term fit over N = 9..41 moves the y^2 coefficient by O(y_max^4) ~ 2e-3.
    """
    from verify.claims.sec_singular import AUDIT_N, exact_fold_point
    from verify.singular_sweep import fit_series, next_order_coefficients

    Ns = AUDIT_N  # N = 9..41: the audit's points (cached), computed by verify.references.singular
    rows = [exact_fold_point(N) for N in Ns]
    with mpmath.workdps(50):
        ys = [mpmath.mpf(2) / N for N in Ns]
        dl = [mpmath.mpf(p["Delta_over_L"]) * (N / mpmath.mpf(2)) ** 2 for p, N in zip(rows, Ns)]
        pp = [(mpmath.mpf(p["P"]) - 2) / y**2 for p, y in zip(rows, ys)]
        cD = fit_series(ys, dl, 3)
        cP = fit_series(ys, pp, 3)
    nxt = next_order_coefficients()
    assert abs(float(cD[0]) - float(nxt["Delta_F_L_over_lambda2"][0])) < 1e-5
    assert abs(float(cD[1]) - float(nxt["Delta_F_L_over_lambda2"][1])) < 2e-3
    assert abs(float(cP[0]) - float(nxt["(P_F-2)/y^2"][0])) < 1e-5
    assert abs(float(cP[1]) - float(nxt["(P_F-2)/y^2"][1])) < 2e-2


# --------------------------------------------------------------------------- the claim and the command
def test_appB_rates_claim_and_its_counterfactual(monkeypatch):
    from verify.claims import REGISTRY, sec_singular
    from verify.claims.context import Context

    c = REGISTRY["text:appB-rates"]
    assert c.check is not None and c.pending_issue is None  # superseded the pending entry
    out = c.check(Context())
    assert out.verdict == "holds", out.derived
    real = sec_singular.relative_errors
    # an altered answer in which Delta_F converged as L^-3: the verdict must flip
    monkeypatch.setattr(sec_singular, "relative_errors",
                        lambda N: {**real(N), "e_Delta": real(N)["e_Delta"] * 9 / N})
    assert c.check(Context()).verdict == "wrong"


def test_transitions_command_json(capsys):
    from verify.__main__ import main

    assert main(["transitions", "--L-over-lambda", "2.5", "--Delta-over-L-max", "0.05", "--json", "--branches", "1",
                 "--branch-steps", "6"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {"singular_points", "periodic_index", "branches"} <= set(data)
    sp = data["singular_points"]
    assert all({"Delta_over_lambda", "P", "parity", "digits"} <= set(p) for p in sp)
    assert all(p["digits"] >= 20 for p in sp)
    assert all({"from", "to", "index"} <= set(iv) for iv in data["periodic_index"])
    assert data["periodic_index"][0]["index"] == 0 == data["periodic_index"][0].get("bvp_index", 0)
    # the solver locates the same first point (independent float64 route)
    rtol, _ = tol("Delta_singular", "exact-vs-collocation")
    assert abs(sp[0]["bvp_Delta_over_lambda"] - sp[0]["Delta_over_lambda"]) <= rtol * sp[0]["Delta_over_lambda"]
    for b in data["branches"]:
        assert {"from_point", "Delta_over_lambda", "energy_minus_periodic", "index", "s_of_max_deflection"} <= set(b) \
            or "error" in b


@pytest.mark.parametrize("argv", [["--L-over-lambda", "0"], ["--L-over-lambda", "40"],
                                  ["--L-over-lambda", "3.5", "--Delta-over-L-max", "0.9"]])
def test_transitions_refuses_what_it_cannot_do(argv, capsys):
    from verify.__main__ import main

    assert main(["transitions", *argv]) == 2
    assert "must" in capsys.readouterr().err
