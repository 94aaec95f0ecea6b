r"""The paper's figures as scenes, and users' own scenes.

A *scene* is a declarative request: which quantities, over what range, for
which sheet lengths, to what tolerance, for which figure.  Running it
computes only what that figure needs, each curve with the cheapest model
that meets the tolerance, and says for each curve which model produced it
and what its error estimate is.  Where the toolkit found the paper's figure
wrong or incomplete, the scene draws the corrected picture beside the
paper's version and says so in its notes.

Stages, each with its input and output:

* :mod:`verify.scenes` (this module) -- a mapping of fields (a built-in
  definition, or a user's TOML/JSON file through :mod:`.user`) ->
  a validated :class:`Scene` (:func:`validate`); the registry of built-in
  scenes (:func:`get`, :func:`names`) and of figure kinds (:data:`FIGURES`);
* :mod:`.builtin` -- a :class:`Scene` -> a :class:`Result` (panels, curves
  with model and error, notes), one builder per figure of the paper, on top
  of the numerical helpers of :mod:`._compute`;
* :mod:`.render` -- a :class:`Result` -> ``NAME.png`` (matplotlib, Agg) and
  ``NAME.csv`` (a header saying for each curve its model and error, then one
  row per point);
* :mod:`.cli` -- ``python -m verify scene NAME [--out DIR] [--quick]``,
  ``--list``, ``--file my_scene.toml``.

Fields of a scene (the same in a user's file)
---------------------------------------------
==================  ==========================================================
``figure``          required; the figure kind, one of :data:`FIGURES`
                    (``"fig02"`` ... ``"fig10"``): it fixes the x variable
                    and which quantities can be drawn
``quantities``      required; a non-empty list of the figure's quantities
``x_range``         required; ``[lo, hi]`` of the figure's x variable, inside
                    the figure's domain (which may depend on L)
``L_over_lambda``   the sheet lengths L/lambda (a number or a list); or
                    ``L`` instead, in units of lambda/(2 pi).  Figures drawn
                    against L/lambda (5, 10) take none
``tolerance``       required; the relative error allowed for the curves the
                    toolkit computes, in [floor of the figure, 0.1]
``name``            letters, digits, ``_ . -`` (the output file names);
                    default: the file's stem
``title``           text
``description``     text
``snapshots``       Delta/lambda of the profiles (Figs. 2, 3, 9), inside x_range
``points``          points per curve, integer in [10, 5000] (default 200)
``numerics``        bool (default true): solve the full problem where the
                    figure has numerical points
``paper_version``   bool (default true): draw the paper's version beside the
                    corrected one
``budget_s``        the time budget in seconds (reported against the
                    measured time; never enforced)
==================  ==========================================================

Units: lengths in units of lambda/(2 pi), so lambda = 2 pi (as everywhere in
the toolkit); P is the load in units of (B rho g)^(1/2).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

__all__ = [
    "Curve",
    "FIGURES",
    "FigureSpec",
    "Panel",
    "Result",
    "Scene",
    "figure",
    "get",
    "names",
    "run",
    "validate",
]

LAMBDA = 2 * math.pi

_NAME = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")


@dataclass(frozen=True)
class Scene:
    """A validated scene (build it with :func:`validate`)."""

    name: str
    figure: str
    quantities: tuple
    x_range: tuple
    tolerance: float
    L_over_lambda: tuple = ()
    title: str = ""
    description: str = ""
    snapshots: tuple = ()
    points: int = 200
    numerics: bool = True
    paper_version: bool = True
    budget_s: float = 60.0


@dataclass(frozen=True)
class FigureSpec:
    """What a figure kind accepts; ``builder`` turns a scene into a :class:`Result`."""

    key: str
    caption: str
    x: str
    quantities: tuple
    x_domain: Callable  # (L_over_lambda tuple) -> (lo, hi, text)
    lengths: str  # "odd": L/lambda = N/2 with N odd >= 3; "none": no lengths
    max_lengths: int
    snapshots: bool
    tolerance_floor: float
    floor_reason: str
    builder: Callable


FIGURES: dict[str, FigureSpec] = {}
_BUILTIN: dict[str, dict] = {}


def figure(key, *, caption, x, quantities, x_domain, lengths="odd", max_lengths=6, snapshots=False,
           tolerance_floor=1e-10, floor_reason=""):
    """Register the builder of a figure kind (decorator)."""

    def deco(fn):
        FIGURES[key] = FigureSpec(key, caption, x, tuple(quantities), x_domain, lengths, max_lengths, snapshots,
                                  tolerance_floor, floor_reason, fn)
        return fn

    return deco


# --------------------------------------------------------------------------- results
@dataclass
class Curve:
    """One curve: its points, what made it and how good it is.

    ``error`` is a relative error estimate (max over the curve) of the
    quantity against the exact solution of the full problem, and
    ``error_kind`` says what kind of estimate it is; ``None`` for marks
    that carry no numerical claim (a schematic or a reference line).
    """

    id: str
    panel: str
    x: np.ndarray
    y: np.ndarray
    label: str
    model: str
    error: float | None
    error_kind: str
    x_name: str
    y_name: str
    style: dict = field(default_factory=dict)
    offset: float = 0.0  # vertical offset in the plot only (stacked profiles); the CSV holds the true y


@dataclass
class Panel:
    """One axes of the figure."""

    key: str
    title: str
    xlabel: str
    ylabel: str
    xlim: tuple | None = None
    ylim: tuple | None = None
    shade: list = field(default_factory=list)  # (x, y1, y2, kwargs) for fill_between
    vlines: list = field(default_factory=list)  # (x, kwargs)
    texts: list = field(default_factory=list)  # (x, y, text, kwargs) in axes fraction
    labels: list = field(default_factory=list)  # (x, y, text, kwargs) in data coordinates
    legend: str = "best"
    logx: bool = False
    logy: bool = False


@dataclass
class Result:
    """What a scene produced; :mod:`.render` writes it."""

    scene: Scene
    panels: list
    curves: list
    notes: list
    ncols: int = 2
    elapsed: float = 0.0

    def curve(self, cid) -> Curve:
        for c in self.curves:
            if c.id == cid:
                return c
        raise KeyError(f"no curve {cid!r} in scene {self.scene.name!r}; curves: {[c.id for c in self.curves]}")


# --------------------------------------------------------------------------- validation
_FIELDS = ("name", "figure", "quantities", "x_range", "L_over_lambda", "L", "tolerance", "title", "description",
           "snapshots", "points", "numerics", "paper_version", "budget_s")
_REQUIRED = ("figure", "quantities", "x_range", "tolerance")


def _real(field_name, v, where):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ValueError(f"{where}: field '{field_name}' must be a number, got {v!r}")
    v = float(v)
    if not math.isfinite(v):
        raise ValueError(f"{where}: field '{field_name}' must be finite (no NaN or inf), got {v!r}")
    return v


def _reals(field_name, v, where):
    vals = list(v) if isinstance(v, (list, tuple)) else [v]
    return tuple(_real(field_name, x, where) for x in vals)


def _boolean(field_name, v, where):
    if not isinstance(v, bool):
        raise ValueError(f"{where}: field '{field_name}' must be true or false, got {v!r}")
    return v


def _text(field_name, v, where):
    if not isinstance(v, str):
        raise ValueError(f"{where}: field '{field_name}' must be a string, got {v!r}")
    return v


def validate(fields: dict, where: str = "scene") -> Scene:
    """A :class:`Scene` from a mapping of fields, or ``ValueError`` naming the field and its valid values.

    Parameters
    ----------
    fields : dict
        The fields listed in the module docstring.
    where : str
        Where the fields came from (a file name), for the messages.

    Examples
    --------
    >>> s = validate({"figure": "fig04", "quantities": ["P"], "x_range": [0, 0.3],
    ...               "L_over_lambda": 7.5, "tolerance": 1e-6, "name": "mine"})
    >>> s.L_over_lambda
    (7.5,)
    >>> validate({"figure": "fig04", "quantities": ["P"], "x_range": [0, 0.3], "L_over_lambda": -1,
    ...           "tolerance": 1e-6})
    Traceback (most recent call last):
    ...
    ValueError: scene: field 'L_over_lambda' must be > 0, got -1.0
    """
    _load()
    if not isinstance(fields, dict):
        raise ValueError(f"{where}: a scene is a table of fields, got {type(fields).__name__}")
    unknown = sorted(set(fields) - set(_FIELDS))
    if unknown:
        raise ValueError(f"{where}: unknown field(s) {unknown}; valid fields: {list(_FIELDS)}")
    missing = [f for f in _REQUIRED if f not in fields]
    if missing:
        raise ValueError(f"{where}: missing required field(s) {missing}")
    fig = fields["figure"]
    if fig not in FIGURES:
        raise ValueError(f"{where}: field 'figure' must be one of {sorted(FIGURES)}, got {fig!r}")
    spec = FIGURES[fig]
    out: dict = {"figure": fig}

    name = fields.get("name", fig)
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f"{where}: field 'name' must be 1-64 letters, digits, '_', '.', '-', got {name!r}")
    out["name"] = name

    q = fields["quantities"]
    q = [q] if isinstance(q, str) else q
    if not isinstance(q, (list, tuple)) or not q or not all(isinstance(x, str) for x in q):
        raise ValueError(f"{where}: field 'quantities' must be a non-empty list of {list(spec.quantities)}, got {q!r}")
    bad = [x for x in q if x not in spec.quantities]
    if bad or len(set(q)) != len(q):
        raise ValueError(f"{where}: field 'quantities' for {fig} takes distinct values from {list(spec.quantities)}, "
                         f"got {list(q)!r}")
    out["quantities"] = tuple(q)

    tol = _real("tolerance", fields["tolerance"], where)
    if not (spec.tolerance_floor <= tol <= 0.1):
        if tol <= 0:
            raise ValueError(f"{where}: field 'tolerance' must be > 0 (valid range [{spec.tolerance_floor:g}, 0.1] "
                             f"for {fig}), got {tol!r}")
        raise ValueError(f"{where}: field 'tolerance' must lie in [{spec.tolerance_floor:g}, 0.1] for {fig} "
                         f"({spec.floor_reason}), got {tol!r}")
    out["tolerance"] = tol

    if "L" in fields and "L_over_lambda" in fields:
        raise ValueError(f"{where}: give either field 'L' or field 'L_over_lambda', not both")
    lengths: tuple = ()
    if "L_over_lambda" in fields:
        lengths = _reals("L_over_lambda", fields["L_over_lambda"], where)
        lname = "L_over_lambda"
    elif "L" in fields:
        lengths = tuple(v / LAMBDA for v in _reals("L", fields["L"], where))
        lname = "L"
    if spec.lengths == "none":
        if lengths:
            raise ValueError(f"{where}: {fig} is drawn against L/lambda; it takes no field 'L_over_lambda' or 'L'")
    else:
        if not lengths:
            raise ValueError(f"{where}: {fig} needs field 'L_over_lambda' (or 'L'): 1 to {spec.max_lengths} lengths")
        for v, raw in zip(lengths, _reals(lname, fields[lname], where)):
            if raw <= 0:
                raise ValueError(f"{where}: field '{lname}' must be > 0, got {raw!r}")
            n2 = 2 * v
            if spec.lengths == "odd" and (abs(n2 - round(n2)) > 1e-9 * n2 or round(n2) % 2 == 0 or round(n2) < 3):
                what = "L/lambda" if lname == "L_over_lambda" else "L/lambda = L/(2 pi)"
                raise ValueError(f"{where}: field '{lname}' for {fig}: each {what} must be N/2 with N an odd integer >= 3 "
                                 f"(a commensurate sheet with a symmetric wrinkle: 1.5, 2.5, 3.5, ...), got {raw!r}")
        if len(lengths) > spec.max_lengths or len(set(lengths)) != len(lengths):
            raise ValueError(f"{where}: field '{lname}' for {fig} takes 1 to {spec.max_lengths} distinct lengths, "
                             f"got {len(lengths)}")
        lengths = tuple(float(round(2 * v)) / 2 for v in lengths) if spec.lengths == "odd" else lengths
    out["L_over_lambda"] = lengths

    xr = fields["x_range"]
    if not isinstance(xr, (list, tuple)) or len(xr) != 2:
        raise ValueError(f"{where}: field 'x_range' must be [lo, hi] of {spec.x}, got {xr!r}")
    lo, hi = _reals("x_range", xr, where)
    dlo, dhi, dtext = spec.x_domain(lengths)
    if not (dlo <= lo < hi <= dhi):
        raise ValueError(f"{where}: field 'x_range' must satisfy {dlo:g} <= lo < hi <= {dhi:g} for {fig} "
                         f"({spec.x}; {dtext}), got [{lo!r}, {hi!r}]")
    out["x_range"] = (lo, hi)

    if "snapshots" in fields:
        if not spec.snapshots:
            raise ValueError(f"{where}: field 'snapshots' applies to the profile figures "
                             f"{sorted(k for k, s in FIGURES.items() if s.snapshots)}, not {fig}")
        snaps = _reals("snapshots", fields["snapshots"], where)
        if not (1 <= len(snaps) <= 8) or any(not (lo <= v <= hi) for v in snaps) or len(set(snaps)) != len(snaps):
            raise ValueError(f"{where}: field 'snapshots' takes 1 to 8 distinct Delta/lambda values in x_range "
                             f"[{lo:g}, {hi:g}], got {list(snaps)!r}")
        out["snapshots"] = tuple(sorted(snaps))
    elif spec.snapshots:
        out["snapshots"] = tuple(float(v) for v in np.linspace(lo, hi, 5)[1:])

    if "points" in fields:
        p = fields["points"]
        if isinstance(p, bool) or not isinstance(p, int) or not (10 <= p <= 5000):
            raise ValueError(f"{where}: field 'points' must be an integer in [10, 5000], got {p!r}")
        out["points"] = p
    for b in ("numerics", "paper_version"):
        if b in fields:
            out[b] = _boolean(b, fields[b], where)
    for t in ("title", "description"):
        if t in fields:
            out[t] = _text(t, fields[t], where)
    if "budget_s" in fields:
        bs = _real("budget_s", fields["budget_s"], where)
        if bs <= 0:
            raise ValueError(f"{where}: field 'budget_s' must be > 0 seconds, got {bs!r}")
        out["budget_s"] = bs
    return Scene(**out)


# --------------------------------------------------------------------------- registry
def _builtin_fields(name, **fields):
    """Register a built-in scene (validated when it is first asked for)."""
    _BUILTIN[name] = dict(fields, name=name)


def names() -> list:
    """The names of the built-in scenes."""
    _load()
    return list(_BUILTIN)


def get(name: str) -> Scene:
    """The built-in scene ``name`` (``ValueError`` listing the names if unknown)."""
    _load()
    if name not in _BUILTIN:
        raise ValueError(f"scene NAME must be one of {list(_BUILTIN)} (or use --file), got {name!r}")
    return validate(_BUILTIN[name], where=f"built-in scene {name}")


def run(scene: Scene, *, quick: bool = False, progress: bool = False) -> Result:
    """Compute a scene: a :class:`Result` with its curves, their models and errors, and the measured time.

    ``quick`` lowers the resolution (fewer points, lengths and collocation
    nodes) for tests; the models and their error estimates are still reported.
    The linear algebra runs on one BLAS thread (see :mod:`._threads`).
    """
    import time

    from .._blas import single_blas_thread

    _load()
    with single_blas_thread():
        t0 = time.perf_counter()
        res = FIGURES[scene.figure].builder(scene, quick=quick, progress=progress)
        res.elapsed = time.perf_counter() - t0
    return res


def _load():
    from . import builtin  # noqa: F401  (registers the figures and the built-in scenes)
