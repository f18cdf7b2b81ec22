"""Phase chaining of the take-off with events located to solver precision (SI floats only).

Brake release → ``ground`` → VR (pilot starts the elevator law) → nose gear unloads →
``rotation`` on the main gear → lift-off (R_N = 0) → ``air`` (transition to climb) → screen height.
Each phase end is an event located to solver precision; the integration is also restarted at
the kinks of the elevator law.

Two integrators run the same compiled right-hand side (:mod:`tocert.dynamics.kernel`):

* the kernel (default, ``SolverSettings.method = "DOP853"``): DOP853 with event location inside
  compiled code [Hairer1993]; it returns the events and, only when an output interval asks for
  them, the trajectory samples. Compiled on first use (numba, cached on disk).
* the reference (``method = "solve_ivp"``, or any other :func:`scipy.integrate.solve_ivp` method
  name): the phase chaining below in Python with ``solve_ivp`` events. The kernel reproduces its
  DOP853 step for step; the tests check the agreement.

The thesis' explicit Euler scheme with Δt = 1 ms (§3.1-3.2, eqs 3.4-3.13 [Bianchi-MSc])
is kept as ``integrator="euler"``, a reference for the tests.

An impossible take-off is a result, not an exception: :attr:`Trajectory.outcome` says what
happened (``screen_height`` when the take-off was completed). So is a pathological one: each
simulation has a budget of right-hand-side evaluations and of wall time
(``SolverSettings.max_evaluations``, ``max_wall_time``), in the kernel and in the reference; when
either runs out the outcome is ``timeout`` and :attr:`Trajectory.message` says which budget and
where, instead of the integration spinning on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, cast

import numpy as np

from ..airplane.model import Airplane, Environment
from . import kernel as K
from .equations import AIR, GROUND, ROTATION, EquationsOfMotion, Segment
from .kernel_pack import NoElevator, pack_model, stop_arrays
from .pilot import ElevatorLaw, LawEvent

if TYPE_CHECKING:
    import pandas as pd

#: outcomes of a take-off simulation
COMPLETED = "screen_height"
OUTCOMES = {
    COMPLETED: "reached the screen height",
    "vr_not_reached": "never reaches VR: thrust no longer exceeds drag and rolling friction",
    "no_liftoff": "does not lift off within the simulated time",
    "no_rotation": "the elevator cannot unload the nose gear before the simulated time runs out",
    "tail_strike": "tail strike: the rear fuselage touches the runway",
    "ground_recontact": "settles back onto the runway after lift-off",
    "timeout": "did not reach the screen height within the simulated time or the solver's budget",
}


#: ``SolverSettings.method`` of the compiled kernel (DOP853 with events inside compiled code)
KERNEL = "DOP853"
#: ``SolverSettings.method`` of the reference integrator: ``solve_ivp`` with DOP853, the same
#: compiled right-hand side, the phase chaining in Python (``"solve_ivp:RK45"`` etc. for others)
REFERENCE = "solve_ivp"


@dataclass(frozen=True, slots=True)
class SolverSettings:
    """Integrator settings.

    ``DOP853`` with rtol = atol = 1e-8 by default: an explicit 8th-order Runge-Kutta pair suits the
    smooth, non-stiff equations of each phase (the stiff gear contact is replaced by the exact
    constraint, eq 2.25); the tight tolerances keep the event locations (VR, lift-off, 35 ft)
    well below a metre of distance, which the step-convergence tests check.

    ``method``: ``"DOP853"`` runs the compiled kernel (:mod:`tocert.dynamics.kernel`, Dormand-Prince
    8(5,3) with dense output [Hairer1993]);
    ``"solve_ivp"`` (or ``"solve_ivp:<method>"``) the reference integrator
    :func:`scipy.integrate.solve_ivp` with DOP853 (or ``<method>``) on the same compiled RHS; the
    other solve_ivp names (``"RK45"``, ``"Radau"``, ``"LSODA"``) also run the reference, the kernel
    having DOP853 only.
    """

    method: str = KERNEL
    rtol: float = 1e-8
    atol: float = 1e-8
    max_time: float = 300.0
    output_interval: float = 0.05
    euler_step: float = 1e-3
    #: largest step [s]: an event whose function crosses zero and back inside one step (a brief
    #: tail strike) would be missed; 0.25 s resolves the pitch motion (periods of seconds)
    max_step: float = 0.25
    #: largest step [s] in the ``ground`` phase, ``None``: ``max_step``. The ground-phase events
    #: (speeds, nose-gear unload, standstill, times) are monotone, so the V1/BFL solvers use a long
    #: step there (opt-in: the default keeps the take-off integration unchanged)
    ground_max_step: float | None = None
    #: budget of right-hand-side evaluations of one simulation (a take-off takes about 3 000; the
    #: simulated time of 300 s at the largest step at least 15 000): past it the outcome is
    #: ``timeout``, not an integration creeping on with ever smaller steps
    max_evaluations: int = 2_000_000
    #: wall-time budget of one simulation [s] (``0``: none), the backstop of the evaluation budget
    #: for slow right-hand sides (the reference integrator); then too the outcome is ``timeout``
    max_wall_time: float = 60.0

    def step_limit(self, phase: str) -> float:
        """Largest integration step [s] of a phase."""
        if phase == GROUND and self.ground_max_step is not None:
            return self.ground_max_step
        return self.max_step

    @property
    def uses_kernel(self) -> bool:
        """Whether :attr:`method` selects the compiled kernel."""
        return self.method == KERNEL

    @property
    def ivp_method(self) -> str:
        """The :func:`scipy.integrate.solve_ivp` method of the reference path."""
        if self.method.startswith(REFERENCE):
            return self.method.partition(":")[2] or "DOP853"
        return self.method

    def kernel_array(self) -> np.ndarray:
        """The kernel's settings array (rtol, atol, max time, output interval, max steps, budgets)."""
        dt = self.output_interval if self.output_interval < self.max_time else 0.0
        return np.array([self.rtol, self.atol, self.max_time, dt, self.max_step, self.step_limit(GROUND),
                         float(self.max_evaluations), self.max_wall_time])

    def budget_message(self, wall: bool, n_rhs: int, t: float) -> str:
        """Why a simulation stopped with outcome ``timeout`` on a budget (the evaluations or the wall time)."""
        if wall:
            spent = f"the wall-time budget of {self.max_wall_time:g} s (solver.max_wall_time)"
        else:
            spent = f"the budget of {self.max_evaluations} right-hand-side evaluations (solver.max_evaluations)"
        return f"the solver stopped past t = {t:.3g} s: {spent} ran out after {n_rhs} evaluations"

    def describe(self) -> str:
        """One line for reports: integrator, tolerances, steps, output interval."""
        how = ("DOP853 (compiled kernel, events located in the kernel)" if self.uses_kernel
               else f"solve_ivp {self.ivp_method} (reference)")
        return (f"{how}, rtol {self.rtol:g}, atol {self.atol:g}, max step {self.max_step:g} s, "
                f"output every {self.output_interval:g} s")


@dataclass(frozen=True, slots=True)
class Procedure:
    """Take-off technique (SI, speeds as calibrated airspeeds).

    Parameters
    ----------
    rotation_speed : VR, CAS [m/s]
    screen_height : height of the main gear above the runway that ends the take-off [m]
    engine_failure_speed : VEF, CAS [m/s]; ``None`` for all engines operating
    failed_engines : number of engines failing at VEF
    windmilling_cd0 : drag coefficient of a windmilling engine, on S [-]
    """

    rotation_speed: float
    screen_height: float = 35 * 0.3048
    engine_failure_speed: float | None = None
    failed_engines: int = 1
    windmilling_cd0: float = 0.0


@dataclass(frozen=True)
class EventRecord:
    """One event of a take-off: its name, time and state, and the phase it ended."""

    name: str
    t: float
    state: tuple[float, ...]
    phase: str


class Trajectory:
    """Result of one take-off simulation.

    Attributes
    ----------
    frame : time history, one row per output sample and per event, SI units
        (columns of :meth:`EquationsOfMotion.outputs` plus ``phase`` and ``event``); built on
        first access from the kernel's rows
    events : event name → record (``brake_release``, ``engine_failure``, ``VR``,
        ``rotation_start``, ``liftoff``, ``screen_height`` …)
    outcome : ``screen_height`` when completed, else a key of :data:`OUTCOMES`
    n_rhs : number of right-hand-side evaluations (cost)
    note : what :attr:`message` says instead of the outcome's text (a budget that ran out), or ``""``

    Parameters
    ----------
    frame, events, outcome, n_rhs, note : as the attributes (``frame`` may be ``None`` with ``rows``)
    rows : the kernel's rows (:data:`tocert.dynamics.kernel.COLUMNS` plus phase and event codes)
        in the order they were recorded; :meth:`value_at` reads them without building the frame
    """

    __slots__ = ("_frame", "_rows", "events", "n_rhs", "note", "outcome")

    def __init__(self, frame: pd.DataFrame | None, events: dict[str, EventRecord], outcome: str, n_rhs: int = 0,
                 *, rows: np.ndarray | None = None, note: str = "") -> None:
        if frame is None and rows is None:
            raise ValueError("Trajectory needs a frame or the kernel's rows")
        self._frame, self._rows = frame, rows
        self.events, self.outcome, self.n_rhs, self.note = events, outcome, n_rhs, note

    @property
    def frame(self) -> pd.DataFrame:
        if self._frame is None:
            assert self._rows is not None
            self._frame = _rows_frame(self._rows)
        return self._frame

    @property
    def completed(self) -> bool:
        return self.outcome == COMPLETED

    @property
    def message(self) -> str:
        return self.note or OUTCOMES[self.outcome]

    def value_at(self, event: str, column: str) -> float:
        """A column of the trajectory at an event (``nan`` if the event did not happen)."""
        if self._rows is not None and column in _COLUMN_INDEX:
            code = _NAME_CODE.get(event)
            if code is None:
                return math.nan
            hits = np.flatnonzero(self._rows[:, K.R_EVENT] == code)
            return float(self._rows[hits[0], _COLUMN_INDEX[column]]) if hits.size else math.nan
        rows = self.frame[self.frame["event"] == event]
        return float(rows[column].iloc[0]) if len(rows) else math.nan

    def distance_to(self, event: str) -> float:
        """Main-gear distance from brake release to ``event`` [m] (``nan`` if it did not happen)."""
        return self.value_at(event, "x_gear") - self.value_at("brake_release", "x_gear")

    def time_of(self, event: str) -> float:
        ev = self.events.get(event)
        return ev.t if ev else math.nan

    def __repr__(self) -> str:
        return f"Trajectory(outcome={self.outcome!r}, events={list(self.events)}, n_rhs={self.n_rhs})"


_COLUMN_INDEX = {c: i for i, c in enumerate(K.COLUMNS)}
_NAME_CODE = {n: float(i) for i, n in enumerate(K.NAMES)}
_STATE_COLUMNS = [_COLUMN_INDEX[c] for c in ("x_cg", "z_cg", "V", "Vz", "theta", "omega")]


def _rows_frame(rows: np.ndarray) -> pd.DataFrame:
    """The kernel's rows as the trajectory table: sorted by time, events before samples at a tie."""
    import pandas as pd

    order = np.lexsort((rows[:, K.R_EVENT] < 0, rows[:, 0]))
    r = rows[order]
    data: dict[str, Any] = {c: r[:, i] for i, c in enumerate(K.COLUMNS)}
    data["phase"] = np.array(K.PHASE_NAMES, dtype=object)[r[:, K.R_PHASE].astype(np.int64)]
    names = np.array(("", *K.NAMES), dtype=object)
    data["event"] = names[r[:, K.R_EVENT].astype(np.int64) + 1]
    return pd.DataFrame(data)


def _event_records(rows: np.ndarray) -> dict[str, EventRecord]:
    """Event name → record from the kernel's rows (the last record of a repeated name, first position)."""
    events: dict[str, EventRecord] = {}
    x, z, u, w, th, om = _STATE_COLUMNS
    for r in rows[rows[:, K.R_EVENT] >= 0].tolist():
        name = K.NAMES[int(r[K.R_EVENT])]
        events[name] = EventRecord(name, r[0], (r[x], r[z], r[u], r[w], r[th], r[om]), K.PHASE_NAMES[int(r[K.R_PHASE])])
    return events


def _event(fun, *, direction: float, name: str):
    fun.terminal = True
    fun.direction = direction
    fun.name = name
    return fun


class _Run:
    """One take-off integration: the current segment, the events, the samples."""

    def __init__(self, eom: EquationsOfMotion, env: Environment, proc: Procedure,
                 settings: SolverSettings, integrator: str,
                 start: tuple[float, np.ndarray] | None = None) -> None:
        self.eom, self.env, self.proc, self.settings, self.integrator = eom, env, proc, settings, integrator
        #: restart state (t, y) at the engine failure (from a stored all-engines ground roll)
        self.start = start
        self.samples: list[dict] = []
        self.events: dict[str, EventRecord] = {}
        self.n_rhs = 0
        self.budget = _Budget(settings)
        self.vr_tas = env.tas(proc.rotation_speed)
        self.vef_tas = None if proc.engine_failure_speed is None else env.tas(proc.engine_failure_speed)
        self.gear = eom.airplane.gear

    # -------------------------------------------------------------- events
    def events_for(self, seg: Segment) -> list:
        eom, vw, gear = self.eom, self.env.headwind, self.gear
        out = []
        if seg.phase == GROUND:
            out.append(_event(lambda t, y: eom.rhs(t, y, seg)[2] if y[2] > 0 else 1.0,
                              direction=-1, name="acceleration_zero"))
            if self.vef_tas is not None and "engine_failure" not in self.events:
                out.append(_event(lambda t, y: y[2] + vw - self.vef_tas, direction=1, name="engine_failure"))
            if math.isinf(seg.t_vr):
                out.append(_event(lambda t, y: y[2] + vw - self.vr_tas, direction=1, name="VR"))
            else:
                def nose(t, y):
                    _Fx, Fz, M, *_ = eom.forces(t, y, seg)
                    return eom.nose_gear_reaction(Fz, M, seg.friction)
                out.append(_event(nose, direction=-1, name="rotation_start"))
                out.append(_event(lambda t, y: -eom.forces(t, y, seg)[1], direction=-1, name="liftoff"))
        elif seg.phase == ROTATION:
            out.append(_event(lambda t, y: eom.normal_reaction(t, y, seg), direction=-1, name="liftoff"))
            out.append(_event(lambda t, y: eom.tail_strike_attitude_margin(t, y, seg), direction=1,
                              name="tail_strike"))  # strut extending as the main gear unloads
            out.append(_event(lambda t, y: y[4] + 1e-9, direction=-1, name="nose_gear_recontact"))
            if self.vef_tas is not None and "engine_failure" not in self.events:
                out.append(_event(lambda t, y: y[2] + vw - self.vef_tas, direction=1, name="engine_failure"))
        else:
            screen = self.proc.screen_height

            def gear_height(t, y):
                return y[1] - gear.cg_offsets(y[4])[0]
            out.append(_event(lambda t, y: gear_height(t, y) - screen, direction=1, name="screen_height"))
            out.append(_event(lambda t, y: gear_height(t, y) + 1e-6, direction=-1, name="ground_recontact"))
            out.append(_event(lambda t, y: gear.airborne_tail_height(gear_height(t, y), y[4]), direction=-1,
                              name="tail_strike"))  # strut extended once airborne
        return out

    # ---------------------------------------------------------- integration
    def integrate(self, seg: Segment, t0: float, y0: np.ndarray, t_end: float):
        """Integrate one segment; return (t_last, y_last, event name or None)."""
        events = self.events_for(seg)
        fun = self.eom.rhs

        budget = self.budget

        def f(t, y):
            self.n_rhs += 1
            budget.spend(self.n_rhs, t)
            return fun(t, y, seg)

        dt_out = self.settings.output_interval
        if self.integrator == "euler":
            return self._euler(f, seg, t0, y0, t_end, events)
        from scipy.integrate import solve_ivp

        sol = solve_ivp(f, (t0, t_end), y0, method=self.settings.ivp_method,  # type: ignore[call-overload]
                        rtol=self.settings.rtol,
                        atol=self.settings.atol, events=events, dense_output=True,
                        max_step=self.settings.step_limit(seg.phase))
        if sol.status == -1:
            raise RuntimeError(f"solve_ivp failed in phase {seg.phase!r} at t = {sol.t[-1]:.3f} s: {sol.message}")
        hit = None
        t_last, y_last = sol.t[-1], sol.y[:, -1]
        if sol.status == 1:
            first = min((tev[0], i) for i, tev in enumerate(sol.t_events) if len(tev))
            hit = events[first[1]].name
            t_last, y_last = first[0], sol.y_events[first[1]][0]
        grid = np.arange(math.ceil(t0 / dt_out) * dt_out, t_last, dt_out)
        for t in grid:
            if t > t0:
                self.sample(float(t), sol.sol(t), seg)
        return t_last, np.asarray(y_last, dtype=float), hit

    def _euler(self, f, seg, t0, y0, t_end, events):
        """Explicit Euler with fixed step (eqs 3.4-3.13 [Bianchi-MSc]); events by sign change, linear interpolation."""
        dt = self.settings.euler_step
        every = max(1, round(self.settings.output_interval / dt))
        t, y = t0, np.asarray(y0, dtype=float)
        g_old = [ev(t, y) for ev in events]
        k = 0
        while t < t_end:
            h = min(dt, t_end - t)
            y_new = y + h * np.asarray(f(t, y))
            t_new = t + h
            g_new = [ev(t_new, y_new) for ev in events]
            for i, ev in enumerate(events):
                crossed = (g_old[i] < 0 <= g_new[i]) if ev.direction > 0 else (g_old[i] > 0 >= g_new[i])
                if crossed:
                    frac = g_old[i] / (g_old[i] - g_new[i])
                    return t + frac * h, y + frac * (y_new - y), ev.name
            t, y, g_old = t_new, y_new, g_new
            k += 1
            if k % every == 0:
                self.sample(t, y, seg)
        return t, y, None

    def sample(self, t: float, y, seg: Segment, event: str = "") -> None:
        row: dict[str, Any] = dict(self.eom.outputs(t, y, seg))
        row["phase"] = seg.phase
        row["event"] = event
        self.samples.append(row)

    def mark(self, name: str, t: float, y, seg: Segment) -> None:
        self.events[name] = EventRecord(name, t, tuple(float(v) for v in y), seg.phase)
        self.sample(t, y, seg, event=name)

    # ---------------------------------------------------------------- driver
    def run(self) -> str:
        """The outcome of the take-off; ``timeout`` when a budget ran out (:attr:`budget` says which)."""
        try:
            return self._run()
        except _BudgetSpent:
            return "timeout"

    def _run(self) -> str:
        eom, proc = self.eom, self.proc
        n = eom.airplane.engines.count
        mu = self.env.rolling_friction
        seg = Segment(GROUND, engines_operating=float(n), friction=mu)
        t, y = 0.0, np.array([0.0, eom.hc, 0.0, 0.0, 0.0, 0.0])
        self.mark("brake_release", t, y, seg)
        if self.start is not None:  # restart at VEF from a stored all-engines ground roll
            t, y = self.start[0], np.array(self.start[1], dtype=float)
            self.mark("engine_failure", t, y, seg)
            seg = _replace(seg, engines_operating=seg.engines_operating - proc.failed_engines,
                           delta_cd0=seg.delta_cd0 + proc.failed_engines * proc.windmilling_cd0)
        t_max = self.settings.max_time
        while True:
            # restart at the kinks of the elevator law
            t_end = t_max
            if not math.isinf(seg.t_vr):
                for b in eom.pilot.breakpoints(seg.events):
                    if seg.t_vr + b > t + 1e-12:
                        t_end = min(t_end, seg.t_vr + b)
                        break
            if seg.phase == GROUND and math.isinf(seg.t_vr) and y[2] + self.env.headwind >= self.vr_tas:
                # a ground segment that starts at or above VR (a restart at VEF = VR): VR is now,
                # not a sign change that can no longer come
                hit: str | None = "VR"
            else:
                t, y, hit = self.integrate(seg, t, y, t_end)
            if hit is None:
                if t >= t_max - 1e-9:
                    return {GROUND: "no_rotation" if not math.isinf(seg.t_vr) else "vr_not_reached",
                            ROTATION: "no_liftoff", AIR: "timeout"}[seg.phase]
                continue  # elevator breakpoint
            self.mark(hit, t, y, seg)
            if not math.isinf(seg.t_vr):  # events since VR, for event-dependent elevator laws
                seg = _replace(seg, events={**seg.events, hit: LawEvent(
                    t - seg.t_vr, tuple(float(v) for v in y), tuple(float(v) for v in eom.rhs(t, y, seg)))})
            if hit == "engine_failure":
                seg = _replace(seg, engines_operating=seg.engines_operating - proc.failed_engines,
                               delta_cd0=seg.delta_cd0 + proc.failed_engines * proc.windmilling_cd0)
            elif hit == "VR":
                seg = _replace(seg, t_vr=t)
                _Fx, Fz, M, *_ = eom.forces(t, y, seg)
                if eom.nose_gear_reaction(Fz, M, seg.friction) <= 0.0:
                    self.mark("rotation_start", t, y, seg)
                    seg = _replace(seg, phase=ROTATION, events={**seg.events, "rotation_start": LawEvent(
                        0.0, tuple(float(v) for v in y), tuple(float(v) for v in eom.rhs(t, y, seg)))})
            elif hit == "rotation_start":
                seg = _replace(seg, phase=ROTATION)
            elif hit == "nose_gear_recontact":
                y = y.copy()
                y[4] = y[5] = y[3] = 0.0
                y[1] = eom.hc
                seg = _replace(seg, phase=GROUND)
            elif hit == "liftoff":
                seg = _replace(seg, phase=AIR)
            elif hit == "acceleration_zero":
                return "vr_not_reached"
            else:
                return hit  # screen_height, tail_strike, ground_recontact


def _replace(seg: Segment, **kw) -> Segment:
    from dataclasses import replace

    return replace(seg, **kw)


def simulate_takeoff(airplane: Airplane, env: Environment, pilot: ElevatorLaw, procedure: Procedure,
                     settings: SolverSettings = SolverSettings(), *, integrator: str = "ivp",
                     start: tuple[float, np.ndarray] | None = None) -> Trajectory:
    """Simulate a take-off from brake release to the screen height (or to what stops it).

    Parameters
    ----------
    airplane, env : the airplane and its runway environment (SI)
    pilot : elevator law, started at VR
    procedure : VR, screen height, optional engine failure
    settings : integrator settings; ``settings.method`` chooses the compiled kernel (default) or
        the solve_ivp reference
    integrator : ``"ivp"`` (events located to solver precision: kernel or solve_ivp) or
        ``"euler"`` (thesis reference scheme)
    start : optional restart state ``(t, y)`` at the engine failure, taken from
        :meth:`GroundRollPrefix.state_at_speed`; the all-engines ground roll up to it is then not
        integrated again (its samples are missing from the frame; the events and distances are
        complete). ``procedure.engine_failure_speed`` must be set.

    Returns
    -------
    Trajectory
        with ``outcome`` telling whether the take-off was completed. Samples are recorded only
        on the ``settings.output_interval`` grid (an interval beyond ``max_time``: events only).
    """
    if integrator not in ("ivp", "euler"):
        raise ValueError(f"integrator={integrator!r} is not valid: use 'ivp' or 'euler'")
    if start is not None and procedure.engine_failure_speed is None:
        raise ValueError("start (a restart at the engine failure) needs procedure.engine_failure_speed")
    if integrator == "ivp" and settings.uses_kernel:
        md = pack_model(airplane, env, pilot)
        if md is not None:
            return _kernel_takeoff(md, env, procedure, settings, start)
    import pandas as pd

    run = _Run(EquationsOfMotion(airplane, env, pilot), env, procedure, settings, integrator, start)
    outcome = run.run()
    frame = pd.DataFrame(sorted(run.samples, key=_sample_order))
    return Trajectory(frame=frame, events=run.events, outcome=outcome, n_rhs=run.n_rhs, note=run.budget.message)


class _BudgetSpent(Exception):
    """Raised inside the reference integrator's right-hand side when a budget of the simulation ran out."""


class _Budget:
    """The evaluation and wall-time budgets of one reference simulation (the kernel's are in
    :func:`tocert.dynamics.kernel._segment`): :meth:`spend` raises :class:`_BudgetSpent` past either."""

    def __init__(self, settings: SolverSettings) -> None:
        import time

        self.settings, self._clock = settings, time.monotonic
        wall = settings.max_wall_time
        self.deadline = self._clock() + wall if wall > 0 else math.inf
        self.message = ""

    def spend(self, n_rhs: int, t: float) -> None:
        """Account for ``n_rhs`` evaluations so far, at time ``t`` of the simulation."""
        over = n_rhs > self.settings.max_evaluations
        if over or (n_rhs % K.CLOCK_EVERY == 0 and self._clock() > self.deadline):
            self.message = self.settings.budget_message(not over, n_rhs, float(t))
            raise _BudgetSpent


def _row_capacity(settings: SolverSettings, samples: bool) -> int:
    dt = settings.output_interval
    if not samples or dt >= settings.max_time:
        return 32
    return int(min(settings.max_time / dt, 1e6)) + 64


def _start(start: tuple[float, np.ndarray] | None) -> tuple[bool, float, np.ndarray]:
    if start is None:
        return False, 0.0, np.zeros(6)
    return True, float(start[0]), np.ascontiguousarray(start[1], dtype=float)


def _kernel_takeoff(md, env: Environment, procedure: Procedure, settings: SolverSettings,
                    start: tuple[float, np.ndarray] | None) -> Trajectory:
    """:func:`simulate_takeoff` in the compiled kernel (:func:`tocert.dynamics.kernel.run_takeoff`)."""
    vef = procedure.engine_failure_speed
    proc = np.array([env.tas(procedure.rotation_speed), math.nan if vef is None else env.tas(vef),
                     float(procedure.failed_engines), procedure.windmilling_cd0, procedure.screen_height])
    code, n_rhs, rows, nrow = K.run_takeoff(*md, proc, settings.kernel_array(), *_start(start),
                                            np.empty((_row_capacity(settings, True), K.NCOL)))
    if code == K.O_FAILED:
        raise RuntimeError("the take-off kernel failed: step size below the round-off limit")
    rows = rows[:nrow] if 2 * nrow > rows.shape[0] else rows[:nrow].copy()  # do not hold a large buffer
    note = ""
    if code in (K.O_EVALUATIONS, K.O_WALL):
        note = settings.budget_message(code == K.O_WALL, int(n_rhs), float(rows[:, 0].max()))
    return Trajectory(None, _event_records(rows), K.TAKEOFF_OUTCOMES[code], int(n_rhs), rows=rows, note=note)


# --------------------------------------------------------------------------------------------
# Stored all-engines ground roll (restart point of engine-out and rejected take-offs)
# --------------------------------------------------------------------------------------------


@dataclass
class GroundRollPrefix:
    """The all-engines ground roll from brake release to VR, stored as a dense solution.

    Every engine-failure and rejected take-off shares this prefix up to VEF (or V1); a V1/BFL
    solve integrates it once and restarts each variant from :meth:`state_at_speed`.

    Attributes
    ----------
    t_end, y_end : time [s] and state at the end of the prefix (VR, or where acceleration ends)
    reached_vr : whether the prefix reached VR
    headwind : headwind of the environment [m/s] (airspeed = u + headwind on the ground)
    n_rhs : right-hand-side evaluations spent on the prefix
    note : why the prefix stopped short of VR when a budget of the solver ran out
        (:meth:`SolverSettings.budget_message`), else ``""``
    """

    t_end: float
    y_end: np.ndarray
    reached_vr: bool
    headwind: float
    n_rhs: int
    _sol: Any
    #: the kernel's dense output (steps × (t_old, h, y_old, F)) when the kernel integrated it
    _dense: np.ndarray | None = None
    note: str = ""

    @property
    def max_airspeed(self) -> float:
        """True airspeed at the end of the prefix [m/s]."""
        return float(self.y_end[2]) + self.headwind

    def state_at_speed(self, v_tas: float) -> tuple[float, np.ndarray]:
        """Time and state where the true airspeed first equals ``v_tas`` [m/s].

        The speed rises monotonically on the all-engines ground roll, so the root of the dense
        output u(t) + V_w − v is bracketed by the prefix and found with Brent's method (to 1e-12 s).
        """
        from scipy.optimize import brentq

        target = v_tas - self.headwind
        if target <= 0.0:
            return 0.0, np.asarray(self._sol(0.0), dtype=float)
        if target > self.y_end[2] + 1e-9:
            raise ValueError(f"speed {v_tas:.3f} m/s is beyond the stored ground roll "
                             f"(ends at {self.max_airspeed:.3f} m/s)")
        if target >= self.y_end[2]:
            return self.t_end, self.y_end.copy()
        if self._dense is not None:
            t = K.prefix_time_at_speed(self._dense, self._dense.shape[0], self.t_end, target, 1e-12)
            return t, np.asarray(self._sol(t), dtype=float)
        t = brentq(lambda tt: float(self._sol(tt)[2]) - target, 0.0, self.t_end, xtol=1e-12)
        return t, np.asarray(self._sol(t), dtype=float)


class _KernelDense:
    """y(t) from the kernel's stored dense output of the prefix."""

    def __init__(self, dense: np.ndarray, t_last: float) -> None:
        self.dense, self.t_last = dense, t_last

    def __call__(self, t: float) -> np.ndarray:
        out = np.empty(6)
        K.prefix_eval(self.dense, self.dense.shape[0], self.t_last, float(t), out)
        return out


def ground_roll_prefix(airplane: Airplane, env: Environment, pilot: ElevatorLaw, procedure: Procedure,
                       settings: SolverSettings = SolverSettings()) -> GroundRollPrefix:
    """Integrate the all-engines ground roll from brake release to VR with dense output.

    Same equations, method and tolerances as :func:`simulate_takeoff` (phase ``ground``, eq 2.7),
    so a restart from the stored state reproduces the full simulation to the solver tolerance.
    """
    if settings.uses_kernel:
        md = pack_model(airplane, env, pilot)
        if md is not None:
            status, reached, t_end, y_end, n_rhs, dense, nd = K.run_prefix(
                *md, env.tas(procedure.rotation_speed), settings.kernel_array())
            if status < 0:
                raise RuntimeError("the take-off kernel failed on the ground roll: step size below the round-off limit")
            note = ""
            if status in (K.ST_EVALUATIONS, K.ST_WALL):
                reached = False
                note = settings.budget_message(status == K.ST_WALL, int(n_rhs), float(t_end))
            dense = dense[:nd]
            return GroundRollPrefix(float(t_end), y_end, bool(reached), env.headwind, int(n_rhs),
                                    _KernelDense(dense, float(t_end)), dense, note)
    from scipy.integrate import solve_ivp

    eom = EquationsOfMotion(airplane, env, pilot)
    n = airplane.engines.count
    seg = Segment(GROUND, engines_operating=float(n), friction=env.rolling_friction)
    vr_tas = env.tas(procedure.rotation_speed)
    vw = env.headwind
    count = [0]
    budget = _Budget(settings)

    def f(t, y):
        count[0] += 1
        budget.spend(count[0], t)
        return eom.rhs(t, y, seg)

    ev_vr = _event(lambda t, y: y[2] + vw - vr_tas, direction=1, name="VR")
    ev_acc = _event(lambda t, y: eom.rhs(t, y, seg)[2] if y[2] > 0 else 1.0, direction=-1,
                    name="acceleration_zero")
    y0 = np.array([0.0, eom.hc, 0.0, 0.0, 0.0, 0.0])
    try:
        sol = solve_ivp(f, (0.0, settings.max_time), y0, method=settings.ivp_method,  # type: ignore[call-overload]
                        rtol=settings.rtol,
                        atol=settings.atol, events=[ev_vr, ev_acc], dense_output=True,
                        max_step=settings.step_limit(GROUND))
    except _BudgetSpent:  # no VR: the field-length solver says why
        return GroundRollPrefix(0.0, y0, False, vw, count[0], lambda t: y0.copy(), None, budget.message)
    if sol.status == -1:
        raise RuntimeError(f"solve_ivp failed on the ground roll at t = {sol.t[-1]:.3f} s: {sol.message}")
    reached = len(sol.t_events[0]) > 0
    if reached:
        t_end, y_end = float(sol.t_events[0][0]), np.asarray(sol.y_events[0][0], dtype=float)
    else:
        t_end, y_end = float(sol.t[-1]), np.asarray(sol.y[:, -1], dtype=float)
    return GroundRollPrefix(t_end, y_end, reached, vw, count[0], sol.sol)


# --------------------------------------------------------------------------------------------
# Rejected take-off (accelerate-stop, FAR 25.109)
# --------------------------------------------------------------------------------------------

#: outcomes of an accelerate-stop simulation
STOPPED = "stopped"
STOP_OUTCOMES = {
    STOPPED: "came to a full stop",
    "vef_not_reached": "never reaches the engine-failure or decision speed",
    "timeout": "did not stop within the simulated time or the solver's budget",
    "at_v1": "integrated up to V1 only (until_v1)",
}


@dataclass(frozen=True, slots=True)
class StopProcedure:
    """Rejected take-off technique and airplane stopping means (SI), FAR 25.109, AMC 25.101(h)(3).

    Parameters
    ----------
    engine_failure_speed : VEF, CAS [m/s]; ``None`` for the all-engines case of FAR 25.109(a)(2)
    decision_speed : V1, CAS [m/s], where the first action happens in the all-engines case
        (ignored with an engine failure: V1 is then reached ``recognition_time`` after VEF)
    recognition_time : time from VEF to the first pilot action, V1 (FAR 25.107(a)(2)) [s]
    failed_engines : engines failing at VEF [-]
    windmilling_cd0 : drag coefficient of one windmilling engine, on S [-]
    throttle_delay, brake_delay, spoiler_delay : times after V1 of the pilot actions: thrust
        levers to idle, full wheel brakes, ground spoilers / lift dumpers [s] (demonstrated delays)
    idle_thrust_fraction : idle thrust over take-off thrust [-] (0: thrust cut to zero)
    braking_friction : braking coefficient of the braked wheels; with ``braking_curve`` the dry
        worn-brake cap of FAR 25.109(b)(2)(i) [-]
    braking_curve : wet braking polynomial in the ground speed [m/s] (FAR 25.109(c)), or ``()``
    nose_friction : rolling coefficient of unbraked nose wheels; ``None``: all wheels braked
    spoiler_cd0, lift_dump_cl : drag and lift increments of the deployed spoilers [-]
    reverse_thrust_fraction : reverse thrust of each operating engine over its take-off thrust,
        from ``reverse_delay`` after V1 (only credited on wet runways, FAR 25.109(f)) [-]
    reverse_delay : time after V1 at which reverse thrust acts [s]
    allowance_time : the distance of this many seconds at V1 ground speed is added: 2 s of
        FAR 25.109(a)(1)(iv), (a)(2)(iii) plus AMC 25.101(h)(3) extra-action delays [s]
    """

    engine_failure_speed: float | None = None
    decision_speed: float | None = None
    recognition_time: float = 1.0
    failed_engines: int = 1
    windmilling_cd0: float = 0.0
    throttle_delay: float = 0.0
    brake_delay: float = 0.0
    spoiler_delay: float = 0.0
    idle_thrust_fraction: float = 0.0
    braking_friction: float = 0.4
    braking_curve: tuple[float, ...] = ()
    nose_friction: float | None = None
    spoiler_cd0: float = 0.0
    lift_dump_cl: float = 0.0
    reverse_thrust_fraction: float = 0.0
    reverse_delay: float = 0.0
    allowance_time: float = 2.0


@dataclass
class StopResult:
    """Result of one rejected take-off (SI; speeds true airspeed unless named ``_ground``).

    Attributes
    ----------
    outcome : ``stopped`` or a key of :data:`STOP_OUTCOMES`
    distance : accelerate-stop distance: standstill distance plus the allowance [m] (``nan`` if
        it did not stop)
    stop_distance : main-gear distance from brake release to standstill [m]
    allowance_distance : ``allowance_time`` × ground speed at V1 [m]
    V_EF, V_1, V_max : airspeeds at the engine failure, at V1 and the highest reached [m/s]
    V_1_ground : ground speed at V1 [m/s]
    t_V1, t_stop : times of V1 and of the standstill [s]
    events : event name → record (``engine_failure``, ``V1``, ``throttles``, ``brakes``,
        ``spoilers``, ``reverse``, ``peak_speed``, ``stop``)
    frame : time history like :attr:`Trajectory.frame` (``None`` when not kept)
    n_rhs : right-hand-side evaluations
    note : why the simulation stopped when a budget of the solver ran out (outcome ``timeout``), else ``""``
    """

    outcome: str
    distance: float
    stop_distance: float
    allowance_distance: float
    V_EF: float
    V_1: float
    V_1_ground: float
    V_max: float
    t_V1: float
    t_stop: float
    events: dict[str, EventRecord]
    frame: pd.DataFrame | None
    n_rhs: int
    note: str = ""

    @property
    def stopped(self) -> bool:
        return self.outcome == STOPPED

    @property
    def message(self) -> str:
        """What happened, in words: the budget that ran out, or the outcome's text."""
        return self.note or STOP_OUTCOMES[self.outcome]


class _StopRun(_Run):
    """One rejected take-off: ground segments only, pilot actions as time events after V1."""

    def __init__(self, eom: EquationsOfMotion, env: Environment, stop: StopProcedure,
                 settings: SolverSettings, start: tuple[float, np.ndarray] | None, keep_frame: bool,
                 until_v1: bool) -> None:
        self.eom, self.env, self.settings, self.integrator = eom, env, settings, "ivp"
        self.stop, self.start, self.keep_frame, self.until_v1 = stop, start, keep_frame, until_v1
        self.samples, self.events, self.n_rhs = [], {}, 0
        self.budget = _Budget(settings)
        self.gear = eom.airplane.gear
        self.vef_tas = None if stop.engine_failure_speed is None else env.tas(stop.engine_failure_speed)
        self.v1_tas = None if stop.decision_speed is None else env.tas(stop.decision_speed)
        if self.vef_tas is None and self.v1_tas is None:
            raise ValueError("StopProcedure needs engine_failure_speed or decision_speed")
        acts = [("throttles", stop.throttle_delay), ("brakes", stop.brake_delay)]
        if stop.spoiler_cd0 != 0.0 or stop.lift_dump_cl != 0.0:
            acts.append(("spoilers", stop.spoiler_delay))
        if stop.reverse_thrust_fraction > 0.0:
            acts.append(("reverse", stop.reverse_delay))
        self.actions = sorted(acts, key=lambda a: a[1])
        self.done: list[str] = []
        self.t_v1 = math.nan

    def sample(self, t: float, y, seg: Segment, event: str = "") -> None:
        if self.keep_frame or event:
            super().sample(t, y, seg, event)

    def events_for(self, seg: Segment) -> list:
        eom, vw = self.eom, self.env.headwind
        out = []
        failed = "engine_failure" in self.events
        if math.isnan(self.t_v1):
            out.append(_event(lambda t, y: eom.rhs(t, y, seg)[2] if y[2] > 0 else 1.0,
                              direction=-1, name="acceleration_zero"))
            if self.vef_tas is not None and not failed:
                out.append(_event(lambda t, y: y[2] + vw - self.vef_tas, direction=1, name="engine_failure"))
            elif self.vef_tas is not None:
                t1 = self.events["engine_failure"].t + self.stop.recognition_time
                out.append(_event(lambda t, y: t - t1, direction=1, name="V1"))
            else:
                out.append(_event(lambda t, y: y[2] + vw - self.v1_tas, direction=1, name="V1"))
            return out
        pending = [a for a in self.actions if a[0] not in self.done]
        if pending:
            t_next = self.t_v1 + pending[0][1]
            out.append(_event(lambda t, y: t - t_next, direction=1, name="action"))
        if "peak_speed" not in self.events:
            out.append(_event(lambda t, y: eom.rhs(t, y, seg)[2] if y[2] > 0 else -1.0,
                              direction=-1, name="peak_speed"))
        out.append(_event(lambda t, y: y[2], direction=-1, name="stop"))
        return out

    def _act(self, name: str, seg: Segment) -> Segment:
        s = self.stop
        if name == "throttles":
            n = seg.engines_operating
            return _replace(seg, engines_operating=0.0, idle_engines=seg.idle_engines + n,
                            idle_thrust_fraction=s.idle_thrust_fraction)
        if name == "brakes":
            return _replace(seg, friction=s.braking_friction, braking_curve=s.braking_curve,
                            nose_friction=s.nose_friction)
        if name == "spoilers":
            return _replace(seg, delta_cd0=seg.delta_cd0 + s.spoiler_cd0, delta_cl=seg.delta_cl + s.lift_dump_cl)
        if name == "reverse":
            # operating engines move from idle to reverse (FAR 25.109(f)(2), wet runways only)
            if seg.engines_operating > 0.0:
                seg = self._act("throttles", seg)
            return _replace(seg, idle_thrust_fraction=-s.reverse_thrust_fraction)
        raise ValueError(name)

    def _due_actions(self, t: float, y, seg: Segment) -> Segment:
        for name, delay in self.actions:
            if name not in self.done and self.t_v1 + delay <= t + 1e-9:
                self.done.append(name)
                seg = self._act(name, seg)
                self.mark(name, t, y, seg)
        return seg

    def _fail(self, seg: Segment) -> Segment:
        s = self.stop
        return _replace(seg, engines_operating=seg.engines_operating - s.failed_engines,
                        delta_cd0=seg.delta_cd0 + s.failed_engines * s.windmilling_cd0)

    def _run(self) -> str:
        eom = self.eom
        n = eom.airplane.engines.count
        seg = Segment(GROUND, engines_operating=float(n), friction=self.env.rolling_friction,
                      elevator_enabled=False)
        t, y = 0.0, np.array([0.0, eom.hc, 0.0, 0.0, 0.0, 0.0])
        self.mark("brake_release", t, y, seg)
        if self.start is not None:
            t, y = self.start[0], np.array(self.start[1], dtype=float)
            if self.vef_tas is not None:
                self.mark("engine_failure", t, y, seg)
                seg = self._fail(seg)
                if self.stop.recognition_time <= 0.0:
                    return self._v1(t, y, seg)
            else:
                return self._v1(t, y, seg)
        return self._loop(t, y, seg)

    def _v1(self, t: float, y, seg: Segment) -> str:
        self.t_v1 = t
        self.mark("V1", t, y, seg)
        if self.until_v1:
            return "at_v1"
        seg = self._due_actions(t, y, seg)
        return self._loop(t, y, seg)

    def _loop(self, t: float, y, seg: Segment) -> str:
        t_max = self.settings.max_time
        while True:
            t, y, hit = self.integrate(seg, t, y, t_max)
            if hit is None:
                return "timeout"
            if hit == "acceleration_zero":
                self.mark(hit, t, y, seg)
                return "vef_not_reached"
            if hit == "engine_failure":
                self.mark(hit, t, y, seg)
                seg = self._fail(seg)
                if self.stop.recognition_time <= 0.0:
                    return self._v1(t, y, seg)
            elif hit == "V1":
                return self._v1(t, y, seg)
            elif hit == "action":
                seg = self._due_actions(t, y, seg)
            elif hit == "peak_speed":
                self.mark(hit, t, y, seg)
            elif hit == "stop":
                self.mark(hit, t, y, seg)
                return STOPPED


def simulate_accelerate_stop(airplane: Airplane, env: Environment, stop: StopProcedure,
                             settings: SolverSettings = SolverSettings(), *,
                             start: tuple[float, np.ndarray] | None = None, keep_frame: bool = True,
                             until_v1: bool = False) -> StopResult:
    """Simulate a rejected take-off: ground roll, optional engine failure, V1, actions, full stop.

    Parameters
    ----------
    airplane, env : the airplane and its runway environment (SI)
    stop : the rejected take-off technique and stopping means
    settings : integrator settings (as for the take-off)
    start : optional restart state ``(t, y)`` at VEF (engine failure) or at V1 (all engines), from
        :meth:`GroundRollPrefix.state_at_speed`
    keep_frame : store the time history (off in solver iterations: cheaper)
    until_v1 : stop the integration at V1 (for the speed gained during the recognition time)

    Returns
    -------
    StopResult

    Notes
    -----
    FAR 25.109(a)(1) (engine failure at VEF, first action at V1) and (a)(2) (all engines, first
    action at V1); the pilot actions follow with their demonstrated delays, AMC 25.101(h)(3); the
    distance of ``allowance_time`` at V1 is added, FAR 25.109(a)(1)(iv) and (a)(2)(iii). The
    ground-speed component of the 2-s term is an implementation convention (the rule does not
    name the speed [14CFR25]). All segments are ``ground`` (θ = 0; eq 2.7 [Bianchi-MSc]
    with the braking force of :meth:`EquationsOfMotion.ground_friction_force`); the highest
    speed is located as the zero of the acceleration, the standstill as the zero of u.
    """
    if stop.engine_failure_speed is None and stop.decision_speed is None:
        raise ValueError("StopProcedure needs engine_failure_speed or decision_speed")
    if settings.uses_kernel:
        md = pack_model(airplane, env, _NO_ELEVATOR)
        assert md is not None
        vef = math.nan if stop.engine_failure_speed is None else env.tas(stop.engine_failure_speed)
        v1 = math.nan if stop.decision_speed is None else env.tas(stop.decision_speed)
        tp, act_codes, act_delays = stop_arrays(stop, vef, v1, keep_frame, until_v1)
        code, n_rhs, t_v1, rows, nrow = K.run_stop(*md, tp, act_codes, act_delays, settings.kernel_array(),
                                                   *_start(start),
                                                   np.empty((_row_capacity(settings, keep_frame), K.NCOL)))
        if code == K.O_FAILED:
            raise RuntimeError("the take-off kernel failed on the rejected take-off: step size below round-off")
        rows = rows[:nrow] if 2 * nrow > rows.shape[0] else rows[:nrow].copy()
        note = ""
        if code in (K.O_STOP_EVALUATIONS, K.O_STOP_WALL):
            note = settings.budget_message(code == K.O_STOP_WALL, int(n_rhs), float(rows[:, 0].max()))
        return _stop_result(K.STOP_OUTCOMES[code], _event_records(rows), _rows_frame(rows) if keep_frame else None,
                            int(n_rhs), float(t_v1), stop, env, note)
    import pandas as pd

    eom = EquationsOfMotion(airplane, env, cast("ElevatorLaw", _NO_ELEVATOR))  # no elevator on a stop
    run = _StopRun(eom, env, stop, settings, start, keep_frame, until_v1)
    outcome = run.run()
    frame = None
    if keep_frame:
        frame = pd.DataFrame(sorted(run.samples, key=_sample_order))
    return _stop_result(outcome, run.events, frame, run.n_rhs, run.t_v1, stop, env, run.budget.message)


def _stop_result(outcome: str, ev: dict[str, EventRecord], frame: pd.DataFrame | None, n_rhs: int, t_v1: float,
                 stop: StopProcedure, env: Environment, note: str = "") -> StopResult:
    """The distances and speeds of a rejected take-off from its events."""

    def u_at(name: str) -> float:
        return ev[name].state[2] if name in ev else math.nan

    vw = env.headwind
    v1g = u_at("V1")
    x0 = ev["brake_release"].state[0]
    stop_d = ev["stop"].state[0] - x0 if "stop" in ev else math.nan
    allowance = stop.allowance_time * v1g if not math.isnan(v1g) else math.nan
    speeds = [r.state[2] for name, r in ev.items() if name not in ("brake_release", "stop")]
    v_max = max(speeds) + vw if speeds else math.nan
    return StopResult(
        outcome=outcome, distance=stop_d + allowance if outcome == STOPPED else math.nan,
        stop_distance=stop_d, allowance_distance=allowance,
        V_EF=u_at("engine_failure") + vw, V_1=v1g + vw, V_1_ground=v1g, V_max=v_max,
        t_V1=t_v1, t_stop=ev["stop"].t if "stop" in ev else math.nan,
        events=ev, frame=frame, n_rhs=n_rhs, note=note,
    )


#: elevator law of a rejected take-off (no rotation command)
_NO_ELEVATOR = NoElevator()


def _sample_order(row: Any) -> tuple[float, bool]:
    """Sort key of the trajectory rows: by time, events before samples at a tie."""
    return (float(row["t"]), row["event"] == "")
