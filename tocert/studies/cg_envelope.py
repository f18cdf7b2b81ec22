"""Take-off CG envelope (analysis ``cg_envelope``): the forward and aft CG limits over take-off mass.

* **Forward limit**, rotation capability: the most forward CG for which a VR of [14CFR25] 25.107(e)
  exists, the closed-loop pilot reaches the normal rotation rate without the elevator at its stop
  (:func:`tocert.studies.pitch_authority.check_rotation`) and VMU is not raised above the
  reference CG's (25.107(d)); found by bisection on the CG shift (the rotation only gets easier
  as the CG moves aft: the weight's arm about the main gear shrinks).
* **Aft limit**, the smallest of: the static nose-gear load for steering (an input with its
  source, R_n / W = d / (l_n + d) at rest), the nose gear not unloaded before VR with the elevator
  neutral (:func:`tocert.performance.pitch_budget.nose_gear_load` over the ground roll up to VR:
  the airplane must not rotate by itself), and the tip-back angle atan(d / h) not below the
  tail-strike attitude (the airplane must not sit on its tail, [Bianchi-MSc] fig 2.4).

The CG moves along the body axis with the gear arms and the moment reference
(:func:`tocert.airplane.cg.shift_cg`, the ``aircraft.cg_shift`` input); shifts are positive aft of
the case's CG.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..airplane.cg import shift_cg
from ..case.loader import Case
from ..case.options import StrictOptions, option_error, validate_options
from ..case.problem import Problem
from ..performance.pitch_budget import nose_gear_load
from ..pipeline import si
from .execution import current_session
from .pitch_authority import _si, check_rotation, far25_case
from .points import Point, PointFactory, point_inputs

#: VMU may rise this much [m/s] at a forward CG before the rotation is said to raise it
VMU_TOLERANCE = 0.25
#: speeds of the ground-roll check of the nose-gear load, as fractions of VR [-]
ROLL_FRACTIONS = tuple(np.linspace(0.0, 1.0, 11))


class CGEnvelopeOptions(StrictOptions):
    """Options of ``cg_envelope``: masses, the nose-gear load for steering, the search."""

    masses: tuple[str | float, ...]
    min_nose_gear_load: str | float
    forward_search: str | float = "-3 m"
    tolerance: str | float = "0.05 m"


@dataclass(frozen=True)
class CGEnvelope:
    """Record of ``cg_envelope``: one row per mass (SI).

    Attributes
    ----------
    rows : ``mass`` [kg], ``cg_forward``, ``cg_aft`` [m aft of the case's CG], ``limited_by_forward``,
        ``limited_by_aft``, ``main_gear_aft_of_cg_forward``, ``main_gear_aft_of_cg_aft`` [m]
    mac : mean aerodynamic chord [m]
    case_mass : the case's take-off mass [kg]
    min_nose_gear_load : the steering input [-, of the weight]
    airplane : name
    """

    rows: tuple[dict[str, Any], ...] = si("", "one row per mass, SI values (see above)")
    mac: float = si("m", "mean aerodynamic chord")
    case_mass: float = si("kg", "the case's take-off mass")
    min_nose_gear_load: float = si("1", "static nose-gear load for steering, of the weight")
    airplane: str = si("", "airplane name")

    def row_at(self, mass: float) -> dict[str, Any] | None:
        """The row of ``mass`` [kg] (``None`` if the grid has none)."""
        for r in self.rows:
            if abs(r["mass"] - mass) < 1e-6 * mass:
                return r
        return None

    def finding(self) -> str:
        """The envelope at the case's mass in one sentence, its numbers computed."""
        r = self.row_at(self.case_mass)
        if r is None:
            return ""
        if not math.isfinite(r["cg_forward"]):
            return (f"at {self.case_mass / 1000:.0f} t the {self.airplane} has no take-off CG range: "
                    f"{r['limited_by_forward']}")
        width = (r["cg_aft"] - r["cg_forward"]) / self.mac
        return (f"at {self.case_mass / 1000:.0f} t the {self.airplane}'s take-off CG range is "
                f"{r['cg_forward']:+.2f} m to {r['cg_aft']:+.2f} m from the case's CG ({width:.0%} of the MAC): "
                f"forward limit {r['limited_by_forward']}, aft limit {r['limited_by_aft']}")


def aft_limit(airplane, env, vr_tas: float, min_nose: float, tol: float) -> tuple[float, str]:
    """The aft CG limit [m aft of the airplane's CG] and what sets it (see the module notes)."""
    g = airplane.gear
    limits = {
        f"nose-gear load for steering ≥ {min_nose:.0%} of W at rest": g.dc - min_nose * (g.nose_arm + g.dc),
        "tip-back angle ≥ tail-strike attitude": g.dc - g.hc * math.tan(g.tail_strike_pitch),
    }

    def unloads(dx: float) -> bool:
        a = shift_cg(airplane, dx)
        return min(nose_gear_load(a, env, f * vr_tas) for f in ROLL_FRACTIONS) <= 0.0

    hi = min(*limits.values(), g.dc - 1e-3)
    if unloads(hi):
        lo = -3.0 if not unloads(-3.0) else math.nan
        if math.isfinite(lo):
            while hi - lo > tol:
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if not unloads(mid) else (lo, mid)
        limits["nose gear unloaded before VR, elevator neutral"] = lo
    name = min(limits, key=lambda k: limits[k])
    return limits[name], name


@dataclass(frozen=True)
class _Mass:
    """One mass of the envelope: its lean point at the case's CG and the searches' inputs (SI)."""

    point: Point
    mass: float
    forward_search: float
    tolerance: float
    min_nose_gear_load: float


def mass_row(task: _Mass) -> tuple[dict[str, Any], str, float]:
    """The row of one mass, the airplane's name and its MAC [m]. Runs in any worker (plain data in and out)."""
    row, ref = _limits_at(task.point, task.mass, task.forward_search, task.tolerance, task.min_nose_gear_load)
    return row, ref.airplane.name, ref.airplane.chord


def _limits_at(point: Point, m: float, fwd: float, tol: float, min_nose: float) -> tuple[dict[str, Any], Problem]:
    """The row of mass ``m`` [kg] (``point``: the lean point at that mass) and the problem at the case's CG."""

    def problem_at(dx: float) -> Problem:
        p = point_inputs(point, {**point.changes, "aircraft.cg_shift": f"{dx!r} m"}).problem
        assert p is not None
        return p

    ref = problem_at(0.0)
    ref_check, _ = check_rotation(ref)
    vr_tas = ref.env.tas(ref_check.V_R) if math.isfinite(ref_check.V_R) else ref.env.tas(ref_check.V_MU)
    aft, aft_by = aft_limit(ref.airplane, ref.env, vr_tas, min_nose, tol)
    vmu_limit = ref_check.V_MU + VMU_TOLERANCE

    def ok(dx: float) -> tuple[bool, str]:
        c, _ = check_rotation(problem_at(dx))
        if not c.ok:
            return False, c.message
        vmu = c.V_MU
        if vmu > vmu_limit or math.isnan(vmu):
            return False, "VMU raised"
        return True, ""

    good, why_good = ok(aft)
    if not good:
        fwd_limit, fwd_by = math.nan, f"no CG up to the aft limit rotates ({why_good})"
    else:
        at_fwd, why = ok(fwd)
        if at_fwd:
            fwd_limit, fwd_by = fwd, "end of the search"
        else:
            lo, hi = fwd, aft  # lo fails, hi rotates
            while hi - lo > tol:
                mid = 0.5 * (lo + hi)
                passed, w = ok(mid)
                if passed:
                    hi = mid
                else:
                    lo, why = mid, w
            fwd_limit, fwd_by = hi, f"rotation capability ({why} ahead of it)"
    dc = ref.airplane.gear.dc
    row = {"mass": m, "cg_forward": fwd_limit, "cg_aft": aft, "limited_by_forward": fwd_by,
           "limited_by_aft": aft_by, "main_gear_aft_of_cg_forward": dc - fwd_limit,
           "main_gear_aft_of_cg_aft": dc - aft, "V_R": ref_check.V_R}
    return row, ref


def run_cg_envelope(case: Case, options: dict[str, Any], index: int) -> CGEnvelope:
    """The forward and aft CG limits at each mass of ``options`` (:class:`CGEnvelopeOptions`)."""
    opts = validate_options(CGEnvelopeOptions, options, case, index)
    masses = [_si(case, index, "masses", v, "[mass]", "120 t", i) for i, v in enumerate(opts.masses)]
    min_nose = _si(case, index, "min_nose_gear_load", opts.min_nose_gear_load, "dimensionless", "5 %")
    fwd = _si(case, index, "forward_search", opts.forward_search, "[length]", "-3 m")
    tol = _si(case, index, "tolerance", opts.tolerance, "[length]", "0.05 m")
    if not (0.0 < min_nose < 1.0 and fwd < 0.0 and tol > 0.0):
        raise option_error(case, index, ("min_nose_gear_load",),
                           "expected 0 < min_nose_gear_load < 1, forward_search < 0 m and tolerance > 0 m")
    base = far25_case(case)
    factory = PointFactory(base, kind="cg_envelope", steps=["takeoff_aeo"], outputs=["V_R"])
    case_mass = float(base.model.aircraft.mass.to_base_units().m)
    tasks = [_Mass(factory.make({"aircraft.mass": f"{m!r} kg", "aircraft.cg_shift": "0.0 m"})[0], m, fwd, tol,
                   min_nose) for m in masses]
    # the masses are independent: on the run's workers (two bisections of about ten rotations each)
    done = current_session().map(mass_row, tasks, "CG envelope", cached=False)
    rows = [row for row, _, _ in done]
    name, mac = (done[-1][1], done[-1][2]) if done else ("", math.nan)
    return CGEnvelope(tuple(rows), mac, case_mass, min_nose, name)
