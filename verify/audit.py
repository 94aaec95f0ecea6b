"""The audit: run every claim's check and write the report.

``python -m verify audit`` runs all checks with a progress bar and writes a
folder (default ``report/``) with ``report.md`` (summary, errata, then claim
by claim), ``audit.json`` and plots; ``--json`` prints the JSON to standard
output instead of a summary.  ``--only a,b`` selects claims by id or by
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


def _md_value(v, width=400):
    s = json.dumps(v, default=str) if not isinstance(v, str) else v
    return s if len(s) <= width else s[:width] + " ..."


def write_report(data: dict, outdir: Path) -> Path:
    """Write ``report.md`` and ``audit.json`` (atomically) into ``outdir``."""
    outdir.mkdir(parents=True, exist_ok=True)
    results = data["claims"]
    counts = {}
    for r in results:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
    lines = ["# Audit of the paper", "", f"Paper: {data['paper']}", "", "## Summary", ""]
    lines += ["| verdict | claims |", "| --- | --- |"] + [f"| {k} | {v} |" for k, v in sorted(counts.items())]
    total = sum(r["seconds"] for r in results)
    lines += ["", f"{len(results)} claims, checks took {total:.1f} s in all.", "", "## Errata", ""]
    errata = [r for r in results if r["id"] in data["errata"]]
    if not errata:
        lines.append("None found among the claims checked so far.")
    for r in errata:
        lines += [f"### `{r['id']}` ({r['verdict']})", "", f"Paper: {r['statement']}", ""]
        if r.get("corrected"):
            lines += [f"Corrected: {r['corrected']}", ""]
        lines += [f"Evidence: {_md_value(r['evidence'], 1200)}", ""]
    lines += ["## Claim by claim", ""]
    section = None
    for r in results:
        if r["section"] != section:
            section = r["section"]
            lines += [f"### {section}", ""]
        lines += [f"#### `{r['id']}`: {r['verdict']} ({r['seconds']:.2f} s)", "", f"- statement: {r['statement']}"]
        if r["derived"]:
            lines.append(f"- derived: `{_md_value(r['derived'])}`")
        if r.get("corrected"):
            lines.append(f"- corrected: {r['corrected']}")
        ev = {k: v for k, v in r["evidence"].items() if k not in ("traceback", "plot")}
        lines.append(f"- evidence: {_md_value(ev, 800)}")
        if "plot" in r["evidence"]:
            lines += ["", f"![{r['id']}]({r['evidence']['plot']})"]
        lines.append("")
    for name, text in (("report.md", "\n".join(lines) + "\n"), ("audit.json", json.dumps(data, indent=1) + "\n")):
        tmp = outdir / (name + ".new")
        tmp.write_text(text)
        os.replace(tmp, outdir / name)
    return outdir / "report.md"


def main(args) -> int:
    claims = select(args.only)
    outdir = Path(args.out)
    plot_dir = None if args.json or args.no_plots else outdir
    if plot_dir is not None:
        plot_dir.mkdir(parents=True, exist_ok=True)
    with single_blas_thread():  # the boundary-value checks factor many small matrices
        results = run_checks(claims, Context(plot_dir=plot_dir), progress=not args.quiet)
    data = to_json(results)
    if args.json:
        json.dump(data, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        path = write_report(data, outdir)
        counts = {}
        for r in results:
            counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
        print(f"audit: {len(results)} claims: " + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())))
        print(f"errata: {', '.join(data['errata']) or 'none'}")
        print(f"report: {path}")
    for r in results:
        if r["verdict"] == "error":
            print(f"check failed to run: {r['id']}: {r['evidence']['error']}", file=sys.stderr)
    return 1 if data["errors"] else 0
