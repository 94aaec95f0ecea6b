"""Every check must depend on the statement it judges: a misprint flips its verdict (issue #5).

Each registered claim carries its transcription of the paper as data
(``Claim.paper``) and a declared :class:`~verify.claims.base.Mutation` (a
coefficient, a number, a sign, an inequality's direction, a negated
statement).  What "flips" means:

* a claim that ``holds`` (or ``holds-at-leading-order``): the check fed the
  mutated transcription must give a verdict outside those two;
* an erratum (``holds-with-correction`` or ``wrong``): the claim also carries
  the corrected statement (``Claim.corrected``); the check fed it must give
  ``holds`` (or ``holds-at-leading-order``), and fed the mutated corrected
  statement must not.  So the check tells the printed statement from the
  corrected one, and the corrected one from a misprint of it; mutating the
  printed statement would prove nothing, as a mutation can undo a misprint.

Pending claims have no check; a ``not-checkable`` verdict is skipped with its
reason.  A claim with no transcription-reading check or no mutation fails:
new claims must declare both (see the docstring of ``verify/claims/base.py``).
One Context is shared by the whole session, so every derivation and reference
solution is computed once.
"""

from __future__ import annotations

import pytest
import sympy as sp

from verify.claims import REGISTRY
from verify.claims.base import (
    HOLDS_VERDICTS,
    Claim,
    Outcome,
    agrees_with_printed,
    claim,
    flip_sign,
    negate,
    perturb,
    printed,
    relation_holds,
    replace,
    scale,
)
from verify.claims.context import Context

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

CHECKED = [cid for cid, c in REGISTRY.items() if c.check is not None]


@pytest.fixture(scope="session")
def ctx():
    return Context()


def _describe(c, which, out):
    return f"{c.id} ({which}): {out.verdict}; derived {out.derived!r}; evidence {str(out.evidence)[:600]}"


@pytest.mark.slow
@pytest.mark.parametrize("cid", CHECKED)
def test_mutation_flips_the_verdict(cid, ctx):
    c = REGISTRY[cid]
    if not c.reads_paper or c.mutation is None:
        pytest.fail(f"{cid} ({c.section}): declare paper=, a check(ctx, paper) and mutation= "
                    "(see the docstring of verify/claims/base.py)")
    out = c.run(ctx)
    if out.verdict == "not-checkable":
        pytest.skip(f"{cid} is not checkable: {out.evidence}")
    if out.verdict in HOLDS_VERDICTS:
        mutated = c.run(ctx, c.mutated())
        assert mutated.verdict not in HOLDS_VERDICTS, \
            f"insensitive check: mutation '{c.mutation.description}' still gives " + _describe(c, "mutated", mutated)
        return
    assert c.corrected is not None, f"{cid} is an erratum ({out.verdict}): declare corrected= (the corrected statement)"
    fixed = c.run(ctx, c.transcription("corrected"))
    assert fixed.verdict in HOLDS_VERDICTS, "the corrected statement is not judged to hold: " + _describe(c, "corrected", fixed)
    mutated = c.run(ctx, c.mutated("corrected"))
    assert mutated.verdict not in HOLDS_VERDICTS, \
        f"insensitive check: mutation '{c.mutation.description}' of the corrected statement still gives " \
        + _describe(c, "mutated corrected", mutated)


# --------------------------------------------------------------------------- the mechanism
_x, _y = sp.symbols("x y")


def test_perturb_changes_only_the_first_coefficient():
    e = 3 * _x**2 + sp.Rational(1, 2) * _y
    got = perturb()(e)
    assert sp.expand(got - e) != 0
    # one coefficient times 11/10, the other untouched (which one is SymPy's canonical order)
    diffs = sp.Poly(sp.expand(got - e), _x, _y).coeffs()
    assert diffs in ([sp.Rational(3, 10)], [sp.Rational(1, 20)])
    # exponents are not coefficients
    assert sp.degree(got, _x) == 2
    # no printed coefficient: the implicit 1 of the first term
    assert sp.simplify(perturb()(sp.cos(_x)) / sp.cos(_x)) == sp.Rational(11, 10)
    with pytest.raises(ValueError, match="coefficient number 3"):
        perturb(index=3)(sp.cos(_x))


def test_paths_into_structured_transcriptions():
    t = {"a": (1 * _x, 2 * _y), "b": sp.Integer(5)}
    got = perturb(at=("a", 1))(t)
    assert got["a"][0] == _x and got["b"] == 5 and sp.expand(got["a"][1] - sp.Rational(11, 5) * _y) == 0
    assert t["a"][1] == 2 * _y  # the original is not altered
    assert flip_sign(at="b")(t)["b"] == -5
    assert replace(7, at="b")(t)["b"] == 7
    with pytest.raises(ValueError, match="key 'c'"):
        scale(at="c")(t)
    with pytest.raises(ValueError, match="index 2"):
        scale(at=("a", 2))(t)


def test_negate_flips_relations_and_bools():
    assert negate()(("energy of mode n", ">", "mode 1")) == ("energy of mode n", "<=", "mode 1")
    assert negate(at="x")({"x": True}) == {"x": False}
    with pytest.raises(ValueError, match="relation"):
        negate()(("no", "relation", "here"))
    assert relation_holds(2, ">", 1) and not relation_holds(2, "<=", 1)
    with pytest.raises(ValueError, match="relation must be one of"):
        relation_holds(1, "~", 2)


def test_printed_numbers_keep_their_last_digit():
    p = printed("0.2857")
    assert agrees_with_printed(2 / 7, p)  # rounded
    assert agrees_with_printed(1.011917, printed("1.011"))  # truncated
    assert not agrees_with_printed(1.000347, printed("1.0035"))
    assert not agrees_with_printed(0.2866, p)
    assert agrees_with_printed(-0.0963, printed("-0.1"))
    assert scale(0.02)(printed("0.096")) == printed("0.098")
    with pytest.raises(ValueError, match="unchanged"):
        scale(0.01)(printed("0.4"))  # a mutation must change the printed digit
    with pytest.raises(ValueError, match="decimal number"):
        printed("about 0.4")


def _toy(paper, *, corrected=None, mutation=None):
    """An unregistered claim judging 'the coefficient is 2' against the value 2 it derives."""

    def check(ctx, paper):
        ok = sp.simplify(paper - 2 * _x) == 0
        return Outcome("holds" if ok else "wrong", "2 x", {}, corrected=None if ok else "2 x")

    return Claim(id="toy", section="sec_system", kind="equation", statement="y = 2 x", check=check, paper=paper,
                 mutation=mutation or perturb(), corrected=corrected, reads_paper=True)


def test_claim_runs_on_the_printed_or_an_altered_transcription():
    c = _toy(lambda: 2 * _x)
    assert c.run(None).verdict == "holds"
    assert c.run(None, c.mutated()).verdict == "wrong"
    assert c.run(None, 2 * _x).verdict == "holds"
    with pytest.raises(ValueError, match="no corrected transcription"):
        c.transcription("corrected")
    with pytest.raises(ValueError, match="which must be"):
        c.transcription("other")
    old = Claim(id="old", section="sec_system", kind="equation", statement="s", check=lambda ctx: Outcome("holds", ""))
    assert old.run(None).verdict == "holds"
    with pytest.raises(ValueError, match="does not read"):
        old.run(None, 1)
    with pytest.raises(ValueError, match="declares no mutation"):
        old.mutated()
    with pytest.raises(ValueError, match="must be a Mutation"):
        Claim(id="bad", section="s", kind="equation", statement="s", check=lambda ctx: None, mutation=lambda v: v)


def test_decorator_keeps_the_one_argument_form(monkeypatch):
    from verify.claims import base

    monkeypatch.setattr(base, "REGISTRY", {})

    @claim("new", "sec_system", "y = 2 x", paper=lambda: 2 * _x, mutation=perturb())
    def _new(ctx, paper):
        return Outcome("holds" if paper == 2 * _x else "wrong", "2 x", {}, corrected=None if paper == 2 * _x else "2 x")

    @claim("older", "sec_system", "s")
    def _older(ctx):
        return Outcome("holds", "")

    new, older = base.REGISTRY["new"], base.REGISTRY["older"]
    assert new.reads_paper and not older.reads_paper
    assert new.check(None).verdict == "holds"  # check(ctx) judges the transcription as printed
    assert new.check(None, 3 * _x).verdict == "wrong"
    assert older.check(None).verdict == "holds"
    with pytest.raises(ValueError, match="needs paper="):
        claim("x", "sec_system", "s")(lambda ctx, paper: None)


def test_module_level_builders_are_looked_up_when_called(monkeypatch):
    # a test may replace a module's paper_* builder, as tests/test_audit.py does
    from verify.claims import sec_system

    c = REGISTRY["main-equation"]
    assert sp.srepr(c.transcription()) == sp.srepr(sec_system.paper_main_equation())
    monkeypatch.setattr(sec_system, "paper_main_equation", lambda: sp.Integer(0))
    assert c.transcription() == 0


def test_every_claim_of_these_modules_declares_its_mutation():
    # the sections refactored for issue #5 (other modules may still use the one-argument form)
    mine = {"sec_system", "sec_wrinkle", "sec_exact", "sec_wrinkle_modes", "sec_fold", "sec_fold_branch",
            "sec_appendix_a", "sec_transition", "sec_appendix_b", "sec_stability", "sec_definitions",
            "sec_numerics", "sec_figures"}
    missing = [c.id for c in REGISTRY.values()
               if c.check is not None and c.check.__module__.rsplit(".", 1)[-1] in mine
               and not (c.reads_paper and c.mutation is not None)]
    assert not missing, f"claims without a transcription-reading check and a mutation: {missing}"
