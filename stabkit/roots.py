"""Roots of many polynomials at once: the kernel of iso-damping maps.

A map needs the roots of one quartic per grid point (the whirl-coordinate characteristic
polynomial of the rotor-film-bush-support model). LAPACK's eigenvalue routine costs about
15 us per 4x4 complex matrix; Ferrari's closed form evaluated with numpy on arrays, in
blocks of a few thousand polynomials whose temporaries stay in the CPU cache (most of them
updated in place), costs about 0.35 us per point. Closed forms lose accuracy near multiple
roots, so every root is polished by Newton's method and checked by its backward error; the
few points that fail the check are recomputed from the companion matrix with
``numpy.linalg.eigvals``.

References
----------
.. [1] L. Ferrari's method, e.g. M. Abramowitz, I. A. Stegun, Handbook of Mathematical
   Functions (1964), 3.8.3.
"""

from __future__ import annotations

import numpy as np

__all__ = ["BLOCK_SIZE", "damping_ratio", "monic_roots", "polynomial_roots"]

#: Polynomials per block of the closed form: the temporaries of a block stay in the CPU
#: cache.
BLOCK_SIZE = 4096

_HALF_ROOT3 = 0.5 * np.sqrt(3.0)


def _sqrt(z: np.ndarray) -> np.ndarray:
    """A square root of complex z from real operations, free of cancellation.

    With m = sqrt((|z| + |Re z|) / 2) and n = Im z / (2 m), m + i n squares to z where
    Re z >= 0 and n + i m where Re z < 0: the principal root up to its sign, about twice
    as fast as ``numpy.sqrt`` on complex arrays. Cardano's and Ferrari's formulas
    use a square root with both signs, so either sign serves.
    """
    x, y = z.real, z.imag
    m = np.abs(z)
    m += np.abs(x)
    m *= 0.5
    np.sqrt(m, out=m)
    n = 0.5 * y
    n /= np.maximum(m, np.finfo(float).tiny)     # m = 0 only where z = 0 (and y = 0)
    right = x >= 0
    out = np.empty_like(z)
    out.real = np.where(right, m, n)
    out.imag = np.where(right, n, m)
    return out


def _cbrt(z: np.ndarray) -> np.ndarray:
    """Principal cube root of complex z, |z|^(1/3) exp(i arg(z) / 3), about four times as
    fast as ``z ** (1 / 3)``."""
    angle = np.arctan2(z.imag, z.real)
    angle /= 3
    size = np.cbrt(np.abs(z))
    out = np.empty_like(z)
    out.real = size * np.cos(angle)
    out.imag = size * np.sin(angle)
    return out


def _away(s: np.ndarray, d: np.ndarray) -> np.ndarray:
    """s + d or s - d, whichever is larger in magnitude."""
    return np.where(s.real * d.real + s.imag * d.imag < 0, s - d, s + d)


def _resolvent_root(p: np.ndarray, q: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Root of largest magnitude of Descartes' resolvent U^3 + 2p U^2 + (p^2 - 4r) U - q^2.

    Cardano: U = w - shift with shift = 2p/3 and w^3 + P w + Q = 0, P = -p^2/3 - 4r,
    Q = shift (4r - p^2/9) - q^2. With u^3 = -Q/2 +- sqrt(Q^2/4 + P^3/27) (the sign of the
    larger magnitude) and v = P / (3u), the three roots are w = u - v and
    w = -(u - v)/2 +- i sqrt(3)/2 (u + v).
    """
    shift = (2.0 / 3.0) * p
    p2 = p * p
    four_r = 4.0 * r
    P = (-1.0 / 3.0) * p2
    P -= four_r
    Q = four_r - p2 / 9.0
    Q *= shift
    Q -= q * q
    disc = _sqrt(0.25 * (Q * Q) + (P * P) * (P / 27.0))
    Q *= -0.5
    u = _cbrt(_away(Q, disc))
    v = np.zeros_like(u)
    np.divide(P, 3.0 * u, out=v, where=u != 0)    # u = 0 only where P = Q = 0
    diff = u - v
    total = u
    total += v
    half = -0.5 * diff
    half -= shift
    diff -= shift                                 # the root u - v
    rotated = np.empty_like(total)                # i sqrt(3)/2 (u + v)
    rotated.real = -_HALF_ROOT3 * total.imag
    rotated.imag = _HALF_ROOT3 * total.real
    other = _away(half, rotated)                  # the larger of the other two
    np.copyto(diff, other, where=np.abs(other) > np.abs(diff))
    return diff


def _quartic_ferrari(c: np.ndarray) -> np.ndarray:
    """Roots of monic quartics x^4 + c1 x^3 + c2 x^2 + c3 x + c4; c has shape (4, N).

    Returns shape (4, N). The depressed quartic y^4 + p y^2 + q y + r (x = y - c1/4)
    factors as (y^2 + s y + t)(y^2 - s y + v) with U = s^2 the largest root of Descartes'
    resolvent; each quadratic gives its larger root (y = (-+s +- sqrt(U - 4t))/2, the sign
    away from cancellation) and the other one as t / y or v / y.
    """
    a, b, cc, d = c
    # with a4 = a/4: p = b - 6 a4^2, q = cc - 2 a4 (b - 4 a4^2),
    # r = d - a4 (cc - a4 (b - 3 a4^2))
    a4 = 0.25 * a
    a42 = a4 * a4
    p = b - 6.0 * a42
    q = b - 4.0 * a42
    q *= a4
    q *= -2.0
    q += cc
    r = b - 3.0 * a42
    r *= a4
    np.subtract(cc, r, out=r)
    r *= a4
    np.subtract(d, r, out=r)
    U = _resolvent_root(p, q, r)
    s = _sqrt(U)
    degenerate = s == 0
    with np.errstate(invalid="ignore", divide="ignore"):
        half_q_s = 0.5 * q
        half_q_s /= s
        t = p + U
        t *= 0.5
        v = t + half_q_s
        t -= half_q_s
        x = np.empty((4,) + a.shape, dtype=complex)
        for i, (sign, product) in enumerate(((-1.0, t), (1.0, v))):
            d2 = -4.0 * product
            d2 += U
            big = _away(sign * s, _sqrt(d2))
            big *= 0.5
            np.divide(product, big, out=x[2 * i + 1])
            x[2 * i] = big
    # biquadratic (q = 0 and U = 0): y^2 = (-p +- sqrt(p^2 - 4 r)) / 2
    if np.any(degenerate):
        pd, rd = p[degenerate], r[degenerate]
        z = np.sqrt(pd * pd - 4 * rd)
        z1, z2 = np.sqrt(0.5 * (z - pd)), np.sqrt(-0.5 * (z + pd))
        x[:, degenerate] = np.stack([z1, -z1, z2, -z2])
    x -= a4
    return x


def _value_and_slope(c: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """p(x) and p'(x) of monic polynomials, coefficients c (n, N) below the leading 1."""
    p = x + c[0]
    dp = x + p
    p *= x
    p += c[1]
    for k in range(2, c.shape[0]):
        dp *= x
        dp += p
        p *= x
        p += c[k]
    return p, dp


def _value(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """p(x) of monic polynomials, coefficients c (n, N) below the leading 1."""
    p = x + c[0]
    for k in range(1, c.shape[0]):
        p *= x
        p += c[k]
    return p


def _bound(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """sum |c_k| |x|^k (c_0 = 1), the scale of the backward error."""
    ac = np.abs(c)
    b = np.abs(x)
    ax = b.copy()
    b += ac[0]
    for k in range(1, c.shape[0]):
        b *= ax
        b += ac[k]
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
    """Roots (4, N) of monic quartics c (4, N): closed form, Newton, companion fallback.

    A Newton step is kept only where it reduces |p(x)|.
    """
    x = _quartic_ferrari(c)
    size = None                                      # |p(x)|
    for _ in range(newton_steps):
        p, step = _value_and_slope(c, x)
        with np.errstate(invalid="ignore", divide="ignore"):
            np.divide(p, step, out=step)
            x_new = np.subtract(x, step, out=step)
            size_new = np.abs(_value(c, x_new))
            size = np.abs(p)
            better = size_new < size                 # False where p' = 0 made x_new NaN
        x = np.where(better, x_new, x)
        size = np.fmin(size_new, size)               # |p(x)| wherever x is finite
    if size is None:
        size = np.abs(_value(c, x))
    bound = _bound(c, x)
    with np.errstate(invalid="ignore"):
        good = size <= rtol * bound
    good &= np.isfinite(bound)
    bad = ~np.all(good, axis=0)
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
