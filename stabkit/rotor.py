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

The rotor's python-control model is :func:`stabkit.models.two_bearing_model`; its modes,
labelled cylindrical or conical, are :func:`stabkit.rigid_modes.rigid_rotor_modes`.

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

import numpy as np

from .errors import InputError, finite, shown
from .errors import positive as _positive

__all__ = ["RigidRotor", "station_matrix"]


def station_matrix(z) -> np.ndarray:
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
        ip = finite("polar inertia", self.polar_inertia, "kg m^2")
        if not 0 <= ip <= 2 * self.diametral_inertia:
            raise InputError(f"polar inertia must lie in [0, 2 * diametral inertia] = "
                             f"[0, {2 * self.diametral_inertia:.6g}] kg m^2 for an axially "
                             f"symmetric rigid body, got {ip:.6g} kg m^2.")
        object.__setattr__(self, "polar_inertia", ip)
        pos = self.bearing_positions
        if np.ndim(pos) != 1 or len(pos) != 2:
            raise InputError(f"bearing positions must be two axial positions (z_1, z_2) [m], "
                             f"got {shown(pos)}.")
        z1, z2 = (finite("bearing position", z, "m") for z in pos)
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
