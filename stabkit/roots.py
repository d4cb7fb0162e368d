"""Roots of many polynomials at once: the kernel of iso-damping maps.

A map needs the roots of one quartic per grid point (the whirl-coordinate characteristic
polynomial of the rotor-film-bush-support model). LAPACK's eigenvalue routine costs about
15 us per 4x4 complex matrix; Ferrari's closed form evaluated with numpy on whole arrays
costs well under 1 us per point. Closed forms lose accuracy near multiple roots, so every
root is polished by Newton's method and checked by its backward error; the few points that
fail the check are recomputed from the companion matrix with ``numpy.linalg.eigvals``.

References
----------
.. [1] L. Ferrari's method, e.g. M. Abramowitz, I. A. Stegun, Handbook of Mathematical
   Functions (1964), 3.8.3.
"""

from __future__ import annotations

import numpy as np

__all__ = ["damping_ratio", "polynomial_roots"]

_UNITY3 = np.exp(2j * np.pi * np.arange(3) / 3)


def _cubic_root_largest(A: np.ndarray, B: np.ndarray, C: np.ndarray,
                        p: np.ndarray) -> np.ndarray:
    """Root m of m^3 + A m^2 + B m + C that maximises |2 m - p| (Cardano)."""
    P = B - A * A / 3
    Q = 2 * A ** 3 / 27 - A * B / 3 + C
    disc = np.sqrt(Q * Q / 4 + P ** 3 / 27)
    u3 = np.where(np.abs(-Q / 2 + disc) >= np.abs(-Q / 2 - disc), -Q / 2 + disc, -Q / 2 - disc)
    u = u3 ** (1 / 3)
    u = u[:, None] * _UNITY3[None, :]
    with np.errstate(invalid="ignore", divide="ignore"):
        t = np.where(u != 0, u - P[:, None] / (3 * np.where(u != 0, u, 1)), 0)
    m = t - A[:, None] / 3
    pick = np.argmax(np.abs(2 * m - p[:, None]), axis=1)
    return m[np.arange(m.shape[0]), pick]


def _quartic_ferrari(c: np.ndarray) -> np.ndarray:
    """Roots of monic quartics x^4 + c1 x^3 + c2 x^2 + c3 x + c4; c has shape (N, 5)."""
    a, b, cc, d = c[:, 1], c[:, 2], c[:, 3], c[:, 4]
    p = b - 3 * a * a / 8
    q = cc - a * b / 2 + a ** 3 / 8
    r = d - a * cc / 4 + a * a * b / 16 - 3 * a ** 4 / 256
    m = _cubic_root_largest(-p / 2, -r, (4 * p * r - q * q) / 8, p)
    s = np.sqrt(2 * m - p)
    small = np.abs(s) <= 1e-300
    s_safe = np.where(small, 1.0, s)
    h = q / (2 * s_safe)
    d1 = np.sqrt(s * s - 4 * (m + h))
    d2 = np.sqrt(s * s - 4 * (m - h))
    y = np.stack([(s + d1) / 2, (s - d1) / 2, (-s + d2) / 2, (-s - d2) / 2], axis=1)
    # biquadratic fallback (q = 0 and 2 m = p): y^2 = (-p +- sqrt(p^2 - 4 r)) / 2
    if np.any(small):
        z = np.sqrt(p * p - 4 * r)
        y1, y2 = np.sqrt((-p + z) / 2), np.sqrt((-p - z) / 2)
        yb = np.stack([y1, -y1, y2, -y2], axis=1)
        y = np.where(small[:, None], yb, y)
    return y - a[:, None] / 4


def _value_and_slope(c: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """p(x) and p'(x) for every root; c (N, n+1), x (N, n)."""
    p = np.broadcast_to(c[:, :1], x.shape).astype(complex)
    dp = np.zeros_like(p)
    for k in range(1, c.shape[1]):
        dp = dp * x + p
        p = p * x + c[:, k:k + 1]
    return p, dp


def _value(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    p = np.broadcast_to(c[:, :1], x.shape).astype(complex)
    for k in range(1, c.shape[1]):
        p = p * x + c[:, k:k + 1]
    return p


def _bound(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """sum |c_k| |x|^k, the scale of the backward error."""
    ax, ac = np.abs(x), np.abs(c)
    b = np.broadcast_to(ac[:, :1], x.shape).copy()
    for k in range(1, c.shape[1]):
        b = b * ax + ac[:, k:k + 1]
    return b


def _companion_roots(c: np.ndarray) -> np.ndarray:
    n = c.shape[1] - 1
    comp = np.zeros((c.shape[0], n, n), dtype=complex)
    comp[:, 0, :] = -c[:, 1:] / c[:, :1]
    comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    return np.linalg.eigvals(comp)


def polynomial_roots(coeffs: np.ndarray, rtol: float = 1e-10,
                     newton_steps: int = 1) -> np.ndarray:
    """Roots of a batch of polynomials with real or complex coefficients.

    Parameters
    ----------
    coeffs : array_like, shape (N, n + 1)
        Coefficients, highest power first (as ``numpy.roots``); the leading one non-zero.
    rtol : float
        Largest accepted backward error |p(r)| / sum |c_k| |r|^k of a root.
    newton_steps : int
        Newton polishing steps after the closed form (quartics only).

    Returns
    -------
    ndarray, shape (N, n), complex
        The roots, in no particular order.
    """
    c = np.atleast_2d(np.asarray(coeffs, dtype=complex))
    c = c / c[:, :1]
    if c.shape[1] != 5:
        return _companion_roots(c)
    x = _quartic_ferrari(c)
    p = None
    for _ in range(newton_steps):
        p, dp = _value_and_slope(c, x)
        with np.errstate(invalid="ignore", divide="ignore"):
            step = np.where(dp != 0, p / np.where(dp != 0, dp, 1), 0)
        x_new = x - step
        p_new = _value(c, x_new)
        better = np.abs(p_new) < np.abs(p)
        x = np.where(better, x_new, x)
        p = np.where(better, p_new, p)
    if p is None:
        p = _value(c, x)
    bad = ~np.all(np.isfinite(x) & (np.abs(p) <= rtol * _bound(c, x)), axis=1)
    if np.any(bad):
        x[bad] = _companion_roots(c[bad])
    return x


def damping_ratio(eigenvalues: np.ndarray) -> np.ndarray:
    """Damping ratio zeta = -Re(s)/|s| of eigenvalues s [-].

    A zero eigenvalue (a free, neutrally stable motion) has zeta = 0.
    """
    s = np.asarray(eigenvalues)
    mag = np.abs(s)
    return -s.real / np.where(mag > 0, mag, 1.0)
