"""V1 and balanced field length: the root of TOD_OEI(VEF) − ASD(VEF), with VMCG and VR limits.

SI floats only. Speeds passed in and returned are calibrated airspeeds (CAS) unless named
``_tas``. The solver integrates the all-engines ground roll once (:func:`ground_roll_prefix`)
and restarts every engine-out continued take-off and every rejected take-off from the stored
state at VEF (or at V1 for the all-engines stop), so one evaluation of the two curves costs the
part after VEF only. FAR paragraphs are those of 14 CFR Part 25 [14CFR25]; keys in brackets:
``docs/references.md``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

from ..airplane.model import Airplane, Environment
from ..dynamics.pilot import ElevatorLaw
from ..dynamics.simulate import (
    GroundRollPrefix,
    Procedure,
    SolverSettings,
    StopProcedure,
    ground_roll_prefix,
    simulate_accelerate_stop,
    simulate_takeoff,
)
from .roots import grid_boundary

#: why V1 is where it is
BALANCED, LIMITED_VMCG, LIMITED_VR, NO_BALANCE, NOT_POSSIBLE, FIXED = (
    "balanced", "VMCG", "VR", "no_balance", "take-off not possible", "fixed")


@dataclass(frozen=True)
class FieldPoint:
    """The two field-length curves at one engine-failure speed (CAS [m/s], distances [m]).

    ``TOD_OEI`` is ``inf`` when the continued take-off cannot be completed; ``ASD`` is the
    greater of the engine-out and all-engines accelerate-stop distances, FAR 25.109(a).
    """

    V_EF: float
    V_1: float
    TOD_OEI: float
    TOR_OEI: float
    ASD_OEI: float
    ASD_AEO: float
    continued_outcome: str

    @property
    def ASD(self) -> float:
        return max(self.ASD_OEI, self.ASD_AEO)

    @property
    def difference(self) -> float:
        """TOD_OEI − ASD [m]: positive below the balanced VEF, negative above."""
        return self.TOD_OEI - self.ASD


@dataclass
class BalancedField:
    """Result of a V1 / balanced-field-length solve.

    Attributes
    ----------
    limited_by : ``balanced``, ``VMCG``, ``VR``, ``no_balance``, ``take-off not possible`` or
        ``fixed`` (a V1 given by the case, :meth:`FieldLengthSolver.at_decision_speed`)
    V_EF, V_1 : chosen engine-failure and decision speeds, CAS [m/s]
    field_length : max(ASD, TOD_OEI) at the chosen VEF [m]; the balanced field length when balanced
    ASD, ASD_OEI, ASD_AEO, TOD_OEI, TOR_OEI : distances at the chosen VEF [m]
    V_EF_range : (lowest, highest) VEF searched, CAS [m/s]; the highest gives V1 = VR
    points : every evaluated point, sorted by VEF (for the BFL chart)
    n_simulations : number of integrations (ground-roll prefix, recognition runs, continued
        take-offs and rejected take-offs)
    n_rhs : right-hand-side evaluations of all of them
    message : explanation for the report
    """

    limited_by: str
    V_EF: float
    V_1: float
    field_length: float
    ASD: float
    ASD_OEI: float
    ASD_AEO: float
    TOD_OEI: float
    TOR_OEI: float
    V_EF_range: tuple[float, float]
    points: list[FieldPoint] = field(default_factory=list)
    n_simulations: int = 0
    n_rhs: int = 0
    message: str = ""

    @property
    def balanced(self) -> bool:
        return self.limited_by == BALANCED


class FieldLengthSolver:
    """Evaluates TOD_OEI(VEF) and ASD(VEF) for one airplane, runway and technique, and solves V1.

    Parameters
    ----------
    airplane, env, pilot : the airplane, its runway environment and the elevator law (SI)
    procedure : the take-off procedure (VR, screen height of the engine-out take-off: 35 ft dry,
        15 ft wet per FAR 25.113(b)); ``failed_engines`` and ``windmilling_cd0`` are used
    stop : the rejected take-off technique; its speeds are set by the solver
    settings : integrator settings; the solver uses them with no output samples and a long
        ground-phase step (monotone ground events)
    vmcg : VMCG, CAS [m/s], or ``None`` (then VEF is searched down to ``vef_floor`` × VR)
    """

    def __init__(self, airplane: Airplane, env: Environment, pilot: ElevatorLaw, procedure: Procedure,
                 stop: StopProcedure, settings: SolverSettings = SolverSettings(), *,  # noqa: B008 (frozen, immutable default)
                 vmcg: float | None = None, vef_floor: float = 0.5) -> None:
        self.airplane, self.env, self.pilot, self.procedure = airplane, env, pilot, procedure
        self.stop = stop
        ground_step = settings.ground_max_step if settings.ground_max_step is not None else 5.0
        self.settings = replace(settings, output_interval=1e9, ground_max_step=ground_step)
        self.vmcg = vmcg
        self.vef_floor = vef_floor
        self.n_simulations = 0
        self.n_rhs = 0
        self._cache: dict[float, FieldPoint] = {}
        self._prefix: GroundRollPrefix | None = None

    # ----------------------------------------------------------------- pieces
    @property
    def prefix(self) -> GroundRollPrefix:
        """The all-engines ground roll to VR, integrated once."""
        if self._prefix is None:
            self._prefix = ground_roll_prefix(self.airplane, self.env, self.pilot, self.procedure, self.settings)
            self.n_simulations += 1
            self.n_rhs += self._prefix.n_rhs
        return self._prefix

    def decision_speed(self, vef: float) -> float:
        """V1 (CAS [m/s]) reached ``recognition_time`` after an engine failure at ``vef`` (CAS).

        FAR 25.107(a)(2): V1 ≥ VEF plus the speed gained with the critical engine inoperative
        until the pilot's first action; integrated from the stored state at VEF.
        """
        if self.stop.recognition_time <= 0.0:
            return vef
        env = self.env
        start = self.prefix.state_at_speed(env.tas(vef))
        r = simulate_accelerate_stop(self.airplane, env, replace(self.stop, engine_failure_speed=vef),
                                     self.settings, start=start, keep_frame=False, until_v1=True)
        self.n_simulations += 1
        self.n_rhs += r.n_rhs
        return env.cas(r.V_1) if r.outcome == "at_v1" else math.nan

    def vef_for_v1_at_vr(self) -> float:
        """Highest VEF (CAS [m/s]): the one whose V1 equals VR (FAR 25.107(e)(1)(i), V1 ≤ VR).

        V1 − VEF varies slowly with VEF (the engine-out acceleration over the recognition time),
        so two fixed-point corrections VEF ← VR − (V1(VEF) − VEF) converge to far below 1e-3 m/s.
        """
        return self.vef_for_decision_speed(self.procedure.rotation_speed)  # never exceed VR with V1

    def evaluate(self, vef: float) -> FieldPoint:
        """TOD_OEI, TOR_OEI and the two ASDs for an engine failure at ``vef`` (CAS [m/s])."""
        key = round(vef, 12)
        if key in self._cache:
            return self._cache[key]
        env, prefix = self.env, self.prefix
        start = prefix.state_at_speed(env.tas(vef))
        proc = replace(self.procedure, engine_failure_speed=vef, failed_engines=self.stop.failed_engines,
                       windmilling_cd0=self.stop.windmilling_cd0)
        tr = simulate_takeoff(self.airplane, env, self.pilot, proc, self.settings, start=start)
        tod = tr.distance_to("screen_height") if tr.completed else math.inf
        if tr.completed:
            s_lof = tr.distance_to("liftoff")
            tor = s_lof + 0.5 * (tod - s_lof)  # FAR 25.113(c)(1)(i): midpoint LOF-screen
        else:
            tor = math.inf
        r_oei = simulate_accelerate_stop(self.airplane, env, replace(self.stop, engine_failure_speed=vef),
                                         self.settings, start=start, keep_frame=False)
        v1 = env.cas(r_oei.V_1)
        r_aeo = simulate_accelerate_stop(
            self.airplane, env, replace(self.stop, engine_failure_speed=None, decision_speed=v1),
            self.settings, start=prefix.state_at_speed(r_oei.V_1), keep_frame=False)
        self.n_simulations += 3
        self.n_rhs += tr.n_rhs + r_oei.n_rhs + r_aeo.n_rhs
        if v1 < vef - 1e-6:  # [14CFR25] 25.111(a)(3): after VEF the airplane must be accelerated; one that loses
            tod = tor = math.inf  # speed (deep contaminant drag) has no continued take-off, even if it rotates at VR
        asd_oei = r_oei.distance if r_oei.stopped else math.inf
        asd_aeo = r_aeo.distance if r_aeo.stopped else math.inf
        pt = FieldPoint(vef, v1, tod, tor, asd_oei, asd_aeo, tr.outcome)
        self._cache[key] = pt
        return pt

    def v1_range(self, toda: float, asda: float, tora: float | None = None, vmbe: float | None = None,
                 xtol: float = 0.005) -> tuple[float, float, str, str]:
        """The decision speeds a runway allows: (V1_min, V1_max, what sets each), CAS [m/s].

        ``TOD_OEI(VEF)`` falls and ``ASD(VEF)`` grows with VEF, so the continued take-off fits the
        runway (TOD_OEI ≤ TODA, and TOR_OEI ≤ TORA when ``tora`` is given) above one VEF and the
        rejected take-off (ASD ≤ ASDA) below another ([14CFR25] 25.107(a), 25.109, 25.113; operating
        limits [14CFR121] 121.189). The V1 of each bound is that VEF's decision speed, then limited by
        VMCG (VEF ≥ VMCG), VR (V1 ≤ VR, 25.107(e)(1)(i)) and VMBE (V1 ≤ VMBE, 25.735). Each bound is
        found on a grid of VEF of ``xtol`` [m/s] over the solver's range (the tolerance of the balanced V1,
        :meth:`solve`) by regula falsi on the distance margin, on the side that fits: the continued take-off
        fits from V1_min up, the rejected one up to V1_max. Returns ``nan`` bounds when no V1 fits (the bound
        that fails named ``"none"``).
        """
        lo = self.vmcg if self.vmcg is not None else self.vef_floor * self.procedure.rotation_speed
        hi = self.vef_for_v1_at_vr()

        def go_margin(vef: float) -> float:
            p = self.evaluate(vef)
            return min(toda - p.TOD_OEI, math.inf if tora is None else tora - p.TOR_OEI)  # -inf: not completed

        def stop_margin(vef: float) -> float:
            return asda - self.evaluate(vef).ASD

        def go_fits(vef: float) -> bool:
            return go_margin(vef) >= 0.0

        def stop_fits(vef: float) -> bool:
            return stop_margin(vef) >= 0.0

        def boundary(margin: Callable[[float], float], a: float, b: float) -> float:
            """The end of the bracket [a, b] where ``margin`` changes sign, to ``xtol`` on the side where it is not
            negative: the margin on the grid of ``xtol`` from that side's far end (it fails at ``a`` when it rises,
            at ``b`` when it falls), closed by regula falsi (:func:`~tocert.performance.roots.grid_boundary`)."""
            n = max(1, math.ceil((b - a) / xtol))
            step = (b - a) / n
            rising = margin(a) < 0.0
            at = (lambda k: a + k * step) if rising else (lambda k: b - k * step)
            return at(grid_boundary(lambda k: margin(at(k)), 0, n))

        if not go_fits(hi) or not stop_fits(lo):
            return math.nan, math.nan, "none" if not go_fits(hi) else "", "none" if not stop_fits(lo) else ""
        vef_min, why_min = (lo, "VMCG" if self.vmcg is not None else "search floor") if go_fits(lo) else \
            (boundary(go_margin, lo, hi), "TODA" if tora is None else "TODA/TORA")
        vef_max, why_max = (hi, "VR") if stop_fits(hi) else (boundary(stop_margin, lo, hi), "ASDA")
        v1_min, v1_max = self.decision_speed(vef_min), self.decision_speed(vef_max)
        if vmbe is not None and v1_max > vmbe:
            v1_max, why_max = vmbe, "VMBE"
        if v1_min > v1_max:
            return math.nan, math.nan, why_min, why_max
        return v1_min, v1_max, why_min, why_max

    def early_rotation(self, vef: float, decrement: float) -> tuple[float, float, float]:
        """TOD_OEI rotated ``decrement`` below VR and at VR, for the same engine failure (FAR 25.107(e)(3)).

        Parameters
        ----------
        vef : engine-failure speed, CAS [m/s]
        decrement : how far below VR the early rotation starts, CAS [m/s] (5 kt, from
            :mod:`tocert.certification`)

        Returns
        -------
        (TOD_OEI at VR − decrement, TOD_OEI at VR, the engine-failure speed of both) [m], [m], CAS [m/s];
        ``inf`` for a take-off not completed. The engine fails at min(VEF, VR − decrement), so that
        both take-offs rotate with the engine out; the same elevator law and screen height.
        """
        vr_early = self.procedure.rotation_speed - decrement
        vef_x = min(vef, vr_early)
        reference = self.evaluate(vef_x).TOD_OEI
        env = self.env
        start = self.prefix.state_at_speed(env.tas(vef_x))
        proc = replace(self.procedure, rotation_speed=vr_early, engine_failure_speed=vef_x,
                       failed_engines=self.stop.failed_engines, windmilling_cd0=self.stop.windmilling_cd0)
        tr = simulate_takeoff(self.airplane, env, self.pilot, proc, self.settings, start=start)
        self.n_simulations += 1
        self.n_rhs += tr.n_rhs
        early = tr.distance_to("screen_height") if tr.completed else math.inf
        return early, reference, vef_x

    def points(self) -> list[FieldPoint]:
        """All evaluated points, sorted by VEF."""
        return sorted(self._cache.values(), key=lambda p: p.V_EF)

    # ------------------------------------------------------------------ solve
    def solve(self, xtol: float = 0.005, rtol: float = 1e-10) -> BalancedField:
        """Solve TOD_OEI(VEF) = ASD(VEF), then apply the VMCG and VR limits.

        Parameters
        ----------
        xtol, rtol : Brent tolerances on VEF [m/s], [-]

        Returns
        -------
        BalancedField

        Notes
        -----
        ASD(VEF) rises and TOD_OEI(VEF) falls with VEF (two monotonic curves, [Bianchi-MSc] §6.3), so
        their difference has one root in [VEF_low, VEF_high], with VEF_high the speed whose V1
        is VR (FAR 25.107(e)(1)(i)) and VEF_low = VMCG (FAR 25.107(a)(1)) when given. Brent's
        method (scipy ``brentq``) finds it; both ends are evaluated first and reused. If
        TOD_OEI > ASD still at VEF_high, V1 = VR (limited by VR); if TOD_OEI < ASD already at
        VMCG, VEF = VMCG (limited by VMCG). The field length is max(ASD, TOD_OEI) at the chosen
        VEF: the balanced field length when balanced. ASD = max(ASD_OEI, ASD_AEO), FAR 25.109(a).
        """
        prefix = self.prefix
        if not prefix.reached_vr:
            return self._result(NOT_POSSIBLE, None, (math.nan, math.nan),
                                prefix.note or "the all-engines ground roll never reaches VR")
        hi = self.vef_for_v1_at_vr()
        if math.isnan(hi):
            return self._result(NOT_POSSIBLE, None, (math.nan, math.nan),
                                "after an engine failure near VR the airplane does not reach V1")
        p_hi = self.evaluate(hi)
        lo = self.vmcg if self.vmcg is not None else self.vef_floor * self.procedure.rotation_speed
        if lo >= hi:
            return self._result(LIMITED_VMCG if self.vmcg is not None else NO_BALANCE, p_hi, (lo, hi),
                                f"VMCG {lo:.2f} m/s is at or above the VEF whose V1 is VR ({hi:.2f} m/s):"
                                " no valid V1")
        if p_hi.difference >= 0.0:
            return self._result(LIMITED_VR, p_hi, (lo, hi),
                                "TOD_OEI exceeds ASD even with V1 = VR: V1 is limited by VR")
        p_lo = self.evaluate(lo)
        if p_lo.difference <= 0.0:
            if self.vmcg is not None:
                return self._result(LIMITED_VMCG, p_lo, (lo, hi),
                                    "ASD exceeds TOD_OEI already at VEF = VMCG: VEF is limited by VMCG")
            return self._result(NO_BALANCE, p_lo, (lo, hi),
                                f"ASD exceeds TOD_OEI at the lowest searched VEF ({lo:.2f} m/s)")

        def g(v: float) -> float:
            d = self.evaluate(v).difference
            return d if math.isfinite(d) else 1e7  # continued take-off impossible: far positive

        from scipy.optimize import brentq  # on use: scipy is not imported by a warm run
        vef = brentq(g, lo, hi, xtol=xtol, rtol=rtol)
        return self._result(BALANCED, self.evaluate(vef), (lo, hi), "TOD_OEI = ASD: balanced V1")

    def vef_for_decision_speed(self, v1: float) -> float:
        """VEF (CAS [m/s]) whose V1 after the recognition time is ``v1`` (FAR 25.107(a)(2)).

        V1 − VEF varies slowly with VEF (the engine-out acceleration over the recognition time), so
        two fixed-point corrections VEF ← V1 − (V1(VEF) − VEF) converge to far below 1e-3 m/s; then
        steps of 1 mm/s down until V1(VEF) ≤ ``v1``.
        """
        if self.stop.recognition_time <= 0.0:
            return v1
        vef = v1
        for _ in range(2):
            gain = self.decision_speed(vef) - vef
            if math.isnan(gain):
                return math.nan
            # (a speed lost after the failure, gain < 0: heavy contaminant drag, VEF stays at v1)
            vef = min(v1 - gain, v1)
        while self.decision_speed(vef) > v1 + 1e-9:
            vef -= 1e-3
        return vef

    def at_decision_speed(self, v1: float) -> BalancedField:
        """The two field lengths at a fixed decision speed ``v1`` (CAS [m/s]), unbalanced.

        Returns
        -------
        BalancedField
            ``limited_by = "fixed"``; TOD_OEI and ASD at the VEF whose V1 is ``v1``, the field length
            max(ASD, TOD_OEI) (FAR 25.109, 25.113); ``V_EF_range`` the range a balanced solve would
            search (for the chart). A V1 above VR (FAR 25.107(e)(1)(i)) or one the engine-out
            airplane does not reach gives no point (``take-off not possible``, with the reason).
        """
        prefix = self.prefix
        if not prefix.reached_vr:
            return self._result(NOT_POSSIBLE, None, (math.nan, math.nan),
                                prefix.note or "the all-engines ground roll never reaches VR")
        vr = self.procedure.rotation_speed
        hi = self.vef_for_v1_at_vr()
        lo = self.vmcg if self.vmcg is not None else self.vef_floor * vr
        if v1 > vr + 1e-9:
            return self._result(NOT_POSSIBLE, None, (lo, hi),
                                f"the fixed V1 {v1:.2f} m/s is above VR {vr:.2f} m/s (FAR 25.107(e)(1)(i))")
        vef = self.vef_for_decision_speed(v1)
        if math.isnan(vef):
            return self._result(NOT_POSSIBLE, None, (lo, hi), f"the engine-out airplane does not reach V1 {v1:.2f} m/s")
        p = self.evaluate(vef)
        side = "ASD < TOD_OEI" if p.difference > 0 else "ASD > TOD_OEI" if p.difference < 0 else "ASD = TOD_OEI"
        return self._result(FIXED, p, (lo, hi), f"V1 fixed by the case at {v1:.2f} m/s, not balanced ({side})")

    def _result(self, limited_by: str, p: FieldPoint | None, rng: tuple[float, float], msg: str) -> BalancedField:
        nan = math.nan
        if p is None:
            return BalancedField(limited_by, nan, nan, nan, nan, nan, nan, nan, nan, rng, self.points(),
                                 self.n_simulations, self.n_rhs, msg)
        return BalancedField(limited_by, p.V_EF, p.V_1, max(p.ASD, p.TOD_OEI), p.ASD, p.ASD_OEI, p.ASD_AEO,
                             p.TOD_OEI, p.TOR_OEI, rng, self.points(), self.n_simulations, self.n_rhs, msg)

    def curves(self, n: int = 7, rng: tuple[float, float] | None = None) -> list[FieldPoint]:
        """The two curves on ``n`` evenly spaced VEF over ``rng`` (default: the solve's range)."""
        if rng is None:
            lo = self.vmcg if self.vmcg is not None else self.vef_floor * self.procedure.rotation_speed
            rng = (lo, self.vef_for_v1_at_vr())
        lo, hi = rng
        for i in range(n):
            self.evaluate(lo + (hi - lo) * i / (n - 1))
        return self.points()
