"""Write a scene's :class:`~verify.scenes.Result` as ``NAME.png``, ``NAME.csv`` and ``NAME.caption.md``.

The PNG is the picture only, fit for a talk: panels with mathtext labels,
legends below the axes (never over a curve), the paper's equation numbers
(counted from its LaTeX source by :mod:`verify.paper_index`) instead of its ``\\label``
keys, and axis ranges that hold every curve drawn.  Everything else goes to
the caption file (what is drawn, each curve's model and error, the notes, the
provenance) and to the CSV.

The CSV starts with ``#`` header lines: the scene, its tolerance, the
measured time, the caption file's name, the notes (findings and provenance),
the equation numbers of the labels it cites, and one ``# curve: {...}`` line
per curve holding a JSON object with its ``id``, ``panel``, ``label``, the x
and y quantities, the ``model`` that produced it and its relative ``error``
estimate with ``error_kind``.  Then a table ``curve,x,y`` with one row per
point (the true y, without the plot's stacking offsets).

Two style keys of a curve shape the legend: ``key_style`` (an entry drawn
in black with the curve's line and marker: what a line style or marker
means) and ``key_colour`` (an entry with the curve's colour: what a colour
means); each distinct text is listed once.
"""

from __future__ import annotations

import csv
import json
import math
import os
import re
import textwrap
from pathlib import Path

import numpy as np

from ..paper_index import default_path, equation_numbers

__all__ = ["caption_path", "caption_text", "cite", "draw", "label_text", "read_csv", "render", "write_caption",
           "write_csv", "write_png"]


# a paper label as the scenes cite it: "Eq. (p-infinite)"
_CITE = re.compile(r"\(([A-Za-z][A-Za-z0-9_\-]*)\)")


def _atomic(path: Path, write):
    tmp = path.with_name(path.name + ".new")
    write(tmp)
    os.replace(tmp, path)


def write_csv(result, path) -> Path:
    """The CSV of a result (header, then ``curve,x,y`` rows)."""
    path = Path(path)
    sc = result.scene

    def write(tmp):
        with open(tmp, "w", newline="") as fh:
            fh.write(f"# scene: {sc.name}\n")
            fh.write(f"# figure: {sc.figure}\n")
            if sc.title:
                fh.write(f"# title: {sc.title}\n")
            fh.write(f"# lengths L/lambda: {list(sc.L_over_lambda)}\n")
            fh.write(f"# x_range: {list(sc.x_range)}\n")
            fh.write(f"# tolerance: {sc.tolerance!r}\n")
            fh.write(f"# elapsed_s: {result.elapsed:.2f} (budget {sc.budget_s:g} s)\n")
            fh.write("# units: lengths in lambda (Delta/lambda, s/lambda, h/lambda) unless the quantity says otherwise; "
                     "P in units of (B rho g)^(1/2)\n")
            fh.write(f"# caption: {path.stem}.caption.md\n")
            for n in result.notes:
                fh.write("# note: " + " ".join(n.split()) + "\n")
            try:
                nums = equation_numbers()
            except FileNotFoundError as exc:
                fh.write(f"# equation numbers: not available ({exc})\n")
            else:
                texts = [c.label for c in result.curves] + [c.model for c in result.curves] + list(result.notes)
                used = {m.group(1) for t in texts for m in _CITE.finditer(t or "")
                        if m.group(1) in nums}
                fh.write("# equation numbers: " + json.dumps({k: nums[k] for k in sorted(used)}) + "\n")
            for c in result.curves:
                meta = {"id": c.id, "panel": c.panel, "label": c.label, "x": c.x_name, "y": c.y_name,
                        "model": c.model, "error": c.error, "error_kind": c.error_kind, "points": int(np.size(c.x))}
                fh.write("# curve: " + json.dumps(meta) + "\n")
            w = csv.writer(fh)
            w.writerow(["curve", "x", "y"])
            for c in result.curves:
                for xv, yv in zip(np.atleast_1d(c.x), np.atleast_1d(c.y)):
                    w.writerow([c.id, repr(float(xv)), repr(float(yv))])

    _atomic(path, write)
    return path


def read_csv(path) -> dict:
    """Parse a scene CSV: ``{"header": {...}, "notes": [...], "curves": {id: {"meta": {...}, "x": array, "y": array}}}``."""
    header, notes, curves = {}, [], {}
    rows = []
    with open(path, newline="") as fh:
        for line in fh:
            if line.startswith("# curve: "):
                meta = json.loads(line[len("# curve: "):])
                curves[meta["id"]] = {"meta": meta, "x": [], "y": []}
            elif line.startswith("# note: "):
                notes.append(line[len("# note: "):].strip())
            elif line.startswith("# "):
                key, _, val = line[2:].partition(": ")
                header[key] = val.strip()
            else:
                rows.append(line)
    for r in list(csv.reader(rows))[1:]:
        curves[r[0]]["x"].append(float(r[1]))
        curves[r[0]]["y"].append(float(r[2]))
    for c in curves.values():
        c["x"], c["y"] = np.array(c["x"]), np.array(c["y"])
    return {"header": header, "notes": notes, "curves": curves}


# words of the toolkit's plain-text labels, typeset as mathtext where a label is drawn (longest first)
_MATH = (
    ("Delta_F/lambda", r"\Delta_F/\lambda"), ("Delta_F/L", r"\Delta_F/L"), ("Delta/lambda", r"\Delta/\lambda"),
    ("Delta/L", r"\Delta/L"), ("L/lambda", r"L/\lambda"), ("lambda/L", r"\lambda/L"), ("A/lambda", r"A/\lambda"),
    ("h/lambda", r"h/\lambda"), ("s/lambda", r"s/\lambda"), ("x/lambda", r"x/\lambda"),
    ("2 - Delta^2/16", r"2 - \Delta^2/16"), ("2 - Delta^2/4", r"2 - \Delta^2/4"), ("Delta^2", r"\Delta^2"),
    ("Delta_F", r"\Delta_F"), ("P_F", r"P_F"), ("P_p", r"P_p"), ("A0", r"A_0"), ("A1", r"A_1"),
    ("delta_Delta", r"\delta_\Delta"), ("delta_P", r"\delta_P"), ("Delta", r"\Delta"), ("lambda", r"\lambda"),
    ("tau", r"\tau"), ("eps", r"\epsilon"),
)
_MATH_RE = re.compile(r"(?<![A-Za-z\\])(" + "|".join(re.escape(a) for a, _ in _MATH) + r")(?![A-Za-z_])")
_MATH_MAP = dict(_MATH)


def label_text(text: str) -> str:
    r"""A label as drawn: equation labels as the paper's numbers, the plain-text symbols as mathtext.

    Text already between ``$`` is left as it is.

    Examples
    --------
    >>> print(label_text("L/lambda = 3.5: fold"))
    $L/\lambda$ = 3.5: fold
    """
    text = cite_numbers(text)
    parts = text.split("$")
    for i in range(0, len(parts), 2):  # outside $...$
        parts[i] = _MATH_RE.sub(lambda m: "$" + _MATH_MAP[m.group(1)] + "$", parts[i])
    return "$".join(parts).replace("$$", "")


def cite(text: str, numbers: dict | None = None) -> str:
    """``text`` with every ``(label)`` of a paper equation replaced by ``(number)``.

    ``numbers`` defaults to :func:`verify.paper_index.equation_numbers` of the paper (``FileNotFoundError``
    when it is absent); labels it does not know are left alone.

    Examples
    --------
    >>> cite("infinite sheet, Eq. (p-infinite)", {"p-infinite": "38"})
    'infinite sheet, Eq. (38)'
    >>> cite("Eqs. (delta-period-final), (p-period-final)", {"delta-period-final": "24", "p-period-final": "25"})
    'Eqs. (24), (25)'
    """
    nums = equation_numbers() if numbers is None else numbers
    return _CITE.sub(lambda m: f"({nums[m.group(1)]})" if m.group(1) in nums else m.group(0), text)


def cite_numbers(text: str) -> str:
    """``text`` with the paper's equation labels replaced by their numbers (labels kept if the paper is absent)."""
    try:
        return cite(text)
    except FileNotFoundError:
        return text


def _data_limits(ax, curves, log):
    """(lo, hi) over the finite plotted values of ``curves`` inside the axes' x range (positive ones if log)."""
    xlo, xhi = sorted(ax.get_xlim())
    vals = []
    for c in curves:
        x, y = np.asarray(c.x, dtype=float), np.asarray(c.y, dtype=float) + c.offset
        ok = np.isfinite(x) & np.isfinite(y) & (x >= xlo - 1e-12 * abs(xhi - xlo)) & (x <= xhi + 1e-12 * abs(xhi - xlo))
        if log:
            ok &= y > 0
        vals.append(y[ok])
    v = np.concatenate(vals) if vals else np.array([])
    return (float(v.min()), float(v.max())) if v.size else None


def _contain(ax, curves, which, log, margin=0.04):
    """Widen the axes' range ``which`` ("x" or "y") so that it holds every plotted point of ``curves``."""
    get, put = (ax.get_xlim, ax.set_xlim) if which == "x" else (ax.get_ylim, ax.set_ylim)
    if which == "x":
        vals = [np.asarray(c.x, dtype=float) for c in curves]
        v = np.concatenate(vals) if vals else np.array([])
        v = v[np.isfinite(v) & ((v > 0) if log else True)]
        lim = (float(v.min()), float(v.max())) if v.size else None
    else:
        lim = _data_limits(ax, curves, log)
    if lim is None:
        return
    lo, hi = sorted(get())
    if lim[0] >= lo and lim[1] <= hi:
        return
    if log:
        span = math.log10(max(hi, lim[1])) - math.log10(min(lo, lim[0]))
        f = 10 ** (margin * span)
        put(min(lo, lim[0] / f), max(hi, lim[1] * f))
    else:
        span = max(hi, lim[1]) - min(lo, lim[0])
        put(min(lo, lim[0] - margin * span) if lim[0] < lo else lo, max(hi, lim[1] + margin * span) if lim[1] > hi else hi)


def _legend_entries(curves, handles):
    """Legend handles and labels: the labelled curves, then the style key (black), then the colour key."""
    from matplotlib.lines import Line2D

    hs, ls, seen = [], [], set()
    for c, h in zip(curves, handles):
        st = c.style
        if st.get("nolegend") or not c.label or "key_style" in st or "key_colour" in st:
            continue
        hs.append(h)
        ls.append(label_text(c.label))
    for key in ("key_style", "key_colour"):
        for c in curves:
            lab = c.style.get(key)
            if not lab or (key, lab) in seen:
                continue
            seen.add((key, lab))
            st = {k: v for k, v in c.style.items() if k in ("ls", "lw", "marker", "ms", "mfc", "mec", "color")}
            st["lw"] = max(st.get("lw", 2.0) * 1.4, 1.4)
            if "ms" in st:
                st["ms"] = st["ms"] * 1.3
            if key == "key_style":
                st["color"] = "k"
                if st.get("mec") not in (None, "none"):
                    st["mec"] = "k"
                if st.get("mfc") not in (None, "none"):
                    st["mfc"] = "k"
            else:
                st = {"color": st.get("color", "k"), "ls": "-", "lw": 2.5}
            hs.append(Line2D([], [], **st))
            ls.append(label_text(lab))
    return hs, ls


def draw(result):
    """The matplotlib figure of a result: its panels in a grid, legends beside the axes, no text under them.

    Everything that is not a picture (the notes, the models, the provenance) goes to the caption file and
    the CSV header (:func:`write_caption`, :func:`write_csv`).  Each axes range is widened where needed so
    that it holds every curve drawn in it.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = result.panels
    ncols = min(result.ncols, len(panels))
    nrows = math.ceil(len(panels) / ncols)
    by_panel = {p.key: [] for p in panels}
    for c in result.curves:
        by_panel.setdefault(c.panel, []).append(c)
    n_leg = max([len(_legend_entries(by_panel.get(p.key, []), [None] * len(by_panel.get(p.key, [])))[0])
                 if p.legend else 0 for p in panels] + [0])
    leg_h = 0.3 * n_leg + 0.6
    with plt.rc_context({"font.size": 13, "axes.titlesize": 13, "axes.labelsize": 15, "xtick.labelsize": 12,
                         "ytick.labelsize": 12, "legend.fontsize": 11.5, "lines.linewidth": 2.0,
                         "lines.markersize": 7}):
        fig = plt.figure(figsize=(7.0 * ncols, (5.0 + leg_h) * nrows + 0.6), layout="constrained")
        for i, p in enumerate(panels):
            ax = fig.add_subplot(nrows, ncols, i + 1)
            curves = by_panel.get(p.key, [])
            for x, y1, y2, kw in p.shade:
                ax.fill_between(x, y1, y2, **kw)
            for xv, kw in p.vlines:
                ax.axvline(xv, **kw)
            handles = []
            for c in curves:
                st = {k: v for k, v in c.style.items() if k not in ("nolegend", "key_style", "key_colour")}
                st.setdefault("lw", 2.0)
                st["lw"] = max(st["lw"] * 1.4, 1.4)
                if "ms" in st:
                    st["ms"] = st["ms"] * 1.3
                (h,) = ax.plot(np.asarray(c.x), np.asarray(c.y) + c.offset, **st)
                handles.append(h)
            for xv, yv, txt, kw in p.texts:
                ax.text(xv, yv, label_text(txt), transform=ax.transAxes, **({"fontsize": 11} | kw))
            for xv, yv, txt, kw in p.labels:
                ax.text(xv, yv, label_text(txt), **({"fontsize": 11} | kw))
            if p.logx:
                ax.set_xscale("log")
            if p.logy:
                ax.set_yscale("log")
            if p.xlim:
                ax.set_xlim(*p.xlim)
            if p.ylim:
                ax.set_ylim(*p.ylim)
            _contain(ax, curves, "x", p.logx)
            _contain(ax, curves, "y", p.logy)
            ax.set_xlabel(label_text(p.xlabel))
            ax.set_ylabel(label_text(p.ylabel))
            ax.set_title(textwrap.fill(label_text(p.title), 58, break_long_words=False), loc="left")
            if p.legend:
                hs, ls = _legend_entries(curves, handles)
                if hs:
                    # below the axes: no curve is ever behind the legend
                    ax.legend(hs, ls, loc="upper left", bbox_to_anchor=(0.0, -0.16), borderaxespad=0.0,
                              frameon=False, ncol=1)
            ax.grid(True, lw=0.5, alpha=0.35)
        sc = result.scene
        fig.suptitle(label_text(sc.title or sc.name), fontsize=16)
    return fig


def write_png(result, path, dpi: int = 100) -> Path:
    """The figure of a result (:func:`draw`) as a PNG."""
    import matplotlib.pyplot as plt

    path = Path(path)
    fig = draw(result)

    def write(tmp):
        fig.savefig(tmp, dpi=dpi, format="png")

    try:
        _atomic(path, write)
    finally:
        plt.close(fig)
    return path


def _fmt_err(c):
    return "none (no numerical claim)" if c.error is None else f"{c.error:.1e}"


def caption_text(result) -> str:
    """The caption of a result in Markdown: what is drawn, each curve's model and error, the notes, the provenance."""
    from . import FIGURES

    sc = result.scene
    spec = FIGURES.get(sc.figure)
    try:
        nums = equation_numbers()
        eq_note = f"equation numbers counted from {default_path().name}"
    except FileNotFoundError as exc:
        nums, eq_note = {}, f"equation numbers not available ({exc}); the paper's labels are given instead"
    used = sorted({m.group(1) for t in ([c.label for c in result.curves] + [c.model for c in result.curves]
                                         + [p.title for p in result.panels] + list(result.notes))
                   for m in _CITE.finditer(t or "") if m.group(1) in nums},
                  key=lambda k: (len(nums[k]), nums[k]))
    lines = [f"# {sc.title or sc.name}", ""]
    if spec is not None:
        lines += [f"The paper's figure ({sc.figure}): {cite_numbers(spec.caption)}.", ""]
    if sc.description:
        lines += [sc.description, ""]
    lines += [f"Files: `{sc.name}.png` (the figure), `{sc.name}.csv` (every curve's points; its header repeats the "
              "models, errors and notes below).", "", "## Panels", ""]
    for p in result.panels:
        lines.append(f"- **{p.key}**: {cite_numbers(p.title)} (x: {p.xlabel}; y: {p.ylabel})")
    lines += ["", "## Curves", "",
              "| panel | curve | legend | model | rel. error | kind of estimate |", "|---|---|---|---|---:|---|"]
    for c in result.curves:
        cells = [c.panel, c.id, cite_numbers(c.label) or "(not in the legend)", cite_numbers(c.model), _fmt_err(c),
                 cite_numbers(c.error_kind) or "-"]
        lines.append("| " + " | ".join(str(x).replace("|", "/") for x in cells) + " |")
    if result.notes:
        lines += ["", "## Notes", ""] + ["- " + cite_numbers(" ".join(n.split())) for n in result.notes]
    lines += ["", "## Provenance", "",
              f"- scene `{sc.name}` (figure kind `{sc.figure}`), tolerance {sc.tolerance:g}, "
              f"lengths L/lambda {list(sc.L_over_lambda)}, x range {list(sc.x_range)}, points {sc.points}, "
              f"numerics {sc.numerics}, paper's version {sc.paper_version}",
              f"- computed in {result.elapsed:.2f} s (budget {sc.budget_s:g} s)",
              f"- {eq_note}" + (": " + ", ".join(f"({k}) = ({nums[k]})" for k in used) if used else ""),
              "- units: lengths in lambda unless the quantity says otherwise; P in units of (B rho g)^(1/2)"]
    return "\n".join(lines) + "\n"


def write_caption(result, path) -> Path:
    """The caption file ``NAME.caption.md`` (:func:`caption_text`)."""
    path = Path(path)

    def write(tmp):
        tmp.write_text(caption_text(result))

    _atomic(path, write)
    return path


def render(result, out_dir) -> tuple:
    """Write ``NAME.png``, ``NAME.csv`` and ``NAME.caption.md`` into ``out_dir`` (created if needed).

    Returns the paths of the PNG and the CSV (the caption is beside them, :func:`caption_path`).
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = result.scene.name
    write_caption(result, out / f"{name}.caption.md")
    return write_png(result, out / f"{name}.png"), write_csv(result, out / f"{name}.csv")


def caption_path(png_or_csv) -> Path:
    """The caption file beside a scene's PNG or CSV."""
    p = Path(png_or_csv)
    return p.with_name(p.stem + ".caption.md")
