"""The speed-against-error report: its JSON schema, its methods, and the accuracy it reports.

Runs ``python -m verify bench --quick`` once (about ten seconds; marked slow).
Nothing here asserts a time: speed is reported, not tested.
"""

from __future__ import annotations

import json
import math

import pytest

from verify import bench
from verify.__main__ import main


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench")
    assert main(["bench", "--quick", "--out", str(out)]) == 0
    return out, json.loads((out / "bench.json").read_text())


@pytest.mark.slow
def test_json_rows_have_exactly_the_keys(report):
    _, rows = report
    assert rows and all(tuple(r) == bench.KEYS for r in rows)
    for r in rows:
        assert isinstance(r["quantity"], str) and isinstance(r["method"], str) and r["n_points"] >= 1
        assert r["seconds_per_eval"] is None or r["seconds_per_eval"] > 0
        assert r["max_rel_error"] is None or r["max_rel_error"] >= 0


@pytest.mark.slow
def test_every_method_family_is_in_the_table(report):
    _, rows = report
    methods = " | ".join(r["method"] for r in rows)
    for family in ("series k^", "series delta^", "series m^", "weak series t^", "Landau series m^",
                   "generated float64", "generated mpmath", "mpmath", "flint arb", "BVP collocation N=",
                   "asymptotic", "infinite-sheet limit", "naive scipy"):
        assert family in methods, family


@pytest.mark.slow
def test_generated_float64_is_accurate_where_well_conditioned(report):
    # within a few ulp against the 50-digit references: 4 eps (measured <= 2 eps); the profiles' error is
    # relative to the amplitude and grows like eps |u| (|u| <= 29 here; tolerances.py: 4 eps (1 + |u|)),
    # so 64 eps; the Landau exact form cancels like 10/m and is excluded (its kappa is in the property tests)
    _, rows = report
    eps = 2.0**-52
    for r in rows:
        if r["method"].startswith("generated float64") and not r["quantity"].startswith("Landau"):
            bound = 64 * eps if "profile" in r["quantity"] else 4 * eps
            assert r["max_rel_error"] is not None and r["max_rel_error"] < bound, r


@pytest.mark.slow
def test_outputs_written(report):
    out, _ = report
    md = (out / "bench.md").read_text()
    assert "bare SciPy calls" in md and "hard edges" in md
    assert (out / "pareto.png").stat().st_size > 10_000
    assert all(math.isfinite(float(line.split("|")[-2])) for line in md.splitlines()
               if line.startswith("| fold Delta(m) | ellipkm1 + ellipe |"))
