"""The gas-bearing spindle of Waumans, Peirs, Al-Bender and Reynaerts (2011) (seed 002):
the wave bearing of Table 2, the rotor of section 4.1, the bush and O-ring support and the
squeeze-film damper of section 4.3, and the support settings of Table 3 with the measured
threshold speeds and whirl frequencies.

The model predicts the onset of instability for each row of Table 3 with no O-ring
damping (the paper calls it unknown); :func:`fit_damping`, :func:`fit_stiffness` and
:func:`stable_window` are FITS to the measurements, labelled as such and never fed back into
the prediction. ``stabkit.validation.studies.table3`` renders the comparison into
docs/validation.md and ``stabkit.validation.waumans`` holds the Table 3 cases.

Choices the paper leaves open (all made here, in this module only)
------------------------------------------------------------------
* **Bearing.** Table 2's wave bore (L = D = 6 mm, c = 10 um, a_w = 5 um, three waves, 36 deg
  relief grooves ending at the largest film: ``groove_position = 1``, the reading with which
  the solver reproduces the paper's k_ii and k_ij of section 3.2), air at 20 C and
  101.325 kPa, the default grid.
* **Journal centred.** No load is given; the rotor weight (33 mN per bearing) is neglected.
* **Rotor.** Half the 6.67 g rotor on each bearing (the cylindrical mode of a symmetric
  rigid rotor); the conical mode is checked with the bearing half-spans :data:`SPANS`.
* **Support stiffness.** Table 3's k_e (static estimates, note a), isotropic and frequency
  independent.
* **Support damping.** The damper of section 4.3 by the finite-length Reynolds solution
  (:meth:`~stabkit.support.SqueezeFilmDamper.damping`), full uncavitated film, centred; the
  paper's 0.78 N s/m for 1 cSt equals the short-damper closed form instead.
* **Oils.** Silicone oils at their nominal viscosity, density by log-linear interpolation
  of :data:`~stabkit.fluids.SILICONE_GRADES` (:func:`silicone_density`); "no oil" is an
  air-filled damper.
* **O-ring damping.** Zero in the prediction.
* **Threshold.** Onset searched from 20 000 to 600 000 rpm (Table 3's test range) from
  :data:`POINTS` log-spaced speeds refined by Brent's method.

References
----------
.. [1] T. Waumans, J. Peirs, F. Al-Bender, D. Reynaerts, "Aerodynamic journal bearing with
   a flexible, damped support operating at 7.2 million DN", J. Micromech. Microeng. 21
   (2011) 104014, sections 3.2, 4.1, 4.3, 4.4 and Tables 2 and 3.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from ..bearing import DEFAULT_GRID, JournalBearing
from ..film.geometry import BearingGeometry
from ..fluids import SILICONE_GRADES, Gas, Oil
from ..rigid_modes import RigidRotorSystem
from ..rotor import RigidRotor
from ..speed import SpeedDependentSystem
from ..stability import damping_ratio
from ..support import SqueezeFilmDamper

__all__ = ["AMBIENT_PRESSURE", "BUSH_MASS", "C_GRID", "DAMPER", "HI_RPM", "LO_RPM",
           "MASS_PER_BEARING", "MINERAL_DENSITY", "PAPER_C1CST", "PAPER_K500", "PAPER_KII",
           "POINTS",
           "ROTOR_MASS", "RPM", "SPANS", "SPEED_KII", "TABLE3", "WAVE", "AtSpeed",
           "DampingFit", "Row", "Spindle", "Window", "bearing", "fit_damping",
           "fit_stiffness", "oil_label", "optimal_damping", "roots_in_grid",
           "silicone_density", "stable_window", "two_bearing", "wave_geometry"]

RPM = np.pi / 30                 # rad/s per rpm
LO_RPM, HI_RPM = 20_000.0, 600_000.0   # search range; Table 3's test range ends at 600 000
POINTS = 16                      # log-spaced starting grid of each threshold search
ROTOR_MASS = 6.67e-3             # section 4.1 [kg]
MASS_PER_BEARING = ROTOR_MASS / 2
BUSH_MASS = 0.74e-3              # Table 3 caption [kg]
DAMPER = (3.8e-3, 4.3e-3, 100e-6)    # section 4.3: radius, length, radial clearance [m]
MINERAL_DENSITY = 870.0          # assumed density of a mineral oil [kg/m^3]
SPEED_KII = 150_000.0            # section 4.3: k_ii = 0.17 N/um at 150 000 rpm
PAPER_KII = 0.17e6
PAPER_K500 = (0.472e6, 0.077e6)  # section 3.2: k_ii, k_ij at 500 000 rpm, nu = omega/2 [N/m]
PAPER_C1CST = 0.78               # section 4.3: damper with 1 cSt oil [N s/m]
SPANS = (12e-3, 7.5e-3)          # assumed bearing half-spans a for the conical-mode check [m]
AMBIENT_PRESSURE = 101325.0      # [Pa]

#: Table 2: length, diameter, clearance (mean film of the centred journal), wave amplitude
#: [m], waves, relief-groove width [rad].
WAVE = dict(length=6e-3, diameter=6e-3, clearance=10e-6, amplitude=5e-6, waves=3,
            groove_width=np.radians(36.0))

#: Table 3: (k_e [N/um], oil [cSt] or None, threshold [rpm] or None, whirl [Hz] or None);
#: None for "no oil" and for "-" (no subsynchronous whirl up to 600 000 rpm).
TABLE3 = [
    (0.04, None, None, None), (0.04, 10, None, None), (0.04, 22, None, None),
    (0.14, None, 120_540, 815), (0.14, 1, 136_320, 870), (0.14, 5.3, 145_200, 887),
    (0.14, 22, None, None), (0.14, 32, 169_560, 1000),
    (0.38, None, 138_000, 922), (0.38, 5.3, 144_300, 942), (0.38, 22, 150_000, 970),
    (0.38, 32, 151_200, 990), (0.38, 150, 133_800, 927),
]


def wave_geometry(groove_position: float = 1.0,
                  clearance: float = WAVE["clearance"]) -> BearingGeometry:
    """Table 2's wave bore with its grooves at ``groove_position`` (1: each groove ends at
    the largest film) and the mean clearance ``clearance`` [m]."""
    w = WAVE
    return BearingGeometry.wave(w["length"], w["diameter"], clearance, w["amplitude"],
                                waves=w["waves"], groove_width=w["groove_width"],
                                groove_position=groove_position)


def bearing(grid: tuple[int, int] = DEFAULT_GRID) -> JournalBearing:
    """The spindle's air bearing: :func:`wave_geometry`, air at 20 C, 101.325 kPa."""
    return JournalBearing(wave_geometry(), Gas.air(), grid=grid,
                          ambient_pressure=AMBIENT_PRESSURE)


def silicone_density(cst: float) -> float:
    """Density of a silicone oil of ``cst`` [cSt]: log-linear in viscosity between the grades
    of :data:`stabkit.fluids.SILICONE_GRADES` [kg/m^3]."""
    grades = np.array(sorted(SILICONE_GRADES))
    rho = np.array([SILICONE_GRADES[g] for g in grades])
    return float(np.interp(np.log(cst), np.log(grades), rho))


def oil_label(cst: float | None) -> str:
    """``"no oil"`` or ``"22 cSt"``."""
    return "no oil" if cst is None else f"{cst:g} cSt"


@dataclass
class Row:
    """One row of Table 3 with the support damping of its oil.

    Attributes
    ----------
    k_e : float
        Support stiffness [N/m].
    cst : float or None
        Damper oil [cSt]; None for no oil (an air-filled damper).
    measured, measured_hz : float or None
        Measured threshold [rpm] and whirl frequency [Hz]; None for no whirl up to
        600 000 rpm.
    oil : Oil or None
        The assumed oil (None for air).
    c_e : float
        Damper damping, finite-length Reynolds solution [N s/m].
    c_short : float
        Damper damping, short-damper closed form [N s/m].
    prediction : ThresholdSpeed or None
        The predicted onset, once computed.
    """

    k_e: float
    cst: float | None
    measured: float | None
    measured_hz: float | None
    oil: Oil | None
    c_e: float
    c_short: float
    prediction: object = None

    @property
    def label(self) -> str:
        """``"0.14 N/um with 22 cSt"``."""
        return f"{self.k_e / 1e6:g} N/um with {oil_label(self.cst)}"


class Spindle:
    """The spindle's bearing with the rotor, bush and damper of the paper; the gas-film
    cache is shared by every system it builds (one film solve per speed)."""

    def __init__(self) -> None:
        self.bearing = bearing()
        self.base = SpeedDependentSystem(self.bearing, MASS_PER_BEARING, BUSH_MASS, 0.14e6,
                                         0.0, eccentricity=(0.0, 0.0))
        ref = Oil.silicone(1)
        sfd = SqueezeFilmDamper(*DAMPER, ref)
        self.sfd_ref = sfd
        self.per_mu = sfd.damping() / ref.viscosity            # [N s/m per Pa s]
        self.per_mu_short = sfd.short_damping() / ref.viscosity
        self.per_mu_exact = sfd.finite_damping() / ref.viscosity
        self.air = Gas.air()
        self.c_air = self.per_mu * self.air.viscosity

    @property
    def cache(self):
        """The shared film cache of the speed-dependent systems."""
        return self.base.cache

    def system(self, k: float, c: float, bush: float = BUSH_MASS) -> SpeedDependentSystem:
        """Rotor, film, bush of mass ``bush`` [kg] and support (k [N/m], c [N s/m])."""
        if bush == BUSH_MASS:
            return self.base.with_support(k, c)
        return SpeedDependentSystem(self.bearing, MASS_PER_BEARING, bush, k, c,
                                    eccentricity=(0.0, 0.0), cache=self.cache)

    def rigid(self) -> SpeedDependentSystem:
        """The rotor on its film with no bush (a rigid mount)."""
        return SpeedDependentSystem(self.bearing, MASS_PER_BEARING,
                                    eccentricity=(0.0, 0.0), cache=self.cache)

    @staticmethod
    def growth(system, w: float) -> float:
        """Largest real part of the poles at speed w [rad/s] (as threshold_speed uses)."""
        return float(np.max(np.linalg.eigvals(np.asarray(system.at(w).model().A)).real))

    @staticmethod
    def threshold(system, hi_rpm: float = HI_RPM, points: int = POINTS):
        """Onset of instability of ``system`` from 20 000 rpm to ``hi_rpm`` [rpm]."""
        return system.threshold((LO_RPM * RPM, hi_rpm * RPM), points=points)

    def rows(self) -> list[Row]:
        """The rows of :data:`TABLE3` with their oils and damper damping."""
        out = []
        for k, cst, meas, hz in TABLE3:
            if cst is None:
                oil, mu = None, self.air.viscosity
            else:
                oil = Oil.from_kinematic(cst * 1e-6, silicone_density(cst), f"{cst:g} cSt")
                mu = oil.viscosity
            out.append(Row(k * 1e6, cst, meas, hz, oil, self.per_mu * mu,
                           self.per_mu_short * mu))
        return out


def roots_in_grid(f, grid) -> list[tuple[float, int]]:
    """Roots of f on a grid of parameter values, by Brent's method in each sign change;
    with the sign of f to the left (+1: f falls through zero)."""
    vals = [f(x) for x in grid]
    out = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:], strict=True):
        if fa == 0.0:
            out.append((float(a), 1))
        elif fa * fb < 0:
            out.append((float(brentq(f, a, b, xtol=1e-12, rtol=1e-10)), 1 if fa > 0 else -1))
    return out


C_GRID = np.concatenate([[0.0], np.geomspace(1e-3, 3e4, 60)])
WINDOW_SPEEDS = np.geomspace(LO_RPM, HI_RPM, 40) * RPM   # for "stable over the range"


@dataclass
class Window:
    """Support damping for which the model is stable from 20 000 to 600 000 rpm.

    Attributes
    ----------
    k_e : float
        Support stiffness [N/m].
    low, high : float
        Ends of the window [N s/m].
    checked : bool
        Threshold searches just inside both ends found no onset.
    nose : ThresholdSpeed
        The onset just below ``low``: the highest under-damped onset.
    """

    k_e: float
    low: float
    high: float
    checked: bool
    nose: object


def stable_window(sp: Spindle, k: float) -> Window:
    """Ends of the stable window in the support damping: roots (Brent) of the largest growth
    rate over the speed range (the best of 40 log-spaced speeds, refined by a bounded
    golden-section search between its neighbours), started from the roots of the growth
    rate at 600 000 rpm; each end checked by a threshold search on another speed grid (24)."""
    from scipy.optimize import minimize_scalar

    def F(c):
        s = sp.system(k, c)
        g = [sp.growth(s, w) for w in WINDOW_SPEEDS]
        i = int(np.argmax(g))
        lo, hi = np.log(WINDOW_SPEEDS[max(i - 1, 0)]), np.log(WINDOW_SPEEDS[min(i + 1, len(g) - 1)])
        peak = minimize_scalar(lambda x: -sp.growth(s, float(np.exp(x))), bounds=(lo, hi),
                               method="bounded", options={"xatol": 1e-4})
        return max(g[i], -float(peak.fun))

    def g(c):
        return sp.growth(sp.system(k, c), HI_RPM * RPM)

    at_top = roots_in_grid(g, C_GRID)
    ends = []
    for side, step in ((1, 1.25), (-1, 1 / 1.25)):
        c = [x for x, s in at_top if s == side][0 if side > 0 else -1]
        prev = c
        for _ in range(60):
            if F(c) < 0:
                break
            prev, c = c, c * step
        a, b = sorted((prev, c))
        ends.append(float(brentq(F, a, b, xtol=1e-12, rtol=1e-8)) if a != b else c)
    low, high = ends
    checked = all(sp.threshold(sp.system(k, c), points=24).stable_range
                  for c in (low * 1.001, high * 0.999))
    nose = sp.threshold(sp.system(k, low * (1 - 1e-4)))
    return Window(k, low, high, checked, nose)


@dataclass
class DampingFit:
    """Total support damping that puts the onset at a row's measured threshold (a FIT).

    Attributes
    ----------
    row : Row
    roots : list of (float, int)
        (c_e + c_o [N s/m], +1 on the under-damped / -1 on the over-damped branch).
    checks : list of ThresholdSpeed
        The threshold search with each root.
    """

    row: Row
    roots: list
    checks: list

    def valid(self) -> list[tuple[float, int, object]]:
        """Roots whose onset is the measured threshold (not a later crossing)."""
        m = self.row.measured
        return [(c, s, ch) for (c, s), ch in zip(self.roots, self.checks, strict=True)
                if not ch.stable_range and abs(ch.speed / RPM / m - 1) < 1e-4]

    def under(self):
        """The under-damped valid root, or None."""
        v = [x for x in self.valid() if x[1] > 0]
        return v[0] if v else None

    def over(self):
        """The over-damped valid root, or None."""
        v = [x for x in self.valid() if x[1] < 0]
        return v[0] if v else None


def fit_damping(sp: Spindle, row: Row) -> DampingFit:
    """Total support damping c_e + c_o at which the onset falls at the measured threshold:
    roots (Brent) of the growth rate at that speed in the damping, each checked by a full
    threshold search (the fitted onset must be the first one, not a later crossing)."""
    w = row.measured * RPM

    def g(c):
        return sp.growth(sp.system(row.k_e, c), w)

    roots = roots_in_grid(g, C_GRID)
    return DampingFit(row, roots, [sp.threshold(sp.system(row.k_e, c)) for c, _ in roots])


def fit_stiffness(sp: Spindle, row: Row) -> list[tuple[float, object]]:
    """Factors f on the support stiffness (c_o = 0) at which the onset falls at the measured
    threshold, checked by a full threshold search."""
    w = row.measured * RPM

    def g(f):
        return sp.growth(sp.system(f * row.k_e, row.c_e), w)

    out = []
    for f, _ in roots_in_grid(g, np.geomspace(0.25, 20, 40)):
        ch = sp.threshold(sp.system(f * row.k_e, row.c_e))
        if not ch.stable_range and abs(ch.speed / RPM / row.measured - 1) < 1e-4:
            out.append((f, ch))
    return out


def optimal_damping(sp: Spindle, k_e: float, speed_rpm: float) -> tuple[float, float]:
    """Support damping that maximises the least-stable damping ratio at one speed:
    (c_opt [N s/m], zeta there)."""
    w = speed_rpm * RPM

    def zeta(logc):
        A = np.asarray(sp.system(k_e, 10 ** logc).at(w).model().A)
        return float(damping_ratio(np.linalg.eigvals(A)).min())

    grid = np.linspace(-2, 4, 61)
    z = [zeta(x) for x in grid]
    i = int(np.argmax(z))
    res = minimize_scalar(lambda x: -zeta(x), bounds=(grid[max(i - 1, 0)],
                                                       grid[min(i + 1, 60)]),
                          method="bounded", options={"xatol": 1e-6})
    return float(10 ** res.x), float(-res.fun)


class AtSpeed:
    """The rigid rotor system at one speed, with the ``.model()`` a threshold search calls."""

    def __init__(self, system: RigidRotorSystem, w: float):
        self.system, self.w = system, w

    def model(self):
        """The python-control model at this speed."""
        return self.system.model(self.w)


def two_bearing(sp: Spindle, rotor: RigidRotor, k: float, c: float):
    """speed -> object with .model(): the rigid rotor on two identical films and supports."""
    def at(w):
        film, model = sp.base.film(w)
        return AtSpeed(RigidRotorSystem(rotor, (film, film), BUSH_MASS, k, c,
                                         film_models=(model, model)), w)
    return at


