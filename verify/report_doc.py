"""The audit as a document: its structure, and its Markdown rendering (``report.md``).

:func:`build` turns the audit's JSON (:func:`verify.audit.to_json`) and the
paper's numbering (:mod:`verify.paper_index`) into a :class:`Document`: a
summary (counts per verdict, the run's wall time), the errata as links, and
one section per section of the paper, in the paper's order, each claim headed
by the number the paper prints beside it (or, for a sentence of the text, the
sentence as transcribed) and followed by its verdict and its evidence.
:func:`markdown` renders it; :mod:`verify.report_tex` typesets the same
document as LaTeX.

The evidence is rendered from each claim's evidence dict in full: scalar
entries (nested ones under a ``a / b`` path) as one table of quantity and
value, a dict of records or a list of records as a table of its own; a block
too long to read in line goes into a ``<details>`` block.  Nothing is cut.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from pathlib import Path

from .paper_index import PaperIndex

__all__ = ["Document", "ClaimEntry", "SectionEntry", "Block", "build", "markdown", "evidence_blocks",
           "md_text", "md_cell", "fmt_value", "transcription_diff", "toc_entries", "read_index"]

#: Blocks with more rows than this, or more characters, go into a details block.
DETAILS_ROWS = 12
DETAILS_CHARS = 2500
#: A table of records with more columns than this is flattened into quantity / value rows.
MAX_COLUMNS = 6


@dataclass
class Block:
    """A piece of evidence: ``rows`` (title None: the claim's own table) or a table of records."""

    title: str | None
    columns: list[str]
    rows: list[list[str]]

    @property
    def size(self) -> int:
        return sum(len(c) for row in self.rows for c in row)

    @property
    def folded(self) -> bool:
        # the claim's own table (title None) is read in line unless it is very long
        scale = 1 if self.title is not None else 3
        return len(self.rows) > scale * DETAILS_ROWS or self.size > scale * DETAILS_CHARS


@dataclass
class ClaimEntry:
    """One claim as the document shows it."""

    result: dict
    ref: str  # short reference: "Eq. (8)", "Fig. 5", "text of Sec. VI"
    heading: str
    anchor: str
    section: str
    blocks: list[Block]
    #: (part, printed, corrected) of the transcriptions, where they differ (errata only)
    diff: list[tuple[str, object, object]] = field(default_factory=list)

    @property
    def id(self) -> str:
        return self.result["id"]


@dataclass
class SectionEntry:
    label: str
    heading: str
    anchor: str
    level: int
    claims: list[ClaimEntry]


@dataclass
class Document:
    paper: str
    paper_source: str | None  # path of the .tex read, or None when absent
    paper_note: str | None  # why the numbering is missing, when it is
    counts: dict[str, int]
    wall_seconds: float | None
    check_seconds: float
    errata: list[ClaimEntry]
    sections: list[SectionEntry]
    errors: list[str]

    @property
    def claims(self) -> list[ClaimEntry]:
        return [c for s in self.sections for c in s.claims]


# --------------------------------------------------------------------------- values
def fmt_value(v) -> str:
    """A JSON value as the report prints it: strings as they are, the rest as JSON (full precision)."""
    if isinstance(v, str):
        return v
    return json.dumps(v, default=str)


def _is_scalar(v) -> bool:
    return v is None or isinstance(v, (str, int, float, bool))


def _is_flat(v) -> bool:
    return _is_scalar(v) or (isinstance(v, list) and all(_is_scalar(x) for x in v))


def _records_table(title, records: list[tuple[str | None, dict]], first: str | None) -> Block | None:
    cols: list[str] = []
    for _, rec in records:
        for k in rec:
            if k not in cols:
                cols.append(k)
    if len(cols) > MAX_COLUMNS:
        return None
    head = ([first] if first is not None else []) + cols
    rows = [([name] if first is not None else []) + [fmt_value(rec[c]) if c in rec else "" for c in cols]
            for name, rec in records]
    return Block(title, head, rows)


def evidence_blocks(evidence: dict, derived: str = "") -> list[Block]:
    """The evidence dict as blocks: first the claim's quantity/value table, then tables of records.

    ``route`` entries come first, then the toolkit's derived value, then the
    rest in the check's order; ``plot`` and ``traceback`` are left to the
    caller (a figure, an error).
    """
    rows: list[list[str]] = []
    tables: list[Block] = []

    def walk(path: str, v):
        if _is_flat(v):
            rows.append([path, fmt_value(v)])
            return
        if isinstance(v, dict) and v and all(isinstance(x, dict) and all(_is_flat(y) for y in x.values())
                                             for x in v.values()):
            t = _records_table(path, [(str(k), x) for k, x in v.items()], "key")
            if t is not None:
                tables.append(t)
                return
        if isinstance(v, list) and v and all(isinstance(x, dict) and all(_is_flat(y) for y in x.values())
                                             for x in v):
            t = _records_table(path, [(None, x) for x in v], None)
            if t is not None:
                tables.append(t)
                return
        if isinstance(v, dict):
            if not v:
                rows.append([path, "{}"])
            for k, x in v.items():
                walk(f"{path} / {k}", x)
            return
        for i, x in enumerate(v):  # a list of structured items
            walk(f"{path} / {i}", x)

    keys = [k for k in evidence if k not in ("plot", "traceback")]
    keys = [k for k in keys if k.startswith("route")] + [k for k in keys if not k.startswith("route")]
    first_other = True
    for k in keys:
        if first_other and not k.startswith("route") and derived:
            rows.append(["derived (toolkit)", derived])
            first_other = False
        walk(str(k), evidence[k])
    if first_other and derived:
        rows.append(["derived (toolkit)", derived])
    out = [Block(None, ["quantity", "value"], rows)] if rows else []
    return out + tables


# --------------------------------------------------------------------------- transcriptions
def _flatten_transcription(v, path=""):
    if isinstance(v, dict):
        out = []
        for k, x in v.items():
            out += _flatten_transcription(x, f"{path} / {k}" if path else str(k))
        return out
    return [(path, v)]


def transcription_diff(claim_id: str) -> list[tuple[str, object, object]]:
    """The parts where a claim's printed and corrected transcriptions differ: (part, printed, corrected).

    Empty when the claim is not registered or carries no corrected transcription.
    """
    from .claims import REGISTRY

    c = REGISTRY.get(claim_id)
    if c is None or c.corrected is None or c.paper is None:
        return []
    printed = dict(_flatten_transcription(c.transcription("paper")))
    corrected = dict(_flatten_transcription(c.transcription("corrected")))
    out = []
    for k in list(printed) + [k for k in corrected if k not in printed]:
        a, b = printed.get(k), corrected.get(k)
        if str(a) != str(b) or type(a) is not type(b):
            out.append((k or "whole", a, b))
    return out


# --------------------------------------------------------------------------- structure
def _anchor(prefix: str, key: str) -> str:
    return prefix + "-" + re.sub(r"[^A-Za-z0-9_-]+", "-", key).strip("-")


def _claim_ref_and_heading(r: dict, index: PaperIndex | None) -> tuple[str, str]:
    cid, kind, st = r["id"], r["kind"], r["statement"]
    num = index.number(cid) if index is not None else None
    sec = index.sections.get(r["section"]) if index is not None else None
    where = f"Sec. {sec.number}" if sec is not None and not sec.appendix else (
        f"App. {sec.number}" if sec is not None else r["section"])
    if index is None:  # no paper source: the label stands for the number
        is_eq = kind.startswith("equation") or kind == "definition"
        return f"{cid}", (f"{cid}: {st}" if is_eq else f"\u201c{st}\u201d")
    if cid in index.figures:
        return f"Fig. {num}", f"Fig. {num}, caption: \u201c{st}\u201d"
    if num is not None:
        return f"Eq. ({num})", f"Eq. ({num}): {st}"
    if kind == "equation-commented":
        return f"commented-out equation {cid}", f"Commented-out equation (not printed): {st}"
    if kind in ("equation", "definition"):
        return f"Eq. {cid}", f"Eq. {cid} (not found in the paper's source): {st}"
    label = {"text": "text", "footnote": "footnote", "caption": "figure caption"}.get(kind, kind)
    return f"{label} of {where}", f"\u201c{st}\u201d"


def build(data: dict, index: PaperIndex | None, *, wall_seconds: float | None = None,
          paper_note: str | None = None) -> Document:
    """The document of an audit's results ``data``; ``index`` None when the paper's source is absent."""
    results = data["claims"]
    counts: dict[str, int] = {}
    for r in results:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
    entries: dict[str, ClaimEntry] = {}
    for r in results:
        ref, heading = _claim_ref_and_heading(r, index)
        diff = transcription_diff(r["id"]) if r["id"] in data.get("errata", []) else []
        entries[r["id"]] = ClaimEntry(r, ref, heading, _anchor("claim", r["id"]), r["section"],
                                      evidence_blocks(r.get("evidence", {}), r.get("derived", "")), diff)
    # sections: the paper's order when known; else the order of first appearance
    by_section: dict[str, list[dict]] = {}
    for r in results:
        by_section.setdefault(r["section"], []).append(r)

    def sec_key(label):
        if index is not None and label in index.sections:
            return (0, index.sections[label].position)
        return (1, list(by_section).index(label))

    sections = []
    for label in sorted(by_section, key=sec_key):
        sec = index.sections.get(label) if index is not None else None
        heading = sec.heading(index.equations) if sec is not None else f"Section {label}"
        # claims in the order of their labels in the paper; a claim without a label (a sentence)
        # stays after the claim the registry lists before it
        keyed, last = [], (sec.position if sec is not None else -1)
        for i, r in enumerate(by_section[label]):
            p = index.positions.get(r["id"]) if index is not None else None
            if p is not None:
                last = p
                keyed.append(((p, 0, i), r))
            else:
                keyed.append(((last, 1, i), r))
        ordered = [entries[r["id"]] for _, r in sorted(keyed, key=lambda t: t[0])]
        sections.append(SectionEntry(label, heading, _anchor("sec", label), sec.level if sec else 1, ordered))
    in_order = [c.id for s in sections for c in s.claims]
    errata = [entries[i] for i in sorted(data.get("errata", []), key=in_order.index)]
    return Document(
        paper=data["paper"],
        paper_source=str(index.path) if index is not None else None,
        paper_note=paper_note,
        counts=counts,
        wall_seconds=wall_seconds,
        check_seconds=sum(r.get("seconds", 0.0) for r in results),
        errata=errata,
        sections=sections,
        errors=list(data.get("errors", [])),
    )


# --------------------------------------------------------------------------- Markdown
_MD_SPECIAL = re.compile(r"([\\`*\[\]$|])")


def md_text(s: str) -> str:
    """Text for a Markdown line: the characters that would start emphasis, code, math or a tag escaped."""
    s = _MD_SPECIAL.sub(r"\\\1", s)
    s = re.sub(r"(?<![A-Za-z0-9])_|_(?![A-Za-z0-9])", r"\\_", s)
    s = re.sub(r"<(?=[A-Za-z/!?])", "&lt;", s)
    return s.replace("\n", " ")


def md_cell(s: str) -> str:
    """Text for a Markdown table cell (as :func:`md_text`, newlines as ``<br>``)."""
    return "<br>".join(md_text(line) for line in str(s).split("\n"))


def _md_table(block: Block) -> list[str]:
    out = ["| " + " | ".join(md_cell(c) for c in block.columns) + " |",
           "| " + " | ".join("---" for _ in block.columns) + " |"]
    out += ["| " + " | ".join(md_cell(c) for c in row) + " |" for row in block.rows]
    return out


def _seconds(x: float) -> str:
    return f"{x:.1f} s"


def _md_claim(c: ClaimEntry) -> list[str]:
    r = c.result
    out = [f'<a id="{c.anchor}"></a>', "", f"### {md_text(c.heading)}", ""]
    out += [f"Label `{r['id']}` ({r['kind']}). **Verdict: {r['verdict']}** (check: {r.get('seconds', 0.0):.2f} s).", ""]
    if r.get("corrected"):
        out += [f"**Corrected:** {md_text(r['corrected'])}", ""]
    if c.diff:
        out += ["The transcription as the check reads it, where printed and corrected differ:", ""]
        out += _md_table(Block(None, ["part", "printed", "corrected"],
                               [[k, str(a), str(b)] for k, a, b in c.diff])) + [""]
    for b in c.blocks:
        table = _md_table(b)
        title = "Evidence" if b.title is None else f"Evidence: {md_text(b.title)}"
        if b.folded:
            out += [f"<details><summary>{title} ({len(b.rows)} rows)</summary>", ""] + table + ["", "</details>", ""]
        else:
            out += ([f"{title}:", ""] if b.title is not None else []) + table + [""]
    ev = r.get("evidence", {})
    if "plot" in ev:
        out += [f"![{md_text(c.ref)}: {md_text(r['id'])}]({ev['plot']})", ""]
    if "traceback" in ev:
        out += ["<details><summary>Traceback</summary>", "", "```", *ev["traceback"].rstrip().split("\n"), "```",
                "", "</details>", ""]
    return out


def toc_entries(doc: Document) -> list[tuple[int, str, str]]:
    """(depth, text, anchor) of the table of contents: the summary, the errata, each section and claim."""
    out = [(0, "Summary", "summary"), (0, "Errata", "errata")]
    for s in doc.sections:
        out.append((0, s.heading, s.anchor))
        out += [(1, c.heading, c.anchor) for c in s.claims]
    return out


def markdown(doc: Document) -> str:
    """The document as Markdown (``report.md``)."""
    n = sum(doc.counts.values())
    lines = ["# Audit of the paper", "", f"Paper: {md_text(doc.paper)}", ""]
    if doc.paper_source:
        lines += [f"Equation and section numbers are read from the paper's source, `{doc.paper_source}`.", ""]
    else:
        lines += [f"**{md_text(doc.paper_note or 'The paper source was not found.')}** "
                  "Claims are headed by their labels and sections by their keys, in the registry's order.", ""]
    lines += ["## Contents", ""]
    for depth, text, anchor in toc_entries(doc):
        lines.append("  " * depth + f"- [{md_text(text)}](#{anchor})")
    lines += ["", '<a id="summary"></a>', "", "## Summary", "", "| verdict | claims |", "| --- | --- |"]
    lines += [f"| {k} | {v} |" for k, v in sorted(doc.counts.items())] + [f"| all | {n} |", ""]
    if doc.wall_seconds is not None:
        lines.append(f"Wall time of this run's checks: {_seconds(doc.wall_seconds)} (measured by "
                     f"`python -m verify audit` from the first check's start to the last one's end); "
                     f"the claims' own check times add up to {_seconds(doc.check_seconds)}.")
    else:
        lines.append(f"The claims' own check times add up to {_seconds(doc.check_seconds)}.")
    if doc.errors:
        lines += ["", "Checks that failed to run: " + ", ".join(f"[{md_text(i)}](#{_anchor('claim', i)})"
                                                                for i in doc.errors) + "."]
    lines += ["", '<a id="errata"></a>', "", "## Errata", ""]
    if not doc.errata:
        lines.append("None found among the claims checked.")
    else:
        lines += ["Claims whose verdict is neither `holds` nor `holds-at-leading-order`; "
                  "each link leads to the claim's statement, correction and evidence.", "",
                  "| claim | where | verdict |", "| --- | --- | --- |"]
        secs = {s.label: s for s in doc.sections}
        for c in doc.errata:
            s = secs.get(c.section)
            lines.append(f"| [{md_cell(c.ref)}](#{c.anchor}) `{c.id}` | [{md_cell(s.heading if s else c.section)}]"
                         f"(#{s.anchor if s else ''}) | {c.result['verdict']} |")
    lines.append("")
    for s in doc.sections:
        lines += [f'<a id="{s.anchor}"></a>', "", f"## {md_text(s.heading)}", ""]
        for c in s.claims:
            lines += _md_claim(c)
    return "\n".join(lines).rstrip() + "\n"


def read_index(path: Path | str | None = None) -> tuple[PaperIndex | None, str | None]:
    """The paper's index, or (None, why) when its source is absent."""
    from . import paper_index

    p = Path(path) if path is not None else paper_index.default_path()
    if not p.exists():
        return None, (f"The paper's LaTeX source was not found at {p} (set WF_PAPER or --paper): "
                      "no equation or section numbers.")
    return paper_index.read(p), None
