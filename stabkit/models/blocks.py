"""python-control blocks of the rotor mass, fluid film, bearing bush and support, and the
helpers that wire them by signal name.

Each physical element is a :class:`control.StateSpace` block with named states, inputs and
outputs. Signals (SI units): displacements ``x``, ``y`` [m], velocities ``vx``, ``vy``
[m/s], forces ``Fx``, ``Fy`` [N]. The film force on the journal is f = -K q - C q_dot with q
the journal motion relative to the bush (:mod:`stabkit.film.coefficients`); the bush
receives the opposite force.

References
----------
.. [1] T. Waumans, J. Peirs, F. Al-Bender, D. Reynaerts, "Aerodynamic journal bearing with a
   flexible, damped support operating at 7.2 million DN", J. Micromech. Microeng. 21 (2011)
   104014, eqs. 2, 14 (seed document 002).
.. [2] python-control, ``interconnect``: https://python-control.readthedocs.io
"""

from __future__ import annotations

import control as ct
import numpy as np

from ..errors import InputError, matrix2
from ..errors import positive as _positive
from ..film.coefficients import FilmCoefficients
from ..film.impedance import RationalImpedance
from ..limits import support_stiffness_matrix

__all__ = ["MOTION", "any_film_block", "bush_block", "bush_links", "film_block",
           "impedance_film_block", "is_single", "link", "rotor_block", "support_block"]

_XY = ("x", "y")

#: The motion signals of a block, (input, output) pairs: displacements and velocities.
MOTION = [("x", "x"), ("y", "y"), ("vx", "vx"), ("vy", "vy")]


def _mass_block(mass: float, name: str, force_inputs: list[str]) -> ct.StateSpace:
    """Point mass moving in x and y, driven by the sum of its force inputs."""
    n_in = len(force_inputs)
    A = np.zeros((4, 4))
    A[0, 2] = A[1, 3] = 1.0
    B = np.zeros((4, 2 * n_in))
    for k in range(n_in):
        B[2, 2 * k] = B[3, 2 * k + 1] = 1.0 / mass
    inputs = [f"F{d}_{src}" for src in force_inputs for d in _XY]
    return ct.ss(A, B, np.eye(4), np.zeros((4, 2 * n_in)), name=name,
                 states=["x", "y", "vx", "vy"], inputs=inputs,
                 outputs=["x", "y", "vx", "vy"])


def rotor_block(mass: float, name: str = "rotor") -> ct.StateSpace:
    """Rotor mass carried by one bearing, seed eqs. 2 and 14a-b.

    Parameters
    ----------
    mass : float
        Rotor mass per bearing m [kg].
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        States ``x, y, vx, vy``; inputs ``Fx_film, Fy_film`` (film force on the journal)
        and ``Fx_ext, Fy_ext`` (external force, e.g. unbalance) [N]; outputs the states.

    Examples
    --------
    The point mass: the film force and an external force in, its motion out.

    >>> rotor = rotor_block(3.335e-3)
    >>> rotor.nstates, rotor.input_labels
    (4, ['Fx_film', 'Fy_film', 'Fx_ext', 'Fy_ext'])
    """
    return _mass_block(_positive("rotor mass", mass), name, ["film", "ext"])


def bush_block(mass: float, name: str = "bush") -> ct.StateSpace:
    """Floating bearing bush, seed eq. 14c-d.

    Parameters
    ----------
    mass : float
        Bush mass m_b [kg].
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        States ``x, y, vx, vy`` (absolute bush motion x_b, y_b); inputs ``Fx_film, Fy_film``
        (film reaction on the bush) and ``Fx_support, Fy_support`` [N]; outputs the states.

    Examples
    --------
    >>> bush = bush_block(0.74e-3)
    >>> bush.nstates
    4
    """
    return _mass_block(_positive("bush mass", mass), name, ["film", "support"])


def film_block(film: FilmCoefficients, relative: bool = True,
               name: str = "film") -> ct.StateSpace:
    """Fluid film as a static block: forces from relative displacement and velocity.

    Parameters
    ----------
    film : FilmCoefficients
        Stiffness K [N/m] and damping C [N s/m], any anisotropic 2x2 pair.
    relative : bool
        If True the film sits between journal and bush (inputs of both); if False the bush is
        rigidly mounted and only the journal motion enters.
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        No states. Inputs ``x, y, vx, vy`` of the journal (and ``xb, yb, vxb, vyb`` of the
        bush when ``relative``); outputs ``Fx, Fy`` on the journal and, when ``relative``,
        ``Fbx, Fby`` = -(Fx, Fy) on the bush [N].

    Examples
    --------
    A film of constant coefficients has no states: it is a static gain from the journal
    motion relative to the bush to the film force.

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> film_block(film).nstates
    0
    """
    KC = np.hstack([film.K, film.C])          # f = -[K C] [q; q_dot]
    inputs = ["x", "y", "vx", "vy"]
    outputs = ["Fx", "Fy"]
    if relative:
        D = np.vstack([np.hstack([-KC, KC]), np.hstack([KC, -KC])])
        inputs += ["xb", "yb", "vxb", "vyb"]
        outputs += ["Fbx", "Fby"]
    else:
        D = -KC
    return ct.ss(np.zeros((0, 0)), np.zeros((0, D.shape[1])), np.zeros((D.shape[0], 0)), D,
                 name=name, inputs=inputs, outputs=outputs)


def impedance_film_block(film: RationalImpedance, relative: bool = True,
                         name: str = "film") -> ct.StateSpace:
    """Frequency-dependent film (a fitted rational impedance) as a dynamic block.

    Same signals as :func:`film_block`; the states are those of the Maxwell elements
    (:meth:`RationalImpedance.state_space`), so eigenvalues hold at every frequency.

    Parameters
    ----------
    film : RationalImpedance
        Fitted impedance Z(s) of the film [N/m].
    relative : bool
        Film between journal and bush (True) or on a rigid mount (False).
    name : str
        Block name.
    """
    Am, Bm, Cm, Dm = film.state_space()
    n = Am.shape[0]
    inputs = ["x", "y", "vx", "vy"] + (["xb", "yb", "vxb", "vyb"] if relative else [])
    # q = (x - xb, y - yb); velocities are not needed by the model
    Q = np.zeros((2, len(inputs)))
    Q[:, :2] = np.eye(2)
    if relative:
        Q[:, 4:6] = -np.eye(2)
    B = Bm @ Q
    C = Cm if n else np.zeros((2, 0))
    D = Dm @ Q
    outputs = ["Fx", "Fy"]
    if relative:
        C = np.vstack([C, -C])
        D = np.vstack([D, -D])
        outputs += ["Fbx", "Fby"]
    return ct.ss(Am, B, C, D, name=name, inputs=inputs, outputs=outputs,
                 states=[f"v{k // 2}{'xy'[k % 2]}" for k in range(n)])


def any_film_block(film: FilmCoefficients | RationalImpedance, relative: bool,
                   name: str = "film") -> ct.StateSpace:
    """The block of a film given by constant coefficients or by a fitted impedance.

    Parameters
    ----------
    film : FilmCoefficients or RationalImpedance
        :func:`film_block` for constant coefficients, :func:`impedance_film_block` for a
        frequency-dependent film.
    relative : bool
        Film between journal and bush (True) or on a rigid mount (False).
    name : str
        Block name.
    """
    if isinstance(film, RationalImpedance):
        return impedance_film_block(film, relative, name)
    if isinstance(film, FilmCoefficients):
        return film_block(film, relative, name)
    raise InputError(f"each film must be FilmCoefficients or RationalImpedance, got "
                     f"{type(film).__name__}.")


def support_block(stiffness, damping, name: str = "support") -> ct.StateSpace:
    """Support of the bush on ground (O-rings, squeeze film), seed eq. 14c-d.

    Parameters
    ----------
    stiffness : float, array_like (2, 2) or RationalImpedance
        Support stiffness k_e [N/m], a number for an isotropic support, or a
        frequency-dependent one (an elastomer's fitted complex stiffness, see
        :meth:`stabkit.support.Elastomer.state_space_model`), whose states join the model.
    damping : float or array_like (2, 2)
        Support damping c_e in parallel (e.g. the squeeze film) [N s/m].
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        Inputs ``x, y, vx, vy`` of the bush; outputs ``Fx, Fy`` on the bush [N]; states
        only for a frequency-dependent stiffness.

    Examples
    --------
    >>> support_block(0.04e6, 17.0).nstates
    0
    """
    c = matrix2("support damping", damping)
    if isinstance(stiffness, RationalImpedance):
        Am, Bm, Cm, Dm = stiffness.state_space()
        n = Am.shape[0]
        B = np.hstack([Bm, np.zeros((n, 2))])
        D = np.hstack([Dm, -c])
        return ct.ss(Am, B, Cm if n else np.zeros((2, 0)), D, name=name,
                     inputs=["x", "y", "vx", "vy"], outputs=["Fx", "Fy"],
                     states=[f"v{k // 2}{'xy'[k % 2]}" for k in range(n)])
    k = support_stiffness_matrix(stiffness)
    D = -np.hstack([k, c])
    return ct.ss(np.zeros((0, 0)), np.zeros((0, 4)), np.zeros((2, 0)), D, name=name,
                 inputs=["x", "y", "vx", "vy"], outputs=["Fx", "Fy"])


def link(dst: str, src: str, signals: list[tuple[str, str]]) -> list[list[str]]:
    """Connections ``dst.a <- src.b`` for the (a, b) signal pairs, by block name."""
    return [[f"{dst}.{a}", f"{src}.{b}"] for a, b in signals]


def bush_links(film: str, bush: str, support: str) -> list[list[str]]:
    """Connections of a film (relative form) to its bush and of the bush to its support,
    by block name."""
    return (link(film, bush, [("xb", "x"), ("yb", "y"), ("vxb", "vx"), ("vyb", "vy")])
            + link(bush, film, [("Fx_film", "Fbx"), ("Fy_film", "Fby")])
            + link(support, bush, MOTION)
            + link(bush, support, [("Fx_support", "Fx"), ("Fy_support", "Fy")]))


def is_single(value) -> bool:
    """True for one support or bush value: a number, a 2x2 matrix or a RationalImpedance."""
    if isinstance(value, RationalImpedance):
        return True
    try:
        return np.shape(value) in ((), (2, 2))
    except ValueError:                       # a ragged sequence
        return False
