"""Required pitch-control power (analysis ``pitch_authority``): the smallest elevator travel that rotates.

For the case's mass and CG, the smallest nose-up elevator travel δe_max (at the case's CM_δe) for
which

* a VR of [14CFR25] 25.107(e) exists (``rotation_speed_schedule: far25_minimum``, the lean VR
  path :func:`tocert.studies.points.determine_rotation_speed`), and
* the closed-loop pilot (``pilot.elevator.law: rotation_technique``) flying that VR reaches the
  normal rotation rate (its ``pitch_rate``, 3 °/s [AC25-7D]) between VR and lift-off without the
  elevator at its stop,

found by bisection on δe_max, over a grid of thrust-line heights and CG positions. The points are
lean: the base case is validated and built once, each point splices its changes in
(:class:`tocert.studies.points.PointFactory`). A case that flies a fixed VR is searched with the VR
rule of 25.107(e) instead: the question is whether such a VR exists.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ..case.build import build_problem
from ..case.loader import Case, CaseError, case_from_dict
from ..case.options import StrictOptions, option_error, validate_options
from ..case.problem import Problem
from ..case.study_inputs import quantity_si
from ..dynamics.pilot import RotationTechnique
from ..performance.pitch_budget import budget_sentence
from ..pipeline import si
from .execution import current_session
from .points import Point, PointFactory, base_raw, determine_rotation_speed, point_inputs

#: fraction of the commanded pitch rate the rotation must reach [-]
RATE_FRACTION = 0.95
#: sample interval [s] of the take-off whose rotation is checked (elevator at its stop, pitch rate)
SAMPLE_INTERVAL = 0.05


@dataclass(frozen=True)
class RotationCheck:
    """The rotation of one airplane with one elevator travel (SI).

    Attributes
    ----------
    V_R : VR of 25.107(e) [m/s CAS] (``nan``: none up to the search's top)
    rate_peak : largest pitch rate from VR to lift-off, all engines [rad/s]
    rate_mean : mean pitch rate from VR to lift-off (θ_LOF / t) [rad/s]
    saturation : fraction of VR to lift-off with the elevator at a stop [-]
    vlof_over_vr : VLOF / VR all engines [-]
    V_MU : minimum unstick speed all engines [m/s CAS]
    pitch_rate : the pilot's commanded rotation rate [rad/s]
    message : what failed, empty when the rotation meets the criteria
    t_nose_off : time from VR until the nose gear leaves the runway, all engines [s]
    rotation_time : time from VR to lift-off, all engines [s]
    """

    V_R: float
    rate_peak: float
    rate_mean: float
    saturation: float
    vlof_over_vr: float
    V_MU: float
    pitch_rate: float
    message: str
    t_nose_off: float = math.nan
    rotation_time: float = math.nan

    @property
    def ok(self) -> bool:
        """A VR of 25.107(e) exists and the pilot rotates at the normal rate without saturating."""
        return not self.message


def far25_case(case: Case) -> Case:
    """``case`` flying VR of 25.107(e) (``rotation_speed_schedule: far25_minimum``), itself if it does.

    Raises
    ------
    CaseError
        When the case's pilot is not the closed-loop one (``pilot.elevator.law: rotation_technique``).
    """
    law = getattr(case.model.pilot.elevator, "law", None)
    if law != "rotation_technique":
        raise CaseError(str(case.path), "pilot.elevator.law", f"{law!r}: the design analyses fly the closed-loop "
                                                               "pilot, expected rotation_technique")
    if case.model.pilot.rotation_speed_schedule == "far25_minimum":
        return case
    raw = base_raw(case)
    pilot = dict(raw["pilot"])
    for key in ("rotation_speed", "rotation_speed_ratio"):
        pilot.pop(key, None)
    pilot["rotation_speed_schedule"] = "far25_minimum"
    raw["pilot"] = pilot
    raw["analyses"] = ["takeoff_aeo"]
    return case_from_dict(raw, name=str(case.path), path=case.path, root=case.root,
                          allow_outside_files=case.allow_outside_files)


def check_rotation(problem: Problem) -> tuple[RotationCheck, Problem]:
    """The rotation of ``problem`` at its VR of 25.107(e), and the problem with that VR.

    The VR is determined on the lean path (events-only take-offs); the all-engines take-off at
    that VR is flown once with samples for the pitch rate and the elevator's time at its stop.
    """
    from ..dynamics.pilot import elevator_usage
    from ..dynamics.simulate import simulate_takeoff
    from ..performance.speeds import minimum_unstick_speed

    pilot = problem.pilot
    if not isinstance(pilot, RotationTechnique):
        raise ValueError("pitch_authority needs the closed-loop pilot (pilot.elevator.law: rotation_technique)")
    env = problem.env
    vmu = env.cas(minimum_unstick_speed(problem.airplane, env, problem.airplane.engines.count).V_MU)
    solved = determine_rotation_speed(problem)
    vr = solved.procedure.rotation_speed
    if not math.isfinite(vr):
        return RotationCheck(math.nan, math.nan, math.nan, math.nan, math.nan, vmu, pilot.pitch_rate,
                             "no VR of 25.107(e)"), solved
    # with samples (a lean problem flies events only): the pitch rate and the elevator between the events
    settings = replace(solved.settings, output_interval=min(solved.settings.output_interval, SAMPLE_INTERVAL))
    traj = simulate_takeoff(solved.airplane, env, pilot, solved.procedure, settings)
    t0, t1 = traj.time_of("VR"), traj.time_of("liftoff")
    if not (traj.completed and math.isfinite(t0) and math.isfinite(t1) and t1 > t0):
        return RotationCheck(vr, math.nan, math.nan, math.nan, math.nan, vmu, pilot.pitch_rate,
                             f"all-engines take-off at VR: {traj.outcome}"), solved
    f = traj.frame
    t = f["t"].to_numpy()
    sel = (t >= t0) & (t <= t1)
    peak = float(np.max(f["omega"].to_numpy()[sel])) if sel.any() else math.nan
    frac, _ = elevator_usage(t, f["delta_e"].to_numpy(), pilot, t0, t1)
    mean = (traj.value_at("liftoff", "theta") - traj.value_at("VR", "theta")) / (t1 - t0)
    ratio = traj.value_at("liftoff", "V_air") / traj.value_at("VR", "V_air")
    off = sel & (f["phase"].to_numpy() != "ground")
    t_off = float(t[off][0]) - t0 if off.any() else math.nan
    why = []
    if frac > 0.0:
        why.append(f"elevator at its stop {frac:.0%} of the rotation")
    if not peak >= RATE_FRACTION * pilot.pitch_rate:
        why.append(f"pitch rate {math.degrees(peak):.2f} deg/s < {math.degrees(pilot.pitch_rate):.1f} deg/s")
    return RotationCheck(vr, peak, mean, frac, ratio, vmu, pilot.pitch_rate, "; ".join(why), t_off, t1 - t0), solved


def technique(problem: Problem) -> RotationTechnique:
    """The closed-loop pilot of ``problem`` (a :class:`ValueError` for another elevator law)."""
    if not isinstance(problem.pilot, RotationTechnique):
        raise ValueError("the design analyses need the closed-loop pilot (pilot.elevator.law: rotation_technique)")
    return problem.pilot


def with_elevator(problem: Problem, max_deflection: float) -> Problem:
    """``problem`` with the pilot's nose-up elevator travel ``max_deflection`` [rad]."""
    return replace(problem, pilot=replace(technique(problem), max_deflection=max_deflection))


@dataclass(frozen=True)
class RequiredElevator:
    """The smallest elevator travel meeting :attr:`RotationCheck.ok` (SI).

    Attributes
    ----------
    delta_e_max : smallest nose-up travel [rad] (``nan``: none up to the search's top)
    check : the rotation at ``delta_e_max`` (at the top of the search when none is found)
    problem : the problem with that travel and its VR
    bracket : (lo, hi) of the bisection [rad]
    n_evaluations : rotations checked
    """

    delta_e_max: float
    check: RotationCheck
    problem: Problem
    bracket: tuple[float, float]
    n_evaluations: int


def required_elevator(problem: Problem, lo: float, hi: float, tol: float) -> RequiredElevator:
    """Bisection on δe_max in [lo, hi] [rad] to ``tol`` [rad] (the answer meets the criteria, rounded up).

    The criteria (:meth:`RotationCheck.ok`) are monotone in δe_max: more travel only removes
    saturation, and the VR search reads the same take-offs otherwise.
    """
    n = 0

    def at(de: float) -> tuple[RotationCheck, Problem]:
        nonlocal n
        n += 1
        return check_rotation(with_elevator(problem, de))

    top, top_problem = at(hi)
    if not top.ok:
        return RequiredElevator(math.nan, top, top_problem, (lo, hi), n)
    bottom, bottom_problem = at(lo)
    if bottom.ok:
        return RequiredElevator(lo, bottom, bottom_problem, (lo, hi), n)
    good, good_check, good_problem, bad = hi, top, top_problem, lo
    while good - bad > tol:
        mid = 0.5 * (good + bad)
        c, p = at(mid)
        if c.ok:
            good, good_check, good_problem = mid, c, p
        else:
            bad = mid
    return RequiredElevator(good, good_check, good_problem, (lo, hi), n)


def takeoff_field_length(case: Case, problem: Problem) -> float:
    """TODR [m] of ``problem`` (FAR 25.113(a): the ``balanced_field`` step, VR already determined)."""
    from .points import run_steps

    run = run_steps(case, ["balanced_field"], problem)
    return run.values.get("TODR", math.nan)


class PitchAuthorityOptions(StrictOptions):
    """Options of ``pitch_authority``: thrust-line heights and CG shifts of the grid, the search."""

    thrust_line_below_cg: tuple[str | float, ...] = ("0 m", "-2 m", "-4 m", "-5 m")
    cg_shift: tuple[str | float, ...] = ("0 m",)
    deflection_min: str | float = "5 deg"
    deflection_max: str | float = "60 deg"
    tolerance: str | float = "0.25 deg"


@dataclass(frozen=True)
class PitchAuthority:
    """Record of ``pitch_authority``: one row per (thrust line, CG shift), SI columns.

    Attributes
    ----------
    rows : the grid's rows (``thrust_line_above_cg`` [m], ``cg_shift`` [m], ``delta_e_max_required``
        [rad], ``rate_peak``, ``rate_mean`` [rad/s], ``V_R`` [m/s], ``vlof_over_vr`` [-], ``TODR`` [m])
    case_thrust_line_above_cg : the case's own thrust line above the CG [m]
    case_delta_e_max : the case's nose-up travel [rad]
    CM_de : the case's CM_δe at θ = 0 and the static CG height [1/rad]
    airplane : the case's airplane name
    """

    rows: tuple[dict[str, Any], ...] = si("", "one row per thrust line and CG shift, SI values (see above)")
    case_thrust_line_above_cg: float = si("m", "the case's thrust line above the CG")
    case_delta_e_max: float = si("rad", "the case's nose-up elevator travel")
    CM_de: float = si("1/rad", "the case's CM_δe at θ = 0 and the static CG height")
    airplane: str = si("", "airplane name")
    budget: str = si("", "the moment budget about the main gear at the case's VR with its own travel, in words")

    def answer(self) -> dict[str, Any] | None:
        """The row of the case's own thrust line and CG (``None`` if the grid has none)."""
        for r in self.rows:
            if abs(r["thrust_line_above_cg"] - self.case_thrust_line_above_cg) < 1e-9 and abs(r["cg_shift"]) < 1e-9:
                return r
        return None

    def finding(self) -> str:
        """The design finding in one sentence, its number computed."""
        r = self.answer()
        if r is None:
            return ""
        h = self.case_thrust_line_above_cg
        where = f"{h:.1f} m above the CG" if h > 0 else (f"{-h:.1f} m below the CG" if h < 0 else "through the CG")
        if not math.isfinite(r["delta_e_max_required"]):
            return (f"with the thrust line {where} the {self.airplane} does not rotate at "
                    f"{math.degrees(r['pitch_rate']):.0f} °/s with any elevator travel searched")
        return (f"with the thrust line {where} the {self.airplane} needs δe_max ≥ "
                f"{math.degrees(r['delta_e_max_required']):.1f}° at its CM_δe = {self.CM_de:.2f}/rad to rotate at "
                f"{math.degrees(r['pitch_rate']):.0f} °/s (it has {math.degrees(self.case_delta_e_max):.0f}°)")


def _si(case: Case, index: int, key: str, value: Any, dim: str, example: str, pos: int | None = None) -> float:
    try:
        return quantity_si(value, dim, example=example)
    except ValueError as exc:
        loc: tuple = (key,) if pos is None else (key, pos)
        raise option_error(case, index, loc, str(exc)) from None


@dataclass(frozen=True)
class _Cell:
    """One cell of the pitch-authority grid: its lean point and the bisection's bracket and tolerance [rad]."""

    point: Point
    thrust_line_above_cg: float
    cg_shift: float
    lo: float
    hi: float
    tol: float


def grid_row(cell: _Cell) -> dict[str, Any]:
    """The row of one cell (:class:`PitchAuthority`): the required travel, its rotation and TODR. Runs in any
    worker (plain data in, plain data out)."""
    inputs = point_inputs(cell.point)
    problem = inputs.problem
    assert problem is not None
    req = required_elevator(problem, cell.lo, cell.hi, cell.tol)
    todr = takeoff_field_length(inputs.case, req.problem) if math.isfinite(req.delta_e_max) else math.nan
    c = req.check
    return {"thrust_line_above_cg": cell.thrust_line_above_cg, "cg_shift": cell.cg_shift,
            "delta_e_max_required": req.delta_e_max, "rate_peak": c.rate_peak, "rate_mean": c.rate_mean,
            "pitch_rate": c.pitch_rate, "V_R": c.V_R, "vlof_over_vr": c.vlof_over_vr, "TODR": todr,
            "n_evaluations": req.n_evaluations}


def run_pitch_authority(case: Case, options: dict[str, Any], index: int) -> PitchAuthority:
    """The required elevator travel over the grid of ``options`` (:class:`PitchAuthorityOptions`)."""
    opts = validate_options(PitchAuthorityOptions, options, case, index)
    lines = [_si(case, index, "thrust_line_below_cg", v, "[length]", "-4 m", i)
             for i, v in enumerate(opts.thrust_line_below_cg)]
    shifts = [_si(case, index, "cg_shift", v, "[length]", "-0.3 m", i) for i, v in enumerate(opts.cg_shift)]
    lo = _si(case, index, "deflection_min", opts.deflection_min, "dimensionless", "5 deg")
    hi = _si(case, index, "deflection_max", opts.deflection_max, "dimensionless", "60 deg")
    tol = _si(case, index, "tolerance", opts.tolerance, "dimensionless", "0.25 deg")
    if not 0.0 < lo < hi or not tol > 0.0:
        raise option_error(case, index, ("deflection_max",),
                           "expected 0 < deflection_min < deflection_max and tolerance > 0")
    base = far25_case(case)
    own_line = base.model.aircraft.engines.thrust_line_below_cg
    z_case = float(own_line.to_base_units().m)
    if all(abs(z - z_case) > 1e-9 for z in lines):
        lines.append(z_case)
    factory = PointFactory(base, kind="pitch_authority", steps=["takeoff_aeo"], outputs=["V_R"])
    cells = [_Cell(factory.make({"aircraft.engines.thrust_line_below_cg": f"{z!r} m",
                                 "aircraft.cg_shift": f"{dx!r} m"})[0], -z, dx, lo, hi, tol)
             for z in lines for dx in shifts]
    # the cells are independent: on the run's workers (a bisection of about ten rotations each)
    rows = current_session().map(grid_row, cells, "pitch authority", cached=False)
    rows.sort(key=lambda r: (r["cg_shift"], r["thrust_line_above_cg"]))
    own = build_problem(base)
    a = own.airplane
    cm_de = a.aero.coefficients(a.gear.hc, 0.0).CM_de  # the case's own, at its CG
    own_check, _ = check_rotation(own)
    vr = own_check.V_R if math.isfinite(own_check.V_R) else own.env.cas(own.procedure.rotation_speed)
    words = (budget_sentence(own.airplane, own.env, own.env.tas(vr), vr, technique(own).max_deflection)
             if math.isfinite(vr) else "")
    return PitchAuthority(tuple(rows), -z_case, technique(own).max_deflection, cm_de, a.name, words)


#: columns of ``data/pitch_authority.csv`` and their units
CSV_COLUMNS: Sequence[tuple[str, str, float]] = (
    ("thrust_line_above_cg", "m", 1.0), ("cg_shift", "m", 1.0), ("delta_e_max_required", "deg", 180 / math.pi),
    ("rate_peak", "deg/s", 180 / math.pi), ("rate_mean", "deg/s", 180 / math.pi), ("V_R", "m/s", 1.0),
    ("vlof_over_vr", "1", 1.0), ("TODR", "m", 1.0))
