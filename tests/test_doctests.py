"""The ``>>>`` examples of every module of :mod:`asymptotics` and :mod:`verify` run, and show what the code returns.

Each module is collected with :mod:`doctest` (one test per module, so that a
failure names the module and shows doctest's report); the examples print what
a user sees (NumPy 2 scalar reprs included), with ELLIPSIS and
NORMALIZE_WHITESPACE, each docstring at mpmath's default 15 digits.  Examples
that need files or long runs are marked ``# doctest: +SKIP`` in the
docstrings themselves.
"""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import mpmath
import pytest

import asymptotics
import verify

_FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _modules():
    names = []
    for pkg in (asymptotics, verify):
        names.append(pkg.__name__)
        for info in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + "."):
            if not info.name.endswith("__main__"):
                names.append(info.name)
    return sorted(names)


def _tests(name):
    module = importlib.import_module(name)
    return [t for t in doctest.DocTestFinder(exclude_empty=True).find(module, name) if t.examples]


MODULES = _modules()
WITH_EXAMPLES = [name for name in MODULES if _tests(name)]


@pytest.mark.parametrize("name", WITH_EXAMPLES)
def test_module_examples(name):
    tests = _tests(name)
    runner = doctest.DocTestRunner(optionflags=_FLAGS)
    report = []  # doctest replaces sys.stdout while it runs: collect its report, show it in the failure
    for t in tests:
        with mpmath.workdps(15):
            runner.run(t, out=report.append)
    assert runner.failures == 0, (f"{runner.failures} of {runner.tries} examples of {name} failed:\n"
                                  + "".join(report))


def test_examples_are_collected():
    # the collection must see the modules' examples (an empty walk would make the test above vacuous)
    n = sum(len(t.examples) for name in MODULES for t in _tests(name))
    print(f"{n} examples in {len(WITH_EXAMPLES)} of {len(MODULES)} modules")
    assert n > 200 and len(WITH_EXAMPLES) > 15, (n, WITH_EXAMPLES)
