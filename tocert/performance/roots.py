"""Boundaries on a grid: the lowest index of a grid whose margin is not negative, by regula falsi.

SI floats only. The VR of 25.107(e) (:mod:`tocert.performance.vr_schedule`) and the V1 range of a declared runway
(:meth:`tocert.performance.balanced.FieldLengthSolver.v1_range`) are each the end of a bracket where a margin changes
sign, wanted on a grid (the VR search's ``lo + k xtol``, the V1 range's tolerance): bisection needs log2 of the
bracket's width in trials, regula falsi on margins that are smooth between their kinks two or three, each trial's
neighbour checked so that the grid's boundary is known exactly. A margin at or below ``floor`` (a take-off that was
not completed: no line through it) and a trial that leaves more than half of the bracket switch to bisection for the
next trial, so the count of trials is at most twice the bisection's.
"""

from __future__ import annotations

import math
from collections.abc import Callable

__all__ = ["grid_boundary", "secant_root"]


def secant_root(seen: dict[int, float], a: int, b: int, floor: float = -math.inf) -> float | None:
    """The grid index where the line through the margins at ``a`` and ``b`` is zero (``None``: no usable line, a
    margin missing, at or below ``floor``, or the two equal)."""
    ma, mb = seen.get(a), seen.get(b)
    if ma is None or mb is None or ma <= floor or mb <= floor or ma == mb:
        return None
    root = a - ma * (b - a) / (mb - ma)
    return root if math.isfinite(root) else None


def grid_boundary(value: Callable[[int], float], k_bad: int, k_good: int, floor: float = -math.inf) -> int:
    """The lowest grid index meeting ``value(k) >= 0`` in the bracket (``value(k_bad) < 0 <= value(k_good)``, the
    margin rising with ``k``; ``k_bad`` −1: below the grid, not evaluated).

    Regula falsi on the grid, each trial's neighbour checked; bisection for the next trial whenever one leaves more
    than half of the bracket, or a margin at an end is at or below ``floor``.
    """
    seen: dict[int, float] = {}

    def v(k: int) -> float:
        if k not in seen:
            seen[k] = value(k)
        return seen[k]

    if k_bad >= 0:
        v(k_bad)
    v(k_good)
    bisect = False
    while k_good - k_bad > 1:
        width = k_good - k_bad
        root = None if bisect or k_bad < 0 else secant_root(seen, k_bad, k_good, floor)
        k = (k_bad + k_good) // 2 if root is None else min(max(math.ceil(root - 1e-9), k_bad + 1), k_good - 1)
        if v(k) >= 0.0:
            k_good = k
            if root is not None and k - 1 > k_bad:  # the trial's neighbour below: the boundary, or a good index
                k_bad, k_good = (k - 1, k) if v(k - 1) < 0.0 else (k_bad, k - 1)
        else:
            k_bad = k
            if root is not None and k + 1 < k_good:
                k_bad, k_good = (k, k + 1) if v(k + 1) >= 0.0 else (k + 1, k_good)
        bisect = not bisect and 2 * (k_good - k_bad) > width
    return k_good
