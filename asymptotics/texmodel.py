r"""The derivations of one sheet model as a LaTeX document (``python -m asymptotics texdoc --model M``).

:mod:`asymptotics.texdoc` typesets the paper's derivations, claim by claim.
This module typesets what the toolkit derives for *any* model, in the same
notation (:func:`asymptotics.texdoc.tex`), from the same stages:

1. the model: its energy density, ends, parameters and length unit
   (:class:`asymptotics.model.SheetModel`);
2. the governing first-order system and each end's conditions, with the
   end load where it has a closed form (:func:`asymptotics.model.governing`);
3. the multiple-scale engine for a model with a wrinkle (a neutral curve
   with a minimum): the neutral curve's minimum P_W, k_c, the envelope
   density G_1, its Euler-Lagrange (amplitude) equation and uniform wrinkle,
   and the envelope's end conditions derived from the model's ends
   (:mod:`asymptotics.multiscale`);
4. the envelope thresholds for Neumann envelope ends
   (:func:`asymptotics.thresholds.thresholds`).

A stage that does not apply to the model says why in the document (the
reason the stage raised), rather than leaving the section out.  Nothing is
typed here by hand: every displayed formula is a derived SymPy expression.
"""

from __future__ import annotations

import sympy as sp

from . import model as M

__all__ = ["document", "filename"]


def filename(sheet: M.SheetModel) -> str:
    """``model-<name>.tex``, the name made safe for a file."""
    safe = "".join(c if c.isalnum() or c in "-_" else "-" for c in sheet.name)
    return f"model-{safe}.tex"


def _esc(text: str) -> str:
    for a, b in (("\\", r"\textbackslash{}"), ("_", r"\_"), ("&", r"\&"), ("%", r"\%"), ("#", r"\#"),
                 ("$", r"\$"), ("{", r"\{"), ("}", r"\}"), ("^", r"\^{}"), ("~", r"\~{}")):
        text = text.replace(a, b)
    return text


def _eq(lhs: str, expr) -> str:
    from .texdoc import tex

    return "\\begin{equation*}\n" + (f"{lhs} = " if lhs else "") + tex(expr) + "\n\\end{equation*}\n"


def _eq0(expr) -> str:
    from .texdoc import tex

    return "\\begin{equation*}\n" + tex(expr) + " = 0\n\\end{equation*}\n"


def _jet_names():
    """Display names of the jet symbols: phi' as a prime, not as the symbol 'dphi'."""
    J = M.JET
    return {J["dphi"]: sp.Symbol(r"\phi'"), J["ddphi"]: sp.Symbol(r"\phi''"), J["dh"]: sp.Symbol("h'"),
            J["dQ"]: sp.Symbol("Q'"), J["phi"]: sp.Symbol(r"\phi")}


def _model_section(sheet) -> list:
    E = M.ENERGY_SYMBOLS
    shown = sheet.energy.xreplace({E["dphi"]: sp.Symbol(r"\phi'"), E["phi"]: sp.Symbol(r"\phi")})
    out = ["\\section{The model}\n",
           f"Model \\texttt{{{_esc(sheet.name)}}}: {_esc(sheet.description or '(no description)')}. "
           "Energy density per unit length, in units of the bending modulus:\n",
           _eq("e", shown),
           f"Ends: left \\texttt{{{_esc(sheet.left.text())}}}, right \\texttt{{{_esc(sheet.right.text())}}}; "
           f"length unit {_esc(sheet.length_unit)}.\n"]
    if sheet.parameters:
        out.append("Parameters: " + ", ".join(f"${sp.latex(sp.Symbol(k))} = {sp.latex(v)}$" for k, v in sheet.parameters)
                   + ".\n")
    out.append(f"Text form (key \\texttt{{{sheet.key}}}):\n\\begin{{verbatim}}\n{sheet.text()}\n\\end{{verbatim}}\n")
    return out


def _governing_section(sheet) -> list:
    g = M.governing(sheet)
    names = _jet_names()
    out = ["\\section{Governing equations}\n",
           "With the multipliers $P$ (of the imposed displacement $\\Delta = \\int (1 - \\cos\\phi)\\,ds$) and "
           "$Q(s)$ (of $h' = \\sin\\phi$), the Euler--Lagrange system of the model "
           "(\\texttt{asymptotics.model.governing}):\n"]
    for expr in (g.F_phi, g.F_h, g.F_Q):
        out.append(_eq0(expr.xreplace(names)))
    out.append("Bending moment $\\partial e/\\partial\\phi'$:\n")
    out.append(_eq("M", g.moment.xreplace(names)))
    from .texdoc import tex

    for side in ("left", "right"):
        conds = ", ".join(f"${sp.latex(c.xreplace(names))} = 0$" for c in g.ends[side])
        load = g.P_end[side]
        extra = "" if load is None else f"; there $P = {tex(load)}$"
        out.append(f"At the {side} end ({_esc(getattr(sheet, side).kind)}): {conds}{extra}.\n\n")
    if any(g.P_end[side] is not None for side in ("left", "right")):
        out.append("($\\tilde P$ is the value of the first integral of the equations, "
                   "\\texttt{model.derive().ptilde\\_definition}.)\n\n")
    return out


def _envelope_display(expr, side):
    """The engine's frozen end values H{j}_{d} shown as H_j^{(d)}(S_left/right)."""
    import re

    end = "S_-" if side == "left" else "S_+"
    reps = {}
    for x in expr.free_symbols:
        m = re.fullmatch(r"H(\d+)_(\d)", x.name)
        if m:
            j, d = m.group(1), int(m.group(2))
            reps[x] = sp.Symbol(f"H_{{{j}}}{chr(39) * d}({end})")
    return expr.xreplace(reps)


def _engine_section(sheet) -> list:
    from . import multiscale as ms

    out = ["\\section{Multiple scales}\n"]
    try:
        nc = ms.neutral_curve(3, sheet)
        lo = ms.leading_order(sheet)
    except ValueError as exc:
        out.append(f"The engine has no wrinkle for this model: {_esc(str(exc))}.\n")
        return out
    out.append("The neutral curve's minimum (\\texttt{multiscale.neutral\\_curve}) and the load "
               "$P = P_W - \\epsilon^2$:\n")
    out.append(_eq("P_W", nc["P_W"]))
    out.append(_eq("k_c", nc["k_c"]))
    out.append("The envelope density at order $\\epsilon^4$ (\\texttt{multiscale.leading\\_order}), "
               "with $h = \\epsilon H_1(S)\\cos(k_c s) + \\dots$, $S = \\epsilon s$:\n")
    out.append(_eq("G_1", lo.G1))
    out.append("Its Euler--Lagrange equation (the amplitude equation), normalised:\n")
    out.append(_eq0(lo.amplitude_equation))
    out.append("The uniform wrinkle (the positive constant solution) and its energy per unit length:\n")
    out.append(_eq("H_1", lo.wrinkle_amplitude))
    out.append(_eq(r"\langle G_1\rangle", lo.wrinkle_energy_per_length))
    try:
        ends = ms.envelope_end_conditions(sheet)
    except ValueError as exc:
        out.append(f"Envelope end conditions: not derived ({_esc(str(exc))}).\n")
        return out
    out.append(f"The envelope's end conditions, from the model's ends "
               f"(\\texttt{{multiscale.envelope\\_end\\_conditions}}): {ends['kind']}.\n")
    for side in ("left", "right"):
        for row in ends[side]:
            if row["envelope"] is not None:
                out.append(f"At the {side} end $S_{'-' if side == 'left' else '+'} = "
                           f"{'-' if side == 'left' else '+'}\\epsilon L/2$, "
                           f"$L = (2M + 1)\\pi$, at order $\\epsilon^{{{row['order']}}}$:\n")
                out.append(_eq0(_envelope_display(row["envelope"], side)))
    return out


def _thresholds_section(sheet) -> list:
    from .thresholds import thresholds

    out = ["\\section{Envelope thresholds}\n"]
    try:
        rows = thresholds(sheet)
    except ValueError as exc:
        out.append(f"Not derived for this model: {_esc(str(exc))}.\n")
        return out
    out.append("The branches the amplitude equation lets bifurcate from the wrinkles for $L = N\\pi$ "
               "(\\texttt{asymptotics.thresholds}), series in $l = \\lambda/L$, at leading order and with "
               "the next-order corrections (the $\\epsilon^6$ functional, \\texttt{multiscale.next\\_order}):\n\n")
    try:
        rows2 = thresholds(sheet, order=2)
    except (ValueError, AssertionError) as exc:
        rows2 = None
        why = str(exc)
    out.append("\\begin{tabular}{llll}\n branch & order & $\\Delta/\\lambda$ & $P$ \\\\ \\hline\n")
    by_name = {} if rows2 is None else {b["name"]: b for b in rows2}
    for b in rows:
        for bb in (b,) if b["name"] not in by_name else (b, by_name[b["name"]]):
            out.append(f" {_esc(bb['name'])} & {bb['order']} & ${sp.latex(sp.sympify(bb['Delta_over_lambda']))}$ & "
                       f"${sp.latex(sp.sympify(bb['P']))}$ \\\\\n")
    out.append("\\end{tabular}\n")
    if rows2 is None:
        out.append(f"\n The next order is not derived for this model: {_esc(why)}.\n")
    return out


def document(sheet) -> str:
    """The LaTeX document of the model's derivations (deterministic text)."""
    sheet = M._sheet(sheet)
    parts = ["\\documentclass[11pt]{article}\n\\usepackage{amsmath,amssymb}\n\\usepackage[margin=2.5cm]{geometry}\n",
             f"\\title{{Derivations for the sheet model \\texttt{{{_esc(sheet.name)}}}}}\n",
             "\\date{}\n\\author{generated by \\texttt{python -m asymptotics texdoc --model}}\n",
             "\\begin{document}\n\\maketitle\n"]
    for section in (_model_section, _governing_section, _engine_section, _thresholds_section):
        parts.extend(section(sheet))
    parts.append("\\end{document}\n")
    return "".join(parts)
