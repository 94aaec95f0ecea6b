"""Shared work for the checks: each expensive object is computed once per audit."""

from __future__ import annotations

from functools import cached_property
from pathlib import Path


class Context:
    """Lazily built, cached inputs of the checks (one model, one expansion, ...).

    ``plot_dir`` is where checks may save figures (None: no plots).  What a
    check computes independently of the paper's transcription (a derivation,
    a reference solution) belongs here or in a cache, so that running the
    check again on an altered transcription (the mutation tests) costs only
    the comparison.
    """

    def __init__(self, plot_dir: Path | None = None):
        self.plot_dir = plot_dir
        self._memo: dict = {}

    def memo(self, key, fn, *args):
        """``fn(*args)``, computed once per context under ``key``."""
        if key not in self._memo:
            self._memo[key] = fn(*args)
        return self._memo[key]

    def null_mode(self, N: int, parity: str = "even") -> dict:
        """The first null mode of the linearised hinged problem (:func:`verify.references.stability.null_mode`)."""
        from ..references.stability import null_mode

        return self.memo(("null_mode", int(N), parity), null_mode, int(N), parity)

    def pyplot(self):
        """matplotlib.pyplot on the Agg backend, or None when no plots are wanted or possible."""
        if self.plot_dir is None:
            return None
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            return None
        return plt

    def save_figure(self, fig, name: str) -> str:
        """Lay out, save into ``plot_dir`` (110 dpi) and close a figure; returns ``name`` for the evidence."""
        import matplotlib.pyplot as plt

        fig.tight_layout()
        fig.savefig(self.plot_dir / name, dpi=110)
        plt.close(fig)
        return name

    @cached_property
    def model(self):
        from asymptotics.model import derive

        return derive()

    @cached_property
    def periodic(self):
        from asymptotics.periodic import derive

        return derive()
