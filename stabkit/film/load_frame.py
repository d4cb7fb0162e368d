"""Load-frame coefficients of the one-dimensional closed forms (short and long bearing).

Everything here is laminar, isoviscous and incompressible and uses the conventions of
:mod:`stabkit.film.coefficients`: the film force on the journal is f = f0 - K q - C q_dot,
and the coefficients are given in the **load frame** (axis 1 along the static load on the
journal, axis 2 ninety degrees ahead of it in the direction of rotation) in the
dimensionless forms K c / W and C c omega / W. :mod:`stabkit.film.short_bearing` and
:mod:`stabkit.film.long_bearing` give the film forces; this module turns them into
coefficients, the rigid-rotor threshold, dimensional coefficients and a plot.

Derivation (the extracted handbook text lost its equations; they are rebuilt
here). Theta is measured from the maximum film thickness in the direction of rotation, the
journal centre is at eccentricity e = eps c, the line of centres turns at phi_dot, and
H = h / c = 1 + eps cos(theta). The Reynolds equation with a turning journal and a moving
centre is

    d/dx (h^3 dp/dx) + d/dz (h^3 dp/dz) = 6 mu (omega - 2 phi_dot) dh/dtheta   (x = R theta)
                                          + 12 mu c eps_dot cos(theta),

so a whirl of the line of centres only replaces omega by omega - 2 phi_dot, and the radial
velocity enters as the squeeze term. Film forces are written in the (r, t) frame of the line
of centres (r towards the minimum film, t ninety degrees ahead), F_r = (1 - 2 phi_dot/omega)
a_r(eps) + (eps_dot/omega) b_r(eps), likewise F_t. Displacing the journal along r changes
eps, along t turns the frame by delta/e, which gives

    K_rt = -[[a_r', -a_t/eps], [a_t', a_r/eps]],    C_rt = [[-b_r, 2 a_r/eps], [-b_t, 2 a_t/eps]]

(dimensionless displacement and velocity q/c and q_dot/(c omega)); the load frame follows by
turning through the attitude angle phi = atan2(a_t, -a_r), and dividing by the load
W = |a| gives K c / W and C c omega / W. In every film model of the short and long bearing
the pressure vanishes at the ends of the static film, so moving film boundaries contribute
nothing at first order and the coefficients are the exact derivatives of the nonlinear film
force (the tests check this by finite differences of the force integrated over the moving
film, handbook eq. 31).

References
----------
.. [1] H. J. Sneck, J. H. Vohr, "Hydrodynamic lubrication", CRC Handbook of Lubrication,
   Vol. II, CRC Press (1983): eqs. 29-31 (linearised coefficients), eqs. 40-41 and 56-58
   (threshold of instability) (seed document 000).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError, positive, shown
from .coefficients import FilmCoefficients

__all__ = ["dimensional_coefficients", "eccentricity_array", "load_frame_coefficients",
           "plot_load_frame_coefficients", "to_list", "whirl_threshold"]


def eccentricity_array(eps) -> np.ndarray:
    """``eps`` as a float array, or an InputError unless every value lies in [0, 1).

    Parameters
    ----------
    eps : float or array_like
        Eccentricity ratio e / c [-].

    Returns
    -------
    ndarray
        The eccentricity ratios [-].
    """
    try:
        e = np.asarray(eps, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"eccentricity ratio eps must be a number or an array of numbers, "
                         f"got {shown(eps)}.") from None
    if e.size == 0:
        raise InputError("eccentricity ratio eps must not be empty.")
    bad = ~np.isfinite(e) | (e < 0) | (e >= 1)
    if np.any(bad):
        raise InputError(f"eccentricity ratio eps must lie in [0, 1), got "
                         f"{shown(e[bad].ravel()[0])}.")
    return e


def load_frame_coefficients(a_r, a_t, da_r, da_t, a_r_e, a_t_e, b_r, b_t):
    """Attitude, load |a| and load-frame K c/W, C c omega/W from (r, t) force data.

    a = static force, da = d a / d eps, a_e = a / eps (given separately so that eps = 0 does
    not divide by zero), b = d F / d(eps_dot / omega); all in one force scale.
    """
    W = np.hypot(a_r, a_t)
    phi = np.arctan2(a_t, -a_r)
    K_rt = -np.stack([np.stack([da_r, -a_t_e], -1), np.stack([da_t, a_r_e], -1)], -2)
    C_rt = np.stack([np.stack([-b_r, 2 * a_r_e], -1), np.stack([-b_t, 2 * a_t_e], -1)], -2)
    c, s = np.cos(phi), np.sin(phi)
    Q = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)
    Qt = np.swapaxes(Q, -1, -2)
    with np.errstate(divide="ignore", invalid="ignore"):
        K = Q @ K_rt @ Qt / W[..., None, None]
        C = Q @ C_rt @ Qt / W[..., None, None]
    return phi, W, K, C


def whirl_threshold(K: np.ndarray, C: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Whirl ratio nu/omega and Lund's critical mass M_c c omega^2 / W (vectorised).

    From det(K - M nu^2 I + i nu C) = 0 (handbook eqs. 40-41 with s = i nu): the imaginary
    part gives K_eq = M nu^2, the real part nu^2; M_c = K_eq / nu^2. No real crossing
    (nu^2 <= 0): stable for every mass (inf) if K_eq > 0, else unstable for every mass (0).
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        k11, k12, k21, k22 = K[..., 0, 0], K[..., 0, 1], K[..., 1, 0], K[..., 1, 1]
        c11, c12, c21, c22 = C[..., 0, 0], C[..., 0, 1], C[..., 1, 0], C[..., 1, 1]
        k_eq = (k11 * c22 + k22 * c11 - k12 * c21 - k21 * c12) / (c11 + c22)
        nu2 = ((k11 - k_eq) * (k22 - k_eq) - k12 * k21) / (c11 * c22 - c12 * c21)
        ratio = np.where(nu2 > 0, np.sqrt(np.where(nu2 > 0, nu2, 1.0)), np.nan)
        m_c = np.where(nu2 > 0, np.maximum(k_eq / nu2, 0.0),
                       np.where(k_eq > 0, np.inf, 0.0))
    nan = ~(np.isfinite(K).all(axis=(-1, -2)) & np.isfinite(C).all(axis=(-1, -2)))
    return np.where(nan, np.nan, ratio), np.where(nan, np.nan, m_c)


def dimensional_coefficients(Kbar, Cbar, load, clearance, speed,
                             load_angle) -> FilmCoefficients:
    """Dimensional inertial-frame coefficients from load-frame K c/W, C c omega/W.

    Parameters
    ----------
    Kbar, Cbar : array_like, shape (2, 2)
        K c / W and C c omega / W in the load frame [-].
    load : float
        Static load W [N] (or per unit length [N/m]).
    clearance : float
        Radial clearance c [m].
    speed : float
        Shaft speed omega [rad/s].
    load_angle : float
        Direction of the load on the journal from +x towards +y [rad].

    Returns
    -------
    FilmCoefficients
        K = Kbar W / c [N/m], C = Cbar W / (c omega) [N s/m].
    """
    W = positive("load", load, "N")
    c = positive("clearance", clearance, "m")
    w = positive("speed", speed, "rad/s")
    if np.shape(Kbar) != (2, 2):
        raise InputError(f"film_coefficients needs a scalar eps, got coefficients of shape "
                         f"{np.shape(Kbar)}.")
    return FilmCoefficients.from_load_frame(np.asarray(Kbar) * W / c,
                                            np.asarray(Cbar) * W / (c * w),
                                            float(load_angle), speed=w)


def to_list(v):
    """A result field in plain-Python form for JSON (arrays as nested lists)."""
    return v.tolist() if isinstance(v, np.ndarray) else v


def plot_load_frame_coefficients(eps, K, C, title, ax=None):
    """Eight coefficients against eps on two axes; returns the pair of Axes drawn on."""
    import matplotlib.pyplot as plt

    e = np.atleast_1d(eps)
    Kf = np.reshape(K, (-1, 2, 2))
    Cf = np.reshape(C, (-1, 2, 2))
    order = np.argsort(e)
    axes = ax
    if axes is None:
        _, axes = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
    styles = {(0, 0): "-", (1, 1): "--", (0, 1): "-.", (1, 0): ":"}
    for a, M, name in ((axes[0], Kf, "K c / W"), (axes[1], Cf, "C c \u03c9 / W")):
        for (i, j), ls in styles.items():
            a.plot(e[order], M[order, i, j], ls, color="k", label=f"{i + 1}{j + 1}")
        a.set_xlabel("eccentricity ratio \u03b5 [-]")
        a.set_ylabel(f"{name} [-] (load frame)")
        a.set_yscale("symlog", linthresh=1.0)
        a.legend(frameon=False, fontsize="small")
    axes[0].set_title(title, fontsize="medium", loc="left")
    return axes
