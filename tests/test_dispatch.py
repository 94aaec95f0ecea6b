"""The dispatcher never returns values outside the requested tolerance (property tests).

References evaluate the defining formulas with mpmath's own ellipk/ellipe
(Eqs. delta-period-final, p-period-final, pressure-fold, Deltafold) and
findroot for the inversion Delta/L -> m, certified at 40 and 60 digits; they
share no code with :mod:`verify.dispatch` or the generated modules.  Domains
and tolerances are drawn log-uniformly, across the switch points between the
methods (series -> float64 -> mpmath), with the hard edges pinned.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from verify.dispatch import QUANTITIES, dispatch
from verify.references.certify import certified

DPS = 40


def _cert(fn, *args):
    # the comparisons need rtol down to 1e-20 (mpmath results): 30 certified digits
    return certified(fn, *args, dps=DPS, extra=20, digits=30).value


def _ref_dl(k):
    with mpmath.extradps(int(max(0, -2 * math.log10(k))) + 5):  # 1 - E/K cancels log10(1/k^2) digits
        mm = mpmath.mpf(float(k)) ** 2
        v = 2 * (1 - mpmath.ellipe(mm) / mpmath.ellipk(mm))
    return +v


def _ref_P_of_t(t):
    t = mpmath.mpf(float(t))
    if t == 0:
        return mpmath.mpf(2)
    mv = mpmath.findroot(lambda x: 2 * (1 - mpmath.ellipe(x) / mpmath.ellipk(x)) - t, t,
                         tol=mpmath.mpf(2) ** (-2 * mpmath.mp.prec))
    x2 = (2 * mpmath.ellipk(mv) / mpmath.pi) ** 2
    return x2 + (1 - 2 * mv) / x2


def _ref_fold(which, x, L, given_m1):
    # m = 1 - m1 exact: log10(1/m1) more digits
    with mpmath.extradps(int(max(0, -math.log10(x))) + 5 if given_m1 else 0):
        mm = 1 - mpmath.mpf(float(x)) if given_m1 else mpmath.mpf(float(x))
        Kv, L = mpmath.ellipk(mm), mpmath.mpf(float(L))
        v = 2 - 16 * (2 - mm) * Kv**2 / L**2 if which == "P" else 16 * mpmath.ellipe(mm) * Kv / L
    return +v


def _assert_within(values, refs, rtol, method, inputs):
    for v, r, x in zip(values, refs, inputs):
        with mpmath.workdps(DPS):
            err = abs(mpmath.mpf(v) - r) / abs(r)
        assert err <= rtol, f"{method} at {x}: got {v}, wanted {r}, rel err {float(err):.3g} > rtol {rtol:.3g}"


log_tol = st.floats(-20.0, -2.0)


@given(st.lists(st.floats(-8.0, math.log10(0.95)), min_size=1, max_size=4), log_tol)
@example([-8.0], -15.0)
@example([math.log10(0.5)], -6.0)
@example([-3.0, -2.0], -2.0)
@example([math.log10(0.95)], -20.0)
def test_dispatch_delta_over_L(lks, lt):
    k = np.array([10.0**x for x in lks])
    rtol = 10.0**lt
    c = dispatch("periodic Delta/L(k)", {"k": k}, rtol)
    assert c.error_estimate <= rtol
    _assert_within(c.values, [_cert(_ref_dl, x) for x in k], rtol, c.method, k)


@given(st.lists(st.floats(-16.0, math.log10(1 / 9)), min_size=1, max_size=4), log_tol)
@example([-16.0], -15.0)
@example([math.log10(1 / 9)], -4.0)
@example([math.log10(1 / 9)], -12.0)
@example([-4.0], -9.0)
def test_dispatch_P_of_delta(lts, lt):
    t = np.array([10.0**x for x in lts])
    rtol = 10.0**lt
    c = dispatch("periodic P(Delta/L)", {"delta": t}, rtol)
    assert c.error_estimate <= rtol
    _assert_within(c.values, [_cert(_ref_P_of_t, x) for x in t], rtol, c.method, t)


fold_param = st.one_of(
    st.tuples(st.just("m"), st.lists(st.floats(-12.0, math.log10(0.5)), min_size=1, max_size=3)),
    st.tuples(st.just("m1"), st.lists(st.floats(-15.0, math.log10(0.999)), min_size=1, max_size=3)),
)


@pytest.mark.parametrize("which", ["P", "Delta"])
@given(par=fold_param, lr=st.floats(math.log10(2), 4.0), lt=log_tol)
@example(par=("m1", [-15.0]), lr=4.0, lt=-15.0)
@example(par=("m1", [-15.0]), lr=math.log10(2), lt=-12.0)
@example(par=("m", [-12.0, -1.0]), lr=math.log10(2), lt=-14.0)
@example(par=("m", [-1.0]), lr=4.0, lt=-15.5)
@example(par=("m", [math.log10(0.5)]), lr=0.5, lt=-20.0)
def test_dispatch_fold(which, par, lr, lt):
    kind, lvs = par
    x = np.array([10.0**v for v in lvs])
    L = 2 * math.pi * 10.0**lr
    rtol = 10.0**lt
    c = dispatch(f"fold {which}(m)", {kind: x, "L": L}, rtol)
    assert c.error_estimate <= rtol
    _assert_within(c.values, [_cert(_ref_fold, which, v, L, kind == "m1") for v in x], rtol, c.method, x)


def test_cheap_methods_are_chosen_when_enough():
    assert dispatch("periodic Delta/L(k)", {"k": [1e-6]}, 1e-12).method.startswith("series")
    assert dispatch("periodic Delta/L(k)", {"k": [0.9]}, 1e-12).method == "generated float64"
    assert dispatch("periodic Delta/L(k)", {"k": [0.9]}, 1e-30).method.startswith("mpmath")
    assert dispatch("periodic P(Delta/L)", {"delta": [1e-5]}, 1e-12).method.startswith("series")
    assert dispatch("fold Delta(m)", {"m": [1e-3], "L": 50.0}, 1e-9).method.startswith("series")
    assert dispatch("fold Delta(m)", {"m1": [1e-3], "L": 50.0}, 1e-9).method == "generated float64"
    assert set(QUANTITIES) == {"periodic Delta/L(k)", "periodic P(Delta/L)", "fold P(m)", "fold Delta(m)"}


def test_choice_reports_its_estimate():
    c = dispatch("fold P(m)", {"m": [1e-4], "L": 100.0}, 1e-8)
    assert c.method.startswith("series m^") and 0 < c.error_estimate <= 1e-8


def test_bad_request():
    with pytest.raises(ValueError, match="quantity"):
        dispatch("nope", {}, 1e-3)
    with pytest.raises(ValueError, match="rtol"):
        dispatch("fold P(m)", {"m": [0.1], "L": 10.0}, 0.0)
    with pytest.raises(ValueError, match="no method"):
        dispatch("fold P(m)", {"m": [0.1], "L": 10.0}, 1e-200)
    with pytest.raises(ValueError, match="m1"):
        dispatch("fold Delta(m)", {"m1": [1.5], "L": 10.0}, 1e-6)
