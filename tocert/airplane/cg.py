"""The airplane with its CG moved along the body axis: gear arms and moment reference (SI).

A CG position other than the one the gear arms and the moment coefficients of a case refer to: the
studies' CG range ([Bianchi-MSc] §6.7) and the tail-clearance step's aft-CG scenario.
"""

from __future__ import annotations

from dataclasses import replace

from .aero import AnalyticAero
from .aeromaps import AeroMaps
from .model import Airplane

__all__ = ["shift_cg"]


def shift_cg(airplane: Airplane, dx: float) -> Airplane:
    """The airplane with its CG ``dx`` [m] aft (negative: forward), the main-gear contact fixed.

    Parameters
    ----------
    airplane : the airplane (SI)
    dx : CG shift along the body axis, positive aft [m]; must leave the CG ahead of the main gear

    Returns
    -------
    Airplane

    Raises
    ------
    ValueError
        When the CG would be at or behind the main-gear contact (the airplane tips back).

    Notes
    -----
    Gear arms ([Bianchi-MSc] fig 2.4): d_c' = d_c − Δx, l_n' = l_n + Δx. Moment transfer to the new
    CG, the lift acting Δx ahead of it, the drag's lever arm neglected ([Etkin1996] §2.3, the
    moment-reference transfer of eq 2.18 [Bianchi-MSc]):

    .. math:: C_M' = C_M + C_L \\, \\Delta x / \\bar c

    for each pair (C_M0, C_L0), (C_Mα, C_Lα), (C_Mδe, C_Lδe), (C_Mq, C_Lq) of an analytic model and
    for every grid point of the ground-effect maps (in and out of ground effect, exact for the
    tables; the CG height the maps are read at stays that of the map geometry's CG, a second-order
    error Δx sin θ). The mass and the pitch inertia are unchanged.
    """
    g = airplane.gear
    if not dx < g.dc:
        raise ValueError(f"a CG {dx:g} m aft puts it at or behind the main gear (d_c = {g.dc:g} m): the airplane"
                         " would tip back; keep the CG ahead of the main gear")
    if dx == 0.0:
        return airplane
    gear = replace(g, dc=g.dc - dx, nose_arm=g.nose_arm + dx)
    k = dx / airplane.chord
    aero = airplane.aero
    if isinstance(aero, AnalyticAero):
        aero = replace(aero, CM0=aero.CM0 + k * aero.CL0, CM_alpha=aero.CM_alpha + k * aero.CL_alpha,
                       CM_de=aero.CM_de + k * aero.CL_de, CM_q=aero.CM_q + k * aero.CL_q)
    elif isinstance(aero, AeroMaps):
        aero = aero.with_moment_shift(k)
    else:
        raise TypeError(f"cannot move the moment reference of a {type(aero).__name__}")
    return airplane.with_(gear=gear, aero=aero)
