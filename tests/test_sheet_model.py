"""The model as data: SheetModel, its text form, the whitelist parser, and every stage taking the model.

Independent routes: the small-amplitude law of each model's wrinkle is
checked against a shooting solution of the Euler-Lagrange equations typed
here by hand from the energy (not derived by the toolkit), integrated by
SciPy; the envelope's end conditions against a direct evaluation of the
ansatz at the end; no silent fallback by breaking the engine.
"""

from __future__ import annotations

import builtins

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

from asymptotics import model as M
from asymptotics import model_text as T
from asymptotics import multiscale as MS

HINGED = ("fluid-hinged", "winkler-hinged")


# --------------------------------------------------------------------------- the model object
@pytest.mark.parametrize("name", list(M.BUILTIN))
def test_text_form_round_trips(name):
    m = M.BUILTIN[name]
    back = T.loads(m.text())
    assert back == m and hash(back) == hash(m) and back.key == m.key
    assert back.text() == m.text()


def test_toml_copy_of_builtin_gives_identical_outputs(tmp_path):
    f = tmp_path / "copy.toml"
    f.write_text(M.FLUID_HINGED.text().replace('name = "fluid-hinged"', 'name = "fluid-hinged"'))
    copy = T.resolve(str(f))
    assert copy == M.FLUID_HINGED
    # the same object as a cache key: every stage returns the very same results
    assert M.governing(copy) is M.governing(M.FLUID_HINGED)
    assert MS.envelope_density(copy) == MS.envelope_density()
    assert M.derive(copy) is M.derive()


def test_model_is_immutable_and_hashable():
    m = M.FLUID_HINGED
    with pytest.raises(AttributeError):
        m.name = "other"
    assert {m: 1}[M.BUILTIN["fluid-hinged"]] == 1
    assert m != M.BUILTIN["fluid-clamped"]


def test_parameters_enter_the_energy():
    m = T.loads('energy = "dphi**2/2 + kf*h**2/2"\nleft = "hinged"\nright = "hinged"\n[parameters]\nkf = 2',
                name="stiff")
    assert m.bound_energy == M.ENERGY_SYMBOLS["dphi"] ** 2 / 2 + M.ENERGY_SYMBOLS["h"] ** 2
    m3 = T.resolve(m, {"kf": 3})
    assert dict(m3.parameters)["kf"] == 3 and m3 != m
    with pytest.raises(ValueError, match="has no parameters"):
        T.resolve(m, {"kg": 1})


# --------------------------------------------------------------------------- the parser
@pytest.mark.parametrize(
    ("text", "field"),
    [
        ('energy = "dphi**2 + __import__(\'os\').getcwd()"\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "dphi**2 + (lambda x: x)(1)"\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "dphi.conjugate()"\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "dphi**2 + [1][0]"\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "dphi**2 + x"\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "dphi**2 if h else h"\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "dphi**2"\nleft = "pinned"\nright = "hinged"', "left"),
        ('energy = "dphi**2"\nleft = "hinged"\nright = ["h"]', "right"),
        ('energy = "dphi**2"\nleft = "hinged"\nright = ["h", "open(1)"]', "right[1]"),
        ('energy = "dphi**2"\nleft = "hinged"', "right"),
        ('energy = "dphi**2"\nleft = "hinged"\nright = "hinged"\n[parameters]\nh = 1', "parameters"),
        ('energy = "dphi**2"\nleft = "hinged"\nright = "hinged"\ncolour = 1', "colour"),
        ('energy = 3\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "dphi**(2**100)"\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "dphi**2 +"\nleft = "hinged"\nright = "hinged"', "energy"),
        ('energy = "h**2"\nleft = "hinged"\nright = "hinged"', "bending"),
        ('energy = "dphi**2"\nleft = "hinged"\nright = "hinged"\n[parameters]\nkf = "sin"', "parameters.kf"),
    ],
)
def test_malformed_model_is_a_clear_error_naming_the_field(text, field):
    with pytest.raises(ValueError, match=field.replace("[", r"\[").replace("]", r"\]")):
        T.loads(text, name="bad")


def test_text_that_looks_like_code_is_never_run(monkeypatch, tmp_path):
    """Parsing never evaluates: eval, exec, compile's exec mode, sympify and parse_expr are booby-trapped."""
    import sympy.parsing.sympy_parser as spp

    def trap(*a, **k):
        raise AssertionError("user text reached an evaluator")

    for mod, name in ((builtins, "eval"), (builtins, "exec"), (sp, "sympify"), (spp, "parse_expr")):
        monkeypatch.setattr(mod, name, trap)
    marker = tmp_path / "ran"
    payload = f"__import__('pathlib').Path({str(marker)!r}).touch()"
    with pytest.raises(ValueError, match="only sin, cos, exp, sqrt may be called"):
        T.parse_expression(f"dphi**2 + {payload}", dict(M.ENERGY_SYMBOLS), "energy")
    assert not marker.exists()
    # a valid formula still parses with the evaluators trapped
    got = T.parse_expression("dphi**2/2 + h**2*cos(phi)/2", dict(M.ENERGY_SYMBOLS), "energy")
    assert got == M.FLUID_HINGED.energy


def test_parser_builds_exact_numbers():
    x = sp.Symbol("x")
    assert T.parse_expression("0.1*x", {"x": x}, "f") == sp.Rational(1, 10) * x
    assert T.parse_expression("-x**2 + sqrt(2)*exp(x)", {"x": x}, "f") == -x**2 + sp.sqrt(2) * sp.exp(x)


# --------------------------------------------------------------------------- governing equations
def test_first_order_system_of_the_paper_matches_eq_motion():
    """governing() (from the model) against the Sec. II chain's eq-motion, two derivations of one system."""
    g = M.governing()
    d = M.derive()
    J = M.JET
    s, phi, h = M.s, M.phi, M.h
    Qf = sp.Function("Q", real=True)(s)
    to_fields = {J["ddphi"]: phi.diff(s, 2), J["dphi"]: phi.diff(s), J["phi"]: phi, J["h"]: h, J["Q"]: Qf}
    assert sp.simplify(g.F_phi.xreplace(to_fields) - d.eq_motion.subs(M.Q, Qf)) == 0
    # and SymPy's own Euler-Lagrange equation for h, h cos(phi) - Q' = 0, is -F_Q
    el_h = [e for e in d.euler_lagrange if e.lhs.has(Qf.diff(s)) or e.rhs.has(Qf.diff(s))][0]
    assert sp.simplify((el_h.lhs - el_h.rhs) + g.F_Q.xreplace(to_fields | {J["dQ"]: Qf.diff(s)})) == 0
    assert g.ends["left"] == (J["h"], J["dphi"])  # hinged: h = 0 and the moment phi' = 0
    # the end load of a hinged end is Eq. (P-hinged)
    assert sp.simplify(g.P_end["right"] - d.P_hinged) == 0


@pytest.mark.parametrize("name", ["fluid-clamped", "winkler-clamped"])
def test_clamped_ends_impose_phi_and_h(name):
    J = M.JET
    assert M.governing(M.BUILTIN[name]).ends["right"] == (J["h"], J["phi"])


def test_free_end_takes_both_natural_conditions():
    m = M.BUILTIN["elastica"].with_ends("clamped", "free")
    J = M.JET
    assert M.governing(m).ends == {"left": (J["h"], J["phi"]), "right": (J["dphi"], J["Q"])}


# --------------------------------------------------------------------------- the engine, per model
def _shoot_wrinkle(dedh_over_h, A):
    """P and Delta/L of the hinged wrinkle of amplitude A at L = N pi by shooting (SciPy), typed by hand.

    The system phi'' = -P sin(phi) - Q cos(phi) - de/dphi-terms, h' = sin(phi),
    Q' = de/dh, with the foundation energy typed here; symmetric about a crest
    (phi = Q = 0, h = A at s = 0) with a node at s = pi/2 (h = 0, phi' = 0).
    """
    def rhs(s, y, P):
        phi, w, h, Q = y
        dphi_term, dQ = dedh_over_h(phi, h)
        return [w, -(P + dphi_term) * np.sin(phi) - Q * np.cos(phi), np.sin(phi), dQ]

    def miss(z):
        w0, P = z
        sol = solve_ivp(rhs, (0, np.pi / 2), [0.0, w0, A, 0.0], args=(P,), rtol=1e-12, atol=1e-14)
        return [sol.y[2, -1], sol.y[1, -1]]

    w0, P = fsolve(miss, [-A, 2.0], xtol=1e-13)
    sol = solve_ivp(lambda s, y: rhs(s, y[:4], P) + [1 - np.cos(y[0])], (0, np.pi / 2), [0.0, w0, A, 0.0, 0.0],
                    rtol=1e-12, atol=1e-14)
    return P, sol.y[4, -1] / (np.pi / 2)


# de/dphi contribution to the phi equation (as a factor of sin phi) and de/dh, typed from each energy
_FOUNDATIONS = {
    "fluid-hinged": lambda phi, h: (h * h / 2, h * np.cos(phi)),  # e = h^2 cos(phi)/2
    "winkler-hinged": lambda phi, h: (0.0, h),  # e = h^2/2
}


@pytest.mark.parametrize("name", HINGED)
def test_small_amplitude_law_against_shooting(name):
    """2 - P = (4/H_W^2) Delta/L at leading order; the shooting slope converges to it like Delta/L."""
    lo = MS.leading_order(M.BUILTIN[name])
    assert lo.P_W == 2 and lo.k_c == 1
    # Delta/L = eps^2 H_W^2/4 on the wrinkle (h = eps H_W cos s) and 2 - P = eps^2
    slope = float(4 / lo.wrinkle_amplitude**2)
    errs = []
    for A in (0.04, 0.02):
        P, dl = _shoot_wrinkle(_FOUNDATIONS[name], A)
        errs.append(abs((2 - P) / dl - slope))
    # the first omitted term is O(Delta/L) = O(A^2): halving A divides the error by ~4
    assert errs[1] < errs[0] / 3
    assert errs[1] < 5 * 0.02**2 * slope


def test_winkler_envelope_density():
    # shooting (above) fixes H_W = 2; the engine's density is H'^2 + H^2/4 - H^4/32, whose constant root is 2
    d = MS.envelope_density(M.BUILTIN["winkler-hinged"])
    assert d.as_tuple() == (1, sp.Rational(1, 4), sp.Rational(1, 32))
    assert MS.leading_order(M.BUILTIN["winkler-hinged"]).wrinkle_amplitude == 2


def test_elastica_has_no_wrinkle():
    with pytest.raises(ValueError, match="has no wrinkle"):
        MS.leading_order(M.BUILTIN["elastica"])


@pytest.mark.parametrize(("name", "kind"), [("fluid-hinged", "neumann"), ("winkler-hinged", "neumann"),
                                            ("fluid-clamped", "dirichlet"), ("winkler-clamped", "dirichlet")])
def test_envelope_end_conditions_are_derived_from_the_ends(name, kind):
    r = MS.envelope_end_conditions(M.BUILTIN[name])
    assert r["kind"] == kind
    # hinged: the engine's condition agrees with the old hand derivation of h'' at the end, Eq. (bcH)
    if kind == "neumann":
        # the hand derivation of h''(L/2) = -2 (-1)^M eps^2 H_1'(eps L/2), Eq. (bcH); phi' = h''(1 + O(eps^2))
        hc = MS.hinged_condition(1)
        hpp = hc["ends"][1]["h''"].subs(hc["M"], r["symbols"]["M"])
        (sub,) = hpp.atoms(sp.Subs)
        coeff = sp.simplify(hpp.xreplace({sub: r["symbols"]["dH"]}) / MS.eps**2)
        assert sp.simplify(coeff - r["right_condition"]) == 0


# --------------------------------------------------------------------------- no silent fallback
def test_a_broken_engine_is_an_error_not_the_paper_coefficients(monkeypatch):
    from asymptotics import codegen, fold, landau
    from verify.claims import sec_transition

    real = MS._leading_order.__wrapped__

    def broken(sheet):
        lo = real(sheet)
        H = sp.Function("H_1", real=True)(MS.S)
        return type(lo)(**{**lo.__dict__, "G1": lo.G1 + H**6})  # a term the density form does not allow

    monkeypatch.setattr(MS, "_leading_order", broken)
    for call in (MS.envelope_density, landau.envelope_density, codegen._landau_density,
                 sec_transition.density, fold.derive.__wrapped__):
        with pytest.raises(ValueError, match="beyond a H'\\^2"):
            call()

    def raising(sheet):
        raise RuntimeError("engine broken")

    monkeypatch.setattr(MS, "_leading_order", raising)
    with pytest.raises(RuntimeError, match="engine broken"):
        fold.derive.__wrapped__()


# --------------------------------------------------------------------------- declared families
def test_declared_family_is_proved_not_assumed():
    from asymptotics import periodic as PB

    b = PB.derive()  # the paper's model declares it: the residual of its main equation vanishes for one Ptilde
    assert sp.simplify(b.main_residual.subs(M.Ptilde, b.Ptilde)) == 0
    false = M.SheetModel("winkler-claims-jacobi", M.BUILTIN["winkler-hinged"].energy, M.End("hinged"),
                         M.End("hinged"), families=("jacobi-periodic",))
    with pytest.raises(ValueError, match="cannot solve it"):
        PB.derive(false)
    with pytest.raises(ValueError, match="declares no exact periodic family"):
        PB.derive(M.BUILTIN["winkler-hinged"])
