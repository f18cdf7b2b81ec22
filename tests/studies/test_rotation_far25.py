"""The rotation study's ``far25`` TODR model is the balanced-field step's TODR (FAR 25.113(a))."""

from __future__ import annotations

import pytest

from tocert.case.loader import case_from_dict
from tocert.certification.far25 import TOD_AEO_FACTOR
from tocert.steps import context
from tocert.steps.rotation import TODR_MODELS


def test_far25_todr_model_reproduces_balanced_field_todr(textbook):
    textbook["aircraft"]["minimum_control_speeds"] = {"ground": "100 kt", "air": "105 kt"}
    ctx = context(case_from_dict(textbook))
    todr_step = ctx.result("balanced_field").quantities["TODR"].value
    p = ctx.problem
    ev = TODR_MODELS["far25"](p)(p.airplane, p.env, p.pilot, p.procedure, p.settings)
    # same technique, same solver tolerance: the same V1 solve, so the same distance to 0.01 %
    assert ev.todr == pytest.approx(todr_step, rel=1e-4)
    assert p.tod_aeo_factor == TOD_AEO_FACTOR == 1.15  # the case default is FAR 25.113(a)(2)'s factor
    assert ev.todr >= p.tod_aeo_factor * ev.tod_aeo - 1e-6  # TODR ≥ 1.15 TOD_AEO
    aeo = TODR_MODELS["aeo_factored"](p)(p.airplane, p.env, p.pilot, p.procedure, p.settings)
    assert aeo.todr == pytest.approx(p.tod_aeo_factor * ev.tod_aeo, rel=1e-9)


# ------------------------------------------------------------------ VR of 25.107(e): warm start (hint)
@pytest.fixture(scope="module")
def a320_problems():
    """The A320 case's SI problems at three masses (VR far25_minimum), solver tolerances 1e-6."""
    from tests.conftest import CASES
    from tocert.case.build import build_problem
    from tocert.case.loader import load_case
    from tocert.studies.points import base_raw

    base = load_case(CASES / "a320_200.yaml")
    problems = {}
    for mass in (62.0, 70.0, 77.0):
        raw = base_raw(base)
        raw["aircraft"]["mass"] = f"{mass} t"
        raw["solver"] = {"rtol": 1e-6, "atol": 1e-6}
        raw["analyses"] = ["speeds"]
        problems[mass] = build_problem(case_from_dict(raw, name=str(base.path), path=base.path))
    return problems


def _search(p, **kwargs):
    from tocert.performance.vr_schedule import far25_minimum_rotation_speed

    ef = p.engine_failure
    kwargs.setdefault("vmca", p.vmca)
    return far25_minimum_rotation_speed(p.airplane, p.env, p.pilot, p.procedure, p.settings,
                                        failed_engines=ef.failed_engines, windmilling_cd0=ef.windmilling_cd0,
                                        **kwargs)


@pytest.mark.parametrize("mass", [62.0, 70.0, 77.0])
def test_warm_vr_is_within_the_tolerance_of_the_cold_search_whatever_the_hint(a320_problems, mass):
    import math

    p = a320_problems[mass]
    assert p.rotation_speed_schedule == "far25_minimum"
    xtol = 0.01
    cold = _search(p, xtol=xtol)
    assert cold.found
    # hints: a close neighbour, far below, far above, outside the searched range, and none (grid search)
    hints = [cold.V_R + 0.13, cold.V_R - 6.0, cold.V_R + 9.0, 0.5 * cold.V_R, 3.0 * cold.V_R, None]
    warm = [_search(p, xtol=xtol, hint=h, on_grid=True) for h in hints]
    for w in warm:
        assert w.found and w.limited_by == cold.limited_by
        # both lie in [root, root + xtol]: within the tolerance of each other
        assert abs(w.V_R - cold.V_R) <= xtol + 1e-9
        assert all(c.margin >= 0.0 for c in w.conditions), "the warm VR meets every condition"
        # on the grid lo + k xtol of the search range
        k = (w.V_R - w.V_R_range[0]) / xtol
        assert abs(k - round(k)) < 1e-6
    # the hint changes the cost, never the answer: a close one costs less than the grid search from the whole range
    assert len({w.V_R for w in warm}) == 1
    close = warm[0]
    assert close.n_simulations < warm[-1].n_simulations
    assert math.isfinite(close.V_R)


def test_warm_search_keeps_the_ends_of_the_range(a320_problems):
    p = a320_problems[70.0]
    cold = _search(p)
    # no VR below 1.05 VMCA (25.107(e)(1)(ii)) with a VMCA that sets the floor: the floor, cold and warm
    high_vmca = cold.V_R / 1.05 + 2.0
    floor_cold = _search(p, vmca=high_vmca)
    floor_warm = _search(p, vmca=high_vmca, hint=floor_cold.V_R + 3.0)
    assert floor_cold.V_R == floor_warm.V_R == pytest.approx(1.05 * high_vmca)
    assert floor_cold.limited_by == floor_warm.limited_by
    # a range that ends below the answer: not found either way
    lo, hi = cold.V_R_range
    short = (lo + 0.5 * (cold.V_R - lo)) / (hi / 1.6)  # the range's end half-way to the answer, over VSR
    none_cold, none_warm = _search(p, vr_max_over_vsr=short), _search(p, vr_max_over_vsr=short, hint=cold.V_R)
    assert not none_cold.found and not none_warm.found


def test_a_search_of_the_same_inputs_is_flown_once_per_process(a320_problems, monkeypatch):
    """The VR search of inputs equal to those of a search before (same airplane, runway, law, procedure, settings,
    options) flies no take-off and gives that search's VR; a changed input (the mass) is searched anew."""
    from dataclasses import replace

    from tocert.performance import vr_schedule

    monkeypatch.setattr(vr_schedule, "_SEARCHES", type(vr_schedule._SEARCHES)())  # this test's own
    flown = []
    real = vr_schedule.simulate_takeoff
    monkeypatch.setattr(vr_schedule, "simulate_takeoff", lambda *a, **k: (flown.append(1), real(*a, **k))[1])
    p = a320_problems[70.0]
    first = _search(p)
    n = len(flown)
    assert n == first.n_simulations > 0
    # an equal copy of the inputs (rebuilt, not the same objects): nothing flown, the same determination
    again = _search(replace(p, airplane=replace(p.airplane), env=replace(p.env)))
    assert len(flown) == n and again == first
    heavier = replace(p, airplane=replace(p.airplane, mass=p.airplane.mass * 1.05))
    other = _search(heavier)
    assert len(flown) > n
    assert other.V_R > first.V_R  # a heavier airplane rotates later (speeds scale with the square root of W)


def test_a_band_of_failed_early_rotations_does_not_lift_the_vr():
    """The A320 at 64.5 t: the 25.107(e)(3) take-off rotated 5 kt early is not completed for a band of trial VRs
    a little above the lowest VR meeting every condition (the margins are not monotone there). The search, cold
    or bracketed from a VR above the band (a sweep's neighbour), gives that lowest VR, below the band, within
    the tolerance; the VR just above the band also meets every condition, so a search that stops above the band
    finds a valid but higher VR (it once did, by 0.3 m/s, at 157 of 250 points of a mass sweep)."""
    import math

    from tests.conftest import CASES
    from tocert.case.build import build_problem
    from tocert.case.loader import load_case

    p = build_problem(load_case(CASES / "a320_200.yaml").with_values({"aircraft.mass": "64506.827 kg"}))
    xtol = 0.01
    cold = _search(p, xtol=xtol)
    assert cold.found and all(c.margin >= 0.0 for c in cold.conditions)
    assert math.isfinite(cold.V_R)
    # hints above the band (0.17-0.30 m/s above the answer at this mass), far above, below, none
    hints = (cold.V_R + 0.4, cold.V_R + 0.6, cold.V_R + 3.0, cold.V_R - 1.0, None)
    warm = [_search(p, xtol=xtol, hint=h, on_grid=True) for h in hints]
    for w in warm:
        assert w.found and abs(w.V_R - cold.V_R) <= xtol + 1e-9, (w.V_R, cold.V_R)
        assert all(c.margin >= 0.0 for c in w.conditions)
    assert len({w.V_R for w in warm}) == 1  # the hint changes the cost, never the answer


def test_grid_vr_is_the_same_for_every_hint_where_the_early_rotation_fails_in_bands():
    """A flight-manual cell of the A320 (67 t, sea level, ISA+20, dry) whose 25.107(e)(3) early-rotation take-off does
    not complete in bands of VR (about 130.1-130.4 and 131.2-131.4 kt): the grid search starts from the boundary of
    the speed conditions, so every hint gives the same VR, the lowest above that boundary meeting 25.107(e)(3) (a
    search from a hint found the end of whichever band it met, 130.9 or 131.5 kt)."""
    from tests.conftest import CASES
    from tocert.case.build import build_problem
    from tocert.case.loader import load_case
    from tocert.steps.flight_manual import _Cells

    case = load_case(CASES / "a320_200.yaml")
    cells = _Cells(case, build_problem(case))
    _, p = cells.problem(cells.changes(67000.0, 0.0, ("isa", 20.0), 0.0, 0.0, "dry"))
    kt = 0.514444
    found = [_search(p, hint=None if h is None else h * kt, on_grid=True) for h in (None, 126, 130, 130.5, 131.3, 134)]
    assert len({f.V_R for f in found}) == 1
    vr = found[0]
    assert all(c.margin >= 0.0 for c in vr.conditions), "the VR meets every condition"
    assert 130.6 < vr.V_R / kt < 131.2  # between the two bands, above the speed boundary (~130.7 kt)
