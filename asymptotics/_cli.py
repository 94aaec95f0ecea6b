"""Command-line options with their valid ranges, and the registry of commands.

Shared by ``python -m asymptotics`` and ``python -m verify`` (which may import
from here; nothing here imports :mod:`verify`).

An :class:`Option` is one option of a command: its flag as the user types it
(``--L-over-lambda``), the Python parameter it feeds (``L_over_lambda``), its
type, its valid range and its unit.  The one object

* validates the Python parameter (:meth:`Option.check`: the message names
  the parameter, for callers of the Python function),
* converts and validates the option at parse time (:meth:`Option.parse`, the
  argparse ``type``: the message names the flag, and argparse prints it on
  standard error with exit code 2),
* writes the range and unit into ``--help`` (:meth:`Option.add_to`),

so that the range printed is the range enforced.  A ``ValueError`` raised
later, while the command runs (a combination of options, a length a stage
refuses), is reported by :func:`run` the same way, its parameter names
replaced by the flags (:func:`to_flags`): the tuple of a command's options is
the one map from parameter names to option names.

:class:`Commands` is the registry of a ``python -m PACKAGE`` entry point: a
command module that provides ``add_parser(subparsers)`` and ``main(args)`` is
added with one :meth:`Commands.add` call; a module whose ``main(argv)`` parses
its own options (``python -m asymptotics.codegen``) with one
:meth:`Commands.delegate` call, its options left to it.
"""

from __future__ import annotations

import argparse
import importlib
import re
import sys
from dataclasses import dataclass

import numpy as np

from ._validate import _range_str, check_interval

__all__ = ["Option", "to_flags", "run", "Commands"]


@dataclass(frozen=True)
class Option:
    """One option of a command: flag, parameter, type, valid range, unit.

    ``kind`` is ``float`` (range ``lo``..``hi``, either side open or
    ``None`` for unbounded) or ``int`` (an integer ``>= lo``, and ``<= hi``
    when given).

    Examples
    --------
    >>> o = Option("--L-over-lambda", "L_over_lambda", float, 1.0, 25.0, unit="wavelengths")
    >>> o.range_text()
    '[1.0, 25.0]'
    >>> o.check(30.0)
    Traceback (most recent call last):
    ...
    ValueError: L_over_lambda must lie in [1.0, 25.0], got 30.0
    >>> Option("--branches", "n_branches", int, 0).range_text()
    'an integer >= 0'
    """

    flag: str
    param: str
    kind: type
    lo: float | None = None
    hi: float | None = None
    lo_open: bool = False
    hi_open: bool = False
    unit: str = ""
    help: str = ""
    metavar: str | None = None

    def range_text(self) -> str:
        """The valid range as the messages and ``--help`` print it."""
        if self.kind is int:
            if self.hi is None:
                return f"an integer >= {self.lo}"
            return f"an integer in [{self.lo}, {self.hi}]"
        return _range_str(self.lo, self.hi, self.lo_open, self.hi_open)

    def check(self, value, name: str | None = None):
        """Return ``value`` if valid, else raise ``ValueError`` naming ``name`` (default: the parameter)."""
        name = self.param if name is None else name
        if self.kind is int:
            ok = isinstance(value, (int, np.integer)) and not isinstance(value, bool)
            if not ok or value < self.lo or (self.hi is not None and value > self.hi):
                raise ValueError(f"{name} must be {self.range_text()}, got {value!r}")
            return value
        check_interval(name, value, self.lo, self.hi, lo_open=self.lo_open, hi_open=self.hi_open)
        return value

    def parse(self, text: str):
        """The argparse ``type``: the value of ``text``, or ``ArgumentTypeError`` saying the range."""
        try:
            value = self.kind(text)
        except ValueError:
            what = self.range_text() if self.kind is int else f"a real number in {self.range_text()}"
            raise argparse.ArgumentTypeError(f"must be {what}, got {text!r}") from None
        try:
            self.check(value, name=self.flag)
        except ValueError as exc:
            # argparse prefixes "argument --flag: " itself
            raise argparse.ArgumentTypeError(str(exc).removeprefix(self.flag + " ")) from None
        return value

    def add_to(self, parser, default, *, default_text: str | None = None):
        """Add the option to ``parser``; its help ends with unit, valid range and default."""
        unit = f"unit: {self.unit}; " if self.unit else ""
        dflt = default_text if default_text is not None else "%(default)s"
        parser.add_argument(self.flag, dest=self.param, type=self.parse, default=default,
                            metavar=self.metavar or ("N" if self.kind is int else "X"),
                            help=f"{self.help} ({unit}valid: {self.range_text()}; default: {dflt})")
        return parser


def to_flags(message: str, options) -> str:
    """``message`` with each parameter name of ``options`` replaced by its flag.

    Examples
    --------
    >>> to_flags("n_branches must be an integer >= 0, got -1", [Option("--branches", "n_branches", int, 0)])
    '--branches must be an integer >= 0, got -1'
    """
    for o in sorted(options, key=lambda o: -len(o.param)):
        message = re.sub(rf"(?<![\w-]){re.escape(o.param)}(?![\w-])", o.flag, message)
    return message


def run(prog: str, main, args, options=()) -> int:
    """``main(args)``; a ``ValueError`` becomes ``prog: error: ...`` on standard error and exit code 2."""
    try:
        return main(args)
    except ValueError as exc:  # bad input: a clear message naming the option, not a traceback
        print(f"{prog}: error: {to_flags(str(exc), options)}", file=sys.stderr)
        return 2


class Commands:
    """The subcommands of one ``python -m PACKAGE`` entry point.

    Parameters
    ----------
    prog : str
        ``python -m PACKAGE``.
    description : str
        The text of ``--help`` above the list of commands.
    """

    def __init__(self, prog: str, description: str):
        self.prog, self.description = prog, description
        self._native = []  # modules with add_parser(subparsers) and main(args)
        self._delegated = {}  # name -> (module, help): main(argv) parses its own options

    def add(self, module: str) -> None:
        """Register a command module providing ``add_parser(subparsers)`` and ``main(args)``."""
        self._native.append(module)

    def delegate(self, name: str, module: str, help: str) -> None:
        """Register ``name`` as ``module.main(argv)`` with the arguments after ``name`` (its own parser)."""
        self._delegated[name] = (module, help)

    def parser(self) -> argparse.ArgumentParser:
        p = argparse.ArgumentParser(prog=self.prog, description=self.description,
                                    epilog=f"{self.prog} COMMAND --help lists the options of a command.")
        sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
        for name, (module, help) in self._delegated.items():
            sp = sub.add_parser(name, help=help, add_help=False)
            sp.set_defaults(_delegate=module)
        for module in self._native:
            mod = importlib.import_module(module)
            sp = mod.add_parser(sub)
            sp.set_defaults(_main=mod.main, _options=getattr(mod, "OPTIONS", ()), _prog=sp.prog)
        return p

    def main(self, argv=None) -> int:
        """Parse ``argv`` (default ``sys.argv[1:]``) and run the command; its exit code."""
        p = self.parser()
        try:
            args, rest = p.parse_known_args(argv)
        except SystemExit as exc:  # --help (0) or a usage error (2), printed by argparse
            return exc.code if isinstance(exc.code, int) else 2
        module = getattr(args, "_delegate", None)
        if module is not None:
            try:
                return importlib.import_module(module).main(rest)
            except SystemExit as exc:  # its own parser: --help or a usage error
                return exc.code if isinstance(exc.code, int) else 2
        if rest:
            try:
                p.error(f"unrecognized arguments: {' '.join(rest)}")
            except SystemExit as exc:
                return exc.code
        return run(args._prog, args._main, args, args._options)

