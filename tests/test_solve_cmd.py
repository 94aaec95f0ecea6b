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
    code, err = _run(capsys, "--L-over-lambda", "1.5", "--Delta-over-lambda", "0.1", "--model", "winkler-hinged")
    assert code == 2 and "winkler-hinged" in err
