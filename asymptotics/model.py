"""The sheet model of Sec. II, derived symbolically from its energy and constraints.

Units are the paper's: energies rescaled by the bending modulus B, lengths by
(B/rho g)^(1/4) = lambda/(2 pi), so that the wrinkle wavenumber is 1 and the
load P is rescaled by (B rho g)^(1/2).  The arclength is ``s``, the tangent
angle ``phi(s)``, the height ``h(s)``; dots in the paper are ``d/ds`` here.

Nothing below is typed in from the paper's equations: starting from the
Lagrangian Eq. (lagrangian) (itself the energy Eq. (ener-phi) plus the
multipliers P of the displacement constraint Eq. (delta-phi) and Q(s) of the
geometric constraint h' = sin phi), the functions derive

=================  ============================================================
paper label        derivation
=================  ============================================================
hamiltonian        Legendre transform of the Lagrangian
eq-motion          Hamilton's equation p_phi' = -dH/dphi (also cross-checked
                   against SymPy's Euler-Lagrange equations)
eq-motion2         eq-motion with p_h eliminated through H = C
elastica-hydro     d/ds of eq-motion2 with h' = sin phi, divided by sin phi
main-equation      d/ds of elastica-hydro with h' = sin phi
P-hinged           eq-motion2 at a hinged end (h = 0, phi' = 0)
ener-h, delta-h    E and Delta with phi = asin(h')
=================  ============================================================

:func:`derive` returns all of them at once (cached), as SymPy objects whose
``lhs`` is the expression the paper sets to zero (or the quantity it defines).

References
----------
Oshri, Brau, Diamant, Sec. II, Eqs. (lagrangian)-(def-g).

The model as data
-----------------
Every stage takes a :class:`SheetModel`: the energy density as a SymPy
expression in the plain symbols ``phi``, ``dphi`` (phi') and ``h`` of
:data:`ENERGY_SYMBOLS` and in named parameters, a condition at each end
(:class:`End`: ``hinged``, ``clamped``, ``free`` or explicit), the declared
exact solution families (proved by the stage that uses them, never assumed)
and, derived from the energy, the length unit.  The constraints are the
toolkit's: h' = sin phi (multiplier Q) and the imposed displacement
Delta = int (1 - cos phi) ds (multiplier P).  The model is immutable and
hashable (the cache key of every stage); :meth:`SheetModel.text` is its
stable text form and :attr:`SheetModel.key` a digest of it.  The paper's
model is :data:`FLUID_HINGED`, the default everywhere; :data:`BUILTIN` lists
the built-in models.  :func:`derive` and :func:`governing` take the model;
:mod:`asymptotics.model_text` reads a user's model from TOML.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace
from functools import lru_cache

import sympy as sp

__all__ = [
    "s",
    "phi",
    "h",
    "Q",
    "P",
    "Ptilde",
    "Delta",
    "L",
    "C",
    "lagrangian",
    "energy_density_phi",
    "Model",
    "derive",
    "ENERGY_SYMBOLS",
    "END_KINDS",
    "End",
    "SheetModel",
    "FLUID_HINGED",
    "BUILTIN",
    "builtin",
    "Governing",
    "governing",
    "JET",
    "end_conditions",
]

s = sp.Symbol("s", real=True)
L = sp.Symbol("L", positive=True)
P = sp.Symbol("P", real=True)
Delta = sp.Symbol("Delta", real=True)
#: Value of the Hamiltonian (a first integral, since the Lagrangian has no explicit s).
C = sp.Symbol("C", real=True)
#: The shifted load, P~ = P (1 - Delta/L) - C.
Ptilde = sp.Symbol("Ptilde", real=True)

phi = sp.Function("phi", real=True)(s)
h = sp.Function("h", real=True)(s)
Q = sp.Function("Q", real=True)(s)

# Phase-space coordinates for the Legendre transform.
_p_phi, _p_h, _phi, _h, _dphi, _dh = sp.symbols("p_phi p_h phi_ h_ dphi dh", real=True)

#: The plain symbols of a model's energy density: phi, phi' and h (frozen values at one point).
ENERGY_SYMBOLS = {name: sp.Symbol(name, real=True) for name in ("phi", "dphi", "h")}
_PHI, _DPHI, _H = (ENERGY_SYMBOLS[n] for n in ("phi", "dphi", "h"))
#: Values of an end that conditions may use: the three of the energy and the multiplier Q.
END_SYMBOLS = dict(ENERGY_SYMBOLS, Q=sp.Symbol("Q", real=True))
END_KINDS = ("hinged", "clamped", "free", "explicit")


@dataclass(frozen=True)
class End:
    """The condition at one end of the sheet.

    ``hinged``: h = 0 imposed, phi free (its natural condition, zero bending
    moment dE/dphi' = 0, follows from the variation); ``clamped``: h = 0 and
    phi = 0 imposed; ``free``: both free, so both natural conditions hold
    (dE/dphi' = 0 and Q = 0); ``explicit``: the two ``conditions`` given, as
    expressions in the end values of :data:`END_SYMBOLS` that vanish there.
    """

    kind: str
    conditions: tuple = ()

    def __post_init__(self):
        if self.kind not in END_KINDS:
            raise ValueError(f"end condition must be one of {', '.join(END_KINDS)}, got {self.kind!r}")
        if self.kind == "explicit":
            if len(self.conditions) != 2:
                raise ValueError(f"an explicit end takes exactly two conditions, got {len(self.conditions)}")
            allowed = set(END_SYMBOLS.values())
            for c in self.conditions:
                extra = sp.sympify(c).free_symbols - allowed
                if extra:
                    raise ValueError(f"an end condition may use phi, dphi, h and Q only, got {sorted(map(str, extra))}")
        elif self.conditions:
            raise ValueError(f"only an explicit end takes conditions, not {self.kind!r}")

    def text(self) -> str:
        if self.kind != "explicit":
            return self.kind
        return "[" + ", ".join(f'"{sp.sstr(c)}"' for c in self.conditions) + "]"


@dataclass(frozen=True)
class SheetModel:
    """One sheet: its energy density, its ends, its parameters and its declared exact families.

    Parameters
    ----------
    name : str
        The model's name (``fluid-hinged`` for the paper's).
    energy : sympy.Expr
        Energy density per unit length in ``phi``, ``dphi`` (phi') and ``h``
        (:data:`ENERGY_SYMBOLS`) and the parameters' symbols, in units of the
        bending modulus.
    left, right : End
        End conditions at s = -L/2 and s = +L/2.
    parameters : tuple
        ``((name, value), ...)``, sorted by name; values are SymPy numbers.
    families : tuple
        Names of exact solution families the model declares (``"jacobi-periodic"``);
        a stage that uses one proves it for this model first.
    description : str
        One line for listings.

    Examples
    --------
    >>> from asymptotics.model import FLUID_HINGED
    >>> FLUID_HINGED.energy
    dphi**2/2 + h**2*cos(phi)/2
    >>> FLUID_HINGED.length_unit
    'lambda/(2 pi)'
    """

    name: str
    energy: sp.Expr
    left: End
    right: End
    parameters: tuple = ()
    families: tuple = ()
    description: str = field(default="", compare=False)

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ValueError(f"model name must be a non-empty string, got {self.name!r}")
        energy = sp.sympify(self.energy)
        object.__setattr__(self, "energy", energy)
        params = tuple(sorted((str(k), sp.nsimplify(v) if isinstance(v, (int, float)) else sp.sympify(v))
                              for k, v in dict(self.parameters).items()))
        object.__setattr__(self, "parameters", params)
        names = {p for p, _ in params}
        clash = names & (set(END_SYMBOLS) | {"pi", "P", "L", "Delta", "s"})
        if clash:
            raise ValueError(f"parameter names {sorted(clash)} are reserved (phi, dphi, h, Q, pi, P, L, Delta, s)")
        extra = {str(x) for x in energy.free_symbols} - set(ENERGY_SYMBOLS) - names
        if extra:
            raise ValueError(f"energy of model {self.name!r} uses undeclared names {sorted(extra)}; "
                             "declare them as parameters")
        if not energy.has(_DPHI):
            raise ValueError(f"energy of model {self.name!r} has no bending term (no dphi)")
        object.__setattr__(self, "families", tuple(sorted(set(self.families))))

    # ------------------------------------------------------------------ derived properties
    @property
    def parameter_values(self) -> dict:
        """{Symbol: value} for substitution into the energy."""
        return {sp.Symbol(k, real=True): v for k, v in self.parameters}

    @property
    def bound_energy(self) -> sp.Expr:
        """The energy density with the parameter values substituted."""
        e = self.energy
        # the parser builds real symbols; a hand-made model may use plain ones
        reps = {x: dict(self.parameters)[str(x)] for x in e.free_symbols if str(x) in dict(self.parameters)}
        return e.xreplace(reps)

    @property
    def has_foundation(self) -> bool:
        """Whether the energy depends on the height h (a substrate)."""
        return self.bound_energy.has(_H)

    @property
    def length_unit(self) -> str:
        """lambda/(2 pi) (bending balanced by the foundation) or, without a foundation, the sheet's length L."""
        return "lambda/(2 pi)" if self.has_foundation else "L"

    def with_ends(self, left=None, right=None, name=None) -> "SheetModel":
        """The same energy with other ends (strings or :class:`End`)."""
        as_end = lambda e, old: old if e is None else (e if isinstance(e, End) else End(e))  # noqa: E731
        left, right = as_end(left, self.left), as_end(right, self.right)
        return replace(self, left=left, right=right, name=name or self.name)

    # ------------------------------------------------------------------ text form
    def text(self) -> str:
        """The stable text form (TOML, readable by :func:`asymptotics.model_text.loads`).

        Examples
        --------
        >>> from asymptotics.model import FLUID_HINGED
        >>> print(FLUID_HINGED.text())
        name = "fluid-hinged"
        energy = "dphi**2/2 + h**2*cos(phi)/2"
        left = "hinged"
        right = "hinged"
        families = ["jacobi-periodic"]
        """
        lines = [f'name = "{self.name}"', f'energy = "{sp.sstr(self.energy, order="lex")}"']
        for side in ("left", "right"):
            end = getattr(self, side)
            lines.append(f"{side} = " + (f'"{end.kind}"' if end.kind != "explicit" else end.text()))
        if self.families:
            lines.append("families = [" + ", ".join(f'"{f}"' for f in self.families) + "]")
        if self.parameters:
            lines.append("")
            lines.append("[parameters]")
            # TOML has no rationals: a non-integer value is written as exact text ("1/2")
            lines.extend(f"{k} = {v}" if v.is_Integer else f'{k} = "{sp.sstr(v)}"' for k, v in self.parameters)
        return "\n".join(lines)

    @property
    def key(self) -> str:
        """A digest of :meth:`text`: the same across processes (Python's str hash is not)."""
        return hashlib.sha256(self.text().encode()).hexdigest()[:16]

    def __str__(self):
        return self.name


def _fluid_energy():
    return (_DPHI**2 + _H**2 * sp.cos(_PHI)) / 2


def _winkler_energy():
    return (_DPHI**2 + _H**2) / 2


#: The paper's sheet: bending, the liquid's gravity h^2 cos(phi)/2 per unit arclength, hinged ends.
FLUID_HINGED = SheetModel(
    "fluid-hinged", _fluid_energy(), End("hinged"), End("hinged"), families=("jacobi-periodic",),
    description="the paper's sheet: fluid foundation h^2 cos(phi)/2, hinged ends",
)
#: The built-in models, by name.  ``elastica`` (no foundation) defaults to pinned ends;
#: :meth:`SheetModel.with_ends` gives the others.
BUILTIN = {
    m.name: m
    for m in (
        FLUID_HINGED,
        SheetModel("fluid-clamped", _fluid_energy(), End("clamped"), End("clamped"),
                   description="fluid foundation, clamped ends (h = 0, phi = 0)"),
        SheetModel("winkler-hinged", _winkler_energy(), End("hinged"), End("hinged"),
                   description="Winkler foundation h^2/2, hinged ends"),
        SheetModel("winkler-clamped", _winkler_energy(), End("clamped"), End("clamped"),
                   description="Winkler foundation h^2/2, clamped ends"),
        SheetModel("elastica", _DPHI**2 / 2, End("hinged"), End("hinged"),
                   description="Euler elastica, no foundation (lengths in units of L); ends on request"),
    )
}


def builtin(name: str) -> SheetModel:
    """The built-in model ``name``; a clear error listing them otherwise."""
    try:
        return BUILTIN[name]
    except (KeyError, TypeError):
        raise ValueError(f"model must be one of {', '.join(BUILTIN)} (or a .toml file), got {name!r}") from None


def _sheet(sheet) -> SheetModel:
    if sheet is None:
        return FLUID_HINGED
    if not isinstance(sheet, SheetModel):
        raise TypeError(f"sheet must be a SheetModel, got {type(sheet).__name__}")
    return sheet


def _on_fields(expr):
    """A density in the plain symbols as a function of phi(s), phi'(s), h(s)."""
    return expr.xreplace({_DPHI: phi.diff(s), _PHI: phi, _H: h})


def energy_density_phi(sheet: SheetModel | None = None):
    """Integrand of E[phi], Eq. (ener-phi) for the paper's model: the model's energy density."""
    return _on_fields(_sheet(sheet).bound_energy)


def lagrangian(sheet: SheetModel | None = None):
    """Lagrangian density of Eq. (lagrangian), built from its parts.

    The energy density, minus P times the displacement density (1 - cos phi)
    less its mean Delta/L, minus Q(s) times the geometric constraint
    sin(phi) - h' = 0.
    """
    displacement_density = 1 - sp.cos(phi) - Delta / L
    constraint = sp.sin(phi) - h.diff(s)
    return energy_density_phi(sheet) - P * displacement_density - Q * constraint


@dataclass(frozen=True)
class Model:
    """The derived equations of Sec. II, each keyed by the paper's label.

    Attributes hold SymPy expressions in ``phi``, ``h`` and their s-derivatives
    (``eq_*`` are expressions equal to zero on solutions).
    """

    hamiltonian: sp.Expr  # H(phi, h, p_phi, p_h), Eq. (hamiltonian) without "= C"
    momenta: dict  # p_phi, p_h as functions of (phi', h', Q)
    hamilton_equations: dict  # the four first-order equations
    euler_lagrange: tuple  # SymPy's Euler-Lagrange equations (cross-check)
    eq_motion: sp.Expr  # Eq. (eq-motion), with p_h = Q
    eq_motion2: sp.Expr  # Eq. (eq-motion2), in terms of Ptilde
    ptilde_definition: sp.Expr  # P(1 - Delta/L) - C
    elastica_hydro: sp.Expr  # Eq. (elastica-hydro)
    main_equation: sp.Expr  # Eq. (main-equation)
    P_hinged: sp.Expr  # P at a hinged end, Eq. (P-hinged)
    energy_h: sp.Expr  # integrand of Eq. (ener-h)
    delta_h: sp.Expr  # integrand of Eq. (delta-h)


def _to_phase(expr):
    """Replace phi, h, phi', h' by plain symbols (derivatives first)."""
    return expr.subs({phi.diff(s): _dphi, h.diff(s): _dh}).subs({phi: _phi, h: _h})


def _from_phase(expr):
    return expr.subs({_phi: phi, _h: h, _dphi: phi.diff(s), _dh: h.diff(s)})


def derive(sheet: SheetModel | None = None) -> Model:
    """Derive every equation of Sec. II from :func:`lagrangian` of the model (cached per model).

    The chain is the paper's: it needs the bending energy dphi^2/2 (so that
    p_phi = phi'), and d/ds eq-motion2 proportional to sin(phi); a model
    without these gets a ``ValueError`` naming the step (the first-order
    system of every model is :func:`governing`).  ``P_hinged`` is the load at
    an end where h = 0 and phi' = 0, whatever the model's own ends.

    Examples
    --------
    >>> from asymptotics.model import derive, phi, s, Ptilde
    >>> import sympy as sp
    >>> eq = derive().main_equation
    >>> sp.simplify(eq - (phi.diff(s, 4) + sp.Rational(3, 2) * phi.diff(s)**2 * phi.diff(s, 2)
    ...                   + Ptilde * phi.diff(s, 2) + sp.sin(phi)))
    0
    """
    return _derive(_sheet(sheet))


@lru_cache(maxsize=None)
def _derive(sheet: SheetModel) -> Model:
    lag = lagrangian(sheet)
    lag_ph = _to_phase(lag.subs(Q, sp.Symbol("Q_")))
    Qs = sp.Symbol("Q_")

    # Conjugate momenta and the Legendre transform.  The Lagrangian is linear in
    # h', so p_h = Q is a constraint rather than an invertible relation; the
    # transform is still well defined because the h' terms cancel.
    p_phi_expr = sp.diff(lag_ph, _dphi)
    p_h_expr = sp.diff(lag_ph, _dh)
    if sp.simplify(p_phi_expr - _dphi) != 0:
        raise ValueError(f"model {sheet.name!r}: the Sec. II chain needs the bending energy dphi^2/2 "
                         f"(p_phi = phi'), got p_phi = {p_phi_expr}")
    H_vel = p_phi_expr * _dphi + p_h_expr * _dh - lag_ph
    dphi_of_p = sp.solve(sp.Eq(_p_phi, p_phi_expr), _dphi)[0]
    H = sp.expand(H_vel.subs(_dphi, dphi_of_p).subs(Qs, _p_h))
    if H.has(_dh):
        raise ValueError(f"model {sheet.name!r}: the Legendre transform left a velocity behind: {H}")

    hamilton = {
        "phi'": sp.diff(H, _p_phi),
        "h'": sp.diff(H, _p_h),
        "p_phi'": -sp.diff(H, _phi),
        "p_h'": -sp.diff(H, _h),
    }

    # Eq. (eq-motion): p_phi' = -dH/dphi with p_phi = phi' and p_h = Q.
    on_shell = {_phi: phi, _h: h, _p_phi: phi.diff(s), _p_h: Q}
    eq_motion = sp.expand(phi.diff(s, 2) - hamilton["p_phi'"].subs(on_shell))

    # Eq. (eq-motion2): eliminate p_h through H = C, multiply by sin(phi),
    # and collect the constants into Ptilde = P(1 - Delta/L) - C.
    p_h_of_C = sp.solve(sp.Eq(H, C), _p_h)[0]
    eq2 = sp.expand(eq_motion.subs(Q, p_h_of_C.subs(on_shell)) * sp.sin(phi))
    eq2 = sp.expand(sp.trigsimp(eq2))
    ptilde_def = P * (1 - Delta / L) - C
    eq2 = sp.expand(eq2.subs(C, P * (1 - Delta / L) - Ptilde))
    eq2 = sp.collect(sp.expand(sp.trigsimp(eq2)), Ptilde)

    # Eq. (elastica-hydro): differentiate once, use the constraint h' = sin(phi).
    constraint = {h.diff(s): sp.sin(phi)}
    d_eq2 = sp.expand(eq2.diff(s).subs(constraint))
    elastica, rem = sp.div(sp.Poly(d_eq2, sp.sin(phi)), sp.Poly(sp.sin(phi), sp.sin(phi)))
    if not rem.is_zero:
        raise ValueError(f"model {sheet.name!r}: d/ds eq-motion2 is not proportional to sin(phi)")
    elastica = sp.expand(elastica.as_expr())

    # Eq. (main-equation): differentiate once more with h' = sin(phi).
    main = sp.expand(elastica.diff(s).subs(constraint))

    # Eq. (P-hinged): at a hinged end h = 0 and h'' = phi' cos(phi) = 0, i.e. phi' = 0.
    # phi'' is shielded by a placeholder first: substituting phi' = 0 would
    # otherwise also annihilate Derivative(phi, (s, 2)) = d/ds phi'.
    ddphi = sp.Symbol("ddphi")
    at_end = eq2.subs(phi.diff(s, 2), ddphi).subs(phi.diff(s), 0).subs(h, 0)
    P_hinged = sp.solve(sp.Eq(at_end, 0), P)[0].subs(ddphi, phi.diff(s, 2))

    # Eqs. (ener-h), (delta-h): phi = asin(h') on the branch |phi| < pi/2.
    phi_of_h = sp.asin(h.diff(s))
    energy_h = sp.simplify(energy_density_phi(sheet).subs(phi, phi_of_h).doit())
    delta_h = sp.simplify((1 - sp.cos(phi)).subs(phi, phi_of_h))

    el = tuple(sp.euler_equations(lag, [phi, h, Q], s))

    return Model(
        hamiltonian=H,
        momenta={"p_phi": p_phi_expr, "p_h": p_h_expr},
        hamilton_equations=hamilton,
        euler_lagrange=el,
        eq_motion=eq_motion,
        eq_motion2=eq2,
        ptilde_definition=ptilde_def,
        elastica_hydro=elastica,
        main_equation=main,
        P_hinged=P_hinged,
        energy_h=energy_h,
        delta_h=delta_h,
    )


# --------------------------------------------------------------------------- every model
#: Jet symbols of the first-order system: values and derivatives at one point.
JET = {name: sp.Symbol(name, real=True) for name in ("phi", "dphi", "ddphi", "h", "dh", "Q", "dQ")}


@dataclass(frozen=True)
class Governing:
    """The first-order Euler-Lagrange system of a model, pointwise, and its end conditions.

    With e(phi, phi', h) the energy density, the Lagrangian
    e - P (1 - cos phi - Delta/L) - Q (sin phi - h') gives

        F_phi = d/ds(de/dphi') - de/dphi + P sin phi + Q cos phi = 0,
        F_h   = h' - sin phi = 0,
        F_Q   = Q' - de/dh = 0,

    and the constraint int (1 - cos phi) ds = Delta.  The first variation
    leaves [de/dphi' dphi + Q dh] at each end: an end where phi (h) is free
    takes de/dphi' = 0 (Q = 0).  Expressions are in the symbols of
    :data:`JET` and ``P``.
    """

    sheet: SheetModel
    F_phi: sp.Expr
    F_h: sp.Expr
    F_Q: sp.Expr
    energy: sp.Expr  # the density e in JET symbols
    moment: sp.Expr  # de/dphi', the bending moment
    ends: dict  # side -> (condition, condition), expressions in JET symbols that vanish there
    P_end: dict  # side -> P at that end (from eq-motion2), or None where the conditions are not variable = 0


def end_conditions(sheet: SheetModel, side: str) -> tuple:
    """The two conditions at the ``side`` ('left' or 'right') end, in :data:`END_SYMBOLS`."""
    sheet = _sheet(sheet)
    if side not in ("left", "right"):
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    end = getattr(sheet, side)
    moment = sp.diff(sheet.bound_energy, _DPHI)
    Qe = END_SYMBOLS["Q"]
    return {
        "hinged": (_H, moment),
        "clamped": (_H, _PHI),
        "free": (moment, Qe),
        "explicit": tuple(sp.sympify(c) for c in end.conditions),
    }[end.kind]


def governing(sheet: SheetModel | None = None) -> Governing:
    """The first-order system, end conditions and end loads of a model (cached).

    Examples
    --------
    >>> from asymptotics.model import governing, JET, P
    >>> g = governing()
    >>> g.F_phi
    P*sin(phi) + Q*cos(phi) + ddphi + h**2*sin(phi)/2
    >>> g.F_Q
    dQ - h*cos(phi)
    """
    return _governing(_sheet(sheet))


@lru_cache(maxsize=None)
def _governing(sheet: SheetModel) -> Governing:
    J = JET
    e = sheet.bound_energy.xreplace({_PHI: J["phi"], _DPHI: J["dphi"], _H: J["h"]})
    moment = sp.diff(e, J["dphi"])
    # d/ds of the moment along the jet (h' = dh, phi'' = ddphi)
    d_moment = sp.diff(moment, J["phi"]) * J["dphi"] + sp.diff(moment, J["dphi"]) * J["ddphi"] \
        + sp.diff(moment, J["h"]) * J["dh"]
    F_phi = sp.expand(d_moment - sp.diff(e, J["phi"]) + P * sp.sin(J["phi"]) + J["Q"] * sp.cos(J["phi"]))
    F_h = J["dh"] - sp.sin(J["phi"])
    F_Q = sp.expand(J["dQ"] - sp.diff(e, J["h"]))
    to_jet = {_PHI: J["phi"], _DPHI: J["dphi"], _H: J["h"], END_SYMBOLS["Q"]: J["Q"]}
    ends = {side: tuple(sp.sympify(c).xreplace(to_jet) for c in end_conditions(sheet, side))
            for side in ("left", "right")}
    P_end = {side: _load_at_end(sheet, ends[side]) for side in ("left", "right")}
    return Governing(sheet, F_phi, F_h, F_Q, e, moment, ends, P_end)


def _load_at_end(sheet, conditions):
    """P at an end from eq-motion2 (H = C) where each condition is 'variable = 0' (else None)."""
    J = JET
    bare = {J["phi"], J["dphi"], J["h"], J["Q"]}
    if not all(c in bare for c in conditions):
        return None
    try:
        eq2 = derive(sheet).eq_motion2
    except ValueError:
        return None  # the model has no eq-motion2 (non-quadratic bending): no closed end load
    ddphi = sp.Symbol("ddphi")
    eq = eq2.subs(phi.diff(s, 2), ddphi)
    zero = {J["phi"]: phi, J["dphi"]: phi.diff(s), J["h"]: h}
    for c in conditions:
        if c in zero:
            eq = eq.subs(zero[c], 0)
    if not eq.has(P):
        return None
    sol = sp.solve(sp.Eq(eq, 0), P)
    return sp.simplify(sol[0].subs(ddphi, phi.diff(s, 2))) if len(sol) == 1 else None


#: Phase-space symbols, exported for comparisons with the Hamiltonian.
phase_symbols = {"phi": _phi, "h": _h, "p_phi": _p_phi, "p_h": _p_h}
