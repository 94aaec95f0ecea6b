"""Symbolic rederivation of Oshri, Brau & Diamant, "Wrinkles and folds in a
fluid-supported sheet of finite size".

The package is a pipeline of stages; each imports only from the stages
before it, and nothing here imports :mod:`verify`.

1. Special functions (:mod:`asymptotics.jacobi`): sn, cn, dn, am and the Jacobi
   epsilon function as SymPy functions of (u, m), with derivatives, special
   values, series at m = 0 and m -> 1, numeric evaluation; K(m), E(m) with
   their logarithmic m -> 1 expansions.  Input: nothing.  Output: SymPy
   function classes and the normal form :func:`asymptotics.jacobi.jacobi_reduce`.
2. Printing (:mod:`asymptotics.printing`): those functions as SciPy, mpmath
   and float64-layer code (``lambdify``) and as LaTeX.
3. The float64 layer (:mod:`asymptotics.numeric`): ellipj, ellipk, ellipe and
   the incomplete integrals, accurate up to m = 1 through the complementary
   parameter m1.  Independent of SymPy.
4. The model (:mod:`asymptotics.model`): a :class:`~asymptotics.model.SheetModel`
   (energy density, ends, parameters, declared exact families) is the input
   and cache key of every later stage; from it, the Lagrangian -> Hamiltonian
   and the governing equations of Sec. II, the first-order system and the
   natural end conditions.  :mod:`asymptotics.model_text` reads a user's model
   from TOML (a whitelist parser: nothing is evaluated).  Input: a model.
   Output: SymPy equations.
5. Derivations per paper section: :mod:`asymptotics.periodic` (Sec. III, the
   exact periodic branch, symbolic) and its float64 evaluation
   :mod:`asymptotics.wrinkle`; :mod:`asymptotics.multiscale` (the engine,
   Sec. IV A), :mod:`asymptotics.fold` (Secs. IV B-C, V B, VI),
   :mod:`asymptotics.landau` (Sec. V A), :mod:`asymptotics.appendix_a`,
   :mod:`asymptotics.appendix_b`; :mod:`asymptotics.thresholds` (the branches
   bifurcating from the wrinkle, in lambda/L, for a model with hinged ends).
6. Rewrites for numerics (:mod:`asymptotics.rewrites`: Carlson R_D for
   1 - E/K, K - pi/2 for 2 - P, the complement m1 everywhere, Newton kernels
   for the inversions, the fold inversion's piecewise polynomial; their
   float64 half in :mod:`asymptotics.kernels`, which imports no SymPy), then
   code generation (:mod:`asymptotics.codegen`, ``python -m asymptotics.codegen``)
   into the stamped modules of :mod:`asymptotics._generated`: the float64
   ones import only the float64 layer, the kernels, SciPy and NumPy (no
   SymPy, no mpmath), the mpmath ones mpmath and the symbolic stages.

This file imports nothing, so that the numeric path (stage 3, the float64
modules of stage 7, :mod:`asymptotics.wrinkle`) never loads SymPy;
``tests/test_import_numeric.py`` checks it in a fresh interpreter.

Notation (paper -> code): phi -> ``model.phi``, h -> ``model.h``, s ->
``model.s``, P, Delta, L -> ``model.P``, ``model.Delta``, ``model.L``;
Ptilde (the shifted load) -> ``model.Ptilde``; C (the Hamiltonian's value) ->
``model.C``; Sec. III's modulus k and frequency q -> ``periodic.k``,
``periodic.q``; Sec. IV's parameter m = k^2 is the second argument of every
Jacobi function.  Lengths are in units of lambda/(2 pi).
"""
