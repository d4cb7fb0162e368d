"""A rotor-bearing system over speed: the film solved at each speed, kept for reuse.

:class:`SpeedDependentSystem` joins a :class:`~stabkit.bearing.JournalBearing` (whose film
changes with speed) to the rotor, bush and support of a
:class:`~stabkit.models.RotorBearingSystem`. At every speed asked for it solves the film
once: an oil film at its equilibrium under the load, a gas film as its fitted rational
impedance (frequency-dependent coefficients as states of the model, so the eigenvalues
hold at every whirl frequency) at the given journal position. The solutions live in a
:class:`FilmCache` that systems with other supports share, so a second threshold search
with another support solves only the films at speeds not seen before.

References
----------
.. [1] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, sections 3.2 and 4.3
   (seed 002): the threshold speed of the spindle against support stiffness and damping.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .bearing import JournalBearing
from .errors import ConvergenceError, InputError, positive
from .film.coefficients import FilmCoefficients
from .film.impedance import RationalImpedance
from .models import RotorBearingSystem
from .stability import ThresholdSpeed, threshold_speed

__all__ = ["FilmCache", "SpeedDependentSystem"]


@dataclass
class FilmCache:
    """Film solutions by speed [rad/s]: (coefficients, rational film model or None).

    Attributes
    ----------
    films : dict
        speed -> (FilmCoefficients, RationalImpedance or None).
    solves : int
        Films solved (cache misses).
    """

    films: dict = field(default_factory=dict)
    solves: int = 0

    def __len__(self) -> int:
        return len(self.films)


@dataclass(frozen=True)
class SpeedDependentSystem:
    """Rotor on a journal bearing whose film is solved at every speed.

    Parameters
    ----------
    bearing : JournalBearing
        The bearing (oil or gas film).
    rotor_mass : float
        Rotor mass per bearing m [kg].
    bush_mass : float, optional
        Bush mass m_b [kg]; None for a rigidly mounted bearing.
    support_stiffness, support_damping : optional
        As in :class:`~stabkit.models.RotorBearingSystem` [N/m], [N s/m].
    load : (float, float), optional
        Static load on the journal (W_x, W_y) [N]: the film is taken at its equilibrium.
    eccentricity : (float, float), optional
        Fixed journal position / c [-] instead of a load (e.g. (0, 0) for the centred
        journal of an unloaded gas bearing).
    whirl_ratio : float
        Whirl frequency / speed at which the constant coefficients that define the
        dimensionless groups are taken (gas films) [-].
    cache : FilmCache, optional
        Film solutions, shared with :meth:`with_support` copies.

    Examples
    --------
    >>> import numpy as np
    >>> from stabkit import BearingGeometry, JournalBearing, Gas
    >>> from stabkit.speed import SpeedDependentSystem
    >>> bearing = JournalBearing(BearingGeometry.wave(6e-3, 6e-3, 10e-6, 5e-6), Gas.air())
    >>> spindle = SpeedDependentSystem(bearing, 3.335e-3, 0.74e-3, 0.14e6, 4.1,
    ...                                eccentricity=(0.0, 0.0))
    >>> onset = spindle.threshold((5e3, 1.2e5))       # doctest: +SKIP
    """

    bearing: JournalBearing
    rotor_mass: float
    bush_mass: float | None = None
    support_stiffness: object = None
    support_damping: object = None
    load: tuple | None = None
    eccentricity: tuple | None = None
    whirl_ratio: float = 0.5
    cache: FilmCache = field(default_factory=FilmCache, compare=False, repr=False)

    def __post_init__(self) -> None:
        if not isinstance(self.bearing, JournalBearing):
            raise InputError(f"bearing must be a stabkit.JournalBearing, got "
                             f"{type(self.bearing).__name__}.")
        positive("rotor mass", self.rotor_mass, "kg")
        if (self.load is None) == (self.eccentricity is None):
            raise InputError("give either the load on the journal [N] or its eccentricity "
                             "[-] (e.g. (0, 0) for a centred, unloaded gas bearing).")
        positive("whirl ratio", self.whirl_ratio, "-")
        self._system(FilmCoefficients.isotropic(1.0, 0.0, 1.0), None)   # checks the support

    def film(self, speed: float) -> tuple[FilmCoefficients, RationalImpedance | None]:
        """Film coefficients (and the rational model of a gas film) at a speed [rad/s]."""
        speed = positive("speed", speed, "rad/s")
        hit = self.cache.films.get(speed)
        if hit is not None:
            return hit
        self.cache.solves += 1
        where = {"load": self.load} if self.load is not None else {
            "eccentricity": self.eccentricity}
        try:
            if self.bearing.is_gas:
                model = self.bearing.impedance_model(speed, **where)
                nu = self.whirl_ratio * speed
                Z = model(np.array([nu]))[0]
                coefficients = FilmCoefficients(Z.real, Z.imag / nu, speed=speed,
                                                whirl_freq=nu)
                hit = (coefficients, model)
            else:
                hit = (self.bearing.coefficients(speed, **where), None)
        except ConvergenceError as err:
            raise err.at(f"at {speed * 30 / np.pi:,.0f} rpm") from None
        self.cache.films[speed] = hit
        return hit

    def _system(self, film: FilmCoefficients,
                model: RationalImpedance | None) -> RotorBearingSystem:
        return RotorBearingSystem(self.rotor_mass, film, self.bush_mass,
                                  self.support_stiffness, self.support_damping, model)

    def at(self, speed: float) -> RotorBearingSystem:
        """The rotor-bearing system with the film solved at ``speed`` [rad/s]."""
        return self._system(*self.film(speed))

    def with_support(self, stiffness, damping) -> SpeedDependentSystem:
        """The same rotor, bearing and bush on another support; the film cache is shared."""
        if self.bush_mass is None:
            raise InputError("with_support needs a bush mass: this system is rigidly mounted.")
        return replace(self, support_stiffness=stiffness, support_damping=damping,
                       cache=self.cache)

    def threshold(self, speeds, points: int = 8, xtol: float = 1e-6) -> ThresholdSpeed:
        """Onset speed of instability in a range of speeds [rad/s].

        See :func:`stabkit.stability.threshold_speed`: a log-spaced starting grid of
        ``points`` speeds brackets the first sign change of the growth rate, which Brent's
        method then refines on the films solved at the speeds it asks for.
        """
        return threshold_speed(self.at, speeds, points=points, xtol=xtol)
