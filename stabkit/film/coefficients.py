"""Linearised fluid-film coefficients and their sign convention.

Convention (the one place where it is stated)
---------------------------------------------
Inertial axes x and y, the shaft turning from x towards y. The film force on the journal is

    f = f0 - K q - C q_dot,

where q = (x - x_b, y - y_b) is the journal displacement relative to the bush and f0 the
static film force. With this sign the seed paper's rigid-support equations (Waumans et al.,
eqs. 1-4) read M q_ddot + C q_dot + K q = 0, and its isotropic film (eq. 3) is

    K = [[k_ii, k_ij], [-k_ij, k_ii]],   C = [[c_ii, c_ij], [-c_ij, c_ii]],

a positive k_ij driving forward (x -> y) whirl.

Load frame (Lund)
-----------------
Published tables give coefficients in the load frame: axis 1 along the static load on the
journal, axis 2 ninety degrees ahead of it in the direction of rotation. With the load acting
at angle alpha from +x towards +y (gravity along -y: alpha = -90 deg), the frame's axes in
inertial coordinates are the columns of R = [[cos a, -sin a], [sin a, cos a]], and
K = R K_load R^T (likewise C). Dimensionless coefficients are K_bar = K c / W and
C_bar = C c omega / W, with W the load, c the radial clearance and omega the shaft speed.

References
----------
.. [1] T. Waumans, J. Peirs, F. Al-Bender, D. Reynaerts, "Aerodynamic journal bearing with a
   flexible, damped support operating at 7.2 million DN", J. Micromech. Microeng. 21 (2011)
   104014, eqs. 1-4 (seed document 002).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError

__all__ = ["FilmCoefficients", "load_frame_rotation"]


def load_frame_rotation(load_angle: float) -> np.ndarray:
    """R whose columns are the load-frame axes in inertial coordinates.

    Parameters
    ----------
    load_angle : float
        Direction of the static load on the journal, from +x towards +y [rad].
    """
    c, s = np.cos(load_angle), np.sin(load_angle)
    return np.array([[c, -s], [s, c]])


def _matrix(name: str, value) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if a.shape != (2, 2):
        raise InputError(f"{name} must be a 2x2 matrix, got shape {a.shape}.")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} must be finite, got {a.tolist()}.")
    return a


@dataclass(frozen=True)
class FilmCoefficients:
    """Stiffness and damping of a fluid film about one operating point.

    Parameters
    ----------
    K : array_like, shape (2, 2)
        Stiffness matrix [N/m], rows force (x, y), columns displacement (x, y).
    C : array_like, shape (2, 2)
        Damping matrix [N s/m].
    speed : float, optional
        Shaft speed at which the coefficients hold [rad/s].
    whirl_freq : float, optional
        Perturbation (whirl) frequency at which they were evaluated [rad/s]; None when the
        film is frequency independent (incompressible).

    Notes
    -----
    The force on the journal is f = f0 - K q - C q_dot (module docstring).

    Examples
    --------
    A centred film (seed eq. 3): equal direct terms, skew cross-coupling.

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> film.K
    array([[472000.,  77000.],
           [-77000., 472000.]])
    >>> film.k_cross, film.is_isotropic
    (77000.0, True)
    """

    K: np.ndarray
    C: np.ndarray
    speed: float | None = None
    whirl_freq: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "K", _matrix("film stiffness K", self.K))
        object.__setattr__(self, "C", _matrix("film damping C", self.C))
        for name in ("speed", "whirl_freq"):
            v = getattr(self, name)
            if v is not None and not (np.isfinite(v) and v >= 0):
                raise InputError(f"film {name} must be a finite non-negative number, got {v}.")

    @classmethod
    def isotropic(cls, k_direct: float, k_cross: float, c_direct: float,
                  c_cross: float = 0.0, **kwargs) -> "FilmCoefficients":
        """Coefficients of a centred (symmetric) film, seed eq. 3.

        Parameters
        ----------
        k_direct, k_cross : float
            Direct k_ii and cross-coupled k_ij stiffness [N/m].
        c_direct, c_cross : float
            Direct c_ii and cross-coupled c_ij damping [N s/m].
        """
        K = [[k_direct, k_cross], [-k_cross, k_direct]]
        C = [[c_direct, c_cross], [-c_cross, c_direct]]
        return cls(K, C, **kwargs)

    @property
    def k_direct(self) -> float:
        """Mean direct stiffness k_ii = (k_xx + k_yy)/2 [N/m]."""
        return 0.5 * float(self.K[0, 0] + self.K[1, 1])

    @property
    def k_cross(self) -> float:
        """Skew cross-coupled stiffness k_ij = (k_xy - k_yx)/2 [N/m]."""
        return 0.5 * float(self.K[0, 1] - self.K[1, 0])

    @property
    def c_direct(self) -> float:
        """Mean direct damping c_ii = (c_xx + c_yy)/2 [N s/m]."""
        return 0.5 * float(self.C[0, 0] + self.C[1, 1])

    @property
    def c_cross(self) -> float:
        """Skew cross-coupled damping c_ij = (c_xy - c_yx)/2 [N s/m]."""
        return 0.5 * float(self.C[0, 1] - self.C[1, 0])

    @property
    def is_isotropic(self) -> bool:
        """True when K and C have the centred-film form of seed eq. 3 (to 1e-12)."""
        def iso(a: np.ndarray) -> bool:
            scale = max(np.abs(a).max(), 1e-300)
            return (abs(a[0, 0] - a[1, 1]) <= 1e-12 * scale
                    and abs(a[0, 1] + a[1, 0]) <= 1e-12 * scale)
        return iso(self.K) and iso(self.C)

    def in_load_frame(self, load_angle: float) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) in the load frame (module docstring) [N/m, N s/m].

        Parameters
        ----------
        load_angle : float
            Direction of the static load on the journal from +x towards +y [rad].
        """
        R = load_frame_rotation(load_angle)
        return R.T @ self.K @ R, R.T @ self.C @ R

    @classmethod
    def from_load_frame(cls, K, C, load_angle: float, **kwargs) -> "FilmCoefficients":
        """Coefficients given in the load frame, turned into the inertial frame.

        Parameters
        ----------
        K, C : array_like (2, 2)
            Stiffness [N/m] and damping [N s/m] in the load frame.
        load_angle : float
            Direction of the static load on the journal from +x towards +y [rad].
        """
        R = load_frame_rotation(load_angle)
        return cls(R @ np.asarray(K, float) @ R.T, R @ np.asarray(C, float) @ R.T, **kwargs)

    def dimensionless(self, load: float, clearance: float) -> tuple[np.ndarray, np.ndarray]:
        """(K c/W, C c omega/W) in the frame of the coefficients [-].

        Parameters
        ----------
        load : float
            Static load W [N].
        clearance : float
            Radial clearance c [m].
        """
        if not self.speed:
            raise InputError("dimensionless damping C c omega/W needs the film speed.")
        return self.K * clearance / load, self.C * clearance * self.speed / load

    def to_dict(self) -> dict:
        """Plain-Python form (SI units) for JSON output."""
        return {"K": self.K.tolist(), "C": self.C.tolist(), "speed": self.speed,
                "whirl_freq": self.whirl_freq}
