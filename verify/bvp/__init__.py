"""The full nonlinear hinged problem: collocation, continuation, stability, figure data.

Stages, each with its input and output:

* :mod:`.collocation` -- (L, Delta, guess) -> a solution (phi, h, Q, P) of the
  Euler-Lagrange equations of E at fixed Delta on Chebyshev elements (one
  for short sheets, dense; several for long ones, sparse), by Newton's
  method with the analytic Jacobian, in the full space or in a symmetry
  class (symmetric or antisymmetric profiles); bordered Newton next to a
  singular point;
* :mod:`.continuation` -- a solution -> the branch through it in Delta
  (pseudo-arclength), its singular points (sign of det of the fixed-Delta
  Jacobian and, in a class, of the complementary block; located by a
  bordered test function) and the branches that cross there (switching
  along the kernel vector); stops with a reason;
* :mod:`.stability` -- a solution -> the index of the second variation of E
  at fixed Delta (and, for comparison, at fixed load), split by parity;
* :mod:`.figures` -- a length -> plain dicts of arrays behind Figs. 4 and 5
  (branches with E, P, index, the theory curves and their errors; the
  phase boundaries), the accuracy and timing tables.

Units: lambda = 2 pi (lengths in lambda/(2 pi)), as in :mod:`asymptotics.wrinkle`.
"""
