"""Code generation for a sheet model other than the paper's (python -m asymptotics.codegen --model M --out DIR).

The Winkler sheet (foundation h^2/2, hinged ends) has an envelope density H'^2 + H^2/4 - H^4/32: the paper's
with the quartic coefficient halved.  Its amplitude equation is then the paper's under H -> sqrt(2) H, so its
fold branch is the paper's with the amplitude times sqrt 2 and Delta (quadratic in H) times 2, at the same m
and the same load.  That scaling is the independent reference here: the model's generated modules against the
paper's generated modules (themselves tested against mpmath in tests/test_codegen.py and
tests/test_generated_properties.py), sharing no derivation with the model's (its own engine density, its own
fold.derive, its own inversion constants).
"""

from __future__ import annotations

import importlib
import math
import sys

import mpmath
import numpy as np
import pytest

from asymptotics import codegen
from asymptotics._generated import fold_f64 as paper
from asymptotics.model import BUILTIN


@pytest.fixture(scope="module")
def winkler(tmp_path_factory):
    root = tmp_path_factory.mktemp("gen")
    codegen.generate(root / "winkler_gen", BUILTIN["winkler-hinged"])
    sys.path.insert(0, str(root))
    try:
        f64 = importlib.import_module("winkler_gen.fold_f64")
        mp = importlib.import_module("winkler_gen.fold_mp")
        yield f64, mp, root / "winkler_gen"
    finally:
        sys.path.remove(str(root))
        for name in [n for n in sys.modules if n.startswith("winkler_gen")]:
            del sys.modules[name]


def test_the_folder_says_what_it_holds(winkler):
    _, _, folder = winkler
    names = sorted(p.name for p in folder.iterdir())
    assert names == ["README.md", "__init__.py", "fold_f64.py", "fold_mp.py"]
    readme = (folder / "README.md").read_text()
    assert 'energy = "dphi**2/2 + h**2/2"' in readme
    assert "periodic_f64.py`: model 'winkler-hinged' declares no exact periodic family" in readme
    head = (folder / "fold_f64.py").read_text().splitlines()[:8]
    assert any(line.startswith("Model: winkler-hinged, key ") for line in head)
    assert any("DO NOT EDIT" in line for line in head)


def test_the_fold_branch_is_the_papers_scaled(winkler):
    f64, _, _ = winkler
    L = 21 * math.pi
    m = np.concatenate([np.linspace(0.0, 0.99, 40), 1 - np.logspace(-3, -14, 12)])
    eps = np.finfo(float).eps
    for name, factor in (("fold_P_of_m", 1.0), ("fold_delta_of_m", 2.0), ("fold_xi_of_m", 1.0)):
        mm = m[1:] if name == "fold_xi_of_m" else m
        want = factor * getattr(paper, name)(None, L, m1=1 - mm)
        got = getattr(f64, name)(None, L, m1=1 - mm)
        assert np.max(np.abs(got / want - 1)) <= 8 * eps, name
    s = np.linspace(-L / 2, L / 2, 101)
    for mv in (0.3, 0.9, 1 - 1e-9):
        want = math.sqrt(2) * paper.fold_profile_of_m(s, None, L, m1=1 - mv)
        got = f64.fold_profile_of_m(s, None, L, m1=1 - mv)
        assert np.max(np.abs(got - want)) <= 8 * eps * np.max(np.abs(want))
    # the inversion: m at Delta is the paper's at Delta/2, from Delta_F = 8 pi^2/L on
    D = np.concatenate([[8 * math.pi**2 / L], np.linspace(8 * math.pi**2 / L * 1.001, 0.9 * L, 200)])
    mw, m1w = f64.fold_m_m1_of_delta(D, L)
    mp_, m1p = paper.fold_m_m1_of_delta(D / 2, L)
    assert np.max(np.abs(mw - mp_)) <= 16 * eps
    assert np.max(np.abs(m1w / m1p - 1)) <= 64 * eps
    with pytest.raises(ValueError, match="Delta must lie in"):
        f64.fold_m_m1_of_delta(4 * math.pi**2 / L, L)  # the paper's Delta_F: below this model's


def test_the_mpmath_module_inverts_its_own_displacement(winkler):
    """The backward error of the mpmath inversion at 40 digits (near Delta_F the inverse is ill-conditioned:
    Delta - Delta_F ~ m^2, so the forward error of m is the backward error over 2 (Delta - Delta_F)/Delta)."""
    _, mp, _ = winkler
    with mpmath.workdps(40):
        L = mpmath.mpf(21) * mpmath.pi
        for mv in ("1e-7", "0.25", "0.9", "0.999999"):
            D = mp.fold_delta_of_m(mpmath.mpf(mv), L)
            m_back, m1_back = mp.fold_m_m1_of_delta(D, L)
            assert abs(mp.fold_delta_of_m(None, L, m1=m1_back) / D - 1) <= mpmath.mpf(10) ** -38
            DF = 8 * mpmath.pi**2 / L
            cond = D / (2 * (D - DF))
            assert abs(m_back / mpmath.mpf(mv) - 1) <= cond * mpmath.mpf(10) ** -37


def test_the_command(tmp_path, capsys):
    assert codegen.main(["--model", "winkler-hinged"]) == 2
    assert "--out is required with --model winkler-hinged" in capsys.readouterr().err
    assert codegen.main(["--model", "winkler-hinged", "--out", str(codegen.OUT_DIR)]) == 2
    assert "holds the paper's generated modules" in capsys.readouterr().err
    assert codegen.main(["--model", "fluid-clamped", "--out", str(tmp_path / "c")]) == 2
    err = capsys.readouterr().err
    assert "envelope ends are dirichlet" in err and "nothing to generate" in err
    assert not (tmp_path / "c").exists()
