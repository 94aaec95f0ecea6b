"""Write a scene's :class:`~verify.scenes.Result` as ``NAME.png`` and ``NAME.csv``, and read the CSV back.

The CSV starts with ``#`` header lines: the scene, its tolerance, the
measured time, the notes (findings), and one ``# curve: {...}`` line per
curve holding a JSON object with its ``id``, ``panel``, ``label``, the x and
y quantities, the ``model`` that produced it and its relative ``error``
estimate with ``error_kind``.  Then a table ``curve,x,y`` with one row per
point (the true y, without the plot's stacking offsets).
"""

from __future__ import annotations

import csv
import json
import math
import os
import textwrap
from pathlib import Path

import numpy as np

__all__ = ["read_csv", "render", "write_csv", "write_png"]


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
            for n in result.notes:
                fh.write("# note: " + " ".join(n.split()) + "\n")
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


def write_png(result, path, dpi: int = 110) -> Path:
    """The figure of a result: its panels in a grid, the notes underneath."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    panels = result.panels
    ncols = min(result.ncols, len(panels))
    nrows = math.ceil(len(panels) / ncols)
    wrapped = [textwrap.fill("* " + " ".join(n.split()), width=int(118 * ncols / 2)) for n in result.notes]
    note_lines = sum(w.count("\n") + 1 for w in wrapped)
    note_h = 0.12 * note_lines + 0.25
    title_lines = max(textwrap.fill(p.title, 64).count("\n") + 1 for p in panels)
    head = 0.42 + 0.17 * title_lines  # inches above the first row of axes: the suptitle and the panel titles
    row_h = 4.3
    fig = plt.figure(figsize=(5.4 * ncols, row_h * nrows + note_h + head - 0.75))
    top = row_h * nrows + note_h + head - 0.75
    gs = fig.add_gridspec(nrows, ncols, left=0.07 if ncols > 1 else 0.12, right=0.98,
                          top=1 - head / top, bottom=(note_h + 0.45) / top, hspace=0.55, wspace=0.24)
    by_panel = {p.key: [] for p in panels}
    for c in result.curves:
        by_panel.setdefault(c.panel, []).append(c)
    for i, p in enumerate(panels):
        ax = fig.add_subplot(gs[i // ncols, i % ncols])
        for x, y1, y2, kw in p.shade:
            ax.fill_between(x, y1, y2, **kw)
        for xv, kw in p.vlines:
            ax.axvline(xv, **kw)
        for c in by_panel.get(p.key, []):
            st = dict(c.style)
            lab = st.pop("nolegend", False)
            ax.plot(np.asarray(c.x), np.asarray(c.y) + c.offset, label=None if lab else c.label, **st)
        for xv, yv, txt, kw in p.texts:
            ax.text(xv, yv, txt, transform=ax.transAxes, **({"fontsize": 7} | kw))
        for xv, yv, txt, kw in p.labels:
            ax.text(xv, yv, txt, **({"fontsize": 6.5} | kw))
        if p.logx:
            ax.set_xscale("log")
        if p.logy:
            ax.set_yscale("log")
        if p.xlim:
            ax.set_xlim(*p.xlim)
        if p.ylim:
            ax.set_ylim(*p.ylim)
        ax.set_xlabel(p.xlabel)
        ax.set_ylabel(p.ylabel)
        ax.set_title(textwrap.fill(p.title, 64), fontsize=8.5)
        if p.legend:
            ax.legend(fontsize=6.5, loc=p.legend, framealpha=0.85)
        ax.tick_params(labelsize=8)
    sc = result.scene
    fig.suptitle(f"{sc.title or sc.name}  [{sc.figure}]", fontsize=10, y=1 - 0.12 / top)
    if wrapped:
        fig.text(0.01, (note_h + 0.05) / top, "\n".join(wrapped), fontsize=6.8, va="top", ha="left", family="sans-serif")

    def write(tmp):
        fig.savefig(tmp, dpi=dpi, format="png")

    try:
        _atomic(path, write)
    finally:
        plt.close(fig)
    return path


def render(result, out_dir) -> tuple:
    """Write ``NAME.png`` and ``NAME.csv`` into ``out_dir`` (created if needed); returns the two paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    name = result.scene.name
    return write_png(result, out / f"{name}.png"), write_csv(result, out / f"{name}.csv")
