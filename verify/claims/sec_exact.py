"""Claims of Appendix A that the Jacobi layer alone decides: the ODEs of Eq. (jacobi).

The paper writes them in the modulus k; the layer takes m = k^2.
"""

from __future__ import annotations

import mpmath
import sympy as sp

from asymptotics.jacobi import cn, dn, jacobi_reduce, sn

from .base import Outcome, claim, perturb

SEC = "sec_exact_solution"
_k = sp.Symbol("k", positive=True)
_x = sp.Symbol("x", real=True)
_y = sp.Symbol("y")


def _paper_rhs(name):
    k = _k
    return {
        "sn": k**2 * _y**4 - (1 + k**2) * _y**2 + 1,
        "cn": -(k**2) * _y**4 + (2 * k**2 - 1) * _y**2 + 1 - k**2,
        "dn": -(_y**4) + (2 - k**2) * _y**2 - 1 + k**2,
    }[name]


_FUN = {"sn": sn, "cn": cn, "dn": dn}


def _ode_outcome(name, rhs_paper):
    f = _FUN[name](_x, _k**2)
    lhs = sp.diff(f, _x) ** 2
    residual = jacobi_reduce(sp.expand(lhs - rhs_paper.subs(_y, f)))
    worst = 0.0
    with mpmath.workdps(30):
        for kk, xx in (("0.3", "0.7"), ("0.85", "2.9"), ("0.55", "-5.1")):
            kk, xx = mpmath.mpf(kk), mpmath.mpf(xx)
            y = mpmath.ellipfun(name, xx, m=kk**2)
            dy = mpmath.diff(lambda t: mpmath.ellipfun(name, t, m=kk**2), xx)
            rhs = sp.N(rhs_paper.subs({_k: sp.Float(str(kk), 30), _y: sp.Float(str(y), 30)}), 30)
            worst = max(worst, float(abs(dy**2 - mpmath.mpf(str(rhs)))))
    ok = residual == 0 and worst < 1e-20
    return Outcome("holds" if ok else "wrong", f"(y')^2 - rhs reduces to {residual}",
                   {"exact_residual": str(residual), "max_abs_numeric_30dps": worst},
                   corrected=None if ok else f"residual {residual}")


@claim("sn", SEC, "sn(s,k): (y')^2 = k^2 y^4 - (1 + k^2) y^2 + 1", paper=lambda: _paper_rhs("sn"), mutation=perturb())
def _sn(ctx, paper):
    return _ode_outcome("sn", paper)


@claim("cn", SEC, "cn(s,k): (y')^2 = -k^2 y^4 + (2k^2 - 1) y^2 + 1 - k^2", paper=lambda: _paper_rhs("cn"), mutation=perturb())
def _cn(ctx, paper):
    return _ode_outcome("cn", paper)


@claim("dn", SEC, "dn(s,k): (y')^2 = -y^4 + (2 - k^2) y^2 - 1 + k^2", paper=lambda: _paper_rhs("dn"), mutation=perturb())
def _dn(ctx, paper):
    return _ode_outcome("dn", paper)


@claim("jacobi", SEC, "the ODEs satisfied by sn, cn, dn (Eqs. sn, cn, dn)",
       paper=lambda: {name: _paper_rhs(name) for name in ("sn", "cn", "dn")}, mutation=perturb(at="cn"))
def _jacobi(ctx, paper):
    outs = {name: _ode_outcome(name, paper[name]) for name in ("sn", "cn", "dn")}
    ok = all(o.verdict == "holds" for o in outs.values())
    return Outcome("holds" if ok else "wrong", "all three reduce to 0",
                   {name: o.evidence for name, o in outs.items()}, corrected=None if ok else "see sn, cn, dn")
