"""Input validation of every public function of ``asymptotics.numeric``.

NaN, +-inf and out-of-range values raise ``ValueError`` whose message names
the offending parameter and states its valid range, for scalars and for
arrays with a single bad element.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from asymptotics import numeric as nm

NAN, INF = math.nan, math.inf
REAL = "(-inf, inf)"  # u, phi: any finite real
UNIT = "[0.0, 1.0]"  # m, m1
MOD_J = "[0.0, inf"  # k of ellipj_modulus (k >= 0; closing bracket differs by message)
MOD_I = "[-1.0, 1.0]"  # k of the modulus integrals

NONFINITE = [NAN, INF, -INF]

# (id, call taking the bad value, parameter name, range text, extra out-of-range values)
CASES = [
    ("ellipj:u", lambda x: nm.ellipj(x, 0.5), "u", REAL, []),
    ("ellipj:m", lambda x: nm.ellipj(1.0, x), "m", UNIT, [-1e-300, -0.5, 1.0 + 2**-52, 2.0]),
    ("ellipj:m1", lambda x: nm.ellipj(1.0, m1=x), "m1", UNIT, [-1e-300, -0.5, 1.0 + 2**-52, 2.0]),
    ("ellipj:m1-beside-valid-m", lambda x: nm.ellipj(1.0, 0.5, m1=x), "m1", UNIT, [-0.1, 1.5]),
    ("ellipk:m", lambda x: nm.ellipk(x), "m", UNIT, [-0.5, 1.5]),
    ("ellipk:m1", lambda x: nm.ellipk(m1=x), "m1", UNIT, [-0.5, 1.5]),
    ("ellipe:m", lambda x: nm.ellipe(x), "m", UNIT, [-0.5, 1.5]),
    ("ellipe:m1", lambda x: nm.ellipe(m1=x), "m1", UNIT, [-0.5, 1.5]),
    ("ellipkinc:phi", lambda x: nm.ellipkinc(x, 0.5), "phi", REAL, []),
    ("ellipkinc:m", lambda x: nm.ellipkinc(1.0, x), "m", UNIT, [-0.5, 1.5]),
    ("ellipkinc:m1", lambda x: nm.ellipkinc(1.0, m1=x), "m1", UNIT, [-0.5, 1.5]),
    ("ellipeinc:phi", lambda x: nm.ellipeinc(x, 0.5), "phi", REAL, []),
    ("ellipeinc:m", lambda x: nm.ellipeinc(1.0, x), "m", UNIT, [-0.5, 1.5]),
    ("ellipeinc:m1", lambda x: nm.ellipeinc(1.0, m1=x), "m1", UNIT, [-0.5, 1.5]),
    ("ellipj_modulus:u", lambda x: nm.ellipj_modulus(x, 0.5), "u", REAL, []),
    ("ellipj_modulus:k", lambda x: nm.ellipj_modulus(1.0, x), "k", MOD_J, [-1e-300, -1.0]),
    ("ellipk_modulus:k", lambda x: nm.ellipk_modulus(x), "k", MOD_I, [-1.5, 1.0 + 2**-52]),
    ("ellipe_modulus:k", lambda x: nm.ellipe_modulus(x), "k", MOD_I, [-1.5, 1.5]),
    ("ellipkinc_modulus:phi", lambda x: nm.ellipkinc_modulus(x, 0.5), "phi", REAL, []),
    ("ellipkinc_modulus:k", lambda x: nm.ellipkinc_modulus(1.0, x), "k", MOD_I, [-1.5, 1.5]),
    ("ellipeinc_modulus:phi", lambda x: nm.ellipeinc_modulus(x, 0.5), "phi", REAL, []),
    ("ellipeinc_modulus:k", lambda x: nm.ellipeinc_modulus(1.0, x), "k", MOD_I, [-1.5, 1.5]),
]

PARAMS = [
    pytest.param(call, name, rng, bad, id=f"{cid}={bad!r}")
    for cid, call, name, rng, extra in CASES
    for bad in NONFINITE + extra
]


def _assert_message(exc: ValueError, name: str, rng: str):
    msg = str(exc)
    assert re.match(rf"{re.escape(name)}\b", msg), f"message does not start with the parameter {name!r}: {msg}"
    assert rng in msg, f"message does not state the range {rng!r} of {name!r}: {msg}"


@pytest.mark.parametrize("call, name, rng, bad", PARAMS)
def test_bad_scalar_raises(call, name, rng, bad):
    with pytest.raises(ValueError) as info:
        call(bad)
    _assert_message(info.value, name, rng)


@pytest.mark.parametrize("call, name, rng, bad", PARAMS)
def test_bad_element_in_array_raises(call, name, rng, bad):
    """One bad element among good ones is enough; good values come from the range."""
    good = 0.25
    with pytest.raises(ValueError) as info:
        call(np.array([good, bad, good]))
    _assert_message(info.value, name, rng)


@pytest.mark.parametrize("call", [lambda: nm.ellipj(1.0), lambda: nm.ellipk(), lambda: nm.ellipe(),
                                  lambda: nm.ellipkinc(1.0), lambda: nm.ellipeinc(1.0)])
def test_missing_parameter_raises(call):
    with pytest.raises(ValueError) as info:
        call()
    msg = str(info.value)
    assert "m (m in [0.0, 1.0])" in msg and "m1 = 1 - m (m1 in [0.0, 1.0])" in msg


@pytest.mark.parametrize("bad", ["abc", 1j, [1.0, "x"]])
def test_non_real_input_raises(bad):
    with pytest.raises(ValueError) as info:
        nm.ellipj(1.0, bad)
    _assert_message(info.value, "m", UNIT)


def test_edges_are_valid():
    """The closed ends of the ranges are accepted (no error) with the documented values."""
    assert nm.ellipj(1.0, 0.0) == (np.sin(1.0), np.cos(1.0), 1.0)
    assert nm.ellipj(1.0, m1=0.0)[0] == np.tanh(1.0)
    assert nm.ellipk(1.0) == math.inf and nm.ellipe(1.0) == 1.0
    assert nm.ellipk_modulus(-1.0) == math.inf and nm.ellipe_modulus(1.0) == 1.0
    assert nm.ellipj_modulus(1.0, 0.0) == (np.sin(1.0), np.cos(1.0), 1.0)
    assert nm.ellipkinc(0.0, m1=0.0) == 0.0


def test_m1_takes_precedence_over_m():
    assert nm.ellipj(2.0, 0.3, m1=1e-20) == nm.ellipj(2.0, m1=1e-20)
    assert nm.ellipk(0.3, m1=1e-20) == nm.ellipk(m1=1e-20)
    assert nm.ellipeinc(2.0, 0.3, m1=1e-20) == nm.ellipeinc(2.0, m1=1e-20)


# --------------------------------------------------------------------------- the fast checks of the generated code
from asymptotics._validate import check_interval, checked, checked_parameter


@pytest.mark.parametrize("bad", [NAN, INF, -INF, -0.5, 2.0])
@pytest.mark.parametrize("shape", ["scalar", "array"])
def test_checked_rejects_with_name_and_range(bad, shape):
    value = bad if shape == "scalar" else np.array([0.5, 0.25, bad, 0.75])
    with pytest.raises(ValueError) as info:
        checked("m1", value, 0.0, 1.0, lo_open=True)
    msg = str(info.value)
    assert msg.startswith("m1 must") and "(0.0, 1.0]" in msg and repr(float(bad)) in msg


def test_checked_returns_float_arrays_and_accepts_edges():
    out = checked("L", [1, 2, 3], 0.0, None, lo_open=True)
    assert out.dtype == np.float64 and out.shape == (3,)
    assert checked("s", np.zeros((0,))).size == 0
    assert checked("m", 0.0, 0.0, 1.0, hi_open=True).shape == ()
    with pytest.raises(ValueError, match=r"m must lie in \[0.0, 1.0\)"):
        checked("m", 1.0, 0.0, 1.0, hi_open=True)


def test_checked_parameter_contract():
    # the one given is exact, the other is 1 - x; the smaller of the two is always exact (Sterbenz)
    m, m1 = checked_parameter(None, np.array([1e-300, 0.25, 1.0]))
    assert m1[0] == 1e-300 and m[0] == 1.0 and m[1] == 0.75 and m[2] == 0.0
    m, m1 = checked_parameter(np.array([1e-12, 0.75]), None)
    assert m[0] == 1e-12 and m1[1] == 0.25
    with pytest.raises(ValueError, match=r"m1 must lie in \(0.0, 1.0\)"):
        checked_parameter(None, 1.0, open_zero=True)
    with pytest.raises(ValueError, match="give the parameter m"):
        checked_parameter(None, None)


def test_check_interval_compares_mpmath_numbers_at_their_precision():
    import mpmath

    with mpmath.workdps(30):
        tiny = mpmath.mpf("1e-400")  # a float would be 0
        assert check_interval("m1", tiny, 0.0, 1.0, lo_open=True) is tiny
        with pytest.raises(ValueError, match="m1 must lie in"):
            check_interval("m1", -tiny, 0.0, 1.0, lo_open=True)
        with pytest.raises(ValueError, match="finite"):
            check_interval("m1", mpmath.inf, 0.0, 1.0)
