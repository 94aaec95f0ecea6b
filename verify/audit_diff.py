"""Compare two audits: ``python -m verify.audit_diff BASE.json NEW.json``.

The verdicts and values of two ``audit.json`` files must be identical when
only the presentation changed.  Compared: the claim ids, and per claim its
section, kind, statement, verdict, derived value, corrected statement and
evidence (a traceback, which names files and lines, is left out); the lists
of errata, pending claims and errors.  Timings (``seconds``) and the
environment are not compared.  Exit status 0 when equal, 1 with the
differences listed otherwise.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

__all__ = ["differences", "main"]

_FIELDS = ("section", "kind", "statement", "verdict", "derived", "corrected", "evidence")


def _strip(ev):
    return {k: v for k, v in ev.items() if k != "traceback"} if isinstance(ev, dict) else ev


def _walk(path: str, x, y, out: list[str]):
    """Every leaf where ``x`` and ``y`` differ, with its path (floats with their relative difference)."""
    if isinstance(x, dict) and isinstance(y, dict):
        for k in list(x) + [k for k in y if k not in x]:
            if k not in x or k not in y:
                out.append(f"{path} / {k}: only in {'new' if k not in x else 'base'}")
            else:
                _walk(f"{path} / {k}", x[k], y[k], out)
    elif isinstance(x, list) and isinstance(y, list) and len(x) == len(y):
        for i, (a, b) in enumerate(zip(x, y)):
            _walk(f"{path} / {i}", a, b, out)
    elif x != y or type(x) is not type(y):
        note = ""
        if isinstance(x, float) and isinstance(y, float):
            note = f" (relative difference {abs(x - y) / max(abs(x), abs(y)):.1e})"
        out.append(f"{path}: {json.dumps(x)} != {json.dumps(y)}{note}")


def differences(base: dict, new: dict) -> list[str]:
    """What differs between two audit JSON documents (empty when the verdicts and values agree)."""
    out = []
    a = {r["id"]: r for r in base["claims"]}
    b = {r["id"]: r for r in new["claims"]}
    if list(a) != list(b):
        out.append(f"claims: only in base {sorted(set(a) - set(b))}, only in new {sorted(set(b) - set(a))}"
                   + ("" if set(a) != set(b) else " (same ids, other order)"))
    for cid in [c for c in a if c in b]:
        for f in _FIELDS:
            x, y = a[cid].get(f), b[cid].get(f)
            if f == "evidence":
                x, y = _strip(x), _strip(y)
            _walk(f"{cid}: {f}", x, y, out)
    for key in ("errata", "pending", "errors", "paper"):
        if base.get(key) != new.get(key):
            out.append(f"{key}: {base.get(key)} != {new.get(key)}")
    return out


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print("usage: python -m verify.audit_diff BASE.json NEW.json", file=sys.stderr)
        return 2
    base, new = (json.loads(Path(p).read_text()) for p in argv)
    diffs = differences(base, new)
    for d in diffs:
        print(d)
    print(f"{len(base['claims'])} / {len(new['claims'])} claims: "
          + ("verdicts and values identical" if not diffs else f"{len(diffs)} differences"))
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
