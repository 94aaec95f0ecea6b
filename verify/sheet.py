"""One public entry point in the paper's units: :class:`Sheet`.

A :class:`Sheet` is a sheet of length ``L_over_lambda`` (L/lambda) of a
sheet model on a foundation (the paper's, ``"fluid-hinged"``: an elastic
sheet on a liquid, hinged ends, by default; any other built-in or file model
with a foundation).  Its methods take the confinement as
``Delta_over_lambda`` (Delta/lambda) and give every length over lambda and P
in units of (B K)^(1/2), so that P = 2 at the onset of wrinkling; the energy
is in units of (B K)^(1/2) lambda, so that P = dE/dDelta in the same units.

The toolkit's functions underneath keep their own units, lambda/(2 pi)
(lambda = 2 pi): the conversion happens here, once, in :func:`_to_L` and
:func:`_to_lambda`.

* :meth:`Sheet.wrinkle` -- the exact periodic wrinkle of Sec. III (the
  generated float64 code of :mod:`asymptotics._generated.periodic_f64`);
* :meth:`Sheet.fold` -- the fold branch, by the multiple-scale envelope of
  Sec. IV (``method="envelope"``, generated float64 code) or the full
  boundary-value problem's symmetric fold branch (``method="full"``, the
  continuation of :func:`verify.scenes._compute.full_problem`);
* :meth:`Sheet.transitions` -- the exact singular points and the index of
  the periodic branch, :func:`verify.transitions.transitions`;
* :meth:`Sheet.solve` -- the state of the full problem on the primary
  branch, followed by continuation from small Delta.

The exact wrinkle (the Jacobi family) and the full problem's fold branch
(``fold(method="full")``, switched from the exact periodic branch) are the
paper's model's.  Another model gets :meth:`Sheet.solve` and
:meth:`Sheet.transitions` from the solver generated for it
(:mod:`verify.bvp.kernels`) and :meth:`Sheet.fold` from its own envelope's
generated code (:func:`asymptotics.codegen.model_module`); the other two are
refused for it with the reason.

The mode (number of half-waves) is :func:`asymptotics.wrinkle.primary_mode`:
the branch born first from the flat state (n = N for L = N pi), the rule
shared with :func:`asymptotics.wrinkle.periodic_state`,
:mod:`verify.dispatch`, the scenes and the boundary-value figures.

Every numeric argument broadcasts: scalars give Python floats, arrays and
lists give arrays of the broadcast shape.  Bad input (a Delta at or beyond
what the sheet allows, NaN, a string, a bool, an unknown model or method)
is a ``ValueError`` naming the argument as it was passed and its range.

Examples
--------
>>> from verify import Sheet
>>> s = Sheet(10.5)                       # L/lambda = 10.5, L = 21 pi
>>> w = s.wrinkle(0.525)                  # Delta/L = 0.05
>>> w.n, round(w.P, 6)
(21, 1.90377)
>>> w2 = s.wrinkle([0.1, 0.525])
>>> w2.P.shape, w2.n.tolist(), w2.mode_changes
((2,), [21, 21], False)
>>> x, h = w.profile([-5.25, 0.0, 5.25])  # s/lambda from the centre to the ends
>>> [round(float(v), 6) + 0.0 for v in x], [round(float(v), 6) + 0.0 for v in h]
([-4.9875, 0.0, 4.9875], [0.0, -0.070055, 0.0])
>>> s.wrinkle(10.5)
Traceback (most recent call last):
...
ValueError: Delta_over_lambda must lie in [0, 8.9108409) for L_over_lambda = 10.5 (beyond Delta/L = 0.84865151 the wrinkle of 21 half-waves touches itself; the model has no contact forces), got 10.5
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from asymptotics import wrinkle as W
from asymptotics._generated import fold_f64, periodic_f64
from asymptotics._validate import checked, fmt
from asymptotics.numeric import ellipeinc, ellipj, ellipk

__all__ = ["Sheet", "Wrinkle", "EnvelopeFold", "SolverState"]
#: lambda in the toolkit's units, lambda/(2 pi) = 1.
LAMBDA = 2 * math.pi
#: Lengths the solver routes take (:meth:`Sheet.solve`, :meth:`Sheet.fold` with ``method="full"``,
#: :meth:`Sheet.transitions`): the range of ``python -m verify transitions``.
SOLVER_RANGE = (1.0, 25.0)
#: Methods of :meth:`Sheet.fold`.
FOLD_METHODS = ("envelope", "full")


def _to_L(x_over_lambda):
    """Lengths over lambda -> the toolkit's units lambda/(2 pi)."""
    return x_over_lambda * LAMBDA


def _to_lambda(x):
    """The toolkit's lengths (units lambda/(2 pi)) -> lengths over lambda; energies likewise (E/lambda)."""
    return x / LAMBDA


def _out(a):
    a = np.asarray(a)
    return a.item() if a.ndim == 0 else a


def _real(name, value, lo=None, hi=None, **kw):
    """``value`` as a float64 array (0-d for a scalar), validated; a string or a bool is a ``ValueError``."""
    return checked(name, value, lo, hi, **kw)


def _g(x):
    """A number for a message: 8 significant digits, plain."""
    return f"{float(x):.8g}"


@dataclass(frozen=True)
class Wrinkle:
    """The exact periodic wrinkle (Sec. III) at ``Delta_over_lambda`` on a sheet of ``L_over_lambda``.

    Attributes have the broadcast shape of (Delta_over_lambda, L_over_lambda):
    ``P`` (units (B K)^(1/2)), ``n`` (mode: half-waves of the pendulum
    solution), ``k`` (modulus), ``energy`` (units (B K)^(1/2) lambda),
    ``amplitude_over_lambda`` (A/lambda, A = 2k/q), ``mode_changes`` (True
    where ``n`` is not the same over the array).
    """

    L_over_lambda: object
    Delta_over_lambda: object
    P: object
    n: object
    k: object
    energy: object
    amplitude_over_lambda: object
    mode_changes: bool
    _L: np.ndarray = field(repr=False)
    _k: np.ndarray = field(repr=False)
    _n: np.ndarray = field(repr=False)

    def profile(self, s_over_lambda):
        """The shape (x/lambda, h/lambda) at arclengths ``s_over_lambda`` measured from the centre.

        s/lambda in [-L/(2 lambda), L/(2 lambda)]; x is measured from the
        centre too (x(0) = 0, x(+-L/2) = +-(L - Delta)/2).  h is the
        generated ``periodic_profile_of_k``, h = -(2k/q) cn(q s + eps K),
        eps = (1 + (-1)^n)/2 (the derived sign, Eq. profile-period); x(s) =
        s - (2/q)[(u - calE(u)) - (u_0 - calE(u_0))], u = q s + eps K,
        calE(u) = E(am u | m) (DLMF 22.16.14).  ``s_over_lambda`` broadcasts
        against the state's shape.

        Examples
        --------
        >>> x, h = Sheet(3.5).wrinkle(0.1).profile(1.75)   # the right end
        >>> round(float(x), 12), abs(float(h)) < 1e-15
        (1.7, True)
        """
        s = _real("s_over_lambda", s_over_lambda)
        s, L, k, n = np.broadcast_arrays(s, self._L, self._k, self._n)
        bad = np.abs(s) > 0.5 * _to_lambda(L) * (1 + 4 * np.finfo(float).eps)
        if np.any(bad):
            j = np.flatnonzero(bad.ravel())[0]
            half = 0.5 * _to_lambda(L.ravel()[j])
            raise ValueError(f"s_over_lambda must lie in [-L_over_lambda/2, L_over_lambda/2] = [{fmt(-half)}, "
                             f"{fmt(half)}] (arclength from the centre), got {fmt(s.ravel()[j])}")
        sL = np.clip(_to_L(s), -0.5 * L, 0.5 * L)
        if np.ndim(self._k) == 0 and np.ndim(self._L) == 0:  # one state: one call
            kj, Lj, nj = float(self._k), float(self._L), int(self._n)
            h = periodic_f64.periodic_profile_of_k(sL, kj, Lj, nj)
            return _out(_to_lambda(_x_of_s(sL, kj, Lj, nj))), _out(_to_lambda(h))
        h, x = np.empty(s.shape), np.empty(s.shape)
        # one pass per distinct state (the generated profile takes one mode n, k and L at a time)
        keys = np.stack([k.ravel(), n.ravel().astype(float), L.ravel()], axis=1)
        uniq, inv = np.unique(keys, axis=0, return_inverse=True)
        inv = inv.ravel()
        for j, (kj, nj, Lj) in enumerate(uniq):
            sel = inv == j
            sj = sL.ravel()[sel]
            h.ravel()[sel] = periodic_f64.periodic_profile_of_k(sj, kj, Lj, int(nj))
            x.ravel()[sel] = _x_of_s(sj, kj, Lj, int(nj))
        return _out(_to_lambda(x)), _out(_to_lambda(h))


def _x_of_s(s, k, L, n):
    """x(s) = int_0^s cos(phi) of the periodic state: s - (2/q)[(u - calE(u)) - (u_0 - calE(u_0))].

    am(u) is built from the reduced argument: am(u) = am(u - 2Kj) + j pi, j
    = round(u/(2K)), with am of the reduced argument in [-pi/2, pi/2].
    """
    m1 = (1.0 - k) * (1.0 + k)
    K = float(ellipk(k * k, m1=m1))
    q = 2.0 * n * K / L
    u0 = K if n % 2 == 0 else 0.0
    u = q * s + u0
    sn, cn, _ = ellipj(u, m1=m1)
    j = np.round(u / (2.0 * K))
    d = np.arctan2(sn, cn) - j * math.pi
    d = d - 2.0 * math.pi * np.round(d / (2.0 * math.pi))
    calE = ellipeinc(d + j * math.pi, m1=m1)
    calE0 = float(ellipeinc(math.pi / 2, m1=m1)) if n % 2 == 0 else 0.0
    return s - (2.0 / q) * ((u - calE) - (u0 - calE0))


@dataclass(frozen=True)
class EnvelopeFold:
    """The multiple-scale fold branch (Sec. IV) at ``Delta_over_lambda``: P, the parameter m and its complement m1,
    the central deflection |h(0)|/lambda; ``h_over_lambda(s_over_lambda)`` the profile h/lambda (Eq. localized-profile;
    at this order the envelope theory gives h(s), with x = s)."""

    L_over_lambda: float
    Delta_over_lambda: object
    P: object
    m: object
    m1: object
    amplitude_over_lambda: object
    method: str = "envelope"
    model: str = "fluid-hinged"
    _code: object = field(default=fold_f64, repr=False)  # the model's generated fold module

    def h_over_lambda(self, s_over_lambda):
        """h/lambda of Eq. (localized-profile) at ``s_over_lambda`` from the centre (broadcast against the state)."""
        half = 0.5 * self.L_over_lambda
        s = _real("s_over_lambda", s_over_lambda, -half, half)
        s, m, m1 = np.broadcast_arrays(s, np.asarray(self.m, dtype=float), np.asarray(self.m1, dtype=float))
        L = _to_L(self.L_over_lambda)
        return _out(_to_lambda(self._code.fold_profile_of_m(_to_L(s), None, L, m1=m1)))


@dataclass(frozen=True)
class SolverState:
    """A state of the full problem (boundary-value solver) at ``Delta_over_lambda``.

    ``P``; ``energy`` (units (B K)^(1/2) lambda); ``index`` (the number of
    negative eigenvalues of the second variation at fixed Delta: 0 = stable);
    ``max_deflection_over_lambda`` (max |h|/lambda) and
    ``s_of_max_deflection_over_lambda`` (its arclength from the centre);
    ``branch`` (which branch), ``grid_error`` (relative change of P and h when
    the branch's last point is re-solved on 5/4 the nodes, for the fold;
    NaN when not measured), ``n`` (mode of the periodic branch it was
    followed from; None for a model other than the paper's); ``ends``: {"left": {"phi", "h_over_lambda"}, "right": {...}}, the
    tangent angle and the height at s = -L/2 and s = +L/2.  Arrays of the shape of
    ``Delta_over_lambda``.
    """

    L_over_lambda: float
    Delta_over_lambda: object
    P: object
    energy: object
    index: object
    max_deflection_over_lambda: object
    s_of_max_deflection_over_lambda: object
    branch: str
    n: int
    nodes: int
    grid_error: float = float("nan")
    ends: dict = None


def _solver_state(L_over_lambda, D_over_lambda, sols, branch, n, grid_error=float("nan")):
    from verify.bvp.stability import index

    shape = np.shape(D_over_lambda)
    flat = list(sols)
    P = np.array([s.P for s in flat]).reshape(shape)
    E = np.array([_to_lambda(s.energy) for s in flat]).reshape(shape)
    idx = np.array([index(s) for s in flat], dtype=np.int64).reshape(shape)
    md = [s.max_deflection for s in flat]
    hm = np.array([_to_lambda(a) for a, _ in md]).reshape(shape)
    sm = np.array([_to_lambda(b) for _, b in md]).reshape(shape)
    # the grid runs from s = +L/2 (first node) down to s = -L/2 (last node)
    ends = {side: {"phi": _out(np.array([s.phi[j] for s in flat]).reshape(shape)),
                   "h_over_lambda": _out(np.array([_to_lambda(s.h[j]) for s in flat]).reshape(shape))}
            for side, j in (("left", -1), ("right", 0))}
    return SolverState(L_over_lambda, _out(np.asarray(D_over_lambda)), _out(P), _out(E), _out(idx), _out(hm),
                       _out(sm), branch, None if n is None else int(n), int(flat[0].g.N + 1), grid_error, ends)


# the primary branch of the full problem, followed once per (length, reach) and shared by calls
@lru_cache(maxsize=8)
def _primary_branch(sheet, L_over_lambda: float, Delta_max_over_lambda: float, ppw: int = 36):
    from verify.bvp.primary import primary_branch

    return primary_branch(sheet, _to_L(L_over_lambda), _to_L(Delta_max_over_lambda), ppw)


def _newton_from(g, pts, D):
    from verify.bvp.collocation import newton

    Ds = np.array([p.Delta for p in pts])
    j = int(np.argmin(np.abs(Ds - D)))
    return newton(g, pts[j].y[:-1], float(D))


class Sheet:
    """A sheet of length ``L_over_lambda`` (L/lambda) of the sheet model ``model``.

    Parameters
    ----------
    L_over_lambda : float or array_like
        Sheet length over the wavelength lambda, > 0.  An array gives a
        family of sheets for :meth:`wrinkle` and :meth:`fold` (``envelope``);
        the solver routes take one length in :data:`SOLVER_RANGE`.
    model : str or SheetModel
        A built-in model's name (:data:`asymptotics.model.BUILTIN`, ``python -m verify models``),
        a model file (.toml) or a :class:`asymptotics.model.SheetModel`, on a
        foundation (lengths over lambda need one).  The exact wrinkle and the
        full problem's fold branch are the paper's sheet's (``"fluid-hinged"``,
        the default, or any model equal to it); any model gets :meth:`solve`,
        :meth:`transitions` and :meth:`fold` (its envelope, where it has one).

    Attributes
    ----------
    model : str
        The model's name.
    n : int or ndarray of int, or None
        The mode of the periodic branch, :func:`asymptotics.wrinkle.primary_mode`
        (the paper's model; None for another, whose primary branch need not be periodic).
    Delta_F_over_lambda : float or ndarray
        The leading-order threshold of the symmetric fold: lambda/L (Delta_F = 4 pi^2/L, Eq. Deltacc) for the
        paper's model; for another, its envelope's threshold from the multiple-scale engine
        (:func:`asymptotics.thresholds.thresholds`, leading order), where its envelope ends are H' = 0.

    Examples
    --------
    >>> Sheet(10.5).n
    21
    >>> Sheet(10.5, model="fluid-clamped").wrinkle(0.1)
    Traceback (most recent call last):
    ...
    ValueError: model 'fluid-clamped': Sheet.wrinkle is the exact wrinkle of the paper's sheet (fluid-hinged, its Jacobi family); this model has no exact family in the toolkit: use Sheet.solve or Sheet.transitions (the full problem, generated from the model)
    """

    def __init__(self, L_over_lambda, model="fluid-hinged"):
        self._paper = True
        if isinstance(model, str) and model == "fluid-hinged":
            # the paper's model by name: the model object (SymPy) is built only when asked for
            # (:attr:`sheet`), so that the exact wrinkle's numeric path imports no SymPy
            self._sheet = None
            self.model = "fluid-hinged"
        else:
            from asymptotics.model import FLUID_HINGED, SheetModel
            from asymptotics.model_text import resolve

            if not isinstance(model, (str, SheetModel)):
                raise ValueError(f"model must be a model name, a .toml file or a SheetModel, got {fmt(model)}")
            self._sheet = resolve(model)
            self.model = self._sheet.name
            if not self._sheet.has_foundation:
                raise ValueError(f"model {self.model!r} has no foundation, hence no lambda for L_over_lambda: "
                                 "solve it in its own length unit (python -m verify solve --model M --L X --Delta D, "
                                 "or verify.bvp.primary.primary_state)")
            self._paper = self._sheet == FLUID_HINGED
        r = _real("L_over_lambda", L_over_lambda, 0.0, None, lo_open=True)
        self._r = r
        self.L_over_lambda = _out(r)
        self._L = _to_L(r)
        self.n = W.primary_mode(self._L) if self._paper else None
        self._Delta_F = _out(1.0 / r) if self._paper else None

    def __repr__(self):
        return f"Sheet(L_over_lambda={self.L_over_lambda!r}, model={self.model!r})"

    @property
    def sheet(self):
        """The :class:`asymptotics.model.SheetModel`."""
        if self._sheet is None:
            from asymptotics.model import FLUID_HINGED

            self._sheet = FLUID_HINGED
        return self._sheet

    @property
    def Delta_F_over_lambda(self):
        """The leading-order threshold of the symmetric fold over lambda (see the class's attributes)."""
        if self._Delta_F is None:
            import sympy as sp

            from asymptotics.thresholds import l, thresholds

            try:
                rows = thresholds(self.sheet, order=1)
            except ValueError as exc:
                raise ValueError(f"model {self.model!r}: no envelope threshold of the symmetric fold: {exc}") from exc
            even = next(b for b in rows if b["parity"] == "even")  # the lowest even mode, n = 2
            f = sp.lambdify(l, even["Delta_over_lambda"], "numpy")
            self._Delta_F = _out(f(1.0 / self._r) * np.ones_like(self._r))
        return self._Delta_F

    def _paper_only(self, what):
        if not self._paper:
            raise ValueError(f"model {self.model!r}: Sheet.{what} is the exact wrinkle of the paper's sheet "
                             "(fluid-hinged, its Jacobi family); this model has no exact family in the toolkit: use "
                             "Sheet.solve or Sheet.transitions (the full problem, generated from the model)"
                             if what == "wrinkle" else
                             f"model {self.model!r}: Sheet.{what} is the paper's sheet's (fluid-hinged: its fold "
                             "branch of the full problem, from its exact periodic branch); use "
                             "fold(method='envelope') (this model's envelope), Sheet.solve or Sheet.transitions")

    # ------------------------------------------------------------------ validation helpers
    def _scalar_length(self, what):
        if self._r.ndim != 0:
            raise ValueError(f"{what} takes one sheet: L_over_lambda must be one number, got an array of shape "
                             f"{self._r.shape}")
        lo, hi = SOLVER_RANGE
        r = float(self._r)
        if not (lo <= r <= hi):
            raise ValueError(f"{what} needs L_over_lambda in [{fmt(lo)}, {fmt(hi)}] (the solver's range), got {fmt(r)}")
        return r

    def _odd_length(self, what):
        from verify.dispatch import check_fold_length

        check_fold_length(self._r, name="L_over_lambda", scale=LAMBDA)

    def _wrinkle_delta(self, Delta_over_lambda):
        c = W.self_contact_delta_over_L()
        n0 = np.asarray(self.n)
        # n >= 3: the lobes touch at Delta/L = c; n <= 2: the state never touches itself (Delta < L)
        top0 = np.where(n0 >= 3, c * self._r, self._r)
        shown = f"[0, {_g(top0)})" if top0.ndim == 0 else "[0, Delta_max), Delta_max = 0.84865 L (n >= 3) or L"
        D = _real("Delta_over_lambda", Delta_over_lambda, 0.0, None, shown=shown)
        try:
            D, r = np.broadcast_arrays(D, self._r)
        except ValueError as exc:
            raise ValueError(f"Delta_over_lambda (shape {np.shape(Delta_over_lambda)}) must broadcast against "
                             f"L_over_lambda (shape {self._r.shape})") from exc
        n = np.broadcast_to(n0, r.shape)
        top = np.broadcast_to(top0, r.shape)
        bad = D >= top
        if np.any(bad):
            j = np.flatnonzero(bad.ravel())[0]
            rj, nj, tj = r.ravel()[j], int(n.ravel()[j]), top.ravel()[j]
            why = (f"beyond Delta/L = {_g(c)} the wrinkle of {nj} half-waves touches itself; the model has no "
                   f"contact forces" if nj >= 3 else "Delta < L: the ends cannot pass each other")
            raise ValueError(f"Delta_over_lambda must lie in [0, {_g(tj)}) for L_over_lambda = {fmt(rj)} ({why}), "
                             f"got {fmt(D.ravel()[j])}")
        return D, r

    # ------------------------------------------------------------------ the exact wrinkle
    def wrinkle(self, Delta_over_lambda) -> Wrinkle:
        """The exact periodic wrinkle (Sec. III) of the primary mode at ``Delta_over_lambda``.

        Delta/lambda in [0, L/lambda), and below the self-contact
        Delta/L = 0.84865 (:func:`asymptotics.wrinkle.self_contact_delta_over_L`)
        for n >= 3 half-waves.  The generated float64 code: k(Delta)
        (Newton on m), P = q^2 + (1 - 2k^2)/q^2 (Eq. p-periodic), A = 2k/q,
        each within 8 eps (tests/tolerances.py, "generated" rows); the energy
        in closed form (:func:`asymptotics.wrinkle.energy`).

        Parameters
        ----------
        Delta_over_lambda : float or array_like
            Confinement over lambda.

        Returns
        -------
        Wrinkle
        """
        self._paper_only("wrinkle")
        D, r = self._wrinkle_delta(Delta_over_lambda)
        L = _to_L(r)
        Delta = _to_L(D)
        n = np.broadcast_to(np.asarray(self.n), r.shape)
        k = periodic_f64.periodic_k_of_delta(Delta, L)
        k = np.broadcast_to(k, r.shape)
        if n.size and np.all(n == n.ravel()[0]):
            n0 = int(n.ravel()[0])
            P = periodic_f64.periodic_P_of_k(k, L, n0)
            A = periodic_f64.periodic_amplitude_of_k(k, L, n0)
        else:  # one mode at a time (the generated functions take a scalar n)
            P, A = np.empty(r.shape), np.empty(r.shape)
            for nj in np.unique(n):
                sel = n == nj
                P[sel] = periodic_f64.periodic_P_of_k(k[sel], L[sel], int(nj))
                A[sel] = periodic_f64.periodic_amplitude_of_k(k[sel], L[sel], int(nj))
        E = W.energy(k, L, n)
        mode_changes = bool(n.size and np.any(n != n.ravel()[0]))
        return Wrinkle(self.L_over_lambda, _out(D), _out(P), _out(n.copy()), _out(np.array(k)), _out(_to_lambda(E)),
                       _out(_to_lambda(A)), mode_changes, np.asarray(L), np.asarray(k), np.asarray(n))

    # ------------------------------------------------------------------ the fold branch
    def fold(self, Delta_over_lambda, method: str = "envelope"):
        """The fold branch at ``Delta_over_lambda``, by the envelope theory or by the full problem.

        ``method="envelope"``: the multiple-scale fold of Sec. IV at leading
        order (generated float64: m(Delta) by the fold inversion, P(m) of
        Eq. pressure-fold; 2 - Delta^2/16 where m1 underflows), valid for
        Delta/lambda in [lambda/L, L/lambda) (Delta_F = 4 pi^2/L); its model
        error is O(lambda^2/L^2).  ``method="full"``: the symmetric fold
        branch of the full hinged problem (Chebyshev collocation,
        continuation from the periodic branch's even singular point and
        branch switching, :func:`verify.scenes._compute.full_problem`, the
        branch of the scenes and of Fig. 4), on the Delta it covers.  Both
        need a commensurate sheet L = N pi with N odd (L/lambda = N/2), the
        sheets the symmetric fold theory is built on.  Another model: the
        envelope fold of its own engine density, from its own generated code
        (``python -m asymptotics codegen --model``, generated on first use),
        on [Delta_F, L) with its Delta_F (:attr:`Delta_F_over_lambda`); the
        full problem's fold branch is the paper's model's only.

        Returns
        -------
        EnvelopeFold or SolverState
        """
        if not isinstance(method, str) or method not in FOLD_METHODS:
            raise ValueError(f"method must be one of {FOLD_METHODS}, got {fmt(method)}")
        if method == "full":  # the envelope fold exists for any model with one (its own generated code)
            self._paper_only("fold(method='full')")
        self._odd_length(f"fold(method={method!r})")
        if method == "envelope":
            return self._fold_envelope(Delta_over_lambda)
        return self._fold_full(Delta_over_lambda)

    def _fold_envelope(self, Delta_over_lambda):
        if not self._paper:
            return self._fold_envelope_model(Delta_over_lambda)
        from verify.dispatch import _fold_P_delta_f64

        shown = (f"[lambda/L, L/lambda) = [{_g(1.0 / self._r)}, {fmt(self._r)})" if self._r.ndim == 0
                 else "[lambda/L, L/lambda)")
        D = _real("Delta_over_lambda", Delta_over_lambda, shown=shown)
        D, r = np.broadcast_arrays(D, self._r)
        lo = 1.0 / r  # Delta_F/lambda = lambda/L
        # Delta_F is rounded: a Delta within 4 ulps below it is Delta_F (as asymptotics._validate.check_delta_fold)
        bad = (D < lo * (1.0 - 8.9e-16)) | (D >= r) | ~np.isfinite(D)
        if np.any(bad):
            j = np.flatnonzero(bad.ravel())[0]
            raise ValueError(f"Delta_over_lambda must lie in [lambda/L, L/lambda) = [{_g(lo.ravel()[j])}, "
                             f"{fmt(r.ravel()[j])}) on the fold branch (Delta_F = 4 pi^2/L), got {fmt(D.ravel()[j])}")
        L = _to_L(r)
        Delta = np.maximum(_to_L(D), 4 * np.pi**2 / L)
        P, m, m1 = _fold_P_delta_f64(Delta, L)
        A = np.abs(fold_f64.fold_profile_of_m(0.0, None, L, m1=m1))
        return EnvelopeFold(self.L_over_lambda, _out(D), _out(P), _out(m), _out(m1), _out(_to_lambda(A)))

    def _fold_envelope_model(self, Delta_over_lambda):
        """The envelope fold of another model: its own generated code (asymptotics.codegen.model_module)."""
        from asymptotics.codegen import model_module

        try:
            code = model_module(self.sheet, "fold_f64")
        except ValueError as exc:
            raise ValueError(f"model {self.model!r}: no envelope fold branch: {exc}") from None
        lo = self.Delta_F_over_lambda
        shown = (f"[Delta_F/lambda, L/lambda) = [{_g(lo)}, {fmt(self._r)})" if self._r.ndim == 0
                 else "[Delta_F/lambda, L/lambda)")
        D = _real("Delta_over_lambda", Delta_over_lambda, shown=shown)
        D, r, lo = np.broadcast_arrays(D, self._r, np.asarray(lo, dtype=float))
        bad = (D < lo * (1.0 - 8.9e-16)) | (D >= r) | ~np.isfinite(D)
        if np.any(bad):
            j = np.flatnonzero(bad.ravel())[0]
            raise ValueError(f"Delta_over_lambda must lie in [Delta_F/lambda, L/lambda) = [{_g(lo.ravel()[j])}, "
                             f"{fmt(r.ravel()[j])}) on the fold branch of model {self.model!r} (its envelope's "
                             f"threshold Delta_F), got {fmt(D.ravel()[j])}")
        L = _to_L(r)
        Delta = np.maximum(_to_L(D), _to_L(lo))
        m, m1 = code.fold_m_m1_of_delta(Delta, L)
        if np.any(m1 < 1e-290):
            raise ValueError(f"Delta_over_lambda up to {fmt(float(np.max(D)))}: so deep on the fold branch of model "
                             f"{self.model!r} that m1 = 1 - m underflows in float64")
        P = code.fold_P_of_m(m, L, m1=m1)
        A = np.abs(code.fold_profile_of_m(0.0, None, L, m1=m1))
        return EnvelopeFold(self.L_over_lambda, _out(D), _out(P), _out(m), _out(m1), _out(_to_lambda(A)),
                            model=self.model, _code=code)

    def _fold_full(self, Delta_over_lambda):
        from verify.scenes import _compute as SC

        r = self._scalar_length("fold(method='full')")
        D = _real("Delta_over_lambda", Delta_over_lambda, 0.0, None)
        Dmax = math.ceil(float(np.max(D)) * 20 + 1e-9) / 20 if D.size else 0.05
        # the scenes' non-quick settings (verify.scenes.builtin._full): 36 nodes per wavelength, ds_max 0.1
        fp = SC.full_problem(r, max(Dmax, 0.05), 36, 0.1)
        br = fp.fold
        if br is None and not any(sp["parity"] == "even" for sp in fp.singular):
            raise ValueError(f"Delta_over_lambda must lie beyond the even singular point of the periodic branch, where "
                             f"the symmetric fold branch starts; at L_over_lambda = {fmt(r)} it lies above "
                             f"Delta/lambda = {fmt(Dmax)}, got {fmt(float(np.max(D)))}")
        if br is None:
            raise RuntimeError(f"the full problem at L_over_lambda = {fmt(r)} gave no symmetric fold branch: "
                               + ("; ".join(fp.failures) or "the switch at the even point found no central fold"))
        lo, hi = _to_lambda(float(br.Delta.min())), _to_lambda(float(br.Delta.max()))
        bad = (D < lo) | (D > hi)
        if np.any(bad):
            j = np.flatnonzero(bad.ravel())[0]
            stop = f"; the branch stops: {br.stopped}" if br.stopped and not br.stopped.startswith("Delta left") else ""
            raise ValueError(f"Delta_over_lambda must lie in [{_g(lo)}, {_g(hi)}] on the symmetric fold branch of the "
                             f"full problem at L_over_lambda = {fmt(r)} (from its even singular point{stop}), "
                             f"got {fmt(D.ravel()[j])}")
        sols = []
        for d in D.ravel():
            so = SC.solution_on(fp, br, _to_L(float(d)))
            if so is None:
                raise RuntimeError(f"Newton did not converge on the symmetric fold branch at Delta_over_lambda = {fmt(d)}")
            sols.append(so)
        return _solver_state(r, D, sols, "symmetric fold", W.primary_mode(_to_L(r)), br.error)

    # ------------------------------------------------------------------ the solver
    def solve(self, Delta_over_lambda) -> SolverState:
        """The state of the full problem on the primary branch at ``Delta_over_lambda``.

        The primary branch is the branch born first from the flat state (for
        the paper's model the periodic branch of mode
        :func:`asymptotics.wrinkle.primary_mode`, from its exact wrinkle; for
        another model from its lowest flat-state mode,
        :func:`verify.bvp.primary.primary_branch`), followed by
        pseudo-arclength continuation in Delta from Delta = 0.02 pi^2/L
        (:func:`verify.bvp.continuation.continue_branch`, in the full space,
        on the scenes' grid: 36 Chebyshev nodes per wavelength); each state
        is then Newton's solution at fixed Delta from the nearest point of
        the branch.  The branch stops at self-contact or where the grid no
        longer resolves it; a Delta beyond is a ``ValueError``.  Past its
        first singular point the branch is unstable (``index`` > 0).

        Parameters
        ----------
        Delta_over_lambda : float or array_like
            Confinement over lambda, > 0.

        Returns
        -------
        SolverState
        """
        r = self._scalar_length("solve")
        D = _real("Delta_over_lambda", Delta_over_lambda, 0.0, r, lo_open=True, hi_open=True)
        Dmax = math.ceil(float(np.max(D)) * 20 + 1e-9) / 20
        start, pts = _primary_branch(self.sheet, r, Dmax)
        reach = _to_lambda(max(p.Delta for p in pts))
        bad = D > reach * (1 + 1e-12)
        if np.any(bad):
            j = np.flatnonzero(bad.ravel())[0]
            raise ValueError(f"Delta_over_lambda must lie in (0, {_g(reach)}] on the primary branch at L_over_lambda = "
                             f"{fmt(r)} (the continuation stops there: {pts.stopped}), got {fmt(D.ravel()[j])}")
        sols = [_newton_from(start.g, pts, _to_L(float(d))) for d in D.ravel()]
        branch = "primary (periodic)" if self._paper else "primary"
        return _solver_state(r, D, sols, branch, W.primary_mode(_to_L(r)) if self._paper else None)

    # ------------------------------------------------------------------ transitions
    def transitions(self, Delta_over_L_max=None, **kwargs) -> dict:
        """The singular points, index intervals and crossing branches of the primary branch.

        :func:`verify.transitions.transitions` at this sheet's length and on
        its model (its output is already in the paper's units: lengths over
        lambda): for the paper's model the exact route about its Jacobi
        family; for another, :func:`verify.transitions.solver_route`.
        """
        from verify.transitions import transitions

        r = self._scalar_length("transitions")
        return transitions(r, Delta_over_L_max, sheet=None if self._paper else self.sheet, **kwargs)
