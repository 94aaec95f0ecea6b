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
One schema, :data:`FIELDS`, lists the fields with their types, defaults and
valid values; :func:`validate` checks them against it and against the figure
kind's :class:`FigureSpec` (domain, quantities, lengths, tolerance floor), and
:func:`scene_format` writes both out for ``python -m verify scene --help`` and
the README (``python -m verify scene --schema README.md``).  Every text the
file gives that matplotlib typesets (``title``, ``xlabel``) is typeset once on
a tiny Agg canvas during validation, so that bad mathtext fails before any
computation, naming the field.

A curve that cannot be computed (Newton or branch switching fails, a
continuation gives up) fails the run with :class:`CurveError` naming the
curve, unless the scene sets ``allow_missing = true``: then the curve is
dropped and a note says which and why (printed, under the figure, in the
CSV).

The registry :data:`FIGURES` is filled on first use (it imports
:mod:`.builtin`, whose numerical imports are deferred to the computations):
``import verify.scenes; verify.scenes.FIGURES`` lists the built-in figures.

Units: lengths in units of lambda/(2 pi), so lambda = 2 pi (as everywhere in
the toolkit); P is the load in units of (B rho g)^(1/2).
"""

from __future__ import annotations

import math
import re
from dataclasses import MISSING, dataclass, field, fields as _dc_fields
from typing import Callable

import numpy as np

from ._compute import CurveError  # _compute imports only numpy at module level

__all__ = [
    "Curve",
    "CurveError",
    "FIELDS",
    "FIGURES",
    "Field",
    "FigureSpec",
    "Panel",
    "Result",
    "Scene",
    "figure",
    "get",
    "names",
    "run",
    "scene_format",
    "validate",
    "with_model",
]

LAMBDA = 2 * math.pi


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
    xlabel: str = ""
    allow_missing: bool = False
    model: object = None  # a SheetModel; None: the paper's sheet (fluid-hinged), drawn by every figure kind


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
    models: bool = False  # True: the figure takes any sheet model (field 'model'); False: the paper's sheet only


# Filled by the figure() decorators of .builtin; read it through _figures() (or the module attribute
# FIGURES, see __getattr__ at the end), which imports .builtin first.
_FIGURES: dict[str, FigureSpec] = {}
_BUILTIN: dict[str, dict] = {}


def figure(key, *, caption, x, quantities, x_domain, lengths="odd", max_lengths=6, snapshots=False,
           tolerance_floor=1e-10, floor_reason="", models=False):
    """Register the builder of a figure kind (decorator)."""

    def deco(fn):
        _FIGURES[key] = FigureSpec(key, caption, x, tuple(quantities), x_domain, lengths, max_lengths, snapshots,
                                  tolerance_floor, floor_reason, fn, models)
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


# --------------------------------------------------------------------------- the schema
# Bounds used by validate() and written out by scene_format(): one place for both.
TOLERANCE_MAX = 0.1
POINTS_RANGE = (10, 5000)
MAX_SNAPSHOTS = 8
NAME_RULE = "1-64 letters, digits, '_', '.', '-'"
_NAME = re.compile(r"^[A-Za-z0-9_.-]{1,64}$")
_REQUIRED_MARK = "required"


@dataclass(frozen=True)
class Field:
    """One field of a scene file: its key, its type as the file writes it, its valid values and meaning.

    ``default`` is ``"required"`` for a required field; otherwise it is read
    from :class:`Scene`'s own default (or given as text where the default is
    not a constant, e.g. the name).
    """

    key: str
    type: str
    valid: str
    doc: str
    required: bool = False
    default_text: str | None = None
    typeset: bool = False  # matplotlib typesets the text: validated by typesetting it

    @property
    def default(self) -> str:
        if self.required:
            return _REQUIRED_MARK
        if self.default_text is not None:
            return self.default_text
        d = {f.name: f.default for f in _dc_fields(Scene) if f.default is not MISSING}
        v = d.get(self.key)
        if isinstance(v, bool):
            return "true" if v else "false"
        if v in ("", ()):
            return "none"
        return f"{v:g}" if isinstance(v, float) else str(v)


FIELDS: tuple = (
    Field("figure", "string", "one of the figure kinds below", "the figure kind: it fixes the x variable, the "
          "quantities that can be drawn and the domain", required=True),
    Field("quantities", "string or list of strings", "distinct quantities of the figure (below)",
          "what to draw", required=True),
    Field("x_range", "[number, number]", "lo < hi, finite, inside the figure's x domain (below; it may depend on L)",
          "the range of the figure's x variable", required=True),
    Field("tolerance", "number", f"in [the figure's floor (below), {TOLERANCE_MAX:g}]",
          "the relative error allowed for the curves the toolkit computes; each curve gets the cheapest model "
          "that meets it", required=True),
    Field("L_over_lambda", "number or list of numbers", "each > 0 and finite; N/2 with N an odd integer >= 3 "
          "(1.5, 2.5, 3.5, ...) for the figures marked 'odd'; 1 to the figure's maximum of lengths, distinct",
          "the sheet lengths L/lambda; required by the figures drawn at given lengths, refused by those drawn "
          "against L/lambda", default_text="none"),
    Field("L", "number or list of numbers", "as L_over_lambda, in units of lambda/(2 pi) (L = 2 pi L/lambda); "
          "not together with L_over_lambda", "the sheet lengths in the toolkit's units", default_text="none"),
    Field("name", "string", NAME_RULE, "the output file names NAME.png, NAME.csv",
          default_text="the file's stem"),
    Field("title", "string", "text that matplotlib can typeset: math between $...$ must parse (write \\$ for a "
          "dollar sign)", "the figure's title", typeset=True),
    Field("xlabel", "string", "as title", "the x-axis label of the panels drawn against the figure's x variable "
          "(default: the figure's own)", typeset=True),
    Field("description", "string", "any text (not drawn)", "a description, for the file's reader"),
    Field("snapshots", "number or list of numbers", f"1 to {MAX_SNAPSHOTS} distinct Delta/lambda values inside "
          "x_range; only for the profile figures (marked 'snapshots')", "where the profiles are drawn",
          default_text="4 values evenly inside x_range"),
    Field("points", "integer", f"in [{POINTS_RANGE[0]}, {POINTS_RANGE[1]}]", "points per curve"),
    Field("numerics", "boolean", "true or false", "solve the full problem where the figure has numerical points"),
    Field("paper_version", "boolean", "true or false", "draw the paper's version beside the corrected one"),
    Field("allow_missing", "boolean", "true or false", "false: a curve that cannot be computed fails the command "
          "(exit status 1, naming the curve and why); true: it is dropped, and a note says which and why "
          "(printed, under the figure, in the CSV)"),
    Field("budget_s", "number", "> 0", "the time budget in seconds (reported against the measured time; never "
          "enforced)"),
    Field("model", "string", "a built-in model (python -m verify models) or a model file (.toml, a path relative to "
          "the scene file); other than fluid-hinged only for the figures marked 'any model'",
          "the sheet model (python -m verify scene --model overrides it)", default_text="fluid-hinged"),
)
_FIELDS = tuple(f.key for f in FIELDS)
_REQUIRED = tuple(f.key for f in FIELDS if f.required)
_TYPESET = tuple(f.key for f in FIELDS if f.typeset)

# What each figure's quantities are (the registry gives their names; tests check that each is described).
QUANTITY_DOC: dict = {
    ("fig02", "h"): "profiles h/lambda against x/lambda at the snapshots: the exact periodic solution (paper's sign "
                    "and derived sign) and the full problem",
    ("fig02", "P"): "the load P against Delta/lambda: the exact periodic branch, its odd and even singular points, "
                    "the lopsided and symmetric-fold branches of the full problem",
    ("fig03", "h"): "localized profiles h/lambda against s/lambda at the snapshots: multiple scales (Eq. "
                    "localized-profile) and the full problem's symmetric and lopsided folds",
    ("fig04", "P"): "the load P against Delta/lambda: wrinkles (exact), fold (multiple scales or full problem), "
                    "numerics, infinite sheet, the odd and even points",
    ("fig05", "Delta_F"): "the wrinkle-fold line Delta/lambda against L/lambda: leading and next order, the odd "
                          "(lopsided) line, the full problem's even and odd points",
    ("fig05", "P_F"): "the same in the load-length plane: P against L/lambda",
    ("fig06", "P"): "the load P against Delta/L for each length: wrinkles, fold, fold bifurcation and odd point",
    ("fig06", "A"): "amplitudes A/lambda (wrinkles), A0/lambda and A1/lambda (fold) against Delta/L",
    ("fig07", "A0"): "the fold amplitude A0/lambda = |h(0)|/lambda against Delta/lambda, and the infinite sheet's",
    ("fig07", "A1"): "the fold amplitude A1/lambda = |h(pi)|/lambda against Delta/lambda, and the infinite sheet's",
    ("primary", "P"): "the load P against Delta/lambda along the model's primary branch (the solver), stable "
                      "(solid) or not (dashed) at fixed Delta, with its singular points, the flat state's onset load "
                      "and the envelope thresholds",
    ("primary", "A"): "the largest deflection max|h|/lambda along the same branch, with its singular points",
    ("fig08", "h_ratio"): "h(+-L/2)/h(0) of the exact symmetric solution of App. A against Delta/lambda (signed and "
                          "absolute), the dots at Delta_F",
    ("fig09", "h"): "profiles h/lambda against x/lambda at the snapshots: the exact localized solution (App. A) "
                    "and the full problem",
    ("fig09", "P"): "the load P against Delta/lambda, as for fig02",
    ("fig10", "delta_Delta"): "delta_Delta of Eq. (def-delta) against L/lambda, and its asymptotics",
    ("fig10", "delta_P"): "delta_P of Eq. (def-delta) against L/lambda, and its asymptotics",
}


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


def _typesets(field_name, text, where):
    """``ValueError`` naming the field if matplotlib cannot typeset ``text``.

    The text is drawn on a 1 x 1 inch Agg canvas, the route :mod:`.render`
    takes for titles and labels (mathtext between unescaped ``$`` pairs, or
    TeX if ``text.usetex`` is set), so that any text the figure could not
    draw fails here, before the computation.  Text without ``$`` is drawn as
    it is (unless usetex is on), so only such text is typeset here (~0.3 s
    for importing matplotlib, ~10 ms per text).
    """
    import matplotlib

    if "$" not in text and not matplotlib.rcParams["text.usetex"]:
        return
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(1, 1), dpi=20)
    FigureCanvasAgg(fig)
    fig.text(0.0, 0.5, text)
    try:
        fig.canvas.draw()
    except (ValueError, RuntimeError) as exc:  # mathtext's parse errors; usetex's LaTeX failures
        lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
        why = lines[-1] if lines else type(exc).__name__
        raise ValueError(f"{where}: field '{field_name}' cannot be typeset by matplotlib: {why} (in {text!r}; math "
                         "goes between $...$ in mathtext syntax, a literal dollar sign is \\$)") from None


def validate(fields: dict, where: str = "scene") -> Scene:
    """A :class:`Scene` from a mapping of fields, or ``ValueError`` naming the field and its valid values.

    Parameters
    ----------
    fields : dict
        The fields of :data:`FIELDS` (see :func:`scene_format`).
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
    figures = _figures()
    if not isinstance(fields, dict):
        raise ValueError(f"{where}: a scene is a table of fields, got {type(fields).__name__}")
    unknown = sorted(set(fields) - set(_FIELDS))
    if unknown:
        raise ValueError(f"{where}: unknown field(s) {unknown}; valid fields: {list(_FIELDS)}")
    missing = [f for f in _REQUIRED if f not in fields]
    if missing:
        raise ValueError(f"{where}: missing required field(s) {missing}")
    fig = fields["figure"]
    if fig not in figures:
        raise ValueError(f"{where}: field 'figure' must be one of {sorted(figures)}, got {fig!r}")
    spec = figures[fig]
    out: dict = {"figure": fig}

    name = fields.get("name", fig)
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f"{where}: field 'name' must be {NAME_RULE}, got {name!r}")
    out["name"] = name

    # the texts first: a bad title fails before anything else is worked out
    for t in ("title", "xlabel", "description"):
        if t in fields:
            out[t] = _text(t, fields[t], where)
            if t in _TYPESET:
                _typesets(t, out[t], where)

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
    if not (spec.tolerance_floor <= tol <= TOLERANCE_MAX):
        if tol <= 0:
            raise ValueError(f"{where}: field 'tolerance' must be > 0 (valid range [{spec.tolerance_floor:g}, "
                             f"{TOLERANCE_MAX:g}] for {fig}), got {tol!r}")
        raise ValueError(f"{where}: field 'tolerance' must lie in [{spec.tolerance_floor:g}, {TOLERANCE_MAX:g}] for "
                         f"{fig} ({spec.floor_reason}), got {tol!r}")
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
                             f"{sorted(k for k, s in figures.items() if s.snapshots)}, not {fig}")
        snaps = _reals("snapshots", fields["snapshots"], where)
        if (not (1 <= len(snaps) <= MAX_SNAPSHOTS) or any(not (lo <= v <= hi) for v in snaps)
                or len(set(snaps)) != len(snaps)):
            raise ValueError(f"{where}: field 'snapshots' takes 1 to {MAX_SNAPSHOTS} distinct Delta/lambda values in "
                             f"x_range [{lo:g}, {hi:g}], got {list(snaps)!r}")
        out["snapshots"] = tuple(sorted(snaps))
    elif spec.snapshots:
        out["snapshots"] = tuple(float(v) for v in np.linspace(lo, hi, 5)[1:])

    if "points" in fields:
        p = fields["points"]
        if isinstance(p, bool) or not isinstance(p, int) or not (POINTS_RANGE[0] <= p <= POINTS_RANGE[1]):
            raise ValueError(f"{where}: field 'points' must be an integer in [{POINTS_RANGE[0]}, {POINTS_RANGE[1]}], "
                             f"got {p!r}")
        out["points"] = p
    for b in ("numerics", "paper_version", "allow_missing"):
        if b in fields:
            out[b] = _boolean(b, fields[b], where)
    if "budget_s" in fields:
        bs = _real("budget_s", fields["budget_s"], where)
        if bs <= 0:
            raise ValueError(f"{where}: field 'budget_s' must be > 0 seconds, got {bs!r}")
        out["budget_s"] = bs
    if "model" in fields:
        out["model"] = _model_field(fields["model"], where)
    scene = Scene(**out)
    check_model(scene, spec, where)
    return scene


def _model_field(v, where):
    """The SheetModel of field 'model': a built-in name or a .toml file (relative to the scene file's folder)."""
    from pathlib import Path

    from asymptotics.model import FLUID_HINGED
    from asymptotics.model_text import resolve

    if not isinstance(v, str) or not v:
        raise ValueError(f"{where}: field 'model' must be a built-in model name or a .toml file, got {v!r}")
    if v.endswith(".toml") and not Path(v).is_absolute() and Path(where).suffix in (".toml", ".json"):
        v = str(Path(where).parent / v)
    try:
        sheet = resolve(v)
    except ValueError as exc:
        raise ValueError(f"{where}: field 'model': {exc}") from None
    return None if sheet == FLUID_HINGED else sheet


def check_model(scene: Scene, spec: FigureSpec, where: str = "scene") -> None:
    """``ValueError`` if the scene's model is not the paper's and its figure kind draws the paper's sheet only."""
    if scene.model is not None and not spec.models:
        takes = sorted(k for k, f in _figures().items() if f.models)
        raise ValueError(f"{where}: field 'model' for {spec.key} must be fluid-hinged (the figure draws the paper's "
                         f"sheet: its exact and envelope solutions), got {scene.model.name!r}; the figure kinds "
                         f"that take any model: {takes}")


def with_model(scene: Scene, sheet, where: str = "--model") -> Scene:
    """The scene on another sheet model (``python -m verify scene --model``), checked against its figure kind.

    On a model other than the scene's own the output is named NAME-MODEL (so that it does not overwrite the
    scene's own figure).
    """
    import dataclasses

    from asymptotics.model import FLUID_HINGED

    model = None if sheet == FLUID_HINGED else sheet
    name = scene.name if model == scene.model else f"{scene.name}-{sheet.name}"
    if not _NAME.match(name):
        raise ValueError(f"{where}: the output name {name!r} (scene name and model name) must be {NAME_RULE}")
    out = dataclasses.replace(scene, model=model, name=name)
    check_model(out, _figures()[scene.figure], where)
    return out


# --------------------------------------------------------------------------- the format, written out
_EXAMPLE = """\
# my_scene.toml
figure = "fig04"
quantities = ["P"]
x_range = [0.0, 0.25]
L_over_lambda = 7.5
tolerance = 1e-3
numerics = false
title = 'L/$\\lambda$ = 7.5, no numerics'
allow_missing = false"""


def _figure_rows():
    for key, spec in sorted(_figures().items()):
        if spec.lengths == "none":
            dom = spec.x_domain(())[2]
            lengths = "none (drawn against L/lambda)"
        else:
            dom = spec.x_domain((1.5,))[2]
            lengths = ("exactly 1" if spec.max_lengths == 1 else f"1 to {spec.max_lengths}") + (
                ", each N/2 with N odd >= 3 ('odd')" if spec.lengths == "odd" else "")
        if spec.models:
            lengths += "; any model"
        qs = [(q, QUANTITY_DOC.get((key, q), "")) for q in spec.quantities]
        yield key, spec, dom, lengths, qs


def scene_format(fmt: str = "text") -> str:
    """The scene file format and every figure kind with its quantities, from :data:`FIELDS` and the registry.

    ``fmt="text"`` for ``python -m verify scene --help``, ``"markdown"`` for
    the README's section (``python -m verify scene --schema README.md``
    rewrites it; a test checks that it is current).
    """
    if fmt not in ("text", "markdown"):
        raise ValueError(f"fmt must be 'text' or 'markdown', got {fmt!r}")
    md = fmt == "markdown"

    def cell(t):  # a Markdown table cell: no column breaks, no math
        return str(t).replace("|", "\\|").replace("$", "\\$")

    out = []
    intro = ("A scene file is TOML (.toml) or JSON (.json) holding one table of fields at its top level; it is "
             "parsed as data and validated (never run). Lengths are in units of lambda/(2 pi) (lambda = 2 pi), "
             "P in units of (B rho g)^(1/2).")
    if md:
        out += [intro, "", "| field | type | default | valid values | meaning |", "| --- | --- | --- | --- | --- |"]
        for f in FIELDS:
            out.append(f"| `{f.key}` | {cell(f.type)} | {cell(f.default)} | {cell(f.valid)} | {cell(f.doc)} |")
        out += ["", "Figure kinds (the value of `figure`):", "",
                "| figure | x variable and domain | quantities | lengths | snapshots | tolerance floor |",
                "| --- | --- | --- | --- | --- | --- |"]
        for key, spec, dom, lengths, qs in _figure_rows():
            qtxt = "; ".join(f"`{q}`: {cell(d)}" for q, d in qs)
            out.append(f"| `{key}` ({cell(spec.caption)}) | {cell(spec.x)}: {cell(dom)} | {qtxt} | {cell(lengths)} | "
                       f"{'yes' if spec.snapshots else 'no'} | {spec.tolerance_floor:g} ({cell(spec.floor_reason)}) |")
        out += ["", "Example:", "", "```toml", _EXAMPLE, "```"]
        return "\n".join(out) + "\n"
    import textwrap

    def wrap(t, ind):
        return textwrap.fill(t, 100, initial_indent=ind, subsequent_indent=ind)

    out += [wrap(intro, ""), "", "fields:"]
    for f in FIELDS:
        out.append(f"  {f.key} ({f.type}; " + ("required)" if f.required else f"default: {f.default})"))
        out.append(wrap(f"{f.doc}. Valid: {f.valid}.", "      "))
    out += ["", "figure kinds (the value of 'figure'):"]
    for key, spec, dom, lengths, qs in _figure_rows():
        out.append(textwrap.fill(f"{key}: {spec.caption}", 100, initial_indent="  ", subsequent_indent="    "))
        out.append(wrap(f"x = {spec.x}: {dom}; lengths: {lengths}; snapshots: {'yes' if spec.snapshots else 'no'}; "
                        f"tolerance >= {spec.tolerance_floor:g} ({spec.floor_reason})", "      "))
        for q, d in qs:
            out.append(textwrap.fill(f"{q}: {d}", 100, initial_indent="      - ", subsequent_indent="        "))
    out += ["", "example:", textwrap.indent(_EXAMPLE, "  ")]
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- registry
def _builtin_fields(name, **fields):
    """Register a built-in scene (validated when it is first asked for)."""
    _BUILTIN[name] = dict(fields, name=name)


def names() -> list:
    """The names of the built-in scenes."""
    _figures()
    return list(_BUILTIN)


def get(name: str) -> Scene:
    """The built-in scene ``name`` (``ValueError`` listing the names if unknown)."""
    _figures()
    if name not in _BUILTIN:
        raise ValueError(f"scene NAME must be one of {list(_BUILTIN)} (or use --file), got {name!r}")
    return validate(_BUILTIN[name], where=f"built-in scene {name}")


def __getattr__(name):
    # PEP 562: FIGURES on first use.  .builtin imports this package (its decorators and
    # dataclasses), so it cannot be imported while this module runs; by the time anyone reads FIGURES the
    # package is complete and importing .builtin is no cycle (~0.1 s: its numerics import lazily).
    if name == "FIGURES":
        return _figures()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def run(scene: Scene, *, quick: bool = False, progress: bool = False) -> Result:
    """Compute a scene: a :class:`Result` with its curves, their models and errors, and the measured time.

    ``quick`` lowers the resolution (fewer points, lengths and collocation
    nodes) for tests; the models and their error estimates are still reported.
    The linear algebra runs on one BLAS thread (see :mod:`._threads`).

    Raises
    ------
    CurveError
        A curve could not be computed (its ``missing`` names each and why)
        and the scene does not set ``allow_missing``; or the figure cannot
        be drawn without it.
    ValueError
        The scene asks for something its models cannot give (e.g. a
        tolerance below the cheap model's error with ``numerics = false``).
    """
    import time

    from .._blas import single_blas_thread
    from ._compute import collecting

    spec = _figures()[scene.figure]
    with single_blas_thread(), collecting() as missing:
        t0 = time.perf_counter()
        try:
            res = spec.builder(scene, quick=quick, progress=progress)
        except (ValueError, CurveError):
            raise
        except Exception as exc:
            if missing.items:  # the builder tripped over a curve it did not get
                raise CurveError(missing.items + [(f"figure {scene.figure}", "cannot be drawn without them "
                                                   f"({type(exc).__name__}: {exc})")]) from exc
            if isinstance(exc, RuntimeError):  # a numerical stage gave up outside the curves' bookkeeping
                raise CurveError([(f"scene {scene.name}", str(exc))]) from exc
            raise
        res.elapsed = time.perf_counter() - t0
        lost = missing.items
    if lost and not scene.allow_missing:
        raise CurveError(lost)
    for what, why in lost:
        res.notes.append(f"MISSING (allow_missing = true): {what}: {why}")
    if scene.xlabel:
        drawn = [p for p in res.panels if any(c.panel == p.key and c.x_name == spec.x for c in res.curves)]
        for p in drawn:
            p.xlabel = scene.xlabel
        if not drawn:
            res.notes.append(f"xlabel {scene.xlabel!r} not used: no panel of this scene is drawn against {spec.x}")
    return res


def _figures() -> dict:
    """The registry of figure kinds, after .builtin has filled it."""
    from . import builtin, primary  # noqa: F401  (register the figures and the built-in scenes)

    return _FIGURES
