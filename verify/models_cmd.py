"""``python -m verify models``: the built-in sheet models, with their energy density and ends.

Every command that takes ``--model`` accepts one of these names or a model
file (TOML; its format: :mod:`asymptotics.model_text`).
"""

from __future__ import annotations

import json

__all__ = ["add_parser", "main", "describe"]


def describe(sheet) -> dict:
    """A model as plain data: name, energy, ends, parameters, length unit, families, description, key."""
    import sympy as sp

    return {
        "name": sheet.name,
        "energy": sp.sstr(sheet.energy, order="lex"),
        "left": sheet.left.text(),
        "right": sheet.right.text(),
        "parameters": {k: str(v) for k, v in sheet.parameters},
        "length_unit": sheet.length_unit,
        "families": list(sheet.families),
        "description": sheet.description,
        "key": sheet.key,
    }


def add_parser(sub):
    p = sub.add_parser("models", help="list the built-in sheet models (energy density, ends, length unit)",
                       description=__doc__)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--model", default=None, help="describe one model: a built-in name or a .toml file")
    return p


def main(args) -> int:
    from asymptotics.model import BUILTIN
    from asymptotics.model_text import KEYS, resolve

    sheets = [resolve(args.model)] if args.model else list(BUILTIN.values())
    rows = [describe(m) for m in sheets]
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    print("Sheet models (energy per unit length in units of the bending modulus; phi the tangent angle,")
    print("dphi = dphi/ds, h the height; ends: hinged h = 0 and zero moment, clamped h = 0 and phi = 0,")
    print("free: both natural conditions)")
    for r in rows:
        print(f"\n  {r['name']}: {r['description']}")
        print(f"    energy       {r['energy']}")
        print(f"    ends         left {r['left']}, right {r['right']}")
        print(f"    length unit  {r['length_unit']}")
        if r["parameters"]:
            print("    parameters   " + ", ".join(f"{k} = {v}" for k, v in r["parameters"].items()))
        if r["families"]:
            print("    families     " + ", ".join(r["families"]) + " (proved for the model before use)")
    print("\nA model file (TOML) has the keys: " + "; ".join(f"{k}: {v}" for k, v in KEYS.items()))
    return 0
