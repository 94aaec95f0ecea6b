r"""The Landau expansion of the wrinkle-to-fold transition, Sec. V (symbolic).

Conventions
-----------
Sec. IV-V of the paper use the **parameter** ``m = k**2`` of the Jacobi
functions (as does :mod:`asymptotics.jacobi`); every function here takes
``m``.  Lengths are in units of lambda/(2 pi).  The slow variable is
``S = eps s`` with ``eps = (2 - P)**(1/2)`` (Eq. def-eps); as ``s`` runs over
the sheet ``[-L/2, L/2]``, ``S`` runs over ``[-tau/2, tau/2]`` with the control
parameter ``tau = eps L`` (Eq. control-parameter), and the argument
``u = 2 K(m) S / tau`` of the Landau envelope Eq. (H1star) over ``[-K, K]``:
one full period of ``dn`` (period ``2K``), maximum at the centre, minima and
``H' = 0`` at both ends (the lowest, node-free mode).

The energy functional
---------------------
The order-``eps**4`` energy is taken as an **input**: a density

.. math::  G = \epsilon^4 \int_{-L/2}^{L/2} ds\,
           \left[a\,H'(S)^2 + b\,H^2 - c\,H^4\right],

integrated over the fast variable ``s`` while the prime is ``d/dS`` (the
paper's Eq. (energy4) mixes the two in the same way; read with ``int dS``
instead, the normalised energy below would depend on ``L`` separately and
could not take the paper's form).  The coefficients are a
:class:`asymptotics.multiscale.Density`; :func:`asymptotics.multiscale.envelope_density`
derives them for a model (and raises if it cannot).  Eq. (energy4) as printed is
``(a, b, c) = (1/2, 1/8, 1/32)``; the paper's own ``G_W = L eps**4/4`` needs
``(1, 1/4, 1/16)`` (see :func:`wrinkle_energy`), which is what the engine
derives.  Everything below is linear in ``(a, b, c)``: an overall factor of
the density multiplies ``Delta G`` by the same factor; the printed form of
Eq. (Landau) further needs ``b = 4 c`` (no ``m**0`` term: the amplitude of
Eq. (H1star) at ``m = 0`` is the wrinkle's) and ``a = 4 b`` (then
``tau_F**2 = 2 pi**2 a/b = 8 pi**2``).

What is derived here, and how (no result is typed in)
-----------------------------------------------------
* the period moments ``int_{-K}^{K} sn**(2j) du`` in closed form in ``K(m)``,
  ``E(m)``: the derivatives of the Jacobi epsilon function (``dn**2``) and of
  ``sn**(2j-1) cn dn``, reduced with :func:`asymptotics.jacobi.jacobi_reduce`,
  integrate to their end values (evaluated by the layer) and give a linear
  system (:func:`sn_moments`); any polynomial in sn, cn, dn that reduces to a
  polynomial in ``sn`` then integrates in closed form
  (:func:`period_integral`), in particular ``int dn**2``, ``int dn**4``,
  ``int (dn')**2`` (:func:`envelope_integrals`);
* the energy of the envelope Eq. (H1star) in closed form
  (:func:`envelope_energy`), the wrinkle energy from the constant stationary
  envelope (:func:`wrinkle_energy`), and the Landau energy
  ``Delta G = N L (G - G_W)/eps**2`` (:func:`landau_energy`, ``N = 32`` as
  printed), its series in ``m`` to any order (:func:`landau_series`);
* Eq. (bcm) ``kappa tau = 2 K(m)`` as ``tau(m) = 4 sqrt(2 - m) K(m)``
  (:func:`bcm_tau`), ``tau_F = tau(0)`` (:func:`tau_critical`),
  the monotonicity certificate ``D(m) = (2 - m) E - 2 (1 - m) K``,
  ``D(0) = 0``, ``D' = 3 (K - E)/2 > 0`` (:func:`bcm_monotonicity`);
* the order parameter near the threshold, from Eq. (bcm) inverted
  (:func:`m_of_tau_series`) and from the truncated Landau polynomial
  (:func:`landau_minimiser_series`);
* the critical point (Eqs. Pcc, Deltacc) by the paper's route (``tau_F`` in
  Eqs. def-eps and pressure-wrinkle) and from the fold branch at ``m = 0``
  (:func:`critical_values`), the leading-order fold branch ``P(m)``,
  ``Delta(m)`` (:func:`fold_branch`) and the slopes ``dP/dDelta`` on both
  sides of the transition (:func:`transition_slopes`).

Notation (paper -> code): m -> ``m``, tau -> ``tau``, tau_F -> ``tau_critical()``,
S -> ``S``, H_1^* -> :func:`H1star`, G_W -> :func:`wrinkle_energy`,
Delta G -> :func:`landau_energy`, kappa -> :func:`kappa`.

References
----------
Oshri, Brau, Diamant, Sec. IV A (Eqs. energy4-bcm), Sec. V A (Eqs.
control-parameter-Deltacc); DLMF 22.13 (derivatives), 22.16.14 (epsilon),
19.4.1 (dK/dm, dE/dm); Byrd & Friedman 314.02, 320.02 (the same moments).
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.core.function import AppliedUndef

from . import model
from ._validate import check_positive_int
from .multiscale import Density, envelope_density
from .jacobi import E, K, cn, dn, jacobi_epsilon, jacobi_reduce, sn

__all__ = [
    "m",
    "tau",
    "S",
    "u",
    "eps",
    "Density",
    "density_symbols",
    "envelope_density",
    "sn_moments",
    "period_integral",
    "envelope_integrals",
    "kappa",
    "H1star",
    "envelope_energy",
    "wrinkle_energy",
    "landau_energy",
    "landau_series",
    "bcm_tau",
    "tau_critical",
    "bcm_monotonicity",
    "m_of_tau_series",
    "landau_minimiser_series",
    "critical_values",
    "fold_branch",
    "transition_slopes",
    "envelope_modes",
    "critical_point_on_branch",
]

m = sp.Symbol("m", positive=True)  # parameter, 0 < m < 1
tau = sp.Symbol("tau", positive=True)  # control parameter eps L
S = sp.Symbol("S", real=True)  # slow variable eps s
u = sp.Symbol("u", real=True)  # argument of dn
eps = sp.Symbol("epsilon", positive=True)  # (2 - P)^(1/2)
_r = sp.Symbol("r", positive=True)  # x^(1/2)


def density_symbols() -> Density:
    """A density with free positive symbols ``a, b, c`` (the general case)."""
    return Density(*sp.symbols("a b c", positive=True))


# ---------------------------------------------------------------------------
# period integrals of Jacobi polynomials
# ---------------------------------------------------------------------------

_Ku = K(m)
_ENDS = (-_Ku, _Ku)


def _at_ends(expr):
    """expr(u = K) - expr(u = -K), by the layer's special values."""
    return sp.simplify(expr.subs(u, _ENDS[1]) - expr.subs(u, _ENDS[0]))


def _sn_poly(expr):
    """``expr`` reduced to a polynomial in sn(u, m); raise if cn or dn remain."""
    red = jacobi_reduce(sp.expand(expr))
    s_ = sp.Dummy("s")
    red = red.xreplace({sn(u, m): s_})
    if red.has(cn(u, m)) or red.has(dn(u, m)) or red.has(u):
        raise NotImplementedError(f"not a polynomial in sn(u, m) alone: {red}")
    return sp.Poly(sp.expand(red), s_)


@lru_cache(maxsize=None)
def sn_moments(jmax: int) -> tuple:
    r"""Closed forms of ``M_j = int_{-K}^{K} sn(u|m)**(2j) du``, ``j = 0..jmax``.

    Derived, not looked up: ``M_0 = 2K``; ``d/du E(u|m) = dn**2 = 1 - m sn**2``
    integrates to ``E(K) - E(-K) = 2 E(m)``; and for ``j >= 1``,
    ``d/du (sn**(2j-1) cn dn)`` reduces to a polynomial in ``sn**2`` whose
    integral is the end values of ``sn**(2j-1) cn dn``, which vanish since
    ``cn(+-K) = 0``.  The relations are solved as one linear system.

    Examples
    --------
    >>> from asymptotics.landau import sn_moments, m
    >>> from asymptotics.jacobi import K, E
    >>> import sympy as sp
    >>> sp.simplify(sn_moments(1)[1] - 2 * (K(m) - E(m)) / m)
    0

    Parameters
    ----------
    jmax : int
        Highest power ``sn**(2 jmax)``.

    Returns
    -------
    tuple of Expr
        ``(M_0, ..., M_jmax)`` in ``K(m)``, ``E(m)``, ``m``.

    References
    ----------
    DLMF 22.13.1-22.13.3, 22.16.14; Byrd & Friedman 310.02, 314.02.
    """
    Ms = sp.symbols(f"M0:{jmax + 1}")
    eqs = [Ms[0] - (_ENDS[1] - _ENDS[0])]

    def linear(poly):
        out = 0
        for (p,), cf in poly.terms():
            if p % 2:
                continue  # odd powers of sn integrate to 0 over [-K, K]
            out += cf * Ms[p // 2]
        return out

    if jmax >= 1:
        eqs.append(linear(_sn_poly(sp.diff(jacobi_epsilon(u, m), u))) - _at_ends(jacobi_epsilon(u, m)))
    for j in range(1, jmax):
        F = sn(u, m) ** (2 * j - 1) * cn(u, m) * dn(u, m)
        eqs.append(linear(_sn_poly(sp.diff(F, u))) - _at_ends(F))
    sol = sp.solve(eqs, Ms, dict=True)
    if len(sol) != 1:
        raise ArithmeticError("moment system is singular")
    return tuple(sp.simplify(sol[0][M]) for M in Ms)


def period_integral(expr) -> sp.Expr:
    """``int_{-K}^{K} expr du`` in closed form, for ``expr`` polynomial in sn, cn, dn of ``(u, m)``.

    The integrand must reduce (``jacobi_reduce``) to a polynomial in ``sn``
    alone (even in cn and in dn), as ``dn**2``, ``dn**4``, ``(d dn/du)**2`` do.

    Examples
    --------
    >>> from asymptotics.landau import period_integral, u, m
    >>> from asymptotics.jacobi import dn, E
    >>> import sympy as sp
    >>> sp.simplify(period_integral(dn(u, m)**2) - 2*E(m))
    0
    """
    poly = _sn_poly(expr)
    jmax = max((p for (p,), _ in poly.terms()), default=0) // 2
    Ms = sn_moments(max(jmax, 1))
    total = 0
    for (p,), cf in poly.terms():
        if p % 2 == 0:
            total += cf * Ms[p // 2]
    return sp.simplify(total)


@lru_cache(maxsize=None)
def envelope_integrals() -> dict:
    """Closed forms over one period ``[-K, K]``: ``dn2``, ``dn4``, ``dnp2`` (``(d dn/du)**2``).

    Returns
    -------
    dict
        ``{"dn2": 2E, "dn4": ..., "dnp2": ...}`` in K(m), E(m), m.
    """
    d = dn(u, m)
    return {
        "dn2": period_integral(d**2),
        "dn4": period_integral(d**4),
        "dnp2": period_integral(sp.diff(d, u) ** 2),
    }


# ---------------------------------------------------------------------------
# the Landau energy
# ---------------------------------------------------------------------------


def kappa(mm=m):
    """kappa = 1/(2 sqrt(2 - m)) of Eq. (amplitudesolution); the amplitude of H1 is 4 kappa."""
    return 1 / (2 * sp.sqrt(2 - mm))


def H1star(SS=S, mm=m, tt=tau):
    """The Landau envelope of Eq. (H1star): 2/sqrt(2 - m) dn(2 K(m) S/tau, m), S in [-tau/2, tau/2]."""
    return 4 * kappa(mm) * dn(2 * K(mm) * SS / tt, mm)


def _density_value(H, dH, density: Density):
    a_, b_, c_ = density
    return a_ * dH**2 + b_ * H**2 - c_ * H**4


@lru_cache(maxsize=None)
def envelope_energy(density: Density) -> sp.Expr:
    r"""``G/eps**3 = int_{-tau/2}^{tau/2} dS [a H'^2 + b H^2 - c H^4]`` for ``H = H1star``, closed form.

    With ``G = eps**4 int ds (...)`` and ``ds = dS/eps``; the substitution
    ``u = 2 K S/tau`` maps the interval onto one period ``[-K, K]``.

    Returns
    -------
    Expr
        A function of ``m`` and ``tau`` (and of the density's symbols).
    """
    H = H1star()
    dH = sp.diff(H, S)
    g = _density_value(H, dH, density)
    g_u = g.subs(S, tau * u / (2 * K(m)))
    return sp.simplify(tau / (2 * K(m)) * period_integral(g_u))


@lru_cache(maxsize=None)
def wrinkle_energy(density: Density) -> dict:
    """The wrinkle state: the constant stationary envelope and its energy.

    ``H_W`` solves ``d/dH (b H^2 - c H^4) = 0``, ``H > 0`` (the constant
    solution of the Euler-Lagrange equation, which meets Eq. (bcH) for every
    ``tau``); ``G_W = eps**4 L (b H_W^2 - c H_W^4)``.

    Returns
    -------
    dict
        ``H_W``, ``G_W`` (in ``eps`` and ``L``) and ``G_W/eps**3`` in ``tau``.
    """
    a_, b_, c_ = density
    Hs = sp.Symbol("H", positive=True)
    roots = [r for r in sp.solve(sp.diff(b_ * Hs**2 - c_ * Hs**4, Hs), Hs) if r != 0]
    if len(roots) != 1:
        raise ArithmeticError(f"no unique positive constant envelope: {roots}")
    HW = sp.simplify(roots[0])
    gW = sp.simplify(b_ * HW**2 - c_ * HW**4)
    return {"H_W": HW, "G_W": eps**4 * model.L * gW, "G_W_over_eps3": tau * gW}


@lru_cache(maxsize=None)
def landau_energy(density: Density, norm=32) -> sp.Expr:
    """``Delta G = norm L (G - G_W)/eps**2`` of Eq. (Landau), as a function of ``m`` and ``tau``.

    ``G = eps**3 envelope_energy`` and ``eps = tau/L``; the result is checked
    to be free of ``L`` (it is ``norm tau (G - G_W)/eps**3``).
    """
    Lsym = model.L
    G = eps**3 * envelope_energy(density)
    GW = wrinkle_energy(density)["G_W"]
    dG = sp.simplify((norm * Lsym * (G - GW) / eps**2).subs(eps, tau / Lsym))
    if dG.has(Lsym):
        raise ArithmeticError(f"Delta G depends on L beyond tau: {dG}")
    return dG


@lru_cache(maxsize=None)
def landau_series(order: int, density: Density, norm=32) -> dict:
    """Coefficients of ``Delta G`` in powers of ``m``, ``m**0 .. m**order``.

    Returns
    -------
    dict
        ``{j: c_j(tau)}``, each ``c_j`` a polynomial in ``tau**2`` (and the
        density's symbols) with coefficients in Q(pi**2).
    """
    dG = landau_energy(density, norm)
    ser = sp.expand(sp.series(dG, m, 0, order + 1).removeO())
    return {j: sp.factor(sp.simplify(ser.coeff(m, j))) for j in range(order + 1)}


# ---------------------------------------------------------------------------
# the threshold, Eq. (bcm)
# ---------------------------------------------------------------------------


def bcm_tau(mm=m):
    """``tau(m)`` solving Eq. (bcm) ``kappa tau = 2 K(m)``: ``2 K(m)/kappa(m)``."""
    t = sp.Symbol("t", positive=True)
    sol = sp.solve(sp.Eq(kappa(mm) * t, 2 * K(mm)), t)
    return sp.simplify(sol[0])


@lru_cache(maxsize=None)
def tau_critical():
    """``tau_F = tau(m = 0)`` of Eq. (bcm): the lowest ``tau`` at which a fold exists (cached).

    Examples
    --------
    >>> from asymptotics.landau import tau_critical
    >>> tau_critical()
    2*sqrt(2)*pi
    """
    return sp.nsimplify(sp.simplify(bcm_tau(sp.Integer(0))))


def bcm_monotonicity() -> dict:
    r"""Why Eq. (bcm) has a unique root ``m`` exactly when ``tau >= tau_F``.

    With ``f(m) = tau(m) = 4 sqrt(2 - m) K(m)``,
    ``f'(m) = 2 D(m) / (sqrt(2 - m) m (1 - m))`` and
    ``D(m) = (2 - m) E(m) - 2 (1 - m) K(m)``; ``D(0) = 0`` and
    ``D'(m) = 3 (K - E)/2``, positive for ``0 < m < 1`` (and negative for
    ``m < 0``).  Hence ``D > 0`` for every ``m != 0``, ``f`` increases on
    ``(0, 1)`` from ``tau_F`` to infinity (and decreases on ``m < 0``):
    no root below ``tau_F``, ``m = 0`` alone at ``tau_F``, one root in
    ``(0, 1)`` above.

    Returns
    -------
    dict
        ``f``, ``f_prime`` (simplified), ``D``, ``f_prime_over_D`` (the factor
        relating them), ``D_at_0``, ``D_prime`` and ``D_series`` (to ``m**4``).
    """
    f = bcm_tau()
    fp = sp.simplify(sp.diff(f, m))
    D = (2 - m) * E(m) - 2 * (1 - m) * K(m)
    ratio = sp.simplify(fp / D)
    Dp = sp.simplify(sp.diff(D, m))
    return {
        "f": f,
        "f_prime": fp,
        "D": D,
        "f_prime_over_D": ratio,
        "D_at_0": sp.simplify(D.subs(m, 0)),
        "D_prime": Dp,
        "D_series": sp.series(D, m, 0, 5).removeO(),
    }


def _half_power_root(equation, n_terms, what="root"):
    """``m = sum_j mu_j r**j`` (``mu_1 > 0``) with ``equation(m)`` vanishing order by order in ``r``.

    ``equation`` maps an expression for m (a polynomial in ``r``) to an
    expression whose coefficients of ``r**2 ... r**(n_terms + 1)`` must vanish.
    """
    mus = sp.symbols(f"mu1:{n_terms + 1}")
    ms = sum(mu * _r**j for j, mu in enumerate(mus, start=1))
    eq = sp.expand(sp.series(equation(ms), _r, 0, n_terms + 2).removeO())
    sol = {}
    for j in range(1, n_terms + 1):
        cj = sp.expand(eq.coeff(_r, j + 1).subs(sol))
        if j == 1:
            roots = [v for v in sp.solve(cj, mus[0]) if v.is_positive]
        else:
            roots = sp.solve(cj, mus[j - 1])
        if len(roots) != 1:
            raise ArithmeticError(f"{what} ambiguous at order {j}: {roots}")
        sol[mus[j - 1]] = sp.simplify(roots[0])
    return sp.expand(ms.subs(sol))


def _revert_half_power(f_series, n_terms):
    """Solve ``f(m) = x`` for ``m = sum_j mu_j r**j``, ``r = x**(1/2)``, when ``f = f2 m^2 + ...``."""
    return _half_power_root(lambda ms: f_series.subs(m, ms) - _r**2, n_terms, "reversion")


def m_of_tau_series(n_terms: int = 3) -> sp.Expr:
    """The root of Eq. (bcm) near the threshold: ``m = sum_j mu_j x**(j/2)``, ``x = (tau - tau_F)/tau_F``.

    Returned as a polynomial in ``r = x**(1/2)`` (symbol ``r``).
    """
    f = sp.series(bcm_tau() / tau_critical() - 1, m, 0, n_terms + 3).removeO()
    return _revert_half_power(f, n_terms)


def landau_minimiser_series(density: Density, order: int, n_terms: int = 3, norm=32) -> sp.Expr:
    """Nonzero stationary point of the Landau polynomial truncated at ``m**order``.

    ``d/dm (Delta G) = 0`` with ``m != 0`` and ``tau = tau_F (1 + r**2)``,
    solved as ``m = sum_j mu_j r**j`` (the branch with ``mu_1 > 0``).
    """
    co = landau_series(order, density, norm)
    poly = sum(co[j] * m**j for j in range(order + 1))
    dpoly = sp.expand(sp.diff(poly, m) / m).subs(tau, tau_critical() * (1 + _r**2))
    return _half_power_root(lambda ms: dpoly.subs(m, ms), n_terms, "minimiser")


# ---------------------------------------------------------------------------
# critical values and the two branches at the transition
# ---------------------------------------------------------------------------


@lru_cache(maxsize=None)
def fold_branch() -> dict:
    """The leading-order fold branch ``P(m)``, ``Delta(m)`` (for the slopes at the transition).

    ``P = 2 - eps**2`` (Eq. def-eps) with ``eps = tau(m)/L`` from Eq. (bcm);
    ``Delta = (1/2) int h'^2 ds`` (Eq. delta-first-order) for
    ``h = eps H(eps s) cos s``: the fast average of ``h'^2`` is computed here
    at leading order, ``eps**2 H**2 <sin**2> = eps**2 H**2/2``, and the slow
    integral with :func:`period_integral`.
    """
    Lsym = model.L
    s = model.s
    Hs = sp.Symbol("H", positive=True)
    # leading order of h' for h = eps H(eps s) cos s; the H' term is O(eps^2)
    hp_lead = sp.diff(eps * Hs * sp.cos(s), s)
    avg = sp.simplify(sp.integrate(hp_lead**2, (s, 0, 2 * sp.pi)) / (2 * sp.pi))  # = eps^2 H^2 / 2
    fast = sp.simplify(avg / (eps**2 * Hs**2))  # <h'^2> = fast * eps^2 H^2
    t = bcm_tau()
    H = H1star(tt=t)
    # Delta = (1/2) int ds fast eps^2 H^2 = (eps/2) fast int dS H^2, dS = (t/2K) du
    slow = t / (2 * K(m)) * period_integral(H.subs(S, t * u / (2 * K(m))) ** 2)
    Delta = sp.simplify((eps / 2 * fast * slow).subs(eps, t / Lsym))
    P = 2 - (t / Lsym) ** 2
    return {"P": sp.simplify(P), "Delta": sp.simplify(Delta), "fast_average_hp2": avg}


@lru_cache(maxsize=None)
def critical_values() -> dict:
    """``P_F`` and ``Delta_F`` two ways.

    * The paper's route: ``tau_F`` in Eq. (def-eps), ``P_F = 2 - (tau_F/L)**2``,
      then Eq. (pressure-wrinkle) ``P = 2 (1 - Delta/L)`` solved for ``Delta``.
    * The fold branch at ``m = 0`` (:func:`fold_branch`).
    """
    Lsym = model.L
    PF = 2 - (tau_critical() / Lsym) ** 2
    Dsym = sp.Symbol("D")
    DF = sp.solve(sp.Eq(PF, 2 * (1 - Dsym / Lsym)), Dsym)[0]
    fb = fold_branch()
    return {
        "P_F": sp.simplify(PF),
        "Delta_F": sp.simplify(DF),
        "P_fold_m0": sp.simplify(fb["P"].subs(m, 0)),
        "Delta_fold_m0": sp.simplify(fb["Delta"].subs(m, 0)),
    }


@lru_cache(maxsize=None)
def transition_slopes(density: Density) -> dict:
    """``dP/dDelta`` just below and just above ``Delta_F`` within the multiple-scale theory.

    Below: the wrinkle state ``H = H_W`` (constant), ``Delta = (1/2) int h'^2
    = L eps**2 H_W**2/4``, ``P = 2 - eps**2``; above: the fold branch as
    ``m -> 0+`` (ratio of the ``m**2`` coefficients, since ``dP/dm`` and
    ``dDelta/dm`` both vanish at ``m = 0``).  Also the branch values at
    ``Delta_F`` (continuity) and ``P_fold - P_wrinkle`` to leading order in
    ``Delta - Delta_F``.
    """
    Lsym = model.L
    HW = wrinkle_energy(density)["H_W"]
    Dsym = sp.Symbol("Delta", positive=True)
    fb = fold_branch()
    eps_w = sp.solve(sp.Eq(Dsym, fb["fast_average_hp2"].subs(sp.Symbol("H", positive=True), HW) * Lsym / 2), eps)
    eps_w = [e for e in eps_w if e.is_positive is not False][0]
    P_w = sp.simplify(2 - eps_w**2)
    slope_w = sp.simplify(sp.diff(P_w, Dsym))
    Pm = sp.series(fb["P"], m, 0, 4).removeO()
    Dm = sp.series(fb["Delta"], m, 0, 4).removeO()
    if Pm.coeff(m, 1) != 0 or sp.simplify(Dm.coeff(m, 1)) != 0:
        raise ArithmeticError("fold branch is not quadratic in m at m = 0")
    slope_f = sp.simplify(Pm.coeff(m, 2) / Dm.coeff(m, 2))
    cv = critical_values()
    return {
        "P_wrinkle": P_w,
        "slope_wrinkle": slope_w,
        "slope_fold": slope_f,
        "P_wrinkle_at_DeltaF": sp.simplify(P_w.subs(Dsym, cv["Delta_fold_m0"])),
        "P_fold_at_m0": cv["P_fold_m0"],
        "fold_P_series": Pm,
        "fold_Delta_series": Dm,
    }


# --------------------------------------------------------------------------- envelope parity, next-order point
@lru_cache(maxsize=None)
def envelope_modes(n_max: int = 2, sheet=None) -> dict:
    r"""Stability of the uniform wrinkle envelope to the hinged Neumann modes, from the engine's G_1.

    For any model whose envelope end conditions are Neumann (H' = 0 at both
    ends, :func:`asymptotics.multiscale.envelope_end_conditions`: hinged ends);
    default the paper's.  Other ends raise ``ValueError``.

    The envelope H = H_W + d cos(n pi (S + tau/2)/tau) meets Eq. (bcH),
    H'(+-tau/2) = 0, for every n; n odd is odd about the centre (lopsided),
    n even is even.  The second variation of int G_1 dS in d, per unit
    norm of the mode, is a linear function lambda_n of (n pi/tau)^2; it
    vanishes at tau_n.  With the wrinkle's Delta/L = eps^2 H_W^2/4
    (:func:`asymptotics.fold.delta_density`) and eps = tau/L, the
    displacement at tau_n is Delta_n.

    Parameters
    ----------
    n_max : int
        Highest mode number, at least 2 (the first even mode).

    Returns
    -------
    dict
        ``{"tau": tau_symbol, "H_W": ..., "modes": {n: {"mode", "parity", "lambda", "tau_n",
        "Delta_n", "dDelta"}}, "Delta_F": ..., "ratio": Delta_1/Delta_F}`` where ``dDelta``
        is the first-order change of int H^2 dS (0 for the odd modes: admissible at fixed Delta).

    Examples
    --------
    >>> from asymptotics.landau import envelope_modes
    >>> envelope_modes()["ratio"]
    1/4
    """
    n_max = check_positive_int("n_max", n_max)
    if n_max < 2:
        raise ValueError(f"n_max must be an integer >= 2 (the first even mode), got {n_max}")
    from . import fold, multiscale

    lo = multiscale.leading_order(sheet)
    ends = multiscale.envelope_end_conditions(sheet)
    if ends["kind"] != "neumann":
        raise ValueError(f"model {lo.sheet.name!r}: its envelope ends are {ends['kind']} "
                         f"({ends['right_condition']} = 0), not H' = 0; the Neumann modes do not apply")
    S = multiscale.S
    (H,) = [f for f in lo.G1.atoms(AppliedUndef)]
    HW = lo.constant_solutions[-1]
    tau = sp.Symbol("tau", positive=True)
    d = sp.Symbol("d", real=True)
    Lsym = model.L
    lead = fold.delta_density(2)[2].subs(fold._jet_symbols()[0], HW)  # Delta/L over eps^2
    x = sp.Symbol("x", real=True)

    def over_sheet(f):
        # int_{-tau/2}^{tau/2} f dS with S = tau x - tau/2: integrands in cos(n pi x), fast for SymPy
        return sp.integrate(sp.expand(f.subs(S, tau * x - tau / 2)) * tau, (x, 0, 1))

    out = {}
    for n in range(1, n_max + 1):
        mode = sp.cos(n * sp.pi * (S + tau / 2) / tau)
        if any(sp.simplify(mode.diff(S).subs(S, e)) != 0 for e in (tau / 2, -tau / 2)):
            raise ArithmeticError(f"mode {n} does not meet Eq. (bcH)")
        odd = sp.simplify(mode.subs(S, -S) + mode) == 0
        dens = lo.G1.subs(H, HW + d * mode).doit()
        second = over_sheet(sp.expand(sp.diff(dens, d, 2).subs(d, 0) / 2))
        lam = sp.simplify(second / over_sheet(mode**2))
        roots = [r for r in sp.solve(sp.Eq(lam, 0), tau) if r.is_positive]
        if len(roots) != 1:
            raise ArithmeticError(f"mode {n}: no unique threshold {roots}")
        tn = sp.simplify(roots[0])
        out[n] = {
            "mode": mode,
            "parity": "odd" if odd else "even",
            "lambda": lam,
            "tau_n": tn,
            "Delta_n": sp.simplify(Lsym * lead * (tn / Lsym) ** 2),
            "dDelta": sp.simplify(over_sheet(2 * HW * mode)),
        }
    DF = fold.derive(multiscale.envelope_density(sheet)).Delta_F
    return {"tau": tau, "H_W": HW, "modes": out, "Delta_F": DF, "ratio": sp.simplify(out[1]["Delta_n"] / DF),
            "P_W": lo.P_W}


@lru_cache(maxsize=None)
def critical_point_on_branch() -> sp.Expr:
    r"""P of the exact periodic branch at the next-order Delta_F, minus the next-order P_F, through L^-4.

    The periodic branch (L = N pi) as a series in delta = Delta/L
    (:func:`asymptotics.periodic.series_in_delta`, through delta^3) at Delta = Delta_F of
    :func:`asymptotics.multiscale.next_order` (known through L^-3, so delta
    through L^-4), expanded at L -> oo and truncated after L^-4.  Zero
    means the next-order critical point lies on the exact branch to that
    order (Appendix B's delta_P measures the mismatch at leading order).
    """
    from . import multiscale as MS
    from . import periodic as PB

    no = MS.next_order()
    L = model.L
    P = PB.series_in_delta(3)["P"].subs(PB.delta_ratio, no.Delta_F / L)
    return sp.expand(sp.series(P - no.P_F, L, sp.oo, 5).removeO())
