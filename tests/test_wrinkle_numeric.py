"""The float64 periodic branch (asymptotics.wrinkle) against independent references.

References: mpmath's own K(m), E(m) at 40 digits for the closed forms, and
the quadrature / numerical-derivative routes of verify.references.periodic
(self-certified at two precisions) for the physics: Delta = int (1 - cos phi)
and P from Eq. (P-hinged).  None of them evaluates the float64 code's
formulas (R_D forms, Newton inversion).
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from asymptotics import wrinkle as W
from tests.tolerances import report_bad, tol
from verify.references import periodic as R
from verify.references.certify import certified

# k drawn log-uniformly: k = 10**e.
log_k = st.floats(min_value=-8.0, max_value=math.log10(0.95))


def _delta_ref(k):
    with mpmath.workdps(40):
        m = mpmath.mpf(k) ** 2
        return 2 * (1 - mpmath.ellipe(m) / mpmath.ellipk(m))


def _load_ref(k, L, n):
    with mpmath.workdps(40):
        k = mpmath.mpf(k)
        q = 2 * n * mpmath.ellipk(k**2) / mpmath.mpf(L)
        return q**2 + (1 - 2 * k**2) / q**2


@given(log_k)
@example(-8.0)  # Delta/L = 1e-16
@example(math.log10(0.95))
@example(-4.0)
def test_delta_over_L_against_mpmath(e):
    k = 10.0**e
    got = float(W.delta_over_L(k))
    want = float(_delta_ref(k))
    rtol, atol = tol("Delta/L", "periodic")
    assert abs(got - want) <= rtol * abs(want) + atol, report_bad({"k": k}, got, want, rtol, atol)


@given(st.floats(min_value=-16.0, max_value=math.log10(0.9)), st.integers(min_value=5, max_value=41))
@example(-16.0, 7)
@example(-12.0, 41)
@example(math.log10(0.9), 5)
def test_k_from_delta_round_trip_against_mpmath(e, N):
    L = N * math.pi
    t = 10.0**e  # Delta/L
    Delta = t * L
    got = float(W.k_from_delta(Delta, L))
    with mpmath.workdps(40):
        target = mpmath.mpf(Delta) / mpmath.mpf(L)
        mstar = mpmath.findroot(lambda m: 2 * (1 - mpmath.ellipe(m) / mpmath.ellipk(m)) - target,
                                (mpmath.mpf(0), mpmath.mpf("0.95")), solver="anderson")
        want = float(mpmath.sqrt(mstar))
    rtol, atol = tol("k(Delta)", "periodic")
    assert abs(got - want) <= rtol * want + atol, report_bad({"Delta/L": t, "N": N}, got, want, rtol, atol)


@given(log_k, st.integers(min_value=1, max_value=60), st.floats(min_value=2 * math.pi, max_value=2e4 * math.pi))
@example(-8.0, 7, 7 * math.pi)
@example(math.log10(0.95), 1, 10.0)
def test_load_against_mpmath(e, n, L):
    k = 10.0**e
    got = float(W.load(k, L, n))
    want = float(_load_ref(k, L, n))
    rtol, atol = tol("P", "periodic")
    assert abs(got - want) <= rtol * abs(want) + atol, report_bad({"k": k, "L": L, "n": n}, got, want, rtol, atol)


@pytest.mark.parametrize("k,n,L", [(1e-8, 7, 7 * math.pi), (0.05, 7, 7 * math.pi), (0.3, 8, 8 * math.pi), (0.2, 5, 17.3)])
def test_against_quadrature_and_hinged_load(k, n, L):
    """Delta by quadrature of 1 - cos(phi) and P by Eq. (P-hinged) with numerical derivatives."""
    st_ = lambda: R.PeriodicState(mpmath.mpf(k), mpmath.mpf(L), n)  # noqa: E731
    D = certified(lambda: R.delta_quadrature(st_()), dps=30)
    P = certified(lambda: R.load_hinged(st_()), dps=30, digits=20)
    got_D = float(W.delta_over_L(k)) * L
    got_P = float(W.load(k, L, n))
    rtol, atol = tol("Delta/L", "periodic")
    assert abs(got_D - float(D.value)) <= 2 * rtol * abs(float(D.value))  # 2: the product with L adds one rounding
    rtol, atol = tol("P", "periodic")
    assert abs(got_P - float(P.value)) <= rtol * abs(float(P.value))


def test_vectorized_and_scalar_agree():
    ks = np.array([0.0, 1e-10, 0.1, 0.5, 0.9])
    vec = W.delta_over_L(ks)
    assert vec.shape == ks.shape
    assert all(vec[i] == W.delta_over_L(ks[i]) for i in range(ks.size))
    assert W.delta_over_L(0.0) == 0.0
    assert float(W.k_from_delta(0.0, 10.0)) == 0.0


def test_optimal_mode_is_the_brute_force_minimum():
    # Independent of optimal_mode's convexity argument: scan n = 1..3N.
    for N in (5, 7, 12):
        L = N * math.pi
        for k in (1e-3, 0.1, 0.3):
            best = min(range(1, 3 * N), key=lambda j: float(W.load(k, L, j)))
            assert W.optimal_mode(k, L) == best
    for L in (17.3, 40.0):
        for k in (0.05, 0.2):
            best = min(range(1, 40), key=lambda j: float(W.load(k, L, j)))
            assert W.optimal_mode(k, L) == best


def test_periodic_state_picks_N_for_small_confinement():
    s = W.periodic_state(0.01, 7 * math.pi)
    assert s.n == 7
    assert abs(s.Delta - 0.01) <= 4 * np.finfo(float).eps * 0.01 + 1e-18


@pytest.mark.parametrize(
    "call,name",
    [
        (lambda: W.delta_over_L(-0.1), "k"),
        (lambda: W.delta_over_L(1.0), "k"),
        (lambda: W.delta_over_L(float("nan")), "k"),
        (lambda: W.k_from_delta(1.0, -2.0), "L"),
        (lambda: W.k_from_delta(-1e-3, 2.0), "Delta"),
        (lambda: W.k_from_delta(2.0, 2.0), "Delta"),
        (lambda: W.k_from_delta(float("inf"), 2.0), "Delta"),
        (lambda: W.load(0.1, 10.0, 0), "n"),
        (lambda: W.load(0.1, 0.0, 3), "L"),
        (lambda: W.load_commensurate(0.1, 10.0), "L"),
        (lambda: W.periodic_state(0.1, 10.0, n=2.5), "n"),
    ],
)
def test_bad_input_names_the_parameter(call, name):
    with pytest.raises(ValueError) as err:
        call()
    msg = str(err.value)
    assert msg.startswith(name + " "), msg
    assert any(tok in msg for tok in ("[", "(", ">=", "commensurate")), msg


def test_commensurate_accepts_N_pi():
    assert abs(float(W.load_commensurate(0.1, 7 * math.pi)) - float(W.load(0.1, 7 * math.pi, 7))) <= 4e-16 * 2


# --------------------------------------------------------------------------- periodic_state: arrays, validation, the mode rule
def test_periodic_state_broadcasts_and_keeps_the_shape():
    L = 7 * math.pi
    D = np.array([[1e-3, 0.1, 2.0], [3.0, 4.0, 5.0]])
    s = W.periodic_state(D, L)
    for name in ("k", "P", "amplitude", "Delta", "energy", "n", "q"):
        assert np.shape(getattr(s, name)) == D.shape, name
    assert not s.mode_changes
    rtol, _ = tol("P", "periodic")
    for idx in np.ndindex(D.shape):
        one = W.periodic_state(float(D[idx]), L)
        assert type(one.P) is float and type(one.n) is int
        assert abs(s.P[idx] - one.P) <= 4 * rtol * abs(one.P)
        # the load of the same (k, L, n) by the scalar function (Eq. p-periodic)
        assert abs(one.P - float(W.load(one.k, L, one.n))) <= 4 * rtol * abs(one.P)
    lst = W.periodic_state([0.1, 0.2], [7 * math.pi, 7.6 * math.pi])  # lists too; L/pi = 7.6 > sqrt(56): n = 8
    assert lst.n.tolist() == [7, 8] and lst.mode_changes


def test_periodic_state_default_mode_is_the_primary_one():
    # L/lambda = 10.5, Delta/L = 0.05: the branch born at onset has n = 21; the mode of least P there is 20
    L = 21 * math.pi
    s = W.periodic_state(0.05 * L, L)
    assert s.n == 21 == W.primary_mode(L)
    assert W.optimal_mode(s.k, L) == 20
    # P of n = 21 against mpmath's K at 40 digits (the closed form of Eq. p-periodic)
    want = float(_load_ref(s.k, L, 21))
    rtol, atol = tol("P", "periodic")
    assert abs(s.P - want) <= rtol * abs(want) + atol, report_bad({"n": 21}, s.P, want, rtol, atol)


@pytest.mark.parametrize("Delta, L, pattern", [
    ("0.3", 10.0, r"^Delta must be a real number in \[0.0, inf\), got '0.3'$"),
    (True, 10.0, r"^Delta must be a real number in \[0.0, inf\), got True$"),
    (float("nan"), 10.0, r"^Delta must be finite"),
    (0.999999 * 10.0, "10", r"^L must be a real number"),
    (10.0, 10.0, r"^Delta must lie in \[0, L\), got Delta = 10.0 with L = 10.0$"),
    ([1.0, 12.0], 10.0, r"^Delta must lie in \[0, L\), got Delta = 12.0 with L = 10.0$"),
    (np.float64(11.0), np.float64(10.0), r"^Delta must lie in \[0, L\), got Delta = 11.0 with L = 10.0$"),
    ([1.0, 2.0, 3.0], [10.0, 20.0], r"^Delta and L must broadcast together"),
])
def test_periodic_state_bad_input(Delta, L, pattern):
    with pytest.raises(ValueError, match=pattern):
        W.periodic_state(Delta, L)


def test_periodic_state_flags_self_contact():
    # at Delta = 0.999999 L (k = 0.90891, E/K -> 1/2) the state of the primary mode n = 21 passes through
    # itself; the former default (the mode of least P at this k) was n = 1 there, with P = -131.7
    L = 21 * math.pi
    s = W.periodic_state(0.999999 * L, L)
    assert s.self_contact is True and s.n == 21
    assert W.optimal_mode(s.k, L) == 1 and float(W.load(s.k, L, 1)) < -100
    assert W.periodic_state(0.5 * L, L).self_contact is False


def test_energy_derivative_is_the_load():
    # P = dE/dDelta (P is the multiplier of the constraint): a centred difference of the closed-form energy,
    # error (h^2/6) |d^3E/dDelta^3| ~ 1e-12 at h = 1e-4 plus rounding eps E/h ~ 1e-11
    for L, D in ((7 * math.pi, 0.5), (17.3, 3.0), (21 * math.pi, 20.0)):
        h = 1e-4
        e = [W.periodic_state(D + j * h, L).energy for j in (-1, 1)]
        P = W.periodic_state(D, L).P
        assert abs((e[1] - e[0]) / (2 * h) - P) <= 1e-9, (L, D)
