"""The index of the second variation of E at fixed Delta, for a computed solution.

With h(s) = int_{-L/2}^s sin phi (so h(-L/2) = 0 is built in), E is a
functional of phi alone; the constraints are c1 = int (1 - cos phi) - Delta = 0
and c2 = h(L/2) = int sin phi = 0.  The Hessian of the Lagrangian
E - P c1 - (multiplier) c2 on the tangent space {int sin phi dphi = 0,
int cos phi dphi = 0} is, with dh = int cos phi dphi,

    d2G = int [dphi'^2 + V_hh dh^2 + 2 V_phih dh dphi
               + (V_phiphi - P cos phi + Q sin phi) dphi^2] ds

for the model's energy density phi'^2/2 + V(phi, h) (the derivatives of V
are generated from the model, :mod:`verify.bvp.kernels`; for the paper's
V = h^2 cos(phi)/2 this is
int [dphi'^2 + cos phi dh^2 - 2 h sin phi dh dphi + (Q sin phi - (h^2/2 + P) cos phi) dphi^2]);
the Q term is the curvature of the constraint h' = sin phi, Q its
multiplier from the collocation solution.  At a hinged (or free) end
phi' = 0 is natural here, so no boundary row is needed; a clamped end adds
the row dphi = 0 there, and a free right end drops dh(L/2) = 0; dh is
integrated from the left end, so a free left end makes dh(-L/2) one more
unknown (:func:`second_variation`).  The form is discretised by
Gauss-Legendre quadrature (p + 2 points per element) of the nodal
interpolants, which integrates the products exactly and keeps the
eigenvalues spectrally accurate, and restricted to the null
space Z of the two constraint rows (and, on a grid of several elements, of
the continuity of dphi at the interfaces: dphi is in H^1, dphi' need not be
continuous); the index is the number of negative eigenvalues of Z^T H Z
(Sylvester: independent of the basis), and the eigenvalues of the pencil
(Z^T H Z, Z^T W Z) approximate those of the continuous problem (W the
quadrature weights).

The form commutes with the reflection s -> -s at a solution of a symmetry
class, so its eigenvectors have a parity: :func:`index` with
``by_parity=True`` splits the count by the parity of dh (that of the
perturbation of the profile).

At fixed load only c2 is kept (the Delta row is dropped), for comparison.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps

__all__ = ["second_variation", "index", "eigenvalues", "integration_matrix"]


def _dense(A):
    return A.toarray() if sps.issparse(A) else np.asarray(A)


def integration_matrix(g):
    """I with (I f)(s_i) = int_{-L/2}^{s_i} f ds, element by element (dense)."""
    p, M = g.p, g.elements
    De = _dense(g.D)[: p + 1, : p + 1]
    A = De.copy()
    A[p, :] = 0.0
    A[p, p] = 1.0
    R = np.eye(p + 1)
    R[p, p] = 0.0
    Ie = np.linalg.solve(A, R)  # int from the element's lower end
    we = g.w[: p + 1]
    n = g.N + 1
    I = np.zeros((n, n))
    for e in range(M):
        sl = slice(e * (p + 1), (e + 1) * (p + 1))
        I[sl, sl] = Ie
        for e2 in range(e + 1, M):  # whole elements below (lower s)
            I[sl, e2 * (p + 1): (e2 + 1) * (p + 1)] += we[None, :]
    return I


def _continuity_rows(g):
    """dphi_a - dphi_b = 0 at every interface (empty for one element)."""
    p, M = g.p, g.elements
    n = g.N + 1
    rows = []
    for e in range(M - 1):
        r = np.zeros(n)
        r[e * (p + 1) + p] = 1.0
        r[(e + 1) * (p + 1)] = -1.0
        rows.append(r)
    return rows


def _bary(xn, t):
    """Barycentric interpolation matrix from Chebyshev-Lobatto nodes xn (on [-1, 1]) to points t."""
    p = len(xn) - 1
    bw = (-1.0) ** np.arange(p + 1)
    bw[0] *= 0.5
    bw[-1] *= 0.5
    d = t[:, None] - xn[None, :]
    hit = np.isclose(d, 0.0, rtol=0.0, atol=1e-15)
    d[hit] = 1.0
    c = bw[None, :] / d
    E = c / c.sum(axis=1, keepdims=True)
    rows, cols = np.nonzero(hit)
    E[rows] = 0.0
    E[rows, cols] = 1.0
    return E


def _cheb_nodes(p):
    return np.sin(np.pi * (p - 2 * np.arange(p + 1)) / (2 * p))


@lru_cache(maxsize=16)
def _element_operators(p):
    """Per-element operators on [-1, 1] for a degree-p element.

    E: nodes -> 2p + 2 Gauss-Legendre points (exact for degree p), wt their
    weights; F: nodes -> the Lobatto nodes of degree 2p; A: values on those
    fine nodes -> the antiderivative from -1 of their degree-2p interpolant
    at the Gauss points; a: the same at +1 (the element's total).

    Why the fine grid: the integral of a degree-p product interpolated at
    the p + 1 nodes (the nodal integration matrix) is truncated to degree p,
    and the discrete eigenvalues then converge only algebraically (measured
    1e-5 at 36 nodes per wavelength, which hides the exponentially small
    translation mode of a localized fold); integrating the product on the
    degree-2p grid exactly, and every product of the form by a Gauss rule
    exact to degree 4p + 3, makes the convergence spectral.
    """
    from numpy.polynomial import chebyshev as Ch

    xn = _cheb_nodes(p)
    tg, wt = np.polynomial.legendre.leggauss(2 * p + 2)
    E = _bary(xn, tg)
    q = 2 * p
    xf = _cheb_nodes(q)
    F = _bary(xn, xf)
    V = Ch.chebvander(xf, q)
    Vinv = np.linalg.inv(V)  # fine values -> Chebyshev coefficients (q = 2p is small; cond(V) ~ sqrt(q))
    Ci = np.column_stack([Ch.chebint(Vinv[:, j], lbnd=-1) for j in range(q + 1)])
    A = Ch.chebvander(tg, q + 1) @ Ci
    a = (Ch.chebvander(np.array([1.0]), q + 1) @ Ci)[0]
    return E, wt, F, A, a


def _quadrature_operators(sol):
    """(E, wq, EB, bL): nodes -> Gauss points, weights, dphi -> dh at the Gauss points, dphi -> dh(L/2)."""
    g = sol.g
    p, M = g.p, g.elements
    Ee, wt, F, A, a = _element_operators(p)
    half = 0.5 * g.ell
    n = g.N + 1
    ng = len(wt)
    E = sps.block_diag([Ee] * M, format="csr")
    wq = np.tile(half * wt, M)
    EB = np.zeros((M * ng, n))
    tot = np.zeros((M, n))  # dphi -> int over element e of cos phi dphi
    for e in range(M):
        cols = slice(e * (p + 1), (e + 1) * (p + 1))
        cf = np.cos(F @ sol.phi[cols])
        Ge = cf[:, None] * F  # nodes of dphi -> cos phi dphi on the fine nodes
        EB[e * ng: (e + 1) * ng, cols] = half * (A @ Ge)
        tot[e, cols] = half * (a @ Ge)
    # add the whole elements below (higher index = lower s)
    below = np.cumsum(tot[::-1], axis=0)[::-1]  # below[e] = sum_{e' >= e} tot[e']
    for e in range(M - 1):
        EB[e * ng: (e + 1) * ng] += below[e + 1][None, :]
    return E, wq, EB, below[0]


def second_variation(sol, fixed: str = "Delta"):
    """(H, W, C): the discretised second variation, the mass matrix and the constraint rows.

    Integrals by Gauss-Legendre quadrature exact to degree 4p + 3 per
    element; dh = dh(-L/2) + int cos phi dphi by exact integration of the
    product on a degree-2p grid (:func:`_element_operators`); constraint
    rows: dh(L/2) = 0 (unless the right end is free), int sin phi dphi = 0
    (fixed Delta only), dphi = 0 at a clamped end and the continuity of dphi
    at element interfaces.  The unknowns are dphi at the nodes, and the left
    end's dh(-L/2) as one more (the last) where the left end is free (h(-L/2)
    is not imposed); it carries no kinetic term, so its mass in W is set to 1:
    the index (the negative eigenvalues of H on the constraints, Sylvester's
    law) does not depend on that choice, the eigenvalues do.
    """
    if fixed not in ("Delta", "load"):
        raise ValueError(f"fixed must be 'Delta' or 'load', got {fixed!r}")
    g = sol.g
    kern = g.kern
    left, right = kern.ends
    phi, h, Q, P = sol.phi, sol.h, sol.Q, sol.P
    E, wq, EB, bL = _quadrature_operators(sol)
    phq, hq, Qq = E @ phi, E @ h, E @ Q
    sq, cq = np.sin(phq), np.cos(phq)
    free_left = left == "free"
    if free_left:  # dh(-L/2) one more unknown: dh = dh(-L/2) + EB dphi, and every nodal operator gains a column
        EB = np.hstack([EB, np.ones((EB.shape[0], 1))])
        E = sps.hstack([E, sps.csr_matrix((E.shape[0], 1))], format="csr")
        bL = np.append(bL, 1.0)
    D = g.D if sps.issparse(g.D) else sps.csr_matrix(g.D)
    if free_left:
        D = sps.block_diag([D, sps.csr_matrix((1, 1))], format="csr")
    ED = (E @ D).tocsr()  # block diagonal
    a = kern.a(phq, sq, cq, hq, Qq, P)
    dg = sps.diags
    H = _dense(ED.T @ dg(wq) @ ED) + EB.T @ ((wq * kern.V_hh(phq, sq, cq, hq))[:, None] * EB)
    # E^T diag(w V_phih) EB: the dh dphi term (-h sin phi for the paper's sheet)
    cross = _dense(E.T @ dg(wq * -kern.V_phih(phq, sq, cq, hq)) @ EB)
    H -= cross + cross.T
    H += _dense(E.T @ dg(wq * a) @ E)
    H = 0.5 * (H + H.T)
    W = _dense(E.T @ dg(wq) @ E)
    W = 0.5 * (W + W.T)
    n = g.N + 1
    if free_left:
        W[n, n] = 1.0
    rows = [] if right == "free" else [bL]  # dh(L/2) = 0
    if fixed == "Delta":
        rows.append(E.T @ (wq * sq))
    for side, node in (("left", n - 1), ("right", 0)):  # node 0 is s = +L/2
        if kern.ends[side == "right"] == "clamped":
            r = np.zeros(n)
            r[node] = 1.0
            rows.append(r)
    rows += _continuity_rows(g)
    if free_left:
        rows = [r if len(r) == n + 1 else np.append(r, 0.0) for r in rows]
    return H, W, np.array(rows)


def _reduced(sol, fixed):
    H, W, C = second_variation(sol, fixed)
    if C.size == 0:  # no constraint (free ends at fixed load, one element)
        return H, W, np.eye(H.shape[0])
    # scale the rows so that null_space's rank decision is not fooled by magnitudes
    C = C / np.linalg.norm(C, axis=1, keepdims=True)
    Z = sla.null_space(C)
    return Z.T @ H @ Z, Z.T @ W @ Z, Z


def eigenvalues(sol, fixed: str = "Delta", count: int = 4) -> np.ndarray:
    """The ``count`` lowest eigenvalues of the constrained second variation (pencil with W)."""
    A, B, _ = _reduced(sol, fixed)
    return sla.eigh(A, B, eigvals_only=True, subset_by_index=[0, count - 1])


def index(sol, fixed: str = "Delta", by_parity: bool = False):
    """Number of negative eigenvalues of the second variation at fixed Delta (or load).

    With ``by_parity`` a dict {'even': i_e, 'odd': i_o, 'mixed': i_m} by the
    parity of the perturbation of h (for an asymmetric solution everything
    is 'mixed').
    """
    A, B, Z = _reduced(sol, fixed)
    if not by_parity:
        ev = sla.eigh(A, B, eigvals_only=True, subset_by_value=(-np.inf, 0.0))
        return int(np.sum(ev < 0))
    ev, V = sla.eigh(A, B, subset_by_value=(-np.inf, 0.0))
    out = {"even": 0, "odd": 0, "mixed": 0}
    _, _, EB, _ = _quadrature_operators(sol)
    if Z.shape[0] == EB.shape[1] + 1:  # a free left end: dh(-L/2) is the last unknown
        EB = np.hstack([EB, np.ones((EB.shape[0], 1))])
    for lam, vec in zip(ev, V.T):
        if lam >= 0:
            break
        dh = EB @ (Z @ vec)  # at the Gauss points, which reversal maps to their mirror images
        ev_ = np.linalg.norm(dh - dh[::-1])
        od_ = np.linalg.norm(dh + dh[::-1])
        # the discrete form is mirror-symmetric only to its quadrature error (~1e-5), so
        # eigenvectors are of one parity to that level: a factor 10 between the parts decides
        if ev_ < 0.1 * od_:
            out["even"] += 1
        elif od_ < 0.1 * ev_:
            out["odd"] += 1
        else:
            out["mixed"] += 1
    return out
