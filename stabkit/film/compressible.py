"""Isothermal compressible Reynolds equation (gas films) and its complex perturbation.

With P = p / p_a, H = h / c, zeta = z / R, tau = omega t and the bearing number
Lambda = 6 mu omega R^2 / (p_a c^2), the isothermal Reynolds equation is

    d/dtheta(P H^3 dP/dtheta - Lambda P H) + d/dzeta(P H^3 dP/dzeta) = 2 Lambda d(PH)/dtau,

with P = 1 at the bearing ends and in relief grooves (or a groove's own pressure).

Finite volumes on the grid of :mod:`stabkit.film.mesh`. The circumferential flux
q = D dP/dtheta - a P (D = P H^3, a = Lambda H) is a convection-diffusion flux whose cell
Peclet number a dtheta / D reaches several units at high Lambda; it is discretised by
exponential fitting (Scharfetter-Gummel / Il'in),

    q_f = (g / delta) (P_r - P_l) - a P_l,   g = a delta / (exp(a delta / D) - 1),

which is exact for the one-dimensional flux at any Peclet number and second order on a
smooth solution. The steady equations are solved by Newton's method; the Jacobian of each
face flux is exact (the derivatives of the face formula), and a continuation in
Lambda takes over when Newton does not converge from P = 1.

For a journal whirling at nu, q = q0 + Re(q1 e^{i nu t}) and P = P0 + Re(P1 e^{i nu t}); the
first-order equations

    (J_P - 2 i Lambda gamma H0 V) P1 = -(dR/dH) H1 + 2 i Lambda gamma P0 H1 V,

gamma = nu / omega, give the film impedance Z(nu) = K(nu) + i nu C(nu) (f1 = -Z q1). The
systems of many whirl ratios differ by the diagonal squeeze term alone and share one real
factorisation of J_P and one Krylov space (:func:`_shifted_solutions`).

References
----------
.. [1] W. A. Gross, Gas Film Lubrication, Wiley (1962): the isothermal Reynolds equation and
   the bearing number.
.. [2] J. W. Lund, "Calculation of stiffness and damping properties of gas bearings",
   J. Lubr. Technol. 90 (1968) 793-803: the perturbation at whirl frequency.
.. [3] D. L. Scharfetter, H. K. Gummel, IEEE Trans. Electron Devices 16 (1969) 64-77;
   A. M. Il'in, Math. Notes 6 (1969) 596-602: exponential fitting.
.. [4] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3.2 (seed 002).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import get_lapack_funcs

from ..errors import ConvergenceError, InputError
from .geometry import BearingGeometry
from ..threads import one_blas_thread
from .incompressible import FilmForce
from .mesh import MAX_GRID_CELLS, Mesh, build_mesh

__all__ = ["GasFilmProblem", "GasFilmSolution", "GasFilmState", "transient_forces"]

_STEP = 1e-30          # complex step
#: Whirl ratios from which the perturbations are solved in one Krylov space rather than by a
#: complex factorisation each: a block of the space costs about one such factorisation, and
#: the seed's wave bearing needs 6 blocks at Lambda = 0.2 to 14 at Lambda = 15.
_KRYLOV_RATIOS = 10


def _fitted(D: np.ndarray, a_delta: np.ndarray) -> np.ndarray:
    """g = a delta / (exp(a delta / D) - 1) = D B(a delta / D), B the Bernoulli function."""
    x = a_delta / D
    small = np.abs(x) < 1e-4
    xs = np.where(small, 1.0, x)
    return np.where(small, D * (1 - x / 2 + x * x / 12), a_delta / (np.exp(xs) - 1.0))


def _fitted_slope(D: np.ndarray, a_delta: np.ndarray, g: np.ndarray) -> np.ndarray:
    """dg/dD at fixed a delta for g = :func:`_fitted` (D, a delta): (g / D)(x + g / D), x =
    a delta / D, which is 1 - x^2 / 12 on the series branch."""
    x = a_delta / D
    return np.where(np.abs(x) < 1e-4, 1 - x * x / 12, g / D * (x + g / D))


def _column_order(mesh: Mesh) -> np.ndarray:
    """Circumferential columns in the order that gives the narrowest band.

    Where a fixed-pressure face cuts the ring, the columns follow the rotation from a cut
    and only neighbouring columns couple (half-bandwidth n_z); an uncut ring is folded,
    0, n - 1, 1, n - 2, ..., so that the wrap-around couples columns two apart (2 n_z).
    """
    n = mesh.n_theta
    cut = np.flatnonzero(mesh.face_left[mesh.west] < 0)
    if cut.size:
        return np.roll(np.arange(n), -cut[0])
    fold = np.empty(n, dtype=int)
    fold[0::2] = np.arange((n + 1) // 2)
    fold[1::2] = n - 1 - np.arange(n // 2)
    return fold


def _shifted_solutions(apply, c0: np.ndarray, c1: np.ndarray, shifts: np.ndarray,
                       max_blocks: int, tol: float = 1e-12
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """x(s) solving (I - i s M) x = c0 + i s c1 for real shifts s, all from one Krylov space.

    A Krylov space does not change when the identity is added to the matrix, so one block
    Arnoldi basis V of M from [c0, c1], M V_m = V_m H_m + V_{m+1} B E_m^T, serves every
    shift: x(s) = V_m y(s) with (I - i s H_m) y(s) = R_0 (e_1 + i s e_2) (c = V_1 R_0), whose
    residual is i s V_{m+1} B y_m(s) (y_m the last block of y). Blocks are added until the
    residual of every shift is below ``tol`` relative to its right-hand side.

    Parameters
    ----------
    apply : callable
        V (n, p) -> M V.
    c0, c1 : ndarray (n, k)
        Real right-hand sides.
    shifts : ndarray (m,)
        s [-].
    max_blocks : int
        Most blocks of 2 k vectors in the basis.
    tol : float
        Relative residual [-].

    Returns
    -------
    basis : ndarray (n, q)
        V_m.
    coefficients : ndarray (m, q, k), complex
        y(s): x(s) = basis @ coefficients[i].
    converged : ndarray (m,) of bool
        The shifts whose residual met ``tol`` (the others' y are the last iterates).
    """
    n, k = c0.shape
    p = 2 * k
    Vt = np.zeros((p * (max_blocks + 1), n))              # the basis vectors as rows
    H = np.zeros((p * (max_blocks + 1), p * max_blocks))
    Q, R0 = np.linalg.qr(np.hstack([c0, c1]))
    Vt[:p] = Q.T
    s = np.asarray(shifts, dtype=float)[:, None, None]
    rhs = R0[:, :k] + 1j * s * R0[:, k:]                  # (m, p, k)
    size = np.linalg.norm(rhs, axis=1)

    def projected(which, q, B):
        b = np.zeros((which.size, q, k), dtype=complex)
        b[:, :p] = rhs[which]
        y = np.linalg.solve(np.eye(q) - 1j * s[which] * H[:q, :q], b)
        residual = np.abs(s[which, 0]) * np.linalg.norm(B @ y[:, q - p:], axis=1)
        return y, np.all(residual <= tol * size[which], axis=1)

    every = np.arange(s.size)
    watched = every[[np.argmax(np.abs(shifts))]]          # the largest shift converges last
    for j in range(max_blocks):
        block, done = slice(j * p, (j + 1) * p), slice(0, (j + 1) * p)
        W = apply(Vt[block].T)
        for _ in range(2):                                # classical Gram-Schmidt, twice
            h = Vt[done] @ W
            W -= Vt[done].T @ h
            H[done, block] += h
        Q, B = np.linalg.qr(W)
        Vt[(j + 1) * p:(j + 2) * p] = Q.T
        H[(j + 1) * p:(j + 2) * p, block] = B
        q = (j + 1) * p
        y, converged = projected(watched, q, B)
        if np.all(converged):
            y, converged = projected(every, q, B)
            if np.all(converged):
                break
            watched = every[~converged]
    else:
        y, converged = projected(every, q, B)
    return Vt[:q].T, y, converged


class _Stencil:
    """The unknowns each face flux couples, and the film's matrices in LAPACK band storage.

    Built once per grid: the unknowns are put in the order of :func:`_column_order`, and
    the band storage position of every entry of the Jacobian (in the order of
    :meth:`GasFilmState.jacobian`'s derivatives) is fixed, so that a matrix is assembled
    by one summation of its entries into place.

    Attributes
    ----------
    left, right : ndarray (n_faces, n_z) of int
        Unknown before and after each circumferential face, -1 for a fixed side.
    idx : ndarray (n_theta, n_z) of int
        Unknown of each cell.
    order : ndarray (n,) of int
        Unknown at each position of the band.
    rank : ndarray (n,) of int
        Position in the band of each unknown.
    lower, upper : int
        Sub- and super-diagonals of the band.
    diagonal : int
        Row of the diagonal in the band storage.
    shape : (int, int)
        Shape of the band storage, (2 lower + upper + 1, n) (the first ``lower`` rows are
        the room the LU factors fill in).
    """

    def __init__(self, mesh: Mesh) -> None:
        nt, nz = mesh.n_theta, mesh.n_z
        n = nt * nz
        fl, fr = mesh.face_left, mesh.face_right
        self.idx = idx = np.arange(n).reshape(nt, nz)
        self.left = np.where(fl[:, None] >= 0, idx[np.maximum(fl, 0)], -1)
        self.right = np.where(fr[:, None] >= 0, idx[np.maximum(fr, 0)], -1)
        self.order = idx[_column_order(mesh)].ravel()
        self.rank = np.empty(n, dtype=int)
        self.rank[self.order] = np.arange(n)
        L, Rr = self.left, self.right
        up = np.where(np.arange(nz) < nz - 1, np.roll(idx, -1, axis=1), -1)
        # rows and columns of d(flux)/d(side) entries: R[left] += q_theta, R[right] -= q_theta
        # and R[j] += q_z[j], R[j + 1] -= q_z[j] (q_z[j] from P[j] and P[j + 1])
        rows = [L, L, Rr, Rr, idx, idx, up, up]
        cols = [L, Rr, L, Rr, idx, up, idx, up]
        valid = np.concatenate([((r >= 0) & (c >= 0)).ravel() for r, c in zip(rows, cols)])
        r = self.rank[np.concatenate([x.ravel() for x in rows])]
        c = self.rank[np.concatenate([x.ravel() for x in cols])]
        self.lower = int(np.max((r - c)[valid], initial=0))
        self.upper = int(np.max((c - r)[valid], initial=0))
        self.diagonal = self.lower + self.upper
        self.shape = (2 * self.lower + self.upper + 1, n)
        size = self.shape[0] * n
        self._position = np.where(valid, (self.diagonal + r - c) * n + c, size)

    def assemble(self, entries: np.ndarray) -> np.ndarray:
        """Band storage of the matrix with the given entries (duplicates summed).

        Parameters
        ----------
        entries : ndarray
            The values of the Jacobian's derivatives, concatenated in their fixed order
            (those of fixed sides included; they are dropped).
        """
        size = self.shape[0] * self.shape[1]
        return np.bincount(self._position, entries, size + 1)[:size].reshape(self.shape)

    def solve(self, band: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """Solution of the banded system for a right-hand side (n,) or (n, k) in the
        unknowns' own numbering."""
        return self.solve_ordered(band, rhs[self.order])[self.rank]

    def factorise(self, band: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Banded LU factors (LAPACK gbtrf) of a matrix, for :meth:`solve_factored`.

        Raises
        ------
        numpy.linalg.LinAlgError
            When the matrix is singular.
        """
        gbtrf = get_lapack_funcs("gbtrf", (band,))
        lu, pivots, info = gbtrf(band, self.lower, self.upper)
        if info != 0:
            raise np.linalg.LinAlgError(f"singular banded matrix (LAPACK info {info})")
        return lu, pivots

    def solve_factored(self, factors: tuple[np.ndarray, np.ndarray], rhs: np.ndarray
                       ) -> np.ndarray:
        """Solution (LAPACK gbtrs) for right-hand sides (n, k) in the band's order, from the
        factors of :meth:`factorise`."""
        lu, pivots = factors
        gbtrs = get_lapack_funcs("gbtrs", (lu, rhs))
        x, _ = gbtrs(lu, self.lower, self.upper, rhs, pivots)
        return x

    def solve_ordered(self, band: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        """Solution (banded LU, LAPACK gbsv) for a right-hand side in the band's order.

        Raises
        ------
        numpy.linalg.LinAlgError
            When the matrix is singular.
        """
        b = rhs.astype(np.result_type(band, rhs))
        gbsv = get_lapack_funcs("gbsv", (band, b))
        _, _, x, info = gbsv(self.lower, self.upper, band, b)
        if info != 0:
            raise np.linalg.LinAlgError(f"singular banded matrix (LAPACK info {info})")
        return x


@dataclass(frozen=True)
class GasFilmSolution(FilmForce):
    """Steady gas film at a journal position.

    Attributes
    ----------
    force : ndarray (2,)
        Film force on the journal [N].
    pressure : ndarray (n_theta, n_z)
        Absolute pressure on the half grid [Pa].
    mesh : Mesh
    eccentricity : ndarray (2,)
        Journal position / c [-].
    bearing_number : float
        Lambda [-].
    friction_torque : float
        Viscous torque on the journal [N m].
    power_loss : float
        friction_torque * omega [W].
    iterations : int
        Newton iterations (all continuation steps).
    residual : float
        Largest residual relative to the largest face flux [-].
    elapsed : float
        Wall time [s].
    """

    force: np.ndarray
    pressure: np.ndarray
    mesh: Mesh = field(repr=False)
    eccentricity: np.ndarray
    bearing_number: float
    friction_torque: float
    power_loss: float
    iterations: int
    residual: float
    elapsed: float
    state: object = field(default=None, repr=False, compare=False)

    def plot(self, ax=None):
        """Pressure above ambient over the unrolled bore (mirrored about the mid-plane)."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6.5, 3.8))
        m, R = self.mesh, self.state.problem.geometry.radius
        z = np.concatenate([-m.zeta[::-1], m.zeta]) * R * 1e3
        pa = self.state.problem.ambient_pressure
        p = (np.concatenate([self.pressure[:, ::-1], self.pressure], axis=1).T - pa) * 1e-3
        cs = ax.contourf(np.degrees(m.theta), z, p, levels=20, cmap="Greys")
        ax.figure.colorbar(cs, ax=ax, label="pressure above ambient [kPa]")
        ax.set_xlabel("angle θ from +x in the direction of rotation [deg]")
        ax.set_ylabel("axial position z [mm]")
        ax.set_title(f"Λ = {self.bearing_number:.3g}", fontsize=10)
        return ax


@dataclass
class GasFilmProblem:
    """A gas film of one bearing at one speed.

    Parameters
    ----------
    geometry : BearingGeometry
    viscosity : float
        Gas viscosity [Pa s].
    speed : float
        Shaft speed [rad/s], > 0.
    ambient_pressure : float
        p_a [Pa], > 0 (groove pressures of the geometry are above ambient).
    n_theta, n_z : int
        Grid.
    """

    geometry: BearingGeometry
    viscosity: float
    speed: float
    ambient_pressure: float = 101325.0
    n_theta: int = 72
    n_z: int = 12
    max_iterations: int = 50
    _mesh: Mesh | None = field(default=None, repr=False)
    _stencil: _Stencil | None = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.viscosity) and self.viscosity > 0):
            raise InputError(f"gas viscosity must be a finite positive number, got "
                             f"{self.viscosity} Pa s.")
        if not (np.isfinite(self.speed) and self.speed > 0):
            raise InputError(f"speed must be a finite positive number, got {self.speed} rad/s.")
        if not (np.isfinite(self.ambient_pressure) and self.ambient_pressure > 0):
            raise InputError(f"ambient pressure must be a finite positive number, got "
                             f"{self.ambient_pressure} Pa.")

    @property
    def bearing_number(self) -> float:
        """Lambda = 6 mu omega R^2 / (p_a c^2) [-]."""
        g = self.geometry
        return 6 * self.viscosity * self.speed * g.radius ** 2 / (self.ambient_pressure
                                                                  * g.clearance ** 2)

    @property
    def mesh(self) -> Mesh:
        """The grid (built once)."""
        if self._mesh is None:
            self._mesh = build_mesh(self.geometry, self.n_theta, self.n_z)
            peclet = self.bearing_number * self._mesh.dtheta.max()
            if peclet > 8:
                needed = int(np.ceil(self.bearing_number * 2 * np.pi / 4))
                advice = (f"use n_theta >= {needed}" if needed <= MAX_GRID_CELLS else
                          f"it needs {needed} cells around, more than the {MAX_GRID_CELLS} a "
                          f"grid may have: the film is beyond what the solver resolves "
                          f"(a lower speed, a larger clearance or a smaller bore lowers "
                          f"the bearing number)")
                raise InputError(
                    f"bearing number {self.bearing_number:.3g} is too high for a grid of "
                    f"{self.n_theta} cells around the bore (cell Peclet number {peclet:.3g}); "
                    f"{advice}.")
        return self._mesh

    @property
    def stencil(self) -> _Stencil:
        """The couplings and band storage of the grid's matrices (built once)."""
        if self._stencil is None:
            self._stencil = _Stencil(self.mesh)
        return self._stencil

    def solve(self, e_x: float, e_y: float, start: np.ndarray | None = None
              ) -> GasFilmSolution:
        """Steady film at a journal position (Newton, with continuation in Lambda).

        Raises
        ------
        ConvergenceError
            With the residual and iterations when Newton fails even with continuation.
        """
        with one_blas_thread():
            return self._solve(e_x, e_y, start)

    def _solve(self, e_x, e_y, start) -> GasFilmSolution:
        t0 = time.perf_counter()
        state = GasFilmState(self, np.array([e_x, e_y], dtype=float))
        P, its, res = state.newton(self.bearing_number, start)
        if P is None:                  # continuation in Lambda from a quarter
            P, its = np.ones(state.n), 0
            for lam in self.bearing_number * np.array([1 / 16, 1 / 4, 1 / 2, 1.0]):
                P, k, res = state.newton(lam, P)
                its += k
                if P is None:
                    raise ConvergenceError(f"gas film did not converge at Lambda = {lam:.4g}",
                                           res, its)
        state.set_solution(P)
        return state.solution(time.perf_counter() - t0, its, res)


def transient_forces(problem: GasFilmProblem, position, t_end: float, steps: int,
                     start: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Film force under a prescribed journal motion, by time integration (BDF2).

    The nonlinear film equations R(P, H(t)) = 2 Lambda V d(PH)/dtau are integrated with
    the second-order backward differentiation formula (backward Euler for the first step)
    and Newton's method at every step.

    Parameters
    ----------
    problem : GasFilmProblem
    position : callable
        t [s] -> (e_x, e_y), the journal position / c.
    t_end : float
        End time [s].
    steps : int
        Number of time steps.
    start : ndarray, optional
        Pressure field P / p_a at t = 0 (default: the steady film at position(0)).

    Returns
    -------
    times : ndarray (steps + 1,)
        [s].
    forces : ndarray (steps + 1, 2)
        Film force on the journal [N].
    """
    state = GasFilmState(problem, np.asarray(position(0.0), dtype=float))
    lam = problem.bearing_number
    P = start if start is not None else problem.solve(*position(0.0)).state.P
    times = np.linspace(0.0, t_end, steps + 1)
    dtau = problem.speed * t_end / steps
    V = state.volume
    store = [P * np.repeat(state.Hc, state.m.n_z)]
    forces = [state._force(P - 1.0)]
    for n in range(1, steps + 1):
        Hf, Hc = state.film(np.asarray(position(times[n]), dtype=float))
        Hcell = np.repeat(Hc, state.m.n_z)
        if n == 1:
            a, hist = 1.0, store[-1]
        else:
            a, hist = 1.5, 2.0 * store[-1] - 0.5 * store[-2]
        for it in range(problem.max_iterations):
            R = state.residual(P, Hf, Hc, lam) - 2 * lam * V * (a * P * Hcell - hist) / dtau
            J = state.jacobian(P, lam, Hf, Hc)
            J[state.stencil.diagonal] -= (2 * lam * V * a * Hcell / dtau)[state.stencil.order]
            dP = state.stencil.solve(J, -R)
            P = P + dP
            if np.abs(dP).max() < 1e-12:
                break
        else:
            raise ConvergenceError("gas film time step did not converge",
                                   float(np.abs(dP).max()), problem.max_iterations, P)
        store.append(P * Hcell)
        forces.append(state._force(P - 1.0))
    return times, np.array(forces)


class GasFilmState:
    """Discrete gas-film equations at one journal position."""

    def __init__(self, problem: GasFilmProblem, ecc: np.ndarray):
        self.problem = problem
        m = problem.mesh
        self.m = m
        self.ecc = ecc
        self.n = m.size
        fl, fr = m.face_left, m.face_right
        lobe_l = np.where(fl >= 0, m.lobe[np.maximum(fl, 0)], m.lobe[np.maximum(fr, 0)])
        lobe_r = np.where(fr >= 0, m.lobe[np.maximum(fr, 0)], lobe_l)
        self.lobes = (lobe_l, lobe_r)
        self.Hf, self.Hc = self.film(ecc)
        if min(self.Hf.min(), self.Hc.min()) <= 0:
            raise InputError(f"the journal at eccentricity ({ecc[0]:.4g}, {ecc[1]:.4g}) "
                             "touches the bore.")
        self.P_fixed = 1.0 + m.face_pressure / problem.ambient_pressure
        nz = m.n_z
        dist = np.empty(nz)
        dist[:-1] = 0.5 * (m.dzeta[:-1] + m.dzeta[1:])
        dist[-1] = 0.5 * m.dzeta[-1]
        self.dist_z = dist
        self.stencil = problem.stencil
        self.int_cos, self.int_sin = m.cell_trig
        self.volume = (m.dtheta[:, None] * m.dzeta[None, :]).ravel()
        scale = 2 * problem.ambient_pressure * problem.geometry.radius ** 2
        self.force_weights = -scale * np.stack([np.outer(self.int_cos, m.dzeta).ravel(),
                                                np.outer(self.int_sin, m.dzeta).ravel()])

    def film(self, ecc) -> tuple[np.ndarray, np.ndarray]:
        g, m = self.problem.geometry, self.m
        Hf = 0.5 * (g.film_thickness(m.face_theta, self.lobes[0], *ecc)
                    + g.film_thickness(m.face_theta, self.lobes[1], *ecc))
        return Hf, g.film_thickness(m.theta, m.lobe, *ecc)

    # ------------------------------------------------------------------ fluxes
    def _theta_flux(self, Pl, Pr, Hf, lam):
        m = self.m
        D = 0.5 * (Pl + Pr) * (Hf ** 3)[:, None]
        a_delta = (lam * Hf * m.face_distance)[:, None]
        g = _fitted(D, a_delta)
        return (g * (Pr - Pl) / m.face_distance[:, None] - (lam * Hf)[:, None] * Pl) \
            * m.dzeta[None, :]

    def _theta_flux_slopes(self, Pl, Pr, Hf, lam):
        """Derivatives of :meth:`_theta_flux` with respect to Pl and Pr."""
        m = self.m
        H3 = (Hf ** 3)[:, None]
        D = 0.5 * (Pl + Pr) * H3
        a_delta = (lam * Hf * m.face_distance)[:, None]
        g = _fitted(D, a_delta)
        delta = m.face_distance[:, None]
        dD = 0.5 * H3 * _fitted_slope(D, a_delta, g) * (Pr - Pl) / delta   # through D
        dz = m.dzeta[None, :]
        return (dD - g / delta - (lam * Hf)[:, None]) * dz, (dD + g / delta) * dz

    def _zeta_flux(self, Pd, Pu, Hc):
        """Axial flux D (Pu - Pd) / delta dtheta through the face between a cell (Pd) and
        the one above it or the bearing end (Pu)."""
        D = 0.5 * (Pd + Pu) * (Hc ** 3)[:, None]
        return D * (Pu - Pd) / self.dist_z[None, : Pd.shape[1]] * self.m.dtheta[:, None]

    def _zeta_flux_slopes(self, Pd, Pu, Hc):
        """Derivatives of :meth:`_zeta_flux` with respect to Pd and Pu."""
        H3 = (Hc ** 3)[:, None]
        D = 0.5 * (Pd + Pu) * H3
        dD = 0.5 * H3 * (Pu - Pd)
        scale = self.m.dtheta[:, None] / self.dist_z[None, : Pd.shape[1]]
        return (dD - D) * scale, (dD + D) * scale

    def _sides(self, P):
        Pf = P.reshape(self.m.n_theta, self.m.n_z)
        L, Rr = self.stencil.left, self.stencil.right
        Pl = np.where(L >= 0, P[np.maximum(L, 0)], self.P_fixed[:, None])
        Pr = np.where(Rr >= 0, P[np.maximum(Rr, 0)], self.P_fixed[:, None])
        return Pf, Pl, Pr

    def residual(self, P, Hf, Hc, lam):
        """Net outflow of each cell (zero at the steady solution)."""
        m = self.m
        Pf, Pl, Pr = self._sides(P)
        qt = self._theta_flux(Pl, Pr, Hf, lam)
        R = qt[m.east] - qt[m.west]           # out through the east face, in through the west
        Pu = np.concatenate([Pf[:, 1:], np.ones((m.n_theta, 1))], axis=1)
        qz = self._zeta_flux(Pf, Pu, Hc)      # through the face above each cell
        R += qz
        R[:, 1:] -= qz[:, :-1]
        return R.ravel()

    def jacobian(self, P, lam, Hf=None, Hc=None) -> np.ndarray:
        """Exact Jacobian dR/dP from the derivatives of each face flux, in the stencil's
        band storage."""
        m = self.m
        Hf = self.Hf if Hf is None else Hf
        Hc = self.Hc if Hc is None else Hc
        Pf, Pl, Pr = self._sides(P)
        dql, dqr = self._theta_flux_slopes(Pl, Pr, Hf, lam)
        Pu = np.concatenate([Pf[:, 1:], np.ones((m.n_theta, 1))], axis=1)
        dqd, dqu = self._zeta_flux_slopes(Pf, Pu, Hc)
        return self.stencil.assemble(np.concatenate(
            [d.ravel() for d in (dql, dqr, -dql, -dqr, dqd, dqu, -dqd, -dqu)]))

    def newton(self, lam: float, start: np.ndarray | None, tol: float = 1e-11):
        P = np.ones(self.n) if start is None else np.array(start, dtype=float)
        scale = None
        res = np.inf
        for it in range(1, self.problem.max_iterations + 1):
            R = self.residual(P, self.Hf, self.Hc, lam)
            if scale is None:
                scale = max(lam * self.Hf.max() * self.m.dzeta.max(), 1e-300)
            res = float(np.abs(R).max() / scale)
            if res < tol:
                return P, it - 1, res
            try:
                dP = self.stencil.solve(self.jacobian(P, lam), -R)
            except np.linalg.LinAlgError:             # singular Jacobian: give up here
                return None, it, res
            step = 1.0
            while np.any(P + step * dP <= 0):         # keep the pressure positive
                step *= 0.5
            P = P + step * dP
            if not np.all(np.isfinite(P)):
                return None, it, res
            if step == 1.0 and np.abs(dP).max() < 1e-13:     # at the round-off floor
                return P, it, res
        return None, self.problem.max_iterations, res

    # ------------------------------------------------------------------ outputs
    def set_solution(self, P: np.ndarray) -> None:
        self.P = P
        self.J = self.jacobian(P, self.problem.bearing_number)

    def _force(self, P: np.ndarray) -> np.ndarray:
        """Film force on the journal [N] for a dimensionless pressure field (gauge),
        (2,) for a field (n,) or (2, k) for k fields (n, k)."""
        return self.force_weights @ P

    def solution(self, elapsed: float, its: int, res: float) -> GasFilmSolution:
        pr, g, m = self.problem, self.problem.geometry, self.m
        P = self.P.reshape(m.n_theta, m.n_z)
        force = self._force(self.P - 1.0)
        R, c, mu = g.radius, g.clearance, pr.viscosity
        # journal shear: mu U / h + (h / 2R) dp/dtheta, the second by parts (ambient edges)
        couette = mu * pr.speed * R ** 3 / c * 2 * ((m.dtheta / self.Hc).sum() * m.dzeta.sum())
        dH = self.Hf[m.east] - self.Hf[m.west]
        edge = 0.0
        dir_faces = np.flatnonzero((m.face_left < 0) | (m.face_right < 0))
        for f in dir_faces:
            sign = 1.0 if m.face_left[f] >= 0 else -1.0
            edge += sign * self.Hf[f] * (self.P_fixed[f] - 1.0) * m.dzeta.sum()
        pressure_part = c * R * pr.ambient_pressure / 2 * 2 * (-((P - 1.0) @ m.dzeta) @ dH
                                                               + edge)
        torque = (couette + pressure_part) * R
        return GasFilmSolution(force, P * pr.ambient_pressure, m, self.ecc,
                               pr.bearing_number, float(torque), float(torque * pr.speed),
                               its, res, elapsed, self)

    def static_stiffness(self) -> np.ndarray:
        """K(0) [N/m], the derivative of the steady force (real arithmetic)."""
        with one_blas_thread():
            RH = self._dR_dH()
            P1 = self.stencil.solve(self.J, -RH)
        return -self._force(P1) / self.problem.geometry.clearance

    def _dR_dH(self) -> np.ndarray:
        """Directional derivatives of the steady residual for H1 = -cos, -sin (n, 2)."""
        m, lam = self.m, self.problem.bearing_number
        RH = np.zeros((self.n, 2))
        for k, trig in enumerate((np.cos, np.sin)):
            dHf, dHc = -trig(m.face_theta), -trig(m.theta)
            RH[:, k] = self.residual(self.P.astype(complex), self.Hf + 1j * _STEP * dHf,
                                     self.Hc + 1j * _STEP * dHc, lam).imag / _STEP
        return RH

    def impedance(self, whirl_ratios) -> np.ndarray:
        """Z(nu) = K + i nu C (2x2 complex, N/m) at whirl ratios nu / omega."""
        with one_blas_thread():
            return self._impedance(whirl_ratios)

    def _impedance(self, whirl_ratios) -> np.ndarray:
        pr, m = self.problem, self.m
        lam = pr.bearing_number
        c = pr.geometry.clearance
        gam = np.atleast_1d(np.asarray(whirl_ratios, dtype=float))
        RH = self._dR_dH()
        H1c = np.column_stack([np.repeat(-self.int_cos / m.dtheta, m.n_z),   # mean H1
                               np.repeat(-self.int_sin / m.dtheta, m.n_z)])
        H0 = np.repeat(self.Hc, m.n_z)
        # (J - i s S) P1 = steady + i s moving, s = 2 Lambda gamma and S the diagonal of the
        # squeeze term, is (I - i s J^-1 S) P1 = J^-1 steady + i s J^-1 moving: for many
        # whirl ratios one real factorisation of J and one Krylov space of J^-1 S, of at most
        # as many blocks as ratios; a ratio it does not resolve is solved directly (a
        # complex factorisation of J with the squeeze term). All in the band's order.
        st = self.stencil
        squeeze = (H0 * self.volume)[st.order]
        steady = -RH[st.order]
        moving = ((self.P * self.volume)[:, None] * H1c)[st.order]
        weights = self.force_weights[:, st.order]
        Z = np.zeros((gam.size, 2, 2), dtype=complex)
        converged = np.zeros(gam.size, dtype=bool)
        if gam.size >= _KRYLOV_RATIOS:
            factors = st.factorise(self.J)
            basis, y, converged = _shifted_solutions(
                lambda V: st.solve_factored(factors, squeeze[:, None] * V),
                st.solve_factored(factors, steady), st.solve_factored(factors, moving),
                2 * lam * gam, gam.size)
            Z = -np.matmul(weights @ basis, y) / c
        band = self.J.astype(complex)
        for n in np.flatnonzero(~converged):
            band[st.diagonal] = self.J[st.diagonal] - 2j * lam * gam[n] * squeeze
            Z[n] = -(weights @ st.solve_ordered(band, steady + 2j * lam * gam[n] * moving)) / c
        return Z
