"""The audit typeset: :class:`~verify.report_doc.Document` -> LaTeX -> ``audit.pdf``.

:func:`latex` writes the same document as ``report.md`` (summary, contents,
errata, one section per section of the paper), with each erratum's printed
and corrected transcriptions typeset side by side (``sympy.latex`` for SymPy
expressions) and the audit's figures embedded.  :func:`build_pdf` runs
``pdflatex`` twice (for the contents) in a temporary folder and moves the PDF
into place; it raises when ``pdflatex`` fails, with the end of its log.

Only packages of Debian's texlive-latex-base, -latex-recommended and
-fonts-recommended are used.  Every text that comes from a claim (statement,
evidence, keys) goes through :func:`tex_escape`: it is data, typeset
verbatim, never read as LaTeX.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from decimal import Decimal
from pathlib import Path

from .report_doc import Block, ClaimEntry, Document

__all__ = ["latex", "build_pdf", "tex_escape", "tex_value", "pdflatex_available"]

_ESC = {
    "\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "#": r"\#",
    "^": r"\textasciicircum{}", "_": r"\_", "%": r"\%", "~": r"\textasciitilde{}",
    "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}", '"': r"\textquotedbl{}",
    # straight quotes for primes; T1 would join -- into a dash and !` ?` into inverted marks
    "-": "-{}", "'": r"\textquotesingle{}", "`": r"\textasciigrave{}", "\u201c": "``", "\u201d": "''",
}
# characters after which a long line of code-like text may break
_BREAK_AFTER = set(",;=+*/()[]_:-")
_RUN = 18  # a run of this many characters without a break point gets one


def tex_escape(s: str) -> str:
    """``s`` as LaTeX text: every special character escaped, break points after operators, nothing dropped.

    A character outside ASCII is written as its code point (``[U+2264]``),
    since the document declares no Unicode input beyond the quotes.
    """
    out = []
    run = 0
    for ch in str(s):
        if ch in _ESC:
            out.append(_ESC[ch])
        elif ord(ch) > 126 or (ord(ch) < 32 and ch not in "\n\t"):
            out.append(f"[U+{ord(ch):04X}]")
        elif ch in "\n\t":
            out.append(" ")
        else:
            out.append(ch)
        run = 0 if ch.isspace() else run + 1
        if ch in _BREAK_AFTER or run >= _RUN:
            out.append(r"\allowbreak{}")
            run = 0
    return "".join(out)


def tex_value(v) -> str:
    """A transcription's value typeset: SymPy via ``sympy.latex`` in math, numbers in math, the rest as text."""
    try:
        import sympy as sp
    except ImportError:  # pragma: no cover
        sp = None
    if sp is not None and isinstance(v, sp.Basic):
        return f"$\\displaystyle {sp.latex(v)}$"
    if isinstance(v, bool):
        return r"\textit{" + ("true" if v else "false") + "}"
    if isinstance(v, (int, float, Decimal)):
        return f"${v}$"
    if isinstance(v, (tuple, list)):
        return "(" + ", ".join(tex_value(x) for x in v) + ")"
    if v is None:
        return r"\textit{none}"
    return tex_escape(str(v))


def pdflatex_available() -> str | None:
    """The path of ``pdflatex``, or None when it is not on the PATH."""
    return shutil.which("pdflatex")


def _table(block: Block, width: float = 0.96) -> list[str]:
    n = len(block.columns)
    if n == 2 and block.title is None:
        widths = [0.30, 0.66]
    else:
        widths = [width / n] * n
    spec = "".join(f">{{\\raggedright\\arraybackslash}}p{{{w * 0.94:.3f}\\linewidth}}" for w in widths)
    out = [r"{\footnotesize", rf"\begin{{longtable}}{{{spec}}}", r"\toprule"]
    out.append(" & ".join(r"\textbf{" + tex_escape(c) + "}" for c in block.columns) + r" \\")
    out += [r"\midrule", r"\endhead"]
    for row in block.rows:
        out.append(" & ".join(tex_escape(c) for c in row) + r" \\")
    out += [r"\bottomrule", r"\end{longtable}}"]
    return out


def _diff_table(c: ClaimEntry) -> list[str]:
    out = [r"\begin{longtable}{>{\raggedright\arraybackslash}p{0.18\linewidth}"
           r">{\raggedright\arraybackslash}p{0.37\linewidth}>{\raggedright\arraybackslash}p{0.37\linewidth}}",
           r"\toprule", r"\textbf{part} & \textbf{printed} & \textbf{corrected} \\", r"\midrule", r"\endhead"]
    for part, a, b in c.diff:
        out.append(f"{tex_escape(part)} & {tex_value(a)} & {tex_value(b)} \\\\[4pt]")
    out += [r"\bottomrule", r"\end{longtable}"]
    return out


def _claim(c: ClaimEntry, figures: dict[str, str]) -> list[str]:
    r = c.result
    toc = f"{c.ref}: {r['id']} ({r['verdict']})"
    out = [rf"\subsection*{{{tex_escape(c.heading)}}}", rf"\addcontentsline{{toc}}{{subsection}}{{{tex_escape(toc)}}}",
           rf"\label{{{c.anchor}}}"]
    out.append(rf"Label \texttt{{{tex_escape(r['id'])}}} ({tex_escape(r['kind'])}). "
               rf"\textbf{{Verdict: {tex_escape(r['verdict'])}}} (check: {r.get('seconds', 0.0):.2f}\,s).")
    out.append("")
    if r.get("corrected"):
        out += [r"\textbf{Corrected:} " + tex_escape(r["corrected"]), ""]
    if c.diff:
        out += [r"\noindent The transcription as the check reads it, printed beside corrected:", ""]
        out += _diff_table(c)
    for b in c.blocks:
        if b.title is not None:
            out += [r"\noindent\textit{" + tex_escape(b.title) + "}", ""]
        out += _table(b)
    ev = r.get("evidence", {})
    if "plot" in ev:
        name = figures.get(ev["plot"])
        if name is not None:
            out += [r"\begin{center}", rf"\includegraphics[width=0.8\linewidth]{{{name}}}", "",
                    r"{\small Figure of " + tex_escape(f"{c.ref} ({r['id']}): {ev['plot']}") + "}", r"\end{center}"]
        else:
            out += [r"\textit{Figure " + tex_escape(ev["plot"]) + " is not in the report folder.}", ""]
    if "traceback" in ev:
        out += [r"\begin{small}\begin{verbatim}"] + [line.replace(r"\end{verbatim}", r"\end {verbatim}")
                                                    for line in ev["traceback"].rstrip().split("\n")]
        out += [r"\end{verbatim}\end{small}"]
    return out


def latex(doc: Document, figures: dict[str, str] | None = None) -> str:
    """The document as a LaTeX source; ``figures`` maps a plot's name to the file name to include."""
    figures = figures or {}
    n = sum(doc.counts.values())
    L = [
        r"\documentclass[10pt]{article}",
        r"\usepackage[T1]{fontenc}",
        r"\usepackage{mathptmx}",
        r"\usepackage{courier}",
        r"\usepackage[margin=2cm]{geometry}",
        r"\usepackage{amsmath,amssymb,graphicx,longtable,booktabs,array}",
        r"\usepackage[hidelinks,pdftitle={Audit of the paper}]{hyperref}",
        r"\setlength{\parindent}{0pt}\setlength{\parskip}{4pt}",
        r"\setcounter{tocdepth}{2}",
        r"\emergencystretch=3em",
        r"\begin{document}",
        r"\title{Audit of the paper}",
        r"\author{" + tex_escape(doc.paper) + "}",
        r"\date{}",
        r"\maketitle",
    ]
    if doc.paper_source:
        L.append(r"Equation and section numbers are read from the paper's source, \texttt{"
                 + tex_escape(doc.paper_source) + "}.")
    else:
        L.append(r"\textbf{" + tex_escape(doc.paper_note or "The paper source was not found.") + r"} Claims are "
                 r"headed by their labels and sections by their keys, in the registry's order.")
    L += ["", r"\tableofcontents", r"\section*{Summary}", r"\addcontentsline{toc}{section}{Summary}",
          r"\begin{tabular}{lr}", r"\toprule",
          r"\textbf{verdict} & \textbf{claims} \\", r"\midrule"]
    L += [f"{tex_escape(k)} & {v} \\\\" for k, v in sorted(doc.counts.items())]
    L += [r"\midrule", f"all & {n} \\\\", r"\bottomrule", r"\end{tabular}", ""]
    if doc.wall_seconds is not None:
        L.append(f"Wall time of this run's checks: {doc.wall_seconds:.1f}\\,s (measured by "
                 r"\texttt{python -m verify audit} from the first check's start to the last one's end); "
                 f"the claims' own check times add up to {doc.check_seconds:.1f}\\,s.")
    else:
        L.append(f"The claims' own check times add up to {doc.check_seconds:.1f}\\,s.")
    if doc.errors:
        L.append("Checks that failed to run: " + ", ".join(tex_escape(i) for i in doc.errors) + ".")
    L += ["", r"\section*{Errata}", r"\addcontentsline{toc}{section}{Errata}"]
    if not doc.errata:
        L.append("None found among the claims checked.")
    for c in doc.errata:
        r = c.result
        L += [rf"\subsection*{{{tex_escape(c.ref)} ({tex_escape(r['verdict'])}), p.~\pageref{{{c.anchor}}}}}",
              r"\textbf{Printed:} " + tex_escape(r["statement"]), ""]
        if c.diff:
            L += _diff_table(c)
        if r.get("corrected"):
            L += [r"\textbf{Corrected:} " + tex_escape(r["corrected"]), ""]
    for s in doc.sections:
        L += [rf"\section*{{{tex_escape(s.heading)}}}",
              rf"\addcontentsline{{toc}}{{section}}{{{tex_escape(s.heading)}}}",
              rf"\label{{{s.anchor}}}"]
        for c in s.claims:
            L += _claim(c, figures)
    L += [r"\end{document}", ""]
    return "\n".join(L)


def build_pdf(doc: Document, outdir: Path, passes: int = 2) -> Path:
    """Write ``outdir/audit.tex`` and typeset it to ``outdir/audit.pdf`` (needs ``pdflatex``).

    Figures named in the evidence are copied from ``outdir`` into the build
    folder under plain names.  Raises ``RuntimeError`` (with the end of the
    log) when ``pdflatex`` is absent or fails.
    """
    exe = pdflatex_available()
    if exe is None:
        raise RuntimeError("pdflatex is not on the PATH")
    outdir = Path(outdir)
    with tempfile.TemporaryDirectory(prefix="audit-tex-") as tmp:
        tmp = Path(tmp)
        figures = {}
        for c in doc.claims:
            name = c.result.get("evidence", {}).get("plot")
            if isinstance(name, str) and name not in figures and (outdir / name).is_file():
                figures[name] = f"figure{len(figures) + 1}.png"
                shutil.copyfile(outdir / name, tmp / figures[name])
        source = latex(doc, figures)
        (tmp / "audit.tex").write_text(source, encoding="utf-8")
        tex_tmp = outdir / "audit.tex.new"
        tex_tmp.write_text(source, encoding="utf-8")
        os.replace(tex_tmp, outdir / "audit.tex")
        for i in range(passes):
            proc = subprocess.run([exe, "-interaction=nonstopmode", "-halt-on-error", "audit.tex"],
                                  cwd=tmp, capture_output=True, text=True, errors="replace")
            if proc.returncode != 0:
                tail = "\n".join(proc.stdout.splitlines()[-30:])
                raise RuntimeError(f"pdflatex failed on {outdir / 'audit.tex'} (pass {i + 1}):\n{tail}")
        pdf_tmp = outdir / "audit.pdf.new"
        shutil.copyfile(tmp / "audit.pdf", pdf_tmp)
        os.replace(pdf_tmp, outdir / "audit.pdf")
    return outdir / "audit.pdf"
