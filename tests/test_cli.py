"""The command lines: ``python -m verify`` and ``python -m asymptotics``.

Every option with a range shows it in ``--help``; a value outside it exits with code 2 and a
message on standard error naming the option as typed; ``python -m asymptotics --help`` lists its
commands.  Everything here stops at argument parsing (or a stub), so nothing is computed.
"""

from __future__ import annotations

import math
import subprocess
import sys
import types
from pathlib import Path

import pytest

from asymptotics._cli import Commands, Option, to_flags
from verify import singular_sweep, transitions
from verify.__main__ import main as verify_main

ROOT = Path(__file__).resolve().parent.parent  # run the worktree's packages, not an installed copy
# (command, its OPTIONS): every option of python -m verify that has a range
RANGED = [("transitions", transitions.OPTIONS), ("singular-sweep", singular_sweep.OPTIONS)]


def _help(argv, main, capsys):
    assert main([*argv, "--help"]) == 0
    return " ".join(capsys.readouterr().out.split())  # argparse wraps lines


def _outside(o: Option):
    """Values just outside the option's range, as typed on the command line (the range from its table)."""
    if o.kind is int:
        out = [str(o.lo - 1), "1.5"]
        return out if o.hi is None else [*out, str(o.hi + 1)]
    out = ["nan", "x"]
    if o.lo is not None:
        out.append(repr(o.lo) if o.lo_open else repr(math.nextafter(o.lo, -math.inf)))
    if o.hi is not None:
        out.append(repr(o.hi) if o.hi_open else repr(math.nextafter(o.hi, math.inf)))
    return out


def test_ranges_are_those_of_the_validation():
    # the constants the validation uses, written out independently of the Option table
    from verify.references.singular import DELTA_OVER_L_MAX

    L, D, nb, steps = transitions.OPTIONS
    assert (L.flag, L.lo, L.hi) == ("--L-over-lambda", *transitions.L_OVER_LAMBDA_RANGE)
    assert (D.flag, D.lo, D.lo_open, D.hi) == ("--Delta-over-L-max", 0.0, True, DELTA_OVER_L_MAX)
    assert (nb.flag, nb.param, nb.lo) == ("--branches", "n_branches", 0)
    assert (steps.flag, steps.lo) == ("--branch-steps", 1)
    # the Python function refuses the same values, naming its parameter
    with pytest.raises(ValueError, match=r"L_over_lambda must lie in \[1\.0, 25\.0\]"):
        transitions.transitions(25.5)
    with pytest.raises(ValueError, match="n_branches must be an integer >= 0"):
        transitions.transitions(3.5, n_branches=-1)


@pytest.mark.parametrize("command, options", RANGED)
def test_help_lists_ranges_and_units(command, options, capsys):
    text = _help([command], verify_main, capsys)
    for o in options:
        assert o.flag in text
        assert f"valid: {o.range_text()}" in text, o.flag
        if o.unit:
            assert f"unit: {o.unit}" in text, o.flag


def test_transitions_help_literal(capsys):
    """The help as a user reads it (literal text, not derived from the table)."""
    text = _help(["transitions"], verify_main, capsys)
    assert "--L-over-lambda X sheet length L/lambda (unit: the wrinkle wavelength" in text
    assert "valid: [1.0, 25.0]; default: 3.5" in text
    assert "valid: (0.0, 0.5]" in text
    assert "--branches N" in text and "valid: an integer >= 0; default: 2" in text
    assert "(B rho g)^(1/2)" in text


@pytest.mark.parametrize("command, option, value",
                         [(c, o, v) for c, opts in RANGED for o in opts for v in _outside(o)])
def test_out_of_range_exits_2_naming_the_option(command, option, value, capsys):
    argv = [command, f"{option.flag}={value}"]
    if command == "transitions" and option.flag != "--L-over-lambda":
        argv.append("--L-over-lambda=3.5")
    assert verify_main(argv) == 2
    cap = capsys.readouterr()
    assert cap.out == ""
    assert f"argument {option.flag}: must" in cap.err
    assert option.param not in cap.err.replace(option.flag, "") or option.param == "workers"
    assert "L-over-lambda)" not in cap.err  # no suffix from another option


@pytest.mark.parametrize("argv, flag", [(["--L-over-lambda", "0.5"], "--L-over-lambda"),
                                        (["--L-over-lambda", "26"], "--L-over-lambda"),
                                        (["--Delta-over-L-max", "0.6"], "--Delta-over-L-max"),
                                        (["--branches", "-2"], "--branches"),
                                        (["--branch-steps", "0"], "--branch-steps")])
def test_transitions_literal_refusals(argv, flag, capsys):
    assert verify_main(["transitions", *argv]) == 2
    err = capsys.readouterr().err
    assert f"python -m verify transitions: error: argument {flag}: must" in err


def test_later_errors_name_the_option(monkeypatch, capsys):
    """A ValueError raised while the command runs: exit 2, stderr, parameter names turned into flags."""

    def refuse(*args, **kwargs):
        raise ValueError("n_branches must be at most the number of points (3) for L_over_lambda = 3.5")

    monkeypatch.setattr(transitions, "transitions", refuse)
    assert verify_main(["transitions", "--branches", "5"]) == 2
    cap = capsys.readouterr()
    assert cap.out == ""
    assert cap.err.strip() == ("python -m verify transitions: error: --branches must be at most the number of "
                               "points (3) for --L-over-lambda = 3.5")


def test_to_flags_whole_names_only():
    opts = [Option("--L", "L", float), Option("--L-over-lambda", "L_over_lambda", float)]
    assert to_flags("L_over_lambda and L, not L_max or Delta_over_L", opts) == \
        "--L-over-lambda and --L, not L_max or Delta_over_L"


def test_audit_only_refuses_unknown(capsys):
    assert verify_main(["audit", "--only", "sec_nowhere"]) == 2
    err = capsys.readouterr().err
    assert "argument --only: unknown claim ids or sections ['sec_nowhere']" in err
    assert "sec_landau" in err  # the valid sections are listed


@pytest.mark.parametrize("command", ["audit", "bench", "singular-sweep", "transitions"])
def test_every_verify_command_has_help(command, capsys):
    text = _help([command], verify_main, capsys)
    assert text.startswith(f"usage: python -m verify {command}")


def test_verify_help_lists_commands(capsys):
    text = _help([], verify_main, capsys)
    for command in ("audit", "transitions", "bench", "singular-sweep", "scene"):
        assert command in text


def test_asymptotics_help_lists_commands():
    out = subprocess.run([sys.executable, "-m", "asymptotics", "--help"], capture_output=True, text=True, cwd=ROOT)
    assert out.returncode == 0, out.stderr
    assert "codegen" in out.stdout and "texdoc" in out.stdout
    bad = subprocess.run([sys.executable, "-m", "asymptotics", "no-such-command"], capture_output=True, text=True,
                         cwd=ROOT)
    assert bad.returncode == 2 and "invalid choice: 'no-such-command'" in bad.stderr


def test_asymptotics_delegates_to_the_module_parsers(capsys):
    from asymptotics.__main__ import main

    assert main(["codegen", "--help"]) == 0
    assert "--out" in capsys.readouterr().out
    assert main(["texdoc", "--help"]) == 0
    text = capsys.readouterr().out
    assert "--check" in text and "--pdf" in text
    assert main(["codegen", "--no-such-option"]) == 2
    assert "unrecognized arguments: --no-such-option" in capsys.readouterr().err


def test_module_entry_point_kept():
    out = subprocess.run([sys.executable, "-m", "asymptotics.codegen", "--help"], capture_output=True, text=True,
                         cwd=ROOT)
    assert out.returncode == 0 and "--out" in out.stdout


def test_one_call_registers_a_command(monkeypatch, capsys):
    """A module with add_parser/main/OPTIONS becomes a command with one add() (as thresholds will)."""
    mod = types.ModuleType("fake_thresholds")
    mod.OPTIONS = (Option("--m-max", "m_max", float, 0.0, 1.0, hi_open=True, help="largest parameter m"),)

    def add_parser(sub):
        p = sub.add_parser("thresholds", help="fake command")
        mod.OPTIONS[0].add_to(p, 0.5)
        return p

    def main(args):
        if args.m_max > 0.9:
            raise ValueError(f"m_max must be <= 0.9 here, got {args.m_max}")
        print(args.m_max)
        return 0

    mod.add_parser, mod.main = add_parser, main
    monkeypatch.setitem(sys.modules, "fake_thresholds", mod)
    cmds = Commands("python -m pkg", "test")
    cmds.add("fake_thresholds")
    assert cmds.main(["--help"]) == 0
    assert "thresholds" in capsys.readouterr().out
    assert cmds.main(["thresholds", "--help"]) == 0
    assert "valid: [0.0, 1.0)" in " ".join(capsys.readouterr().out.split())
    assert cmds.main(["thresholds", "--m-max", "1"]) == 2
    assert "argument --m-max: must lie in [0.0, 1.0), got 1.0" in capsys.readouterr().err
    assert cmds.main(["thresholds", "--m-max", "0.95"]) == 2
    assert "python -m pkg thresholds: error: --m-max must be <= 0.9 here" in capsys.readouterr().err
    assert cmds.main(["thresholds", "--m-max", "0.25"]) == 0
    assert capsys.readouterr().out.strip() == "0.25"
