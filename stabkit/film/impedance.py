"""A rational model of a frequency-dependent film impedance, for state-space use.

A gas film's impedance Z(nu) = K(nu) + i nu C(nu) changes with the whirl frequency: at low
frequency the gas flows and the film damps, at high frequency it is trapped and acts as a
spring (Boyle's law). It is fitted here by

    Z(s) = A0 + sum_k A_k s / (s + p_k),

a spring A0 in parallel with Maxwell elements (a spring A_k in series with a damper A_k/p_k)
of real relaxation rates p_k > 0. Each A is a real 2x2 matrix (the full anisotropic film);
for a centred film they come out of the isotropic form [[a, b], [-b, a]]. The residues are a
linear least-squares fit for given rates; the rates are optimised (variable projection) and
their number grows until the fit error is below the target. The model has two states per
element: v_k' = -p_k v_k + p_k q, and the force is f = -(A0 q + sum_k A_k (q - v_k)).

References
----------
.. [1] J. W. Lund, "Calculation of stiffness and damping properties of gas bearings",
   J. Lubr. Technol. 90 (1968) 793-803: frequency-dependent gas-film coefficients.
.. [2] J. S. Larsen, I. F. Santos, "Efficient solution of the non-linear Reynolds equation
   for compressible fluid using the finite element method", J. Braz. Soc. Mech. Sci. Eng.
   37 (2015): rational (spring-damper element) fits of gas-film impedances.
.. [3] G. H. Golub, V. Pereyra, "The differentiation of pseudo-inverses and nonlinear
   least squares problems whose variables separate", SIAM J. Numer. Anal. 10 (1973)
   413-432: variable projection and its Jacobian.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from scipy.linalg import get_lapack_funcs

from ..errors import InputError

__all__ = ["RationalImpedance", "fit_impedance"]

_GEQRF, _ORGQR, _TRTRI = get_lapack_funcs(("geqrf", "orgqr", "trtri"), dtype=float)


@dataclass(frozen=True)
class RationalImpedance:
    """Z(s) = A0 + sum_k A_k s / (s + p_k) with real 2x2 A's.

    Attributes
    ----------
    A0 : ndarray (2, 2)
        Static stiffness [N/m].
    A : ndarray (n, 2, 2)
        Stiffness of the Maxwell elements [N/m].
    poles : ndarray (n,)
        Relaxation rates p_k [rad/s].
    frequencies : ndarray
        Whirl frequencies of the fitted data [rad/s].
    fit_error : float
        Largest |Z_model - Z| over the fitted frequencies, relative to the largest |Z| [-].
    """

    A0: np.ndarray
    A: np.ndarray
    poles: np.ndarray
    frequencies: np.ndarray
    fit_error: float

    @property
    def n_states(self) -> int:
        """States of the realisation (two per element)."""
        return 2 * self.poles.size

    def __call__(self, nu) -> np.ndarray:
        """Z(i nu) [N/m], shape (..., 2, 2), complex."""
        s = 1j * np.asarray(nu, dtype=float)[..., None, None, None]
        terms = self.A[None] * (s / (s + self.poles[None, :, None, None]))
        return self.A0 + terms.sum(axis=-3)

    def state_space(self):
        """(A, B, C, D) of q -> f = -Z(s) q: states v_k (x, y for each element)."""
        n = self.poles.size
        Am = np.kron(np.diag(-self.poles), np.eye(2))
        Bm = np.kron(self.poles[:, None], np.eye(2))
        Cm = np.hstack([self.A[k] for k in range(n)]) if n else np.zeros((2, 0))
        Dm = -(self.A0 + self.A.sum(axis=0))
        return Am, Bm, Cm, Dm


def _columns(nu: np.ndarray, log_rates: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Columns 1 and s/(s + p_k) at s = i nu, real parts stacked over imaginary parts, and
    the derivatives of the rate columns in log p_k.

    With s = i nu, s/(s + p) = (nu^2 + i nu p)/(nu^2 + p^2), and p d/dp of it is
    (-2 p^2 nu^2 + i p nu (nu^2 - p^2))/(nu^2 + p^2)^2.
    """
    m = nu.size
    p = np.exp(log_rates)
    w2 = (nu * nu)[:, None]
    wp = nu[:, None] * p
    den = 1.0 / (w2 + p * p)
    real, imag = w2 * den, wp * den                          # s/(s + p)
    M = np.zeros((2 * m, p.size + 1))
    M[:m, 0] = 1.0
    M[:m, 1:] = real
    M[m:, 1:] = imag
    dM = np.empty((2 * m, p.size))
    dM[:m] = -2.0 * imag * imag                              # -2 p^2 nu^2 / den^2
    dM[m:] = imag * (2.0 * real - 1.0)                       # p nu (nu^2 - p^2) / den^2
    return M, dM


def _projection(nu, Y, log_rates):
    """Residual, residues and exact Jacobian of the variable-projection problem.

    For given rates the residues are the linear least-squares solution c = M^+ Y; the
    residual is r = (I - P) Y with P = M M^+. Its derivative in log p_k is that of Golub and
    Pereyra [3]_: -(I - P) dM_k c - (M^+)^T dM_k^T r, where dM_k is the derivative of M (only
    its column k + 1 is not zero).

    Returns ``None`` when the rates make M rank-deficient (two rates equal).
    """
    M, dM = _columns(nu, log_rates)
    k = M.shape[1]
    qr, tau, _, _ = _GEQRF(M)
    d = np.abs(qr.diagonal())
    if d.min() <= 1e-13 * d.max():
        return None
    Q = _ORGQR(qr, tau)[0]
    R_inv = np.triu(_TRTRI(qr[:k])[0])                       # R is the upper triangle
    coef = R_inv @ (Q.T @ Y)                                  # (n + 1, 4)
    res = Y - M @ coef                                        # (2m, 4)
    free_dM = dM - Q @ (Q.T @ dM)                             # (I - P) dM_k
    pinv_t = Q @ R_inv.T[:, 1:]                               # (M^+)^T e_{k+1}
    jac = -(free_dM[:, None, :] * coef[1:].T[None]
            + pinv_t[:, None, :] * (res.T @ dM)[None])
    return res.ravel(), coef, jac.reshape(res.size, k - 1)


class _Optimum(NamedTuple):
    """Rates found by :func:`_optimise_rates`, with the residues and residual there."""

    log_rates: np.ndarray
    cost: float                     # squared residual over the largest |Z|^2 [-]
    residues: np.ndarray            # (n + 1, 4), over the largest |Z|
    residual: np.ndarray            # (2m, 4), over the largest |Z|

    def model(self, nu: np.ndarray, scale: float) -> RationalImpedance:
        """The rational model of these rates, in order of rate."""
        order = np.argsort(self.log_rates)
        m = nu.size
        error = float(np.abs(self.residual[:m] + 1j * self.residual[m:]).max())
        return RationalImpedance(self.residues[0].reshape(2, 2) * scale,
                                 self.residues[1:][order].reshape(-1, 2, 2) * scale,
                                 np.exp(self.log_rates[order]), nu, error)


#: Smallest ratio of two rates of one model [-]: closer rates have residues that only cancel
#: each other (an ill-conditioned model).
RATE_RATIO = 1.05
_GAP = float(np.log(RATE_RATIO))


def _feasible(u: np.ndarray, bounds) -> np.ndarray:
    """The nearest non-decreasing sequence within ``bounds`` (Euclidean projection: pool
    adjacent violators, then clip)."""
    lo, hi = bounds
    if u.size > 1 and (u[1:] < u[:-1]).any():
        blocks: list[list[float]] = []             # [mean, count] of pooled values
        for value in u:
            blocks.append([float(value), 1.0])
            while len(blocks) > 1 and blocks[-2][0] >= blocks[-1][0]:
                (m1, c1), (m2, c2) = blocks.pop(-2), blocks.pop()
                blocks.append([(m1 * c1 + m2 * c2) / (c1 + c2), c1 + c2])
        u = np.concatenate([np.full(int(c), m) for m, c in blocks])
    return np.minimum(np.maximum(u, lo), hi)


def _face(u: np.ndarray, g: np.ndarray, bounds) -> np.ndarray | None:
    """Free directions (n, k) of the active face at ``u`` under the gradient ``g``: the
    rates a small projected-gradient step keeps tied move together, those it keeps on a
    bound do not move; ``None`` when no constraint is active."""
    lo, hi = bounds
    v = _feasible(u - 1e-6 * g / max(np.abs(g).max(), 1e-300), bounds)
    if v[0] > lo and v[-1] < hi and (v[1:] != v[:-1]).all():
        return None
    columns = []
    start = 0
    for k in range(1, u.size + 1):
        if k == u.size or v[k] != v[k - 1]:
            if lo < v[start] < hi:
                column = np.zeros(u.size)
                column[start:k] = 1.0
                columns.append(column)
            start = k
    return np.array(columns).T.reshape(u.size, -1)


def _evaluate(nu, Y, log_rates) -> _Optimum | None:
    """The least-squares residues and residual at given rates (``None`` if rank-deficient)."""
    found = _projection(nu, Y, log_rates)
    if found is None:
        return None
    r, coef, _ = found
    return _Optimum(log_rates, float(r @ r), coef, r.reshape(-1, 4))


def _optimise_rates(nu, Y, start, bounds, max_iterations: int = 200) -> _Optimum | None:
    """Levenberg-Marquardt on the projected residual over rates at least
    :data:`RATE_RATIO` apart and within ``bounds`` [log rad/s].

    The sorted log rates are x_k = u_k + k log(RATE_RATIO) with u non-decreasing within
    the bounds (shifted for the last rates): a step is taken on the active face (rates
    held together or on a bound as the gradient pushes them) and projected back
    (:func:`_feasible`). The damping follows Nielsen's update. Stops when the projected
    gradient is below 1e-8 of the squared residual, when a step lowers the squared
    residual by less than 1e-12 of itself, or when it moves the log rates by less than
    1e-10. Returns ``None`` when the start is rank-deficient.
    """
    shift = _GAP * np.arange(start.size)
    box = (bounds[0], bounds[1] - shift[-1])
    u = _feasible(np.sort(start) - shift, box)
    found = _projection(nu, Y, u + shift)
    if found is None:
        return None
    r, coef, J = found
    cost = r @ r
    damping, growth = 1e-3, 2.0
    for _ in range(max_iterations):
        g = J.T @ r
        H = J.T @ J
        T = _face(u, g, box)
        gf, Hf = (g, H) if T is None else (T.T @ g, T.T @ H @ T)
        if gf.size == 0 or np.abs(gf).max() <= 1e-8 * cost:
            break
        diagonal = np.diag(Hf.diagonal())
        size = 1e-10 * (1.0 + np.abs(u + shift).max())
        while True:
            step = np.linalg.solve(Hf + damping * diagonal, -gf)
            if T is not None:
                step = T @ step
            predicted = -(step @ g) - 0.5 * (step @ H @ step)
            if predicted <= 1e-12 * cost or np.abs(step).max() <= size:
                return _Optimum(u + shift, cost, coef, r.reshape(-1, 4))   # nothing to gain
            trial = _feasible(u + step, box)
            found = _projection(nu, Y, trial + shift)
            trial_cost = np.inf if found is None else found[0] @ found[0]
            if trial_cost < cost:
                gain = (cost - trial_cost) / (2.0 * predicted)
                damping *= max(1.0 / 3.0, 1.0 - (2.0 * min(gain, 1.0) - 1.0) ** 3)
                growth = 2.0
                break
            damping *= growth
            growth *= 2.0
            if damping > 1e12:
                return _Optimum(u + shift, cost, coef, r.reshape(-1, 4))
        converged = cost - trial_cost <= 1e-12 * cost or np.abs(trial - u).max() <= size
        u, (r, coef, J), cost = trial, found, trial_cost
        if converged:
            break
    return _Optimum(u + shift, cost, coef, r.reshape(-1, 4))


def _stacked(Z: np.ndarray) -> np.ndarray:
    """Real parts of the four components over their imaginary parts, (2m, 4)."""
    return np.concatenate([Z.real.reshape(-1, 4), Z.imag.reshape(-1, 4)])


def _starts(nu, previous: _Optimum, bounds) -> list[np.ndarray]:
    """Starting log rates for one element more than ``previous``: a rate added where its
    error is largest, and one added in the widest gap between its rates (or the fitted
    range's ends)."""
    lo, hi = bounds
    rates = np.sort(previous.log_rates)
    m = nu.size
    error = np.abs(previous.residual[:m] + 1j * previous.residual[m:]).max(axis=1)
    worst = np.log(nu[np.argmax(np.where(nu > 0, error, -1.0))])
    edges = np.concatenate([[lo], rates, [hi]])
    gap = np.argmax(np.diff(edges))
    return [np.sort(np.append(rates, added))
            for added in (worst, 0.5 * (edges[gap] + edges[gap + 1]))]


def fit_impedance(nu, Z, tol: float = 0.01, max_elements: int = 8) -> RationalImpedance:
    """Fit Z(nu) by the rational model, adding elements until the error is below ``tol``.

    For each number of elements the rates are optimised by variable projection [3]_: the
    residues are the linear least-squares solution for given rates, and the log rates
    follow a Levenberg-Marquardt iteration with the exact Jacobian, held within a factor
    e^2 of the fitted frequencies and at least :data:`RATE_RATIO` apart (closer rates
    would only build cancelling residues, an ill-conditioned model). The number of
    elements is a continuation: one element starts log-spaced, and n elements start from
    the optimum of n - 1 with one rate added where its error is largest or, if that gains
    nothing, with one added in the widest gap between its rates (and the fitted range's
    ends). The log-spaced rates stay a candidate; the best candidate is kept.

    Parameters
    ----------
    nu : array_like (m,)
        Whirl frequencies [rad/s], >= 0, at least two of them positive.
    Z : array_like (m, 2, 2)
        Impedance K + i nu C at those frequencies [N/m].
    tol : float
        Target of the fit error (largest error over the largest |Z|) [-].
    max_elements : int
        Largest number of Maxwell elements.

    Returns
    -------
    RationalImpedance
        The smallest model that meets ``tol`` (or the best one with ``max_elements``; its
        ``fit_error`` says how good it is).
    """
    nu = np.asarray(nu, dtype=float)
    Z = np.asarray(Z, dtype=complex)
    if nu.ndim != 1 or Z.shape != (nu.size, 2, 2):
        raise InputError(f"impedance data must be (m,) frequencies and (m, 2, 2) values, got "
                         f"{nu.shape} and {Z.shape}.")
    pos = nu[nu > 0]
    if pos.size < 2 or np.any(nu < 0):
        raise InputError("impedance fit needs non-negative frequencies, two of them positive.")
    scale = np.abs(Z).max()
    lo, hi = np.log(pos.min()), np.log(pos.max())
    Y = _stacked(Z) / scale

    best = _evaluate(nu, Y, np.zeros(0)).model(nu, scale)
    previous = None
    for n in range(1, max_elements + 1):
        if best.fit_error <= tol:
            break
        spaced = np.linspace(lo, hi, n + 2)[1:-1]
        candidates = [_evaluate(nu, Y, spaced).model(nu, scale)]   # log-spaced rates
        optimum = None
        for start in [spaced] if previous is None else _starts(nu, previous, (lo, hi)):
            found = _optimise_rates(nu, Y, start, (lo - 2, hi + 2))
            if found is not None and (optimum is None or found.cost < optimum.cost):
                optimum = found
            if optimum is not None and (previous is None or optimum.cost < previous.cost):
                break                  # the next start only where this one gained nothing
        if optimum is not None:
            candidates.append(optimum.model(nu, scale))
            previous = optimum
        best = min([best, *candidates], key=lambda model: model.fit_error)
    return best
