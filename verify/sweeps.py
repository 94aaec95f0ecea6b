"""Sweeps over many lengths or parameters, on any executor.

A sweep maps a picklable function over a list of inputs.  It runs

* in this process when ``executor`` is None (the default; what tests use),
* on any :class:`concurrent.futures.Executor` (a ``ProcessPoolExecutor`` here),
* on a ``dask.distributed.Client`` (optional dependency): the client's
  ``submit`` returns futures that :func:`concurrent.futures.as_completed`
  does not know, so they are gathered through dask's own ``as_completed``.

Results come back in input order whatever the order of completion, and a
progress bar (tqdm) shows how many are done.

Examples
--------
>>> from verify.sweeps import sweep
>>> sweep(abs, [-1, 2, -3], progress=False)
[1, 2, 3]
"""

from __future__ import annotations

import concurrent.futures as cf
from typing import Any, Callable, Iterable

from tqdm.auto import tqdm


def _is_dask_client(executor) -> bool:
    return type(executor).__module__.startswith("distributed") and hasattr(executor, "gather")


def sweep(
    fn: Callable[[Any], Any],
    items: Iterable[Any],
    executor=None,
    *,
    desc: str | None = None,
    progress: bool = True,
) -> list:
    """Apply ``fn`` to every item, on ``executor``, and return the results in input order.

    Parameters
    ----------
    fn : callable
        A module-level (picklable) function of one argument.
    items : iterable
        The inputs.
    executor : None, concurrent.futures.Executor or dask.distributed.Client
        Where to run; None runs serially in this process.
    desc : str, optional
        Label of the progress bar.
    progress : bool
        Show a progress bar.

    Raises
    ------
    TypeError
        If ``executor`` is neither None, an Executor nor a dask Client.
    """
    items = list(items)
    bar = tqdm(total=len(items), desc=desc, disable=not progress, leave=False)
    try:
        if executor is None:
            out = []
            for x in items:
                out.append(fn(x))
                bar.update()
            return out
        if _is_dask_client(executor):
            from distributed import as_completed as dask_as_completed

            futures = executor.map(fn, items, pure=False)
            index = {f.key: i for i, f in enumerate(futures)}
            out = [None] * len(items)
            for fut in dask_as_completed(futures):
                out[index[fut.key]] = fut.result()
                bar.update()
            return out
        if isinstance(executor, cf.Executor):
            futures = {executor.submit(fn, x): i for i, x in enumerate(items)}
            out = [None] * len(items)
            for fut in cf.as_completed(futures):
                out[futures[fut]] = fut.result()
                bar.update()
            return out
        raise TypeError(
            "executor must be None, a concurrent.futures.Executor or a dask.distributed.Client, "
            f"got {type(executor).__name__}"
        )
    finally:
        bar.close()
