"""The numeric path imports no SymPy: the float64 layer, the wrinkle module and every generated float64 module.

Each import runs in a fresh interpreter (``sys.modules`` of the test process
already holds SymPy).  The import time is printed (``pytest -s``), never
asserted: speed is measured in reports, not tested.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
GENERATED_F64 = sorted(f"asymptotics._generated.{p.stem}" for p in (ROOT / "asymptotics" / "_generated").glob("*_f64.py"))
NUMERIC_MODULES = ["asymptotics.numeric", "asymptotics.wrinkle", "asymptotics.kernels", *GENERATED_F64]

_PROBE = """
import json, sys, time
t0 = time.perf_counter()
import {module}
dt = time.perf_counter() - t0
print(json.dumps({{"seconds": dt, "sympy": sorted(m for m in sys.modules if m == "sympy" or m.startswith("sympy."))[:5]}}))
"""


def test_the_facades_wrinkle_imports_no_sympy():
    code = ("import json, sys\nfrom verify import Sheet\nw = Sheet(3.5).wrinkle([0.1, 0.2])\nx, h = w.profile(0.5)\n"
            "print(json.dumps(sorted(m for m in sys.modules if m == 'sympy' or m.startswith('sympy.'))[:5]))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == []


def test_every_generated_float64_module_is_listed():
    # the glob must find the four float64 modules (a renamed folder would make the test below vacuous)
    assert len(GENERATED_F64) >= 4, GENERATED_F64


@pytest.mark.parametrize("module", NUMERIC_MODULES)
def test_numeric_import_has_no_sympy(module):
    out = subprocess.run([sys.executable, "-c", _PROBE.format(module=module)], cwd=ROOT, capture_output=True,
                         text=True, check=True)
    res = json.loads(out.stdout.strip().splitlines()[-1])
    print(f"import {module}: {res['seconds']:.3f} s")
    assert not res["sympy"], f"import {module} imported SymPy ({', '.join(res['sympy'])}, ...)"


def test_probe_detects_sympy():
    # the probe itself can fail: the symbolic stage does import SymPy
    out = subprocess.run([sys.executable, "-c", _PROBE.format(module="asymptotics.rewrites")], cwd=ROOT,
                         capture_output=True, text=True, check=True)
    assert json.loads(out.stdout.strip().splitlines()[-1])["sympy"]
