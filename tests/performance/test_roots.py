"""Boundaries on a grid (tocert/performance/roots.py) and the V1 range of a declared runway that uses them
(tocert/performance/balanced.py): the regula-falsi boundary is the brute-force one, in at most twice the trials of
a bisection; the V1 range's bounds fit the runway and lie within the tolerance of a fine bisection."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.performance.test_balanced import CASES, _solver
from tocert.performance.roots import grid_boundary


def _brute(value, n: int) -> int:
    return next(k for k in range(n + 1) if value(k) >= 0.0)


@pytest.mark.parametrize("seed", range(40))
def test_grid_boundary_is_the_lowest_good_index_in_few_trials(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2, 5000))
    root = rng.uniform(0.5, n - 0.5)
    slope, kink, curve = rng.uniform(1e-4, 1.0), rng.uniform(0, n), rng.uniform(-0.5, 0.5)

    def margin(k: float) -> float:  # monotone, piecewise smooth: a kink and a curvature
        x = k - root
        return slope * x * (1.0 + curve * np.tanh(x / n)) * (2.0 if k > kink else 1.0)

    trials: list[int] = []

    def value(k: int) -> float:
        trials.append(k)
        return margin(k)

    assert grid_boundary(value, 0, n) == _brute(margin, n)
    assert len(set(trials)) <= 2 * math.ceil(math.log2(n)) + 2


def test_grid_boundary_falls_back_to_bisection_through_failed_trials():
    """A band of -inf (take-offs not completed) just below the boundary: no secant through it, still exact."""
    def value(k: int) -> float:
        return -1.0 if k < 300 else (-math.inf if k < 720 else 0.01 * (k - 700))

    assert grid_boundary(value, 0, 4000) == 720


@pytest.fixture(scope="module")
def a320_solver():
    ctx, solver = _solver(CASES / "a320_200.yaml")
    return ctx.problem, solver


@pytest.mark.parametrize("runway", [(2100.0, 2100.0), (2200.0, 2050.0), (2050.0, 2300.0)])
def test_v1_range_bounds_fit_the_runway_within_the_tolerance_of_a_fine_bisection(a320_solver, runway):
    problem, solver = a320_solver
    toda, asda = runway
    xtol = 0.005
    v1_min, v1_max, why_min, why_max = solver.v1_range(toda, asda, xtol=xtol)
    lo = solver.vmcg if solver.vmcg is not None else solver.vef_floor * problem.procedure.rotation_speed
    hi = solver.vef_for_v1_at_vr()

    def fine(ok, a: float, b: float) -> float:  # 40 halvings, independent of the grid
        ok_a = ok(a)
        for _ in range(40):
            m = 0.5 * (a + b)
            a, b = (m, b) if ok(m) == ok_a else (a, m)
        return 0.5 * (a + b)

    if why_min in ("TODA", "TODA/TORA"):
        vef_min = solver.vef_for_decision_speed(v1_min)
        assert toda >= solver.evaluate(vef_min).TOD_OEI  # the bound fits: on the conservative side
        exact = fine(lambda v: toda >= solver.evaluate(v).TOD_OEI, lo, hi)
        assert exact - 1e-9 <= vef_min <= exact + xtol
    if why_max == "ASDA":
        vef_max = solver.vef_for_decision_speed(v1_max)
        assert asda >= solver.evaluate(vef_max).ASD
        exact = fine(lambda v: asda >= solver.evaluate(v).ASD, lo, hi)
        assert exact - xtol <= vef_max <= exact + 1e-9
    assert why_min == "TODA"  # the A320 at 77 t (BFL 2026 m) on these runways: a bound set by each distance
    assert why_max == ("VR" if asda > 2200.0 else "ASDA")
