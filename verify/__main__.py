"""Command line.

``python -m verify audit [--json] [--only ids,sections] [--out DIR]``: the audit of the paper.
``python -m verify transitions --L-over-lambda X [--json]``: singular points and stability of the periodic branch.
``python -m verify bench [--json] [--quick] [--out DIR]``: speed against error of every method.
``python -m verify scene NAME [--out DIR] [--quick]`` (or ``--list``, ``--file F``, ``--all``): the paper's figures as scenes.
"""

from __future__ import annotations

import argparse
import sys


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m verify", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    a = sub.add_parser("audit", help="check every claim of the paper and write a report")
    a.add_argument("--json", action="store_true", help="print the audit JSON to standard output")
    a.add_argument("--only", default=None, help="comma-separated claim ids or section labels")
    a.add_argument("--out", default="report", help="report folder (default: report/)")
    a.add_argument("--no-plots", action="store_true", help="skip figures")
    a.add_argument("--quiet", action="store_true", help="no progress bar")
    # Subcommands of other modules register themselves; importing them is cheap.
    from . import bench, singular_sweep, transitions

    transitions.add_parser(sub)
    bench.add_parser(sub)
    singular_sweep.add_parser(sub)
    from .scenes import cli as scene_cli

    scene_cli.add_parser(sub)
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "audit":
        from .audit import main as audit_main

        return audit_main(args)
    if args.command == "bench":
        from .bench import main as bench_main

        return bench_main(args)
    if args.command == "scene":
        from .scenes.cli import main as scene_main

        return scene_main(args)
    if args.command == "transitions":
        from .transitions import main as transitions_main

        try:
            return transitions_main(args)
        except ValueError as exc:  # bad input: a clear message, not a traceback
            print(f"python -m verify transitions: {exc} (L = 2 pi * L-over-lambda)", file=sys.stderr)
            return 2
    if args.command == "singular-sweep":
        from .singular_sweep import main as sweep_main

        try:
            return sweep_main(args)
        except ValueError as exc:
            print(f"python -m verify singular-sweep: {exc}", file=sys.stderr)
            return 2
    return 2  # pragma: no cover (argparse rejects unknown commands)


if __name__ == "__main__":
    sys.exit(main())
