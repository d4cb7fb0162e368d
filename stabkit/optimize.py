"""Support design with certificates: the best bush support stiffness and damping.

For the isotropic rotor-film-bush-support model the whirl coordinate z = x + i y gives the
degree-4 characteristic polynomial with complex coefficients

    p(s) = p0(s) + k_e p1(s) + c_e p2(s),

affine in the support parameters (:class:`stabkit.models.AffineSupportModel`). The design
maximises, over a box of (k_e, c_e), either the guaranteed decay rate min(-Re s) or the
least-stable damping ratio min(-Re s / |s|), for one operating point or the worst of several.

Method
------
1. **Seed.** The exact batched iso-damping map over the box (worst case over the operating
   points) gives a global starting point, unless a start is given, and a restart point for
   a phase that ends below the map's best value.
2. **Convex steps.** For a central polynomial d (Hurwitz, same degree), the condition
   Re[q(jw) conj(d(jw))] > 0 for all real w implies that q is Hurwitz [1]_. For a decay
   rate alpha, q(s) = p(s - alpha); for a damping ratio zeta the sector
   {|Im s| < -Re s cot(gamma)}, gamma = arcsin(zeta), is the intersection of the half-planes
   Re(s e^{+i gamma}) < 0 and Re(s e^{-i gamma}) < 0, so q(s) = p(s e^{-/+ i gamma}) must be
   Hurwitz for both signs (the coefficients are complex, so each rotation is tested). The
   real polynomial Re[q(jw) conj d(jw)] of degree 8 is affine in (k_e, c_e); it is positive
   if it equals m(w)^T X m(w), m = (1, w, ..., w^4), with X positive definite, which
   matching coefficients (the Hankel sums of X) makes a small semidefinite program. Each
   subproblem maximises a margin t with X - t W positive semidefinite (W diagonal, the size
   of |d(jw)|^2), so it is always feasible; t > 0 proves the level. The central polynomial
   is the current design's roots pushed into the target region; the target level is raised
   or lowered (bisection) and a step is accepted only when numpy's eigenvalues of the state
   matrix confirm it. The decay rate is maximised first (it is convex-representable for
   unstable designs too), then the damping ratio.
3. **Polish.** Nelder-Mead on the exact least-stable value (8x8 eigenvalues).
4. **Certificate** (:class:`Certificate`). At the result minus a small back-off: the Gram
   matrices and central polynomials for every vertex of the certified scope (operating
   points, optionally a tolerance box on k_e and c_e), and for the state space the rotated
   Lyapunov matrices P = P^H > 0 with B^H P + P B < 0, B = e^{+/- i gamma} A (one per
   half-plane of the sector, whose intersection is the conic LMI region of [2]_; for a
   decay rate B = A + alpha I). All are checked with ``numpy.linalg.eigvalsh``, never with
   the solver's status.

Scope of a certificate. Sharing one central polynomial among several polynomials certifies
their convex hull. The whirl polynomial is affine in (k_e, c_e) at a fixed film, and affine
in the film coefficients (k_ii, k_ij, c_ii, c_ij) at fixed support and masses, so the
shared certificate covers the tolerance box of the support times the convex hull of the
operating points' film coefficients (in the dimensionless model: of (kappa, zeta_n), with
one physical support, see :func:`design_support`).

Anisotropic systems (no whirl polynomial) are designed on exact eigenvalues alone (seed and
polish) and certified by the rotated Lyapunov matrices at the design point only.

References
----------
.. [1] D. Henrion, M. Sebek, V. Kucera, "Positive polynomials and robust stabilization with
   fixed-order controllers", IEEE Trans. Automatic Control 48(7) (2003) 1178-1186.
.. [2] M. Chilali, P. Gahinet, "H-infinity design with pole placement constraints: an LMI
   approach", IEEE Trans. Automatic Control 41(3) (1996) 358-367 (conic-sector LMI
   regions).
.. [3] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3.1 and Fig. 4
   (seed 002): the support design problem and its dimensionless groups.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass, field, replace
from math import comb

import numpy as np

from .errors import InputError
from .maps import IsoDampingMap
from .models import AffineSupportModel, DimensionlessGroups, RotorBearingSystem
from .progress import counter
from .stability import Mode, damping_ratio, modal_analysis

__all__ = ["Certificate", "DesignStep", "SupportDesign", "design_support",
           "design_support_si"]

_OBJECTIVES = ("damping", "decay")
_SEED_POINTS = 64            # seed map points per axis
_PUSH = 0.05                 # central roots pushed to Re <= -0.05 |rho| in the region
_MARGIN_MIN = 1e-9           # smallest SDP margin t taken as a proof
_GRAM_MIN = 1e-12            # smallest relative eigenvalue of a verified Gram matrix


# --------------------------------------------------------------------------------------
# results
# --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class DesignStep:
    """One accepted iterate.

    Attributes
    ----------
    phase : str
        "decay" or "damping": the objective being raised.
    step : str
        "start" (the given start; for the damping phase, the decay optimum), "seed" (best
        point of the exact map: the default start, or a restart when the phase ended below
        it), "convex" (an SDP step confirmed by eigenvalues) or "polish" (local search on
        exact eigenvalues).
    K_e, C_e : float
        Support stiffness and damping ratios of the iterate [-].
    value : float
        Worst-case value of the phase's objective: decay rate [1/s, or 1/time unit of the
        dimensionless model] in the decay phase, damping ratio [-] in the damping phase.
    sdp : int
        Semidefinite programs solved so far.
    """

    phase: str
    step: str
    K_e: float
    C_e: float
    value: float
    sdp: int


@dataclass(frozen=True)
class Certificate:
    """Proof that every root lies in a region, for every support in a stated scope.

    Attributes
    ----------
    kind : str
        "damping" (all roots with damping ratio >= level) or "decay" (Re s <= -level).
    level : float
        Certified damping ratio [-] or decay rate [1/s, or 1/time unit of the model].
    scope : str
        What the certificate covers, in words.
    vertices : list of dict
        Operating point index and support (k_e [N/m], c_e [N s/m]) of every vertex whose
        polynomials the certificate covers, with their convex hull.
    time_scale : float
        Frequency unit omega_0 [rad/s, or omega_n for the dimensionless model] of the
        variable sigma = s / omega_0 of the polynomials and of the scaled state matrix.
    region_polynomials : ndarray, shape (n_vertices, n_halfplanes, n + 1), complex
        Ascending coefficients (in sigma) of q = p transformed to the half-plane test(s).
    central : ndarray, shape (n_halfplanes, n + 1), complex
        Ascending coefficients of the central polynomial of each half-plane (monic).
    gram : ndarray, shape (n_vertices, n_halfplanes, n + 1, n + 1)
        Gram matrices X with Re[q(jw) conj d(jw)] = m(w)^T X m(w).
    lyapunov : list of list of ndarray
        Per operating point, one Hermitian P per half-plane with B^H P + P B < 0, where
        B = e^{+/- i gamma} A_b (sector) or B = A_b + (level / omega_0) I (decay) and
        A_b = T^{-1} A T / omega_0 is the balanced, time-scaled state matrix.
    state_matrices : list of ndarray
        The real state matrices A of the python-control models at the design point.
    state_scaling : list of ndarray
        Diagonals of the balancing similarity T (powers of two, so A_b has exactly the
        eigenvalues of A / omega_0).
    min_eigenvalues : dict
        The margins (:meth:`margins`) found when the certificate was issued.
    verified : bool
        Whether :meth:`verify` passed when the certificate was issued.

    Examples
    --------
    A certificate is checked with exact linear algebra, not with the solver's status:

    >>> best = design_support(0.1, (0.5, 0.05))
    >>> cert = best.certificates[0]
    >>> cert.kind, bool(cert.verify())
    ('damping', True)
    """

    kind: str
    level: float
    scope: str
    vertices: list[dict]
    time_scale: float
    region_polynomials: np.ndarray
    central: np.ndarray
    gram: np.ndarray
    lyapunov: list[list[np.ndarray]]
    state_matrices: list[np.ndarray]
    state_scaling: list[np.ndarray]
    min_eigenvalues: dict = field(default_factory=dict)
    verified: bool = False

    def margins(self) -> dict:
        """Smallest eigenvalues of every matrix of the certificate (``numpy.linalg.eigvalsh``).

        Each Gram matrix is first made to match the coefficients of Re[q conj d] exactly
        (the solver's small residual is added back on its anti-diagonals).

        Returns
        -------
        dict
            ``gram``: smallest eigenvalue of the Gram matrices, ``lyapunov``: of P and
            of -(B^H P + P B), both relative to the largest eigenvalue modulus of their
            matrix [-]; ``central_max_real``: largest real part of the central
            polynomials' roots [in sigma].
        """
        gram = [_relative_min_eig(_match_gram(X, _omega_coefficients(q, d)))
                for qs, Xs in zip(self.region_polynomials, self.gram)
                for q, d, X in zip(qs, self.central, Xs)]
        hurwitz = [float(np.roots(d[::-1]).real.max()) for d in self.central]
        lyap = []
        for A, T, Ps in zip(self.state_matrices, self.state_scaling, self.lyapunov):
            Ab = (A * T[None, :] / T[:, None]) / self.time_scale
            lev = self.level / self.time_scale if self.kind == "decay" else self.level
            for B, P in zip(_lyapunov_matrices(Ab, self.kind, lev), Ps):
                lyap.append(min(_relative_min_eig(P), _relative_min_eig(-_lyap_form(B, P))))
        return {"gram": min(gram, default=np.inf),
                "central_max_real": max(hurwitz, default=-np.inf),
                "lyapunov": min(lyap, default=np.inf)}

    def verify(self) -> bool:
        """True when every Gram and Lyapunov matrix is positive definite (relative margin
        above 1e-12) and every central polynomial is Hurwitz (see :meth:`margins`).

        A certificate with neither Gram matrices (and their central polynomials) nor
        Lyapunov matrices proves nothing, and a damping ratio above 1 is reached by no
        root: both are False."""
        polynomial = np.size(self.gram) > 0 and np.size(self.central) > 0
        if not polynomial and not any(len(Ps) for Ps in self.lyapunov):
            return False
        if self.kind == "damping" and not -1.0 <= self.level <= 1.0:
            return False
        m = self.margins()
        return bool(m["gram"] > _GRAM_MIN and m["central_max_real"] < 0
                    and m["lyapunov"] > _GRAM_MIN)

    def to_dict(self) -> dict:
        """Summary for JSON (the matrices are left out); in ``min_eigenvalues`` an
        infinite margin (null in strict JSON) means the certificate has no matrix of that
        kind."""
        return {"kind": self.kind, "level": self.level, "scope": self.scope,
                "vertices": self.vertices, "verified": self.verified,
                "min_eigenvalues": dict(self.min_eigenvalues)}


@dataclass(frozen=True)
class SupportDesign:
    """Result of :func:`design_support` or :func:`design_support_si`.

    Attributes
    ----------
    objective : str
        "damping" (least-stable damping ratio) or "decay" (decay rate min(-Re s)).
    status : str
        "ok"; "not stabilisable within the bounds" (no stable support found: the design
        is the best reachable decay rate, negative); or "stalled" (iteration limit, or no
        certificate could be verified).
    K_e, C_e : float
        Designed support ratios k_e / k_ii and c_e / c_ii of the first operating point [-].
    k_e, c_e : float
        Designed support stiffness [N/m] and damping [N s/m] (the dimensionless model has
        m = 1, k_ii = 1).
    value : float
        Worst case over the operating points of the objective at the design (of the decay
        rate when not stabilisable).
    damping : ndarray
        Least-stable damping ratio at each operating point [-].
    decay_rate : ndarray
        Decay rate min(-Re s) at each operating point [1/s, or 1/time unit].
    certified : ndarray
        Certified value (same kind as ``value``) at each operating point: the best of its
        own certificate and the shared one (nan where none verified).
    certificates : list of Certificate
        One per operating point, then (for several) one shared by all: the hull.
    critical_modes : list of Mode
        Least-stable mode at each operating point (python-control model at the design).
    decay_optimum : tuple
        (K_e, C_e, decay rate) at the end of the decay phase.
    operating_points : list of dict
        The operating points (groups, or film coefficients) in order.
    bounds : tuple
        ((K_e lo, hi), (C_e lo, hi)) of the search [-].
    k_direct, c_direct : float
        Reference film k_ii [N/m] and c_ii [N s/m] of the ratios.
    dimensional : bool
        Whether the design was asked for in physical (k_e, c_e).
    iterations : int
        Accepted convex steps.
    n_sdp : int
        Semidefinite programs solved (design and certificates).
    elapsed : float
        Wall time [s].
    history : list of DesignStep
        Accepted iterates in order; within a phase the value never decreases.
    message : str
        What happened, in one or two sentences.

    Examples
    --------
    >>> res = design_support(0.1, (0.5, 0.05))
    >>> res.to_dict()["status"], len(res.certificates)
    ('ok', 1)
    """

    objective: str
    status: str
    K_e: float
    C_e: float
    k_e: float
    c_e: float
    value: float
    damping: np.ndarray
    decay_rate: np.ndarray
    certified: np.ndarray
    certificates: list[Certificate]
    critical_modes: list[Mode]
    decay_optimum: tuple[float, float, float]
    operating_points: list[dict]
    bounds: tuple[tuple[float, float], tuple[float, float]]
    k_direct: float
    c_direct: float
    dimensional: bool
    iterations: int
    n_sdp: int
    elapsed: float
    history: list[DesignStep]
    message: str
    seed_map: IsoDampingMap = field(repr=False, default=None)

    def to_dict(self) -> dict:
        """Summary for JSON; ``certified`` is NaN (null in strict JSON) at an operating
        point without a verified certificate, and then ``status`` ("stalled" or "not
        stabilisable within the bounds") and ``message`` say why."""
        return {"objective": self.objective, "status": self.status, "K_e": self.K_e,
                "C_e": self.C_e, "k_e": self.k_e, "c_e": self.c_e, "value": self.value,
                "damping": self.damping.tolist(), "decay_rate": self.decay_rate.tolist(),
                "certified": self.certified.tolist(),
                "certificates": [c.to_dict() for c in self.certificates],
                "decay_optimum": list(self.decay_optimum),
                "operating_points": self.operating_points, "iterations": self.iterations,
                "n_sdp": self.n_sdp, "elapsed": self.elapsed, "message": self.message,
                "history": [vars(h) for h in self.history]}

    def plot(self, ax=None):
        """The design path over the (worst-case) iso-damping map of the search box.

        The map (:meth:`stabkit.maps.IsoDampingMap.plot`) marks the design (star) and the
        path joins the accepted iterates from the start.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional

        Returns
        -------
        matplotlib.axes.Axes
        """
        ax = self.seed_map.plot(ax=ax, rules=False)
        sx, sy = ((self.k_direct * 1e-6, self.c_direct) if self.dimensional else (1.0, 1.0))
        K = np.array([h.K_e for h in self.history]) * sx
        C = np.array([h.C_e for h in self.history]) * sy
        ax.plot(K, C, "-", color="0.3", lw=0.9)
        for phase, marker in (("decay", "s"), ("damping", "^")):
            pick = [h.phase == phase for h in self.history]
            if any(pick):
                ax.plot(K[pick], C[pick], marker, color="k", mfc="w", ms=4, ls="none",
                        label=f"{phase} phase")
        ax.plot(K[:1], C[:1], "o", color="k", mfc="w", ms=6, label="start")
        ax.legend(fontsize=7, loc="lower right", framealpha=0.9)
        if len(self.operating_points) > 1:
            ax.set_title(f"worst case over {len(self.operating_points)} operating points "
                         "(ratios of the first)", fontsize=10)
        return ax


# --------------------------------------------------------------------------------------
# polynomial algebra
# --------------------------------------------------------------------------------------

def _shift_matrix(n: int, a: float) -> np.ndarray:
    """S with (S p)(sigma) = p(sigma - a) for ascending coefficients p of degree n."""
    S = np.zeros((n + 1, n + 1))
    for k in range(n + 1):
        for j in range(k + 1):
            S[j, k] = comb(k, j) * (-a) ** (k - j)
    return S


def _region_rows(P: np.ndarray, kind: str, level: float) -> list[np.ndarray]:
    """Affine rows of q for each half-plane test of the region of ``level``.

    Parameters
    ----------
    P : ndarray, shape (3, n + 1)
        Ascending coefficients of p0, p1, p2 in sigma (p0 monic).
    kind : str
        "decay" (q(sigma) = p(sigma - level)) or "damping" (q(sigma) = e^{+/- i n gamma}
        p(sigma e^{-/+ i gamma}), gamma = arcsin(level), roots rotated by e^{+/- i gamma}).
    level : float
        Decay rate [1/time unit of sigma] or damping ratio [-].
    """
    n = P.shape[1] - 1
    if kind == "decay":
        return [P @ _shift_matrix(n, level).T]
    k = np.arange(n + 1)
    return [P * r ** (n - k)[None, :] for r in _rotations(level)]


def _rotations(level: float) -> list[complex]:
    g = np.arcsin(level)
    return [np.exp(1j * g), np.exp(-1j * g)]


def _region_roots(roots: np.ndarray, kind: str, level: float) -> list[np.ndarray]:
    """The roots of each half-plane polynomial q, given the roots of p."""
    if kind == "decay":
        return [roots + level]
    return [roots * r for r in _rotations(level)]


def _central_polynomial(rho: np.ndarray, push: float) -> np.ndarray:
    """Monic ascending polynomial with roots rho pushed to Re <= -push |rho|."""
    mag = np.maximum(np.abs(rho), 1e-12)
    moved = np.minimum(rho.real, -push * mag) + 1j * rho.imag
    return np.poly(moved)[::-1]


def _frequency_scale(d: np.ndarray) -> float:
    """Geometric mean of the root moduli of d: the frequency unit of its Gram matrix."""
    return float(np.exp(np.mean(np.log(np.maximum(np.abs(np.roots(d[::-1])), 1e-300)))))


def _rescaled(c: np.ndarray, w: float) -> np.ndarray:
    """Ascending coefficients of c(w sigma) / w^n (c of degree n; roots divided by w)."""
    n = c.shape[-1] - 1
    return c * w ** (np.arange(n + 1) - n)


def _omega_coefficients(q: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Ascending real coefficients in w of Re[q(jw) conj(d(jw))] (q, d ascending)."""
    jq = q * 1j ** np.arange(q.size)
    jd = d * 1j ** np.arange(d.size)
    return np.convolve(jq, jd.conj()).real


def _hankel_operator(n: int) -> np.ndarray:
    """H with (H vec_F(X))_m = sum_{i+j=m} X_ij for (n + 1) x (n + 1) matrices X."""
    H = np.zeros((2 * n + 1, (n + 1) ** 2))
    for i in range(n + 1):
        for j in range(n + 1):
            H[i + j, i + j * (n + 1)] = 1.0
    return H


def _match_gram(X: np.ndarray, c: np.ndarray) -> np.ndarray:
    """X corrected (on its anti-diagonal centres) so that its Hankel sums equal c exactly."""
    X = np.array(X, dtype=float)
    n = X.shape[0] - 1
    H = _hankel_operator(n)
    r = c - H @ X.ravel(order="F")
    for m in range(2 * n + 1):
        i, j = m // 2, m - m // 2
        if i == j:
            X[i, i] += r[m]
        else:
            X[i, j] += r[m] / 2
            X[j, i] += r[m] / 2
    return X


def _relative_min_eig(X: np.ndarray) -> float:
    """Smallest eigenvalue of a Hermitian matrix relative to its largest modulus."""
    w = np.linalg.eigvalsh(0.5 * (X + X.conj().T))
    return float(w[0] / max(np.abs(w).max(), 1e-300))


def _lyap_form(B: np.ndarray, P: np.ndarray) -> np.ndarray:
    return B.conj().T @ P + P @ B


# --------------------------------------------------------------------------------------
# the semidefinite program
# --------------------------------------------------------------------------------------

class _GramSDP:
    """max t s.t. Hankel(X_b) = c0_b + u0 c1_b + u1 c2_b, X_b - t W_b PSD, lo <= u <= hi.

    Built once per shape with cvxpy parameters (DPP) and solved with Clarabel. With
    ``free=False`` there is no support variable (rows c0 only): a certificate for fixed
    polynomials.
    """

    def __init__(self, degrees: tuple[int, ...], free: bool) -> None:
        import cvxpy as cp

        self.cp = cp
        H = {n: _hankel_operator(n) for n in set(degrees)}
        self.c = [[cp.Parameter(2 * n + 1) for _ in range(3 if free else 1)] for n in degrees]
        self.w = [cp.Parameter(n + 1, nonneg=True) for n in degrees]
        self.X = [cp.Variable((n + 1, n + 1), symmetric=True) for n in degrees]
        self.t = cp.Variable()
        cons = [self.t <= 1.0]
        if free:
            self.lo, self.hi = cp.Parameter(2), cp.Parameter(2)
            self.u = cp.Variable(2)
            cons += [self.u >= self.lo, self.u <= self.hi]
        for n, c, w, X in zip(degrees, self.c, self.w, self.X, strict=True):
            rhs = c[0] + self.u[0] * c[1] + self.u[1] * c[2] if free else c[0]
            cons += [H[n] @ cp.vec(X, order="F") == rhs, X - self.t * cp.diag(w) >> 0]
        self.free = free
        self.problem = cp.Problem(cp.Maximize(self.t), cons)

    def solve(self, rows: list[np.ndarray], weights: list[np.ndarray],
              box: tuple[np.ndarray, np.ndarray] | None = None):
        """Margin t, support u and Gram matrices, or None if the solver did not succeed."""
        for c, w, r, wv in zip(self.c, self.w, rows, weights):
            for p, v in zip(c, r):
                p.value = v
            w.value = wv
        if self.free:
            self.lo.value, self.hi.value = box
        try:
            with warnings.catch_warnings():      # "inaccurate" is a failure, said below
                warnings.simplefilter("ignore", UserWarning)
                self.problem.solve(solver="CLARABEL")
        except self.cp.error.SolverError:
            return None
        if self.problem.status != self.cp.OPTIMAL or self.t.value is None:
            return None
        u = np.asarray(self.u.value, float) if self.free else None
        return float(self.t.value), u, [np.asarray(X.value, float) for X in self.X]


_SDP_CACHE: dict[tuple[tuple[int, ...], bool], _GramSDP] = {}


def _gram_weights(d: np.ndarray) -> np.ndarray:
    """Diagonal W_k = |d_k|^2: m(w)^T W m(w) is the size of |d(jw)|^2."""
    w = np.abs(d) ** 2
    return np.maximum(w, 1e-12 * w.max())


# --------------------------------------------------------------------------------------
# the design problem
# --------------------------------------------------------------------------------------

@dataclass
class _Plant:
    """One operating point: exact state matrices and the whirl polynomial in (u0, u1)."""

    system: RotorBearingSystem
    A: tuple[np.ndarray, np.ndarray, np.ndarray]     # A = A0 + u0 A1 + u1 A2
    poly: np.ndarray | None                          # (3, n+1) ascending in sigma
    model: AffineSupportModel

    def state_matrix(self, u: np.ndarray) -> np.ndarray:
        return self.A[0] + u[0] * self.A[1] + u[1] * self.A[2]

    def whirl(self, u: np.ndarray) -> np.ndarray:
        return self.poly[0] + u[0] * self.poly[1] + u[1] * self.poly[2]


class _Problem:
    """Operating points, scales and bounds; exact values and the SDP steps."""

    def __init__(self, systems: list[RotorBearingSystem], bounds, time_unit: str) -> None:
        ref = systems[0]
        self.k_ref, self.c_ref = ref.film.k_direct, ref.film.c_direct
        self.omega0 = ref.omega_n
        self.time_unit = time_unit
        self.systems = systems
        self.plants = [self._plant(s) for s in systems]
        self.isotropic = all(p.poly is not None for p in self.plants)
        self.lo = np.array([bounds[0][0], bounds[1][0]], float)
        self.hi = np.array([bounds[0][1], bounds[1][1]], float)
        self.scale = np.sqrt(self.lo * self.hi)      # u = x / scale in the SDP
        self.rate_unit = "1/s" if time_unit == "rad/s" else "omega_n"
        self.n_sdp = 0
        self.seed = self.seed_map()

    def _plant(self, system: RotorBearingSystem) -> _Plant:
        model = AffineSupportModel.from_system(system)
        A = (model.A0, model.A1 * self.k_ref, model.A2 * self.c_ref)
        poly = None
        if model.whirl_poly is not None:
            P = model.whirl_poly[:, ::-1] * np.array([1.0, self.k_ref, self.c_ref])[:, None]
            n = P.shape[1] - 1
            P = P * self.omega0 ** (np.arange(n + 1) - n)[None, :] / P[0, n]
            P[1:, n] = 0.0                       # the support leaves the leading term alone
            poly = P
        return _Plant(system, A, poly, model)

    # exact values -------------------------------------------------------------------
    def eigenvalues(self, x: np.ndarray) -> list[np.ndarray]:
        return [np.linalg.eigvals(p.state_matrix(x)) for p in self.plants]

    def values(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Decay rate [1/time unit] and damping ratio [-] at each operating point."""
        eig = self.eigenvalues(x)
        return (np.array([-e.real.max() for e in eig]),
                np.array([damping_ratio(e).min() for e in eig]))

    def worst(self, x: np.ndarray, kind: str) -> float:
        decay, zeta = self.values(x)
        return float((decay if kind == "decay" else zeta).min())

    def clip(self, x) -> np.ndarray:
        return np.clip(np.asarray(x, float), self.lo, self.hi)

    # seed ---------------------------------------------------------------------------
    def seed_map(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Worst-case decay rate and damping over a log grid of the box (batched)."""
        K = np.logspace(np.log10(self.lo[0]), np.log10(self.hi[0]), _SEED_POINTS)
        C = np.logspace(np.log10(self.lo[1]), np.log10(self.hi[1]), _SEED_POINTS)
        decay = np.full((C.size, K.size), np.inf)
        zeta = np.full((C.size, K.size), np.inf)
        for p in self.plants:
            e = p.model.eigenvalues(K[None, :] * self.k_ref, C[:, None] * self.c_ref)
            decay = np.minimum(decay, -e.real.max(axis=-1))
            zeta = np.minimum(zeta, damping_ratio(e).min(axis=-1))
        return K, C, decay, zeta

    # convex step --------------------------------------------------------------------
    @staticmethod
    def sdp(rows: list, free: bool) -> _GramSDP:
        """The cached program for blocks of these rows' degrees (compiled once per process;
        the operating points may differ in degree, e.g. frequency-dependent films fitted
        with different numbers of elements)."""
        key = (tuple((len(r[0]) - 1) // 2 for r in rows), free)
        if key not in _SDP_CACHE:
            _SDP_CACHE[key] = _GramSDP(*key)
        return _SDP_CACHE[key]

    def level_sigma(self, kind: str, level: float) -> float:
        """A level in the units of sigma = s / omega0."""
        return level / self.omega0 if kind == "decay" else level

    def convex_step(self, x: np.ndarray, kind: str, level: float, push: float
                    ) -> np.ndarray | None:
        """A support whose polynomials all lie in the region of ``level``, or None.

        One central polynomial per operating point and half-plane: the roots at ``x``
        pushed into the region.
        """
        lev = self.level_sigma(kind, level)
        rows, weights = [], []
        for p in self.plants:
            roots = np.roots(p.whirl(x)[::-1])
            for q, rho in zip(_region_rows(p.poly, kind, lev), _region_roots(roots, kind, lev)):
                d = _central_polynomial(rho, push)
                w = _frequency_scale(d)              # each block in its own frequency unit
                d, q = _rescaled(d, w), _rescaled(q, w)
                rows.append([_omega_coefficients(q[0], d),
                             _omega_coefficients(q[1], d) * self.scale[0],
                             _omega_coefficients(q[2], d) * self.scale[1]])
                weights.append(_gram_weights(d))
        sol = self.sdp(rows, True).solve(rows, weights,
                                              (self.lo / self.scale, self.hi / self.scale))
        self.n_sdp += 1
        if sol is None or sol[0] <= _MARGIN_MIN:
            return None
        return self.clip(sol[1] * self.scale)


# --------------------------------------------------------------------------------------
# phases
# --------------------------------------------------------------------------------------

def _ascend(problem: _Problem, x: np.ndarray, kind: str, history: list[DesignStep],
            max_iter: int, rtol: float) -> tuple[np.ndarray, int, bool]:
    """Raise the worst-case level by certified convex steps confirmed by eigenvalues.

    The step in the target level doubles after a success and halves after a failure
    (a bisection on the level); it stops when the step is below ``rtol`` (relative).

    Returns
    -------
    x, accepted steps, converged
    """
    value = problem.worst(x, kind)
    unit = problem.omega0 if kind == "decay" else 1.0
    step = 0.1 * max(abs(value), 0.1 * unit) if kind == "decay" else 0.05
    accepted = 0
    with counter(f"support design ({'decay rate' if kind == 'decay' else 'damping'})",
                 unit="SDP") as bar:
        for _ in range(max_iter):
            floor = rtol * max(abs(value), 1e-3 * unit)
            if step < floor:
                return x, accepted, True
            target = value + step
            if kind == "damping" and target >= 1.0:
                step = 0.5 * (1.0 - value)
                continue
            x_new = problem.convex_step(x, kind, target, push=_PUSH)
            bar.update()
            v_new = problem.worst(x_new, kind) if x_new is not None else -np.inf
            if v_new > value:
                x, value = x_new, v_new
                accepted += 1
                history.append(_step(problem, kind, "convex", x))
                bar.set_postfix_str(f"{value:.4g}")
                step *= 2.0
            else:
                step *= 0.5
    return x, accepted, False


def _polish(problem: _Problem, x: np.ndarray, kind: str) -> tuple[np.ndarray, float]:
    """Nelder-Mead on the exact worst-case value in log coordinates within the box."""
    from scipy.optimize import minimize

    lo, hi = np.log10(problem.lo), np.log10(problem.hi)

    def f(v: np.ndarray) -> float:
        return -problem.worst(10.0 ** np.clip(v, lo, hi), kind)

    v0 = np.log10(x)
    simplex = np.array([v0, v0 + [0.02, 0.0], v0 + [0.0, 0.02]])
    res = minimize(f, v0, method="Nelder-Mead",
                   options={"xatol": 1e-8, "fatol": 1e-12, "maxiter": 600,
                            "initial_simplex": simplex})
    x_new = 10.0 ** np.clip(res.x, lo, hi)
    return x_new, problem.worst(x_new, kind)


# --------------------------------------------------------------------------------------
# certificates
# --------------------------------------------------------------------------------------

def _vertices(x: np.ndarray, tolerance: float) -> list[np.ndarray]:
    """Support corners of the tolerance box (or the design point alone)."""
    if tolerance == 0:
        return [x]
    f = np.array([1.0 - tolerance, 1.0 + tolerance])
    return [x * np.array([a, b]) for a in f for b in f]


def _lyapunov_matrices(Ab: np.ndarray, kind: str, level: float) -> list[np.ndarray]:
    """B for each half-plane: A_b + level I (decay) or e^{+/- i gamma} A_b (sector)."""
    if kind == "decay":
        return [Ab + level * np.eye(Ab.shape[0])]
    return [r * Ab for r in _rotations(level)]


def _lyapunov(A: np.ndarray, kind: str, level: float, omega0: float
              ) -> tuple[np.ndarray, list[np.ndarray]]:
    """Balancing T and the Lyapunov matrices with B^H P + P B = -I for each half-plane.

    Parameters
    ----------
    A : ndarray
        Real state matrix [1/s].
    kind, level
        Region: decay rate [1/s] or damping ratio [-].
    omega0 : float
        Time scale [rad/s]; the certificate is built for A_b = T^{-1} A T / omega0.
    """
    from scipy.linalg import matrix_balance, solve_continuous_lyapunov

    _, T = matrix_balance(A, permute=False, separate=True)
    t = T[0]
    Ab = (A * t[None, :] / t[:, None]) / omega0
    lev = level / omega0 if kind == "decay" else level
    n = A.shape[0]
    return t, [solve_continuous_lyapunov(B.conj().T, -np.eye(n))
               for B in _lyapunov_matrices(Ab, kind, lev)]


def _try_certificate(problem: _Problem, plants: list[int], x: np.ndarray, kind: str,
                     level: float, tolerance: float, scope: str) -> Certificate | None:
    """One certificate with a shared central polynomial per half-plane, or None."""
    lev = problem.level_sigma(kind, level)
    corners = _vertices(x, tolerance)
    qs = np.array([[q[0] + u[0] * q[1] + u[1] * q[2]
                    for q in _region_rows(problem.plants[i].poly, kind, lev)]
                   for i in plants for u in corners])
    centre = qs.mean(axis=0)
    central = np.array([_central_polynomial(np.roots(c[::-1]), 0.0) for c in centre])
    if np.any([np.roots(d[::-1]).real.max() >= 0 for d in central]):
        return None
    w = float(np.exp(np.mean([np.log(_frequency_scale(d)) for d in central])))
    qs, central = _rescaled(qs, w), _rescaled(central, w)
    rows = [[_omega_coefficients(q, d)] for qv in qs for q, d in zip(qv, central)]
    weights = [_gram_weights(d) for _ in qs for d in central]
    sol = problem.sdp(rows, False).solve(rows, weights)
    problem.n_sdp += 1
    if sol is None or sol[0] <= _MARGIN_MIN:
        return None
    gram = np.array([_match_gram(X, r[0]) for X, r in zip(sol[2], rows)])
    A = [problem.plants[i].state_matrix(x) for i in plants]
    lyap = [_lyapunov(a, kind, level, problem.omega0 * w) for a in A]
    cert = Certificate(
        kind=kind, level=float(level), scope=scope,
        vertices=[{"operating_point": i, "k_e": float(u[0] * problem.k_ref),
                   "c_e": float(u[1] * problem.c_ref)} for i in plants for u in corners],
        time_scale=problem.omega0 * w, region_polynomials=qs, central=central,
        gram=gram.reshape(len(qs), len(central), *gram.shape[1:]),
        lyapunov=[P for _, P in lyap], state_matrices=A, state_scaling=[t for t, _ in lyap])
    return _issued(cert)


def _issued(cert: Certificate) -> Certificate | None:
    """The certificate with its margins, if it verifies."""
    cert = replace(cert, min_eigenvalues=cert.margins())
    return replace(cert, verified=True) if cert.verify() else None


def _certify(problem: _Problem, plants: list[int], x: np.ndarray, kind: str,
             tolerance: float, backoff: float, scope: str) -> Certificate | None:
    """Certificate at the exact worst value over the scope's vertices minus a back-off.

    The back-off grows four-fold (up to 256 times) until a certificate verifies; the
    level is then raised again by three bisection steps towards the last failure.
    """
    worst = min(_single(problem, i, u, kind)
                for u in _vertices(x, tolerance) for i in plants)
    size = max(abs(worst), 1e-3 * (problem.omega0 if kind == "decay" else 1.0))
    failed, cert = worst, None
    for k in range(5):
        level = worst - backoff * 4.0 ** k * size
        if kind == "damping" and level <= 0:
            break
        cert = _try_certificate(problem, plants, x, kind, level, tolerance, scope)
        if cert is not None:
            break
        failed = level
    if cert is None or k == 0:
        return cert
    for _ in range(3):
        level = 0.5 * (cert.level + failed)
        trial = _try_certificate(problem, plants, x, kind, level, tolerance, scope)
        if trial is None:
            failed = level
        else:
            cert = trial
    return cert


def _single(problem: _Problem, i: int, x: np.ndarray, kind: str) -> float:
    e = np.linalg.eigvals(problem.plants[i].state_matrix(x))
    return float(-e.real.max() if kind == "decay" else damping_ratio(e).min())


def _lyapunov_only(problem: _Problem, i: int, x: np.ndarray, kind: str,
                   backoff: float, scope: str) -> Certificate | None:
    """State-space certificate alone (anisotropic systems): the design point only."""
    value = _single(problem, i, x, kind)
    unit = problem.omega0 if kind == "decay" else 1.0
    level = value - backoff * max(abs(value), 1e-3 * unit)
    if kind == "damping" and level <= 0:
        return None
    A = problem.plants[i].state_matrix(x)
    t, Ps = _lyapunov(A, kind, level, problem.omega0)
    return _issued(Certificate(
        kind, float(level), scope,
        [{"operating_point": i, "k_e": float(x[0] * problem.k_ref),
          "c_e": float(x[1] * problem.c_ref)}],
        problem.omega0, np.zeros((0, 0, 0), complex), np.zeros((0, 0), complex),
        np.zeros((0, 0, 0, 0)), [Ps], [A], [t]))


# --------------------------------------------------------------------------------------
# driver
# --------------------------------------------------------------------------------------

def _check_bounds(name: str, rng) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in rng)
    except (TypeError, ValueError):
        raise InputError(f"{name} bounds must be two numbers (lo, hi), got {rng!r}.") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and lo > 0 and hi > 0):
        raise InputError(f"{name} bounds must be finite positive numbers, got {rng!r}.")
    if lo >= hi:
        raise InputError(f"{name} bounds must satisfy lo < hi, got {rng!r}.")
    return lo, hi


def _check_options(objective: str, tolerance: float, backoff: float) -> None:
    if objective not in _OBJECTIVES:
        raise InputError(f"objective must be one of {_OBJECTIVES}, got {objective!r}.")
    if not (0.0 <= tolerance < 1.0):
        raise InputError(f"tolerance must be a fraction 0 <= tolerance < 1, got {tolerance}.")
    if not (0.0 < backoff < 0.5):
        raise InputError(f"backoff must be a fraction 0 < backoff < 0.5, got {backoff}.")


def _start_point(problem: _Problem, start, history: list[DesignStep]) -> np.ndarray:
    """The given start (checked) or the best point of the seed map for the decay rate."""
    if start is None:
        x, step = _seed_point(problem, "decay"), "seed"
    else:
        x, step = np.array([float(v) for v in start]), "start"
        if x.shape != (2,) or not np.all(np.isfinite(x)) or np.any(x <= 0):
            raise InputError(f"start must be two finite positive numbers, got {start!r}.")
        if np.any(x < problem.lo) or np.any(x > problem.hi):
            raise InputError(f"start {start!r} lies outside the bounds.")
    history.append(_step(problem, "decay", step, x))
    return x


def _step(problem: _Problem, phase: str, step: str, x: np.ndarray) -> DesignStep:
    return DesignStep(phase, step, float(x[0]), float(x[1]), problem.worst(x, phase),
                      problem.n_sdp)


def _seed_point(problem: _Problem, kind: str) -> np.ndarray:
    """Best grid point of the seed map for ``kind``."""
    K, C, decay, zeta = problem.seed
    grid = decay if kind == "decay" else zeta
    i, j = np.unravel_index(np.argmax(grid), grid.shape)
    return np.array([K[j], C[i]])


def _phase(problem: _Problem, x: np.ndarray, kind: str, history: list[DesignStep],
           max_iter: int, rtol: float) -> tuple[np.ndarray, bool, int]:
    """Convex steps (isotropic systems), then a polish on exact eigenvalues."""
    converged, iterations = True, 0
    if problem.isotropic:
        x, iterations, converged = _ascend(problem, x, kind, history, max_iter, rtol)
    x_p, v_p = _polish(problem, x, kind)
    if v_p > problem.worst(x, kind):
        x = x_p
        history.append(_step(problem, kind, "polish", x))
    return x, converged, iterations


def _run(problem: _Problem, objective: str, start, tolerance: float, backoff: float,
         max_iter: int, rtol: float, hull_words: str, op_info: list[dict],
         dimensional: bool) -> SupportDesign:
    """Seed, decay phase, damping phase, certificates."""
    t0 = time.perf_counter()
    history: list[DesignStep] = []
    x = _start_point(problem, start, history)
    x, converged, iterations = _phase(problem, x, "decay", history, max_iter, rtol)
    seed = _seed_point(problem, "decay")
    if problem.worst(seed, "decay") > problem.worst(x, "decay"):
        # the start led to a lower local optimum: go on from the global seed (likewise in
        # the damping phase, which starts at the decay optimum)
        history.append(_step(problem, "decay", "seed", seed))
        x, converged, more = _phase(problem, seed, "decay", history, max_iter, rtol)
        iterations += more
    decay_opt = (float(x[0]), float(x[1]), problem.worst(x, "decay"))
    stable = decay_opt[2] > 0
    kind = objective if stable else "decay"
    if kind == "damping":
        history.append(_step(problem, "damping", "start", x))
        x, conv, more = _phase(problem, x, "damping", history, max_iter, rtol)
        converged, iterations = converged and conv, iterations + more
        seed = _seed_point(problem, "damping")
        if problem.worst(seed, "damping") > problem.worst(x, "damping"):
            history.append(_step(problem, "damping", "seed", seed))
            x, converged, more = _phase(problem, seed, "damping", history, max_iter, rtol)
            iterations += more
    certificates = _certificates(problem, x, kind, tolerance, backoff, hull_words)
    return _result(problem, x, objective, kind, stable, converged, certificates,
                   decay_opt, iterations, history, op_info, dimensional, t0)


def _certificates(problem: _Problem, x: np.ndarray, kind: str, tolerance: float,
                  backoff: float, hull_words: str) -> list[Certificate | None]:
    """One certificate per operating point, then the shared one (several points)."""
    n = len(problem.plants)
    if not problem.isotropic:
        return [_lyapunov_only(problem, i, x, kind, backoff,
                               f"operating point {i}, at the design support (state-space "
                               "certificate)") for i in range(n)]
    certs = [_certify(problem, [i], x, kind, tolerance, backoff,
                      _scope_words([i], tolerance, hull_words)) for i in range(n)]
    # a shared central polynomial (the convex hull) needs polynomials of one degree; models
    # of different orders (films fitted with different numbers of elements) have none
    if n > 1 and len({p.poly.shape[1] for p in problem.plants}) == 1:
        certs.append(_certify(problem, list(range(n)), x, kind, tolerance, backoff,
                              _scope_words(list(range(n)), tolerance, hull_words)))
    return certs


def _scope_words(plants: list[int], tolerance: float, hull_words: str) -> str:
    where = (f"operating point {plants[0]}" if len(plants) == 1
             else f"the convex hull of operating points {plants} ({hull_words})")
    support = ("at the design support" if tolerance == 0 else
               f"for every support within +/-{100 * tolerance:.3g} % of the design "
               "stiffness and damping (a box)")
    return f"{where}, {support}; the Lyapunov matrices: each point at the design support"


def _status(problem: _Problem, kind: str, value: float, stable: bool, converged: bool,
            certificates: list, certified: np.ndarray) -> tuple[str, str]:
    if not stable:
        return ("not stabilisable within the bounds",
                ("no support in the bounds stabilises the rotor (global seed map, convex "
                 f"steps and polish); best reachable decay rate {value:.4g} "
                 f"[{problem.rate_unit}]."))
    if not converged:
        return "stalled", "the convex iteration hit its limit of semidefinite programs."
    n = len(problem.plants)
    if any(c is None for c in certificates[:n]):
        return "stalled", "a certificate could not be verified at any back-off."
    hull = ""
    if len(certificates) > n and certificates[n] is None:
        # every point is certified; only the single central polynomial shared by all of
        # them is too conservative for their convex hull (wide speed ranges, tolerances)
        hull = (" The convex hull of the operating points could not be certified with one "
                "shared central polynomial; each point is certified on its own.")
    return "ok", (f"worst-case {kind} {value:.6g} achieved, {np.min(certified):.6g} "
                  f"certified.{hull}")


def _result(problem: _Problem, x: np.ndarray, objective: str, kind: str, stable: bool,
            converged: bool, certificates: list, decay_opt, iterations: int,
            history: list[DesignStep], op_info: list[dict], dimensional: bool,
            t0: float) -> SupportDesign:
    decay, zeta = problem.values(x)
    n = len(problem.plants)
    levels = [c.level if c is not None else np.nan for c in certificates]
    certified = np.array(levels[:n])
    if len(levels) > n and np.isfinite(levels[n]):      # the shared certificate
        certified = np.fmax(certified, levels[n])
    modes = [modal_analysis(p.system.with_support(x[0] * problem.k_ref,
                                                  x[1] * problem.c_ref).model(),
                            problem.time_unit).least_stable for p in problem.plants]
    value = float((zeta if kind == "damping" else decay).min())
    status, message = _status(problem, kind, value, stable, converged, certificates,
                              certified)
    K, C, _, zgrid = problem.seed
    i, j = np.unravel_index(np.argmax(zgrid), zgrid.shape)
    first = problem.systems[0].groups()
    groups = DimensionlessGroups(first.kappa, first.zeta_n, first.M_b, *x)
    best = (float(K[j]), float(C[i]), float(zgrid[i, j]))
    # the map's optimum is the design (its grid optimum stays the seed's best point)
    optimum = (float(x[0]), float(x[1]), value) if kind == "damping" else best
    seed_map = IsoDampingMap(K, C, zgrid, groups, problem.k_ref, problem.c_ref, dimensional,
                             optimum, best, 0.0, f"worst case over {n} operating point(s), "
                             "batched exact roots")
    cert_list = [c for c in certificates if c is not None]
    return SupportDesign(
        objective=objective, status=status, K_e=float(x[0]), C_e=float(x[1]),
        k_e=float(x[0] * problem.k_ref), c_e=float(x[1] * problem.c_ref), value=value,
        damping=zeta, decay_rate=decay, certified=certified, certificates=cert_list,
        critical_modes=modes, decay_optimum=decay_opt, operating_points=op_info,
        bounds=((float(problem.lo[0]), float(problem.hi[0])),
                (float(problem.lo[1]), float(problem.hi[1]))),
        k_direct=problem.k_ref, c_direct=problem.c_ref, dimensional=dimensional,
        iterations=iterations, n_sdp=problem.n_sdp, elapsed=time.perf_counter() - t0,
        history=history, message=message, seed_map=seed_map)


def _operating_points(operating_points) -> np.ndarray:
    try:
        ops = np.array(operating_points, dtype=float)
    except (TypeError, ValueError):
        raise InputError("operating_points must be (kappa, zeta_n) pairs, got "
                         f"{operating_points!r}.") from None
    if ops.ndim == 1 and ops.size == 2:
        ops = ops[None, :]
    if ops.size == 0:
        raise InputError("operating_points is empty: give at least one (kappa, zeta_n).")
    if ops.ndim != 2 or ops.shape[1] != 2:
        raise InputError("operating_points must be (kappa, zeta_n) pairs, got shape "
                         f"{ops.shape}.")
    return ops


def design_support(M_b: float, operating_points, K_e=(0.01, 10.0), C_e=(0.1, 100.0), *,
                   objective: str = "damping", start: tuple[float, float] | None = None,
                   tolerance: float = 0.0, backoff: float = 1e-3, max_iter: int = 80,
                   rtol: float = 1e-3) -> SupportDesign:
    """Best support of the dimensionless model (seed eq. 17) with a certificate.

    Parameters
    ----------
    M_b : float
        Bush mass ratio m_b / m [-].
    operating_points : (float, float) or sequence of them
        (kappa, zeta_n): film cross-coupling ratio k_ij / k_ii and damping ratio
        c_ii / (2 m omega_n) [-]; several give a robust design (the worst case).
    K_e, C_e : (float, float)
        Bounds on the support stiffness ratio k_e / k_ii and damping ratio c_e / c_ii [-].
        With several operating points, c_ii is that of the first: the support is one
        physical support (the film stiffness k_ii and the time unit 1/omega_n are common).
    objective : {"damping", "decay"}
        Maximise the least-stable damping ratio, or the decay rate min(-Re s)
        [omega_n].
    start : (float, float), optional
        Starting support (K_e, C_e); default the best point of the exact seed map.
    tolerance : float
        Relative half-width of the support box that the certificates cover, 0 for the
        design point alone [-].
    backoff : float
        Relative back-off of the certified level below the achieved one [-] (grown
        automatically, up to 256 times, until a certificate verifies).
    max_iter : int
        Semidefinite programs per phase, at most.
    rtol : float
        Relative resolution of the target level at which a phase stops [-].

    Returns
    -------
    SupportDesign
        Decay rates in units of omega_n (time measured in 1/omega_n).

    Raises
    ------
    InputError
        For bounds that are not finite positive numbers with lo < hi, an empty list of
        operating points, an unknown objective or a start outside the bounds.

    References
    ----------
    .. [1] D. Henrion, M. Sebek, V. Kucera, IEEE Trans. Automatic Control 48(7) (2003)
       1178-1186.
    .. [2] M. Chilali, P. Gahinet, IEEE Trans. Automatic Control 41(3) (1996) 358-367.
    .. [3] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3.1.

    Examples
    --------
    >>> from stabkit.optimize import design_support
    >>> res = design_support(0.1, (0.5, 0.05))
    >>> res.status, round(res.value, 3)
    ('ok', 0.717)
    """
    bounds = (_check_bounds("K_e", K_e), _check_bounds("C_e", C_e))
    _check_options(objective, tolerance, backoff)
    ops = _operating_points(operating_points)
    systems = [RotorBearingSystem.from_groups(DimensionlessGroups(k, z, M_b))
               for k, z in ops]
    problem = _Problem(systems, bounds, "omega_n")
    info = [{"kappa": float(k), "zeta_n": float(z), "M_b": float(M_b)} for k, z in ops]
    hull = (f"kappa in [{ops[:, 0].min():.4g}, {ops[:, 0].max():.4g}], zeta_n in "
            f"[{ops[:, 1].min():.4g}, {ops[:, 1].max():.4g}]: every convex combination of "
            f"their (kappa, zeta_n) at M_b = {M_b:.4g}")
    return _run(problem, objective, start, tolerance, backoff, max_iter, rtol, hull, info,
                dimensional=False)


def design_support_si(systems, k_e, c_e, *, objective: str = "damping",
                      start: tuple[float, float] | None = None, tolerance: float = 0.0,
                      backoff: float = 1e-3, max_iter: int = 80, rtol: float = 1e-3
                      ) -> SupportDesign:
    """Best physical support stiffness and damping for one or several systems.

    Parameters
    ----------
    systems : RotorBearingSystem or sequence of them
        Rotor, film and bush at each operating point (their own support is not used); one
        support serves them all (the worst case is maximised).
    k_e : (float, float)
        Bounds on the support stiffness [N/m].
    c_e : (float, float)
        Bounds on the support damping [N s/m].
    objective : {"damping", "decay"}
        Maximise the least-stable damping ratio [-] or the decay rate min(-Re s) [1/s].
    start : (float, float), optional
        Starting support (k_e [N/m], c_e [N s/m]); default the best point of the seed map.
    tolerance, backoff, max_iter, rtol
        As in :func:`design_support`.

    Returns
    -------
    SupportDesign
        ``k_e`` [N/m], ``c_e`` [N s/m]; the ratios relative to the first system's film.

    Raises
    ------
    InputError
        For bad bounds, no systems, a rigidly mounted system or a start outside the bounds.

    References
    ----------
    .. [1] D. Henrion, M. Sebek, V. Kucera, IEEE Trans. Automatic Control 48(7) (2003)
       1178-1186.
    .. [2] M. Chilali, P. Gahinet, IEEE Trans. Automatic Control 41(3) (1996) 358-367.
    .. [3] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, section 3.1.

    Examples
    --------
    The best support of the spindle within bounds, with a certificate:

    >>> film = FilmCoefficients.isotropic(k_direct=0.472e6, k_cross=0.077e6, c_direct=3.0)
    >>> spindle = RotorBearingSystem(3.335e-3, film, bush_mass=0.74e-3,
    ...                              support_stiffness=0.04e6, support_damping=17.0)
    >>> best = design_support_si(spindle, k_e=(0.01e6, 0.2e6), c_e=(3.0, 60.0))
    >>> best.status, bool(best.value > modal_analysis(spindle.model()).least_stable.damping_ratio)
    ('ok', True)
    >>> all(c.verify() for c in best.certificates)
    True
    """
    systems = [systems] if isinstance(systems, RotorBearingSystem) else list(systems)
    if not systems:
        raise InputError("systems is empty: give at least one RotorBearingSystem.")
    for s in systems:
        if not isinstance(s, RotorBearingSystem) or s.rigid_support:
            raise InputError("every system must be a RotorBearingSystem with a bush and "
                             "support.")
    kb, cb = _check_bounds("k_e", k_e), _check_bounds("c_e", c_e)
    _check_options(objective, tolerance, backoff)
    k_ref, c_ref = systems[0].film.k_direct, systems[0].film.c_direct
    bounds = ((kb[0] / k_ref, kb[1] / k_ref), (cb[0] / c_ref, cb[1] / c_ref))
    if start is not None:
        start = (float(start[0]) / k_ref, float(start[1]) / c_ref)
    problem = _Problem(systems, bounds, "rad/s")
    info = [{"rotor_mass": s.rotor_mass, "bush_mass": s.bush_mass,
             "K": s.film.K.tolist(), "C": s.film.C.tolist()} for s in systems]
    same = (len({s.rotor_mass for s in systems}) == 1
            and len({s.bush_mass for s in systems}) == 1
            and all(s.film_model is None for s in systems))
    hull = ("every convex combination of their film coefficients K, C" if same else
            "their whirl polynomials; the masses or film models differ, so this is not a "
            "hull of physical values")
    return _run(problem, objective, start, tolerance, backoff, max_iter, rtol, hull, info,
                dimensional=True)
