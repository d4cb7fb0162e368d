"""The rigid rotor on two fluid-film bearings: cylindrical and conical modes, gyroscopics.

A rigid, axially symmetric rotor of mass m, polar inertia I_p and diametral inertia I_d
(about its centre of mass) turns at speed Omega on two bearings at axial positions z_1 < z_2,
measured from the centre of mass. Its coordinates are those of the centre of mass,

    q = (x, y, theta_x, theta_y),

x, y [m] the translation and theta_x, theta_y [rad] small rotations about the x and y axes
(right-handed, z along the shaft; the shaft turns from x towards y). The journal at axial
position z then moves by

    u(z) = x + z theta_y,    v(z) = y - z theta_x,

so a force (F_x, F_y) there is the generalised force (F_x, F_y, -z F_y, z F_x) on q. The
equations of motion are

    M q'' + Omega G q' = sum_j T_j^T f_j + Q_ext,

with M = diag(m, m, I_d, I_d), G = I_p [[0, 1], [-1, 0]] on (theta_x, theta_y), T_j the
2x4 map q -> (u(z_j), v(z_j)), f_j the film force at bearing j (f = -K q_rel - C q_rel', the
convention of :mod:`stabkit.film.coefficients`) and Q_ext the external force and moment at
the centre of mass. With this sign the forward (x -> y) conical mode stiffens with speed:
on isotropic springs k at +-a its frequencies are the roots of
I_d w^2 -+ Omega I_p w - 2 k a^2 = 0 (upper sign forward).

For a symmetric rotor (z_1 = -z_2 = -a) on identical bearings the translation and the tilt
separate exactly: the cylindrical modes are those of the mass per bearing m/2
(:attr:`RigidRotor.cylindrical_mass`) and, without gyroscopics, the conical modes those of
the mass I_d/(2 a^2) (:attr:`RigidRotor.conical_mass`), each on one bearing, which is how
the one-mass-per-bearing models of :mod:`stabkit.models` are used for such rotors.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating
   Machines, Cambridge University Press (2010), ch. 3: the rigid rotor on flexible supports,
   cylindrical and conical modes, gyroscopic coupling.
.. [2] T. Waumans, J. Peirs, F. Al-Bender, D. Reynaerts, "Aerodynamic journal bearing with a
   flexible, damped support operating at 7.2 million DN", J. Micromech. Microeng. 21 (2011)
   104014, section 4.1 (steel rotor, d = 6 mm, L = 30 mm, m = 6.67 g) and section 4.5
   (polar inertia 30.00 g mm^2) (seed document 002).
"""

from __future__ import annotations

from dataclasses import dataclass

import control as ct
import numpy as np

from .errors import InputError
from .errors import positive as _positive
from .film.coefficients import FilmCoefficients
from .film.impedance import RationalImpedance
from .models import (
    _MOTION,
    _bush_links,
    _link,
    bush_block,
    film_block,
    impedance_film_block,
    support_block,
)
from .stability import ModalAnalysis, Mode, modal_analysis

__all__ = ["RigidRotor", "RigidRotorMode", "RigidRotorModes", "RigidRotorSystem",
           "rigid_rotor_block", "rigid_rotor_modes", "two_bearing_model"]

_STATES = ["x", "y", "theta_x", "theta_y", "vx", "vy", "theta_vx", "theta_vy"]
_EXT = ["Fx_ext", "Fy_ext", "Mx_ext", "My_ext"]
_BEARINGS = (1, 2)


def _finite(name: str, value, unit: str) -> float:
    """``value`` as a float, or an InputError if it is not a finite number."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        v = np.nan
    if isinstance(value, bool) or not np.isfinite(v):
        raise InputError(f"{name} must be a finite number [{unit}], got {value!r}.")
    return v


def _station_matrix(z) -> np.ndarray:
    """T(z), shape (..., 2, 4): q = (x, y, theta_x, theta_y) -> (u, v) at axial position z."""
    z = np.asarray(z, dtype=float)
    T = np.zeros(z.shape + (2, 4))
    T[..., 0, 0] = T[..., 1, 1] = 1.0
    T[..., 0, 3] = z
    T[..., 1, 2] = -z
    return T


@dataclass(frozen=True)
class RigidRotor:
    """Rigid, axially symmetric rotor on two bearings.

    Parameters
    ----------
    mass : float
        Rotor mass m [kg].
    polar_inertia : float
        Polar moment of inertia I_p about the spin axis [kg m^2]; 0 <= I_p <= 2 I_d (the
        thin-disc limit of an axially symmetric body).
    diametral_inertia : float
        Diametral (transverse) moment of inertia I_d about the centre of mass [kg m^2].
    bearing_positions : (float, float)
        Axial positions z_1 < z_2 of the two bearings, measured from the centre of mass [m].

    References
    ----------
    .. [1] Friswell et al., Dynamics of Rotating Machines (2010), ch. 3.

    Examples
    --------
    >>> from stabkit.rotor import RigidRotor
    >>> rotor = RigidRotor.cylinder(6e-3, 30e-3)     # the seed paper's steel spindle
    >>> round(rotor.mass * 1e3, 2), round(rotor.polar_inertia * 1e9, 2)   # g, g mm^2
    (6.66, 29.96)
    """

    mass: float
    polar_inertia: float
    diametral_inertia: float
    bearing_positions: tuple[float, float]

    def __post_init__(self) -> None:
        object.__setattr__(self, "mass", _positive("rotor mass", self.mass, "kg"))
        object.__setattr__(self, "diametral_inertia",
                           _positive("diametral inertia", self.diametral_inertia, "kg m^2"))
        ip = _finite("polar inertia", self.polar_inertia, "kg m^2")
        if not 0 <= ip <= 2 * self.diametral_inertia:
            raise InputError(f"polar inertia must lie in [0, 2 * diametral inertia] = "
                             f"[0, {2 * self.diametral_inertia:.6g}] kg m^2 for an axially "
                             f"symmetric rigid body, got {ip:.6g} kg m^2.")
        object.__setattr__(self, "polar_inertia", ip)
        pos = self.bearing_positions
        if np.ndim(pos) != 1 or len(pos) != 2:
            raise InputError(f"bearing positions must be two axial positions (z_1, z_2) [m], "
                             f"got {pos!r}.")
        z1, z2 = (_finite("bearing position", z, "m") for z in pos)
        if not z1 < z2:
            raise InputError(f"bearing positions must be distinct and ordered, z_1 < z_2 [m], "
                             f"got ({z1:.6g}, {z2:.6g}).")
        object.__setattr__(self, "bearing_positions", (z1, z2))

    @classmethod
    def cylinder(cls, diameter: float, length: float,
                 bearing_positions: tuple[float, float] | None = None, *,
                 density: float | None = None, mass: float | None = None) -> RigidRotor:
        """Solid cylinder: m = rho pi d^2 L / 4, I_p = m d^2 / 8, I_d = m (3 r^2 + L^2) / 12.

        Parameters
        ----------
        diameter : float
            Diameter d [m].
        length : float
            Length L [m].
        bearing_positions : (float, float), optional
            Bearing positions from the centre of mass [m]; the ends (-L/2, L/2) by default.
        density : float, optional
            Density rho [kg/m^3]; 7850 (steel) when neither it nor ``mass`` is given.
        mass : float, optional
            Mass [kg] instead of the density (a hollow or composite rotor of that size).

        Returns
        -------
        RigidRotor

        References
        ----------
        .. [1] Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, sections 4.1 and
           4.5: d = 6 mm, L = 30 mm steel gives m = 6.67 g and I_p = 30.00 g mm^2.
        """
        d = _positive("cylinder diameter", diameter, "m")
        L = _positive("cylinder length", length, "m")
        if density is not None and mass is not None:
            raise InputError("give the cylinder's density or its mass, not both.")
        if mass is None:
            rho = _positive("density", 7850.0 if density is None else density, "kg/m^3")
            mass = rho * np.pi * d**2 * L / 4
        m = _positive("rotor mass", mass, "kg")
        positions = (-L / 2, L / 2) if bearing_positions is None else bearing_positions
        return cls(m, m * d**2 / 8, m * (3 * (d / 2) ** 2 + L**2) / 12, positions)

    @property
    def cylindrical_mass(self) -> float:
        """Mass per bearing of the cylindrical (translation) mode m/2 [kg]."""
        return self.mass / 2

    @property
    def conical_mass(self) -> float:
        """Equivalent mass per bearing of the conical mode I_d/(z_1^2 + z_2^2) [kg].

        On identical bearings of stiffness k a tilt about the centre of mass has the
        frequency sqrt(k / m_c); for symmetric bearings at +-a, m_c = I_d/(2 a^2).
        """
        z1, z2 = self.bearing_positions
        return self.diametral_inertia / (z1**2 + z2**2)


def rigid_rotor_block(rotor: RigidRotor, speed: float, name: str = "rotor") -> ct.StateSpace:
    """The rigid rotor at speed Omega as a python-control block.

    Parameters
    ----------
    rotor : RigidRotor
        Mass, inertias and bearing positions.
    speed : float
        Shaft speed Omega [rad/s] (positive from x towards y); it enters the gyroscopic
        coupling Omega I_p.
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        States ``x, y`` [m], ``theta_x, theta_y`` [rad] of the centre of mass and their
        rates ``vx, vy`` [m/s], ``theta_vx, theta_vy`` [rad/s]; inputs ``Fx_film1, Fy_film1,
        Fx_film2, Fy_film2`` (film force on the journal at each bearing) [N] and
        ``Fx_ext, Fy_ext`` [N], ``Mx_ext, My_ext`` [N m] (external force and moment at the
        centre of mass, e.g. static and couple unbalance); outputs the journal motion at
        each bearing ``x1, y1, vx1, vy1, x2, y2, vx2, vy2`` [m, m/s].
    """
    omega = _finite("speed", speed, "rad/s")
    m, ip, idia = rotor.mass, rotor.polar_inertia, rotor.diametral_inertia
    Minv = np.diag(1.0 / np.array([m, m, idia, idia]))
    G = np.zeros((4, 4))
    G[2, 3], G[3, 2] = omega * ip, -omega * ip
    T = _station_matrix(rotor.bearing_positions)
    zero = np.zeros((4, 4))
    A = np.block([[zero, np.eye(4)], [zero, -Minv @ G]])
    B = np.vstack([np.zeros((4, 8)), Minv @ np.hstack([T[0].T, T[1].T, np.eye(4)])])
    C = np.vstack([np.kron(np.eye(2), T[j]) for j in range(2)])
    inputs = [f"F{d}_film{j}" for j in _BEARINGS for d in "xy"] + _EXT
    outputs = [f"{s}{j}" for j in _BEARINGS for s in ("x", "y", "vx", "vy")]
    return ct.ss(A, B, C, np.zeros((8, 8)), name=name, states=_STATES, inputs=inputs,
                 outputs=outputs)


def _film_block(film, relative: bool, name: str) -> ct.StateSpace:
    if isinstance(film, RationalImpedance):
        return impedance_film_block(film, relative, name)
    if isinstance(film, FilmCoefficients):
        return film_block(film, relative, name)
    raise InputError(f"each film must be FilmCoefficients or RationalImpedance, got "
                     f"{type(film).__name__}.")


def _two_films(films) -> tuple:
    films = tuple(films) if isinstance(films, (tuple, list)) else (films,)
    if len(films) != 2:
        raise InputError(f"a rigid rotor on two bearings needs two films (one per bearing), "
                         f"got {len(films)}.")
    return films


def _is_single(value) -> bool:
    """True for one support or bush value: a number, a 2x2 matrix or a RationalImpedance."""
    if isinstance(value, RationalImpedance):
        return True
    try:
        return np.shape(value) in ((), (2, 2))
    except ValueError:                       # a ragged sequence
        return False


def _per_bearing(name: str, value) -> tuple:
    """(bearing 1, bearing 2) from one value for both or a pair of values."""
    if (isinstance(value, (tuple, list)) and len(value) == 2
            and all(_is_single(v) for v in value)):
        return tuple(value)
    if _is_single(value):
        return (value, value)
    raise InputError(f"{name} must be one value for both bearings (a number or a 2x2 matrix) "
                     f"or a pair of them, one per bearing, got {value!r}.")


def _bushes(bush_mass, support_stiffness, support_damping) -> list:
    """[(m_b, k_e, c_e) of bearing 1, same of bearing 2], or [None, None] for rigid mounts."""
    parts = (bush_mass, support_stiffness, support_damping)
    if all(p is None for p in parts):
        return [None, None]
    if any(p is None for p in parts):
        raise InputError("bush_mass, support_stiffness and support_damping must be given "
                         "together (or none of them for rigidly mounted films).")
    masses = [_positive("bush mass", m, "kg") for m in _per_bearing("bush mass", bush_mass)]
    return list(zip(masses, _per_bearing("support stiffness", support_stiffness),
                    _per_bearing("support damping", support_damping), strict=True))


def two_bearing_model(rotor: RigidRotor, speed: float, films, bush_mass=None,
                      support_stiffness=None, support_damping=None) -> ct.StateSpace:
    """Rigid rotor on two fluid films, each rigidly mounted or in a bush on a support.

    Bearing j (1 or 2) has the blocks ``film{j}``, ``bush{j}`` and ``support{j}`` of
    :mod:`stabkit.models`, joined to the rotor block by :func:`control.interconnect`.

    Parameters
    ----------
    rotor : RigidRotor
        The rotor.
    speed : float
        Shaft speed Omega [rad/s], for the gyroscopic coupling (the films are taken as
        given: evaluate them at the same speed).
    films : (FilmCoefficients or RationalImpedance, same)
        Film at bearing 1 and at bearing 2 (constant coefficients, or a fitted
        frequency-dependent gas-film model whose states join the model).
    bush_mass : float or (float, float), optional
        Bush mass m_b [kg], for both bearings or one per bearing; None for rigidly mounted
        films.
    support_stiffness : float, array_like (2, 2), RationalImpedance, or a pair of them
        Support stiffness k_e [N/m] (see :func:`stabkit.models.support_block`); needed with
        ``bush_mass``.
    support_damping : float, array_like (2, 2), or a pair of them
        Support damping c_e [N s/m]; needed with ``bush_mass``.

    Returns
    -------
    control.StateSpace
        States ``rotor_*`` (and ``bush{j}_*``, ``film{j}_*``, ``support{j}_*`` where those
        blocks have states); inputs ``Fx_ext, Fy_ext`` [N], ``Mx_ext, My_ext`` [N m] at the
        centre of mass; outputs ``x1, y1, x2, y2`` (journal at each bearing) and, on a
        support, ``xb1, yb1, xb2, yb2`` (bushes) [m].
    """
    films = _two_films(films)
    bushes = _bushes(bush_mass, support_stiffness, support_damping)
    relative = bushes[0] is not None
    blocks = [rigid_rotor_block(rotor, speed)]
    connections = []
    for j, film, bush in zip(_BEARINGS, films, bushes, strict=True):
        f = f"film{j}"
        blocks.append(_film_block(film, relative, f))
        connections += (_link(f, "rotor", [(sig, f"{sig}{j}") for sig, _ in _MOTION])
                        + _link("rotor", f, [(f"Fx_film{j}", "Fx"), (f"Fy_film{j}", "Fy")]))
        if bush is not None:
            b, sup = f"bush{j}", f"support{j}"
            blocks += [bush_block(bush[0], b), support_block(bush[1], bush[2], sup)]
            connections += _bush_links(f, b, sup)
    outlist = [f"rotor.{s}{j}" for j in _BEARINGS for s in "xy"]
    outputs = [f"{s}{j}" for j in _BEARINGS for s in "xy"]
    if relative:
        outlist += [f"bush{j}.{s}" for j in _BEARINGS for s in "xy"]
        outputs += [f"{s}b{j}" for j in _BEARINGS for s in "xy"]
    return ct.interconnect(blocks, connections=connections,
                           inplist=[f"rotor.{u}" for u in _EXT], inputs=_EXT,
                           outlist=outlist, outputs=outputs, name="two_bearing")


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
        return _station_matrix(z) @ self.amplitudes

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
    """
    names = [f"rotor_{s}" for s in _STATES[:4]]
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
        uv = _station_matrix(rotor.bearing_positions) @ q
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
    >>> from stabkit.rotor import RigidRotor, RigidRotorSystem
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
        films = _two_films(self.films)
        if not all(isinstance(f, FilmCoefficients) for f in films):
            raise InputError("films must be two FilmCoefficients (frequency-dependent films "
                             "go in film_models).")
        object.__setattr__(self, "films", films)
        _bushes(self.bush_mass, self.support_stiffness, self.support_damping)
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
