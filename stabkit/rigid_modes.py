"""Modes of the rigid rotor on two bearings, labelled cylindrical or conical.

:class:`RigidRotorSystem` is the rotor of :mod:`stabkit.rotor` on its films (and bushes on
supports) at any speed: its model is :func:`stabkit.models.two_bearing_model`, its modes
those of :func:`stabkit.stability.modal_analysis` with the label of each.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating
   Machines, Cambridge University Press (2010), ch. 3: cylindrical and conical modes.
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from .errors import InputError
from .film.coefficients import FilmCoefficients
from .film.impedance import RationalImpedance
from .models.rigid_rotor import (RIGID_ROTOR_STATES, bearing_supports, two_bearing_model,
                                 two_films)
from .rotor import RigidRotor, station_matrix
from .stability import ModalAnalysis, Mode, modal_analysis

__all__ = ["RigidRotorMode", "RigidRotorModes", "RigidRotorSystem", "rigid_rotor_modes"]


@dataclass(frozen=True)
class RigidRotorMode:
    """One mode of the rigid rotor on two bearings, labelled by its shape.

    Attributes
    ----------
    mode : Mode
        The mode from :func:`stabkit.stability.modal_analysis`.
    kind : str
        "cylindrical" when the translation carries at least half of the rotor's modal
        kinetic energy, "conical" otherwise.
    whirl : str
        "forward", "backward" or "none", from the journal orbits at the two bearings (unlike
        ``mode.whirl``, which sums over all states, tilts [rad] included).
    translation_fraction : float
        m (|x|^2 + |y|^2) / (m (|x|^2 + |y|^2) + I_d (|theta_x|^2 + |theta_y|^2)) of the
        mode's amplitudes [-]: 1 for a pure cylindrical mode, 0 for a pure conical one.
    amplitudes : ndarray (4,)
        Complex amplitudes of (x, y, theta_x, theta_y) [m, m, rad, rad], scaled as in
        ``mode.shape``.
    """

    mode: Mode
    kind: str
    whirl: str
    translation_fraction: float
    amplitudes: np.ndarray

    def deflection(self, z) -> np.ndarray:
        """Complex amplitudes (u, v) of the journal at axial positions z [m], shape (..., 2)."""
        return station_matrix(z) @ self.amplitudes

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return {**self.mode.to_dict(), "kind": self.kind, "rotor_whirl": self.whirl,
                "translation_fraction": self.translation_fraction}


@dataclass(frozen=True)
class RigidRotorModes:
    """Modes of a rigid rotor on two bearings, labelled cylindrical or conical.

    Attributes
    ----------
    rotor : RigidRotor
        The rotor.
    analysis : ModalAnalysis
        The modal analysis of the whole model.
    modes : list of RigidRotorMode
        In the order of ``analysis.modes`` (least stable first).
    speed : float or None
        Shaft speed of the model [rad/s], when known.
    """

    rotor: RigidRotor
    analysis: ModalAnalysis
    modes: list[RigidRotorMode]
    speed: float | None = None

    def of_kind(self, kind: str) -> list[RigidRotorMode]:
        """The modes of one kind, "cylindrical" or "conical"."""
        if kind not in ("cylindrical", "conical"):
            raise InputError(f"mode kind must be 'cylindrical' or 'conical', got {kind!r}.")
        return [m for m in self.modes if m.kind == kind]

    def to_dict(self) -> dict:
        """Plain-Python form for JSON."""
        return {"speed": self.speed, "stable": self.analysis.stable,
                "modes": [m.to_dict() for m in self.modes]}

    def plot(self, ax=None, count: int = 6):
        """Mode shapes along the rotor axis, least-stable modes first.

        Each line is the journal deflection of the dominant whirl component (forward
        (u + i v)/2 or backward (u - i v)/2), normalised to 1 at the end of larger amplitude
        (its real part after that phase alignment).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw in; a new figure by default.
        count : int
            Largest number of modes to draw.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6, 4))
        z1, z2 = self.rotor.bearing_positions
        z = np.array([min(z1, 0.0), max(z2, 0.0)])
        styles = ["-", "--", "-.", ":"]
        markers = ["o", "s", "^", "v", "D", "x"]
        for k, m in enumerate(self.modes[:count]):
            u, v = np.moveaxis(m.deflection(z), -1, 0)
            w = u - 1j * v if m.whirl == "backward" else u + 1j * v
            w = (w / w[np.argmax(np.abs(w))]).real
            hz = m.mode.damped_freq / (2 * np.pi)
            ax.plot(z * 1e3, w, color="k", ls=styles[k % 4], marker=markers[k % 6],
                    label=f"{m.kind}, {m.whirl}, {hz:.4g} Hz, ζ={m.mode.damping_ratio:.3g}")
        ax.plot(np.array([z1, z2]) * 1e3, [0, 0], "^", color="0.4", ms=10, ls="none",
                label="bearings")
        ax.axhline(0, color="0.6", lw=0.8)
        ax.axvline(0, color="0.6", lw=0.8, ls=":")
        ax.set_xlabel("axial position from the centre of mass z [mm]")
        ax.set_ylabel("normalised deflection [-]")
        if self.speed is not None:
            ax.set_title(f"rigid-rotor modes at {self.speed * 30 / np.pi:.6g} rpm")
        ax.legend(fontsize=7)
        return ax


def rigid_rotor_modes(rotor: RigidRotor, model: ct.StateSpace,
                      speed: float | None = None) -> RigidRotorModes:
    """Modal analysis of a two-bearing model, each mode labelled cylindrical or conical.

    The label compares the modal kinetic energy of the rotor's translation,
    m (|x|^2 + |y|^2), with that of its tilt, I_d (|theta_x|^2 + |theta_y|^2); for a
    symmetric rotor on identical bearings one of them vanishes in every mode.

    Parameters
    ----------
    rotor : RigidRotor
        The rotor of the model.
    model : control.StateSpace
        A model from :func:`two_bearing_model` (states ``rotor_x`` ... ``rotor_theta_y``).
    speed : float, optional
        Its shaft speed [rad/s], kept in the result.

    Returns
    -------
    RigidRotorModes

    Examples
    --------
    Each mode labelled cylindrical or conical:

    >>> rotor = RigidRotor.cylinder(6e-3, 30e-3)
    >>> film = FilmCoefficients.isotropic(0.236e6, 0.0, 1.5)
    >>> modes = rigid_rotor_modes(rotor, two_bearing_model(rotor, 0.0, (film, film)))
    >>> sorted({m.kind for m in modes.modes})
    ['conical', 'cylindrical']
    """
    names = [f"rotor_{s}" for s in RIGID_ROTOR_STATES[:4]]
    if not set(names) <= set(model.state_labels):
        raise InputError(f"the model has no rigid-rotor states {names}; build it with "
                         "two_bearing_model.")
    analysis = modal_analysis(model)
    weights = np.array([rotor.mass, rotor.mass, rotor.diametral_inertia,
                        rotor.diametral_inertia])
    modes = []
    for mode in analysis.modes:
        q = np.array([mode.shape[n] for n in names])
        energy = weights * np.abs(q) ** 2
        fraction = float(energy[:2].sum() / energy.sum())
        uv = station_matrix(rotor.bearing_positions) @ q
        if mode.whirl == "none":
            whirl = "none"
        else:
            fwd = np.sum(np.abs(uv[:, 0] + 1j * uv[:, 1]) ** 2)
            bwd = np.sum(np.abs(uv[:, 0] - 1j * uv[:, 1]) ** 2)
            whirl = "forward" if fwd >= bwd else "backward"
        kind = "cylindrical" if fraction >= 0.5 else "conical"
        modes.append(RigidRotorMode(mode, kind, whirl, fraction, q))
    return RigidRotorModes(rotor, analysis, modes, speed)


@dataclass(frozen=True)
class RigidRotorSystem:
    """Rigid rotor on two bearings: films, and optionally bushes on flexible supports.

    Parameters
    ----------
    rotor : RigidRotor
        The rotor.
    films : (FilmCoefficients, FilmCoefficients)
        Film stiffness and damping at bearing 1 and bearing 2.
    bush_mass : float or (float, float), optional
        Bush mass m_b [kg], for both bearings or one per bearing; None for rigid mounts.
    support_stiffness : float, array_like (2, 2), RationalImpedance or a pair, optional
        Support stiffness k_e [N/m].
    support_damping : float, array_like (2, 2) or a pair, optional
        Support damping c_e [N s/m].
    film_models : (RationalImpedance or None, RationalImpedance or None), optional
        Frequency-dependent film models; where given, :meth:`model` uses them instead of the
        constant ``films`` coefficients.

    Examples
    --------
    >>> from stabkit import FilmCoefficients
    >>> from stabkit.rotor import RigidRotor
    >>> from stabkit.rigid_modes import RigidRotorSystem
    >>> rotor = RigidRotor.cylinder(6e-3, 30e-3)
    >>> film = FilmCoefficients.isotropic(0.236e6, 0.0385e6, 1.5)
    >>> system = RigidRotorSystem(rotor, (film, film), 0.74e-3, 0.04e6, 17.0)
    >>> system.modes(5e4).analysis.stable
    True
    """

    rotor: RigidRotor
    films: tuple[FilmCoefficients, FilmCoefficients]
    bush_mass: float | tuple[float, float] | None = None
    support_stiffness: object = None
    support_damping: object = None
    film_models: tuple[RationalImpedance | None, RationalImpedance | None] | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.rotor, RigidRotor):
            raise InputError(f"rotor must be a RigidRotor, got {type(self.rotor).__name__}.")
        films = two_films(self.films)
        if not all(isinstance(f, FilmCoefficients) for f in films):
            raise InputError("films must be two FilmCoefficients (frequency-dependent films "
                             "go in film_models).")
        object.__setattr__(self, "films", films)
        bearing_supports(self.bush_mass, self.support_stiffness, self.support_damping)
        if self.film_models is not None:
            models = tuple(self.film_models)
            if len(models) != 2 or not all(f is None or isinstance(f, RationalImpedance)
                                           for f in models):
                raise InputError("film_models must be a pair of RationalImpedance or None, "
                                 "one per bearing.")
            object.__setattr__(self, "film_models", models)

    @property
    def rigid_support(self) -> bool:
        """True when the films are rigidly mounted."""
        return self.bush_mass is None

    def model(self, speed: float) -> ct.StateSpace:
        """The interconnected python-control model at shaft speed ``speed`` [rad/s]."""
        films = self.films
        if self.film_models is not None:
            films = tuple(f if g is None else g
                          for f, g in zip(films, self.film_models, strict=True))
        return two_bearing_model(self.rotor, speed, films, self.bush_mass,
                                 self.support_stiffness, self.support_damping)

    def modes(self, speed: float) -> RigidRotorModes:
        """Modes at shaft speed ``speed`` [rad/s], labelled cylindrical or conical."""
        return rigid_rotor_modes(self.rotor, self.model(speed), speed)
