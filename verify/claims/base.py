"""The claims registry: one entry per equation and statement of the paper.

Each :class:`Claim` carries the paper's own statement, transcribed so that the
toolkit needs no copy of the paper at run time, and a ``check`` that decides a
verdict from the toolkit's own derivations and numbers.  A check never reads
the transcription to produce its "derived" value: it derives, then compares.

Verdicts
--------
``holds``                  the derivation and the numbers agree with the paper.
``holds-at-leading-order`` agrees only to the order the paper claims.
``holds-with-correction``  right up to a typo, sign or prefactor; the corrected
                           statement is given.
``wrong``                  the derivation contradicts the statement.
``not-checkable``          cannot be decided (with why).
``pending``                checkable, but its check belongs to work not yet
                           built (the evidence names the issue); never counted
                           as an erratum.

Ids: an equation's id is its LaTeX ``\\label`` (``main-equation``); other
statements use ``text:...``, ``footnote:...``, ``caption:...`` keys; figure
labels (``fig02``) stand for their captions.

The transcription as data, and its mutation
-------------------------------------------
A claim's transcription is what the paper states, as data the check reads:

* a SymPy expression builder (a function of no arguments; module-level
  builders are looked up by name when called, so that a test may replace
  them), for equations;
* a number or a tuple of numbers (``0.2825``, ``(39.5, 48)``), for printed
  values; :func:`printed` keeps the last printed digit (a ``Decimal``) and
  :func:`agrees_with_printed` compares a derived value at that rounding;
* a small structured qualitative assertion, a tuple ``(subject, relation,
  object)`` such as ``("energy", "mode 1", "<", "higher modes")`` whose
  relation is one of :data:`RELATIONS`, or a ``bool`` for a bare yes/no
  statement;
* a dict or tuple of the above for a claim with several parts.

A claim opts in by giving ``paper=`` and a check of two arguments,
``check(ctx, paper)``: the registered ``Claim.check`` then takes
``(ctx, paper=<the transcription as printed>)``, so that ``claim.check(ctx)``
judges the paper as before and ``claim.check(ctx, altered)`` (or
``claim.run(ctx, altered)``) an altered statement.  A check of one argument,
``check(ctx)``, is the older form and is still accepted (its transcription,
if any, is only documentation).

Every claim that opts in also declares a ``mutation=``: a :class:`Mutation`
that alters the transcription the way a misprint would (a coefficient, a
number, a sign, the direction of an inequality, a negated statement), so that
a test can show that the check's verdict depends on its input.  The helpers
:func:`perturb` (first numeric coefficient of a SymPy expression),
:func:`scale` (a number, by a relative amount matched to the printed
precision), :func:`negate` (a qualitative assertion or a bool),
:func:`flip_sign` and :func:`replace` (an explicit alternative) build them;
each takes an optional ``at=`` path (dict keys and tuple indices) into a
structured transcription.  A claim whose verdict is an erratum
(``holds-with-correction`` or ``wrong``) also declares ``corrected=``: the
transcription of the corrected statement, which its check must judge
``holds`` (or ``holds-at-leading-order``); its mutation is then applied to
the corrected transcription.  Example::

    @claim("main-equation", SEC, "phi'''' + (3/2) phi'^2 phi'' + ...",
           paper=paper_main_equation, mutation=perturb())
    def _main(ctx, paper):
        return _equation_outcome(ctx.model.main_equation, paper)

``tests/test_audit_mutations.py`` runs every claim on its mutated (for
errata: corrected, then mutated corrected) transcription and fails for a
claim that declares no mutation.  It runs each check two or three times on
one :class:`~verify.claims.context.Context`: keep what does not depend on the
transcription (derivations, reference solutions) in ``ctx.memo`` or a cache,
and compare exactly before computing numbers that a failed comparison makes
moot.
"""

from __future__ import annotations

import copy
import functools
import inspect
import sys
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from typing import Any, Callable

VERDICTS = (
    "holds",
    "holds-at-leading-order",
    "holds-with-correction",
    "wrong",
    "not-checkable",
    "pending",
)
#: Verdicts that make a claim an erratum of the paper.
ERRATA_VERDICTS = ("holds-with-correction", "wrong", "not-checkable")
#: Verdicts under which the paper's statement stands.
HOLDS_VERDICTS = ("holds", "holds-at-leading-order")

KINDS = ("equation", "equation-commented", "text", "footnote", "caption", "definition")

#: Relations of a qualitative assertion and their negations.
RELATIONS = {
    "<": ">=", ">=": "<", ">": "<=", "<=": ">", "==": "!=", "!=": "==",
    "is": "is not", "is not": "is",
}

_UNSET = object()


@dataclass
class Outcome:
    """What a check found."""

    verdict: str
    derived: str
    evidence: dict = field(default_factory=dict)
    corrected: str | None = None

    def __post_init__(self):
        if self.verdict not in VERDICTS:
            raise ValueError(f"verdict must be one of {VERDICTS}, got {self.verdict!r}")
        if self.verdict in ("holds-with-correction", "wrong") and not self.corrected:
            raise ValueError(f"verdict {self.verdict!r} needs the corrected statement")


# --------------------------------------------------------------------------- mutations
@dataclass(frozen=True)
class Mutation:
    """An alteration of a transcription: ``mutation(value) -> altered value``."""

    apply: Callable[[Any], Any]
    description: str

    def __call__(self, value):
        out = self.apply(value)
        if _same(out, value):
            raise ValueError(f"mutation {self.description!r} left the transcription unchanged")
        return out


def _same(a, b):
    try:
        import sympy as sp

        if isinstance(a, sp.Basic) or isinstance(b, sp.Basic):
            return sp.sympify(a) == sp.sympify(b)
    except (ImportError, TypeError, ValueError):  # pragma: no cover
        pass
    try:
        return bool(a == b) and type(a) is type(b)
    except Exception:  # noqa: BLE001  (e.g. arrays: never "the same")
        return False


def _at(value, path, fn):
    """A copy of ``value`` with ``fn`` applied at ``path`` (dict keys / sequence indices)."""
    if not path:
        return fn(value)
    head, rest = path[0], path[1:]
    if isinstance(value, dict):
        if head not in value:
            raise ValueError(f"mutation path: key {head!r} not in the transcription (keys {list(value)})")
        out = dict(value)
        out[head] = _at(value[head], rest, fn)
        return out
    if isinstance(value, (tuple, list)):
        if not -len(value) <= head < len(value):
            raise ValueError(f"mutation path: index {head!r} out of range for length {len(value)}")
        out = list(value)
        out[head] = _at(value[head], rest, fn)
        return type(value)(out) if isinstance(value, list) else tuple(out)
    raise ValueError(f"mutation path: cannot index {type(value).__name__} with {head!r}")


def _path(at):
    if at is None:
        return ()
    return tuple(at) if isinstance(at, (tuple, list)) else (at,)


def _perturb_expr(expr, index, rel):
    import sympy as sp

    expr = sp.sympify(expr)
    count = [0]

    def walk_args(e, coefficients):
        """Rebuild ``e`` with its first changed argument (its own nonzero numbers count when ``coefficients``)."""
        new_args, changed = [], False
        for a in e.args:
            if not changed and coefficients and isinstance(a, sp.Number) and a != 0:
                count[0] += 1
                if count[0] - 1 == index:
                    new_args.append(a * (1 + rel))
                    changed = True
                    continue
            if not changed:
                na, changed = walk(a)
                new_args.append(na)
            else:
                new_args.append(a)
        return (e.func(*new_args), True) if changed else (e, False)

    def walk(e):
        if isinstance(e, (sp.Add, sp.Mul)):
            return walk_args(e, coefficients=True)
        if isinstance(e, sp.Pow):  # the base may hold coefficients; the exponent is left alone
            nb, changed = walk(e.base)
            return (sp.Pow(nb, e.exp), True) if changed else (e, False)
        if e.args and not isinstance(e, (sp.Number, sp.Symbol)) and not isinstance(e, sp.Derivative):
            return walk_args(e, coefficients=False)
        return e, False

    out, changed = walk(expr)
    if not changed:
        if index != 0:
            raise ValueError(f"perturb: no numeric coefficient number {index} in {expr}; declare an explicit mutation")
        # no printed coefficient: perturb the implicit 1 of the first term
        terms = sp.Add.make_args(expr)
        out = sp.Add(terms[0] * (1 + rel), *terms[1:])
    return out


def perturb(index: int = 0, rel=None, at=None) -> Mutation:
    """Multiply the ``index``-th numeric coefficient of a SymPy expression by ``1 + rel``.

    Coefficients are the nonzero numbers that are arguments of a sum or a
    product, in SymPy's canonical order (exponents are left alone); an
    expression with none (``cos(phi)``) has its first term's implicit 1
    perturbed.  ``rel`` defaults to 1/10, a change no rounding of a printed
    formula explains.
    """
    import sympy as sp

    r = sp.Rational(1, 10) if rel is None else sp.nsimplify(rel)
    return Mutation(lambda v: _at(v, _path(at), lambda e: _perturb_expr(e, index, r)),
                    f"coefficient {index} of {'/'.join(map(str, _path(at))) or 'the expression'} times {1 + r}")


def scale(rel: float = 1e-2, at=None) -> Mutation:
    """Multiply a number (or every number of a tuple) by ``1 + rel``.

    Choose ``rel`` above the printed precision: a value printed with three
    figures (0.2825 has four) tolerates ~1e-3, so the default 1e-2 is outside it.
    A :func:`printed` number is rounded back to its printed digit, so ``rel``
    must be large enough to change that digit (else the mutation raises).
    """

    def one(x):
        if isinstance(x, Decimal):  # a printed number stays printed to the same digit
            return (x * Decimal(str(1 + rel))).quantize(Decimal(1).scaleb(x.as_tuple().exponent))
        return x * (1 + rel)

    def f(v):
        if isinstance(v, (tuple, list)):
            return type(v)(one(x) for x in v)
        return one(v)

    return Mutation(lambda v: _at(v, _path(at), f), f"{'/'.join(map(str, _path(at))) or 'value'} times {1 + rel}")


def negate(at=None) -> Mutation:
    """Negate a qualitative assertion: a bool, or the relation of ``(subject, ..., relation, object)``."""

    def f(v):
        if isinstance(v, bool):
            return not v
        if isinstance(v, tuple):
            idx = [i for i, x in enumerate(v) if isinstance(x, str) and x in RELATIONS]
            if not idx:
                raise ValueError(f"negate: no relation among {v}; relations are {list(RELATIONS)}")
            i = idx[-1]
            return v[:i] + (RELATIONS[v[i]],) + v[i + 1:]
        raise ValueError(f"negate: needs a bool or an assertion tuple, got {v!r}")

    return Mutation(lambda v: _at(v, _path(at), f), f"negated {'/'.join(map(str, _path(at))) or 'statement'}")


def flip_sign(at=None) -> Mutation:
    """Replace an expression or number x by -x."""
    return Mutation(lambda v: _at(v, _path(at), lambda e: -e), f"sign of {'/'.join(map(str, _path(at))) or 'value'}")


def replace(new, at=None, why: str = "") -> Mutation:
    """Replace the transcription (or the part at ``at``) by ``new`` (a value, or a function of the old one)."""
    fn = new if callable(new) and not _is_sympy(new) else (lambda _old: copy.deepcopy(new))
    return Mutation(lambda v: _at(v, _path(at), fn), why or f"{'/'.join(map(str, _path(at))) or 'value'} replaced")


def _is_sympy(x):
    try:
        import sympy as sp
    except ImportError:  # pragma: no cover
        return False
    return isinstance(x, sp.Basic)


def printed(text: str) -> Decimal:
    """A number as the paper prints it, keeping its last printed digit (``printed("0.2857")``)."""
    try:
        return Decimal(text)
    except InvalidOperation as exc:
        raise ValueError(f"printed: text must be a decimal number such as '0.2857', got {text!r}") from exc


def agrees_with_printed(value, shown: Decimal) -> bool:
    """True when ``value`` rounded, or truncated, at the last digit of ``shown`` gives ``shown``.

    Authors both round and truncate; either reading is accepted, nothing looser:
    ``shown - ulp/2 <= value < shown + ulp`` for ``value >= 0`` (mirrored below 0).
    """
    ulp = Decimal(1).scaleb(Decimal(shown).as_tuple().exponent)
    v, p = Decimal(str(float(value))), Decimal(shown)
    if p < 0 or (p == 0 and v < 0):
        v, p = -v, -p
    return p - ulp / 2 <= v < p + ulp


def relation_holds(lhs, relation: str, rhs) -> bool:
    """Evaluate ``lhs relation rhs`` for a relation of :data:`RELATIONS`."""
    if relation not in RELATIONS:
        raise ValueError(f"relation must be one of {list(RELATIONS)}, got {relation!r}")
    return {
        "<": lambda: lhs < rhs, "<=": lambda: lhs <= rhs, ">": lambda: lhs > rhs, ">=": lambda: lhs >= rhs,
        "==": lambda: lhs == rhs, "!=": lambda: lhs != rhs, "is": lambda: lhs is rhs, "is not": lambda: lhs is not rhs,
    }[relation]()


# --------------------------------------------------------------------------- claims
def _current(fn):
    """A module-level builder as its module holds it now (so that a test may replace it)."""
    mod = sys.modules.get(getattr(fn, "__module__", None) or "")
    name = getattr(fn, "__qualname__", "")
    if mod is not None and name.isidentifier():
        cur = getattr(mod, name, None)
        if callable(cur):
            return cur
    return fn


def _build(spec):
    if callable(spec) and not _is_sympy(spec):
        return _current(spec)()
    return copy.deepcopy(spec)


def _reads_paper(fn) -> bool:
    try:
        params = [p for p in inspect.signature(fn).parameters.values()
                  if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    except (TypeError, ValueError):  # pragma: no cover (builtins)
        return False
    return len(params) >= 2


@dataclass(frozen=True)
class Claim:
    """One statement of the paper and the check that judges it."""

    id: str
    section: str
    kind: str
    statement: str
    check: Callable | None = None
    #: The paper's statement as data: a builder of no arguments, or the value itself.
    paper: Any = None
    #: Issue that will provide the check, for pending claims.
    pending_issue: int | None = None
    #: How a misprint would alter the transcription (see the module docstring).
    mutation: Mutation | None = None
    #: The corrected statement as data (errata): its check must judge it holds.
    corrected: Any = None
    #: True when the check reads the transcription: ``check(ctx, paper=<as printed>)``.
    reads_paper: bool = False

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {self.kind!r}")
        if self.check is None and self.pending_issue is None:
            raise ValueError(f"claim {self.id}: give a check or the issue it is pending on")
        if self.mutation is not None and not isinstance(self.mutation, Mutation):
            raise ValueError(f"claim {self.id}: mutation must be a Mutation (see perturb, scale, negate, replace)")

    def transcription(self, which: str = "paper"):
        """The built transcription: ``which`` is ``"paper"`` (as printed) or ``"corrected"``."""
        if which not in ("paper", "corrected"):
            raise ValueError(f"which must be 'paper' or 'corrected', got {which!r}")
        spec = self.paper if which == "paper" else self.corrected
        if spec is None:
            raise ValueError(f"claim {self.id} has no {which} transcription")
        return _build(spec)

    def mutated(self, which: str = "paper"):
        """The transcription ``which`` altered by the claim's mutation."""
        if self.mutation is None:
            raise ValueError(f"claim {self.id} declares no mutation")
        return self.mutation(self.transcription(which))

    def run(self, ctx, paper=_UNSET) -> Outcome:
        """Run the check on the transcription (default: as printed) and return its Outcome."""
        if self.check is None:
            raise ValueError(f"claim {self.id} is pending on issue {self.pending_issue}: no check to run")
        if not self.reads_paper:
            if paper is not _UNSET:
                raise ValueError(f"claim {self.id}: its check does not read a transcription")
            return self.check(ctx)
        return self.check(ctx, self.transcription() if paper is _UNSET else paper)


REGISTRY: dict[str, Claim] = {}


def register(claim: Claim) -> Claim:
    if claim.id in REGISTRY:
        raise ValueError(f"duplicate claim id {claim.id!r}")
    REGISTRY[claim.id] = claim
    return claim


def claim(id: str, section: str, statement: str, *, kind: str = "equation", paper: Any = None,
          mutation: Mutation | None = None, corrected: Any = None):
    """Decorator registering ``check(ctx) -> Outcome`` or ``check(ctx, paper) -> Outcome``.

    With a two-argument check, ``paper`` is required: the check receives the
    built transcription (see the module docstring for ``mutation`` and
    ``corrected``).
    """

    def deco(fn):
        if not _reads_paper(fn):
            register(Claim(id=id, section=section, kind=kind, statement=statement, check=fn, paper=paper,
                           mutation=mutation, corrected=corrected))
            return fn
        if paper is None:
            raise ValueError(f"claim {id}: a check(ctx, paper) needs paper=")
        holder = []

        @functools.wraps(fn)
        def check(ctx, paper=_UNSET):
            # check(ctx) judges the transcription as printed, as the older one-argument checks did
            return fn(ctx, holder[0].transcription() if paper is _UNSET else paper)

        holder.append(register(Claim(id=id, section=section, kind=kind, statement=statement, check=check,
                                     paper=paper, mutation=mutation, corrected=corrected, reads_paper=True)))
        return fn

    return deco


def pending(id: str, section: str, statement: str, issue: int, *, kind: str = "equation", paper=None):
    """Register a claim whose check is to be built under ``issue``."""
    return register(Claim(id=id, section=section, kind=kind, statement=statement, paper=paper, pending_issue=issue))
