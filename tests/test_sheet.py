"""verify.Sheet, the public API in the paper's units, against independent routes.

References: the mpmath quadrature / governing-equation routes of
verify.references.periodic (Delta = int (1 - cos phi), P from Eq. P-hinged,
h = int sin phi), mpmath quadrature of the energy's defining integral, the
mpmath fold inversion of tests/test_dispatch.py, hand conversions of the
units, a brute-force search for the mode of least onset load, and (slow) the
boundary-value solver.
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
from verify import Sheet
from verify.references import periodic as R
from verify.references.certify import certified

EPS = float(np.finfo(float).eps)
TWO_PI = 2 * math.pi


# --------------------------------------------------------------------------- references
def _k_ref(t):
    """k at Delta/L = t: 2 (1 - E/K)(m) = t by mpmath's findroot on its own E, K (ambient precision)."""
    t = mpmath.mpf(t)
    if t == 0:
        return mpmath.mpf(0)
    with mpmath.extradps(int(max(0, -math.log10(float(t)))) + 5):  # 1 - E/K cancels log10(1/t) digits
        m = mpmath.findroot(lambda mm: 2 * (1 - mpmath.ellipe(mm) / mpmath.ellipk(mm)) - t, t * (1 - t / 8))
    return mpmath.sqrt(m)


def _P_ref(k, L, n):
    """P of Eq. (P-hinged) read off the governing equation (numerical derivatives), at the ambient precision."""
    return R.load_hinged(R.PeriodicState(k, L, n))


def _E_ref(k, L, n):
    """E = (1/2) int (phi'^2 + h^2 cos phi) ds by quadrature of the pendulum solution in mpmath's Jacobi functions:
    phi = 2 asin(k sn u), phi' = 2 k q cn u (its derivative), h = -(2k/q) cn u (Eq. profile-period), u = q s + eps K."""
    stt = R.PeriodicState(k, L, n)

    def f(s):
        cn = mpmath.ellipfun("cn", stt.q * s + stt.shift, m=stt.m)
        h = -(2 * stt.k / stt.q) * cn
        return ((2 * stt.k * stt.q * cn) ** 2 + h * h * mpmath.cos(stt.phi(s))) / 2

    return mpmath.quad(f, [-stt.L / 2 + j * stt.L / n for j in range(n + 1)])


# --------------------------------------------------------------------------- units
def test_units_by_hand():
    # L/lambda = 10.5: L = 21 pi (lambda = 2 pi), n = N = 21; Delta/lambda = 0.525 is Delta = 1.05 pi, Delta/L = 0.05.
    # Then q = 2 n K/L = 2K/pi, P = q^2 + (1 - 2k^2)/q^2, A/lambda = (2k/q)/(2 pi) = k/(2K), E/lambda from E.
    s = Sheet(10.5)
    w = s.wrinkle(0.525)
    assert s.n == w.n == 21 and s.L_over_lambda == 10.5
    with mpmath.workdps(30):
        k = _k_ref(mpmath.mpf("0.05"))
        K = mpmath.ellipk(k**2)
        q = 2 * K / mpmath.pi
        P = q**2 + (1 - 2 * k**2) / q**2
        A = k / (2 * K)
    rtol, atol = tol("P(Delta)", "periodic", "generated")
    kappa = (float(q) ** 2 + 1) / float(P)  # the size of P's terms over P
    assert abs(w.P - float(P)) <= rtol * kappa * float(P), report_bad({"Delta/L": 0.05}, w.P, float(P), rtol * kappa, 0)
    assert abs(w.amplitude_over_lambda - float(A)) <= 8 * EPS * float(A)
    assert abs(w.k - float(k)) <= tol("k(Delta)", "periodic", "generated")[0] * float(k)
    # the fold threshold Delta_F = 4 pi^2/L is lambda/L in units of lambda; P_F = 2 - 8 pi^2/L^2 = 2 - 2 (lambda/L)^2
    assert s.Delta_F_over_lambda == 1 / 10.5
    f = s.fold(1 / 10.5)
    assert abs(f.P - (2 - 2 / 10.5**2)) <= 8 * EPS * 2 and f.m == 0.0
    # x at the end is (L - Delta)/2 over lambda: (10.5 - 0.525)/2
    x, h = w.profile(5.25)
    rx, ax = tol("x", "periodic", "float64")
    _, ah = tol("profile", "periodic", "generated")
    u = 21 * float(mpmath.ellipk(w.k**2))  # q L/2: the generated profile's bound is per unit A (1 + |u|)
    assert abs(x - 4.9875) <= rx * 4.9875 + ax * 10.5 and abs(h) <= ah * w.amplitude_over_lambda * (1 + u)


# --------------------------------------------------------------------------- broadcasting
def test_scalars_give_floats():
    w = Sheet(3.5).wrinkle(0.2)
    for name in ("P", "k", "energy", "amplitude_over_lambda"):
        assert type(getattr(w, name)) is float, name
    assert type(w.n) is int and w.mode_changes is False
    x, h = w.profile(0.3)
    assert type(x) is float and type(h) is float


@pytest.mark.parametrize("D", [[0.05, 0.2, 1.0], np.array([[0.05], [0.2]]), np.linspace(0.01, 2.5, 12).reshape(3, 4)])
def test_arrays_keep_their_shape_and_equal_the_elements(D):
    s = Sheet(3.5)
    w = s.wrinkle(D)
    shape = np.shape(D)
    rtol = tol("P(Delta)", "periodic", "generated")[0]
    for name in ("P", "k", "energy", "amplitude_over_lambda", "n"):
        v = getattr(w, name)
        assert isinstance(v, np.ndarray) and v.shape == shape, name
    flat = np.ravel(D)
    for i, d in enumerate(flat):
        one = s.wrinkle(float(d))
        # the Newton inversion runs on the whole array: elements agree to a few ulp (not bit for bit)
        for name in ("P", "k", "energy", "amplitude_over_lambda"):
            a, b = np.ravel(getattr(w, name))[i], getattr(one, name)
            assert abs(a - b) <= 4 * rtol * abs(b), (name, d, a, b)
    x, h = w.profile(0.5)
    assert x.shape == h.shape == shape
    x2, h2 = s.wrinkle(0.2).profile([[0.1, -0.2, 0.3]])
    assert x2.shape == h2.shape == (1, 3)


def test_family_of_lengths_reports_the_change_of_mode():
    # L/lambda = 3.5 and 3.7 (L/pi = 7, 7.4 < sqrt(56)): n = 7; 3.8 (L/pi = 7.6 > sqrt(56) = 7.48): n = 8
    s = Sheet([3.5, 3.7, 3.8])
    w = s.wrinkle(0.1)
    assert w.n.tolist() == [7, 7, 8] and w.mode_changes
    assert not Sheet([3.5, 3.7]).wrinkle(0.1).mode_changes
    for r, P in zip((3.5, 3.7, 3.8), w.P):
        assert abs(P - Sheet(r).wrinkle(0.1).P) <= 4 * tol("P(Delta)", "periodic", "generated")[0] * abs(P)
    x, h = w.profile(0.0)
    assert x.shape == (3,)


# --------------------------------------------------------------------------- the mode rule
def _onset_mode_brute_force(L):
    """argmin over n of the onset load (n pi/L)^2 + (L/(n pi))^2 (Eq. p-periodic at k = 0), by scanning n, in mpmath."""
    with mpmath.workdps(40):
        Lm = mpmath.mpf(L)
        return min(range(1, int(L) + 3), key=lambda n: ((n * mpmath.pi / Lm) ** 2 + (Lm / (n * mpmath.pi)) ** 2, n))


def test_mode_rule_is_shared_at_the_reported_point():
    # L/lambda = 10.5, Delta/L = 0.05: the branch born at onset keeps n = 21 (the mode of least P there is 20)
    from verify.bvp.figures import periodic_mode
    from verify.dispatch import dispatch
    from verify.scenes import _compute as C

    L = 21 * math.pi
    w = Sheet(10.5).wrinkle(0.525)
    st_ = W.periodic_state(0.05 * L, L)
    assert w.n == st_.n == W.primary_mode(L) == periodic_mode(L)[0] == _onset_mode_brute_force(L) == 21
    assert W.optimal_mode(w.k, L) == 20  # the other question: least P at this k
    c = dispatch("periodic P(Delta/L)", {"delta": [0.05], "L": L}, 1e-14)
    Ps, _, _ = C.periodic_load(L, np.array([0.05 * L]), 1e-14)
    A, _, _ = C.periodic_amplitude(L, np.array([0.05 * L]))
    rtol = tol("P(Delta)", "periodic", "generated")[0]
    for other in (float(c.values[0]), float(Ps[0]), st_.P):
        assert abs(w.P - other) <= 4 * rtol * abs(other), (w.P, other)
    assert abs(w.amplitude_over_lambda * TWO_PI - A[0]) <= 4 * rtol * A[0]
    assert abs(st_.P - 1.8984) > 1e-3  # not the n = 20 value the report saw


@given(st.floats(min_value=0.2, max_value=60.0))
@example(10.5)
@example(math.sqrt(56) / 2)  # L/pi = sqrt(7 * 8): the tie between n = 7 and 8, to the smaller
@example(0.5 * math.sqrt(2))  # L/pi = sqrt(2): n = 1 and 2 tie
def test_mode_rule_at_random_lengths(r):
    from verify.bvp.figures import periodic_mode

    L = r * TWO_PI
    n = Sheet(r).n
    want = _onset_mode_brute_force(L)
    x = L / math.pi
    j = max(1, math.floor(x))
    if abs(x * x - j * (j + 1)) > 1e-9 * x * x:
        assert n == want, (r, n, want)  # away from a tie (where the rounding of L decides): the scan's mode
    else:
        assert n in (j, j + 1)
    assert n == W.primary_mode(L) == W.periodic_state(0.01 * L, L).n == Sheet(r).wrinkle(0.01 * r).n
    if r >= 1:  # bvp.figures takes lengths >= lambda
        assert periodic_mode(L)[0] == n


@given(st.integers(min_value=1, max_value=200))
def test_mode_rule_at_commensurate_lengths_matches_dispatch(N):
    from verify.dispatch import dispatch

    L = N * math.pi
    assert Sheet(N / 2).n == N
    c = dispatch("periodic P(Delta/L)", {"delta": [0.03], "L": L}, 1e-13)  # n = N, the commensurate load
    w = Sheet(N / 2).wrinkle(0.03 * N / 2)
    assert abs(w.P - float(c.values[0])) <= 4 * tol("P(Delta)", "periodic", "generated")[0] * abs(w.P)


# --------------------------------------------------------------------------- independent routes
@pytest.mark.parametrize("r, dl", [(1.5, 1e-4), (1.5, 0.6), (3.5, 0.07), (3.5, 1.5), (2.2, 0.8), (5.5, 0.4)])
def test_wrinkle_against_mpmath_quadrature_and_the_governing_equation(r, dl):
    w = Sheet(r).wrinkle(dl)
    L = r * TWO_PI
    n = w.n
    # k: Delta = int (1 - cos phi) ds at the returned k, certified at two precisions, is the Delta asked for
    Dq = certified(lambda: R.delta_quadrature(R.PeriodicState(w.k, L, n)), dps=25).value
    rk = tol("k(Delta)", "periodic", "generated")[0]
    # dDelta/dk k/Delta = 2 near k = 0 and grows with k; 4 covers k <= 0.8 (Delta/L <= 0.33)
    assert abs(float(Dq) / TWO_PI - dl) <= 4 * 2 * rk * dl, (float(Dq) / TWO_PI, dl)
    # P from the governing equation at the modulus of Delta (mpmath's findroot on mpmath's E, K)
    with mpmath.workdps(30):
        k = _k_ref(mpmath.mpf(dl) / mpmath.mpf(r))
    P = certified(_P_ref, k, L, n, dps=25, digits=15).value
    q = 2 * n * float(mpmath.ellipk(k * k)) / L
    kappa = (q * q + 1 / (q * q)) / abs(float(P))
    rtol = tol("P(Delta)", "periodic", "generated")[0]
    assert abs(w.P - float(P)) <= rtol * kappa * abs(float(P)), report_bad({"r": r, "dl": dl}, w.P, float(P), rtol * kappa, 0)
    # energy: quadrature of its defining integral, over lambda
    E = certified(_E_ref, k, L, n, dps=20, digits=14).value / TWO_PI
    re_ = tol("energy", "periodic", "float64")[0]
    assert abs(w.energy - float(E)) <= re_ * abs(float(E)), report_bad({"r": r, "dl": dl}, w.energy, float(E), re_, 0)


@pytest.mark.parametrize("r, dl", [(1.5, 0.6), (3.5, 0.07), (5.0, 3.0), (10.0, 0.5)])
def test_profile_against_quadrature(r, dl):
    # h = int_{-L/2}^s sin(phi) (Eq. param-eq-h), x = int_0^s cos(phi), mpmath quadrature of the pendulum solution
    w = Sheet(r).wrinkle(dl)
    L = r * TWO_PI
    ss = np.array([-r / 2, -0.37 * r, -0.01, 0.0, 0.123 * r, 0.49 * r, r / 2])
    x, h = w.profile(ss)
    with mpmath.workdps(25):
        stt = R.PeriodicState(w.k, L, w.n)
        hr = [float(R.h_quadrature(stt, mpmath.mpf(s) * 2 * mpmath.pi)) / TWO_PI for s in ss]
        xr = [float(mpmath.quad(lambda t: mpmath.cos(stt.phi(t)), [0, mpmath.mpf(s) * 2 * mpmath.pi])) / TWO_PI
              for s in ss]
    rh, ah = tol("profile", "periodic", "generated")
    A = w.amplitude_over_lambda
    u = 2 * w.n * float(mpmath.ellipk(w.k**2)) * (r / 2) / L + 1  # the generated bound is per unit A (1 + |u|)
    assert np.all(np.abs(h - hr) <= rh * np.abs(hr) + ah * A * (1 + u)), report_bad({"s": ss}, h, hr, rh, ah * A * (1 + u))
    rx, ax = tol("x", "periodic", "float64")
    assert np.all(np.abs(x - xr) <= rx * np.abs(xr) + ax * r), report_bad({"s": ss}, x, xr, rx, ax * r)


def test_fold_envelope_against_the_mpmath_inversion():
    from tests.test_dispatch import _cert, _ref_fold_P_of_delta
    from verify.dispatch import _weak_f64

    r = 10.5
    L = r * TWO_PI
    dl = np.array([1 / r * (1 + 1e-6), 0.1, 0.3, 2.0, 8.0])
    f = Sheet(r).fold(dl)
    assert f.P.shape == dl.shape
    D = dl * TWO_PI
    want = np.array([float(_cert(_ref_fold_P_of_delta, d, L)) for d in D])
    # the bound the dispatcher states for the generated float64 route Sheet.fold takes (8 eps times the
    # condition of P(Delta), tests/tolerances.py "fold m(Delta)" and "fold P")
    _, bound = _weak_f64({"Delta": D, "L": L})
    assert np.all(np.abs(f.P - want) <= bound * np.abs(want)), report_bad({"Delta/lambda": dl}, f.P, want, bound, 0)
    # the central deflection against the generated profile at s = 0 (same route) is the amplitude
    assert np.allclose(np.abs(f.h_over_lambda(0.0)), f.amplitude_over_lambda, rtol=4 * EPS, atol=0)


# --------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("call, pattern", [
    (lambda: Sheet(10.5).wrinkle(10.5), r"^Delta_over_lambda must lie in \[0, 8.9108409\) for L_over_lambda = 10.5 \(beyond Delta/L = 0.84865151 .*touches itself"),
    (lambda: Sheet(10.5).wrinkle(0.999999 * 10.5), r"^Delta_over_lambda must lie in \[0, 8.9108409\)"),
    (lambda: Sheet(0.9).wrinkle(0.9), r"^Delta_over_lambda must lie in \[0, 0.9\) for L_over_lambda = 0.9 \(Delta < L"),
    (lambda: Sheet(3.5).wrinkle(-0.1), r"^Delta_over_lambda must lie in \[0, 2.9702803\), got -0.1$"),
    (lambda: Sheet(3.5).wrinkle(float("nan")), r"^Delta_over_lambda must be finite and lie in \[0, 2.9702803\), got nan$"),
    (lambda: Sheet(3.5).wrinkle("0.3"), r"^Delta_over_lambda must be a real number in \[0, 2.9702803\), got '0.3'$"),
    (lambda: Sheet(3.5).wrinkle(True), r"^Delta_over_lambda must be a real number in \[0, 2.9702803\), got True$"),
    (lambda: Sheet([3.5, 1.0]).wrinkle(-1), r"^Delta_over_lambda must lie in \[0, Delta_max\), Delta_max = 0.84865 L"),
    (lambda: Sheet(3.5).wrinkle([0.1, "x"]), r"^Delta_over_lambda must be a real number"),
    (lambda: Sheet(-1.0), r"^L_over_lambda must lie in \(0.0, inf\), got -1.0$"),
    (lambda: Sheet("3.5"), r"^L_over_lambda must be a real number in \(0.0, inf\), got '3.5'$"),
    (lambda: Sheet(False), r"^L_over_lambda must be a real number in \(0.0, inf\), got False$"),
    (lambda: Sheet(float("inf")), r"^L_over_lambda must be finite"),
    (lambda: Sheet(3.5, model="fluid-clamped").wrinkle(0.1),
     r"^model 'fluid-clamped': Sheet.wrinkle is the exact wrinkle of the paper's sheet .* no exact family"),
    (lambda: Sheet(3.5, model="winkler-hinged").fold(0.8, method="full"),
     r"^model 'winkler-hinged': Sheet.fold\(method='full'\) is the paper's sheet's"),
    (lambda: Sheet(3.5, model="winkler-hinged").fold(0.5),
     r"^Delta_over_lambda must lie in \[Delta_F/lambda, L/lambda\) = \[0.57142857, 3.5\) on the fold branch of "
     r"model 'winkler-hinged'"),
    (lambda: Sheet(3.5, model="fluid-clamped").fold(0.5), r"^model 'fluid-clamped': no envelope fold branch: .*dirichlet"),
    (lambda: Sheet(3.5, model="elastica"), r"^model 'elastica' has no foundation, hence no lambda for L_over_lambda"),
    (lambda: Sheet(3.5, model="fluid-clamped").Delta_F_over_lambda,
     r"^model 'fluid-clamped': no envelope threshold of the symmetric fold: .* dirichlet"),
    (lambda: Sheet(3.5, model="nonsense"), r"^model must be one of fluid-hinged, .*got 'nonsense'$"),
    (lambda: Sheet(3.5, model=None), r"^model must be a model name, a \.toml file or a SheetModel, got None$"),
    (lambda: Sheet(3.5).wrinkle(0.2).profile(1.8), r"^s_over_lambda must lie in \[-L_over_lambda/2, L_over_lambda/2\] = \[-1.75, 1.75\] .* got 1.8$"),
    (lambda: Sheet(3.5).wrinkle(0.2).profile("0"), r"^s_over_lambda must be a real number"),
    (lambda: Sheet(3.5).fold(0.5, method="exact"), r"^method must be one of \('envelope', 'full'\), got 'exact'$"),
    (lambda: Sheet(10.0).fold(0.5), r"^L_over_lambda must be N/2 with N odd .* got L_over_lambda = 10.0$"),
    (lambda: Sheet(3.2).fold(0.5, method="full"), r"^L_over_lambda must be N/2 with N odd .* got L_over_lambda = 3.2$"),
    (lambda: Sheet([3.5, 4.0]).fold(0.5), r"^L_over_lambda must be N/2 with N odd .* got L_over_lambda = 4.0$"),
    (lambda: Sheet(3.5).fold(0.2), r"^Delta_over_lambda must lie in \[lambda/L, L/lambda\) = \[0.28571429, 3.5\) .* got 0.2$"),
    (lambda: Sheet(3.5).fold(3.5), r"^Delta_over_lambda must lie in \[lambda/L, L/lambda\) = \[0.28571429, 3.5\) .* got 3.5$"),
    (lambda: Sheet(3.5).fold("1"), r"^Delta_over_lambda must be a real number in \[lambda/L, L/lambda\) = \[0.28571429, 3.5\), got '1'$"),
    (lambda: Sheet(3.5).fold(float("nan")), r"^Delta_over_lambda must be finite and lie in \[lambda/L, L/lambda\) = \[0.28571429"),
    (lambda: Sheet([1.5, 2.5]).solve(0.1), r"^solve takes one sheet: L_over_lambda must be one number"),
    (lambda: Sheet(30.5).solve(0.1), r"^solve needs L_over_lambda in \[1.0, 25.0\] \(the solver's range\), got 30.5$"),
    (lambda: Sheet(1.5).solve(0.0), r"^Delta_over_lambda must lie in \(0.0, 1.5\), got 0.0$"),
    (lambda: Sheet(1.5).solve(1.5), r"^Delta_over_lambda must lie in \(0.0, 1.5\), got 1.5$"),
    (lambda: Sheet([1.5, 2.5]).transitions(), r"^transitions takes one sheet"),
])
def test_bad_input_names_the_argument_and_its_range(call, pattern):
    with pytest.raises(ValueError, match=pattern):
        call()


def test_messages_print_plain_numbers():
    with pytest.raises(ValueError) as err:
        W.periodic_state(np.float64(3.0), np.float64(2.0))
    assert "np.float64" not in str(err.value) and "got Delta = 3.0 with L = 2.0" in str(err.value)
    with pytest.raises(ValueError) as err:
        Sheet(np.float64(3.5)).wrinkle(np.array([0.1, np.float64(9.0)]))
    assert "np.float64" not in str(err.value) and "got 9.0" in str(err.value)


def test_the_models_come_from_the_registry(tmp_path):
    from asymptotics.model import FLUID_HINGED

    assert Sheet(3.5).model == "fluid-hinged" and Sheet(3.5).sheet is FLUID_HINGED
    f = tmp_path / "copy.toml"
    f.write_text(FLUID_HINGED.text())
    assert Sheet(3.5, model=str(f)).sheet == FLUID_HINGED  # a TOML copy of the paper's model is the same model


def test_another_model_through_the_sheet():
    """A Winkler sheet (foundation h^2/2) through Sheet.solve: the engine's law and P = dE/dDelta, in lambda units.

    Expected values: the flat state's onset load from the characteristic determinant at mpmath precision
    (verify.references.onset, P = 2 for L = 3 pi, the mode q = 1 fitting exactly) and the engine's uniform
    wrinkle slope dP/d(Delta/L) = -4/(A^2 k_c^2) = -1 (A = 2: asymptotics.multiscale); the energy's
    derivative by central differences of the solver's own energies.
    """
    from asymptotics.model import builtin
    from verify.references.onset import onset_loads

    s = Sheet(1.5, model="winkler-hinged")
    assert s.model == "winkler-hinged" and s.n is None
    P_on = float(onset_loads(builtin("winkler-hinged"), L=3 * math.pi, count=1)[0].P)
    D = 1.5e-3  # Delta/L = 1e-3: the law's next term is O((Delta/L)^2)
    st = s.solve([D - 1e-4, D, D + 1e-4])
    assert st.branch == "primary" and st.n is None and np.all(st.index == 0)
    assert abs(st.P[1] - (P_on - D / 1.5)) < 1e-5
    dE = (st.energy[2] - st.energy[0]) / 2e-4
    assert abs(dE - st.P[1]) < 1e-6 * abs(st.P[1])
    # the engine's threshold for this model (python -m asymptotics thresholds --model winkler-hinged: 2 l), read
    # through the property; its error against the certified points is tests/test_primary_singular.py's
    assert s.Delta_F_over_lambda == pytest.approx(2 / 1.5, rel=1e-15)


def test_another_models_envelope_fold_is_its_generated_code(tmp_path, monkeypatch):
    """Sheet(model="winkler-hinged").fold: the model's own generated fold module (asymptotics.codegen, generated on
    first use into the cache folder).  Expected values: the paper's fold branch under the scaling of the Winkler
    envelope (H'^2 + H^2/4 - H^4/32: the paper's under H -> sqrt 2 H), P the paper's at Delta/2 and the central
    deflection sqrt 2 times the paper's there (tests/test_codegen_model.py checks the same on the modules)."""
    monkeypatch.setenv("WRINKLES_FOLDS_CACHE", str(tmp_path))
    w = Sheet(10.5, model="winkler-hinged")
    D = np.array([2 / 10.5, 0.5, 1.0, 3.0])
    f = w.fold(D)
    p = Sheet(10.5).fold(D / 2)
    assert f.model == "winkler-hinged" and np.all(f.P == f.P)
    assert np.max(np.abs(f.P / p.P - 1)) <= 16 * EPS
    assert np.max(np.abs(f.amplitude_over_lambda / (math.sqrt(2) * p.amplitude_over_lambda) - 1)) <= 16 * EPS
    s = np.linspace(-5.25, 5.25, 11)
    h, hp = w.fold(1.0).h_over_lambda(s), Sheet(10.5).fold(0.5).h_over_lambda(s)
    assert np.max(np.abs(h - math.sqrt(2) * hp)) <= 16 * EPS * np.max(np.abs(h))
    assert any(tmp_path.iterdir())  # the generated package went to the cache folder


# --------------------------------------------------------------------------- self-contact
def test_self_contact_modulus_against_mpmath_and_a_crossing_search():
    from scipy.spatial import cKDTree

    from verify.bvp.figures import _segments_cross

    kc = W.self_contact_modulus()
    with mpmath.workdps(30):  # the same condition in mpmath's own incomplete integrals
        def g(k):
            ph = mpmath.asin(1 / (mpmath.sqrt(2) * k))
            m = k * k
            return 2 * mpmath.ellipe(ph, m) - mpmath.ellipf(ph, m) - (4 * mpmath.ellipe(m) - 2 * mpmath.ellipk(m))

        ref = mpmath.findroot(g, (mpmath.mpf("0.8"), mpmath.mpf("0.9")), solver="anderson")
    assert abs(kc - float(ref)) <= 4 * EPS

    # independently: does the sampled profile (x, h) of 7 half-waves cross itself just below / above k_c?
    # (the scenes' profile, whose x(s) unwraps am(u) along the grid: Sheet refuses states beyond contact)
    from verify.scenes._compute import periodic_profile

    def crosses(k):
        L = 7 * math.pi
        pr = periodic_profile(L, float(W.delta_over_L(k)) * L, 40001)
        pts, sg = np.c_[pr["x"], pr["h"]], pr["s"]
        pairs = cKDTree(pts).query_pairs(0.05, output_type="ndarray")
        pairs = pairs[np.abs(sg[pairs[:, 0]] - sg[pairs[:, 1]]) > 2.0]
        i, j = pairs[:, 0], pairs[:, 1]
        ok = (i + 1 < len(sg)) & (j + 1 < len(sg))
        return bool(np.any(_segments_cross(pts[i[ok]], pts[i[ok] + 1], pts[j[ok]], pts[j[ok] + 1])))

    assert not crosses(kc * (1 - 1e-3)) and crosses(kc * (1 + 1e-3))
    # periodic_state flags it, Sheet refuses it
    L = 3.5 * TWO_PI
    assert W.periodic_state(0.999999 * L, L).self_contact is True
    assert W.periodic_state(0.5 * L, L).self_contact is False
    assert W.periodic_state(0.9 * 2 * TWO_PI, 2 * TWO_PI, n=2).self_contact is False  # n <= 2: never


# --------------------------------------------------------------------------- the solver routes (slow)
@pytest.mark.slow
def test_solve_on_the_primary_branch_against_the_exact_wrinkle():
    s = Sheet(1.5)
    dl = [0.05, 0.12, 0.3]
    st_ = s.solve(dl)
    w = s.wrinkle(dl)
    assert st_.P.shape == (3,) and st_.branch.startswith("primary") and st_.n == w.n[0] == 3
    # below and beyond the first singular point the branch is the exact wrinkle (it is followed, not switched)
    _, atol = tol("P", "sheet-solve", "float64")
    assert np.all(np.abs(st_.P - w.P) <= atol), report_bad({"dl": dl}, st_.P, w.P, 0, atol)
    assert np.all(np.abs(st_.energy - w.energy) <= atol), report_bad({"dl": dl}, st_.energy, w.energy, 0, atol)
    _, ah = tol("max|h|", "sheet-solve", "float64")
    assert np.all(np.abs(st_.max_deflection_over_lambda - w.amplitude_over_lambda) <= ah)
    assert np.all(st_.s_of_max_deflection_over_lambda == 0.0)  # n odd: symmetric, the largest deflection at the centre
    # the exact first singular point (verify.references.singular): index 0 below it, 1 above
    from verify.references.singular import singular_points

    first = float(singular_points(1.5, 0.2, dps=25).points[0].Delta_over_lambda)
    assert dl[1] < first < dl[2]
    assert st_.index.tolist() == [0, 0, 1]
    one = s.solve(0.12)
    assert type(one.P) is float and abs(one.P - st_.P[1]) <= atol


@pytest.mark.slow
def test_fold_full_against_its_own_energy_and_the_envelope():
    s = Sheet(1.5)
    f = s.fold([0.64, 0.645, 0.65, 0.66], method="full")  # one continuation (to Delta/lambda = 0.7), shared
    assert f.branch == "symmetric fold" and f.P.shape == (4,)
    # P is the multiplier of the constraint: P = dE/dDelta, by a centred difference of the solver's own energies
    dEdD = (f.energy[2] - f.energy[0]) / (0.65 - 0.64)
    # the difference's error is (h^2/6) |d^3E/dDelta^3|, h = 0.005, |d^2P/dDelta^2| < 10 from the four points: below 1e-4
    assert abs(dEdD - f.P[1]) <= 1e-4, (dEdD, f.P[1])
    # the envelope is the same branch to O((lambda/L)^2) = 0.44: P agrees to that order, not better
    env = s.fold(0.67)
    assert abs(env.P - f.P[3]) <= (1 / 1.5) ** 2
    assert np.all(f.s_of_max_deflection_over_lambda == 0.0) and np.all(f.index >= 0)
    # below the even point (Delta/lambda = 0.634 on this grid) there is no fold branch
    with pytest.raises(ValueError, match=r"^Delta_over_lambda must lie in \[0.634\d*, 0.66\d*\] on the symmetric fold"):
        s.fold([0.62, 0.65], method="full")


def test_transitions_wraps_the_command_in_the_same_units():
    from verify.transitions import transitions

    s = Sheet(1.5)
    got = s.transitions(n_branches=0)
    want = transitions(1.5, None, n_branches=0)
    assert got["mode_n"] == want["mode_n"] == s.n == 3  # the exact route's mode is the shared rule's
    assert [p["Delta_over_lambda_exact"] for p in got["singular_points"]] == \
        [p["Delta_over_lambda_exact"] for p in want["singular_points"]]
    assert got["paper_estimate"]["Delta_F_over_lambda"] == s.Delta_F_over_lambda
