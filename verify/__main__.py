"""Command line.

``python -m verify audit [--json] [--only ids,sections] [--out DIR] [--paper FILE] [--no-pdf]``: the audit of the paper.
``python -m verify transitions --L-over-lambda X [--json]``: singular points and stability of the periodic branch.
``python -m verify bench [--json] [--quick] [--out DIR]``: speed against error of every method.
``python -m verify singular-sweep [--workers K] [--out DIR] [--quick] [--json]``: singular points over many lengths.
``python -m verify scene NAME [--out DIR] [--quick]`` (or ``--list``, ``--file F``, ``--all``): the paper's figures as scenes.

``python -m verify COMMAND --help`` lists a command's options with their ranges and units.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from asymptotics._cli import run


#: Commands of other modules: each provides add_parser(subparsers), main(args) and OPTIONS (its options
#: with their ranges, whose flags name the parameters in its error messages); importing them is cheap.
COMMANDS = ("verify.transitions", "verify.bench", "verify.singular_sweep", "verify.models_cmd", "verify.solve_cmd")


def _only(text: str) -> str:
    """The argparse type of ``audit --only``: refuse an unknown claim id or section at parse time."""
    from .audit import select

    try:
        select(text)
    except SystemExit as exc:  # select's message already names --only
        raise argparse.ArgumentTypeError(str(exc.code).removeprefix("--only: ")) from None
    return text


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m verify",
                                description="The numeric verification of the paper: its audit, the transitions of "
                                            "the periodic branch, benchmarks, sweeps and the paper's figures.",
                                epilog="python -m verify COMMAND --help lists the options of a command, with their "
                                       "ranges and units.")
    sub = p.add_subparsers(dest="command", required=True)
    a = sub.add_parser("audit", help="check every claim of the paper and write a report")
    a.add_argument("--json", action="store_true", help="print the audit JSON to standard output")
    a.add_argument("--only", default=None, type=_only,
                   help="comma-separated claim ids or section labels, e.g. sec_landau (an unknown one is refused "
                        "with the list of sections; default: every claim)")
    a.add_argument("--out", default="report", help="report folder (default: report/)")
    a.add_argument("--no-plots", action="store_true", help="skip figures")
    a.add_argument("--quiet", action="store_true", help="no progress bar")
    a.add_argument("--no-pdf", action="store_true", help="skip audit.pdf (built only when pdflatex is on the PATH)")
    a.add_argument("--paper", default=None, help="the paper's LaTeX source, read for its numbering")
    for module in COMMANDS:
        mod = importlib.import_module(module)
        sp = mod.add_parser(sub)
        sp.set_defaults(_main=mod.main, _options=getattr(mod, "OPTIONS", ()), _prog=sp.prog)
    from .scenes import cli as scene_cli

    scene_cli.add_parser(sub)
    return p


def main(argv=None) -> int:
    """Run ``python -m verify`` with ``argv`` (default ``sys.argv[1:]``); the exit code.

    Bad options exit with code 2 and a message on standard error naming the option as typed
    (argparse at parse time; :func:`asymptotics._cli.run` for what a command refuses later).
    """
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # --help (0) or a usage error (2), already printed by argparse
        return exc.code if isinstance(exc.code, int) else 2
    if args.command == "audit":
        from .audit import main as audit_main

        return audit_main(args)
    if args.command == "scene":
        from .scenes.cli import main as scene_main

        return scene_main(args)
    return run(args._prog, args._main, args, args._options)


if __name__ == "__main__":
    sys.exit(main())
