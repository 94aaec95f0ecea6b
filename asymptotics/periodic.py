"""The exact periodic (wrinkle) branch of Sec. III, derived with the Jacobi layer.

Convention: as in the paper's Sec. III, this module is written in the
MODULUS ``k``; the Jacobi functions and K, E of :mod:`asymptotics.jacobi` take
the parameter, so every call passes ``m = k**2`` explicitly.

What is derived here, and how (no result is typed in):

* the pendulum solution phi = 2 asin(k sn(u | k^2)), u = q s + u0, is
  differentiated with the layer's derivative rules and reduced to the
  canonical Jacobi normal form; the residual of Eq. (main-equation) is then
  linear in Ptilde and its vanishing *determines* Ptilde, Eq. (eq-p0); it is
  also checked to satisfy Eqs. (pendule) and (energy);
* the profile h = int sin(phi) ds is found by solving h' = sin(phi) for an
  ansatz c cn(u) (its antiderivative in the normal form), Eq. (profile-period),
  and h'' follows, Eq. (ypp-period);
* the hinged ends: with q = 2 n K / L and the shift u0 = eps K
  (eps = (1 + (-1)^n)/2), h and h'' vanish at s = +-L/2 (checked by the
  layer's quarter-period values for each n), Eqs. (q-s0), (def-q);
* the end values of cos(phi), sin(phi), phi'' and, through the model's
  derived hinged relation Eq. (P-hinged), the load Eq. (p-periodic);
* Delta = int (1 - cos phi) = int 2 (1 - dn^2), written with the Jacobi
  epsilon function and evaluated at the ends, Eqs. (delta-period),
  (delta-period-final); the L = N pi form Eq. (p-period-final);
* series in small k to any order, and P and the amplitude in terms of
  Delta/L by series reversion.

References
----------
Oshri, Brau, Diamant, Sec. III; DLMF 22.13 (derivatives), 22.16.14 (epsilon).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import model
from .jacobi import K, cn, dn, jacobi_epsilon, jacobi_reduce, sn

__all__ = [
    "k",
    "q",
    "u",
    "delta_ratio",
    "pendulum_phi",
    "PeriodicBranch",
    "derive",
    "end_values",
    "hinged_check",
    "series_in_k",
    "series_in_delta",
]

k = sp.Symbol("k", positive=True)  # modulus, 0 < k < 1
q = sp.Symbol("q", positive=True)  # pendulum frequency
u = sp.Symbol("u", real=True)  # argument q s + u0
n = sp.Symbol("n", positive=True, integer=True)  # number of half-waves
#: Relative confinement Delta/L, the small parameter of the series.
delta_ratio = sp.Symbol("delta", positive=True)

_m = k**2


def pendulum_phi(arg=None):
    """phi = 2 asin(k sn(arg | k^2)), Eq. (sol-pendule); default argument q s."""
    arg = q * model.s if arg is None else arg
    return 2 * sp.asin(k * sn(arg, _m))


def _reduce(expr):
    return jacobi_reduce(sp.expand_trig(expr))


@dataclass(frozen=True)
class PeriodicBranch:
    """Derived expressions of the periodic branch (modulus k, argument u = q s + u0)."""

    phi_derivatives: tuple  # phi', ..., phi'''' in normal form, functions of u = q s
    sin_phi: sp.Expr
    one_minus_cos_phi: sp.Expr
    main_residual: sp.Expr  # residual of Eq. (main-equation) as a function of Ptilde
    Ptilde: sp.Expr  # Eq. (eq-p0), solved for
    pendulum_residual: sp.Expr  # phi'' + q^2 sin(phi), reduced
    energy_residual: sp.Expr  # phi'^2/2 + q^2 (1 - cos phi) - 2 k^2 q^2, reduced
    h_antiderivative: sp.Expr  # F(u) with dF/ds = sin(phi), F = c cn(u)
    h_second_derivative: sp.Expr  # d^2 F/ds^2, Eq. (ypp-period)
    P: sp.Expr  # Eq. (p-periodic), in q and k
    Delta: sp.Expr  # Eq. (delta-period-final), 2 L (1 - E/K)
    P_commensurate: sp.Expr  # Eq. (p-period-final), L = N pi, n = N
    amplitude: sp.Expr  # A = 2k/q for q = 2 K / pi (L = N pi)


def _derivatives_in_s(phi, order):
    """phi' ... phi^(order) with d/ds = q d/du, each reduced to the normal form."""
    out = []
    cur = phi
    for _ in range(order):
        cur = _reduce(q * sp.diff(cur, u))
        out.append(cur)
    return tuple(out)


def derive(sheet: model.SheetModel | None = None) -> PeriodicBranch:
    """Derive the periodic branch of a model that declares it (cached); see the module docstring.

    The model must declare the family ``"jacobi-periodic"``; the declaration is
    then proved here: the residual of the model's own Eq. (main-equation)
    (:func:`asymptotics.model.derive`) on the pendulum solution must reduce to
    a + b Ptilde with a, b free of the position, so that one Ptilde makes it
    vanish identically.  A model for which it does not raises ``ValueError``.

    Examples
    --------
    >>> from asymptotics.periodic import derive, k, q
    >>> import sympy as sp
    >>> sp.simplify(derive().Ptilde - (q**2 * (1 - 2 * k**2) + q**-2))
    0
    """
    sheet = model.FLUID_HINGED if sheet is None else sheet
    if "jacobi-periodic" not in sheet.families:
        raise ValueError(f"model {sheet.name!r} declares no exact periodic family (families: "
                         f"{list(sheet.families) or 'none'})")
    return _derive(sheet)


def _main_residual(sheet, d, sin_phi):
    """The model's Eq. (main-equation) on phi = pendulum_phi(u): phi^(j) -> d[j-1], reduced."""
    eq = model.derive(sheet).main_equation
    s = model.s
    reps = {model.phi.diff(s, j): d[j - 1] for j in range(4, 0, -1)}
    for j in range(4, 0, -1):  # highest first: phi' would also hit phi'' otherwise
        eq = eq.subs(model.phi.diff(s, j), reps[model.phi.diff(s, j)])
    if eq.has(model.h):
        raise ValueError(f"model {sheet.name!r}: its main equation involves h, so the pendulum family "
                         "(phi alone) cannot solve it")
    eq = eq.subs(sp.sin(model.phi), sin_phi).subs(model.phi, pendulum_phi(u))
    return _reduce(eq)


@lru_cache(maxsize=None)
def _derive(sheet) -> PeriodicBranch:
    phi = pendulum_phi(u)
    d = _derivatives_in_s(phi, 4)
    sin_phi = _reduce(sp.sin(phi))
    one_minus_cos = _reduce(1 - sp.cos(phi))

    # Eq. (main-equation) is linear in Ptilde: residual = a + b Ptilde.
    Pt = model.Ptilde
    residual = _main_residual(sheet, d, sin_phi)
    a_b = sp.Poly(sp.expand(residual), Pt)
    if a_b.degree() != 1:
        raise ValueError(f"model {sheet.name!r}: the residual is not linear in Ptilde: {residual}")
    b, a = a_b.all_coeffs()
    Ptilde = sp.simplify(-a / b)
    if Ptilde.has(u):
        raise ValueError(f"model {sheet.name!r}: no Ptilde makes the residual vanish (it would depend on the "
                         f"position: {Ptilde}); the declared jacobi-periodic family does not hold")

    pend = _reduce(d[1] + q**2 * sin_phi)
    energy = _reduce(d[0] ** 2 / 2 + q**2 * one_minus_cos - 2 * k**2 * q**2)

    # h = int sin(phi) ds: try F = c cn(u), solve q dF/du = sin(phi) for c.
    c = sp.Symbol("c")
    F = c * cn(u, _m)
    eq = _reduce(q * sp.diff(F, u) - sin_phi)
    sol = sp.solve(eq, c)
    if len(sol) != 1:
        raise ArithmeticError(f"no antiderivative of the form c cn(u): {eq}")
    F = F.subs(c, sol[0])
    Fpp = _reduce(q**2 * sp.diff(F, u, 2))

    P = end_values(d, sin_phi)["P"].subs(Pt, Ptilde)
    P = sp.simplify(P)

    # Delta = int (1 - cos phi) ds.  With 1 - cos(phi) = 2 k^2 sn^2 = 2 (1 - dn^2)
    # the integral is 2 L - (2/q) [epsilon(u)] between the ends.
    dn2_form = jacobi_reduce(one_minus_cos - 2 * (1 - dn(u, _m) ** 2))
    if dn2_form != 0:
        raise ArithmeticError("1 - cos(phi) is not 2 (1 - dn^2)")
    Delta_general = _delta_from_epsilon(n_value=None)

    Pcomm = sp.simplify(P.subs(q, 2 * K(_m) / sp.pi))
    amp = sp.simplify((2 * k / q).subs(q, 2 * K(_m) / sp.pi))

    return PeriodicBranch(
        phi_derivatives=d,
        sin_phi=sin_phi,
        one_minus_cos_phi=one_minus_cos,
        main_residual=residual,
        Ptilde=Ptilde,
        pendulum_residual=pend,
        energy_residual=energy,
        h_antiderivative=F,
        h_second_derivative=Fpp,
        P=P,
        Delta=Delta_general,
        P_commensurate=Pcomm,
        amplitude=amp,
    )


def _shift(n_value: int):
    return 0 if n_value % 2 else 1


def _delta_from_epsilon(n_value=None):
    """Delta from the Jacobi epsilon function at the two ends, for mode n.

    For a concrete ``n_value`` the ends are (n + eps) K and (eps - n) K; the
    layer evaluates the epsilon function there.  With ``n_value=None`` the
    result is computed for n = 1 and n = 2 and required to agree (the paper's
    claim that symmetric and antisymmetric modes share Delta(k)), then
    returned in the form with K and E.
    """
    Lsym = model.L
    if n_value is None:
        forms = {sp.simplify(_delta_from_epsilon(j)) for j in (1, 2, 3, 4)}
        if len(forms) != 1:
            raise ArithmeticError(f"Delta depends on the mode parity: {forms}")
        return forms.pop()
    eps = _shift(n_value)
    qv = 2 * n_value * K(_m) / Lsym
    top = jacobi_epsilon((n_value + eps) * K(_m), _m)
    bottom = jacobi_epsilon((eps - n_value) * K(_m), _m)
    return sp.expand(2 * Lsym - (2 / qv) * (top - bottom))


def end_values(derivs=None, sin_phi=None, n_value: int = 1, end=1):
    """cos phi, sin phi, phi'' and P at the end s = end * L/2 of mode ``n_value``.

    The load comes from the model's derived hinged relation, Eq. (P-hinged),
    evaluated with the layer's quarter-period values; Ptilde is left symbolic.
    """
    if derivs is None:
        b = derive()
        derivs, sin_phi = b.phi_derivatives, b.sin_phi
    eps = _shift(n_value)
    at = {u: (end * n_value + eps) * K(_m)}
    cos_end = sp.simplify(_reduce(sp.cos(pendulum_phi(u))).subs(at))
    sin_end = sp.simplify(sin_phi.subs(at))
    d2_end = sp.simplify(derivs[1].subs(at))
    Pexpr = model.derive().P_hinged
    s = model.s
    P_end = Pexpr.subs(model.phi.diff(s, 2), d2_end).subs(
        {sp.cos(model.phi): cos_end, sp.sin(model.phi): sin_end}
    )
    return {"cos_phi": cos_end, "sin_phi": sin_end, "phi_dd": d2_end, "phi_d": sp.simplify(derivs[0].subs(at)), "P": sp.expand(P_end)}


def hinged_check(n_value: int) -> dict:
    """h and h'' at both ends for mode n with q = 2 n K/L and shift eps K.

    Returns the four values (each should be 0) and h(-L/2) of the
    antiderivative (the integration constant).
    """
    b = derive()
    eps = _shift(n_value)
    F, Fpp = b.h_antiderivative, b.h_second_derivative
    out = {}
    for name, end in (("+", 1), ("-", -1)):
        at = {u: (end * n_value + eps) * K(_m)}
        out[f"F({name}L/2)"] = sp.simplify(F.subs(at))
        out[f"h''({name}L/2)"] = sp.simplify(Fpp.subs(at))
    out["h(+L/2)"] = sp.simplify(out["F(+L/2)"] - out["F(-L/2)"])
    return out


def series_in_k(expr, order: int):
    """Series of an expression of the modulus k about k = 0, through k**order."""
    return sp.series(expr, k, 0, order + 1).removeO()


def series_in_delta(order: int, L_commensurate: bool = True) -> dict:
    """P, k^2 and the amplitude A as series in delta = Delta/L through delta**order.

    Uses Delta/L = 2 (1 - E/K) expanded in k^2 and reverted.  ``L_commensurate``
    selects P for L = N pi (q = 2K/pi), the case of Eq. (pressure-wrinkle).
    """
    b = derive()
    x = sp.Symbol("x", positive=True)  # x = k^2
    dl = sp.series((b.Delta / model.L).subs(k, sp.sqrt(x)), x, 0, order + 1).removeO()
    # Revert delta = dl(x): x = sum c_j delta^j, solved order by order.
    coeffs = sp.symbols(f"c1:{order + 1}")
    xs = sum(c * delta_ratio**j for j, c in enumerate(coeffs, start=1))
    eqs = sp.expand(sp.series(dl.subs(x, xs) - delta_ratio, delta_ratio, 0, order + 1).removeO())
    sol = {}
    for j, c in enumerate(coeffs, start=1):
        cj = sp.solve(eqs.coeff(delta_ratio, j).subs(sol), c)[0]
        sol[c] = cj
    x_of_delta = sp.expand(xs.subs(sol))
    P = b.P_commensurate if L_commensurate else b.P
    P_x = sp.series(P.subs(k, sp.sqrt(x)), x, 0, order + 1).removeO()
    P_delta = sp.expand(sp.series(P_x.subs(x, x_of_delta), delta_ratio, 0, order + 1).removeO())
    A_x = sp.series((b.amplitude / sp.sqrt(x)).subs(k, sp.sqrt(x)), x, 0, order + 1).removeO()
    A_over_sqrt = sp.expand(sp.series(A_x.subs(x, x_of_delta) * sp.sqrt(x_of_delta / delta_ratio), delta_ratio, 0, order).removeO())
    return {"k2": x_of_delta, "P": P_delta, "A_over_sqrt_delta": A_over_sqrt}
