"""Claims registered with their statements whose checks are still to be built.

Each entry names the issue whose work will check it.  Entries already
registered by a section module (with a real check) are skipped, so moving a
claim from here to its section module needs no edit of this file beyond
deleting its line.  Statements are short transcriptions of the paper.
"""

from __future__ import annotations

from .base import REGISTRY, pending

# (id, section, kind, statement, issue)
_PENDING: list[tuple[str, str, str, str, int]] = [
    # every claim of the paper has a check now; add (id, section, kind, statement, issue) lines here
    # for statements whose check is still to be built
]

for _id, _sec, _kind, _stmt, _issue in _PENDING:
    if _id not in REGISTRY:
        pending(_id, _sec, _stmt, _issue, kind=_kind)
