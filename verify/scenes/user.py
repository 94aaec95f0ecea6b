"""Users' own scenes from a small TOML or JSON file, validated, never evaluated as code.

The file holds the fields of a scene at its top level (the format and an
example: ``python -m verify scene --schema``, from :mod:`verify.scenes`).

TOML is read with the standard library's :mod:`tomllib`, JSON with
:mod:`json`; both only parse data.  Every field is then checked by
:func:`verify.scenes.validate` against the schema :data:`verify.scenes.FIELDS`
(written out by ``python -m verify scene --help``): an unknown field, a wrong
type, NaN, L <= 0, tolerance <= 0, a range outside the figure's domain, or a
title or label that matplotlib cannot typeset raises ``ValueError`` naming
the file, the field and its valid values, before anything is computed.
"""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

from . import Scene, validate

__all__ = ["load", "loads"]

# A scene file is a few lines; anything much larger is not one.
MAX_BYTES = 64 * 1024


def loads(text: str, fmt: str, where: str = "scene") -> Scene:
    """A :class:`~verify.scenes.Scene` from the text of a TOML (``fmt="toml"``) or JSON (``fmt="json"``) file."""
    if fmt == "toml":
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise ValueError(f"{where}: not valid TOML: {exc}") from exc
    elif fmt == "json":
        try:
            data = json.loads(text, parse_constant=_reject_constant)
        except json.JSONDecodeError as exc:
            raise ValueError(f"{where}: not valid JSON: {exc}") from exc
    else:
        raise ValueError(f"fmt must be 'toml' or 'json', got {fmt!r}")
    if not isinstance(data, dict):
        raise ValueError(f"{where}: the file must hold a table of fields, got {type(data).__name__}")
    return validate(data, where=where)


def _reject_constant(name):
    # JSON's NaN / Infinity extensions: reported as what they are, whatever the field
    raise ValueError(f"non-finite number {name} (NaN and Infinity are not valid values)")


def load(path) -> Scene:
    """Read and validate a scene file (``.toml`` or ``.json``); the scene's name defaults to the file's stem.

    Raises
    ------
    ValueError
        Unknown suffix, a file too large, a parse error, or any invalid field (the message names it).
    OSError
        If the file cannot be read.
    """
    p = Path(path)
    fmt = {".toml": "toml", ".json": "json"}.get(p.suffix.lower())
    if fmt is None:
        raise ValueError(f"{p}: a scene file must end in .toml or .json, got {p.suffix!r}")
    if p.stat().st_size > MAX_BYTES:
        raise ValueError(f"{p}: a scene file must be at most {MAX_BYTES} bytes")
    text = p.read_text(encoding="utf-8")
    try:
        data = tomllib.loads(text) if fmt == "toml" else json.loads(text, parse_constant=_reject_constant)
    except (tomllib.TOMLDecodeError, json.JSONDecodeError) as exc:
        raise ValueError(f"{p}: not valid {fmt.upper()}: {exc}") from exc
    except ValueError as exc:
        raise ValueError(f"{p}: {exc}") from exc
    if not isinstance(data, dict):
        raise ValueError(f"{p}: the file must hold a table of fields, got {type(data).__name__}")
    data.setdefault("name", p.stem)
    return validate(data, where=str(p))
