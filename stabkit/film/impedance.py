"""A rational model of a frequency-dependent film impedance, for state-space use.

A gas film's impedance Z(nu) = K(nu) + i nu C(nu) changes with the whirl frequency: at low
frequency the gas flows and the film damps, at high frequency it is trapped and acts as a
spring (Boyle's law). It is fitted here by

    Z(s) = A0 + sum_k A_k s / (s + p_k),

a spring A0 in parallel with Maxwell elements (a spring A_k in series with a damper A_k/p_k)
of real relaxation rates p_k > 0. Each A is a real 2x2 matrix (the full anisotropic film);
for a centred film they come out of the isotropic form [[a, b], [-b, a]]. The residues are a
linear least-squares fit for given rates; the rates are log-spaced over the fitted range and
their number grows until the fit error is below the target. The model has two states per
element: v_k' = -p_k v_k + p_k q, and the force is f = -(A0 q + sum_k A_k (q - v_k)).

References
----------
.. [1] J. W. Lund, "Calculation of stiffness and damping properties of gas bearings",
   J. Lubr. Technol. 90 (1968) 793-803: frequency-dependent gas-film coefficients.
.. [2] J. S. Larsen, I. F. Santos, "Efficient solution of the non-linear Reynolds equation
   for compressible fluid using the finite element method", J. Braz. Soc. Mech. Sci. Eng.
   37 (2015): rational (spring-damper element) fits of gas-film impedances.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError

__all__ = ["RationalImpedance", "fit_impedance"]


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


def _design(nu: np.ndarray, poles: np.ndarray) -> np.ndarray:
    """Columns 1 and s/(s + p_k) at s = i nu, real and imaginary parts stacked: (2m, n + 1)."""
    s = 1j * nu[:, None]
    M = np.hstack([np.ones((nu.size, 1)), s / (s + poles[None, :])])
    return np.vstack([M.real, M.imag])


def _stacked(Z: np.ndarray) -> np.ndarray:
    """Real and imaginary parts of the (m, 2, 2) data stacked as (2m, 4)."""
    m = Z.shape[0]
    return np.concatenate([Z.real.reshape(m, 4), Z.imag.reshape(m, 4)])


def _residues(nu: np.ndarray, Z: np.ndarray, poles: np.ndarray) -> np.ndarray:
    """Least-squares residues (n + 1, 2, 2) for given rates (variable projection)."""
    coef = np.linalg.lstsq(_design(nu, poles), _stacked(Z), rcond=None)[0]
    return coef.reshape(poles.size + 1, 2, 2)


class _Projection:
    """The variable-projection residual of the fit in the log rates and its Jacobian.

    For rates p = exp(theta) the residues are the linear least-squares solution
    c = M^+ b of the stacked design matrix M(theta) and data b, and the residual is
    r = M c - b, scaled by 1/scale. Its exact derivative (Golub and Pereyra) is, for each
    rate, P_perp D_k c - (M^+)^T D_k^T (M c - b) with D_k = dM/dtheta_k, which has one
    nonzero column -p_k s/(s + p_k)^2. Both come from one SVD of M, kept for the last
    theta asked for (the optimiser asks for the residual, then the Jacobian, at the same
    point).
    """

    def __init__(self, nu: np.ndarray, Z: np.ndarray, scale: float) -> None:
        self.nu = nu
        self.b = _stacked(Z)
        self.scale = scale
        self._theta = None

    def _at(self, theta: np.ndarray) -> None:
        if self._theta is not None and np.array_equal(theta, self._theta):
            return
        p = np.exp(theta)
        M = _design(self.nu, p)
        U, sv, Vt = np.linalg.svd(M, full_matrices=False)
        keep = sv > np.finfo(float).eps * max(M.shape) * sv[0]       # as lstsq's rcond
        U, sv, Vt = U[:, keep], sv[keep], Vt[keep]
        self.U = U
        self.pinv_t = (U / sv) @ Vt                                   # (M^+)^T, (2m, n + 1)
        self.coef = self.pinv_t.T @ self.b
        self.r = M @ self.coef - self.b
        s = 1j * self.nu[:, None]
        d = -p * s / (s + p) ** 2
        self.D = np.vstack([d.real, d.imag])                          # dM/dtheta, (2m, n)
        self._theta = theta.copy()

    def residual(self, theta: np.ndarray) -> np.ndarray:
        """Scaled residual (M c - b) / scale, flattened [-]."""
        self._at(theta)
        return self.r.ravel() / self.scale

    def jacobian(self, theta: np.ndarray) -> np.ndarray:
        """d residual / d theta, (8m, n) [-]."""
        self._at(theta)
        D = self.D
        perp = D - self.U @ (self.U.T @ D)                            # P_perp D_k
        first = perp[:, None, :] * self.coef[1:].T[None, :, :]       # (2m, 4, n)
        second = self.pinv_t[:, None, 1:] * (D.T @ self.r).T[None, :, :]
        return (first - second).reshape(-1, D.shape[1]) / self.scale


def _minimise(fit: _Projection, theta: np.ndarray, lower: float, upper: float,
              xtol: float = 1e-10, ftol: float = 1e-12, max_iter: int = 200) -> np.ndarray:
    """Levenberg-Marquardt in the log rates within [lower, upper] (a rate at a bound whose
    gradient points out of the box stays there for that step).

    Stops when a step moves theta by less than ``xtol`` (relative) or lowers the cost by
    less than ``ftol`` (relative), or when no damping gives a lower cost [-].
    """
    r = fit.residual(theta)
    cost = r @ r
    damping = 1e-3
    for _ in range(max_iter):
        J = fit.jacobian(theta)
        g = J.T @ r
        free = ~(((theta <= lower) & (g > 0)) | ((theta >= upper) & (g < 0)))
        if not free.any():
            break
        Jf = J[:, free]
        A = Jf.T @ Jf
        diag = np.maximum(np.diag(A), np.finfo(float).tiny)
        while damping < 1e16:
            step = np.zeros_like(theta)
            step[free] = np.linalg.solve(A + damping * np.diag(diag), -g[free])
            trial = np.clip(theta + step, lower, upper)
            r_trial = fit.residual(trial)
            cost_trial = r_trial @ r_trial
            if cost_trial < cost:
                break
            damping *= 4.0
        else:
            break
        damping = max(damping / 3.0, 1e-12)
        moved = np.linalg.norm(trial - theta) <= xtol * (xtol + np.linalg.norm(theta))
        flat = cost - cost_trial <= ftol * cost
        theta, r, cost = trial, r_trial, cost_trial
        if moved or flat:
            break
    return theta


def _model(nu, Z, poles, scale) -> RationalImpedance:
    coef = _residues(nu, Z, poles)
    trial = RationalImpedance(coef[0], coef[1:], poles, nu, 0.0)
    err = float(np.abs(trial(nu) - Z).max() / scale)
    return RationalImpedance(coef[0], coef[1:], poles, nu, err)


def fit_impedance(nu, Z, tol: float = 0.01, max_elements: int = 8) -> RationalImpedance:
    """Fit Z(nu) by the rational model, adding elements until the error is below ``tol``.

    For each number of elements the rates start log-spaced over the positive frequencies
    and are then optimised (Levenberg-Marquardt in log p on the residual of the linear
    least-squares residues, variable projection, with its exact Jacobian); an optimum whose
    rates merge (within 5 %) is set aside, since its residues would only cancel (an
    ill-conditioned model), and the optimisation is then repeated by an interior
    trust-region method (``scipy.optimize.least_squares``), which keeps the rates inside
    their bounds and so often apart. The log-spaced rates themselves stay a candidate. The
    best candidate is kept.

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
    from scipy.optimize import least_squares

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

    fit = _Projection(nu, Z, scale)
    bounds = (lo - 2, hi + 2)

    def unmerged(theta):
        poles = np.sort(np.exp(theta))
        return poles if n == 1 or np.min(poles[1:] / poles[:-1]) >= 1.05 else None

    best = _model(nu, Z, np.zeros(0), scale)
    for n in range(1, max_elements + 1):
        if best.fit_error <= tol:
            break
        start = np.linspace(lo, hi, n + 2)[1:-1]
        candidates = [_model(nu, Z, np.exp(start), scale)]      # log-spaced rates
        poles = unmerged(_minimise(fit, start, *bounds))
        if poles is None:       # merging rates only cancel each other: try the interior
            poles = unmerged(least_squares(fit.residual, start, jac=fit.jacobian,
                                           bounds=bounds, xtol=1e-10, ftol=1e-12).x)
        if poles is not None:
            candidates.append(_model(nu, Z, poles, scale))
        for model in candidates:
            if model.fit_error < best.fit_error:
                best = model
    return best
