"""The finite-element rotor of :mod:`stabkit.fe` as python-control blocks: the rotor
(full, or reduced by Craig-Bampton) and the rotor on its films, bushes and supports.

References
----------
.. [1] M. I. Friswell, J. E. T. Penny, S. D. Garvey, A. W. Lees, Dynamics of Rotating
   Machines, Cambridge University Press (2010), ch. 5.
.. [2] R. R. Craig, M. C. C. Bampton, "Coupling of substructures for dynamic analyses",
   AIAA J. 6 (1968) 1313-1319.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import control as ct
import numpy as np
import scipy.linalg

from ..errors import InputError, finite, shown
from ..fe import COORDINATES, FERotor, LinearBearing, plane_indices, state_matrix
from .blocks import (MOTION, any_film_block, bush_block, bush_links, is_single, link,
                     support_block)

__all__ = ["fe_rotor_bearing_model", "fe_rotor_model", "per_node"]

_RATES = ("vx", "vy", "theta_vx", "theta_vy")


def _craig_bampton(rotor: FERotor, nodes: tuple[int, ...], count: int
                   ) -> tuple[np.ndarray, list[str]]:
    """Craig-Bampton basis (n_dof, 2 (len(nodes) + count)) and its coordinate names.

    Per bending plane: one constraint mode per interface node (a unit translation there,
    the other interface nodes pinned, no load elsewhere: rigid-body motions and static
    deflections are exact) and the ``count`` lowest modes of the rotor pinned at the
    interface nodes; the same basis in both planes, x and y copies side by side.
    """
    if len(nodes) < 2:
        raise InputError(f"modal reduction needs at least two interface nodes (bearings) to "
                         f"pin the rotor on, got {len(nodes)}.")
    Kp, Mp, _ = rotor.planar_matrices
    b = 2 * np.array(nodes)
    i = np.setdiff1d(np.arange(Kp.shape[0]), b)
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) \
            or not 0 <= count <= i.size:
        raise InputError(f"modal must be a number of modes from 0 to {i.size}, got "
                         f"{shown(count)}.")
    T = np.zeros((Kp.shape[0], b.size + count))
    T[b, :b.size] = np.eye(b.size)
    T[i, :b.size] = -np.linalg.solve(Kp[np.ix_(i, i)], Kp[np.ix_(i, b)])
    if count:
        T[i, b.size:] = scipy.linalg.eigh(Kp[np.ix_(i, i)], Mp[np.ix_(i, i)],
                                          subset_by_index=[0, count - 1])[1]
    ia, sa, ib, sb = plane_indices(rotor.n_nodes)
    Phi = np.zeros((rotor.n_dof, 2 * T.shape[1]))
    Phi[ia, 0::2] = sa[:, None] * T
    Phi[ib, 1::2] = sb[:, None] * T
    names = [f"n{j}" for j in nodes] + [f"m{k}" for k in range(count)]
    return Phi, names


def fe_rotor_model(rotor: FERotor, speed: float, bearing_nodes: Sequence[int],
                   modal: int | None = None, *, bearings: Sequence[LinearBearing] = (),
                   name: str = "rotor") -> ct.StateSpace:
    """The FE rotor at speed Omega as a python-control block.

    Parameters
    ----------
    rotor : FERotor
        The rotor (free-free unless ``bearings`` are given).
    speed : float
        Shaft speed Omega [rad/s] (gyroscopic coupling).
    bearing_nodes : sequence of int
        Nodes with force inputs and motion outputs: the bearings to join film blocks to,
        and any node to load (a disk, for unbalance).
    modal : int, optional
        Keep ``modal`` modes per bending plane (Craig-Bampton reduction): the coordinates
        are the translations of the ``bearing_nodes`` (constraint modes, which carry the
        rigid-body motion and the static deflection exactly) and the ``modal`` lowest modes
        of the rotor pinned at the ``bearing_nodes``. None for the full model.
    bearings : sequence of LinearBearing
        Linear supports built into the block (not through inputs).
    name : str
        Block name.

    Returns
    -------
    control.StateSpace
        Inputs ``Fx_<j>, Fy_<j>`` [N] (force on the shaft at node j), outputs
        ``x_<j>, y_<j>`` [m] and ``vx_<j>, vy_<j>`` [m/s] for each j in ``bearing_nodes``.
        States: full model ``n<j>_x, n<j>_y, n<j>_theta_x, n<j>_theta_y`` of every node and
        their rates ``n<j>_vx, ..., n<j>_theta_vy``; reduced model ``n<j>_x, n<j>_y``
        (interface translations), ``m<k>_x, m<k>_y`` (pinned-mode amplitudes in the two
        planes) and their rates ``n<j>_vx``, ``m<k>_vx``, ....

    Examples
    --------
    The FE rotor as a python-control block with the bearing forces as inputs:

    >>> rotor = FERotor(Shaft.uniform(0.7, 0.03, 6))
    >>> model = fe_rotor_model(rotor, 0.0, bearing_nodes=[0, 6])
    >>> model.ninputs, model.nstates
    (4, 56)
    """
    omega = finite("speed", speed, "rad/s")
    nodes = rotor.node_indices(bearing_nodes, "bearing")
    if not nodes:
        raise InputError("the FE rotor block needs at least one node with force inputs.")
    m, _, _ = rotor.supported(bearings, (), ())
    T = np.zeros((2 * len(nodes), rotor.n_dof))
    for k, j in enumerate(nodes):
        T[2 * k, 4 * j], T[2 * k + 1, 4 * j + 1] = 1.0, 1.0
    if modal is None:
        Phi = np.eye(rotor.n_dof)
        disp = [f"n{j}_{c}" for j in range(rotor.n_nodes) for c in COORDINATES]
        rate = [f"n{j}_{c}" for j in range(rotor.n_nodes) for c in _RATES]
    else:
        Phi, names = _craig_bampton(rotor, nodes, modal)
        disp = [f"{n}_{c}" for n in names for c in "xy"]
        rate = [f"{n}_v{c}" for n in names for c in "xy"]
    Mr, Kr = Phi.T @ m.M @ Phi, Phi.T @ m.K @ Phi
    A = state_matrix(Mr, Phi.T @ (m.C + omega * m.G) @ Phi, Kr)
    n = Phi.shape[1]
    B = np.vstack([np.zeros((n, T.shape[0])), np.linalg.solve(Mr, (T @ Phi).T)])
    C = np.zeros((4 * len(nodes), 2 * n))
    TP = T @ Phi
    for k in range(len(nodes)):
        C[4 * k:4 * k + 2, :n] = TP[2 * k:2 * k + 2]
        C[4 * k + 2:4 * k + 4, n:] = TP[2 * k:2 * k + 2]
    inputs = [f"F{d}_{j}" for j in nodes for d in "xy"]
    outputs = [f"{s}_{j}" for j in nodes for s in ("x", "y", "vx", "vy")]
    return ct.ss(A, B, C, np.zeros((C.shape[0], B.shape[1])), name=name,
                 states=disp + rate, inputs=inputs, outputs=outputs)


def per_node(name: str, value, nodes: tuple[int, ...]) -> list:
    """One value per bearing node from a single value or a mapping node -> value."""
    if isinstance(value, Mapping):
        if set(value) != set(nodes):
            raise InputError(f"{name} must be given for the bearing nodes {sorted(nodes)}, "
                             f"got nodes {sorted(value)}.")
        return [value[j] for j in nodes]
    if is_single(value):
        return [value] * len(nodes)
    raise InputError(f"{name} must be one value for every bearing (a number, a 2x2 matrix) "
                     f"or a mapping from bearing node to value, got {shown(value)}.")


def fe_rotor_bearing_model(rotor: FERotor, speed: float, films: Mapping, bush_mass=None,
                           support_stiffness=None, support_damping=None, *,
                           force_nodes: Sequence[int] | None = None,
                           modal: int | None = None) -> ct.StateSpace:
    """FE rotor on fluid films at nodes, each rigidly mounted or in a bush on a support.

    The bearing at node j has the blocks ``film<j>`` (and ``bush<j>``, ``support<j>``) of
    :mod:`stabkit.models.blocks`, joined to the rotor block of :func:`fe_rotor_model` by
    :func:`control.interconnect`, as :func:`stabkit.models.two_bearing_model` does for the
    rigid rotor.

    Parameters
    ----------
    rotor : FERotor
        The rotor.
    speed : float
        Shaft speed Omega [rad/s] (gyroscopics; evaluate the films at the same speed).
    films : mapping int -> FilmCoefficients or RationalImpedance
        Film at each bearing node.
    bush_mass : float or mapping, optional
        Bush mass m_b [kg] for every bearing, or per bearing node; None for rigidly mounted
        films.
    support_stiffness : float, array_like (2, 2), RationalImpedance or mapping, optional
        Support stiffness k_e [N/m] (see :func:`stabkit.models.support_block`).
    support_damping : float, array_like (2, 2) or mapping, optional
        Support damping c_e [N s/m].
    force_nodes : sequence of int, optional
        Nodes with external force inputs; the disk nodes by default (the bearing nodes for
        a rotor without disks).
    modal : int, optional
        Modal reduction of the rotor block (see :func:`fe_rotor_model`).

    Returns
    -------
    control.StateSpace
        Inputs ``Fx_<j>, Fy_<j>`` [N] at the force nodes; outputs ``x_<j>, y_<j>`` [m] at
        the bearing and force nodes and, on supports, ``xb_<j>, yb_<j>`` [m] of each bush.

    Examples
    --------
    The FE rotor on two bearings' films:

    >>> rotor = FERotor(Shaft.uniform(0.7, 0.03, 6))
    >>> film = FilmCoefficients.isotropic(k_direct=1e7, k_cross=0.0, c_direct=1e3)
    >>> model = fe_rotor_bearing_model(rotor, 100.0, {0: film, 6: film})
    >>> bool(np.all(np.linalg.eigvals(model.A).real < 0))
    True
    """
    if not isinstance(films, Mapping) or not films:
        raise InputError("films must be a mapping from bearing node to FilmCoefficients or "
                         "RationalImpedance.")
    bearing = rotor.node_indices(sorted(films), "bearing")
    if force_nodes is None:
        force_nodes = sorted({d.node for d in rotor.disks}) or bearing
    loads = rotor.node_indices(force_nodes, "force")
    parts = (bush_mass, support_stiffness, support_damping)
    if any(p is None for p in parts) and not all(p is None for p in parts):
        raise InputError("bush_mass, support_stiffness and support_damping must be given "
                         "together (or none of them for rigidly mounted films).")
    relative = bush_mass is not None
    nodes = tuple(sorted(set(bearing) | set(loads)))
    blocks = [fe_rotor_model(rotor, speed, nodes, modal)]
    connections = []
    for j in bearing:
        f = f"film{j}"
        blocks.append(any_film_block(films[j], relative, f))
        connections += (link(f, "rotor", [(s, f"{s}_{j}") for s, _ in MOTION])
                        + link("rotor", f, [(f"Fx_{j}", "Fx"), (f"Fy_{j}", "Fy")]))
    if relative:
        per = [per_node(n, v, bearing) for n, v in
               (("bush mass", bush_mass), ("support stiffness", support_stiffness),
                ("support damping", support_damping))]
        for j, mb, ke, ce in zip(bearing, *per, strict=True):
            f, b, sup = f"film{j}", f"bush{j}", f"support{j}"
            blocks += [bush_block(mb, b), support_block(ke, ce, sup)]
            connections += bush_links(f, b, sup)
    inputs = [f"F{d}_{j}" for j in loads for d in "xy"]
    outputs = [f"{s}_{j}" for j in nodes for s in "xy"]
    outlist = [f"rotor.{s}" for s in outputs]
    if relative:
        outlist += [f"bush{j}.{s}" for j in bearing for s in "xy"]
        outputs += [f"{s}b_{j}" for j in bearing for s in "xy"]
    unused = [f"rotor.v{s}_{j}" for j in nodes if j not in bearing for s in "xy"]
    return ct.interconnect(blocks, connections=connections,
                           inplist=[f"rotor.{u}" for u in inputs], inputs=inputs,
                           outlist=outlist, outputs=outputs, ignore_outputs=unused,
                           name="fe_rotor_bearing")
