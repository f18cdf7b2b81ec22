"""VR determined from the conditions of [14CFR25] 25.107(e), not a ratio picked by hand.

SI floats only; speeds are calibrated airspeeds (CAS) unless named ``_tas``. The lowest VR is
found whose take-offs, flown with the problem's own elevator law (whatever it is: the search only
simulates), meet every condition of :func:`tocert.certification.speeds.rotation_speed_conditions`
(VR ≥ 1.05 VMCA, V2MIN reached by 35 ft with the critical engine failed, VLOF ≥ 1.10 VMU all
engines and ≥ 1.05 VMU one engine inoperative, 1.08 / 1.04 when geometry-limited) and, with
``early_rotation=True``, :func:`tocert.certification.rotation.early_rotation_condition` (25.107(e)(3):
rotating 5 kt early with the engine out needs no longer distance). The factors live in
:mod:`tocert.certification`; this module only flies the take-offs and finds the root.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, replace

from ..airplane.model import Airplane, Environment
from ..certification.rotation import EARLY_ROTATION_DECREMENT, early_rotation_condition
from ..certification.speeds import VR_OVER_VMCA, RotationCondition, rotation_speed_conditions
from ..dynamics.pilot import ElevatorLaw
from ..dynamics.simulate import Procedure, SolverSettings, Trajectory, simulate_takeoff
from .roots import grid_boundary, secant_root
from .speeds import minimum_unstick_speed, stall_speed_1g

#: name of the search floor when no condition sets VR (VR = VSR: no rotation below the stall speed)
FLOOR_VSR = "VR ≥ VSR: search floor"
#: outcome when no VR in the searched range meets every condition
NOT_FOUND = "not found"
#: step [-, of VSR] by which the top of the search range comes down while its take-offs are not completed
HI_STEP = 0.05
#: a margin at or below this is a trial VR whose take-offs were not completed (:func:`_far25_search`: −1000)
NOT_COMPLETED = -1e3 + 1e-6
#: first step [m/s] of the grid search's bracket of 25.107(e)(3) above the speed boundary (:func:`_grid_search`)
E3_STEP = 0.05


@dataclass(frozen=True)
class RotationSpeedSchedule:
    """The VR of [14CFR25] 25.107(e)(1) and how it was found.

    Attributes
    ----------
    V_R : the lowest VR meeting every condition, CAS [m/s] (``nan`` when none was found)
    limited_by : the condition that sets it (the one with the smallest margin there)
    conditions : the conditions at ``V_R``
    V_R_range : (lowest, highest) VR searched, CAS [m/s]
    n_simulations : take-offs flown
    message : explanation for the report
    """

    V_R: float
    limited_by: str
    conditions: tuple[RotationCondition, ...]
    V_R_range: tuple[float, float]
    n_simulations: int
    message: str

    @property
    def found(self) -> bool:
        return self.limited_by != NOT_FOUND


#: searches kept by :func:`far25_minimum_rotation_speed` in this process (the most recent)
SEARCHES_KEPT = 64
_SEARCHES: OrderedDict[str, RotationSpeedSchedule] = OrderedDict()


def _search_key(*inputs: object) -> str | None:
    """The data digest of the inputs of a search (:func:`tocert.codec.digest`: the canonical tree of the tocert
    data types and the bytes of their arrays; ``None`` for inputs it does not encode): equal digests are equal
    inputs, so a search of the same inputs flies the same take-offs and finds the same VR, to the last bit."""
    from ..codec import EncodeError, digest

    try:
        return digest(inputs)
    except (EncodeError, TypeError, ValueError):  # a closure, a compiled function: not kept, searched every time
        return None


def far25_minimum_rotation_speed(airplane: Airplane, env: Environment, pilot: ElevatorLaw, procedure: Procedure,
                                 settings: SolverSettings, *, failed_engines: int, windmilling_cd0: float,
                                 vmca: float | None = None, vr_max_over_vsr: float = 1.6,
                                 early_rotation: bool = True, xtol: float = 0.01,
                                 hint: float | None = None, hint_step: float = 0.05,
                                 on_grid: bool | None = None) -> RotationSpeedSchedule:
    """The lowest VR meeting [14CFR25] 25.107(e)(1)(ii)-(iv), with the problem's elevator law.

    The search of the same inputs (airplane, runway, elevator law, procedure, settings, failure,
    options; compared by their data digest) is done once per process (the :data:`SEARCHES_KEPT` last ones
    are kept): the points of a sensitivity that vary an input the take-off does not read (braking, climb
    drag, ...) and the steps of a case run that fly the same take-off get the VR of the first search, the
    same to the last bit. :func:`_far25_search` below; the parameters are its.

    Parameters
    ----------
    airplane, env, pilot : the airplane, its runway and the elevator law (started at VR)
    procedure : the all-engines take-off procedure (its screen height is the 35 ft of 25.107(e)(1)(iii));
        its ``rotation_speed`` is ignored
    settings : integrator settings
    failed_engines, windmilling_cd0 : the critical-engine failure of the engine-out take-off
    vmca : VMCA, CAS [m/s], or ``None``
    vr_max_over_vsr : upper end of the search, over VSR [-]
    early_rotation : include the 25.107(e)(3) condition (one more engine-out take-off per trial VR)
    xtol : tolerance on VR [m/s]; the returned VR meets every condition (rounded up)
    hint : a VR near the answer, CAS [m/s] (the VR of a neighbouring point of a study), or ``None``:
        the search is then bracketed from the hint instead of the whole range (warm start, below)
    hint_step : first step [m/s] of the bracket search from ``hint`` (doubled at each step)
    on_grid : answer on the grid ``lo + k xtol`` (below); default: when a ``hint`` is given. Without a
        hint the grid search brackets from the whole range, so that every point of a study gives the
        grid's VR whether or not a neighbour's VR was at hand

    Returns
    -------
    RotationSpeedSchedule

    Notes
    -----
    For each trial VR the take-offs are flown all engines, and with the critical engine failed at
    VEF = VR − 5 kt (the engine-out take-off of 25.111(c)(2) that decides V2 at 35 ft; a failure
    earlier changes mainly the ground roll to VR), and that one again rotated 5 kt early for
    25.107(e)(3) (same VEF, so both rotate with the engine out). Every condition's margin rises
    with VR over the range that matters (a later rotation lifts off and reaches 35 ft faster; an
    early rotation costs distance only near a geometry-limited VMU), so the smallest margin — the
    speed margins [m/s] and the 25.107(e)(3) distance margin / 100 m·s⁻¹ per m (only its sign
    matters at the root) — changes sign once, found with Brent's method between the search floor max(VSR, 1.05 VMCA) and
    ``vr_max_over_vsr`` VSR (VSR as a floor is not a condition of 25.107(e): no rotation below the
    1-g stall speed). A take-off that is not completed (tail strike, no lift-off) counts as
    not meeting the conditions; the top of the range comes down in steps of :data:`HI_STEP` VSR
    while its take-offs are not completed (an airplane whose ground-attitude lift carries its weight
    below ``vr_max_over_vsr`` VSR lifts off level or settles back before such a VR).
    VSR = VS1g ([14CFR25] 25.103(a)); VMU of 25.107(d).

    The take-offs are flown with events only and their speeds and distances read at the events
    (no samples, no table). With a ``hint`` (warm start) the sign change is bracketed outward from
    the hint in steps of ``hint_step``, doubled at each step, within the same range and with the
    same outcomes at its ends (the search floor, or no VR); the answer is then the lowest VR of the
    grid ``lo + k xtol`` meeting every condition (two adjacent grid VRs that bracket the sign change,
    found by Brent's method and then checked on the grid): it does not depend on the hint, so the
    points of a study give the same VR whatever their order, batching or cache, and like the cold
    search it lies in [root, root + xtol], within ``xtol`` of the cold search's VR.
    """
    key = _search_key(airplane, env, pilot, procedure, settings, failed_engines,
                      windmilling_cd0, vmca, vr_max_over_vsr, early_rotation, xtol, hint, hint_step, on_grid)
    if key is not None and key in _SEARCHES:
        _SEARCHES.move_to_end(key)
        return _SEARCHES[key]
    found = _far25_search(airplane, env, pilot, procedure, settings, failed_engines=failed_engines,
                          windmilling_cd0=windmilling_cd0, vmca=vmca, vr_max_over_vsr=vr_max_over_vsr,
                          early_rotation=early_rotation, xtol=xtol, hint=hint, hint_step=hint_step,
                          on_grid=on_grid)
    if key is not None:
        _SEARCHES[key] = found
        while len(_SEARCHES) > SEARCHES_KEPT:
            _SEARCHES.popitem(last=False)
    return found


def _far25_search(airplane: Airplane, env: Environment, pilot: ElevatorLaw, procedure: Procedure,
                  settings: SolverSettings, *, failed_engines: int, windmilling_cd0: float,
                  vmca: float | None, vr_max_over_vsr: float, early_rotation: bool, xtol: float,
                  hint: float | None, hint_step: float, on_grid: bool | None) -> RotationSpeedSchedule:
    """The search of :func:`far25_minimum_rotation_speed` (the parameters and the method are described there)."""
    vsr = env.cas(stall_speed_1g(airplane, env, airplane.aero.CL_max))
    n = airplane.engines.count
    mu_aeo = minimum_unstick_speed(airplane, env, n)
    mu_oei = minimum_unstick_speed(airplane, env, n - failed_engines)
    vmu_aeo, vmu_oei = env.cas(mu_aeo.V_MU), env.cas(mu_oei.V_MU)
    fast = replace(settings, output_interval=1e9)
    count = 0
    cache: dict[float, list[RotationCondition] | None] = {}
    #: trial VRs whose 25.107(e)(3) take-off is not flown yet (a speed condition failed already): the
    #: engine-out procedure and distance it is compared with
    pending: dict[float, tuple[Procedure, float]] = {}

    def conditions(vr: float, complete: bool = True, fly_early: bool = True) -> list[RotationCondition] | None:
        """The conditions at ``vr``; with ``complete=False`` the 25.107(e)(3) take-off is left out when a
        speed condition fails already (the smallest margin is then negative whatever it gives); with
        ``fly_early=False`` it is not flown (the speed conditions alone, unless it was flown before)."""
        nonlocal count
        key = round(vr, 9)
        if key not in cache:
            proc = replace(procedure, rotation_speed=vr, engine_failure_speed=None)
            aeo = simulate_takeoff(airplane, env, pilot, proc, fast)
            proc_oei = replace(proc, engine_failure_speed=vr - EARLY_ROTATION_DECREMENT, failed_engines=failed_engines,
                               windmilling_cd0=windmilling_cd0)
            oei = simulate_takeoff(airplane, env, pilot, proc_oei, fast)
            count += 2
            if not (aeo.completed and oei.completed):
                cache[key] = None
            else:
                # read at the events (the values takeoff_distances gives, without building its table)
                conditions = rotation_speed_conditions(
                    vr, vlof_aeo=_cas_at(aeo, env, "liftoff"), vlof_oei=_cas_at(oei, env, "liftoff"),
                    v2=_cas_at(oei, env, "screen_height"), vsr=vsr, vmu_aeo=vmu_aeo,
                    vmu_oei=vmu_oei, geometry_limited_aeo=mu_aeo.geometry_limited,
                    geometry_limited_oei=mu_oei.geometry_limited, vmca=vmca)
                cache[key] = conditions
                if early_rotation:
                    pending[key] = (proc_oei, oei.distance_to("screen_height"))
        c = cache[key]
        if fly_early and key in pending and (complete or min(x.margin for x in c or ()) >= 0.0):
            proc_oei, tod_oei = pending.pop(key)
            early = simulate_takeoff(airplane, env, pilot,
                                     replace(proc_oei, rotation_speed=vr - EARLY_ROTATION_DECREMENT), fast)
            count += 1
            tod_early = early.distance_to("screen_height") if early.completed else math.inf
            assert c is not None
            c.append(early_rotation_condition(tod_oei, tod_early))
        return c

    def margin(vr: float, complete: bool = True) -> float:
        c = conditions(vr, complete)
        if c is None:
            return -1e3
        return min(x.margin if x.unit == "m/s" else max(x.margin / 100.0, -1e3) for x in c)

    def speed_margin(vr: float) -> float:
        """The smallest margin of the speed conditions of 25.107(e)(1) [m/s] (no 25.107(e)(3) take-off)."""
        c = conditions(vr, False, fly_early=False)
        if c is None:
            return -1e3
        return min(x.margin for x in c if x.unit == "m/s")

    lo = vsr if vmca is None else max(vsr, VR_OVER_VMCA * vmca)
    hi = vr_max_over_vsr * vsr
    rng = (lo, hi)

    def result(vr: float, why: str, msg: str) -> RotationSpeedSchedule:
        c = conditions(vr) if math.isfinite(vr) else None
        return RotationSpeedSchedule(vr, why, tuple(c or ()), rng, count, msg)

    if hi <= lo:
        return result(math.nan, NOT_FOUND, f"the search floor {lo:.2f} m/s is above {vr_max_over_vsr:g} VSR")
    # the top of the range where the take-offs are flown to the end: an airplane whose lift at the
    # ground attitude carries its weight below vr_max_over_vsr VSR lifts off level, or settles back,
    # before a late VR; such a VR is outside the range where the margins rise with VR
    while conditions(hi, False) is None and hi - HI_STEP * vsr > lo:
        hi -= HI_STEP * vsr
    rng = (lo, hi)
    if hint is not None and not math.isfinite(hint):
        hint = None
    if on_grid if on_grid is not None else hint is not None:
        return _grid_search(margin, conditions, result, lo, hi, vsr, vmca, xtol, hint, hint_step, speed_margin)
    if margin(lo) >= 0.0:
        return result(lo, _floor_reason(conditions(lo), lo, vsr, vmca),
                      "every condition is met already at the lowest VR searched")
    if margin(hi) < 0.0:
        return result(math.nan, NOT_FOUND,
                      f"no VR up to {vr_max_over_vsr:g} VSR ({hi:.2f} m/s) meets every condition of 25.107(e)(1)")
    from scipy.optimize import brentq  # on use: scipy is not imported by a warm run
    vr = brentq(margin, lo, hi, xtol=xtol)
    while margin(vr) < 0.0:  # the root to xtol may lie just below: round up
        vr += xtol
    vr = _below_band(vr, lo, xtol, speed_margin, lambda v: margin(v, False))
    c = conditions(vr)
    assert c is not None
    return result(vr, _active(c).name, f"lowest VR meeting every condition (Brent, {xtol:g} m/s)")


def _below_band(vr: float, lo: float, xtol: float, speed_margin: Callable[[float], float],
                margin: Callable[[float], float], step: float = 0.05) -> float:
    """``vr``, or the lowest VR of the grid ``vr - j xtol`` (not below ``lo``) meeting every condition when the
    VR just below ``vr`` meets the speed conditions of 25.107(e)(1) and fails 25.107(e)(3) only because its
    early-rotation take-off is not completed: such take-offs fail in a band of VR (the margins are not
    monotone there, and a search may end above the band), and below it the VRs may meet every condition.

    The lowest grid VR meeting the speed conditions (their margins rise with VR) is bracketed downward in
    steps of ``step`` [m/s], doubled, and bisected; it is the answer when it meets every condition
    (``margin`` ≥ 0), else ``vr`` stays (a VR between them meeting every condition is not looked for)."""
    jmax = math.floor((vr - lo) / xtol + 1e-9)
    below = vr - xtol
    if jmax < 1 or speed_margin(below) < 0.0 or margin(below) > -1e3:
        return vr  # just below: a speed condition fails, or 25.107(e)(3) with its take-off flown to the end
    j_s, width, j_no = 1, max(1, round(step / xtol)), jmax + 1  # speeds met at j_s, not at j_no (or below lo)
    while j_s < jmax:
        j_try = min(jmax, j_s + width)
        if speed_margin(vr - j_try * xtol) < 0.0:
            j_no = j_try
            break
        j_s, width = j_try, 2 * width
    while j_no - j_s > 1:
        j = (j_s + j_no) // 2
        j_s, j_no = (j, j_no) if speed_margin(vr - j * xtol) >= 0.0 else (j_s, j)
    lowest = vr - j_s * xtol
    return lowest if margin(lowest) >= 0.0 else vr


def _cas_at(traj: Trajectory, env: Environment, event: str) -> float:
    """Calibrated airspeed [m/s] at an event of a take-off (``nan`` if it did not happen)."""
    v = traj.value_at(event, "V_air")
    return env.cas(v) if not math.isnan(v) else math.nan


def _active(c: list[RotationCondition]) -> RotationCondition:
    """The condition with the smallest margin (speeds [m/s], the distance margin / 100 m·s⁻¹ per m)."""
    return min(c, key=lambda x: x.margin if x.unit == "m/s" else x.margin / 100.0)


def _floor_reason(c: list[RotationCondition] | None, lo: float, vsr: float, vmca: float | None) -> str:
    """What sets a VR at the search floor: 1.05 VMCA (25.107(e)(1)(ii)) when it is above VSR, else VSR."""
    assert c is not None
    active = _active(c)
    return active.name if vmca is not None and lo > vsr and active.paragraph == "25.107(e)(1)(ii)" else FLOOR_VSR


def _grid_search(margin: Callable[[float, bool], float], conditions: Callable[[float], list[RotationCondition] | None],
                 result: Callable[[float, str, str], RotationSpeedSchedule], lo: float, hi: float, vsr: float,
                 vmca: float | None, xtol: float, hint: float | None, step: float,
                 speed_margin: Callable[[float], float]) -> RotationSpeedSchedule:
    """The search of :func:`far25_minimum_rotation_speed` on the grid ``lo + k xtol`` (k = 0, 1, ...), in two stages
    whose answer does not depend on where the search starts.

    1. The lowest grid VR meeting the speed conditions of 25.107(e)(1) (their margins rise with VR: one sign
       change), bracketed outward from ``hint`` (first step ``step``, then along the secant of the margins seen, or
       doubled; from the whole range without a hint) and closed by regula falsi on the grid
       (:func:`tocert.performance.roots.grid_boundary`).
    2. From there, the first VR where 25.107(e)(3) holds too, bracketed upward (first step :data:`E3_STEP`, then
       along the secant, or doubled) and closed the same way. The early-rotation take-off of 25.107(e)(3) fails to
       complete in bands of VR (its margin changes sign more than once), so a search from a hint would find the end
       of whichever band it met: the VR of a cell would depend on the cell computed before it. Starting from the
       speed boundary, the one place the conditions define, it is the same for any hint, order or worker count.
    """
    kmax = math.floor((hi - lo) / xtol + 1e-9)

    def grid(k: int) -> float:
        return lo + k * xtol

    speeds: dict[int, float] = {}

    def speed(k: int) -> float:
        if k not in speeds:
            speeds[k] = speed_margin(grid(k))  # the pair of take-offs only (no 25.107(e)(3) take-off)
        return speeds[k]

    everys: dict[int, float] = {}

    def every(k: int) -> float:
        if k not in everys:
            everys[k] = margin(grid(k), True)
        return everys[k]

    # 1. the speed boundary: k_bad (margin < 0, or -1 below the floor) < k_good (margin >= 0)
    k = 0 if hint is None else min(max(round((hint - lo) / xtol), 0), kmax)
    width = kmax if hint is None else max(1, round(step / xtol))
    if speed(k) >= 0.0:
        k_good, k_bad = k, -1
        while k_good > 0:
            k_try = max(0, _next_try(speeds, k_good, -width))
            if speed(k_try) < 0.0:
                k_bad = k_try
                break
            k_good, width = k_try, 2 * width
    else:
        k_bad, k_good = k, kmax + 1
        while k_bad < kmax:
            k_try = min(kmax, _next_try(speeds, k_bad, width))
            if speed(k_try) >= 0.0:
                k_good = k_try
                break
            # doubled, except past a take-off that is not completed (a band of them may end just above)
            k_bad, width = k_try, width if speed(k_try) <= NOT_COMPLETED else 2 * width
        if k_good > kmax:
            return result(math.nan, NOT_FOUND,
                          f"no VR up to {hi:.2f} m/s meets the speed conditions of 25.107(e)(1)")
    k_speed = grid_boundary(speed, k_bad, k_good, NOT_COMPLETED)
    # 2. the first VR from the speed boundary up where every condition holds (25.107(e)(3) too)
    k_found = k_speed
    if every(k_speed) < 0.0:
        k_bad, width = k_speed, max(1, round(E3_STEP / xtol))
        while True:
            if k_bad >= kmax:
                return result(math.nan, NOT_FOUND, f"no VR up to {hi:.2f} m/s meets 25.107(e)(3) with the speed "
                                                   "conditions of 25.107(e)(1)")
            k_try = min(kmax, _next_try(everys, k_bad, width))  # along the secant of the margins from k_speed up
            if every(k_try) >= 0.0:
                break
            k_bad, width = k_try, 2 * width
        k_found = grid_boundary(every, k_bad, k_try, NOT_COMPLETED)
    vr = grid(k_found)
    if k_found == 0:
        return result(lo, _floor_reason(conditions(lo), lo, vsr, vmca),
                      "every condition is met already at the lowest VR searched")
    c = conditions(vr)
    assert c is not None
    how = "bracketed from a neighbouring VR" if hint is not None else "regula falsi on the grid"
    return result(vr, _active(c).name, f"lowest VR meeting every condition (grid of {xtol:g} m/s, {how})")


def _next_try(seen: dict[int, float], k: int, width: int) -> int:
    """The next grid index of the outward bracket search from ``k`` (``width`` > 0 upward, < 0 downward): one step
    past the root of the secant through ``k`` and the nearest index seen on its far side, when the margins rise with
    VR there and it lies beyond ``k``; else ``k + width``."""
    other = [j for j in seen if (j > k if width < 0 else j < k)]
    if other:
        j = min(other, key=lambda i: abs(i - k))
        root = secant_root(seen, j, k, NOT_COMPLETED)
        slope_up = (seen[k] - seen[j]) * (k - j) > 0.0
        if root is not None and slope_up:
            if width < 0 and root < k:
                return min(k - 1, math.floor(root) - 1)
            if width > 0 and root > k:
                return max(k + 1, math.ceil(root) + 1)
    return k + width
