"""Flow regime of a bearing film: Reynolds and Taylor numbers, laminar check, turbulence.

* :func:`reynolds_number`, :func:`taylor_number`, :func:`laminar_check`: flow regime, with
  :class:`FlowRegimeWarning` when Taylor vortices or turbulence are expected.
* :func:`turbulence_factors`: the linearised turbulence factors G_x, G_y (handbook eqs. 13-16)
  and the handbook's interpolation rule across the transition, used by the oil-film solver
  (:class:`stabkit.film.incompressible.ReynoldsProblem` with a density).

References
----------
.. [1] H. J. Sneck, J. H. Vohr, "Hydrodynamic lubrication", CRC Handbook of Lubrication,
   Vol. II, CRC Press (1983): Taylor number and turbulence onset, eqs. 13-16 and the
   interpolation rule (turbulence) (seed document 000).
.. [2] C. W. Ng, C. H. T. Pan, "A linearized turbulent lubrication theory", J. Basic Eng. 87
   (1965) 675-688; H. G. Elrod, C. W. Ng, "A theory for turbulent fluid films and its
   application to bearings", J. Lubr. Technol. 89 (1967) 346-362.
.. [3] G. I. Taylor, "Stability of a viscous liquid contained between two rotating
   cylinders", Phil. Trans. R. Soc. Lond. A 223 (1923) 289-343.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import InputError, non_negative, positive, shown

__all__ = ["TAYLOR_CRITICAL", "TURBULENT_REYNOLDS", "FlowRegimeWarning", "LaminarCheck",
           "TurbulenceFactors", "laminar_check", "reynolds_number", "taylor_number",
           "turbulence_factors"]

#: Critical Taylor number Re sqrt(c/r) for the onset of Taylor vortices in a concentric
#: bearing, as used in the handbook's interpolation rule [1]. (The handbook's text quotes
#: 41.1 two paragraphs earlier; Taylor's narrow-gap value [3] is about 41.2-41.3.)
TAYLOR_CRITICAL = 41.2

#: Reynolds number rho U c / mu above which the handbook takes the film as fully
#: turbulent [1].
TURBULENT_REYNOLDS = 2000.0


class FlowRegimeWarning(UserWarning):
    """The film is expected to leave laminar flow (Taylor vortices or turbulence)."""


def reynolds_number(speed: float, radius: float, clearance: float,
                    kinematic_viscosity: float) -> float:
    """Clearance Reynolds number Re = rho U c / mu = omega R c / nu (handbook).

    Parameters
    ----------
    speed : float
        Shaft speed omega [rad/s] (>= 0).
    radius : float
        Journal radius R [m]; U = omega R is the surface speed.
    clearance : float
        Radial clearance c [m].
    kinematic_viscosity : float
        nu = mu / rho [m^2/s].

    Returns
    -------
    float
        Re [-].

    Raises
    ------
    InputError
        If a length or the viscosity is not positive, or the speed is negative.

    References
    ----------
    .. [1] Sneck and Vohr (1983), section "Turbulence" (seed 000).
    """
    w = non_negative("speed", speed, "rad/s")
    R = positive("radius", radius, "m")
    c = positive("clearance", clearance, "m")
    nu = positive("kinematic_viscosity", kinematic_viscosity, "m^2/s")
    return w * R * c / nu


def taylor_number(speed: float, radius: float, clearance: float,
                  kinematic_viscosity: float) -> float:
    """Taylor number Ta = Re sqrt(c / r) = rho U c sqrt(c/r) / mu (handbook).

    Taylor vortices develop in a concentric bearing with a turning journal when Ta exceeds
    about 41 (:data:`TAYLOR_CRITICAL`).

    Parameters
    ----------
    speed : float
        Shaft speed omega [rad/s] (>= 0).
    radius : float
        Journal radius r [m].
    clearance : float
        Radial clearance c [m].
    kinematic_viscosity : float
        nu = mu / rho [m^2/s].

    Returns
    -------
    float
        Ta [-].

    Raises
    ------
    InputError
        If a length or the viscosity is not positive, or the speed is negative.

    References
    ----------
    .. [1] Sneck and Vohr (1983), section "Turbulence" (seed 000).
    .. [2] Taylor (1923).
    """
    Re = reynolds_number(speed, radius, clearance, kinematic_viscosity)
    return Re * np.sqrt(clearance / radius)


@dataclass(frozen=True)
class LaminarCheck:
    """Flow regime of a bearing film by the handbook's criteria.

    Attributes
    ----------
    reynolds : float
        Re = omega R c / nu [-].
    taylor : float
        Ta = Re sqrt(c/R) [-].
    vortex_reynolds : float
        Onset of Taylor vortices, TAYLOR_CRITICAL sqrt(R/c) [-].
    turbulent_reynolds : float
        Onset of turbulence, TURBULENT_REYNOLDS [-].
    regime : str
        'laminar', 'taylor vortices', 'near turbulent' or 'turbulent'.
    laminar : bool
        True when the laminar (Reynolds-equation) theory applies.
    """

    reynolds: float
    taylor: float
    vortex_reynolds: float
    turbulent_reynolds: float
    regime: str
    laminar: bool


def laminar_check(speed: float, radius: float, clearance: float,
                  kinematic_viscosity: float, *, turbulence_margin: float = 0.1,
                  warn: bool = True) -> LaminarCheck:
    """Is the film laminar? Warns with :class:`FlowRegimeWarning` when it is not.

    Regimes (handbook, section "Turbulence"): Taylor vortices when Re > 41.2 sqrt(R/c)
    (Ta > :data:`TAYLOR_CRITICAL`), turbulence when Re >= 2000; 'near turbulent' when
    (1 - turbulence_margin) 2000 <= Re < 2000. Vortices come before turbulence only for
    c/R above about 4.2e-4 (the handbook's 0.0004); for tighter clearances the vortex onset
    lies above Re = 2000 and the film goes from laminar to turbulent directly.

    Parameters
    ----------
    speed : float
        Shaft speed omega [rad/s].
    radius : float
        Journal radius R [m].
    clearance : float
        Radial clearance c [m].
    kinematic_viscosity : float
        nu [m^2/s].
    turbulence_margin : float, optional
        Relative band below Re = 2000 flagged as 'near turbulent' (default 0.1), in [0, 1).
    warn : bool, optional
        Issue the warning (default True).

    Returns
    -------
    LaminarCheck

    Warns
    -----
    FlowRegimeWarning
        When the regime is not 'laminar'.

    Raises
    ------
    InputError
        For invalid lengths, viscosity, speed or margin.

    References
    ----------
    .. [1] Sneck and Vohr (1983), section "Turbulence" (seed 000).
    """
    m = non_negative("turbulence_margin", turbulence_margin)
    if m >= 1:
        raise InputError(f"turbulence_margin must lie in [0, 1), got {shown(m)}.")
    Re = reynolds_number(speed, radius, clearance, kinematic_viscosity)
    Ta = Re * np.sqrt(clearance / radius)
    re_v = TAYLOR_CRITICAL * np.sqrt(radius / clearance)
    re_t = TURBULENT_REYNOLDS
    vortices = Re > re_v
    if Re >= re_t:
        regime = "turbulent"
    elif Re >= (1 - m) * re_t:
        regime = "near turbulent"
    elif vortices:
        regime = "taylor vortices"
    else:
        regime = "laminar"
    if warn and regime != "laminar":
        parts = []
        if vortices:
            parts.append(f"Taylor vortices are expected (Ta = {Ta:.4g} > {TAYLOR_CRITICAL}, "
                         f"i.e. Re > {re_v:.4g})")
        if regime in ("turbulent", "near turbulent"):
            word = "is turbulent" if regime == "turbulent" else "is close to turbulence"
            parts.append(f"the film {word} (Re = {Re:.4g}, onset at {re_t:g})")
        warnings.warn("; ".join(parts) + ": laminar film theory does not apply "
                      "(Sneck and Vohr 1983, Turbulence).", FlowRegimeWarning, stacklevel=2)
    return LaminarCheck(float(Re), float(Ta), float(re_v), re_t, regime,
                        regime == "laminar")


@dataclass(frozen=True)
class TurbulenceFactors:
    """Linearised turbulence factors of the turbulent Reynolds equation (handbook eq. 15).

    Attributes
    ----------
    reynolds : ndarray
        Couette Reynolds number Re_c = U h / nu (input) [-].
    G_x : ndarray
        Circumferential factor, q_x = -G_x (h^3 / mu) dp/dx + U h / 2 [-]; 1/12 laminar.
    G_y : ndarray
        Axial factor, q_y = -G_y (h^3 / mu) dp/dy [-]; 1/12 laminar.
    clearance_ratio : float or None
        c / R used for the transition rule (input); None: the turbulent fit at every Re.
    """

    reynolds: np.ndarray
    G_x: np.ndarray
    G_y: np.ndarray
    clearance_ratio: float | None


def _ng_pan(Re):
    return 1.0 / (12.0 + 0.0136 * Re**0.90), 1.0 / (12.0 + 0.0043 * Re**0.96)


def turbulence_factors(Re, clearance_ratio: float | None = None) -> TurbulenceFactors:
    """Turbulence factors G_x, G_y of the linearised theory (Ng and Pan; Elrod and Ng).

    Fully developed turbulence, the limiting envelope of the handbook's Fig. 6 (its eq. 16,
    lost in the extracted text; the curve fits used here are the Ng-Pan forms as commonly
    quoted from [2]):

        G_x = 1 / (12 + 0.0136 Re^0.90),    G_y = 1 / (12 + 0.0043 Re^0.96),

    which tend to the laminar 1/12 as Re -> 0. With ``clearance_ratio`` the handbook's
    transition rule is applied: laminar (1/12) for Re <= 41.2 sqrt(R/c) (vortex onset), the
    fit above Re = 2000, and between the two a linear interpolation in Re from 1/12 to the
    fit's value at Re = 2000. When the vortex onset lies above 2000 (c/R < about 4.2e-4),
    the film is laminar up to Re = 2000 and turbulent above.

    Parameters
    ----------
    Re : float or array_like
        Couette Reynolds number U h / nu (>= 0) [-]; for a bearing estimate the clearance
        value omega R c / nu.
    clearance_ratio : float, optional
        c / R > 0, to apply the transition rule.

    Returns
    -------
    TurbulenceFactors

    Raises
    ------
    InputError
        If ``Re`` is negative or not finite, or ``clearance_ratio`` is not positive.

    References
    ----------
    .. [1] Sneck and Vohr (1983), eqs. 13-16 and the interpolation rule (seed 000).
    .. [2] Ng and Pan (1965); Elrod and Ng (1967).
    """
    try:
        r = np.asarray(Re, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"Reynolds number Re must be a number or an array of numbers, "
                         f"got {shown(Re)}.") from None
    if r.size == 0 or not np.all(np.isfinite(r)) or np.any(r < 0):
        bad = r[~np.isfinite(r) | (r < 0)].ravel()
        raise InputError("Reynolds number Re must be finite and non-negative, got "
                         f"{shown(bad[0]) if bad.size else 'an empty array'}.")
    gx, gy = _ng_pan(r)
    ratio = None
    if clearance_ratio is not None:
        ratio = positive("clearance_ratio c/R", clearance_ratio, "-")
        re_v = min(TAYLOR_CRITICAL / np.sqrt(ratio), TURBULENT_REYNOLDS)
        re_t = TURBULENT_REYNOLDS
        gx_t, gy_t = _ng_pan(re_t)
        lam = 1.0 / 12.0
        if re_v < re_t:
            t = np.clip((r - re_v) / (re_t - re_v), 0.0, 1.0)
        else:
            t = np.zeros_like(r)
        gx = np.where(r >= re_t, gx, np.where(r <= re_v, lam, lam + t * (gx_t - lam)))
        gy = np.where(r >= re_t, gy, np.where(r <= re_v, lam, lam + t * (gy_t - lam)))
    return TurbulenceFactors(r, gx, gy, ratio)
