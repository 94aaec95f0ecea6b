"""Numeric truth for the toolkit: references, checks of the paper's claims, reports.

The public entry point in the paper's units (lengths over lambda) is :class:`verify.Sheet`
(:mod:`verify.sheet`); it is imported on first use, so that ``import verify`` stays light.
"""

__all__ = ["Sheet"]


def __getattr__(name):
    if name == "Sheet":
        from .sheet import Sheet

        return Sheet
    raise AttributeError(f"module 'verify' has no attribute {name!r}")
