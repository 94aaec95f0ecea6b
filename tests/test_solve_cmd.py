"""``python -m verify solve``: the solver's state on the primary branch, against the exact wrinkle.

The exact periodic wrinkle (Sec. III, the generated Jacobi code through
verify.Sheet.wrinkle) shares nothing with the collocation solver.
"""

from __future__ import annotations

import json
import math

import pytest

from tests.tolerances import tol
from verify.__main__ import main
from verify.sheet import Sheet


def _run(capsys, *argv):
    code = main(["solve", *argv, "--json"])
    out = capsys.readouterr()
    return code, (json.loads(out.out) if code == 0 else out.err)


def test_solve_against_the_exact_wrinkle(capsys):
    code, res = _run(capsys, "--L-over-lambda", "1.5", "--Delta-over-lambda", "0.2")
    assert code == 0
    exact = Sheet(1.5).wrinkle(0.2)
    rtol, atol = tol("P", "sheet-solve", "float64")
    assert abs(res["P"] - float(exact.P)) <= atol + rtol * abs(float(exact.P))
    assert res["ends"]["left"]["h"] == pytest.approx(0.0, abs=1e-12)
    assert set(res) >= {"P", "energy", "index", "max_abs_h", "s_of_max_deflection", "ends", "model"}
    # the same state given in the model's unit lambda/(2 pi)
    code2, res2 = _run(capsys, "--L", str(1.5 * 2 * math.pi), "--Delta", str(0.2 * 2 * math.pi))
    assert code2 == 0 and res2["P"] == pytest.approx(res["P"], rel=1e-12)


def test_solve_errors_name_the_option(capsys):
    code, err = _run(capsys, "--L-over-lambda", "0.5", "--Delta-over-lambda", "0.1")
    assert code == 2 and "--L-over-lambda" in err
    code, err = _run(capsys, "--L", "3", "--Delta", "0.1")
    assert code == 2 and "--L must lie in [6.28" in err
    code, err = _run(capsys, "--model", "elastica", "--L-over-lambda", "2", "--Delta", "0.1")
    assert code == 2 and "no foundation" in err and "--L and --Delta" in err


def test_solve_other_models(capsys):
    """Models with other substrates and ends go through the generated solver (tests/test_bvp_kernels.py checks it)."""
    code, res = _run(capsys, "--model", "winkler-clamped", "--L-over-lambda", "3.5", "--Delta-over-lambda", "0.05")
    assert code == 0 and res["model"]["name"] == "winkler-clamped"
    # clamped ends: h = 0 and phi = 0 there
    for side in ("left", "right"):
        assert abs(res["ends"][side]["h"]) <= 1e-12 and abs(res["ends"][side]["phi"]) <= 1e-12
    code, res = _run(capsys, "--model", "elastica", "--L", "1", "--Delta", "0.1")
    assert code == 0 and res["index"] == 0 and res["units"]["P"] == "B / unit^2"
    # scale covariance of a sheet without foundation: P L^2 and the shape depend on Delta/L only
    code, res2 = _run(capsys, "--model", "elastica", "--L", "2", "--Delta", "0.2")
    assert code == 0 and res2["P"] * 4 == pytest.approx(res["P"], rel=1e-11)
    assert res2["max_abs_h"] == pytest.approx(2 * res["max_abs_h"], rel=1e-10)
