"""Closed-form film solutions (stabkit.film: short_bearing, long_bearing, petroff,
flow_regime) against independent references.

Two independent checks of the short-bearing coefficients: (a) Lund's closed forms as widely
reproduced (Childs 1993; San Andres, Notes 7; ROSS, ross/fluid_flow/fluid_flow_coefficients.py
in its 4 h0 = A0 form), written in their own frame (x ahead of the load, y opposite to it);
(b) finite differences of the film force integrated by quadrature over the moving pi film
(handbook eq. 31), written here in inertial coordinates without the (r, t) derivation of the
module. The long-bearing films are checked the same way.
"""

import json
import warnings

import numpy as np
import pytest
from scipy.optimize import brentq

from stabkit.errors import InputError
from stabkit.film.flow_regime import (
    TAYLOR_CRITICAL,
    TURBULENT_REYNOLDS,
    FlowRegimeWarning,
    laminar_check,
    reynolds_number,
    taylor_number,
    turbulence_factors,
)
from stabkit.film.long_bearing import long_bearing
from stabkit.film.petroff import petroff_friction
from stabkit.film.short_bearing import short_bearing
from stabkit.stability import rigid_rotor_threshold

PI = np.pi
X_GL, W_GL = np.polynomial.legendre.leggauss(200)


def gauss(a, b):
    """Gauss-Legendre nodes and weights on [a, b]."""
    return a + 0.5 * (b - a) * (X_GL + 1), 0.5 * (b - a) * W_GL


# ----------------------------------------------------------------------------- references

def lund_short_inertial(e):
    """Lund's short-bearing coefficients, Childs (1993) / San Andres Notes 7 form.

    Frame: y opposite to the load (load along -y), x ninety degrees ahead of the load in
    the direction of rotation, rotation from x to y; K c/W and C c omega/W.
    """
    A0 = 4 / (PI**2 + (16 - PI**2) * e**2) ** 1.5
    s = np.sqrt(1 - e**2)
    kxx = A0 * (2 * PI**2 + (16 - PI**2) * e**2)
    kxy = A0 * PI / 4 * (PI**2 - 2 * PI**2 * e**2 - (16 - PI**2) * e**4) / (e * s)
    kyx = -A0 * PI / 4 * (PI**2 + (32 + PI**2) * e**2 + (32 - 2 * PI**2) * e**4) / (e * s)
    kyy = A0 * (PI**2 + (32 + PI**2) * e**2 + (32 - 2 * PI**2) * e**4) / (1 - e**2)
    cxx = A0 * PI / 2 * s / e * (PI**2 + (2 * PI**2 - 16) * e**2)
    cxy = -A0 * (2 * PI**2 + (4 * PI**2 - 32) * e**2)
    cyy = A0 * PI / 2 * (PI**2 + (48 - 2 * PI**2) * e**2 + PI**2 * e**4) / (e * s)
    return np.array([[kxx, kxy], [kyx, kyy]]), np.array([[cxx, cxy], [cxy, cyy]])


def short_force(X, Y, Xd, Yd):
    """Short-bearing pi-film force on the journal, units mu omega R L^3 / c^2.

    Inertial theta from axis x towards y (the direction of rotation), H = 1 - X cos - Y sin,
    velocities in units of c omega. Integrating p = -(3 mu/h^3)(omega h_theta + 2 h_t)
    (L^2/4 - z^2) over z leaves g(theta) = H_theta + 2 H_t / omega = A sin - B cos, and the
    film is where g < 0 (p > 0): theta in (beta + pi, beta + 2 pi), beta = atan2(B, A).
    """
    A, B = X - 2 * Yd, Y + 2 * Xd
    beta = np.arctan2(B, A)
    th, w = gauss(beta + PI, beta + 2 * PI)
    H = 1 - X * np.cos(th) - Y * np.sin(th)
    g = A * np.sin(th) - B * np.cos(th)
    return 0.5 * np.array([np.sum(w * g / H**3 * np.cos(th)), np.sum(w * g / H**3 * np.sin(th))])


def long_force(X, Y, Xd, Yd, film):
    """Long-bearing force in units 6 mu omega R^3 / c^2 per unit length, inertial frame.

    H^3 P' = H - 2 (Xd sin - Yd cos) + A with P = 0 at the maximum film thickness;
    'full': P periodic; 'half': the same P kept while positive; 'reynolds': P = P' = 0 at
    rupture. With P = 0 at both film ends, F = (int P' sin, -int P' cos) by parts.
    """
    th_max = np.arctan2(Y, X) + PI

    def H(t):
        return 1 - X * np.cos(t) - Y * np.sin(t)

    def rhs(t):
        return H(t) - 2 * (Xd * np.sin(t) - Yd * np.cos(t))

    def integral(f, a, b):
        t, w = gauss(a, b)
        return np.sum(w * f(t))

    if film in ("full", "half"):
        A = -integral(lambda t: rhs(t) / H(t) ** 3, th_max, th_max + 2 * PI) / integral(
            lambda t: H(t) ** -3, th_max, th_max + 2 * PI)

        def dP(t):
            return (rhs(t) + A) / H(t) ** 3

        end = th_max + 2 * PI
        if film == "half":
            end = brentq(lambda b: integral(dP, th_max, b), th_max + PI - 0.3,
                         th_max + PI + 0.3, xtol=1e-15)
    else:
        def resid(b):
            A = -rhs(b)
            return integral(lambda t: (rhs(t) + A) / H(t) ** 3, th_max, b)

        end = brentq(resid, th_max + PI - 0.3, th_max + 2 * PI - 1e-9, xtol=1e-15)
        A = -rhs(end)

        def dP(t):
            return (rhs(t) + A) / H(t) ** 3
    return np.array([integral(lambda t: dP(t) * np.sin(t), th_max, end),
                     -integral(lambda t: dP(t) * np.cos(t), th_max, end)])


def fd_coefficients(force, e, h=1e-6):
    """Load-frame K c/W, C c omega/W, attitude and |F0| by central differences.

    The journal sits at (e, 0); the load is -F0; axis 1 along it, axis 2 rotated +90 deg.
    """
    F0 = force(e, 0.0, 0.0, 0.0)
    W = np.linalg.norm(F0)
    e1 = -F0 / W
    e2 = np.array([-e1[1], e1[0]])
    R = np.column_stack([e1, e2])
    J = np.zeros((2, 4))
    for k in range(4):
        d = np.zeros(4)
        d[k] = h
        J[:, k] = (force(*(np.array([e, 0, 0, 0]) + d)) -
                   force(*(np.array([e, 0, 0, 0]) - d))) / (2 * h)
    K, C = -J[:, :2] / W, -J[:, 2:] / W
    return R.T @ K @ R, R.T @ C @ R, np.arctan2(e2[0], e1[0]), W


def assert_matrix_close(actual, desired, rtol):
    """Entry-wise rtol, with an absolute floor of rtol * max|entry| for entries near zero."""
    np.testing.assert_allclose(actual, desired, rtol=rtol, atol=rtol * np.abs(desired).max())


# ----------------------------------------------------------------------------- short bearing

ECCS = [0.1, 0.3, 0.5, 0.7, 0.8]


@pytest.mark.parametrize("e", ECCS)
def test_short_coefficients_match_lund_closed_forms(e):
    """(a) Lund's closed forms, via the inertial frame with a gravity load (angle -90 deg)."""
    sb = short_bearing(e, 0.5)
    W, c, w = 1000.0, 50e-6, 300.0
    fc = sb.film_coefficients(W, c, w, load_angle=-PI / 2)
    K_ref, C_ref = lund_short_inertial(e)
    # two exact closed forms of one model: agreement to round-off
    assert_matrix_close(fc.K * c / W, K_ref, 1e-12)
    assert_matrix_close(fc.C * c * w / W, C_ref, 1e-12)


@pytest.mark.parametrize("e", ECCS)
def test_short_coefficients_match_finite_differences_of_the_force(e):
    """(b) Handbook eq. 31: differences of the quadrature force over the moving pi film."""
    sb = short_bearing(e, 0.5)
    K, C, phi, W = fd_coefficients(short_force, e)
    assert_matrix_close(sb.K, K, 1e-6)
    assert_matrix_close(sb.C, C, 1e-6)
    assert sb.attitude == pytest.approx(phi, rel=1e-9)
    assert sb.load == pytest.approx(W, rel=1e-9)


def test_short_static_closed_forms():
    """Handbook Table 3 / DuBois and Ocvirk (1953): S, attitude, load; S scales as (D/L)^2."""
    e = np.array([0.05, 0.2, 0.5, 0.9])
    for LD in (0.25, 0.5, 1.0):
        sb = short_bearing(e, LD)
        S = (1 - e**2) ** 2 / (PI * e * np.sqrt(PI**2 * (1 - e**2) + 16 * e**2)) / LD**2
        np.testing.assert_allclose(sb.sommerfeld, S, rtol=1e-13)
        np.testing.assert_allclose(np.tan(sb.attitude), PI * np.sqrt(1 - e**2) / (4 * e),
                                   rtol=1e-13)
    # the design point eps = 0.5, L/D = 0.5, by hand: 4 * 0.5625 / (pi 0.5 sqrt(11.4022))
    assert float(short_bearing(0.5, 0.5).sommerfeld) == pytest.approx(0.4242, abs=5e-5)


def test_short_flow_friction_and_peak_pressure():
    """Side flow, friction variable and peak pressure against quadrature of the film."""
    for e in (0.2, 0.6, 0.85):
        sb = short_bearing(e, 0.5)
        th, w = gauss(0.0, PI)
        H = 1 + e * np.cos(th)
        G = e * np.sin(th) / H**3                   # p(theta, 0) / (3 mu omega L^2/(4 c^2))
        # side leakage: both ends, q = c omega L H^3 G / 4 per unit arc length
        assert sb.side_flow_variable == pytest.approx(
            2 * np.sum(w * H**3 * G / 4) * 2 * PI, rel=1e-12)
        assert sb.flow_variable == pytest.approx(PI * (1 + e), rel=1e-14)
        # journal friction: Couette over 2 pi plus (h/2) dp/dx over the pi film
        t2, w2 = gauss(0.0, 2 * PI)
        I1 = np.sum(w2 / (1 + e * np.cos(t2)))
        dG = e * np.cos(th) / H**3 + 3 * e**2 * np.sin(th) ** 2 / H**4
        I2 = np.sum(w * H * dG)
        LD = 0.5
        fv = ((1 / (2 * LD)) ** 2 * I1 + I2 / 4) / sb.load
        assert sb.friction_variable == pytest.approx(fv, rel=1e-10)
        # peak pressure over the mean pressure W / (L D)
        tt = np.linspace(0, PI, 200001)
        g = e * np.sin(tt) / (1 + e * np.cos(tt)) ** 3
        k = np.argmax(g)
        assert sb.max_pressure_angle == pytest.approx(tt[k], abs=2e-5)
        # p = (3 mu omega L^2 / (4 c^2)) g and W / (L D) = mu omega L^2 load / (2 c^2)
        assert sb.max_pressure_ratio == pytest.approx(1.5 * g[k] / sb.load, rel=1e-8)


def test_short_damping_symmetric_and_stiffness_not():
    sb = short_bearing(np.linspace(0.05, 0.95, 19), 0.5)
    np.testing.assert_allclose(sb.C[:, 0, 1], sb.C[:, 1, 0], rtol=1e-13)
    assert np.all(np.abs(sb.K[:, 0, 1] - sb.K[:, 1, 0]) > 0.1)


def test_short_small_eccentricity_limits():
    """eps -> 0: derived limits (docstring); errors are O(eps^2) = 1e-12 or O(eps)."""
    e = 1e-6
    sb = short_bearing(e, 0.5)
    assert sb.attitude == pytest.approx(PI / 2, abs=1e-5)
    # load-free units mu omega R L^3/c^3: skew-symmetric stiffness, isotropic damping
    Kr, Cr = sb.K * sb.load, sb.C * sb.load
    np.testing.assert_allclose(Kr, [[0, PI / 4], [-PI / 4, 0]], atol=1e-5)
    np.testing.assert_allclose(Cr, [[PI / 2, 0], [0, PI / 2]], atol=1e-5)
    # direct stiffness ~ eps and ~ 2 eps: K c/W -> 4/pi and 8/pi, C_12 c omega/W -> 8/pi
    assert sb.K[0, 0] == pytest.approx(4 / PI, rel=1e-6)
    assert sb.K[1, 1] == pytest.approx(8 / PI, rel=1e-6)
    assert sb.C[0, 1] == pytest.approx(8 / PI, rel=1e-6)
    assert sb.K[0, 1] * e == pytest.approx(1.0, rel=1e-6)
    # handbook (after eq. 57): at light load the whirl ratio is close to one half
    assert sb.whirl_ratio == pytest.approx(0.5, abs=1e-6)
    assert sb.lund_critical_mass == pytest.approx(24 / PI, rel=1e-5)


def test_short_eps_zero_is_the_unloaded_limit():
    sb = short_bearing(0.0, 0.5)
    assert np.isinf(sb.sommerfeld) and sb.load == 0 and np.isinf(sb.friction_variable)
    assert sb.attitude == pytest.approx(PI / 2)
    assert np.all(np.isnan(sb.K)) and np.all(np.isnan(sb.C))
    assert sb.max_pressure_ratio == pytest.approx(6 / PI)


@pytest.mark.parametrize("e", [0.1, 0.4, 0.7])
def test_short_threshold_is_neutral_in_the_eigenvalues(e):
    """Critical mass and whirl ratio: a root on the imaginary axis at +-i nu/omega."""
    sb = short_bearing(e, 0.5)
    M, nu = float(sb.lund_critical_mass), float(sb.whirl_ratio)

    def roots(m):
        A = np.block([[np.zeros((2, 2)), np.eye(2)], [-sb.K / m, -sb.C / m]])
        return np.linalg.eigvals(A)

    r = roots(M)
    k = np.argmax(r.real)
    assert abs(r[k].real) < 1e-9
    assert abs(r[k].imag) == pytest.approx(nu, rel=1e-9)
    assert roots(0.99 * M).real.max() < 0 < roots(1.01 * M).real.max()
    # the analysis layer's threshold on the dimensional coefficients agrees
    W, c, w = 2000.0, 40e-6, 500.0
    thr = rigid_rotor_threshold(sb.film_coefficients(W, c, w), load=W, clearance=c)
    assert thr.whirl_ratio == pytest.approx(nu, rel=1e-10)
    assert thr.dimensionless_critical_mass == pytest.approx(sb.dimensionless_critical_mass,
                                                            rel=1e-10)


def test_short_stability_limit_agrees_with_eigenvalues():
    """Above some eccentricity the short-bearing rigid rotor is stable for every mass; at
    the limit found from the closed-form critical mass, the eigenvalues of the rotor model
    (an independent path) agree: a heavy rotor is stable just above and unstable below."""
    from stabkit import RotorBearingSystem, modal_analysis

    def stable(e):
        return bool(np.isinf(short_bearing(e, 0.5).lund_critical_mass))

    lo, hi = 0.5, 0.9
    assert not stable(lo) and stable(hi)
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if stable(mid) else (mid, hi)
    W, c, w = 2000.0, 40e-6, 500.0
    heavy = 1e3 * W / (c * w ** 2)           # far above any finite critical mass
    above = short_bearing(hi + 1e-3, 0.5).film_coefficients(W, c, w)
    below = short_bearing(lo - 1e-3, 0.5).film_coefficients(W, c, w)
    assert modal_analysis(RotorBearingSystem(heavy, above).model()).stable
    assert not modal_analysis(RotorBearingSystem(heavy, below).model()).stable


def test_short_vectorised_and_outputs():
    e = np.array([[0.1, 0.5], [0.7, 0.9]])
    sb = short_bearing(e, 0.3)
    assert sb.K.shape == (2, 2, 2, 2) and sb.sommerfeld.shape == (2, 2)
    one = short_bearing(0.7, 0.3)
    np.testing.assert_allclose(sb.K[1, 0], one.K, rtol=1e-15)
    np.testing.assert_allclose(sb.C[1, 0], one.C, rtol=1e-15)
    d = short_bearing([0.2, 0.5], 0.5).to_dict()
    json.dumps(d)
    assert set(d) >= {"sommerfeld", "attitude", "K", "C", "friction_variable"}
    axes = short_bearing(np.linspace(0.05, 0.9, 20), 0.5).plot()
    assert len(axes) == 2 and axes[0].get_xlabel().startswith("eccentricity")
    with pytest.raises(InputError, match="scalar eps"):
        sb.film_coefficients(1.0, 1e-5, 100.0)


@pytest.mark.parametrize("result", [short_bearing(np.linspace(0.1, 0.8, 5), 0.5),
                                    long_bearing(np.linspace(0.1, 0.8, 5), "half")])
def test_plot_draws_on_the_given_axes(result):
    import matplotlib.pyplot as plt

    _, given = plt.subplots(1, 2)
    axes = result.plot(ax=given)
    assert axes is given
    assert all(len(a.get_lines()) == 4 for a in given)      # the four entries of K, of C


# ----------------------------------------------------------------------------- long bearing

def test_long_full_sommerfeld_closed_forms():
    """Sommerfeld (1904): S, attitude 90 deg, (R/c) f = (1 + 2 eps^2) / (3 eps)."""
    e = np.array([0.1, 0.4, 0.7, 0.9])
    lb = long_bearing(e, "full")
    np.testing.assert_allclose(lb.sommerfeld,
                               (2 + e**2) * np.sqrt(1 - e**2) / (12 * PI**2 * e), rtol=1e-13)
    np.testing.assert_allclose(lb.attitude, PI / 2, rtol=1e-15)
    np.testing.assert_allclose(lb.friction_variable, (1 + 2 * e**2) / (3 * e), rtol=1e-13)
    # no direct stiffness, no cross damping, unstable for every rotor mass
    np.testing.assert_allclose(lb.K[:, 0, 0], 0, atol=1e-14)
    np.testing.assert_allclose(lb.K[:, 1, 1], 0, atol=1e-14)
    np.testing.assert_allclose(lb.C[:, 0, 1], 0, atol=1e-14)
    np.testing.assert_allclose(lb.lund_critical_mass, 0, atol=1e-14)


def test_long_half_sommerfeld_closed_forms():
    """Gumbel film: tan(phi) = pi sqrt(1 - eps^2) / (2 eps), load from the truncated film."""
    e = np.array([0.1, 0.4, 0.7, 0.9])
    lb = long_bearing(e, "half")
    np.testing.assert_allclose(np.tan(lb.attitude), PI * np.sqrt(1 - e**2) / (2 * e),
                               rtol=1e-13)
    load = 6 * e * np.sqrt(PI**2 * (1 - e**2) + 4 * e**2) / ((2 + e**2) * (1 - e**2))
    np.testing.assert_allclose(lb.load, load, rtol=1e-13)
    np.testing.assert_allclose(lb.film_end, PI)


@pytest.mark.parametrize("film", ["full", "half", "reynolds"])
@pytest.mark.parametrize("e", [0.2, 0.6])
def test_long_coefficients_match_finite_differences(film, e):
    """Handbook eq. 31 on an inertial-frame ODE solution with the moving film ends."""
    lb = long_bearing(e, film)
    K, C, phi, W = fd_coefficients(lambda *a: long_force(*a, film), e)
    assert_matrix_close(lb.K, K, 1e-6)
    assert_matrix_close(lb.C, C, 1e-6)
    assert lb.attitude == pytest.approx(phi, rel=1e-9)
    assert lb.load == pytest.approx(6 * W, rel=1e-9)


def test_long_swift_stieber_small_eccentricity():
    """eps -> 0: the film ends where tan(theta_2) = theta_2 (the Swift-Stieber condition of
    the first-order pressure)."""
    lb0 = long_bearing(0.0, "reynolds")
    assert np.tan(lb0.film_end) == pytest.approx(float(lb0.film_end), rel=1e-12)
    lb = long_bearing(1e-5, "reynolds")         # corrections are O(eps)
    assert lb.attitude == pytest.approx(float(lb0.attitude), abs=1e-4)
    assert lb.film_end == pytest.approx(float(lb0.film_end), abs=1e-4)


def test_long_threshold_limits():
    """Derived limits (docstring): full film nu^2/omega^2 = (2 - e^2 + 2 e^4)/(2 (2 + e^2)^2);
    Gumbel film at light load nu/omega -> sqrt(1/4 + 1/pi^2), not 1/2 (asymmetric damping)."""
    e = np.array([1e-6, 0.3, 0.6, 0.9])
    np.testing.assert_allclose(long_bearing(e, "full").whirl_ratio ** 2,
                               (2 - e**2 + 2 * e**4) / (2 * (2 + e**2) ** 2), rtol=1e-12)
    half = long_bearing(1e-6, "half")
    assert half.whirl_ratio == pytest.approx(np.sqrt(0.25 + 1 / PI**2), abs=1e-5)
    assert half.C[0, 1] != pytest.approx(half.C[1, 0], rel=0.1)


def test_long_vectorised_matches_scalar():
    e = np.array([0.3, 0.75])
    for film in ("full", "half", "reynolds"):
        lb = long_bearing(e, film)
        np.testing.assert_allclose(lb.K[1], long_bearing(0.75, film).K, rtol=1e-14)
        assert lb.K.shape == (2, 2, 2)


# ----------------------------------------------------------------------------- Petroff

def test_petroff_handbook_eq_11():
    mu, w, R, L, c, W = 0.02, 800.0, 0.03, 0.04, 30e-6, 1500.0
    N = w / (2 * PI)
    p = petroff_friction(mu, w, R, L, c, W)
    T = 4 * PI**2 * mu * N * R**3 * L / c             # handbook eq. 11 (torque form)
    assert p.torque == pytest.approx(T, rel=1e-14)
    assert p.power == pytest.approx(T * w, rel=1e-14)
    P = W / (L * 2 * R)
    assert p.coefficient == pytest.approx(2 * PI**2 * (mu * N / P) * (R / c), rel=1e-14)
    assert p.friction_variable == pytest.approx(2 * PI**2 * p.sommerfeld, rel=1e-14)
    assert np.isnan(petroff_friction(mu, w, R, L, c).coefficient)


def test_friction_variables_tend_to_petroff():
    for res in (short_bearing(1e-4, 0.5), long_bearing(1e-4, "full"),
                long_bearing(1e-4, "half"), long_bearing(1e-4, "reynolds")):
        assert res.friction_variable / (2 * PI**2 * res.sommerfeld) == pytest.approx(
            1.0, rel=1e-6)


# ----------------------------------------------------------------------------- flow regime

def test_reynolds_and_taylor_numbers():
    # U = 1000 * 0.05 = 50 m/s, c = 0.1 mm, nu = 1e-5 m^2/s: Re = 500, Ta = 500 sqrt(0.002)
    assert reynolds_number(1000.0, 0.05, 1e-4, 1e-5) == pytest.approx(500.0, rel=1e-14)
    assert taylor_number(1000.0, 0.05, 1e-4, 1e-5) == pytest.approx(500 * np.sqrt(0.002),
                                                                    rel=1e-14)


def _check_silently(*args, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return laminar_check(*args, **kw)


def test_laminar_check_thresholds():
    R, c, nu = 0.05, 1e-4, 1e-5               # Re = 0.5 omega; vortex onset 41.2 sqrt(500)
    re_v = TAYLOR_CRITICAL * np.sqrt(R / c)
    assert re_v < TURBULENT_REYNOLDS
    res = _check_silently(0.999 * re_v / 0.5, R, c, nu)
    assert res.laminar and res.regime == "laminar"
    with pytest.warns(FlowRegimeWarning, match="Taylor vortices"):
        res = laminar_check(1.001 * re_v / 0.5, R, c, nu)
    assert res.regime == "taylor vortices" and not res.laminar
    with pytest.warns(FlowRegimeWarning, match="close to turbulence"):
        assert laminar_check(1850 / 0.5, R, c, nu).regime == "near turbulent"
    with pytest.warns(FlowRegimeWarning, match="is turbulent"):
        assert laminar_check(2001 / 0.5, R, c, nu).regime == "turbulent"
    # no warning when asked not to
    assert _check_silently(5000.0, R, c, nu, warn=False).regime == "turbulent"


def test_laminar_check_tight_clearance_goes_straight_to_turbulence():
    R, c, nu = 0.05, 5e-6, 1e-6               # c/R = 1e-4 < 4.2e-4: vortex onset at 4120

    def w(Re):
        return Re * nu / (R * c)

    assert _check_silently(w(1700), R, c, nu).regime == "laminar"
    with pytest.warns(FlowRegimeWarning) as rec:
        assert laminar_check(w(2500), R, c, nu).regime == "turbulent"
    assert "Taylor" not in str(rec[0].message)
    assert issubclass(FlowRegimeWarning, UserWarning)


def test_turbulence_factors_laminar_limit_and_monotone():
    re = np.concatenate([[0.0], np.logspace(-2, 6, 400)])
    for ratio in (None, 2e-3, 1e-4):
        t = turbulence_factors(re, ratio)
        assert t.G_x[0] == 1 / 12 and t.G_y[0] == 1 / 12
        assert np.all(np.diff(t.G_x) <= 0) and np.all(np.diff(t.G_y) <= 0)
        assert np.all(np.diff(t.G_x[re > 2000]) < 0)


def test_turbulence_factors_values_and_transition_rule():
    t = turbulence_factors(1e4)                           # Ng-Pan fit (handbook eq. 16)
    assert t.G_x == pytest.approx(1 / (12 + 0.0136 * 1e4**0.90), rel=1e-14)
    assert t.G_y == pytest.approx(1 / (12 + 0.0043 * 1e4**0.96), rel=1e-14)
    ratio = 2e-3
    re_v = TAYLOR_CRITICAL / np.sqrt(ratio)
    gx2000 = 1 / (12 + 0.0136 * 2000**0.90)
    t = turbulence_factors([0.5 * re_v, re_v, 0.5 * (re_v + 2000), 2000.0], ratio)
    np.testing.assert_allclose(t.G_x, [1 / 12, 1 / 12, 0.5 * (1 / 12 + gx2000), gx2000],
                               rtol=1e-14)
    # tight clearance: laminar up to 2000, the fit above
    t = turbulence_factors([1999.0, 2000.0], 1e-4)
    assert t.G_x[0] == 1 / 12 and t.G_x[1] == pytest.approx(gx2000, rel=1e-14)


# ----------------------------------------------------------------------------- input errors

@pytest.mark.parametrize("call, match", [
    (lambda: short_bearing(1.0, 0.5), "eps"),
    (lambda: short_bearing(-0.1, 0.5), "eps"),
    (lambda: short_bearing([0.2, np.nan], 0.5), "eps"),
    (lambda: short_bearing("a", 0.5), "eps"),
    (lambda: short_bearing(0.5, 0.0), "L_over_D"),
    (lambda: short_bearing(0.5, -1.0), "L_over_D"),
    (lambda: long_bearing(1.2), "eps"),
    (lambda: long_bearing(0.5, "gumbel"), "film"),
    (lambda: petroff_friction(0.01, 100.0, 0.0, 0.02, 1e-5), "radius"),
    (lambda: petroff_friction(0.01, -1.0, 0.02, 0.02, 1e-5), "speed"),
    (lambda: petroff_friction(-0.01, 1.0, 0.02, 0.02, 1e-5), "viscosity"),
    (lambda: petroff_friction(0.01, 1.0, 0.02, 0.02, 1e-5, load=0.0), "load"),
    (lambda: reynolds_number(100.0, 0.02, 0.0, 1e-5), "clearance"),
    (lambda: taylor_number(100.0, 0.02, 1e-5, np.inf), "kinematic_viscosity"),
    (lambda: laminar_check(100.0, 0.02, 1e-5, 1e-5, turbulence_margin=1.0),
     "turbulence_margin"),
    (lambda: turbulence_factors(-1.0), "Re"),
    (lambda: turbulence_factors(100.0, 0.0), "clearance_ratio"),
    (lambda: short_bearing(0.5, 0.5).film_coefficients(1.0, -1e-5, 10.0), "clearance"),
])
def test_input_errors(call, match):
    with pytest.raises(InputError, match=match):
        call()
