"""Incompressible Reynolds equation with Swift-Stieber cavitation, and its linear perturbation.

With theta the angle from +x in the direction of rotation, zeta = z/R, H = h/c and
p = 6 mu omega_r (R/c)^2 P, the isothermal Reynolds equation (handbook eq. 1 form;
Viana et al. 2022 eq. 1) reads

    d/dtheta(H^3 dP/dtheta) + d/dzeta(H^3 dP/dzeta) = s dH/dtheta + 2 dH/dtau,

where s = omega/omega_r (1 for a turning journal, 0 for a pure squeeze film), tau = omega_r t
and omega_r the reference frequency of the pressure scale (the shaft speed when it turns).

Finite volumes (:mod:`stabkit.film.mesh`) with face film thicknesses give M P = b with M a
symmetric M-matrix. The Swift-Stieber (Reynolds) condition is the complementarity problem

    P >= 0,   w = M P - b >= 0,   P w = 0,

solved to convergence by the primal-dual active-set method (an exact Newton method for this
problem: each step solves the Reynolds equation on the current pressurised set and moves cells
between the sets by the sign of P and w; it stops when the sets repeat).

Dynamic coefficients come from the first-order perturbation of the discrete equations about
the static solution on its pressurised set (the cavitation boundary's first-order motion
contributes nothing, since P = dP/dn = 0 there): four right-hand sides, for d/dX, d/dY,
d/dX', d/dY', on the factorised operator of the last active-set step, taken in adjoint form
(two solves, one per force component). The bore stays
where it is while the journal is perturbed (handbook eqs. 29-31): the feed line of a bore fed
at its largest film stays at the angle of the static solution's largest film.

References
----------
.. [1] D. E. Sneck, J. H. Vohr, CRC Handbook of Lubrication Vol. II (1983), Reynolds equation
   and eqs. 29-31 (seed 000).
.. [2] C. A. A. Viana, D. S. Alves, T. H. Machado, Appl. Sci. 12 (2022) 3215, eqs. 1-3, 8-11
   (seed 001).
.. [3] M. Hintermueller, K. Ito, K. Kunisch, "The primal-dual active set strategy as a
   semismooth Newton method", SIAM J. Optim. 13 (2003) 865-888.
.. [4] J. W. Lund, K. K. Thomsen, "A calculation method and data for the dynamic coefficients
   of oil-lubricated journal bearings", ASME (1978).
"""

from __future__ import annotations

import functools
import itertools
import time
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla

from ..errors import CapacityExceeded, ConvergenceError, InputError
from ..threads import one_blas_thread
from .flow_regime import turbulence_factors
from .geometry import BearingGeometry
from .mesh import Mesh, build_mesh

__all__ = ["FilmSolution", "MatrixStructure", "ReynoldsMatrix", "ReynoldsProblem",
           "contact_radius", "minimum_film_thickness", "solve_film"]


class FilmForce:
    """Load and attitude of a film solution with ``force`` and ``eccentricity``."""

    force: np.ndarray
    eccentricity: np.ndarray

    @property
    def load(self) -> float:
        """Load capacity |F| [N]."""
        return float(np.hypot(*self.force))

    @property
    def attitude_angle(self) -> float:
        """Angle from the load line to the line of centres, in the direction of rotation
        [rad]; the load is the force that balances the film force (0 when centred)."""
        return attitude_angle(self.force, self.eccentricity)


@dataclass(frozen=True)
class FilmSolution(FilmForce):
    """Static (or instantaneous) solution of the oil film.

    Forces are those of the film on the journal; angles from +x towards +y.

    Attributes
    ----------
    force : ndarray (2,)
        Film force on the journal (F_x, F_y) [N].
    pressure : ndarray (n_theta, n_z)
        Pressure above ambient on the half grid 0 <= z <= L/2 [Pa].
    mesh : Mesh
        The grid (``pressure[i, j]`` at ``mesh.theta[i]``, ``mesh.zeta[j] * R``).
    eccentricity : ndarray (2,)
        Journal position (e_x, e_y) / c [-].
    friction_torque : float
        Viscous torque on the journal, against its rotation [N m]; Couette shear of the full
        film thickness in the cavitated region (as in Raimondi and Boyd).
    friction_force : float
        friction_torque / R [N].
    power_loss : float
        friction_torque * omega [W].
    inlet_flow : float
        Flow into the film at the trailing edges of grooves and feed lines [m^3/s].
    side_flow : float
        Flow out of both bearing ends [m^3/s].
    max_pressure : float
        Largest pressure [Pa].
    max_pressure_angle : float
        Angle of the largest pressure [rad].
    cavitated : ndarray (n_theta, n_z) of bool
        Cells held at zero pressure by the Swift-Stieber condition.
    residual : float
        Complementarity residual max|min(P, w)| relative to max P [-].
    iterations : int
        Active-set iterations.
    elapsed : float
        Wall time [s].
    """

    force: np.ndarray
    pressure: np.ndarray
    mesh: Mesh = field(repr=False)
    eccentricity: np.ndarray
    friction_torque: float
    friction_force: float
    power_loss: float
    inlet_flow: float
    side_flow: float
    max_pressure: float
    max_pressure_angle: float
    cavitated: np.ndarray = field(repr=False)
    residual: float
    iterations: int
    elapsed: float
    state: object = field(default=None, repr=False, compare=False)

    @property
    def cavitation_boundary(self) -> np.ndarray:
        """Angle at which the film ruptures in each axial row, nan where none [rad]."""
        cav = self.cavitated
        out = np.full(cav.shape[1], np.nan)
        for j in range(cav.shape[1]):
            starts = np.flatnonzero(cav[:, j] & ~np.roll(cav[:, j], 1))
            if starts.size:
                out[j] = self.mesh.theta[starts[0]] - 0.5 * self.mesh.dtheta[starts[0]]
        return out

    def plot(self, ax=None):
        """Pressure over the unrolled bore (full length, mirrored about the mid-plane).

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6.5, 3.8))
        m = self.mesh
        R = self.state.radius if self.state is not None else 1.0
        z = np.concatenate([-m.zeta[::-1], m.zeta]) * R * 1e3
        p = np.concatenate([self.pressure[:, ::-1], self.pressure], axis=1).T * 1e-6
        cs = ax.contourf(np.degrees(m.theta), z, p, levels=20, cmap="Greys")
        ax.contour(np.degrees(m.theta), z, p, levels=[1e-12], colors="k", linewidths=0.6)
        ax.figure.colorbar(cs, ax=ax, label="pressure [MPa]")
        ax.set_xlabel("angle θ from +x in the direction of rotation [deg]")
        ax.set_ylabel("axial position z [mm]")
        ax.set_title(f"max {self.max_pressure * 1e-6:.3g} MPa at "
                     f"{np.degrees(self.max_pressure_angle):.1f} deg", fontsize=10)
        return ax


def attitude_angle(force: np.ndarray, eccentricity: np.ndarray) -> float:
    """Angle from the load (the force balancing the film force) to the line of centres, in
    the direction of rotation [rad]; 0 for a centred journal."""
    if not np.any(eccentricity):
        return 0.0
    load_dir = np.arctan2(-force[1], -force[0])
    ecc_dir = np.arctan2(eccentricity[1], eccentricity[0])
    return float((ecc_dir - load_dir + np.pi) % (2 * np.pi) - np.pi)


@dataclass(frozen=True)
class _Grid:
    """A mesh with what every film solve on it reuses: the film thickness of the centred
    journal and its derivatives in the journal position at the faces and cell centres,
    the force weights and the matrix structure."""

    mesh: Mesh
    structure: "MatrixStructure"
    inner: np.ndarray            # faces between two cells
    dir_faces: np.ndarray        # faces to a fixed pressure
    dir_cell: np.ndarray         # the cell of each of those
    sides: np.ndarray            # (2, n_faces): the cell before and after each face, or
                                 # n_theta + k for the k-th face's fixed-pressure side
    face_weight: np.ndarray      # (n_faces, n_z): dzeta / face distance (g_t = a_f times it)
    axial_weight: np.ndarray     # (n_theta, n_z): dtheta / axial distance between centres,
                                 # the last to the end (g_z = a_c times it)
    h_face: np.ndarray
    h_cell: np.ndarray
    h_across: np.ndarray         # (n_theta,): the change of h_face across each cell
    dH_face: np.ndarray          # (2, n_faces): dH/dX = -cos, dH/dY = -sin at the faces
    dH_cell: np.ndarray          # (2, n_theta): the same at the cell centres
    dH_west: np.ndarray          # (2, n_theta, 1): dH_face at each cell's west face
    dH_east: np.ndarray          # (2, n_theta, 1): and at its east face
    dH_across: np.ndarray        # (2, n_theta): the change of dH_face across each cell
    couette_shift: np.ndarray    # (2, n_theta, n_z): -dH_across dzeta, d/dX and d/dY of the
                                 # Couette right-hand side of a unit s
    force_weights: np.ndarray    # (n, 2): the dimensionless force is force_weights.T @ P

    @classmethod
    def build(cls, geometry: BearingGeometry, m: Mesh) -> "_Grid":
        fl, fr = m.face_left, m.face_right
        # face film thickness: the mean of the two sides' lobes (they agree where lobes meet)
        lobe_l = np.where(fl >= 0, m.lobe[np.maximum(fl, 0)], m.lobe[np.maximum(fr, 0)])
        lobe_r = np.where(fr >= 0, m.lobe[np.maximum(fr, 0)], lobe_l)
        h_face = geometry.film_thickness(m.face_theta, lobe_l, 0.0, 0.0)
        if not np.array_equal(lobe_l, lobe_r):
            h_face = 0.5 * (h_face + geometry.film_thickness(m.face_theta, lobe_r, 0.0, 0.0))
        inner = (fl >= 0) & (fr >= 0)
        dir_faces = np.flatnonzero(~inner)
        dir_cell = np.where(fl[~inner] >= 0, fl[~inner], fr[~inner])
        fixed_side = np.zeros(fl.size, dtype=int)
        fixed_side[dir_faces] = m.n_theta + np.arange(dir_faces.size)
        sides = np.stack([np.where(fl >= 0, fl, fixed_side), np.where(fr >= 0, fr, fixed_side)])
        nz = m.n_z
        dist_z = np.empty(nz)
        dist_z[:-1] = 0.5 * (m.dzeta[:-1] + m.dzeta[1:])
        dist_z[-1] = 0.5 * m.dzeta[-1]
        # off-diagonal entries in the theta-major numbering: axial neighbours, then the
        # two cells of each inner theta face
        cell = np.arange(m.size).reshape(m.n_theta, nz)
        inner_faces = np.flatnonzero(inner)
        couplings = [(cell[:, :-1].ravel(), cell[:, 1:].ravel()),
                     (cell[fl[inner_faces]].ravel(), cell[fr[inner_faces]].ravel())]
        wraps = bool(np.any(fr[inner_faces] != fl[inner_faces] + 1))
        int_cos, int_sin = m.cell_trig
        weights = -np.stack([np.outer(int_cos, m.dzeta).ravel(),
                             np.outer(int_sin, m.dzeta).ravel()], axis=1)
        dH_face = -np.stack([np.cos(m.face_theta), np.sin(m.face_theta)])
        dH_cell = -np.stack([np.cos(m.theta), np.sin(m.theta)])
        dH_across = dH_face[:, m.east] - dH_face[:, m.west]
        face_weight = m.dzeta[None, :] / m.face_distance[:, None]
        axial_weight = m.dtheta[:, None] / dist_z[None, :]
        return cls(m, MatrixStructure.ordered(couplings, m.size, nz if wraps else None),
                   inner_faces, dir_faces, dir_cell, sides, face_weight, axial_weight, h_face,
                   geometry.film_thickness(m.theta, m.lobe, 0.0, 0.0),
                   h_face[m.east] - h_face[m.west], dH_face, dH_cell,
                   dH_face[:, m.west, None], dH_face[:, m.east, None], dH_across,
                   -dH_across[:, :, None] * m.dzeta, weights)


class _Operator:
    """Assembled discrete Reynolds operator for one journal position."""

    def __init__(self, problem: "ReynoldsProblem", grid: _Grid, e_x: float, e_y: float):
        m = grid.mesh
        self.grid, self.mesh = grid, m
        # the film thickness is linear in the journal position
        Hf = grid.h_face + e_x * grid.dH_face[0] + e_y * grid.dH_face[1]
        Hc = grid.h_cell + e_x * grid.dH_cell[0] + e_y * grid.dH_cell[1]
        if Hf.min() <= 0 or Hc.min() <= 0:
            raise InputError(f"the journal at eccentricity ({e_x:.4g}, {e_y:.4g}) touches "
                             f"the bore (smallest film thickness {min(Hf.min(), Hc.min()):.3g} "
                             "c).")
        self.Hf, self.Hc, self.e = Hf, Hc, (e_x, e_y)
        # flow coefficients 12 G H^3 and their derivatives in H (G = 1/12 when laminar)
        self.a_f, self.da_f = problem.flow_coefficient(Hf, axial=False)
        self.a_c, self.da_c = problem.flow_coefficient(Hc, axial=True)
        # conductances: theta faces (n_faces, n_z), zeta faces (n_theta, n_z), the last one
        # to the bearing end
        self.g_t = self.a_f[:, None] * grid.face_weight
        self.g_z = gz = self.a_c[:, None] * grid.axial_weight
        # every cell has one west and one east face, each inner or to a fixed pressure
        diag = self.g_t[m.east] + self.g_t[m.west]
        diag += gz
        diag[:, 1:] += gz[:, :-1]
        self.dir_faces, self.dir_cell = grid.dir_faces, grid.dir_cell
        values = -np.concatenate([gz[:, :-1].ravel(), self.g_t[grid.inner].ravel()])
        self.system = ReynoldsMatrix(grid.structure, diag.ravel(), values)
        self.couette = problem.couette
        self.P_fixed = m.face_pressure / problem.pressure_scale
        self.P_end = problem.end_pressure / problem.pressure_scale

    def rhs(self, vx: float = 0.0, vy: float = 0.0) -> np.ndarray:
        """b of M P = b for dimensionless journal velocity (dX/dtau, dY/dtau)."""
        m, grid = self.mesh, self.grid
        # the film thickness across each cell, linear in the journal position
        across = grid.h_across + self.e[0] * grid.dH_across[0] + self.e[1] * grid.dH_across[1]
        b = (-self.couette * across)[:, None] * m.dzeta[None, :]
        if vx or vy:
            b += 2 * self._squeeze(vx, vy)
        # the fixed pressures through the faces to them and through the bearing end
        np.add.at(b, self.dir_cell,
                  self.g_t[self.dir_faces] * self.P_fixed[self.dir_faces][:, None])
        b[:, -1] += self.g_z[:, -1] * self.P_end
        return b.ravel()

    def _squeeze(self, vx: float, vy: float) -> np.ndarray:
        """-int dH/dtau over each cell (the integral of cos and sin over the cell)."""
        m = self.mesh
        int_cos, int_sin = m.cell_trig
        return (vx * int_cos + vy * int_sin)[:, None] * m.dzeta[None, :]


@dataclass
class ReynoldsProblem:
    """The film of one bearing at one speed, ready to be solved at journal positions.

    Parameters
    ----------
    geometry : BearingGeometry
    viscosity : float
        Dynamic viscosity mu [Pa s].
    speed : float
        Shaft speed omega [rad/s], >= 0.
    n_theta, n_z : int
        Grid: cells around the circumference and over half the length.
    end_pressure : float
        Pressure at the bearing ends above ambient [Pa].
    max_iterations : int
        Limit on active-set iterations.
    density : float, optional
        Lubricant density [kg/m^3]; when given, the linearised turbulence factors
        G_x(Re_h), G_z(Re_h) of Ng-Pan / Elrod-Ng with the handbook's transition rule
        (:func:`stabkit.film.flow_regime.turbulence_factors`) replace the laminar 1/12, with
        the local Reynolds number Re_h = rho omega R h / mu. The friction stays laminar.
    """

    geometry: BearingGeometry
    viscosity: float
    speed: float
    n_theta: int = 72
    n_z: int = 12
    end_pressure: float = 0.0
    max_iterations: int = 200
    density: float | None = None
    _grid_cache: _Grid | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.viscosity) and self.viscosity > 0):
            raise InputError(f"viscosity must be a finite positive number, got "
                             f"{self.viscosity} Pa s.")
        if not (np.isfinite(self.speed) and self.speed >= 0):
            raise InputError(f"speed must be finite and >= 0, got {self.speed} rad/s.")

    @property
    def radius(self) -> float:
        """Journal radius [m]."""
        return self.geometry.radius

    @property
    def reynolds_number(self) -> float:
        """Couette Reynolds number at the clearance rho omega R c / mu [-] (0 laminar)."""
        if self.density is None:
            return 0.0
        g = self.geometry
        return self.density * self.speed * g.radius * g.clearance / self.viscosity

    def flow_coefficient(self, H: np.ndarray, axial: bool) -> tuple[np.ndarray, np.ndarray]:
        """12 G(Re_h) H^3 and its derivative in H (H^3 and 3 H^2 when laminar)."""
        if self.density is None:
            return H ** 3, 3 * H ** 2
        ratio = self.geometry.clearance / self.geometry.radius
        Re = self.reynolds_number * H

        def G(r):
            t = turbulence_factors(r, ratio)
            return 12 * (t.G_y if axial else t.G_x)

        dr = 1e-6 * np.maximum(Re, 1.0)
        dG = (G(Re + dr) - G(np.maximum(Re - dr, 0))) / (Re + dr - np.maximum(Re - dr, 0))
        g = G(Re)
        return g * H ** 3, 3 * g * H ** 2 + dG * self.reynolds_number * H ** 3

    @property
    def omega_ref(self) -> float:
        """Reference frequency of the pressure scale [rad/s]."""
        return self.speed if self.speed > 0 else 1.0

    @property
    def couette(self) -> float:
        """s = omega / omega_ref [-]."""
        return self.speed / self.omega_ref

    @property
    def pressure_scale(self) -> float:
        """p* = 6 mu omega_ref (R/c)^2 [Pa]."""
        g = self.geometry
        return 6 * self.viscosity * self.omega_ref * (g.radius / g.clearance) ** 2

    @property
    def force_scale(self) -> float:
        """Force of a unit dimensionless pressure integral, 2 p* R^2 (two halves) [N]."""
        return 2 * self.pressure_scale * self.geometry.radius ** 2

    def mesh(self, e_x: float, e_y: float) -> Mesh:
        """The grid with the feed line of a bore fed at its largest film placed at the
        largest film of the journal at (e_x, e_y) / c (built once for any other bore)."""
        return self._grid(e_x, e_y).mesh

    def _grid(self, e_x: float, e_y: float) -> _Grid:
        if self.geometry.feed_at_max_film or self._grid_cache is None:
            grid = _Grid.build(self.geometry, build_mesh(self.geometry, self.n_theta,
                                                         self.n_z, e_x, e_y))
            if not self.geometry.feed_at_max_film:
                self._grid_cache = grid
            return grid
        return self._grid_cache

    def solve(self, e_x: float, e_y: float, v_x: float = 0.0, v_y: float = 0.0,
              active: np.ndarray | None = None,
              feed_position: tuple[float, float] | None = None) -> FilmSolution:
        """Film at a journal position and velocity.

        Parameters
        ----------
        e_x, e_y : float
            Journal position / c [-].
        v_x, v_y : float
            Journal velocity [m/s].
        active : ndarray of bool, optional
            Cavitated set to start the active-set iteration from (e.g. a neighbouring
            solution's ``cavitated.ravel()``).
        feed_position : (float, float), optional
            For a bore fed at its largest film: the journal position / c [-] whose largest
            film places the feed line, e.g. a static position about which the journal is
            shifted with the feed line held in the housing; default (e_x, e_y). Other bores
            ignore it.

        Returns
        -------
        FilmSolution

        Raises
        ------
        ConvergenceError
            If the active-set iteration does not settle within ``max_iterations``.
        """
        return self.state(e_x, e_y, v_x, v_y, active, feed_position).solution()

    def state(self, e_x: float, e_y: float, v_x: float = 0.0, v_y: float = 0.0,
              active: np.ndarray | None = None,
              feed_position: tuple[float, float] | None = None) -> "_State":
        """The solved film of :meth:`solve` before its post-processing (torque, flows,
        pressure field): its ``force`` [N], ``cavitated`` cells and ``perturbation``, for
        loops that need no more (the time integration); the same as ``solve(...).state``.
        """
        t0 = time.perf_counter()
        for name, v in (("e_x", e_x), ("e_y", e_y), ("v_x", v_x), ("v_y", v_y)):
            if not np.isfinite(v):
                raise InputError(f"journal {name} must be finite, got {v}.")
        grid = self._grid(*((e_x, e_y) if feed_position is None else feed_position))
        op = _Operator(self, grid, e_x, e_y)
        c = self.geometry.clearance
        vel = (v_x / (c * self.omega_ref), v_y / (c * self.omega_ref))
        b = op.rhs(*vel)
        P, w, cav, solver, its, res = _active_set(op.system, b, active, self.max_iterations)
        return _State(self, op, P, w, cav, solver, b, np.array([e_x, e_y], dtype=float), its,
                      res, time.perf_counter() - t0)


@dataclass(frozen=True)
class MatrixStructure:
    """Where the off-diagonal entries of a symmetric Reynolds matrix are, and the order of
    its unknowns in which it is banded.

    In the theta-major numbering the matrix is banded with bandwidth n_z unless the film
    wraps all the way round. A film that wraps round the bore is numbered in a zig-zag
    order of its theta cells, 0, N-1, 1, N-2, 2, ..., which puts every cell within two
    places of its neighbours round the ring, the seam included, so that the matrix is
    banded with bandwidth 2 n_z in that order (the reverse Cuthill-McKee order of a ring has
    the same bandwidth). Banded Cholesky on one BLAS thread is then far cheaper than a
    general sparse LU (for matrices this small, threading costs twenty times the work).

    Attributes
    ----------
    rows, cols : ndarray of int
        The two unknowns of each off-diagonal entry (one entry per pair).
    groups : tuple of slice
        Parts of rows and cols in which no unknown appears twice in either.
    order : ndarray of int
        Unknown of each place in the banded order (new -> old).
    lo, hi : ndarray of int
        Places of each entry's two unknowns in that order, lo < hi.
    bandwidth : int
        Largest hi - lo.
    """

    rows: np.ndarray
    cols: np.ndarray
    groups: tuple[slice, ...]
    order: np.ndarray
    lo: np.ndarray
    hi: np.ndarray
    bandwidth: int

    @classmethod
    def ordered(cls, couplings: list[tuple[np.ndarray, np.ndarray]], n: int,
                zigzag: int | None = None) -> "MatrixStructure":
        """The structure of n unknowns with off-diagonal entries at the pairs (rows, cols)
        of each coupling (no unknown twice among the rows of one, nor among its columns),
        in the theta-major order, or in the zig-zag order of theta cells of ``zigzag``
        axial unknowns each."""
        if zigzag is None:
            order = np.arange(n)
        else:
            cells = n // zigzag
            ring = np.empty(cells, dtype=int)
            ring[0::2] = np.arange((cells + 1) // 2)
            ring[1::2] = np.arange(cells - 1, (cells + 1) // 2 - 1, -1)
            order = (ring[:, None] * zigzag + np.arange(zigzag)).ravel()
        ends = list(itertools.accumulate((r.size for r, _ in couplings), initial=0))
        groups = tuple(slice(a, b) for a, b in zip(ends[:-1], ends[1:]))
        rows = np.concatenate([r for r, _ in couplings])
        cols = np.concatenate([c for _, c in couplings])
        place = np.empty(n, dtype=int)
        place[order] = np.arange(n)
        i, j = place[rows], place[cols]
        lo, hi = np.minimum(i, j), np.maximum(i, j)
        return cls(rows, cols, groups, order, lo, hi, int((hi - lo).max()) if lo.size else 0)


class ReynoldsMatrix:
    """Symmetric positive-definite Reynolds matrix: its diagonal and off-diagonal values on
    a :class:`MatrixStructure`.

    A factorisation on a cavitated set factors only the pressurised rows and columns, in
    the structure's order (which keeps them banded, with at most the same bandwidth): the
    cavitated unknowns are zero and drop out.

    Parameters
    ----------
    structure : MatrixStructure
    diagonal : ndarray (n,)
    values : ndarray
        Off-diagonal values at (structure.rows, structure.cols).
    """

    def __init__(self, structure: MatrixStructure, diagonal: np.ndarray, values: np.ndarray):
        self.structure = structure
        self.diagonal = diagonal
        self.values = values

    def matvec(self, x: np.ndarray) -> np.ndarray:
        """M x."""
        s = self.structure
        y = self.diagonal * x
        for part in s.groups:
            rows, cols, v = s.rows[part], s.cols[part], self.values[part]
            y[rows] += v * x[cols]
            y[cols] += v * x[rows]
        return y

    def factor(self, cav: np.ndarray, extra: np.ndarray | None = None) -> "_Solver":
        """Factor of the rows and columns not in ``cav`` (the others held at zero), with an
        optional addition to the diagonal."""
        s = self.structure
        keep = ~cav[s.order]
        kept = s.order[keep]
        if not kept.size:
            return _Solver(kept, np.zeros((1, 0)))
        n, u = kept.size, s.bandwidth   # dropping unknowns narrows the band, if anything
        # LAPACK lower band storage (u + 1, n) in Fortran order, held as its transpose
        # with one more row: entry (row, column) of the factored matrix at
        # [column, row - column], flat index column * u + row; the entries of dropped
        # unknowns (placed at n (u + 1), beyond every kept entry) land in the extra row
        band = np.zeros((n + 1, u + 1))
        place = np.full(keep.size, n * (u + 1))
        place[keep] = np.arange(n)
        flat = np.minimum(place[s.lo] * u + place[s.hi], n * (u + 1))
        band.ravel()[flat] = self.values
        diag = self.diagonal if extra is None else self.diagonal + extra
        band[:n, 0] = diag[kept]
        with one_blas_thread():
            cho, info = _DPBTRF(band[:n].T, lower=1, overwrite_ab=1)
        if info != 0:
            raise np.linalg.LinAlgError(f"Reynolds matrix not positive definite "
                                        f"(LAPACK dpbtrf info {info}).")
        return _Solver(kept, cho)


_DPBTRF, _DPBTRS = sla.get_lapack_funcs(("pbtrf", "pbtrs"), dtype=float)


@dataclass
class _Solver:
    """Solves with the banded Cholesky factor of the pressurised unknowns ``kept`` (in the
    factor's order); the cavitated unknowns stay zero."""

    kept: np.ndarray
    cho: np.ndarray

    def solve(self, b: np.ndarray) -> np.ndarray:
        """M^-1 b for b of shape (n,) or (n, k) (one column at a time: LAPACK's banded
        solve of several columns is slower than as many solves of one)."""
        x = np.zeros(b.shape)
        if self.kept.size:
            with one_blas_thread():
                if b.ndim == 1:
                    x[self.kept] = _DPBTRS(self.cho, b[self.kept], lower=1, overwrite_b=1)[0]
                else:
                    for j in range(b.shape[1]):
                        x[self.kept, j] = _DPBTRS(self.cho, b[self.kept, j], lower=1,
                                                   overwrite_b=1)[0]
        return x


def _active_set(system: ReynoldsMatrix, b: np.ndarray, active: np.ndarray | None,
                max_iterations: int):
    """Primal-dual active-set solution of P >= 0, M P - b >= 0, P (M P - b) = 0."""
    n = b.size
    cav = np.zeros(n, bool) if active is None or active.size != n else active.copy()
    diag = system.diagonal
    history = set()
    P = w = np.zeros(n)
    for it in range(1, max_iterations + 1):
        solver = system.factor(cav)
        P = solver.solve(b)
        w = system.matvec(P) - b
        new = (w - diag * P) > 0        # cavitated: multiplier wins over pressure
        if np.array_equal(new, cav):
            return P, w, cav, solver, it, _complementarity(P, w, diag)
        key = new.tobytes()
        if key in history:
            break
        history.add(key)
        cav = new
    raise ConvergenceError("Swift-Stieber active-set iteration did not settle",
                           _complementarity(P, w, diag), it, P)


def _complementarity(P: np.ndarray, w: np.ndarray, diag: np.ndarray) -> float:
    """max|min(P, w / diag)| relative to max|P| [-]."""
    scale = max(np.abs(P).max(), 1e-300)
    return float(np.abs(np.minimum(P, w / diag)).max() / scale)


@dataclass
class _State:
    """A solved film and what its perturbation needs."""

    problem: ReynoldsProblem
    op: _Operator
    P: np.ndarray
    w: np.ndarray                # M P - b: zero where pressurised, >= 0 where cavitated
    cav: np.ndarray
    solver: _Solver
    b: np.ndarray
    eccentricity: np.ndarray
    iterations: int
    residual: float
    elapsed: float

    @property
    def radius(self) -> float:
        return self.problem.radius

    @property
    def cavitated(self) -> np.ndarray:
        """Cavitated cells (n_theta, n_z) of bool."""
        return self.cav.reshape(self.op.mesh.n_theta, self.op.mesh.n_z)

    @functools.cached_property
    def force(self) -> np.ndarray:
        """Film force on the journal (F_x, F_y) [N]."""
        return self._force(self.P) * self.problem.force_scale

    def _force(self, P: np.ndarray) -> np.ndarray:
        """Dimensionless force (-int P cos, -int P sin) over the half grid."""
        m = self.op.mesh
        Pm = P.reshape(m.n_theta, m.n_z) @ m.dzeta
        int_cos, int_sin = m.cell_trig
        return -np.array([Pm @ int_cos, Pm @ int_sin])

    def solution(self) -> FilmSolution:
        """The film's forces, friction, flows and pressures."""
        pr, g, m = self.problem, self.problem.geometry, self.op.mesh
        P = self.P.reshape(m.n_theta, m.n_z)
        force = self.force
        ps, R, c, mu = pr.pressure_scale, g.radius, g.clearance, pr.viscosity
        # friction on the journal: Couette mu U/h everywhere plus (h/2) dp/dx, i.e.
        # (c R p*/2) int H dP/dtheta, integrated by parts into -int P dH/dtheta plus [H P]
        # at the fixed-pressure faces
        couette = (mu * pr.speed * R ** 3 / c) * 2 * ((m.dtheta / self.op.Hc).sum()
                                                     * m.dzeta.sum())
        dH = self.op.Hf[m.east] - self.op.Hf[m.west]
        by_parts = -(P @ m.dzeta) @ dH
        east_end = m.face_left[self.op.dir_faces] == self.op.dir_cell
        by_parts += (np.where(east_end, 1.0, -1.0) * self.op.Hf[self.op.dir_faces]
                     * self.op.P_fixed[self.op.dir_faces]).sum() * m.dzeta.sum()
        pressure_part = c * R * ps / 2 * 2 * by_parts
        torque = (couette + pressure_part) * R
        # flows: face flux F = s H dzeta - g dP, scaled by omega_r R^2 c / 2
        q_scale = pr.omega_ref * R ** 2 * c / 2 * 2
        Pf = np.where(m.face_left[self.op.dir_faces] >= 0, 1.0, -1.0)
        cellP = P[self.op.dir_cell]
        Pd = self.op.P_fixed[self.op.dir_faces][:, None]
        flux = (pr.couette * self.op.Hf[self.op.dir_faces][:, None] * m.dzeta[None, :]
                - self.op.g_t[self.op.dir_faces] * np.where(Pf[:, None] > 0, Pd - cellP,
                                                            cellP - Pd))
        into = Pf[:, None] < 0                       # film lies downstream of the face
        inlet = float((flux * into).sum()) * q_scale
        side = float((self.op.g_z[:, -1] * (P[:, -1] - self.op.P_end)).sum()) * q_scale
        k = int(np.argmax(P))
        i, _ = divmod(k, m.n_z)
        return FilmSolution(force, P * ps, m, self.eccentricity, float(torque),
                            float(torque / R), float(torque * pr.speed), inlet, side,
                            float(P.max() * ps), float(m.theta[i] % (2 * np.pi)),
                            self.cav.reshape(m.n_theta, m.n_z), self.residual,
                            self.iterations, self.elapsed, self)

    def _boundary_ratios(self) -> tuple[np.ndarray, np.ndarray]:
        """delta / d on the circumferential faces (n_faces, n_z) and the axial faces
        (n_theta, n_z - 1): 1, or, where the face separates a pressurised from a cavitated
        cell, the cell-centre spacing delta over the distance d from the pressurised centre
        to the film boundary.

        The boundary is placed between the two cells from the pressurised values behind it,
        along the grid line: P ~ (s_b - s)^2 at a rupture (Swift-Stieber: P = dP/dn = 0) and
        P ~ (s - s_b) where the film reforms, so that the perturbed films vanish on the
        boundary itself rather than at the next cell centre (a Shortley-Weller boundary).
        """
        m = self.op.mesh
        P = self.P.reshape(m.n_theta, m.n_z)
        cav = self.cav.reshape(m.n_theta, m.n_z)
        fl, fr = m.face_left, m.face_right
        inner = self.op.grid.inner
        lc, rc = fl[inner], fr[inner]
        # circumferential faces with one side cavitated: a rupture in the direction of
        # rotation (left pressurised) seen from the left cell and the one behind it, a
        # reformation (right pressurised) from the right cell and the one beyond it
        f, j = np.nonzero(cav[lc] != cav[rc])
        lc, rc = lc[f], rc[f]
        rupture = ~cav[lc, j]
        far = np.where(rupture, fl[m.west[lc]], fr[m.east[rc]])
        spacing = np.where(rupture, m.face_distance[m.west[lc]], m.face_distance[m.east[rc]])
        ratio_t = np.ones((fl.size, m.n_z))
        ratio_t[inner[f], j] = _wall_ratio(P[np.where(rupture, lc, rc), j],
                                           np.where(far >= 0, P[np.maximum(far, 0), j], -1.0),
                                           spacing, m.face_distance[inner[f]])
        # axial faces between j and j + 1 with one side cavitated: a rupture towards the
        # end (j pressurised) seen from j and j - 1, one towards the mid-plane from j + 1
        # and j + 2 (none beyond the first and last cells)
        dz = 0.5 * (m.dzeta[:-1] + m.dzeta[1:])
        i, j = np.nonzero(cav[:, :-1] != cav[:, 1:])
        out = ~cav[i, j]
        far = np.where(out, j - 1, j + 2)
        has_far = (far >= 0) & (far < m.n_z)
        spacing = np.where(out, dz[np.maximum(j - 1, 0)], dz[np.minimum(j + 1, dz.size - 1)])
        ratio_z = np.ones((m.n_theta, m.n_z - 1))
        ratio_z[i, j] = _wall_ratio(P[i, np.where(out, j, j + 1)],
                                    np.where(has_far, P[i, np.clip(far, 0, m.n_z - 1)], -1.0),
                                    spacing, dz[j])
        return ratio_t, ratio_z

    def perturbation(self, boundary: bool = True, feed_follows: bool = False
                     ) -> tuple[np.ndarray, np.ndarray]:
        """Stiffness K [N/m] and damping C [N s/m] of the linear perturbation.

        The derivatives of the force dF = w^T M^-1 r (w the force weights, r the four
        right-hand sides for d/dX, d/dY, d/dX', d/dY') are taken in the adjoint form
        (M^-1 w)^T r: two solves, for the two force components, instead of four.

        ``boundary=False`` skips the sub-cell placement of the film boundary: the exact
        derivative of the discrete force on the current cavitated set, which is what
        Newton's method wants (and needs no new factorisation).

        The perturbation is that of the discrete equations on this solution's grid, so the
        feed line of a bore fed at its largest film stays where this solution put it, fixed
        in the housing: the dynamic coefficients (handbook eqs. 29-31).
        ``feed_follows=True`` adds the turning of that feed line with the journal (for a
        solution whose feed line is at its own largest film): the derivative of the static
        force of :meth:`ReynoldsProblem.solve` with its default feed line, which Newton's
        method for the static equilibrium wants. It changes no other bore.
        """
        op, m, pr, grid = self.op, self.op.mesh, self.problem, self.op.grid
        ratios = self._boundary_ratios() if boundary else None  # 1 at fixed-pressure faces
        r = self._position_rhs(ratios)
        solver = self.solver
        if boundary:
            ratio, ratio_z = ratios
            g_extra = op.g_t * (ratio - 1.0)                 # 0 at the fixed-pressure faces
            extra = g_extra[m.east] + g_extra[m.west]
            gz_extra = op.g_z[:, :-1] * (ratio_z - 1.0)
            extra[:, :-1] += gz_extra
            extra[:, 1:] += gz_extra
            extra = extra.ravel() * ~self.cav
            if np.any(extra):
                solver = op.system.factor(self.cav, extra)
        # the squeeze right-hand sides of d/dX', d/dY' are 2 int cos, 2 int sin over each
        # cell: -2 times the force weights
        adjoint = solver.solve(grid.force_weights)      # zero on the cavitated set
        c = pr.geometry.clearance
        K = -(adjoint.T @ r.T) * pr.force_scale / c
        C = 2 * (adjoint.T @ grid.force_weights) * pr.force_scale / (c * pr.omega_ref)
        return (self._feed_turning(K) if feed_follows else K), C

    def tangent(self) -> "_Tangent":
        """The film linearised in the journal position on this solution's cavitated set:
        dP/dX and dP/dY from two solves, and the static stiffness of :meth:`perturbation`
        without the film boundary's placement and with the feed line following
        (``boundary=False, feed_follows=True``), from the same solves."""
        r = self._position_rhs(None)
        dP = self.solver.solve(r.T)                     # zero on the cavitated set
        pr = self.problem
        c = pr.geometry.clearance
        K = self._feed_turning(-(self.op.grid.force_weights.T @ dP) * pr.force_scale / c)
        return _Tangent(self.eccentricity, self.P, dP, self.w, r, self.op.system, K)

    def _position_rhs(self, ratios: tuple[np.ndarray, np.ndarray] | None) -> np.ndarray:
        """d/dX and d/dY of b - M P at this solution's pressures (2, n), with the film
        boundary placed by the ratios of :meth:`_boundary_ratios`, or on the cell faces
        (None)."""
        op, m, pr, grid = self.op, self.op.mesh, self.problem, self.op.grid
        P = self.P.reshape(m.n_theta, m.n_z)
        # derivatives of the conductances in the film thickness at their faces
        dg_face = op.da_f[:, None] * grid.face_weight
        dg_axial = op.da_c[:, None] * grid.axial_weight
        dg_inner = dg_axial[:, :-1]
        if ratios is not None:
            dg_face, dg_inner = dg_face * ratios[0], dg_inner * ratios[1]
        # flux change through each face per unit change of its film thickness,
        # dg/dH (P_after - P_before): into the cell before it (whose east face it is), out
        # of the cell after it (whose west face it is)
        sides = np.empty((m.n_theta + op.dir_faces.size, m.n_z))
        sides[:m.n_theta] = P
        sides[m.n_theta:] = op.P_fixed[op.dir_faces][:, None]
        flux = dg_face * (sides[grid.sides[1]] - sides[grid.sides[0]])
        # the same net of each cell's axial faces and bearing end, which all have the film
        # thickness of the cell centre
        dz_flux = dg_inner * (P[:, 1:] - P[:, :-1])
        axial = np.zeros_like(P)
        axial[:, :-1] += dz_flux
        axial[:, 1:] -= dz_flux
        axial[:, -1] += dg_axial[:, -1] * (op.P_end - P[:, -1])
        # dH/dX = -cos and dH/dY = -sin at each face and centre (axis 0 the direction)
        r = (pr.couette * grid.couette_shift + grid.dH_east * flux[m.east]
             - grid.dH_west * flux[m.west] + grid.dH_cell[:, :, None] * axial)
        return r.reshape(2, -1)

    def _feed_turning(self, K: np.ndarray) -> np.ndarray:
        """The stiffness K [N/m] with the turning of the feed line of a bore fed at its
        largest film added (unchanged for other bores and a centred journal)."""
        pr, e = self.problem, self.eccentricity
        if not pr.geometry.feed_at_max_film or np.hypot(*e) == 0:
            return K
        # the feed line turns with the journal: a tangential displacement turns the
        # whole film of the plain bore, dF/dt = J F / |e|; a radial one does not
        c = pr.geometry.clearance
        r = e / np.hypot(*e)
        t = np.array([-r[1], r[0]])
        F = self._force(self.P) * pr.force_scale
        dF_dr = -K @ r * c
        dF_dt = np.array([-F[1], F[0]]) / np.hypot(*e)
        return -(np.outer(dF_dr, r) + np.outer(dF_dt, t)) / c


@dataclass(frozen=True)
class _Tangent:
    """A film solution linearised in the journal position (X, Y) = (e_x, e_y) / c.

    Attributes
    ----------
    position : ndarray (2,)
        (X, Y) of the solution [-].
    P, dP : ndarray (n,) and (n, 2)
        Dimensionless pressures and their derivatives in X and Y [-].
    w : ndarray (n,)
        Multipliers w = M P - b of the Swift-Stieber condition [-].
    r : ndarray (2, n)
        d/dX and d/dY of b - M P at the pressures P (M dP = r where pressurised).
    system : ReynoldsMatrix
        M at the position.
    K : ndarray (2, 2)
        Static stiffness [N/m], the feed line of a bore fed at its largest film following.
    """

    position: np.ndarray
    P: np.ndarray
    dP: np.ndarray
    w: np.ndarray
    r: np.ndarray
    system: "ReynoldsMatrix"
    K: np.ndarray

    def cavitated(self, position) -> np.ndarray:
        """The active-set test of the linearised film at another position (X, Y): a
        cavitated set to start that film's active-set iteration from."""
        d = np.asarray(position, dtype=float) - self.position
        dP = self.dP @ d
        w = self.w + self.system.matvec(dP) - d @ self.r     # w changes by M dP - r
        return w - self.system.diagonal * (self.P + dP) > 0


def _wall_ratio(near: np.ndarray, far: np.ndarray, spacing: np.ndarray, delta: np.ndarray
                ) -> np.ndarray:
    """delta / d for film boundaries beyond pressurised cells (see _boundary_ratios), the
    pressure taken quadratic in the distance to the boundary (zero pressure and zero
    gradient there); 1 where that places no boundary within the spacing.

    near, far: pressures of the pressurised cell and of the one behind it (a negative far
    value means there is none); spacing: distance between those two; delta: distance to the
    cavitated cell (all of one shape, one entry per boundary face).
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        d = spacing * np.sqrt(np.maximum(near, 0)) / (np.sqrt(np.maximum(far, 0))
                                                      - np.sqrt(np.maximum(near, 0)))
    ok = np.isfinite(d) & (far > near) & (near > 0)
    d = np.clip(np.where(ok, d, delta), 0.05 * delta, delta)
    return np.where(ok, delta / d, 1.0)


def solve_film(geometry: BearingGeometry, viscosity: float, speed: float, e_x: float,
               e_y: float, n_theta: int = 72, n_z: int = 12) -> FilmSolution:
    """Static film at a journal position (a convenience wrapper of ReynoldsProblem).

    Parameters
    ----------
    geometry : BearingGeometry
    viscosity : float
        Dynamic viscosity [Pa s].
    speed : float
        Shaft speed [rad/s].
    e_x, e_y : float
        Journal position / c [-].
    n_theta, n_z : int
        Grid.
    """
    return ReynoldsProblem(geometry, viscosity, speed, n_theta, n_z).solve(e_x, e_y)


@dataclass(frozen=True)
class Equilibrium:
    """Static equilibrium of the journal under a load, with its dynamic coefficients.

    Attributes
    ----------
    eccentricity : ndarray (2,)
        Journal position (e_x, e_y) / c [-].
    load : ndarray (2,)
        Applied load on the journal (W_x, W_y) [N], balanced by the film force.
    solution : FilmSolution
        The film at equilibrium.
    K, C : ndarray (2, 2)
        Stiffness [N/m] and damping [N s/m] in the inertial frame (f = f0 - K q - C q').
    iterations : int
        Newton iterations.
    residual : float
        |F + W| / |W| at the end [-].
    """

    eccentricity: np.ndarray
    load: np.ndarray
    solution: FilmSolution = field(repr=False)
    K: np.ndarray
    C: np.ndarray
    iterations: int
    residual: float

    @property
    def eccentricity_ratio(self) -> float:
        """eps = e / c [-]."""
        return float(np.hypot(*self.eccentricity))

    @property
    def attitude_angle(self) -> float:
        """Angle from the load to the line of centres in the direction of rotation [rad]."""
        return self.solution.attitude_angle


def coefficients_at(problem: ReynoldsProblem, e_x: float, e_y: float,
                    active: np.ndarray | None = None, boundary: bool = True,
                    feed_follows: bool = False
                    ) -> tuple[FilmSolution, np.ndarray, np.ndarray]:
    """Film solution and (K, C) by linear perturbation at a journal position.

    ``active`` is a cavitated set to start the active-set iteration from; ``boundary``
    places the film boundary between cells and ``feed_follows`` turns the feed line of a
    bore fed at its largest film with the journal (see :meth:`_State.perturbation`; by
    default it is fixed in the housing, as for the dynamic coefficients).
    """
    sol = problem.solve(e_x, e_y, active=active)
    K, C = sol.state.perturbation(boundary, feed_follows)
    return sol, K, C


def equilibrium(problem: ReynoldsProblem, load, start=None, tol: float = 1e-10,
                max_iterations: int = 60) -> Equilibrium:
    """Journal position at which the film carries a load (Newton with the stiffness).

    Parameters
    ----------
    problem : ReynoldsProblem
        Film of the bearing at its speed.
    load : array_like (2,)
        Load on the journal (W_x, W_y) [N]; e.g. (0, -W) for a weight W.
    start : array_like (2,), optional
        Starting position / c; default eps = 0.5 at 45 degrees ahead of the load.
    tol : float
        Convergence limit on |F + W| / |W|.
    max_iterations : int
        Limit on Newton iterations.

    Returns
    -------
    Equilibrium

    Raises
    ------
    ConvergenceError
        When Newton does not converge, or the load needs an eccentricity ratio above 0.99
        (the message gives the eccentricity reached).

    Notes
    -----
    The step solves (K c) de = F + W with K from the linear perturbation of the current
    film (kept from the step before when the two residuals multiply below tol / 100),
    and is halved until |F + W| decreases and the journal stays clear of the bore; the
    active-set iteration at a trial position starts from the cavitated set of the film
    linearised there. The feed line of a bore fed at its largest film follows the iterates
    (K includes its turning); the coefficients at the equilibrium hold it fixed in the
    housing.
    """
    with one_blas_thread():
        return _equilibrium(problem, load, start, tol, max_iterations)


def _equilibrium(problem: ReynoldsProblem, load, start, tol: float,
                 max_iterations: int) -> Equilibrium:
    W = load_vector(load)
    e, state, its, res = _equilibrium_position(problem, W, start, tol, max_iterations)
    K, C = state.perturbation()
    return Equilibrium(e, W, state.solution(), K, C, its, res)


def _equilibrium_position(problem: ReynoldsProblem, W: np.ndarray, start, tol: float,
                          max_iterations: int):
    """(position, solved film state, iterations, residual) of the equilibrium under W."""
    active = None
    if start is not None:
        e = np.asarray(start, dtype=float)
    elif problem.n_theta >= 64:
        # a cold start on a grid four times coarser is cheap and lands Newton within a
        # step or two of the answer on the fine grid
        coarse = ReynoldsProblem(problem.geometry, problem.viscosity, problem.speed,
                                 problem.n_theta // 4, max(problem.n_z // 2, 4),
                                 end_pressure=problem.end_pressure, density=problem.density)
        e, rough, _, _ = _equilibrium_position(coarse, W, None, 1e-6, 60)
        active = _transfer(rough, problem.mesh(*e))
    else:                     # half way to the bore, 45 degrees ahead of the load
        a = np.arctan2(W[1], W[0]) + np.pi / 4
        u = np.array([np.cos(a), np.sin(a)])
        e = 0.5 * contact_radius(problem.geometry, u) * u

    first_active = active
    # the film last linearised (its stiffness and its pressures' derivatives), with its
    # residual: a step with a stiffness from a residual r_K, taken at a residual r, leaves a
    # residual of about r_K r (Newton's method with an older Jacobian), so that the
    # stiffness is kept when that is far below tol and computed afresh otherwise; a trial
    # position's active-set iteration starts from the linearised film's cavitated set there
    latest = {}

    def evaluate(pos, previous):
        if previous is None:
            active = first_active
        elif latest["state"] is previous:    # the film linearised from where the step began
            active = latest["tangent"].cavitated(pos)
        else:
            active = previous.cav
        state = problem.state(*pos, active=active)

        def stiffness():
            res = load_residual(state.force, W)
            if not latest or latest["residual"] * res >= 0.01 * tol:
                latest.update(tangent=state.tangent(), residual=res, state=state)
            return latest["tangent"].K

        return state, stiffness

    return newton_journal(evaluate, W, e, problem.geometry, tol, max_iterations)


def load_residual(force: np.ndarray, load: np.ndarray) -> float:
    """|F + W| / |W| of a film force F under a load W [-]."""
    return float(np.hypot(*(force + load)) / np.hypot(*load))


def load_vector(load) -> np.ndarray:
    """A load on the journal as a non-zero finite 2-vector [N] (InputError otherwise)."""
    W = np.asarray(load, dtype=float)
    if W.shape != (2,) or not np.all(np.isfinite(W)) or np.hypot(*W) == 0:
        raise InputError(f"load must be a non-zero finite 2-vector in N, got {load}.")
    return W


def newton_journal(evaluate, load: np.ndarray, start: np.ndarray, geometry: BearingGeometry,
                   tol: float, max_iterations: int):
    """Journal position at which a film carries ``load``: Newton with a trust region.

    The step solves (K c) de = F + W; it is limited to half the way to where the journal
    would touch the bore, and halved until |F + W| decreases (a failed film solve counts as
    no decrease).

    Parameters
    ----------
    evaluate : callable
        (position / c, previous solution or None) -> (solution with ``force``, K [N/m]);
        K may be None for a solution within ``tol`` of the load (no step is taken from
        it), or a callable returning it, called only when a step is taken from the
        solution; may raise InputError or ConvergenceError for a position it cannot solve.
    load : ndarray (2,)
        Load on the journal [N].
    start : ndarray (2,)
        Starting position / c.
    geometry : BearingGeometry
        The bore (clearance and where the journal would touch it).
    tol, max_iterations :
        Limit on |F + W| / |W| and on Newton iterations.

    Returns
    -------
    (position, solution, iterations, residual)

    Raises
    ------
    CapacityExceeded
        When the film force stays below the load as the journal nears the wall (no step
        decreases the residual, or the journal reaches 0.99 of the wall): the film cannot
        carry the load; the message gives the force carried and the eccentricity reached.
    ConvergenceError
        When the iteration stops so while the film force is as large as the load but
        points elsewhere; the message gives its parts against and across the load.
    """
    W, e = np.asarray(load, dtype=float), np.asarray(start, dtype=float)
    Wn = float(np.hypot(*W))
    c = geometry.clearance
    sol, K = evaluate(e, None)
    res = load_residual(sol.force, W)
    if res < tol:
        return e, sol, 0, res
    K = K() if callable(K) else K
    # the film force is known to round-off of the film's scale |K c|: when no step lowers
    # a residual below that, the journal is at its equilibrium however small the load (a
    # near-centred journal carrying a tiny load)
    floor = 16 * np.finfo(float).eps * float(np.abs(K * c).max()) / Wn
    for it in range(1, max_iterations + 1):
        if res < tol:
            return e, sol, it - 1, res
        K = K() if callable(K) else K
        step = np.linalg.solve(K * c, sol.force + W)
        eps, wall = float(np.hypot(*e)), contact_radius(geometry, e + step)
        new_eps = float(np.hypot(*(e + step)))
        limit = eps + 0.5 * (0.995 * wall - eps) if new_eps > eps else np.inf
        lam = min(1.0, (limit - eps) / (new_eps - eps)) if new_eps > limit else 1.0
        while True:
            trial = e + lam * step
            try:
                new = evaluate(trial, sol)
                new_res = load_residual(new[0].force, W)
            except (InputError, ConvergenceError):
                new, new_res = None, np.inf
            if new_res < res:
                break
            lam *= 0.5
            if lam < 1e-4 and res <= floor:
                return e, sol, it - 1, res
            if lam < 1e-4:
                raise _no_equilibrium(sol.force, W, eps, wall, res, it, e)
        e, (sol, K), res = trial, new, new_res
        if lam < 1.0:                 # else wall is already that of e = e + step
            wall = contact_radius(geometry, e)
        if np.hypot(*e) > 0.99 * wall and res > tol:
            raise _no_equilibrium(sol.force, W, float(np.hypot(*e)), wall, res, it, e)
    raise ConvergenceError("static equilibrium did not converge", res, max_iterations, e)


def _no_equilibrium(force: np.ndarray, load: np.ndarray, eps: float, wall: float,
                    residual: float, iterations: int, position: np.ndarray
                    ) -> ConvergenceError:
    """Why the equilibrium iteration stopped: a film force smaller than the load near the
    wall (:class:`CapacityExceeded`: the film cannot carry it), or one as large but pointing
    elsewhere (a ConvergenceError: an equilibrium may exist that the iteration did not
    reach), with its parts against and across the load."""
    Wn, Fn = float(np.hypot(*load)), float(np.hypot(*force))
    where = f"when the journal reached eps = {eps:.4f}, the wall at {wall:.4f}"
    if Fn < Wn:
        return CapacityExceeded(f"no equilibrium: the film cannot carry {Wn:.4g} N (it "
                                f"carried {Fn:.4g} N {where})", residual, iterations, position)
    against = float(-(force @ load) / Wn)
    across = float(abs(force[0] * load[1] - force[1] * load[0]) / Wn)
    return ConvergenceError(
        f"no equilibrium found under {Wn:.4g} N: the iteration stalled {where}, with a film "
        f"force of {Fn:.4g} N, {against:.4g} N against the load and {across:.4g} N across it",
        residual, iterations, position)


def _transfer(state: "_State", mesh: Mesh) -> np.ndarray:
    """The cavitated set of a solved film carried over to another grid.

    The pressure P, continued into the cavitated cells by minus the multiplier
    (M P - b) / diag (the active-set test of :func:`_active_set`), is interpolated linearly
    to the other grid's cell centres, round the bore and along it (held beyond the first
    and last axial centres); the set is where that is negative. The film boundary then
    falls between the source grid's centres rather than on its faces, which saves
    active-set iterations on the other grid.
    """
    src = state.op.mesh
    phi = np.where(state.cav, -state.w / state.op.system.diagonal, state.P)
    phi = phi.reshape(src.n_theta, src.n_z)
    ring = np.argsort(src.theta % (2 * np.pi))
    th = src.theta[ring] % (2 * np.pi)
    th = np.concatenate([th[-1:] - 2 * np.pi, th, th[:1] + 2 * np.pi])   # one turn round
    phi = phi[np.concatenate([ring[-1:], ring, ring[:1]])]
    t = mesh.theta % (2 * np.pi)
    i = np.clip(np.searchsorted(th, t) - 1, 0, th.size - 2)
    f = ((t - th[i]) / (th[i + 1] - th[i]))[:, None]
    along = phi[i] * (1 - f) + phi[i + 1] * f                  # (mesh.n_theta, src.n_z)
    zs = src.zeta
    k = np.clip(np.searchsorted(zs, mesh.zeta) - 1, 0, zs.size - 2)
    g = np.clip((mesh.zeta - zs[k]) / (zs[k + 1] - zs[k]), 0.0, 1.0)
    return (along[:, k] * (1 - g) + along[:, k + 1] * g < 0).ravel()


def contact_radius(geometry: BearingGeometry, e: np.ndarray) -> float:
    """Eccentricity ratio at which the journal, moved in the direction of e, touches the
    bore (1 for a plain bore)."""
    n = np.hypot(*e)
    if n == 0:
        return 1.0
    directions, base = _bore_profile(geometry)
    proj = e @ directions / n
    towards = proj > 0
    return float((base[towards] / proj[towards]).min()) if towards.any() else np.inf


def minimum_film_thickness(geometry: BearingGeometry, e_x, e_y):
    """Smallest film thickness over the lobes, h_min/c, of the journal at eccentricity
    ratios (e_x, e_y) [-], on 1441 angles (0.25 deg); negative where the journal would be
    inside the bore.

    Parameters
    ----------
    geometry : BearingGeometry
        The bore.
    e_x, e_y : float or array_like
        Eccentricity ratios [-] (arrays of one shape: one journal position each).

    Returns
    -------
    float or ndarray
        h_min/c [-], of the shape of e_x.
    """
    (cos, sin), base = _bore_profile(geometry)
    ex, ey = np.asarray(e_x, dtype=float), np.asarray(e_y, dtype=float)
    h = (base - ex[..., None] * cos - ey[..., None] * sin).min(axis=-1)
    return float(h) if h.ndim == 0 else h


@functools.lru_cache(maxsize=64)
def _bore_profile(geometry: BearingGeometry) -> tuple[np.ndarray, np.ndarray]:
    """cos and sin of the angles on the lobes (2, k), and the film thickness of the
    centred journal there (k,) (computed once per bore)."""
    th = _CONTACT_ANGLES
    lobes = geometry.lobe_index(th)
    th, lobes = th[lobes >= 0], lobes[lobes >= 0]
    return np.stack([np.cos(th), np.sin(th)]), geometry.film_thickness(th, lobes, 0.0, 0.0)


_CONTACT_ANGLES = np.linspace(0.0, 2 * np.pi, 1441)
