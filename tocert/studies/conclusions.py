"""Conclusions of a sweep written from its computed numbers: trend, range, optimum, what did not complete.

Each sentence is read off the sweep's table (no number is typed in): for every output column, the
change over the swept range, whether it is monotonic, and where an interior optimum lies; points
whose take-off was not completed are counted and named by outcome. One-parameter sweeps describe
the curve; two-parameter sweeps describe each curve of the second parameter.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..constants import KNOT

#: relative change below which an output is called unchanged over the range
FLAT = 0.002
#: relative step below which a step against the trend is numerical noise (solver tolerances)
NOISE = 1e-4


def _fmt(x: float) -> str:
    if x == 0.0 or not math.isfinite(x):
        return f"{x:g}"
    digits = max(0, 3 - math.floor(math.log10(abs(x))))
    return f"{x:,.{min(digits, 4)}f}".replace(",", " ")


def _value(v: object) -> str:
    """A swept input value: integers with thin spaces, others to 4 significant digits, text as is."""
    if not isinstance(v, (int, float, np.floating, np.integer)) or isinstance(v, bool):
        return str(v)
    x = float(v)
    return f"{x:,.0f}".replace(",", " ") if abs(x) >= 1000 else f"{x:.4g}"


def curve_sentence(name: str, unit: str, x: Sequence[object], y: np.ndarray, xlabel: str, xunit: str) -> str:
    """One sentence on ``y`` against ``x`` (finite values only, in sweep order); speeds in kt, angles in deg."""
    if unit == "m/s":
        y, unit = np.asarray(y, dtype=float) / KNOT, "kt"
    elif unit in ("rad", "rad/s"):
        y, unit = np.degrees(np.asarray(y, dtype=float)), "deg" + unit[3:]
    u = f" {unit}" if unit and unit != "-" else ""
    xu = f" {xunit}" if xunit and xunit != "-" else ""
    first, last = float(y[0]), float(y[-1])
    span = f"{_value(x[0])}{xu} to {_value(x[-1])}{xu}"
    ref = max(abs(first), abs(last), 1e-300)
    if float(np.max(y) - np.min(y)) <= FLAT * ref:
        return f"{name} stays at {_fmt(first)}{u} (within {FLAT:.1%}) as {xlabel} goes from {span}."
    d = np.diff(y)
    noise = NOISE * ref  # a step smaller than this is not a reversal of the trend
    change = f"{(last - first) / abs(first):+.1%}" if first != 0.0 else ""
    if last > first and np.all(d >= -noise):
        return f"{name} rises from {_fmt(first)}{u} to {_fmt(last)}{u} ({change}) as {xlabel} goes from {span}."
    if last < first and np.all(d <= noise):
        return f"{name} falls from {_fmt(first)}{u} to {_fmt(last)}{u} ({change}) as {xlabel} goes from {span}."
    i_min, i_max = int(np.argmin(y)), int(np.argmax(y))
    where = (f"lowest, {_fmt(float(y[i_min]))}{u}, at {xlabel} = {_value(x[i_min])}{xu}" if 0 < i_min < len(y) - 1
             else f"highest, {_fmt(float(y[i_max]))}{u}, at {xlabel} = {_value(x[i_max])}{xu}")
    return f"{name} is not monotonic over {span}: {where} ({_fmt(first)}{u} → {_fmt(last)}{u})."


def sweep_conclusions(frame: pd.DataFrame, parameters: Sequence[tuple[str, str, str]],
                      outputs: Sequence[tuple[str, str, str]]) -> list[str]:
    """Sentences describing a sweep table.

    Parameters
    ----------
    frame : the sweep table (one row per point, an ``outcome`` column)
    parameters : (column, label, unit) of each swept input, 1 or 2
    outputs : (column, name, unit) of each output

    Returns
    -------
    list of str
        First the points that did not complete (if any), then one sentence per output and curve.
    """
    out: list[str] = []
    done = frame["outcome"] == "completed" if "outcome" in frame else pd.Series(True, index=frame.index)
    if not done.all():
        bad = frame.loc[~done, "outcome"].value_counts()
        out.append(f"{int((~done).sum())} of {len(frame)} points did not complete ("
                   + ", ".join(f"{k}: {v}" for k, v in bad.items()) + "); the sentences below use the others.")
    ok = frame[done]
    (xcol, xlabel, xunit) = parameters[0]
    groups: list[tuple[str, pd.DataFrame]]
    if len(parameters) == 2:
        zcol, zlabel, zunit = parameters[1]
        zu = f" {zunit}" if zunit and zunit != "-" else ""
        groups = [(f" ({zlabel} {_value(z)}{zu})", g) for z, g in ok.groupby(zcol, sort=False)]
    else:
        groups = [("", ok)]
    for col, name, unit in outputs:
        for suffix, g in groups:
            y = pd.to_numeric(g[col], errors="coerce").to_numpy(dtype=float)
            keep = np.isfinite(y)
            if keep.sum() < 2:
                continue
            x = list(g[xcol][keep])
            out.append(curve_sentence(name + suffix, unit, x, y[keep], xlabel, xunit))
    return out
