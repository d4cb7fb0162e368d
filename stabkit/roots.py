"""Roots of many polynomials at once: the kernel of iso-damping maps.

A map needs the roots of one quartic per grid point (the whirl-coordinate characteristic
polynomial of the rotor-film-bush-support model). LAPACK's eigenvalue routine costs about
15 us per 4x4 complex matrix; Ferrari's closed form evaluated with numpy on arrays, in
blocks of a few thousand polynomials whose temporaries stay in the CPU cache, costs about
0.5 us per point. Closed forms lose accuracy near multiple roots, so every
root is polished by Newton's method and checked by its backward error; the few points that
fail the check are recomputed from the companion matrix with ``numpy.linalg.eigvals``.

References
----------
.. [1] L. Ferrari's method, e.g. M. Abramowitz, I. A. Stegun, Handbook of Mathematical
   Functions (1964), 3.8.3.
"""

from __future__ import annotations

import numpy as np

__all__ = ["BLOCK_SIZE", "damping_ratio", "monic_roots", "polynomial_roots"]

_UNITY3 = np.exp(2j * np.pi * np.arange(3) / 3)

#: Polynomials per block of the closed form: the temporaries of a block stay in the CPU
#: cache.
BLOCK_SIZE = 4096


def _sqrt(z: np.ndarray) -> np.ndarray:
    """Principal square root of complex z (as numpy's, signed zeros included) from real
    operations, about twice as fast as ``numpy.sqrt`` on complex arrays."""
    x, y = z.real, z.imag
    t = np.sqrt(0.5 * (np.abs(z) + np.abs(x)))
    u = 0.5 * np.abs(y) / np.where(t > 0, t, 1.0)
    right = x >= 0
    out = np.empty_like(z)
    out.real = np.where(right, t, u)
    out.imag = np.copysign(np.where(right, u, t), y)
    return out


def _cbrt(z: np.ndarray) -> np.ndarray:
    """Principal cube root of complex z, |z|^(1/3) exp(i arg(z) / 3), about four times as
    fast as ``z ** (1 / 3)``."""
    angle = np.arctan2(z.imag, z.real) / 3
    size = np.cbrt(np.abs(z))
    out = np.empty_like(z)
    out.real = size * np.cos(angle)
    out.imag = size * np.sin(angle)
    return out


def _cubic_root_largest(A: np.ndarray, B: np.ndarray, C: np.ndarray) -> np.ndarray:
    """Root of largest magnitude of U^3 + A U^2 + B U + C (Cardano)."""
    shift = A / 3
    P = B - A * shift
    Q = (2 * shift * shift - B) * shift + C
    disc = _sqrt(0.25 * Q * Q + P * P * P / 27)
    plus, minus = disc - 0.5 * Q, -disc - 0.5 * Q
    u = _cbrt(np.where(np.abs(plus) >= np.abs(minus), plus, minus))
    zero = u == 0
    with np.errstate(invalid="ignore", divide="ignore"):
        v = np.where(zero, 0, P / (3 * np.where(zero, 1, u)))
    best = u - v - shift
    size = np.abs(best)
    for w in _UNITY3[1:]:
        root = u * w - v * w.conjugate() - shift
        r_size = np.abs(root)
        larger = r_size > size
        best = np.where(larger, root, best)
        size = np.where(larger, r_size, size)
    return best


def _stable_pair(s: np.ndarray, d: np.ndarray, product: np.ndarray) -> tuple:
    """(s + d) / 2 and (s - d) / 2 as the larger one and product / larger.

    The larger one is zero only where s is (the biquadratic case, solved apart).
    """
    sign = np.where((s.real * d.real + s.imag * d.imag) >= 0, 1.0, -1.0)
    big = 0.5 * (s + sign * d)
    with np.errstate(invalid="ignore", divide="ignore"):
        return big, product / big


def _quartic_ferrari(c: np.ndarray) -> np.ndarray:
    """Roots of monic quartics x^4 + c1 x^3 + c2 x^2 + c3 x + c4; c has shape (4, N).

    Returns shape (4, N). The depressed quartic y^4 + p y^2 + q y + r (x = y - c1/4)
    factors as (y^2 + s y + t)(y^2 - s y + v) with U = s^2 the largest root of Descartes'
    resolvent U^3 + 2 p U^2 + (p^2 - 4 r) U - q^2.
    """
    a, b, cc, d = c
    a2 = a * a
    p = b - 0.375 * a2
    q = cc - 0.5 * a * (b - 0.25 * a2)
    r = d - 0.25 * a * (cc - 0.25 * a * (b - 0.1875 * a2))
    U = _cubic_root_largest(2 * p, p * p - 4 * r, -q * q)
    s = _sqrt(U)
    degenerate = np.abs(s) <= 1e-300
    half_q_s = 0.5 * q / np.where(degenerate, 1.0, s)
    mean = 0.5 * (p + U)
    t, v = mean - half_q_s, mean + half_q_s
    y1, y2 = _stable_pair(-s, _sqrt(U - 4 * t), t)
    y3, y4 = _stable_pair(s, _sqrt(U - 4 * v), v)
    y = np.stack([y1, y2, y3, y4])
    # biquadratic (q = 0 and U = 0): y^2 = (-p +- sqrt(p^2 - 4 r)) / 2
    if np.any(degenerate):
        z = np.sqrt(p * p - 4 * r)
        z1, z2 = np.sqrt(0.5 * (z - p)), np.sqrt(-0.5 * (z + p))
        y = np.where(degenerate, np.stack([z1, -z1, z2, -z2]), y)
    return y - 0.25 * a


def _value_and_slope(c: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """p(x) and p'(x) of monic polynomials, coefficients c (n, N) below the leading 1."""
    p = x + c[0]
    dp = np.ones_like(x)
    for k in range(1, c.shape[0]):
        dp = dp * x + p
        p = p * x + c[k]
    return p, dp


def _value(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """p(x) of monic polynomials, coefficients c (n, N) below the leading 1."""
    p = x + c[0]
    for k in range(1, c.shape[0]):
        p = p * x + c[k]
    return p


def _bound(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """sum |c_k| |x|^k (c_0 = 1), the scale of the backward error."""
    ax, ac = np.abs(x), np.abs(c)
    b = ax + ac[0]
    for k in range(1, c.shape[0]):
        b = b * ax + ac[k]
    return b


def _companion_roots(c: np.ndarray) -> np.ndarray:
    """Roots (N, n) of monic polynomials, coefficients c (N, n) below the leading 1, as
    eigenvalues of their companion matrices."""
    n = c.shape[1]
    comp = np.zeros((c.shape[0], n, n), dtype=complex)
    comp[:, 0, :] = -c
    comp[:, np.arange(1, n), np.arange(n - 1)] = 1.0
    return np.linalg.eigvals(comp)


def _quartic_roots(c: np.ndarray, rtol: float, newton_steps: int) -> np.ndarray:
    """Roots (4, N) of monic quartics c (4, N): closed form, Newton, companion fallback."""
    x = _quartic_ferrari(c)
    p = None
    for _ in range(newton_steps):
        p, dp = _value_and_slope(c, x)
        with np.errstate(invalid="ignore", divide="ignore"):
            x_new = x - p / dp
            p_new = _value(c, x_new)
            better = np.abs(p_new) < np.abs(p)      # False where p' = 0 made x_new NaN
        x = np.where(better, x_new, x)
        p = np.where(better, p_new, p)
    if p is None:
        p = _value(c, x)
    bad = ~np.all(np.isfinite(x) & (np.abs(p) <= rtol * _bound(c, x)), axis=0)
    if np.any(bad):
        x[:, bad] = _companion_roots(c[:, bad].T).T
    return x


def monic_roots(coeffs: np.ndarray, rtol: float = 1e-10,
                newton_steps: int = 1) -> np.ndarray:
    """Roots of a batch of monic polynomials x^n + c_1 x^(n-1) + ... + c_n, by rows.

    Parameters
    ----------
    coeffs : array_like, shape (n, N)
        Rows c_1 ... c_n (real or complex) of N monic polynomials.
    rtol : float
        Largest accepted backward error |p(r)| / sum |c_k| |r|^k of a root (quartics).
    newton_steps : int
        Newton polishing steps after the closed form (quartics only).

    Returns
    -------
    ndarray, shape (n, N), complex
        The roots of each polynomial (a column), in no particular order.
    """
    c = np.asarray(coeffs, dtype=complex)
    if c.shape[0] != 4:
        return _companion_roots(c.T).T
    x = np.empty(c.shape, dtype=complex)
    for start in range(0, c.shape[1], BLOCK_SIZE):
        block = slice(start, start + BLOCK_SIZE)
        x[:, block] = _quartic_roots(c[:, block], rtol, newton_steps)
    return x


def polynomial_roots(coeffs: np.ndarray, rtol: float = 1e-10,
                     newton_steps: int = 1) -> np.ndarray:
    """Roots of a batch of polynomials with real or complex coefficients.

    Parameters
    ----------
    coeffs : array_like, shape (N, n + 1)
        Coefficients, highest power first (as ``numpy.roots``); the leading one non-zero.
    rtol : float
        Largest accepted backward error |p(r)| / sum |c_k| |r|^k of a root (quartics).
    newton_steps : int
        Newton polishing steps after the closed form (quartics only).

    Returns
    -------
    ndarray, shape (N, n), complex
        The roots, in no particular order.
    """
    c = np.atleast_2d(np.asarray(coeffs, dtype=complex))
    monic = (c[:, 1:] / c[:, :1]).T
    return monic_roots(np.ascontiguousarray(monic), rtol, newton_steps).T


def damping_ratio(eigenvalues: np.ndarray) -> np.ndarray:
    """Damping ratio zeta = -Re(s)/|s| of eigenvalues s [-].

    A zero eigenvalue (a free, neutrally stable motion) has zeta = 0.
    """
    s = np.asarray(eigenvalues)
    mag = np.abs(s)
    return -s.real / np.where(mag > 0, mag, 1.0)
