"""The figures of a report drawn on forked processes, in the order they are given.

A case report draws about twenty figures (a quarter of a cold ``tocert run``) after its analyses, in one
process while the machine's other cores wait. Here the figures not in the render cache are drawn on
``workers`` processes forked from this one: a forked worker is a copy of this process, with the figure
functions (closures over the analysed records), matplotlib and its fonts already in memory, so nothing is
pickled but the figure's index on the way there and its PNG bytes on the way back. Each PNG is the one this
process would draw (same program, same data, same rc settings): the bytes do not depend on the worker count.

Where processes cannot be forked (macOS, Windows: :func:`tocert.studies.execution.can_fork`), with one worker,
for fewer than :data:`MIN_PARALLEL` figures to draw, or in a pool's worker (which may not start processes of its
own), they are drawn here, one after the other.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Iterable, Sequence

__all__ = ["MIN_PARALLEL", "draw_all"]

#: fewest figures to draw for which the workers are forked (below, the fork does not pay)
MIN_PARALLEL = 4

#: the figures of the current :func:`draw_all` under ``"draws"`` (set before the workers are forked: they inherit it)
_PENDING: dict[str, Sequence[Callable[[], bytes]]] = {}


def _draw(index: int) -> bytes:
    """Worker: the PNG of figure ``index`` of :data:`_PENDING`."""
    return _PENDING["draws"][index]()


def draw_all(draws: Sequence[Callable[[], bytes]], workers: int,
             done: Callable[[int], None] | None = None) -> list[bytes]:
    """``[draw() for draw in draws]``, on ``workers`` forked processes when it pays.

    Parameters
    ----------
    draws : functions returning the PNG bytes of one figure each
    workers : processes to draw on (1: here)
    done : told the count of figures drawn so far, after each one

    Returns
    -------
    The PNG bytes, in the order of ``draws``.
    """
    from ..studies.execution import can_fork, ignore_sigint

    n = len(draws)
    workers = min(workers, n)
    if workers < 2 or n < MIN_PARALLEL or not can_fork() or multiprocessing.current_process().daemon:
        return _collect((draw() for draw in draws), done)
    _PENDING["draws"] = draws
    try:
        with multiprocessing.get_context("fork").Pool(workers, initializer=ignore_sigint) as pool:
            return _collect(pool.imap(_draw, range(n), chunksize=1), done)
    finally:
        _PENDING.clear()


def _collect(pngs: Iterable[bytes], done: Callable[[int], None] | None) -> list[bytes]:
    """The PNGs as they come, ``done`` told the count after each one."""
    out: list[bytes] = []
    for png in pngs:
        out.append(png)
        if done:
            done(len(out))
    return out
