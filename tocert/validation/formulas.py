"""Reference formulas the validation compares tocert with (SI floats; independent of the model code).

Each function is the published formula, written out again here so that a reference is never
computed by the code it checks.
"""

from __future__ import annotations

import math

from ..constants import FOOT, G0, RHO0
from ..performance.sizing import top25_field_length  # noqa: F401 - a formula of the rows (expected_formula)


def ground_roll_coefficients(thrust: float, weight: float, friction: float, density: float, area: float,
                             CL: float, CD: float, g: float = G0) -> tuple[float, float]:
    """A and B of the constant-coefficient ground roll dV/dt = A − B V².

    Parameters
    ----------
    thrust : total thrust, constant [N]
    weight : W [N]
    friction : rolling friction coefficient μ [-]
    density : air density ρ [kg/m³]
    area : reference area S [m²]
    CL, CD : lift and drag coefficients at the ground attitude [-]
    g : acceleration of gravity [m/s²]

    Returns
    -------
    (A [m/s²], B [1/m])

    Notes
    -----
    m dV/dt = T − D − μ (W − L) (thesis eq 2.7 [Bianchi-MSc]) with L, D = ½ ρ V² S C_L, C_D gives

    .. math:: A = g\\,(T/W - \\mu), \\qquad B = \\frac{g \\rho S (C_D - \\mu C_L)}{2 W}

    the K_T, K_A form of the ground roll in [Raymer2018] §17.8 (A = g K_T, B = −g K_A).
    """
    return g * (thrust / weight - friction), g * density * area * (CD - friction * CL) / (2.0 * weight)


def ground_roll_distance(A: float, B: float, v: float) -> float:
    """Distance [m] from standstill to speed ``v`` [m/s] at dV/dt = A − B V².

    Notes
    -----
    .. math:: s = \\frac{1}{2B} \\ln\\frac{A}{A - B V^2}

    ([Raymer2018] §17.8: ∫ V dV / (A − B V²); B → 0 gives V²/(2A)).
    """
    if abs(B) < 1e-15:
        return v * v / (2.0 * A)
    return math.log(A / (A - B * v * v)) / (2.0 * B)


def ground_roll_time(A: float, B: float, v: float) -> float:
    """Time [s] from standstill to speed ``v`` [m/s] at dV/dt = A − B V².

    Notes
    -----
    .. math:: t = \\frac{1}{\\sqrt{A B}}\\,\\operatorname{artanh}\\!\\left(V \\sqrt{B/A}\\right)

    (∫ dV / (A − B V²), the same equation as :func:`ground_roll_distance`; B > 0).
    """
    if abs(B) < 1e-15:
        return v / A
    return math.atanh(v * math.sqrt(B / A)) / math.sqrt(A * B)


def ground_roll_speed(A: float, B: float, s: float) -> float:
    """Speed [m/s] after the distance ``s`` [m] from standstill (inverse of :func:`ground_roll_distance`).

    .. math:: V = \\sqrt{\\frac{A}{B}\\left(1 - e^{-2 B s}\\right)}
    """
    if abs(B) < 1e-15:
        return math.sqrt(2.0 * A * s)
    return math.sqrt(A / B * (1.0 - math.exp(-2.0 * B * s)))


def prandtl_sigma(h_over_b: float) -> float:
    """Prandtl's influence coefficient σ of a wing at height h over the ground (thesis eq 4.2).

    Notes
    -----
    .. math:: \\sigma = \\frac{1 - 1.32\\,h/b}{1.05 + 7.4\\,h/b}

    eq 4.2 [Bianchi-MSc], Prandtl's approximation of the wing–mirror-image interaction
    [Prandtl1918] in Wieselsberger's ground model [Wieselsberger1922]; the induced-drag factor
    falls by Δk = −σ/(π AR) (eq 4.1).
    """
    return (1.0 - 1.32 * h_over_b) / (1.05 + 7.4 * h_over_b)


def sigma_from_induced_drag(k_ige: float, k_oge: float, aspect_ratio: float) -> float:
    """σ of thesis eq 4.1 solved for σ: σ = π AR (k_OGE − k_IGE) [Bianchi-MSc]."""
    return math.pi * aspect_ratio * (k_oge - k_ige)


def mean_thrust_ratio(bypass_ratio: float) -> float:
    """Mean take-off thrust over static thrust, T̄/T0 = 0.75 (5 + λ)/(4 + λ).

    Torenbeek's mean thrust of the take-off run [Torenbeek1976] §5.4.5, as used by the BFL
    estimate of [Raymer2018] eq 17.113 (also thesis eq 2.8 [Bianchi-MSc]).
    """
    return 0.75 * (5.0 + bypass_ratio) / (4.0 + bypass_ratio)


def oei_climb_gradient(thrust_oei: float, weight: float, CD0: float, k: float, CL: float) -> float:
    """Steady climb gradient one engine inoperative, γ = T/W − (C_D0 + k C_L²)/C_L (small angles).

    ([Raymer2018] §5.3 / §17.8 climb gradient; L = W.)
    """
    return thrust_oei / weight - (CD0 + k * CL * CL) / CL


def torenbeek_bfl(weight: float, area: float, density: float, CL_max: float, static_thrust: float,
                  bypass_ratio: float, gamma2: float, gamma2_min: float, screen_height: float = 35 * FOOT,
                  g: float = G0) -> float:
    """Torenbeek's statistical balanced field length [m].

    Parameters
    ----------
    weight : take-off weight W [N]
    area : wing reference area S [m²]
    density : air density at the runway ρ [kg/m³]
    CL_max : maximum lift coefficient in the take-off configuration [-]
    static_thrust : total static take-off thrust, all engines [N]
    bypass_ratio : λ [-] (mean thrust, :func:`mean_thrust_ratio`)
    gamma2 : OEI climb gradient at V2 = 1.2 VS [-]
    gamma2_min : minimum second-segment gradient, 0.024 / 0.027 / 0.030 for 2 / 3 / 4 engines [-]
    screen_height : h_TO [m]

    Notes
    -----
    .. math::

        BFL = \\frac{0.863}{1 + 2.3\\,\\Delta\\gamma_2}
              \\left(\\frac{W/S}{\\rho g C_{L2}} + h_{TO}\\right)
              \\left(\\frac{1}{\\bar T/W - \\mu'} + 2.7\\right) + \\frac{655\\ \\text{ft}}{\\sqrt{\\rho/\\rho_0}}

    with C_L2 = C_Lmax/1.2² (V2 = 1.2 VS), Δγ2 = γ2 − γ2,min and μ' = 0.01 C_Lmax + 0.02 (dry
    pavement). [Torenbeek1976] §5.4.5 as given by [Raymer2018] §17.8, eq 17.113 (feet there;
    the first term is a length in any consistent unit, the constant 655 ft = 199.6 m).
    """
    cl2 = CL_max / 1.2 ** 2
    mu_eq = 0.01 * CL_max + 0.02
    t_mean_over_w = static_thrust * mean_thrust_ratio(bypass_ratio) / weight
    lead = 0.863 / (1.0 + 2.3 * (gamma2 - gamma2_min))
    return (lead * ((weight / area) / (density * g * cl2) + screen_height) * (1.0 / (t_mean_over_w - mu_eq) + 2.7)
            + 655.0 * FOOT / math.sqrt(density / RHO0))
