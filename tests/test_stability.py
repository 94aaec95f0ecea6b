"""The stability of the uniform wrinkle envelope (verify.claims.sec_stability).

The envelope thresholds are derived from the engine's G_1; they are checked
against two independent routes: the symmetric fold branch's own existence
threshold (Eq. bcm at m = 0: kappa tau = 2 K(0) with kappa = 1/(2 sqrt 2))
and the full linearised hinged problem about the exact wrinkle.
"""

from __future__ import annotations

import math

import pytest
import sympy as sp

from verify.claims import REGISTRY, sec_stability
from verify.claims.context import Context
from verify.references.stability import null_mode_eps


def test_envelope_thresholds():
    taus, (a, curv) = sec_stability.envelope_thresholds()
    # even mode: the symmetric fold exists for kappa tau >= 2 K(m); at m = 0, tau = 4 sqrt(2) * pi/2
    assert sp.simplify(taus[2] - 4 * sp.sqrt(2) * sp.pi / 2) == 0
    # odd mode: half the even threshold (the mode has half the envelope wavenumber)
    assert sp.simplify(taus[1] - taus[2] / 2) == 0
    assert curv < 0 < a


def test_full_problem_odd_null_mode_converges_to_envelope_threshold():
    # eps L / (2^(1/2) pi) -> 1 with an O(eps^2) correction: the gap must shrink with N
    gaps = [abs(null_mode_eps(N, "odd") * N * math.pi / (math.sqrt(2) * math.pi) - 1) for N in (21, 41)]
    assert gaps[1] < gaps[0] / 3  # eps^2 ~ 1/N^2: halving 1/N quarters the gap


def test_verdict_flips_if_the_odd_mode_came_second():
    c = REGISTRY["text:wrinkles-stable-below-DeltaF"]
    base = Context()
    assert c.run(base).verdict == "wrong"

    class Altered(Context):
        """An altered full-problem answer in which the odd mode sits above the even one."""

        def null_mode(self, N, parity="even"):
            d = dict(base.null_mode(N, "even"))  # the first run's (cached) modes
            if parity == "odd":
                d["eps"] *= 1.5
            return d

    assert c.run(Altered()).verdict == "holds-at-leading-order"


def test_bad_parity_is_refused():
    with pytest.raises(ValueError, match="parity"):
        null_mode_eps(21, "sideways")


# --------------------------------------------------------------------------- the second variation itself (verify.bvp.stability)
# Reference: at the flat state (phi = h = Q = 0) and fixed load the form is int (v''^2 + v^2 - P v'^2)
# over v = dh with v(+-L/2) = 0 (v'' = 0 natural), mass int v'^2; its eigenfunctions are
# sin(j pi (s + L/2)/L), with eigenvalues q_j^2 + 1/q_j^2 - P, q_j = j pi/L: closed form.


@pytest.mark.parametrize("M, p", [(1, 90), (4, 30)])
def test_flat_state_eigenvalues_at_fixed_load_are_the_sine_modes(M, p):
    import numpy as np

    from tests.tolerances import report_bad, tol
    from verify.bvp.collocation import Solution, grid
    from verify.bvp.stability import eigenvalues

    L = 7 * math.pi
    g = grid(L, p, M)
    P = 2.0
    x = np.zeros(3 * (g.N + 1) + 1)
    x[-1] = P
    got = eigenvalues(Solution(g, x, 0.0), fixed="load", count=6)
    q = np.arange(1, 40) * math.pi / L
    want = np.sort(q**2 + 1 / q**2 - P)[:6]
    rtol, atol = tol("eigenvalue", "second-variation")
    assert np.allclose(got, want, rtol=rtol, atol=atol), report_bad({"j": np.arange(6)}, got, want, rtol, atol)


@pytest.mark.parametrize("ends", [("free", "hinged"), ("hinged", "free"), ("free", "free"), ("clamped", "free")])
def test_free_ends_second_variation_vanishes_at_the_onset_loads(ends):
    """With a free end (the left one: dh(-L/2) an unknown of the form), the flat state's second variation at
    fixed load has a zero eigenvalue exactly at the flat state's buckling loads.  Expected values: the lowest
    two loads from the characteristic determinant at mpmath precision (verify.references.onset), a route that
    shares nothing with the collocation's quadratic form; the load where the form's j-th eigenvalue crosses
    zero is found by bisection (it decreases with P: d/dP of the form is -int dphi^2)."""
    import numpy as np

    from asymptotics import model as M
    from tests.tolerances import tol
    from verify.bvp.collocation import Solution, grid_for
    from verify.bvp.stability import eigenvalues
    from verify.references.onset import onset_loads

    sheet = M.BUILTIN["winkler-hinged"].with_ends(*ends, name="w-" + "-".join(ends))
    L = 3.5 * 2 * math.pi
    g = grid_for(L, 36, model=sheet)
    n = g.N + 1

    def lam(P, j):
        x = np.zeros(3 * n + 1)
        x[-1] = P
        return eigenvalues(Solution(g, x, 0.0), fixed="load", count=j + 1)[j]

    rtol, _ = tol("onset load", "second-variation")
    for j, o in enumerate(onset_loads(sheet, L_over_lambda="3.5", count=2)):
        P_ex = float(o.P)
        lo, hi = P_ex - 0.05, P_ex + 0.05
        assert lam(lo, j) > 0 > lam(hi, j)
        for _ in range(45):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if lam(mid, j) > 0 else (lo, mid)
        assert abs(0.5 * (lo + hi) / P_ex - 1) <= rtol, (ends, j, 0.5 * (lo + hi), P_ex)


def test_second_variation_converges_spectrally():
    # the lowest eigenvalues at a wrinkle between the two singular points, on four unrelated grids
    import numpy as np

    from tests.tolerances import tol
    from verify.bvp.collocation import grid, newton, periodic_guess
    from verify.bvp.stability import eigenvalues

    L = 7 * math.pi
    D = 0.2 * 2 * math.pi
    evs = []
    for M, p in [(1, 100), (2, 60), (4, 40), (8, 24)]:
        g = grid(L, p, M)
        evs.append(eigenvalues(newton(g, periodic_guess(g, D, 7), D), count=3))
    evs = np.array(evs)
    _, atol = tol("eigenvalue", "second-variation")
    assert np.max(np.abs(evs - evs[0])) <= atol, evs


def test_negative_mode_between_the_points_is_odd():
    from verify.bvp.collocation import solve
    from verify.bvp.stability import index

    L = 7 * math.pi
    s = solve(L, 0.15 * 2 * math.pi, N=120, n=7)  # between Delta/lambda = 0.0712 and 0.2829
    assert index(s, by_parity=True) == {"even": 0, "odd": 1, "mixed": 0}
