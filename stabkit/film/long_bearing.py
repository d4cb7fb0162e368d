"""Infinitely long journal bearing: Sommerfeld, Gumbel and Swift-Stieber films.

Laminar, isoviscous and incompressible; per unit length, coefficients in the load frame as
K c / W and C c omega / W (derivation of the coefficients from the film forces in
:mod:`stabkit.film.load_frame`). A reference for tests and quick estimates.

References
----------
.. [1] H. J. Sneck, J. H. Vohr, "Hydrodynamic lubrication", CRC Handbook of Lubrication,
   Vol. II, CRC Press (1983): eqs. 29-31 (linearised coefficients), eqs. 40-41 and 56-58
   (threshold of instability) (seed document 000).
.. [2] A. Sommerfeld, "Zur hydrodynamischen Theorie der Schmiermittelreibung", Z. Math. Phys.
   50 (1904) 97-155; H. W. Swift, "The stability of lubricating films in journal bearings",
   Proc. Inst. Civ. Eng. 233 (1932) 267-288; W. Stieber, Das Schwimmlager, VDI (1933).
.. [3] A. A. Raimondi, J. Boyd, "A solution for the finite journal bearing and its application
   to analysis and design, III", ASLE Trans. 1 (1958) 194-209 (L/D = infinity data, used as a
   check in the tests).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from scipy.optimize import brentq

from ..errors import InputError
from .coefficients import FilmCoefficients
from .load_frame import (dimensional_coefficients, eccentricity_array, load_frame_coefficients,
                         plot_load_frame_coefficients, to_list, whirl_threshold)

__all__ = ["LongBearing", "long_bearing"]

# Swift-Stieber root of tan(theta_2) = theta_2 in (pi, 3 pi / 2): film end as eps -> 0.
_THETA2_SMALL_ECC = float(brentq(lambda t: np.sin(t) - t * np.cos(t), np.pi + 0.1,
                                 1.5 * np.pi - 1e-9, xtol=1e-15))

_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(64)


@dataclass(frozen=True)
class LongBearing:
    """Infinitely long journal bearing, per eccentricity and per unit length.

    Per unit length the load is W' = W / L and the Sommerfeld number is
    S = mu N D (R/c)^2 / W' (the usual S with W = W' L), the load number W' c^2 /
    (mu omega R^3) = 1 / (pi S); the coefficients per unit length K', C' are made
    dimensionless with W': K' c / W' and C' omega c / W' (which is K c / W for any length).

    Attributes
    ----------
    eps : ndarray
        Eccentricity ratio [-] (input).
    film : str
        'full' (Sommerfeld), 'half' (Gumbel) or 'reynolds' (Swift-Stieber) (input).
    sommerfeld : ndarray
        S = mu N D (R/c)^2 / W' with N in rev/s [-].
    attitude : ndarray
        Attitude angle, journal centre ahead of the load in the direction of rotation [rad].
    load : ndarray
        W' c^2 / (mu omega R^3) [-].
    film_end : ndarray
        End of the pressurised film, from the maximum film thickness in the direction of
        rotation [rad]: 2 pi (full), pi (half), the cavitation angle (reynolds).
    friction_variable : ndarray
        (R/c) f of the journal: Couette shear over the full 2 pi film plus the pressure
        term, 2 pi^2 S / sqrt(1 - eps^2) + eps sin(attitude) / 2 [-].
    K, C : ndarray
        K c / W and C c omega / W in the load frame, shape eps.shape + (2, 2) [-].
    whirl_ratio, lund_critical_mass, dimensionless_critical_mass : ndarray
        Rigid-rotor threshold as in :class:`stabkit.film.short_bearing.ShortBearing` (mass
        per unit length when the coefficients are per unit length).
    """

    eps: np.ndarray
    film: str
    sommerfeld: np.ndarray
    attitude: np.ndarray
    load: np.ndarray
    film_end: np.ndarray
    friction_variable: np.ndarray
    K: np.ndarray
    C: np.ndarray
    whirl_ratio: np.ndarray
    lund_critical_mass: np.ndarray
    dimensionless_critical_mass: np.ndarray

    def film_coefficients(self, load_per_length: float, clearance: float, speed: float,
                          load_angle: float = -np.pi / 2) -> FilmCoefficients:
        """Dimensional coefficients per unit length, inertial frame, for a scalar ``eps``.

        Parameters
        ----------
        load_per_length : float
            Static load per unit length W' [N/m].
        clearance : float
            Radial clearance c [m].
        speed : float
            Shaft speed omega [rad/s].
        load_angle : float, optional
            Direction of the load on the journal from +x towards +y [rad].

        Returns
        -------
        FilmCoefficients
            K' [N/m per m], C' [N s/m per m].
        """
        return dimensional_coefficients(self.K, self.C, load_per_length, clearance, speed,
                                        load_angle)

    def to_dict(self) -> dict:
        """Plain-Python form for JSON output."""
        return {k: to_list(getattr(self, k)) for k in self.__dataclass_fields__}

    def plot(self, ax=None):
        """K c/W and C c omega/W against eps on two axes.

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            The stiffness panel and the damping panel; a new figure by default.

        Returns
        -------
        ndarray or sequence of matplotlib.axes.Axes
            The two panels drawn on (stiffness, damping).
        """
        return plot_load_frame_coefficients(self.eps, self.K, self.C,
                                            f"infinitely long bearing, {self.film} film", ax)


def _gamma_nodes(e: float, g2: float):
    """Film quantities at Gauss nodes of the Sommerfeld variable gamma in [0, g2].

    1 + eps cos(theta) = (1 - eps^2) / (1 - eps cos(gamma)) turns every integrand of the
    long bearing into a trigonometric polynomial in gamma, integrated to round-off.
    """
    q = 1 - e * e
    sq = np.sqrt(q)
    gam = 0.5 * g2 * (_GL_NODES + 1)
    w = 0.5 * g2 * _GL_WEIGHTS
    s = 1 - e * np.cos(gam)
    H = q / s
    dtheta = sq / s
    sin_t = sq * np.sin(gam) / s
    cos_t = (np.cos(gam) - e) / s
    return H, sin_t, cos_t, w * dtheta


def _swift_stieber(e: float, v: float) -> tuple[float, float, float]:
    """(F_r, F_t, theta_2) of the long Swift-Stieber film, units 6 mu omega R^3 / c^2.

    H^3 P' = H + 2 v sin(theta) + A with P = p c^2 / (6 mu omega R^2), v = eps_dot / omega,
    P(0) = 0 at the maximum film thickness, P(theta_2) = P'(theta_2) = 0 at rupture.
    By parts, F_r = -int P' sin(theta), F_t = int P' cos(theta) over [0, theta_2].
    """
    q = 1 - e * e
    sq = np.sqrt(q)

    def end(g2):
        s2 = 1 - e * np.cos(g2)
        return q / s2, sq * np.sin(g2) / s2

    def dP(g2):
        H, st, ct, w = _gamma_nodes(e, g2)
        H2, st2 = end(g2)
        return (H + 2 * v * st - H2 - 2 * v * st2) / H**3, st, ct, w

    def residual(g2):
        d, _, _, w = dP(g2)
        return float(np.sum(w * d))

    g2 = brentq(residual, np.pi, 2 * np.pi, xtol=1e-15, rtol=4 * np.finfo(float).eps,
                maxiter=200)
    d, st, ct, w = dP(g2)
    theta2 = float(np.arctan2(sq * np.sin(g2), np.cos(g2) - e) % (2 * np.pi))
    return -float(np.sum(w * d * st)), float(np.sum(w * d * ct)), theta2


def _long_reynolds_rt(e: np.ndarray):
    shape = e.shape
    out = {k: np.empty(e.size) for k in ("a_r", "a_t", "da_r", "da_t", "b_r", "b_t", "th2")}
    for i, ei in enumerate(e.ravel()):
        if ei == 0:
            for arr in out.values():
                arr[i] = 0.0
            out["th2"][i] = _THETA2_SMALL_ECC
            continue
        a_r, a_t, th2 = _swift_stieber(ei, 0.0)
        h = 1e-5 * min(ei, 1 - ei)
        p, m = _swift_stieber(ei + h, 0.0), _swift_stieber(ei - h, 0.0)
        hv = 1e-5 * ei
        pv, mv = _swift_stieber(ei, hv), _swift_stieber(ei, -hv)
        out["a_r"][i], out["a_t"][i], out["th2"][i] = a_r, a_t, th2
        out["da_r"][i], out["da_t"][i] = (p[0] - m[0]) / (2 * h), (p[1] - m[1]) / (2 * h)
        out["b_r"][i], out["b_t"][i] = (pv[0] - mv[0]) / (2 * hv), (pv[1] - mv[1]) / (2 * hv)
    return {k: v.reshape(shape) for k, v in out.items()}


def long_bearing(eps, film: Literal["full", "half", "reynolds"] = "full") -> LongBearing:
    """Infinitely long journal bearing: Sommerfeld, Gumbel or Swift-Stieber film.

    Without side leakage the Reynolds equation is an ODE in theta
    (:mod:`stabkit.film.load_frame`). With P = p c^2 / (6 mu omega R^2) and
    v = eps_dot / omega,

        H^3 dP/dtheta = (1 - 2 phi_dot/omega) H + 2 v sin(theta) + A,

    with the pressure datum P = 0 at the maximum film thickness (theta = 0, moving with the
    line of centres). Forces in units of 6 mu omega R^3 / c^2 per unit length:

    * ``'full'`` (Sommerfeld 2 pi film, P periodic; negative pressures kept):
      F_r = -v 2 pi / (1 - eps^2)^(3/2), F_t = (1 - 2 phi_dot/omega) 2 pi eps /
      ((2 + eps^2) (1 - eps^2)^(1/2)); attitude pi/2, S = (2 + eps^2) (1 - eps^2)^(1/2) /
      (12 pi^2 eps), friction (R/c) f = (1 + 2 eps^2) / (3 eps).
    * ``'half'`` (Gumbel: the same pressure, negative part discarded, so the film is
      0 < theta < pi at equilibrium): F_r = -(1 - 2 phi_dot/omega) 2 eps^2 / ((2 + eps^2)
      (1 - eps^2)) - v pi / (1 - eps^2)^(3/2), F_t = (1 - 2 phi_dot/omega) pi eps /
      ((2 + eps^2) (1 - eps^2)^(1/2)) + v 4 / ((1 - eps) (1 + eps)^2);
      tan(attitude) = pi (1 - eps^2)^(1/2) / (2 eps).
    * ``'reynolds'`` (Swift-Stieber: P = dP/dtheta = 0 at the rupture angle theta_2, found
      by root finding; the integrals are evaluated in Sommerfeld's variable by Gauss
      quadrature to round-off; the eps- and v-derivatives are central differences with
      relative steps 1e-5, accurate to about 1e-9).

    Parameters
    ----------
    eps : float or array_like
        Eccentricity ratio in [0, 1) [-].
    film : {'full', 'half', 'reynolds'}, optional
        Film model (default 'full').

    Returns
    -------
    LongBearing
        Characteristics per unit length and coefficients in the load frame.

    Raises
    ------
    InputError
        If ``eps`` is outside [0, 1) or ``film`` is unknown.

    Notes
    -----
    The full film has no direct stiffness (K_11 = K_22 = 0), no cross damping, and its
    critical mass is zero: a rigid rotor on it is unstable at every speed. The Gumbel
    film's damping is *not* symmetric (C_12 != C_21): under squeeze the truncated Sommerfeld
    pressure does not vanish at the downstream end of the pi film, so its tangential squeeze
    force 4 v / ((1 - eps)(1 + eps)^2) has no radial counterpart; this depends on the
    datum convention (P = 0 at the maximum film thickness), which is stated above. The
    Swift-Stieber damping is symmetric. Light-load threshold whirl ratios: 1/2 (full;
    generally nu^2/omega^2 = (2 - eps^2 + 2 eps^4) / (2 (2 + eps^2)^2)), sqrt(1/4 + 1/pi^2)
    = 0.593 (half, from the asymmetric damping) and about 0.587 (reynolds): the infinitely
    long pi and Reynolds films do not reproduce the handbook's "close to half speed" of
    finite bearings at light load. As eps -> 0 the Swift-Stieber film ends at
    tan(theta_2) = theta_2 (257.5 deg), the attitude tends to 70.9 deg and, the radial
    force being linear in eps, the direct stiffness stays finite (0.741 in units of
    6 mu omega R^3 / c^3 per unit length). At eps = 0 the load-normalised coefficients are
    NaN (no load), S is inf and the attitude is its limit.

    References
    ----------
    .. [1] Sommerfeld (1904); Swift (1932); Stieber (1933).
    .. [2] Raimondi and Boyd (1958), L/D = infinity.
    .. [3] Sneck and Vohr (1983), handbook eqs. 29-31 (seed 000).
    """
    e = eccentricity_array(eps)
    if film not in ("full", "half", "reynolds"):
        raise InputError(f"film must be 'full', 'half' or 'reynolds', got {film!r}.")
    q = 1.0 - e * e
    two = 2 + e * e
    if film == "full":
        a_r = np.zeros_like(e)
        a_t = 2 * np.pi * e / (two * np.sqrt(q))
        da_r = np.zeros_like(e)
        da_t = 2 * np.pi * (2 - e * e + 2 * e**4) / (two**2 * q**1.5)
        a_r_e, a_t_e = np.zeros_like(e), 2 * np.pi / (two * np.sqrt(q))
        b_r, b_t = -2 * np.pi / q**1.5, np.zeros_like(e)
        end = np.full_like(e, 2 * np.pi)
    elif film == "half":
        D = two * q
        a_r = -2 * e * e / D
        a_t = np.pi * e / (two * np.sqrt(q))
        da_r = -4 * e * (2 + e**4) / D**2
        da_t = np.pi * (2 - e * e + 2 * e**4) / (two**2 * q**1.5)
        a_r_e, a_t_e = -2 * e / D, np.pi / (two * np.sqrt(q))
        b_r, b_t = -np.pi / q**1.5, 4 / ((1 - e) * (1 + e) ** 2)
        end = np.full_like(e, np.pi)
    else:
        r = _long_reynolds_rt(e)
        a_r, a_t, da_r, da_t, b_r, b_t = (r[k] for k in ("a_r", "a_t", "da_r", "da_t",
                                                          "b_r", "b_t"))
        with np.errstate(divide="ignore", invalid="ignore"):
            a_r_e, a_t_e = a_r / e, a_t / e
        end = r["th2"]
    phi, W, K, C = load_frame_coefficients(a_r, a_t, da_r, da_t, a_r_e, a_t_e, b_r, b_t)
    zero = e == 0
    if film == "reynolds":
        t2 = _THETA2_SMALL_ECC
        phi0 = np.arctan2((t2 - np.sin(t2) * np.cos(t2)) / 2,
                          np.sin(t2) ** 2 / 2 - np.cos(t2) * (1 - np.cos(t2)))
    else:
        phi0 = np.pi / 2
    phi = np.where(zero, phi0, phi)
    K = np.where(zero[..., None, None], np.nan, K)
    C = np.where(zero[..., None, None], np.nan, C)
    load = 6 * W                                  # W' c^2 / (mu omega R^3)
    with np.errstate(divide="ignore"):
        S = 1.0 / (np.pi * load)
    friction = 2 * np.pi**2 * S / np.sqrt(q) + e * np.sin(phi) / 2
    whirl, m_c = whirl_threshold(K, C)
    return LongBearing(eps=e, film=film, sommerfeld=S, attitude=phi, load=load, film_end=end,
                       friction_variable=friction, K=K, C=C, whirl_ratio=whirl,
                       lund_critical_mass=m_c, dimensionless_critical_mass=np.sqrt(m_c))
