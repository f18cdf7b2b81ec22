"""Analysis step ``flight_manual``: the take-off chapter of the airplane flight manual over an envelope (issue 24).

The case's grid (:mod:`tocert.case.flight_manual_options`) is computed as an AFM lays it out
([AC25-7D] §2, expansion of take-off data): the **field-length chart** is mass × pressure altitude ×
temperature at zero wind and zero slope, for each runway condition; the **wind** and **slope
corrections** vary one axis about the case's own altitude and temperature, at every mass; the
**WAT chart** is the climb-limited mass of [14CFR25] 25.121(a), (b), (c) over pressure altitude ×
temperature (:mod:`tocert.performance.climb`, the one climb model); the **RTOW chart** of the declared
runway is temperature × reported wind × condition at the case's elevation.

Every cell is a run of the steps every other analysis runs (``takeoff_aeo`` … ``runway_limits``): VR of
25.107(e) by the case's ``rotation_speed_schedule`` (the lean events-only search, warm-started from the
neighbouring cell on the grid of its tolerance), V1 balanced (:class:`~tocert.performance.balanced.FieldLengthSolver`),
the V1 range of the declared runway, V2, TODR, TOR, ASD, BFL, with the 25.105(d)(1) wind factors applied by the
case build (50 % of a headwind, 150 % of a tailwind). The minimum control speeds of the case are scaled to
each cell's altitude and temperature with the thrust (:func:`~tocert.performance.envelope.vmc_scaled`). A cell
whose take-off cannot be completed is a marked row (its outcome), never a crash.

The limits of the case's own take-off are determinations (``summary.json``: ``takeoff_permitted``,
``limitations``): a mass above a limit is *not permitted*, it is not a failure of the data.
"""

from __future__ import annotations

import itertools
import math
import os
from collections import OrderedDict
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

from ..atmosphere import air_state
from ..case.build import build_problem, derive_problem
from ..case.flight_manual_options import FlightManualSettings
from ..case.keypaths import replace_values
from ..case.loader import Case, CaseError, case_from_dict, splice_case
from ..case.problem import Problem
from ..certification.climb import FINAL_SEGMENT_GRADIENT, FIRST_SEGMENT_GRADIENT, by_engines
from ..certification.evidence import Evidence, table_id
from ..certification.field import wind_factors
from ..certification.finding import finding_status
from ..certification.path import SECOND_SEGMENT_GRADIENT
from ..performance.climb import climb_gradient, v2_minimum
from ..performance.envelope import (
    LIMIT_CODES,
    LIMITS,
    climb_limited_mass,
    limit_margins,
    plausibility_flags,
    regulated_mass,
    speed_ratio_at,
    vmc_scaled,
    vspeed_checks,
)
from ..performance.weight_limit import LimitMass, WeightSearch
from ..pipeline import Context, Step, StepResult, resolve_problem, si

#: output interval meaning "events only" (:data:`tocert.studies.points.EVENTS_ONLY`, the solver's convention)
EVENTS_ONLY = 1e9
#: the steps each cell runs (the RTOW study's, with the AEO take-off and speeds they need)
CELL_STEPS = ("takeoff_aeo", "speeds", "balanced_field", "takeoff_engine_out", "accelerate_stop", "runway_limits")
#: quantity of a cell → the step result it is read from (first step that has it)
CELL_VALUES = ("V_S1g", "V_SR", "V_MU", "V_MU_OEI", "V_R", "V_LOF", "V_LOF_OEI", "V_1", "V_2", "TODR", "TOR", "ASD",
               "BFL", "V_MCG", "V_MCA", "V_MBE", "V_1_min", "V_1_max", "V_LOF_ground")
#: the other quantities a cell keeps: the distances, the two take-off distances of the TODR and the mean rotation
#: rate (for the plausibility bands, :func:`~tocert.performance.envelope.plausibility_flags`), the headwind of the
#: calculation after the 25.105(d)(1) factors
CELL_EXTRA = ("TODR", "TOR", "ASD", "BFL", "TOD_AEO", "TOD_OEI", "rotation_rate_mean", "headwind_used")
#: the 25.121 climbs of the WAT chart and their minimum gradients by engine count
CLIMBS: dict[str, dict[int, float]] = {"25.121(a)": FIRST_SEGMENT_GRADIENT, "25.121(b)": SECOND_SEGMENT_GRADIENT,
                                       "25.121(c)": FINAL_SEGMENT_GRADIENT}


#: the speed of each WAT climb, by the cell quantity the field-length chart publishes it as ([14CFR25] 25.121(a) at
#: VLOF, (b) at V2; (c) at the VFTO that V2 bounds from below, :func:`tocert.performance.climb.final_takeoff_speed`)
CLIMB_SPEEDS: dict[str, str] = {"25.121(a)": "V_LOF_OEI", "25.121(b)": "V_2", "25.121(c)": "V_2"}
#: a speed schedule of one altitude and temperature: cell quantity → ((mass [kg], speed / V2MIN), …) by mass
Schedule = dict[str, tuple[tuple[float, float], ...]]
#: tokens of the step's runs (a worker keeps the cells of the last few)
_TOKENS = itertools.count()


@dataclass(frozen=True)
class Cell:
    """One computed cell of the envelope (SI: kg, m, K, m/s, rad; speeds CAS)."""

    set: str = si("", "chart (zero wind and slope), wind or slope correction, rtow")
    mass: float = si("kg", "take-off mass")
    pressure_altitude: float = si("m", "pressure altitude")
    temperature: float = si("K", "outside air temperature")
    delta_isa: float = si("K", "temperature deviation from ISA")
    headwind: float = si("m/s", "reported headwind component (negative: tailwind), before the 25.105(d) factors")
    slope: float = si("1", "runway slope, positive uphill")
    condition: str = si("", "runway condition")
    values: dict[str, float] = si("m/s, m", "V-speeds (CAS) and distances of the cell", default_factory=dict)
    outcome: str = si("", "'completed' or what ended a take-off (the cell is marked)", default="completed")
    checks: tuple[str, ...] = si("", "the 25.107 checks the row does not meet", default=())
    flags: tuple[str, ...] = si("", "the plausibility bands the cell lies outside (a flag, not a FAR check)",
                                default=())


@dataclass(frozen=True)
class WATRow:
    """Climb-limited masses of one pressure altitude and temperature (25.121(a), (b), (c))."""

    pressure_altitude: float = si("m", "pressure altitude")
    temperature: float = si("K", "outside air temperature")
    delta_isa: float = si("K", "temperature deviation from ISA")
    limits: dict[str, LimitMass] = si("kg", "climb-limited mass of each paragraph", default_factory=dict)
    governing: str = si("", "the paragraph of the smallest mass", default="")

    @property
    def mass(self) -> LimitMass:
        known = [m for m in self.limits.values() if math.isfinite(m.value)]
        return min(known, key=lambda m: m.value) if known else LimitMass(math.nan)


@dataclass(frozen=True)
class RTOWCell:
    """The regulated take-off mass of one temperature, reported wind and condition on the declared runway."""

    temperature: float = si("K", "outside air temperature")
    delta_isa: float = si("K", "temperature deviation from ISA")
    headwind: float = si("m/s", "reported headwind component (negative: tailwind)")
    condition: str = si("", "runway condition")
    mass: LimitMass = si("kg", "regulated take-off mass (a bound when no limit is reached in the bracket)")
    limited_by: str = si("", "the binding limit (limitation code, LIMIT_CODES)")
    speeds: dict[str, float] = si("m/s", "V1, VR, V2 at the regulated mass, CAS", default_factory=dict)
    limits: dict[str, LimitMass] = si("kg", "each limit's mass (field and speed limits linearised about "
                                                "the regulated mass; climb from the WAT chart)", default_factory=dict)
    checks: tuple[str, ...] = si("", "the 25.107 checks not met at the regulated mass", default=())


@dataclass(frozen=True)
class Limitation:
    """One limit of the case's own take-off: its mass and whether it governs."""

    name: str = si("", "limit")
    paragraph: str = si("", "FAR 25 paragraph (operating rule 121.189 for the runway's distances)")
    mass: LimitMass = si("kg", "the limit's mass or a bound of it")
    governs: bool = si("", "the limit with the smallest mass")

    def to_json(self) -> dict[str, Any]:
        """``{name, paragraph, mass: {value, unit, bound}, governs}`` (summary.json)."""
        m = self.mass
        return {"name": self.name, "paragraph": self.paragraph,
                "mass": {"value": m.value if math.isfinite(m.value) else None, "unit": "kg", "bound": m.bound},
                "governs": self.governs}


@dataclass(frozen=True)
class FlightManualRecord:
    """Record of ``flight_manual``: the cells, the WAT and RTOW charts and the case's own limitations."""

    settings: FlightManualSettings = si("", "the grid (SI)")
    cells: tuple[Cell, ...] = si("", "field-length chart and its wind and slope corrections")
    wat: tuple[WATRow, ...] = si("", "climb-limited masses")
    rtow: tuple[RTOWCell, ...] = si("", "regulated take-off masses of the declared runway")
    runway: str = si("", "the declared runway (designation and distances)")
    reference: tuple[float, float] = si("m, K", "pressure altitude and ISA deviation of the wind and slope sets")
    mass: float = si("kg", "the case's take-off mass")
    limitations: tuple[Limitation, ...] = si("", "the limits of the case's own take-off")
    takeoff_permitted: bool | None = si("", "the case's mass meets every limit (None: no declared runway)")
    verdict: str = si("", "the determination in words")
    n_cells: int = si("", "cells computed (take-off runs, each with its VR search and V1/BFL solve)")


def _temperature_raw(kind: str, t: float) -> str:
    if kind == "isa":
        return "ISA" if t == 0 else f"ISA{t:+.10g} K"
    return f"{t!r} kelvin"


class _Cells:
    """Runs the cells of one case: a problem derived per cell, VR warm-started, the shared steps."""

    def __init__(self, case: Case, base: Problem) -> None:
        self.case, self.base = case, base
        self.raw: dict[str, Any] | None = None
        #: the VR last determined at each mass [kg → m/s CAS]: the warm start of the next cell of that mass
        self.vr_by_mass: dict[float, float] = {}
        #: (mass [kg], VR [m/s CAS]) of the case's own take-off, the warm start when no mass is computed yet
        self.seed: tuple[float, float] | None = None
        self.n = 0
        mc = case.model.aircraft.minimum_control_speeds
        self.has_vmc = mc is not None and base.vmcg is not None and base.vmca is not None

    def changes(self, mass: float, h: float, temp: tuple[str, float], wind: float, slope: float,
                condition: str) -> dict[str, Any]:
        ch: dict[str, Any] = {"aircraft.mass": f"{mass!r} kilogram", "runway.elevation": f"{h!r} meter",
                              "runway.temperature": _temperature_raw(*temp),
                              "runway.headwind": f"{wind!r} meter / second", "runway.slope": slope,
                              "runway.condition": condition}
        if self.has_vmc:
            kind, t = temp
            air = air_state(h, delta_isa=t) if kind == "isa" else air_state(h, temperature=t)
            thrust = self.base.airplane.engines.thrust_per_engine
            ref = self.base.env.air
            assert self.base.vmcg is not None and self.base.vmca is not None
            for key, vmc in (("ground", self.base.vmcg), ("air", self.base.vmca)):
                ch[f"aircraft.minimum_control_speeds.{key}"] = f"{vmc_scaled(vmc, thrust, air, ref)!r} meter / second"
        return ch

    def problem(self, changes: dict[str, Any]) -> tuple[Case, Problem]:
        case = splice_case(self.case, changes)
        if case is None:
            if self.raw is None:
                from ..case.keypaths import model_to_raw

                self.raw = model_to_raw(self.case.model)
            case = case_from_dict(replace_values(self.raw, changes), name=str(self.case.path), path=self.case.path,
                                  root=self.case.root, allow_outside_files=self.case.allow_outside_files)
        derived = derive_problem(self.base, case, list(changes))
        problem = derived if derived is not None else build_problem(case)
        # no BFL chart points and events-only take-offs (the lean study point's problem: every quantity of the
        # cell steps is read at the events of their take-offs, the samples would not change them)
        return case, replace(problem, v1_solver=replace(problem.v1_solver, chart_points=0),
                             settings=replace(problem.settings, output_interval=EVENTS_ONLY))

    def run(self, changes: dict[str, Any]) -> tuple[dict[str, float], str, bool]:
        """The quantities of one cell, its outcome and whether VMU is geometry-limited."""
        self.n += 1
        try:
            case, problem = self.problem(changes)
            problem = self._vr(problem)
            from . import context

            ctx = context(case, problem)
            for s in CELL_STEPS:
                ctx.result(s)
            used = problem.env.headwind
        except CaseError as exc:  # an input this cell makes impossible (e.g. VR above the tyre rating)
            return {}, f"not computed: {exc.message}", False
        except Exception as exc:  # noqa: BLE001 - a cell that fails is a marked row, the chart goes on
            return {}, f"error: {type(exc).__name__}: {exc}", False
        values: dict[str, float] = {"headwind_used": float(used)}
        outcome = "completed"
        for name, res in ctx.results.items():
            for q, v in res.quantities.items():
                values.setdefault(q, float(v.value))
            for tname, traj in res.trajectories.items():
                if not traj.completed and outcome == "completed":
                    outcome = f"{name}/{tname}: {traj.outcome}"
        if not math.isfinite(values.get("V_1", math.nan)) and outcome == "completed":
            outcome = "take-off not possible (no V1)"
        rec = ctx.results["speeds"].record
        geo = bool(getattr(getattr(rec, "vmu_aeo", None), "geometry_limited", False))
        return values, outcome, geo

    def _hint(self, mass: float) -> float | None:
        """A VR near the one of ``mass`` from the masses computed so far: the line through the VRs of the two
        nearest, or with one the VR of the nearest scaled as sqrt(mass) (VR at a constant lift coefficient)."""
        if not self.vr_by_mass:
            if self.seed is None:
                return None
            m0, vr0 = self.seed
            return vr0 * math.sqrt(mass / m0)
        near = sorted(self.vr_by_mass, key=lambda m: abs(m - mass))[:2]
        if len(near) == 2 and near[0] != near[1]:
            (m1, v1), (m2, v2) = ((m, self.vr_by_mass[m]) for m in near)
            return v1 + (v2 - v1) * (mass - m1) / (m2 - m1)
        return self.vr_by_mass[near[0]] * math.sqrt(mass / near[0])

    def _vr(self, problem: Problem) -> Problem:
        if problem.rotation_speed_schedule is None:
            return resolve_problem(problem)
        from ..performance.vr_schedule import far25_minimum_rotation_speed

        ef = problem.engine_failure
        det = far25_minimum_rotation_speed(problem.airplane, problem.env, problem.pilot, problem.procedure,
                                           problem.settings, failed_engines=ef.failed_engines,
                                           windmilling_cd0=ef.windmilling_cd0, vmca=problem.vmca,
                                           hint=self._hint(problem.airplane.mass), hint_step=0.1, on_grid=True)
        if math.isfinite(det.V_R):
            self.vr_by_mass[problem.airplane.mass] = det.V_R
        problem = replace(problem, procedure=replace(problem.procedure, rotation_speed=det.V_R),
                          rotation_speed_schedule=None, rotation_speed_determination=det)
        return resolve_problem(problem)


def _speeds(values: dict[str, float]) -> dict[str, float]:
    out = {k: values.get(k, math.nan) for k in CELL_VALUES}
    out["V_LOF_AEO"] = out.pop("V_LOF")
    return out


def _failed(values: dict[str, float], geometry: bool) -> tuple[str, ...]:
    return tuple(f"{c.name} ({c.paragraph})" for c in vspeed_checks(_speeds(values), geometry_limited=geometry)
                 if not c.met)


class FlightManual(Step):
    """The flight-manual take-off chapter: field lengths, V-speeds, WAT and RTOW charts over the case's grid."""

    name = "flight_manual"
    title = "Flight manual: take-off performance over the envelope"

    def run(self, ctx: Context) -> StepResult:
        case = ctx.case
        token = f"{os.getpid()}-{next(_TOKENS)}"  # this run's cells in every worker (built once per worker)
        cells = _worker_cells(token, case)
        base = cells.base  # the VR schedule unresolved: each cell determines its own VR
        s: FlightManualSettings | None = base.options.get("flight_manual")
        if s is None:
            raise CaseError(str(case.path), "analyses", "flight_manual needs its options (masses, …)")
        env0 = base.env
        ref_h = env0.air.pressure_altitude
        ref_t: tuple[str, float] = ("isa", env0.air.delta_isa)
        n_runs = 0
        # ------------------------------------------------ the cells: independent, on the session's workers
        specs: list[tuple[str, float, float, tuple[str, float], float, float, str]] = []
        for cond in s.conditions:
            for h in s.pressure_altitudes:
                for temp in s.temperatures:
                    for m in s.masses:
                        specs.append(("chart", m, h, temp, 0.0, 0.0, cond))
        for cond in s.conditions:
            for w in s.headwinds:
                if w != 0.0:
                    for m in s.masses:
                        specs.append(("wind", m, ref_h, ref_t, w, 0.0, cond))
            for sl in s.slopes:
                if sl != 0.0:
                    for m in s.masses:
                        specs.append(("slope", m, ref_h, ref_t, 0.0, sl, cond))
        # the V2 of the field-length chart at the altitude and temperatures of the RTOW chart and of the case's
        # own take-off, for their climb limits: cells outside the published chart where it lacks them
        cond_ref = case.model.runway.condition if case.model.runway.condition in s.conditions else s.conditions[0]
        charted = {_air_key(h, temp) for _, _, h, temp, _, _, c in specs if c == cond_ref}
        for temp in (*s.temperatures, ref_t):
            if _air_key(ref_h, temp) not in charted:
                charted.add(_air_key(ref_h, temp))
                specs.extend(("schedule", m, ref_h, temp, 0.0, 0.0, cond_ref) for m in s.masses)
        own = ctx.problem  # its VR resolved as the case's own take-off has it: the first warm start of every task
        vr0 = own.procedure.rotation_speed
        seed = (own.airplane.mass, vr0) if base.rotation_speed_schedule is not None and math.isfinite(vr0) else None
        ctx.progress("flight manual: field-length chart, wind and slope corrections")
        # one task per chain of masses at one air, wind, slope and condition (each VR search warm-started from the
        # chain's previous mass only: the same on any number of workers)
        chains: dict[tuple, list[tuple]] = {}
        for sp in specs:
            chains.setdefault((sp[0], *sp[2:]), []).append(sp)
        done_cells = _map(ctx, "flight manual: take-off cells",
                          [_Task(token, case, "cells", tuple(sp[1:] for sp in chain), seed)
                           for chain in chains.values()])
        results: list[tuple[dict[str, float], str, bool]] = []
        for part, n in done_cells:
            results.extend(part)
            n_runs += n
        out: list[Cell] = []
        schedule_cells: list[Cell] = []
        n_eng = base.airplane.engines.count
        ordered = [sp for chain in chains.values() for sp in chain]
        for (set_, m, h, temp, w, sl, cond), (values, outcome, geo) in zip(ordered, results, strict=True):
            air = _air(h, temp)
            c = Cell(set_, m, h, air.temperature, air.delta_isa, w, sl, cond, _speeds(values) | {
                k: values.get(k, math.nan) for k in CELL_EXTRA}, outcome,
                _failed(values, geo) if outcome == "completed" else (),
                plausibility_flags(values, n_eng, tod_band=cond == "dry") if outcome == "completed" else ())
            (schedule_cells if set_ == "schedule" else out).append(c)
        schedules = _v2_schedules([c for c in (*out, *schedule_cells) if c.set in ("chart", "schedule")
                                   and c.condition == cond_ref], cells)
        ctx.progress("flight manual: WAT chart")
        low, high, tol = 0.85 * s.masses[0], 1.5 * s.structural_limit, s.tolerance
        wat: list[WATRow] = []
        for h in s.pressure_altitudes:
            for temp in s.temperatures:
                wat.append(_wat_row(cells, h, temp, n_eng, low, high, tol, schedules.get(_air_key(h, temp))))
        rtow: list[RTOWCell] = []
        limitations: tuple[Limitation, ...] = ()
        permitted: bool | None = None
        verdict = "no declared runway: the RTOW chart and the case's limitations need runway.declared"
        declared = base.runway
        runway = ""
        if declared is not None:
            runway = (f"{declared.designation or 'declared runway'}: TORA {declared.tora:.0f} m, "
                      f"TODA {declared.toda:.0f} m, ASDA {declared.asda:.0f} m")
            ctx.progress("flight manual: RTOW chart and the limits of the case's take-off")
            # one task per condition and temperature (its winds searched in turn, each from the last answer),
            # and one for the case's own limitations: independent searches, on the session's workers
            rows = [(cond, temp) for cond in s.conditions for temp in s.temperatures]
            zero = [c for c in (*out, *schedule_cells) if c.set in ("chart", "schedule")]
            tasks = [_Task(token, case, "rtow", (s, ref_h, n_eng, low, tol, cond, temp,
                                                  schedules.get(_air_key(ref_h, temp)),
                                                  _field_estimate([c for c in zero if c.condition == cond
                                                                   and _cell_key(c) == _air_key(ref_h, temp)],
                                                                  declared)), seed)
                     for cond, temp in rows]
            tasks.append(_Task(token, case, "limits", (s, n_eng, low, tol, schedules.get(_air_key(ref_h, ref_t))),
                               seed))
            done = _map(ctx, "flight manual: RTOW searches", tasks)
            for part, n in done[:-1]:
                rtow.extend(part)
                n_runs += n
            (limitations, permitted, verdict), n = done[-1]
            n_runs += n
            rtow = _not_above_dry(rtow)
        rec = FlightManualRecord(s, tuple(out), tuple(wat), tuple(rtow), runway, (ref_h, ref_t[1]),
                                 base.airplane.mass, limitations, permitted, verdict, n_runs)
        r = StepResult(record=rec)
        marked = [c for c in out if c.outcome != "completed" or c.checks]
        r.add("n_cells_AFM", n_runs, "", "take-off cells computed by the flight-manual envelope (each a VR "
                                          "determination and a V1/BFL solve)")
        if cells.has_vmc and base.vmcg is not None and base.vmca is not None:
            top = s.pressure_altitudes[-1]
            thrust, air = base.airplane.engines.thrust_per_engine, air_state(top)
            for name, vmc in (("V_MCG", base.vmcg), ("V_MCA", base.vmca)):
                r.add(f"{name}_top_altitude", vmc_scaled(vmc, thrust, air, env0.air), "m/s",
                      f"{name.replace('_', '')} at the grid's highest pressure altitude ({top:.0f} m), ISA, CAS: the "
                      "case's value scaled with the thrust (VMC ∝ sqrt(T), [Kimberlin2003])")
        for lim in limitations:
            if lim.governs:
                r.add("MTOW_AFM", lim.mass.value, "kg", "largest take-off mass meeting every limit at the case's "
                                                        "condition (flight-manual envelope)", bound=lim.mass.bound)
        # 25.105(d)(1) at every reported wind of the grid (the case's own take-off is often at zero wind, where the
        # check of the balanced-field step is vacuous): the headwind each wind cell was computed with
        used_by_wind: dict[float, float] = {}
        for c in out:
            if c.set == "wind" and math.isfinite(c.values.get("headwind_used", math.nan)):
                used_by_wind.setdefault(c.headwind, c.values["headwind_used"])
        for w, used in sorted(used_by_wind.items()):
            r.findings += wind_factors(w, used, evidence=Evidence(
                "flight-manual wind corrections: the headwind of the calculation", table_id("afm_field_lengths")))
        if base.rotation_speed_schedule is None:
            r.warnings.append("flight manual: the VR of every cell is the case's fixed rotation speed (no "
                              "rotation_speed_schedule), not a 25.107(e) determination: the rows' 25.107 column checks "
                              "(a)(1), (b), (e)(1)(ii), (e)(1)(iv) and (e)(2); 25.107(e)(3) is not re-checked per cell "
                              "(the case's own finding stands for the data)")
        flagged = [c for c in out if c.flags]
        if flagged:
            r.warnings.append(f"flight manual: {len(flagged)} of {len(out)} cells outside a plausibility band "
                              "(rotation rate, VLOF/VR, V2/VS1g, TOD_OEI/TOD_AEO; flags, not FAR checks), see the "
                              "plausibility column of data/afm_vspeeds.csv")
        if marked:
            r.warnings.append(f"flight manual: {len(marked)} of {len(out)} cells marked (take-off not completed or "
                              "a 25.107 check not met), see data/afm_vspeeds.csv and data/afm_field_lengths.csv")
        if base.takeoff_path is None or not math.isfinite(getattr(base.takeoff_path, "gear_drag", math.nan)):
            r.warnings.append("flight manual: no takeoff_path.gear_drag — the 25.121(b) gradient keeps the gear's "
                              "drag (conservative WAT)")
        if permitted is False:
            r.warnings.append(f"flight manual: {verdict} (an operating limit at the case's condition, not a failure "
                              "of the data)")
        return r


def _air(h: float, temp: tuple[str, float]) -> Any:
    kind, t = temp
    return air_state(h, delta_isa=t) if kind == "isa" else air_state(h, temperature=t)


def _air_key(h: float, temp: tuple[str, float]) -> tuple[float, float]:
    """(pressure altitude [m], temperature [K]) rounded: the same air whether the temperature is given as ISA+dT or
    as an OAT."""
    return round(h, 3), round(_air(h, temp).temperature, 3)


def _cell_key(c: Cell) -> tuple[float, float]:
    return round(c.pressure_altitude, 3), round(c.temperature, 3)


def _v2_schedules(chart: Sequence[Cell], cells: _Cells) -> dict[tuple[float, float], Schedule]:
    """The engine-out VLOF and the V2 the field-length chart publishes, as ratios to V2MIN by mass, for each
    altitude and temperature of ``chart`` (its completed take-offs; the WAT climbs are evaluated at them)."""
    by_air: dict[tuple[float, float], list[Cell]] = {}
    for c in chart:
        by_air.setdefault(_cell_key(c), []).append(c)
    out: dict[tuple[float, float], Schedule] = {}
    for key, group in by_air.items():
        c0 = group[0]
        problem = _climb_problem(cells, c0.pressure_altitude, ("kelvin", c0.temperature))
        sched: Schedule = {}
        for q in set(CLIMB_SPEEDS.values()):
            pts = sorted((c.mass, c.values[q] / v2_minimum(problem, c.mass)) for c in group
                         if c.outcome == "completed" and math.isfinite(c.values.get(q, math.nan)))
            if pts:
                sched[q] = tuple(pts)
        out[key] = sched
    return out


@dataclass(frozen=True)
class _Task:
    """One independent piece of the envelope for a worker: a chain of cells (``args``: the arguments of
    :meth:`_Cells.changes` of each), the RTOW
    row of one condition and temperature (``args`` of :func:`_rtow_row` after the cells) or the case's own
    limitations (:func:`_case_limitations`). ``token`` names the step's run: a worker builds its cells once."""

    token: str
    case: Case
    kind: str
    args: tuple
    #: (mass [kg], VR [m/s CAS]) of the case's own take-off: the warm start of the task's first VR search, scaled
    #: as sqrt(mass) (``None``: that search brackets from the whole range)
    seed: tuple[float, float] | None = None


#: the cells of the last runs in this process (a pool worker keeps them for all the tasks of a run)
_WORKER_CELLS: OrderedDict[str, _Cells] = OrderedDict()
_WORKER_CELLS_KEPT = 2


def _worker_cells(token: str, case: Case) -> _Cells:
    cells = _WORKER_CELLS.get(token)
    if cells is None:
        cells = _WORKER_CELLS[token] = _Cells(case, build_problem(case))
        while len(_WORKER_CELLS) > _WORKER_CELLS_KEPT:
            _WORKER_CELLS.popitem(last=False)
    _WORKER_CELLS.move_to_end(token)
    return cells


def _evaluate(task: _Task) -> tuple[Any, int]:
    """Compute one task (in any worker: plain data in, plain data out); its result and the take-offs it ran.

    The VR search of 25.107(e) is warm-started from the VR of the nearest mass run before, and where its conditions
    change sign more than once its answer depends on that start; each task therefore starts from the VRs of its own
    take-offs only, so that the envelope is the same on any number of workers, bit for bit.
    """
    cells = _worker_cells(task.token, task.case)
    cells.vr_by_mass.clear()  # the warm starts of this task's own take-offs only, and of the case's own VR
    cells.seed = task.seed
    n0 = cells.n
    if task.kind == "cells":
        out: Any = [cells.run(cells.changes(*args)) for args in task.args]
    elif task.kind == "rtow":
        out = _rtow_row(cells, *task.args)
    elif task.kind == "limits":
        out = _case_limitations(cells, *task.args)
    else:
        raise ValueError(f"unknown flight-manual task {task.kind!r}")
    return out, cells.n - n0


def _map(ctx: Context, label: str, tasks: list[_Task]) -> list[tuple[Any, int]]:
    """The tasks on the run's workers (:attr:`~tocert.pipeline.Context.map_tasks`), in order."""
    return ctx.map_tasks(_evaluate, tasks, label)


def _climb_problem(cells: _Cells, h: float, temp: tuple[str, float]) -> Problem:
    ch = cells.changes(cells.base.airplane.mass, h, temp, 0.0, 0.0, cells.case.model.runway.condition)
    ch.pop("aircraft.mass")
    return cells.problem(ch)[1]


def _wat_row(cells: _Cells, h: float, temp: tuple[str, float], n_eng: int, low: float, high: float,
             tol: float, schedule: Schedule | None = None) -> WATRow:
    """The climb-limited masses of one altitude and temperature: 25.121(a) at the engine-out VLOF, (b) and (c) at
    the V2 the field-length chart publishes at that mass (``schedule``, :func:`_v2_schedules`; V2MIN where the
    chart has no completed take-off there)."""
    problem = _climb_problem(cells, h, temp)
    limits: dict[str, LimitMass] = {}
    for para, table in CLIMBS.items():
        minimum = by_engines(table, n_eng)
        ratios = (schedule or {}).get(CLIMB_SPEEDS[para], ())

        def grad(m: float, para: str = para, ratios: tuple[tuple[float, float], ...] = ratios) -> float:
            k = speed_ratio_at(m, ratios)
            speed = k * v2_minimum(problem, m) if math.isfinite(k) else None
            return climb_gradient(problem, para, m, speed=speed)  # type: ignore[arg-type]

        lm = climb_limited_mass(grad, minimum, low, high, tol)
        if math.isfinite(lm.value):
            limits[para] = lm
    air = _air(h, temp)
    known = {k: v for k, v in limits.items() if math.isfinite(v.value)}
    gov = min(known, key=lambda k: known[k].value) if known else ""
    return WATRow(h, air.temperature, air.delta_isa, limits, gov)


def _first_zero(pts: list[tuple[float, float]]) -> float | None:
    """The mass where a margin first falls from met to not met, linear between the two masses (sorted
    ``(mass, margin)`` pairs) that bracket it; ``None`` where no pair brackets it."""
    for (m1, v1), (m2, v2) in itertools.pairwise(pts):
        if v1 >= 0 > v2:
            return float(m1 + v1 * (m2 - m1) / (v1 - v2))
    return None


def _linearised(memo: dict[float, dict[str, float]], name: str) -> LimitMass:
    """A limit's mass from the margins the search evaluated: the zero of the margin between the two masses that
    bracket it (linear), else a bound beyond the masses evaluated."""
    pts = sorted((m, mg[name]) for m, mg in memo.items() if name in mg and not math.isnan(mg[name]))
    if not pts:
        return LimitMass(math.nan)
    zero = _first_zero(pts)
    if zero is not None:
        return LimitMass(zero)
    if all(v >= 0 for _, v in pts):
        return LimitMass(pts[-1][0], "above")
    return LimitMass(pts[0][0], "below")


def _search(cells: _Cells, changes_at: Callable[[float], dict[str, Any]], climb: LimitMass, structural: float,
            declared: Any, tyre: float | None, low: float, tol: float, guess: float | None,
            each: bool = False, lines: float | None = None
            ) -> tuple[WeightSearch, dict[float, dict[str, float]], dict[float, tuple]]:
    memo: dict[float, dict[str, float]] = {}
    runs: dict[float, tuple] = {}
    clearway = declared.toda > declared.tora
    runway = (declared.tora, declared.toda, declared.asda)
    w_climb = climb.value if climb.bound is None else (math.inf if climb.bound == "above" else 0.0)

    def margins(m: float) -> dict[str, float]:
        if m not in memo:
            values, outcome, geo = cells.run(changes_at(m))
            runs[m] = (values, outcome, geo)
            mg = limit_margins(values, runway, clearway, w_climb if math.isfinite(w_climb) else math.nan, m, tyre)
            if math.isinf(w_climb):
                mg["climb"] = 1.0
            memo[m] = mg
        return memo[m]

    res = regulated_mass(margins, low, structural, tol, guess)
    if each:  # every limit's own mass, each searched from the regulated mass (the evaluations are shared)
        start = structural if res.mass.bound == "above" else res.mass.value
        limits: dict[str, LimitMass] = {}
        for name in margins(structural):
            if math.isnan(margins(structural)[name]):
                continue  # no input for this limit

            def one(m: float, name: str = name) -> dict[str, float]:
                return {name: margins(m)[name]}

            limits[name] = regulated_mass(one, low, structural, tol, start).mass
        return WeightSearch(res.mass, res.governing, limits), memo, runs
    if lines is not None:
        margins(lines)  # a mass above the structural limit: where the other limits lie, for the chart's lines
    return res, memo, runs


def _field_estimate(chart: list[Cell], runway: Any) -> float | None:
    """First estimate of the field-limited mass from the field-length chart's cells of one altitude, temperature
    and condition (zero wind and slope): the zero of the smallest TODA/ASDA margin, linear between the two masses
    that bracket it; ``None`` where the chart does not bracket it."""
    pts = []
    for c in sorted(chart, key=lambda c: c.mass):
        todr, asd = c.values.get("TODR", math.nan), c.values.get("ASD", math.nan)
        if c.outcome == "completed" and math.isfinite(todr) and math.isfinite(asd):
            pts.append((c.mass, min((runway.toda - todr) / runway.toda, (runway.asda - asd) / runway.asda)))
    return _first_zero(pts)


def _rtow_row(cells: _Cells, s: FlightManualSettings, h: float, n_eng: int, low: float, tol: float, cond: str,
              temp: tuple[str, float], schedule: Schedule | None, guess: float | None) -> list[RTOWCell]:
    """The RTOW of one condition and temperature at every reported wind, each searched from the last answer (the
    first from ``guess``, the field-length chart's estimate)."""
    base = cells.base
    out: list[RTOWCell] = []
    tyre = base.brakes.tyre_speed_rating
    climb = _wat_row(cells, h, temp, n_eng, low, 1.5 * s.structural_limit, tol, schedule).mass
    for w in s.headwinds:
        def at(m: float, w: float = w) -> dict[str, Any]:
            return cells.changes(m, h, temp, w, 0.0, cond)

        res, memo, runs = _search(cells, at, climb, s.structural_limit, base.runway, tyre, low, tol, guess,
                                  lines=1.12 * s.structural_limit if w == 0.0 else None)
        out.append(_rtow_cell(res, memo, runs, temp, h, w, cond, climb, low, s.structural_limit,
                              s.structural_declared))
        if res.mass.bound is None:
            guess = res.mass.value
    return out


def _not_above_dry(rows: list[RTOWCell]) -> list[RTOWCell]:
    """The RTOW rows of wet and contaminated runways not above the dry row of the same temperature and wind.

    The take-off mass on a wet or contaminated runway must not exceed the mass permitted on a dry runway in the
    same conditions ([EASA-AirOps] CAT.POL.A.400; the distances themselves are not less than the dry ones,
    [14CFR25] 25.109(b)(1), 25.113(b)(1)). Where the dry row is lower (the dry take-off at its balanced V1 limited
    by brake energy or tyre speed, which a wet take-off's lower V1 is not), the row takes the dry mass with the
    limitation code ``DRY``; its V-speeds at that mass are not searched (blank: read them from the condition's
    field-length chart) and its own limit's mass stays among its limits.
    """
    dry = {(r.temperature, r.headwind): r for r in rows if r.condition == "dry"}
    out = []
    for r in rows:
        d = dry.get((r.temperature, r.headwind))
        if (r.condition != "dry" and d is not None and d.mass.bound is None and math.isfinite(d.mass.value)
                and (r.mass.bound is not None or d.mass.value < r.mass.value)):
            own = {**r.limits, f"{r.condition} runway": r.mass}
            r = replace(r, mass=d.mass, limited_by=LIMIT_CODES["dry runway"],
                        speeds={k: math.nan for k in r.speeds}, limits={**own, "dry runway": d.mass})
        out.append(r)
    return out


def _rtow_cell(res: WeightSearch, memo: dict[float, dict[str, float]], runs: dict[float, tuple],
               temp: tuple[str, float], h: float, w: float, cond: str, climb: LimitMass, low: float,
               structural: float, declared: bool = True) -> RTOWCell:
    air = _air(h, temp)
    m = res.mass
    limited = ("structural" if declared else "") if m.bound == "above" else res.governing
    at = structural if m.bound == "above" else m.value
    near = min(runs, key=lambda x: abs(x - at)) if runs else None
    values, _, geo = runs[near] if near is not None else ({}, "", False)
    speeds = {k: values.get(k, math.nan) for k in ("V_1", "V_R", "V_2")}
    limits = {name: _linearised(memo, name) for name in LIMITS if name != "climb"}
    limits = {k: v for k, v in limits.items() if math.isfinite(v.value)}
    limits["climb"] = climb
    if declared:
        limits["structural"] = LimitMass(structural)
    mass = (LimitMass(structural) if declared else LimitMass(structural, "above")) if m.bound == "above" else m
    return RTOWCell(air.temperature, air.delta_isa, w, cond, mass, LIMIT_CODES.get(limited, limited), speeds, limits,
                    _failed(values, geo) if values else ())


def _case_limitations(cells: _Cells, s: FlightManualSettings, n_eng: int, low: float, tol: float,
                      schedule: Schedule | None) -> tuple[tuple[Limitation, ...], bool, str]:
    base, case = cells.base, cells.case
    rw = case.model.runway
    env = base.env
    temp: tuple[str, float] = ("isa", env.air.delta_isa)
    h = env.air.pressure_altitude
    reported = base.reported_headwind
    slope = math.tan(env.slope)
    wat = _wat_row(cells, h, temp, n_eng, low, 1.5 * s.structural_limit, tol, schedule)

    def at(m: float) -> dict[str, Any]:
        return cells.changes(m, h, temp, reported, slope, rw.condition)

    res, _, _ = _search(cells, at, wat.mass, s.structural_limit, base.runway, base.brakes.tyre_speed_rating, low,
                        tol, None, each=True)
    entries: list[tuple[str, str, LimitMass]] = []
    for name, lm in res.limits.items():
        if name == "climb":
            continue
        entries.append((name, LIMITS[name], lm))
    for para, lm in wat.limits.items():
        entries.append((f"climb {para}", para, lm))
    if s.structural_declared:
        entries.append(("structural", "maximum take-off mass (type design)", LimitMass(s.structural_limit)))
    finite = [(n, p, m) for n, p, m in entries if math.isfinite(m.value)]
    govern = min(finite, key=lambda e: (e[2].bound == "above", e[2].value))[0] if finite else ""
    lims = tuple(Limitation(n, p, m, n == govern) for n, p, m in entries)
    mass = base.airplane.mass
    over = [lim for lim in lims if lim.mass.bound != "above" and math.isfinite(lim.mass.value)
            and mass > lim.mass.value + 0.5 * tol]
    if not over:
        return lims, True, f"take-off permitted at {mass / 1000:.1f} t: every limit met"
    worst = min(over, key=lambda lim: lim.mass.value)
    kind = "climb-limited" if worst.name.startswith("climb") else f"{worst.name}-limited"
    return lims, False, (f"take-off not permitted: {kind} mass {worst.mass.words()} ({worst.paragraph})")


#: the findings of the case's own take-off that each limitation of :class:`FlightManualRecord` determines: a mass above
#: the limit fails them, which is that operating limit (not permitted), not a failure of the data
LIMIT_FINDINGS: dict[str, tuple[str, ...]] = {
    "field TODA": ("field.TODA",), "field TORA": ("field.TORA",), "field ASDA": ("field.ASDA",),
    "tyre speed": ("tyre_speed",), "brake energy": ("brake_energy",),
    "climb 25.121(a)": ("25.121(a)",), "climb 25.121(b)": ("25.121(b)",), "climb 25.121(c)": ("25.121(c)",),
}


def operating_limit_findings(results: Mapping[str, StepResult]) -> None:
    """The failed findings of the case's own take-off that a flight-manual limit explains become determinations.

    With a ``flight_manual`` analysis whose determination is "take-off not permitted", every requirement
    of :data:`LIMIT_FINDINGS` that fails at the case's mass while its limit's mass (a value, not a bound) lies below
    that mass is the limit itself: the take-off is not permitted at that mass and condition, and the data comply
    up to the limit's mass (issue 24: the MS1's 25.121(b) at 125 t is its WAT limit of 123.0 t). Its kind becomes
    ``determination`` (:data:`tocert.certification.finding.NOT_PERMITTED_WORD`), with the limit's mass in
    ``reason``; the verdict on the data no longer counts it. A requirement no mass meets (25.107(e)(3), the
    minimum control speeds) has no limitation here and stays a failure. Changes ``results`` in place.
    """
    rec = next((r.record for r in results.values() if isinstance(r.record, FlightManualRecord)), None)
    if rec is None or rec.takeoff_permitted is not False:
        return
    explains: dict[str, Limitation] = {}
    for lim in rec.limitations:
        if lim.mass.bound is None and math.isfinite(lim.mass.value) and rec.mass > lim.mass.value:
            for fid in LIMIT_FINDINGS.get(lim.name, ()):
                explains[fid] = lim
    if not explains:
        return
    for r in results.values():
        if isinstance(r.record, FlightManualRecord):
            continue
        out = []
        for f in r.findings:
            by = explains.get(f.id)
            if by is not None and f.kind == "requirement" and finding_status(f) == "fail":
                f = replace(f, kind="determination", reason=(
                    f"take-off not permitted at {rec.mass / 1000:.1f} t: {by.name} limits the mass to "
                    f"{by.mass.words()} ({by.paragraph}, flight-manual envelope); the data comply up to it"))
            out.append(f)
        r.findings = out


__all__ = ["CELL_STEPS", "LIMIT_FINDINGS", "Cell", "FlightManual", "FlightManualRecord", "Limitation", "RTOWCell",
           "WATRow", "operating_limit_findings"]
