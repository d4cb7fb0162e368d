"""Stability of a flexible rotor on its films over speed: modes, Campbell diagram and
threshold speed of the FE rotor on the eight coefficients of each oil film, or on the fitted
impedance of each gas film (:class:`RotorOnGasFilms`).

At each speed the films are linearised at the static equilibrium of the FE rotor in them
(:meth:`stabkit.fe_films.RotorOnFilms.equilibrium`: the two bearings carry the reactions of
the rotor pinned at its bearings, each journal at its own equilibrium), on the bearing's own
grid. The modes are those of M q'' + (C + Omega G + C_f) q' + (K + K_f) q = 0
(:func:`stabkit.fe_modes.modes_on_films`); the threshold is the lowest speed at which the
python-control model of the rotor on its film blocks
(:func:`stabkit.models.fe_rotor_bearing_model`) has an
eigenvalue in the right half-plane (:func:`stabkit.stability.threshold_speed`: a grid to
bracket it, then Brent's method). The films of every speed are solved once and kept.

References
----------
.. [1] C. A. A. Viana, D. S. Alves, T. H. Machado, "Linear and nonlinear performance analysis
   of hydrodynamic journal bearings with different geometries", Appl. Sci. 12 (2022) 3215,
   sections 2.2-2.3 (the FE rotor on its bearings' eight coefficients).
.. [2] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating
   Machines, Cambridge University Press (2010), sections 5.8-5.9 (Campbell diagrams and
   stability of FE rotors on fluid bearings).
.. [3] API Standard Paragraphs Rotordynamic Tutorial, API RP 684, 2nd ed. (2005): the
   amplification factor and critically damped modes (AF < 2.5).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .bearing import JournalBearing
from .campbell import CampbellDiagram
from .errors import InputError
from .errors import positive as _positive
from .fe import FERotor, Unbalance
from .fe_films import RotorOnFilms, pinned_reactions
from .fe_modes import FECampbell, FEMode, FEModes, modes_on_films, state_space_modes
from .film.coefficients import FilmCoefficients
from .film.impedance import RationalImpedance
from .models.fe_rotor import fe_rotor_bearing_model
from .progress import progress
from .stability import ThresholdSpeed, threshold_speed
from .threads import one_blas_thread
from .threshold import OnsetMargin
from .transient import TransientModel

__all__ = ["FlexibleRotorSystem", "FlexibleSpeedSystem", "FlexibleStability",
           "RotorOnGasFilms", "flexible_stability"]

_RPM = 30 / np.pi
_CRITICALLY_DAMPED = 0.2
"""Damping ratio above which a mode's amplification factor 1 / (2 zeta) is below 2.5, the
limit under which API 684 counts it as critically damped (no critical speed)."""


@dataclass(frozen=True, eq=False)
class FlexibleRotorSystem:
    """An FE rotor on linearised films (in their bushes, if they float) at one speed.

    Attributes
    ----------
    on_films : RotorOnFilms
        The rotor on its bearings at the speed; its static equilibrium gives the films.
    """

    on_films: RotorOnFilms

    @property
    def rotor(self) -> FERotor:
        """The rotor."""
        return self.on_films.rotor

    @property
    def speed(self) -> float:
        """Shaft speed [rad/s]."""
        return self.on_films.speed

    @property
    def films(self) -> dict[int, FilmCoefficients]:
        """The film of each bearing node at its static equilibrium."""
        return dict(self.on_films.equilibrium().films)

    def model(self):
        """The python-control model of the rotor on its film (bush and support) blocks
        (:func:`~stabkit.models.fe_rotor_bearing_model`)."""
        bushes = self.on_films.bushes
        parts = [{j: b[k] for j, b in bushes.items()} if bushes else None for k in range(3)]
        return fe_rotor_bearing_model(self.rotor, self.speed, self.films, *parts)

    def modes(self, count: int | None = None) -> FEModes:
        """The modes of the linear model (:func:`~stabkit.fe_modes.modes_on_films`; only
        the ``count`` oscillating ones of lowest natural frequency when given)."""
        return modes_on_films(self.on_films, count)


@dataclass(frozen=True, eq=False)
class RotorOnGasFilms:
    """An FE rotor on gas films (in their bushes, if they float) at one speed.

    A gas film's stiffness and damping depend on the whirl frequency, so its linear model
    is the fitted rational impedance of each bearing
    (:meth:`~stabkit.bearing.JournalBearing.impedance_model`, at the journal's equilibrium
    under the pinned-rotor reaction), whose states join the FE model: the eigenvalues hold
    at every frequency, with no iteration on a whirl frequency.

    Attributes
    ----------
    rotor : FERotor
        The rotor.
    speed : float
        Shaft speed [rad/s].
    impedances : dict int -> RationalImpedance
        The fitted film of each bearing node.
    whirl_ratio : float
        Whirl frequency / speed at which :attr:`films` reports the coefficients [-].
    bushes : dict
        ``bush_mass``, ``support_stiffness`` and ``support_damping`` of
        :func:`~stabkit.models.fe_rotor_bearing_model` (empty for rigid housings).
    """

    rotor: FERotor
    speed: float
    impedances: dict[int, RationalImpedance]
    whirl_ratio: float
    bushes: dict = field(default_factory=dict)

    @property
    def films(self) -> dict[int, FilmCoefficients]:
        """The film of each bearing node at the whirl frequency ``whirl_ratio * speed``."""
        nu = self.whirl_ratio * self.speed
        out = {}
        for j, model in self.impedances.items():
            Z = model(np.array([nu]))[0]
            out[j] = FilmCoefficients(Z.real, Z.imag / nu, speed=self.speed, whirl_freq=nu)
        return out

    def model(self):
        """The python-control model of the rotor on its film-impedance (bush and support)
        blocks (:func:`~stabkit.models.fe_rotor_bearing_model`)."""
        return fe_rotor_bearing_model(self.rotor, self.speed, self.impedances, **self.bushes)

    def modes(self, count: int | None = None) -> FEModes:
        """The modes of the model (:func:`~stabkit.fe_modes.state_space_modes`; only the
        ``count`` oscillating ones of lowest natural frequency when given)."""
        return state_space_modes(self.rotor, self.speed, self.model(),
                                 tuple(sorted(self.impedances)), count)


@dataclass(eq=False)
class FlexibleSpeedSystem:
    """An FE rotor on its oil bearings at any speed, its films solved once per speed.

    Parameters
    ----------
    rotor : FERotor
        The rotor.
    bearings : mapping int -> JournalBearing
        The oil bearing at each bearing node (from 0).
    static_force : numpy.ndarray
        Static force vector of the rotor (n_dof,) [N, N m], whose reactions the bearings
        carry.
    unbalance : tuple of Unbalance
        Unbalances turning with the shaft (of the transient models, :meth:`transient_model`).
    film_grid : (int, int)
        Film grid of the linearised films at each speed (cells around the circumference,
        over half the length), usually the bearings' own.
    bush_mass : float, optional
        Mass of a floating bush round each bearing [kg]; None for rigid housings.
    support_stiffness, support_damping : array_like (2, 2), optional
        Support between each bush and the housing [N/m], [N s/m], given with ``bush_mass``.
    whirl_ratio : float
        Whirl frequency / speed at which a gas film's coefficients are reported [-] (its
        model holds at every frequency).
    models : dict
        Speed [rad/s] -> RotorOnFilms on ``film_grid`` (the cache; its static
        equilibrium is solved when first asked for, from those solved at the nearest
        speeds), or RotorOnGasFilms for gas films.
    """

    rotor: FERotor
    bearings: Mapping[int, JournalBearing]
    static_force: np.ndarray
    unbalance: tuple[Unbalance, ...]
    film_grid: tuple[int, int]
    bush_mass: float | None = None
    support_stiffness: np.ndarray | None = None
    support_damping: np.ndarray | None = None
    whirl_ratio: float = 0.5
    models: dict = field(default_factory=dict)

    @property
    def bushes(self) -> dict:
        """The bush and support arguments of the rotor on its films (none for rigid
        housings)."""
        if self.bush_mass is None:
            return {}
        return {"bush_mass": self.bush_mass, "support_stiffness": self.support_stiffness,
                "support_damping": self.support_damping}

    def transient_model(self, speed: float, grid: tuple[int, int] | None
                        ) -> TransientModel:
        """The rotor on the nonlinear films of its bearings at ``speed`` [rad/s], the films
        on ``grid`` (None: the bearings' own), in their bushes if they float."""
        return TransientModel(self.rotor, speed, dict(self.bearings), self.static_force,
                              self.unbalance, grid, **self.bushes)

    def at(self, speed: float) -> FlexibleRotorSystem | RotorOnGasFilms:
        """The rotor on its films at ``speed`` [rad/s]."""
        w = _positive("speed", speed, "rad/s")
        if w not in self.models:
            self.models[w] = (self._on_gas_films(w) if self.is_gas else
                              RotorOnFilms(self.rotor, w, dict(self.bearings),
                                           self.static_force, self.film_grid, **self.bushes,
                                           start=self._nearest_equilibria(w)))
        if self.is_gas:
            return self.models[w]
        return FlexibleRotorSystem(self.models[w])

    def _nearest_equilibria(self, speed: float) -> dict:
        """Speed [rad/s] -> solved static equilibrium at the two speeds nearest ``speed``
        (in ratio; fewer before two are solved): the start of the next one (continuation
        over speed)."""
        solved = sorted((abs(np.log(w / speed)), w) for w, m in self.models.items()
                        if m.solved_equilibrium is not None)
        return {w: self.models[w].solved_equilibrium for _, w in solved[:2]}

    @property
    def is_gas(self) -> bool:
        """True when the bearings are gas films."""
        return any(b.is_gas for b in self.bearings.values())

    @property
    def film_model(self) -> str:
        """How the films enter the linear model, in words."""
        return ("the fitted impedance of each gas film" if self.is_gas
                else "the eight coefficients of each bearing")

    def _on_gas_films(self, speed: float) -> RotorOnGasFilms:
        """The rotor on the fitted impedances of its gas films at ``speed`` [rad/s], each
        journal at its equilibrium under the reaction of the rotor pinned at its bearings
        (centred when the rotor carries no static load)."""
        reactions = pinned_reactions(self.rotor, self.static_force, sorted(self.bearings))
        impedances = {}
        for j, bearing in sorted(self.bearings.items()):
            where = ({"load": tuple(-reactions[j])} if np.any(reactions[j])
                     else {"eccentricity": (0.0, 0.0)})
            impedances[j] = bearing.with_grid(self.film_grid).impedance_model(speed, **where)
        return RotorOnGasFilms(self.rotor, speed, impedances, self.whirl_ratio, self.bushes)


@dataclass(frozen=True, eq=False)
class FlexibleStability(OnsetMargin):
    """Is the flexible rotor stable at its speed, and how far is it from the threshold?

    Attributes
    ----------
    design_speed : float
        Operating speed [rad/s].
    speed_range : (float, float)
        Speeds searched [rad/s].
    threshold : ThresholdSpeed
        Onset of instability in the range (``stable_range`` when there is none).
    design_modes : FEModes
        Modes at the design speed.
    campbell : FECampbell
        The lowest modes against speed, the films at each speed's equilibrium.
    system : FlexibleSpeedSystem
        The rotor over speed, with the films solved.
    elapsed : float
        Wall time [s].
    """

    design_speed: float
    speed_range: tuple[float, float]
    threshold: ThresholdSpeed
    design_modes: FEModes
    campbell: FECampbell
    system: FlexibleSpeedSystem
    elapsed: float

    @property
    def least_stable(self) -> FEMode:
        """The mode of least damping ratio at the design speed."""
        return min(self.design_modes.modes, key=lambda m: m.mode.damping_ratio)

    @property
    def stable_at_design_speed(self) -> bool:
        """True when every mode is damped at the design speed."""
        return self.least_stable.mode.damping_ratio > 0

    def lines(self) -> list[str]:
        """The summary as text lines (as :meth:`ThresholdSummary.lines`)."""
        th, rpm = self.threshold, _RPM
        crit = self.critical_speeds
        out = [f"flexible rotor on {self.system.film_model}; design speed: "
               f"{self.design_speed * rpm:,.0f} rpm; searched {self.speed_range[0] * rpm:,.0f} "
               f"to {self.speed_range[1] * rpm:,.0f} rpm",
               "critical speeds: " + (", ".join(f"{w * rpm:,.0f} rpm ({w / (2 * np.pi):.4g} "
                                                f"Hz)" for w in crit) or "none")]
        out += self.onset_lines("" if th.stable_range else _describe(self.critical_mode))
        out.append(th.search_line())
        m = self.least_stable
        out.append(f"at the design speed: least-stable mode {m.mode.whirl} whirl at "
                   f"{m.frequency:.5g} Hz, damping ratio {m.mode.damping_ratio:.4g}; "
                   + ("stable" if self.stable_at_design_speed else "UNSTABLE"))
        return out

    @cached_property
    def critical_mode(self) -> FEMode | None:
        """The least-damped mode at the onset speed; None when there is no onset."""
        if self.threshold.stable_range:
            return None
        modes = self.system.at(self.threshold.speed).modes().modes
        return min(modes, key=lambda m: m.mode.damping_ratio)

    def to_dict(self) -> dict:
        """Plain-Python form for JSON, with the keys of
        :meth:`stabkit.threshold.ThresholdSummary.to_dict` (speeds in rpm, frequencies in
        Hz) and the critical speeds."""
        th, crit = self.threshold, self.critical_mode
        modes = sorted(self.design_modes.modes, key=lambda m: m.mode.damping_ratio)
        return {
            "model": f"flexible rotor (FE) on {self.system.film_model}",
            "design_speed_rpm": self.design_speed * _RPM,
            "speed_range_rpm": [v * _RPM for v in self.speed_range],
            "onset_speed_rpm": None if th.stable_range else th.speed * _RPM,
            "whirl_frequency_Hz": None if th.stable_range else th.whirl_freq / (2 * np.pi),
            "whirl_ratio": None if th.stable_range else th.whirl_ratio,
            "critical_mode": None if crit is None else {
                "frequency_Hz": crit.frequency, "whirl": crit.mode.whirl,
                "description": _describe(crit)},
            "margin": self.margin, "margin_is_lower_bound": th.stable_range,
            "search": th.search_dict(),
            "stable_at_design_speed": self.stable_at_design_speed,
            "design_modes": {"modes": [{"frequency_Hz": m.frequency,
                                        "damping_ratio": m.mode.damping_ratio,
                                        "log_decrement": m.mode.log_decrement,
                                        "overdamped": m.mode.damped_freq == 0,
                                        "whirl": m.mode.whirl} for m in modes]},
            "critical_speeds_rpm": (self.critical_speeds * _RPM).tolist(),
            "campbell": self.campbell.to_dict(), "elapsed_s": self.elapsed,
        }

    @property
    def critical_speeds(self) -> np.ndarray:
        """Forward critical speeds of the modes that are not critically damped
        (amplification factor 1 / (2 zeta) >= 2.5, API 684) [rad/s]."""
        return self.campbell.critical_speeds("forward", damping_ratio_max=_CRITICALLY_DAMPED)

    @property
    def diagram(self) -> CampbellDiagram:
        """The Campbell diagram coloured by damping, with the onset marked."""
        return CampbellDiagram(self.campbell.speeds, self.campbell.eigenvalues,
                               self.threshold)

    def plot(self, ax=None):
        """Campbell diagram coloured by the logarithmic decrement, the onset marked.

        Returns
        -------
        matplotlib.axes.Axes
        """
        ax = self.diagram.plot(ax)
        ax.set_title("Campbell diagram of the flexible rotor on its films")
        return ax


def _describe(mode: FEMode) -> str:
    """'forward whirl at 35.1 Hz, largest at node 7' (nodes from 1, as in the design)."""
    amp = np.hypot(np.abs(mode.shape[:, 0]), np.abs(mode.shape[:, 1]))
    return (f"{mode.mode.whirl} whirl of the flexible rotor at {mode.frequency:.4g} Hz, "
            f"largest at node {int(np.argmax(amp)) + 1}")


def flexible_stability(system: FlexibleSpeedSystem, design_speed: float, speed_range=None,
                       points: int = 8, campbell_points: int = 25,
                       count: int = 8) -> FlexibleStability:
    """Onset speed, whirl frequency, critical mode and margin of a flexible rotor.

    Parameters
    ----------
    system : FlexibleSpeedSystem
        The rotor on its bearings over speed (:attr:`stabkit.study.Study.flexible_system`
        of a design with ``[shaft]``).
    design_speed : float
        Operating speed [rad/s].
    speed_range : (float, float), optional
        Speeds to search [rad/s]; 0.05 to 3 times the design speed by default.
    points : int
        Starting grid of the threshold search.
    campbell_points : int
        Speeds of the Campbell diagram (linearly spaced, with the design speed and the
        onset added).
    count : int
        Modes of lowest natural frequency in the Campbell diagram.

    Returns
    -------
    FlexibleStability
    """
    t0 = time.perf_counter()
    w = _positive("design speed", design_speed, "rad/s")
    if speed_range is None:
        speed_range = (0.05 * w, 3.0 * w)
    lo, hi = (float(v) for v in speed_range)
    if int(campbell_points) != campbell_points or campbell_points < 2:
        raise InputError(f"campbell_points must be an integer >= 2, got {campbell_points}.")
    with one_blas_thread():            # small dense eigenproblems: one thread is fastest
        onset = threshold_speed(system.at, (lo, hi), points=points)
        extra = [w] + ([] if onset.stable_range else [onset.speed])
        speeds = np.unique(np.concatenate([np.linspace(lo, hi, int(campbell_points)),
                                           extra]))
        campbell = FECampbell.from_modes(
            speeds, [system.at(s).modes(count)
                     for s in progress(speeds, "films over speed")], count)
        modes = system.at(w).modes()
    return FlexibleStability(w, (lo, hi), onset, modes, campbell, system,
                             time.perf_counter() - t0)
