"""The speed-against-error report: its JSON schema, its methods, and the accuracy it reports.

Runs ``python -m verify bench --quick`` once (about twenty seconds; marked slow); the own-domain split
and the Pareto front are also checked on synthetic data (fast).
Nothing here asserts a time: speed is reported, not tested.
"""

from __future__ import annotations

import json
import math
import numpy as np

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


# --------------------------------------------------------------------------- own domain and hard edges
def test_split_errors_separates_own_domain_and_hard_edges():
    # a synthetic sample: the series k^2 is meant for k <= 1/2 (verify.dispatch); k = 1e-8 and 0.999 are edges
    k = np.array([1e-8, 0.1, 0.3, 0.5, 0.7, 0.999])
    params = {"edge": np.array([True, False, False, False, False, True]), "k": k}
    errs = np.array([1e-17, 1e-4, 1e-3, 1e-2, 1e-1, 1.0])
    row = bench._split_errors(errs, params, "periodic Delta/L(k)", "series k^2")
    assert row["domain"] == "k <= 1/2"
    assert row["max_rel_error_own_domain"] == 1e-2 and row["n_points_own_domain"] == 3
    assert row["max_rel_error_hard_edges"] == 1e-17 and row["n_hard_edges"] == 1
    # a method that claims the whole sample: the edges are every edge, the own domain every other point
    row = bench._split_errors(errs, params, "periodic Delta/L(k)", "generated float64")
    assert row["max_rel_error_own_domain"] == 1e-1 and row["n_points_own_domain"] == 4
    assert row["max_rel_error_hard_edges"] == 1.0 and row["n_hard_edges"] == 2


def test_pareto_front():
    pts = [(1.0, 1e-3), (2.0, 1e-5), (3.0, 1e-4), (0.5, 1e-1), (4.0, 1e-5)]
    assert bench._front(pts) == [(0.5, 1e-1), (1.0, 1e-3), (2.0, 1e-5)]


@pytest.mark.slow
def test_rows_split_own_domain_and_hard_edges(report):
    out, rows = report
    for r in rows:
        own, edge, whole = r["max_rel_error_own_domain"], r["max_rel_error_hard_edges"], r["max_rel_error"]
        assert r["n_points_own_domain"] + r["n_hard_edges"] <= r["n_points"], r
        if whole is None:
            continue
        # the whole-sample error bounds both parts, and is one of them where the domain is the whole sample
        for part in (own, edge):
            assert part is None or part <= whole, r
        if r["domain"].startswith("whole sample"):
            assert whole == max(e for e in (own, edge) if e is not None), r
    # the series of Delta/L(k) are judged on k <= 1/2 only (k = 0.999 is outside): there they are better than
    # over the whole sample by at least the ratio of their first omitted relative terms, (1/2 / 0.999)^2 ~ 1/4
    # (measured 1/13 for k^2, 1/2e4 for k^10)
    ser = [r for r in rows if r["method"].startswith("series k^")]
    assert ser and all(r["domain"] == "k <= 1/2" and r["max_rel_error_own_domain"] < r["max_rel_error"] / 4
                       for r in ser), ser
    # the plot draws the own-domain error, and says where the hard edges are off
    data = bench.plot_data(rows)
    drawn = [p for ps in data.values() for p in ps]
    assert {p["method"] for p in drawn if p["quantity"] == "periodic Delta/L(k)"} >= {r["method"] for r in ser}
    for p in drawn:
        r = next(r for r in rows if r["quantity"] == p["quantity"] and r["method"] == p["method"])
        assert p["own"] == max(r["max_rel_error_own_domain"], 1e-40)
    assert any(p["front"] for p in drawn)
    cap = (out / "pareto.caption.md").read_text()
    assert "error, hard edges" in cap and "float64 epsilon" in cap and "tolerance" in cap
    md = (out / "bench.md").read_text()
    assert "error on own domain" in md and "error at hard edges" in md
