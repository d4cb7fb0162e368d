"""The FE rotor on its fluid films: film supports, static equilibrium and linearisation.

The rotor of :mod:`stabkit.fe` at a constant speed Omega stands on bearings at nodes: oil
films (:class:`FilmSupport`, the Reynolds equation solved at the journal's position and
velocity) or fixed coefficients (:class:`LinearSupport`), with or without a floating bush on
a support. :class:`RotorOnFilms` assembles the structure (rotor and bushes), finds its
static equilibrium under the static loads and linearises the films there (the eight
coefficients of each bearing: the derivative of the discrete film force on its static
cavitated set); the linear flexible analysis (:mod:`stabkit.flexible`) takes its modes and
the Newmark integration (:mod:`stabkit.transient`) its supports and equilibrium.

Static equilibrium
------------------
With two bearings the rotor is statically determinate: the reactions of the rotor pinned at
its bearings are the loads the films carry, and each journal's position follows from
:func:`~stabkit.film.incompressible.equilibrium`. Newton on the whole rotor, with the film
stiffness at the bearings, then closes the balance (no iteration for two bearings; the
general case for more).

References
----------
.. [1] C. A. A. Viana, D. S. Alves, T. H. Machado, "Linear and nonlinear performance analysis
   of hydrodynamic journal bearings with different geometries", Appl. Sci. 12 (2022) 3215,
   sections 2.2-2.3 (the FE rotor on its bearings, eight coefficients, eq. 10) (seed 001).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.linalg as sla

from .bearing import JournalBearing
from .errors import ConvergenceError, InputError, JournalContact, matrix2, shown
from .errors import positive as _positive
from .fe import FERotor, LinearBearing, node_index
from .film.coefficients import FilmCoefficients
from .film.incompressible import (
    ReynoldsProblem,
    contact_radius,
    equilibrium,
    minimum_film_thickness,
    newton_journal,
)
from .models.fe_rotor import per_node
from .limits import support_stiffness_matrix
from .threads import one_blas_thread

__all__ = ["CONTACT_LIMIT", "TRANSIENT_GRID", "FilmSupport", "LinearSupport", "RotorOnFilms",
           "StaticEquilibrium", "pinned_reactions", "support_forces", "support_jacobians"]

#: Film grid of the transient runs (cells around the circumference, over half the length):
#: divisible by 2, 3 and 4 so that lobes meet on cell faces. For the seed's four lobed
#: bearings at 35 Hz it gives the static eccentricity within 2 %, the stiffness within 2 %
#: and the damping within 4.5 % of the default 192 x 12 grid, at a third to a sixth of the
#: cost per solve; the orbit of the paper's rotor at 35 Hz within 1.4 % (elliptical,
#: preload 0.25) and 3.5 % (three-lobe, 0.8) of the one on 192 x 12
#: (benchmarks/bench_transient.py --accuracy).
TRANSIENT_GRID = (48, 6)

CONTACT_LIMIT = 0.01
"""Default contact limit: a run stops when a journal's minimum film thickness falls below
this fraction of its bearing's clearance c [-] (0.9 um for the seed's 90 um, the order of
the combined roughness of ground journals and bored bearings)."""


class FilmSupport:
    """Oil film at a node: force and Jacobian from a Reynolds solve at the journal state.

    Parameters
    ----------
    node : int
        Bearing node (the journal's translations are the node's x and y).
    problem : ReynoldsProblem
        The film at the shaft speed (its grid sets cost and accuracy).
    contact_limit : float, optional
        Film thickness [m] below which the journal touches the bore (:meth:`check`);
        CONTACT_LIMIT times the clearance by default.

    Notes
    -----
    :meth:`force` solves the film at (u/c, u') with the squeeze term, starting the active-set
    iteration from the previous cavitated set, and keeps the film as :attr:`state`
    (:meth:`~stabkit.film.incompressible.ReynoldsProblem.state`);
    :meth:`jacobian` gives K and C of that film (perturbation on its cavitated set, the
    derivative Newton needs).
    """

    def __init__(self, node: int, problem: ReynoldsProblem,
                 contact_limit: float | None = None) -> None:
        self.node = int(node)
        self.problem = problem
        self.geometry = problem.geometry
        self.clearance = problem.geometry.clearance
        self.contact_limit = (CONTACT_LIMIT * self.clearance if contact_limit is None
                              else _positive("contact limit", contact_limit, "m"))
        self.solves = 0
        self._active: np.ndarray | None = None
        self.state = None                 # the last film of force()

    def force(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Film force on the journal [N] at displacement u [m] and velocity v [m/s].

        Raises
        ------
        InputError
            When the journal touches the bore.
        """
        state = self.problem.state(u[0] / self.clearance, u[1] / self.clearance, v[0], v[1],
                                   active=self._active)
        self.solves += 1
        self._active = state.cav
        self.state = state
        return state.force

    def start_from(self, cavitated: np.ndarray) -> None:
        """Start the next solve's active-set iteration from the cavitated cells
        (n_theta, n_z) of another solution of this film (e.g. at a neighbouring speed); the
        film solved is the same from any start."""
        self._active = np.asarray(cavitated, dtype=bool).ravel()

    def jacobian(self) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) [N/m, N s/m] at the last state of :meth:`force` (derivatives of that
        force, whose feed line, for a bore fed at its largest film, follows the journal)."""
        return self.state.perturbation(boundary=False, feed_follows=True)

    def check(self, u: np.ndarray, t: float) -> None:
        """Raise :class:`JournalContact` if the film at u [m] (time t [s]) is thinner
        than the contact limit."""
        c = self.clearance
        h = c * minimum_film_thickness(self.geometry, u[0] / c, u[1] / c)
        if h < self.contact_limit:
            raise JournalContact(t, self.node, h, self.contact_limit)


class LinearSupport:
    """Linear film f = f0 - K (u - u0) - C u' at a node.

    Parameters
    ----------
    node : int
        Bearing node.
    stiffness, damping : array_like (2, 2)
        K [N/m] and C [N s/m].
    force0 : array_like (2,)
        Force f0 at u = u0 and rest [N].
    position0 : array_like (2,)
        Position u0 [m].
    """

    def __init__(self, node: int, stiffness, damping, force0=(0.0, 0.0),
                 position0=(0.0, 0.0)) -> None:
        self.node = int(node)
        self.K = np.asarray(stiffness, dtype=float)
        self.C = np.asarray(damping, dtype=float)
        self.f0 = np.asarray(force0, dtype=float)
        self.u0 = np.asarray(position0, dtype=float)
        self.solves = 0

    def force(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """f0 - K (u - u0) - C v [N]."""
        return self.f0 - self.K @ (u - self.u0) - self.C @ v

    def jacobian(self) -> tuple[np.ndarray, np.ndarray]:
        """(K, C) [N/m, N s/m]."""
        return self.K, self.C

    def check(self, u: np.ndarray, t: float) -> None:
        """Nothing to check: a linear film has no bore (its orbit may leave it, which
        :func:`stabkit.nonlinear_check.check_speed` reports)."""


def support_jacobians(supports) -> tuple[np.ndarray, np.ndarray]:
    """Block-diagonal K_f and C_f of all supports at their last states."""
    m = 2 * len(supports)
    Kf, Cf = np.zeros((m, m)), np.zeros((m, m))
    for k, s in enumerate(supports):
        sl = slice(2 * k, 2 * k + 2)
        Kf[sl, sl], Cf[sl, sl] = s.jacobian()
    return Kf, Cf


def support_forces(supports, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Forces of all supports at displacements u [m] and velocities v [m/s] (stacked)."""
    return np.concatenate([s.force(u[2 * k:2 * k + 2], v[2 * k:2 * k + 2])
                           for k, s in enumerate(supports)])


@dataclass(frozen=True, eq=False)
class StaticEquilibrium:
    """The rotor at rest in its films under the static loads.

    Attributes
    ----------
    deflection : ndarray (n_nodes, 4)
        (x, y, theta_x, theta_y) of each node [m, rad], from the bearing centre line.
    position : dict int -> ndarray (2,)
        Journal position (x, y) at each bearing node [m].
    eccentricity : dict int -> ndarray (2,)
        Position / c of each oil-film journal [-].
    force : dict int -> ndarray (2,)
        Film force on each journal [N] (the bearing reactions).
    films : dict int -> FilmCoefficients
        Stiffness and damping at each bearing, those of the linear model: the derivative
        of the discrete film force on its static cavitated set (module docstring), or the
        given coefficients of a FilmCoefficients support.
    iterations : int
        Newton iterations on the whole rotor (after the per-bearing equilibria).
    residual : float
        max |K q - f_s - B f| / max |f| at the end [-].
    bush_position : dict int -> ndarray (2,)
        Position (x, y) of the floating bush at each bearing node on a support [m]; the
        journal's position in its film (:attr:`position`) is relative to it.
    cavitated : dict int -> ndarray (n_theta, n_z) of bool
        The cavitated cells of each oil film at the equilibrium (not in :meth:`to_dict`).
    """

    deflection: np.ndarray
    position: dict
    eccentricity: dict
    force: dict
    films: dict
    iterations: int
    residual: float
    bush_position: dict = field(default_factory=dict)
    cavitated: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        """Plain-Python form (SI units) for JSON."""
        return {"deflection": self.deflection.tolist(),
                "position": {j: p.tolist() for j, p in self.position.items()},
                "eccentricity": {j: e.tolist() for j, e in self.eccentricity.items()},
                "force": {j: f.tolist() for j, f in self.force.items()},
                "films": {j: f.to_dict() for j, f in self.films.items()},
                "bush_position": {j: p.tolist() for j, p in self.bush_position.items()},
                "iterations": self.iterations, "residual": self.residual}

    def plot(self, ax=None, z=None):
        """Static deflection x and y along the shaft, bearings marked.

        Parameters
        ----------
        z : array_like, optional
            Axial node positions [m]; node numbers on the axis otherwise.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6.5, 3.5))
        pos = np.arange(self.deflection.shape[0]) if z is None else np.asarray(z) * 1e3
        ax.plot(pos, self.deflection[:, 1] * 1e6, "k-", marker="o", ms=3, label="y")
        ax.plot(pos, self.deflection[:, 0] * 1e6, "k--", marker="s", ms=3, mfc="white",
                label="x")
        nodes = list(self.position)
        ax.plot(pos[nodes], [self.deflection[j, 1] * 1e6 for j in nodes], "^", color="0.4",
                ms=9, ls="none", label="bearings")
        ax.set_xlabel("node" if z is None else "axial position z [mm]")
        ax.set_ylabel("static deflection [µm]")
        ax.legend(fontsize=8)
        return ax


def _check_bearings(rotor: FERotor, bearings) -> dict:
    if not isinstance(bearings, Mapping) or not bearings:
        raise InputError("bearings must be a mapping from node to JournalBearing or "
                         "FilmCoefficients.")
    out = {}
    for j in sorted(bearings):
        b = bearings[j]
        node = node_index(j, rotor.n_nodes, "bearing")
        if isinstance(b, JournalBearing):
            if b.is_gas:
                raise InputError(f"the bearing at node {node} is a gas film; the transient "
                                 "integration takes oil films (or FilmCoefficients).")
        elif not isinstance(b, FilmCoefficients):
            raise InputError(f"the bearing at node {node} must be a JournalBearing or "
                             f"FilmCoefficients, got {type(b).__name__}.")
        out[node] = b
    return out


def _check_grid(grid) -> tuple[int, int] | None:
    if grid is None:
        return None
    if (not isinstance(grid, (tuple, list)) or len(grid) != 2
            or any(isinstance(g, bool) or not isinstance(g, (int, np.integer)) for g in grid)
            or grid[0] < 12 or grid[1] < 2):
        raise InputError(f"grid must be (n_theta >= 12, n_z >= 2) integers or None, got "
                         f"{shown(grid)}.")
    return int(grid[0]), int(grid[1])


@dataclass(frozen=True, eq=False)
class RotorOnFilms:
    """An FE rotor on its bearings at a constant speed: the structure, the films and their
    static equilibrium, the linearisation there.

    Parameters
    ----------
    rotor : FERotor
        The rotor (its proportional damping C = alpha M + beta K is used).
    speed : float
        Shaft speed Omega [rad/s].
    bearings : mapping int -> JournalBearing or FilmCoefficients
        Bearing at each node: an oil film, or fixed coefficients about the bearing centre.
    static_force : array_like (n_dof,), optional
        Static loads [N, N m], e.g. ``rotor.gravity_force() + rotor.point_force(...)``.
    grid : (int, int) or None
        Film grid of every oil bearing (:data:`TRANSIENT_GRID`); None keeps each bearing's
        own grid.
    bush_mass : float or mapping, optional
        Mass m_b [kg] of a floating bush round each bearing (or per bearing node), which
        carries the film and sits on the support below; None for films in rigid housings.
    support_stiffness, support_damping : float, array_like (2, 2) or mapping, optional
        k_e [N/m] and c_e [N s/m] between each bush and the housing (an O-ring, a squeeze
        film as its coefficients), given with ``bush_mass``.
    start : mapping float -> StaticEquilibrium, optional
        Equilibria of the same rotor and loads at one or two other speeds [rad/s], the
        nearest solved (continuation over speed): each bearing's Newton iteration starts
        from its journal positions there, on the line through both in speed (or from the
        nearest alone, if that line leads within a tenth of the way of the bore), and from
        the nearest's cavitated set; without them each starts from its film's own
        equilibrium solve. The equilibrium found is the same either way, to the
        iterations' tolerance.

    Notes
    -----
    With bushes the structure has two more coordinates per bearing, the bush's x and y
    (after the rotor's), with M = m_b I, K = k_e and C = c_e; a film acts on the journal
    relative to its bush (connectivity +1 at the journal, -1 at the bush), and its
    position, eccentricity and contact are those of the journal in the bush.
    """

    rotor: FERotor
    speed: float
    bearings: Mapping
    static_force: np.ndarray | None = None
    grid: tuple[int, int] | None = TRANSIENT_GRID
    bush_mass: float | Mapping | None = None
    support_stiffness: object = None
    support_damping: object = None
    start: Mapping | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.rotor, FERotor):
            raise InputError(f"rotor must be an FERotor, got {type(self.rotor).__name__}.")
        object.__setattr__(self, "speed", _positive("speed", self.speed, "rad/s"))
        object.__setattr__(self, "bearings", _check_bearings(self.rotor, self.bearings))
        n = self.rotor.n_dof
        f = np.zeros(n) if self.static_force is None else np.asarray(self.static_force,
                                                                     dtype=float)
        if f.shape != (n,) or not np.all(np.isfinite(f)):
            raise InputError(f"static force must be a finite vector of length {n} (four "
                             f"per node), got shape {f.shape}.")
        object.__setattr__(self, "static_force", f)
        object.__setattr__(self, "grid", _check_grid(self.grid))
        self.bushes                                     # validated here

    @cached_property
    def bushes(self) -> dict[int, tuple[float, np.ndarray, np.ndarray]]:
        """Bearing node -> (m_b [kg], k_e (2, 2) [N/m], c_e (2, 2) [N s/m]) of each bush;
        empty for rigid housings."""
        parts = (self.bush_mass, self.support_stiffness, self.support_damping)
        if all(p is None for p in parts):
            return {}
        if any(p is None for p in parts):
            raise InputError("bush_mass, support_stiffness and support_damping must be "
                             "given together (or none of them for rigid housings).")
        nodes = self.bearing_nodes
        out = {}
        for j, m, k, c in zip(nodes, *(per_node(name, v, nodes) for name, v in (
                ("bush mass", self.bush_mass), ("support stiffness", self.support_stiffness),
                ("support damping", self.support_damping))), strict=True):
            out[j] = (_positive("bush mass", m, "kg"), support_stiffness_matrix(k),
                      matrix2("support damping", c))
        return out

    @property
    def n_coordinates(self) -> int:
        """Coordinates of the structure: the rotor's and two per bush."""
        return self.rotor.n_dof + 2 * len(self.bushes)

    def bush_dofs(self, node: int) -> slice:
        """Coordinates (x, y) of the bush at a bearing node in the structure's vector."""
        k = list(self.bushes).index(node)
        return slice(self.rotor.n_dof + 2 * k, self.rotor.n_dof + 2 * k + 2)

    @cached_property
    def connectivity(self) -> np.ndarray:
        """B (n_coordinates, 2 n_bearings): a film sees its journal (+1) relative to its
        bush (-1) and acts on both through B."""
        B = np.zeros((self.n_coordinates, 2 * len(self.bearings)))
        for k, j in enumerate(self.bearing_nodes):
            B[4 * j:4 * j + 2, 2 * k:2 * k + 2] = np.eye(2)
            if j in self.bushes:
                B[self.bush_dofs(j), 2 * k:2 * k + 2] = -np.eye(2)
        return B

    @property
    def bearing_nodes(self) -> tuple[int, ...]:
        """Nodes of the bearings, in increasing order."""
        return tuple(self.bearings)

    @cached_property
    def problems(self) -> dict[int, ReynoldsProblem]:
        """Reynolds problem of each oil bearing at the speed, on :attr:`grid`."""
        out = {}
        for j, b in self.bearings.items():
            if isinstance(b, JournalBearing):
                if self.grid is not None:
                    b = b.with_grid(self.grid)
                out[j] = b.film(self.speed)
        return out

    @cached_property
    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, C + Omega G, K) of the rotor, with the bushes on their supports."""
        m = self.rotor.assemble()
        M, D, K = m.M, m.C + self.speed * m.G, m.K
        if not self.bushes:
            return M, D, K
        pad = [(0, 2 * len(self.bushes))] * 2
        M, D, K = (np.pad(a, pad) for a in (M, D, K))
        for j, (mb, ke, ce) in self.bushes.items():
            b = self.bush_dofs(j)
            M[b, b] += mb * np.eye(2)
            K[b, b] += ke
            D[b, b] += ce
        return M, D, K

    def equilibrium(self) -> StaticEquilibrium:
        """Static equilibrium under :attr:`static_force` (computed once)."""
        return self._equilibrium

    @property
    def solved_equilibrium(self) -> StaticEquilibrium | None:
        """The static equilibrium if :meth:`equilibrium` has found it, None otherwise."""
        return self.__dict__.get("_equilibrium")

    @cached_property
    def _equilibrium(self) -> StaticEquilibrium:
        with one_blas_thread():
            try:
                return _static_equilibrium(self)
            except ConvergenceError as err:
                raise err.at(f"at {self.speed * 30 / np.pi:,.0f} rpm") from None

    def linear_bearings(self) -> list[LinearBearing]:
        """The films' eight coefficients at the static equilibrium, as LinearBearings."""
        return [LinearBearing.from_film(j, f) for j, f in self.equilibrium().films.items()]

    @cached_property
    def linear_matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, D + B C_f B^T, K + B K_f B^T): the structure on the films' eight
        coefficients at the equilibrium."""
        M, D, K = self.matrices
        B = self.connectivity
        films = [self.equilibrium().films[j] for j in self.bearing_nodes]
        Kf, Cf = (sla.block_diag(*(getattr(f, a) for f in films)) for a in ("K", "C"))
        return M, D + B @ Cf @ B.T, K + B @ Kf @ B.T

    def supports(self, linear: bool = False, contact_limit: float | None = None) -> list:
        """Fresh supports of the bearings: FilmSupport (oil, nonlinear) or LinearSupport
        (linear option, FilmCoefficients), a FilmSupport with its contact limit [m]
        (CONTACT_LIMIT times its clearance by default)."""
        out = []
        eq = self.equilibrium() if linear else None
        for j, b in self.bearings.items():
            if isinstance(b, FilmCoefficients):
                out.append(LinearSupport(j, b.K, b.C))
            elif linear:
                f = eq.films[j]
                out.append(LinearSupport(j, f.K, f.C, eq.force[j], eq.position[j]))
            else:
                out.append(FilmSupport(j, self.problems[j], contact_limit))
        return out


def pinned_reactions(rotor: FERotor, static_force: np.ndarray, nodes) -> dict[int, np.ndarray]:
    """Reactions of the rotor pinned at its bearing nodes under its static loads.

    For two bearings the rotor is statically determinate, so these are the loads the films
    carry at the static equilibrium, whatever the films' stiffness.

    Parameters
    ----------
    rotor : FERotor
        The rotor.
    static_force : ndarray (n_dof,)
        Static loads [N, N m].
    nodes : sequence of int
        Bearing nodes (from 0).

    Returns
    -------
    dict int -> ndarray (2,)
        The force (x, y) of each pin on the rotor [N]; a film carrying it has the opposite
        force of the rotor on it, its load.
    """
    nodes = tuple(nodes)
    if not np.any(static_force):
        return {j: np.zeros(2) for j in nodes}
    q_pin = rotor.static_deflection(static_force, pinned=nodes).ravel()
    reaction = rotor.assemble().K @ q_pin - static_force
    return {j: reaction[4 * j:4 * j + 2] for j in nodes}


def _static_equilibrium(model: RotorOnFilms) -> StaticEquilibrium:
    """Per-bearing equilibria under the pinned-rotor reactions (each from
    :attr:`RotorOnFilms.start`, when given), then Newton on the rotor (and the bushes on
    their supports); the coefficients come from the films solved at the final position."""
    rotor, f_rotor = model.rotor, model.static_force
    K = model.matrices[2]
    n = rotor.n_dof
    nodes = model.bearing_nodes
    reactions = pinned_reactions(rotor, f_rotor, nodes)
    supports = model.supports(linear=False)
    u, fb, stiffness = zip(*(_journal_equilibrium(model, s, reactions[s.node])
                             for s in supports), strict=True)
    u, fb, Kf = np.concatenate(u), np.concatenate(fb), sla.block_diag(*stiffness)
    B = model.connectivity
    f = np.pad(f_rotor, (0, model.n_coordinates - n))
    q = np.linalg.solve(K + B @ Kf @ B.T, f + B @ (fb + Kf @ u))
    scale = max(np.abs(f).max(), 1.0)
    for it in range(1, 31):
        u = B.T @ q
        fb = _static_forces(supports, u)
        R = f + B @ fb - K @ q
        res = float(np.abs(R).max() / scale)
        if res <= 1e-10:
            break
        q = q + np.linalg.solve(K + B @ support_jacobians(supports)[0] @ B.T, R)
    else:
        raise ConvergenceError("static equilibrium of the rotor in its films did not "
                               "converge", res, 30, q)
    films, ecc, pos, force, cavitated = {}, {}, {}, {}, {}
    for k, (j, s) in enumerate(zip(nodes, supports, strict=True)):
        pos[j], force[j] = u[2 * k:2 * k + 2].copy(), fb[2 * k:2 * k + 2].copy()
        b = model.bearings[j]
        if isinstance(b, FilmCoefficients):
            films[j] = b
            continue
        ecc[j] = pos[j] / b.geometry.clearance
        # the support's last film is the one at the final position
        cavitated[j] = s.state.cavitated
        Kj, Cj = s.state.perturbation(boundary=False)
        films[j] = FilmCoefficients(Kj, Cj, speed=model.speed)
    bush = {j: q[model.bush_dofs(j)].copy() for j in model.bushes}
    return StaticEquilibrium(q[:n].reshape(-1, 4), pos, ecc, force, films, it - 1, res,
                             bush, cavitated)


def _static_forces(supports, u: np.ndarray) -> np.ndarray:
    try:
        return support_forces(supports, u, np.zeros_like(u))
    except InputError as exc:
        raise ConvergenceError(f"static equilibrium: no film solution at the iterate "
                               f"({exc})", np.inf, 0, u) from exc


def _nearest(model: RotorOnFilms) -> float:
    """The speed of :attr:`RotorOnFilms.start` nearest the model's [rad/s]."""
    return min(model.start, key=lambda w: abs(w - model.speed))


def _predicted_position(model: RotorOnFilms, node: int) -> np.ndarray:
    """Journal position [m] at the model's speed on the line in speed through those of
    :attr:`RotorOnFilms.start`; the nearest one's where there is one only, or where the
    line leads within a tenth of the way of the bore."""
    near = _nearest(model)
    u = model.start[near].position[node]
    other = [w for w in model.start if w != near]
    if not other:
        return u
    far = other[0]
    line = u + (u - model.start[far].position[node]) * (model.speed - near) / (near - far)
    g = model.bearings[node].geometry
    e = line / g.clearance
    return line if np.hypot(*e) < 0.9 * contact_radius(g, e) else u


def _journal_equilibrium(model: RotorOnFilms, support, reaction: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Journal position [m] at which its film alone carries the pinned-rotor reaction, the
    film force [N] and the support's stiffness (:meth:`FilmSupport.jacobian`) [N/m] there.

    Newton on the support's film (:func:`~stabkit.film.incompressible.newton_journal`)
    from the position and cavitated set at :attr:`RotorOnFilms.start`, or from the film's
    own equilibrium solve without one; the support is left at the film of the position
    returned.
    """
    b = model.bearings[support.node]
    if isinstance(b, FilmCoefficients) or not np.any(reaction):
        return np.zeros(2), support.force(np.zeros(2), np.zeros(2)), support.jacobian()[0]
    c = b.geometry.clearance
    if not model.start:
        start = equilibrium(model.problems[support.node], -reaction).eccentricity
    else:
        start = _predicted_position(model, support.node) / c
        support.start_from(model.start[_nearest(model)].cavitated[support.node])

    last = {}                             # the stiffness of the support's last film

    def evaluate(pos, previous):
        support.force(pos * c, np.zeros(2))
        last["K"] = support.jacobian()[0]
        return support.state, last["K"]

    e, state, _, _ = newton_journal(evaluate, -reaction, start, b.geometry, 1e-10, 60)
    if support.state is not state:        # the last trial was not the one returned
        evaluate(e, state)
    return e * c, support.state.force, last["K"]
