"""Pseudo-arclength continuation in Delta, singular points and branch switching.

The state is y = (z, Delta), z the unknowns of a :class:`.collocation.Problem`
(the full x = [phi, h, Q, P], or its right half in a symmetry class).  The
inner product weights function components by the Clenshaw-Curtis weights
divided by L (an RMS over the sheet, independent of the grid) and the
scalars P, Delta by 1, so that the step length means the same thing on any
grid and in either space.  Points and singular points are reported in the
full space (y = (x, Delta)).

Test functions for singular points: the sign of det F_z (the fixed-Delta
Jacobian, P an unknown) from its LU factors; it flips at every simple
singular point of the fixed-Delta problem (branch point or fold in Delta).
On a branch followed in a symmetry class, the sign of det of the
complementary block (perturbations of the other parity) is followed too:
its flips are the symmetry-breaking points, which the class itself does not
see.  A flip between two steps is located by regula falsi (Illinois) on the
bordered test function g, the last entry of the solution of
[[A, u], [v^T, 0]] (w, g) = (0, 1), A the block whose sign flipped and u, v
approximate left and right kernel vectors from the bracket: g is smooth and
vanishes exactly where A is singular, and w is then its kernel vector.

Branch switching: at a branch point the new branch is sought on the
hyperplane through the point orthogonal to the kernel direction
d = (w, 0) (made orthogonal to the old tangent), at distance +-ds; Newton on
[F; d . (y - y*) - ds] lands on the crossing branch.  At a
symmetry-breaking point this is done in the full space, at a
symmetry-preserving one in the class.

Stops: Delta leaving [Delta_min, Delta_max], ``max_steps``, the step falling
below ``ds_min`` (the corrector fails: reported with the last residuals),
or a ``stop`` callback (e.g. self-contact of the sheet, loss of resolution)
returning a reason; the reason is ``Branch.stopped``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .collocation import Factor, Grid, Problem, Solution, newton

__all__ = [
    "Point",
    "SingularPoint",
    "Branch",
    "weights",
    "corrector",
    "tangent",
    "continue_branch",
    "switch_branch",
    "kernel_parity",
    "solution_of",
    "follow_crossing",
]


def weights(g: Grid, problem: Problem | None = None) -> np.ndarray:
    """Inner-product weights for y = (z, Delta) (full space unless ``problem`` says otherwise)."""
    pr = Problem(g) if problem is None else problem
    return np.concatenate([pr.weights(), [1.0]])


def _aug(pr, y, row):
    """[[F_z, F_Delta], [row]] at y."""
    return pr.matrix(y[:-1], col="dDelta", row=row)


def _pr_of(g, problem):
    return Problem(g) if problem is None else problem


def tangent(g: Grid, y, t_prev, problem: Problem | None = None) -> np.ndarray:
    """Unit tangent of the branch at y (weighted norm), oriented like t_prev."""
    pr = _pr_of(g, problem)
    om = np.concatenate([pr.weights(), [1.0]])
    A = _aug(pr, y, om * t_prev)
    rhs = np.zeros(A.shape[0])
    rhs[-1] = 1.0
    t = Factor(A).solve(rhs)
    return t / np.sqrt(np.sum(om * t * t))


def corrector(g: Grid, y_pred, y0, d, ds, *, tol=1e-9, res_tol=None, maxiter=12, problem: Problem | None = None):
    """Newton on [F(y); <d, y - y0> - ds] = 0 from y_pred; returns (y, iterations) or (None, maxiter).

    Converged when the update is below ``tol`` (then one more step) or the
    residual is below ``res_tol``: next to a branch point the bordered matrix
    is nearly singular and the updates stall at round-off times its
    condition number, while the residual still reaches the collocation's
    round-off floor.  That floor is set by D^2: ~eps p^2 (2p/ell)^2 per
    element (measured 2.5e-10 at N = 200, L = 11 pi, one element), so the
    default ``res_tol`` is 5 times it.
    """
    pr = _pr_of(g, problem)
    om = np.concatenate([pr.weights(), [1.0]])
    if res_tol is None:
        res_tol = 5 * g.floor
    y = np.array(y_pred, dtype=float)
    close = False
    for it in range(1, maxiter + 1):
        F = pr.residual(y[:-1], y[-1])
        r = np.concatenate([F, [np.sum(om * d * (y - y0)) - ds]])
        if not np.all(np.isfinite(r)):
            return None, it
        if it > 1 and np.max(np.abs(r)) <= res_tol:
            return y, it
        A = _aug(pr, y, om * d)
        try:
            dy = Factor(A).solve(r)
        except (np.linalg.LinAlgError, RuntimeError):
            return None, it
        if not np.all(np.isfinite(dy)):
            return None, it
        y = y - dy
        if close:
            return y, it
        # one more step after the update is small: quadratic rate puts it at round-off
        close = np.max(np.abs(dy)) <= tol * (1 + np.max(np.abs(y)))
    return None, maxiter


@dataclass
class Point:
    """One computed point of a branch (y = (x, Delta) in the full space)."""

    y: np.ndarray = field(repr=False)
    Delta: float
    P: float
    detsign: float
    g: Grid | None = field(default=None, repr=False)
    symmetry: str | None = None
    anti_detsign: float | None = None

    def solution(self) -> Solution:
        """The point as a :class:`Solution` (no new solve: it is already converged)."""
        return Solution(self.g, self.y[:-1].copy(), float(self.y[-1]), 0, [], self.symmetry)


@dataclass
class SingularPoint:
    """A located singular point of the fixed-Delta problem on a branch."""

    y: np.ndarray = field(repr=False)
    Delta: float
    P: float
    kernel: np.ndarray = field(repr=False)
    tangent: np.ndarray = field(repr=False)
    parity: str
    kind: str  # "branch" (dDelta/ds != 0 along the branch) or "fold" (Delta turns)
    g_abs: float = 0.0
    symmetry: str | None = None  # class of the branch it lies on
    breaks_symmetry: bool = False  # found on the complementary block (kernel of the other parity)


class Branch(list):
    """The points of a branch (a list of :class:`Point`), with ``stopped``: why the continuation ended."""

    stopped: str = ""


def kernel_parity(g: Grid, w) -> str:
    """Parity of the h component of a kernel vector about s = 0 ('even', 'odd' or 'mixed')."""
    n = g.N + 1
    dh = w[n: 2 * n]
    dh = dh / np.max(np.abs(dh))
    ev = np.max(np.abs(dh - dh[::-1]))
    od = np.max(np.abs(dh + dh[::-1]))
    # 1e-4: the located kernel carries a residual g J^-1 u of relative size ~1e-6
    if ev < 1e-4:
        return "even"
    if od < 1e-4:
        return "odd"
    return "mixed"


def _detsign(g, y, problem=None):
    pr = _pr_of(g, problem)
    return Factor(pr.jacobian(y[:-1])).detsign()


def _near_kernels(block):
    """Approximate right and left kernel vectors of the block by two inverse-iteration steps."""
    lu = Factor(block())
    rng = np.random.default_rng(0)
    v = rng.standard_normal(lu.n)
    u = rng.standard_normal(lu.n)
    for _ in range(2):
        v = lu.solve(v)
        v /= np.linalg.norm(v)
        u = lu.solve(u, trans=True)
        u /= np.linalg.norm(u)
    return v, u


def _bordered(block, u, v):
    """g and w of [[A, u], [v^T, 0]] (w, g) = (0, 1), A = block()."""
    M = block(col=u, row=v)
    rhs = np.zeros(M.shape[0])
    rhs[-1] = 1.0
    z = Factor(M).solve(rhs)
    return z[-1], z[:-1]


def _locate(g, ya, ta, ds, tol=1e-9, problem=None, block=None, strict=False):
    """The singular point between ya and the point at arclength ds along ta (Illinois regula falsi).

    ``block(y)`` returns a function ``(col=None, row=None) -> matrix`` for
    the matrix whose singularity is sought, bordered on request (default:
    the fixed-Delta Jacobian of the problem).  Right at a branch point of
    the problem itself the corrector's matrix is singular too and Newton
    stalls at ~1e-8; once the bracket is that narrow (1e-4 ds) the point is
    taken by linear interpolation between the bracket's converged ends,
    whose error, O(bracket^2), is below the collocation's own.

    ``strict``: converge every corrector to its update criterion instead of
    stopping at the residual floor, for a block that is not the problem's
    own Jacobian (a symmetry-breaking point, where the problem is regular):
    the located Delta moves by ~3 times the error of the points (measured at
    L/lambda = 3.5: 4.6e-10 relative with the residual floor, 1e-12 strict).
    """
    rt = 0.0 if strict else None
    pr = _pr_of(g, problem)
    if block is None:
        block = lambda yy: (lambda **kw: pr.matrix(yy[:-1], **kw))
    yb, _ = corrector(g, ya + ds * ta, ya, ta, ds, problem=pr, res_tol=rt)
    if yb is None:
        raise RuntimeError(f"corrector failed while locating a singular point near Delta = {ya[-1]!r}")
    v, u = _near_kernels(block(yb))
    ga, _ = _bordered(block(ya), u, v)
    gb, _ = _bordered(block(yb), u, v)
    a, b = 0.0, ds
    y_a, y_b = ya, yb
    ga_true, gb_true = ga, gb
    side = 0
    y_c, gc = yb, gb
    interpolated = False
    # g's scale depends on the bordering vectors: stop relative to its values at the bracket
    gscale = max(abs(ga), abs(gb))
    for _ in range(60):
        c = b - gb * (b - a) / (gb - ga)
        if not (min(a, b) < c < max(a, b)):
            c = 0.5 * (a + b)
        y_c, _ = corrector(g, ya + c * ta, ya, ta, c, maxiter=30, problem=pr, res_tol=rt)
        if y_c is None:  # regula falsi may land next to the singular point: bisect instead
            c = 0.5 * (a + b)
            y_c, _ = corrector(g, ya + c * ta, ya, ta, c, maxiter=30, problem=pr, res_tol=rt)
        if y_c is None:
            if abs(b - a) > 1e-4 * abs(ds):
                raise RuntimeError(f"corrector failed while locating a singular point near Delta = {ya[-1]!r}")
            c = a - ga_true * (b - a) / (gb_true - ga_true)
            y_c = y_a + (c - a) / (b - a) * (y_b - y_a)
            interpolated = True
            break
        gc, wk = _bordered(block(y_c), u, v)
        if abs(b - a) < tol * ds or gc == 0:
            break
        if np.sign(gc) == np.sign(gb):
            b, gb, gb_true, y_b = c, gc, gc, y_c
            if side == -1:
                ga /= 2
            side = -1
        else:
            a, ga, ga_true, y_a = c, gc, gc, y_c
            if side == 1:
                gb /= 2
            side = 1
        if abs(gc) < 1e-13 * gscale:
            break
    gc, wk = _bordered(block(y_c), u, v)
    if interpolated:
        gc = 0.0 if abs(gc) < max(abs(ga_true), abs(gb_true)) else gc
    return y_c, wk / np.max(np.abs(wk)), abs(gc)


def _as_problem_vector(pr, vec):
    """A start direction given in the full space (length 3(N+1) + 2) or in the problem's (size + 1)."""
    vec = np.asarray(vec, dtype=float)
    if len(vec) == pr.size + 1:
        return vec.copy()
    if len(vec) == pr.n_full + 1:
        return np.concatenate([pr.restrict(vec[:-1]), [vec[-1]]])
    raise ValueError(f"direction must have length {pr.size + 1} or {pr.n_full + 1}, got {len(vec)}")


def continue_branch(
    sol: Solution,
    Delta_max: float,
    *,
    ds: float = 0.02,
    ds_min: float = 1e-6,
    ds_max: float = 0.1,
    max_steps: int = 2000,
    direction=None,
    Delta_min: float | None = None,
    locate: bool = True,
    anti: bool = True,
    stop=None,
    progress: bool = False,
):
    """Follow the branch through ``sol`` until Delta leaves [Delta_min, Delta_max].

    The branch is followed in the symmetry class of ``sol`` (``sol.symmetry``;
    None: no symmetry imposed).  Returns (points, singular_points); points is a
    :class:`Branch` whose ``stopped`` says why it ended.  ``direction`` (a
    vector in y-space, full or reduced) orients the first tangent; default:
    increasing Delta.  The step adapts: x1.4 after an easy corrector (<= 3
    iterations), halved on failure or after a hard one (> 6).  With ``anti``
    (and a symmetry class) the symmetry-breaking points along the branch are
    located too.  ``stop(solution)`` may return a string to end the branch
    (the point is kept).  ``progress`` shows a bar over the steps, with
    Delta/lambda; a branch that ends before ``max_steps`` closes it at its
    real count.
    """
    g = sol.g
    pr = Problem(g, sol.symmetry)
    pa = Problem(g, sol.symmetry, part="anti") if (sol.symmetry is not None and anti) else None
    y = np.concatenate([pr.restrict(sol.x), [sol.Delta]])
    if direction is None:
        direction = np.zeros_like(y)
        direction[-1] = 1.0
    else:
        direction = _as_problem_vector(pr, direction)
    t = tangent(g, y, direction, problem=pr)
    full = lambda yy: np.concatenate([pr.lift(yy[:-1]), [yy[-1]]])

    def anti_block(yy):
        x = pr.lift(yy[:-1])
        return lambda **kw: pa.matrix(x_full=x, **kw)

    def anti_sign(yy):
        return Factor(anti_block(yy)()).detsign() if pa is not None else None

    pts = Branch([Point(full(y), float(y[-1]), float(pr.lift(y[:-1])[-1]), _detsign(g, y, pr), g, sol.symmetry, anti_sign(y))])
    pts.stopped = "max_steps"
    sings = []
    order = {}
    lo = 0.0 if Delta_min is None else Delta_min
    bar = None
    if progress:
        from tqdm.auto import tqdm

        # the total is the step limit; a branch that ends earlier closes its bar at its real count (below)
        bar = tqdm(total=max_steps, desc=f"continuation L/lambda={g.L / (2 * np.pi):.4g}", leave=False, unit="step")
    last_fail = ""
    try:
        for _ in range(max_steps):
            ynew, it = corrector(g, y + ds * t, y, t, ds, problem=pr)
            if ynew is None:
                ds /= 2
                last_fail = f"corrector failed at step {ds * 2:.3g} from Delta = {y[-1]!r}"
                if ds < ds_min:
                    pts.stopped = f"step below ds_min = {ds_min:g}: {last_fail}"
                    break
                continue
            sgn = _detsign(g, ynew, pr)
            asg = anti_sign(ynew)
            tn = tangent(g, ynew, t, problem=pr)
            if locate and sgn != pts[-1].detsign:
                ys, wk, gabs = _locate(g, y, t, ds, problem=pr)
                # the bordered tangent system is singular at a branch point, so the
                # tangent there is taken from the step; a fold shows as dDelta/ds changing sign
                kind = "fold" if tn[-1] * t[-1] < 0 else "branch"
                wfull = pr.lift(wk)
                sings.append(SingularPoint(full(ys), float(ys[-1]), float(pr.lift(ys[:-1])[-1]), wfull / np.max(np.abs(wfull)),
                                           np.concatenate([pr.lift(t[:-1]), [t[-1]]]), kernel_parity(g, wfull), kind, gabs,
                                           sol.symmetry, False))
            if locate and pa is not None and asg != pts[-1].anti_detsign:
                ys, wk, gabs = _locate(g, y, t, ds, problem=pr, block=anti_block, strict=True)
                wfull = pa.lift(wk)
                sings.append(SingularPoint(full(ys), float(ys[-1]), float(pr.lift(ys[:-1])[-1]), wfull / np.max(np.abs(wfull)),
                                           np.concatenate([pr.lift(t[:-1]), [t[-1]]]), kernel_parity(g, wfull), "branch", gabs,
                                           sol.symmetry, True))
            for s_ in sings:
                if id(s_) not in order:
                    order[id(s_)] = (len(pts), abs(s_.Delta - y[-1]))
            t = tn
            y = ynew
            pts.append(Point(full(y), float(y[-1]), float(pr.lift(y[:-1])[-1]), sgn, g, sol.symmetry, asg))
            if bar is not None:
                bar.update()
                bar.set_postfix_str(f"Delta/lambda={y[-1] / (2 * np.pi):.5g}")
            if not (lo <= y[-1] <= Delta_max):
                pts.stopped = f"Delta left [{lo!r}, {Delta_max!r}]"
                break
            if stop is not None:
                why = stop(pts[-1].solution())
                if why:
                    pts.stopped = str(why)
                    break
            if it <= 3:
                ds = min(ds * 1.4, ds_max)
            elif it > 6:
                ds = max(ds / 2, ds_min)
    finally:
        if bar is not None:
            if bar.n < bar.total:  # ended before the step limit: the bar says n/n, not 20/400
                bar.total = bar.n
                bar.set_postfix_str(f"Delta/lambda={y[-1] / (2 * np.pi):.5g}, {pts.stopped}")
            bar.close()
    # a class point and a symmetry-breaking point found in one step: order them along the branch
    sings.sort(key=lambda s_: order[id(s_)])
    return pts, sings


def switch_branch(g: Grid, sp: SingularPoint, ds: float = 0.02, sign: int = 1):
    """The first point of the branch crossing at ``sp``, at distance sign*ds along the kernel.

    Returns (y, d) in the full space: the point and the switching direction
    (as the start direction for :func:`continue_branch`).  A
    symmetry-preserving point of a symmetric branch is switched inside its
    class, a symmetry-breaking one in the full space.
    """
    sym = sp.symmetry if not sp.breaks_symmetry else None
    pr = Problem(g, sym)
    om = np.concatenate([pr.weights(), [1.0]])
    y0 = _as_problem_vector(pr, sp.y)
    d = _as_problem_vector(pr, np.concatenate([sp.kernel, [0.0]]))
    t = _as_problem_vector(pr, sp.tangent)
    t = t / np.sqrt(np.sum(om * t * t))
    d = d - np.sum(om * d * t) * t
    d /= np.sqrt(np.sum(om * d * d))
    d *= sign
    for _ in range(8):
        y, _ = corrector(g, y0 + ds * d, y0, d, ds, problem=pr)
        if y is not None:
            return np.concatenate([pr.lift(y[:-1]), [y[-1]]]), np.concatenate([pr.lift(d[:-1]), [d[-1]]])
        ds /= 2
    raise RuntimeError(f"branch switching failed at Delta = {sp.Delta!r}")


def solution_of(g: Grid, y, symmetry: str | None = None) -> Solution:
    """A :class:`Solution` from a continuation state y = (x, Delta), polished by Newton."""
    return newton(g, y[:-1], float(y[-1]), symmetry=symmetry)


def follow_crossing(g: Grid, sp: SingularPoint, sign: int, Delta_max: float, *, ds: float = 0.02, **kwargs):
    """Switch onto the branch crossing at ``sp`` (direction ``sign``) and follow it.

    The branch keeps the symmetry class of ``sp``'s branch unless ``sp``
    breaks it.  Returns (points, singular_points) as :func:`continue_branch`.
    """
    sym = sp.symmetry if not sp.breaks_symmetry else None
    y, d = switch_branch(g, sp, ds=ds, sign=sign)
    pr = Problem(g, sym)
    start = Solution(g, y[:-1], float(y[-1]), 0, [], sym)
    # the switched point is converged on the bordered system already; Newton at fixed Delta
    # next to a branch point is ill-conditioned, so it is not re-polished
    if np.max(np.abs(pr.residual(pr.restrict(start.x), start.Delta))) > 1e3 * g.floor:
        start = solution_of(g, y, sym)
    return continue_branch(start, Delta_max, direction=d, ds=ds, **kwargs)
