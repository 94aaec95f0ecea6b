"""Command line of the symbolic side: ``python -m asymptotics COMMAND [options]``.

``codegen``: regenerate the stamped numeric modules of ``asymptotics/_generated/``
(the same as ``python -m asymptotics.codegen``).
``texdoc``: regenerate the LaTeX derivations in ``derivations/`` (``--check``, ``--pdf DIR``;
the same as ``python -m asymptotics.texdoc``); ``texdoc --model M``: one model's derivations as a
standalone document (:mod:`asymptotics.texmodel`).
``thresholds``: the branches that bifurcate from the uniform wrinkle, in lambda/L
(``--order``, ``--model``, ``--param``, ``--json``; :mod:`asymptotics.thresholds`).

``python -m asymptotics COMMAND --help`` lists a command's options.  A new command is one
line below: ``COMMANDS.add("asymptotics.MODULE")`` for a module that provides
``add_parser(subparsers)`` and ``main(args)`` (and, for options with a range, a tuple
``OPTIONS`` of :class:`asymptotics._cli.Option`, whose names its errors are reported with).
"""

from __future__ import annotations

import sys

from asymptotics._cli import Commands

COMMANDS = Commands("python -m asymptotics", "The symbolic side of the toolkit: its generated code and documents.")
COMMANDS.delegate("codegen", "asymptotics.codegen", "regenerate the numeric modules of asymptotics/_generated/")
COMMANDS.delegate("texdoc", "asymptotics.texdoc",
                  "regenerate the LaTeX derivations in derivations/ (--model M: one model's, in report/models/)")
COMMANDS.add("asymptotics.thresholds")


def main(argv=None) -> int:
    """Run ``python -m asymptotics`` with ``argv`` (default ``sys.argv[1:]``); the exit code."""
    return COMMANDS.main(argv)


if __name__ == "__main__":
    sys.exit(main())
