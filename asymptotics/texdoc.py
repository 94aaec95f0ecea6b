r"""The derivations regenerated as LaTeX: ``python -m asymptotics.texdoc``.

The last stage of the pipeline (after code generation; see the package docstring).
Input: the derived expressions of :mod:`asymptotics.model`,
:mod:`asymptotics.periodic`, :mod:`asymptotics.multiscale`,
:mod:`asymptotics.fold`, :mod:`asymptotics.landau`,
:mod:`asymptotics.appendix_a` and :mod:`asymptotics.appendix_b`.  Output:
one LaTeX fragment per derivation in ``derivations/fragments/`` and the
document ``derivations/main.tex`` that ``\input`` s them:

===========================  =========================================================
``summary.tex``              every equation of the document, keyed by the paper's label
``model.tex``                Sec. II: Lagrangian -> Hamiltonian -> governing equations
``periodic.tex``             Sec. III: the exact periodic branch (MODULUS k)
``multiscale_eps2.tex``      Sec. IV A, order eps^2: the neutral curve, G_0
``multiscale_eps4.tex``      order eps^4: G_1, the amplitude equation, the wrinkle
``multiscale_eps6.tex``      order eps^6: slaved harmonics, the next-order wrinkle
``fold.tex``                 Secs. IV B-C: the fold branch (PARAMETER m)
``landau.tex``               Sec. V: the Landau expansion (through m^8), the threshold
``series.tex``               series of both branches (small k, small Delta/L, m -> 0, 1)
``appendix_a.tex``           App. A: the exact localized solutions
``appendix_b.tex``           App. B: delta_Delta, delta_P as series in lambda/L
``corrections.tex``          corrected and new results (the toolkit's findings)
===========================  =========================================================

No derived expression is typed in: every formula is the ``sympy.latex``
printing (:class:`TexPrinter`, SymPy's printer with the paper's dots and
primes for derivatives) of an expression returned by the function the
equation names.  Each equation carries the paper's ``\label`` (its tag), or
says it is new, and names the code that derives it (``module:function``)
and the test that checks it (``tests/file.py::test_name``);
``tests/test_texdoc.py`` asserts that every named function and test exists,
regenerates the files and diffs them against the committed ones, parses
the printed expressions back with ``sympy.parsing.latex`` where the
parser's grammar covers them, and compiles the document with pdflatex.

Every file is stamped (generator, SymPy version, SHA-256 of the
``sympy.sstr`` of its source expressions, "do not edit") and written
atomically with :func:`asymptotics.codegen._write_atomic`; the output
depends only on the expressions and the SymPy version (no dates).
Regenerate, check, or build the PDF with::

    python -m asymptotics.texdoc            # rewrite derivations/
    python -m asymptotics.texdoc --check    # exit 1 if anything differs
    python -m asymptotics.texdoc --pdf DIR  # rewrite, then pdflatex (twice) into DIR

Statuses: ``agrees`` (the paper's equation holds as printed), ``extended``
(the paper's equation is the leading part of what is printed here),
``corrected`` (the derivation differs from the print: a finding) and
``new`` (not in the paper).

Two results printed here are derived in :mod:`asymptotics.landau`:
:func:`~asymptotics.landau.envelope_modes`, the stability of the uniform
wrinkle envelope to both envelope parities from the engine's G_1 (the audit
reaches the same thresholds by the closed form in
``verify.claims.sec_stability``; ``tests/test_texdoc.py`` checks that the
two agree), and :func:`~asymptotics.landau.critical_point_on_branch`, the
next-order critical point put on the exact periodic branch.
"""

from __future__ import annotations

import argparse
import hashlib
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter
from tqdm import tqdm

from . import model
from ._validate import check_positive_int
from .codegen import _write_atomic
from .landau import critical_point_on_branch, envelope_modes  # noqa: F401  (re-exported)

__all__ = [
    "OUT_DIR",
    "GENERATOR",
    "PAPER_EQUATION_LABELS",
    "PAPER_SECTION_LABELS",
    "STATUSES",
    "Tex",
    "Equation",
    "Fragment",
    "TexPrinter",
    "tex",
    "printed",
    "envelope_modes",
    "critical_point_on_branch",
    "fragments",
    "equations",
    "render",
    "generate",
    "check",
    "build_pdf",
    "main",
]

OUT_DIR = Path(__file__).resolve().parent.parent / "derivations"
GENERATOR = "asymptotics.texdoc"

# The paper's equation labels in the order of the paper (from the \label commands of
# wrinkles-folds-finite-sheet.tex; A0-A1-m is in a commented-out block).
PAPER_EQUATION_LABELS = (
    "param-eq-xh", "param-eq-x", "param-eq-h", "delta-phi", "lagrangian", "hamiltonian", "eq-motion",
    "eq-motion2", "elastica-hydro", "main-equation", "P-hinged", "ener-phi", "ener-h", "delta-h", "def-g",
    "energy", "pendule", "membrane-eq", "eq-p0", "sol-pendule", "profile-period", "delta-period",
    "ypp-period", "q-s0", "phi-profile-period-hinged", "profile-period-hinged", "def-q", "p-periodic",
    "delta-period-final", "p-period-final", "pressure-wrinkle", "small-wrinkle-sym", "small-wrinkle-asym",
    "multiplescale", "def-eps", "energy4", "amplitude", "bcH", "amplitudesolution", "bcm",
    "localized-profile-multiscale", "localized-profile", "localization-length", "pressure-fold",
    "delta-first-order", "Deltam", "Deltafold", "critical-disp", "expansion-delta-loc", "expansion-p-loc",
    "A0-A1-m", "A0-A1-delta", "p-infinite", "A_0m1", "control-parameter", "H1star", "Landau", "mtau", "Pcc",
    "Deltacc", "P-small-wrinkles", "P-above-transition", "ansatz", "f-and-g", "P-localized", "f-and-g2",
    "jacobi", "sn", "cn", "dn", "sol-hinged-localized", "sol-hinged-localized-sym",
    "sol-hinged-localized-asym", "parameters-hinged", "om-hinged-sym", "om-hinged-asym", "kg-hinged-sym",
    "kg-hinged-asym", "kf-hinged", "mu-hinged", "beta-eq", "def-delta", "def-deltaD", "def-deltaP",
    "deltaDP-asymp", "amp-wrinkle",
)
# Section labels of the paper, for equations it prints without a label.
PAPER_SECTION_LABELS = (
    "sec_system", "sec_wrinkle", "sec_pressure_period", "sec_fold", "sec_pressure_fold", "sec_limit_m0",
    "sec_transition", "sec_landau", "sec_matching", "sec_discuss", "sec_exact_solution", "sec_acc_df_pf",
    "scaling",
)
STATUSES = ("agrees", "extended", "corrected", "new")

# Printed lengths (characters of LaTeX source) beyond which a sum is broken over lines.
_LINE_CHARS = 150


class Tex(str):
    """Notation typed as LaTeX (a left-hand side such as ``E[\\phi]``), never a derived expression."""


@dataclass(frozen=True)
class Equation:
    """One displayed equation: ``name = expr`` (or ``expr = 0`` when ``name`` is None).

    Parameters
    ----------
    key : str
        Unique identifier, the LaTeX ``\\label`` is ``wf:key``.
    expr : sympy.Basic
        The derived expression, exactly as returned (or renamed for display)
        by ``code``.
    name : Tex, sympy.Basic or None
        The left-hand side: notation, or a derived expression itself.
    paper : str or None
        The paper's equation label, a section label for an equation the
        paper prints without one, or None for a new result.
    status : str
        One of :data:`STATUSES`.
    code, test : str
        ``module:function`` that derives it, ``tests/file.py::test_name`` that checks it.
    note : str
        Prose (LaTeX) shown under the equation; never a derived formula.
    order : sympy.Order or None
        The remainder of a truncated series, printed after ``expr``.
    """

    key: str
    expr: sp.Basic
    name: object
    paper: str | None
    status: str
    code: str
    test: str
    note: str = ""
    order: sp.Basic | None = None

    def __post_init__(self):
        if self.status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, got {self.status!r}")
        if self.paper is not None and self.paper not in PAPER_EQUATION_LABELS + PAPER_SECTION_LABELS:
            raise ValueError(f"paper must be one of the paper's labels or None, got {self.paper!r}")
        if (self.paper is None) != (self.status == "new"):
            raise ValueError(f"{self.key}: status 'new' goes with paper=None and only with it")

    @property
    def unnumbered(self) -> bool:
        """True when the paper prints the equation without a label (tagged by its section)."""
        return self.paper in PAPER_SECTION_LABELS


@dataclass(frozen=True)
class Fragment:
    """One derivation: a file ``fragments/<name>.tex`` of prose and equations."""

    name: str
    title: str
    intro: str
    items: tuple = field(default_factory=tuple)  # Equation or str (a paragraph of prose)

    @property
    def equations(self):
        return [x for x in self.items if isinstance(x, Equation)]


# =========================================================================== printing
class TexPrinter(LatexPrinter):
    r"""SymPy's LaTeX printer with the paper's notation for profiles and envelopes.

    An undefined function of the arclength ``s`` or of the slow variable
    ``S`` prints without its argument (``h``, ``H_1``); its s-derivatives
    print with dots (``\dot{h}``, ..., ``\ddddot{\phi}``), its
    S-derivatives with primes (``H_1''``), as in the paper.  Everything
    else is SymPy's printing.

    Examples
    --------
    >>> from asymptotics import model
    >>> from asymptotics.texdoc import tex
    >>> tex(model.h.diff(model.s, 2) + model.phi)
    '\\phi + \\ddot{h}'
    """

    def __init__(self, settings=None):
        super().__init__(settings)
        from .multiscale import S

        self._variables = (model.s, S)

    def _is_field(self, f):
        return isinstance(f, AppliedUndef) and len(f.args) == 1 and f.args[0] in self._variables

    @staticmethod
    def _marked(name, n, dots):
        if dots and n <= 4:
            return {1: r"\dot{%s}", 2: r"\ddot{%s}", 3: r"\dddot{%s}", 4: r"\ddddot{%s}"}[n] % name
        if not dots and n <= 3:
            return name + "'" * n
        return "%s^{(%d)}" % (name, n)

    def _print_Function(self, expr, exp=None):
        if self._is_field(expr):
            name = self._hprint_Function(expr.func.__name__)
            return name if exp is None else "%s^{%s}" % (name, exp)
        return super()._print_Function(expr, exp)

    def _print_Derivative(self, expr):
        f = expr.expr
        if self._is_field(f) and len(expr.variable_count) == 1 and expr.variable_count[0][0] == f.args[0]:
            n = int(expr.variable_count[0][1])
            return self._marked(self._hprint_Function(f.func.__name__), n, f.args[0] == model.s)
        return super()._print_Derivative(expr)

    def _print_Subs(self, subs):
        e, variables, points = subs.args
        if (len(variables) == 1 and isinstance(e, sp.Derivative) and isinstance(e.expr, AppliedUndef)
                and e.expr.args == variables and len(e.variable_count) == 1):
            n = int(e.variable_count[0][1])
            head = self._marked(self._hprint_Function(e.expr.func.__name__), n, dots=False)
            return r"%s\left(%s\right)" % (head, self._print(points[0]))
        return super()._print_Subs(subs)


_PRINTER = None


def _printer():
    global _PRINTER
    if _PRINTER is None:
        _PRINTER = TexPrinter()
    return _PRINTER


def tex(expr) -> str:
    """``expr`` in LaTeX with :class:`TexPrinter` (``sympy.latex`` with the paper's notation)."""
    return _printer().doprint(sp.sympify(expr))


def _series_ordering(eq):
    """``(variable, +1)`` for a series about 0, ``(variable, -1)`` about oo, or None (SymPy's order)."""
    if eq.order is None or len(eq.order.variables) != 1:
        return None
    return eq.order.variables[0], (-1 if eq.order.point[0] == sp.oo else 1)


def _degree(term, var):
    # the power of var in a product (log(var) counts as order one, as in the m -> 1 series)
    deg = sp.S.Zero
    for f in sp.Mul.make_args(term):
        base, e = f.as_base_exp()
        if base == var and e.is_number:
            deg += e
    return deg


def _pieces(expr, ordering=None):
    """The printed ``expr`` cut between the terms of a sum; ``"".join`` of it is what the document prints.

    Without ``ordering`` the terms come in SymPy's order (the pieces join to
    ``tex(expr)``) and a short sum stays whole; with ``ordering = (var, sign)``
    they are sorted by the power of ``var``, ascending (sign +1) or
    descending (sign -1), SymPy's order kept among equal powers.
    """
    pr = _printer()
    whole = tex(expr)
    if not isinstance(expr, sp.Add) or (ordering is None and len(whole) <= _LINE_CHARS):
        return [whole]
    terms = pr._as_ordered_terms(expr, order=None)
    if ordering is not None:
        var, sign = ordering
        terms = sorted(terms, key=lambda term: sign * _degree(term, var))
    out = []
    for i, term in enumerate(terms):
        lead = ""
        if i:
            if term.could_extract_minus_sign():
                lead, term = " - ", -term
            else:
                lead = " + "
        piece = pr._print(term)
        if pr._needs_add_brackets(term):
            piece = r"\left(%s\right)" % piece
        out.append(lead + piece)
    if ordering is None and "".join(out) != whole:  # pragma: no cover - guards SymPy's Add printing
        raise ArithmeticError("the pieces do not reassemble the printed sum")
    return out


def _lines(pieces):
    lines, cur = [], ""
    for p in pieces:
        if cur and len(cur) + len(p) > _LINE_CHARS:
            lines.append(cur)
            cur = ""
        cur += p
    lines.append(cur)
    return lines


def printed(eq: Equation) -> str:
    """The derived expression of ``eq`` exactly as the document prints it (without line breaks)."""
    return "".join(_pieces(eq.expr, _series_ordering(eq)))


def _name_tex(name):
    return str(name) if isinstance(name, Tex) else tex(name)


def _body(eq: Equation) -> str:
    lines = _lines(_pieces(eq.expr, _series_ordering(eq)))
    tail = "" if eq.order is None else " + " + tex(eq.order)
    if eq.name is None:
        lhs, rel, rhs_last = None, "= 0", True
    else:
        lhs, rel, rhs_last = _name_tex(eq.name), "=", False
    if len(lines) == 1:
        return f"{lhs} = {lines[0]}{tail}" if lhs is not None else f"{lines[0]}{tail} = 0"
    rows = []
    for i, ln in enumerate(lines):
        last = i == len(lines) - 1
        if lhs is not None:
            rows.append((f"{lhs} &= " if i == 0 else r"&\quad ") + ln + (tail if last else ""))
        else:
            rows.append(("& " if i == 0 else r"&\quad ") + ln + ((tail + " " + rel) if last and rhs_last else ""))
    return "\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}"


def _escape(text: str) -> str:
    return text.replace("\\", r"\textbackslash{}").replace("_", r"\_").replace("&", r"\&").replace("#", r"\#")


def _tag(eq: Equation) -> str:
    if eq.paper is None:
        return r"\wftag{new}{new: %s}" % _escape(eq.key)
    label = _escape(eq.paper)
    return r"\wftag{%s}{%s%s}" % (eq.status, r"\S\," if eq.unnumbered else "", label)


def _render_equation(eq: Equation) -> str:
    note = f"{{{eq.note}}}" if eq.note else "{}"
    return (
        f"\\begin{{equation}}\\label{{wf:{eq.key}}}\n"
        f"\\wfmath{{{_body(eq)}}}\n"
        f"\\tag{{{_tag(eq)}}}\n"
        f"\\end{{equation}}\n"
        f"\\wfsrc{{{eq.status}}}{{{eq.code}}}{{{eq.test}}}{note}\n"
    )


# =========================================================================== the fragments
def _model():
    M = model.derive()
    s, L = model.s, model.L
    ps = model.phase_symbols
    rename = {ps["phi"]: sp.Symbol("phi"), ps["h"]: sp.Symbol("h"), ps["p_phi"]: sp.Symbol("p_phi"),
              ps["p_h"]: sp.Symbol("p_h")}
    T = "tests/test_model.py::"
    from .multiscale import fold_density

    half = (s, -L / 2, L / 2)
    items = (
        "Units: energies by $B$, lengths by $\\lambda/2\\pi$, so the wrinkle wavenumber is 1. "
        "A dot is $d/ds$. Everything below is derived from the Lagrangian, itself built from the "
        "energy, the displacement constraint (multiplier $P$) and the geometric constraint "
        "$\\dot h = \\sin\\phi$ (multiplier $Q$).",
        Equation("lagrangian", model.lagrangian(), Tex(r"\mathcal{L}"), "lagrangian", "agrees",
                 "asymptotics.model:lagrangian", T + "test_hamiltonian_is_the_legendre_transform_and_conserved",
                 "built from its parts (the input of the derivation)."),
        Equation("hamiltonian", M.hamiltonian.xreplace(rename), Tex(r"\mathcal{H}"), "hamiltonian", "agrees",
                 "asymptotics.model:derive", T + "test_hamiltonian_is_the_legendre_transform_and_conserved",
                 "Legendre transform; $p_\\phi = \\dot\\phi$, $p_h = Q$; its value is the constant $C$."),
        Equation("eq-motion", M.eq_motion, None, "eq-motion", "agrees", "asymptotics.model:derive",
                 T + "test_eq_motion_is_the_euler_lagrange_equation", "with $p_h = Q$."),
        Equation("ptilde", M.ptilde_definition, model.Ptilde, "eq-motion2", "agrees", "asymptotics.model:derive",
                 T + "test_eq_motion2_holds_on_the_flow", "the shifted load, defined in the text of Eq.~(eq-motion2)."),
        Equation("eq-motion2", M.eq_motion2, None, "eq-motion2", "agrees", "asymptotics.model:derive",
                 T + "test_eq_motion2_holds_on_the_flow", "$p_h$ eliminated through $\\mathcal{H} = C$."),
        Equation("elastica-hydro", M.elastica_hydro, None, "elastica-hydro", "agrees", "asymptotics.model:derive",
                 T + "test_elastica_hydro_holds_on_the_flow"),
        Equation("main-equation", M.main_equation, None, "main-equation", "agrees", "asymptotics.model:derive",
                 T + "test_main_equation_holds_on_the_flow"),
        Equation("P-hinged", M.P_hinged, model.P, "P-hinged", "agrees", "asymptotics.model:derive",
                 T + "test_P_hinged_follows_from_eq_motion2_at_a_hinged_end",
                 "at a hinged end $s = \\pm L/2$ ($h = 0$, $\\dot\\phi = 0$)."),
        Equation("ener-phi", sp.Integral(model.energy_density_phi(), half), Tex(r"E[\phi]"), "ener-phi", "agrees",
                 "asymptotics.model:energy_density_phi", T + "test_energy_and_delta_in_h_numerically"),
        Equation("ener-h", sp.Integral(M.energy_h, half), Tex(r"E[h]"), "ener-h", "agrees", "asymptotics.model:derive",
                 T + "test_energy_and_delta_in_h_numerically", "with $\\phi = \\arcsin \\dot h$."),
        Equation("delta-h", sp.Integral(M.delta_h, half), Tex(r"\Delta[h]"), "delta-h", "agrees",
                 "asymptotics.model:derive", T + "test_energy_and_delta_in_h_numerically"),
        Equation("def-g", sp.Integral(fold_density(), half), Tex(r"G = E - P\Delta"), "def-g", "agrees",
                 "asymptotics.multiscale:fold_density",
                 "tests/test_multiscale.py::test_energy_identity_dG_dsigma_is_delta",
                 "the functional the multiple-scale expansion starts from."),
    )
    return Fragment("model", "The model (Sec.~II)", "From the Lagrangian to the governing equations.", items)


def _periodic():
    from . import periodic as PB
    from .jacobi import K, jacobi_reduce

    b = PB.derive()
    k, q, u = PB.k, PB.q, PB.u
    s, L = model.s, model.L
    s0 = sp.Symbol("s_0", real=True)
    veps = sp.Symbol("varepsilon")
    F = b.h_antiderivative
    T = "tests/test_periodic_symbolic.py::"
    rows = []
    for nv in range(1, 5):
        hc = PB.hinged_check(nv)
        rows.append([hc["h(+L/2)"], hc["h''(+L/2)"], hc["h''(-L/2)"]])
    ev = PB.end_values()
    items = (
        "Sec.~III is written in the MODULUS $k$; the Jacobi functions print their PARAMETER, "
        "$\\operatorname{sn}(u\\,|\\,k^2)$, and $K(k^2)$, $E(k^2)$ are the complete integrals of parameter $k^2$. "
        "The argument is $u = q(s + s_0)$.",
        Equation("sol-pendule", PB.pendulum_phi(u), model.phi, "sol-pendule", "agrees", "asymptotics.periodic:pendulum_phi",
                 T + "test_pendulum_solution_solves_main_equation_exactly",
                 "the pendulum solution, the input; it solves Eqs.~(pendule), (energy) and (main-equation)."),
        Equation("eq-p0", b.Ptilde, model.Ptilde, "eq-p0", "agrees", "asymptotics.periodic:derive",
                 T + "test_ptilde_and_residual_numerically",
                 "the residual of Eq.~(main-equation) is linear in $\\tilde P$; its vanishing determines it."),
        Equation("pendule", b.pendulum_residual, Tex(r"\ddot\phi + q^2\sin\phi"), "pendule", "agrees",
                 "asymptotics.periodic:derive", T + "test_pendulum_solution_solves_main_equation_exactly",
                 "reduced to the Jacobi normal form, as are"),
        Equation("energy", b.energy_residual, Tex(r"\tfrac{1}{2}\dot\phi^2 + q^2(1 - \cos\phi) - 2k^2q^2"), "energy",
                 "agrees", "asymptotics.periodic:derive", T + "test_pendulum_solution_solves_main_equation_exactly"),
        Equation("membrane-eq", jacobi_reduce(sp.expand(b.main_residual.subs(model.Ptilde, b.Ptilde))),
                 Tex(r"\ddddot\phi + \tfrac{3}{2}\dot\phi^2\ddot\phi + \tilde P\ddot\phi + \sin\phi"), "membrane-eq",
                 "agrees", "asymptotics.periodic:derive", T + "test_pendulum_solution_solves_main_equation_exactly",
                 "with $\\tilde P$ of Eq.~(eq-p0)."),
        Equation("profile-period", F.subs(u, q * (s + s0)) - F.subs(u, q * (-L / 2 + s0)), Tex("h(s)"), "profile-period",
                 "corrected", "asymptotics.periodic:derive", T + "test_profile_load_and_delta_against_references",
                 "$h = \\int_{-L/2}^{s}\\sin\\phi\\,ds'$; the paper prints the opposite overall sign."),
        Equation("ypp-period", b.h_second_derivative, Tex(r"\ddot h(s)"), "ypp-period", "agrees",
                 "asymptotics.periodic:derive", T + "test_hinged_conditions_exact_and_numeric",
                 "with $u = q(s + s_0)$; it agrees with the print, i.e.\\ with the corrected sign of $h$."),
        Equation("delta-period", b.one_minus_cos_phi, Tex(r"1 - \cos\phi"), "delta-period", "agrees",
                 "asymptotics.periodic:derive", T + "test_profile_load_and_delta_against_references",
                 "the integrand of Eq.~(delta-period)."),
        Equation("phi-profile-period-hinged", PB.pendulum_phi(q * s + veps * K(k**2)), model.phi,
                 "phi-profile-period-hinged", "agrees", "asymptotics.periodic:pendulum_phi",
                 T + "test_hinged_conditions_exact_and_numeric"),
        Equation("profile-period-hinged", F.subs(u, q * s + veps * K(k**2)), Tex("h(s)"), "profile-period-hinged",
                 "corrected", "asymptotics.periodic:derive", T + "test_hinged_conditions_exact_and_numeric",
                 "hinged ends: $q = 2nK/L$, $\\varepsilon = (1 + (-1)^n)/2$; the sign as in Eq.~(profile-period)."),
        Equation("def-q", sp.Matrix(rows),
                 Tex(r"\bigl(h(\tfrac{L}{2}),\ \ddot h(\tfrac{L}{2}),\ \ddot h(-\tfrac{L}{2})\bigr)_{n=1,\dots,4}"),
                 "def-q", "agrees", "asymptotics.periodic:hinged_check", T + "test_hinged_conditions_exact_and_numeric",
                 "with $q = 2nK/L$ and the shift $\\varepsilon K$, from the quarter-period values of the Jacobi layer "
                 "(rows $n = 1, \\dots, 4$)."),
        Equation("end-cos", ev["cos_phi"], Tex(r"\cos\phi(L/2)"), "sec_pressure_period", "agrees",
                 "asymptotics.periodic:end_values", T + "test_profile_load_and_delta_against_references", "mode $n = 1$."),
        Equation("end-sin", ev["sin_phi"], Tex(r"\sin\phi(L/2)"), "sec_pressure_period", "agrees",
                 "asymptotics.periodic:end_values", T + "test_profile_load_and_delta_against_references"),
        Equation("end-phidd", ev["phi_dd"], Tex(r"\ddot\phi(L/2)"), "sec_pressure_period", "agrees",
                 "asymptotics.periodic:end_values", T + "test_profile_load_and_delta_against_references"),
        Equation("p-periodic", b.P, model.P, "p-periodic", "agrees", "asymptotics.periodic:derive",
                 T + "test_profile_load_and_delta_against_references",
                 "Eq.~(P-hinged) at the end, with $\\tilde P$ of Eq.~(eq-p0)."),
        Equation("delta-period-final", b.Delta, model.Delta, "delta-period-final", "agrees", "asymptotics.periodic:derive",
                 "tests/test_periodic_symbolic.py::test_delta_same_for_both_parities",
                 "$\\int (1 - \\cos\\phi)\\,ds$ through the Jacobi epsilon function, the same for both parities."),
        Equation("p-period-final", b.P_commensurate, model.P, "p-period-final", "agrees", "asymptotics.periodic:derive",
                 T + "test_load_series_error_falls_at_the_claimed_order", "for $L = N\\pi$, $n = N$."),
        Equation("amplitude-periodic", b.amplitude, Tex("A"), "sec_pressure_period", "agrees",
                 "asymptotics.periodic:derive",
                 "tests/test_multiscale.py::test_next_order_wrinkle_branch_matches_exact_periodic",
                 "the amplitude $2k/q$ for $L = N\\pi$."),
    )
    return Fragment("periodic", "The exact periodic branch (Sec.~III)", "", items)


def _series():
    from . import fold as FO
    from . import periodic as PB

    b = PB.derive()
    k, d = PB.k, PB.delta_ratio
    L = model.L
    m, r, t, m1 = FO.m, FO.r, FO.t, FO.m1
    # orders shared with fold.slopes and the other derivations, so that SymPy's series are computed once
    ser = PB.series_in_delta(3)
    ws = FO.weak_series(5)
    we = FO.weak_elimination(3)
    wa = FO.weak_amplitudes(3)
    st = FO.strong_series(3)
    P = model.P
    T = "tests/test_periodic_symbolic.py::"
    TF = "tests/test_fold.py::"
    A_over = ser["A_over_sqrt_delta"]
    items = (
        "The exact periodic branch about $k = 0$ and in $\\delta = \\Delta/L$ ($L = N\\pi$), by series "
        "reversion in exact arithmetic.",
        Equation("series-delta-k", PB.series_in_k(b.Delta / L, 8), Tex(r"\Delta/L"), "sec_pressure_period", "extended",
                 "asymptotics.periodic:series_in_k", T + "test_delta_series_coefficients_against_mpmath_taylor",
                 "the paper keeps $\\Delta = Lk^2$.", sp.O(k**10)),
        Equation("series-P-k", PB.series_in_k(b.P_commensurate, 8), P, "sec_pressure_period", "extended",
                 "asymptotics.periodic:series_in_k", T + "test_load_series_error_falls_at_the_claimed_order",
                 "the paper keeps $P = 2 - 2k^2$.", sp.O(k**10)),
        Equation("series-k2-delta", ser["k2"], Tex("k^2"), "sec_pressure_period", "extended",
                 "asymptotics.periodic:series_in_delta", T + "test_series_in_delta_against_closed_form", "", sp.O(d**4)),
        Equation("pressure-wrinkle", ser["P"], P, "pressure-wrinkle", "extended", "asymptotics.periodic:series_in_delta",
                 T + "test_series_in_delta_against_closed_form", "the paper keeps the first order.", sp.O(d**4)),
        Equation("amplitude-delta", A_over, Tex(r"A/\sqrt{\delta}"), "sec_pressure_period", "extended",
                 "asymptotics.periodic:series_in_delta", "tests/test_texdoc.py::test_amplitude_series_against_mpmath",
                 "the paper keeps $A = 2\\sqrt{\\Delta/L}$.", sp.O(d**3)),
        "The fold branch near the threshold, $m \\to 0$ (Sec.~IV~C), with $t = L(\\Delta - \\Delta_F)/\\pi^2$ and "
        "$r = \\sqrt{t}$:",
        Equation("expansion-delta-loc", sp.expand(sp.pi**2 / L * ws["Delta"]), model.Delta, "expansion-delta-loc", "extended",
                 "asymptotics.fold:weak_series", TF + "test_weak_series_exact_coefficients",
                 "the paper keeps the $m^2$ term.", sp.O(m**6)),
        Equation("expansion-p-loc", sp.expand(2 - sp.pi**2 / L**2 * ws["P"]), P, "expansion-p-loc", "extended",
                 "asymptotics.fold:weak_series", TF + "test_weak_series_exact_coefficients",
                 "the paper keeps the $m^2$ term.", sp.O(m**6)),
        Equation("m-of-r", we["m_of_r"], Tex("m"), None, "new", "asymptotics.fold:weak_elimination",
                 TF + "test_weak_elimination", "$m$ eliminated by series reversion.", sp.O(r**4)),
        Equation("P-Delta-weak", sp.expand(2 - sp.pi**2 / L**2 * we["p_of_t"]), P, "sec_limit_m0", "extended",
                 "asymptotics.fold:weak_elimination", TF + "test_weak_elimination",
                 "the paper keeps $P \\simeq 2 - 2\\Delta_F/L - 6(\\Delta - \\Delta_F)/L$.", sp.O(t**2)),
        Equation("A0-m", wa["A0"], Tex("A_0"), "A0-A1-m", "extended", "asymptotics.fold:weak_amplitudes",
                 TF + "test_weak_amplitudes_and_M_exp", "$A_0 = |h(0)|$ (the paper's commented-out Eq.).", sp.O(m**4)),
        Equation("A1-m", wa["A1"], Tex("A_1"), "A0-A1-m", "extended", "asymptotics.fold:weak_amplitudes",
                 TF + "test_weak_amplitudes_and_M_exp", "$A_1 = |h(\\pi)|$.", sp.O(m**4)),
        Equation("A0-delta", wa["A0_r"], Tex("A_0"), "A0-A1-delta", "agrees", "asymptotics.fold:weak_amplitudes",
                 "tests/test_texdoc.py::test_weak_amplitudes_in_delta_against_mpmath", "", sp.O(r**2)),
        Equation("A1-delta", wa["A1_r"], Tex("A_1"), "A0-A1-delta", "agrees", "asymptotics.fold:weak_amplitudes",
                 "tests/test_texdoc.py::test_weak_amplitudes_in_delta_against_mpmath", "", sp.O(r**2)),
        Equation("M-exp", wa["M_exp"], Tex(r"M_{\rm exp} = 1 - A_1/A_0"), "sec_discuss", "extended",
                 "asymptotics.fold:weak_amplitudes", TF + "test_weak_amplitudes_and_M_exp", "", sp.O(m**4)),
        "The strong limit $m \\to 1$ ($m_1 = 1 - m$; $\\log m_1$ counts as order one): exact identities on the "
        "fold branch and their series.",
        Equation("p-infinite", st["(2-P)_over_Delta^2/16"], Tex(r"(2 - P)\big/\tfrac{\Delta^2}{16}"), "p-infinite",
                 "extended", "asymptotics.fold:strong_series", TF + "test_strong_limit",
                 "exact; the paper's $P = 2 - \\Delta^2/16$ is its value at $m = 1$."),
        Equation("p-infinite-series", st["(2-P)_over_Delta^2/16_series"], Tex(r"(2 - P)\big/\tfrac{\Delta^2}{16}"),
                 "p-infinite", "extended", "asymptotics.fold:strong_series", TF + "test_strong_limit", "", sp.O(m1**3 * sp.log(m1)**3)),
        Equation("A_0m1", st["A0_over_Delta/2"], Tex(r"A_0\big/\tfrac{\Delta}{2}"), "A_0m1", "extended",
                 "asymptotics.fold:strong_series", TF + "test_strong_limit", "exact; $1$ at $m = 1$."),
        Equation("xi-strong", st["xi_times_Delta/8"], Tex(r"\xi\,\Delta/8"), "sec_pressure_fold", "extended",
                 "asymptotics.fold:strong_series", TF + "test_strong_limit", "exact; the paper's $\\xi = 8/\\Delta$ at $m = 1$."),
    )
    return Fragment("series", "Series of the two branches", "", items)


def _multiscale_eps2():
    from . import multiscale as MS

    nc = MS.neutral_curve(3)
    T = "tests/test_multiscale.py::"
    H1 = sp.Function("H_1", real=True)(MS.S)
    items = (
        "The general ansatz $h = \\epsilon\\sum_{n=0}^{3}[A_{1n}(S)\\cos n\\theta + B_{1n}(S)\\sin n\\theta]$, "
        "$\\theta = k_c s$, $S = \\epsilon s$ (the resonant $A_{11}$ is $H_1$), $P = P_W - \\epsilon^2$; the functional is "
        "$G = \\sum_n \\epsilon^n\\int g_n\\,ds$, fast-averaged and reduced by integration by parts.",
        Equation("g2-H1", nc["c1"], Tex(r"[H_1^2]\,g_2"), "sec_fold", "agrees", "asymptotics.multiscale:neutral_curve",
                 T + "test_neutral_curve_against_small_amplitude_quadrature",
                 "the coefficient of $H_1^2$ in $g_2$: the quadratic energy per length of $\\cos k_c s$."),
        Equation("neutral-curve", nc["P_W_of_k"], Tex("P_W(k_c)"), "sec_fold", "agrees",
                 "asymptotics.multiscale:neutral_curve", T + "test_neutral_curve_minimum",
                 "where $H_1$ is unconstrained; its minimum selects the carrier."),
        Equation("kc", nc["k_c"], Tex("k_c"), "sec_fold", "agrees", "asymptotics.multiscale:neutral_curve",
                 T + "test_neutral_curve_minimum"),
        Equation("PW", nc["P_W"], Tex("P_W"), "sec_fold", "agrees", "asymptotics.multiscale:neutral_curve",
                 T + "test_neutral_curve_minimum", "the threshold load of Eq.~(def-eps)."),
        Equation("g2-min", nc["g2_at_minimum"], Tex("g_2"), "sec_fold", "agrees", "asymptotics.multiscale:neutral_curve",
                 T + "test_neutral_curve_minimum",
                 "at the minimum: positive definite in every amplitude but $H_1$, $B_{11}$, so $G_0 = 0$ on the ansatz "
                 "of Eq.~(multiplescale)."),
        Equation("g3-coupling", sp.expand(nc["g3_on_neutral_curve"]).coeff(H1 * sp.Function("B_11", real=True)(MS.S).diff(MS.S)),
                 Tex(r"[H_1 B_{11}']\,g_3"), None, "new", "asymptotics.multiscale:neutral_curve",
                 T + "test_neutral_curve_minimum",
                 "on the neutral curve, proportional to $dP_W/dk_c$: the $\\epsilon^3$ term vanishes at $k_c = 1$."),
    )
    return Fragment("multiscale_eps2", "Multiple scales, order $\\epsilon^2$: the onset (Sec.~IV~A)", "", items)


def _multiscale_eps4():
    from . import multiscale as MS

    lo = MS.leading_order()
    hc = MS.hinged_condition(1)
    T = "tests/test_multiscale.py::"
    P_W = MS.P_W
    eps_of_P = [e for e in sp.solve(sp.Eq(model.P, MS.load_series(P_W)), MS.eps) if e.could_extract_minus_sign() is False]
    items = (
        Equation("multiplescale", MS.Ansatz.default(3).h(), Tex("h(s)"), "multiplescale", "agrees",
                 "asymptotics.multiscale:Ansatz", T + "test_raw_densities_match_direct_route",
                 "the ansatz of the engine (three orders shown); $H_j$ are functions of $S = \\epsilon s$. At order "
                 "$\\epsilon^6$ it needs harmonics (Sec.~\\ref{sec:multiscale_eps6})."),
        Equation("def-eps", eps_of_P[0], MS.eps, "def-eps", "agrees", "asymptotics.multiscale:load_series",
                 T + "test_neutral_curve_minimum", "the small parameter, from the engine's load series."),
        "Eq.~(multiplescale) with $H_1$ only, $P = 2 - \\epsilon^2$, $k_c = 1$; a prime is $d/dS$.",
        Equation("g1", lo.odd[1], Tex("g_1"), "sec_fold", "agrees", "asymptotics.multiscale:leading_order",
                 T + "test_g4_pinned", "the odd orders average out."),
        Equation("g3", lo.odd[3], Tex("g_3"), "sec_fold", "agrees", "asymptotics.multiscale:leading_order",
                 T + "test_g4_pinned"),
        Equation("energy4", lo.G1, Tex("g_4"), "energy4", "corrected", "asymptotics.multiscale:leading_order",
                 T + "test_g4_pinned",
                 "$G_1 = \\int g_4\\,ds$: without the prefactor $1/2$ of the print (see Sec.~\\ref{sec:corrections})."),
        Equation("boundary4", lo.boundary, Tex("B_4"), None, "new", "asymptotics.multiscale:leading_order",
                 T + "test_hinged_boundary_terms_vanish_at_leading_orders",
                 "the boundary term of the integration by parts, $[B_4]$ at $S = \\pm\\epsilon L/2$; "
                 "zero under Eq.~(bcH)."),
        Equation("amplitude", lo.amplitude_equation, None, "amplitude", "agrees", "asymptotics.multiscale:leading_order",
                 T + "test_amplitude_equation_and_wrinkle", "the Euler--Lagrange equation of $g_4$."),
        Equation("bcH", hc["ends"][1]["h''"], Tex(r"\ddot h(L/2)"), "bcH", "agrees", "asymptotics.multiscale:hinged_condition",
                 T + "test_hinged_condition",
                 "for $L = (2M+1)\\pi$; $h(\\pm L/2) = 0$ for any $H_1$, so the hinged ends ask $H_1'(\\pm\\epsilon L/2) = 0$."),
        Equation("wrinkle", lo.constant_solutions[-1], Tex(r"H_1^{W}"), "sec_fold", "agrees",
                 "asymptotics.multiscale:leading_order", T + "test_amplitude_equation_and_wrinkle",
                 "the constant solution, the wrinkle."),
        Equation("GW", lo.wrinkle_energy_per_length * model.L * MS.eps**4, Tex("G_W"), "sec_landau", "agrees",
                 "asymptotics.multiscale:leading_order", T + "test_amplitude_equation_and_wrinkle",
                 "$g_4$ at $H_1^W$, times $L\\epsilon^4$: the paper's $G_W$, which needs the corrected prefactor."),
    )
    return Fragment("multiscale_eps4", "Multiple scales, order $\\epsilon^4$: the amplitude equation (Sec.~IV~A)", "", items)


def _multiscale_eps6():
    from . import multiscale as MS

    no = MS.next_order()
    eps, S = MS.eps, MS.S
    k2, p4 = sp.symbols("k_2 p_4", real=True)
    T = "tests/test_multiscale.py::"
    A13 = sp.Function("A_13", real=True)(S)
    scal = [Equation(f"scaling-{f.func.__name__}", eps ** no.scaling[f], Tex(r"%s/H_1" % tex(f)), None, "new",
                     "asymptotics.multiscale:next_order", T + "test_next_order_structure_pinned",
                     "from where the amplitude is first forced against its quadratic term.")
            for f in sorted(no.scaling, key=lambda f: f.func.__name__)]
    items = (
        "The general ansatz with one order of amplitudes through $\\epsilon^6$, $P = 2 - \\epsilon^2 + p_4\\epsilon^4$, "
        "$k_c = 1 + k_2\\epsilon^2$; $p_4 = 0$ by Eq.~(def-eps) and $k_2 = 0$ by the hinged ends at $L = N\\pi$. "
        "None of this order is in the paper.",
        *scal,
        Equation("slaved-A13", no.slaved[A13], A13, None, "new", "asymptotics.multiscale:next_order",
                 T + "test_third_harmonic_against_exact_periodic_profile",
                 "the third harmonic, slaved algebraically; $B_{11} = \\epsilon\\beta$ obeys"),
        Equation("phase-equation", no.phase_equation, None, None, "new", "asymptotics.multiscale:next_order",
                 T + "test_next_order_structure_pinned", "forced by $H_1'$ only: $\\beta = 0$ on a uniform envelope."),
        Equation("g6", no.g6.subs({k2: 0, p4: 0}), Tex("g_6"), None, "new", "asymptotics.multiscale:next_order",
                 T + "test_next_order_wrinkle_branch_matches_exact_periodic",
                 "the $\\epsilon^6$ density with $A_{13}$ slaved, at $k_2 = p_4 = 0$."),
        Equation("g6-uniform", no.g6_uniform, Tex(r"g_6|_{H_1 = x,\ \beta = 0}"), None, "new",
                 "asymptotics.multiscale:next_order", T + "test_next_order_structure_pinned",
                 "at a constant envelope, with the load and carrier corrections kept."),
        Equation("H3-equation", no.H3_equation, None, None, "new", "asymptotics.multiscale:next_order",
                 "tests/test_texdoc.py::test_H3_equation_consistent_with_the_uniform_wrinkle",
                 "the equation of $H_3$ ($H = H_1 + \\epsilon^2 H_3$) at $k_2 = p_4 = 0$."),
        Equation("wrinkle-amplitude", no.wrinkle_amplitude, Tex("H_W"), None, "new", "asymptotics.multiscale:next_order",
                 T + "test_next_order_structure_pinned", "the uniform wrinkle through $\\epsilon^2$."),
        Equation("wrinkle-delta", no.delta_per_length, Tex(r"\Delta/L"), None, "new", "asymptotics.multiscale:next_order",
                 T + "test_next_order_structure_pinned", "", sp.O(eps**6)),
        Equation("wrinkle-load", no.load_of_delta, model.P, None, "new", "asymptotics.multiscale:next_order",
                 T + "test_next_order_wrinkle_branch_matches_exact_periodic",
                 "as on the exact periodic branch, Eq.~\\eqref{wf:pressure-wrinkle}.", sp.O(_delta_symbol() ** 3)),
        Equation("wrinkle-load-default", no.default_load_of_delta, Tex(r"P_{\rm no\ harmonics}"), None, "new",
                 "asymptotics.multiscale:next_order", T + "test_next_order_wrinkle_branch_matches_exact_periodic",
                 "what Eq.~(multiplescale) without the harmonics gives: its $\\delta^2$ term is wrong.", sp.O(_delta_symbol() ** 3)),
        Equation("threshold-q2", no.threshold_q2, Tex("q^2"), None, "new", "asymptotics.multiscale:next_order",
                 T + "test_threshold_against_shooting",
                 "envelope wavenumber at which the uniform wrinkle loses stability to $\\cos qS$.", sp.O(eps**4)),
        Equation("tauF-next", no.tau_F, Tex(r"\tau_F = \epsilon_F L"), "control-parameter", "extended",
                 "asymptotics.multiscale:next_order", T + "test_threshold_against_shooting",
                 "the paper's $2^{3/2}\\pi$ and its first correction.", sp.O(eps**4)),
    )
    return Fragment("multiscale_eps6", "Multiple scales, order $\\epsilon^6$: the next order (new)", "", items)


def _delta_symbol():
    # the symbol delta = Delta/L of multiscale.next_order's wrinkle branch
    return sp.Symbol("delta", positive=True)


def _fold():
    from . import fold as FO

    b = FO.derive()
    m = FO.m
    T = "tests/test_fold.py::"
    items = (
        "Sec.~IV is written in the PARAMETER $m = k^2$. The $G_1$ density is the engine's (Eq.~\\eqref{wf:energy4}); "
        "everything follows from it.",
        Equation("fold-amplitude-equation", b.amplitude_equation, None, "amplitude", "agrees", "asymptotics.fold:derive",
                 T + "test_density_scale_and_amplitude_equation", "from SymPy's Euler--Lagrange equations of $G_1$."),
        Equation("amplitudesolution", b.H1, Tex("H_1"), "amplitudesolution", "agrees", "asymptotics.fold:derive",
                 T + "test_branch_exact", "the dn entry of the twelve Jacobi envelopes, with"),
        Equation("kappa", b.kappa, Tex(r"\kappa"), "amplitudesolution", "agrees", "asymptotics.fold:derive",
                 T + "test_branch_exact"),
        Equation("bcm", b.eps, Tex(r"\epsilon"), "bcm", "agrees", "asymptotics.fold:derive", T + "test_branch_exact",
                 "from $\\kappa\\epsilon L = 2K(m)$, the lowest hinged mode."),
        Equation("pressure-fold", b.P, model.P, "pressure-fold", "agrees", "asymptotics.fold:derive",
                 T + "test_branch_against_orbit_quadrature", "Eq.~(def-eps)."),
        Equation("localized-profile-multiscale", b.h_multiscale, Tex("h(s)"), "localized-profile-multiscale", "agrees",
                 "asymptotics.fold:derive", T + "test_profile_hinged_and_delta_quadrature"),
        Equation("localized-profile", b.h, Tex("h(s)"), "localized-profile", "agrees", "asymptotics.fold:derive",
                 T + "test_profile_hinged_and_delta_quadrature"),
        Equation("profile-m0", b.h.subs(m, 0), Tex(r"h(s)|_{m=0}"), "sec_limit_m0", "agrees", "asymptotics.fold:derive",
                 T + "test_branch_exact"),
        Equation("localization-length", b.xi, Tex(r"\xi"), "localization-length", "agrees", "asymptotics.fold:derive",
                 T + "test_branch_against_orbit_quadrature", "$|h_{\\rm env}(0)/\\ddot h_{\\rm env}(0)|^{1/2}$."),
        Equation("xi-slow", b.xi_slow, Tex(r"\xi_S"), None, "new", "asymptotics.fold:derive", T + "test_branch_exact",
                 "the same with $d/dS$, in units of $S$."),
        Equation("delta-first-order", FO.delta_density(2)[2] * FO.eps**2, Tex(r"\langle 1 - \sqrt{1 - \dot h^2}\rangle"),
                 "delta-first-order", "agrees", "asymptotics.fold:delta_density",
                 T + "test_delta_density_against_quadrature",
                 "the fast average at leading order, $H = H_1$.", sp.O(FO.eps**4)),
        Equation("Deltam", b.Delta_eps, model.Delta, "Deltam", "agrees", "asymptotics.fold:derive",
                 T + "test_profile_hinged_and_delta_quadrature", "before Eq.~(bcm)."),
        Equation("Deltafold", b.Delta, model.Delta, "Deltafold", "agrees", "asymptotics.fold:derive",
                 T + "test_branch_against_orbit_quadrature"),
        Equation("critical-disp", b.Delta_F, Tex(r"\Delta_F = \Delta(0)"), "critical-disp", "agrees",
                 "asymptotics.fold:derive", T + "test_branch_exact"),
        Equation("PF-fold", b.P_F, Tex(r"P_F = P(0)"), "Pcc", "agrees", "asymptotics.fold:derive", T + "test_branch_exact"),
        Equation("A0-fold", b.A0, Tex(r"A_0 = |h(0)|"), "sec_limit_m0", "agrees", "asymptotics.fold:derive",
                 T + "test_branch_exact"),
        Equation("G-fold", b.G, Tex(r"\epsilon^4 G_1"), None, "new", "asymptotics.fold:derive",
                 T + "test_branch_against_orbit_quadrature", "on the lowest mode."),
        Equation("thermodynamic", b.thermodynamic_residual, Tex(r"\frac{dG}{dm} - \Delta\frac{d\epsilon^2}{dm}"), None, "new",
                 "asymptotics.fold:derive", T + "test_branch_exact",
                 "$dG/dP = -\\Delta$ on the fold branch (it fails with the printed prefactor of Eq.~(energy4))."),
    )
    return Fragment("fold", "The fold branch (Secs.~IV~B--C)", "", items)


def _landau():
    from . import fold as FO
    from . import landau as LD

    dens = LD.envelope_density()
    tau = LD.tau
    co = LD.landau_series(8, dens)
    tauF = sp.Symbol("tau_F", positive=True)
    T = "tests/test_landau.py::"
    ei = LD.envelope_integrals()
    cv = LD.critical_values()
    sl = LD.transition_slopes(dens)
    fsl = FO.slopes(3)
    r = sp.Symbol("r", positive=True)
    # Delta G is a polynomial of degree 2 in tau: printed as its two coefficients, each factored
    dG = sp.expand(LD.landau_energy(dens))
    closed = sp.factor(dG.coeff(tau, 2)) * tau**2 + sp.factor(dG.coeff(tau, 0))
    if sp.simplify(closed - dG) != 0:  # pragma: no cover - Delta G of Eq. (Landau) is quadratic in tau
        raise ArithmeticError("Delta G is not quadratic in tau")

    def coef(j):
        if j <= 6:
            test = T + "test_landau_coefficients_pinned"
        elif j == 7:
            test = T + "test_landau_series_error_falls_at_first_omitted_order"
        else:
            test = "tests/test_texdoc.py::test_landau_m8_coefficient_against_quadrature"
        status = "agrees" if j <= 4 else "extended"
        # the paper writes the coefficients with tau_F^2 = 8 pi^2
        in_tauF = sp.factor_terms(sp.expand(co[j].subs(sp.pi, tauF / (2 * sp.sqrt(2)))))
        return Equation(f"Landau-m{j}", in_tauF, Tex(r"[m^{%d}]\,\Delta G" % j), "Landau", status,
                        "asymptotics.landau:landau_series", test,
                        "" if j != 5 else "the paper stops at $m^4$.")

    items = (
        "With the control parameter $\\tau = \\epsilon L$ and the trial envelope of Eq.~(H1star), "
        "$\\Delta G = 32L(G - G_W)/\\epsilon^2$ in closed form, then in powers of $m$.",
        Equation("H1star", LD.H1star(), Tex(r"H_1^\star(S)"), "H1star", "agrees", "asymptotics.landau:H1star",
                 T + "test_landau_stationary_on_bcm_exact_and_numeric"),
        Equation("int-dn2", ei["dn2"], Tex(r"\int_{-K}^{K}\operatorname{dn}^2 du"), None, "new",
                 "asymptotics.landau:envelope_integrals", T + "test_envelope_integrals_against_quadrature"),
        Equation("int-dn4", ei["dn4"], Tex(r"\int_{-K}^{K}\operatorname{dn}^4 du"), None, "new",
                 "asymptotics.landau:envelope_integrals", T + "test_envelope_integrals_against_quadrature"),
        Equation("int-dnp2", ei["dnp2"], Tex(r"\int_{-K}^{K}(\operatorname{dn}')^2 du"), None, "new",
                 "asymptotics.landau:envelope_integrals", T + "test_envelope_integrals_against_quadrature"),
        Equation("Landau-closed", closed, Tex(r"\Delta G"), None, "new", "asymptotics.landau:landau_energy",
                 T + "test_landau_energy_closed_form_against_quadrature", "exact in $K(m)$, $E(m)$."),
        "Its coefficients, with $\\pi^2 = %s$ from Eq.~\\eqref{wf:control-parameter}, as in the paper:"
        % tex(sp.solve(sp.Eq(tauF, LD.tau_critical()), sp.pi)[0] ** 2),
        *[coef(j) for j in range(9)],
        Equation("control-parameter", LD.tau_critical(), Tex(r"\tau_F"), "control-parameter", "agrees",
                 "asymptotics.landau:tau_critical", T + "test_tau_F_and_monotonicity_certificate",
                 "the root $m = 0$ of Eq.~(bcm)."),
        Equation("bcm-tau", LD.bcm_tau(), Tex(r"\tau(m)"), "bcm", "agrees", "asymptotics.landau:bcm_tau",
                 T + "test_tau_F_and_monotonicity_certificate", "strictly increasing from $\\tau_F$."),
        Equation("mtau", LD.m_of_tau_series(3), Tex("m"), "mtau", "extended", "asymptotics.landau:m_of_tau_series",
                 T + "test_m_of_tau_series_pinned_and_against_bcm_root",
                 "$r = [(\\tau - \\tau_F)/\\tau_F]^{1/2}$; the paper keeps the first term.", sp.O(r**4)),
        Equation("mtau-m4", LD.landau_minimiser_series(dens, 4, 2), Tex(r"m_{\rm Landau,\,m^4}"), None, "new",
                 "asymptotics.landau:landau_minimiser_series", T + "test_landau_minimiser_reproduces_bcm",
                 "the minimiser of the $m^4$ truncation: its $r^2$ term is wrong; the $m^6$ truncation reproduces "
                 "Eq.~\\eqref{wf:mtau}.", sp.O(r**3)),
        Equation("Pcc", cv["P_F"], Tex("P_F"), "Pcc", "agrees", "asymptotics.landau:critical_values",
                 T + "test_critical_values_and_slopes"),
        Equation("Deltacc", cv["Delta_F"], Tex(r"\Delta_F"), "Deltacc", "agrees", "asymptotics.landau:critical_values",
                 T + "test_critical_values_and_slopes"),
        Equation("P-small-wrinkles", sl["P_wrinkle"], model.P, "P-small-wrinkles", "agrees",
                 "asymptotics.landau:transition_slopes", T + "test_critical_values_and_slopes", "below the transition."),
        Equation("slope-wrinkle", sl["slope_wrinkle"], Tex(r"(dP/d\Delta)_{\Delta_F^-}"), "sec_matching", "agrees",
                 "asymptotics.landau:transition_slopes", T + "test_critical_values_and_slopes", "leading order."),
        Equation("slope-fold", sl["slope_fold"], Tex(r"(dP/d\Delta)_{\Delta_F^+}"), "sec_matching", "agrees",
                 "asymptotics.landau:transition_slopes", T + "test_critical_values_and_slopes"),
        Equation("slope-periodic", fsl["below"], Tex(r"(dP/d\Delta)_{\Delta_F^-}"), "sec_matching", "extended",
                 "asymptotics.fold:slopes", "tests/test_fold.py::test_slopes",
                 "on the exact periodic branch at $\\Delta_F$.", sp.O(model.L**-7, (model.L, sp.oo))),
    )
    return Fragment("landau", "The Landau expansion and the transition (Sec.~V)", "", items)


def _appendix_a():
    from . import appendix_a as AA

    d = AA.derive_ansatz()
    o = AA.derive_scaled_odes()
    Q = AA.hypothesis_quartics()
    T = "tests/test_appendix_a.py::"
    y = sp.Symbol("y")
    quart = []
    for kind in ("sn", "cn", "dn"):
        a4, a2, a0, _k = AA.jacobi_quartic(kind)
        quart.append(Equation(f"quartic-{kind}", a4 * y**4 + a2 * y**2 + a0, Tex("(y')^2"), kind, "agrees",
                              "asymptotics.appendix_a:jacobi_quartic", T + "test_jacobi_quartic_numerically",
                              f"$y = \\operatorname{{{kind}}}(u, k)$ (modulus $k$)."))
    params = []
    for parity in ("sym", "asym"):
        hp = AA.hinged_parameters(parity)
        sign = "+" if parity == "sym" else "-"
        for attr, name, label in (("omega2", r"(\omega^{%s})^2" % sign, f"om-hinged-{parity}"),
                                  ("kg2", r"(k_g^{%s})^2" % sign, f"kg-hinged-{parity}"),
                                  ("kf2", r"k_f^2", "kf-hinged"), ("mu", r"\mu", "mu-hinged"),
                                  ("kappa", r"\kappa", None), ("lam", r"\lambda", None),
                                  ("Ptilde", r"\tilde P", "P-localized")):
            if parity == "asym" and attr in ("kf2", "mu", "kappa", "lam", "Ptilde"):
                same = sp.simplify(getattr(hp, attr) - getattr(AA.hinged_parameters("sym"), attr)) == 0
                if same:
                    continue
                name = name + r"^{-}"
            params.append(Equation(f"{attr}-{parity}", getattr(hp, attr), Tex(name), label, "agrees" if label else "new",
                                   "asymptotics.appendix_a:hinged_parameters",
                                   T + "test_parameters_solve_the_matching_exactly",
                                   {"sym": "symmetric family $g = \\operatorname{sn}$",
                                    "asym": "antisymmetric family $g = \\operatorname{cn}$"}[parity]
                                   + ("" if label else "; not written in the paper") + "."))
    sc = AA.slope_condition("sym")
    items = (
        "Lamb's ansatz in jet variables $(F, G, F', G')$; the Jacobi functions print their parameter, "
        "$k_f^2 = m_f$, $k_g^2 = m_g$.",
        Equation("ansatz", d.phi, model.phi, "ansatz", "agrees", "asymptotics.appendix_a:derive_ansatz",
                 T + "test_sine_gordon_sign_convention_exact",
                 "solves $\\phi_{ss} - \\phi_{tt} = \\sin\\phi$ given Eqs.~(f-and-g)."),
        Equation("f-and-g-F", Q[AA.F], Tex("(F')^2"), "f-and-g", "agrees", "asymptotics.appendix_a:hypothesis_quartics",
                 T + "test_jet_normal_form_reduces_the_hypothesis_to_zero", "the hypothesis (an input)."),
        Equation("f-and-g-G", Q[AA.G], Tex("(G')^2"), "f-and-g", "agrees", "asymptotics.appendix_a:hypothesis_quartics",
                 T + "test_jet_normal_form_reduces_the_hypothesis_to_zero"),
        Equation("P-localized", d.Ptilde, model.Ptilde, "P-localized", "agrees", "asymptotics.appendix_a:derive_ansatz",
                 T + "test_ptilde_of_the_ansatz_exact", "with $t = s$ in Eq.~(main-equation)."),
        Equation("f-and-g2-f", o.fprime2, Tex("(f')^2"), "f-and-g2", "agrees", "asymptotics.appendix_a:derive_scaled_odes",
                 T + "test_scaled_odes_against_concrete_jacobi_functions", "$F = Af(\\beta s)$."),
        Equation("f-and-g2-g", o.gprime2, Tex("(g')^2"), "f-and-g2", "agrees", "asymptotics.appendix_a:derive_scaled_odes",
                 T + "test_scaled_odes_against_concrete_jacobi_functions", "$G = 1/g(\\omega s)$."),
        *quart,
        *[Equation(f"sol-hinged-localized-{par}", AA.localized_phi(par), model.phi, f"sol-hinged-localized-{par}",
                   "agrees", "asymptotics.appendix_a:localized_phi",
                   T + {"sym": "test_sine_gordon_and_main_equation_numerically",
                        "asym": "test_parameters_make_the_odes_hold_numerically"}[par],
                   {"sym": "symmetric: $f = \\operatorname{cn}$, $g = \\operatorname{sn}$, $m_f = k_f^2$, $m_g = (k_g^+)^2$.",
                    "asym": "antisymmetric: $g = \\operatorname{cn}$, $m_g = (k_g^-)^2$."}[par])
          for par in ("sym", "asym")],
        "Coefficient matching of Eqs.~(f-and-g2) against these quartics ($f = \\operatorname{cn}$); "
        "the paper prints the moduli, here their squares:",
        *params,
        Equation("beta-eq", AA.y / AA.x, sc["lhs"], "beta-eq", "agrees", "asymptotics.appendix_a:slope_condition",
                 T + "test_slope_condition_exact", "$\\dot\\phi(L/2) = 0$; $x = \\beta L/2$, $y = \\omega^+ L/2$."),
    )
    return Fragment("appendix_a", "Exact localized solutions (Appendix~A)", "", items)


def _appendix_b():
    from . import appendix_b as AB

    cv = AB.critical_values_in_y()
    ds = AB.delta_series(3)
    dy = AB.delta_series_in_y(3)
    di = AB.delta_derivative_identity()
    y, w = AB.y, AB.w
    T = "tests/test_appendix_b.py::"
    items = (
        "$y = \\lambda/L$, $w = y^2$, $x = k^2$; the periodic branch for $L = N\\pi$.",
        Equation("PF-y", cv["P_F"], Tex("P_F"), "Pcc", "agrees", "asymptotics.appendix_b:critical_values_in_y",
                 T + "test_critical_values_in_y"),
        Equation("DeltaF-y", cv["Delta_F_over_L"], Tex(r"\Delta_F/L"), "Deltacc", "agrees",
                 "asymptotics.appendix_b:critical_values_in_y", T + "test_critical_values_in_y"),
        Equation("x-bar", ds["x_bar"], Tex(r"\bar k_c^2"), None, "new", "asymptotics.appendix_b:delta_series",
                 T + "test_delta_series_against_undetermined_coefficients",
                 "the root of $P(\\bar k_c) = P_F$, Eq.~(def-deltaD).", sp.O(w**4)),
        Equation("x-tilde", ds["x_tilde"], Tex(r"\tilde k_c^2"), None, "new", "asymptotics.appendix_b:delta_series",
                 T + "test_delta_series_against_undetermined_coefficients",
                 "the root of $\\Delta(\\tilde k_c) = \\Delta_F$, Eq.~(def-deltaP).", sp.O(w**4)),
        Equation("delta-Delta", dy["delta_Delta"], Tex(r"\delta_\Delta"), "deltaDP-asymp", "extended",
                 "asymptotics.appendix_b:delta_series_in_y", T + "test_delta_series_pinned",
                 "the paper keeps the first term.", sp.O(y**8)),
        Equation("delta-P", dy["delta_P"], Tex(r"\delta_P"), "deltaDP-asymp", "extended",
                 "asymptotics.appendix_b:delta_series_in_y", T + "test_delta_series_pinned",
                 "the paper keeps the first term.", sp.O(y**8)),
        Equation("delta-monotone", di["positive_form"], Tex(r"\frac{d(\Delta/L)}{dm}"), None, "new",
                 "asymptotics.appendix_b:delta_derivative_identity", T + "test_delta_derivative_identity",
                 "manifestly positive: $\\tilde k_c$ is unique."),
    )
    return Fragment("appendix_b", "Accuracy of $\\Delta_F$ and $P_F$ (Appendix~B)", "", items)


def _corrections():
    from . import fold as FO
    from . import multiscale as MS

    no = MS.next_order()
    L = model.L
    env = envelope_modes(2)
    T = "tests/test_texdoc.py::"
    xi = FO.xi_equals_L(30)
    items = (
        "What the toolkit's derivations change in the paper. Corrected equations elsewhere in this document: the sign "
        "of the profile, Eqs.~\\eqref{wf:profile-period} and \\eqref{wf:profile-period-hinged}; the prefactor of "
        "Eq.~\\eqref{wf:energy4}. Extended: the Landau coefficients beyond $m^4$ (Sec.~\\ref{sec:landau}) and "
        "the order $\\epsilon^6$ (Sec.~\\ref{sec:multiscale_eps6}).",
        "\\paragraph{The prefactor of Eq.~(energy4).} On the wrinkle, $dG/dP = -\\Delta$ requires "
        "$8g(H_W)/H_W^2 = 1$; the derived density meets it, the printed one (with its $1/2$) gives",
        Equation("energy4-printed-ratio", FO.wrinkle_consistency(FO.PAPER_ENERGY4)["ratio"],
                 Tex(r"8g(H_W)/H_W^2\big|_{\rm printed}"), "energy4", "corrected", "asymptotics.fold:wrinkle_consistency",
                 "tests/test_fold.py::test_density_scale_and_amplitude_equation"),
        Equation("energy4-derived-ratio", FO.wrinkle_consistency(FO.envelope_density())["ratio"],
                 Tex(r"8g(H_W)/H_W^2\big|_{\rm derived}"), "energy4", "corrected", "asymptotics.fold:wrinkle_consistency",
                 "tests/test_fold.py::test_density_scale_and_amplitude_equation"),
        "\\paragraph{The critical point to next order.} From $\\tau_F$ of Eq.~\\eqref{wf:tauF-next} and the "
        "wrinkle's $\\Delta/L$, Eq.~\\eqref{wf:wrinkle-delta}:",
        Equation("Pcc-next", no.P_F, Tex("P_F"), "Pcc", "extended", "asymptotics.multiscale:next_order",
                 "tests/test_multiscale.py::test_next_order_structure_pinned", "", sp.O(L**-6, (L, sp.oo))),
        Equation("Deltacc-next", no.Delta_F, Tex(r"\Delta_F"), "Deltacc", "extended", "asymptotics.multiscale:next_order",
                 "tests/test_multiscale.py::test_next_order_structure_pinned", "", sp.O(L**-5, (L, sp.oo))),
        Equation("critical-on-branch", critical_point_on_branch(), Tex(r"P_{\rm periodic}(\Delta_F) - P_F"), None, "new",
                 "asymptotics.landau:critical_point_on_branch", T + "test_next_order_critical_point_on_the_periodic_branch",
                 "the exact periodic branch, Eq.~\\eqref{wf:pressure-wrinkle}, passes through the next-order critical "
                 "point: the mismatch $\\delta_P$ of Appendix~B starts two orders later.", sp.O(L**-6, (L, sp.oo))),
        "\\paragraph{Wrinkles are unstable from $%s$.} Allowing envelopes of both parities, the second " % tex(
            env["ratio"] * sp.Symbol("Delta_F")) +
        "variation of $\\int G_1\\,dS$ about $H_W$ on the hinged modes $\\cos(n\\pi(S + \\tau/2)/\\tau)$:",
        *[Equation(f"odd-lambda-{n}", env["modes"][n]["lambda"], Tex(r"\lambda_{%d}(\tau)" % n), None, "new",
                   "asymptotics.landau:envelope_modes", T + "test_envelope_modes_match_the_stability_claim",
                   f"mode $n = {n}$, {env['modes'][n]['parity']}.") for n in (1, 2)],
        *[Equation(f"odd-tau-{n}", env["modes"][n]["tau_n"], Tex(r"\tau_{%d}" % n), None, "new",
                   "asymptotics.landau:envelope_modes", T + "test_envelope_modes_match_the_stability_claim",
                   "" if n == 1 else "the even mode at $\\tau_F$, the paper's threshold.") for n in (1, 2)],
        Equation("odd-ratio", env["ratio"], Tex(r"\Delta_1/\Delta_F"), None, "new", "asymptotics.landau:envelope_modes",
                 T + "test_envelope_modes_match_the_stability_claim",
                 "the lopsided mode leaves $\\Delta$ unchanged to first order ($\\int H_W\\,\\delta H\\,dS = %s$), so the "
                 "uniform wrinkle is unstable at fixed load and at fixed displacement beyond $\\Delta_1$, before the even "
                 "mode, contrary to Sec.~V and Fig.~5; the full linearised problem agrees "
                 "(\\path{tests/test_stability.py})." % tex(env["modes"][1]["dDelta"])),
        "\\paragraph{Where $\\xi = L$ (Sec.~VI).}",
        Equation("xi-L-m", sp.Float(str(xi["m"]), 15), Tex(r"m_{\xi = L}"), "sec_fold", "agrees",
                 "asymptotics.fold:xi_equals_L", "tests/test_fold.py::test_xi_equals_L_and_excess"),
        Equation("xi-L-excess", sp.Float(str(xi["excess"]), 15), Tex(r"\Delta(m_{\xi = L})/\Delta_F - 1"), "sec_discuss",
                 "corrected", "asymptotics.fold:xi_equals_L", "tests/test_fold.py::test_xi_equals_L_and_excess",
                 "the paper says $0.4\\,\\%$."),
    )
    return Fragment("corrections", "Corrected and new results", "", items)


_BUILDERS = (
    ("model", _model), ("periodic", _periodic), ("multiscale_eps2", _multiscale_eps2),
    ("multiscale_eps4", _multiscale_eps4), ("multiscale_eps6", _multiscale_eps6), ("fold", _fold),
    ("landau", _landau), ("series", _series), ("appendix_a", _appendix_a), ("appendix_b", _appendix_b),
    ("corrections", _corrections),
)


_FRAGMENTS = []


def fragments(progress: bool = False) -> tuple:
    """Every :class:`Fragment` of the document, in order (cached; about 20 s of CPU on the first call).

    ``progress`` shows a tqdm bar while the derivations run.
    """
    if _FRAGMENTS:
        return _FRAGMENTS[0]
    out = []
    for name, build in tqdm(_BUILDERS, desc="texdoc", disable=not progress, leave=False):
        frag = build()
        if frag.name != name:  # pragma: no cover - a builder returned the wrong fragment
            raise ArithmeticError(f"builder {name} returned {frag.name}")
        out.append(frag)
    keys = [eq.key for f in out for eq in f.equations]
    dup = {k for k in keys if keys.count(k) > 1}
    if dup:
        raise ValueError(f"duplicate equation keys: {sorted(dup)}")
    _FRAGMENTS.append(tuple(out))
    return _FRAGMENTS[0]


def equations() -> list:
    """All equations of the document, in order."""
    return [eq for f in fragments() for eq in f.equations]


# =========================================================================== rendering
def _source_hash(eqs) -> str:
    text = "\n".join(
        f"{e.key}: {sp.sstr(e.name) if not isinstance(e.name, Tex) else str(e.name)} = {sp.sstr(e.expr)}"
        f" + {sp.sstr(e.order)} [{e.paper}|{e.status}|{e.code}|{e.test}|{e.note}]"
        for e in eqs)
    return hashlib.sha256(text.encode()).hexdigest()


def _stamp(desc: str, digest: str) -> str:
    return (
        f"% {desc}\n"
        f"% Generated by {GENERATOR} (regenerate: python -m {GENERATOR}) -- DO NOT EDIT.\n"
        f"% SymPy version: {sp.__version__}\n"
        f"% Source expressions SHA-256: {digest}\n"
    )


def _render_fragment(frag: Fragment) -> str:
    parts = [_stamp(f"Fragment '{frag.name}' of derivations/main.tex.", _source_hash(frag.equations)),
             f"\\section{{{frag.title}}}\\label{{sec:{frag.name}}}\n"]
    if frag.intro:
        parts.append(frag.intro + "\n")
    for item in frag.items:
        parts.append(_render_equation(item) if isinstance(item, Equation) else item + "\n")
    return "\n".join(parts)


def _render_summary(frags) -> str:
    eqs = [e for f in frags for e in f.equations]
    counts = {s: sum(e.status == s for e in eqs) for s in STATUSES}
    labelled = sum(e.paper is not None and not e.unnumbered for e in eqs)
    unnumbered = sum(e.unnumbered for e in eqs)
    covered = sorted({e.paper for e in eqs if e.paper in PAPER_EQUATION_LABELS}, key=PAPER_EQUATION_LABELS.index)
    missing = [lab for lab in PAPER_EQUATION_LABELS if lab not in covered]
    rows = []
    for e in eqs:
        lab = "new: " + _escape(e.key) if e.paper is None else (r"\S\," if e.unnumbered else "") + _escape(e.paper)
        rows.append(f"\\wftag{{{e.status}}}{{{lab}}} & \\wfstatus{{{e.status}}} & \\pageref{{wf:{e.key}}} & "
                    f"\\path{{{e.code}}} \\\\")
    body = "\n".join(rows)
    return (
        _stamp("Fragment 'summary' of derivations/main.tex.", _source_hash(eqs))
        + "\\section{Summary}\\label{sec:summary}\n\n"
        f"{len(eqs)} equations: {labelled} carry an equation label of the paper, {unnumbered} are equations the paper "
        f"prints without a label (tagged \\S\\ with their section), {counts['new']} are new. By status: "
        f"{counts['agrees']} agree with the print, {counts['extended']} extend it (the paper's is the leading part), "
        f"{counts['corrected']} correct it, {counts['new']} are new. Of the paper's {len(PAPER_EQUATION_LABELS)} equation "
        f"labels, {len(covered)} are regenerated here; not regenerated: {{\\raggedright "
        + ", ".join(r"\texttt{%s}" % _escape(x) for x in missing) + ".\\par}\n\n"
        "\\begin{longtable}{@{}llrp{0.45\\linewidth}@{}}\n\\toprule\n"
        "tag & status & page & derived by \\\\\n\\midrule\n\\endhead\n"
        + body + "\n\\bottomrule\n\\end{longtable}\n"
    )


_PREAMBLE = r"""\documentclass[10pt]{article}
\usepackage[a4paper,margin=2cm]{geometry}
\usepackage{amsmath,amssymb}
\usepackage{graphicx}
\usepackage{xcolor}
\usepackage{longtable,booktabs}
\usepackage[hidelinks]{hyperref}
\allowdisplaybreaks
\setlength{\parindent}{0pt}
\setlength{\parskip}{4pt}
\colorlet{wf-agrees}{black}
\colorlet{wf-extended}{green!40!black}
\colorlet{wf-corrected}{red!75!black}
\colorlet{wf-new}{blue!70!black}
% an equation wider than the text is scaled down to fit next to its tag
\newcommand{\wfmath}[1]{\sbox0{$\displaystyle #1$}\ifdim\wd0>0.8\linewidth
  \resizebox{0.8\linewidth}{!}{\usebox0}\else\usebox0\fi}
\newcommand{\wftag}[2]{\textcolor{wf-#1}{\texttt{#2}}}
\newcommand{\wfstatus}[1]{\textcolor{wf-#1}{#1}}
\newcommand{\wfbadge}[1]{\colorbox{wf-#1!12}{\textcolor{wf-#1}{\textbf{#1}}}\ }
% status badge and note, then the code that derives the equation and the test that checks it
\newcommand{\wfsrc}[4]{{\footnotesize\raggedright\wfsrcbadge{#1}\ifx\relax#4\relax\else#4\\\fi
  \textcolor{black!55}{derived by \path{#2};\enspace checked by \path{#3}}\par}\medskip}
\makeatletter
\newcommand{\wfsrcbadge}[1]{\def\wf@s{#1}\def\wf@a{agrees}\ifx\wf@s\wf@a\else\wfbadge{#1}\fi}
\makeatother
"""


def _render_main(frags, texts) -> str:
    names = ["summary"] + [f.name for f in frags]
    digest = hashlib.sha256("\n".join(texts[f"fragments/{n}.tex"] for n in names).encode()).hexdigest()
    inputs = "\n".join(f"\\input{{fragments/{n}}}" for n in names)
    return (
        _stamp("The derivations of Oshri, Brau & Diamant, regenerated from asymptotics/.", digest)
        + _PREAMBLE
        + "\\title{Wrinkles and folds in a fluid-supported sheet of finite size:\\\\ the derivations, regenerated}\n"
        "\\author{generated by \\texttt{python -m asymptotics.texdoc}}\n"
        f"\\date{{SymPy {sp.__version__}}}\n"
        "\\begin{document}\n\\maketitle\n\n"
        "Every formula below is the SymPy printing of an expression derived by the code it names, and is checked by the "
        "test it names. Each equation is tagged with the label it has in the paper (\\S\\ and a section label when the "
        "paper prints it without one), or \\wftag{new}{new}. Colours: \\wfstatus{agrees}, \\wfstatus{extended} (the "
        "paper's equation is the leading part), \\wfstatus{corrected} (the print differs: a finding), \\wfstatus{new}. "
        "A dot is $d/ds$, a prime $d/dS$ ($S = \\epsilon s$); lengths are in units of $\\lambda/2\\pi$. The Jacobi "
        "functions print their parameter, $\\operatorname{sn}(u\\,|\\,m)$, and $K(m)$, $E(m)$ are the complete "
        "integrals of parameter $m$.\n\n"
        + inputs + "\n\\end{document}\n"
    )


def render(progress: bool = False) -> dict:
    """``{path relative to derivations/: text}`` of every generated file (deterministic)."""
    frags = fragments(progress)
    texts = {f"fragments/{f.name}.tex": _render_fragment(f) for f in frags}
    texts["fragments/summary.tex"] = _render_summary(frags)
    texts["main.tex"] = _render_main(frags, texts)
    return texts


def generate(out_dir: Path | str = OUT_DIR, progress: bool = False) -> list:
    """Write every generated file into ``out_dir`` (atomically); return the paths written."""
    out_dir = Path(out_dir)
    paths = []
    for rel, text in render(progress).items():
        p = out_dir / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        _write_atomic(p, text)
        paths.append(p)
    return paths


def check(out_dir: Path | str = OUT_DIR) -> list:
    """Relative paths whose content differs from a fresh :func:`render` (missing and stale ones included)."""
    out_dir = Path(out_dir)
    texts = render()
    bad = [rel for rel, text in texts.items()
           if not (out_dir / rel).exists() or (out_dir / rel).read_text(encoding="utf-8") != text]
    frag_dir = out_dir / "fragments"
    if frag_dir.is_dir():
        bad += sorted(f"fragments/{p.name}" for p in frag_dir.glob("*.tex") if f"fragments/{p.name}" not in texts)
    return sorted(bad)


def build_pdf(out_dir: Path | str, src_dir: Path | str = OUT_DIR, runs: int = 2) -> Path:
    """Compile ``src_dir/main.tex`` with pdflatex ``runs`` times into ``out_dir``; return the PDF's path.

    Raises
    ------
    ValueError
        If ``runs`` is not an integer >= 1.
    FileNotFoundError
        If pdflatex is not on PATH.
    RuntimeError
        If pdflatex fails (the end of its log is in the message).
    """
    runs = check_positive_int("runs", runs)
    exe = shutil.which("pdflatex")
    if exe is None:
        raise FileNotFoundError("pdflatex is not on PATH (Debian: texlive-latex-base, -latex-recommended, "
                                "-fonts-recommended)")
    out_dir, src_dir = Path(out_dir).resolve(), Path(src_dir).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    for _ in range(runs):
        res = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", f"-output-directory={out_dir}",
                              "main.tex"], cwd=src_dir, capture_output=True, text=True, check=False)
        if res.returncode != 0:
            raise RuntimeError(f"pdflatex failed ({res.returncode}):\n{res.stdout[-3000:]}")
    return out_dir / "main.pdf"


def _model_main(args) -> int:
    from . import model_text, texmodel

    if args.check:
        print("--check applies to derivations/, not to --model", file=sys.stderr)
        return 2
    try:
        sheet = model_text.resolve(args.model, model_text.parse_params(args.param))
    except ValueError as exc:
        print(f"python -m {GENERATOR}: error: --model: {exc}", file=sys.stderr)
        return 2
    out = Path("report/models" if args.out == str(OUT_DIR) else args.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / texmodel.filename(sheet)
    _write_atomic(path, texmodel.document(sheet))
    print(path)
    if args.pdf:
        exe = shutil.which("pdflatex")
        if exe is None:
            raise FileNotFoundError("pdflatex is not on PATH (Debian: texlive-latex-base, -latex-recommended, "
                                    "-fonts-recommended)")
        pdf_dir = Path(args.pdf).resolve()
        pdf_dir.mkdir(parents=True, exist_ok=True)
        res = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", f"-output-directory={pdf_dir}",
                              path.name], cwd=path.parent, capture_output=True, text=True, check=False)
        if res.returncode != 0:
            raise RuntimeError(f"pdflatex failed ({res.returncode}):\n{res.stdout[-3000:]}")
        print(pdf_dir / path.with_suffix(".pdf").name)
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog=f"python -m {GENERATOR}",
                                 description="Regenerate derivations/ (LaTeX fragments and main.tex) from the code.")
    ap.add_argument("--out", default=str(OUT_DIR), help="folder of main.tex and fragments/ (default: derivations/)")
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 if a file differs from the code")
    ap.add_argument("--pdf", metavar="DIR", help="also compile main.tex with pdflatex (twice) into DIR")
    ap.add_argument("--model", metavar="M",
                    help="instead: the derivations of one sheet model (a built-in name or a .toml file) as a "
                         "standalone document model-<name>.tex in --out (default report/models)")
    ap.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                    help="with --model: set a model parameter (repeatable)")
    args = ap.parse_args(argv)
    if args.model is not None:
        return _model_main(args)
    if args.check:
        bad = check(args.out)
        for rel in bad:
            print(f"differs: {rel}", file=sys.stderr)
        if bad:
            print(f"regenerate with: python -m {GENERATOR}", file=sys.stderr)
            return 1
        return 0
    for p in generate(args.out, progress=True):
        print(p)
    if args.pdf:
        print(build_pdf(args.pdf, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
