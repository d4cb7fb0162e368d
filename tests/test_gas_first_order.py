"""First-order (centred, eps -> 0) gas journal bearing against independent solutions.

The closed form (stabkit.film.gas_first_order.first_order_gas_bearing) reduces the linearised
compressible Reynolds equation to one ODE in zeta per circumferential harmonic and solves
it with cosh. The checks here do not use that reduction:

(a) the linearised equation solved on a (theta, zeta) finite-difference grid in the
    inertial frame with complex arithmetic, for journal motions along x and along y, forces
    integrated with cos(theta), sin(theta), Richardson-extrapolated over three grids; at
    s = 0 the damping comes from the derivative system dA/ds (no division by s);
(b) the *nonlinear* isothermal Reynolds equation, steady in a frame turning with a
    circular whirl orbit of radius 1e-4 c (forward whirl: effective bearing number
    Lambda (1 - 2 s); backward: Lambda (1 + 2 s)), solved by chord iterations on the same
    kind of grid: this checks the linearisation and the factor 2 Lambda d/dtau;
(c) the ODE of one harmonic by scipy's solve_bvp, against the pressure of the closed form,
    and the force integrated from that pressure by quadrature;
(d) the incompressible limit Lambda -> 0 against the full-film short bearing, derived here
    by quadrature from p = -(3 mu / h^3)(L^2/4 - z^2)(omega dh/dtheta + 2 dh/dt), and
    against the full Sommerfeld long bearing of stabkit.film.long_bearing.long_bearing
    (itself checked against Lund's published closed forms in test_closed_form.py);
(e) limits, identities (half-frequency whirl, forward = backward shifted by one), the s -> 0
    continuity, isotropy, vectorisation, dimensional form and input errors; the gases.
"""

import dataclasses

import numpy as np
import pytest
import scipy.fft as sfft
import scipy.sparse as sp
from scipy.integrate import solve_bvp
from scipy.optimize import brentq
from scipy.sparse.linalg import splu

from stabkit.errors import InputError
from stabkit.film.gas_first_order import GasBearingFirstOrder, first_order_gas_bearing
from stabkit.film.long_bearing import long_bearing
from stabkit.film.coefficients import FilmCoefficients
from stabkit.fluids import Gas

PI = np.pi


# ----------------------------------------------------------------------------- FD solvers

def _grid(n_theta, n_zeta, ell):
    """Periodic theta nodes, interior zeta nodes on [-ell, ell], steps."""
    ht = 2 * PI / n_theta
    hz = 2 * ell / n_zeta
    return ht * np.arange(n_theta), -ell + hz * np.arange(1, n_zeta), ht, hz


def _operators(n_theta, n_zeta, ell):
    """Sparse D2_theta, D1_theta (periodic, central) and D2_zeta (Dirichlet), 2-D."""
    theta, zeta, ht, hz = _grid(n_theta, n_zeta, ell)
    e = np.ones(n_theta)
    d2t = sp.diags([e[:-1], -2 * e, e[:-1]], [-1, 0, 1], format="lil")
    d1t = sp.diags([-e[:-1], e[:-1]], [-1, 1], format="lil")
    d2t[0, -1] = d2t[-1, 0] = 1.0
    d1t[0, -1], d1t[-1, 0] = -1.0, 1.0
    f = np.ones(zeta.size)
    d2z = sp.diags([f[:-1], -2 * f, f[:-1]], [-1, 0, 1])
    It, Iz = sp.identity(theta.size), sp.identity(zeta.size)
    return (sp.kron(d2t.tocsr() / ht**2, Iz), sp.kron(d1t.tocsr() / (2 * ht), Iz),
            sp.kron(It, d2z / hz**2))


def _fast_solve(lam, sigma, rhs, ht, hz):
    """Solve (D2_theta + D2_zeta - lam D1_theta + sigma) p = rhs on the grid, exactly.

    The periodic central differences in theta are diagonalised by the DFT, the Dirichlet
    second difference in zeta by the type-I sine transform (a fast Poisson solver); the
    discrete system is the one the sparse operators of :func:`_operators` assemble (checked
    in test_fast_solver_is_the_sparse_solve).
    """
    nt, nz = rhs.shape
    k = np.fft.fftfreq(nt, 1.0 / nt)
    m = np.arange(1, nz + 1)
    lt = (2 * np.cos(k * ht) - 2) / ht**2 - lam * 1j * np.sin(k * ht) / ht
    lz = (2 * np.cos(PI * m / (nz + 1)) - 2) / hz**2
    r = sfft.dst(np.fft.fft(rhs, axis=0), type=1, axis=1)
    return np.fft.ifft(sfft.idst(r / (lt[:, None] + lz[None, :] + sigma), type=1, axis=1),
                       axis=0)


def _force(p, theta, ht, hz, ell):
    """(F_x, F_y) / (p_a R L) = -(1 / 2 l) int int p (cos, sin) dtheta dzeta (trapezoid)."""
    w = ht * hz / (2 * ell)
    return -w * np.array([np.sum(np.cos(theta)[:, None] * p),
                          np.sum(np.sin(theta)[:, None] * p)])


def fd_linear(lam, ell, s, n_theta, n_zeta):
    """K_bar, C_bar from the linearised equation on one (theta, zeta) grid.

    A p = b with A = D2_theta + D2_zeta - Lambda D1_theta - 2 i Lambda s,
    b = Lambda D1_theta h + 2 i Lambda s h, h = -(X cos(theta) + Y sin(theta)), for
    (X, Y) = (1, 0) and (0, 1); Z_bar = -F. C_bar = Im(Z_bar)/s, or at s = 0 Im(dZ/ds)
    from A p' = 2 i Lambda (h + p) (dA/ds = -2 i Lambda, db/ds = 2 i Lambda h).
    """
    theta, zeta, ht, hz = _grid(n_theta, n_zeta, ell)
    Z = np.zeros((2, 2), complex)
    dZ = np.zeros((2, 2), complex)
    for col, shape in enumerate((np.cos(theta), np.sin(theta))):
        h = -np.repeat(shape[:, None], zeta.size, axis=1).astype(complex)
        d1h = (np.roll(h, -1, 0) - np.roll(h, 1, 0)) / (2 * ht)
        p = _fast_solve(lam, -2j * lam * s, lam * d1h + 2j * lam * s * h, ht, hz)
        Z[:, col] = -_force(p, theta, ht, hz, ell)
        if s == 0:
            dp = _fast_solve(lam, 0.0, 2j * lam * (h + p), ht, hz)
            dZ[:, col] = -_force(dp, theta, ht, hz, ell)
    C = dZ.imag if s == 0 else Z.imag / s
    return Z.real, C


def fd_nonlinear_static(lam_eff, ell, eps, n_theta, n_zeta):
    """Nonlinear steady film with the journal at (eps c, 0): (F_x + i F_y) / (p_a R L).

    0.5 d/dtheta(H^3 d(P^2)/dtheta) + 0.5 H^3 d2(P^2)/dzeta^2 - Lambda d(PH)/dtheta = 0,
    H = 1 - eps cos(theta), P = 1 at the ends; unknown p = P - 1, face values of H^3 exact,
    conservative differences, chord iterations with the operator at P = 1, H = 1.
    """
    theta, zeta, ht, hz = _grid(n_theta, n_zeta, ell)
    H = 1 - eps * np.cos(theta)
    Hf3 = (1 - eps * np.cos(theta + ht / 2)) ** 3          # face i + 1/2

    def residual(p):
        q = p + 0.5 * p * p                                # (P^2 - 1) / 2
        flux = Hf3[:, None] * (np.roll(q, -1, 0) - q) / ht
        r = (flux - np.roll(flux, 1, 0)) / ht
        qz = np.pad(q, ((0, 0), (1, 1)))                   # q = 0 at the ends
        r += (H**3)[:, None] * (qz[:, 2:] - 2 * q + qz[:, :-2]) / hz**2
        ph = (1 + p) * H[:, None]
        r -= lam_eff * (np.roll(ph, -1, 0) - np.roll(ph, 1, 0)) / (2 * ht)
        return r

    p = np.zeros((theta.size, zeta.size))
    for _ in range(60):
        dp = _fast_solve(lam_eff, 0.0, residual(p), ht, hz).real
        p = p - dp
        if np.abs(dp).max() <= 1e-12 * max(np.abs(p).max(), 1e-300):
            break
    else:
        raise AssertionError("chord iterations did not converge")
    fx, fy = _force(p, theta, ht, hz, ell)
    return fx + 1j * fy


def richardson(values):
    """Two Richardson steps for h^2, h^4 error terms (grids n, 2n, 4n)."""
    v1, v2, v3 = (np.asarray(v) for v in values)
    r1, r2 = (4 * v2 - v1) / 3, (4 * v3 - v2) / 3
    return (16 * r2 - r1) / 15


def _rel(a, b):
    return np.abs(np.asarray(a) - np.asarray(b)).max() / np.abs(np.asarray(b)).max()


# ----------------------------------------------------------------------------- (a) 2-D FD

CASES = [
    # (Lambda, L/D, s)
    (0.1, 1.0, 0.0),
    (1.0, 1.0, 0.0),
    (1.0, 0.5, 0.5),
    (5.0, 1.0, 0.25),
    (5.0, 0.5, 1.0),
    (20.0, 1.0, 0.5),
    (20.0, 0.5, 0.0),
    (2.0, 1.5, 1.7),
]


@pytest.mark.parametrize("lam, ell, s", CASES)
def test_closed_form_matches_2d_linear_fd(lam, ell, s):
    n = (64, 128, 256)
    sols = [fd_linear(lam, ell, s, m, m) for m in n]
    K = richardson([k for k, _ in sols])
    C = richardson([c for _, c in sols])
    g = first_order_gas_bearing(lam, ell, s)
    assert _rel(K, g.K) < 1e-7, (K, g.K)
    assert _rel(C, g.C) < 1e-7, (C, g.C)
    # the FD matrices are isotropic too (x and y motions solved separately)
    assert abs(K[0, 0] - K[1, 1]) < 1e-6 * np.abs(K).max()
    assert abs(K[0, 1] + K[1, 0]) < 1e-6 * np.abs(K).max()


def test_fast_solver_is_the_sparse_solve():
    """The FFT / sine-transform solver against a sparse LU of the assembled 2-D system."""
    lam, ell, s, n = 7.0, 0.8, 0.3, 24
    _, _, ht, hz = _grid(n, n, ell)
    D2t, D1t, D2z = _operators(n, n, ell)
    A = (D2t + D2z - lam * D1t - 2j * lam * s * sp.identity(D2t.shape[0])).tocsc()
    rng = np.random.default_rng(1)
    rhs = rng.standard_normal((n, n - 1)) + 1j * rng.standard_normal((n, n - 1))
    p_lu = splu(A).solve(rhs.ravel()).reshape(n, n - 1)
    p_fft = _fast_solve(lam, -2j * lam * s, rhs, ht, hz)
    assert np.allclose(p_fft, p_lu, rtol=0, atol=1e-12 * np.abs(p_lu).max())


# ----------------------------------------------------------------------------- (b) nonlinear

@pytest.mark.parametrize("lam, ell, s", [(1.0, 1.0, 0.3), (5.0, 0.5, 0.75),
                                         (20.0, 1.0, 0.5), (3.0, 1.0, 0.0)])
def test_closed_form_matches_nonlinear_whirl_orbit(lam, ell, s):
    eps = 1e-4
    n = (64, 128, 256)
    fwd = richardson([fd_nonlinear_static(lam * (1 - 2 * s), ell, eps, m, m) for m in n])
    bwd = richardson([fd_nonlinear_static(lam * (1 + 2 * s), ell, eps, m, m) for m in n])
    Zf = -fwd / eps                      # f_x + i f_y = -Z_f (x + i y), forward orbit
    Zb = -np.conj(bwd) / eps             # f_x - i f_y = -Z_b (x - i y), backward orbit
    g = first_order_gas_bearing(lam, ell, s)
    scale = max(abs(g.forward_impedance), abs(g.backward_impedance))
    assert abs(Zf - g.forward_impedance) < 1e-7 * scale
    assert abs(Zb - g.backward_impedance) < 1e-7 * scale
    zd, zc = (Zf + Zb) / 2, (Zb - Zf) / 2j
    assert abs(zd.real - g.k_direct) < 1e-7 * scale
    assert abs(zc.real - g.k_cross) < 1e-7 * scale
    if s > 0:
        assert abs(zd.imag / s - g.c_direct) < 1e-7 * scale / s
        assert abs(zc.imag / s - g.c_cross) < 1e-7 * scale / s


# ----------------------------------------------------------------------------- (c) 1-D ODE

@pytest.mark.parametrize("lam, ell, s", [(2.0, 1.0, 0.3), (20.0, 0.5, 1.0)])
def test_pressure_matches_harmonic_bvp_and_force(lam, ell, s):
    g = first_order_gas_bearing(lam, ell, s)
    zeta = np.linspace(-ell, ell, 201)
    for n in (1, -1):
        a = lam * (n + 2 * s)

        def fun(z, y, a=a):              # g = y0 + i y1, g'' = (1 + i a) g - i a  (A_n = 1)
            g_re, g_im, d_re, d_im = y
            return np.vstack([d_re, d_im, g_re - a * g_im, g_im + a * g_re - a])

        def bc(ya, yb):
            return np.array([ya[0], ya[1], yb[0], yb[1]])

        zz = np.linspace(-ell, ell, 401)
        sol = solve_bvp(fun, bc, zz, np.zeros((4, zz.size)), tol=1e-9, max_nodes=100000)
        assert sol.success, sol.message
        ref = sol.sol(zeta)
        # pressure() for a displacement with A_n = 1, A_-n = 0: (X, Y) = (1, i n)
        p = g.pressure(0.0, zeta, (1.0, 1j * n))
        assert np.allclose(p, ref[0] + 1j * ref[1], rtol=0, atol=1e-7)
    # force from the pressure field by quadrature reproduces Z = K + i s C
    th = np.linspace(0, 2 * PI, 128, endpoint=False)
    x_gl, w_gl = np.polynomial.legendre.leggauss(80)
    z, wz = ell * x_gl, ell * w_gl
    Z = np.zeros((2, 2), complex)
    for col, disp in enumerate(((1.0, 0.0), (0.0, 1.0))):
        p = g.pressure(th[:, None], z[None, :], disp)
        w = (2 * PI / th.size) * wz[None, :] / (2 * ell)
        Z[:, col] = [np.sum(p * np.cos(th)[:, None] * w), np.sum(p * np.sin(th)[:, None] * w)]
    assert np.allclose(Z, g.impedance, rtol=0, atol=1e-10 * np.abs(g.impedance).max())


# ----------------------------------------------------------------------------- (d) Lambda -> 0

def short_full_film_reference():
    """Full 2 pi film short bearing at eps -> 0, by quadrature, inertial frame.

    p = -(3 mu / h^3)(L^2/4 - z^2)(omega dh/dtheta + 2 dh/dt), h = c - x cos - y sin;
    f = -R int int p (cos, sin) dtheta dz. Returns K c^3 / (mu omega R L^3) and
    C c^3 / (mu R L^3).
    """
    th = np.linspace(0, 2 * PI, 256, endpoint=False)
    wt = 2 * PI / th.size
    axial = 1.0 / 6.0                          # int (L^2/4 - z^2) dz / L^3
    K = np.zeros((2, 2))
    C = np.zeros((2, 2))
    for col in range(2):
        dh_dq = -(np.cos(th) if col == 0 else np.sin(th))       # dh / dq_col (c = 1)
        dhth_dq = np.sin(th) if col == 0 else -np.cos(th)      # d(dh/dtheta) / dq_col
        p_disp = -3 * axial * dhth_dq                          # per unit q, omega = 1
        p_vel = -3 * axial * 2 * dh_dq                         # per unit q_dot
        for row, trig in enumerate((np.cos(th), np.sin(th))):
            K[row, col] = np.sum(p_disp * trig) * wt          # f = -K q  =>  K = +int
            C[row, col] = np.sum(p_vel * trig) * wt
    return K, C


def test_incompressible_limit_is_full_film_short_bearing():
    Ks, Cs = short_full_film_reference()
    assert np.allclose(Ks, [[0, PI / 2], [-PI / 2, 0]], atol=1e-12)
    assert np.allclose(Cs, PI * np.eye(2), atol=1e-12)
    lam, ld = 1e-6, 1e-3
    g = first_order_gas_bearing(lam, ld, [0.0, 0.5, 2.0])
    # K c^3 / (mu omega R L^3) = (K_bar / Lambda) * 6 (R/L)^2 = 1.5 (K_bar / Lambda) / (L/D)^2
    factor = 1.5 / (lam * ld**2)
    for K, C in zip(g.K, g.C):
        assert np.allclose(K * factor, Ks, rtol=0, atol=2e-6 * PI)
        assert np.allclose(C * factor, Cs, rtol=0, atol=2e-6 * PI)


def test_incompressible_limit_is_full_sommerfeld_long_bearing():
    lb = long_bearing(1e-7, "full")
    fc = FilmCoefficients.from_load_frame(lb.K * lb.load, lb.C * lb.load, -PI / 2)
    # per unit length K' c^3 / (mu omega R^3) = 6 K_bar / Lambda, likewise C
    lam = 1e-7
    g = first_order_gas_bearing(lam, 1e8, 0.4)
    assert np.allclose(6 * g.K / lam, fc.K, rtol=0, atol=1e-5 * 6 * PI)
    assert np.allclose(6 * g.C / lam, fc.C, rtol=0, atol=1e-5 * 12 * PI)


@pytest.mark.parametrize("ld", [0.25, 1.0, 3.0])
def test_incompressible_limit_finite_bearing(ld):
    lam = 1e-6
    t0 = 1 - np.tanh(ld) / ld
    g = first_order_gas_bearing(lam, ld, np.array([0.0, 0.3, 1.0, 5.0]))
    assert np.allclose(g.k_cross / lam, PI * t0, rtol=1e-8)
    assert np.allclose(g.c_direct / lam, 2 * PI * t0, rtol=1e-8)
    assert np.all(np.abs(g.k_direct) < 1e-3 * lam) and np.all(np.abs(g.c_cross) < 1e-3 * lam)
    # k_cross / (c_direct omega) = 1/2: the classical half-frequency whirl
    assert np.allclose(g.k_cross / g.c_direct, 0.5, rtol=1e-8)


# ----------------------------------------------------------------------------- (e) limits etc.

@pytest.mark.parametrize("ld", [0.5, 1.0])
def test_large_bearing_number_limit(ld):
    lam = np.array([1e4, 1e6, 1e8])
    g = first_order_gas_bearing(lam, ld, 0.3)
    # k_direct -> pi with the end boundary layer, 1 - Re 1/(alpha l), alpha ~ sqrt(i a)
    assert np.all(np.abs(g.k_direct - PI) < 2 * PI / (np.sqrt(lam) * ld))
    assert abs(g.k_direct[-1] - PI) < 1e-3
    for v in (g.k_cross, g.c_direct, g.c_cross):
        assert np.all(np.abs(v) < 5 / (np.sqrt(lam) * ld))
    assert np.all(np.diff(np.abs(g.c_direct)) < 0)


def test_stiffness_grows_and_damping_falls_with_compressibility():
    lam = np.geomspace(0.01, 1000, 60)
    g = first_order_gas_bearing(lam, 1.0, 1.0)
    assert np.all(np.diff(g.k_direct) > 0)
    assert g.c_direct[-1] < 0.05 * g.c_direct.max()


@pytest.mark.parametrize("lam, ld", [(0.1, 1.0), (1.0, 0.5), (5.0, 1.0), (20.0, 0.5),
                                     (300.0, 2.0)])
def test_half_frequency_whirl_carries_no_forward_pressure(lam, ld):
    g = first_order_gas_bearing(lam, ld, 0.5)
    assert g.forward_impedance == 0
    scale = abs(g.backward_impedance)
    assert abs(g.k_cross - 0.5 * g.c_direct) < 1e-13 * scale
    assert abs(g.k_direct + 0.5 * g.c_cross) < 1e-13 * scale
    # below 1/2 the forward effective damping is negative, above positive
    lo, hi = first_order_gas_bearing(lam, ld, [0.45, 0.55]).forward_impedance.imag
    assert lo < 0 < hi


def test_cross_stiffness_sign_change_moves_to_half_speed_at_high_lambda():
    s = np.linspace(0.5, 3.0, 2501)
    crossings = []
    for lam in (5.0, 20.0, 100.0):
        kc = first_order_gas_bearing(lam, 1.0, s).k_cross
        assert kc[0] > 0
        i = np.argmax(kc < 0)
        assert kc[i] < 0
        def k_cross(x, lam=lam):
            return float(first_order_gas_bearing(lam, 1.0, x).k_cross)

        crossings.append(brentq(k_cross, s[i - 1], s[i], xtol=1e-12))
    assert crossings[0] > crossings[1] > crossings[2] > 0.5
    assert crossings[2] < 0.502
    # and no crossing at all in the incompressible limit
    assert np.all(first_order_gas_bearing(1e-4, 1.0, np.linspace(0, 50, 101)).k_cross > 0)


def test_forward_whirl_is_backward_whirl_one_speed_lower():
    s = np.array([1.0, 1.3, 2.0, 4.5])
    a = first_order_gas_bearing(3.0, 0.8, s)
    b = first_order_gas_bearing(3.0, 0.8, s - 1)
    assert np.allclose(a.forward_impedance, b.backward_impedance, rtol=1e-13, atol=0)


def test_isotropy_and_shapes():
    lam = np.array([0.1, 1.0, 5.0, 20.0])
    s = np.array([[0.0], [0.5], [1.0]])
    g = first_order_gas_bearing(lam, 1.0, s)
    assert isinstance(g, GasBearingFirstOrder)
    assert g.K.shape == g.C.shape == (3, 4, 2, 2)
    assert g.k_direct.shape == (3, 4)
    for M, d, c in ((g.K, g.k_direct, g.k_cross), (g.C, g.c_direct, g.c_cross)):
        assert np.array_equal(M[..., 0, 0], M[..., 1, 1])
        assert np.array_equal(M[..., 0, 1], -M[..., 1, 0])
        assert np.array_equal(M[..., 0, 0], d) and np.array_equal(M[..., 0, 1], c)
    assert np.all(np.isreal(g.K)) and np.all(np.isreal(g.C))
    # elementwise equal to scalar calls
    for i in range(3):
        for j in range(4):
            one = first_order_gas_bearing(lam[j], 1.0, s[i, 0])
            assert np.allclose(one.K, g.K[i, j], rtol=1e-14, atol=0)
            assert np.allclose(one.C, g.C[i, j], rtol=1e-14, atol=0)
    # impedance and whirl impedances agree
    Z = g.impedance
    assert np.allclose(Z[..., 0, 0] - 1j * Z[..., 0, 1], g.forward_impedance)
    assert np.allclose(Z[..., 0, 0] + 1j * Z[..., 0, 1], g.backward_impedance)


@pytest.mark.parametrize("lam, ld", [(0.01, 1.0), (1.0, 0.5), (5.0, 1.0), (200.0, 2.0)])
def test_damping_continuous_at_zero_whirl(lam, ld):
    g0 = first_order_gas_bearing(lam, ld, 0.0)
    for s in (1e-12, 1e-8, 1e-5):
        g = first_order_gas_bearing(lam, ld, s)
        assert np.allclose(g.C, g0.C, rtol=0, atol=1e-8 * np.abs(g0.C).max())
    # C(s) - C(0) ~ s^2 (K and C are even in nu)
    d1 = np.abs(first_order_gas_bearing(lam, ld, 1e-3).C - g0.C).max()
    d2 = np.abs(first_order_gas_bearing(lam, ld, 2e-3).C - g0.C).max()
    assert 3.5 < d2 / d1 < 4.5
    # across the switch between the contour and the direct divided difference
    r = 0.5 * np.sqrt(lam**2 + 1)
    s_switch = 0.5 * r / (2 * lam)
    a, b = first_order_gas_bearing(lam, ld, s_switch * np.array([1 - 1e-9, 1 + 1e-9])).C
    assert np.allclose(a, b, rtol=0, atol=1e-9 * np.abs(a).max())


def test_film_coefficients_dimensional():
    air = Gas.air(300.0)
    R, c, pa, omega = 3e-3, 5e-6, 101325.0, 2 * PI * 500000 / 60
    lam = 6 * air.viscosity * omega * R**2 / (pa * c**2)
    g = first_order_gas_bearing(lam, 1.0, 0.5)
    fc = g.film_coefficients(pa, R, c, omega)
    L = 2 * R
    assert fc.is_isotropic
    assert fc.speed == omega and fc.whirl_freq == pytest.approx(0.5 * omega)
    assert fc.k_cross == pytest.approx(g.k_cross * pa * R * L / c, rel=1e-14)
    assert fc.c_direct == pytest.approx(g.c_direct * pa * R * L / (c * omega), rel=1e-14)
    with pytest.raises(InputError):
        first_order_gas_bearing(lam, 1.0, [0.0, 0.5]).film_coefficients(pa, R, c, omega)
    with pytest.raises(InputError):
        g.film_coefficients(-pa, R, c, omega)


def test_to_dict_and_plot():
    import json

    g = first_order_gas_bearing(2.0, 1.0, np.linspace(0, 2, 5))
    json.dumps(g.to_dict())
    axes = g.plot()
    assert len(axes) == 2
    import matplotlib.pyplot as plt

    _, given = plt.subplots(1, 2)
    assert g.plot(ax=given) is given
    assert all(len(a.get_lines()) == 3 for a in given)      # direct, cross and the zero line
    first_order_gas_bearing(np.geomspace(0.1, 100, 5), 1.0, 0.5).plot()
    with pytest.raises(InputError):
        first_order_gas_bearing([1.0, 2.0], 1.0, [[0.0], [1.0]]).plot()


@pytest.mark.parametrize("kwargs", [
    {"Lambda": 0.0, "L_over_D": 1.0, "whirl_ratio": 0.5},
    {"Lambda": -1.0, "L_over_D": 1.0, "whirl_ratio": 0.5},
    {"Lambda": np.nan, "L_over_D": 1.0, "whirl_ratio": 0.5},
    {"Lambda": [1.0, np.inf], "L_over_D": 1.0, "whirl_ratio": 0.5},
    {"Lambda": "fast", "L_over_D": 1.0, "whirl_ratio": 0.5},
    {"Lambda": [], "L_over_D": 1.0, "whirl_ratio": 0.5},
    {"Lambda": 1.0, "L_over_D": 0.0, "whirl_ratio": 0.5},
    {"Lambda": 1.0, "L_over_D": -0.5, "whirl_ratio": 0.5},
    {"Lambda": 1.0, "L_over_D": np.inf, "whirl_ratio": 0.5},
    {"Lambda": 1.0, "L_over_D": 1.0, "whirl_ratio": -0.1},
    {"Lambda": 1.0, "L_over_D": 1.0, "whirl_ratio": [0.0, np.nan]},
])
def test_input_errors(kwargs):
    with pytest.raises(InputError):
        first_order_gas_bearing(**kwargs)


def test_shape_mismatch_is_an_error():
    with pytest.raises(ValueError):
        first_order_gas_bearing([1.0, 2.0], 1.0, [0.0, 0.5, 1.0])


# ----------------------------------------------------------------------------- gases

def test_air_sutherland_us_standard_atmosphere():
    air = Gas.air()
    for T in (200.0, 288.15, 300.0, 500.0):
        assert air.viscosity_at(T) == pytest.approx(1.458e-6 * T**1.5 / (T + 110.4), rel=1e-12)
    # U.S. Standard Atmosphere 1976 sea level (formula value): 1.7894e-5 Pa s at 288.15 K
    assert air.viscosity_at(288.15) == pytest.approx(1.7894e-5, rel=1e-4)
    assert air.viscosity == pytest.approx(air.viscosity_at(293.15))
    assert Gas.air(350.0).viscosity == pytest.approx(air.viscosity_at(350.0))
    # reference correlation (Lemmon and Jacobsen 2004, via CoolProp 8.1): 1.8537e-5 at 300 K
    assert air.viscosity_at(300.0) == pytest.approx(1.8537e-5, rel=0.012)


def test_helium_sutherland_fit():
    he = Gas.helium()
    assert he.viscosity_at(273.15) == pytest.approx(1.8669e-5, rel=1e-12)
    # Arp, McCarty and Friend (1998), via CoolProp 8.1, 101325 Pa
    for T, mu in ((250.0, 1.76025e-5), (300.0, 1.99297e-5), (400.0, 2.42923e-5)):
        assert he.viscosity_at(T) == pytest.approx(mu, rel=0.006)
    assert he.viscosity_at(300.0) > Gas.air().viscosity_at(300.0)


def test_gas_from_viscosity_and_errors():
    g = Gas.from_viscosity(1.9e-5, name="nitrogen")
    assert g.viscosity == 1.9e-5 and g.viscosity_at(600.0) == 1.9e-5 and g.name == "nitrogen"
    for bad in (0.0, -1e-5, np.nan, np.inf, "x", True):
        with pytest.raises(InputError):
            Gas.from_viscosity(bad)
    for bad in (0.0, -10.0, np.nan):
        with pytest.raises(InputError):
            Gas.air().viscosity_at(bad)
        with pytest.raises(InputError):
            Gas.air(bad)
        with pytest.raises(InputError):
            Gas("x", 1.8e-5, 273.15, bad)
        with pytest.raises(InputError):
            Gas("x", 1.8e-5, bad, 110.0)
    with pytest.raises(InputError):
        Gas(3, 1.8e-5)
    with pytest.raises(dataclasses.FrozenInstanceError):
        Gas.air().temperature = 400.0
