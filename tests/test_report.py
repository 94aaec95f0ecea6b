"""The audit's report as a document: report.md's shape, the paper's numbering, audit.pdf.

One small audit (a few fast claims from six sections, four errata among
them) is run once through the command line; the tests read what it wrote.
The paper's equation numbers (:mod:`verify.paper_index`, the one counter the
report and the scenes use) are checked three ways: against a count of the
paper's displays made here by a different method (regular expressions over
whole environments, not the token walk), on a small source worked out by hand,
and (slow) against the numbers pdflatex writes to the ``.aux`` file.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import sympy as sp

from verify import paper_index, report_doc, report_tex
from verify.claims import REGISTRY

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")

# fast checks: an equation of Sec. II, an erratum with a SymPy correction (Eq. profile-period), one
# with a dict (q-s0), a wrong text claim with a SymPy correction, a Landau equation, an appendix row
SMALL = ("main-equation,profile-period,profile-period-hinged,q-s0,text:scaling-prefactor,Deltacc,sn,"
         "amp-wrinkle,text:DeltaF-L3.5")


def _require_tool(name: str) -> str:
    """The tool's path; skip outside CI when it is absent, fail in CI (where .ci/run installs it)."""
    path = shutil.which(name)
    if path:
        return path
    if os.environ.get("CI"):
        pytest.fail(f"{name} not on the PATH: in CI it must be present (.ci/run installs texlive and poppler-utils)")
    pytest.skip(f"{name} not on the PATH (outside CI: skipped)")


@pytest.fixture(scope="module")
def small(tmp_path_factory, paper_path):
    out = tmp_path_factory.mktemp("report")
    t0 = time.perf_counter()
    proc = subprocess.run(
        [sys.executable, "-m", "verify", "audit", "--only", SMALL, "--out", str(out), "--quiet",
         "--paper", str(paper_path)],
        capture_output=True, text=True,
    )
    elapsed = time.perf_counter() - t0
    assert proc.returncode == 0, proc.stderr
    return {"dir": out, "md": (out / "report.md").read_text(), "data": json.loads((out / "audit.json").read_text()),
            "elapsed": elapsed, "stdout": proc.stdout}


# --------------------------------------------------------------------------- an independent count
def _independent_numbers(tex: str) -> dict[str, str]:
    """label -> equation number, from whole environments matched by regular expressions.

    Main text: 1, 2, ...; after \\appendix each \\section restarts the count with its letter.
    A subequations block is one number N with rows Na, Nb, ...; a row holding \\nonumber takes no
    number and its label goes to the display's next numbered row.
    """
    tex = re.sub(r"(?<!\\)%[^\n]*", "", tex)
    main, _, appendix = tex.partition("\\appendix")
    parts = [("", main)] + [(chr(ord("A") + i), body)
                            for i, body in enumerate(re.split(r"\\section\*?\{", appendix)[1:])]
    numbers: dict[str, str] = {}
    labels = lambda s: re.findall(r"\\label\{([^}]+)\}", s)  # noqa: E731
    for prefix, body in parts:
        n = 0
        for b in re.finditer(r"\\begin\{(subequations|equation|align|eqnarray)\}(.*?)\\end\{\1\}", body, re.S):
            env, inner = b.group(1), b.group(2)
            if env == "equation":
                n += 1
                for lab in labels(inner):
                    numbers[lab] = f"{prefix}{n}"
                continue
            if env == "subequations":
                n += 1
                disp = re.search(r"\\begin\{(align|eqnarray)\}(.*?)\\end\{\1\}", inner, re.S)
                for lab in labels(inner[:disp.start()]):
                    numbers[lab] = f"{prefix}{n}"
                rows, names = disp.group(2), [f"{prefix}{n}{c}" for c in "abcdefghij"]
            else:
                rows, names = inner, None
            waiting = []
            k = 0
            for row in [r for r in re.split(r"\\\\", rows) if r.strip()]:
                if "\\nonumber" in row:
                    waiting += labels(row)
                    continue
                if names is None:
                    n += 1
                    name = f"{prefix}{n}"
                else:
                    name, k = names[k], k + 1
                for lab in waiting + labels(row):
                    numbers[lab] = name
                waiting = []
    return numbers


def test_equation_numbers_match_an_independent_count(paper_path):
    tex = paper_path.read_text()
    independent = _independent_numbers(tex)
    parsed = paper_index.read(paper_path).equations
    # every label the regex count numbers, the parser numbers the same (the appendix and
    # subequations included); a handful named here so that an empty count cannot pass
    for lab in ("main-equation", "energy4", "mtau", "H1star", "Deltacc", "param-eq-x", "sn", "beta-eq",
                "amp-wrinkle", "delta-period", "P-above-transition", "def-deltaP"):
        assert lab in independent, lab
    diffs = {lab: (num, parsed.get(lab)) for lab, num in independent.items() if parsed.get(lab) != num}
    assert not diffs, f"label: (independent count, parser) {diffs}"
    # the parser finds no numbered label the count misses
    assert set(parsed) == set(independent)


def test_equation_numbers_follow_latex_rules(tmp_path):
    """A small source whose numbers follow from LaTeX's rules (worked out by hand, in the comments)."""
    src = r"""
\begin{equation}\label{one}a\end{equation}                         % (1)
% \begin{equation}\label{commented}c\end{equation}                 not an equation
\begin{subequations}\label{two}                                     % (2), rows (2a), (2b)
\begin{align}\label{two-a} a \\ \label{two-b} b \end{align}
\end{subequations}
\begin{align}\label{carried} a \nonumber \\ b \\ \label{four} c \\ \end{align}  % (3) carries the label, (4); no row after the last \\
\begin{eqnarray}\label{five} a &=& b \end{eqnarray}                 % (5)
\begin{equation*}\label{unnumbered} a \end{equation*}              % no number: not an equation label
\begin{align}\label{six} a \\ b \tag{T}\label{tagged} \\ c \notag \label{last} \end{align} % (6), (T); a label
                                                                    % in a last unnumbered row: the display's last number
\begin{gather}\label{seven} a \\ \label{eight} b \end{gather}      % (7), (8)
\begin{multline}\label{nine} a \\ b \end{multline}                 % (9): one number for all its lines
\begin{equation}\label{ten}\begin{split}a\\ b\end{split}\end{equation}  % (10): one number
\begin{align}\label{eleven} a = \begin{cases} b \\ c \end{cases} \\ \label{twelve} d \end{align} % (11), (12)
\appendix
\section{First}\label{app-first}                                    % a section, not an equation
\begin{equation}\label{A-one}a\end{equation}                        % (A1)
\section{Second}
\begin{subequations}\label{B-one}\begin{align}\label{B-one-a}a\\ \label{B-one-b}b\end{align}\end{subequations} % (B1a), (B1b)
"""
    p = tmp_path / "paper.tex"
    p.write_text(src)
    n = paper_index.read(p).equations
    assert n == {"one": "1", "two": "2", "two-a": "2a", "two-b": "2b", "carried": "3", "four": "4", "five": "5",
                 "six": "6", "tagged": "T", "last": "T", "seven": "7", "eight": "8", "nine": "9", "ten": "10", "eleven": "11",
                 "twelve": "12",
                 "A-one": "A1", "B-one": "B1", "B-one-a": "B1a", "B-one-b": "B1b"}
    assert paper_index.equation_numbers(p) == n


@pytest.mark.slow
def test_equation_numbers_against_pdflatex(tmp_path, paper_path):
    """The paper's numbers against the ones LaTeX itself writes to the .aux file.

    revtex4 is not installed here: the paper is compiled as an article, with revtex's appendix numbering
    (A1, B1, ... reset per section) added after ``\\appendix``; amsmath numbers the rest as revtex does.
    """
    _require_tool("pdflatex")
    s = paper_path.read_text()
    s = re.sub(r"\\documentclass\[[^]]*\]\{revtex4\}", lambda m: (
        r"\documentclass{article}\newcommand{\affiliation}[1]{}\newcommand{\email}[1]{}\newcommand{\pacs}[1]{}"
        r"\newenvironment{acknowledgments}{}{}"), s, count=1)
    s = s.replace(r"\appendix", r"\appendix\makeatletter\renewcommand\theequation{\Alph{section}\arabic{equation}}"
                                r"\@addtoreset{equation}{section}\setcounter{equation}{0}\makeatother", 1)
    (tmp_path / "t.tex").write_text(s)
    subprocess.run(["pdflatex", "-interaction=nonstopmode", "-draftmode", "t.tex"], cwd=tmp_path,
                   capture_output=True, timeout=120)
    aux = (tmp_path / "t.aux").read_text()
    latex = dict(re.findall(r"\\newlabel\{([^}]*)\}\{\{([^}]*)\}", aux))
    ours = paper_index.read(paper_path).equations
    assert len(ours) >= 80
    bad = {k: (v, latex.get(k)) for k, v in ours.items() if latex.get(k) != v}
    assert not bad, bad


def test_sections_numbered_in_the_paper_order(paper_path):
    tex = re.sub(r"(?<!\\)%[^\n]*", "", paper_path.read_text())
    # a section's label follows its command, as in tests/test_audit.py
    found = re.findall(r"\\(section|subsection|subsubsection)(\*?)\{((?:[^{}]|\{[^{}]*(?:\{[^{}]*\}[^{}]*)*\})*)\}"
                       r"\s*\\label\{([^}]+)\}", tex)
    idx = paper_index.read(paper_path)
    assert [f[3] for f in found] == sorted(idx.sections, key=lambda k: idx.sections[k].position)
    # revtex numbering: Roman sections; appendices lettered after \appendix
    assert idx.sections["sec_system"].number == "II"
    assert idx.sections["sec_limit_m0"].number == "IV B 1"
    assert idx.sections["scaling"].heading() == "Appendix C. Scaling approach"


# --------------------------------------------------------------------------- report.md
def _toc(md: str) -> list[tuple[str, str]]:
    block = md.split("## Contents", 1)[1].split("<a id=", 1)[0]
    return re.findall(r"^\s*- \[(.*)\]\(#([^)]+)\)$", block, re.M)


def test_toc_entries_match_the_headings(small):
    md = small["md"]
    toc = _toc(md)
    heads = re.findall(r'^<a id="([^"]+)"></a>\n\n#{2,3} (.*)$', md, re.M)
    assert toc and [(t, a) for t, a in toc] == [(h, a) for a, h in heads]
    # every heading after the contents is in it
    body = md.split("## Contents", 1)[1]
    assert len(re.findall(r"^#{2,3} ", body, re.M)) == len(toc)


def test_every_claim_exactly_once_in_the_paper_order(small, paper_path):
    md, data = small["md"], small["data"]
    idx = paper_index.read(paper_path)
    ids = [r["id"] for r in data["claims"]]
    for cid in ids:
        assert md.count(f'<a id="{report_doc._anchor("claim", cid)}"></a>') == 1, cid
        assert md.count(f"Label `{cid}` (") == 1, cid
    # the section headings appear in the order of the sections in the paper
    order = [a for a, _ in re.findall(r'^<a id="(sec-[^"]+)"></a>\n\n## (.*)$', md, re.M)]
    labels = [a[len("sec-"):] for a in order]
    assert labels == sorted(labels, key=lambda k: idx.sections[k].position)
    assert len(labels) == len({r["section"] for r in data["claims"]})


def test_headings_carry_the_equation_numbers(small, paper_path):
    md = small["md"]
    independent = _independent_numbers(paper_path.read_text())
    for cid in ("main-equation", "Deltacc", "sn", "amp-wrinkle", "profile-period"):
        heading = f"### {report_doc.md_text(f'Eq. ({independent[cid]}): ' + REGISTRY[cid].statement)}"
        assert heading in md.splitlines(), heading
    # a sentence of the text is headed by itself, quoted
    st = REGISTRY["text:DeltaF-L3.5"].statement
    assert f"### {report_doc.md_text(chr(0x201C) + st + chr(0x201D))}" in md.splitlines()


def _leaves(v):
    if isinstance(v, dict):
        for k, x in v.items():
            yield str(k)
            yield from _leaves(x)
    elif isinstance(v, list) and not all(x is None or isinstance(x, (str, int, float, bool)) for x in v):
        for x in v:
            yield from _leaves(x)
    else:
        yield report_doc.fmt_value(v)


def test_evidence_in_full_and_nothing_cut(small):
    md, data = small["md"], small["data"]
    for r in data["claims"]:
        for leaf in _leaves({k: v for k, v in r["evidence"].items() if k not in ("plot", "traceback")}):
            for part in leaf.split("\n"):
                assert report_doc.md_text(part) in md, (r["id"], part)
        assert report_doc.md_text(r["derived"]) in md
    # the old report cut long JSON with " ..."
    assert not [line for line in md.splitlines() if line.rstrip().endswith(" ...")]


def test_each_fact_once_and_errata_link_to_their_claims(small):
    md, data = small["md"], small["data"]
    errata = md.split("## Errata", 1)[1].split('<a id="sec-', 1)[0]
    for r in data["claims"]:
        if r["id"] in data["errata"]:
            assert f"(#{report_doc._anchor('claim', r['id'])})" in errata, r["id"]
            assert md.count(report_doc.md_text(r["corrected"])) == 1, r["id"]
        # evidence appears under its claim only, not under the errata
        assert "| quantity | value |" not in errata


def test_summary_counts_and_wall_time(small):
    md, data = small["md"], small["data"]
    counts = {}
    for r in data["claims"]:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
    for verdict, n in counts.items():
        assert f"| {verdict} | {n} |" in md
    m = re.search(r"Wall time of this run's checks: ([0-9.]+) s", md)
    assert m, "the summary states the run's wall time"
    # a wall time of this run: within the elapsed time of the command that wrote it
    assert 0 < float(m.group(1)) <= small["elapsed"]
    assert f"{float(m.group(1)):.1f} s wall time" in small["stdout"]


def test_json_keeps_the_whole_evidence(small):
    from verify.audit import run_checks, select, to_json

    again = to_json(run_checks(select("sn,text:DeltaF-L3.5"), progress=False))
    got = {r["id"]: r for r in small["data"]["claims"]}
    for r in again["claims"]:
        assert got[r["id"]]["evidence"] == json.loads(json.dumps(r["evidence"]))
        assert got[r["id"]]["verdict"] == r["verdict"]


def test_report_without_the_paper_says_so(small, tmp_path):
    from verify.audit import write_report

    write_report(small["data"], tmp_path, paper=tmp_path / "absent.tex", pdf=False)
    md = (tmp_path / "report.md").read_text()
    assert "was not found at" in md
    assert "### main-equation: " in md
    assert json.loads((tmp_path / "audit.json").read_text()) == small["data"]


# --------------------------------------------------------------------------- audit.pdf
def _pdftext(pdf: Path, layout: bool = False) -> str:
    exe = _require_tool("pdftotext")
    args = [exe] + (["-layout"] if layout else []) + [str(pdf), "-"]
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


def test_pdf_typeset_with_contents_errata_and_counts(small):
    _require_tool("pdflatex")
    pdf, tex = small["dir"] / "audit.pdf", (small["dir"] / "audit.tex").read_text()
    assert pdf.is_file(), small["stdout"]
    text = _pdftext(pdf, layout=True)
    assert "Contents" in text
    for cid in ("main-equation", "q-s0", "text:scaling-prefactor"):
        assert re.search(rf"{re.escape(cid)} \(\S+\) \.", text), cid  # its line in the contents
    counts = {}
    for r in small["data"]["claims"]:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
    for verdict, n in counts.items():
        assert re.search(rf"^\s*{re.escape(verdict)}\s+{n}\s*$", text, re.M), verdict
    # the corrected equations typeset beside the printed ones, from the transcriptions
    for cid in ("profile-period", "text:scaling-prefactor"):
        c = REGISTRY[cid]
        assert sp.latex(c.transcription("corrected")) in tex
        assert sp.latex(c.transcription("paper")) in tex
    flat = " ".join(_pdftext(pdf).split())
    assert "part printed corrected whole 1 12 π2" in flat  # b/d: printed 1, corrected 12/pi^2
    assert "Corrected: h(s) = -(2k/q)[cn(q(s+s0),k)" in flat


def test_latex_escapes_claim_text(tmp_path):
    """Text from a claim is typeset verbatim: LaTeX commands in it are not run."""
    _require_tool("pdflatex")
    nasty = r"\input{/etc/hostname} $x^2$ & # % _ ~ {a} <b> | \\ \end{document} ''x'' -- a`!`"
    data = {"paper": "P & Q", "errata": ["x:1"], "errors": [], "pending": [],
            "claims": [{"id": "x:1", "section": "s_1", "kind": "text", "statement": nasty, "derived": nasty,
                        "verdict": "wrong", "corrected": nasty + " (corrected)", "seconds": 0.0,
                        "evidence": {nasty: nasty, "nested": {"a%b": [1.5, 2], "le": "\u2264"},
                                     "records": [{"k": nasty}]}}]}
    doc = report_doc.build(data, None, paper_note="no paper")
    report_tex.build_pdf(doc, tmp_path)
    flat = " ".join(_pdftext(tmp_path / "audit.pdf").split())
    assert r"\input{/etc/hostname} $x^2$ & # % _ ~ {a} <b> | \\ \end{document} ''x'' -- a`!`" in flat
    assert "[U+2264]" in flat


def test_long_and_nested_evidence_rendered_in_full():
    """Long strings, long lists, wide and deep records: every leaf appears whole in the Markdown."""
    long_text = " ".join(f"word{i}" for i in range(900))
    wide = {f"row{i}": {f"col{j}": i * j for j in range(9)} for i in range(3)}  # too wide: flattened
    deep = {"a": {"b": {"c": [{"x": 1, "y": [1, 2]}, {"x": 2, "z": "..."}]}}}
    ev = {"route": "r", "long": long_text, "list": list(range(400)), "wide": wide, "deep": deep,
          "records": [{"k": i, "v": str(i) * 30} for i in range(40)]}
    data = {"paper": "P", "errata": [], "errors": [], "pending": [],
            "claims": [{"id": "x:1", "section": "s", "kind": "text", "statement": "s", "derived": "d" * 3000,
                        "verdict": "holds", "seconds": 0.0, "evidence": ev}]}
    md = report_doc.markdown(report_doc.build(data, None))
    for leaf in list(_leaves(ev)) + ["d" * 3000]:
        assert report_doc.md_text(leaf) in md, leaf[:60]
    assert "<details>" in md  # the 40 records are folded, not cut


def test_audit_diff_sees_values_not_timings(small):
    from verify.audit_diff import differences

    base = small["data"]
    same = json.loads(json.dumps(base))
    for r in same["claims"]:
        r["seconds"] += 1.0
    assert differences(base, same) == []
    changed = json.loads(json.dumps(base))
    changed["claims"][0]["evidence"]["route"] = "another"
    changed["claims"][1]["verdict"] = "wrong"
    got = differences(base, changed)
    assert len(got) == 2 and got[0].startswith(changed["claims"][0]["id"])
