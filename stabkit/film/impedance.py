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
    """Columns 1 and s/(s + p_k) at s = i nu."""
    s = 1j * nu[:, None]
    return np.hstack([np.ones((nu.size, 1)), s / (s + poles[None, :])])


def _residues(nu: np.ndarray, Z: np.ndarray, poles: np.ndarray) -> np.ndarray:
    """Least-squares residues (n + 1, 2, 2) for given rates (variable projection)."""
    M = _design(nu, poles)
    Ms = np.vstack([M.real, M.imag])
    rhs = np.concatenate([Z.real.reshape(nu.size, 4), Z.imag.reshape(nu.size, 4)])
    return np.linalg.lstsq(Ms, rhs, rcond=None)[0].reshape(poles.size + 1, 2, 2)


def _model(nu, Z, poles, scale) -> RationalImpedance:
    coef = _residues(nu, Z, poles)
    trial = RationalImpedance(coef[0], coef[1:], poles, nu, 0.0)
    err = float(np.abs(trial(nu) - Z).max() / scale)
    return RationalImpedance(coef[0], coef[1:], poles, nu, err)


def fit_impedance(nu, Z, tol: float = 0.01, max_elements: int = 8) -> RationalImpedance:
    """Fit Z(nu) by the rational model, adding elements until the error is below ``tol``.

    For each number of elements the rates start log-spaced over the positive frequencies
    and are then optimised (Gauss-Newton in log p on the residual of the linear
    least-squares residues: variable projection); an optimum whose rates merge (within 5 %)
    is set aside, since its residues would only cancel (an ill-conditioned model), and the
    log-spaced rates themselves stay a candidate. The best candidate is kept.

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

    def residual(logp):
        coef = _residues(nu, Z, np.exp(logp))
        err = RationalImpedance(coef[0], coef[1:], np.exp(logp), nu, 0.0)(nu) - Z
        return np.concatenate([err.real.ravel(), err.imag.ravel()]) / scale

    best = _model(nu, Z, np.zeros(0), scale)
    for n in range(1, max_elements + 1):
        if best.fit_error <= tol:
            break
        start = np.linspace(lo, hi, n + 2)[1:-1]
        candidates = [_model(nu, Z, np.exp(start), scale)]      # log-spaced rates
        opt = least_squares(residual, start, bounds=(lo - 2, hi + 2), x_scale=1.0,
                            xtol=1e-10, ftol=1e-12)
        poles = np.sort(np.exp(opt.x))
        if n == 1 or np.min(poles[1:] / poles[:-1]) >= 1.05:    # merging rates only
            candidates.append(_model(nu, Z, poles, scale))     # cancel each other
        for model in candidates:
            if model.fit_error < best.fit_error:
                best = model
    return best
