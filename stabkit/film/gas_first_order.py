"""Centred plain gas journal bearing to first order in the journal motion, in closed form.

:func:`first_order_gas_bearing`: the centred plain *gas* bearing to first order in the
journal motion (compressible, isothermal), K(nu) and C(nu) in closed form, in the inertial
frame and in units of p_a R L / c (derivation in docs/gas-first-order.md). The analytic
reference for the gas-film solver (:mod:`stabkit.film.compressible`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError, positive, shown
from .coefficients import FilmCoefficients

__all__ = ["GasBearingFirstOrder", "first_order_gas_bearing"]

#: Nodes of the trapezoidal rule on the circle used for divided differences of the film
#: function (the error falls like 2^-N; see :func:`_gas_divided_difference`).
_GAS_CONTOUR_NODES = 64

#: Series of 1 - tanh(u)/u = sum_k a_k u^(2k), k = 1..6 (from the Taylor series of tanh),
#: used for |u| < _GAS_SERIES_RADIUS where the direct form loses digits to cancellation.
_GAS_SERIES = (1.0 / 3.0, -2.0 / 15.0, 17.0 / 315.0, -62.0 / 2835.0, 1382.0 / 155925.0,
               -21844.0 / 6081075.0)
_GAS_SERIES_RADIUS = 0.05


def _gas_end_factor(u: np.ndarray) -> np.ndarray:
    """1 - tanh(u)/u for complex u with Re(u) >= 0, without overflow or cancellation."""
    u = np.asarray(u, dtype=complex)
    small = np.abs(u) < _GAS_SERIES_RADIUS
    us = np.where(small, u, 0.0)
    u2 = us * us
    series = np.zeros_like(u2)
    for a in reversed(_GAS_SERIES):
        series = (series + a) * u2
    ul = np.where(small, 1.0, u)
    e = np.exp(-2.0 * ul)                      # |e| <= 1 since Re(u) >= 0
    direct = 1.0 - (1.0 - e) / ((1.0 + e) * ul)
    return np.where(small, series, direct)


def _gas_film_function(a, ell: float) -> np.ndarray:
    """Film function f(a) = i a / (1 + i a) * (1 - tanh(alpha l) / (alpha l)).

    alpha = sqrt(1 + i a) (principal root), l = L / D. One circumferential harmonic of the
    linearised compressible film at squeeze-wedge number a: its axially averaged pressure
    is f(a) times the film-thickness harmonic (see :func:`first_order_gas_bearing`).
    Analytic in a except at a = i (1 + (k + 1/2)^2 pi^2 / l^2), k = 0, 1, ...
    (a = i itself is removable); valid for complex a off those points.
    """
    a = np.asarray(a, dtype=complex)
    w = 1.0 + 1j * a
    return 1j * a / w * _gas_end_factor(np.sqrt(w) * ell)


def _gas_divided_difference(Lam: np.ndarray, d: np.ndarray, ell: float) -> np.ndarray:
    """(f(Lam + d) - f(Lam - d)) / (2 d) for real Lam > 0, real d, including d -> 0.

    For |d| >= r/2 with r = sqrt(Lam^2 + 1) / 2 the difference is formed directly. Closer
    to zero it is the contour integral (1 / 2 pi i) oint f(z) / ((z - Lam)^2 - d^2) dz on
    the circle |z - Lam| = r, by the trapezoidal rule, which converges like
    max(|d| / r, r / rho)^N with rho >= 2 r the distance from Lam to the nearest
    singularity of f: no cancellation, and f'(Lam) exactly at d = 0.
    """
    r = 0.5 * np.hypot(Lam, 1.0)
    near = np.abs(d) < 0.5 * r
    d_far = np.where(near, 1.0, d)
    far = (_gas_film_function(Lam + d_far, ell) - _gas_film_function(Lam - d_far, ell)) / (
        2.0 * d_far)
    phi = 2.0 * np.pi * np.arange(_GAS_CONTOUR_NODES) / _GAS_CONTOUR_NODES
    zeta = r[..., None] * np.exp(1j * phi)
    d_near = np.where(near, d, 0.0)[..., None]
    fz = _gas_film_function(Lam[..., None] + zeta, ell)
    contour = np.mean(fz * zeta / (zeta * zeta - d_near * d_near), axis=-1)
    return np.where(near, contour, far)


def _gas_array(name: str, value, positive: bool) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number or an array of numbers, "
                         f"got {shown(value)}.") from None
    if a.size == 0:
        raise InputError(f"{name} must not be empty.")
    bad = ~np.isfinite(a) | ((a <= 0) if positive else (a < 0))
    if np.any(bad):
        kind = "positive" if positive else "non-negative"
        raise InputError(f"{name} must be finite and {kind}, got {shown(a[bad].ravel()[0])}.")
    return a


@dataclass(frozen=True)
class GasBearingFirstOrder:
    """Centred plain gas journal bearing to first order in the journal motion.

    Arrays have the broadcast shape of ``Lambda`` and ``whirl_ratio`` (matrices: that shape
    + (2, 2)). Coefficients are in the **inertial frame** (x, y, rotation from x to y; the
    force on the journal is f = -K q - C q_dot about the centred position) and
    dimensionless:

        K_bar = K c / (p_a R L),    C_bar = C c omega / (p_a R L),

    with p_a the ambient pressure, R the journal radius, L the bearing length, c the radial
    clearance and omega the shaft speed. (Divide by 2 for the other common unit p_a L D.)

    Attributes
    ----------
    bearing_number : ndarray
        Lambda = 6 mu omega R^2 / (p_a c^2) (input) [-].
    L_over_D : float
        Length-to-diameter ratio L / (2 R) (input) [-].
    whirl_ratio : ndarray
        nu / omega (input) [-].
    K : ndarray
        K_bar = [[k_direct, k_cross], [-k_cross, k_direct]], dimensionless [-].
    C : ndarray
        C_bar = [[c_direct, c_cross], [-c_cross, c_direct]], dimensionless [-].
    k_direct, k_cross, c_direct, c_cross : ndarray
        The four coefficients of the isotropic film (seed eq. 3), dimensionless as K, C.
        A positive k_cross drives forward (x -> y) whirl.
    forward_impedance : ndarray (complex)
        Impedance to forward circular whirl, (k_direct + s c_cross) + i (s c_direct -
        k_cross) = pi f(Lambda (2 s - 1)), s = whirl_ratio [-]. Its imaginary part is the
        effective damping times s: negative (destabilising) for s < 1/2, zero at s = 1/2.
    backward_impedance : ndarray (complex)
        Impedance to backward whirl, (k_direct - s c_cross) + i (s c_direct + k_cross)
        = pi f(Lambda (2 s + 1)) [-].
    """

    bearing_number: np.ndarray
    L_over_D: float
    whirl_ratio: np.ndarray
    K: np.ndarray
    C: np.ndarray
    k_direct: np.ndarray
    k_cross: np.ndarray
    c_direct: np.ndarray
    c_cross: np.ndarray
    forward_impedance: np.ndarray
    backward_impedance: np.ndarray

    @property
    def impedance(self) -> np.ndarray:
        """Z_bar = K_bar + i s C_bar, f = -Z q for q = Re(q_hat e^{i nu t}) [-]."""
        return self.K + 1j * np.asarray(self.whirl_ratio)[..., None, None] * self.C

    def film_coefficients(self, ambient_pressure: float, radius: float, clearance: float,
                          speed: float) -> FilmCoefficients:
        """Dimensional coefficients in the inertial frame, for scalar inputs.

        Parameters
        ----------
        ambient_pressure : float
            p_a [Pa].
        radius : float
            Journal radius R [m]; the length is L = 2 R L_over_D.
        clearance : float
            Radial clearance c [m].
        speed : float
            Shaft speed omega [rad/s], the one at which ``Lambda`` was formed.

        Returns
        -------
        FilmCoefficients
            K = K_bar p_a R L / c [N/m], C = C_bar p_a R L / (c omega) [N s/m], with
            ``whirl_freq`` = whirl_ratio * omega.
        """
        if np.shape(self.K) != (2, 2):
            raise InputError("film_coefficients needs a scalar Lambda and whirl_ratio, got "
                             f"coefficients of shape {np.shape(self.K)}.")
        pa = positive("ambient_pressure", ambient_pressure, "Pa")
        R = positive("radius", radius, "m")
        c = positive("clearance", clearance, "m")
        w = positive("speed", speed, "rad/s")
        scale = pa * R * (2.0 * R * self.L_over_D) / c
        return FilmCoefficients(self.K * scale, self.C * scale / w, speed=w,
                                whirl_freq=float(self.whirl_ratio) * w)

    def pressure(self, theta, zeta, displacement) -> np.ndarray:
        """First-order pressure amplitude p1 / p_a at (theta, zeta), for scalar inputs.

        Parameters
        ----------
        theta : array_like
            Angle from +x towards +y [rad].
        zeta : array_like
            Axial coordinate z / R from the mid-plane, |zeta| <= L / D [-].
        displacement : array_like, shape (2,)
            Complex amplitudes (X, Y) of the journal motion x = Re(X c e^{i nu t}),
            y = Re(Y c e^{i nu t}) [-].

        Returns
        -------
        ndarray (complex)
            p_hat with p = p_a (1 + Re(p_hat e^{i nu t})) to first order [-].
        """
        if np.ndim(self.bearing_number) or np.ndim(self.whirl_ratio):
            raise InputError("pressure needs a scalar Lambda and whirl_ratio.")
        X, Y = np.asarray(displacement, dtype=complex)
        th = np.asarray(theta, dtype=float)
        z = np.asarray(zeta, dtype=float)
        lam, s, ell = float(self.bearing_number), float(self.whirl_ratio), self.L_over_D
        out = np.zeros(np.broadcast(th, z).shape, dtype=complex)
        for n, A in ((1, (X - 1j * Y) / 2), (-1, (X + 1j * Y) / 2)):
            a = lam * (n + 2 * s)
            w = 1.0 + 1j * a
            al = np.sqrt(w)
            # cosh(al z) / cosh(al l) without overflow (Re al > 0, |z| <= l)
            prof = (np.exp(al * (np.abs(z) - ell)) * (1 + np.exp(-2 * al * np.abs(z)))
                    / (1 + np.exp(-2 * al * ell)))
            out = out + (1j * a / w) * A * (1 - prof) * np.exp(1j * n * th)
        return out

    def to_dict(self) -> dict:
        """Plain-Python form for JSON output (complex impedances as [re, im] pairs)."""
        out = {}
        for k in self.__dataclass_fields__:
            v = getattr(self, k)
            if np.iscomplexobj(v):
                v = np.stack([np.real(v), np.imag(v)], axis=-1)
            out[k] = v.tolist() if isinstance(v, np.ndarray) else v
        return out

    def plot(self, ax=None):
        """k_direct, k_cross, c_direct, c_cross against whirl ratio (or Lambda) on two axes.

        The abscissa is the whirl ratio when it is an array, else Lambda (log scale); pass
        a pair of Axes as ``ax``. Returns the pair of Axes drawn on (stiffness, damping).
        """
        import matplotlib.pyplot as plt

        s = np.asarray(self.whirl_ratio)
        lam = np.asarray(self.bearing_number)
        varies = (s.ndim == 1 and s.size > 1 and np.ptp(s) > 0,
                  lam.ndim == 1 and lam.size > 1 and np.ptp(lam) > 0)
        if varies == (True, False):
            x, label, log = s, "whirl ratio \u03bd/\u03c9 [-]", False
        elif varies == (False, True):
            x, label, log = lam, "bearing number \u039b [-]", True
        else:
            raise InputError("plot needs a 1-D whirl_ratio or a 1-D Lambda, the other one "
                             "fixed.")
        axes = ax
        if axes is None:
            _, axes = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
        for a, pair, unit in ((axes[0], ("k_direct", "k_cross"), "K c / (p_a R L)"),
                              (axes[1], ("c_direct", "c_cross"), "C c \u03c9 / (p_a R L)")):
            for name, ls in zip(pair, ("-", "--")):
                a.plot(x, np.broadcast_to(getattr(self, name), x.shape), ls, color="k",
                       label=name.replace("_", " "))
            a.axhline(0.0, color="0.6", lw=0.6)
            a.set_xlabel(label)
            a.set_ylabel(f"{unit} [-] (inertial frame)")
            if log:
                a.set_xscale("log")
            a.legend(frameon=False, fontsize="small")
        axes[0].set_title(f"centred gas bearing, first order, L/D = {self.L_over_D:g}",
                          fontsize="medium", loc="left")
        return axes


def first_order_gas_bearing(Lambda, L_over_D: float, whirl_ratio) -> GasBearingFirstOrder:
    """Stiffness and damping of a centred plain gas journal bearing (eps -> 0), any whirl.

    The isothermal compressible Reynolds equation with P = p / p_a, H = h / c,
    zeta = z / R, tau = omega t and Lambda = 6 mu omega R^2 / (p_a c^2),

        d/dtheta(P H^3 dP/dtheta) + d/dzeta(P H^3 dP/dzeta) = Lambda d(PH)/dtheta
                                                               + 2 Lambda d(PH)/dtau,

    P = 1 at zeta = +-L/D, is linearised about P = 1, H = 1 for a small journal motion
    x = Re(X c e^{i nu t}), y = Re(Y c e^{i nu t}), i.e. H = 1 - Re((X cos(theta)
    + Y sin(theta)) e^{i s tau}) with s = nu / omega and theta from +x towards +y. Writing
    X cos(theta) + Y sin(theta) = A_+ e^{i theta} + A_- e^{-i theta}, A_+- = (X -+ i Y)/2,
    the harmonic n = +-1 of the pressure, P = 1 + Re(g_n(zeta) e^{i (n theta + s tau)}),
    obeys

        g_n'' - (1 + i a_n) g_n = -i a_n A_n,   a_n = Lambda (n + 2 s),   g_n(+-L/D) = 0,

    so g_n = [i a_n / (1 + i a_n)] A_n [1 - cosh(alpha_n zeta) / cosh(alpha_n L/D)] with
    alpha_n = sqrt(1 + i a_n), and its axial mean is f(a_n) A_n with the film function

        f(a) = i a / (1 + i a) * [1 - tanh(alpha L/D) / (alpha L/D)],  alpha = sqrt(1 + i a).

    The force on the journal f = -p_a R^2 oint int (P - 1) (cos, sin) dtheta dzeta gives
    f = -Z q with Z = (p_a R L / c) pi [[S, -i D], [i D, S]], S, D = (f(a_+) +- f(a_-))/2.
    With f(-a) = conj(f(a)) for real a and delta = 2 Lambda s, the real coefficients are

        k_direct = pi Re M,         k_cross = pi Im M,     M = (f(Lambda + delta)
                                                                + f(Lambda - delta)) / 2,
        c_direct = 2 pi Lambda Im Q,  c_cross = -2 pi Lambda Re Q,
                                         Q = (f(Lambda + delta) - f(Lambda - delta)) / (2 delta),

    in units of p_a R L / c (K) and p_a R L / (c omega) (C); Q is evaluated without
    cancellation and equals f'(Lambda) at s = 0. The derivation is in
    ``docs/gas-first-order.md``.

    Parameters
    ----------
    Lambda : float or array_like
        Bearing number 6 mu omega R^2 / (p_a c^2) > 0 [-].
    L_over_D : float
        Length-to-diameter ratio L / D > 0 [-].
    whirl_ratio : float or array_like
        Whirl (perturbation) frequency over shaft speed, nu / omega >= 0 [-]; broadcast
        against ``Lambda``. (K and C are even in nu, so negative values add nothing.)

    Returns
    -------
    GasBearingFirstOrder
        K_bar = K c / (p_a R L) and C_bar = C c omega / (p_a R L) in the inertial frame,
        isotropic by construction, and the forward and backward whirl impedances.

    Raises
    ------
    InputError
        If ``Lambda`` or ``L_over_D`` is not positive, ``whirl_ratio`` is negative, or any
        is not finite.

    Notes
    -----
    *Limits.* As Lambda -> 0 (incompressible, full 2 pi film, no cavitation) f(a) ->
    i a (1 - tanh(L/D) / (L/D)), so k_cross / Lambda -> pi T0 and c_direct / Lambda ->
    2 pi T0 with T0 = 1 - tanh(L/D) / (L/D), independent of the whirl ratio, while k_direct
    and c_cross vanish like Lambda^2; dimensionally k_cross = 6 pi mu omega R^3 L T0 / c^3
    and c_direct = 12 pi mu R^3 L T0 / c^3, which for L/D -> 0 (T0 -> (L/D)^2 / 3) is the
    full-film short bearing, k_cross = (pi/2) mu omega R L^3 / c^3, c_direct =
    pi mu R L^3 / c^3, and for L/D -> inf the full Sommerfeld film (T0 -> 1). As
    Lambda -> inf at fixed s > 0, f -> 1 (PH = const, Boyle's law): k_direct -> pi,
    k_cross, c_direct, c_cross -> 0.

    *Half-frequency whirl.* At s = 1/2 the forward wave has a_- = 0 and carries no
    pressure: the forward impedance vanishes exactly, k_cross = c_direct / 2 and
    k_direct = -c_cross / 2, for every Lambda and L/D. The cross-coupled stiffness itself
    does not vanish at s = 1/2; for large Lambda it changes sign slightly above 1/2 (at
    s = 0.514 for Lambda = 20, L/D = 1; the crossing tends to 1/2 as Lambda grows, and moves
    to high s as Lambda falls: 1.88 at Lambda = 1, none in the incompressible limit).

    *Negative direct damping.* At high Lambda and low whirl ratio c_direct is negative
    (e.g. -0.706 at Lambda = 5, s = 0, L/D = 1); the forward effective damping
    Im(forward_impedance) / s = c_direct - k_cross / s is negative for every s < 1/2
    regardless.

    References
    ----------
    .. [1] W. A. Gross, Gas Film Lubrication, Wiley (1962): the isothermal Reynolds equation
       and its first-order (small-eccentricity) perturbation.
    .. [2] J. S. Ausman, "An improved analytical solution for self-acting, gas-lubricated
       journal bearings of finite length", J. Basic Eng. 83 (1961) 188-194 (the first-order
       perturbation solution it corrects).
    .. [3] J. W. Lund, "Calculation of stiffness and damping properties of gas bearings",
       J. Lubr. Technol. 90 (1968) 793-803: coefficients as functions of whirl frequency.
    .. [4] T. Waumans et al., J. Micromech. Microeng. 21 (2011) 104014, eqs. 1-4 and
       section 2.3 (seed 002): the isotropic film and the vanishing gas-film damping at
       high perturbation frequency.

    Examples
    --------
    >>> g = first_order_gas_bearing(1.0, 1.0, 0.5)
    >>> bool(np.isclose(g.k_cross, g.c_direct / 2))
    True
    """
    lam = _gas_array("bearing number Lambda", Lambda, positive=True)
    s = _gas_array("whirl_ratio", whirl_ratio, positive=False)
    ell = positive("L_over_D", L_over_D, "-")
    lam, s = np.broadcast_arrays(lam, s)
    d = 2.0 * lam * s
    fp = _gas_film_function(lam + d, ell)
    fm = _gas_film_function(lam - d, ell)
    M = 0.5 * (fp + fm)
    Q = _gas_divided_difference(lam, d, ell)
    kd, kc = np.pi * M.real, np.pi * M.imag
    cd, cc = 2 * np.pi * lam * Q.imag, -2 * np.pi * lam * Q.real
    K = np.stack([np.stack([kd, kc], -1), np.stack([-kc, kd], -1)], -2)
    C = np.stack([np.stack([cd, cc], -1), np.stack([-cc, cd], -1)], -2)
    forward = np.pi * np.conj(fm)                  # pi f(Lambda (2 s - 1))
    backward = np.pi * fp                          # pi f(Lambda (2 s + 1))
    return GasBearingFirstOrder(
        bearing_number=lam, L_over_D=ell, whirl_ratio=s, K=K, C=C, k_direct=kd,
        k_cross=kc, c_direct=cd, c_cross=cc, forward_impedance=forward,
        backward_impedance=backward)
