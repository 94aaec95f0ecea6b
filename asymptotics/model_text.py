"""A sheet model from text: a whitelist parser for formulas and the TOML model file.

A user's model is data, never code.  Formulas are parsed by Python's
:mod:`ast` parser (which builds a syntax tree and runs nothing) and the tree
is then walked by :func:`parse_expression`, which accepts only numbers,
declared names, the operators + - * / ** and unary -, and calls of
``sin``, ``cos``, ``exp`` and ``sqrt`` with one argument; every other node
is an error naming the field.  ``eval``, ``sympify`` and ``parse_expr`` are
never applied to the text.

The model file (TOML)::

    name = "my-sheet"                      # optional; default: the file's stem
    energy = "dphi**2/2 + kf*h**2/2"       # in phi, dphi (phi'), h and the parameters
    left = "hinged"                        # hinged | clamped | free, or two conditions:
    right = ["h", "dphi"]                  #   expressions in phi, dphi, h, Q that vanish there
    families = []                          # optional: declared exact families ("jacobi-periodic")

    [parameters]
    kf = 1                                 # name = number (or exact text: "1/2")

Examples
--------
>>> from asymptotics.model_text import loads
>>> m = loads('energy = "dphi**2/2 + h**2/2"\\nleft = "hinged"\\nright = "clamped"', name="w")
>>> m.energy, m.left.kind, m.right.kind
(dphi**2/2 + h**2/2, 'hinged', 'clamped')
"""

from __future__ import annotations

import ast
import tomllib
from pathlib import Path

import sympy as sp

from .model import BUILTIN, END_SYMBOLS, ENERGY_SYMBOLS, End, SheetModel, builtin

__all__ = ["parse_expression", "loads", "load", "resolve", "FUNCTIONS", "KEYS"]

#: The functions a formula may call.
FUNCTIONS = {"sin": sp.sin, "cos": sp.cos, "exp": sp.exp, "sqrt": sp.sqrt}
#: The keys of a model file and what each holds.
KEYS = {
    "name": "the model's name (text; default: the file's stem)",
    "energy": "the energy density (text) in phi, dphi (phi'), h and the parameters",
    "left": "the end at s = -L/2: hinged, clamped, free, or a list of two conditions in phi, dphi, h, Q",
    "right": "the end at s = +L/2, as left",
    "families": "declared exact solution families (list of names; proved before use)",
    "parameters": "a table name = number",
    "description": "one line of text",
}
_MAX_CHARS = 2000
_MAX_DEPTH = 60
_MAX_EXPONENT = 64
_BINOPS = {ast.Add: sp.Add, ast.Sub: lambda a, b: a - b, ast.Mult: sp.Mul,
           ast.Div: lambda a, b: a / b, ast.Pow: sp.Pow}


def _number(value, field):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{field}: only real numbers are allowed, got {value!r}")
    if isinstance(value, float):
        if value != value or value in (float("inf"), float("-inf")):
            raise ValueError(f"{field}: numbers must be finite, got {value!r}")
        # the decimal the user wrote, exactly (0.1 -> 1/10)
        return sp.Rational(repr(value))
    return sp.Integer(value)


def parse_expression(text, names, field: str) -> sp.Expr:
    """A SymPy expression from ``text``, allowing only the whitelisted syntax.

    Parameters
    ----------
    text : str
        The formula.
    names : dict
        {name: SymPy object} of the names the formula may use (``pi`` is always allowed).
    field : str
        The field's name, for the error messages.

    Examples
    --------
    >>> import sympy as sp
    >>> from asymptotics.model_text import parse_expression
    >>> x = sp.Symbol("x")
    >>> parse_expression("x**2/2 + sin(x)", {"x": x}, "energy")
    x**2/2 + sin(x)
    >>> parse_expression("__import__('os')", {"x": x}, "energy")
    Traceback (most recent call last):
    ...
    ValueError: energy: only sin, cos, exp, sqrt may be called, got a call of __import__
    """
    if not isinstance(text, str):
        raise ValueError(f"{field} must be text (a formula in quotes), got {type(text).__name__} {text!r}")
    if len(text) > _MAX_CHARS:
        raise ValueError(f"{field}: a formula may have at most {_MAX_CHARS} characters, got {len(text)}")
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise ValueError(f"{field}: not a formula ({exc.msg} at column {exc.offset}): {text!r}") from None
    allowed = dict(names, pi=sp.pi)

    def walk(node, depth):
        if depth > _MAX_DEPTH:
            raise ValueError(f"{field}: formula nested deeper than {_MAX_DEPTH}")
        if isinstance(node, ast.Expression):
            return walk(node.body, depth + 1)
        if isinstance(node, ast.Constant):
            return _number(node.value, field)
        if isinstance(node, ast.Name):
            if node.id not in allowed:
                raise ValueError(f"{field}: unknown name {node.id!r}; allowed: {', '.join(sorted(allowed))}")
            return allowed[node.id]
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            v = walk(node.operand, depth + 1)
            return -v if isinstance(node.op, ast.USub) else v
        if isinstance(node, ast.BinOp) and type(node.op) in _BINOPS:
            a, b = walk(node.left, depth + 1), walk(node.right, depth + 1)
            if isinstance(node.op, ast.Pow):
                if not (b.is_number and abs(b) <= _MAX_EXPONENT):
                    raise ValueError(f"{field}: exponents must be numbers of size at most {_MAX_EXPONENT}, got {b}")
                if a.is_number and a != 0 and abs(sp.log(abs(a), 10) * b) > 300:
                    raise ValueError(f"{field}: a number beyond 1e300 ({a}**{b})")
            if isinstance(node.op, ast.Div) and b == 0:
                raise ValueError(f"{field}: division by zero")
            return _BINOPS[type(node.op)](a, b)
        if isinstance(node, ast.Call):
            fname = node.func.id if isinstance(node.func, ast.Name) else "an expression"
            if not isinstance(node.func, ast.Name) or node.func.id not in FUNCTIONS:
                raise ValueError(f"{field}: only {', '.join(FUNCTIONS)} may be called, got a call of {fname}")
            if len(node.args) != 1 or node.keywords:
                raise ValueError(f"{field}: {fname} takes exactly one argument")
            return FUNCTIONS[fname](walk(node.args[0], depth + 1))
        what = type(node).__name__
        raise ValueError(f"{field}: {what} is not allowed in a formula (numbers, names, + - * / **, "
                         f"{', '.join(FUNCTIONS)} only)")

    return walk(tree, 0)


def _end(value, field):
    if isinstance(value, str):
        if value not in ("hinged", "clamped", "free"):
            raise ValueError(f"{field} must be hinged, clamped, free or a list of two conditions, got {value!r}")
        return End(value)
    if isinstance(value, list):
        if len(value) != 2:
            raise ValueError(f"{field}: an explicit end takes exactly two conditions, got {len(value)}")
        conds = tuple(parse_expression(c, dict(END_SYMBOLS), f"{field}[{i}]") for i, c in enumerate(value))
        return End("explicit", conds)
    raise ValueError(f"{field} must be text or a list of two conditions, got {type(value).__name__}")


def from_dict(data: dict, name: str | None = None, source: str = "model") -> SheetModel:
    """A :class:`SheetModel` from the parsed TOML table (see the module docstring)."""
    if not isinstance(data, dict):
        raise ValueError(f"{source}: a model is a table of keys {', '.join(KEYS)}")
    unknown = sorted(set(data) - set(KEYS))
    if unknown:
        raise ValueError(f"{source}: unknown keys {unknown}; a model file has {', '.join(KEYS)}")
    for key in ("energy", "left", "right"):
        if key not in data:
            raise ValueError(f"{source}: missing key {key!r} ({KEYS[key]})")
    raw_params = data.get("parameters", {})
    if not isinstance(raw_params, dict):
        raise ValueError(f"{source}: parameters must be a table name = number")
    params = {}
    for k, v in raw_params.items():
        if not k.isidentifier() or k in FUNCTIONS:
            raise ValueError(f"{source}: parameters.{k}: not a valid parameter name")
        if isinstance(v, str):  # exact text such as "1/2" (what SheetModel.text writes)
            val = parse_expression(v, {}, f"parameters.{k}")
            if not (val.is_number and val.is_real):
                raise ValueError(f"{source}: parameters.{k}: must be a real number, got {v!r}")
            params[k] = val
        else:
            params[k] = _number(v, f"parameters.{k}")
    names = dict(ENERGY_SYMBOLS)
    reserved = set(names) | {"Q", "pi"}
    clash = sorted(set(params) & reserved)
    if clash:
        raise ValueError(f"{source}: parameters {clash} clash with reserved names {sorted(reserved)}")
    psyms = {k: sp.Symbol(k, real=True) for k in params}
    energy = parse_expression(data["energy"], dict(names, **psyms), "energy")
    families = data.get("families", [])
    if not isinstance(families, list) or not all(isinstance(f, str) for f in families):
        raise ValueError(f"{source}: families must be a list of names")
    left, right = _end(data["left"], "left"), _end(data["right"], "right")
    model_name = data.get("name", name)
    if not isinstance(model_name, str) or not model_name:
        raise ValueError(f"{source}: name must be non-empty text (or give the file a name), got {model_name!r}")
    description = data.get("description", "")
    if not isinstance(description, str):
        raise ValueError(f"{source}: description must be text")
    try:
        return SheetModel(model_name, energy, left, right, tuple(params.items()), tuple(families), description)
    except ValueError as exc:
        raise ValueError(f"{source}: {exc}") from None


def loads(text: str, name: str | None = None, source: str = "model") -> SheetModel:
    """A :class:`SheetModel` from TOML text."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"{source}: not valid TOML: {exc}") from None
    return from_dict(data, name, source)


def load(path) -> SheetModel:
    """A :class:`SheetModel` from a TOML file (its stem is the default name)."""
    p = Path(path)
    if not p.is_file():
        raise ValueError(f"model file {str(p)!r} does not exist")
    return loads(p.read_text(encoding="utf-8"), name=p.stem, source=str(p))


def resolve(spec, params=None) -> SheetModel:
    """The model named ``spec`` (built-in) or read from ``spec`` (a .toml file), with parameters overridden.

    ``params``: {name: number} (e.g. from ``--param NAME=VALUE``); each must be
    a declared parameter of the model.
    """
    if isinstance(spec, SheetModel):
        model = spec
    elif isinstance(spec, (str, Path)) and str(spec).endswith(".toml"):
        model = load(spec)
    elif isinstance(spec, str) and spec in BUILTIN:
        model = builtin(spec)
    else:
        raise ValueError(f"model must be one of {', '.join(BUILTIN)} or a .toml file, got {spec!r}")
    if params:
        declared = dict(model.parameters)
        unknown = sorted(set(params) - set(declared))
        if unknown:
            raise ValueError(f"--param: model {model.name!r} has no parameters {unknown}"
                             + (f"; it has {sorted(declared)}" if declared else "; it has none"))
        new = dict(declared)
        new.update({k: _number(v, f"--param {k}") for k, v in params.items()})
        model = SheetModel(model.name, model.energy, model.left, model.right, tuple(new.items()),
                           model.families, model.description)
    return model


def parse_params(items) -> dict:
    """{name: number} from ``NAME=VALUE`` strings (the ``--param`` option)."""
    out = {}
    for item in items or ():
        if "=" not in item:
            raise ValueError(f"--param takes NAME=VALUE, got {item!r}")
        k, v = item.split("=", 1)
        k = k.strip()
        try:
            value = float(v)
        except ValueError:
            raise ValueError(f"--param {k}: the value must be a number, got {v!r}") from None
        out[k] = int(value) if value.is_integer() and "." not in v and "e" not in v.lower() else value
    return out
