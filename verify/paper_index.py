"""The paper's numbering, read from its LaTeX source: sections, equations, figures.

The audit's report heads each claim by the number the paper prints beside
it, and orders its sections as the paper does.  Nothing here is typed in:
:func:`read` walks the source (comments stripped) and counts as LaTeX would
for the paper's class (REVTeX 4, ``pre``):

* ``\\section`` is numbered I, II, ... (Roman), ``\\subsection`` A, B, ...
  within it, ``\\subsubsection`` 1, 2, ...; a starred command is not
  numbered; after ``\\appendix`` sections are lettered A, B, ...
  ("Appendix A").
* Equations are numbered 1, 2, ... through the main text; in the appendices
  they restart in each appendix with its letter (A1, A2, ..., B1, ...).  A
  ``subequations`` block takes one number N and numbers its rows Na, Nb, ...
* Numbered displays: ``equation``, ``align``, ``eqnarray``, ``gather``,
  ``multline`` (unstarred); each row of a multi-row display (``align``,
  ``eqnarray``, ``gather``, ``flalign``, ``alignat``: rows split at a ``\\\\``
  of the display itself, not of an ``array`` or ``split`` inside it) takes a
  number unless it carries ``\\nonumber`` or ``\\notag``; ``equation`` and
  ``multline`` take one number however many lines they have; a ``\\tag{x}``
  row prints ``x``.
* Figures (``figure``, ``figure*``) are numbered 1, 2, ... in order.

A ``\\label`` names the number of the row it sits in.  Two cases differ from
what ``\\ref`` would print, and the report gives the number a reader sees
beside the display instead: a label in an unnumbered row of a display names
that display's next numbered row (or its last one); a label between
``\\begin{subequations}`` and its first display names the block's number N.
A label inside a figure names the figure; right after a sectioning command,
the section.

References
----------
REVTeX 4 Author's Guide (American Physical Society), "Appendices" and
"Equations"; the amsmath User's Guide, Sec. 3.11 (subequations).
"""

from __future__ import annotations

import functools
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

__all__ = ["PaperIndex", "Section", "read", "default_path", "equation_numbers", "strip_comments", "to_plain"]

_DISPLAYS = ("equation", "align", "eqnarray", "gather", "multline", "flalign", "alignat")
_MULTIROW = ("align", "eqnarray", "gather", "flalign", "alignat")  # one number per row
_SECTION_LEVELS = {"section": 1, "subsection": 2, "subsubsection": 3}


def default_path() -> Path:
    """The paper's source: ``$WF_PAPER``, else ``../shared/paper/`` beside the project (as the tests)."""
    env = os.environ.get("WF_PAPER")
    if env:
        return Path(env)
    root = Path(__file__).resolve().parent.parent
    return root.parent / "shared" / "paper" / "wrinkles-folds-finite-sheet.tex"


@dataclass(frozen=True)
class Section:
    """A numbered section of the paper: its label, number as printed, title (LaTeX) and depth."""

    label: str
    number: str
    title: str
    level: int
    appendix: bool
    position: int

    def heading(self, numbers: dict[str, str] | None = None) -> str:
        """``"III C. Pressure, ..."`` or ``"Appendix A. Exact ..."``: the title in plain text.

        ``numbers`` maps labels to numbers, for a ``\\ref`` in the title.
        """
        prefix = f"Appendix {self.number}" if self.appendix and self.level == 1 else self.number
        return f"{prefix}. {to_plain(self.title, numbers)}"


@dataclass
class PaperIndex:
    """Numbers and positions of the paper's labels (see the module docstring)."""

    path: Path
    sections: dict[str, Section] = field(default_factory=dict)
    #: label -> equation number as printed ("12", "1a", "A3")
    equations: dict[str, str] = field(default_factory=dict)
    #: label -> figure number ("5")
    figures: dict[str, str] = field(default_factory=dict)
    #: label -> character offset in the comment-stripped source (the paper's order)
    positions: dict[str, int] = field(default_factory=dict)
    #: label -> label of the section it lies in (deepest numbered one)
    section_of: dict[str, str] = field(default_factory=dict)

    def number(self, label: str) -> str | None:
        """The equation or figure number of ``label``, or None when it has none."""
        return self.equations.get(label) or self.figures.get(label)


def strip_comments(text: str) -> str:
    """Drop ``%`` comments (an escaped ``\\%`` stays), keeping every line's newline."""
    return re.sub(r"(?<!\\)%.*", "", text)


def _roman(n: int) -> str:
    vals = ((10, "X"), (9, "IX"), (5, "V"), (4, "IV"), (1, "I"))
    out = ""
    for v, s in vals:
        while n >= v:
            out, n = out + s, n - v
    return out


def _alph(n: int) -> str:
    return chr(ord("A") + n - 1)


def _braced(text: str, i: int) -> tuple[str, int]:
    """The balanced ``{...}`` group starting at ``text[i] == '{'``: (content, index after it)."""
    if i >= len(text) or text[i] != "{":
        raise ValueError(f"paper source: expected '{{' at offset {i}")
    depth = 0
    for j in range(i, len(text)):
        if text[j] == "{" and text[j - 1] != "\\":
            depth += 1
        elif text[j] == "}" and text[j - 1] != "\\":
            depth -= 1
            if depth == 0:
                return text[i + 1:j], j + 1
    raise ValueError(f"paper source: unbalanced braces from offset {i}")


_TOKEN = re.compile(
    r"\\(?P<sec>section|subsection|subsubsection)(?P<star>\*?)\s*(?=[\[{])"
    r"|\\(?P<appendix>appendix)\b"
    r"|\\begin\{(?P<begin>[a-zA-Z*]+)\}"
    r"|\\end\{(?P<end>[a-zA-Z*]+)\}"
    r"|\\label\{(?P<label>[^}]*)\}"
    r"|\\(?P<nonum>nonumber|notag)\b"
    r"|\\tag\*?\{(?P<tag>[^}]*)\}"
    r"|(?P<row>\\\\)"
)


def read(path: Path | str | None = None) -> PaperIndex:
    """Parse the paper's LaTeX at ``path`` (default :func:`default_path`) into a :class:`PaperIndex`.

    Raises ``FileNotFoundError`` naming the path when the file is absent and
    ``ValueError`` when the source cannot be parsed (an unbalanced group or
    environment).
    """
    path = Path(path) if path is not None else default_path()
    if not path.is_file():
        raise FileNotFoundError(f"the paper's LaTeX source is not at {path} (set WF_PAPER to its path)")
    text = strip_comments(path.read_text(encoding="utf-8", errors="replace"))
    idx = PaperIndex(path=path)
    counters = {1: 0, 2: 0, 3: 0}
    appendix = False
    eq = 0  # the equation counter (restarts per appendix)
    fig = 0
    current_section = None  # ("pending", ...) until the command's label is read
    labeled_section: str | None = None
    sec_numbers: dict[int, str] = {}
    last_section_end = -1  # offset just after the latest sectioning command
    display = None  # the open numbered display: {"rows": [[labels], ...], "numbered": [...], ...}
    sub = None  # the open subequations block: {"n": N, "rows": 0, "pending": [labels]}
    in_figure = False
    fig_labels: list[str] = []
    env_stack: list[str] = []

    def eq_prefix():
        return sec_numbers.get(1, "") if appendix else ""

    def next_number():
        nonlocal eq
        if sub is not None:
            sub["rows"] += 1
            return f"{eq_prefix()}{sub['n']}{chr(ord('a') + sub['rows'] - 1)}"
        eq += 1
        return f"{eq_prefix()}{eq}"

    def close_row(final=False):
        row = display["row"]
        if final and not row["labels"] and not row["content"].strip() and not row["tag"] and display["rows"]:
            return  # a trailing \\ before \end{...}: no row
        if row["tag"] is not None:
            row["number"] = f"{row['tag']}"
        elif row["numbered"]:
            row["number"] = next_number()
        display["rows"].append(row)
        display["row"] = {"labels": [], "numbered": True, "tag": None, "content": "", "number": None}

    def finish_display():
        rows = display["rows"]
        numbered = [r["number"] for r in rows if r["number"] is not None]
        for i, r in enumerate(rows):
            num = r["number"]
            if num is None:
                later = [x["number"] for x in rows[i + 1:] if x["number"] is not None]
                num = later[0] if later else (numbered[-1] if numbered else None)
            for lab in r["labels"]:
                if num is not None:
                    idx.equations[lab] = num

    pos = 0
    for m in _TOKEN.finditer(text):
        if display is not None:
            display["row"]["content"] += text[pos:m.start()]
        pos = m.end()
        if m.group("sec"):
            name = m.group("sec")
            j = m.end()
            if text[j] == "[":  # optional short title
                j = text.index("]", j) + 1
                while text[j].isspace():
                    j += 1
            title, after = _braced(text, j)
            pos = after
            last_section_end = after
            if m.group("star"):
                continue
            level = _SECTION_LEVELS[name]
            counters[level] += 1
            for deeper in range(level + 1, 4):
                counters[deeper] = 0
            if level == 1:
                sec_numbers = {1: _alph(counters[1]) if appendix else _roman(counters[1])}
                if appendix:
                    eq = 0
            elif level == 2:
                sec_numbers = {1: sec_numbers.get(1, "?"), 2: _alph(counters[2])}
            else:
                sec_numbers = {**{k: v for k, v in sec_numbers.items() if k < 3}, 3: str(counters[3])}
            number = " ".join(sec_numbers[k] for k in sorted(sec_numbers))
            current_section = ("pending", number, title, level, m.start())
            continue
        if m.group("appendix"):
            appendix = True
            counters = {1: 0, 2: 0, 3: 0}
            continue
        if m.group("begin"):
            env = m.group("begin")
            env_stack.append(env)
            if env == "subequations":
                eq += 1
                sub = {"n": eq, "rows": 0, "pending": []}
            elif env in _DISPLAYS:
                display = {"env": env, "rows": [], "start": m.start(),
                           "row": {"labels": [], "numbered": True, "tag": None, "content": "", "number": None}}
            elif env.endswith("*") and env[:-1] in _DISPLAYS:
                display = None
            elif env in ("figure", "figure*"):
                in_figure, fig_labels = True, []
                fig += 1
            continue
        if m.group("end"):
            env = m.group("end")
            if not env_stack or env_stack[-1] != env:
                raise ValueError(f"paper source: \\end{{{env}}} at offset {m.start()} closes "
                                 f"{env_stack[-1] if env_stack else 'nothing'}")
            env_stack.pop()
            if env in _DISPLAYS and display is not None:
                close_row(final=True)
                finish_display()
                display = None
            elif env == "subequations":
                for lab in sub["pending"]:
                    idx.equations[lab] = f"{eq_prefix()}{sub['n']}"
                sub = None
            elif env in ("figure", "figure*"):
                for lab in fig_labels:
                    idx.figures[lab] = str(fig)
                in_figure = False
            continue
        if m.group("label") is not None:
            lab = m.group("label")
            idx.positions.setdefault(lab, m.start())
            if isinstance(current_section, tuple) and text[last_section_end:m.start()].strip() == "":
                _, number, title, level, start = current_section
                idx.sections[lab] = Section(lab, number, title, level, appendix, start)
                current_section = labeled_section = lab
                continue
            current_section = None
            if labeled_section is not None:
                idx.section_of[lab] = labeled_section
            if display is not None:
                display["row"]["labels"].append(lab)
            elif sub is not None:
                sub["pending"].append(lab)
            elif in_figure:
                fig_labels.append(lab)
            continue
        if display is None:
            continue
        if m.group("nonum"):
            display["row"]["numbered"] = False
        elif m.group("tag") is not None:
            display["row"]["tag"] = m.group("tag")
        elif m.group("row") and display["env"] in _MULTIROW and env_stack[-1] == display["env"]:
            close_row()
    if env_stack:
        raise ValueError(f"paper source: environments left open at the end: {env_stack}")
    return idx


@functools.lru_cache(maxsize=8)
def _equations(path: str, mtime_ns: int) -> tuple[tuple[str, str], ...]:
    return tuple(read(path).equations.items())


def equation_numbers(path: Path | str | None = None) -> dict[str, str]:
    """``{label: printed number}`` of the paper's equations: :attr:`PaperIndex.equations` of :func:`read`.

    Read once per file and modification time (the scenes ask for the
    numbers of every label they draw); each call returns a new dict.
    Raises ``FileNotFoundError`` naming the path when the source is absent.

    Examples
    --------
    >>> n = equation_numbers()          # doctest: +SKIP
    >>> n["param-eq-xh"], n["param-eq-x"], n["delta-phi"]   # doctest: +SKIP
    ('1', '1a', '2')
    """
    p = Path(path) if path is not None else default_path()
    if not p.is_file():
        raise FileNotFoundError(f"the paper's LaTeX source is not at {p} (set WF_PAPER to its path)")
    return dict(_equations(str(p.resolve()), p.stat().st_mtime_ns))


_GREEK = ("alpha beta gamma delta epsilon varepsilon zeta eta theta kappa lambda mu nu xi pi rho sigma "
          "tau phi varphi chi psi omega Gamma Delta Theta Lambda Xi Pi Sigma Phi Psi Omega").split()


def to_plain(latex: str, numbers: dict[str, str] | None = None) -> str:
    """A LaTeX fragment (a section title) as plain text: ``$\\Delta_{\\text{F}}$`` -> ``Delta_F``.

    ``\\ref{x}`` becomes ``numbers[x]`` when given, else ``x``.
    """
    s = re.sub(r"\\(?:eq)?ref\{([^}]*)\}", lambda m: (numbers or {}).get(m.group(1), m.group(1)), latex)
    s = re.sub(r"\\(?:text|mathrm|textrm|emph|textit|textbf|it|rm)\s*\{([^{}]*)\}", r"\1", s)
    s = re.sub(r"\\(" + "|".join(_GREEK) + r")(?![A-Za-z])\s*", r"\1", s)
    s = s.replace("~", " ").replace("$", "")
    s = re.sub(r"_\{([^{}]*)\}", r"_\1", s)
    s = re.sub(r"\\[a-zA-Z]+\s*", "", s)
    s = s.replace("{", "").replace("}", "")
    return re.sub(r"\s+", " ", s).strip()
