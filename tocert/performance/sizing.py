"""Statistical sizing parameters of the take-off (SI in, SI or the correlation's own unit out).

The take-off parameter normalises a field length by what sets it to first order, wing loading over
lift capability and thrust-to-weight: the parameter that the FAR 25 field-length correlation of
[Roskam1985] Part I §3.4 and the field-length charts of [Raymer2018] §5.3 use. Airplanes compared at
equal TOP25 differ by what the parameter leaves out: technique, ground effect, rotation, drag.
"""

from __future__ import annotations

from ..constants import FOOT, G0, RHO0

#: one pound-force [N]
LBF = 0.45359237 * G0


def takeoff_parameter(weight: float, area: float, density: float, CL_max: float, static_thrust: float) -> float:
    """TOP25 [lb/ft²] of the FAR 25 field-length correlation.

    Parameters
    ----------
    weight : take-off weight [N]
    area : wing reference area [m²]
    density : air density at the runway [kg/m³]
    CL_max : take-off maximum lift coefficient [-]
    static_thrust : static take-off thrust of all engines [N]

    Notes
    -----
    .. math:: TOP_{25} = \\frac{(W/S)_{TO}}{\\sigma\\,C_{L\\max,TO}\\,(T/W)_{TO}}

    with W/S in lb/ft² and σ = ρ/ρ0 ([Roskam1985] Part I §3.4, eq 3.8; [Raymer2018] §5.3).
    """
    ws_psf = (weight / area) * FOOT * FOOT / LBF
    return ws_psf / ((density / RHO0) * CL_max * (static_thrust / weight))


def top25_field_length(weight: float, area: float, density: float, CL_max: float, static_thrust: float) -> float:
    """FAR 25 take-off field length [m] from TOP25: s_TOFL = 37.5 ft/(lb/ft²) · TOP25 ([Roskam1985] Part I
    §3.4, eq 3.8), the parameter of :func:`takeoff_parameter`."""
    return 37.5 * takeoff_parameter(weight, area, density, CL_max, static_thrust) * FOOT
