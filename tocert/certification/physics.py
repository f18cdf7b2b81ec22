"""Physics guards: inputs or results that a real airplane cannot have, as findings.

A case can be valid in every value and still describe an impossible airplane or take-off: a VR
below the stall speed, a CG so little ahead of the main gear that the airplane sits on its tail,
a take-off that "completes" without a finite distance. Neither an exception nor an exit code:
each is a finding with the reason in its text, failed when the guard is violated, and the report
shows it with the others. Two kinds (:attr:`~tocert.certification.finding.Finding.kind`):

* ``"requirement"`` for what is impossible: the report's verdict fails;
* ``"plausibility"`` for what is unusual in a way that makes the result suspect (a flag, the
  verdict does not count it), as in :mod:`tocert.certification.plausibility`.

==========================================  ============  =================================================
guard                                       kind          source
==========================================  ============  =================================================
VR ≥ VS1g                                   requirement   [14CFR25] 25.103, 25.107(e)(1): every take-off
                                                          speed lies above the stall speed (V2 ≥ 1.13 VSR)
VR ≥ VMU (all engines)                      plausibility  [14CFR25] 25.107(d), (e)(1)(iv): below VMU the
                                                          airplane cannot lift off at the attitude it
                                                          rotates to
static tip-back angle > tail-strike pitch   requirement   eqs 2.13-2.14 [Bianchi-MSc]: else the CG is
                                                          behind the main gear with the tail on the runway
static tip-back angle ≥ 15 deg              plausibility  [Raymer2018] §11.2 and [Torenbeek1976] ch. 10
                                                          (tricycle-gear layout rule)
completed take-off has finite distances     requirement   [14CFR25] 25.113(a): a take-off distance is a
                                                          finite length
==========================================  ============  =================================================

Examples
--------
>>> [f.passed for f in tip_back(dc=0.71, hc=3.2, tail_strike_pitch=math.radians(11.7))]
[True, False]
>>> rotation_speed_above_stall(60.0, 65.0)[0].passed
False
"""

from __future__ import annotations

import math
from dataclasses import replace

from .evidence import NONE, Evidence
from .finding import Finding, Requirement
from .plausibility import KIND as PLAUSIBILITY

PARAGRAPH = "physics"

#: usual smallest static tip-back angle of a tricycle gear [rad] ([Raymer2018] §11.2,
#: [Torenbeek1976] ch. 10)
TIP_BACK_MIN = math.radians(15.0)

VR_STALL = Requirement("physics.vr_above_stall", PARAGRAPH,
                       "VR not less than the 1-g stall speed VS1g: below it the wing cannot carry the weight at"
                       " any attitude (out of ground effect) and no take-off speed of 25.107 lies there",
                       "[14CFR25] 25.103, 25.107(e)(1)")
VR_VMU = Requirement("physics.vr_above_vmu", PARAGRAPH,
                     "VR not less than VMU (all engines): below it the airplane cannot lift off at the attitude it"
                     " rotates to", "[14CFR25] 25.107(d), (e)(1)(iv)")
TIP_BACK_TAIL = Requirement("physics.tip_back", PARAGRAPH,
                            "static tip-back angle atan(d_c / h_c) larger than the tail-strike pitch: else, with the"
                            " tail on the runway, the CG is behind the main gear and the airplane sits on its tail",
                            "eqs 2.13-2.14 [Bianchi-MSc]")
TIP_BACK_USUAL = Requirement("physics.tip_back_min", PARAGRAPH,
                             f"static tip-back angle atan(d_c / h_c) ≥ {math.degrees(TIP_BACK_MIN):.0f} deg"
                             " (tricycle-gear layout rule)", "[Raymer2018] §11.2; [Torenbeek1976] ch. 10")
DISTANCE_FINITE = Requirement("physics.distance_finite", PARAGRAPH,
                              "a completed take-off has finite, non-negative segment distances and a positive"
                              " total", "[14CFR25] 25.113(a)")
#: every guard of this module
GUARDS: tuple[Requirement, ...] = (VR_STALL, VR_VMU, TIP_BACK_TAIL, TIP_BACK_USUAL, DISTANCE_FINITE)


def rotation_speed_above_stall(vr: float, vs1g: float, *, scenario: str = "AEO/OEI",
                               evidence: Evidence = NONE) -> list[Finding]:
    """VR is not less than the 1-g stall speed (kind ``requirement``).

    Parameters
    ----------
    vr : rotation speed, CAS [m/s]
    vs1g : 1-g stall speed out of ground effect at CL_max ([14CFR25] 25.103), CAS [m/s]

    Returns
    -------
    One finding, margin VR − VS1g [m/s]; none when VR is ``nan`` (no VR was determined: the
    25.107(e)(1) schedule finding and the take-off's completion say so).
    """
    if math.isnan(vr):
        return []
    return [VR_STALL.check(vr, vs1g, "m/s", scenario=scenario, evidence=evidence)]


def rotation_speed_above_vmu(vr: float, vmu: float, *, scenario: str = "AEO",
                             evidence: Evidence = NONE) -> list[Finding]:
    """VR is not less than the all-engines minimum unstick speed (kind ``plausibility``: a flag).

    Parameters
    ----------
    vr : rotation speed, CAS [m/s]
    vmu : minimum unstick speed, all engines ([14CFR25] 25.107(d)), CAS [m/s]

    Returns
    -------
    One finding, margin VR − VMU [m/s].
    """
    return [replace(VR_VMU.check(vr, vmu, "m/s", scenario=scenario, evidence=evidence), kind=PLAUSIBILITY)]


def tip_back_angle(dc: float, hc: float) -> float:
    """The static tip-back angle ψ = atan(d_c / h_c) [rad]: the pitch at which the CG is over the
    main-gear contact point.

    Notes
    -----
    Rotating about the main-gear contact by θ, the CG lies d(θ) = −h_c sin θ + d_c cos θ ahead of
    it (eq 2.14 [Bianchi-MSc]); d(θ) > 0 while tan θ < d_c / h_c, i.e. θ < ψ.
    """
    return math.atan2(dc, hc)


def tip_back(dc: float, hc: float, tail_strike_pitch: float, *, evidence: Evidence = NONE) -> list[Finding]:
    """The gear geometry keeps the airplane off its tail (requirement) with the usual margin (flag).

    Parameters
    ----------
    dc : main-gear contact aft of the CG [m]
    hc : CG height above the main-gear contact line [m]
    tail_strike_pitch : pitch at which the tail touches, main gear on the ground [rad]

    Returns
    -------
    The requirement ψ > tail-strike pitch (margin ψ − θ_ts [rad]) and the plausibility flag
    ψ ≥ :data:`TIP_BACK_MIN` (margin ψ − 15 deg), ψ of :func:`tip_back_angle`.
    """
    psi = tip_back_angle(dc, hc)
    return [TIP_BACK_TAIL.check(psi, tail_strike_pitch, "rad", scenario="gear geometry", evidence=evidence),
            replace(TIP_BACK_USUAL.check(psi, TIP_BACK_MIN, "rad", scenario="gear geometry", evidence=evidence),
                    kind=PLAUSIBILITY)]


def finite_distances(ground_roll: float, rotation: float, transition: float, total: float, *, completed: bool,
                     scenario: str, evidence: Evidence = NONE) -> list[Finding]:
    """A take-off that reached the screen height has finite distances (none when it did not: the
    completion finding of :func:`tocert.certification.path.takeoff_completed` fails then).

    Parameters
    ----------
    ground_roll, rotation, transition, total : the segment distances and the take-off distance [m]
    completed : whether the simulation reports the screen height reached
    scenario : the take-off (``"AEO"``, ``"OEI"``)

    Returns
    -------
    One finding without a limit (value: the total [m]), failed when a segment is not finite or is
    negative, or the total is not positive; the failing segment is named in the scenario.
    """
    if not completed:
        return []
    parts = {"ground roll": ground_roll, "rotation": rotation, "transition": transition}
    bad = [f"{name} {value:g} m" for name, value in parts.items() if not (math.isfinite(value) and value >= 0.0)]
    if not (math.isfinite(total) and total > 0.0):
        bad.append(f"total {total:g} m")
    return [DISTANCE_FINITE.record(total, "m", not bad, evidence=evidence,
                                   scenario=scenario if not bad else f"{scenario}: {', '.join(bad)}")]
