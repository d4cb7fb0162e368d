"""The rigid rotor on two fluid films as python-control blocks: rotor, films, bushes and
supports joined by signal name.

The rotor's coordinates and equations of motion are those of :mod:`stabkit.rotor`; bearing j
(1 or 2) has the blocks ``film{j}``, ``bush{j}`` and ``support{j}`` of
:mod:`stabkit.models.blocks`.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating
   Machines, Cambridge University Press (2010), ch. 3: the rigid rotor on flexible supports,
   cylindrical and conical modes, gyroscopic coupling.
"""

from __future__ import annotations

import control as ct
import numpy as np

from ..errors import InputError, finite, shown
from ..errors import positive as _positive
from ..rotor import RigidRotor, station_matrix
from .blocks import (MOTION, any_film_block, bush_block, bush_links, is_single, link,
                     support_block)

__all__ = ["RIGID_ROTOR_STATES", "bearing_supports", "rigid_rotor_block", "two_bearing_model",
           "two_films"]

#: States of the rigid rotor block: the centre of mass's coordinates and their rates.
RIGID_ROTOR_STATES = ["x", "y", "theta_x", "theta_y", "vx", "vy", "theta_vx", "theta_vy"]
_EXT = ["Fx_ext", "Fy_ext", "Mx_ext", "My_ext"]
_BEARINGS = (1, 2)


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
    omega = finite("speed", speed, "rad/s")
    m, ip, idia = rotor.mass, rotor.polar_inertia, rotor.diametral_inertia
    Minv = np.diag(1.0 / np.array([m, m, idia, idia]))
    G = np.zeros((4, 4))
    G[2, 3], G[3, 2] = omega * ip, -omega * ip
    T = station_matrix(rotor.bearing_positions)
    zero = np.zeros((4, 4))
    A = np.block([[zero, np.eye(4)], [zero, -Minv @ G]])
    B = np.vstack([np.zeros((4, 8)), Minv @ np.hstack([T[0].T, T[1].T, np.eye(4)])])
    C = np.vstack([np.kron(np.eye(2), T[j]) for j in range(2)])
    inputs = [f"F{d}_film{j}" for j in _BEARINGS for d in "xy"] + _EXT
    outputs = [f"{s}{j}" for j in _BEARINGS for s in ("x", "y", "vx", "vy")]
    return ct.ss(A, B, C, np.zeros((8, 8)), name=name, states=RIGID_ROTOR_STATES, inputs=inputs,
                 outputs=outputs)


def two_films(films) -> tuple:
    """(film 1, film 2) from a pair, or an InputError."""
    films = tuple(films) if isinstance(films, (tuple, list)) else (films,)
    if len(films) != 2:
        raise InputError(f"a rigid rotor on two bearings needs two films (one per bearing), "
                         f"got {len(films)}.")
    return films


def _per_bearing(name: str, value) -> tuple:
    """(bearing 1, bearing 2) from one value for both or a pair of values."""
    if (isinstance(value, (tuple, list)) and len(value) == 2
            and all(is_single(v) for v in value)):
        return tuple(value)
    if is_single(value):
        return (value, value)
    raise InputError(f"{name} must be one value for both bearings (a number or a 2x2 matrix) "
                     f"or a pair of them, one per bearing, got {shown(value)}.")


def bearing_supports(bush_mass, support_stiffness, support_damping) -> list:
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

    Examples
    --------
    The seed's spindle as a rigid rotor on two films, each in a bush on its support:

    >>> rotor = RigidRotor.cylinder(6e-3, 30e-3)
    >>> film = FilmCoefficients.isotropic(0.236e6, 0.0385e6, 1.5)
    >>> model = two_bearing_model(rotor, 5e4, (film, film), 0.74e-3, 0.04e6, 17.0)
    >>> model.nstates, model.output_labels[:4]
    (16, ['x1', 'y1', 'x2', 'y2'])
    """
    films = two_films(films)
    bushes = bearing_supports(bush_mass, support_stiffness, support_damping)
    relative = bushes[0] is not None
    blocks = [rigid_rotor_block(rotor, speed)]
    connections = []
    for j, film, bush in zip(_BEARINGS, films, bushes, strict=True):
        f = f"film{j}"
        blocks.append(any_film_block(film, relative, f))
        connections += (link(f, "rotor", [(sig, f"{sig}{j}") for sig, _ in MOTION])
                        + link("rotor", f, [(f"Fx_film{j}", "Fx"), (f"Fy_film{j}", "Fy")]))
        if bush is not None:
            b, sup = f"bush{j}", f"support{j}"
            blocks += [bush_block(bush[0], b), support_block(bush[1], bush[2], sup)]
            connections += bush_links(f, b, sup)
    outlist = [f"rotor.{s}{j}" for j in _BEARINGS for s in "xy"]
    outputs = [f"{s}{j}" for j in _BEARINGS for s in "xy"]
    if relative:
        outlist += [f"bush{j}.{s}" for j in _BEARINGS for s in "xy"]
        outputs += [f"{s}b{j}" for j in _BEARINGS for s in "xy"]
    return ct.interconnect(blocks, connections=connections,
                           inplist=[f"rotor.{u}" for u in _EXT], inputs=_EXT,
                           outlist=outlist, outputs=outputs, name="two_bearing")
