"""Time integration of an FE rotor on oil films: Newmark-Newton from the static equilibrium.

Equations
---------
The rotor of :mod:`stabkit.fe` at a constant speed Omega,

    M q'' + (C + Omega G) q' + K q = f_s + Re(F_u e^{i Omega t}) + sum_j B_j f_j(u_j, u_j'),

with f_s the static loads (weight, a static force), F_u the unbalance phasor
(:meth:`FERotor.unbalance_force`), u_j = (x, y) of bearing node j from the bearing centre
(the bearing is fixed) and f_j the force of its film on the journal:

* **nonlinear**: the Reynolds equation solved at the instantaneous journal position *and
  velocity* (the squeeze term), with Swift-Stieber cavitation
  (:meth:`ReynoldsProblem.solve`), for every bore of :class:`BearingGeometry`;
* **linear**: f_j = f_j0 - K_j (u_j - u_j0) - C_j u_j', the eight coefficients at the static
  equilibrium u_j0 (Viana et al. eq. 10): the derivative of the same discrete film force
  (perturbation on the static cavitated set, as the paper's finite perturbations of its own
  force are), so that the nonlinear orbit tends to the linear one as the unbalance vanishes
  and the two differ by the film's nonlinearity only. (On the coarse transient grid this
  derivative differs from the grid-converged coefficients of
  :meth:`JournalBearing.coefficients`, which place the film boundary between cells, by
  1 to 10 %: an error of the grid that the nonlinear model shares);
* a :class:`FilmCoefficients` support: f_j = -K u_j - C u_j' about the bearing centre.

The supports, the static equilibrium and the linearisation are those of
:mod:`stabkit.fe_films`.

Newmark average acceleration with Newton-Raphson
------------------------------------------------
gamma = 1/2, beta = 1/4 (Newmark 1959): with a_{n+1} = 4 (q_{n+1} - q_n)/dt^2 - 4 v_n/dt
- a_n and v_{n+1} = 2 (q_{n+1} - q_n)/dt - v_n the step is

    S q_{n+1} = r_n + B f(u_{n+1}, u'_{n+1}),   S = K + 4 M/dt^2 + 2 (C + Omega G)/dt,

S factorised once. Only the bearing coordinates u = B^T q are nonlinear, so the step is
condensed on them exactly: with q_lin = S^-1 r_n and the flexibility F = B^T S^-1 B,

    R(u) = u - B^T q_lin - F f(u, u'(u)) = 0,   J = I + F (K_f + 2 C_f / dt),

solved by Newton's method with J from the film's perturbation stiffness K_f and damping C_f
(the exact derivative of the discrete film force on its current cavitated set) at the
step's first iterate and at every iterate that misses the tolerance. The predictor solves
the step with the films linearised about the previous step plus that step's remainder (its
film force less the linearisation before it: the nonlinear part, which changes little from
step to step). Newton stops when max |R| <= ``tol`` [m]; the correction that the latest
Jacobian gives is then applied with the film force linearised, without another Reynolds
solve or perturbation, which leaves an error of order |R|^2 / c (quadratic convergence;
after a missed iterate, |R| times the Jacobian's change over that iterate's correction).
The default tol = 1e-5 c takes one to 1.5 film solves per bearing and step and gives the
orbits of a tolerance of 1e-13 m to 4e-9 over short runs (the seed's rotor at 35 and
60 Hz); over a second at 35 Hz, next to the first bending mode, the orbits of a tolerance
of 1e-8 c to 2e-6 of their size. A step that does not converge is a
:class:`ConvergenceError` with the time, the residual and the iterations.

Step and error control
----------------------
The step is fixed, dt = T / N with T the period of revolution: the full spectrum needs
uniform samples over whole revolutions, and one factorisation of S serves the whole run.
For linear systems average acceleration is the trapezoidal rule on (q, q'): unconditionally
stable, without numerical damping, and conserving the energy of an undamped system exactly
(gyroscopic forces do no work). Its only error is a frequency warp: the discrete steady
response to an excitation at frequency w is the exact response at
w~ = (2/dt) tan(w dt/2), a relative error

    delta(w dt) = tan(w dt/2) / (w dt/2) - 1 ~ (w dt)^2 / 12.

This gives two a-priori controls, both exact for the linear model:

* the frequencies of interest: delta at max_harmonic x Omega (the largest order the full
  spectrum reports) must not exceed ``frequency_tolerance``; a step that breaks this is an
  :class:`InputError`;
* the orbit: the steady unbalance orbit of the linear model at Omega (1 + delta) against the
  one at Omega (:meth:`TransientModel.step_error`), which is large next to a lightly damped
  resonance (the seed's rotor at 35 Hz needs about 150 steps per revolution for 1 %, at
  15 or 60 Hz 55 suffice). By default N is the smallest that meets both.

A posteriori, each step carries the local error estimate of Zienkiewicz and Xie,
e = (beta - 1/6) dt^2 (a_{n+1} - a_n) = dt^2 (a_{n+1} - a_n)/12, over the translations
(:attr:`TransientResult.local_error`). Without numerical damping, motions far faster than
the step (the journal's mass on the film's squeeze damping, microseconds) are not damped
either: a start that is not in equilibrium makes the film force alternate from step to step
for many steps, which is why a run starts in the static equilibrium, at rest or on the
linear model's discrete steady orbit (:meth:`TransientModel.harmonic_start`), which is
consistent with the linear films and close to consistent with the nonlinear ones.

Contact
-------
After every step the minimum film thickness of each oil bearing (over its lobes, on 0.25
deg) is compared with a contact limit, :data:`~stabkit.fe_films.CONTACT_LIMIT` of the
clearance by default; below it the run stops with :class:`~stabkit.errors.JournalContact`
(time, node, film thickness). A linear film has no bore and is not checked.

Cost
----
Every Newton iteration solves the film of each bearing (an active-set solve warm-started from
the previous cavitated set), and the first and every missed one its perturbation, so the
film grid sets the cost:
:data:`~stabkit.fe_films.TRANSIENT_GRID` by default (benchmarks/bench_transient.py gives
its accuracy against finer grids and its time per simulated second).

References
----------
.. [1] N. M. Newmark, "A method of computation for structural dynamics", J. Eng. Mech. Div.
   ASCE 85 (1959) 67-94.
.. [2] C. A. A. Viana, D. S. Alves, T. H. Machado, "Linear and nonlinear performance analysis
   of hydrodynamic journal bearings with different geometries", Appl. Sci. 12 (2022) 3215,
   sections 2.3-2.4 (equation of motion, Newmark with Newton-Raphson) and 3 (seed 001).
.. [3] O. C. Zienkiewicz, Y. M. Xie, "A simple error estimator and adaptive time stepping
   procedure for dynamic analysis", Earthquake Eng. Struct. Dyn. 20 (1991) 871-887.
.. [4] T. J. R. Hughes, The Finite Element Method, Dover (2000), ch. 9: stability, energy
   conservation and period error of the Newmark family.
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.linalg as sla

from .bearing import JournalBearing
from .errors import ConvergenceError, InputError, shown
from .errors import positive as _positive
from .fe import FERotor, LinearBearing, Unbalance, node_index
from .fe_films import (TRANSIENT_GRID, RotorOnFilms, StaticEquilibrium, support_forces,
                       support_jacobians)
from .film.geometry import BearingGeometry
from .film.incompressible import ReynoldsProblem, contact_radius
from .progress import progress
from .spectrum import FullSpectrum, Orbit
from .threads import one_blas_thread

__all__ = ["NewmarkHistory", "TransientModel", "TransientResult", "frequency_error",
           "newmark"]

_STARTS = ("rest", "harmonic")


def frequency_error(omega_dt) -> np.ndarray:
    """Relative frequency error delta = tan(w dt/2)/(w dt/2) - 1 of average acceleration.

    Parameters
    ----------
    omega_dt : float or ndarray
        Frequency times step w dt [-], below pi.

    References
    ----------
    .. [1] T. J. R. Hughes, The Finite Element Method (2000), section 9.3 (the trapezoidal
       rule's frequency map).
    """
    h = 0.5 * np.asarray(omega_dt, dtype=float)
    return np.tan(h) / h - 1.0


# ----------------------------------------------------------------------------- Newmark

@dataclass(frozen=True, eq=False)
class NewmarkHistory:
    """Raw output of :func:`newmark`.

    Attributes
    ----------
    time : ndarray (n + 1,)
        t_k = k dt [s].
    q, v : ndarray (n + 1, r)
        Displacements [m, rad] and velocities [m/s, rad/s] of the recorded coordinates.
    forces : ndarray (n + 1, s, 2)
        Force of each support on the shaft [N].
    iterations : ndarray (n,) of int
        Force evaluations (film solves per support) in each step.
    residual : float
        Largest final Newton residual max |R| [m].
    local_error : ndarray (n,)
        Zienkiewicz-Xie estimate dt^2 max |a_{n+1} - a_n| / 12 over the recorded
        coordinates [m].
    elapsed : float
        Wall time [s].
    """

    time: np.ndarray
    q: np.ndarray
    v: np.ndarray
    forces: np.ndarray
    iterations: np.ndarray
    residual: float
    local_error: np.ndarray
    elapsed: float


class _Step:
    """The Newmark step condensed on the support coordinates (module docstring)."""

    def __init__(self, M, D, K, dt: float, B: np.ndarray) -> None:
        self.M, self.D, self.dt = M, D, dt
        self.lu = sla.lu_factor(K + 4.0 / dt**2 * M + 2.0 / dt * D)
        self.X = sla.lu_solve(self.lu, B)
        self.F = B.T @ self.X
        self.eye = np.eye(B.shape[1])

    def linear_part(self, f: np.ndarray, q, v, a) -> np.ndarray:
        """q_lin = S^-1 r_n for the external force f at t_{n+1}."""
        dt = self.dt
        r = f + self.M @ (4.0 / dt**2 * q + 4.0 / dt * v + a) + self.D @ (2.0 / dt * q + v)
        return sla.lu_solve(self.lu, r, check_finite=False)

    def jacobian(self, Kf: np.ndarray, Cf: np.ndarray) -> np.ndarray:
        """J = I + F (K_f + 2 C_f / dt)."""
        return self.eye + self.F @ (Kf + 2.0 / self.dt * Cf)


def _check_all(supports, u: np.ndarray, t: float) -> None:
    """Contact check of every support at stacked displacements u [m] (JournalContact)."""
    for k, s in enumerate(supports):
        s.check(u[2 * k:2 * k + 2], t)


_BACKTRACKS = 12


def _evaluate(supports, u: np.ndarray, good: np.ndarray, u_n, v_n, dt: float
              ) -> tuple[np.ndarray, np.ndarray]:
    """(u, forces) at u, or, where a film cannot be solved there (the journal touching the
    bore, an unsettled active set), at a point halved back towards ``good``."""
    for _ in range(_BACKTRACKS):
        try:
            return u, support_forces(supports, u, 2.0 / dt * (u - u_n) - v_n)
        except (InputError, ConvergenceError):
            u = good + 0.5 * (u - good)
    return u, support_forces(supports, u, 2.0 / dt * (u - u_n) - v_n)


@dataclass
class _Linearisation:
    """Support forces f at the last state, their Jacobian (K, C) there, and the remainder
    rho of the last step: its force less the linearisation about the state before it."""

    f: np.ndarray
    K: np.ndarray
    C: np.ndarray
    rho: np.ndarray


def _newton(step: _Step, supports, u_lin, u_n, v_n, lin: _Linearisation, tol: float,
            max_iterations: int, t: float) -> tuple[_Linearisation, int, float]:
    """Support forces at t_{n+1} by Newton's method on R(u) (module docstring).

    The predictor solves the step with f ~ f_n - K_n (u - u_n) - C_n (u' - u_n') + rho_n.
    The first iterate and every one that misses the tolerance get the Jacobian of their own
    state; the converged one takes its last correction with the latest Jacobian, without
    another evaluation (a converged second iterate is within a Newton correction of the
    first). Returns the linearisation at t_{n+1} (f there, that Jacobian, the step's
    remainder), the evaluations and the residual.
    """
    dt, F = step.dt, step.F
    f_n, Kn, Cn = lin.f, lin.K, lin.C
    u = u_n + np.linalg.solve(step.jacobian(Kn, Cn),
                              u_lin - u_n + F @ (f_n + 2.0 * Cn @ v_n + lin.rho))
    good, res = u_n, np.inf
    for it in range(1, max_iterations + 1):
        try:
            u, f = _evaluate(supports, u, good, u_n, v_n, dt)
        except (InputError, ConvergenceError) as exc:
            _check_all(supports, u, t)            # a journal pushed into its bore
            raise ConvergenceError(f"Newmark-Newton step at t = {t:.6g} s: no film solution "
                                   f"near the iterate ({exc})", res, it, u) from exc
        R = u - u_lin - F @ f
        res = float(np.abs(R).max())
        if it == 1 or res > tol:
            Kf, Cf = support_jacobians(supports)
            J = step.jacobian(Kf, Cf)
        du = -np.linalg.solve(J, R)
        if res <= tol:
            f = f - (Kf + 2.0 / dt * Cf) @ du
            d = u + du - u_n
            rho = f - (f_n - Kn @ d - Cn @ (2.0 / dt * d - 2.0 * v_n))
            return _Linearisation(f, Kf, Cf, rho), it, res
        good, u = u, u + du
    raise ConvergenceError(f"Newmark-Newton step at t = {t:.6g} s did not converge to "
                           f"{tol:.3g} m (try more steps per revolution)", res,
                           max_iterations, u)


def _matrix(name: str, a, n: int | None = None) -> np.ndarray:
    A = np.asarray(a, dtype=float)
    n = A.shape[0] if n is None else n
    if A.shape != (n, n) or not np.all(np.isfinite(A)):
        raise InputError(f"{name} must be a finite square matrix of size {n}, got shape "
                         f"{A.shape}.")
    return A


def _count(name: str, value, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
        raise InputError(f"{name} must be an integer >= {low}, got {shown(value)}.")
    return int(value)


def newmark(mass, damping, stiffness, load: Callable[[float], np.ndarray],
            supports: Sequence, q0, v0, dt: float, steps: int, *,
            record: Sequence[int] | None = None, tol: float = 1e-9,
            max_iterations: int = 20, description: str = "Newmark time integration",
            connectivity=None) -> NewmarkHistory:
    """Newmark average acceleration with Newton-Raphson on nonlinear supports.

    Integrates M q'' + D q' + K q = load(t) + sum_s B_s f_s(u_s, u_s') (module docstring).

    Parameters
    ----------
    mass, damping, stiffness : array_like (n, n)
        M, D (damping plus Omega times the gyroscopic matrix) and K of the structure.
    load : callable
        t [s] -> external force (n,) [N, N m].
    supports : sequence
        Objects with ``node`` (their force acts on coordinates 4 node and 4 node + 1),
        ``force(u, v)`` [N], ``jacobian()`` -> (K, C) at the last evaluated state and
        ``check(u, t)`` (raises JournalContact): :class:`FilmSupport`,
        :class:`LinearSupport`.
    q0, v0 : array_like (n,)
        Initial displacements and velocities.
    dt : float
        Time step [s].
    steps : int
        Number of steps.
    record : sequence of int, optional
        Coordinates to keep at every step; all by default.
    tol : float
        Newton tolerance on max |R| of the support displacements [m].
    max_iterations : int
        Newton iterations per step.
    description : str
        Label of the progress bar.
    connectivity : array_like (n, 2 len(supports)), optional
        B: support s sees u_s = B_s^T q and puts B_s f_s on the structure (+1 at the
        journal's x, y and -1 at those of a floating bush, e.g.); by default +1 at the
        translations of each support's node.

    Returns
    -------
    NewmarkHistory

    Raises
    ------
    ConvergenceError
        When a step's Newton iteration does not reach ``tol``.
    JournalContact
        When a support's journal comes closer to its bore than its contact limit.
    """
    M = _matrix("mass matrix", mass)
    n = M.shape[0]
    D, K = _matrix("damping matrix", damping, n), _matrix("stiffness matrix", stiffness, n)
    dt = _positive("time step", dt, "s")
    steps = _count("number of steps", steps, 1)
    tol = _positive("Newton tolerance", tol, "m")
    max_iterations = _count("Newton iterations", max_iterations, 1)
    q, v = (np.array(x, dtype=float) for x in (q0, v0))
    if q.shape != (n,) or v.shape != (n,) or not np.all(np.isfinite(q + v)):
        raise InputError(f"initial displacements and velocities must be finite vectors of "
                         f"length {n}.")
    rec = np.arange(n) if record is None else np.asarray(record, dtype=int)
    B = _connectivity(supports, n) if connectivity is None else np.asarray(connectivity,
                                                                          dtype=float)
    if B.shape != (n, 2 * len(supports)):
        raise InputError(f"connectivity must be a {n} x {2 * len(supports)} matrix (two "
                         f"columns per support), got shape {B.shape}.")
    Bt = B.T
    t0 = _time.perf_counter()
    with one_blas_thread():
        step = _Step(M, D, K, dt, B)
        _check_all(supports, Bt @ q, 0.0)
        f = support_forces(supports, Bt @ q, Bt @ v) if supports else np.zeros(0)
        lin = _Linearisation(f, *support_jacobians(supports), np.zeros_like(f))
        a = np.linalg.solve(M, load(0.0) - D @ v - K @ q + B @ f)
        out_q, out_v = np.empty((steps + 1, rec.size)), np.empty((steps + 1, rec.size))
        out_f = np.empty((steps + 1, len(supports), 2))
        its, err = np.zeros(steps, dtype=int), np.zeros(steps)
        out_q[0], out_v[0], out_f[0] = q[rec], v[rec], f.reshape(-1, 2)
        res_max = 0.0
        for k in progress(range(steps), description, total=steps):
            t = (k + 1) * dt
            q_lin = step.linear_part(load(t), q, v, a)
            if supports:
                lin, its[k], res = _newton(step, supports, Bt @ q_lin, Bt @ q, Bt @ v,
                                           lin, tol, max_iterations, t)
                f = lin.f
                res_max = max(res_max, res)
            q_new = q_lin + step.X @ f
            _check_all(supports, Bt @ q_new, t)
            a_new = 4.0 / dt**2 * (q_new - q) - 4.0 / dt * v - a
            v = 2.0 / dt * (q_new - q) - v
            err[k] = dt**2 / 12.0 * np.abs(a_new - a)[rec].max()
            q, a = q_new, a_new
            out_q[k + 1], out_v[k + 1], out_f[k + 1] = q[rec], v[rec], f.reshape(-1, 2)
    return NewmarkHistory(np.arange(steps + 1) * dt, out_q, out_v, out_f, its, res_max, err,
                          _time.perf_counter() - t0)


def _connectivity(supports, n: int) -> np.ndarray:
    """B with +1 at the translations of each support's node (distinct nodes)."""
    dofs = np.array([4 * s.node + k for s in supports for k in (0, 1)], dtype=int)
    if dofs.size and (dofs.min() < 0 or dofs.max() >= n or np.unique(dofs).size < dofs.size):
        raise InputError(f"support nodes must be distinct nodes of the structure (0 to "
                         f"{n // 4 - 1}), got {[s.node for s in supports]}.")
    B = np.zeros((n, dofs.size))
    B[dofs, np.arange(dofs.size)] = 1.0
    return B


# ----------------------------------------------------------------------------- model

@dataclass(frozen=True, eq=False)
class TransientModel:
    """An FE rotor on bearings at a constant speed, for time integration.

    Parameters
    ----------
    rotor : FERotor
        The rotor (its proportional damping C = alpha M + beta K is used).
    speed : float
        Shaft speed Omega [rad/s].
    bearings : mapping int -> JournalBearing or FilmCoefficients
        Bearing at each node: an oil film (nonlinear, or linearised with ``linear=True``
        in :meth:`simulate`), or fixed coefficients about the bearing centre.
    static_force : array_like (n_dof,), optional
        Static loads [N, N m], e.g. ``rotor.gravity_force() + rotor.point_force(...)``.
    unbalance : sequence of Unbalance
        Unbalances turning with the shaft.
    grid : (int, int) or None
        Film grid of every oil bearing (:data:`TRANSIENT_GRID`); None keeps each bearing's
        own grid.
    bush_mass : float or mapping, optional
        Mass m_b [kg] of a floating bush round each bearing (or per bearing node), which
        carries the film and sits on the support below; None for films in rigid housings.
    support_stiffness, support_damping : float, array_like (2, 2) or mapping, optional
        k_e [N/m] and c_e [N s/m] between each bush and the housing (an O-ring, a squeeze
        film as its coefficients), given with ``bush_mass``.

    Attributes
    ----------
    rotor_on_films : RotorOnFilms
        The rotor on its bearings without the unbalance: structure, films, static
        equilibrium and linearisation.

    Notes
    -----
    With bushes the structure has two more coordinates per bearing, the bush's x and y
    (after the rotor's), see :class:`~stabkit.fe_films.RotorOnFilms`.

    Examples
    --------
    >>> from stabkit.examples import viana2022
    >>> model = viana2022.model("elliptical", 0.25, speed_hz=35.0)
    >>> result = model.simulate(0.5)                                # doctest: +SKIP
    >>> result.orbit(2).plot(clearance=True)                        # doctest: +SKIP
    """

    rotor: FERotor
    speed: float
    bearings: Mapping
    static_force: np.ndarray | None = None
    unbalance: tuple[Unbalance, ...] = ()
    grid: tuple[int, int] | None = TRANSIENT_GRID
    bush_mass: float | Mapping | None = None
    support_stiffness: object = None
    support_damping: object = None
    rotor_on_films: RotorOnFilms = field(init=False, repr=False)

    def __post_init__(self) -> None:
        films = RotorOnFilms(self.rotor, self.speed, self.bearings, self.static_force,
                             self.grid, self.bush_mass, self.support_stiffness,
                             self.support_damping)
        for name in ("speed", "bearings", "static_force", "grid"):
            object.__setattr__(self, name, getattr(films, name))
        object.__setattr__(self, "rotor_on_films", films)
        unb = tuple(self.unbalance)
        for u in unb:
            if not isinstance(u, Unbalance):
                raise InputError(f"unbalance must be Unbalance objects, got "
                                 f"{type(u).__name__}.")
            node_index(u.node, self.rotor.n_nodes, "unbalance")
        object.__setattr__(self, "unbalance", unb)

    @property
    def bushes(self) -> dict[int, tuple[float, np.ndarray, np.ndarray]]:
        """Bearing node -> (m_b [kg], k_e (2, 2) [N/m], c_e (2, 2) [N s/m]) of each bush
        (:attr:`RotorOnFilms.bushes`)."""
        return self.rotor_on_films.bushes

    @property
    def n_coordinates(self) -> int:
        """Coordinates of the structure: the rotor's and two per bush."""
        return self.rotor_on_films.n_coordinates

    @property
    def connectivity(self) -> np.ndarray:
        """B (n_coordinates, 2 n_bearings) (:attr:`RotorOnFilms.connectivity`)."""
        return self.rotor_on_films.connectivity

    @property
    def bearing_nodes(self) -> tuple[int, ...]:
        """Nodes of the bearings, in increasing order."""
        return self.rotor_on_films.bearing_nodes

    @property
    def problems(self) -> dict[int, ReynoldsProblem]:
        """Reynolds problem of each oil bearing at the speed (:attr:`RotorOnFilms.problems`)."""
        return self.rotor_on_films.problems

    @property
    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(M, C + Omega G, K) of the rotor, with the bushes on their supports."""
        return self.rotor_on_films.matrices

    def equilibrium(self) -> StaticEquilibrium:
        """Static equilibrium under :attr:`static_force` (computed once)."""
        return self.rotor_on_films.equilibrium()

    def linear_bearings(self) -> list[LinearBearing]:
        """The films' eight coefficients at the static equilibrium, as LinearBearings."""
        return self.rotor_on_films.linear_bearings()

    def supports(self, linear: bool = False, contact_limit: float | None = None) -> list:
        """Fresh supports of the bearings (:meth:`RotorOnFilms.supports`)."""
        return self.rotor_on_films.supports(linear, contact_limit)

    @cached_property
    def unbalance_force(self) -> np.ndarray:
        """Phasor F_u of all unbalances (force Re(F_u e^{i Omega t})) [N]."""
        f = np.zeros(self.rotor.n_dof, dtype=complex)
        for u in self.unbalance:
            f += self.rotor.unbalance_force(u.node, u.magnitude, self.speed, u.phase)
        return f

    def load(self, t: float) -> np.ndarray:
        """External force at time t: static loads plus unbalance [N, N m] (none on the
        bushes)."""
        f = self.static_force + (self.unbalance_force * np.exp(1j * self.speed * t)).real
        return np.pad(f, (0, 2 * len(self.bushes))) if self.bushes else f

    def harmonic_response(self, frequency: float | None = None) -> np.ndarray:
        """Steady unbalance response of the linear model about the equilibrium,
        (n_nodes, 4) phasors [m, rad].

        Solves (K + B K_f B^T + i w (C + Omega G + B C_f B^T) - w^2 M) Q = F_u, the films'
        eight coefficients K_f, C_f at the equilibrium (without bushes,
        :meth:`FERotor.harmonic_response` on :meth:`linear_bearings`).

        Parameters
        ----------
        frequency : float, optional
            Excitation frequency w [rad/s]; the speed by default.
        """
        return self._response(frequency)[:self.rotor.n_dof].reshape(-1, 4)

    def _response(self, frequency: float | None = None) -> np.ndarray:
        """The unbalance response of every coordinate, bushes included (complex)."""
        w = self.speed if frequency is None else frequency
        M, D, K = self.rotor_on_films.linear_matrices
        F = np.pad(self.unbalance_force, (0, self.n_coordinates - self.rotor.n_dof))
        return np.linalg.solve(K + 1j * w * D - w**2 * M, F)

    def harmonic_start(self, steps_per_revolution: int) -> tuple[np.ndarray, np.ndarray]:
        """Displacement from the equilibrium and velocity at t = 0 on the steady unbalance
        orbit of the discrete linear model.

        Average acceleration with dt = 2 pi / (Omega N) has the periodic solution
        q_n = Re(X e^{i Omega t_n}) with v_n = Re(i w~ X), w~ = Omega (1 + delta(Omega dt))
        (module docstring), where X is the response of the linear model to the unbalance
        at the warped frequency w~ (the gyroscopic matrix at Omega). Started there, the
        linear run is periodic from its first step.

        Parameters
        ----------
        steps_per_revolution : int
            N [-].

        Returns
        -------
        (ndarray (n_coordinates,), ndarray (n_coordinates,))
            Re X [m, rad] and Re(i w~ X) [m/s, rad/s].
        """
        n = _count("steps per revolution", steps_per_revolution, 4)
        if not self.unbalance:
            return np.zeros(self.n_coordinates), np.zeros(self.n_coordinates)
        warped, X = self._warped_response(n)
        return X.real, (1j * warped * X).real

    def _warped_response(self, n: int) -> tuple[float, np.ndarray]:
        """(w~ [rad/s], the linear model's unbalance response there, every coordinate):
        the steady orbit of the discrete model with n steps per revolution."""
        warped = self.speed * (1.0 + float(frequency_error(2 * np.pi / n)))
        return warped, self._response(warped)

    def step_error(self, steps_per_revolution: int) -> float:
        """Relative error of the linear model's steady unbalance orbit due to the step.

        Average acceleration gives the exact response at the warped frequency
        Omega (1 + delta(Omega dt)) (module docstring), so the error of the discrete
        steady orbit is max |Q(Omega (1 + delta)) - Q(Omega)| / max |Q(Omega)| over the
        translations of all nodes: exact for the linear model, an estimate for the
        nonlinear one, and large near a lightly damped resonance.

        Parameters
        ----------
        steps_per_revolution : int
            N [-].

        Returns
        -------
        float
            The relative error [-]; 0 without unbalance.
        """
        n = _count("steps per revolution", steps_per_revolution, 4)
        if not self.unbalance:
            return 0.0
        Q = self.harmonic_response()[:, :2]
        Qt = self._warped_response(n)[1][:self.rotor.n_dof].reshape(-1, 4)[:, :2]
        return float(np.abs(Qt - Q).max() / np.abs(Q).max())

    def _steps(self, steps_per_revolution, harmonic: int, tol_f: float,
               tol_orbit: float) -> int:
        """N: the given one if it resolves ``harmonic`` x Omega to ``tol_f`` (InputError
        otherwise), or the smallest that also keeps :meth:`step_error` below
        ``tol_orbit``."""
        need = _steps_needed(harmonic, tol_f)
        if steps_per_revolution is not None:
            n = _count("steps per revolution", steps_per_revolution, 4)
            if n < need:
                x = 2 * np.pi * harmonic / n
                err = f"{float(frequency_error(x)):.3g}" if x < np.pi else "beyond Nyquist"
                raise InputError(
                    f"a time step of 1/{n} revolution is too large for the highest "
                    f"frequency of interest, {harmonic} x {self.speed / (2 * np.pi):.6g} Hz: "
                    f"the Newmark frequency error there would be {err} > {tol_f:g}; use at "
                    f"least {need} steps per revolution.")
            return n
        n = max(need, 16)
        for _ in range(10):
            err = self.step_error(n)
            if err <= tol_orbit:
                return n
            n = int(np.ceil(1.05 * n * np.sqrt(err / tol_orbit)))
        raise InputError(f"no step below 1/{n} revolution keeps the orbit error below "
                         f"{tol_orbit:g}; give steps_per_revolution.")

    def simulate(self, duration: float, *, linear: bool = False,
                 steps_per_revolution: int | None = None, max_harmonic: int = 3,
                 frequency_tolerance: float = 0.01, orbit_tolerance: float = 0.01,
                 tol: float | None = None, max_iterations: int = 20,
                 start: str = "rest", contact_limit: float | None = None
                 ) -> TransientResult:
        """Integrate from the static equilibrium, at rest or on the linear steady orbit.

        Parameters
        ----------
        duration : float
            Simulated time [s], rounded up to whole revolutions.
        linear : bool
            Use the eight coefficients at the static equilibrium instead of Reynolds solves.
        steps_per_revolution : int, optional
            N, the step being dt = 2 pi / (Omega N); by default the smallest N that meets
            both tolerances below.
        max_harmonic : int
            Highest order of interest: the step must resolve max_harmonic x Omega.
        frequency_tolerance : float
            Largest relative frequency error of the scheme at max_harmonic x Omega [-]
            (module docstring); a given N that exceeds it is an InputError.
        orbit_tolerance : float
            Largest :meth:`step_error` of the automatic N [-].
        tol : float, optional
            Newton tolerance on the bearing displacements [m]; by default 1e-5 of the
            smallest oil-film clearance (1e-9 m without oil films).
        max_iterations : int
            Newton iterations per step.
        start : {"rest", "harmonic"}
            Initial state: at rest in the static equilibrium, or the static equilibrium
            plus the discrete steady unbalance orbit of the linear model
            (:meth:`harmonic_start`), on which the linear run is periodic from the first
            step and from which the nonlinear one settles in a few revolutions.

        Returns
        -------
        TransientResult

        Raises
        ------
        InputError
            For a step too large for the highest frequency of interest, or an unknown
            ``start``.
        ConvergenceError
            When a Newton step does not converge (the message gives the time).
        JournalContact
            When a journal of the nonlinear model touches its bore (the time, the node
            and the minimum film thickness); the linear model has no bore and goes on.
        """
        duration = _positive("duration", duration, "s")
        h = _count("max_harmonic", max_harmonic, 1)
        tol_f = _positive("frequency tolerance", frequency_tolerance, "-")
        tol_o = _positive("orbit tolerance", orbit_tolerance, "-")
        n_rev = self._steps(steps_per_revolution, h, tol_f, tol_o)
        steps = n_rev * int(np.ceil(duration * self.speed / (2 * np.pi) - 1e-9))
        dt = 2 * np.pi / (self.speed * n_rev)
        if start not in _STARTS:
            raise InputError(f"start must be one of {', '.join(map(repr, _STARTS))}, got "
                             f"{start!r}.")
        eq = self.equilibrium()
        q0 = np.concatenate([eq.deflection.ravel()]
                            + [eq.bush_position[j] for j in self.bushes])
        v0 = np.zeros(self.n_coordinates)
        if start == "harmonic":
            dq, v0 = self.harmonic_start(n_rev)
            q0 = q0 + dq
        supports = self.supports(linear, contact_limit)
        record = np.concatenate([[4 * j + k for j in range(self.rotor.n_nodes) for k in (0, 1)],
                                 np.arange(self.rotor.n_dof, self.n_coordinates)]).astype(int)
        M, D, K = self.matrices
        kind = "linear" if linear else "nonlinear"
        if tol is None:
            clearances = [p.geometry.clearance for p in self.problems.values()]
            tol = 1e-5 * min(clearances) if clearances else 1e-9
        hist = newmark(M, D, K, self.load, supports, q0, v0, dt, steps, record=record,
                       tol=tol, max_iterations=max_iterations,
                       description=f"{kind} transient, {steps} steps",
                       connectivity=self.connectivity)
        rotor = 2 * self.rotor.n_nodes
        bush = hist.q[:, rotor:].reshape(steps + 1, -1, 2) if self.bushes else None
        return TransientResult(self, linear, n_rev, h,
                               float(frequency_error(2 * np.pi * h / n_rev)),
                               self.step_error(n_rev), hist.time,
                               hist.q[:, :rotor].reshape(steps + 1, -1, 2), hist.forces,
                               hist.iterations, hist.residual, hist.local_error,
                               sum(s.solves for s in supports), hist.elapsed, start, bush)


def _steps_needed(harmonic: int, tol: float) -> int:
    """Smallest N with frequency_error(2 pi harmonic / N) <= tol."""
    n = 2 * harmonic + 1
    while frequency_error(2 * np.pi * harmonic / n) > tol:
        n += 1
    return n


def _boundary(geometry: BearingGeometry, points: int = 360) -> np.ndarray:
    """Journal-centre positions at which the journal touches the bore (k, 2) [m]."""
    phi = np.linspace(0.0, 2 * np.pi, points, endpoint=False)
    r = np.array([contact_radius(geometry, np.array([np.cos(p), np.sin(p)]))
                  for p in phi]) * geometry.clearance
    return np.column_stack([r * np.cos(phi), r * np.sin(phi)])


# ----------------------------------------------------------------------------- result

@dataclass(frozen=True, eq=False)
class TransientResult:
    """A time integration of a :class:`TransientModel`.

    Attributes
    ----------
    model : TransientModel
        The model integrated.
    linear : bool
        True for the eight-coefficient films.
    steps_per_revolution : int
        N (dt = 2 pi / (Omega N)).
    max_harmonic : int
        Highest order of interest.
    frequency_error : float
        Newmark's relative frequency error at max_harmonic x Omega [-].
    step_error : float
        :meth:`TransientModel.step_error` of the step [-].
    time : ndarray (n + 1,)
        Sample times [s].
    displacement : ndarray (n + 1, n_nodes, 2)
        x and y of every node [m].
    bearing_force : ndarray (n + 1, n_bearings, 2)
        Force of each film on its journal [N].
    iterations : ndarray (n,) of int
        Newton evaluations (film solves per bearing) in each step.
    residual : float
        Largest final Newton residual [m].
    local_error : ndarray (n,)
        Zienkiewicz-Xie local error estimate of each step over the translations [m].
    film_solves : int
        Reynolds solves, all bearings.
    elapsed : float
        Wall time of the integration [s].
    start : str
        Initial state, "rest" or "harmonic" (:meth:`TransientModel.simulate`).
    bush_displacement : ndarray (n + 1, n_bushes, 2) or None
        x and y of each floating bush, in the order of the bearing nodes [m]; None for
        rigid housings.

    Examples
    --------
    >>> rotor = FERotor.uniform(0.7, 0.03, 6)
    >>> film = FilmCoefficients.isotropic(1e7, 0.0, 1e3)
    >>> model = TransientModel(rotor, 100.0, {0: film, 6: film}, unbalance=(Unbalance(3, 1e-4),))
    >>> result = model.simulate(0.2)
    >>> result.displacement.shape          # (time steps + 1, nodes, x and y)
    (221, 7, 2)
    """

    model: TransientModel
    linear: bool
    steps_per_revolution: int
    max_harmonic: int
    frequency_error: float
    step_error: float
    time: np.ndarray
    displacement: np.ndarray
    bearing_force: np.ndarray
    iterations: np.ndarray
    residual: float
    local_error: np.ndarray
    film_solves: int
    elapsed: float
    start: str = "rest"
    bush_displacement: np.ndarray | None = None
    _boundaries: dict = field(default_factory=dict, repr=False)

    @property
    def dt(self) -> float:
        """Time step [s]."""
        return float(self.time[1] - self.time[0])

    @property
    def revolutions(self) -> int:
        """Whole revolutions simulated."""
        return (self.time.size - 1) // self.steps_per_revolution

    @property
    def label(self) -> str:
        """"linear" or "nonlinear"."""
        return "linear" if self.linear else "nonlinear"

    def _window(self, revolutions: int | None) -> slice:
        total = self.revolutions
        r = max(1, total // 2) if revolutions is None else _count("revolutions",
                                                                  revolutions, 1)
        if r > total:
            raise InputError(f"only {total} whole revolutions were simulated, asked for "
                             f"{r}.")
        end = self.time.size - 1
        return slice(end - r * self.steps_per_revolution, end)

    def orbit(self, node: int, revolutions: int | None = None,
              relative: bool = False) -> Orbit:
        """The orbit of a node over the last ``revolutions`` whole revolutions.

        Parameters
        ----------
        node : int
            Any node of the rotor.
        revolutions : int, optional
            Number of revolutions; by default the whole revolutions of the second half of
            the record (the settled part; check :attr:`Orbit.periodicity`).
        relative : bool
            At a bearing node in a floating bush, the journal's motion in the bush (what
            its film sees) instead of its motion in space; the same without a bush.

        Returns
        -------
        Orbit
            With the bore's contact outline at an oil-bearing node (for the motion in the
            bore: not for the absolute orbit of a journal in a bush).
        """
        j = node_index(node, self.model.rotor.n_nodes, "orbit")
        s = self._window(revolutions)
        x, y = self.displacement[s, j, 0], self.displacement[s, j, 1]
        boundary = self._boundary(j)
        if j in self.model.bushes:
            if relative:
                k = list(self.model.bushes).index(j)
                x = x - self.bush_displacement[s, k, 0]
                y = y - self.bush_displacement[s, k, 1]
            else:
                boundary = None
        return Orbit(self.time[s], x, y, self.model.speed, j, boundary, self.label)

    def _boundary(self, node: int) -> np.ndarray | None:
        b = self.model.bearings.get(node)
        if not isinstance(b, JournalBearing):
            return None
        if node not in self._boundaries:
            self._boundaries[node] = _boundary(b.geometry)
        return self._boundaries[node]

    def spectrum(self, node: int, revolutions: int | None = None,
                 window: str = "rectangular") -> FullSpectrum:
        """Full spectrum of :meth:`orbit` (``node``, ``revolutions``)."""
        return self.orbit(node, revolutions).spectrum(window)

    def to_dict(self) -> dict:
        """Inputs, diagnostics and, at each bearing node, the last revolution's orbit and
        its full-spectrum peaks (SI units)."""
        its = self.iterations
        out = {"speed": self.model.speed, "linear": self.linear,
               "steps_per_revolution": self.steps_per_revolution,
               "duration": float(self.time[-1]), "steps": int(its.size),
               "max_harmonic": self.max_harmonic, "frequency_error": self.frequency_error,
               "step_error": self.step_error, "start": self.start,
               "newton_mean": float(its.mean()), "newton_max": int(its.max(initial=0)),
               "film_solves": self.film_solves, "residual": self.residual,
               "local_error_max": float(self.local_error.max()), "elapsed": self.elapsed,
               "bearings": {}}
        for j in self.model.bearing_nodes:
            o = self.orbit(j)
            last = self.orbit(j, 1)
            out["bearings"][j] = {"center": o.center.tolist(), "amplitude": o.amplitude,
                                  "x": last.x.tolist(), "y": last.y.tolist(),
                                  "peaks": {f"{k:+g}x": a
                                            for k, a in o.spectrum().peaks().items()}}
        return out

    def plot(self, ax=None, node: int | None = None):
        """x(t) and y(t) of a node (the first bearing by default) [µm].

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 3.5))
        j = self.model.bearing_nodes[0] if node is None else node_index(
            node, self.model.rotor.n_nodes, "plot")
        ax.plot(self.time, self.displacement[:, j, 0] * 1e6, "k-", lw=0.8, label="x")
        ax.plot(self.time, self.displacement[:, j, 1] * 1e6, "--", color="0.45", lw=0.8,
                label="y")
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"displacement at node {j} [µm]")
        ax.set_title(f"{self.label} model at {self.model.speed / (2 * np.pi):.4g} Hz",
                     fontsize=10)
        ax.legend(fontsize=8)
        return ax
