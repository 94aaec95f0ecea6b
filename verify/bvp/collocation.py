"""Chebyshev collocation for a sheet model at fixed Delta (by default the paper's hinged fluid-supported sheet).

The problem (the model's length unit; lambda = 2 pi on a foundation):
minimise E = int e(phi, phi', h) ds, e = phi'^2/2 + V(phi, h) the model's
density, over s in [-L/2, L/2] subject to h' = sin phi, the model's end
conditions and int (1 - cos phi) ds = Delta.  With multipliers P (for
Delta) and Q(s) (for h' = sin phi) the Euler-Lagrange equations are the
second-order system

    phi'' + f(phi, h, Q, P) = 0,    f = -V_phi + P sin phi + Q cos phi,
    h' = sin phi,
    Q' = g(phi, h) = V_h,

generated from the model (:mod:`verify.bvp.kernels`, where f, g and their
derivatives are derived and printed as NumPy).  For the paper's sheet,
V = h^2 cos(phi)/2: phi'' + (h^2/2 + P) sin phi + Q cos phi = 0 and
Q' = h cos phi, with the natural condition phi' = 0 (zero bending moment)
and h = 0 at both hinged ends, and the integral constraint closing the
system for the scalar P.  Other ends replace the same rows
(:data:`verify.bvp.kernels.END_ROWS`): a clamped end phi = 0 instead of
phi' = 0, a free end Q = 0 instead of h = 0.

Why this form rather than the fourth-order main equation: every unknown
enters polynomially in phi, h, Q, the boundary conditions are the physical
ones (no phi''' condition, which would amplify collocation round-off by
N^6), and P appears linearly, so that the Jacobian is simple and exact.
The count is well posed: phi (second order) takes phi'(+-L/2) = 0; the two
first-order unknowns h, Q take h(+-L/2) = 0; P takes the constraint.

Discretisation
--------------
``elements`` equal elements, each with its own Chebyshev-Lobatto points of
degree p (interface points duplicated), ordered from s = +L/2 down to
s = -L/2 and, inside each element, from its upper end down, so that
reversing any nodal array maps s to -s.  With one element this is the grid
s_j = (L/2) cos(pi j/N), j = 0..N, dense linear algebra; with several the
Jacobian is block sparse (one dense row, the constraint, and one dense
column, P) and is factored by SuperLU, so that the cost grows like L
instead of L^3, and the round-off floor of D^2 (~ eps p^4 (2/ell)^2, ell
the element length) no longer grows with L: this is what makes
L/lambda = 50 both cheap and accurate.

Rows replaced by conditions: on every element both end rows of the phi
equation (phi' = 0 at the sheet's ends; continuity of phi and of phi' at an
interface), one row of the h equation and one of the Q equation (h = 0 at
the sheet's ends; continuity of h and of Q at an interface).  On the elements
of the right half (centre >= 0) the h row is replaced at the element's lower
end and the Q row at its upper end; on the left half the other way round.
With one element this is the classical choice (h(-L/2) = 0 in the h
equation, h(L/2) = 0 in the Q equation); with an even number of elements
the whole discrete system is exactly mirror-equivariant, which is what lets
a symmetry class be imposed (below) without perturbing the solutions.

Symmetry classes (``symmetry=``): ``'even'`` is the class of symmetric
profiles, h(-s) = h(s) (phi and Q odd), ``'odd'`` that of antisymmetric
ones, h(-s) = -h(s) (phi and Q even).  The unknowns are then those of the
right half and only the rows of the right half are kept (with, at s = 0,
the conditions phi = 0, Q = 0, respectively phi' = 0, h = 0 that the
interface rows reduce to): a symmetry-breaking singular point of the full
problem is a regular point of the reduced one, so a symmetric branch can be
followed through it.  An even number of elements is required.

Unknown vector layout (full problem): x = [phi (N+1), h (N+1), Q (N+1), P]
with N + 1 the total number of nodes.

Accuracy against the exact periodic branch (measured, this machine): one
element, L = 7 pi, N = 100: P to 7e-14; L/lambda = 50 on 50 elements of one
wavelength and degree 24: P to 4e-16 relative, h to 1e-12 of the amplitude
(:func:`verify.bvp.figures.long_sheet_accuracy`), where one element of the
same density would sit on a D^2 round-off floor of ~1e-7.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sps
import scipy.sparse.linalg as spla
from scipy.special import ellipj

from asymptotics._validate import check_finite, check_interval, check_positive_int

from .kernels import END_ROWS, kernels

__all__ = [
    "Grid",
    "grid",
    "grid_for",
    "Solution",
    "Problem",
    "Factor",
    "residual",
    "jacobian",
    "newton",
    "newton_bordered",
    "periodic_guess",
    "solve",
    "energy",
    "validate",
    "check_symmetry",
    "profile_xy",
    "interpolate",
]

EPS = float(np.finfo(float).eps)
SYMMETRIES = (None, "even", "odd")
# parities (phi, h, Q) of each class under s -> -s
_PARITY = {"even": (-1, 1, -1), "odd": (1, -1, 1)}
# from this many unknowns a multi-element Jacobian is factored sparse: SuperLU is already
# faster at 175 unknowns (0.4 ms, as dense) and 12 times faster at 1045 (measured, one BLAS thread)
_SPARSE_MIN = 150


def _cheb(n):
    """Chebyshev-Lobatto points on [-1, 1] and the differentiation matrix (Trefethen, SMM ch. 6)."""
    j = np.arange(n + 1)
    # sin form of cos(pi j/n): symmetric to rounding, so x[j] = -x[n-j] exactly
    x = np.sin(np.pi * (n - 2 * j) / (2 * n))
    c = np.where((j == 0) | (j == n), 2.0, 1.0) * (-1.0) ** j
    dx = x[:, None] - x[None, :]
    D = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    # diagonal by the negative-sum trick: exact derivative of constants, less round-off
    D -= np.diag(D.sum(axis=1))
    return x, D


def _clencurt(n):
    """Clenshaw-Curtis weights on the Lobatto points (Trefethen, SMM ch. 12)."""
    theta = np.pi * np.arange(n + 1) / n
    w = np.zeros(n + 1)
    v = np.ones(n - 1)
    ii = np.arange(1, n)
    if n % 2 == 0:
        w[0] = w[n] = 1.0 / (n * n - 1)
        for k in range(1, n // 2):
            v -= 2 * np.cos(2 * k * theta[ii]) / (4 * k * k - 1)
        v -= np.cos(n * theta[ii]) / (n * n - 1)
    else:
        w[0] = w[n] = 1.0 / (n * n)
        for k in range(1, (n - 1) // 2 + 1):
            v -= 2 * np.cos(2 * k * theta[ii]) / (4 * k * k - 1)
    w[ii] = 2 * v / n
    return w


@dataclass(frozen=True)
class Grid:
    """Chebyshev elements on [-L/2, L/2]: nodes s, D, D^2, quadrature weights w.

    ``N + 1`` is the total number of nodes (for one element, N is its degree);
    ``p`` the degree on each of the ``elements`` elements.  With one element
    D and D2 are dense arrays, with several scipy.sparse matrices (block
    diagonal).
    """

    L: float
    N: int
    s: np.ndarray = field(repr=False)
    D: object = field(repr=False)
    D2: object = field(repr=False)
    w: np.ndarray = field(repr=False)
    elements: int = 1
    p: int = 0
    D1: np.ndarray = field(default=None, repr=False)  # the local D on [-1, 1]
    model: object = field(default=None, repr=False)  # the SheetModel whose equations are discretised

    @property
    def kern(self):
        """The model's generated pointwise functions (:func:`verify.bvp.kernels.kernels`)."""
        return kernels(self.model)

    @property
    def ends(self) -> tuple:
        """The model's end kinds (left, right): what the replaced rows depend on."""
        return self.kern.ends

    @property
    def npts(self) -> int:
        return self.N + 1

    @property
    def ell(self) -> float:
        """Element length."""
        return self.L / self.elements

    @property
    def floor(self) -> float:
        """Round-off floor of the collocation residual, eps p^2 (2p/ell)^2 (that of D^2)."""
        return EPS * self.p**2 * (2 * self.p / self.ell) ** 2

    def element_of(self, i):
        """(element, local index) of node i."""
        return divmod(int(i), self.p + 1)


def grid(L: float, N: int, elements: int = 1, model=None) -> Grid:
    """The grid of ``elements`` Chebyshev elements of degree N on [-L/2, L/2] (cached).

    With ``elements=1`` (the default) this is the single grid of N+1
    Chebyshev-Lobatto points; with more, ``elements * (N + 1)`` nodes.

    Parameters
    ----------
    L : float
        Sheet length, > 0.
    N : int
        Degree on each element, >= 4.
    elements : int
        Number of equal elements, >= 1.
    model : SheetModel, optional
        The sheet model (default: the paper's, ``fluid-hinged``); its
        equations come from :mod:`verify.bvp.kernels`.
    """
    return _grid(L, N, elements, model_of(model))


def model_of(model):
    """The SheetModel ``model`` (None: the paper's); refused early if the solver cannot take it."""
    from asymptotics.model import FLUID_HINGED, SheetModel

    if model is None:
        return FLUID_HINGED
    if not isinstance(model, SheetModel):
        raise ValueError(f"model must be a SheetModel (asymptotics.model), got {model!r}")
    kernels(model)
    return model


@lru_cache(maxsize=32)
def _grid(L, N, elements, model) -> Grid:
    validate(L=L)
    N = check_positive_int("N", N)
    if N < 4:
        raise ValueError(f"N must be an integer >= 4, got {N!r}")
    M = check_positive_int("elements", elements)
    x, D1 = _cheb(N)
    ell = float(L) / M
    a = 2.0 / ell
    if M == 1:
        D = a * D1
        return Grid(float(L), N, 0.5 * L * x, D, D @ D, 0.5 * L * _clencurt(N), 1, N, D1, model)
    # centres ((M - 1 - 2e)/(2M)) L: exactly antisymmetric under e -> M - 1 - e
    centres = (M - 1 - 2 * np.arange(M)) / (2.0 * M) * float(L)
    s = (centres[:, None] + 0.5 * ell * x[None, :]).ravel()
    De = a * D1
    D = sps.block_diag([De] * M, format="csr")
    D2 = sps.block_diag([De @ De] * M, format="csr")
    w = np.tile(0.5 * ell * _clencurt(N), M)
    return Grid(float(L), M * (N + 1) - 1, s, D, D2, w, M, N, D1, model)


def grid_for(L: float, points_per_wavelength: int = 36, element_wavelengths: float = 1.0, symmetry=None,
             model=None) -> Grid:
    """A grid for any length: one element for short sheets, elements of ~one wavelength for long ones.

    Up to 300 nodes (about 8 wavelengths at 36 per wavelength) one element
    is used, as the original solver did; beyond, equal elements of about
    ``element_wavelengths`` wavelengths each, an even number of them (so
    that a symmetry class can be imposed), with the same node density.
    With ``symmetry`` set, at least two elements.  Lengths in the model's
    unit; a "wavelength" is 2 pi of it (lambda for a sheet on a foundation).
    """
    validate(L=L)
    check_symmetry(symmetry)
    lam = 2 * np.pi
    nodes = int(np.ceil(points_per_wavelength * L / lam))
    if nodes <= 300 and symmetry is None:
        return grid(float(L), max(nodes, 40), 1, model)
    M = max(2, 2 * int(np.ceil(L / lam / element_wavelengths / 2)))
    p = max(8, int(np.ceil(points_per_wavelength * L / lam / M)))
    return grid(float(L), p, M, model)


def validate(L=None, Delta=None):
    """Raise ``ValueError`` (naming the parameter and its range) for bad L or Delta.

    L must be finite and > 0; Delta finite and in [0, L).
    """
    if L is not None:
        check_finite("L", L)
        check_interval("L", L, 0.0, None, lo_open=True)
    if Delta is not None:
        check_finite("Delta", Delta)
        if L is None:
            check_interval("Delta", Delta, 0.0, None)
        else:
            check_interval("Delta", Delta, 0.0, float(L), hi_open=True)


def check_symmetry(symmetry):
    """Raise ``ValueError`` unless ``symmetry`` is None, 'even' or 'odd'."""
    if symmetry not in SYMMETRIES:
        raise ValueError(f"symmetry must be one of None, 'even' (symmetric h), 'odd' (antisymmetric h), got {symmetry!r}")
    return symmetry


@dataclass
class Solution:
    """A solution of the hinged problem on a grid: phi, h, Q, P at confinement Delta."""

    g: Grid = field(repr=False)
    x: np.ndarray = field(repr=False)
    Delta: float
    iterations: int = 0
    residuals: list = field(default_factory=list, repr=False)
    symmetry: str | None = None

    @property
    def phi(self):
        return self.x[: self.g.N + 1]

    @property
    def h(self):
        n = self.g.N + 1
        return self.x[n: 2 * n]

    @property
    def Q(self):
        n = self.g.N + 1
        return self.x[2 * n: 3 * n]

    @property
    def P(self) -> float:
        return float(self.x[-1])

    @property
    def energy(self) -> float:
        return energy(self.g, self.x)

    @property
    def max_deflection(self) -> tuple[float, float]:
        """(max |h|, s where it sits), from the collocation values."""
        j = int(np.argmax(np.abs(self.h)))
        return float(abs(self.h[j])), float(self.g.s[j])

    @property
    def residual_norm(self) -> float:
        """Max norm of the full (unreduced) collocation residual."""
        return float(np.max(np.abs(residual(self.g, self.x, self.Delta))))


def _split(g, x):
    n = g.N + 1
    return x[:n], x[n: 2 * n], x[2 * n: 3 * n], x[-1]


def energy(g: Grid, x) -> float:
    """E = int e(phi, phi', h) ds (the model's density) by Clenshaw-Curtis."""
    phi, h, _, _ = _split(g, x)
    return float(g.w @ g.kern.e(phi, np.sin(phi), np.cos(phi), g.D @ phi, h))


# --------------------------------------------------------------------------- layout
@dataclass(frozen=True)
class _Layout:
    """The replaced rows: for each kind, arrays (row, a, b) of absolute row and node indices."""

    rows: np.ndarray  # every replaced row (absolute)
    dphi: tuple  # (rows, a): (D phi)_a
    phival: tuple  # (rows, a): phi_a (a clamped end)
    Qval: tuple  # (rows, a): Q_a (a free end)
    jphi: tuple  # (rows, a, b): phi_a - phi_b
    jdphi: tuple  # (rows, a, b): (D phi)_a - (D phi)_b
    hval: tuple  # (rows, a): h_a
    jh: tuple  # (rows, a, b): h_a - h_b
    jQ: tuple  # (rows, a, b): Q_a - Q_b


@lru_cache(maxsize=32)
def _layout(M: int, p: int, ends: tuple = ("hinged", "hinged")) -> _Layout:
    """The replaced rows for ``ends`` (left, right); their conditions are :data:`verify.bvp.kernels.END_ROWS`."""
    n = M * (p + 1)
    hi = lambda e: e * (p + 1)
    lo = lambda e: e * (p + 1) + p
    right = [(M - 1 - 2 * e) >= 0 for e in range(M)]  # element centre >= 0
    (phi_left, hq_left), (phi_right, hq_right) = END_ROWS[ends[0]], END_ROWS[ends[1]]
    # the phi equation's end rows: phi' = 0 (hinged, free) or phi = 0 (clamped); node 0 is s = +L/2
    dphi, phival = [], []
    (dphi if phi_right == "dphi" else phival).append((hi(0), hi(0)))
    (dphi if phi_left == "dphi" else phival).append((lo(M - 1), lo(M - 1)))
    jphi, jdphi, hval, jh, jQ = [], [], [], [], []
    for e in range(M - 1):
        a, b = lo(e), hi(e + 1)
        # interface position L/2 - (e+1) ell: right half (or the centre) iff e + 1 <= M/2
        if 2 * (e + 1) <= M:
            jphi.append((a, a, b))
            jdphi.append((b, a, b))
        else:
            jphi.append((b, a, b))
            jdphi.append((a, a, b))
        rowA = (n + a) if right[e] else (2 * n + a)  # h row if right-half rule, else Q row
        rowB = (2 * n + b) if right[e + 1] else (n + b)
        if rowA >= 2 * n:  # A offers a Q row
            jQ.append((rowA, a, b))
            jh.append((rowB, a, b))
        elif rowB >= 2 * n:
            jQ.append((rowB, a, b))
            jh.append((rowA, a, b))
        else:  # both h rows (the centre interface)
            jh.append((rowA, a, b))
            jQ.append((rowB, a, b))
    # h(L/2) = 0 in the Q row of element 0 (right rule); h(-L/2) = 0 in the h row (right rule,
    # one element) or in the Q row (left rule) of the last element
    # (Q = 0 instead at a free end, in the same row)
    Qval = []
    (hval if hq_right == "h" else Qval).append((2 * n + hi(0), hi(0)))
    (hval if hq_left == "h" else Qval).append(((n + lo(M - 1)) if right[M - 1] else (2 * n + lo(M - 1)), lo(M - 1)))

    def arr(lst, k):
        return tuple(np.array([t[i] for t in lst], dtype=int).reshape(-1) for i in range(k))

    out = _Layout(
        rows=np.sort(np.concatenate([np.array([t[0] for t in lst], dtype=int)
                                     for lst in (dphi, phival, Qval, jphi, jdphi, hval, jh, jQ) if lst])),
        dphi=arr(dphi, 2),
        phival=arr(phival, 2),
        Qval=arr(Qval, 2),
        jphi=arr(jphi, 3),
        jdphi=arr(jdphi, 3),
        hval=arr(hval, 2),
        jh=arr(jh, 3),
        jQ=arr(jQ, 3),
    )
    assert len(out.rows) == len(set(out.rows.tolist())) == 2 * M + 2 * M
    return out


def _lay(g):
    return _layout(g.elements, g.p, g.ends)


def residual(g: Grid, x, Delta: float) -> np.ndarray:
    """The collocation residual F(x; Delta) (length 3(N+1) + 1) of the full problem.

    Rows: phi'' + f, h' - sin phi, Q' - g (the model's f and g,
    :mod:`verify.bvp.kernels`) at the nodes, the constraint last; the end
    and interface rows replaced by their conditions.
    """
    phi, h, Q, P = _split(g, x)
    lay = _lay(g)
    kern = g.kern
    n = g.N + 1
    sp_, cp = np.sin(phi), np.cos(phi)
    dphi = g.D @ phi
    r = np.empty(3 * n + 1)
    r[:n] = g.D2 @ phi
    for term in kern.f_terms:
        r[:n] += term(phi, sp_, cp, h, Q, P)
    r[n: 2 * n] = g.D @ h - sp_
    r[2 * n: 3 * n] = g.D @ Q - kern.g(phi, sp_, cp, h)
    r[-1] = g.w @ (1.0 - cp) - Delta
    rows, a = lay.dphi
    r[rows] = dphi[a]
    rows, a = lay.phival
    r[rows] = phi[a]
    rows, a = lay.Qval
    r[rows] = Q[a]
    rows, a, b = lay.jphi
    r[rows] = phi[a] - phi[b]
    rows, a, b = lay.jdphi
    r[rows] = dphi[a] - dphi[b]
    rows, a = lay.hval
    r[rows] = h[a]
    rows, a, b = lay.jh
    r[rows] = h[a] - h[b]
    rows, a, b = lay.jQ
    r[rows] = Q[a] - Q[b]
    return r


def _special_rows(L, p, M, ends):
    """The replaced rows as a sparse matrix (COO triplets); independent of x."""
    lay = _layout(M, p, ends)
    n = M * (p + 1)
    De = (2.0 * M / L) * _cheb(p)[1]

    def element_of(node):
        return divmod(int(node), p + 1)
    R, C, V = [], [], []

    def drow(row, node, sign):
        e, i = element_of(node)
        R.extend([row] * (p + 1))
        C.extend(range(e * (p + 1), e * (p + 1) + p + 1))
        V.extend(sign * De[i])

    for row, a in zip(*lay.dphi):
        drow(row, a, 1.0)
    for row, a, b in zip(*lay.jdphi):
        drow(row, a, 1.0)
        drow(row, b, -1.0)
    for (rows, a, b), off in ((lay.jphi, 0), (lay.jh, n), (lay.jQ, 2 * n)):
        for row, ai, bi in zip(rows, a, b):
            R += [row, row]
            C += [off + ai, off + bi]
            V += [1.0, -1.0]
    for (rows, a), off in ((lay.hval, n), (lay.phival, 0), (lay.Qval, 2 * n)):
        for row, ai in zip(rows, a):
            R.append(row)
            C.append(off + ai)
            V.append(1.0)
    m = 3 * n + 1
    return sps.coo_matrix((V, (R, C)), shape=(m, m)).tocsr()


@lru_cache(maxsize=32)
def _static_key(L, p, M, ends):
    lay = _layout(M, p, ends)
    n = M * (p + 1)
    mask = np.ones(3 * n + 1)
    mask[lay.rows] = 0.0
    S = _special_rows(L, p, M, ends)
    return S, mask, (S.toarray() if M == 1 else None)


def _static(g):
    """x-independent parts of the Jacobian: the replaced rows (sparse, and dense for one element), the row mask."""
    return _static_key(g.L, g.p, g.elements, g.ends)


def jacobian(g: Grid, x, sparse: bool | None = None):
    """The analytic Jacobian dF/dx of :func:`residual` (Delta fixed).

    Dense (ndarray) for one element, scipy.sparse CSR for several, unless
    ``sparse`` says otherwise.
    """
    if sparse is None:
        sparse = g.elements > 1
    if sparse:
        if g.elements == 1:
            return sps.csr_matrix(jacobian(g, x, sparse=False))
        return Problem(g).matrix(np.asarray(x, dtype=float), force_sparse=True)
    phi, h, Q, P = _split(g, x)
    n = g.N + 1
    kern = g.kern
    sp_, cp = np.sin(phi), np.cos(phi)
    S, mask, Sdense = _static(g)
    D = g.D.toarray() if sps.issparse(g.D) else g.D
    D2 = g.D2.toarray() if sps.issparse(g.D2) else g.D2
    J = np.zeros((3 * n + 1, 3 * n + 1))
    I = np.arange(n)
    J[:n, :n] = D2
    J[I, I] += kern.f_phi(phi, sp_, cp, h, Q, P)
    J[I, n + I] = kern.f_h(phi, sp_, cp, h, Q, P)
    J[I, 2 * n + I] = kern.f_Q(phi, sp_, cp, h, Q, P)
    J[:n, -1] = kern.f_P(phi, sp_, cp, h, Q, P)
    J[n: 2 * n, n: 2 * n] = D
    J[n + I, I] = -cp
    J[2 * n: 3 * n, 2 * n: 3 * n] = D
    J[2 * n + I, n + I] = -kern.g_h(phi, sp_, cp, h)
    J[2 * n + I, I] = -kern.g_phi(phi, sp_, cp, h)
    J[-1, :n] = g.w * sp_
    J *= mask[:, None]
    J += S.toarray() if Sdense is None else Sdense
    return J


@lru_cache(maxsize=32)
def _entries_key(L, p, M, ends=("hinged", "hinged")):
    """The COO structure (rows, cols) of the full Jacobian on a grid of several elements, and its static values.

    Entry groups, in order: D^2 blocks (phi rows), the diagonals of the phi
    rows (d11, h sin phi, cos phi), the P column, the h rows (-cos phi, D),
    the Q rows (h sin phi, -cos phi, D), the constraint row, the replaced rows.
    The x-dependent values are filled by :func:`_entry_values` in that order.
    """
    g = grid(L, p, M)
    n = g.N + 1
    S, mask, _ = _static_key(L, p, M, ends)
    keep = mask[:n] > 0
    I = np.arange(n)[keep]
    D2 = g.D2.tocoo()
    D = g.D.tocoo()
    k2 = keep[D2.row]
    kD = keep[D.row]
    hk = mask[n: 2 * n][D.row] > 0
    qk = mask[2 * n: 3 * n][D.row] > 0
    Ih = np.arange(n)[mask[n: 2 * n] > 0]
    Iq = np.arange(n)[mask[2 * n: 3 * n] > 0]
    Sc = S.tocoo()
    rows = np.concatenate([D2.row[k2], I, I, I, I, n + Ih, n + D.row[hk], 2 * n + Iq, 2 * n + Iq, 2 * n + D.row[qk],
                           np.full(n, 3 * n), Sc.row])
    cols = np.concatenate([D2.col[k2], I, n + I, 2 * n + I, np.full(len(I), 3 * n), Ih, n + D.col[hk], Iq, n + Iq,
                           2 * n + D.col[qk], np.arange(n), Sc.col])
    static = {"D2": D2.data[k2], "Dh": D.data[hk], "DQ": D.data[qk], "S": Sc.data}
    del kD
    return rows, cols, static, (I, Ih, Iq)


def _entry_values(g, x):
    _, _, st, (I, Ih, Iq) = _entries_key(g.L, g.p, g.elements, g.ends)
    phi, h, Q, P = _split(g, x)
    kern = g.kern
    sp_, cp = np.sin(phi), np.cos(phi)
    a = (phi, sp_, cp, h, Q, P)
    b = a[:4]
    return np.concatenate([st["D2"], kern.f_phi(*a)[I], kern.f_h(*a)[I], kern.f_Q(*a)[I], kern.f_P(*a)[I], -cp[Ih],
                           st["Dh"], -kern.g_phi(*b)[Iq], -kern.g_h(*b)[Iq], st["DQ"], g.w * sp_, st["S"]])


_PATTERNS: dict = {}  # (L, p, elements, symmetry, part, kind) -> (pattern, selection, signs)


class _Pattern:
    """A fixed sparsity pattern: COO (rows, cols) with duplicates -> CSR, refilled by one bincount."""

    def __init__(self, rows, cols, shape):
        nc = shape[1]
        lin = rows.astype(np.int64) * nc + cols
        uniq, self.inv = np.unique(lin, return_inverse=True)
        r = uniq // nc
        self.indices = (uniq % nc).astype(np.int32)
        self.indptr = np.searchsorted(r, np.arange(shape[0] + 1)).astype(np.int32)
        self.shape = shape
        self.nnz = len(uniq)

    def build(self, vals):
        data = np.bincount(self.inv, weights=vals, minlength=self.nnz)
        return sps.csr_matrix((data, self.indices, self.indptr), shape=self.shape)


# --------------------------------------------------------------------------- linear algebra
def _perm_sign(perm) -> float:
    """Sign of a permutation given as an index array (by its cycles)."""
    perm = np.asarray(perm)
    seen = np.zeros(len(perm), dtype=bool)
    sign = 1.0
    for i in range(len(perm)):
        if seen[i]:
            continue
        j, length = i, 0
        while not seen[j]:
            seen[j] = True
            j = perm[j]
            length += 1
        if length % 2 == 0:
            sign = -sign
    return sign


class Factor:
    """LU factors of a dense or sparse square matrix: solves (also transposed) and sign of det."""

    def __init__(self, A):
        self.sparse = sps.issparse(A) and A.shape[0] >= _SPARSE_MIN
        if sps.issparse(A) and not self.sparse:
            A = A.toarray()
        self.n = A.shape[0]
        if self.sparse:
            # COLAMD puts the dense P column last; a pivot threshold below 1 keeps the dense
            # constraint row from being chosen as pivot early (which would fill the factors)
            self.lu = spla.splu(sps.csc_matrix(A), permc_spec="COLAMD", diag_pivot_thresh=0.1)
        else:
            with np.errstate(all="ignore"):
                self.lu = sla.lu_factor(A, check_finite=False)

    def solve(self, b, trans: bool = False):
        if self.sparse:
            return self.lu.solve(np.asarray(b, dtype=float), trans="T" if trans else "N")
        return sla.lu_solve(self.lu, b, trans=1 if trans else 0, check_finite=False)

    def detsign(self) -> float:
        if self.sparse:
            d = self.lu.U.diagonal()
            return float(np.prod(np.sign(d)) * _perm_sign(self.lu.perm_r) * _perm_sign(self.lu.perm_c))
        lu, piv = self.lu
        d = np.diag(lu)
        swaps = np.count_nonzero(piv != np.arange(len(piv)))
        return float(np.prod(np.sign(d)) * (-1.0) ** swaps)

    def min_pivot(self) -> float:
        """Smallest |U_ii| relative to the largest (a cheap singularity indicator)."""
        d = np.abs(self.lu.U.diagonal() if self.sparse else np.diag(self.lu[0]))
        return float(d.min() / d.max())


# --------------------------------------------------------------------------- problems
class Problem:
    """The discrete problem on a grid, full or restricted to a symmetry class.

    Unknowns z: the full x (``symmetry=None``) or the values on the right
    half (phi, h, Q) and P.  ``lift`` maps z to the full x, ``restrict`` the
    other way (symmetrising first).  ``part='anti'`` gives instead the
    complementary block: the Jacobian of the full problem, at a solution of
    the class, restricted to perturbations of the opposite parity (no P,
    no constraint row); its singular points are the symmetry-breaking ones.
    """

    def __init__(self, g: Grid, symmetry: str | None = None, part: str = "class"):
        check_symmetry(symmetry)
        if part not in ("class", "anti"):
            raise ValueError(f"part must be 'class' or 'anti', got {part!r}")
        self.g, self.symmetry, self.part = g, symmetry, part
        n = g.N + 1
        self.n_full = 3 * n + 1
        if symmetry is None:
            if part == "anti":
                raise ValueError("part='anti' needs a symmetry class ('even' or 'odd')")
            self.T = None
            self.rows = None
            self.size = self.n_full
            wf = g.w / g.L
            self.om = np.concatenate([wf, wf, wf, [1.0]])
            return
        if g.elements % 2:
            raise ValueError(
                f"symmetry={symmetry!r} needs an even number of elements (an element boundary at s = 0), "
                f"got elements = {g.elements}; use grid(L, N, elements=2) or grid_for(L, symmetry=...)"
            )
        par = _PARITY[symmetry]
        with_P = part == "class"
        if part == "anti":
            par = tuple(-q for q in par)
        nh = n // 2
        A0, B0 = nh - 1, nh
        cols_full, cols_red, vals = [], [], []
        for f, q in enumerate(par):
            j = np.arange(nh)
            cols_full += [f * n + j, f * n + (n - 1 - j)]
            cols_red += [f * nh + j, f * nh + j]
            vals += [np.ones(nh), q * np.ones(nh)]
        size = 3 * nh + (1 if with_P else 0)
        if with_P:
            cols_full.append(np.array([3 * n]))
            cols_red.append(np.array([3 * nh]))
            vals.append(np.ones(1))
        self.T = sps.csr_matrix(
            (np.concatenate(vals), (np.concatenate(cols_full), np.concatenate(cols_red))), shape=(self.n_full, size)
        )
        pphi, ph, pQ = par
        # rows kept: the right half, and of the four centre rows (phi jump, phi' jump, h jump,
        # Q jump) those that do not vanish identically in the class: their signs under the
        # reflection are -p_phi, +p_phi, -p_h, -p_Q
        rows = list(range(A0))
        rows.append(A0 if -pphi > 0 else B0)
        rows += list(range(n, n + A0))
        rows.append(n + A0 if -ph > 0 else n + B0)
        if (-ph > 0) == (-pQ > 0):  # pragma: no cover - the classes have p_h = -p_Q
            raise AssertionError("inconsistent parities")
        rows += list(range(2 * n, 2 * n + nh))
        if with_P:
            rows.append(3 * n)
        self.rows = np.array(rows)
        self.size = size
        assert len(self.rows) == size
        wf = 2 * g.w[:nh] / g.L
        self.om = np.concatenate([wf, wf, wf] + ([[1.0]] if with_P else []))
        self._free = np.concatenate([f * n + np.arange(nh) for f in range(3)] + ([np.array([3 * n])] if with_P else []))

    # -- maps
    def lift(self, z):
        return np.asarray(z, dtype=float) if self.T is None else self.T @ np.asarray(z, dtype=float)

    def restrict(self, x):
        """The reduced vector of x (its projection on the class, which is exact for x in the class)."""
        x = np.asarray(x, dtype=float)
        if self.T is None:
            return x.copy()
        xs = 0.5 * (x + self.reflect(x))
        return xs[self._free]

    def reflect(self, x):
        """The class reflection S of a full vector (S x = x in the class)."""
        if self.symmetry is None:
            return np.asarray(x, dtype=float).copy()
        par = _PARITY[self.symmetry]
        n = self.g.N + 1
        out = np.empty_like(np.asarray(x, dtype=float))
        for f, q in enumerate(par):
            out[f * n: (f + 1) * n] = q * x[f * n: (f + 1) * n][::-1]
        out[3 * n:] = x[3 * n:]
        return out

    # -- system
    def residual(self, z, Delta):
        r = residual(self.g, self.lift(z), Delta)
        return r if self.rows is None else r[self.rows]

    def _maps(self):
        """Row position in the problem (or -1) and column (index, sign) of every full-Jacobian entry."""
        if getattr(self, "_map_cache", None) is None:
            n = self.g.N + 1
            rowpos = np.full(self.n_full, -1)
            if self.rows is None:
                rowpos[:] = np.arange(self.n_full)
                colpos = np.arange(self.n_full)
                colsign = np.ones(self.n_full)
            else:
                rowpos[self.rows] = np.arange(len(self.rows))
                Tc = self.T.tocoo()
                colpos = np.full(self.n_full, -1)
                colsign = np.zeros(self.n_full)
                colpos[Tc.row] = Tc.col
                colsign[Tc.row] = Tc.data
            self._map_cache = (rowpos, colpos, colsign)
            del n
        return self._map_cache

    def _pattern(self, kind):
        """(pattern, selection of full entries, signs) for kind in 'J', 'aug' (+ dDelta column + row), 'border'."""
        cache = _PATTERNS
        key = (self.g.L, self.g.p, self.g.elements, self.g.ends, self.symmetry, self.part, kind)
        if key not in cache:
            rows, cols, _, _ = _entries_key(self.g.L, self.g.p, self.g.elements, self.g.ends)
            rowpos, colpos, colsign = self._maps()
            sel = np.flatnonzero((rowpos[rows] >= 0) & (colpos[cols] >= 0))
            r, c, sg = rowpos[rows[sel]], colpos[cols[sel]], colsign[cols[sel]]
            m = self.size
            extra_r, extra_c = [], []
            if kind in ("aug", "border"):
                if kind == "aug":  # dF/dDelta: the constraint row only
                    extra_r.append(np.array([m - 1]))
                    extra_c.append(np.array([m]))
                else:
                    extra_r.append(np.arange(m))
                    extra_c.append(np.full(m, m))
                extra_r.append(np.full(m + 1 if kind == "aug" else m, m))
                extra_c.append(np.arange(m + 1 if kind == "aug" else m))
                shape = (m + 1, m + 1)
            else:
                shape = (m, m)
            R = np.concatenate([r] + extra_r)
            Cc = np.concatenate([c] + extra_c)
            if len(cache) > 64:  # grids come and go in sweeps: keep the cache bounded
                cache.clear()
            cache[key] = (_Pattern(R, Cc, shape), sel, sg)
        return cache[key]

    @property
    def dense(self) -> bool:
        return self.g.elements == 1 or self.size + 1 < _SPARSE_MIN

    def matrix(self, z=None, *, x_full=None, col=None, row=None, force_sparse=False):
        """The fixed-Delta Jacobian, optionally bordered.

        ``col='dDelta'`` with ``row`` (a vector of length size + 1): the
        augmented matrix [[F_z, F_Delta], [row]] of the continuation;
        ``col`` a vector with ``row`` a vector: [[F_z, col], [row, 0]].
        Dense for one element or few unknowns, else CSR.
        """
        x = self.lift(z) if x_full is None else np.asarray(x_full, dtype=float)
        m = self.size
        if self.g.elements == 1:
            J = jacobian(self.g, x, sparse=False)
            if self.rows is not None:  # pragma: no cover - one element has no symmetry class
                raise AssertionError
        else:
            kind = "J" if col is None else ("aug" if isinstance(col, str) else "border")
            pat, sel, sg = self._pattern(kind)
            vals = _entry_values(self.g, x)[sel] * sg
            if kind == "aug":
                vals = np.concatenate([vals, [-1.0], row])
            elif kind == "border":
                vals = np.concatenate([vals, col, row])
            A = pat.build(vals)
            if self.dense and not force_sparse:
                return A.toarray()
            return A
        if col is None:
            return J
        A = np.zeros((m + 1, m + 1))
        A[:m, :m] = J
        if isinstance(col, str):
            A[m - 1, m] = -1.0
            A[m, :] = row
        else:
            A[:m, m] = col
            A[m, :m] = row
        return A

    def jacobian(self, z, x_full=None):
        return self.matrix(z, x_full=x_full)

    def dF_dDelta(self):
        """dF/dDelta: -1 in the constraint row (the last one)."""
        v = np.zeros(self.size)
        v[-1] = -1.0
        return v

    def weights(self):
        """Inner-product weights for z (function parts: RMS over the sheet; P: 1)."""
        return self.om


def _symmetrised(pr, x):
    return pr.lift(pr.restrict(x))


def newton(g: Grid, x0, Delta: float, *, tol: float = 1e-7, maxiter: int = 30, symmetry: str | None = None,
           res_tol: float | None = None) -> Solution:
    """Newton's method on F(x; Delta) = 0 from x0, in the full space or in a symmetry class.

    Once the update falls below ``tol`` (max norm, relative to 1 + |x|) one
    more step is taken and the iteration stops: at the quadratic rate that
    step is already at round-off, and further steps only wander at the
    round-off level of D^2 (~ N^4 eps), which is why no tighter test is used.

    Next to a singular point of the fixed-Delta problem (a fold in Delta, a
    branch point) that update test can never pass: the updates are the
    residual's round-off times the condition number of F_x (measured 3e14 at
    the end of a fold branch, L/lambda = 5.5), so they wander at 1e-6..1e-5
    while the residual sits at the round-off floor.  The state then solves
    the discrete equations as well as float64 allows, and more steps cannot
    improve it.  Such a stall is convergence by the criterion that the
    continuation's corrector already uses
    (:func:`verify.bvp.continuation.corrector`): the residual at or below
    ``res_tol``, 5 times the grid's floor ``g.floor``.  It is taken when the
    residual has stayed there for three consecutive iterates without the
    update test passing, or when ``maxiter`` runs out after the residual
    reached it; the iterate of smallest residual is returned.  An iteration
    that the update test ends returns the same state as before.
    The residual norms are recorded (their decrease shows the rate).
    Raises ``RuntimeError`` if neither test is met in ``maxiter`` steps.
    """
    validate(L=g.L, Delta=Delta)
    if res_tol is None:
        res_tol = 5 * g.floor
    pr = Problem(g, symmetry)
    z = pr.restrict(x0)
    hist = []
    close = False
    best, stalled = None, 0
    for it in range(1, maxiter + 1):
        F = pr.residual(z, Delta)
        hist.append(float(np.max(np.abs(F))))
        if not np.all(np.isfinite(F)):
            break
        # A residual at the round-off floor cannot be reduced by any solver in float64: the state is converged
        # even when ill-conditioning keeps the updates large (next to a singular point).  it > 1: at least one
        # step taken, as in the corrector.
        if it > 1 and hist[-1] <= res_tol:
            if best is None or hist[-1] < best[0]:
                best = (hist[-1], z.copy(), it - 1)
            stalled += 1
            if stalled >= 3 and not close:
                return Solution(g, pr.lift(best[1]), float(Delta), best[2], hist, symmetry)
        else:
            stalled = 0
        dz = Factor(pr.jacobian(z)).solve(F)
        if not np.all(np.isfinite(dz)):
            break
        z = z - dz
        if close:
            hist.append(float(np.max(np.abs(pr.residual(z, Delta)))))
            return Solution(g, pr.lift(z), float(Delta), it, hist, symmetry)
        close = np.max(np.abs(dz)) <= tol * (1.0 + np.max(np.abs(z)))
    if best is not None:
        return Solution(g, pr.lift(best[1]), float(Delta), best[2], hist, symmetry)
    raise RuntimeError(f"Newton did not converge at Delta = {Delta!r} (residuals {hist[-3:]}; neither the update "
                       f"test nor the residual floor {res_tol:.1e} = 5 g.floor was met)")


def newton_bordered(g: Grid, x0, Delta: float, u, v, *, tol: float = 1e-9, maxiter: int = 30, symmetry=None):
    """Newton at fixed Delta next to a singular point, on the bordered system.

    Solves F(x) + xi u = 0, <v, x - x0> = 0 for (x, xi) with the matrix
    [[F_x, u], [v^T, 0]], which stays regular where F_x is singular when u
    and v approximate its left and right kernel vectors (Keller's
    bordering).  The hyperplane through x0 orthogonal to the kernel
    direction v picks, at a symmetry-breaking branch point, the symmetric
    solution (the crossing branch leaves along v).  Converged solutions have
    xi = 0 to round-off; ``(Solution, xi)`` is returned, and ``RuntimeError``
    raised if the iteration fails or xi does not vanish (no solution on the
    hyperplane).
    """
    validate(L=g.L, Delta=Delta)
    pr = Problem(g, symmetry)
    z0 = pr.restrict(x0)
    u = np.asarray(u, dtype=float)
    v = np.asarray(v, dtype=float)
    if len(u) != pr.size or len(v) != pr.size:
        raise ValueError(f"u and v must have the length of the unknowns, {pr.size}, got {len(u)} and {len(v)}")
    z, xi = z0.copy(), 0.0
    hist = []
    close = False
    for it in range(1, maxiter + 1):
        F = pr.residual(z, Delta) + xi * u
        r = np.concatenate([F, [v @ (z - z0)]])
        hist.append(float(np.max(np.abs(r))))
        A = pr.matrix(z, col=u, row=v)
        d = Factor(A).solve(r)
        if not np.all(np.isfinite(d)):
            break
        z = z - d[:-1]
        xi -= d[-1]
        if close:
            break
        close = np.max(np.abs(d[:-1])) <= tol * (1.0 + np.max(np.abs(z)))
    else:
        raise RuntimeError(f"bordered Newton did not converge at Delta = {Delta!r} (residuals {hist[-3:]})")
    if not close:
        raise RuntimeError(f"bordered Newton failed at Delta = {Delta!r} (residuals {hist[-3:]})")
    if abs(xi) > 1e3 * g.floor:
        raise RuntimeError(f"no solution on the bordering hyperplane at Delta = {Delta!r}: xi = {xi!r}")
    res = pr.residual(z, Delta)
    hist.append(float(np.max(np.abs(res))))
    return Solution(g, pr.lift(z), float(Delta), it, hist, symmetry), float(xi)


def periodic_guess(g: Grid, Delta: float, n: int | None = None) -> np.ndarray:
    """The exact periodic state of Sec. III sampled on the grid, as a start for Newton.

    phi = 2 asin(k sn(q s + shift)), h = -(2k/q) cn(q s + shift), P from
    :func:`asymptotics.wrinkle.load`; Q from the phi equation.  Valid for
    any L (q = 2 n K/L adapts the wavelength to the length).
    """
    from asymptotics.model import FLUID_HINGED
    from asymptotics.wrinkle import periodic_state

    if g.model != FLUID_HINGED:
        raise ValueError(f"periodic_guess is the exact state of the paper's sheet (fluid-hinged), not of model "
                         f"{g.model.name!r}: use onset_guess")
    validate(L=g.L, Delta=Delta)
    st = periodic_state(Delta, g.L, n)
    u = st.q * g.s + st.shift
    sn, cn, _, _ = ellipj(u, st.k * st.k)
    phi = 2.0 * np.arcsin(st.k * sn)
    h = -(2.0 * st.k / st.q) * cn
    Q = -(g.D2 @ phi + g.kern.f(phi, np.sin(phi), np.cos(phi), h, 0.0, st.P)) / np.cos(phi)
    return np.concatenate([phi, h, Q, [st.P]])


def flat_modes(g: Grid, count: int = 3):
    """The flat state's lowest buckling loads on the grid and their modes: [(P, (phi, h, Q)), ...].

    At phi = h = Q = 0 the Jacobian of the discrete problem (without the
    constraint row and the P column, which vanish there) is J0 + P E, E
    the identity on the phi rows that are collocation rows: the loads are
    the finite real eigenvalues of the pencil J0 v = -P E v, in increasing
    order.  E is singular (only phi rows), so the pencil has infinite
    eigenvalues, whose eigenvectors have E v = 0; rounding can move them to
    huge finite values (seen: -7e13 on 4 elements of degree 40), still with
    |E v| ~ 1e-8 |v|.  A buckling mode has phi of the order of h (h' = sin phi),
    so eigenpairs with |E v| < 1e-6 |v| are discarded.  An independent route to :func:`verify.references.onset.onset_loads`
    (the characteristic determinant at mpmath precision).
    """
    n = g.N + 1
    x0 = np.zeros(3 * n + 1)
    J0 = _dense_jacobian(g, x0)[: 3 * n, : 3 * n]
    E = (_dense_jacobian(g, np.concatenate([np.zeros(3 * n), [1.0]]))[: 3 * n, : 3 * n] - J0)
    lam, V = sla.eig(J0, -E)
    ev = np.linalg.norm(E @ V, axis=0) / np.linalg.norm(V, axis=0)
    ok = np.isfinite(lam) & (np.abs(lam.imag) <= 1e-8 * (1 + np.abs(lam.real))) & (ev >= 1e-6)
    order = np.argsort(lam.real[ok])
    out = []
    for j in order[:count]:
        v = np.real(V[:, ok][:, j])
        v = v / np.max(np.abs(v[:n]))
        out.append((float(lam.real[ok][j]), (v[:n], v[n: 2 * n], v[2 * n:])))
    return out


def _dense_jacobian(g, x):
    J = jacobian(g, x, sparse=False) if g.elements == 1 else jacobian(g, x, sparse=True).toarray()
    return J


def onset_guess(g: Grid, Delta: float, which: int = 0) -> np.ndarray:
    """A start for Newton near the flat state: mode ``which`` of :func:`flat_modes` at amplitude sqrt(2 Delta / int phi^2).

    To leading order int (1 - cos phi) = int phi^2 / 2, so the amplitude
    gives Delta; P is the mode's load.  Any model.
    """
    validate(L=g.L, Delta=Delta)
    P, (phi, h, Q) = flat_modes(g, which + 1)[which]
    amp = np.sqrt(2.0 * Delta / float(g.w @ (phi * phi)))
    return np.concatenate([amp * phi, amp * h, amp * Q, [P]])


def solve(L: float, Delta: float, N: int = 200, n: int | None = None, guess=None, *, elements: int | None = None,
          symmetry: str | None = None) -> Solution:
    """Solve the hinged problem at (L, Delta), from ``guess`` or the periodic state.

    Parameters
    ----------
    L : float
        Sheet length (units lambda = 2 pi), > 0.
    Delta : float
        Imposed confinement, in [0, L).
    N : int
        Polynomial degree (of each element).
    n : int, optional
        Mode of the periodic start (default: :func:`asymptotics.wrinkle.primary_mode`).
    guess : array_like, optional
        A start vector [phi, h, Q, P] on this grid.
    elements : int, optional
        Number of elements (default 1; 2, of degree N//2 each, when a
        symmetry is imposed).
    symmetry : {None, 'even', 'odd'}
        Impose a symmetric ('even': h(-s) = h(s)) or antisymmetric ('odd')
        profile; None imposes nothing.
    """
    validate(L=L, Delta=Delta)
    check_symmetry(symmetry)
    if elements is None:
        elements, N = (1, N) if symmetry is None else (2, max(4, int(N) // 2))
    g = grid(float(L), int(N), int(elements))
    x0 = periodic_guess(g, Delta, n) if guess is None else guess
    return newton(g, x0, Delta, symmetry=symmetry)


# --------------------------------------------------------------------------- post-processing
def interpolate(g: Grid, values, s_new) -> np.ndarray:
    """Barycentric interpolation of nodal values (one field) to the points s_new, element by element."""
    values = np.asarray(values, dtype=float)
    s_new = np.asarray(s_new, dtype=float)
    p = g.p
    x, _ = _cheb(p)
    bw = (-1.0) ** np.arange(p + 1)
    bw[0] *= 0.5
    bw[-1] *= 0.5
    out = np.empty_like(s_new)
    ell = g.ell
    # element e covers [L/2 - (e+1) ell, L/2 - e ell]
    e_of = np.clip(np.floor((0.5 * g.L - s_new) / ell).astype(int), 0, g.elements - 1)
    for e in np.unique(e_of):
        sel = e_of == e
        centre = 0.5 * g.L - (e + 0.5) * ell
        t = (s_new[sel] - centre) / (0.5 * ell)
        f = values[e * (p + 1): (e + 1) * (p + 1)]
        diff = t[:, None] - x[None, :]
        exact = np.isclose(diff, 0.0, atol=1e-15, rtol=0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            c = bw[None, :] / diff
            vals = (c @ f) / c.sum(axis=1)
        rows, cols = np.nonzero(exact)
        vals[rows] = f[cols]
        out[sel] = vals
    return out


def profile_xy(sol: Solution, per_unit: float = 8.0):
    """The sheet's shape (x(s), h(s)) on a fine uniform grid in s, x measured from the left end.

    x = int_{-L/2}^s cos phi by the element quadrature of the interpolant
    (cumulative trapezoid on ``per_unit`` points per unit length, refined
    enough for contact detection).
    """
    g = sol.g
    m = int(np.ceil(per_unit * g.L)) + 1
    s = np.linspace(-0.5 * g.L, 0.5 * g.L, m)
    phi = interpolate(g, sol.phi, s)
    h = interpolate(g, sol.h, s)
    c = np.cos(phi)
    x = np.concatenate([[0.0], np.cumsum(0.5 * (c[1:] + c[:-1]) * np.diff(s))])
    return s, x, h
