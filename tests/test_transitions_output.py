"""The output of ``python -m verify transitions``: relabelled, with every number unchanged.

The baselines in ``tests/data/transitions_baseline_L*.json`` are the command's JSON from the code
before the relabelling (commit 5b38fbb; provenance in ``tests/data/transitions_baseline.md``).
Each test runs the current command and finds every number and string of the baseline, unchanged,
at the path the explicit map :data:`RENAMED` gives (or at the same path, for the prefixes listed in
:data:`SAME`); a baseline path that no rule covers fails the test, so that no field is dropped
silently.

The solver's numbers (``SOLVER``: singular points located by continuation, the crossing
branches) are reproducible bit for bit on one machine only: the same code gives numbers that
differ by 1e-10 to 1e-6 on another machine's BLAS (the stored baselines were made on another one;
measured on this one, 5b38fbb itself differs from them in 76 fields).  The full comparison
therefore runs the code of commit 5b38fbb itself, extracted from the repository's history into
a temporary folder (``git archive``), on this machine, and compares every number of its output
exactly; it skips with the reason where the history is absent (a shallow clone).  The exact
numbers (mpmath) are compared with the stored files as well.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import tarfile
from pathlib import Path

import pytest

DATA = Path(__file__).resolve().parent / "data"
ROOT = Path(__file__).resolve().parent.parent
#: the code before the relabelling (and before the solver was generated from the model)
OLD_MAIN = "5b38fbb"

# old path (regex on the flattened baseline) -> new path (template); the changed keys only
RENAMED = {
    r"chebyshev_degree": "solver.chebyshev_degree",
    r"Delta_F_over_lambda": "paper_estimate.Delta_F_over_lambda",
    r"exact\.small_delta\.lowest\[(\d+)\]\[0\]": r"exact.small_delta.lowest[\1].j",
    r"exact\.small_delta\.lowest\[(\d+)\]\[1\]": r"exact.small_delta.lowest[\1].sigma",
}
# old paths kept where they were
SAME = (r"L_over_lambda", r"mode_n", r"commensurate", r"Delta_over_L_max", r"singular_points\[.*",
        r"periodic_index\[.*", r"branches\[.*", r"exact\.dps", r"exact\.extra",
        r"exact\.scan\.(evaluations|k_max|scan_phase|dps_scan)", r"exact\.small_delta\.(n|all_positive|min_gap)")
# not compared: wall and CPU times of that run; the old units string (now an object of units per quantity;
# it also said "(B K^3)^(1/2)" for the unit of P, which is (B rho g)^(1/2))
NOT_COMPARED = (r"timing\..*", r"exact\.scan\.seconds", r"units")
# the solver's work: absent from a run without branches (--branches 0)
SOLVER = (r"chebyshev_degree", r"branches\[.*", r"singular_points\[\d+\]\.bvp_.*", r"periodic_index\[\d+\]\.bvp_.*")


def _flatten(obj, prefix=""):
    """{path: leaf}, paths as ``a.b[0].c``."""
    if isinstance(obj, dict):
        out = {}
        for k, v in obj.items():
            out.update(_flatten(v, f"{prefix}.{k}" if prefix else k))
        return out
    if isinstance(obj, list):
        out = {}
        for i, v in enumerate(obj):
            out.update(_flatten(v, f"{prefix}[{i}]"))
        return out
    return {prefix: obj}


def _new_path(old):
    """The path of a baseline leaf in the new output, or None when it is not compared."""
    if any(re.fullmatch(p, old) for p in NOT_COMPARED):
        return None
    for pat, new in RENAMED.items():
        if re.fullmatch(pat, old):
            return re.sub(pat, new, old)
    if any(re.fullmatch(p, old) for p in SAME):
        return old
    raise AssertionError(f"baseline path {old!r} is mapped by no rule of this test")


def _run(L_over_lambda, *extra, capsys):
    from verify.__main__ import main

    assert main(["transitions", "--L-over-lambda", L_over_lambda, "--json", *extra]) == 0
    return json.loads(capsys.readouterr().out)


def _compare(baseline, new, *, skip=()):
    flat_new = _flatten(new)
    bad, compared = [], 0
    for old, want in _flatten(baseline).items():
        path = _new_path(old)
        if path is None or any(re.fullmatch(p, old) for p in skip):
            continue
        compared += 1
        got = flat_new.get(path, "<missing>")
        # exact equality (also of type): the relabelling must not touch a number
        if type(got) is not type(want) or got != want:
            bad.append(f"{old} -> {path}: got {got!r}, baseline {want!r}")
    assert not bad, "changed numbers:\n" + "\n".join(bad)
    return compared


def _baseline(L_over_lambda):
    return json.loads((DATA / f"transitions_baseline_L{L_over_lambda}.json").read_text())


@pytest.fixture(scope="module")
def old_main(tmp_path_factory):
    """The source tree of commit OLD_MAIN, from this repository's history (skips where it is absent)."""
    try:
        subprocess.run(["git", "-C", str(ROOT), "cat-file", "-e", f"{OLD_MAIN}^{{commit}}"], check=True,
                       capture_output=True)
    except (OSError, subprocess.CalledProcessError):
        pytest.skip(f"commit {OLD_MAIN} is not in this checkout's history (shallow clone or no git): "
                    "the old pipeline cannot be run here")
    dest = tmp_path_factory.mktemp("old_main")
    tar = dest / "src.tar"
    subprocess.run(["git", "-C", str(ROOT), "archive", "-o", str(tar), OLD_MAIN], check=True)
    with tarfile.open(tar) as t:
        t.extractall(dest / "src", filter="data")
    return dest / "src"


def _old_run(src, L_over_lambda):
    """The old code's JSON output, run in its own process with its own source tree first on the path."""
    env = dict(os.environ, PYTHONPATH=str(src))
    out = subprocess.run([sys.executable, "-m", "verify", "transitions", "--L-over-lambda", L_over_lambda, "--json"],
                         cwd=src, env=env, check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def test_exact_numbers_unchanged_without_branches(capsys):
    """L/lambda = 3.5 without the solver: every exact number of the baseline, and no solver fields."""
    base = _baseline("3.5")
    new = _run("3.5", "--branches", "0", capsys=capsys)
    assert _compare(base, new, skip=SOLVER) > 40
    assert "solver" not in new and "branches" not in new
    assert not any("bvp" in k for k in _flatten(new))
    assert "solver_wall_seconds" not in new["timing"]


@pytest.mark.slow
@pytest.mark.parametrize("L_over_lambda", ["3.5", "5.25"])
def test_every_number_unchanged(L_over_lambda, capsys, old_main):
    """The full default run (branches from the first two points): every number of the old code's run, on this
    machine, at its new key; and the exact numbers of the stored baseline."""
    base = _old_run(old_main, L_over_lambda)
    new = _run(L_over_lambda, capsys=capsys)
    n = _compare(base, new)
    assert n > 100
    assert _compare(_baseline(L_over_lambda), new, skip=SOLVER) > 40
    # the solver's fields are there when it ran
    assert new["solver"]["chebyshev_degree"] == base["chebyshev_degree"]


def test_json_is_self_describing(capsys):
    """No unlabelled pairs anywhere, a units entry, a legend naming n, digits, index and parity."""
    new = _run("3.5", "--branches", "0", "--Delta-over-L-max", "0.05", capsys=capsys)

    def lists_of_lists(obj, path=""):
        if isinstance(obj, dict):
            for k, v in obj.items():
                yield from lists_of_lists(v, f"{path}.{k}")
        elif isinstance(obj, list):
            for i, v in enumerate(obj):
                if isinstance(v, (list, tuple)):
                    yield f"{path}[{i}]"
                yield from lists_of_lists(v, f"{path}[{i}]")

    assert list(lists_of_lists(new)) == []
    assert "(B rho g)^(1/2)" in new["units"]["P"]
    assert "lambda" in new["units"]["lengths"]
    legend = " ".join(new["legend"].values())
    for word in ("mode number", "digits", "stability index", "parity", "lambda^2/L"):
        assert word in legend


def test_text_states_units_and_legend(capsys):
    """The text output: units, a legend of its columns, Delta_F marked as the paper's estimate."""
    from verify.__main__ import main

    assert main(["transitions", "--L-over-lambda", "3.5", "--branches", "0", "--Delta-over-L-max", "0.05"]) == 0
    text = capsys.readouterr().out
    assert "Delta/lambda" in text and "(B rho g)^(1/2)" in text
    for column, meaning in (("n", "mode number of the periodic branch"), ("digits", "two precisions"),
                            ("index", "stability index at fixed Delta"), ("parity", "parity of the kernel mode")):
        assert re.search(rf"^\s+{column}\s+.*{meaning}", text, re.M), column
    flat = " ".join(text.split())
    assert re.search(r"Delta_F/lambda = 0\.285714, printed beside them, is the paper's estimate Delta_F = lambda\^2/L",
                     flat)
    # no empty header: the section says why it is empty
    lines = text.rstrip().splitlines()
    assert not lines[-1].rstrip().endswith(":")
    assert "crossing branches: none computed" in text
