"""Short (Ocvirk) journal bearing with the half-Sommerfeld (pi) film, in closed form.

Laminar, isoviscous and incompressible; coefficients in the load frame as K c / W and
C c omega / W (derivation of the coefficients from the film forces in
:mod:`stabkit.film.load_frame`). A reference for tests and quick estimates.

References
----------
.. [1] H. J. Sneck, J. H. Vohr, "Hydrodynamic lubrication", CRC Handbook of Lubrication,
   Vol. II, CRC Press (1983): eqs. 8-10 and Table 3 (short bearing), eqs. 29-31
   (linearised coefficients), eqs. 40-41 and 56-58 (threshold of instability)
   (seed document 000).
.. [2] G. B. DuBois, F. W. Ocvirk, "Analytical derivation and experimental evaluation of
   short-bearing approximation for full journal bearings", NACA Report 1157 (1953).
.. [3] D. Childs, Turbomachinery Rotordynamics, Wiley (1993), and L. San Andres, Modern
   Lubrication Theory, Notes 7, Texas A&M University: the closed-form short-bearing
   coefficients attributed to J. W. Lund (used as a check in the tests).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import positive
from .coefficients import FilmCoefficients
from .load_frame import (dimensional_coefficients, eccentricity_array, load_frame_coefficients,
                         plot_load_frame_coefficients, to_list, whirl_threshold)

__all__ = ["ShortBearing", "short_bearing"]


@dataclass(frozen=True)
class ShortBearing:
    """Short (Ocvirk) journal bearing with a half-Sommerfeld (pi) film, per eccentricity.

    Arrays have the shape of ``eps`` (coefficients: that shape + (2, 2)).

    Attributes
    ----------
    eps : ndarray
        Eccentricity ratio e / c [-] (input).
    L_over_D : float
        Length-to-diameter ratio [-] (input).
    sommerfeld : ndarray
        Sommerfeld number S = mu N L D (R/c)^2 / W, N in rev/s [-].
    attitude : ndarray
        Attitude angle between the load and the line of centres, the journal centre lying
        ahead of the load in the direction of rotation [rad].
    load : ndarray
        Load number W c^2 / (mu omega R L^3) [-]; S = (D/L)^2 / (4 pi load).
    friction_variable : ndarray
        (R/c) f with f the friction coefficient of the journal [-]: Couette shear over the
        full 2 pi film (the cavitated region taken as full of lubricant, as in Petroff's
        law) plus the pressure-gradient shear of the pi film, 2 pi^2 S / sqrt(1 - eps^2)
        + eps sin(attitude) / 2.
    flow_variable : ndarray
        Q / (R c N L), Q the Couette flow entering the film at the maximum film thickness,
        pi (1 + eps) [-].
    side_flow_variable : ndarray
        Q_s / (R c N L), Q_s the side leakage through both ends, 2 pi eps [-].
    max_pressure_ratio : ndarray
        p_max / (W / (L D)) [-].
    max_pressure_angle : ndarray
        Position of the peak pressure from the maximum film thickness in the direction of
        rotation [rad].
    K : ndarray
        Stiffness K c / W in the load frame, rows force (1, 2), columns displacement [-].
    C : ndarray
        Damping C c omega / W in the load frame [-]; symmetric.
    whirl_ratio : ndarray
        Whirl frequency ratio nu / omega at the threshold of instability of a rigid rotor
        [-]; nan when there is no threshold.
    lund_critical_mass : ndarray
        Critical mass M_c c omega^2 / W of a rigid rotor (mass per bearing) [-]; inf when the
        rotor is stable at every mass, 0 when unstable at every mass.
    dimensionless_critical_mass : ndarray
        The handbook's form omega sqrt(c M_c / W) (its Fig. 15) = sqrt(lund_critical_mass).

    Notes
    -----
    At eps = 0 the film carries no load: S and the friction variable are inf, the attitude is
    its limit pi/2, and the load-normalised coefficients and threshold values are NaN (their
    small-eps behaviour is given in :func:`short_bearing`).
    """

    eps: np.ndarray
    L_over_D: float
    sommerfeld: np.ndarray
    attitude: np.ndarray
    load: np.ndarray
    friction_variable: np.ndarray
    flow_variable: np.ndarray
    side_flow_variable: np.ndarray
    max_pressure_ratio: np.ndarray
    max_pressure_angle: np.ndarray
    K: np.ndarray
    C: np.ndarray
    whirl_ratio: np.ndarray
    lund_critical_mass: np.ndarray
    dimensionless_critical_mass: np.ndarray

    def film_coefficients(self, load: float, clearance: float, speed: float,
                          load_angle: float = -np.pi / 2) -> FilmCoefficients:
        """Dimensional coefficients in the inertial frame, for a scalar ``eps``.

        Parameters
        ----------
        load : float
            Static load W on the bearing [N].
        clearance : float
            Radial clearance c [m].
        speed : float
            Shaft speed omega [rad/s].
        load_angle : float, optional
            Direction of the load on the journal from +x towards +y [rad]; the default
            -pi/2 is gravity along -y.

        Returns
        -------
        FilmCoefficients
            K = (K c/W) W/c [N/m], C = (C c omega/W) W/(c omega) [N s/m].
        """
        return dimensional_coefficients(self.K, self.C, load, clearance, speed, load_angle)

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
                                            f"short bearing, L/D = {self.L_over_D:g}", ax)


def short_bearing(eps, L_over_D: float) -> ShortBearing:
    """Static and dynamic characteristics of the short (Ocvirk) bearing, pi film.

    With the axial pressure gradient dominant (handbook eq. 8) the Reynolds equation
    integrates twice in z (z from the mid-plane, p = 0 at z = +-L/2, eqs. 9-10):

        p = (3 mu / h^3) (L^2/4 - z^2) [-(omega - 2 phi_dot) dh/dtheta - 2 c eps_dot cos(theta)]
          = (3 mu / c^2) (L^2/4 - z^2) [eps (omega - 2 phi_dot) sin(theta)
                                        - 2 eps_dot cos(theta)] / (1 + eps cos(theta))^3,

    kept where it is positive (half-Sommerfeld condition: 0 < theta < pi at equilibrium).
    Integrating over z and the pi film gives, in units of mu omega R L^3 / c^2,

        F_r = -(1 - 2 phi_dot/omega) eps^2 / (1 - eps^2)^2
              - (eps_dot/omega) pi (1 + 2 eps^2) / (2 (1 - eps^2)^(5/2))
        F_t = (1 - 2 phi_dot/omega) pi eps / (4 (1 - eps^2)^(3/2))
              + (eps_dot/omega) 2 eps / (1 - eps^2)^2,

    hence (the handbook's Table 3) the load W = (mu omega R L^3 / c^2) eps
    [pi^2 (1 - eps^2) + 16 eps^2]^(1/2) / (4 (1 - eps^2)^2), the attitude
    tan(phi) = pi (1 - eps^2)^(1/2) / (4 eps) and

        S (L/D)^2 = (1 - eps^2)^2 / (pi eps [pi^2 (1 - eps^2) + 16 eps^2]^(1/2)).

    The eight coefficients follow from the (r, t) derivatives
    (:mod:`stabkit.film.load_frame`); they equal Lund's closed forms with
    A0 = 4 / [pi^2 + (16 - pi^2) eps^2]^(3/2) (see Notes for the frame). In the load frame
    C is symmetric.

    Parameters
    ----------
    eps : float or array_like
        Eccentricity ratio e / c in [0, 1) [-].
    L_over_D : float
        Length-to-diameter ratio L / D > 0 [-]. The short-bearing theory is accurate for
        L/D up to about 0.5 and overestimates the load above.

    Returns
    -------
    ShortBearing
        Static characteristics, coefficients in the load frame and rigid-rotor threshold.

    Raises
    ------
    InputError
        If ``eps`` is outside [0, 1) or not finite, or ``L_over_D`` is not positive.

    Notes
    -----
    *Lund's forms and frames.* The widely reproduced closed forms [3] (K_xx = A0 [2 pi^2 +
    (16 - pi^2) eps^2], K_yy = A0 [pi^2 + (32 + pi^2) eps^2 + (32 - 2 pi^2) eps^4] /
    (1 - eps^2), C_xy = C_yx = -A0 [2 pi^2 + (4 pi^2 - 32) eps^2], ...) are written with y
    opposite to the load (upwards for a gravity load) and x ninety degrees ahead of the
    load in the direction of rotation (x -> y the direction of rotation). In the load frame
    used here (1 along the load, 2 ahead) that is K_22 = K_xx, K_11 = K_yy, K_12 = -K_yx,
    K_21 = -K_xy, and likewise for C; :meth:`ShortBearing.film_coefficients` with
    load_angle = -pi/2 reproduces them in the inertial frame.

    *Small eccentricity.* As eps -> 0 the attitude tends to pi/2, the whirl ratio to 1/2,
    K c/W -> [[4/pi, +inf], [-inf, 8/pi]] (cross terms like +-1/eps), C c omega/W ->
    [[+inf, 8/pi], [8/pi, +inf]] (direct terms like 2/eps), the critical mass
    M_c c omega^2 / W -> 24/pi. In the load-free units of mu omega R L^3 / c^3 the
    stiffness tends to the skew-symmetric [[0, pi/4], [-pi/4, 0]] (direct terms ~ eps and
    ~ 2 eps: not isotropic at first order) and the damping, in mu R L^3 / c^3, to the
    isotropic (pi/2) I, so k_ij / (c_ii omega) -> 1/2. A rigid rotor on short bearings is
    stable at every speed above eps ~ 0.756, where the threshold whirl ratio falls to zero.

    *Pressure peak.* p(theta, 0) is largest at cos(theta_m) = (1 - sqrt(1 + 24 eps^2)) /
    (4 eps), giving p_max / (W/(L D)) = 6 g (1 - eps^2)^2 / [pi^2 (1 - eps^2) + 16 eps^2]^(1/2)
    with g = sin(theta_m) / (1 + eps cos(theta_m))^3, independent of L/D.

    References
    ----------
    .. [1] Sneck and Vohr (1983), handbook eqs. 8-10, Table 3, eqs. 29-31 (seed 000).
    .. [2] DuBois and Ocvirk (1953), NACA Report 1157.
    .. [3] Childs (1993); San Andres, Modern Lubrication Theory, Notes 7.

    Examples
    --------
    >>> sb = short_bearing(0.5, 0.5)
    >>> round(float(sb.sommerfeld), 4)
    0.4242
    """
    e = eccentricity_array(eps)
    LD = positive("L_over_D", L_over_D, "-")
    q = 1.0 - e * e
    # static force (r, t) in units of mu omega R L^3 / c^2, its eps-derivative, a / eps
    a_r, a_t = -e * e / q**2, np.pi * e / (4 * q**1.5)
    da_r, da_t = -2 * e * (1 + e * e) / q**3, np.pi * (1 + 2 * e * e) / (4 * q**2.5)
    a_r_e, a_t_e = -e / q**2, np.pi / (4 * q**1.5)
    # squeeze force per unit eps_dot / omega
    b_r, b_t = -np.pi * (1 + 2 * e * e) / (2 * q**2.5), 2 * e / q**2
    phi, W, K, C = load_frame_coefficients(a_r, a_t, da_r, da_t, a_r_e, a_t_e, b_r, b_t)
    zero = e == 0
    phi = np.where(zero, np.pi / 2, phi)
    K = np.where(zero[..., None, None], np.nan, K)
    C = np.where(zero[..., None, None], np.nan, C)
    with np.errstate(divide="ignore"):
        S = (1.0 / LD) ** 2 / (4 * np.pi * W)
    friction = 2 * np.pi**2 * S / np.sqrt(q) + e * np.sin(phi) / 2
    u_m = -6 * e / (1 + np.sqrt(1 + 24 * e * e))     # cos(theta_m), rationalised
    theta_m = np.arccos(u_m)
    g = np.sin(theta_m) / (1 + e * u_m) ** 3
    p_ratio = 6 * g * q**2 / np.sqrt(np.pi**2 * q + 16 * e * e)
    whirl, m_c = whirl_threshold(K, C)
    return ShortBearing(
        eps=e, L_over_D=LD, sommerfeld=S, attitude=phi, load=W, friction_variable=friction,
        flow_variable=np.pi * (1 + e), side_flow_variable=2 * np.pi * e,
        max_pressure_ratio=p_ratio, max_pressure_angle=theta_m, K=K, C=C,
        whirl_ratio=whirl, lund_critical_mass=m_c,
        dimensionless_critical_mass=np.sqrt(m_c))
