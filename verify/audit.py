"""The audit: run every claim's check and write the report.

``python -m verify audit`` runs all checks with a progress bar and writes a
folder (default ``report/``) with ``report.md`` (contents, summary, errata,
then the paper section by section, claims headed by their equation numbers;
see :mod:`verify.report_doc`), ``audit.json`` (every result in full), plots,
and, when ``pdflatex`` is on the PATH, ``audit.tex`` and ``audit.pdf``
(:mod:`verify.report_tex`; ``--no-pdf`` skips it); ``--json`` prints the JSON
to standard output instead.  ``--paper`` names the paper's LaTeX source, read
for its numbering (default ``$WF_PAPER`` or ``../shared/paper/``).  ``--only a,b`` selects claims by id or by
section label (``sec_system``).  The exit status is 0 whatever the paper's
verdicts, and 1 only when a check itself fails to run.
"""

from __future__ import annotations

import json
import os
import platform
import sys
import time
import traceback
from pathlib import Path

from tqdm import tqdm

from ._blas import single_blas_thread
from .claims import ERRATA_VERDICTS, REGISTRY
from .claims.context import Context

__all__ = ["select", "run_checks", "to_json", "write_report", "main"]


def select(only: str | None):
    """Claims matching a comma-separated list of ids or section labels (all if None)."""
    claims = list(REGISTRY.values())
    if not only:
        return claims
    keys = [k.strip() for k in only.split(",") if k.strip()]
    unknown = [k for k in keys if k not in REGISTRY and not any(c.section == k for c in claims)]
    if unknown:
        sections = sorted({c.section for c in claims})
        raise SystemExit(f"--only: unknown claim ids or sections {unknown}; sections are {sections}")
    return [c for c in claims if c.id in keys or c.section in keys]


def _jsonable(x):
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (str, int, bool)) or x is None:
        return x
    if isinstance(x, float):
        return x if x == x and abs(x) != float("inf") else str(x)
    try:
        return float(x)
    except (TypeError, ValueError):
        return str(x)


def run_checks(claims, ctx: Context | None = None, progress: bool = True) -> list[dict]:
    """Run the checks; one result dict per claim (errors recorded, not raised)."""
    ctx = ctx or Context()
    results = []
    bar = tqdm(claims, desc="audit", unit="claim", disable=not progress, file=sys.stderr)
    for c in bar:
        bar.set_postfix_str(c.id)
        t0 = time.perf_counter()
        entry = {"id": c.id, "section": c.section, "kind": c.kind, "statement": c.statement}
        if c.check is None:
            entry.update(verdict="pending", derived="", evidence={"pending_on_issue": c.pending_issue})
        else:
            try:
                out = c.run(ctx)
                entry.update(verdict=out.verdict, derived=out.derived, evidence=_jsonable(out.evidence))
                if out.corrected:
                    entry["corrected"] = out.corrected
            except Exception as exc:  # a check that fails to run is reported, and fails the run
                entry.update(
                    verdict="error",
                    derived="",
                    evidence={"error": f"{type(exc).__name__}: {exc}", "traceback": traceback.format_exc()},
                )
        entry["seconds"] = round(time.perf_counter() - t0, 4)
        results.append(entry)
    return results


def to_json(results) -> dict:
    return {
        "paper": "Oshri, Brau, Diamant, Wrinkles and folds in a fluid-supported sheet of finite size",
        "claims": results,
        "errata": [r["id"] for r in results if r["verdict"] in ERRATA_VERDICTS],
        "pending": [r["id"] for r in results if r["verdict"] == "pending"],
        "errors": [r["id"] for r in results if r["verdict"] == "error"],
        "environment": {"python": platform.python_version(), "machine": platform.machine()},
    }


def write_report(data: dict, outdir: Path, *, wall_seconds: float | None = None, paper=None,
                 pdf: bool = True) -> dict[str, Path | str]:
    """Write ``report.md``, ``audit.json`` and (with ``pdflatex``) ``audit.pdf`` into ``outdir``.

    ``wall_seconds`` is the measured wall time of the checks, stated in the
    summary; ``paper`` the paper's LaTeX source (default
    :func:`verify.paper_index.default_path`), read for the numbering.
    Returns the files written (and, under ``"pdf_skipped"``, why there is no
    PDF).  Each file is written atomically (``*.new``, then ``os.replace``).
    """
    from . import report_doc, report_tex

    outdir.mkdir(parents=True, exist_ok=True)
    index, note = report_doc.read_index(paper)
    doc = report_doc.build(data, index, wall_seconds=wall_seconds, paper_note=note)
    written: dict[str, Path | str] = {}
    for name, text in (("report.md", report_doc.markdown(doc)), ("audit.json", json.dumps(data, indent=1) + "\n")):
        tmp = outdir / (name + ".new")
        tmp.write_text(text)
        os.replace(tmp, outdir / name)
        written[name] = outdir / name
    if not pdf:
        written["pdf_skipped"] = "not asked for (--no-pdf)"
    elif report_tex.pdflatex_available() is None:
        written["pdf_skipped"] = "pdflatex is not on the PATH"
    else:
        written["audit.pdf"] = report_tex.build_pdf(doc, outdir)
    return written


def main(args) -> int:
    claims = select(args.only)
    outdir = Path(args.out)
    plot_dir = None if args.json or args.no_plots else outdir
    if plot_dir is not None:
        plot_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    with single_blas_thread():  # the boundary-value checks factor many small matrices
        results = run_checks(claims, Context(plot_dir=plot_dir), progress=not args.quiet)
    wall = time.perf_counter() - t0
    data = to_json(results)
    if args.json:
        json.dump(data, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        t1 = time.perf_counter()
        try:
            written = write_report(data, outdir, wall_seconds=wall, paper=getattr(args, "paper", None),
                                   pdf=not getattr(args, "no_pdf", False))
        except RuntimeError as exc:  # pdflatex failed: the Markdown and the JSON are written
            print(f"audit: {exc}", file=sys.stderr)
            return 1
        t_report = time.perf_counter() - t1
        counts = {}
        for r in results:
            counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
        print(f"audit: {len(results)} claims: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
        print(f"errata: {', '.join(data['errata']) or 'none'}")
        print(f"checks: {wall:.1f} s wall time; report written in {t_report:.1f} s")
        print(f"report: {written['report.md']}")
        if "audit.pdf" in written:
            print(f"pdf: {written['audit.pdf']}")
        else:
            print(f"pdf: skipped ({written['pdf_skipped']})")
    for r in results:
        if r["verdict"] == "error":
            print(f"check failed to run: {r['id']}: {r['evidence']['error']}", file=sys.stderr)
    return 1 if data["errors"] else 0
