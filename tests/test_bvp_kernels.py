"""The solver generated from the model (verify.bvp.kernels): every built-in model, against independent routes.

Independent routes: central finite differences of the generated residual
(for the generated Jacobian), the characteristic determinant at mpmath
precision (verify.references.onset, for the discrete flat-state loads), the
closed forms of the Euler elastica in K(k), E(k) evaluated with mpmath (for
the solver's branches of a model without foundation).
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from asymptotics import model as M
from tests.tolerances import tol
from verify.bvp import collocation as C
from verify.bvp.kernels import kernels
from verify.bvp.stability import index
from verify.references.onset import onset_loads

MODELS = sorted(M.BUILTIN)


def _length(model):
    return 1.0 if not model.has_foundation else 2 * math.pi * 5.5


def _state(g, rng, scale=0.6):
    n = g.N + 1
    return np.concatenate([scale * rng.standard_normal(3 * n), [2.0 + rng.standard_normal()]])


@pytest.mark.parametrize("name", MODELS)
def test_generated_functions_are_the_models_equations(name):
    """f + phi'' and Q' - g are governing()'s F_phi and F_Q; the f terms add up to f; e is the density."""
    model = M.BUILTIN[name]
    k = kernels(model)
    gov = M.governing(model)
    J = M.JET
    assert sp.simplify(k.exprs["f"] + J["ddphi"] - gov.F_phi) == 0
    assert sp.simplify(J["dQ"] - k.exprs["g"] - gov.F_Q) == 0
    assert sp.simplify(k.exprs["e"] - gov.energy) == 0
    rng = np.random.default_rng(3)
    phi, h, Q = rng.standard_normal((3, 50))
    S, Cc = np.sin(phi), np.cos(phi)
    total = sum(t(phi, S, Cc, h, Q, 1.7) for t in k.f_terms)
    rtol, atol = tol("f terms", "kernels", "float64")
    np.testing.assert_allclose(total, k.f(phi, S, Cc, h, Q, 1.7), rtol=rtol, atol=atol)


@pytest.mark.parametrize("name", MODELS)
@pytest.mark.parametrize("elements", [1, 4])
def test_generated_jacobian_against_finite_differences(name, elements):
    model = M.BUILTIN[name]
    L = _length(model)
    g = C.grid(L, 12, elements, model)
    rng = np.random.default_rng(7)
    x = _state(g, rng)
    Jac = C.jacobian(g, x)
    Jac = Jac.toarray() if hasattr(Jac, "toarray") else Jac
    hstep = 1e-6
    fd = np.empty_like(Jac)
    for j in range(len(x)):
        e = np.zeros_like(x)
        e[j] = hstep
        fd[:, j] = (C.residual(g, x + e, 0.3) - C.residual(g, x - e, 0.3)) / (2 * hstep)
    rtol, _ = tol("jacobian", "finite differences", "float64")
    assert np.max(np.abs(fd - Jac)) <= rtol * np.max(np.abs(Jac))


@pytest.mark.parametrize("name", MODELS)
def test_discrete_flat_state_loads_against_the_characteristic_determinant(name):
    model = M.BUILTIN[name]
    L = _length(model)
    g = C.grid(L, 80, 1, model)
    discrete = [P for P, _ in C.flat_modes(g, 3)]
    exact = [float(r.P) for r in onset_loads(model, L=L, count=3)]
    rtol, _ = tol("P", "flat modes", "float64")
    np.testing.assert_allclose(discrete, exact, rtol=rtol)


def _elastica(ends):
    base = M.BUILTIN["elastica"]
    return base if ends is None else base.with_ends(*ends, name="elastica-" + "-".join(ends))


# sqrt(P) L = c K(k) and Delta/L = 2 (1 - E(k)/K(k)), m = k^2, on the first branch:
# pinned-pinned c = 2, clamped-clamped c = 4 (a pinned half between two quarter waves), clamped-free c = 1
ELASTICA = [(None, 2), (("clamped", "clamped"), 4), (("clamped", "free"), 1)]


@pytest.mark.parametrize("ends,c", ELASTICA)
def test_elastica_branches_against_the_closed_forms(ends, c):
    from verify.bvp.primary import primary_state

    model = _elastica(ends)
    mpmath.mp.dps = 30
    rtol, _ = tol("P", "elastica", "float64")
    for D in (0.01, 0.1, 0.5, 0.9):
        m = mpmath.findroot(lambda x: 2 * (1 - mpmath.ellipe(x) / mpmath.ellipk(x)) - D, 0.5 if D > 0.3 else 0.1)
        P_exact = float((c * mpmath.ellipk(m)) ** 2)
        sol = primary_state(model, 1.0, D)
        assert sol.P == pytest.approx(P_exact, rel=rtol)
        assert index(sol) == 0  # the first branch is stable at fixed displacement
        ends_h = sol.h[[0, -1]]
        if ends is None or ends == ("clamped", "clamped"):
            assert np.max(np.abs(ends_h)) <= 1e-12
        if ends and ends[0] == "clamped":
            assert abs(sol.phi[-1]) <= 1e-12  # the left (clamped) end, s = -L/2


def test_solver_refuses_what_it_cannot_take():
    tilted = M.SheetModel("graded", M.ENERGY_SYMBOLS["dphi"] ** 2 * (1 + M.ENERGY_SYMBOLS["h"] ** 2) / 2,
                          M.End("hinged"), M.End("hinged"))
    with pytest.raises(ValueError, match="phi'\\^2/2 \\+ V"):
        C.grid(6.0, 12, 1, tilted)
    phi = M.END_SYMBOLS["phi"]
    explicit = M.BUILTIN["winkler-hinged"].with_ends(M.End("explicit", (M.END_SYMBOLS["h"], phi - 0)), name="x")
    with pytest.raises(ValueError, match="explicit left end"):
        C.grid(6.0, 12, 1, explicit)
    with pytest.raises(ValueError, match="model must be a SheetModel"):
        C.grid(6.0, 12, 1, "fluid-hinged")
    with pytest.raises(ValueError, match="periodic_guess is the exact state of the paper's sheet"):
        C.periodic_guess(C.grid(6.0, 12, 1, M.BUILTIN["winkler-hinged"]), 0.1)


def test_paper_model_is_the_default_grid():
    """grid() without a model is the paper's sheet; the same grid object as with the model given."""
    assert C.grid(7.0, 20) is C.grid(7.0, 20, 1, M.FLUID_HINGED)
    assert C.grid(7.0, 20).model == M.FLUID_HINGED


@pytest.mark.parametrize("name", ["fluid-clamped", "winkler-hinged", "winkler-clamped"])
def test_primary_branch_small_amplitude_against_the_flat_state(name):
    """On the primary branch P -> the lowest onset load as Delta -> 0, linearly in Delta (a second state halves the gap)."""
    from verify.bvp.primary import primary_state

    model = M.BUILTIN[name]
    L = 2 * math.pi * 5.5
    P0 = float(onset_loads(model, L=L, count=1)[0].P)
    d1, d2 = 2e-3, 1e-3
    p1 = primary_state(model, L, d1 * 2 * math.pi).P
    p2 = primary_state(model, L, d2 * 2 * math.pi).P
    # P - P0 = a Delta + O(Delta^2): the ratio of the gaps is 2 up to O(Delta)
    assert (p1 - P0) / (p2 - P0) == pytest.approx(2.0, rel=0.05)
