"""Petroff's law: friction of a concentric (lightly loaded) journal bearing.

References
----------
.. [1] H. J. Sneck, J. H. Vohr, "Hydrodynamic lubrication", CRC Handbook of Lubrication,
   Vol. II, CRC Press (1983): eq. 11 (seed document 000).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import non_negative, positive

__all__ = ["PetroffFriction", "petroff_friction"]


@dataclass(frozen=True)
class PetroffFriction:
    """Friction of a concentric (lightly loaded) journal bearing by Petroff's law.

    Attributes
    ----------
    torque : float
        Friction torque T = 2 pi mu omega R^3 L / c = 4 pi^2 mu N R^3 L / c [N m].
    force : float
        Friction force at the journal surface T / R [N].
    power : float
        Power loss T omega [W].
    coefficient : float
        Friction coefficient f = (T / R) / W [-]; nan without a load.
    friction_variable : float
        (R/c) f = 2 pi^2 S [-]; nan without a load.
    sommerfeld : float
        S = mu N L D (R/c)^2 / W [-]; nan without a load.
    """

    torque: float
    force: float
    power: float
    coefficient: float
    friction_variable: float
    sommerfeld: float


def petroff_friction(viscosity: float, speed: float, radius: float, length: float,
                     clearance: float, load: float | None = None) -> PetroffFriction:
    """Petroff's law for the friction of a concentric journal bearing (handbook eq. 11).

    The Couette shear mu omega R / c acts over the whole film area 2 pi R L, so

        T = 2 pi mu omega R^3 L / c = 4 pi^2 mu N R^3 L / c,
        f = T / (R W) = 2 pi^2 (mu N / P) (R / c),   (R/c) f = 2 pi^2 S,

    with P = W / (L D) and N = omega / (2 pi) in rev/s. It is the eps -> 0 limit of the
    short- and long-bearing friction variables.

    Parameters
    ----------
    viscosity : float
        Dynamic viscosity mu [Pa s].
    speed : float
        Shaft speed omega [rad/s] (>= 0).
    radius : float
        Journal radius R [m].
    length : float
        Bearing length L [m].
    clearance : float
        Radial clearance c [m].
    load : float, optional
        Static load W [N], for f, (R/c) f and S.

    Returns
    -------
    PetroffFriction

    Raises
    ------
    InputError
        If a length, the viscosity or the load is not positive, or the speed is negative.

    References
    ----------
    .. [1] Sneck and Vohr (1983), handbook eq. 11 (seed 000).
    .. [2] N. P. Petroff, "Friction in machines and the effect of the lubricant",
       Inzh. Zh. St. Petersburg (1883).
    """
    mu = positive("viscosity", viscosity, "Pa s")
    w = non_negative("speed", speed, "rad/s")
    R = positive("radius", radius, "m")
    L = positive("length", length, "m")
    c = positive("clearance", clearance, "m")
    T = 2 * np.pi * mu * w * R**3 * L / c
    if load is None:
        f = fv = S = float("nan")
    else:
        W = positive("load", load, "N")
        f = T / (R * W)
        S = mu * (w / (2 * np.pi)) * L * 2 * R * (R / c) ** 2 / W
        fv = (R / c) * f
    return PetroffFriction(float(T), float(T / R), float(T * w), float(f), float(fv),
                           float(S))
