"""Scenes fail early and loudly: bad text before any computation, a curve that cannot be computed by name.

Covers: a title or label that matplotlib cannot typeset is rejected at validation, naming the field, with
the computation never called (the compute function is replaced by one that fails the test); a curve whose
computation fails gives exit status 1 and names the curve, unless ``allow_missing = true`` (exit 0, a
note printed, under the figure and in the CSV); Newton at a singular point whose residual reaches the
round-off floor is converged (its state checked against the exact periodic load, Eq. p-period-final,
computed by mpmath from K and E, not by the solver); ``--help`` and the README carry the format generated
from the schema; the registry is filled on a fresh import; progress bars close at their real count.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
import time
from pathlib import Path

import mpmath
import numpy as np
import pytest

import verify.scenes as S
from tests.tolerances import report_bad, tol
from verify.__main__ import main as verify_main
from verify.scenes import _compute as C
from verify.scenes.render import read_csv

ROOT = Path(__file__).resolve().parents[1]

_BASE = ('figure = "fig04"\nquantities = ["P"]\nx_range = [0.0, 0.3]\nL_over_lambda = 7.5\n'
         'tolerance = 1e-2\nnumerics = true\n')


def _no_compute(monkeypatch):
    """Make every route into the computation fail the test if taken."""

    def boom(*a, **k):
        raise AssertionError("the computation was called")

    monkeypatch.setattr(S, "run", boom)
    monkeypatch.setattr(C, "full_problem", boom)


@pytest.mark.parametrize(("field", "text", "why"), [
    ("title", r"$\frac{a$", r"Expected \frac{num}{den}"),
    ("title", r"sheet $\notasymbol$", r"Unknown symbol"),
    ("xlabel", r"$\Delta/\lambda", None),  # one dollar: drawn as plain text, valid
    ("xlabel", r"$\Delta/\lambda^{$", "cannot be typeset"),
])
def test_bad_mathtext_fails_before_computing(field, text, why, tmp_path, capsys, monkeypatch):
    f = tmp_path / "s.toml"
    f.write_text(_BASE + f"{field} = '{text}'\n")
    if why is None:  # valid: validation passes (and nothing is computed by validation itself)
        _no_compute(monkeypatch)
        from verify.scenes.user import load

        assert getattr(load(f), field) == text
        return
    _no_compute(monkeypatch)
    t0 = time.perf_counter()
    rc = verify_main(["scene", "--file", str(f), "--out", str(tmp_path / "out"), "--quiet"])
    elapsed = time.perf_counter() - t0
    err = capsys.readouterr().err
    assert rc == 2, err
    assert f"field '{field}' cannot be typeset by matplotlib" in err and str(f) in err, err
    assert why in err, err
    assert not (tmp_path / "out").exists()
    print(f"time to fail ({field} = {text!r}): {elapsed:.3f} s")  # measured, not asserted (-s shows it)


def test_typeset_check_accepts_what_matplotlib_draws():
    good = {"figure": "fig10", "quantities": ["delta_P"], "x_range": [2, 10], "tolerance": 1e-6}
    for text in (r"$\delta_P$ against $L/\lambda$", r"costs \$5", "plain", r"a $ alone"):
        assert S.validate(dict(good, title=text, xlabel=text)).title == text
    with pytest.raises(ValueError, match="field 'xlabel' cannot be typeset"):
        S.validate(dict(good, xlabel=r"$x^$"))
    with pytest.raises(ValueError, match="field 'title' must be a string"):
        S.validate(dict(good, title=3))


# --------------------------------------------------------------------------- curves that cannot be computed
_FAIL = ('figure = "fig06"\nquantities = ["P"]\nx_range = [0.0, 0.1]\nL_over_lambda = 3.5\n'
         # 1e-4 is below the leading-order fold branch's onset error at L/lambda = 3.5 (~1e-2): the full problem
         'tolerance = 1e-4\npoints = 20\n')


@pytest.fixture
def broken_switching(monkeypatch):
    """Branch switching fails as Newton would; the continuation cache is emptied before and after."""
    from verify.bvp import continuation as CN

    def fail(*a, **k):
        raise RuntimeError("Newton did not converge at Delta = 1.0 (injected by the test)")

    C._full_problem.cache_clear()
    monkeypatch.setattr(CN, "switch_branch", fail)
    yield
    C._full_problem.cache_clear()


def test_failed_curve_fails_the_command(tmp_path, capsys, broken_switching):
    f = tmp_path / "fold.toml"
    f.write_text(_FAIL)
    out = tmp_path / "out"
    rc = verify_main(["scene", "--file", str(f), "--out", str(out), "--quiet", "--quick"])
    err = capsys.readouterr().err
    assert rc == 1, err
    assert "could not be computed" in err and "allow_missing = true" in err, err
    assert "the symmetric fold branch of the full problem at L/lambda = 3.5" in err, err
    assert "the lopsided branch of the full problem at L/lambda = 3.5" in err, err
    assert "injected by the test" in err, err
    assert not (out / "fold.png").exists() and not (out / "fold.csv").exists()


def test_allow_missing_draws_with_a_note(tmp_path, capsys, broken_switching):
    f = tmp_path / "fold.toml"
    f.write_text(_FAIL + "allow_missing = true\n")
    out = tmp_path / "out"
    rc = verify_main(["scene", "--file", str(f), "--out", str(out), "--quiet", "--quick"])
    printed = capsys.readouterr().out
    assert rc == 0
    want = "MISSING (allow_missing = true): the symmetric fold branch of the full problem at L/lambda = 3.5"
    assert f"note: {want}" in printed, printed
    parsed = read_csv(out / "fold.csv")
    assert any(n.startswith(want) and "injected by the test" in n for n in parsed["notes"]), parsed["notes"]
    assert "P_fold_3.5" not in parsed["curves"] and "P_periodic_3.5" in parsed["curves"]
    assert (out / "fold.png").stat().st_size > 20_000


def test_builder_tripping_over_a_missing_curve_names_it(monkeypatch):
    # a figure that cannot be drawn without the curve: the missing curve is the reported cause, not a traceback
    def builder(scene, quick=False, progress=False):
        from verify.scenes._compute import _MISSING

        _MISSING.get().add("the symmetric fold branch at L/lambda = 7.5", "Newton did not converge (test)")
        return None.fold  # what a builder does with a branch it did not get

    spec = S.FIGURES["fig04"]
    monkeypatch.setitem(S._FIGURES, "fig04", type(spec)(**{**spec.__dict__, "builder": builder}))
    scene = S.validate({"figure": "fig04", "quantities": ["P"], "x_range": [0, 0.3], "L_over_lambda": 7.5,
                        "tolerance": 1e-2, "allow_missing": True})
    with pytest.raises(S.CurveError, match=r"symmetric fold branch at L/lambda = 7.5: Newton did not converge"
                                           r".*cannot be drawn without them \(AttributeError"):
        S.run(scene)


# --------------------------------------------------------------------------- Newton at the residual floor
def _P_periodic_mp(delta):
    """P(Delta/L) on the periodic branch: findroot on 2(1 - E/K)(m) = delta, then Eq. (p-period-final)."""
    t = mpmath.mpf(float(delta))
    m = mpmath.findroot(lambda x: 2 * (1 - mpmath.ellipe(x) / mpmath.ellipk(x)) - t, t)
    K = mpmath.ellipk(m)
    return 4 * K**2 / mpmath.pi**2 + mpmath.pi**2 * (1 - 2 * m) / (4 * K**2)


def test_newton_converged_at_the_floor_is_not_a_failure():
    """At the even singular point of L/lambda = 3.5 the update test cannot pass (the Jacobian is singular to
    round-off); before, Newton raised 'did not converge' with residuals ~2e-11, below its grid's floor."""
    from verify.bvp import collocation as CO
    from verify.bvp.figures import periodic_singular_points

    L = 7 * math.pi
    even = next(p for p in periodic_singular_points(L) if not p["breaks_symmetry"])
    g = CO.grid_for(L, 32)
    sol = CO.newton(g, CO.periodic_guess(g, even["Delta"]), even["Delta"])
    pr = CO.Problem(g)
    res = float(np.max(np.abs(pr.residual(pr.restrict(sol.x), even["Delta"]))))
    assert res <= 5 * g.floor, (res, g.floor)
    with mpmath.workdps(30):
        want = float(_P_periodic_mp(even["Delta"] / L))
    rt, at = tol("P", "newton-at-singular-point", "collocation")
    assert abs(sol.P - want) <= rt * abs(want) + at, report_bad({"Delta": even["Delta"]}, sol.P, want, rt, at)


def test_newton_still_fails_far_from_a_solution():
    from verify.bvp import collocation as CO

    g = CO.grid_for(7 * math.pi, 16)
    x0 = CO.periodic_guess(g, 0.5)
    # a start far from any solution: two steps reach neither the update test nor the residual floor
    x0 = x0 + np.random.default_rng(1).standard_normal(x0.size)
    with pytest.raises(RuntimeError, match="Newton did not converge.*residual floor"):
        CO.newton(g, x0, 0.5, maxiter=2)


@pytest.mark.slow
def test_fold_branch_no_longer_dropped():
    """The reported case: at L/lambda = 5.5 up to Delta/lambda = 1 the symmetric fold was dropped with
    'Newton did not converge (residuals [6.8e-11, 1.6e-11, 1.4e-12])' (the grid's floor 8.3e-11)."""
    C._full_problem.cache_clear()
    from verify._blas import single_blas_thread

    with single_blas_thread():
        fp = C.full_problem(5.5, 1.0, 36, 0.1)
    C._full_problem.cache_clear()
    assert fp.fold is not None and not fp.missing, fp.failures
    assert not any("did not converge" in f for f in fp.failures), fp.failures


# --------------------------------------------------------------------------- the format, the registry
def test_help_carries_the_format(capsys):
    assert verify_main(["scene", "--help"]) == 0  # main returns argparse's exit code
    out = capsys.readouterr().out
    assert S.scene_format("text").strip() in out
    for f in S.FIELDS:
        assert f"  {f.key} (" in out, f.key
    for key, spec in S.FIGURES.items():
        assert f"  {key}: " in out
        for q in spec.quantities:
            assert f"- {q}: " in out, (key, q)
    assert "allow_missing (boolean; default: false)" in out


def test_every_quantity_is_described():
    for key, spec in S.FIGURES.items():
        for q in spec.quantities:
            assert S.QUANTITY_DOC.get((key, q)), f"no description of quantity {q!r} of {key} in QUANTITY_DOC"
    stale = set(S.QUANTITY_DOC) - {(k, q) for k, s in S.FIGURES.items() for q in s.quantities}
    assert not stale, stale


def test_schema_defaults_are_the_scenes():
    s = S.validate({"figure": "fig10", "quantities": ["delta_P"], "x_range": [2, 10], "tolerance": 1e-6})
    for f in S.FIELDS:
        if not f.required and f.default_text is None:
            v = getattr(s, f.key)
            shown = ("true" if v else "false") if isinstance(v, bool) else (f"{v:g}" if isinstance(v, float) else
                                                                             ("none" if v in ("", ()) else str(v)))
            assert f.default == shown, (f.key, f.default, v)


def test_readme_section_is_generated(tmp_path):
    from verify.scenes.cli import README_BEGIN, README_END, write_readme

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split(README_BEGIN)[1].split(README_END)[0]
    assert section == "\n" + S.scene_format("markdown"), "README out of date: python -m verify scene --schema README.md"
    copy = tmp_path / "README.md"
    copy.write_text(text.replace(section, "\nstale\n"), encoding="utf-8")
    assert write_readme(copy) and copy.read_text(encoding="utf-8") == text
    assert not write_readme(copy)


def test_registry_on_a_fresh_import():
    code = ("import json, sys, verify.scenes as s; figs = sorted(s.FIGURES); "
            "print(json.dumps([figs, 'sympy' in sys.modules, 'scipy' in sys.modules]))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    figs, sympy_loaded, scipy_loaded = json.loads(r.stdout)
    assert figs == [f"fig{j:02d}" for j in range(2, 11)] + ["primary"], r.stdout
    # cheap: the registry needs neither SymPy nor SciPy (the numerics import them when they run)
    assert not sympy_loaded and not scipy_loaded, r.stdout


# --------------------------------------------------------------------------- progress bars
def test_progress_bar_closes_at_its_count(monkeypatch):
    import tqdm.auto

    from verify.bvp import collocation as CO
    from verify.bvp import continuation as CN

    bars = []

    class Bar:
        def __init__(self, total, desc, **kw):
            self.total, self.desc, self.n, self.post, self.closed = total, desc, 0, [], None
            bars.append(self)

        def update(self, k=1):
            self.n += k

        def set_postfix_str(self, s, refresh=True):
            self.post.append(s)

        def close(self):
            self.closed = (self.n, self.total)

    monkeypatch.setattr(tqdm.auto, "tqdm", Bar)
    L = 3 * math.pi
    start = CO.solve(L, 0.05, N=48)
    pts, _ = CN.continue_branch(start, 0.3, ds_max=0.05, max_steps=400, progress=True)
    (bar,) = bars
    assert bar.closed == (len(pts) - 1, len(pts) - 1) and bar.closed[0] < 400, bar.closed
    assert all(p.startswith("Delta/lambda=") for p in bar.post), bar.post
    last = float(bar.post[-1].split("=")[1].split(",")[0])
    assert abs(last - pts[-1].Delta / (2 * math.pi)) <= 1e-4 * last  # printed to 5 digits, in units of lambda
