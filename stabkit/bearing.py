"""JournalBearing: bore geometry and lubricant together, from equilibrium to coefficients.

    bearing = JournalBearing(BearingGeometry.axial_groove(0.05, 0.1, 100e-6), Oil(0.02))
    eq = bearing.equilibrium(load=(0, -5e3), speed=314.16)
    film = bearing.coefficients(speed=314.16, load=(0, -5e3))   # FilmCoefficients

The film is solved by :mod:`stabkit.film.incompressible`; the coefficients come from its
linear perturbation (default) or from central finite differences of the film force
(handbook eq. 31), an independent path.

References
----------
.. [1] D. E. Sneck, J. H. Vohr, CRC Handbook of Lubrication Vol. II (1983), eqs. 29-31
   (seed 000).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .errors import InputError
from .film.flow_regime import laminar_check
from .film.coefficients import FilmCoefficients
from .film.geometry import BearingGeometry
from .film.compressible import GasFilmProblem
from .film.impedance import RationalImpedance, fit_impedance
from .film.incompressible import (Equilibrium, FilmSolution, ReynoldsProblem,
                                  load_vector, coefficients_at, equilibrium, newton_journal)
from .fluids import Gas, Oil
from .limits import check_film_grid
from .progress import progress

__all__ = ["JournalBearing", "CoefficientTable", "FrequencyTable"]

#: Default grid: cells around the circumference and over half the length (the grid
#: study in docs/validation-film.md: within 1 % of the converged oil-film coefficients up
#: to eps = 0.88; docs/validation-gas.md for gas films).
DEFAULT_GRID = (192, 12)


@dataclass(frozen=True)
class CoefficientTable:
    """Equilibrium and dynamic coefficients against speed under a fixed load.

    Attributes
    ----------
    speeds : ndarray (n,)
        Shaft speeds [rad/s].
    load : ndarray (2,)
        Load on the journal [N].
    eccentricity : ndarray (n, 2)
        Journal positions / c [-].
    K, C : ndarray (n, 2, 2)
        Stiffness [N/m] and damping [N s/m], inertial frame.
    sommerfeld : ndarray (n,)
        S = mu N L D (R/c)^2 / W [-].

    Examples
    --------
    The coefficients against speed under a constant load:

    >>> bearing = JournalBearing(BearingGeometry.plain(length=0.05, diameter=0.1,
    ...                                                clearance=100e-6),
    ...                          Oil.iso_vg(32), grid=(48, 4))
    >>> table = bearing.table(speeds=[100.0, 300.0], load=(0.0, -2000.0))
    >>> table.K.shape, bool(table.eccentricity_ratio[0] > table.eccentricity_ratio[1])
    ((2, 2, 2), True)
    """

    speeds: np.ndarray
    load: np.ndarray
    eccentricity: np.ndarray
    K: np.ndarray
    C: np.ndarray
    sommerfeld: np.ndarray
    name: str = ""

    @property
    def eccentricity_ratio(self) -> np.ndarray:
        """eps at each speed [-]."""
        return np.hypot(self.eccentricity[:, 0], self.eccentricity[:, 1])

    def film(self, i: int) -> FilmCoefficients:
        """FilmCoefficients at the i-th speed."""
        return FilmCoefficients(self.K[i], self.C[i], speed=float(self.speeds[i]))

    def to_dict(self) -> dict:
        """Plain-Python form (SI) for JSON."""
        return {"speeds": self.speeds.tolist(), "load": self.load.tolist(),
                "eccentricity": self.eccentricity.tolist(), "K": self.K.tolist(),
                "C": self.C.tolist(), "sommerfeld": self.sommerfeld.tolist()}

    def plot(self, ax=None):
        """Stiffness and damping against speed (two panels).

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            The stiffness panel and the damping panel; a new figure by default.

        Returns
        -------
        ndarray or sequence of matplotlib.axes.Axes
            The two panels drawn on (stiffness, damping).
        """
        import matplotlib.pyplot as plt

        axes = ax
        if axes is None:
            _, axes = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
        f = self.speeds / (2 * np.pi)
        styles = {"xx": "-", "xy": "--", "yx": "-.", "yy": ":"}
        for (i, j), name in zip(((0, 0), (0, 1), (1, 0), (1, 1)), styles, strict=True):
            axes[0].plot(f, self.K[:, i, j] * 1e-6, styles[name], color="k",
                         label=f"k_{name}")
            axes[1].plot(f, self.C[:, i, j] * 1e-3, styles[name], color="k",
                         label=f"c_{name}")
        axes[0].set_ylabel("stiffness [N/µm]")
        axes[1].set_ylabel("damping [kN s/m]")
        for ax in axes:
            ax.set_xlabel("speed [Hz]")
            ax.axhline(0, color="0.7", lw=0.6)
            ax.legend(fontsize=8)
        if self.name:
            axes[0].set_title(self.name, fontsize=10, parse_math=False)
        return axes


@dataclass(frozen=True)
class FrequencyTable:
    """Gas-film coefficients over speed and whirl ratio.

    Attributes
    ----------
    speeds : ndarray (n,)
        Shaft speeds [rad/s].
    whirl_ratios : ndarray (m,)
        nu / omega [-].
    eccentricity : ndarray (n, 2)
        Journal positions / c [-].
    K, C : ndarray (n, m, 2, 2)
        Stiffness [N/m] and damping [N s/m] (damping at whirl ratio 0 is the limit).

    Examples
    --------
    A gas film's coefficients depend on the whirl frequency:

    >>> bearing = JournalBearing(BearingGeometry.plain(length=6e-3, diameter=6e-3,
    ...                                                clearance=4e-6),
    ...                          Gas.air(), grid=(24, 4))
    >>> table = bearing.frequency_table(speeds=[20000.0], whirl_ratios=[0.0, 1.0],
    ...                                 load=(0.0, -0.5))
    >>> table.K.shape
    (1, 2, 2, 2)
    """

    speeds: np.ndarray
    whirl_ratios: np.ndarray
    eccentricity: np.ndarray
    K: np.ndarray
    C: np.ndarray

    def film(self, i: int, j: int) -> FilmCoefficients:
        """FilmCoefficients at speed i and whirl ratio j."""
        w = float(self.speeds[i])
        return FilmCoefficients(self.K[i, j], self.C[i, j], speed=w,
                                whirl_freq=float(self.whirl_ratios[j] * w))

    def to_dict(self) -> dict:
        """Plain-Python form (SI) for JSON."""
        return {"speeds": self.speeds.tolist(), "whirl_ratios": self.whirl_ratios.tolist(),
                "eccentricity": self.eccentricity.tolist(), "K": self.K.tolist(),
                "C": self.C.tolist()}

    def plot(self, ax=None):
        """Direct and cross-coupled stiffness and damping against speed, one line per whirl
        ratio (two panels).

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            The stiffness panel and the damping panel; a new figure by default.

        Returns
        -------
        ndarray or sequence of matplotlib.axes.Axes
            The two panels drawn on (stiffness, damping).
        """
        import matplotlib.pyplot as plt

        axes = ax
        if axes is None:
            _, axes = plt.subplots(1, 2, figsize=(10, 3.8), constrained_layout=True)
        rpm = self.speeds * 30 / np.pi
        for j, r in enumerate(self.whirl_ratios):
            ls = ["-", "--", "-.", ":"][j % 4]
            axes[0].plot(rpm, self.K[:, j, 0, 0] * 1e-6, ls, color="k",
                         label=f"k_xx, ν/ω = {r:g}")
            axes[0].plot(rpm, self.K[:, j, 0, 1] * 1e-6, ls, color="0.55")
            axes[1].plot(rpm, self.C[:, j, 0, 0], ls, color="k", label=f"c_xx, ν/ω = {r:g}")
            axes[1].plot(rpm, self.C[:, j, 0, 1], ls, color="0.55")
        axes[0].set_ylabel("stiffness [N/µm] (grey: k_xy)")
        axes[1].set_ylabel("damping [N s/m] (grey: c_xy)")
        for ax in axes:
            ax.set_xlabel("speed [rpm]")
            ax.legend(fontsize=7)
        return axes


@dataclass(frozen=True)
class JournalBearing:
    """A fluid-film journal bearing: bore, lubricant and grid.

    Parameters
    ----------
    geometry : BearingGeometry
        Bore (plain, grooved, lobed, wave), length, diameter and clearance.
    fluid : Oil or Gas
        Lubricant at the film temperature: an oil (incompressible film with Swift-Stieber
        cavitation) or a gas (isothermal compressible film, frequency-dependent
        coefficients).
    grid : (int, int)
        Cells around the circumference and over half the length.
    end_pressure : float
        Pressure at the bearing ends above ambient [Pa] (groove pressures are part of the
        geometry).
    turbulence : bool
        Use the linearised turbulence factors (Ng-Pan, Elrod-Ng) with the handbook's
        transition rule; when False (laminar) a :class:`FlowRegimeWarning` says when the
        film leaves the laminar regime (handbook: Taylor vortices above
        Re = 41.2 sqrt(R/c), turbulence near Re = 2000). Oil only.
    ambient_pressure : float
        Ambient pressure p_a of a gas film [Pa].

    Examples
    --------
    An axial-groove oil bearing from geometry to its equilibrium and coefficients:

    >>> bearing = JournalBearing(BearingGeometry.axial_groove(length=0.05, diameter=0.1,
    ...                                                       clearance=100e-6),
    ...                          Oil.iso_vg(32, density=863.0), grid=(96, 6))
    >>> eq = bearing.equilibrium(load=(0.0, -2500.0), speed=314.16)
    >>> bool(0.0 < eq.eccentricity_ratio < 1.0), eq.K.shape
    (True, (2, 2))
    """

    geometry: BearingGeometry
    fluid: Oil
    grid: tuple[int, int] = DEFAULT_GRID
    end_pressure: float = 0.0
    turbulence: bool = False
    ambient_pressure: float = 101325.0
    _problems: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        check_film_grid("grid", self.grid, gas=self.is_gas)

    @property
    def is_gas(self) -> bool:
        """True for a gas film."""
        return isinstance(self.fluid, Gas)

    def with_grid(self, grid: tuple[int, int]) -> JournalBearing:
        """The same bearing on another film grid (with a film cache of its own)."""
        return replace(self, grid=grid, _problems={})

    def film(self, speed: float) -> ReynoldsProblem | GasFilmProblem:
        """The Reynolds problem at a shaft speed [rad/s] (kept for reuse)."""
        speed = float(speed)
        if not (np.isfinite(speed) and speed > 0):
            raise InputError(f"speed must be a finite positive number, got {speed} rad/s.")
        if speed not in self._problems and self.is_gas:
            self._problems[speed] = GasFilmProblem(self.geometry, self.fluid.viscosity, speed,
                                                   self.ambient_pressure, *self.grid)
        if speed not in self._problems:
            g = self.geometry
            if not self.turbulence:
                laminar_check(speed, g.radius, g.clearance, self.fluid.kinematic_viscosity)
            self._problems[speed] = ReynoldsProblem(
                g, self.fluid.viscosity, speed, *self.grid, end_pressure=self.end_pressure,
                density=self.fluid.density if self.turbulence else None)
        return self._problems[speed]

    def solve(self, eccentricity, speed: float) -> FilmSolution:
        """Film at a given journal position (the load follows: the inverse problem).

        Parameters
        ----------
        eccentricity : (float, float)
            Journal position (e_x, e_y) / c [-].
        speed : float
            Shaft speed [rad/s].
        """
        e = _position(eccentricity)
        if self.is_gas:
            return self.film(speed).solve(*e)
        return coefficients_at(self.film(speed), *e)[0]

    def equilibrium(self, load, speed: float, start=None) -> Equilibrium:
        """Journal position under a load, with K and C there.

        Parameters
        ----------
        load : (float, float)
            Load on the journal (W_x, W_y) [N], e.g. (0, -W) for a weight.
        speed : float
            Shaft speed [rad/s].
        start : (float, float), optional
            Starting position / c for Newton.
        """
        if self.is_gas:
            return _gas_equilibrium(self, load, speed, start)
        return equilibrium(self.film(speed), load, start)

    def impedance(self, speed: float, whirl_ratios, *, load=None,
                  eccentricity=None) -> np.ndarray:
        """Film impedance Z(nu) = K(nu) + i nu C(nu) of a gas film [N/m].

        Parameters
        ----------
        speed : float
            Shaft speed omega [rad/s].
        whirl_ratios : array_like
            nu / omega at which to evaluate [-].
        load, eccentricity :
            As in :meth:`coefficients`.

        Returns
        -------
        ndarray (n, 2, 2), complex
        """
        if not self.is_gas:
            raise InputError("the impedance at whirl frequencies is for gas films; an oil "
                             "film's coefficients do not depend on the whirl frequency.")
        e = self._position_for(speed, load, eccentricity)
        return self.film(speed).solve(*e).state.impedance(whirl_ratios)

    def impedance_model(self, speed: float, *, load=None, eccentricity=None,
                        whirl_ratios=None, tol: float = 2e-3) -> RationalImpedance:
        """A rational (spring plus Maxwell elements) fit of the gas-film impedance, for
        state-space models valid at every frequency.

        Parameters
        ----------
        speed : float
            Shaft speed [rad/s].
        whirl_ratios : array_like, optional
            nu / omega of the fitted data; default 0 and 16 log-spaced from 0.05 to 2
            (sub- and super-synchronous whirl: two elements fit the seed's wave bearing to
            about 0.2 %, docs/validation-gas.md).
        tol : float
            Target fit error (largest error over the largest |Z|) [-].
        """
        if whirl_ratios is None:
            whirl_ratios = np.concatenate([[0.0], np.geomspace(0.05, 2.0, 16)])
        r = np.asarray(whirl_ratios, dtype=float)
        Z = self.impedance(speed, r, load=load, eccentricity=eccentricity)
        return fit_impedance(r * speed, Z, tol=tol)

    def _position_for(self, speed, load, eccentricity) -> np.ndarray:
        if (load is None) == (eccentricity is None):
            raise InputError("coefficients need either the load or the eccentricity.")
        if load is not None:
            return self.equilibrium(load, speed).eccentricity
        return _position(eccentricity)

    def coefficients(self, speed: float, whirl_freq: float | None = None, *, load=None,
                     eccentricity=None, method: str = "perturbation",
                     step: float = 1e-3) -> FilmCoefficients:
        """Stiffness and damping at the equilibrium under ``load``, or at ``eccentricity``.

        Parameters
        ----------
        speed : float
            Shaft speed [rad/s].
        whirl_freq : float, optional
            Whirl frequency [rad/s]; an incompressible film does not depend on it, so it is
            only recorded.
        load : (float, float), optional
            Load on the journal [N].
        eccentricity : (float, float), optional
            Journal position / c [-] (give this or ``load``).
        method : {"perturbation", "finite_difference"}
            Linear perturbation of the discrete film, or central differences of the film
            force with steps ``step`` c in position and ``step`` c omega in velocity
            (handbook eq. 31). Either way the feed line of a bore fed at its largest film
            stays where the static position puts it, fixed in the housing.
        step : float
            Relative finite-difference step [-].

        Returns
        -------
        FilmCoefficients
        """
        if method not in ("perturbation", "finite_difference"):
            raise InputError(f"method must be \"perturbation\" or \"finite_difference\", "
                             f"got \"{method}\".")
        if self.is_gas:
            if whirl_freq is None or not whirl_freq > 0:
                raise InputError("a gas film depends on the whirl frequency: give whirl_freq "
                                 f"> 0 in rad/s (e.g. half the speed), got {whirl_freq}.")
            if method != "perturbation":
                raise InputError("gas-film coefficients come from the perturbation at the "
                                 "whirl frequency (method=\"perturbation\").")
            Z = self.impedance(speed, [whirl_freq / speed], load=load,
                               eccentricity=eccentricity)[0]
            return FilmCoefficients(Z.real, Z.imag / whirl_freq, speed=float(speed),
                                    whirl_freq=float(whirl_freq))
        problem = self.film(speed)
        e = self._position_for(speed, load, eccentricity)
        sol, K, C = coefficients_at(problem, *e)
        if method == "finite_difference":
            K, C = _finite_difference(problem, e, step, sol.cavitated.ravel())
        return FilmCoefficients(K, C, speed=float(speed), whirl_freq=whirl_freq)

    def table(self, speeds, load, name: str = "") -> CoefficientTable:
        """Equilibrium and coefficients over speeds under a fixed load (continuation from
        each speed to the next).

        Parameters
        ----------
        speeds : array_like
            Shaft speeds [rad/s].
        load : (float, float)
            Load on the journal [N].
        """
        speeds = np.asarray(speeds, dtype=float)
        W = np.asarray(load, dtype=float)
        ecc, Ks, Cs, S = [], [], [], []
        start = None
        g = self.geometry
        for w in progress(speeds, "film coefficients over speed"):
            eq = self.equilibrium(W, w, start)
            start = eq.eccentricity
            ecc.append(eq.eccentricity)
            Ks.append(eq.K)
            Cs.append(eq.C)
            S.append(self.sommerfeld(float(np.hypot(*W)), w))
        return CoefficientTable(speeds, W, np.array(ecc), np.array(Ks), np.array(Cs),
                                np.array(S), name or g.name)

    def frequency_table(self, speeds, whirl_ratios, load=None) -> FrequencyTable:
        """Gas-film coefficients over speeds and whirl ratios, at the equilibrium under
        ``load`` (continued from speed to speed) or, without a load, centred.

        Parameters
        ----------
        speeds : array_like
            Shaft speeds [rad/s].
        whirl_ratios : array_like
            nu / omega [-].
        load : (float, float), optional
            Load on the journal [N].
        """
        if not self.is_gas:
            raise InputError("frequency tables are for gas films; use table() for oil.")
        speeds = np.asarray(speeds, dtype=float)
        ratios = np.asarray(whirl_ratios, dtype=float)
        ecc, Ks, Cs = [], [], []
        e = np.zeros(2)
        for w in progress(speeds, "gas-film coefficients over speed"):
            if load is not None:
                e = self.equilibrium(load, w, start=e).eccentricity
            state = self.film(w).solve(*e).state
            r = np.where(ratios > 0, ratios, 1e-6)       # damping at 0: the limit
            Z = state.impedance(r)
            ecc.append(e)
            Ks.append(Z.real)
            Cs.append(Z.imag / (r[:, None, None] * w))
        return FrequencyTable(speeds, ratios, np.array(ecc), np.array(Ks), np.array(Cs))

    def sommerfeld(self, load: float, speed: float) -> float:
        """S = mu N L D (R/c)^2 / W with N in rev/s [-]."""
        g = self.geometry
        return (self.fluid.viscosity * speed / (2 * np.pi) * g.length * g.diameter
                * (g.radius / g.clearance) ** 2 / load)

    def load_for_sommerfeld(self, sommerfeld: float, speed: float) -> float:
        """Load W [N] that gives a Sommerfeld number at a speed."""
        return self.sommerfeld(1.0, speed) / sommerfeld


def _gas_equilibrium(bearing: JournalBearing, load, speed: float, start) -> Equilibrium:
    """Newton on the journal position of a gas film with its static stiffness."""
    W = load_vector(load)
    problem = bearing.film(speed)

    def evaluate(pos, previous):
        sol = problem.solve(*pos, start=None if previous is None else previous.state.P)
        return sol, sol.state.static_stiffness()

    e0 = np.zeros(2) if start is None else np.asarray(start, dtype=float)
    # the gas film itself is converged to about 1e-10
    e, sol, its, res = newton_journal(evaluate, W, e0, bearing.geometry, 1e-8, 60)
    K = sol.state.static_stiffness()
    C = sol.state.impedance([1e-6])[0].imag / (1e-6 * speed)
    return Equilibrium(e, W, sol, K, C, its, res)


def _position(e) -> np.ndarray:
    e = np.asarray(e, dtype=float)
    if e.shape != (2,) or not np.all(np.isfinite(e)):
        raise InputError(f"eccentricity must be a finite pair (e_x/c, e_y/c), got {e}.")
    if np.hypot(*e) >= 1:
        raise InputError(f"eccentricity ratio must be below 1, got {np.hypot(*e):.4g}.")
    return e


def _finite_difference(problem: ReynoldsProblem, e: np.ndarray, step: float,
                       active: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Central differences of the film force (handbook eq. 31), a feed line at the largest
    film held where the position e puts it."""
    c, w = problem.geometry.clearance, problem.omega_ref
    K = np.zeros((2, 2))
    C = np.zeros((2, 2))
    for k in range(2):
        d = np.zeros(2)
        d[k] = step
        fp = problem.solve(*(e + d), active=active, feed_position=e).force
        fm = problem.solve(*(e - d), active=active, feed_position=e).force
        K[:, k] = -(fp - fm) / (2 * step * c)
        v = d * c * w
        fp = problem.solve(*e, *v, active=active).force
        fm = problem.solve(*e, *(-v), active=active).force
        C[:, k] = -(fp - fm) / (2 * step * c * w)
    return K, C
