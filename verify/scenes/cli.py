"""``python -m verify scene``: render a built-in scene or a user's scene file.

``python -m verify scene NAME [--out DIR] [--quick]`` writes ``DIR/NAME.png`` and ``DIR/NAME.csv``
(default ``report/scenes/``); ``--list`` lists the built-in scenes; ``--file my_scene.toml`` (or ``.json``)
renders a user's scene; ``--all`` renders every built-in scene.  The measured time is printed
against the scene's budget.
"""

from __future__ import annotations

import sys

__all__ = ["add_parser", "main"]


def add_parser(subparsers):
    """Register the ``scene`` subcommand on an argparse ``subparsers`` object."""
    p = subparsers.add_parser("scene", help="render the paper's figures (built-in scenes) or a user's scene file")
    p.add_argument("name", nargs="?", default=None, help="a built-in scene (see --list)")
    p.add_argument("--list", action="store_true", help="list the built-in scenes")
    p.add_argument("--file", default=None, help="a user's scene file (.toml or .json)")
    p.add_argument("--all", action="store_true", help="render every built-in scene")
    p.add_argument("--out", default="report/scenes", help="output folder (default: report/scenes/)")
    p.add_argument("--quick", action="store_true", help="low resolution (fewer points, lengths, nodes)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    return p


def _err(msg) -> int:
    print(f"python -m verify scene: {msg}", file=sys.stderr)
    return 2


def main(args) -> int:
    """Run the subcommand; 0 on success, 2 on bad input."""
    from . import FIGURES, get, names, run
    from .render import render

    if args.list:
        for n in names():
            s = get(n)
            spec = FIGURES[s.figure]
            print(f"{n:8s} budget {s.budget_s:4.0f} s  {s.title}")
            print(f"{'':8s} paper: {spec.caption}")
        return 0
    chosen = [a for a in (args.name, args.file, args.all or None) if a]
    if len(chosen) != 1:
        return _err("give exactly one of NAME, --file FILE, --all, or --list")
    try:
        if args.file:
            from .user import load

            scenes = [load(args.file)]
        elif args.all:
            scenes = [get(n) for n in names()]
        else:
            scenes = [get(args.name)]
    except (ValueError, OSError) as exc:
        return _err(exc)
    status = 0
    for sc in scenes:
        try:
            res = run(sc, quick=args.quick, progress=not args.quiet)
        except ValueError as exc:
            status = _err(f"scene {sc.name}: {exc}")
            continue
        png, csv = render(res, args.out)
        over = "" if res.elapsed <= sc.budget_s else "  (over budget)"
        print(f"scene {sc.name}: {res.elapsed:.1f} s (budget {sc.budget_s:g} s){over}; wrote {png} and {csv}")
        for c in res.curves:
            if c.error is not None and c.label:
                print(f"  {c.id}: {c.model}; error {c.error:.1e} ({c.error_kind})")
        for n in res.notes:
            print(f"  note: {n}")
    return status
