"""The compiled take-off kernel: equations of motion, elevator laws, aerodynamics, DOP853, events.

One source of the equations (``@njit(cache=True)``, compiled on first use): the right-hand sides
of the ground roll, the rotation on the main gear, the transition in the air and the rejected
take-off (thesis eqs 2.7, 2.9, 2.13-2.14, 2.19, 2.25-2.33 [Bianchi-MSc]), the elevator laws
(ramp, two-stage eq 3.3, prescribed pitch eqs 3.17-3.18 with the inverse dynamics of eq 3.19),
the thrust lapse, and both aerodynamic models (analytic with the ground effect of eqs 4.1-4.2,
and the C2 tensor-product spline of the AVL maps). :mod:`tocert.dynamics.equations` wraps the
same functions for ``solve_ivp`` (the reference integrator), so both integrate one RHS.

The integrator is the Dormand-Prince 8(5,3) pair DOP853 with its 7th-degree dense output
[Hairer1993] (§II.5, §II.6), with the step-size control, initial step and event location of
SciPy's ``solve_ivp(method="DOP853")`` (events: sign change over an accepted step, root of the
event function on the dense output by Brent's method to 4 ε), so that the kernel reproduces the
reference integration step for step.

Everything here works on three packed float64 arrays filled by :mod:`tocert.dynamics.kernel_pack`:

==  ======================================================================================
W   the model: airplane and environment (``P_*``: mass, geometry, air, runway, thrust), the
    aerodynamic model (``AP_*``), and for the AVL maps the grid heights and attitudes, the
    cell polynomials (nh-1, nt-1, 7 x 16) and the out-of-ground-effect cells (nt-1, 7 x 4) at
    the offsets ``W_O*``
L   the elevator law (``LP_*``), with the kinks, knots and PPoly coefficients of a table
S   a segment: what is constant between two events (phase, engines, friction, braking
    curve, the lift-off state the law sees), ``S_*``
==  ======================================================================================

(One model array rather than many: every array argument of the hot functions costs reference
counting that the compiler does not always remove.)
"""

from __future__ import annotations

import functools
import math
import threading
import time
from collections.abc import Callable
from contextlib import contextmanager
from typing import Any, Literal

import numpy as np

_PENDING: list[tuple[str, Callable[..., Any], Literal["never", "always"]]] = []
_LOCK = threading.Lock()


def _compile_all() -> None:
    """Replace every kernel function of this module by its numba dispatcher (once, on first use).

    numba is imported here, not at module import, so that importing the dynamics costs nothing
    for commands that never simulate. ``cache=True`` keeps the machine code on disk (``__pycache__``
    of the package, else numba's user cache); where no cache directory is writable the kernel is
    compiled in memory; without numba the functions run as plain Python (slowly).
    """
    with _LOCK:
        if not _PENDING:
            return
        try:
            import numba
        except ImportError:  # pragma: no cover - numba is a dependency
            numba = None  # type: ignore[assignment]
        namespace = globals()
        if numba is not None:
            namespace["objmode"] = numba.objmode  # the wall clock of _clock
        for name, fn, inline in _PENDING:
            namespace[name] = fn if numba is None else njit_cached(fn, inline)
        _PENDING.clear()


def njit_cached(fn: Callable[..., Any], inline: Literal["never", "always"] = "never") -> Callable[..., Any]:
    """``numba.njit(cache=True)``, or without the disk cache where numba finds no writable cache directory."""
    import numba

    try:
        return numba.njit(cache=True, inline=inline)(fn)
    except RuntimeError:  # "cannot cache function ...: no locator available" (read-only install)
        return numba.njit(inline=inline)(fn)


def _compile(fn: Callable[..., Any], inline: Literal["never", "always"]) -> Callable[..., Any]:
    _PENDING.append((fn.__name__, fn, inline))
    name = fn.__name__

    @functools.wraps(fn)
    def first_call(*args: Any) -> Any:
        _compile_all()
        return globals()[name](*args)

    return first_call


def _jit(fn: Callable[..., Any]) -> Callable[..., Any]:
    """``numba.njit(cache=True)``, compiled on first use (see :func:`_compile_all`)."""
    return _compile(fn, "never")


def _inline(fn: Callable[..., Any]) -> Callable[..., Any]:
    """As :func:`_jit`, inlined into its callers (small functions of the right-hand side: no call overhead)."""
    return _compile(fn, "always")


# ------------------------------------------------------------------------------------ layout
#: phases
GROUND, ROTATION, AIR = 0, 1, 2
PHASE_NAMES = ("ground", "rotation", "air")

# airplane and environment P
P_M, P_W, P_S, P_C, P_IY = 0, 1, 2, 3, 4
P_HC, P_DC, P_LN, P_TS_PITCH, P_TAIL_ARM, P_TAIL_PT = 5, 6, 7, 8, 9, 10
P_RHO, P_SIGMA, P_A, P_SINPHI, P_COSPHI, P_VW = 11, 12, 13, 14, 15, 16
P_CD0, P_ZT, P_NENG, P_THRUST_MODEL, P_T0, P_BPR, P_NEXP, P_GG = 17, 18, 19, 20, 21, 22, 23, 24
P_MU_ROLL = 25
P_SIGMA_N, P_LAPSE1, P_LAPSE2 = 26, 27, 28  # σ^n, 0.377 (1 + B)/sqrt((1 + 0.82 B) G0), 0.23 + 0.19 sqrt(B)
P_STRUT = 29  # main-gear strut extension, static to fully extended [m] (the tail is this much higher in the air)
NP = 30
#: thrust models of :class:`tocert.airplane.engines.Engines`
THRUST_MODELS = ("constant", "mean", "lapse")

# aerodynamics (in W, after P)
AP_KIND = NP  # 0 analytic, 1 maps
AP_CL0, AP_CLA, AP_CM0, AP_CMA, AP_CLDE, AP_CMDE, AP_CLQ, AP_CMQ, AP_KOGE = range(NP + 1, NP + 10)
AP_GE, AP_SPAN, AP_WHO = NP + 10, NP + 11, NP + 12  # ground effect 0 none, 1 wieselsberger, 2 raymer
AP_IGE, AP_BLEND = NP + 13, NP + 14  # maps: in ground effect (1/0), blend length [m]
AP_AR = NP + 15  # analytic: aspect ratio of eq 4.1
# maps: offsets and sizes of the grid heights, attitudes, cells and free-air cells in W
W_OHG, W_NH, W_OTG, W_NT, W_OCE, W_OOG = range(NP + 16, NP + 22)
NW = NP + 22  # the header; the map tables follow
GROUND_EFFECTS = ("none", "wieselsberger", "raymer")
N_FIELDS = 7  # CL, CM, CL_de, CM_de, CL_q, CM_q, k

# elevator law L
LP_KIND, LP_DER, LP_RAMP, LP_HOLD, LP_FINAL, LP_SETTLE, LP_SLOPE, LP_NKINK = 0, 1, 2, 3, 4, 5, 6, 7
LP_OK, LP_NX, LP_OX, LP_OC = 8, 9, 10, 11  # table: offset of the kinks, knots (count, offset), coefficients
NL = 12  # the header; kinks, knots and coefficients (4, n-1) follow
LAW_NONE, LAW_RAMP, LAW_TWO_STAGE, LAW_TRIG, LAW_POLY, LAW_TABLE, LAW_ROTATION = 0, 1, 2, 3, 4, 5, 6
# closed-loop rotation technique (after the header): pitch rate, attitude limit, targets, gains, stops, gear
(LR_Q, LR_THLIM, LR_THA, LR_THO, LR_VA, LR_VO, LR_KQ, LR_KT, LR_KV, LR_KVI, LR_DMIN, LR_DMAX, LR_TAIL,
 LR_HC, LR_DC, LR_RATE, LR_TPULL, LR_DPULL, LR_TPULL2) = range(NL, NL + 19)
NLR = NL + 19
#: largest attitude correction of the rotation technique's speed loop [rad] (pilot.SPEED_CORRECTION)
SPEED_CORRECTION = 5.0 * math.pi / 180.0

# segment S
S_PHASE, S_TVR, S_ENG, S_IDLE, S_IDLE_FRAC, S_MU, S_DCD0, S_DCL, S_ELEV, S_MU_NOSE = range(10)
S_TLOF, S_TH0, S_W0, S_WD0, S_PA, S_PB, S_PC, S_PD, S_PE = range(10, 19)  # lift-off seen by the law
S_NBRAKE, S_BRAKE = 19, 20  # braking polynomial: count, coefficients c0, c1, ...
MAX_BRAKE = 8
# nose-gear unload (time since VR) and the lift-off position seen by the closed-loop law
S_TROT, S_XLOF = S_BRAKE + MAX_BRAKE, S_BRAKE + MAX_BRAKE + 1
NSEG = S_XLOF + 1

# output rows: the trajectory columns, then the phase and event codes
COLUMNS = ("t", "x_cg", "z_cg", "x_gear", "h_gear", "V", "V_air", "Vz", "theta", "omega", "alpha", "gamma",
           "delta_e", "CL", "CD", "lift", "drag", "thrust", "moment", "RN", "nz", "gradient", "tail_height")
R_PHASE, R_EVENT = len(COLUMNS), len(COLUMNS) + 1
NCOL = len(COLUMNS) + 2

#: names of the marked events (row code -> name); the stop actions are A_* + N_THROTTLES
NAMES = ("brake_release", "engine_failure", "VR", "rotation_start", "liftoff", "tail_strike",
         "nose_gear_recontact", "screen_height", "ground_recontact", "acceleration_zero", "V1",
         "peak_speed", "stop", "throttles", "brakes", "spoilers", "reverse")
(N_BRAKE_RELEASE, N_ENGINE_FAILURE, N_VR, N_ROTATION_START, N_LIFTOFF, N_TAIL_STRIKE, N_NOSE_RECONTACT,
 N_SCREEN, N_GROUND_RECONTACT, N_ACC_ZERO, N_V1, N_PEAK, N_STOP, N_THROTTLES) = range(14)
ACTIONS = ("throttles", "brakes", "spoilers", "reverse")
A_THROTTLES, A_BRAKES, A_SPOILERS, A_REVERSE = 0, 1, 2, 3

# event functions (code -> marked name); EVP holds their parameters, indexed by code
(E_ACC0, E_EF, E_VR, E_ROT, E_LOF_G, E_LOF_R, E_TS_R, E_NGR, E_SCREEN, E_GRC, E_TS_A, E_V1_T, E_V1_V,
 E_ACTION, E_PEAK, E_STOP) = range(16)
N_EVENTS = 16
EVENT_NAME = np.array([N_ACC_ZERO, N_ENGINE_FAILURE, N_VR, N_ROTATION_START, N_LIFTOFF, N_LIFTOFF,
                       N_TAIL_STRIKE, N_NOSE_RECONTACT, N_SCREEN, N_GROUND_RECONTACT, N_TAIL_STRIKE, N_V1,
                       N_V1, -1, N_PEAK, N_STOP], dtype=np.int64)

#: take-off outcomes (code -> key of :data:`tocert.dynamics.simulate.OUTCOMES`); the last two are
#: ``timeout`` too: the simulation's evaluation budget or wall-time budget ran out
TAKEOFF_OUTCOMES = ("screen_height", "vr_not_reached", "no_liftoff", "no_rotation", "tail_strike",
                    "ground_recontact", "timeout", "timeout", "timeout")
O_COMPLETED, O_VR_NOT_REACHED, O_NO_LIFTOFF, O_NO_ROTATION, O_TAIL_STRIKE, O_GROUND_RECONTACT, O_TIMEOUT = range(7)
O_EVALUATIONS, O_WALL = 7, 8
#: rejected take-off outcomes (the last two: the budgets ran out, as for the take-off)
STOP_OUTCOMES = ("stopped", "vef_not_reached", "timeout", "at_v1", "timeout", "timeout")
O_STOPPED, O_VEF_NOT_REACHED, O_STOP_TIMEOUT, O_AT_V1 = range(4)
O_STOP_EVALUATIONS, O_STOP_WALL = 4, 5
#: :func:`_segment` status of a budget that ran out: right-hand-side evaluations, wall time
ST_EVALUATIONS, ST_WALL = 2, 3
#: steps between two readings of the wall clock in :func:`_segment`
CLOCK_EVERY = 64
#: integration failure (step size below the round-off limit)
O_FAILED = -1

# procedure arrays
# take-off: VR TAS, VEF TAS (nan: all engines), failed engines, windmilling CD0, screen height
Q_VR, Q_VEF, Q_FAILED, Q_WCD0, Q_SCREEN = range(5)
NQ = 5
# rejected take-off: VEF TAS, V1 TAS, recognition time, failed engines, windmilling CD0, idle
# fraction, braking friction, nose friction, spoiler CD0, lift-dump CL, reverse fraction,
# keep samples (1/0), until V1 (1/0), then the braking polynomial count and coefficients
(T_VEF, T_V1, T_RECOG, T_FAILED, T_WCD0, T_IDLE, T_MU_B, T_MU_NOSE, T_SPOILER_CD0, T_LIFT_DUMP, T_REVERSE,
 T_KEEP, T_UNTIL_V1, T_NBRAKE, T_BRAKE) = range(15)
NT = T_BRAKE + MAX_BRAKE
# settings: rtol, atol, max time, output interval (<= 0: no samples), max step, ground max step, the budgets
# of one simulation: right-hand-side evaluations, wall time [s] (<= 0: none)
X_RTOL, X_ATOL, X_TMAX, X_DT, X_MAX_STEP, X_GROUND_STEP, X_MAX_EVAL, X_MAX_WALL = range(8)
NX = 8

# ----------------------------------------------------------------------- DOP853 coefficients
# Dormand & Prince 8(5,3) with the 7th-degree dense output (Hairer, Nørsett & Wanner 1993,
# §II.5-II.6 [Hairer1993]; the tableau of Hairer's dop853.f as tabulated by SciPy).
_N_STAGES = 12
_C = np.array([0.0, 0.526001519587677318785587544488e-01, 0.789002279381515978178381316732e-01,
               0.118350341907227396726757197510, 0.281649658092772603273242802490,
               0.333333333333333333333333333333, 0.25, 0.307692307692307692307692307692,
               0.651282051282051282051282051282, 0.6, 0.857142857142857142857142857142, 1.0, 1.0, 0.1, 0.2,
               0.777777777777777777777777777778])
_A = np.zeros((16, 16))
_A[1, 0] = 5.26001519587677318785587544488e-2
_A[2, :2] = [1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2]
_A[3, [0, 2]] = [2.95875854768068491816892993775e-2, 8.87627564304205475450678981324e-2]
_A[4, [0, 2, 3]] = [2.41365134159266685502369798665e-1, -8.84549479328286085344864962717e-1,
                    9.24834003261792003115737966543e-1]
_A[5, [0, 3, 4]] = [3.7037037037037037037037037037e-2, 1.70828608729473871279604482173e-1,
                    1.25467687566822425016691814123e-1]
_A[6, [0, 3, 4, 5]] = [3.7109375e-2, 1.70252211019544039314978060272e-1, 6.02165389804559606850219397283e-2,
                       -1.7578125e-2]
_A[7, [0, 3, 4, 5, 6]] = [3.70920001185047927108779319836e-2, 1.70383925712239993810214054705e-1,
                          1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2,
                          8.27378916381402288758473766002e-3]
_A[8, [0, 3, 4, 5, 6, 7]] = [6.24110958716075717114429577812e-1, -3.36089262944694129406857109825,
                             -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1,
                             2.01540675504778934086186788979e1, -4.34898841810699588477366255144e1]
_A[9, [0, 3, 4, 5, 6, 7, 8]] = [4.77662536438264365890433908527e-1, -2.48811461997166764192642586468,
                                -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1,
                                1.52792336328824235832596922938e1, -3.32882109689848629194453265587e1,
                                -2.03312017085086261358222928593e-2]
_A[10, [0, 3, 4, 5, 6, 7, 8, 9]] = [-9.3714243008598732571704021658e-1, 5.18637242884406370830023853209,
                                    1.09143734899672957818500254654, -8.14978701074692612513997267357,
                                    -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
                                    2.49360555267965238987089396762, -3.0467644718982195003823669022]
_A[11, [0, 3, 4, 5, 6, 7, 8, 9, 10]] = [2.27331014751653820792359768449, -1.05344954667372501984066689879e1,
                                        -2.00087205822486249909675718444, -1.79589318631187989172765950534e1,
                                        2.79488845294199600508499808837e1, -2.85899827713502369474065508674,
                                        -8.87285693353062954433549289258, 1.23605671757943030647266201528e1,
                                        6.43392746015763530355970484046e-1]
_A[12, [0, 5, 6, 7, 8, 9, 10, 11]] = [5.42937341165687622380535766363e-2, 4.45031289275240888144113950566,
                                      1.89151789931450038304281599044, -5.8012039600105847814672114227,
                                      3.1116436695781989440891606237e-1, -1.52160949662516078556178806805e-1,
                                      2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2]
_A[13, [0, 6, 7, 8, 9, 10, 11, 12]] = [5.61675022830479523392909219681e-2, 2.53500210216624811088794765333e-1,
                                       -2.46239037470802489917441475441e-1, -1.24191423263816360469010140626e-1,
                                       1.5329179827876569731206322685e-1, 8.20105229563468988491666602057e-3,
                                       7.56789766054569976138603589584e-3, -8.298e-3]
_A[14, [0, 5, 6, 7, 10, 11, 12, 13]] = [3.18346481635021405060768473261e-2, 2.83009096723667755288322961402e-2,
                                        5.35419883074385676223797384372e-2, -5.49237485713909884646569340306e-2,
                                        -1.08347328697249322858509316994e-4, 3.82571090835658412954920192323e-4,
                                        -3.40465008687404560802977114492e-4, 1.41312443674632500278074618366e-1]
_A[15, [0, 5, 6, 7, 8, 12, 13, 14]] = [-4.28896301583791923408573538692e-1, -4.69762141536116384314449447206,
                                       7.68342119606259904184240953878, 4.06898981839711007970213554331,
                                       3.56727187455281109270669543021e-1, -1.39902416515901462129418009734e-3,
                                       2.9475147891527723389556272149, -9.15095847217987001081870187138]
_B = _A[_N_STAGES, :_N_STAGES].copy()
_E3 = np.zeros(_N_STAGES + 1)
_E3[:-1] = _B
_E3[0] -= 0.244094488188976377952755905512
_E3[8] -= 0.733846688281611857341361741547
_E3[11] -= 0.220588235294117647058823529412e-1
_E5 = np.zeros(_N_STAGES + 1)
_E5[[0, 5, 6, 7, 8, 9, 10, 11]] = [0.1312004499419488073250102996e-1, -0.1225156446376204440720569753e+1,
                                   -0.4957589496572501915214079952, 0.1664377182454986536961530415e+1,
                                   -0.3503288487499736816886487290, 0.3341791187130174790297318841,
                                   0.8192320648511571246570742613e-1, -0.2235530786388629525884427845e-1]
_D = np.zeros((4, 16))
_D[0, [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]] = [
    -0.84289382761090128651353491142e+1, 0.56671495351937776962531783590, -0.30689499459498916912797304727e+1,
    0.23846676565120698287728149680e+1, 0.21170345824450282767155149946e+1, -0.87139158377797299206789907490,
    0.22404374302607882758541771650e+1, 0.63157877876946881815570249290, -0.88990336451333310820698117400e-1,
    0.18148505520854727256656404962e+2, -0.91946323924783554000451984436e+1, -0.44360363875948939664310572000e+1]
_D[1, [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]] = [
    0.10427508642579134603413151009e+2, 0.24228349177525818288430175319e+3, 0.16520045171727028198505394887e+3,
    -0.37454675472269020279518312152e+3, -0.22113666853125306036270938578e+2, 0.77334326684722638389603898808e+1,
    -0.30674084731089398182061213626e+2, -0.93321305264302278729567221706e+1, 0.15697238121770843886131091075e+2,
    -0.31139403219565177677282850411e+2, -0.93529243588444783865713862664e+1, 0.35816841486394083752465898540e+2]
_D[2, [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]] = [
    0.19985053242002433820987653617e+2, -0.38703730874935176555105901742e+3, -0.18917813819516756882830838328e+3,
    0.52780815920542364900561016686e+3, -0.11573902539959630126141871134e+2, 0.68812326946963000169666922661e+1,
    -0.10006050966910838403183860980e+1, 0.77771377980534432092869265740, -0.27782057523535084065932004339e+1,
    -0.60196695231264120758267380846e+2, 0.84320405506677161018159903784e+2, 0.11992291136182789328035130030e+2]
_D[3, [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]] = [
    -0.25693933462703749003312586129e+2, -0.15418974869023643374053993627e+3, -0.23152937917604549567536039109e+3,
    0.35763911791061412378285349910e+3, 0.93405324183624310003907691704e+2, -0.37458323136451633156875139351e+2,
    0.10409964950896230045147246184e+3, 0.29840293426660503123344363579e+2, -0.43533456590011143754432175058e+2,
    0.96324553959188282948394950600e+2, -0.39177261675615439165231486172e+2, -0.14972683625798562581422125276e+3]
#: step-size control of SciPy's RungeKutta: safety factor, bounds of the step change [-]
_SAFETY, _MIN_FACTOR, _MAX_FACTOR = 0.9, 0.2, 10.0
_EPS = float(np.finfo(float).eps)


# ==================================================================================== physics
@_inline
def cg_offsets(theta, P):
    """Height h and forward distance d of the CG from the main-gear contact (eqs 2.13-2.14 [Bianchi-MSc]).

    .. math:: h = h_c\\cos\\theta + d_c\\sin\\theta, \\qquad d = -h_c\\sin\\theta + d_c\\cos\\theta
    """
    c, s = math.cos(theta), math.sin(theta)
    return P[P_HC] * c + P[P_DC] * s, -P[P_HC] * s + P[P_DC] * c


@_inline
def tail_height(gear_height, theta, P):
    """Height of the tail-strike point above the runway [m]: z_gear + ζ cos θ − ξ sin θ (§5.1 [Bianchi-MSc])."""
    return gear_height + P[P_TAIL_PT] * math.cos(theta) - P[P_TAIL_ARM] * math.sin(theta)


@_inline
def strut_extension(rn_main, P):
    """Main-gear strut extension e [m] under the main-gear load ``rn_main`` [N] (linear spring).

    .. math:: e = e_{max}\\,\\mathrm{clip}\\left(1 - \\frac{R_{main}}{R_{static}}, 0, 1\\right), \\qquad
              R_{static} = W\\cos\\phi\\,\\frac{l_n}{l_n + d_c}

    The end points are the compressed (static) and extended (unloaded) gear of the published
    tail-strike attitudes ([Airbus-SafetyFirst-06]: 11.7° / 13.5° for the A320); the linear law
    between them is the kinematic model of :func:`tocert.performance.clearance.reference_height`
    (a real oleo is stiffer near full extension). Not part of the dynamics: the CG height of eqs
    2.13-2.14 [Bianchi-MSc] stays that of the rigid gear; only the tail-strike geometry uses e.
    """
    e_max = P[P_STRUT]
    if e_max <= 0.0:
        return 0.0
    r_static = P[P_W] * P[P_COSPHI] * P[P_LN] / (P[P_LN] + P[P_DC])
    return e_max * min(max(1.0 - rn_main / r_static, 0.0), 1.0)


@_inline
def tail_strike_offset(e, P):
    """Rise of the tail-strike attitude [rad] when the body rides e [m] above the compressed gear.

    The tail point (ξ aft, ζ above the gear contact) touches when e + ζ cos θ − ξ sin θ = 0 (§5.1
    [Bianchi-MSc] with the strut extension): θ_ts(e) = arccos(−e / r) − atan2(ξ, ζ), r = √(ξ² + ζ²),
    so θ_ts(0) = atan(ζ/ξ) and the offset θ_ts(e) − θ_ts(0) = arccos(−e / r) − π/2.
    """
    if e <= 0.0:
        return 0.0
    xi, zeta = P[P_TAIL_ARM], P[P_TAIL_PT]
    r = math.sqrt(xi * xi + zeta * zeta)
    return math.acos(min(max(-e / r, -1.0), 1.0)) - 0.5 * math.pi


@_jit
def speed_lapse(mach, lapse1, lapse2):
    """Take-off thrust ratio T/T0 of a two-shaft turbofan against Mach (Bartel & Young 2008, after [Torenbeek1976]).

    .. math:: T/T_0 = 1 - \\frac{0.377 (1 + B)}{\\sqrt{(1 + 0.82 B) G_0}} M + (0.23 + 0.19\\sqrt{B}) M^2

    with the two constants ``lapse1`` = 0.377 (1 + B)/sqrt((1 + 0.82 B) G0) and ``lapse2`` =
    0.23 + 0.19 sqrt(B) of the engine (:func:`tocert.airplane.engines.speed_lapse`).
    """
    return 1.0 - lapse1 * mach + lapse2 * mach * mach


@_inline
def thrust_per_engine(mach, P):
    """Take-off thrust of one engine [N]: constant, thesis mean value (eq 2.8 [Bianchi-MSc]), or lapse.

    The lapse model is T0 σ^n T/T0(M) with σ^n (``P_SIGMA_N``) of the runway air.
    """
    model = P[P_THRUST_MODEL]
    if model == 0.0:
        return P[P_T0]
    if model == 1.0:
        b = P[P_BPR]
        return P[P_T0] * (0.75 * (5.0 + b) / (4.0 + b))  # eq 2.8
    return P[P_T0] * P[P_SIGMA_N] * speed_lapse(mach, P[P_LAPSE1], P[P_LAPSE2])


@_inline
def thrust(v_air, seg, P):
    """Total thrust [N] of the operating and idling (or reversing) engines at true airspeed ``v_air``."""
    n = seg[S_ENG] + seg[S_IDLE] * seg[S_IDLE_FRAC]
    if n == 0.0:
        return 0.0
    return n * thrust_per_engine(v_air / P[P_A], P)


# ------------------------------------------------------------------------------- aerodynamics
@_inline
def _bisect_right(W, off, n, x):
    """Index of the first of W[off:off + n] (ascending) greater than ``x``, as :func:`bisect.bisect_right`."""
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) // 2
        if x < W[off + mid]:
            hi = mid
        else:
            lo = mid + 1
    return lo


@_inline
def _cell(W, base, h0, h1, h2, h3, p0, p1, p2, p3):
    """One field of a bicubic cell: Σ_ab A[a, b] (h powers)_a (θ powers)_b, summed in order."""
    acc = 0.0
    for a in range(4):
        ha = h0 if a == 0 else h1 if a == 1 else h2 if a == 2 else h3
        acc += W[base + 4 * a] * (ha * p0)
        acc += W[base + 4 * a + 1] * (ha * p1)
        acc += W[base + 4 * a + 2] * (ha * p2)
        acc += W[base + 4 * a + 3] * (ha * p3)
    return acc


@_inline
def _oge(W, base, p0, p1, p2, p3):
    acc = 0.0
    acc += W[base] * p0
    acc += W[base + 1] * p1
    acc += W[base + 2] * p2
    acc += W[base + 3] * p3
    return acc


@_jit
def map_coefficients(h, alpha, W):
    """AVL map coefficients at CG height ``h`` and incidence ``alpha`` (§4-5 [Bianchi-MSc], [Drela2017AVL]).

    Tensor-product cubic splines (C2) inside the grid, linear extension in incidence, clamped
    below the grid, blended C1 to free air over ``blend_length`` above it with
    S(x) = 1 − 3x² + 2x³ — the interpolant of :class:`tocert.airplane.avl.AeroMaps`.
    """
    otg, nt = int(W[W_OTG]), int(W[W_NT])
    ohg, nh = int(W[W_OHG]), int(W[W_NH])
    t0, t_last = W[otg], W[otg + nt - 1]
    if alpha <= t0:
        j, d, ext = 0, 0.0, alpha - t0
    elif alpha >= t_last:
        j, d, ext = nt - 2, t_last - W[otg + nt - 2], alpha - t_last
    else:
        j = _bisect_right(W, otg, nt, alpha) - 1
        d, ext = alpha - W[otg + j], 0.0
    d2 = d * d
    p0, p1, p2, p3 = d2 * d + ext * 3.0 * d2, d2 + ext * 2.0 * d, d + ext, 1.0
    oge_only = W[AP_IGE] == 0.0
    blend = -1.0
    i = 0
    if not oge_only:
        h_top = W[ohg + nh - 1]
        if h <= W[ohg]:
            i, d, ext = 0, 0.0, 0.0
        elif h >= h_top:
            x = (h - h_top) / W[AP_BLEND]
            if x >= 1.0:
                oge_only = True
            else:
                i, d, ext = nh - 2, h_top - W[ohg + nh - 2], h - h_top
                blend = 1.0 - x * x * (3.0 - 2.0 * x)
        else:
            i = _bisect_right(W, ohg, nh, h) - 1
            d, ext = h - W[ohg + i], 0.0
    og = int(W[W_OOG]) + j * 4 * N_FIELDS
    if oge_only:
        return (_oge(W, og, p0, p1, p2, p3), _oge(W, og + 4, p0, p1, p2, p3), _oge(W, og + 8, p0, p1, p2, p3),
                _oge(W, og + 12, p0, p1, p2, p3), _oge(W, og + 16, p0, p1, p2, p3), _oge(W, og + 20, p0, p1, p2, p3),
                _oge(W, og + 24, p0, p1, p2, p3))
    d2 = d * d
    h0, h1, h2, h3 = d2 * d + ext * 3.0 * d2, d2 + ext * 2.0 * d, d + ext, 1.0
    ce = int(W[W_OCE]) + (i * (nt - 1) + j) * 16 * N_FIELDS
    v0 = _cell(W, ce, h0, h1, h2, h3, p0, p1, p2, p3)
    v1 = _cell(W, ce + 16, h0, h1, h2, h3, p0, p1, p2, p3)
    v2 = _cell(W, ce + 32, h0, h1, h2, h3, p0, p1, p2, p3)
    v3 = _cell(W, ce + 48, h0, h1, h2, h3, p0, p1, p2, p3)
    v4 = _cell(W, ce + 64, h0, h1, h2, h3, p0, p1, p2, p3)
    v5 = _cell(W, ce + 80, h0, h1, h2, h3, p0, p1, p2, p3)
    v6 = _cell(W, ce + 96, h0, h1, h2, h3, p0, p1, p2, p3)
    if blend >= 0.0:
        o0 = _oge(W, og, p0, p1, p2, p3)
        o1 = _oge(W, og + 4, p0, p1, p2, p3)
        o2 = _oge(W, og + 8, p0, p1, p2, p3)
        o3 = _oge(W, og + 12, p0, p1, p2, p3)
        o4 = _oge(W, og + 16, p0, p1, p2, p3)
        o5 = _oge(W, og + 20, p0, p1, p2, p3)
        o6 = _oge(W, og + 24, p0, p1, p2, p3)
        return (o0 + (v0 - o0) * blend, o1 + (v1 - o1) * blend, o2 + (v2 - o2) * blend, o3 + (v3 - o3) * blend,
                o4 + (v4 - o4) * blend, o5 + (v5 - o5) * blend, o6 + (v6 - o6) * blend)
    return v0, v1, v2, v3, v4, v5, v6


@_jit
def prandtl_sigma(h_over_b):
    """Prandtl's ground influence σ = (1 − 1.32 h/b)/(1.05 + 7.4 h/b) ≥ 0 (eq 4.2 [Bianchi-MSc], [Prandtl1924])."""
    s = (1.0 - 1.32 * h_over_b) / (1.05 + 7.4 * h_over_b)
    return s if s > 0.0 else 0.0


@_jit
def raymer_ground_factor(h_over_b):
    """Induced-drag ground factor K_GE = 33 (h/b)^1.5 / (1 + 33 (h/b)^1.5) [Raymer2018]."""
    x = 33.0 * max(h_over_b, 0.0) ** 1.5
    return x / (1.0 + x)


@_inline
def analytic_coefficients(h, alpha, AP):
    """Linear lift and moment, parabolic polar with the induced-drag ground effect (eqs 2.6, 4.1-4.2 [Bianchi-MSc]).

    Wieselsberger: k_IGE = k − σ/(π AR), eq 4.1 (as :func:`tocert.airplane.aero.wieselsberger_induced_drag_factor`).
    """
    ge = AP[AP_GE]
    k = AP[AP_KOGE]
    if ge != 0.0:
        h_over_b = (h + AP[AP_WHO]) / AP[AP_SPAN]
        if ge == 1.0:
            k = AP[AP_KOGE] - prandtl_sigma(h_over_b) / (math.pi * AP[AP_AR])  # eq 4.1 [Bianchi-MSc]
            if k < 0.0:
                k = 0.0
        else:
            k = AP[AP_KOGE] * raymer_ground_factor(h_over_b)
    return (AP[AP_CL0] + AP[AP_CLA] * alpha, AP[AP_CM0] + AP[AP_CMA] * alpha, AP[AP_CLDE], AP[AP_CMDE],
            AP[AP_CLQ], AP[AP_CMQ], k)


@_inline
def aero_coefficients(h, alpha, W):
    """(CL, CM, CL_de, CM_de, CL_q, CM_q, k) at CG height ``h`` [m] and incidence ``alpha`` [rad]."""
    if W[AP_KIND] == 0.0:
        return analytic_coefficients(h, alpha, W)
    return map_coefficients(h, alpha, W)


# ---------------------------------------------------------------------------- elevator laws
@_jit
def ramp(deflection_r, ramp_time, t):
    """0 → δeR linearly over ``ramp_time`` from t = 0, then held (§3.3 [Bianchi-MSc])."""
    if t <= 0.0:
        return 0.0
    if t >= ramp_time:
        return deflection_r
    return deflection_r * t / ramp_time


@_jit
def trigonometric_pitch(tau, theta0, omega0, settle_time):
    """(θ, ω, dω/dt) of the trigonometric attitude history after lift-off (eq 3.17 [Bianchi-MSc])."""
    T = settle_time
    tau = min(max(tau, 0.0), T)
    k = math.pi / (2.0 * T)
    theta = omega0 * (tau - (1.0 - math.cos(k * tau)) / k) + theta0  # eq 3.17
    omega = omega0 * (1.0 - math.sin(k * tau))
    omega_dot = -omega0 * k * math.cos(k * tau) if tau < T else 0.0
    return theta, omega, omega_dot


@_jit
def polynomial_pitch_coefficients(theta0, omega0, omega_dot0, T):
    """(A, B, C, D, E) of θ = Aτ⁴ + Bτ³ + Cτ² + Dτ + E meeting the five conditions of eq 3.18 [Bianchi-MSc].

    θ(0) = θ0, ω(0) = ω0, ω̇(0) = ω̇0 give E, D, C; ω(T) = ω̇(T) = 0 give the 2 × 2 system
    4AT³ + 3BT² = −(2CT + D), 12AT² + 6BT = −2C, solved in closed form.
    """
    e, d, c = theta0, omega0, 0.5 * omega_dot0
    r1 = -(2.0 * c * T + d)
    r2 = -2.0 * c
    # [[4T³, 3T²], [12T², 6T]] (A, B) = (r1, r2): determinant 24T⁴ − 36T⁴ = −12T⁴
    det = -12.0 * T ** 4
    a = (r1 * 6.0 * T - 3.0 * T * T * r2) / det
    b = (4.0 * T ** 3 * r2 - 12.0 * T * T * r1) / det
    return a, b, c, d, e


@_jit
def polynomial_pitch(tau, a, b, c, d, e, settle_time):
    """(θ, ω, dω/dt) of the eq 3.18 polynomial at τ after lift-off, held after T."""
    tau = min(max(tau, 0.0), settle_time)
    theta = (((a * tau + b) * tau + c) * tau + d) * tau + e
    omega = ((4 * a * tau + 3 * b) * tau + 2 * c) * tau + d
    omega_dot = (12 * a * tau + 6 * b) * tau + 2 * c
    return theta, omega, omega_dot


@_inline
def _ppoly(L, x):
    """The table's cubic piecewise polynomial (SciPy PPoly layout, as ``CubicSpline``) at ``x`` in its range."""
    n, ox, oc = int(L[LP_NX]), int(L[LP_OX]), int(L[LP_OC])
    if x >= L[ox + n - 1]:
        i = n - 2
    else:
        i = max(_bisect_right(L, ox, n, x) - 1, 0)
    s = x - L[ox + i]
    res, z = 0.0, 1.0
    for kp in range(4):
        res = res + L[oc + (3 - kp) * (n - 1) + i] * z
        z *= s
    return res


@_inline
def law_deflection(t_since_vr, seg, LP):
    """Elevator command δe [rad] of the law ``LP`` at ``t_since_vr`` (ramp, two-stage eq 3.3, table)."""
    kind = LP[LP_KIND]
    if kind == LAW_NONE:
        return 0.0
    dr, rt = LP[LP_DER], LP[LP_RAMP]
    t_lof = seg[S_TLOF]
    if kind == LAW_TWO_STAGE and not math.isnan(t_lof):
        t_a = t_lof + LP[LP_HOLD]
        if t_since_vr <= t_a:
            return ramp(dr, rt, t_since_vr)
        d1 = ramp(dr, rt, t_a)
        change = LP[LP_FINAL] - d1
        step = LP[LP_SLOPE] * (t_since_vr - t_a)
        if step >= abs(change):
            return LP[LP_FINAL]
        return d1 + math.copysign(step, change)
    if kind == LAW_TABLE and not math.isnan(t_lof):
        ox = int(LP[LP_OX])
        tau = min(max(t_since_vr - t_lof, LP[ox]), LP[ox + int(LP[LP_NX]) - 1])
        return _ppoly(LP, tau)
    return ramp(dr, rt, t_since_vr)


@_inline
def rotation_integral(t, LP):
    """Θ(t) = ∫₀ᵗ q_c dt of the rotation technique (q_c ramping 0 → q_r over the ramp time)."""
    if t <= 0.0:
        return 0.0
    q, T = LP[LR_Q], LP[LP_RAMP]
    return q * t * t / (2.0 * T) if t < T else q * (t - 0.5 * T)


@_inline
def rotation_reference(t, t_rot, lim, LP):
    """(θ_ref, q_ref) of the rotation technique on the runway after the nose-gear unload at ``t_rot``:
    the rate command ramps again from 0 (s = Θ(t − t_rot)), toward the attitude limit ``lim`` [rad]
    (θ_lim plus the strut's rise of the tail-strike attitude)."""
    tau = t - t_rot
    s = rotation_integral(tau, LP)
    b = rotation_band(LP)
    if s >= lim + b:
        return lim, 0.0
    q = LP[LR_Q] * min(max(tau, 0.0) / LP[LP_RAMP], 1.0)
    if s <= lim - b:
        return s, q
    e = s - lim + b
    return s - e * e / (4.0 * b), q * (1.0 - e / (2.0 * b))


@_inline
def rotation_band(LP):
    """b, half-width of the smooth attitude capture of the rotation technique [rad]."""
    return min(0.5 * LP[LR_Q], 0.5 * LP[LR_THLIM])


@_inline
def rotation_blend_time(theta_lof, engine_out, LP):
    """T_b of the rotation technique: θ_lof → θ_T at q_r, at least 1 s."""
    target = LP[LR_THO] if engine_out else LP[LR_THA]
    return max(1.0, 1.875 * (abs(target - theta_lof) + SPEED_CORRECTION) / LP[LR_Q])


@_inline
def rotation_limit_time(t_rot, offset, LP):
    """Time since VR at which Θ(t − t_rot) reaches θ_lim + ``offset`` (compressed-gear limit)."""
    target = LP[LR_THLIM] + offset
    q, T = LP[LR_Q], LP[LP_RAMP]
    if target <= q * T / 2.0:
        return t_rot + math.sqrt(2.0 * T * max(target, 0.0) / q)
    return t_rot + target / q + 0.5 * T


@_inline
def rotation_pull(t, LP):
    """δe of the rotation technique before the nose gear unloads: the pull, rate-limited, within the stops."""
    de = LP[LR_KQ] * LP[LR_Q] * min(max(t, 0.0) / LP[LP_RAMP], 1.0) + LP[LR_KT] * rotation_integral(t, LP)
    if t > LP[LR_TPULL]:  # rate-limited from t_c (pilot.RotationTechnique.pull_limits)
        de = min(de, LP[LR_DPULL] + LP[LR_RATE] * (t - LP[LR_TPULL]))
    return min(max(de, LP[LR_DMIN]), LP[LR_DMAX])


@_inline
def rotation_trim(y, seg, P):
    """(δe_trim, Δθ_lim) of the rotation technique at state ``y``: the static trim elevator and the
    rise of the tail-strike attitude with the strut extension.

    δe_trim gives zero pitch acceleration at the current attitude, incidence and speed with the
    pitch rate set to zero (the elevator a pilot holds for this attitude: the pursuit part of the
    pilot model of [McRuer1974]; the aerodynamic damping stays in the loop). With the forces of
    :func:`_forces` at δe = 0 and Ω = 0 (M_0, F_z0) and their elevator derivatives
    M_δ = q S c̄ C_Mδe, F_zδ = q S C_Lδe (cos γ − 2 k C_L sin γ) (eqs 2.6, 2.17-2.18, 2.29
    [Bianchi-MSc]), the pitch acceleration on the main gear (eq 2.9 with 2.25 at Ω = 0) vanishes for

    .. math:: \\delta_{trim} = -\\frac{M_0 + (d + \\mu h) F_{z0}}{M_\\delta + (d + \\mu h) F_{z\\delta}}

    and in the air for δ_trim = −M_0 / M_δ (linear in δe but for the drag's C_L² term, taken to first
    order). Δθ_lim is :func:`tail_strike_offset` of the strut extension (:func:`strut_extension`)
    under the main-gear load there, R_N = −F_z(δ_trim) (eq 2.25 at zero pitch rate and acceleration);
    fully extended in the air.
    """
    z, u, w, theta = y[1], y[2], y[3], y[4]
    ua = u + P[P_VW]
    v_air = math.sqrt(ua * ua + w * w)
    gamma = math.atan2(w, ua) if v_air > 1e-9 else 0.0
    cl0, cm0, cl_de, cm_de, _cl_q, _cm_q, k = aero_coefficients(z, theta - gamma, P)
    CL = cl0 + seg[S_DCL]
    qS = 0.5 * P[P_RHO] * v_air * v_air * P[P_S]
    L, D = qS * CL, qS * (P[P_CD0] + seg[S_DCD0] + k * CL * CL)
    T = thrust(v_air, seg, P)
    cg, sg = math.cos(gamma), math.sin(gamma)
    m0 = qS * P[P_C] * cm0 + T * P[P_ZT]
    fz0 = T * math.sin(theta) + L * cg - D * sg - P[P_W] * P[P_COSPHI]
    m_d = qS * P[P_C] * cm_de
    fz_d = qS * cl_de * (cg - 2.0 * k * CL * sg)
    if seg[S_PHASE] == ROTATION:
        h, d = cg_offsets(theta, P)
        arm = d + seg[S_MU] * h
        den = m_d + arm * fz_d
        de = -(m0 + arm * fz0) / den if den > 0.0 else 0.0
        return de, tail_strike_offset(strut_extension(-(fz0 + fz_d * de), P), P)
    de = -m0 / m_d if m_d > 0.0 else 0.0
    return de, tail_strike_offset(P[P_STRUT], P)


@_inline
def rotation_command(t, y, seg, P, LP):
    """Elevator command of the closed-loop rotation technique (:class:`tocert.dynamics.pilot.RotationTechnique`).

    The static trim of :func:`rotation_trim` plus a PD loop on attitude and pitch rate, then an
    attitude / speed loop after lift-off ([Etkin1996] §8, [McRuer1974]); ``t`` is the time since VR.
    """
    theta, omega = y[4], y[5]
    kq, kt = LP[LR_KQ], LP[LR_KT]
    t_rot = seg[S_TROT]
    if math.isnan(t_rot):
        return rotation_pull(t, LP)
    trim, off = 0.0, 0.0
    if seg[S_PHASE] != GROUND:  # (back on the nose gear after a recontact: the plain PD loop, as the twin)
        trim, off = rotation_trim(y, seg, P)
    lim = LP[LR_THLIM] + off
    t_lof = seg[S_TLOF]
    bias = 0.0
    if math.isnan(t_lof):
        th_ref, q_ref = rotation_reference(t, t_rot, lim, LP)
    else:
        engine_out = seg[S_ENG] < P[P_NENG]
        th_g, q_g = rotation_reference(t_lof, t_rot, lim, LP)
        th_lof, q_lof = seg[S_TH0], seg[S_W0]
        tau = t - t_lof
        t_b = rotation_blend_time(th_lof, engine_out, LP)
        u = min(max(tau, 0.0) / t_b, 1.0)
        w, dw = u * u * u * (10.0 + u * (6.0 * u - 15.0)), 30.0 * u * u * (1.0 - u) ** 2 / t_b  # smoother step
        # the reference restarts from the lift-off attitude and rate; the error it had fades out
        # with the blend (δe steps only by the difference of the ground and air trims, RotationTechnique)
        bias = (1.0 - w) * (kq * (q_g - q_lof) + kt * (th_g - th_lof))
        v_t = LP[LR_VO] if engine_out else LP[LR_VA]
        th_t = LP[LR_THO] if engine_out else LP[LR_THA]
        vw = P[P_VW]
        ua = y[2] + vw
        v = math.sqrt(ua * ua + y[3] * y[3])
        i_v = (y[0] - seg[S_XLOF]) + (vw - v_t) * tau
        dth = min(max(LP[LR_KV] * (v - v_t) + LP[LR_KVI] * i_v, -SPEED_CORRECTION), SPEED_CORRECTION)
        th_air = max(th_t + dth, min(th_lof, th_t))  # never below the lift-off attitude
        th_ref = (1.0 - w) * th_lof + w * th_air
        h_gear = y[1] - (LP[LR_HC] * math.cos(theta) + LP[LR_DC] * math.sin(theta))
        th_ref = min(max(th_ref, 0.0), lim + max(h_gear, 0.0) / LP[LR_TAIL])
        q_ref = (1.0 - w) * q_lof + dw * (th_air - th_lof)
    de = trim + bias + kq * (q_ref - omega) + kt * (th_ref - theta)
    return min(max(de, LP[LR_DMIN]), LP[LR_DMAX])


@_inline
def law_inputs(t, y, seg, P, LP):
    """(δe [rad], attitude prescribed?, prescribed dω/dt [rad/s²]) at time ``t`` and state ``y`` in segment ``seg``."""
    if seg[S_ELEV] == 0.0:
        return 0.0, False, 0.0
    t_rel = t - seg[S_TVR]
    kind = LP[LP_KIND]
    if kind == LAW_ROTATION:
        if math.isinf(seg[S_TVR]):
            return 0.0, False, 0.0
        return rotation_command(t_rel, y, seg, P, LP), False, 0.0
    de = law_deflection(t_rel, seg, LP)
    if seg[S_PHASE] == AIR and kind in (LAW_TRIG, LAW_POLY) and not math.isnan(seg[S_TLOF]):
        tau = t_rel - seg[S_TLOF]
        if kind == LAW_TRIG:
            wd = trigonometric_pitch(tau, seg[S_TH0], seg[S_W0], LP[LP_SETTLE])[2]
        else:
            wd = polynomial_pitch(tau, seg[S_PA], seg[S_PB], seg[S_PC], seg[S_PD], seg[S_PE], LP[LP_SETTLE])[2]
        return de, True, wd
    return de, False, 0.0


@_jit
def law_next_breakpoint(t, seg, LP):
    """First kink of the law after ``t`` (absolute time [s]; ``inf`` if none), given the lift-off."""
    kind = LP[LP_KIND]
    best = math.inf
    if kind == LAW_NONE:
        return best
    if kind == LAW_ROTATION:
        t_vr, t_rot, t_lof = seg[S_TVR], seg[S_TROT], seg[S_TLOF]
        for k in range(8):
            b = math.inf
            if k == 0:
                b = LP[LP_RAMP]
            elif k == 7:
                b = t_rot + LP[LP_RAMP] if not math.isnan(t_rot) else math.inf
            elif k >= 5:
                b = LP[LR_TPULL] if k == 5 else LP[LR_TPULL2]
                if not b > 0.0:
                    b = math.inf
            elif not math.isnan(t_rot):
                if k <= 2:
                    band = rotation_band(LP)
                    b = rotation_limit_time(t_rot, -band if k == 1 else band, LP)
                elif not math.isnan(t_lof):
                    th_lof = seg[S_TH0]
                    b = t_lof + rotation_blend_time(th_lof, k == 4, LP)
            if t_vr + b > t + 1e-12 and t_vr + b < best:
                best = t_vr + b
        return best
    t_vr, t_lof = seg[S_TVR], seg[S_TLOF]
    rt = LP[LP_RAMP]
    n = 1
    b0, b1, b2 = rt, math.inf, math.inf
    if not math.isnan(t_lof):
        if kind == LAW_TWO_STAGE:
            t_a = t_lof + LP[LP_HOLD]
            d1 = ramp(LP[LP_DER], rt, t_a)
            b1, b2 = t_a, t_a + abs(LP[LP_FINAL] - d1) / LP[LP_SLOPE]
            n = 3
        elif kind in (LAW_TRIG, LAW_POLY):
            b1 = t_lof + LP[LP_SETTLE]
            n = 2
    for k in range(n):
        b = b0 if k == 0 else b1 if k == 1 else b2
        if t_vr + b > t + 1e-12 and t_vr + b < best:
            best = t_vr + b
    if kind == LAW_TABLE and not math.isnan(t_lof):
        ok = int(LP[LP_OK])
        for k in range(int(LP[LP_NKINK])):
            b = t_lof + LP[ok + k]
            if t_vr + b > t + 1e-12 and t_vr + b < best:
                best = t_vr + b
    return best


# ---------------------------------------------------------------------------------- forces
@_inline
def inverse_elevator(omega_dot, cm, cm_q, cm_de, qhat, v_air, seg, P):
    """Elevator deflection [rad] giving the pitch acceleration ``omega_dot`` (eq 3.19 [Bianchi-MSc]).

    .. math:: \\delta_e = \\frac{I_y\\dot\\Omega - T z_T - q S \\bar c\\,(C_M|_{\\delta_e=0}
              + C_{Mq}\\,\\bar c\\,\\Omega / 2V)}{q S \\bar c\\, C_{M\\delta_e}}

    (the pitch equation 2.18, 2.33 solved for δe, with the thrust moment).
    """
    qsc = 0.5 * P[P_RHO] * v_air * v_air * P[P_S] * P[P_C]
    if qsc <= 0.0 or cm_de == 0.0:
        raise ValueError("a prescribed pitch attitude needs CM_de != 0 and V > 0: use a deflection law instead")
    cm0 = cm + cm_q * qhat  # C_M at δe = 0 (eq 2.18)
    return (P[P_IY] * omega_dot - thrust(v_air, seg, P) * P[P_ZT] - qsc * cm0) / (qsc * cm_de)


@_inline
def _forces(t, y, seg, P, de, prescribed, omega_dot_p):
    """Aerodynamic and propulsive forces in runway axes (eqs 2.6, 2.17-2.18, 2.28-2.31 [Bianchi-MSc]).

    γ = atan(w / (u + V_w)) (eq 2.30), α = θ − γ (eq 2.31), and with the runway slope φ

    .. math::

        F_x = T\\cos\\theta - D\\cos\\gamma - L\\sin\\gamma - W\\sin\\phi \\qquad (2.28)

        F_z = T\\sin\\theta + L\\cos\\gamma - D\\sin\\gamma - W\\cos\\phi \\qquad (2.29)

    ``de`` is the law's command; with ``prescribed`` (attitude law in the air) δe comes from
    :func:`inverse_elevator` for the law's dω/dt ``omega_dot_p``.

    Returns
    -------
    (Fx, Fz, M, L, D, T, CL, CD, alpha, gamma, v_air, delta_e)
    """
    z, u, w, theta, omega = y[1], y[2], y[3], y[4], y[5]
    ua = u + P[P_VW]
    v_air = math.sqrt(ua * ua + w * w)
    gamma = math.atan2(w, ua) if v_air > 1e-9 else 0.0
    alpha = theta - gamma
    cl0, cm0, cl_de, cm_de, cl_q, cm_q, k = aero_coefficients(z, alpha, P)
    qhat = omega * P[P_C] / (2.0 * v_air) if v_air > 1e-3 else 0.0
    if prescribed and seg[S_PHASE] == AIR and seg[S_ELEV] != 0.0:  # θ(t) prescribed: eq 3.19
        de = inverse_elevator(omega_dot_p, cm0, cm_q, cm_de, qhat, v_air, seg, P)
    CL = cl0 + cl_q * qhat + cl_de * de + seg[S_DCL]  # eq 2.17
    CM = cm0 + cm_q * qhat + cm_de * de  # eq 2.18
    CD = P[P_CD0] + seg[S_DCD0] + k * CL * CL  # eq 2.6
    qS = 0.5 * P[P_RHO] * v_air * v_air * P[P_S]
    L, D = qS * CL, qS * CD
    T = thrust(v_air, seg, P)
    M = qS * P[P_C] * CM + T * P[P_ZT]
    cg, sg, ct, st = math.cos(gamma), math.sin(gamma), math.cos(theta), math.sin(theta)
    Fx = T * ct - D * cg - L * sg - P[P_W] * P[P_SINPHI]  # eq 2.28 (+ slope)
    Fz = T * st + L * cg - D * sg - P[P_W] * P[P_COSPHI]  # eq 2.29 (+ slope)
    return Fx, Fz, M, L, D, T, CL, CD, alpha, gamma, v_air, de


@_jit
def forces(t, y, seg, P, de, prescribed, omega_dot_p):
    """:func:`_forces` as one compiled function (events, outputs, the Python wrappers); the
    integrator's stages inline :func:`_forces` instead."""
    return _forces(t, y, seg, P, de, prescribed, omega_dot_p)


@_inline
def rotation_reaction(y, Fz, M, mu, P):
    """Pitch acceleration and main-gear reaction on the main gear, solved coupled (eqs 2.9, 2.25 [Bianchi-MSc]).

    .. math:: \\dot\\Omega = \\frac{M + (d + \\mu h)(m h \\Omega^2 + F_z)}{I_y + m d (d + \\mu h)}, \\qquad
              R_N = m(d\\,\\dot\\Omega - h\\,\\Omega^2) - F_z
    """
    theta, omega = y[4], y[5]
    h, d = cg_offsets(theta, P)
    m = P[P_M]
    arm = d + mu * h
    omega_dot = (M + arm * (m * h * omega * omega + Fz)) / (P[P_IY] + m * d * arm)
    rn = m * (d * omega_dot - h * omega * omega) - Fz  # eq 2.25
    return omega_dot, rn


@_inline
def nose_gear_reaction(Fz, M, mu, P):
    """Nose-gear reaction [N] with both gears on the runway at θ = 0 (fig 2.3 [Bianchi-MSc]).

    R_nose = [(d_c + μ h_c)(−F_z) − M] / (l_n + d_c); rotation starts when it reaches zero.
    """
    return ((P[P_DC] + mu * P[P_HC]) * (-Fz) - M) / (P[P_LN] + P[P_DC])


@_inline
def ground_friction_force(u, rn, M, seg, P):
    """Tyre friction force [N] on both gears at θ = 0, rolling or braking (eq 2.7 [Bianchi-MSc], FAR 25.109 [14CFR25]).

    μ is the segment's coefficient, capped by the FAR 25.109(c)(1) wet polynomial μ(u) when one
    is set. With unbraked nose wheels (μ_n) the pitch balance about the CG splits the reaction:

    .. math:: R_n = \\frac{(d_c + \\mu_m h_c) R_N - M}{l_n + d_c + h_c(\\mu_m - \\mu_n)}, \\quad 0 \\le R_n \\le R_N
    """
    mu = seg[S_MU]
    nb = int(seg[S_NBRAKE])
    if nb > 0:
        mu_c, p = 0.0, 1.0
        for k in range(nb):  # FAR 25.109(c)(1) polynomial in the ground speed
            mu_c += seg[S_BRAKE + k] * p
            p *= u
        if mu_c < mu:
            mu = mu_c if mu_c > 0.0 else 0.0
    mn = seg[S_MU_NOSE]
    if math.isnan(mn) or rn <= 0.0:
        return mu * rn
    hc, dc = P[P_HC], P[P_DC]
    r_nose = ((dc + mu * hc) * rn - M) / (P[P_LN] + dc + hc * (mu - mn))
    r_nose = min(max(r_nose, 0.0), rn)
    return mu * (rn - r_nose) + mn * r_nose


@_inline
def derivatives(y, seg, P, Fx, Fz, M, out):
    """dy/dt of the segment's phase from the forces (eqs 2.7, 2.9/2.25-2.26, 2.27-2.33 [Bianchi-MSc])."""
    u, w, omega = y[2], y[3], y[5]
    m = P[P_M]
    phase = seg[S_PHASE]
    if phase == AIR:
        out[0], out[1], out[2], out[3], out[4], out[5] = u, w, Fx / m, Fz / m, omega, M / P[P_IY]
        return
    mu = seg[S_MU]
    if phase == ROTATION:
        omega_dot, rn = rotation_reaction(y, Fz, M, mu, P)
        out[0], out[1], out[2], out[3], out[4], out[5] = u, w, (Fx - mu * rn) / m, (Fz + rn) / m, omega, omega_dot
        return
    rn = -Fz if Fz < 0.0 else 0.0
    f_friction = ground_friction_force(u, rn, M, seg, P)
    # friction opposes the motion; at standstill it cannot push the airplane backwards
    if u <= 0.0 and Fx - f_friction < 0.0:
        out[0] = out[1] = out[2] = out[3] = out[4] = out[5] = 0.0
        return
    out[0], out[1], out[2], out[3], out[4], out[5] = u, 0.0, (Fx - f_friction) / m, 0.0, 0.0, 0.0


@_inline
def _rhs(t, y, seg, W, L, out):
    de, pr, wd = law_inputs(t, y, seg, W, L)
    Fx, Fz, M, _L, _D, _T, _CL, _CD, _a, _g, _v, _de = _forces(t, y, seg, W, de, pr, wd)
    derivatives(y, seg, W, Fx, Fz, M, out)


@_jit
def rhs(t, y, seg, W, L, out):
    """State derivatives dy/dt into ``out`` (the law evaluated at ``t``)."""
    _rhs(t, y, seg, W, L, out)


@_jit
def rhs_with(t, y, seg, W, de, prescribed, omega_dot_p, out):
    """State derivatives with the elevator inputs given (laws evaluated by the caller)."""
    Fx, Fz, M, _L, _D, _T, _CL, _CD, _a, _g, _v, _de = forces(t, y, seg, W, de, prescribed, omega_dot_p)
    derivatives(y, seg, W, Fx, Fz, M, out)


@_inline
def normal_reaction_from(y, seg, P, Fz, M):
    """Total normal reaction of the runway [N] (0 in the air)."""
    phase = seg[S_PHASE]
    if phase == AIR:
        return 0.0
    if phase == ROTATION:
        return rotation_reaction(y, Fz, M, seg[S_MU], P)[1]
    return max(-Fz, 0.0)


@_jit
def outputs_with(t, y, seg, P, de, prescribed, omega_dot_p, row):
    """The trajectory columns (:data:`COLUMNS`) at one instant into ``row`` (SI)."""
    _Fx, Fz, M, L, D, T, CL, CD, alpha, gamma, v_air, de2 = forces(t, y, seg, P, de, prescribed, omega_dot_p)
    h, d = cg_offsets(y[4], P)
    rn = normal_reaction_from(y, seg, P, Fz, M)
    gear_height = y[1] - h
    row[0], row[1], row[2], row[3], row[4] = t, y[0], y[1], y[0] - d, gear_height
    row[5], row[6], row[7], row[8], row[9] = y[2], v_air, y[3], y[4], y[5]
    row[10], row[11], row[12], row[13], row[14] = alpha, gamma, de2, CL, CD
    row[15], row[16], row[17], row[18], row[19] = L, D, T, M, rn
    # vertical load factor: non-gravitational force normal to the runway over W
    row[20] = (Fz + P[P_W] * P[P_COSPHI]) / P[P_W]
    row[21] = y[3] / y[2] if y[2] > 1e-6 else 0.0
    # the strut extends as the main gear unloads (fully in the air): the body, and its tail point,
    # ride e above the rigid-gear position
    if seg[S_PHASE] == AIR:
        e = P[P_STRUT]
    elif seg[S_PHASE] == ROTATION:
        e = strut_extension(rn, P)
    else:
        e = strut_extension(rn * P[P_LN] / (P[P_LN] + P[P_DC]), P)
    row[22] = tail_height(gear_height + e, y[4], P)


@_jit
def outputs(t, y, seg, W, L, row):
    de, pr, wd = law_inputs(t, y, seg, W, L)
    outputs_with(t, y, seg, W, de, pr, wd, row)


# ================================================================================== events
@_jit
def event_value(code, t, y, seg, W, L, evp, scratch):
    """Value of event function ``code`` at (t, y); its zero (with direction) is the event."""
    P = W
    if code == E_ACC0:
        if y[2] > 0.0:
            rhs(t, y, seg, W, L, scratch)
            return scratch[2]
        return 1.0
    if code == E_PEAK:
        if y[2] > 0.0:
            rhs(t, y, seg, W, L, scratch)
            return scratch[2]
        return -1.0
    if code in (E_EF, E_VR, E_V1_V):
        return y[2] + P[P_VW] - evp[code]
    if code in (E_V1_T, E_ACTION):
        return t - evp[code]
    if code == E_STOP:
        return y[2]
    if code == E_NGR:
        return y[4] + 1e-9
    if code in (E_SCREEN, E_GRC, E_TS_A):
        gear_height = y[1] - cg_offsets(y[4], P)[0]
        if code == E_SCREEN:
            return gear_height - evp[code]
        if code == E_GRC:
            return gear_height + 1e-6
        return tail_height(gear_height + P[P_STRUT], y[4], P)  # in the air: strut extended
    # force-based events: nose-gear unload, lift-off on the ground or on the main gear
    de, pr, wd = law_inputs(t, y, seg, W, L)
    _Fx, Fz, M, _L, _D, _T, _CL, _CD, _a, _g, _v, _de = forces(t, y, seg, W, de, pr, wd)
    if code == E_ROT:
        return nose_gear_reaction(Fz, M, seg[S_MU], P)
    if code == E_LOF_G:
        return -Fz
    rn = rotation_reaction(y, Fz, M, seg[S_MU], P)[1]
    if code == E_TS_R:  # the tail-strike attitude at the strut extension under this main-gear load
        return y[4] - P[P_TS_PITCH] - tail_strike_offset(strut_extension(rn, P), P)
    return rn  # E_LOF_R


# ================================================================================== DOP853
@_jit
def _norm(x, scale):
    s = 0.0
    for i in range(x.size):
        v = x[i] / scale[i]
        s += v * v
    return math.sqrt(s) / math.sqrt(x.size)


@_jit
def _initial_step(t0, y0, t_bound, max_step, f0, rtol, atol, seg, W, L, y1, f1):
    """Initial step (Hairer, Nørsett & Wanner, §II.4 [Hairer1993]; SciPy ``select_initial_step``, order 7)."""
    n = y0.size
    interval_length = abs(t_bound - t0)
    if interval_length == 0.0:
        return 0.0
    s0 = 0.0
    s1 = 0.0
    for i in range(n):
        sc = atol + abs(y0[i]) * rtol
        s0 += (y0[i] / sc) ** 2
        s1 += (f0[i] / sc) ** 2
    d0, d1 = math.sqrt(s0) / math.sqrt(n), math.sqrt(s1) / math.sqrt(n)
    if d0 < 1e-5 or d1 < 1e-5:
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    h0 = min(h0, interval_length)
    for i in range(n):
        y1[i] = y0[i] + h0 * f0[i]
    rhs(t0 + h0, y1, seg, W, L, f1)
    s2 = 0.0
    for i in range(n):
        sc = atol + abs(y0[i]) * rtol
        s2 += ((f1[i] - f0[i]) / sc) ** 2
    d2 = math.sqrt(s2) / math.sqrt(n) / h0
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / 8.0)
    return min(100.0 * h0, h1, interval_length, max_step)


@_inline
def _stage_state(K, s, y, h, ytmp):
    """ytmp = y + (Σ_j<s A[s, j] K[j]) h."""
    for i in range(y.size):
        acc = 0.0
        for j in range(s):
            acc += K[j, i] * _A[s, j]
        ytmp[i] = y[i] + acc * h


@_jit
def _rk_step(t, y, h, K, seg, W, L, y_new, ytmp):
    """One DOP853 step (K[0] holds f(t, y)); y_new and K[12] = f(t + h, y_new)."""
    for s in range(1, _N_STAGES):
        _stage_state(K, s, y, h, ytmp)
        rhs(t + _C[s] * h, ytmp, seg, W, L, K[s])
    for i in range(y.size):
        acc = 0.0
        for j in range(_N_STAGES):
            acc += K[j, i] * _B[j]
        y_new[i] = y[i] + h * acc
    rhs(t + h, y_new, seg, W, L, K[_N_STAGES])


@_jit
def _error_norm(K, h, y, y_new, rtol, atol):
    """DOP853's error estimate: |h| ‖e5‖² / sqrt((‖e5‖² + 0.01 ‖e3‖²) n) [Hairer1993]."""
    n = y.size
    s5 = 0.0
    s3 = 0.0
    for i in range(n):
        sc = atol + max(abs(y[i]), abs(y_new[i])) * rtol
        e5 = 0.0
        e3 = 0.0
        for j in range(_N_STAGES + 1):
            e5 += K[j, i] * _E5[j]
            e3 += K[j, i] * _E3[j]
        e5 /= sc
        e3 /= sc
        s5 += e5 * e5
        s3 += e3 * e3
    n5 = math.sqrt(s5)
    n3 = math.sqrt(s3)
    e5n2 = n5 * n5
    e3n2 = n3 * n3
    if e5n2 == 0.0 and e3n2 == 0.0:
        return 0.0
    denom = e5n2 + 0.01 * e3n2
    return abs(h) * e5n2 / math.sqrt(denom * n)


@_jit
def _dense(K, t_old, h, y_old, y_new, seg, W, L, ytmp, F):
    """The 7th-degree dense-output coefficients F (7, n) of the last step (§II.6 [Hairer1993])."""
    n = y_old.size
    for s in range(_N_STAGES + 1, 16):
        _stage_state(K, s, y_old, h, ytmp)
        rhs(t_old + _C[s] * h, ytmp, seg, W, L, K[s])
    for i in range(n):
        dy = y_new[i] - y_old[i]
        f_old = K[0, i]
        F[0, i] = dy
        F[1, i] = h * f_old - dy
        F[2, i] = 2 * dy - h * (K[_N_STAGES, i] + f_old)
        for r in range(4):
            acc = 0.0
            for j in range(16):
                acc += _D[r, j] * K[j, i]
            F[3 + r, i] = h * acc


@_jit
def _dense_eval(F, t_old, h, y_old, t, out):
    """State at ``t`` from the dense output of one step."""
    x = (t - t_old) / h
    for i in range(y_old.size):
        v = 0.0
        for k in range(7):
            v += F[6 - k, i]
            if k % 2 == 0:
                v *= x
            else:
                v *= 1 - x
        out[i] = v + y_old[i]


@_jit
def _locate(code, ta, tb, xtol, F, t_old, h, y_old, seg, W, L, evp, ytmp, scratch):
    """Root of the event function on the step's dense output in [ta, tb] (Brent, as SciPy's ``brentq``)."""
    rtol = 4 * _EPS
    xpre, xcur = ta, tb
    _dense_eval(F, t_old, h, y_old, xpre, ytmp)
    fpre = event_value(code, xpre, ytmp, seg, W, L, evp, scratch)
    _dense_eval(F, t_old, h, y_old, xcur, ytmp)
    fcur = event_value(code, xcur, ytmp, seg, W, L, evp, scratch)
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    if (fpre < 0.0) == (fcur < 0.0):  # no sign change (cannot happen for an active event)
        return xcur
    xblk, fblk, spre, scur = 0.0, 0.0, 0.0, 0.0
    for _ in range(100):
        if fpre != 0.0 and fcur != 0.0 and (fpre < 0.0) != (fcur < 0.0):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)  # interpolate
            else:
                dpre = (fpre - fcur) / (xpre - xcur)  # extrapolate (inverse quadratic)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre, scur = scur, stry  # good short step
            else:
                spre, scur = sbis, sbis  # bisect
        else:
            spre, scur = sbis, sbis
        xpre, fpre = xcur, fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        _dense_eval(F, t_old, h, y_old, xcur, ytmp)
        fcur = event_value(code, xcur, ytmp, seg, W, L, evp, scratch)
    return xcur


@contextmanager
def objmode(**_types: str) -> Any:
    """Stand-in for ``numba.objmode`` when the kernel runs as plain Python (:func:`_compile_all`
    puts numba's in its place before compiling)."""
    yield


@_jit
def _clock():
    """The monotonic wall clock [s] (numba's object mode: a few microseconds, read every
    :data:`CLOCK_EVERY` steps)."""
    with objmode(now="float64"):
        now = time.monotonic()
    return now


@_jit
def _deadline(xs):
    """The wall-clock time at which a simulation started now runs out of its wall-time budget
    (``inf``: no budget)."""
    if xs[X_MAX_WALL] > 0.0:
        return _clock() + xs[X_MAX_WALL]
    return math.inf


@_inline
def _push_row(rows, nrow):
    """Room for one more row (the buffer doubles when full)."""
    if nrow >= rows.shape[0]:
        grown = np.empty((2 * rows.shape[0] + 16, rows.shape[1]))
        grown[:nrow] = rows[:nrow]
        return grown
    return rows


@_jit
def _segment(seg, t0, y0, t_bound, max_step, rtol, atol, codes, dirs, nev, evp, W, L, out_dt, rows, nrow, dbuf,
             budget, deadline):
    """Integrate one segment with DOP853 from (t0, y0) to ``t_bound`` or the first event.

    The step-size control and initial step are those of SciPy's DOP853; events are detected by
    a sign change of their function (with its direction) between accepted steps and located on
    the dense output (Brent to 4 ε); all events are terminal. Output samples on the grid
    ``k out_dt`` in (t0, t_last) are taken from the dense output (``out_dt`` ≤ 0: none); with
    a ``dbuf`` of more than one column every step's dense output is kept in it (rows: t_old, h,
    y_old, F). (No literal arguments at the call sites: numba would compile one copy per literal.)

    The simulation's budgets: the integration stops before a step once ``budget`` right-hand-side
    evaluations are spent, or when the wall clock (read every :data:`CLOCK_EVERY` steps) is past
    ``deadline`` (:func:`_deadline`; ``inf``: never).

    Returns
    -------
    (status, t_last, y_last, hit code or -1, rhs evaluations, rows, nrow, dbuf, nd); status 0:
    reached ``t_bound``, 1: event, -1: step size below the round-off limit, :data:`ST_EVALUATIONS`
    / :data:`ST_WALL`: a budget ran out at (t_last, y_last)
    """
    n = y0.size
    store_dense = dbuf.shape[1] > 1
    nd = 0
    K = np.empty((16, n))
    F = np.empty((7, n))
    ytmp = np.empty(n)
    scratch = np.empty(n)
    y = y0.copy()
    y_new = np.empty(n)
    t = t0
    nfev = 0
    rhs(t, y, seg, W, L, K[0])
    f = K[0].copy()
    nfev += 1
    h_abs = _initial_step(t0, y, t_bound, max_step, f, rtol, atol, seg, W, L, ytmp, scratch)
    nfev += 1
    g = np.empty(max(nev, 1))
    g_new = np.empty(max(nev, 1))
    for e in range(nev):
        g[e] = event_value(codes[e], t, y, seg, W, L, evp, scratch)
    sampling = out_dt > 0.0
    start = math.ceil(t0 / out_dt) * out_dt if sampling else 0.0
    grid_step = (start + out_dt) - start  # np.arange's increment
    i_grid = 0
    first_sample = nrow
    exponent = -1.0 / 8.0
    status = 0
    hit = -1
    t_last = t_bound
    y_last = y.copy()
    if t0 == t_bound:
        return 0, t0, y_last, -1, nfev, rows, nrow, dbuf, nd
    n_step = 0
    while True:
        if nfev >= budget:
            return ST_EVALUATIONS, t, y, -1, nfev, rows, nrow, dbuf, nd
        if n_step % CLOCK_EVERY == 0 and deadline < math.inf and _clock() > deadline:
            return ST_WALL, t, y, -1, nfev, rows, nrow, dbuf, nd
        n_step += 1
        min_step = 10 * abs(np.nextafter(t, math.inf) - t)
        if h_abs > max_step:
            h_abs = max_step
        elif h_abs < min_step:
            h_abs = min_step
        rejected = False
        while True:
            if h_abs < min_step:
                return -1, t, y, -1, nfev, rows, nrow, dbuf, nd
            t_new = t + h_abs
            if t_new - t_bound > 0:
                t_new = t_bound
            h = t_new - t
            h_abs = abs(h)
            K[0, :] = f
            _rk_step(t, y, h, K, seg, W, L, y_new, ytmp)
            nfev += _N_STAGES
            err = _error_norm(K, h, y, y_new, rtol, atol)
            if err < 1:
                if err == 0:
                    factor = _MAX_FACTOR
                else:
                    factor = min(_MAX_FACTOR, _SAFETY * err ** exponent)
                if rejected:
                    factor = min(1.0, factor)
                h_abs *= factor
                break
            h_abs *= max(_MIN_FACTOR, _SAFETY * err ** exponent)
            rejected = True
        t_old = t
        y_old = y.copy()
        t = t_new
        y[:] = y_new
        f[:] = K[_N_STAGES]
        finished = t - t_bound >= 0
        have_dense = False
        if store_dense:
            _dense(K, t_old, h, y_old, y, seg, W, L, ytmp, F)
            nfev += 3
            have_dense = True
            if nd >= dbuf.shape[0]:
                grown = np.empty((2 * dbuf.shape[0] + 16, dbuf.shape[1]))
                grown[:nd] = dbuf[:nd]
                dbuf = grown
            dbuf[nd, 0] = t_old
            dbuf[nd, 1] = h
            dbuf[nd, 2:2 + n] = y_old
            for k in range(7):
                dbuf[nd, 2 + n + k * n:2 + n + (k + 1) * n] = F[k]
            nd += 1
        # events: sign change over the step, located on the dense output
        if nev > 0:
            active_first = -1
            root_best = math.inf
            for e in range(nev):
                g_new[e] = event_value(codes[e], t, y, seg, W, L, evp, scratch)
                up = g[e] <= 0 and g_new[e] >= 0
                down = g[e] >= 0 and g_new[e] <= 0
                if (up and dirs[e] > 0) or (down and dirs[e] < 0) or ((up or down) and dirs[e] == 0):
                    if not have_dense:
                        _dense(K, t_old, h, y_old, y, seg, W, L, ytmp, F)
                        nfev += 3
                        have_dense = True
                    r = _locate(codes[e], t_old, t, 4 * _EPS, F, t_old, h, y_old, seg, W, L, evp, ytmp, scratch)
                    if r < root_best:
                        root_best = r
                        active_first = e
            if active_first >= 0:
                status = 1
                hit = codes[active_first]
                t_last = root_best
                _dense_eval(F, t_old, h, y_old, t_last, y_last)
            for e in range(nev):
                g[e] = g_new[e]
        if status == 0 and finished:
            t_last = t
            y_last[:] = y
        # output samples of this step
        if sampling:
            while True:
                tg = start + i_grid * grid_step
                if tg > t:
                    break
                if tg > t0:
                    if not have_dense:
                        _dense(K, t_old, h, y_old, y, seg, W, L, ytmp, F)
                        nfev += 3
                        have_dense = True
                    rows = _push_row(rows, nrow)
                    _dense_eval(F, t_old, h, y_old, tg, ytmp)
                    outputs(tg, ytmp, seg, W, L, rows[nrow])
                    rows[nrow, R_PHASE] = seg[S_PHASE]
                    rows[nrow, R_EVENT] = -1.0
                    nrow += 1
                i_grid += 1
        if status == 1 or finished:
            break
    if sampling:
        # np.arange(start, t_last, out_dt): exactly ceil((t_last - start) / out_dt) points
        n_keep = max(0, math.ceil((t_last - start) / out_dt))
        n_low = 0  # grid points at or before t0 (not sampled)
        while n_low < n_keep and start + n_low * grid_step <= t0:
            n_low += 1
        keep = first_sample + max(0, n_keep - n_low)
        # points of the grid past the last step end (round-off of the arange): extrapolate
        while nrow < keep:
            tg = start + (n_low + nrow - first_sample) * grid_step
            if not have_dense:
                _dense(K, t_old, h, y_old, y, seg, W, L, ytmp, F)
                nfev += 3
                have_dense = True
            rows = _push_row(rows, nrow)
            _dense_eval(F, t_old, h, y_old, tg, ytmp)
            outputs(tg, ytmp, seg, W, L, rows[nrow])
            rows[nrow, R_PHASE] = seg[S_PHASE]
            rows[nrow, R_EVENT] = -1.0
            nrow += 1
        nrow = min(nrow, keep)
    return status, t_last, y_last, hit, nfev, rows, nrow, dbuf, nd


# ================================================================================== drivers
@_inline
def _mark(rows, nrow, name, t, y, seg, W, L):
    rows = _push_row(rows, nrow)
    outputs(t, y, seg, W, L, rows[nrow])
    rows[nrow, R_PHASE] = seg[S_PHASE]
    rows[nrow, R_EVENT] = name
    return rows, nrow + 1


@_inline
def _new_segment(phase, engines, mu, elevator):
    seg = np.zeros(NSEG)
    seg[S_PHASE] = phase
    seg[S_TVR] = math.inf
    seg[S_ENG] = engines
    seg[S_MU] = mu
    seg[S_ELEV] = elevator
    seg[S_MU_NOSE] = math.nan
    seg[S_TLOF] = math.nan
    seg[S_TROT] = math.nan
    seg[S_XLOF] = math.nan
    return seg


@_jit
def _record_liftoff(t, y, seg, W, L, scratch):
    """The lift-off state and rate the elevator law sees (times since VR; eq 3.18 coefficients)."""
    rhs(t, y, seg, W, L, scratch)  # rate in the phase that lift-off ended
    seg[S_TLOF] = t - seg[S_TVR]
    seg[S_TH0], seg[S_W0], seg[S_WD0] = y[4], y[5], scratch[5]
    seg[S_XLOF] = y[0]
    if L[LP_KIND] == LAW_POLY:
        a, b, c, d, e = polynomial_pitch_coefficients(y[4], y[5], scratch[5], L[LP_SETTLE])
        seg[S_PA], seg[S_PB], seg[S_PC], seg[S_PD], seg[S_PE] = a, b, c, d, e


@_jit
def run_takeoff(W, L, proc, xs, has_start, t_start, y_start, rows):
    """A take-off from brake release to the screen height or to what stops it (phase chaining).

    ``ground`` → VR (the law starts) → nose gear unloads → ``rotation`` on the main gear →
    lift-off (R_N = 0) → ``air`` → screen height; engine failure at VEF; integration restarted
    at the law's kinks. Mirrors :class:`tocert.dynamics.simulate._Run` (the reference).

    Returns
    -------
    (outcome code, rhs evaluations, rows, number of rows); rows in order of recording
    """
    P, LP = W, L
    rtol, atol, t_max, out_dt = xs[X_RTOL], xs[X_ATOL], xs[X_TMAX], xs[X_DT]
    ground_step = xs[X_GROUND_STEP]
    deadline = _deadline(xs)
    nrow = 0
    n_rhs = 0
    seg = _new_segment(GROUND, P[P_NENG], P[P_MU_ROLL], 1.0)
    t = 0.0
    y = np.zeros(6)
    y[1] = P[P_HC]
    rows, nrow = _mark(rows, nrow, N_BRAKE_RELEASE, t, y, seg, W, L)
    failed = False
    has_vef = not math.isnan(proc[Q_VEF])
    evp = np.zeros(N_EVENTS)
    evp[E_EF] = proc[Q_VEF]
    evp[E_VR] = proc[Q_VR]
    evp[E_SCREEN] = proc[Q_SCREEN]
    codes = np.zeros(4, dtype=np.int64)
    dirs = np.zeros(4)
    scratch = np.empty(6)
    dbuf = np.empty((0, 1))
    if has_start:
        t = t_start
        y[:] = y_start
        rows, nrow = _mark(rows, nrow, N_ENGINE_FAILURE, t, y, seg, W, L)
        failed = True
        seg[S_ENG] -= proc[Q_FAILED]
        seg[S_DCD0] += proc[Q_FAILED] * proc[Q_WCD0]
    while True:
        t_end = t_max
        if not math.isinf(seg[S_TVR]):
            t_end = min(t_end, law_next_breakpoint(t, seg, LP))
        phase = seg[S_PHASE]
        nev = 0
        if phase == GROUND:
            codes[0], dirs[0] = E_ACC0, -1.0
            nev = 1
            if has_vef and not failed:
                codes[nev], dirs[nev] = E_EF, 1.0
                nev += 1
            if math.isinf(seg[S_TVR]):
                codes[nev], dirs[nev] = E_VR, 1.0
                nev += 1
            else:
                codes[nev], dirs[nev] = E_ROT, -1.0
                codes[nev + 1], dirs[nev + 1] = E_LOF_G, -1.0
                nev += 2
            max_step = ground_step
        elif phase == ROTATION:
            codes[0], dirs[0] = E_LOF_R, -1.0
            codes[1], dirs[1] = E_TS_R, 1.0
            codes[2], dirs[2] = E_NGR, -1.0
            nev = 3
            if has_vef and not failed:
                codes[3], dirs[3] = E_EF, 1.0
                nev = 4
            max_step = xs[X_MAX_STEP]
        else:
            codes[0], dirs[0] = E_SCREEN, 1.0
            codes[1], dirs[1] = E_GRC, -1.0
            codes[2], dirs[2] = E_TS_A, -1.0
            nev = 3
            max_step = xs[X_MAX_STEP]
        if phase == GROUND and math.isinf(seg[S_TVR]) and y[2] + P[P_VW] - evp[E_VR] >= 0.0:
            # a ground segment that starts at or above VR (a restart at VEF = VR): VR is now, not a
            # sign change that can no longer come
            hit = E_VR
        else:
            status, t, y, hit, nf, rows, nrow, dbuf, _nd = _segment(
                seg, t, y, t_end, max_step, rtol, atol, codes, dirs, nev, evp, W, L, out_dt, rows, nrow, dbuf,
                xs[X_MAX_EVAL] - n_rhs, deadline)
            n_rhs += nf
            if status < 0:
                return O_FAILED, n_rhs, rows, nrow
            if status == ST_EVALUATIONS:
                return O_EVALUATIONS, n_rhs, rows, nrow
            if status == ST_WALL:
                return O_WALL, n_rhs, rows, nrow
        if hit < 0:
            if t >= t_max - 1e-9:
                if phase == GROUND:
                    return (O_VR_NOT_REACHED if math.isinf(seg[S_TVR]) else O_NO_ROTATION), n_rhs, rows, nrow
                if phase == ROTATION:
                    return O_NO_LIFTOFF, n_rhs, rows, nrow
                return O_TIMEOUT, n_rhs, rows, nrow
            continue  # elevator breakpoint
        name = EVENT_NAME[hit]
        rows, nrow = _mark(rows, nrow, name, t, y, seg, W, L)
        if not math.isinf(seg[S_TVR]) and name == N_LIFTOFF:
            _record_liftoff(t, y, seg, W, L, scratch)
        if name == N_ENGINE_FAILURE:
            failed = True
            seg = seg.copy()
            seg[S_ENG] -= proc[Q_FAILED]
            seg[S_DCD0] += proc[Q_FAILED] * proc[Q_WCD0]
        elif name == N_VR:
            seg = seg.copy()
            seg[S_TVR] = t
            de, pr, wd = law_inputs(t, y, seg, W, L)
            _Fx, Fz, M, _L, _D, _T, _CL, _CD, _a, _g, _v, _de = forces(t, y, seg, W, de, pr, wd)
            if nose_gear_reaction(Fz, M, seg[S_MU], P) <= 0.0:
                rows, nrow = _mark(rows, nrow, N_ROTATION_START, t, y, seg, W, L)
                seg[S_PHASE] = ROTATION
                seg[S_TROT] = 0.0
        elif name == N_ROTATION_START:
            seg = seg.copy()
            seg[S_PHASE] = ROTATION
            seg[S_TROT] = t - seg[S_TVR]
        elif name == N_NOSE_RECONTACT:
            y = y.copy()
            y[4] = y[5] = y[3] = 0.0
            y[1] = P[P_HC]
            seg = seg.copy()
            seg[S_PHASE] = GROUND
        elif name == N_LIFTOFF:
            seg = seg.copy()
            seg[S_PHASE] = AIR
        elif name == N_ACC_ZERO:
            return O_VR_NOT_REACHED, n_rhs, rows, nrow
        elif name == N_SCREEN:
            return O_COMPLETED, n_rhs, rows, nrow
        elif name == N_TAIL_STRIKE:
            return O_TAIL_STRIKE, n_rhs, rows, nrow
        else:
            return O_GROUND_RECONTACT, n_rhs, rows, nrow


@_jit
def _act(action, seg, tp):
    """A pilot action of the rejected take-off on the segment (FAR 25.109 [14CFR25], AMC 25.101(h)(3) [CS25])."""
    if action == A_THROTTLES:
        n = seg[S_ENG]
        seg[S_ENG] = 0.0
        seg[S_IDLE] = seg[S_IDLE] + n
        seg[S_IDLE_FRAC] = tp[T_IDLE]
    elif action == A_BRAKES:
        seg[S_MU] = tp[T_MU_B]
        nb = int(tp[T_NBRAKE])
        seg[S_NBRAKE] = nb
        for k in range(nb):
            seg[S_BRAKE + k] = tp[T_BRAKE + k]
        seg[S_MU_NOSE] = tp[T_MU_NOSE]
    elif action == A_SPOILERS:
        seg[S_DCD0] = seg[S_DCD0] + tp[T_SPOILER_CD0]
        seg[S_DCL] = seg[S_DCL] + tp[T_LIFT_DUMP]
    else:  # reverse: operating engines move from idle to reverse (FAR 25.109(f)(2), wet runways only)
        if seg[S_ENG] > 0.0:  # the throttles first (no recursion: numba's cache cannot hold it)
            n = seg[S_ENG]
            seg[S_ENG] = 0.0
            seg[S_IDLE] = seg[S_IDLE] + n
            seg[S_IDLE_FRAC] = tp[T_IDLE]
        seg[S_IDLE_FRAC] = -tp[T_REVERSE]


@_jit
def run_stop(W, L, tp, act_codes, act_delays, xs, has_start, t_start, y_start, rows):
    """A rejected take-off: ground roll, optional engine failure, V1, the pilot actions, full stop.

    Mirrors :class:`tocert.dynamics.simulate._StopRun` (the reference). Returns (outcome code,
    rhs evaluations, t_V1, rows, number of rows).
    """
    P = W
    rtol, atol, t_max = xs[X_RTOL], xs[X_ATOL], xs[X_TMAX]
    out_dt = xs[X_DT] if tp[T_KEEP] != 0.0 else 0.0
    ground_step = xs[X_GROUND_STEP]
    deadline = _deadline(xs)
    nrow = 0
    n_rhs = 0
    seg = _new_segment(GROUND, P[P_NENG], P[P_MU_ROLL], 0.0)
    t = 0.0
    y = np.zeros(6)
    y[1] = P[P_HC]
    rows, nrow = _mark(rows, nrow, N_BRAKE_RELEASE, t, y, seg, W, L)
    has_vef = not math.isnan(tp[T_VEF])
    failed = False
    peak_marked = False
    t_v1 = math.nan
    t_ef = math.nan
    n_act = act_codes.size
    done = np.zeros(max(n_act, 1), dtype=np.bool_)
    evp = np.zeros(N_EVENTS)
    evp[E_EF] = tp[T_VEF]
    evp[E_V1_V] = tp[T_V1]
    codes = np.zeros(4, dtype=np.int64)
    dirs = np.zeros(4)
    dbuf = np.empty((0, 1))
    go_v1 = False
    if has_start:
        t = t_start
        y[:] = y_start
        if has_vef:
            rows, nrow = _mark(rows, nrow, N_ENGINE_FAILURE, t, y, seg, W, L)
            failed = True
            t_ef = t
            seg[S_ENG] -= tp[T_FAILED]
            seg[S_DCD0] += tp[T_FAILED] * tp[T_WCD0]
            go_v1 = tp[T_RECOG] <= 0.0
        else:
            go_v1 = True
    while True:
        if go_v1:
            go_v1 = False
            t_v1 = t
            rows, nrow = _mark(rows, nrow, N_V1, t, y, seg, W, L)
            if tp[T_UNTIL_V1] != 0.0:
                return O_AT_V1, n_rhs, t_v1, rows, nrow
            for k in range(n_act):  # actions due at V1
                if not done[k] and t_v1 + act_delays[k] <= t + 1e-9:
                    done[k] = True
                    seg = seg.copy()
                    _act(act_codes[k], seg, tp)
                    rows, nrow = _mark(rows, nrow, N_THROTTLES + act_codes[k], t, y, seg, W, L)
        nev = 0
        if math.isnan(t_v1):
            codes[0], dirs[0] = E_ACC0, -1.0
            nev = 1
            if has_vef and not failed:
                codes[1], dirs[1] = E_EF, 1.0
            elif has_vef:
                evp[E_V1_T] = t_ef + tp[T_RECOG]
                codes[1], dirs[1] = E_V1_T, 1.0
            else:
                codes[1], dirs[1] = E_V1_V, 1.0
            nev = 2
        else:
            for k in range(n_act):
                if not done[k]:
                    evp[E_ACTION] = t_v1 + act_delays[k]
                    codes[nev], dirs[nev] = E_ACTION, 1.0
                    nev += 1
                    break
            if not peak_marked:
                codes[nev], dirs[nev] = E_PEAK, -1.0
                nev += 1
            codes[nev], dirs[nev] = E_STOP, -1.0
            nev += 1
        status, t, y, hit, nf, rows, nrow, dbuf, _nd = _segment(
            seg, t, y, t_max, ground_step, rtol, atol, codes, dirs, nev, evp, W, L, out_dt, rows, nrow, dbuf,
            xs[X_MAX_EVAL] - n_rhs, deadline)
        n_rhs += nf
        if status < 0:
            return O_FAILED, n_rhs, t_v1, rows, nrow
        if status == ST_EVALUATIONS:
            return O_STOP_EVALUATIONS, n_rhs, t_v1, rows, nrow
        if status == ST_WALL:
            return O_STOP_WALL, n_rhs, t_v1, rows, nrow
        if hit < 0:
            return O_STOP_TIMEOUT, n_rhs, t_v1, rows, nrow
        if hit == E_ACC0:
            rows, nrow = _mark(rows, nrow, N_ACC_ZERO, t, y, seg, W, L)
            return O_VEF_NOT_REACHED, n_rhs, t_v1, rows, nrow
        if hit == E_EF:
            rows, nrow = _mark(rows, nrow, N_ENGINE_FAILURE, t, y, seg, W, L)
            failed = True
            t_ef = t
            seg = seg.copy()
            seg[S_ENG] -= tp[T_FAILED]
            seg[S_DCD0] += tp[T_FAILED] * tp[T_WCD0]
            go_v1 = tp[T_RECOG] <= 0.0
        elif hit in (E_V1_T, E_V1_V):
            go_v1 = True
        elif hit == E_ACTION:
            for k in range(n_act):
                if not done[k] and t_v1 + act_delays[k] <= t + 1e-9:
                    done[k] = True
                    seg = seg.copy()
                    _act(act_codes[k], seg, tp)
                    rows, nrow = _mark(rows, nrow, N_THROTTLES + act_codes[k], t, y, seg, W, L)
        elif hit == E_PEAK:
            rows, nrow = _mark(rows, nrow, N_PEAK, t, y, seg, W, L)
            peak_marked = True
        else:  # E_STOP
            rows, nrow = _mark(rows, nrow, N_STOP, t, y, seg, W, L)
            return O_STOPPED, n_rhs, t_v1, rows, nrow


@_jit
def run_prefix(W, L, vr_tas, xs):
    """The all-engines ground roll from brake release to VR with every step's dense output kept.

    Returns (status, reached VR, t_end, y_end, rhs evaluations, dense buffer, number of steps);
    status as :func:`_segment`'s (a budget that ran out: :data:`ST_EVALUATIONS`, :data:`ST_WALL`).
    """
    P = W
    seg = _new_segment(GROUND, P[P_NENG], P[P_MU_ROLL], 1.0)
    y = np.zeros(6)
    y[1] = P[P_HC]
    evp = np.zeros(N_EVENTS)
    evp[E_VR] = vr_tas
    codes = np.array([E_VR, E_ACC0], dtype=np.int64)
    dirs = np.array([1.0, -1.0])
    rows = np.empty((0, NCOL))
    dbuf = np.empty((64, 2 + 8 * 6))
    status, t, y_end, hit, nf, rows, _nrow, dbuf, nd = _segment(
        seg, 0.0, y, xs[X_TMAX], xs[X_GROUND_STEP], xs[X_RTOL], xs[X_ATOL], codes, dirs, codes.size, evp, W, L, 0.0,
        rows, rows.shape[0], dbuf, xs[X_MAX_EVAL], _deadline(xs))
    return status, hit == E_VR, t, y_end, nf, dbuf, nd


@_jit
def prefix_eval(dbuf, nd, t_last, t, out):
    """State at ``t`` from the stored dense output of the prefix (the step holding ``t``)."""
    n = out.size
    # OdeSolution: the step whose [t_old, t_end] holds t, the earlier one at a boundary
    k = 0
    while k + 1 < nd and dbuf[k + 1, 0] < t:
        k += 1
    t_old, h = dbuf[k, 0], dbuf[k, 1]
    x = (t - t_old) / h
    for i in range(n):
        v = 0.0
        for kk in range(7):
            v += dbuf[k, 2 + n + (6 - kk) * n + i]
            if kk % 2 == 0:
                v *= x
            else:
                v *= 1 - x
        out[i] = v + dbuf[k, 2 + i]


@_jit
def prefix_time_at_speed(dbuf, nd, t_last, target, xtol):
    """Time where the ground speed u(t) of the prefix equals ``target`` [m/s] (Brent, as ``brentq``)."""
    rtol = 4 * _EPS
    out = np.empty(6)
    xpre, xcur = 0.0, t_last
    prefix_eval(dbuf, nd, t_last, xpre, out)
    fpre = out[2] - target
    prefix_eval(dbuf, nd, t_last, xcur, out)
    fcur = out[2] - target
    if fpre == 0.0:
        return xpre
    if fcur == 0.0:
        return xcur
    xblk, fblk, spre, scur = 0.0, 0.0, 0.0, 0.0
    for _ in range(100):
        if fpre != 0.0 and fcur != 0.0 and (fpre < 0.0) != (fcur < 0.0):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0.0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre, scur = sbis, sbis
        else:
            spre, scur = sbis, sbis
        xpre, fpre = xcur, fcur
        if abs(scur) > delta:
            xcur += scur
        else:
            xcur += delta if sbis > 0 else -delta
        prefix_eval(dbuf, nd, t_last, xcur, out)
        fcur = out[2] - target
    return xcur
