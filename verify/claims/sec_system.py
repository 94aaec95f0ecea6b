"""Claims of Sec. II (system and governing equation).

The paper's printed equations are transcribed here, in the ``paper=``
builders; the checks compare them with what :mod:`asymptotics.model` derives
from the Lagrangian alone.
"""

from __future__ import annotations

import sympy as sp

from asymptotics import model as M
from asymptotics.model import Delta, L, P, Ptilde, h, phi, s

from .base import Outcome, claim, perturb
from .compare import compare

SEC = "sec_system"
d = sp.Derivative


def _ph(j=1):
    return phi.diff(s, j)


# --- transcriptions of the paper's printed equations -------------------------
def paper_lagrangian():
    Q = sp.Function("Q", real=True)(s)
    return _ph() ** 2 / 2 + h**2 * sp.cos(phi) / 2 - P * (1 - sp.cos(phi) - Delta / L) - Q * (sp.sin(phi) - h.diff(s))


def paper_hamiltonian():
    ph = M.phase_symbols
    return (
        ph["p_phi"] ** 2 / 2
        + ph["p_h"] * sp.sin(ph["phi"])
        - ph["h"] ** 2 * sp.cos(ph["phi"]) / 2
        + P * (1 - sp.cos(ph["phi"]) - Delta / L)
    )


def paper_eq_motion():
    Q = sp.Function("Q", real=True)(s)  # p_h = Q
    return _ph(2) + (h**2 / 2 + P) * sp.sin(phi) + Q * sp.cos(phi)


def paper_eq_motion2():
    return _ph(2) * sp.sin(phi) - _ph() ** 2 * sp.cos(phi) / 2 + h**2 / 2 + P - Ptilde * sp.cos(phi)


def paper_elastica_hydro():
    return _ph(3) + (_ph() ** 2 / 2 + Ptilde) * _ph() + h


def paper_main_equation():
    return _ph(4) + sp.Rational(3, 2) * _ph() ** 2 * _ph(2) + Ptilde * _ph(2) + sp.sin(phi)


def paper_P_hinged():
    return Ptilde * sp.cos(phi) - _ph(2) * sp.sin(phi)


def paper_ener_h():
    return (h.diff(s, 2) ** 2 / (1 - h.diff(s) ** 2) + h**2 * sp.sqrt(1 - h.diff(s) ** 2)) / 2


def paper_delta_h():
    return 1 - sp.sqrt(1 - h.diff(s) ** 2)


def _equation_outcome(derived, paper, *, allow_factor=False, note=""):
    res = compare(derived, paper, allow_factor=allow_factor)
    ok = res["exact"] and res["max_rel_diff"] < 1e-25
    evidence = {"route": "exact simplification of the difference + 12 random points at 30 digits", **res}
    if note:
        evidence["note"] = note
    if ok:
        return Outcome("holds", sp.sstr(derived), evidence)
    return Outcome("wrong", sp.sstr(derived), evidence, corrected=f"derived: {sp.sstr(derived)} = 0")


@claim("lagrangian", SEC, "L = phi'^2/2 + h^2 cos(phi)/2 - P(1 - cos phi - Delta/L) - Q(s)(sin phi - h')", paper=paper_lagrangian, mutation=perturb())
def _lagrangian(ctx, paper):
    return _equation_outcome(
        M.lagrangian(), paper,
        note="built from the energy (ener-phi), the displacement (delta-phi) and h' = sin(phi)",
    )


@claim("hamiltonian", SEC, "H = p_phi^2/2 + p_h sin(phi) - h^2 cos(phi)/2 + P(1 - cos phi - Delta/L) = C", paper=paper_hamiltonian, mutation=perturb())
def _hamiltonian(ctx, paper):
    return _equation_outcome(ctx.model.hamiltonian, paper, note="Legendre transform; p_phi = phi', p_h = Q")


@claim("eq-motion", SEC, "phi'' + (h^2/2 + P) sin(phi) + p_h cos(phi) = 0", paper=paper_eq_motion, mutation=perturb())
def _eq_motion(ctx, paper):
    el = ctx.model.euler_lagrange[0]
    cross = compare(el.lhs - el.rhs, -paper)
    out = _equation_outcome(ctx.model.eq_motion, paper)
    out.evidence["euler_lagrange_cross_check"] = cross
    if not (cross["exact"] and cross["max_rel_diff"] < 1e-25):
        return Outcome("wrong", out.derived, out.evidence, corrected="Euler-Lagrange equation disagrees")
    return out


@claim("eq-motion2", SEC, "phi'' sin(phi) - phi'^2 cos(phi)/2 + h^2/2 + P - Ptilde cos(phi) = 0, Ptilde = P(1 - Delta/L) - C", paper=paper_eq_motion2, mutation=perturb())
def _eq_motion2(ctx, paper):
    out = _equation_outcome(ctx.model.eq_motion2, paper)
    out.evidence["Ptilde"] = sp.sstr(ctx.model.ptilde_definition)
    return out


@claim("elastica-hydro", SEC, "phi''' + (phi'^2/2 + Ptilde) phi' + h = 0", paper=paper_elastica_hydro, mutation=perturb())
def _elastica(ctx, paper):
    return _equation_outcome(ctx.model.elastica_hydro, paper, note="d/ds eq-motion2 = sin(phi) * (this)")


@claim("main-equation", SEC, "phi'''' + (3/2) phi'^2 phi'' + Ptilde phi'' + sin(phi) = 0", paper=paper_main_equation, mutation=perturb())
def _main(ctx, paper):
    return _equation_outcome(ctx.model.main_equation, paper)


@claim("P-hinged", SEC, "P = Ptilde cos(phi(+-L/2)) - phi''(+-L/2) sin(phi(+-L/2))", paper=paper_P_hinged, mutation=perturb())
def _P_hinged(ctx, paper):
    return _equation_outcome(ctx.model.P_hinged, paper, note="eq-motion2 at h = 0, phi' = 0")


@claim("ener-h", SEC, "E[h] = 1/2 int (h''^2/(1 - h'^2) + h^2 sqrt(1 - h'^2)) ds", paper=paper_ener_h, mutation=perturb())
def _ener_h(ctx, paper):
    return _equation_outcome(ctx.model.energy_h, paper, note="phi = asin(h'), valid for |phi| < pi/2")


@claim("delta-h", SEC, "Delta[h] = int (1 - sqrt(1 - h'^2)) ds", paper=paper_delta_h, mutation=perturb())
def _delta_h(ctx, paper):
    return _equation_outcome(ctx.model.delta_h, paper, note="phi = asin(h'), valid for |phi| < pi/2")


def paper_ener_phi():
    return (_ph() ** 2 + h**2 * sp.cos(phi)) / 2


@claim("ener-phi", SEC, "E[phi] = 1/2 int (phi'^2 + h^2 cos(phi)) ds", kind="definition", paper=paper_ener_phi,
       mutation=perturb())
def _ener_phi(ctx, paper):
    # The model's energy density is the sum of the bending and substrate
    # densities stated in the text of Sec. II; Eq. (ener-phi) restates it.
    bending, substrate = _ph() ** 2 / 2, h**2 * sp.cos(phi) / 2
    out = _equation_outcome(M.energy_density_phi(), paper)
    out.evidence["parts"] = compare(bending + substrate, paper)
    return out
